// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/map.hpp"

#include <fmt/format.h>

#include "aeroframe/io/names.hpp"
#include "aeroframe/io/spec.hpp"

namespace aeroframe::io {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// "NAME=COLUMN": false when there is no '=' or either side is empty.
bool split_entry(std::string_view item, MapEntry& e) {
  const auto eq = item.find('=');
  if (eq == std::string_view::npos) return false;
  const std::string_view name = trim(item.substr(0, eq)), column = trim(item.substr(eq + 1));
  if (name.empty() || column.empty() || column.front() == '=') return false;
  e.name = normalise_name(name);
  e.column = std::string(column);
  return true;
}

}  // namespace

std::vector<MapEntry> parse_map_option(std::string_view text) {
  std::vector<MapEntry> out;
  // a list a=X,b=Y when every comma starts another NAME=
  std::vector<std::string_view> items;
  std::size_t b = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != ',') continue;
    items.push_back(text.substr(b, i - b));
    b = i + 1;
  }
  bool list = items.size() > 1;
  for (auto it : items) list = list && it.find('=') != std::string_view::npos;
  if (!list) items = {text};
  for (auto it : items) {
    MapEntry e;
    if (!split_entry(it, e))
      throw UsageError(fmt::format("--map takes NAME=COLUMN (psi=Yaw, or psi=#18 for the 18th column), not \"{}\"", it));
    out.push_back(std::move(e));
  }
  return out;
}

ColumnMap parse_map_file(std::string_view text, std::string_view source) {
  ColumnMap map;
  std::size_t pos = 0, n = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view line = trim(text.substr(pos, nl - pos));
    ++n;
    pos = nl + 1;
    if (line.empty() || line.front() == '#') continue;
    MapEntry e;
    if (!split_entry(line, e))
      throw UsageError(fmt::format("{}: line {}: expected NAME = COLUMN, not \"{}\"", source, n, line));
    if (e.name == "input_units") {
      if (e.column != "deg" && e.column != "rad")
        throw UsageError(fmt::format("{}: line {}: input-units is deg or rad, not \"{}\"", source, n, e.column));
      map.input_radians = e.column == "rad";
      continue;
    }
    e.from_file = true;
    map.entries.push_back(std::move(e));
  }
  return map;
}

}  // namespace aeroframe::io
