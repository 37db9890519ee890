// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/number.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

#include <fmt/compile.h>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace aeroframe::io {

namespace {
bool blank(char c) { return c == ' ' || c == '\t'; }
}  // namespace

NumStatus parse_number_careful(std::string_view t, double& out) {
  while (!t.empty() && blank(t.front())) t.remove_prefix(1);
  while (!t.empty() && blank(t.back())) t.remove_suffix(1);
  if (t.empty()) return NumStatus::empty;
  if (t.front() == '+') {
    t.remove_prefix(1);
    if (t.empty() || t.front() == '-' || t.front() == '+') return NumStatus::not_number;
  }
  double v;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    // libstdc++ also says out_of_range for a subnormal, which is finite and
    // kept; strtod tells it apart from an overflow (inf) and from an
    // underflow to 0 (1e-400), both out of the range of a double
    if (end != t.data() + t.size()) return NumStatus::not_number;
    const std::string copy(t);
    const double w = std::strtod(copy.c_str(), nullptr);
    if (std::isinf(w) || w == 0) return NumStatus::out_of_range;
    out = w;
    return NumStatus::ok;
  }
  if (ec != std::errc() || end != t.data() + t.size()) return NumStatus::not_number;
  if (!std::isfinite(v)) return NumStatus::not_finite;
  out = v;
  return NumStatus::ok;
}

std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t len = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (len == 0 || i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  const auto d = static_cast<unsigned char>(s[i + 1]);
  if ((c == 0xE0 && d < 0xA0) || (c == 0xED && d >= 0xA0) || (c == 0xF0 && d < 0x90) || (c == 0xF4 && d >= 0x90)) return 0;
  return len;
}

std::string quote(std::string_view text) {
  // at most 60 characters (a 10 MB header name is not echoed whole);
  // valid UTF-8 as it is, anything else and control bytes as \xNN
  std::string q = "\"";
  std::size_t i = 0, shown = 0;
  for (; i < text.size() && shown < 60; ++shown) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      if (const std::size_t len = utf8_length(text, i)) {
        q.append(text.substr(i, len));
        i += len;
        continue;
      }
    }
    if (c == '"' || c == '\\') {
      q += '\\';
      q += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f || c >= 0x80) {
      q += fmt::format("\\x{:02x}", c);
    } else {
      q += static_cast<char>(c);
    }
    ++i;
  }
  if (i < text.size()) q += "\u2026";
  return q + "\"";
}

std::string describe(NumStatus status, std::string_view text) {
  switch (status) {
    case NumStatus::ok: return "ok";
    case NumStatus::empty: return "empty value";
    case NumStatus::not_number: return "not a number: " + quote(text);
    case NumStatus::out_of_range: return "out of the range of a double: " + quote(text);
    default: return "not a finite number: " + quote(text);
  }
}

