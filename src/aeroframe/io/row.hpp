// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A row between the parsers and the sinks: the parsed inputs, and the text
// of the columns that are copied to the output as they were (--keep).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aeroframe::io {

/// The text of one input column in one row, exactly as it was in the input
/// (a view into the input's bytes, valid while the row is being handled).
struct Cell {
  enum class Kind : std::uint8_t {
    absent,     ///< the row has no such column or key
    text,       ///< a delimited field as it was, not quoted
    csv_quoted, ///< a CSV field with its quotes, as it was: "a,b"
    json,       ///< a JSON value as written: 1.5e3, "a string", {"x":1}
  };
  std::string_view text;
  Kind kind = Kind::absent;
};

/// Where a column of the input goes: an input slot of the spec (parsed as
/// a number), a kept cell (copied as text), both, or nowhere.
struct Target {
  int slot = -1;
  int kept = -1;
  bool used() const { return slot >= 0 || kept >= 0; }
};

/// One parsed row, reused from row to row.
struct RowData {
  std::uint64_t line = 0;
  std::vector<double> value;   ///< per input slot bound to a column
  std::vector<char> present;   ///< per input slot: the value was read
  std::vector<Cell> kept;      ///< per kept column
  std::string_view text;       ///< the row as it was (a delimited line), for --keep all
  std::string error;           ///< empty for a good row
};

}  // namespace aeroframe::io
