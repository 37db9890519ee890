// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Column maps: which input column holds which input (--map NAME=COLUMN,
// and map files of "NAME = COLUMN" lines).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aeroframe::io {

struct MapEntry {
  std::string name;    ///< the input, normalised (psi, cy_beta)
  std::string column;  ///< a header name exactly as written, a JSON key, or #N (1-based)
  bool from_file = false;  ///< a map file's entry: its column need not exist unless the input is used
};

struct ColumnMap {
  std::vector<MapEntry> entries;
  std::optional<bool> input_radians;  ///< a map file's "input-units = deg|rad"
};

/// "psi=Yaw" or "psi=Yaw,theta=Pitch" (a list only when no column holds a
/// comma: a single entry keeps everything after its '=').  Throws UsageError.
std::vector<MapEntry> parse_map_option(std::string_view text);

/// A map file: "NAME = COLUMN" a line, '#' comments and blank lines, and
/// optionally "input-units = deg|rad".  `source` names the file in
/// messages.  Throws UsageError saying which line is wrong.
ColumnMap parse_map_file(std::string_view text, std::string_view source);

}  // namespace aeroframe::io
