// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/engine.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

#include "aeroframe/io/names.hpp"
#include "aeroframe/io/pipeline.hpp"
#include "aeroframe/io/plan.hpp"

namespace aeroframe::io {

namespace {

void diag(int fd, const std::string& msg) {
  try {
    write_all(fd, "aeroframe: " + msg + "\n");
  } catch (...) {  // nowhere left to report a failing stderr
  }
}

// The input file: opened here (and closed) unless it is standard input.
struct InputFile {
  int fd = -1;
  bool owned = false;
  ~InputFile() {
    if (owned) ::close(fd);
  }
  bool may_block() const {
    struct stat st {};
    return ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode);
  }
};

// Opens --input (or takes standard input); throws Error saying why not.
void open_input(const RunOptions& opt, InputFile& file) {
  if (opt.input.empty() || opt.input == "-") {
    file.fd = opt.in_fd;
    return;
  }
  file.fd = ::open(opt.input.c_str(), O_RDONLY | O_CLOEXEC);
  if (file.fd < 0) throw Error(fmt::format("cannot open {}: {}", opt.input, std::strerror(errno)));
  file.owned = true;
  struct stat st {};
  if (::fstat(file.fd, &st) == 0 && S_ISDIR(st.st_mode)) throw Error(fmt::format("cannot read {}: it is a directory", opt.input));
}

// What messages call the input: its file name, or standard input.
std::string input_name(const RunOptions& opt) {
  return opt.input.empty() || opt.input == "-" ? "standard input" : opt.input;
}

// Refuses, as cat does, to read a file that standard output is writing:
// "-i f.csv >> f.csv" would read its own output until the disk fills.
void check_not_own_output(const RunOptions& opt, int in_fd) {
  struct stat in {}, out {};
  if (::fstat(in_fd, &in) != 0 || ::fstat(opt.out_fd, &out) != 0) return;
  if (S_ISREG(out.st_mode) && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
    throw Error(fmt::format("{}: input file is output file", input_name(opt)));
}

// Chunks of whole lines, or of whole JSON array elements.
class InputChunks final : public ChunkSource {
 public:
  InputChunks(std::unique_ptr<InputReader> reader, bool elements, bool may_block, std::unique_ptr<InputFile> file)
      : reader_(std::move(reader)), elements_(elements), may_block_(may_block), file_(std::move(file)) {}
  bool next(Chunk& c, bool threaded) override {
    return elements_ ? reader_->next_elements(c) : reader_->next_lines(c, threaded);
  }
  void handled(const Chunk& c) override {
    if (!elements_) reader_->set_line(c.first_line + c.lines);
  }
  bool may_block() const override { return may_block_; }
  bool many_chunks() const override { return reader_->more_than_a_chunk(); }

 private:
  std::unique_ptr<InputReader> reader_;
  bool elements_, may_block_;
  std::unique_ptr<InputFile> file_;  // open as long as a reader may read it
};

// The rows of the command line, a range of them a chunk.
class SweepChunks final : public ChunkSource {
 public:
  explicit SweepChunks(std::uint64_t rows) : rows_(rows) {}
  bool next(Chunk& c, bool) override {
    c.reset();
    if (next_ >= rows_) return false;
    c.sweep_begin = next_;
    next_ = std::min(rows_, next_ + rows_per_chunk);
    c.sweep_end = next_;
    return true;
  }
  bool many_chunks() const override { return rows_ - next_ > rows_per_chunk; }

 private:
  static constexpr std::uint64_t rows_per_chunk = 4096;
  std::uint64_t rows_, next_ = 0;
};

// The Plan for the workers, from the binding and the record.
Plan make_plan(const Binding& b, const CommandValues& cv, const InputColumns* input, const RunOptions& opt) {
  Plan p;
  p.spec = b.spec;
  p.sources = b.sources;
  p.units = opt.units;
  p.describe_error = opt.describe_error;
  p.kept = b.kept.size();
  p.on_error = opt.on_error;
  p.sink = opt.sink;
  const auto& ins = b.spec.inputs();
  if (!input) {
    p.kind = RowKind::sweeps;
    for (std::size_t k = 0; k < cv.sweeps.size(); ++k) p.sweeps.emplace_back(b.sweep_slot[k], cv.sweeps[k]);
    p.sweep_rows = cv.rows;
    p.one_liner = cv.sweeps.empty();
  } else {
    p.input_format = input->format;
    p.line_offset = opt.line_offset;
    const bool json = input->format == InputFormat::ndjson || input->format == InputFormat::json;
    p.kind = input->format == InputFormat::ndjson ? RowKind::ndjson
             : input->format == InputFormat::json ? RowKind::json_array
                                                  : RowKind::delimited;
    const std::size_t ncol = input->names.size();
    std::vector<Target> targets(ncol);
    std::vector<std::string> labels(input->names);
    for (std::size_t s = 0; s < ins.size(); ++s) {
      const int c = b.column_of[s];
      if (c < 0) continue;
      Target& t = targets[static_cast<std::size_t>(c)];
      if (t.slot >= 0)
        throw UsageError(fmt::format("column {} is taken for both {} and {}", input->names[static_cast<std::size_t>(c)],
                                     ins[static_cast<std::size_t>(t.slot)].name, ins[s].name));
      t.slot = static_cast<int>(s);
      const std::string& col = input->names[static_cast<std::size_t>(c)];
      labels[static_cast<std::size_t>(c)] =
          normalise_name(col) == ins[s].name ? ins[s].name : fmt::format("{} ({})", col, ins[s].name);
    }
    for (std::size_t k = 0; k < b.kept.size(); ++k) targets[b.kept[k]].kept = static_cast<int>(k);
    if (json) {
      for (std::size_t c = 0; c < ncol; ++c) {
        if (!targets[c].used()) continue;
        p.keys.exact.push_back({input->names[c], targets[c], labels[c]});
        if (targets[c].slot >= 0) p.keys.required.emplace_back(targets[c].slot, labels[c]);
        // a key of another spelling in a later record ("PSI") is the same input
        if (targets[c].slot >= 0 && labels[c] == ins[static_cast<std::size_t>(targets[c].slot)].name)
          p.keys.normalised.push_back({labels[c], targets[c], labels[c]});
      }
    } else {
      p.column_targets = std::move(targets);
      p.column_labels = std::move(labels);
    }
  }
  p.output_format = opt.format != OutputFormat::automatic ? opt.format
                    : input                                 ? default_output(input->format)
                                                            : OutputFormat::table;
  // --keep all from CSV into CSV (TSV into TSV): the line itself, not its cells
  const bool whole_row = input && ((input->format == InputFormat::csv && p.output_format == OutputFormat::csv) ||
                                   (input->format == InputFormat::tsv && p.output_format == OutputFormat::tsv));
  p.columns = plan_record(b, input, opt.fields, input == nullptr, whole_row);
  // JSON keys are unique: an error record's "line" and "error", a matrix's "matrix"
  if (p.output_format == OutputFormat::json || p.output_format == OutputFormat::ndjson)
    for (const auto& c : p.columns)
      if (c.kind == OutColumn::Kind::text && (c.name == "line" || c.name == "error" || c.name == "matrix"))
        throw UsageError(fmt::format("--keep {}: JSON output has a key {} of its own: leave it out of --keep, "
                                     "or write CSV (-f csv)",
                                     c.name, c.name));
  return p;
}

}  // namespace

namespace {

// --chunk: the file's bytes [lo, hi) of part k of n, over the data that
// starts at `data` (after the header), both ends moved forward to a line
// start, and the number of line breaks in [data, lo).
struct PartOfFile {
  std::uint64_t lo = 0, hi = 0, newlines_before = 0;
};

// data + (size - data) * k / n without overflow (n <= 2^32: r * k < 2^64)
std::uint64_t split_point(std::uint64_t data, std::uint64_t size, std::uint64_t k, std::uint64_t n) {
  const std::uint64_t span = size - data, q = span / n, r = span % n;
  return data + q * k + r * k / n;
}

// Calls f(block, length, offset) over the file's bytes [from, to) (to:
// UINT64_MAX for the end) until f returns false.
template <class F>
void scan_file(int fd, std::uint64_t from, std::uint64_t to, F f) {
  std::vector<char> block(std::size_t{1} << 20);
  for (std::uint64_t at = from; at < to;) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(block.size(), to - at));
    const ssize_t got = ::pread(fd, block.data(), want, static_cast<off_t>(at));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw Error(std::string("read error: ") + std::strerror(errno));
    if (got == 0) return;
    if (!f(block.data(), static_cast<std::size_t>(got), at)) return;
    at += static_cast<std::uint64_t>(got);
  }
}

