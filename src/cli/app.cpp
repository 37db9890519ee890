// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "app.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <sstream>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/io/json_object.hpp"
#include "aeroframe/io/names.hpp"
#include "aeroframe/io/pipeline.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/version.hpp"
#include "number_option.hpp"
#include "plot.hpp"

namespace aeroframe::cli {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

CLI::Option* add_value(Command& cmd, const std::string& option, const std::string& help) {
  std::string name = option;
  for (char& c : name)
    if (c == '-') c = '_';
  CLI::Option* o = cmd.app->add_option("--" + option, cmd.storage[name], help)->group("Inputs");
  o->type_name("X|A:B:S");
  cmd.value_names[o] = name;
  return o;
}

GimbalPolicy gimbal_policy(const Globals& g) {
  return g.gimbal == "zero-first" ? GimbalPolicy::zero_first : GimbalPolicy::zero_last;
}

CLI::Option* add_vector(Command& cmd, const std::string& option, std::vector<std::string> names,
                        const std::string& help) {
  cmd.vectors.push_back({option, std::move(names), {}});
  Command::Vector& v = cmd.vectors.back();
  CLI::Option* o = cmd.app->add_option("--" + option, v.text, help)->group("Inputs");
  o->type_name(fmt::format("\"{}\"", fmt::join(v.names, ",")));
  return o;
}

io::Field angle_in(const std::string& name) {
  if (name == "theta" || name == "gamma" || name == "beta") return io::limited_angle(name, 90);
  return io::angle(name);
}

io::Field angle_out(const std::string& name) {
  if (name == "psi" || name == "chi") return io::angle(name, io::Wrap::heading);
  if (name == "phi" || name == "mu" || name == "alpha") return io::angle(name, io::Wrap::pm180);
  return io::angle(name);
}

std::vector<std::string> frame_choices() {
  std::vector<std::string> v;
  for (const auto& f : frame_names) v.emplace_back(f.name);
  return v;
}

void FramePath::declare(io::Spec& spec) {
  for (std::size_t k = 0; k < frame_angle_names.size(); ++k)
    if (io::has(angles, std::string(frame_angle_names[k]))) in_[k] = spec.input(angle_in(std::string(frame_angle_names[k])));
}

FrameAngles FramePath::read(io::RowRef r) const {
  FrameAngles fa;
  if (in_[0] && r.T_b0()) {
    fa.T_b0 = *r.T_b0();  // the attitude as the row gave it, not its rounded angles
  } else if (in_[0]) {
    fa.attitude = Attitude{r[*in_[0]], r[*in_[1]], r[*in_[2]]};
  }
  if (in_[3]) fa.path = Path{r[*in_[3]], r[*in_[4]], r[*in_[5]]};
  if (in_[6]) fa.alpha = r[*in_[6]];
  if (in_[7]) fa.beta = r[*in_[7]];
  return fa;
}

FramePath plan_frames(Frame to, Frame from, const io::Known& known, const std::string& what) {
  FramePath fp;
  fp.to = to;
  fp.from = from;
  const auto ways = transfer_needs(to, from);
  std::vector<std::vector<std::string>> names;
  bool any = ways.empty();
  std::vector<std::string> taken;
  for (const auto& way : ways) {
    std::vector<std::string> w(way.begin(), way.end());
    names.push_back(w);
    if (!io::all_known(w, known)) continue;
    any = true;
    for (const auto& n : w)
      if (!io::has(taken, n)) taken.push_back(n);
  }
  if (!any) io::throw_missing(what, names, known);
  for (auto n : frame_angle_names)
    if (io::has(taken, std::string(n))) fp.angles.emplace_back(n);
  return fp;
}

MatrixSubject matrix_subject(const std::string& what) {
  MatrixSubject s;
  if (what.empty()) return s;
  if (const auto slash = what.find('/'); slash != std::string::npos) {
    s.kind = MatrixSubject::Kind::pair;
    s.to = what.substr(0, slash);
    s.from = what.substr(slash + 1);
  } else if (what.size() == 1 && what.find_first_of("xyzXYZ") == 0) {
    s.kind = MatrixSubject::Kind::axis;
    s.axis = static_cast<Axis>(std::tolower(static_cast<unsigned char>(what[0])) - 'x');
  } else {
    s.kind = MatrixSubject::Kind::sequence;
  }
  return s;
}

Approximation approximation(bool approx, bool compare) {
  if (approx && compare) throw io::UsageError("--approx and --compare exclude each other");
  return approx ? Approximation::approx : compare ? Approximation::compare : Approximation::exact;
}

io::Spec approximated(io::Spec spec, io::Kernel exact, io::Kernel approx, Approximation mode) {
  if (mode != Approximation::compare) {
    spec.kernel = mode == Approximation::exact ? std::move(exact) : std::move(approx);
    return spec;
  }
  const std::vector<io::Field> outputs = spec.outputs();
  const std::size_t n = outputs.size();
  for (const auto& f : outputs) {
    io::Field a = f;
    a.name += "_approx";
    a.optional = true;  // empty where the small-angle form is undefined
    spec.output(a);
  }
  std::vector<bool> angular(n);
  for (std::size_t k = 0; k < n; ++k) {
    io::Field d = outputs[k];
    d.name += "_diff";
    angular[k] = d.unit == io::Unit::angle;
    d.wrap = io::Wrap::none;
    d.optional = true;
    spec.output(d);
  }
  // the approximate kernel writes the same handles, n places further on
  // where the small-angle form is undefined the exact values stay and the
  // approximate ones and their differences are left empty (said once)
  spec.kernel = [=](io::RowRef r) {
    exact(r);
    double* out = r.outputs();
    try {
      approx(r.shifted(n));
    } catch (const Error&) {
      for (std::size_t k = n; k < 3 * n; ++k) out[k] = std::nan("");
      r.note("the small-angle form is undefined here (and maybe on later rows): _approx and _diff left empty");
      return;
    }
    // the difference of two angles on the circle, in the unit they are in
    const bool radians = r.units().out == AngleUnit::radians;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = out[n + k] - out[k];
      out[2 * n + k] = !angular[k] ? d : radians ? std::remainder(d, 2 * std::numbers::pi) + 0.0 : wrap180(d);
    }
  };
  return spec;
}

