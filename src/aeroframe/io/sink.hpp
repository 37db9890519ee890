// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Where records go: table, CSV, TSV, JSON (an array), NDJSON, through one
// buffered writer.
//
// A record is a fixed array of doubles, one per output field, named once
// when the sink is made.  Numbers are shortest round-trip (or N significant
// digits); -0 prints as 0; flags print as true/false in JSON and 1/0
// elsewhere.  Nothing non-finite reaches a sink: the engine rejects it.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/error.hpp"

namespace aeroframe::io {

enum class OutputFormat { automatic, table, csv, tsv, json, ndjson };
OutputFormat parse_output_format(std::string_view name);  // throws Error

/// Thrown by Writer when the reader of a pipe has gone away.
struct BrokenPipe {};
/// Thrown by Writer when a write fails for any other reason (a full disk).
struct WriteError : Error {
  using Error::Error;
};

/// Buffered write(2) to a file descriptor; one system call per 64 KiB.
class Writer {
 public:
  explicit Writer(int fd, std::size_t capacity = std::size_t{1} << 16);
  /// Room for n bytes; write them, then commit(end).
  char* reserve(std::size_t n) {
    if (static_cast<std::size_t>(buf_.data() + buf_.size() - pos_) < n) make_room(n);
    return pos_;
  }
  void commit(char* end) { pos_ = end; }
  void put(std::string_view s);
  void put(char c) { *reserve(1) = c; ++pos_; }
  /// Writes everything out; throws BrokenPipe, or Error on a write error.
  void flush();

 private:
  void make_room(std::size_t n);
  int fd_;
  std::vector<char> buf_;
  char* pos_;
};

/// The fields of a matrix in a record, row by row.  JSON output writes them
/// together as one key, "matrix": [[m11, m12, m13], [...], [...]], and JSON
/// input reads that key back as these columns.
inline constexpr std::array<std::string_view, 9> matrix_names = {"m11", "m12", "m13", "m21", "m22",
                                                                "m23", "m31", "m32", "m33"};

struct OutField {
  std::string name;
  bool flag = false;  ///< 0/1 value shown as a boolean
};

class Sink {
 public:
  virtual ~Sink() = default;
  /// One good record: values[k] for field k.
  virtual void record(const double* values) = 0;
  /// A failed row, in its place: the fields that are known (present[k])
  /// are written, the others left empty; JSON gets {"<unit>":N,"error":...}.
  virtual void error_record(const double* values, const bool* present, std::string_view unit,
                            std::uint64_t line, std::string_view message) = 0;
  /// After the last record (closes a JSON array, prints a buffered table).
  virtual void finish() = 0;
};

struct SinkOptions {
  int precision = 0;   ///< 0: shortest round-trip
  bool header = true;  ///< CSV/TSV header row
  /// table only: fields that hold the same value on every row (constants of
  /// the command line); with several rows they are shown once, above the
  /// columns, as "# name = value".
  std::vector<bool> constant;
};

std::unique_ptr<Sink> make_sink(OutputFormat format, std::vector<OutField> fields, Writer& out,
                                const SinkOptions& options);

/// s as a JSON string (quotes included), control characters escaped and
/// invalid UTF-8 replaced by U+FFFD, so the output is always valid JSON.
std::string json_string(std::string_view s);

}  // namespace aeroframe::io
