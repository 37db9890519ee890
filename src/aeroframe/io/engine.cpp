// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/engine.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>

#include "aeroframe/degrees.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/io/sweep.hpp"

namespace aeroframe::io {

Field angle(std::string name, Wrap wrap) { return Field{std::move(name), Unit::angle, wrap, 0, {}}; }
Field limited_angle(std::string name, double limit) {
  return Field{std::move(name), Unit::angle, Wrap::none, limit, {}};
}
Field rate(std::string name) { return Field{std::move(name), Unit::rate, Wrap::none, 0, {}}; }
Field plain(std::string name) { return Field{std::move(name), Unit::plain, Wrap::none, 0, {}}; }
Field flag(std::string name, std::string warning) {
  return Field{std::move(name), Unit::flag, Wrap::none, 0, std::move(warning)};
}

bool has(const std::vector<std::string>& known, std::string_view name) {
  return std::find(known.begin(), known.end(), name) != known.end();
}

void require_known_subset(const std::vector<std::string>& known, const std::vector<std::string>& allowed,
                          std::string_view what) {
  for (const auto& k : known)
    if (!has(allowed, k))
      throw UsageError(fmt::format("{} does not use {} (it takes {})", what, k, fmt::join(allowed, ", ")));
}

namespace {

void diag(int fd, const std::string& msg) {
  const std::string line = "aeroframe: " + msg + "\n";
  const ssize_t w = ::write(fd, line.data(), line.size());
  (void)w;  // nowhere left to report a failing stderr
}

// Closes the file descriptor it opened, if any.
struct InputFile {
  int fd = -1;
  bool owned = false;
  ~InputFile() {
    if (owned) ::close(fd);
  }
};

// The planner's spec, checked: every input it needs must be known.
Spec plan_checked(const Planner& plan, const std::vector<std::string>& known) {
  Spec spec = plan(known);
  std::vector<std::string> missing;
  for (const auto& f : spec.inputs)
    if (!has(known, f.name)) missing.push_back(f.name);
  if (!missing.empty()) throw MissingInputs(fmt::format("missing input {}", fmt::join(missing, ", ")));
  return spec;
}

// Turns input rows into finished records: binds columns and constants to
// the spec's inputs, converts units, checks ranges, runs the kernel, checks
// and wraps the outputs.  Its row is the record, inputs then outputs; a
// failed row has its error set and its outputs absent.  A RowStage, so that
// read_ahead can run it in either thread (each with its own copy).
class ComputeStage final : public RowStage {
 public:
  ComputeStage(Spec spec, std::vector<int> col_of, std::vector<double> base, const RunOptions& opt)
      : spec_(std::move(spec)), col_of_(std::move(col_of)), base_(std::move(base)), nin_(spec_.inputs.size()),
        nout_(spec_.outputs.size()), radians_(opt.radians) {
    for (const auto& f : spec_.inputs) columns_.push_back(f.name);
    for (const auto& f : spec_.outputs) columns_.push_back(f.name);
    in_.assign(nin_, 0.0);
    outv_.assign(nout_, 0.0);
    // what each slot needs, decided once: the row loop only moves doubles
    for (const auto& f : spec_.inputs) {
      in_rad_.push_back(opt.radians && (f.unit == Unit::angle || f.unit == Unit::rate));
      in_limit_.push_back(f.limit > 0 ? f.limit + 1e-9 : HUGE_VAL);  // 1e-9: pi/2 rad is 90.00000000000001 degrees
    }
    for (const auto& f : spec_.outputs) {
      out_wrap_.push_back(f.wrap == Wrap::pm180 || (f.wrap == Wrap::heading && !opt.heading360) ? 1
                          : f.wrap == Wrap::heading                                              ? 2
                                                                                                 : 0);
      out_scale_.push_back(opt.radians && (f.unit == Unit::angle || f.unit == Unit::rate) ? degree : 1.0);
    }
  }

  const std::vector<std::string>& columns() const override { return columns_; }
  std::unique_ptr<RowStage> clone() const override { return std::make_unique<ComputeStage>(*this); }