void finish_help(CLI::App& app) {
  const std::string common =
      "Common options (aeroframe --help): output -f/--format --fields --precision --no-header --heading;\n"
      "batch --input --input-format --columns --on-error; conventions --units --tol --gimbal.\n"
      "Any numeric option takes START:STOP:STEP for a sweep.";
  app.footer(app.get_footer().empty() ? common : app.get_footer() + "\n" + common);
}

namespace {

// A positional value may be negative: `matrix x -30`.  CLI11 would read
// "-30" as an option name, so the command line is rearranged first: the
// options (with their values) stay, and the positionals move behind "--".
std::vector<std::string> rearrange(CLI::App& root, const std::vector<std::string>& args) {
  auto looks_negative = [](const std::string& t) {
    return t.size() >= 2 && t[0] == '-' && (std::isdigit(static_cast<unsigned char>(t[1])) || t[1] == '.');
  };
  std::vector<std::string> out, positional;
  CLI::App* sub = nullptr;
  auto takes_value = [&](const std::string& name) {
    const CLI::Option* o = sub ? sub->get_option_no_throw(name) : nullptr;
    if (!o) o = root.get_option_no_throw(name);
    return o && o->get_items_expected_max() > 0;
  };
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& t = args[k];
    if (t == "--") {
      positional.insert(positional.end(), args.begin() + static_cast<long>(k) + 1, args.end());
      break;
    }
    if (t.size() > 1 && t[0] == '-' && !looks_negative(t)) {
      out.push_back(t);
      const bool long_opt = t.rfind("--", 0) == 0;
      if (t.find('=') == std::string::npos && (long_opt || t.size() == 2) && takes_value(t)) {
        if (k + 1 == args.size()) throw CLI::ArgumentMismatch(t + " needs a value");
        out.push_back(args[++k]);
      }
      continue;
    }
    if (!sub) {
      CLI::App* s = nullptr;
      for (CLI::App* c : root.get_subcommands({}))
        if (c->check_name(t)) s = c;
      if (s) {
        sub = s;
        out.push_back(t);
        continue;
      }
    }
    positional.push_back(t);
  }
  if (!positional.empty()) {
    out.push_back("--");
    out.insert(out.end(), positional.begin(), positional.end());
  }
  return out;
}


// The directory of the running executable ("" when unknown).
std::string executable_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.rfind('/'));
}

