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

#include <bit>
#include <cfloat>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

namespace aeroframe::io {

enum class NumStatus { ok, empty, not_number, out_of_range, not_finite };

/// Parses `text` into `out`; on failure `out` is unchanged.
NumStatus parse_number_careful(std::string_view text, double& out);

namespace detail {

inline constexpr double exact_pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                         1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// parse_plain_decimal a digit at a time: for numbers of 8 digits or more
/// before or after the point, and texts shorter than 8 bytes.
inline const char* plain_decimal_digitwise(const char* p, const char* end, double& out) {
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
  const double v = static_cast<double>(w) / exact_pow10[fraction];
  out = negative ? -v : v;
  return q;
}

/// The 8 bytes from q as a little-endian word (the byte at q lowest), the
/// bytes from `end` on read as 0 (not a digit): loaded from end - 8 and
/// shifted when fewer than 8 are left, so no byte outside [begin, end) is
/// read.  False when [begin, end) is shorter than 8 bytes.
inline bool load_eight(const char* begin, const char* q, const char* end, std::uint64_t& word) {
  static_assert(std::endian::native == std::endian::little, "the bytes of text are read as little-endian words");
  const std::ptrdiff_t left = end - q;
  if (left >= 8) {
    std::memcpy(&word, q, 8);
    return true;
  }
  if (end - begin < 8) return false;
  std::memcpy(&word, end - 8, 8);
  word = left > 0 ? word >> (8 * (8 - left)) : 0;
  return true;
}

/// How many of the 8 bytes of `word` (the lowest first) are digits before
/// the first that is not, and their digit values in `values`, moved to the
/// top bytes (the last digit in the highest byte, zeros before the first).
/// Each byte is tested at once: x = byte ^ '0' is a digit's value, and x is
/// not one when x >= 10, seen in bit 7 of (x & 0x7f) + 0x76, or of x itself;
/// the sum stays within its byte.
inline int digit_run(std::uint64_t word, std::uint64_t& values) {
  const std::uint64_t x = word ^ 0x3030303030303030;
  const std::uint64_t not_digit = (((x & 0x7F7F7F7F7F7F7F7F) + 0x7676767676767676) | x) & 0x8080808080808080;
  const int run = not_digit ? __builtin_ctzll(not_digit) >> 3 : 8;
  values = run == 0 ? 0 : x << (8 * (8 - run));
  return run;
}

/// The value of the 8 digit values of `values` (the first in the lowest
/// byte, most significant): pairs, then fours, then all eight, each step one
/// multiply over the lanes of the word.
inline std::uint64_t eight_digit_value(std::uint64_t values) {
  const std::uint64_t pairs = (values * 10 + (values >> 8)) & 0x00FF00FF00FF00FF;     // 16-bit lanes: 10 a + b
  const std::uint64_t fours = (pairs * 100 + (pairs >> 16)) & 0x0000FFFF0000FFFF;     // 32-bit lanes: 100 ab + cd
  return (fours & 0xFFFFFFFF) * 10000 + (fours >> 32);
}

}  // namespace detail

/// The commonest number of data, exactly and fast: an optional '-', then
/// digits with at most one '.' among them, ending with a digit, no exponent,
/// at most 19 digits.  When those digits read as an integer w <= 2^53 and
/// f <= 22 of them follow the point, the value is w / 10^f with both
/// operands exact doubles: one correctly rounded division, the very double
/// from_chars gives (Clinger's fast path).  Returns the end of the number
/// (the caller checks what follows), or nullptr when the text is not of
/// that form: the general parser reads it.
[[gnu::always_inline]] inline const char* parse_plain_decimal(const char* p, const char* end, double& out) {
#if FLT_EVAL_METHOD == 0  // the division in double, rounded once
  // the digits before and after the point eight bytes at a time: a digit
  // at a time, the loop's exit is a branch mispredicted at every number
  // whose length differs from the last one's
  const bool negative = p != end && *p == '-';
  const char* q = p + (negative ? 1 : 0);
  std::uint64_t word, values;
  if (!detail::load_eight(p, q, end, word)) return detail::plain_decimal_digitwise(p, end, out);
  const int whole = detail::digit_run(word, values);
  if (whole == 8) return detail::plain_decimal_digitwise(p, end, out);
  std::uint64_t w = detail::eight_digit_value(values);
  q += whole;
  int fraction = 0;
  if (q != end && *q == '.') {
    ++q;
    detail::load_eight(p, q, end, word);  // [p, end) holds 8 bytes: the first load found them
    fraction = detail::digit_run(word, values);
    if (fraction == 8) return detail::plain_decimal_digitwise(p, end, out);
    if (fraction == 0) return nullptr;  // "5."
    w = w * static_cast<std::uint64_t>(detail::exact_pow10[fraction]) + detail::eight_digit_value(values);
    q += fraction;
  }
  if (whole + fraction == 0) return nullptr;
  const double v = static_cast<double>(w) / detail::exact_pow10[fraction];  // w < 10^14: exact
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
