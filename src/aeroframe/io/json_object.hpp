// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// One JSON object as a row (an NDJSON line, an element of a JSON array),
// parsed by simdjson's on-demand API.  Keys go where the plan says; the
// others are skipped.  The key "matrix" holding [[m11,m12,m13],...] is read
// as the nine columns m11 ... m33, as the JSON output writes them.
#pragma once

#include <simdjson.h>

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/io/row.hpp"

namespace aeroframe::io {

/// The keys of the object in [p, p + len) (readable to p + capacity, for
/// simdjson's padding), added in order to `keys` when new ("matrix" adds
/// m11 ... m33).  False when it is not a JSON object.
bool learn_keys(simdjson::ondemand::parser& parser, const char* p, std::size_t len, std::size_t capacity,
                std::vector<std::string>& keys);

/// The name of the SIMD kernel that simdjson chose at run time for this
/// processor ("haswell", "westmere", "fallback"...): it finds the structure
/// of every JSON text (stage 1), whatever the compiler's baseline.
std::string json_simd_kernel();

/// Where each key goes.
struct KeyTable {
  struct Entry {
    std::string key;    ///< as written, matched exactly
    Target target;
    std::string label;  ///< how a message names it
  };
  std::vector<Entry> exact;
  /// Keys matched after normalise_name (an unmapped input: "PSI" is psi).
  std::vector<Entry> normalised;
  /// The slots that every row must have, with their labels.
  std::vector<std::pair<int, std::string>> required;
};

class JsonObjectParser {
 public:
  explicit JsonObjectParser(KeyTable table);
  JsonObjectParser(const JsonObjectParser& other) : JsonObjectParser(other.table_) {}  // a parser of its own
  JsonObjectParser& operator=(const JsonObjectParser&) = delete;

  /// Parses [p, p + len) into row (values, kept cells as raw JSON, error).
  void parse(const char* p, std::size_t len, std::size_t capacity, RowData& row);

 private:
  const KeyTable::Entry* find(std::string_view key) const;
  KeyTable table_;
  std::array<const KeyTable::Entry*, 9> matrix_{};  // m11 ... m33, when bound
  std::unique_ptr<simdjson::ondemand::parser> parser_;
};

}  // namespace aeroframe::io
