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

#include <cfloat>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace aeroframe::io {

enum class NumStatus { ok, empty, not_number, out_of_range, not_finite };

/// Parses `text` into `out`; on failure `out` is unchanged.
NumStatus parse_number_careful(std::string_view text, double& out);

/// The commonest number of data, exactly and fast: an optional '-', then
/// digits with at most one '.' among them, ending with a digit, no exponent,
/// at most 19 digits.  When those digits read as an integer w <= 2^53 and
/// f <= 22 of them follow the point, the value is w / 10^f with both
/// operands exact doubles: one correctly rounded division, the very double
/// from_chars gives (Clinger's fast path).  Returns the end of the number
/// (the caller checks what follows), or nullptr when the text is not of
/// that form: the general parser reads it.
inline const char* parse_plain_decimal(const char* p, const char* end, double& out) {
#if FLT_EVAL_METHOD == 0  // the division in double, rounded once
  static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p != end && *p == '-';
  const char* q = p + (negative ? 1 : 0);
  const char* const first = q;
  std::uint64_t w = 0;  // wraps beyond 19 digits: then not used
  for (unsigned d; q != end && (d = static_cast<unsigned>(*q - '0')) < 10; ++q) w = w * 10 + d;
  std::ptrdiff_t digits = q - first, fraction = 0;
  if (q != end && *q == '.') {
    const char* const point = ++q;
    for (unsigned d; q != end && (d = static_cast<unsigned>(*q - '0')) < 10; ++q) w = w * 10 + d;
    fraction = q - point;
    if (fraction == 0) return nullptr;  // "5."
    digits += fraction;
  }
  if (digits == 0 || digits > 19 || fraction > 22 || w > (std::uint64_t{1} << 53)) return nullptr;
  const double v = static_cast<double>(w) / pow10[fraction];
  out = negative ? -v : v;
  return q;
#else
  (void)p, (void)end, (void)out;
  return nullptr;
#endif
}

/// The same; the common case (no blanks, no '+', a finite number) inline.
inline NumStatus parse_number(std::string_view text, double& out) {
  if (!text.empty()) {
    double v;
    if (parse_plain_decimal(text.data(), text.data() + text.size(), v) == text.data() + text.size()) {
      out = v;  // on failure out stays as it was
      return NumStatus::ok;
    }
    const char c = text.front(), e = text.back();
    if (((c >= '0' && c <= '9') || c == '-' || c == '.') && e >= '0' && e <= '9') {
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

/// The length of the valid UTF-8 sequence that starts at s[i] (2 to 4
/// bytes; no overlong forms, no surrogates), or 0 when s[i] starts none.
std::size_t utf8_length(std::string_view s, std::size_t i);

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
