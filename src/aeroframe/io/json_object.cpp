// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/json_object.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "aeroframe/io/names.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/io/sink.hpp"  // matrix_names

namespace aeroframe::io {

namespace {

using simdjson::ondemand::json_type;

const char* json_type_name(json_type t) {
  switch (t) {
    case json_type::array: return "an array";
    case json_type::object: return "an object";
    case json_type::string: return "a string";
    case json_type::boolean: return "a boolean";
    case json_type::null: return "null";
    default: return "a number";
  }
}

// What is wrong with a JSON text, in our words (simdjson's are for programmers).
std::string why_not_json(simdjson::error_code e) {
  switch (e) {
    case simdjson::INCOMPLETE_ARRAY_OR_OBJECT: return "not valid JSON (an object or array is not closed)";
    case simdjson::TAPE_ERROR: return "not valid JSON (its structure is broken, or something follows the object)";
    case simdjson::UNCLOSED_STRING: return "not valid JSON (a string is not closed)";
    case simdjson::NUMBER_ERROR: return "not valid JSON (a number that is not a JSON number)";
    case simdjson::T_ATOM_ERROR:
    case simdjson::F_ATOM_ERROR:
    case simdjson::N_ATOM_ERROR: return "not valid JSON (a word that is not true, false or null)";
    case simdjson::UTF8_ERROR: return "not valid JSON (not UTF-8)";
    case simdjson::STRING_ERROR: return "not valid JSON (a bad escape in a string)";
    default: return "not valid JSON";
  }
}

// The bytes of a value as written, without the blanks simdjson leaves after a scalar.
std::string_view trim_right(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\n' || s.back() == '\r' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

// The bytes of any value as written: a scalar's token, an object's or an
// array's whole text.
simdjson::error_code raw_of(simdjson::ondemand::value& v, std::string_view& raw) {
  json_type t;
  if (const auto e = v.type().get(t)) return e;
  if (t == json_type::object) {
    simdjson::ondemand::object o;
    if (const auto e = v.get_object().get(o)) return e;
    return o.raw_json().get(raw);
  }
  if (t == json_type::array) {
    simdjson::ondemand::array a;
    if (const auto e = v.get_array().get(a)) return e;
    return a.raw_json().get(raw);
  }
  raw = v.raw_json_token();
  return simdjson::SUCCESS;
}

}  // namespace

std::string json_simd_kernel() { return simdjson::get_active_implementation()->name(); }

bool learn_keys(simdjson::ondemand::parser& parser, const char* p, std::size_t len, std::size_t capacity,
                std::vector<std::string>& keys) {
  simdjson::ondemand::document doc;
  if (parser.iterate(simdjson::padded_string_view(p, len, capacity)).get(doc)) return false;
  simdjson::ondemand::object obj;
  if (doc.get_object().get(obj)) return false;
  std::vector<std::string> found;
  for (auto field : obj) {
    std::string_view key;
    if (field.unescaped_key().get(key)) return false;
    if (normalise_name(key) == "matrix") {
      for (auto m : matrix_names) found.emplace_back(m);
    } else {
      found.emplace_back(key);
    }
  }
  const char* rest = nullptr;  // in bounds after the object: something follows it
  if (doc.current_location().get(rest) == simdjson::SUCCESS) return false;
  for (auto& k : found)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(std::move(k));
  return true;
}

JsonObjectParser::JsonObjectParser(KeyTable table)
    : table_(std::move(table)), parser_(std::make_unique<simdjson::ondemand::parser>()) {
  for (std::size_t e = 0; e < 9; ++e) matrix_[e] = find(matrix_names[e]);
}

const KeyTable::Entry* JsonObjectParser::find(std::string_view key) const {
  for (const auto& e : table_.exact)
    if (e.key == key) return &e;
  if (table_.normalised.empty()) return nullptr;
  const std::string n = normalise_name(key);
  for (const auto& e : table_.normalised)
    if (e.key == n) return &e;
  return nullptr;
}

void JsonObjectParser::parse(const char* p, std::size_t len, std::size_t capacity, RowData& row) {
  std::fill(row.present.begin(), row.present.end(), 0);
  for (auto& k : row.kept) k = Cell{};
  row.error.clear();
  auto fail = [&](std::string msg) {
    if (row.error.empty()) row.error = std::move(msg);
  };
  // simdjson finds trailing junk late, as a broken structure: say what it is
  const std::string_view whole = trim_right(std::string_view(p, len));
  const bool junk_after = !whole.empty() && whole.front() == '{' && whole.back() != '}' &&
                          whole.find('}') != std::string_view::npos;
  auto why = [&](simdjson::error_code e) {
    return junk_after ? std::string("not valid JSON (something follows the object)") : why_not_json(e);
  };
  simdjson::ondemand::document doc;
  if (const auto err = parser_->iterate(simdjson::padded_string_view(p, len, capacity)).get(doc)) return fail(why(err));
  simdjson::ondemand::object obj;
  if (const auto err = doc.get_object().get(obj)) {
    json_type t;
    const bool typed = err == simdjson::INCORRECT_TYPE && !doc.type().get(t);
    return fail(typed ? fmt::format("not a JSON object but {}", json_type_name(t)) : why(err));
  }
  for (auto field : obj) {
    std::string_view key;
    if (const auto err = field.unescaped_key().get(key)) return fail(why(err));
    simdjson::ondemand::value v;
    if (const auto err = field.value().get(v)) return fail(why(err));
    const KeyTable::Entry* e = find(key);
    if (!e && normalise_name(key) == "matrix" && matrix_[0]) {  // "matrix": [[m11,m12,m13],...]
      const char* shape = "matrix: expected [[m11,m12,m13],[m21,m22,m23],[m31,m32,m33]]";
      simdjson::ondemand::array rows;
      if (v.get_array().get(rows)) return fail(shape);
      std::size_t k = 0;
      for (auto r : rows) {
        simdjson::ondemand::array cols;
        if (r.get_array().get(cols)) return fail(shape);
        std::size_t j = 0;
        for (auto x : cols) {
          double d;
          if (k >= 9 || j >= 3 || x.get_double().get(d)) return fail(shape);
          const KeyTable::Entry* m = matrix_[k];
          if (!std::isfinite(d)) return fail(fmt::format("{}: not a finite number", m->label));
          if (m && m->target.slot >= 0) {
            if (row.present[m->target.slot]) return fail(fmt::format("key {} appears twice (as itself and in \"matrix\")", matrix_names[k]));
            row.value[m->target.slot] = d;
            row.present[m->target.slot] = 1;
          }
          ++k, ++j;
        }
        if (j != 3) return fail(shape);
      }
      if (k != 9) return fail(shape);
      continue;
    }
    if (!e) continue;  // a key nobody uses: simdjson steps over it
    const Target t = e->target;
    if (t.kept >= 0) {
      std::string_view raw;
      if (raw_of(v, raw)) return fail("not valid JSON");
      if (row.kept[t.kept].kind != Cell::Kind::absent) fail(fmt::format("key {} appears twice", quote(key)));
      row.kept[t.kept] = {trim_right(raw), Cell::Kind::json};
      if (t.slot < 0) continue;
      // the value is read again as a number from its text below
      // the value is consumed: its type from its first byte
      const char first = raw.empty() ? 'n' : raw.front();
      const json_type jt = first == '"'                  ? json_type::string
                           : first == '{'                ? json_type::object
                           : first == '['                ? json_type::array
                           : first == 'n'                ? json_type::null
                           : first == 't' || first == 'f' ? json_type::boolean
                                                          : json_type::number;
      if (jt != json_type::number) {
        fail(fmt::format("{}: expected a number, got {}", e->label, json_type_name(jt)));
        continue;
      }
      double d;
      const NumStatus s = parse_number(trim_right(raw), d);
      if (s != NumStatus::ok) {
        fail(e->label + ": not a finite number: " + quote(trim_right(raw)));
        continue;
      }
      if (row.present[t.slot]) fail(fmt::format("key {} appears twice", quote(key)));
      row.value[t.slot] = d;
      row.present[t.slot] = 1;
      continue;
    }
    json_type jt;
    if (v.type().get(jt)) return fail(e->label + ": not valid JSON");
    if (jt != json_type::number) {
      fail(fmt::format("{}: expected a number, got {}", e->label, json_type_name(jt)));
      continue;
    }
    double d;
    if (v.get_double().get(d)) {  // 01, 5., 0x10: what JSON does not call a number; 1e400: too large
      const std::string_view raw = trim_right(v.raw_json_token());
      fail(e->label + (is_json_number(raw) ? ": out of the range of a double: " : ": not a JSON number: ") + quote(raw));
      continue;
    }
    if (!std::isfinite(d)) {  // 1e400
      fail(e->label + ": out of the range of a double: " + quote(trim_right(v.raw_json_token())));
      continue;
    }
    if (row.present[t.slot]) {
      fail(fmt::format("key {} appears twice", quote(key)));
      continue;
    }
    row.value[t.slot] = d;
    row.present[t.slot] = 1;
  }
  const char* rest = nullptr;  // in bounds after the object: something follows it
  if (doc.current_location().get(rest) == simdjson::SUCCESS) fail("not valid JSON (content after the object)");
  if (!row.error.empty()) return;
  std::vector<std::string> missing;
  for (const auto& [slot, label] : table_.required)
    if (!row.present[slot]) missing.push_back(label);
  if (!missing.empty()) fail(fmt::format("missing key {}", fmt::join(missing, ",")));
}

}  // namespace aeroframe::io