// --map-file: a path, or the bare name of a shipped map, looked up in the
// data directory next to the executable (PREFIX/share/aeroframe/maps for
// PREFIX/bin/aeroframe, so an install under any prefix works), then in the
// build tree's copy (build/share/aeroframe/maps for build/aeroframe).
io::ColumnMap load_map_file(const std::string& spec) {
  std::vector<std::string> tried;
  if (spec.find('/') == std::string::npos && spec.find('.') == std::string::npos) {
    const std::string dir = executable_dir();
    for (const std::string& d : {dir + "/../share/aeroframe/maps", dir + "/share/aeroframe/maps"})
      tried.push_back(d + "/" + spec + ".map");
  } else {
    tried.push_back(spec);
  }
  for (const auto& path : tried) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) continue;
    std::string text;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
    return io::parse_map_file(text, spec);
  }
  if (tried.size() > 1)
    throw io::UsageError(fmt::format("--map-file {}: no such map (a shipped one: nesc, nesc-si; or a path to a file)", spec));
  throw io::UsageError(fmt::format("--map-file {}: {}", spec, std::strerror(errno)));
}

// How a library error reads in a row's message: with the option that sets
// the parameter it is about.
std::string describe_error(const Error& e) {
  switch (e.parameter()) {
    case Error::Parameter::tolerance: return std::string(e.what()) + " (--tol)";
    case Error::Parameter::via: return std::string(e.what()) + " (--via)";
    default: return e.what();
  }
}

}  // namespace

// Text for standard output (help, version, completion scripts), with the
// data path's message when it cannot be written (a full disk, a closed
// stdout); a closed pipe ends quietly, as it does for data.
bool write_stdout(const std::string& text) {
  try {
    io::write_all(1, text);
  } catch (const io::BrokenPipe&) {
  } catch (const io::WriteError& e) {
    std::fprintf(stderr, "aeroframe: %s\n", e.what());
    return false;
  }
  return true;
}

// The engine's options from the global ones.
io::RunOptions run_options(const Globals& g) {
  io::RunOptions opt;
  opt.format = g.format == "auto" ? io::OutputFormat::automatic : io::parse_output_format(g.format);
  opt.sink.precision = g.precision;
  opt.sink.header = !g.no_header;
  opt.fields = split_list(g.fields);
  opt.on_error = g.on_error == "skip" ? io::OnError::skip : g.on_error == "abort" ? io::OnError::abort : io::OnError::record;
  const bool rad = g.units == "rad";
  opt.units.input_radians = g.input_units.empty() ? rad : g.input_units == "rad";
  opt.units.output_radians = g.output_units.empty() ? rad : g.output_units == "rad";
  opt.units.heading360 = g.heading == "360";
  opt.units.precision = g.precision;
  opt.describe_error = describe_error;
  opt.input = g.input;
  opt.input_format = io::parse_input_format(g.input_format);
  for (const auto& col : split_list(g.columns)) opt.columns.push_back(io::normalise_name(col));
  if (!g.map_file.empty()) {
    const io::ColumnMap m = load_map_file(g.map_file);
    opt.map = m.entries;
    if (m.input_radians && g.input_units.empty()) opt.units.input_radians = *m.input_radians;
  }
  for (const auto& text : g.map) {
    const auto entries = io::parse_map_option(text);
    opt.map.insert(opt.map.end(), entries.begin(), entries.end());
  }
  if (!g.keep.empty()) {
    // a kept column may hold a blank: split at commas only
    std::string cur;
    for (char ch : g.keep + ",") {
      if (ch != ',') {
        cur += ch;
        continue;
      }
      if (!cur.empty()) opt.keep.push_back(cur);
      cur.clear();
    }
  }
  opt.stdin_is_terminal = ::isatty(0) != 0;
  opt.line_offset = g.line_offset;
  if (!g.chunk.empty()) {
    const auto [k, n] = parse_chunk(g.chunk);
    opt.chunk_index = k;
    opt.chunk_parts = n;
  }
  opt.threads = g.threads > 0 ? g.threads : io::available_cores();
  return opt;
}

namespace {


// CLI11's wording, in ours: the words it did not expect in the order given
// (it sees the arguments reversed), and what to do.
std::string parse_message(const CLI::ParseError& e) {
  const std::string m = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const auto colon = m.find(": ");
    std::vector<std::string> words = split_list(colon == std::string::npos ? m : m.substr(colon + 2));
    std::reverse(words.begin(), words.end());
    return fmt::format("unknown option or extra argument{}: {} (the command's --help lists its options)",
                       words.size() > 1 ? "s" : "", fmt::join(words, " "));
  }
  // "--beta: At Most 1 required but received 2": an option given twice
  const std::string_view twice = ": At Most 1 required but received ";
  if (const auto at = m.find(twice); at != std::string::npos)
    return fmt::format("{} is given {} times: give it once", m.substr(0, at), m.substr(at + twice.size()));
  return m;
}

