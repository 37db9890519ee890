// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/delimited.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstring>

#include "aeroframe/io/number.hpp"

namespace aeroframe::io {

namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

// A quoted CSV field from p (at its blanks or its opening quote): its end
// (the delimiter or the line's end) and, in text, the unquoted content.
// Junk after the closing quote stays in the content ("1"x is not a number).
const char* quoted_field(const char* p, const char* end, std::string& text, bool& unterminated) {
  text.clear();
  while (p != end && *p == ' ') ++p;
  ++p;  // the opening quote
  for (;;) {
    if (p == end) {
      unterminated = true;
      return end;
    }
    if (*p == '"') {
      if (p + 1 != end && p[1] == '"') {
        text += '"';
        p += 2;
        continue;
      }
      ++p;
      break;
    }
    text += *p++;
  }
  while (p != end && *p != ',') text += *p++;
  return p;
}

bool starts_quoted(const char* p, const char* end) {
  while (p != end && *p == ' ') ++p;
  return p != end && *p == '"';
}

}  // namespace

std::vector<std::string> split_header(std::string_view line, InputFormat format, bool& unterminated) {
  std::vector<std::string> names;
  unterminated = false;
  const char* p = line.data();
  const char* const end = p + line.size();
  auto trimmed = [](std::string_view s) {
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return std::string(s);
  };
  if (format == InputFormat::whitespace) {
    for (;;) {
      while (p != end && blank(*p)) ++p;
      if (p == end) return names;
      const char* b = p;
      while (p != end && !blank(*p)) ++p;
      names.emplace_back(b, p);
    }
  }
  const char delim = delimiter(format);
  for (;;) {
    if (delim == ',' && starts_quoted(p, end)) {
      std::string text;
      p = quoted_field(p, end, text, unterminated);
      names.push_back(trimmed(text));
    } else {
      const char* e = static_cast<const char*>(std::memchr(p, delim, static_cast<std::size_t>(end - p)));
      if (!e) e = end;
      names.push_back(trimmed(std::string_view(p, static_cast<std::size_t>(e - p))));
      p = e;
    }
    if (p == end) return names;
    ++p;
  }
}

DelimitedParser::DelimitedParser(InputFormat format, std::vector<Target> targets, std::vector<std::string> labels)
    : format_(format), delim_(delimiter(format)), targets_(std::move(targets)), labels_(std::move(labels)) {}

void DelimitedParser::parse(std::string_view line, RowData& row) const {
  std::fill(row.present.begin(), row.present.end(), 0);
  for (auto& k : row.kept) k.kind = Cell::Kind::absent;
  row.error.clear();
  row.text = line;
  const std::size_t n = targets_.size();
  const char* p = line.data();
  const char* const end = p + line.size();
  std::size_t count = 0;
  bool unterminated = false;
  std::string quoted;  // the content of a quoted field (rare: allocated only then)
  auto fail = [&](std::size_t c, NumStatus s, std::string_view text) {
    if (row.error.empty()) row.error = labels_[c] + ": " + describe(s, text);
  };
  if (format_ == InputFormat::whitespace) {
    for (;;) {
      while (p != end && blank(*p)) ++p;
      if (p == end) break;
      const char* b = p;
      while (p != end && !blank(*p)) ++p;
      if (count < n) {
        const Target t = targets_[count];
        const std::string_view f(b, static_cast<std::size_t>(p - b));
        if (t.slot >= 0) {
          const NumStatus s = parse_number(f, row.value[t.slot]);
          if (s == NumStatus::ok) row.present[t.slot] = 1;
          else fail(count, s, f);
        }
        if (t.kept >= 0) row.kept[t.kept] = {f, Cell::Kind::text};
      }
      ++count;
    }
  } else {
    for (;; ++count) {
      const Target t = count < n ? targets_[count] : Target{};
      const char* e = nullptr;  // the field's end, once known
      if (t.slot >= 0 && p != end && ((*p >= '0' && *p <= '9') || *p == '-' || *p == '.')) {
        // a plain number parses straight from the line (the exact fast path
        // for short decimals, else from_chars), and its end is the field's
        // end: no separate scan for the delimiter
        double v;
        const char* q = parse_plain_decimal(p, end, v);
        if (!q || (q != end && *q != delim_)) {
          const auto r = std::from_chars(p, end, v, std::chars_format::general);
          q = r.ec == std::errc() && r.ptr[-1] >= '0' && r.ptr[-1] <= '9' ? r.ptr : nullptr;  // digits last: never nan or inf
        }
        if (q && (q == end || *q == delim_)) {
          row.value[t.slot] = v;
          row.present[t.slot] = 1;
          e = q;
          if (t.kept >= 0) row.kept[t.kept] = {std::string_view(p, static_cast<std::size_t>(e - p)), Cell::Kind::text};
        }
      }
      if (!e) {
        if (delim_ == ',' && starts_quoted(p, end)) {
          e = quoted_field(p, end, quoted, unterminated);
          if (t.slot >= 0) {
            const NumStatus s = parse_number(quoted, row.value[t.slot]);
            if (s == NumStatus::ok) row.present[t.slot] = 1;
            else fail(count, s, quoted);
          }
          if (t.kept >= 0) row.kept[t.kept] = {std::string_view(p, static_cast<std::size_t>(e - p)), Cell::Kind::csv_quoted};
        } else {
          e = static_cast<const char*>(std::memchr(p, delim_, static_cast<std::size_t>(end - p)));
          if (!e) e = end;
          if (t.slot >= 0) {
            const std::string_view f(p, static_cast<std::size_t>(e - p));
            const NumStatus s = parse_number(f, row.value[t.slot]);
            if (s == NumStatus::ok) row.present[t.slot] = 1;
            else fail(count, s, f);
          }
          if (t.kept >= 0) row.kept[t.kept] = {std::string_view(p, static_cast<std::size_t>(e - p)), Cell::Kind::text};
        }
      }
      if (e == end) break;
      p = e + 1;
    }
    ++count;
  }
  if (unterminated || count != n) row.text = {};  // not the header's shape: --keep all copies its cells, not the line
  if (unterminated) {
    row.error = "unterminated quoted field";
  } else if (count != n) {
    std::vector<std::string> names;
    for (const auto& l : labels_) names.push_back(l);
    row.error = n <= 8 ? fmt::format("expected {} fields ({}), got {}", n, fmt::join(names, ","), count)
                       : fmt::format("expected {} fields, got {}", n, count);
  }
}

}  // namespace aeroframe::io