// The first line start at or after b (b itself when a line break precedes it).
std::uint64_t line_start_from(int fd, std::uint64_t b, std::uint64_t data, std::uint64_t size) {
  if (b <= data) return data;
  if (b >= size) return size;
  std::uint64_t found = size;
  scan_file(fd, b - 1, size, [&](const char* p, std::size_t n, std::uint64_t at) {
    const void* nl = std::memchr(p, '\n', n);
    if (!nl) return true;
    found = at + static_cast<std::uint64_t>(static_cast<const char*>(nl) - p) + 1;
    return false;
  });
  return found;
}

PartOfFile part_of_lines(int fd, std::uint64_t data, std::uint64_t size, std::uint64_t k, std::uint64_t n) {
  PartOfFile part;
  part.lo = line_start_from(fd, split_point(data, size, k, n), data, size);
  part.hi = k + 1 == n ? size : line_start_from(fd, split_point(data, size, k + 1, n), data, size);
  scan_file(fd, data, part.lo, [&](const char* p, std::size_t len, std::uint64_t) {
    part.newlines_before += count_newlines(p, len);
    return true;
  });
  return part;
}

bool has_quote(int fd, std::uint64_t from, std::uint64_t to) {
  bool found = false;
  scan_file(fd, from, to, [&](const char* p, std::size_t len, std::uint64_t) {
    found = std::memchr(p, '"', len) != nullptr;
    return !found;
  });
  return found;
}