// Where the command word is: the first word that is neither a global option
// nor the value of one.
struct CommandWord {
  enum class Kind {
    word,             ///< args[at] is the command word
    help_or_version,  ///< --help, -h or --version came first (CLI11 answers it)
    unknown_option,   ///< args[at] is an option that is not a global one
    none              ///< no word before the end or "--"
  } kind = Kind::none;
  std::size_t at = 0;
};

CommandWord find_command_word(const CLI::App& root, const std::vector<std::string>& args) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& t = args[k];
    if (t == "--") break;
    if (t.size() > 1 && t[0] == '-') {
      if (t == "--help" || t == "-h" || t == "--version") return {CommandWord::Kind::help_or_version, k};
      const CLI::Option* o = root.get_option_no_throw(t.substr(0, t.find('=')));
      if (!o) return {CommandWord::Kind::unknown_option, k};
      if (t.find('=') == std::string::npos && o->get_items_expected_max() > 0) ++k;  // its value
      continue;
    }
    return {CommandWord::Kind::word, k};
  }
  return {};
}

// The command whose options are to be built (see Commands): the command
// word, or the word after "help"; none when there is no command word.
std::string command_to_build(const CommandWord& w, const std::vector<std::string>& args) {
  if (w.kind != CommandWord::Kind::word) return {};
  return args[w.at] == "help" && w.at + 1 < args.size() ? args[w.at + 1] : args[w.at];
}

// The command word: none, "help [COMMAND]", or a misspelt one are answered
// here, before CLI11 (which says "A subcommand is required" for all of them).
// An exit status, or nothing to go on.
std::optional<int> command_word_problem(CLI::App& root, const std::vector<std::string>& args, const CommandWord& w) {
  std::vector<std::string> names;
  for (const CLI::App* c : root.get_subcommands({})) names.push_back(c->get_name());
  auto say = [](const std::string& msg) {
    std::fprintf(stderr, "aeroframe: %s\n", msg.c_str());
    return 2;
  };
  switch (w.kind) {
    case CommandWord::Kind::help_or_version: return std::nullopt;
    case CommandWord::Kind::unknown_option:
      return say(fmt::format("unknown option {} before the command (aeroframe --help lists the options; a "
                             "command's own options go after it)",
                             args[w.at].substr(0, args[w.at].find('='))));
    case CommandWord::Kind::none:
      return say(fmt::format("a command is needed: one of {} (aeroframe --help, or aeroframe help COMMAND)",
                             fmt::join(names, ", ")));
    case CommandWord::Kind::word: break;
  }
  const std::string& t = args[w.at];
  if (std::find(names.begin(), names.end(), t) != names.end()) return std::nullopt;
  if (t == "help") {  // aeroframe help [COMMAND]
    const std::string which = w.at + 1 < args.size() ? args[w.at + 1] : "";
    if (which.empty()) return write_stdout(root.help()) ? 0 : 1;
    for (CLI::App* c : root.get_subcommands({}))
      if (c->get_name() == which) return write_stdout(c->help(root.get_name())) ? 0 : 1;
    return say(fmt::format("unknown command \"{}\" (one of {})", which, fmt::join(names, ", ")));
  }
  std::string best;
  std::size_t best_d = 3;
  for (const auto& n : names)
    if (const std::size_t d = io::edit_distance(t, n); d < best_d || (n.rfind(t, 0) == 0 && !t.empty())) {
      best_d = std::min(d, best_d);
      best = n;
    }
  return say(best.empty() ? fmt::format("unknown command \"{}\" (one of {}; aeroframe help COMMAND)", t,
                                        fmt::join(names, ", "))
                          : fmt::format("unknown command \"{}\"; did you mean \"{}\"?", t, best));
}

}  // namespace