  void apply(const double* colv, const bool* colp, double* rec, bool* present, RowStatus& st) override {
    for (std::size_t s = 0; s < nin_; ++s) {
      const int c = col_of_[s];
      rec[s] = c < 0 ? base_[s] : colv[static_cast<std::size_t>(c)];
      present[s] = c < 0 || colp[static_cast<std::size_t>(c)];
    }
    std::string& err = st.error;
    if (err.empty()) {
      for (std::size_t s = 0; s < nin_; ++s) {
        in_[s] = in_rad_[s] ? to_degrees(rec[s]) : rec[s];
        if (!(std::fabs(in_[s]) <= in_limit_[s])) {
          const Field& f = spec_.inputs[s];
          err = fmt::format("{}: {} is out of range: |{}| must be at most {}", f.name, rec[s], f.name,
                            radians_ ? "pi/2 rad" : fmt::format("{} degrees", f.limit));
          break;
        }
      }
    }
    if (err.empty()) {
      try {
        spec_.kernel(in_.data(), outv_.data());
        for (std::size_t k = 0; k < nout_; ++k) {
          double v = outv_[k];
          if (!std::isfinite(v) && !(spec_.outputs[k].optional && std::isnan(v)))
            throw Error(spec_.outputs[k].name + ": the result is not finite");
          if (out_wrap_[k] == 1) v = wrap180(v);
          else if (out_wrap_[k] == 2) v = wrap360(v);
          rec[nin_ + k] = v * out_scale_[k];
        }
      } catch (const Error& e) {
        err = e.what();
      }
    }
    for (std::size_t k = 0; k < nout_; ++k) present[nin_ + k] = err.empty();
  }

 private:
  Spec spec_;  // owned: a read-ahead thread may outlive the caller's copy
  std::vector<std::string> columns_;
  std::vector<int> col_of_;
  std::vector<double> base_, in_, outv_, in_limit_, out_scale_;
  std::vector<char> in_rad_, out_wrap_;
  std::size_t nin_, nout_;
  bool radians_;
};

// The records of one thread: the inner source's rows through the stage.
class ComputeSource final : public RowSource {
 public:
  ComputeSource(std::unique_ptr<RowSource> inner, std::unique_ptr<ComputeStage> stage)
      : inner_(std::move(inner)), stage_(std::move(stage)) {
    columns_ = stage_->columns();
    const std::size_t ncol = inner_->columns().size();
    colv_.assign(ncol + 1, 0.0);
    colp_.reset(new bool[ncol + 1]);
  }

  bool next(double* rec, bool* present, RowStatus& st) override {
    if (!inner_->next(colv_.data(), colp_.get(), st)) return false;
    stage_->apply(colv_.data(), colp_.get(), rec, present, st);
    return true;
  }

  std::string_view unit() const override { return inner_->unit(); }
  InputFormat format() const override { return inner_->format(); }
  void on_refill(std::function<void()> hook) override { inner_->on_refill(std::move(hook)); }