// The first record start at or after b in a CSV file whose quoted fields may
// hold line breaks: a line start may lie inside a field, so the records are
// found as one run finds them (the reader's cuts, the workers' records),
// from the data's start.  The offset and the line number there.
std::pair<std::uint64_t, std::uint64_t> record_start_from(int fd, std::uint64_t data, std::uint64_t size,
                                                          std::uint64_t line, std::uint64_t b) {
  if (b <= data) return {data, line};
  InputReader r(fd, std::size_t{1} << 20);
  r.set_quoted_records(true);
  r.restrict_lines(data, size, line);
  Chunk c;
  for (std::uint64_t base = r.offset(); r.next_lines(c, true); base = r.offset()) {
    const std::string_view text = c.text();
    std::uint64_t n = c.first_line;
    std::string_view record;
    std::uint64_t more = 0;
    for (std::size_t pos = 0; pos < text.size(); n += 1 + more) {
      if (base + pos >= b) return {base + pos, n};
      next_record(text, pos, record, more, true);
    }
  }
  return {size, r.line()};
}

// Part k of n of a CSV file: by line starts where no quote comes before the
// cut, by record starts where one does.
PartOfFile part_of_csv(int fd, std::uint64_t data, std::uint64_t size, std::uint64_t line, std::uint64_t k,
                       std::uint64_t n) {
  const std::uint64_t b = split_point(data, size, k, n), e = k + 1 == n ? size : split_point(data, size, k + 1, n);
  // no quote up to the end of the line that holds the cut: every line start is a record start
  if (!has_quote(fd, data, line_start_from(fd, e, data, size))) return part_of_lines(fd, data, size, k, n);
  PartOfFile part;
  const auto [lo, lo_line] = record_start_from(fd, data, size, line, b);
  part.lo = lo;
  part.newlines_before = lo_line - line;
  part.hi = k + 1 == n ? size : record_start_from(fd, data, size, line, e).first;
  return part;
}

}  // namespace

