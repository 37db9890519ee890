// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Where rows come from: delimited text with a header (CSV, TSV, whitespace),
// NDJSON, a JSON array of objects, or the sweeps of the command line.
//
// Every source streams: it reads its file descriptor through one buffer of
// fixed size (grown only for a line longer than it), so memory stays flat
// whatever the row count, and a row is handed out as soon as it is read.
// Column names are normalised once (lower case, '-' -> '_'); a row is then
// a fixed array of doubles indexed by column.
#pragma once

#include <simdjson.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/error.hpp"
#include "aeroframe/io/sweep.hpp"

namespace aeroframe::io {

/// Thrown by open_batch when the input holds no row at all.
struct EmptyInput : Error {
  using Error::Error;
};

enum class InputFormat { automatic, csv, tsv, whitespace, ndjson, json };

InputFormat parse_input_format(std::string_view name);  // throws Error
std::string_view name(InputFormat f);

/// Lower case and '-' -> '_': "Cy-Beta" and "cy_beta" name the same input.
std::string normalise_name(std::string_view name);

/// Hands out the lines of a file descriptor, without '\n' and a final '\r'.
/// The bytes after a returned line stay readable for simdjson's padding.
class LineReader {
 public:
  explicit LineReader(int fd, std::size_t chunk = std::size_t{1} << 20);
  /// False at the end of the input.
  bool next(std::string_view& line);
  /// Puts the last line back, to be returned again by next().
  void unget() { pending_ = true; }
  /// 1-based number of the line last returned.
  std::uint64_t line_number() const { return line_; }
  /// Called before each read(2) that may wait for more input, so that what
  /// was computed so far reaches the reader of our output first.
  void on_refill(std::function<void()> hook) { refill_hook_ = std::move(hook); }
  /// Bytes readable from `p` on (for simdjson::padded_string_view).
  std::size_t capacity_from(const char* p) const { return static_cast<std::size_t>(buf_.data() + buf_.size() - p); }

 private:
  bool fill();
  int fd_;
  std::vector<char> buf_;
  std::size_t cap_;  // usable bytes; buf_ has SIMDJSON_PADDING more
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false, pending_ = false, first_ = true;
  std::string_view last_;
  std::uint64_t line_ = 0;
  std::function<void()> refill_hook_;
};

/// How a row fared; `error` is empty for a good row.
struct RowStatus {
  std::uint64_t line = 0;
  std::string error;
};

class RowSource {
 public:
  virtual ~RowSource() = default;
  /// The normalised column names, fixed when the source is opened.
  const std::vector<std::string>& columns() const { return columns_; }
  /// Reads the next row: values[c] and present[c] for each column c.  On a
  /// bad row it returns true with st.error set (the values that did parse
  /// are present).  False at the end.  Throws Error when the input cannot
  /// go on at all (a JSON array that never closes, a read error).
  virtual bool next(double* values, bool* present, RowStatus& st) = 0;
  /// "line" for a batch input, "row" for the rows of the command line.
  virtual std::string_view unit() const { return "line"; }
  /// The format family of the input, for the default output format.
  virtual InputFormat format() const = 0;
  /// See LineReader::on_refill; sources without a reader ignore it.
  virtual void on_refill(std::function<void()>) {}

 protected:
  std::vector<std::string> columns_;
};

/// Opens a batch input.  `columns`, when not empty, names the columns of a
/// headerless delimited input.  Throws Error for an empty input, a bad
/// header, or --columns with JSON input.  `chunk` is the read size (the
/// buffer grows for a longer line).
std::unique_ptr<RowSource> open_batch(int fd, InputFormat format, const std::vector<std::string>& columns,
                                      std::size_t chunk = std::size_t{1} << 20);

/// A per-row transformation of a source's rows (the engine's computing), that
/// read_ahead may run in either of its threads.
class RowStage {
 public:
  virtual ~RowStage() = default;
  /// The names of the values of a finished row.
  virtual const std::vector<std::string>& columns() const = 0;
  /// A copy with scratch space of its own, for another thread.
  virtual std::unique_ptr<RowStage> clone() const = 0;
  /// Finishes a row of the inner source (in, inp; st holds its line and
  /// error) into out, outp; a failed row has st.error set.
  virtual void apply(const double* in, const bool* inp, double* out, bool* outp, RowStatus& st) = 0;
};

/// Reads `inner` in a thread of its own, a batch of rows ahead: parsing runs
/// beside the formatting of the caller's thread.  With a `stage`, the rows
/// come out finished by it, and the two threads share its work: the reader
/// finishes every other batch, the caller the others, which keeps both cores
/// busy whichever costs more, parsing or formatting.  Rows, line numbers and
/// errors come out exactly as from `inner` (and `stage`), in order.  Before
/// the caller waits for a batch, the refill hook runs (the output is flushed);
/// the reader hands over a partial batch before it waits for input.  When
/// the caller stops early, the reader is stopped and joined, unless
/// `may_block` (a pipe or a terminal, which may never answer): then it is
/// left to the process's exit.
std::unique_ptr<RowSource> read_ahead(std::unique_ptr<RowSource> inner, bool may_block,
                                      std::unique_ptr<RowStage> stage = nullptr);

/// The rows of the command line: the product of the sweeps, the last one
/// varying fastest; a single row when there is no sweep.
std::unique_ptr<RowSource> open_sweeps(std::vector<std::string> names, std::vector<Sweep> sweeps);

}  // namespace aeroframe::io
