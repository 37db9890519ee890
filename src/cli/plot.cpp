// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "plot.hpp"

#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>

#include "aeroframe/io/buffer.hpp"
#include "aeroframe/io/names.hpp"
#include "aeroframe/io/sweep.hpp"
#include "programs.hpp"

namespace aeroframe::cli {

namespace {

// A gnuplot string: single quotes take everything literally but '' for '.
std::string gp_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    if (c == '\n') c = ' ';
    out += c;
  }
  return out + "'";
}

std::string unit_label(io::Unit u, bool radians) {
  switch (u) {
    case io::Unit::angle: return radians ? "rad" : "deg";
    case io::Unit::rate: return radians ? "rad/s" : "deg/s";
    default: return {};
  }
}

// The terminal: a file by its extension, or text sized to the terminal.
std::string terminal(const std::string& output, int out_fd) {
  if (!output.empty()) {
    const std::string ext = file_extension(output);
    if (ext == "svg") return "svg size 800,500 noenhanced font 'sans,12' background rgb 'white'";
    if (ext == "png") return "pngcairo size 800,500 noenhanced font 'sans,10'";
    throw io::UsageError(fmt::format("--plot-output: a FILE.svg or FILE.png, not \"{}\"", output));
  }
  int cols = 0, rows = 0;
  struct winsize ws {};
  if (::ioctl(out_fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
    cols = ws.ws_col;
    rows = ws.ws_row - 1;  // room for the prompt
  }
  if (const char* c = std::getenv("COLUMNS"); cols == 0 && c) cols = std::atoi(c);
  if (const char* l = std::getenv("LINES"); rows == 0 && l) rows = std::atoi(l) - 1;
  if (cols < 20 || cols > 1000) cols = 80;
  if (rows < 10 || rows > 1000) rows = 24;
  return fmt::format("dumb size {},{} noenhanced", cols, rows);
}

// gnuplot reading its script from a pipe; stdout and stderr are ours.
class Gnuplot {
 public:
  /// With `capture`, gnuplot's standard output comes back through
  /// copy_output() (to drop the form feed that starts a text plot).
  Gnuplot(const std::string& path, bool capture) {
    const Child c = spawn(path, {}, capture);
    pid_ = c.pid;
    fd_ = c.to;
    out_ = c.from;
  }
  /// Ends the script, then copies gnuplot's output to `to`, less a leading
  /// form feed.  Throws as io::Writer does.
  void copy_output(int to) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (out_ < 0) return;
    io::Writer w(to);
    char buf[65536];
    bool first = true;
    for (;;) {
      ssize_t n = ::read(out_, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      const char* p = buf;
      if (first && buf[0] == '\f') ++p, --n;
      first = false;
      w.put(std::string_view(p, static_cast<std::size_t>(n)));
    }
    w.flush();
  }
  ~Gnuplot() { finish(); }
  int fd() const { return fd_; }
  /// Writes script text; throws as io::Writer does.
  void put(const std::string& s) {
    io::Writer w(fd_);
    w.put(s);
    w.flush();
  }
  /// Closes the pipe and waits; gnuplot's exit status (-1: killed).
  int finish() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (out_ >= 0) ::close(out_);
    out_ = -1;
    if (pid_ <= 0) return status_;
    status_ = wait_for(pid_);
    pid_ = 0;
    return status_;
  }

 private:
  int pid_ = 0;
  int fd_ = -1, out_ = -1;
  int status_ = 0;
};

}  // namespace

