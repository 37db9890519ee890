// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe draw: one flight state as a picture (SVG, or PNG through
// rsvg-convert).  The state is completed by the conversions of `angles`,
// run on the row engine (so every input form, unit, map and message is
// theirs); the records come back as text and each becomes a picture.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "aeroframe/conversions.hpp"
#include "aeroframe/degrees.hpp"
#include "aeroframe/io/buffer.hpp"
#include "aeroframe/io/drawing.hpp"
#include "aeroframe/io/names.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/io/sweep.hpp"
#include "app.hpp"
#include "programs.hpp"
#include "representations.hpp"
#include "slots.hpp"

namespace aeroframe::cli {

namespace {

struct Draw : Command {
  std::string frames = "0,b,a", view = "135,30", output;
  const CLI::Option* frames_option = nullptr;  // given: the frames must be drawable
  bool aircraft = false;
};

// The state of a row, whatever it was given as.
struct State {
  std::optional<Attitude> attitude;
  std::optional<Incidence> incidence;
  std::optional<Path> path;
};

// The record's fields that carry the state: the eight angles under names of
// their own (an attitude given as a rotation form has no psi in the
// record), each wrapped and printed as `angles` prints it, and "drawn",
// which tells a row that failed (its outputs empty) from one that has only
// an attitude.
constexpr const char* prefix = "state_";
constexpr const char* drawn_field = "state_drawn";
const Names state_names = {"psi", "theta", "phi", "alpha", "beta", "chi", "gamma", "mu"};

// An input carried into the record, which is in units.out: the first angle
// of a single turn by it, which the library returns correctly rounded in
// units.out and wrapped as `angles` prints it (a heading by zyx, with
// --heading; a pitch, within ±90, by yxz as it is; any other by xyz, in
// (-180, 180]).  The picture takes it; the legend prints an input as it was
// given where the units agree.
double carried(const std::string& name, double v, const Units& u) {
  const io::Wrap w = angle_out(name).wrap;
  const Axis axis = w == io::Wrap::heading ? Axis::z : w == io::Wrap::none ? Axis::y : Axis::x;
  static const Sequence heading = Sequence::parse("zyx"), pitch = Sequence::parse("yxz"), other = Sequence::parse("xyz");
  const Sequence& seq = w == io::Wrap::heading ? heading : w == io::Wrap::none ? pitch : other;
  return GivenRotation(axis_turns(axis, v), u).euler_angles(seq, GimbalPolicy::zero_last, 1e-9).angle1;
}
Attitude carried(const Attitude& a, const Units& u) {
  return {carried("psi", a.psi, u), carried("theta", a.theta, u), carried("phi", a.phi, u)};
}
// The attitude of a row in units.out: given as a rotation, its zyx angles
// rounded once from it (the attitude's slots hold them in units.in); else
// the angles carried.
Attitude attitude_of(const AttitudeIn& a, io::RowRef r, double tol, GimbalPolicy policy) {
  const Units& u = r.units();
  if (!r.T_b0()) return carried(a(r), u);
  static const Sequence zyx = Sequence::parse("zyx");
  const EulerAngles e = GivenRotation::product(Turns{}, *r.T_b0(), false, Turns{}, u).euler_angles(zyx, policy, tol);
  return {e.angle1, e.angle2, e.angle3};
}
Incidence carried(const Incidence& i, const Units& u) { return {carried("alpha", i.alpha, u), carried("beta", i.beta, u)}; }
Path carried(const Path& p, const Units& u) {
  return {carried("chi", p.chi, u), carried("gamma", p.gamma, u), carried("mu", p.mu, u)};
}

// The spec: inputs as `angles` takes them, the state completed by the same
// conversions, in the units of the run (units_inside: a computed angle is
// rounded once, in the output unit), the attitude given as a rotation
// taken as given (AttitudeIn::visit).
io::Spec state(const io::Known& known, double tol, GimbalPolicy policy) {
  const bool att = io::all_known(attitude_names, known), inc = io::all_known(incidence_names, known),
             path = io::all_known(path_names, known);
  io::Spec s;
  std::function<State(io::RowRef)> compute;
  if (att && inc) {
    const AttitudeIn a(s);
    const IncidenceIn i(s);
    if (path) {  // over-determined: checked
      const PathIn p(s);
      compute = [=](io::RowRef r) {
        const Units& u = r.units();
        a.visit(r, [&](const auto& T) { check_loop(T, p(r), i(r), tol, u.in); });
        return State{attitude_of(a, r, tol, policy), carried(i(r), u), carried(p(r), u)};
      };
    } else {
      compute = [=](io::RowRef r) {
        const Units& u = r.units();
        const Path p = a.visit(r, [&](const auto& T) { return path_from(T, i(r), tol, u); });
        return State{attitude_of(a, r, tol, policy), carried(i(r), u), p};
      };
    }
  } else if (path && inc) {
    const PathIn p(s);
    const IncidenceIn i(s);
    compute = [=](io::RowRef r) {
      const Units& u = r.units();
      return State{attitude_from(p(r), i(r), tol, u), carried(i(r), u), carried(p(r), u)};
    };
  } else if (att && io::all_known(direction_names, known)) {
    const AttitudeIn a(s);
    const io::In chi = s.input(angle_in("chi")), gamma = s.input(angle_in("gamma"));
    // with mu given the row is over-determined: checked (as angles --to incidence)
    const std::optional<io::In> mu = io::has(known, "mu") ? std::optional(s.input(angle_in("mu"))) : std::nullopt;
    compute = [=](io::RowRef r) {
      const Units& u = r.units();
      return a.visit(r, [&](const auto& T) {
        const IncidenceBank b = incidence_from(T, r[chi], r[gamma], tol, u);
        if (mu) {  // the loop in the unit of the given angles
          const Incidence i = u.in == u.out ? b.incidence : incidence_from(T, r[chi], r[gamma], tol, {u.in, u.in, false}).incidence;
          check_loop(T, {r[chi], r[gamma], r[*mu]}, i, tol, u.in);
        }
        // a given mu shown as given (converted where the units differ), as the other inputs
        const double mu_shown = mu ? carried("mu", r[*mu], u) : b.mu;
        return State{attitude_of(a, r, tol, policy), b.incidence,
                     Path{carried("chi", r[chi], u), carried("gamma", r[gamma], u), mu_shown}};
      });
    };
  } else if (att && io::all_known(ned_velocity, known)) {
    const AttitudeIn a(s);
    const VectorIn ground(s, ned_velocity);
    const bool w = wind_given(known);
    const VectorIn air_wind(s, wind, &known);
    compute = [=](io::RowRef r) {
      const Units& u = r.units();
      const AirState st = a.visit(
          r, [&](const auto& T) { return all_from_ground_velocity(T, ground(r), w ? air_wind(r) : Vec3::Zero(), tol, u); });
      return State{attitude_of(a, r, tol, policy), st.incidence, st.path};
    };
  } else if (att && io::all_known(body_velocity, known)) {
    const AttitudeIn a(s);
    const VectorIn uvw(s, body_velocity);
    compute = [=](io::RowRef r) {
      const Units& u = r.units();
      // the incidence printed in units.out; path_from takes it in units.in
      const AirData d = air_data(uvw(r), u), d_in = u.in == u.out ? d : air_data(uvw(r), {u.in, u.in, false});
      const Path p = a.visit(r, [&](const auto& T) { return path_from(T, d_in.incidence, tol, u); });
      return State{attitude_of(a, r, tol, policy), d.incidence, p};
    };
  } else if (att) {
    const AttitudeIn a(s);
    compute = [=](io::RowRef r) {
      const Units& u = r.units();
      FrameAngles k;
      k.attitude = a(r);
      (void)transfer(Frame::body, Frame::earth, k, 0, u.in);  // the checks of the attitude, and their messages
      return State{attitude_of(a, r, tol, policy), {}, {}};
    };
  } else {
    io::throw_missing("draw", {{"psi", "theta", "phi"}, {"chi", "gamma", "mu", "alpha", "beta"}}, known,
                      " [--alpha --beta | --chi --gamma | --u --v --w | --vn --ve --vd]");
  }
  std::vector<io::Out> out;
  for (const auto& n : state_names) {
    io::Field f = angle_out(n);
    f.name = prefix + n;
    f.optional = true;  // NaN: not known (an attitude alone)
    out.push_back(s.output(f));
  }
  const io::Out drawn = s.output(io::plain(drawn_field));
  s.kernel = [=](io::RowRef r) {
    const State st = compute(r);
    const double nan = std::nan("");
    const double v[8] = {st.attitude ? st.attitude->psi : nan,   st.attitude ? st.attitude->theta : nan,
                         st.attitude ? st.attitude->phi : nan,   st.incidence ? st.incidence->alpha : nan,
                         st.incidence ? st.incidence->beta : nan, st.path ? st.path->chi : nan,
                         st.path ? st.path->gamma : nan,         st.path ? st.path->mu : nan};
    for (std::size_t k = 0; k < out.size(); ++k) r[out[k]] = v[k];
    r[drawn] = 1;
  };
  s.units_inside = true;
  return s;
}

io::View parse_view(const std::string& text) {
  const auto parts = split_list(text);
  double az = 0, el = 0;
  if (parts.size() != 2 || io::parse_number(parts[0], az) != io::NumStatus::ok ||
      io::parse_number(parts[1], el) != io::NumStatus::ok || !std::isfinite(az))
    throw io::UsageError(fmt::format("--view takes AZIMUTH,ELEVATION in degrees (135,30), not \"{}\"", text));
  if (!(std::fabs(el) <= 90))
    throw io::UsageError(fmt::format("--view: the elevation {} is out of range: |elevation| must be at most 90 degrees", parts[1]));
  return {az, el};
}

void parse_frames(const std::string& text, io::Drawing& d) {
  d.earth = d.body = d.aero = d.stability = false;
  const auto parts = split_list(text);
  if (parts.empty()) throw io::UsageError("--frames: name at least one of 0 b a i");
  for (const auto& p : parts) {
    Frame f;
    try {
      f = parse_frame(p);
    } catch (const Error&) {
      throw io::UsageError(fmt::format("--frames: unknown frame \"{}\" (0, b, a, i)", p));
    }
    (f == Frame::earth ? d.earth : f == Frame::body ? d.body : f == Frame::aero ? d.aero : d.stability) = true;
  }
}

// The records of the run: a header of field names, then one line per row.
struct Records {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
};

Records read_records(int fd) {
  std::string text;
  char buf[65536];
  ::lseek(fd, 0, SEEK_SET);
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(fmt::format("cannot read the records back: {}", std::strerror(errno)));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  Records r;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::vector<std::string> fields;
    std::size_t f = start;
    for (;;) {
      const std::size_t tab = text.find('\t', f);
      if (tab == std::string::npos || tab > end) {
        fields.push_back(text.substr(f, end - f));
        break;
      }
      fields.push_back(text.substr(f, tab - f));
      f = tab + 1;
    }
    if (r.names.empty()) r.names = std::move(fields);
    else r.rows.push_back(std::move(fields));
    start = end + 1;
  }
  return r;
}

// How the legend prints an angle: as `angles` would -- an input as given,
// a result wrapped to its range -- with --precision.
struct Legend {
  int precision = 0;
  bool heading360 = false, radians = false;
  bool same_units = true;  ///< --input-units = --output-units: an input is printed as given
  std::string text(const std::string& name, double v, bool input) const {
    if (!input) {  // in range, and kept there by the rounding to --precision (6.3 for 2 pi - 0.001 at 2 digits: 0)
      const io::Wrap w = angle_out(name).wrap;
      v = io::rounded_in_range(v, w == io::Wrap::heading && !heading360 ? io::Wrap::pm180 : w, precision, radians);
    }
    char buf[io::max_number_chars + 8];
    return std::string(buf, io::format_number(buf, v, precision));
  }
};

// The picture of one record, or nothing for a row that failed (its message
// is the engine's).  The record is at full precision: the geometry is the
// state's, --precision is for the legend only.
std::optional<io::Drawing> drawing_of(const Records& recs, const std::vector<std::string>& row, io::Drawing d,
                                     const Legend& legend, bool frames_asked) {
  auto field = [&](const std::string& name) -> std::optional<double> {
    for (std::size_t k = 0; k < recs.names.size() && k < row.size(); ++k) {
      double v = 0;
      if (recs.names[k] == name) return io::parse_number(row[k], v) == io::NumStatus::ok ? std::optional(v) : std::nullopt;
    }
    return std::nullopt;
  };
  if (field(drawn_field) != 1.0) return std::nullopt;
  auto get = [&](const std::string& name) -> std::optional<double> {
    const auto v = field(prefix + name);
    if (!v) return std::nullopt;
    // an input of the row is printed as it was given, when it is in the
    // legend's unit; otherwise the result, in the output unit
    const auto given = legend.same_units ? field(name) : std::nullopt;
    d.printed.emplace_back(name, legend.text(name, given ? *given : *v, given.has_value()));
    return legend.radians ? to_degrees(*v) : *v;
  };
  const auto psi = get("psi"), theta = get("theta"), phi = get("phi"), alpha = get("alpha"), beta = get("beta"),
             chi = get("chi"), gamma = get("gamma"), mu = get("mu");
  if (psi && theta && phi) d.attitude = Attitude{*psi, *theta, *phi};
  if (alpha && beta) d.incidence = Incidence{*alpha, *beta};
  if (chi && gamma && mu) d.path = Path{*chi, *gamma, *mu};
  if (!d.attitude && !d.path) return std::nullopt;
  if (frames_asked && (d.aero || d.stability) && !d.incidence)
    throw io::UsageError("--frames a and i need the incidence: give --alpha --beta (or the path, --chi --gamma, or a velocity)");
  if (!d.incidence) d.aero = d.stability = false;  // an attitude alone: frames 0 and b
  return d;
}

std::string numbered(const std::string& pattern, std::size_t n) {
  std::string s = pattern;
  const std::string k = std::to_string(n);
  for (auto at = s.find("{n}"); at != std::string::npos; at = s.find("{n}", at + k.size())) s.replace(at, 3, k);
  return s;
}

// Writes one picture: SVG to standard output or a file, PNG through
// rsvg-convert.  Returns false (the message said) when it fails.
bool write_picture(const std::string& svg, const std::string& path, const std::string& rsvg) {
  if (path.empty()) return write_stdout(svg);
  if (!rsvg.empty()) {
    try {
      const int st = run_with_input(rsvg, {"--format", "png", "--output", path}, svg);
      if (st == 0) return true;
      std::fprintf(stderr, "aeroframe: rsvg-convert failed (%s) making %s\n",
                   st < 0 ? "killed" : fmt::format("exit status {}", st).c_str(), path.c_str());
    } catch (const Error& e) {
      std::fprintf(stderr, "aeroframe: %s\n", e.what());
    }
    ::unlink(path.c_str());
    return false;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    std::fprintf(stderr, "aeroframe: cannot write %s: %s\n", path.c_str(), std::strerror(errno));
    return false;
  }
  bool ok = true;
  try {
    io::write_all(fd, svg);
  } catch (const io::WriteError& e) {
    std::fprintf(stderr, "aeroframe: %s: %s\n", path.c_str(), e.what());
    ok = false;
  } catch (const io::BrokenPipe&) {  // a FIFO whose reader has gone
    std::fprintf(stderr, "aeroframe: %s: %s\n", path.c_str(), std::strerror(EPIPE));
    ok = false;
  }
  if (::close(fd) != 0 && ok) {
    std::fprintf(stderr, "aeroframe: %s: %s\n", path.c_str(), std::strerror(errno));
    ok = false;
  }
  if (!ok) ::unlink(path.c_str());  // no picture, no file
  return ok;
}

std::optional<int> run_draw(const Draw& c, const Globals& g, const std::vector<std::pair<std::string, std::string>>& values) {
  io::Drawing base;
  base.view = parse_view(c.view);
  parse_frames(c.frames, base);
  base.aircraft = c.aircraft;
  const std::string ext = file_extension(c.output);
  if (!c.output.empty() && ext != "svg" && ext != "png")
    throw io::UsageError(fmt::format("--output: a FILE.svg or FILE.png, not \"{}\"", c.output));
  if (!g.fields.empty() || g.format != "auto" || !g.plot.empty() || !g.plot_x.empty() || !g.plot_output.empty() ||
      !g.chunk.empty() || !g.keep.empty())
    throw io::UsageError("draw makes pictures: leave out --fields, --format, --plot, --chunk and --keep");
  const bool numbered_files = c.output.find("{n}") != std::string::npos;
  if (!g.input.empty() && !numbered_files)
    throw io::UsageError("draw --input: one picture per row: put {n} in --output (--output state-{n}.svg)");
  for (const auto& [name, text] : values)
    if (io::is_sweep(text) && !numbered_files)
      throw io::UsageError(fmt::format(
          "draw: --{} {} is a sweep, one picture per value: put {{n}} in --output (--output state-{{n}}.svg)", name, text));
  if (!c.output.empty()) check_output_directory("--output", numbered(c.output, 1));
  std::string rsvg;
  if (ext == "png") {
    rsvg = find_in_path("rsvg-convert");
    if (rsvg.empty()) {
      std::fprintf(stderr, "aeroframe: draw --output FILE.png converts with rsvg-convert, which is not on the PATH: "
                           "install it (Debian: sudo apt-get install librsvg2-bin), or write FILE.svg\n");
      return 1;
    }
  }

  io::RunOptions opt = run_options(g);
  opt.format = io::OutputFormat::tsv;
  opt.sink.header = true;
  // the records at full precision (the geometry is the state's); every row
  // has one, so that a state's number is its row's (skip: not drawn)
  opt.sink.precision = opt.units.precision = 0;
  if (opt.on_error == io::OnError::skip) opt.on_error = io::OnError::record;
  // above 2, so that a closed standard output is not taken for it
  const int memfd = ::memfd_create("aeroframe-draw", MFD_CLOEXEC);
  const int fd = memfd < 0 ? -1 : ::fcntl(memfd, F_DUPFD_CLOEXEC, 3);
  if (memfd >= 0) ::close(memfd);
  if (fd < 0) throw Error(fmt::format("cannot make a buffer for the records: {}", std::strerror(errno)));
  struct Close {
    int fd;
    ~Close() { ::close(fd); }
  } closer{fd};
  opt.out_fd = fd;
  int status = io::run(c.planner(g), values, opt);
  const Records recs = read_records(fd);
  if (recs.rows.size() > 1 && !numbered_files)
    throw io::UsageError(fmt::format(
        "draw: the input has {} rows, one picture each: put {{n}} in --output (--output state-{{n}}.svg)", recs.rows.size()));
  Legend legend;
  legend.precision = g.precision;
  legend.heading360 = opt.units.heading360;
  legend.radians = opt.units.output_radians;
  legend.same_units = opt.units.input_radians == opt.units.output_radians;
  base.unit = legend.radians ? "rad" : "deg";
  const bool frames_asked = c.frames_option && c.frames_option->count() > 0;
  for (std::size_t k = 0; k < recs.rows.size(); ++k) {
    const auto d = drawing_of(recs, recs.rows[k], base, legend, frames_asked);
    if (!d) {  // a failed row has no picture: not an old one either
      if (!c.output.empty()) ::unlink(numbered(c.output, k + 1).c_str());
      continue;
    }
    if (!write_picture(io::svg(*d), numbered(c.output, k + 1), rsvg)) return 1;
  }
  return status;
}

}  // namespace