 private:
  std::unique_ptr<RowSource> inner_;
  std::unique_ptr<ComputeStage> stage_;
  std::vector<double> colv_;
  std::unique_ptr<bool[]> colp_;
};

}  // namespace

int run(const Planner& plan, const std::vector<std::pair<std::string, std::string>>& values,
        const RunOptions& opt) {
  // --- the command line: constants and sweeps
  std::vector<std::string> cli_names;
  std::vector<double> constants;  // per cli name, when not a sweep
  std::vector<std::string> sweep_names;
  std::vector<Sweep> sweeps;
  double total_rows = 1;
  for (const auto& [name, text] : values) {
    if (has(cli_names, name)) throw UsageError(fmt::format("{} is given twice", name));
    cli_names.push_back(name);
    try {
      if (is_sweep(text)) {
        sweeps.push_back(parse_sweep(text));
        sweep_names.push_back(name);
        constants.push_back(0);
        total_rows *= static_cast<double>(sweeps.back().count);
      } else {
        constants.push_back(parse_constant(text));
      }
    } catch (const UsageError&) {
      throw;
    } catch (const Error& e) {
      throw UsageError(fmt::format("{}: {}", name, e.what()));
    }
  }
  if (total_rows > static_cast<double>(max_sweep_rows))
    throw UsageError(fmt::format("the sweeps give {:.0f} rows, more than the limit of {}", total_rows, max_sweep_rows));

  // --- where rows come from, and the spec
  bool batch = !opt.input.empty();
  Spec spec;
  std::string missing;  // why the command line alone was not enough
  if (!batch) {
    try {
      spec = plan_checked(plan, cli_names);
    } catch (const MissingInputs& e) {
      if (opt.stdin_is_terminal || !sweeps.empty()) throw;
      batch = true;  // the rest of each row comes from standard input
      missing = e.what();
    }
  }
  if (batch && !sweeps.empty()) throw UsageError("sweeps (START:STOP:STEP) cannot be combined with batch input");
  if (!batch && (!opt.columns.empty() || opt.input_format != InputFormat::automatic))
    throw UsageError("--columns and --input-format are for batch input (--input FILE, or rows on stdin)");

  InputFile file;
  std::unique_ptr<RowSource> src;
  try {
    if (batch) {
      if (opt.input.empty() || opt.input == "-") {
        file.fd = opt.in_fd;
      } else {
        file.fd = ::open(opt.input.c_str(), O_RDONLY | O_CLOEXEC);
        if (file.fd < 0) throw Error(fmt::format("cannot open {}: {}", opt.input, std::strerror(errno)));
        file.owned = true;
        struct stat st {};
        if (::fstat(file.fd, &st) == 0 && S_ISDIR(st.st_mode))
          throw Error(fmt::format("cannot read {}: it is a directory", opt.input));
      }
      try {
        src = open_batch(file.fd, opt.input_format, opt.columns);
      } catch (const EmptyInput&) {
        if (missing.empty()) throw;
        throw MissingInputs(missing + " (and standard input has no rows)");
      }
      for (const auto& c : src->columns())
        if (has(cli_names, c))
          throw UsageError(fmt::format("{} is given both as a column and as --{}", c, c));
      std::vector<std::string> known = cli_names;
      known.insert(known.end(), src->columns().begin(), src->columns().end());
      spec = plan_checked(plan, known);
    } else {
      src = open_sweeps(sweep_names, sweeps);
    }
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    diag(opt.err_fd, e.what());
    return 1;
  }

  // --- bind names to slots, once
  const std::size_t nin = spec.inputs.size(), nout = spec.outputs.size();
  const auto& cols = src->columns();
  std::vector<std::string> input_names;
  for (const auto& f : spec.inputs) input_names.push_back(f.name);
  for (const auto& n : cli_names)
    if (!has(input_names, n)) require_known_subset({n}, input_names, "this command");
  for (const auto& n : cols)
    if (!has(input_names, n))
      throw UsageError(fmt::format("unknown column {} (this command takes {})", n, fmt::join(input_names, ", ")));
  std::vector<int> col_of(nin, -1);  // input slot -> column, or -1 for a constant
  std::vector<double> base(nin, 0.0);
  for (std::size_t s = 0; s < nin; ++s) {
    const auto& n = spec.inputs[s].name;
    const auto it = std::find(cols.begin(), cols.end(), n);
    if (it != cols.end()) {
      col_of[s] = static_cast<int>(it - cols.begin());
    } else {
      const auto c = std::find(cli_names.begin(), cli_names.end(), n);  // known: plan_checked
      base[s] = constants[static_cast<std::size_t>(c - cli_names.begin())];
    }
  }

  // --- the record: inputs then outputs, selected by --fields.  A result
  // named as an input (a quaternion in, --as quat out) replaces it: a record
  // has each name once, and a good row holds the canonical form; an error
  // record shows the input as it came.
  std::vector<OutField> all;
  std::vector<std::size_t> slot_of, err_slot_of;  // field of the record -> slot in rec (inputs, then outputs)
  for (std::size_t k = 0; k < nin; ++k) {
    bool replaced = false;
    for (const auto& o : spec.outputs) replaced = replaced || o.name == spec.inputs[k].name;
    if (replaced) continue;
    all.push_back({spec.inputs[k].name, spec.inputs[k].unit == Unit::flag});
    slot_of.push_back(k);
    err_slot_of.push_back(k);
  }
  for (std::size_t o = 0; o < nout; ++o) {
    all.push_back({spec.outputs[o].name, spec.outputs[o].unit == Unit::flag});
    slot_of.push_back(nin + o);
    std::size_t e = nin + o;
    for (std::size_t k = 0; k < nin; ++k)
      if (spec.inputs[k].name == spec.outputs[o].name) e = k;
    err_slot_of.push_back(e);
  }
  std::vector<std::size_t> sel;
  if (opt.fields.empty()) {
    for (std::size_t k = 0; k < all.size(); ++k) sel.push_back(k);
  } else {
    for (const auto& want : opt.fields) {
      const std::string w = normalise_name(want);
      std::size_t k = 0;
      while (k < all.size() && all[k].name != want) ++k;  // exact first: V (airspeed) is not v
      if (k == all.size()) k = 0;
      while (k < all.size() && all[k].name != want && all[k].name != w) ++k;
      if (k == all.size()) {
        std::vector<std::string> names;
        for (const auto& f : all) names.push_back(f.name);
        throw UsageError(fmt::format("--fields: unknown field \"{}\" (available: {})", want, fmt::join(names, ",")));
      }
      sel.push_back(k);
    }
  }
  std::vector<OutField> chosen;
  std::vector<std::size_t> err_sel;  // the slots of an error record
  std::vector<std::pair<std::string, Unit>> described;
  for (std::size_t& k : sel) {
    chosen.push_back(all[k]);
    const std::size_t s = slot_of[k];
    described.emplace_back(all[k].name, s < nin ? spec.inputs[s].unit : spec.outputs[s - nin].unit);
    err_sel.push_back(err_slot_of[k]);
    k = slot_of[k];  // from here on: a slot of the record
  }

  OutputFormat format = opt.format;
  if (format == OutputFormat::automatic) {
    switch (src->format()) {
      case InputFormat::csv: format = OutputFormat::csv; break;
      case InputFormat::tsv:
      case InputFormat::whitespace: format = OutputFormat::tsv; break;
      case InputFormat::ndjson: format = OutputFormat::ndjson; break;
      case InputFormat::json: format = OutputFormat::json; break;
      default: format = OutputFormat::table; break;
    }
  }

  SinkOptions sink_options = opt.sink;
  if (!batch && opt.fields.empty())  // constants of a sweep: shown once by the table
    for (std::size_t k : sel) sink_options.constant.push_back(k < nin && col_of[k] < 0);

  const bool one_liner = !batch && sweeps.empty();
  const std::string_view unit = src->unit();
  auto stage = std::make_unique<ComputeStage>(spec, col_of, base, opt);
  std::unique_ptr<RowSource> records;
  if (batch && opt.threads > 1) {
    // A file is read to its end in bounded time, so the reader is joined
    // when the run stops early; a pipe or a terminal may never answer, so
    // there the reader is left behind, and its descriptor open under it.
    struct stat st {};
    const bool may_block = ::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode);
    if (may_block) file.owned = false;
    records = read_ahead(std::move(src), may_block, std::move(stage));
  } else {
    records = std::make_unique<ComputeSource>(std::move(src), std::move(stage));
  }
  std::vector<char> out_warn(nout);
  bool any_warning = false;
  for (std::size_t k = 0; k < nout; ++k) {
    out_warn[k] = spec.outputs[k].unit == Unit::flag && !spec.outputs[k].warning.empty();
    any_warning = any_warning || out_warn[k];
  }