int run(const Planner& planner, const std::vector<std::pair<std::string, std::string>>& values,
        const RunOptions& options) {
  RunOptions opt = options;
  const bool chunked = opt.chunk_parts > 0;
  if (chunked && (opt.chunk_index >= opt.chunk_parts || opt.chunk_parts > (std::uint64_t{1} << 32)))
    throw UsageError(fmt::format("--chunk {}/{}: K must be less than N, and N at most 2^32", opt.chunk_index,
                                 opt.chunk_parts));
  if (chunked && (opt.input.empty() || opt.input == "-"))
    throw UsageError("--chunk K/N reads the K-th part of a file: give it --input FILE (standard input cannot be split)");
  if (chunked && opt.on_error == OnError::abort)
    throw UsageError("--chunk with --on-error abort: the parts after the first bad row would still write theirs; "
                     "use record or skip (and the status of each part)");
  const bool first_part = !chunked || opt.chunk_index == 0;
  if (!first_part) opt.sink.header = false;  // the header is part 0's
  // --- stage 1: the command line, and whether rows come from the input
  const CommandValues cv = parse_values(values);
  bool batch = !opt.input.empty();
  std::optional<Binding> binding;
  std::string missing;  // why the command line alone was not enough
  if (!batch) {
    try {
      binding = bind_columns(planner, cv, nullptr, opt.map, opt.keep);
    } catch (const MissingInputs& e) {
      if (opt.stdin_is_terminal || !cv.sweeps.empty()) throw;
      batch = true;  // the rest of each row comes from standard input
      missing = e.what();
    }
  }
  if (batch && !cv.sweeps.empty()) throw UsageError("sweeps (START:STOP:STEP) cannot be combined with batch input");
  if (!batch && (!opt.columns.empty() || opt.input_format != InputFormat::automatic))
    throw UsageError("--columns and --input-format are for batch input (--input FILE, or rows on stdin)");

  // --- stage 2: the input's columns, and the binding of each input
  std::unique_ptr<InputReader> reader;
  auto file = std::make_unique<InputFile>();
  InputColumns columns;
  if (batch) {
    try {
      open_input(opt, *file);
      check_not_own_output(opt, file->fd);
      reader = std::make_unique<InputReader>(file->fd, opt.chunk_bytes);
      columns = read_columns(*reader, opt.input_format, opt.columns);
      if (chunked && file->may_block())
        throw UsageError(fmt::format("--chunk: {} is not a regular file: a pipe or a device cannot be split", opt.input));
    } catch (const UsageError&) {
      throw;
    } catch (const Error& e) {
      diag(opt.err_fd, e.what());
      return 1;
    }
    // One rule for an input of no rows in every format (empty, comments only,
    // [], a header alone): the output of no rows (a header, []) and status 0
    // when the command can be planned from what there is; else a usage error.
    if (columns.empty && columns.names.empty()) {
      try {
        binding = bind_columns(planner, cv, &columns, opt.map, opt.keep);
      } catch (const MissingInputs& e) {
        throw MissingInputs(std::string(e.what()) + " (and " + input_name(opt) + " has no rows)", e.missing);
      }
    }
    // JSON keys come from the records read so far: on a pipe, a first good
    // record that lacks keys the command needs is read on from, not planned wrong
    for (; !binding;) {
      try {
        binding = bind_columns(planner, cv, &columns, opt.map, opt.keep);
        break;
      } catch (const MissingInputs&) {
        const bool json = columns.format == InputFormat::ndjson || columns.format == InputFormat::json;
        if (!json || !reader->may_wait() || !reader->read_more()) throw;
        columns = read_columns(*reader, columns.format, opt.columns);
      }
    }
  }

  // --- stage 3: the record, the sink, the workers' plan
  const Plan plan = make_plan(*binding, cv, batch ? &columns : nullptr, opt);
  if (chunked && plan.output_format != OutputFormat::csv && plan.output_format != OutputFormat::tsv &&
      plan.output_format != OutputFormat::ndjson)
    throw UsageError(fmt::format("--chunk: the parts of {} cannot be concatenated: write NDJSON (-f ndjson), CSV or TSV",
                                 plan.output_format == OutputFormat::json ? "a JSON array" : "a table"));
  std::unique_ptr<Sink> sink = make_sink(plan.output_format, plan.columns, plan.sink);
  const bool table = plan.output_format == OutputFormat::table;
  if (opt.on_fields) {
    std::vector<std::pair<std::string, Unit>> described;
    for (const auto& c : plan.columns) {
      Unit u = Unit::plain;
      if (c.kind == OutColumn::Kind::value || c.kind == OutColumn::Kind::flag) {
        const std::size_t nin = plan.spec.inputs().size();
        u = c.index < nin ? plan.spec.inputs()[c.index].unit : plan.spec.outputs()[c.index - nin].unit;
      }
      described.emplace_back(c.name, u);
    }
    opt.on_fields(described);
  }
  if (first_part) {  // said once for the whole file: by part 0
    for (const auto& w : cv.warnings) diag(opt.err_fd, w);
    for (const auto& w : binding->warnings) diag(opt.err_fd, w);
  }

  // --- stage 4: the rows, through the pipeline
  std::shared_ptr<ChunkSource> source;
  const InputReader* chunk_reader = nullptr;  // its JSON array broke in an earlier part
  if (batch) {
    const bool may_block = file->may_block();
    if (may_block) file->owned = false;  // a reader left blocked keeps its descriptor
    const bool elements = columns.format == InputFormat::json;
    reader->set_quoted_records(columns.format == InputFormat::csv);
    if (chunked) {
      struct stat st {};
      if (::fstat(file->fd, &st) != 0) throw Error(fmt::format("cannot read {}: {}", opt.input, std::strerror(errno)));
      const auto size = static_cast<std::uint64_t>(st.st_size), data = reader->offset();
      const std::uint64_t k = opt.chunk_index, n = opt.chunk_parts;
      if (elements) {
        reader->restrict_elements(k == 0 ? 0 : split_point(data, size, k, n),
                                  k + 1 == n ? UINT64_MAX : split_point(data, size, k + 1, n), k + 1 == n);
      } else {
        const PartOfFile part = columns.format == InputFormat::csv
                                    ? part_of_csv(file->fd, data, size, reader->line(), k, n)
                                    : part_of_lines(file->fd, data, size, k, n);
        reader->restrict_lines(part.lo, part.hi, reader->line() + part.newlines_before);
      }
    }
    chunk_reader = reader.get();
    source = std::make_shared<InputChunks>(std::move(reader), elements, may_block, std::move(file));
  } else {
    source = std::make_shared<SweepChunks>(plan.sweep_rows);
  }
  const int threads = table || plan.one_liner ? 1 : opt.threads;
  auto make_handler = [&]() -> ChunkHandler {
    std::shared_ptr<Sink> mine = table ? std::shared_ptr<Sink>(sink.get(), [](Sink*) {}) : std::shared_ptr<Sink>(sink->clone());
    auto worker = std::make_shared<Worker>(plan, *mine);
    return [worker, mine](Chunk& c) { return worker->process(c); };
  };
  PipelineResult result;
  int status = 0;
  try {
    {
      Buffer head;
      sink->begin(head);
      write_all(opt.out_fd, head.view());
    }
    try {
      const auto note = [&plan](std::uint64_t line, const std::string& text) {
        return message_line(plan, line, "note: " + text);
      };
      result = run_pipeline(source, make_handler, threads, {opt.out_fd, opt.err_fd, sink->separator(), note}, opt.cores);
    } catch (const BrokenPipe&) {
      throw;
    } catch (const WriteError&) {
      throw;
    } catch (const Error& e) {  // the input cannot go on (a read error): keep what was written well-formed
      status = 1;
      diag(opt.err_fd, e.what());
    }
    if (result.broken_pipe) return result.failed ? 1 : status;
    Buffer tail;
    sink->finish(tail, result.any_record);
    write_all(opt.out_fd, tail.view());
  } catch (const BrokenPipe&) {
    return result.failed ? 1 : status;  // the reader stopped reading: its choice, not an error
  } catch (const WriteError& e) {
    diag(opt.err_fd, e.what());
    return 1;
  }
  if (chunk_reader && chunk_reader->broken_before()) return 1;
  return result.failed ? 1 : status;
}

}  // namespace aeroframe::io
