// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "app.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <thread>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/version.hpp"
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

bool all_known(const std::vector<std::string>& names, const std::vector<std::string>& known) {
  for (const auto& n : names)
    if (!io::has(known, n)) return false;
  return true;
}

std::string needs(const std::vector<std::string>& names, const std::vector<std::string>& known) {
  std::vector<std::string> missing;
  for (const auto& n : names)
    if (!io::has(known, n)) missing.push_back(n);
  return fmt::format("--{}{}", fmt::join(names, " --"),
                     missing.empty() ? "" : fmt::format(" (missing {})", fmt::join(missing, ", ")));
}

namespace {
const std::array<std::string, 8> frame_angle_names = {"psi", "theta", "phi", "chi", "gamma", "mu", "alpha", "beta"};
}

FrameAngles FramePath::read(const double* in) const {
  FrameAngles fa;
  if (slot[0] >= 0) fa.attitude = Attitude{in[slot[0]], in[slot[1]], in[slot[2]]};
  if (slot[3] >= 0) fa.path = Path{in[slot[3]], in[slot[4]], in[slot[5]]};
  if (slot[6] >= 0) fa.alpha = in[slot[6]];
  if (slot[7] >= 0) fa.beta = in[slot[7]];
  return fa;
}

FramePath plan_frames(Frame to, Frame from, const std::vector<std::string>& known, const std::string& what) {
  FramePath fp;
  fp.to = to;
  fp.from = from;
  const auto ways = transfer_needs(to, from);
  bool any = ways.empty();
  std::vector<std::string> names;
  for (const auto& way : ways) {
    bool all = true;
    for (auto n : way) all = all && io::has(known, n);
    if (!all) continue;
    any = true;
    for (auto n : way)
      if (!io::has(names, n)) names.emplace_back(n);
  }
  if (!any) {
    std::string msg = what + " needs ";
    for (std::size_t w = 0; w < ways.size(); ++w) {
      std::vector<std::string> way(ways[w].begin(), ways[w].end());
      msg += (w ? "; or " : "") + needs(way, known);
    }
    throw io::MissingInputs(msg);
  }
  for (std::size_t k = 0; k < frame_angle_names.size(); ++k) {
    fp.slot[k] = -1;
    if (io::has(names, frame_angle_names[k])) {
      fp.slot[k] = static_cast<int>(fp.angles.size());
      fp.angles.push_back(frame_angle_names[k]);
    }
  }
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

io::Spec approximated(std::vector<io::Field> inputs, std::vector<io::Field> outputs, Kernel exact, Kernel approx,
                      Approximation mode) {
  io::Spec spec;
  spec.inputs = std::move(inputs);
  if (mode != Approximation::compare) {
    spec.outputs = std::move(outputs);
    spec.kernel = mode == Approximation::exact ? std::move(exact) : std::move(approx);
    return spec;
  }
  const std::size_t n = outputs.size();
  spec.outputs = outputs;
  for (const auto& f : outputs) {
    io::Field a = f;
    a.name += "_approx";
    spec.outputs.push_back(a);
  }
  std::vector<bool> angular(n);
  for (std::size_t k = 0; k < n; ++k) {
    io::Field d = outputs[k];
    d.name += "_diff";
    angular[k] = d.unit == io::Unit::angle;
    d.wrap = io::Wrap::none;
    spec.outputs.push_back(d);
  }
  spec.kernel = [=](const double* in, double* out) {
    exact(in, out);
    approx(in, out + n);
    for (std::size_t k = 0; k < n; ++k) {
      const double d = out[n + k] - out[k];
      out[2 * n + k] = angular[k] ? wrap180(d) : d;
    }
  };
  return spec;
}

Command& new_command(CLI::App& root, std::vector<Command*>& all, const std::string& name,
                     const std::string& description) {
  static std::vector<std::unique_ptr<Command>> storage;  // the program's lifetime
  storage.push_back(std::make_unique<Command>());
  Command& c = *storage.back();
  c.app = root.add_subcommand(name, description);
  all.push_back(&c);
  return c;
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

}  // namespace

int run(int argc, const char* const* argv) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed pipe is seen as EPIPE and ends the run quietly
  Globals g;
  CLI::App root{"aeroframe: flight-mechanics reference frames, transfer matrices and angle sets.\n"
                "All angles in degrees unless --units rad; matrices are passive (T_b0 takes earth\n"
                "coordinates to body coordinates).  See man aeroframe.",
                "aeroframe"};
  root.set_version_flag("--version", std::string("aeroframe ") + version);
  root.require_subcommand(1);
  root.footer(
      "Example:\n  aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2\n"
      "'aeroframe COMMAND --help' for a command's inputs; man aeroframe for everything.");
  const std::string out_g = "Output", batch_g = "Batch", conv_g = "Conventions";
  root.add_option("-f,--format", g.format, "table|csv|tsv|json|ndjson, latex for matrix --symbolic (default: table, or the input's family)")
      ->check(CLI::IsMember({"auto", "table", "csv", "tsv", "json", "ndjson", "latex"}))
      ->group(out_g);
  root.add_option("--precision", g.precision, "significant digits (default: shortest round-trip)")
      ->check(CLI::Range(1, 17))
      ->group(out_g);
  root.add_option("--fields", g.fields, "select and order output fields: a,b,c")->group(out_g);
  root.add_flag("--no-header", g.no_header, "no header row in CSV/TSV output")->group(out_g);
  root.add_option("--heading", g.heading, "180: psi, chi in (-180,180]; 360: in [0,360)")
      ->check(CLI::IsMember({"180", "360"}))
      ->group(out_g);
  root.add_option("--plot", g.plot, "draw FIELDS against the swept input with gnuplot: cy_a,cx")->group(out_g);
  root.add_option("--plot-x", g.plot_x, "the x axis of --plot (default: the one swept input)")->group(out_g);
  root.add_option("--plot-output", g.plot_output, "--plot to FILE.svg or FILE.png (default: text on stdout)")
      ->group(out_g);
  root.add_option("-i,--input", g.input, "read rows from FILE (- for standard input)")->group(batch_g);
  root.add_option("--input-format", g.input_format, "auto|csv|tsv|ws|ndjson|json")
      ->check(CLI::IsMember({"auto", "csv", "tsv", "ws", "ndjson", "json"}))
      ->group(batch_g);
  root.add_option("--columns", g.columns, "names of the columns of a headerless input: a,b,c")->group(batch_g);
  root.add_option("--threads", g.threads, "1: one thread; 2: parse batch input in a second thread, computing shared (default: 2 on 2+ cores)")
      ->check(CLI::Range(1, 2))
      ->group(batch_g);
  root.add_option("--line-offset", g.line_offset, "add N to the line numbers of messages (a chunk's place in its file)")
      ->group(batch_g);
  root.add_option("--on-error", g.on_error, "record|skip|abort: what a bad row does (default record)")
      ->check(CLI::IsMember({"record", "skip", "abort"}))
      ->group(batch_g);
  root.add_option("--units", g.units, "deg|rad for every angle and angular rate, in and out (default deg)")
      ->check(CLI::IsMember({"deg", "rad"}))
      ->group(conv_g);
  root.add_option("--tol", g.tol, "tolerance of checks: rotation matrices, gimbal lock, consistency (default 1e-9)")
      ->check(CLI::PositiveNumber)
      ->group(conv_g);
  root.add_option("--gimbal", g.gimbal, "zero-last|zero-first: the free angle at gimbal lock (default zero-last)")
      ->check(CLI::IsMember({"zero-last", "zero-first"}))
      ->group(conv_g);

  std::vector<Command*> commands;
  add_matrix(root, g, commands);
  add_angles(root, g, commands);
  add_rates(root, g, commands);
  add_resolve(root, g, commands);
  add_fin(root, g, commands);
  for (auto& c : commands) {
    c->app->fallthrough();
    finish_help(*c->app);
  }
  std::string shell;
  CLI::App* completion = root.add_subcommand("completion", "print a completion script: bash, zsh or fish");
  completion->add_option("shell", shell, "bash|zsh|fish")->required()->check(CLI::IsMember({"bash", "zsh", "fish"}));
  completion->footer("Example:\n  aeroframe completion bash > ~/.local/share/bash-completion/completions/aeroframe");

  std::vector<std::string> args(argv + 1, argv + argc);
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
  try {
    args = rearrange(root, args);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    root.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return root.exit(e);  // --help, --version
    std::fprintf(stderr, "aeroframe: %s\nRun 'aeroframe --help' or 'aeroframe COMMAND --help' for more.\n", e.what());
    return 2;
  }

  if (completion->parsed()) {
    std::fputs(completion_script(root, shell).c_str(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 1;
  }
  for (auto& c : commands) {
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
      if (c->run_instead)
        if (const auto status = c->run_instead(g, values)) return *status;
      if (g.format == "latex") throw io::UsageError("-f latex is for matrix --symbolic");
      if (c->extra_values) {
        auto extra = c->extra_values();
        values.insert(values.begin(), extra.begin(), extra.end());
      }
      io::RunOptions opt;
      opt.format = g.format == "auto" ? io::OutputFormat::automatic : io::parse_output_format(g.format);
      opt.sink.precision = g.precision;
      opt.sink.header = !g.no_header;
      opt.fields = split_list(g.fields);
      opt.on_error = g.on_error == "skip" ? io::OnError::skip : g.on_error == "abort" ? io::OnError::abort
                                                                                    : io::OnError::record;
      opt.radians = g.units == "rad";
      opt.heading360 = g.heading == "360";
      opt.input = g.input;
      opt.input_format = io::parse_input_format(g.input_format);
      for (const auto& col : split_list(g.columns)) opt.columns.push_back(io::normalise_name(col));
      opt.stdin_is_terminal = ::isatty(0) != 0;
      opt.line_offset = g.line_offset;
      opt.threads = g.threads > 0 ? g.threads : std::thread::hardware_concurrency() >= 2 ? 2 : 1;
      if (!g.plot.empty() || !g.plot_x.empty() || !g.plot_output.empty()) {
        if (g.plot.empty()) throw io::UsageError("--plot-x and --plot-output go with --plot FIELDS");
        return run_plot(c->planner(g), values, opt, g, "aeroframe " + command_line);
      }
      return io::run(c->planner(g), values, opt);
    } catch (const io::UsageError& e) {
      std::fprintf(stderr, "aeroframe: %s\n", e.what());
      return 2;
    } catch (const Error& e) {
      std::fprintf(stderr, "aeroframe: %s\n", e.what());
      return 2;
    }
  }
  return 2;
}

}  // namespace aeroframe::cli