int run_plot(const io::Planner& plan, const std::vector<std::pair<std::string, std::string>>& values,
             io::RunOptions opt, const Globals& g, const std::string& title) {
  std::vector<std::string> ys;
  for (const auto& y : split_list(g.plot)) ys.push_back(io::normalise_name(y));
  if (ys.empty()) throw io::UsageError("--plot: name the fields to draw, e.g. --plot cy_a,cx");
  if (!opt.fields.empty()) throw io::UsageError("--plot chooses the fields: leave out --fields");
  if (g.format != "auto") throw io::UsageError("--plot draws the records: leave out --format (--plot-output FILE.svg|FILE.png)");
  std::string x = io::normalise_name(g.plot_x);
  if (x.empty()) {
    std::vector<std::string> swept;
    for (const auto& [name, text] : values)
      if (io::is_sweep(text)) swept.push_back(name);
    if (swept.empty())
      throw io::UsageError("--plot needs an x axis: a swept input (--beta -20:20:0.5) or --plot-x NAME");
    if (swept.size() > 1)
      throw io::UsageError(fmt::format("--plot: {} are swept; say which is the x axis with --plot-x",
                                       fmt::join(swept, " and ")));
    x = swept[0];
  }
  const std::string term = terminal(g.plot_output, opt.out_fd);
  if (!g.plot_output.empty()) check_output_directory("--plot-output", g.plot_output);
  const std::string gnuplot = find_in_path("gnuplot");
  if (gnuplot.empty()) {
    std::fprintf(stderr, "aeroframe: --plot draws with gnuplot, which is not on the PATH: install it (Debian: "
                         "sudo apt-get install gnuplot-nox)\n");
    return 1;
  }

  const int out_fd = opt.out_fd;
  Gnuplot gp(gnuplot, g.plot_output.empty());
  opt.format = io::OutputFormat::tsv;
  opt.sink.header = false;
  opt.fields = {x};
  opt.fields.insert(opt.fields.end(), ys.begin(), ys.end());
  opt.out_fd = gp.fd();
  const bool radians = opt.units.output_radians;
  bool started = false;
  std::vector<std::string> keys;
  opt.on_fields = [&](const std::vector<std::pair<std::string, io::Unit>>& fields) {
    std::string script = "set terminal " + term + "\n";
    if (!g.plot_output.empty()) script += "set output " + gp_string(g.plot_output) + "\n";
    auto label = [&](const std::pair<std::string, io::Unit>& f) {
      const std::string u = unit_label(f.second, radians);
      return u.empty() ? f.first : f.first + " [" + u + "]";
    };
    std::string yunit = unit_label(fields[1].second, radians);
    for (std::size_t k = 1; k < fields.size(); ++k) {
      keys.push_back(label(fields[k]));
      if (unit_label(fields[k].second, radians) != yunit) yunit.clear();
    }
    script += "set datafile separator \"\\t\"\nset key outside top center horizontal\n";
    if (!g.plot_output.empty()) script += "set grid\n";  // in text, the grid's dots would hide the curves
    script += "set title " + gp_string(title) + "\n";
    script += "set xlabel " + gp_string(label(fields[0])) + "\n";
    if (!g.plot_output.empty() && !yunit.empty()) script += "set ylabel " + gp_string("[" + yunit + "]") + "\n";
    script += "$data << EOD\n";
    gp.put(script);
    started = true;
  };
  int status;
  try {
    status = io::run(plan, values, opt);
  } catch (const io::UsageError& e) {
    gp.finish();
    const std::string m = e.what();
    if (m.rfind("--fields: ", 0) == 0) throw io::UsageError("--plot: " + m.substr(10));  // the fields were ours
    throw;
  } catch (...) {
    gp.finish();
    throw;
  }
  if (started) {
    std::string plot = "EOD\nplot ";
    for (std::size_t k = 0; k < keys.size(); ++k)
      plot += fmt::format("{}$data using 1:{} with {} title {}", k ? ", " : "", k + 2,
                          g.plot_output.empty() ? "lines" : "linespoints pt 7 ps 0.4", gp_string(keys[k]));
    try {
      gp.put(plot + "\n");
    } catch (const io::BrokenPipe&) {  // gnuplot has gone: its exit status says why
    } catch (const Error& e) {
      std::fprintf(stderr, "aeroframe: writing to gnuplot: %s\n", e.what());
      status = 1;
    }
  }
  try {
    if (started) gp.copy_output(out_fd);
  } catch (const io::BrokenPipe&) {  // a closed pipe: the reader's choice
  } catch (const Error& e) {
    if (status == 0) std::fprintf(stderr, "aeroframe: cannot write the plot: %s\n", e.what());
    status = 1;
  }
  const int gs = gp.finish();
  // no plot, no file: a failed gnuplot, or rows that all failed, leave none behind
  if (struct stat st {}; !g.plot_output.empty() && ::stat(g.plot_output.c_str(), &st) == 0 && (gs != 0 || st.st_size == 0))
    ::unlink(g.plot_output.c_str());
  if (started && gs != 0) {
    std::fprintf(stderr, "aeroframe: gnuplot failed (%s)\n",
                 gs < 0 ? "killed" : fmt::format("exit status {}", gs).c_str());
    return 1;
  }
  return status;
}

}  // namespace aeroframe::cli
