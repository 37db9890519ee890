// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Where records go: table, CSV, TSV, JSON (an array), NDJSON.
//
// A record's layout is fixed when the sink is made: a list of columns, each
// a number (an input or a result), a flag, the text of a kept input column,
// or the row's error message.  Numbers are shortest round-trip (or N
// significant digits); -0 prints as 0; flags print as true/false in JSON
// and 1/0 elsewhere; a kept column keeps its bytes where the output format
// allows (see write_cell).  Sinks format into a Buffer; they hold no state
// between records except the table, which is for people and runs alone.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/io/buffer.hpp"
#include "aeroframe/io/format.hpp"
#include "aeroframe/io/row.hpp"

namespace aeroframe::io {

/// The fields of a matrix in a record, row by row.  JSON output writes them
/// together as one key, "matrix": [[m11, m12, m13], [...], [...]], and JSON
/// input reads that key back as these columns.
inline constexpr std::array<std::string_view, 9> matrix_names = {"m11", "m12", "m13", "m21", "m22",
                                                                "m23", "m31", "m32", "m33"};

struct OutColumn {
  /// row: the input row as it was, one piece (--keep all into the same
  /// delimited format: the line is copied, not its cells); its name is the
  /// header line as it was.
  enum class Kind { value, flag, text, error, row };
  std::string name;
  Kind kind = Kind::value;
  std::size_t index = 0;  ///< value, flag: into Record::values; text: into Record::kept
  /// value: the value shown for a failed row (a result named as an input,
  /// --quat in and --as quat out, shows the input as it came)
  std::size_t error_index = 0;
  /// text: the kept column's place in the input (1-based), which JSON output
  /// adds to a repeated name ("feVelocity_ft_s_Z#38"), since JSON keys are unique
  std::size_t input_column = 0;
  bool constant = false;  ///< table only: the same on every row, shown once above the columns
};

/// One record for a sink.  values[k] is valid where present[k]; NaN in a
/// present value means an absent optional result (empty, or null in JSON).
struct Record {
  const double* values = nullptr;
  const char* present = nullptr;
  const Cell* kept = nullptr;
  std::string_view text;  ///< the input row as it was (OutColumn::Kind::row)
  std::uint64_t line = 0;
  std::string_view unit = "line";  ///< "line" for batch input, "row" for sweeps
  std::string_view error;          ///< empty for a good row
};

struct SinkOptions {
  int precision = 0;   ///< 0: shortest round-trip
  bool header = true;  ///< CSV/TSV header row
};

class Sink {
 public:
  virtual ~Sink() = default;
  /// What comes before the first record: a CSV/TSV header row, '[' of a JSON array.
  virtual void begin(Buffer& out) = 0;
  /// A good record, or a failed row in its place: the known values and the
  /// kept text are written, the results left empty (JSON: {"line":N,"error":...}
  /// with the kept columns).
  virtual void record(Buffer& out, const Record& r) = 0;
  /// After the last record: closes a JSON array, prints a buffered table.
  virtual void finish(Buffer& out, bool any_record) = 0;
  /// Bytes at the start of the first record that go only between records
  /// (the ',' of a JSON array: every record starts ",\n"): the writer drops
  /// them from the first record of the output.
  virtual std::size_t separator() const { return 0; }
  /// A copy for another thread; null when the sink keeps state across
  /// records (the table).
  virtual std::unique_ptr<Sink> clone() const = 0;
};

std::unique_ptr<Sink> make_sink(OutputFormat format, std::vector<OutColumn> columns, const SinkOptions& options);

/// s as a JSON string (quotes included), control characters escaped and
/// invalid UTF-8 replaced by U+FFFD, so the output is always valid JSON.
std::string json_string(std::string_view s);

/// True when s is a number as JSON writes it (no '+', no leading zeros,
/// digits on both sides of a '.').
bool is_json_number(std::string_view s);

/// A kept cell written in `format` (csv, tsv, json, ndjson, table): the
/// input's bytes where that format can hold them (a CSV field into CSV as
/// it was; a JSON value into JSON as it was; a number into JSON as a
/// number), converted only where it must be (a CSV field with a comma is
/// quoted, a JSON string into CSV is its text).
void write_cell(Buffer& out, const Cell& cell, OutputFormat format);

}  // namespace aeroframe::io
