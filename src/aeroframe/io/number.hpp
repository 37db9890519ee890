// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Strict, locale-free number parsing and shortest round-trip formatting.
//
// Accepted: what std::from_chars(chars_format::general) accepts (decimal,
// optional exponent, ".5" and "5."), with an optional leading '+', and
// spaces or tabs around the number (so "30, 10, 20" reads as CSV).
// Rejected: empty text, trailing junk ("12abc", "0x1p3"), nan and inf in
// any spelling, and magnitudes out of the range of a double: those that
// overflow (1e400) and those that underflow to zero (1e-400; a written zero
// such as 0e-400 is zero).  Subnormal values are accepted as they are.
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <system_error>

namespace aeroframe::io {

enum class NumStatus { ok, empty, not_number, out_of_range, not_finite };

/// Parses `text` into `out`; on failure `out` is unchanged.
NumStatus parse_number_careful(std::string_view text, double& out);

/// The same; the common case (no blanks, no '+', a finite number) inline.
inline NumStatus parse_number(std::string_view text, double& out) {
  if (!text.empty()) {
    const char c = text.front(), e = text.back();
    if (((c >= '0' && c <= '9') || c == '-' || c == '.') && e >= '0' && e <= '9') {
      double v;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), v, std::chars_format::general);
      if (r.ec == std::errc() && r.ptr == text.data() + text.size()) {  // digits last: never nan or inf
        out = v;
        return NumStatus::ok;
      }
    }
  }
  return parse_number_careful(text, out);
}

/// "not a number: \"abc\"" and so on; the text is quoted, cut at 40 bytes.
std::string describe(NumStatus status, std::string_view text);

/// `text` quoted for a message: at most 40 bytes, control bytes escaped.
std::string quote(std::string_view text);

/// Most bytes format_number writes (the text is at most 24 of them; the
/// rest is room for fixed-size copies).
inline constexpr int max_number_chars = 48;

/// Writes v at p and returns the end: shortest round-trip when
/// precision == 0, else `precision` significant digits (%g style).
/// -0 is written as 0.  v must be finite.
char* format_number(char* p, double v, int precision);
/// fmt's "{}" of a finite v (shortest round-trip), written faster; -0 as 0.
char* format_shortest(char* p, double v);

}  // namespace aeroframe::io