  Writer out(opt.out_fd);
  int status = 0;
  try {
    if (opt.on_fields) opt.on_fields(described);
    auto sink = make_sink(format, chosen, out, sink_options);
    records->on_refill([&out] { out.flush(); });  // results reach a pipe before the input ends
    std::vector<double> rec(nin + nout, 0.0), selv(sel.size());
    std::unique_ptr<bool[]> recp(new bool[nin + nout]), selp(new bool[sel.size() + 1]);
    RowStatus st;
    try {
      while (records->next(rec.data(), recp.get(), st)) {
        if (batch) st.line += opt.line_offset;
        // "line N: ", made only for a diagnostic (not on every good row)
        auto where = [&] { return one_liner ? std::string() : fmt::format("{} {}: ", unit, st.line); };
        for (std::size_t k = 0; k < sel.size(); ++k) selv[k] = rec[sel[k]];
        if (st.error.empty()) {
          if (any_warning)
            for (std::size_t k = 0; k < nout; ++k)
              if (out_warn[k] && rec[nin + k] != 0) diag(opt.err_fd, where() + "warning: " + spec.outputs[k].warning);
          sink->record(selv.data());
          continue;
        }
        status = 1;
        diag(opt.err_fd, where() + st.error);
        if (opt.on_error == OnError::abort) break;
        if (opt.on_error == OnError::skip) continue;
        for (std::size_t k = 0; k < sel.size(); ++k) selv[k] = rec[err_sel[k]], selp[k] = recp[err_sel[k]];
        sink->error_record(selv.data(), selp.get(), unit, st.line, st.error);
      }
    } catch (const WriteError&) {
      throw;
    } catch (const Error& e) {  // the input cannot go on: keep what was written well-formed
      status = 1;
      diag(opt.err_fd, e.what());
    }
    sink->finish();
    out.flush();
  } catch (const BrokenPipe&) {
    return status;  // the reader stopped reading: its choice, not an error
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    try {
      out.flush();
    } catch (...) {
    }
    diag(opt.err_fd, e.what());
    return 1;
  }
  return status;
}

}  // namespace aeroframe::io
