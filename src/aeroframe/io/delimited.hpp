// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Delimited text: CSV (RFC 4180 quotes), TSV, and columns separated by runs
// of blanks.  One parser: numbers parse straight from the line (from_chars's
// end is the field's end), and a quoted CSV field takes the slower branch
// inside it.  Only the columns that are used are parsed; the others are
// stepped over, and counted.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/io/format.hpp"
#include "aeroframe/io/row.hpp"

namespace aeroframe::io {

/// The names of a header line, as written: blanks around a name and the
/// quotes of a quoted CSV field removed ("Phi (deg)", "a,b").  Sets
/// `unterminated` for an unclosed quote.
std::vector<std::string> split_header(std::string_view line, InputFormat format, bool& unterminated);

class DelimitedParser {
 public:
  /// `targets[c]`: where column c goes; `labels[c]`: how a message names
  /// column c ("psi", or "Yaw (psi)" when mapped).
  DelimitedParser(InputFormat format, std::vector<Target> targets, std::vector<std::string> labels);

  /// Parses one line (no newline) into row: the values of bound slots, the
  /// text of kept columns; row.error says what is wrong with a bad line
  /// (the first bad field, or the field count).  The slots that parsed are
  /// present.
  void parse(std::string_view line, RowData& row) const;

 private:
  InputFormat format_;
  char delim_;
  std::vector<Target> targets_;
  std::vector<std::string> labels_;
};

}  // namespace aeroframe::io