Command& add_draw(CLI::App& root, Globals&, Commands& all) {
  Draw& d = new_command<Draw>(root, all, "draw", "a picture of one flight state: the frames 0 b a (i) and every angle",
      R"(The inputs of angles (attitude and incidence, path and incidence, attitude and
chi gamma, attitude and velocities, or the attitude alone), completed by the
same conversions.  SVG on standard output, or --output FILE.svg|FILE.png
(PNG through rsvg-convert, Debian librsvg2-bin).  Several states (a sweep,
batch input): --output with {n}, the row's number from 1.
Examples:
  aeroframe draw --psi 30 --theta 12 --phi 25 --alpha 6 --beta 4 --output turn.svg
  aeroframe draw --psi 0 --theta 0 --phi 0 --alpha 0 --beta 10 --aircraft --output fin.png)");
  if (d.bare) return d;
  add_state_values(d);
  CLI::App* app = d.app;
  d.frames_option = app->add_option("--frames", d.frames, "the frames drawn, of 0 b a i (default 0,b,a)")->group("Output");
  app->add_option("--view", d.view, "AZIMUTH,ELEVATION of the eye in degrees (default 135,30: north to the upper right)")
      ->group("Output");
  app->add_flag("--aircraft", d.aircraft, "a simple aircraft along the body axes")->group("Output");
  app->add_option("--output", d.output, "FILE.svg or FILE.png (default: SVG on standard output); {n}: the row's number")
      ->group("Output");
  d.run_instead = [&d](const Globals& g, const std::vector<std::pair<std::string, std::string>>& values) {
    return run_draw(d, g, values);
  };
  d.planner = [](const Globals& g) {
    const double tol = g.tol;
    return with_attitude_forms([tol, policy = gimbal_policy(g)](const io::Known& k) { return state(k, tol, policy); }, g);
  };
  return d;
}

}  // namespace aeroframe::cli