int run(int argc, const char* const* argv) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed pipe is seen as EPIPE and ends the run quietly
  Globals g;
  CLI::App root{"aeroframe: flight-mechanics reference frames, transfer matrices and angle sets.\n"
                "All angles in degrees unless --units rad; matrices are passive (T_b0 takes earth\n"
                "coordinates to body coordinates).  See man aeroframe.",
                "aeroframe"};
  root.set_version_flag("--version", std::function<std::string()>([] {  // the kernel asked only for --version
    return fmt::format("aeroframe {} (JSON input: simdjson's {} kernel)", version, io::json_simd_kernel());
  }));
  root.require_subcommand(1);
  root.footer(
      "Example:\n  aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2\n"
      "'aeroframe COMMAND --help' for a command's inputs; man aeroframe for everything.");
  const std::string out_g = "Output", batch_g = "Batch", conv_g = "Conventions";
  root.add_option("-f,--format", g.format, "table|csv|tsv|json|ndjson, latex for matrix --symbolic (default: table, or the input's family)")
      ->transform(CLI::IsMember({"auto", "table", "csv", "tsv", "json", "ndjson", "latex"}, CLI::ignore_case))
      ->group(out_g);
  root.add_option("--precision", g.precision, "significant digits (default: shortest round-trip)")
      ->transform(number_in(precision_range))
      ->group(out_g);
  root.add_option("--fields", g.fields, "select and order output fields: a,b,c")->group(out_g);
  root.add_flag("--no-header", g.no_header, "no header row in CSV/TSV output")->group(out_g);
  root.add_option("--heading", g.heading, "180: psi, chi in (-180,180]; 360: in [0,360)")
      ->transform(CLI::IsMember({"180", "360"}, CLI::ignore_case))
      ->group(out_g);
  root.add_option("--plot", g.plot, "draw FIELDS against the swept input with gnuplot: cy_a,cx")->group(out_g);
  root.add_option("--plot-x", g.plot_x, "the x axis of --plot (default: the one swept input)")->group(out_g);
  root.add_option("--plot-output", g.plot_output, "--plot to FILE.svg or FILE.png (default: text on stdout)")
      ->group(out_g);
  root.add_option("-i,--input", g.input, "read rows from FILE (- for standard input)")->group(batch_g);
  root.add_option("--input-format", g.input_format, "auto|csv|tsv|ws|ndjson|json")
      ->transform(CLI::IsMember({"auto", "csv", "tsv", "ws", "ndjson", "json"}, CLI::ignore_case))
      ->group(batch_g);
  root.add_option("--columns", g.columns, "names of the columns of a headerless input: a,b,c")->group(batch_g);
  root.add_option("--map", g.map, "take input NAME from COLUMN: NAME=COLUMN (a header name as written, a JSON key, or #N); repeatable")
      ->group(batch_g);
  root.add_option("--map-file", g.map_file, "NAME = COLUMN lines from FILE, or a shipped map by name (nesc, nesc-si)")->group(batch_g);
  root.add_option("--keep", g.keep, "copy input columns to the output as they are: COLUMNS (first), or all (the row, then the results)")
      ->group(batch_g);
  root.add_option("--threads", g.threads, "threads for batch input and sweeps (default: the cores available)")
      ->transform(number_in(threads_range))
      ->group(batch_g);
  root.add_option("--chunk", g.chunk, "K/N: only the K-th of N parts of --input FILE (0 <= K < N), cut at record starts; "
                  "the N outputs concatenated are one run's")
      ->group(batch_g);
  root.add_option("--line-offset", g.line_offset, "add N to the line numbers of messages (a chunk's place in its file)")
      ->transform(number_in(line_offset_range))
      ->group(batch_g);
  root.add_option("--on-error", g.on_error, "record|skip|abort: what a bad row does (default record)")
      ->transform(CLI::IsMember({"record", "skip", "abort"}, CLI::ignore_case))
      ->group(batch_g);
  root.add_option("--units", g.units, "deg|rad for every angle and angular rate, in and out (default deg)")
      ->transform(CLI::IsMember({"deg", "rad"}, CLI::ignore_case))
      ->group(conv_g);
  root.add_option("--input-units", g.input_units, "deg|rad for the angles and rates read (default --units)")
      ->transform(CLI::IsMember({"deg", "rad"}, CLI::ignore_case))
      ->group(conv_g);
  root.add_option("--output-units", g.output_units, "deg|rad for the angles and rates written (default --units)")
      ->transform(CLI::IsMember({"deg", "rad"}, CLI::ignore_case))
      ->group(conv_g);
  root.add_flag("--normalize", g.normalize, "accept any non-zero quaternion and make it unit (default: within --tol of unit norm)")
      ->group(conv_g);
  root.add_option("--tol", g.tol, "tolerance of checks: rotation matrices, gimbal lock, consistency (default 1e-9)")
      ->transform(number_in(tol_range))
      ->group(conv_g);
  root.add_option("--gimbal", g.gimbal, "zero-last|zero-first: the free angle at gimbal lock (default zero-last)")
      ->transform(CLI::IsMember({"zero-last", "zero-first"}, CLI::ignore_case))
      ->group(conv_g);

  std::vector<std::string> args(argv + 1, argv + argc);
  const CommandWord word = find_command_word(root, args);  // after the global options: they tell which words are values
  Commands commands;
  commands.built = command_to_build(word, args);
  add_matrix(root, g, commands);
  add_angles(root, g, commands);
  add_rates(root, g, commands);
  add_resolve(root, g, commands);
  add_fin(root, g, commands);
  add_draw(root, g, commands);
  for (auto& c : commands.list) {
    c->app->fallthrough();
    finish_help(*c->app);
  }
  std::string shell;
  CLI::App* completion = root.add_subcommand("completion", "print a completion script: bash, zsh or fish");
  completion->add_option("shell", shell, "bash|zsh|fish")->required()->transform(CLI::IsMember({"bash", "zsh", "fish"}, CLI::ignore_case));
  completion->footer("Example:\n  aeroframe completion bash > ~/.local/share/bash-completion/completions/aeroframe");

  std::string command_line;  // the title of a plot: what made it, without the --plot options
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--plot" || a == "--plot-x" || a == "--plot-output") {
      ++k;
      continue;
    }
    if (a.rfind("--plot", 0) == 0 && a.find('=') != std::string::npos) continue;
    command_line += (command_line.empty() ? "" : " ") + a;
  }
  if (const auto early = command_word_problem(root, args, word)) return *early;
  try {
    args = rearrange(root, args);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    root.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version: written as data is, a failing stdout is an error
      std::ostringstream out, err;
      const int status = root.exit(e, out, err);
      return write_stdout(out.str()) ? status : 1;
    }
    std::fprintf(stderr, "aeroframe: %s\nRun 'aeroframe --help' or 'aeroframe COMMAND --help' for more.\n",
                 parse_message(e).c_str());
    return 2;
  }

  if (completion->parsed()) {
    return write_stdout(completion_script(root, shell)) ? 0 : 1;
  }
  for (auto& c : commands.list) {
    if (!c->app->parsed()) continue;
    try {
      std::vector<std::pair<std::string, std::string>> values;
      for (const auto& v : c->vectors) {
        if (v.text.empty()) continue;
        const auto parts = split_list(v.text);
        if (parts.size() != v.names.size())
          throw io::UsageError(fmt::format("--{} takes {} numbers ({}), got {}", v.option, v.names.size(),
                                           fmt::join(v.names, " "), parts.size()));
        for (std::size_t k = 0; k < parts.size(); ++k) values.emplace_back(v.names[k], parts[k]);
      }
      for (const CLI::Option* o : c->app->parse_order()) {
        const auto it = c->value_names.find(o);
        if (it != c->value_names.end()) values.emplace_back(it->second, c->storage[it->second]);
      }
      if (root.get_option("--input")->count() > 0 && g.input.empty())
        throw io::UsageError("--input takes a file name, or - for standard input, not \"\"");
      if (c->run_instead)
        if (const auto status = c->run_instead(g, values)) return *status;
      if (g.format == "latex") throw io::UsageError("-f latex is for matrix --symbolic");
      if (c->extra_values) {
        auto extra = c->extra_values();
        values.insert(values.begin(), extra.begin(), extra.end());
      }
      io::RunOptions opt = run_options(g);
      if (!g.plot.empty() || !g.plot_x.empty() || !g.plot_output.empty()) {
        if (g.plot.empty()) throw io::UsageError("--plot-x and --plot-output go with --plot FIELDS");
        if (!g.chunk.empty()) throw io::UsageError("--chunk and --plot: the plots of the parts do not make the plot of the file");
        return run_plot(c->planner(g), values, opt, g, "aeroframe " + command_line);
      }
      return io::run(c->planner(g), values, opt);
    } catch (const Error& e) {  // a usage error, or a bad choice the library found: before any row
      std::fprintf(stderr, "aeroframe: %s\n", describe_error(e).c_str());
      return 2;
    }
  }
  return 2;
}

}  // namespace aeroframe::cli