namespace {

constexpr char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The eight decimal digits of v < 10^8, leading zeros included, as the
// eight bytes of a little-endian word (the first digit in the lowest byte):
// the halves, quarters and digits are split side by side in the lanes of
// one 64-bit word, so the eight digits cost three steps, not eight
// dependent divisions.  A lane's quotient is a multiply and a shift: x / 100
// = (x * 10486) >> 20 for x < 10^4, x / 10 = (x * 103) >> 10 for x < 100.
inline std::uint64_t eight_digits(std::uint32_t v) {
  const std::uint64_t halves = v / 10000 | static_cast<std::uint64_t>(v % 10000) << 32;  // two 4-digit lanes
  const std::uint64_t hundreds = (halves * 10486 >> 20) & 0x0000007F0000007F;
  const std::uint64_t quarters = hundreds | (halves - hundreds * 100) << 16;  // four 2-digit lanes
  const std::uint64_t tens = (quarters * 103 >> 10) & 0x000F000F000F000F;
  const std::uint64_t digits = tens | (quarters - tens * 10) << 8;  // eight 1-digit lanes
  return digits + 0x3030303030303030;  // '0' in each
}

// The decimal digits of 0 < v < 10^17 (a double's shortest significand has
// at most 17), written to end before `end`; returns their start.  The 17
// places are written whole, leading zeros included, and the start skips them.
inline char* digits_before(char* end, std::uint64_t v) {
  const std::uint64_t high = v / 100000000;  // < 10^9
  const auto top = static_cast<std::uint32_t>(high / 100000000);  // < 10
  const std::uint64_t low8 = eight_digits(static_cast<std::uint32_t>(v - high * 100000000));
  const std::uint64_t mid8 = eight_digits(static_cast<std::uint32_t>(high - std::uint64_t{top} * 100000000));
  static_assert(std::endian::native == std::endian::little, "the digits are laid out as little-endian words");
  std::memcpy(end - 8, &low8, 8);
  std::memcpy(end - 16, &mid8, 8);
  end[-17] = static_cast<char>('0' + top);
  // the number of digits: log10 from the bit length, then one comparison
  static constexpr auto pow10 = [] {
    std::array<std::uint64_t, 18> p{1};
    for (std::size_t k = 1; k < p.size(); ++k) p[k] = p[k - 1] * 10;
    return p;
  }();
  const int bits = 64 - __builtin_clzll(v);
  const int t = bits * 1233 >> 12;  // 1233 / 4096 ~ log10(2), never above it
  const int n = t + 1 - (v < pow10[static_cast<std::size_t>(t)] ? 1 : 0);
  return end - n;
}

}  // namespace

// fmt's "{}" for a finite double, laid out here from fmt's own shortest
// digits (Dragonbox): fmt's general layout spends more on the layout than
// on the digits.  The same text to the byte (tests/test_number.cpp compares
// the two over millions of values): fixed notation for decimal exponents
// in [-4, 16), else d.ddde±XX.  Writes up to 36 bytes at p (within the
// callers' room, max_number_chars), fewer of them kept.
char* format_shortest(char* p, double v) {
  if (v == 0) {
    *p = '0';
    return p + 1;
  }
  if (v < 0) {
    *p++ = '-';
    v = -v;
  }
  const auto d = fmt::detail::dragonbox::to_decimal(v);
  // the digits end at buf + 24, and copies of a fixed size (cheaper than
  // exact ones) may read on to buf + 41
  char buf[48];
  char* const end = buf + 24;
  const char* const dg = digits_before(end, d.significand);
  const int n = static_cast<int>(end - dg), e = d.exponent;  // n <= 17
  const int output_exp = e + n - 1;
  if (output_exp < -4 || output_exp >= 16) {
    *p = dg[0];
    p[1] = '.';
    std::memcpy(p + 2, dg + 1, 16);
    p += n > 1 ? n + 1 : 1;
    *p++ = 'e';
    *p++ = output_exp < 0 ? '-' : '+';
    const int x = output_exp < 0 ? -output_exp : output_exp;  // <= 324
    if (x >= 100) *p++ = static_cast<char>('0' + x / 100);
    std::memcpy(p, digit_pairs + 2 * (x % 100), 2);
    return p + 2;
  }
  if (e >= 0) {  // 1234e2 -> 123400 (at most 16 characters)
    std::memcpy(p, dg, 16);
    std::memset(p + n, '0', 16);
    return p + n + e;
  }
  if (n + e > 0) {  // 1234e-2 -> 12.34
    const int ip = n + e;
    std::memcpy(p, dg, 16);
    std::memcpy(p + ip + 1, dg + ip, 16);
    p[ip] = '.';
    return p + n + 1;
  }
  // 1234e-6 -> 0.001234 (at most 3 zeros: output_exp >= -4)
  const int zeros = -(n + e);
  std::memcpy(p, "0.000", 5);
  std::memcpy(p + 2 + zeros, dg, 17);
  return p + 2 + zeros + n;
}

char* format_number(char* p, double v, int precision) {
  if (v == 0) v = 0.0;  // no -0
  if (precision <= 0) return format_shortest(p, v);
  return fmt::format_to(p, "{:.{}g}", v, precision);
}

}  // namespace aeroframe::io
