// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/number.hpp"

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

// The decimal digits of u, written backwards ending at `end`; returns their
// start.  Two at a time, as fmt does.
inline char* digits_before(char* end, std::uint64_t v) {
  std::uint32_t u;
  if (v >= 100000000) {  // the low eight digits in 32-bit arithmetic, unrolled
    auto lo = static_cast<std::uint32_t>(v % 100000000);
    u = static_cast<std::uint32_t>(v / 100000000);  // < 10^9: a significand has at most 17 digits
    for (int k = 0; k < 4; ++k) {
      end -= 2;
      std::memcpy(end, digit_pairs + 2 * (lo % 100), 2);
      lo /= 100;
    }
  } else {
    u = static_cast<std::uint32_t>(v);
  }
  while (u >= 100) {
    const auto r = u % 100;
    u /= 100;
    end -= 2;
    std::memcpy(end, digit_pairs + 2 * r, 2);
  }
  if (u >= 10) {
    end -= 2;
    std::memcpy(end, digit_pairs + 2 * u, 2);
  } else {
    *--end = static_cast<char>('0' + u);
  }
  return end;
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
