// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/number.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace aeroframe::io;

namespace {
std::string fmt_num(double v, int precision = 0) {
  char buf[max_number_chars];
  return std::string(buf, format_number(buf, v, precision));
}
}  // namespace

TEST_CASE("parse_number accepts decimal numbers, a leading + and blanks around") {
  struct Case { const char* text; double value; };
  const Case ok[] = {{"30", 30},       {"-30", -30},   {"+5", 5},         {"  12.5\t", 12.5}, {".5", 0.5},
                     {"5.", 5},        {"1e3", 1000},  {"-1.5E-3", -1.5e-3}, {"0", 0},       {"-0", 0},
                     {"1e-310", 1e-310}, {"4.9e-324", 4.9e-324}};
  for (const auto& c : ok) {
    double v = -999;
    INFO(c.text);
    CHECK(parse_number(c.text, v) == NumStatus::ok);
    CHECK(v == c.value);
  }
}

TEST_CASE("parse_number rejects what is not a plain finite number") {
  struct Case { const char* text; NumStatus status; };
  const Case bad[] = {{"", NumStatus::empty},           {"  ", NumStatus::empty},
                      {"abc", NumStatus::not_number},   {"12abc", NumStatus::not_number},
                      {"0x1p3", NumStatus::not_number}, {"0x10", NumStatus::not_number},
                      {"1 2", NumStatus::not_number},   {"++1", NumStatus::not_number},
                      {"+-1", NumStatus::not_number},   {"--1", NumStatus::not_number},
                      {"1,5", NumStatus::not_number},   {"nan", NumStatus::not_finite},
                      {"-nan", NumStatus::not_finite},  {"NaN", NumStatus::not_finite},
                      {"inf", NumStatus::not_finite},   {"-Infinity", NumStatus::not_finite},
                      {"1e400", NumStatus::out_of_range}, {"-1e400", NumStatus::out_of_range},
                      {"1e", NumStatus::not_number},    {"+", NumStatus::not_number}};
  for (const auto& c : bad) {
    double v = 42;
    INFO(c.text);
    CHECK(parse_number(c.text, v) == c.status);
    CHECK(v == 42);  // untouched
  }
  double nul = 0;
  CHECK(parse_number(std::string_view("1\0", 2), nul) == NumStatus::not_number);  // a NUL byte
}

TEST_CASE("describe names the problem and quotes the text") {
  CHECK(describe(NumStatus::not_number, "abc") == "not a number: \"abc\"");
  CHECK(describe(NumStatus::empty, "") == "empty value");
  CHECK(describe(NumStatus::not_finite, "nan") == "not a finite number: \"nan\"");
  CHECK(describe(NumStatus::out_of_range, "1e400") == "out of the range of a double: \"1e400\"");
  CHECK(quote(std::string(70, 'x')) == "\"" + std::string(60, 'x') + "\xE2\x80\xA6\"");  // 60 characters, then …
  CHECK(quote("\xCF\x80") == "\"\xCF\x80\"");  // valid UTF-8 as it is (pi)
  CHECK(quote(std::string(59, 'x') + "\xCF\x80\xCF\x80") == "\"" + std::string(59, 'x') + "\xCF\x80\xE2\x80\xA6\"");
  CHECK(quote(std::string_view("a\0\xff", 3)) == "\"a\\x00\\xff\"");
}

TEST_CASE("format_number is shortest round-trip and never prints -0") {
  CHECK(fmt_num(30) == "30");
  CHECK(fmt_num(0.1) == "0.1");
  CHECK(fmt_num(-0.0) == "0");
  CHECK(fmt_num(1e-5) == "1e-05");
  CHECK(fmt_num(0.8660254037844386) == "0.8660254037844386");
  CHECK(fmt_num(1.0 / 3, 4) == "0.3333");
  CHECK(fmt_num(30.000000000000004, 6) == "30");
  CHECK(fmt_num(-0.0, 3) == "0");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 2000; ++i) {  // round trip through our own parser
    const double x = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    double y = 0;
    REQUIRE(parse_number(fmt_num(x), y) == NumStatus::ok);
    CHECK(y == x);
  }
}

TEST_CASE("format_shortest writes what fmt's {} writes, byte for byte") {
  // the batch output's hot path lays out fmt's own digits; this pins the layout
  std::size_t compared = 0;
  auto same = [&](double v) {
    if (!std::isfinite(v)) return;
    ++compared;
    char buf[64];
    const std::string ours(buf, aeroframe::io::format_shortest(buf, v));
    const std::string theirs = v == 0 ? "0" : fmt::format("{}", v);  // -0 is written 0
    if (ours != theirs) FAIL_CHECK(fmt::format("{:a}: ours {} fmt {}", v, ours, theirs));
  };
  std::mt19937_64 gen(12345);
  for (int k = 0; k < 1'000'000; ++k) {  // any finite double, by its bits
    const std::uint64_t bits = gen();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) same(v);
  }
  std::uniform_real_distribution<double> angle(-360, 360);
  for (int k = 0; k < 200'000; ++k) {  // data-like values, and rounded ones
    const double v = angle(gen);
    same(v);
    same(std::round(v * 1e6) / 1e6);
  }
  for (int e = -325; e <= 308; ++e) {  // around every power of ten: the layout's boundaries
    const double p = std::pow(10.0, e);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, INFINITY), 9.5 * p, 1.25 * p}) {
      same(v);
      same(-v);
    }
  }
  for (int n = 1; n <= 17; ++n) {  // significands of every length, each digit place 0 and 9 somewhere
    const double lo = std::pow(10.0, n - 1), hi = std::pow(10.0, n);
    std::uniform_real_distribution<double> digits(lo, hi);
    for (int k = 0; k < 2000; ++k) {
      const double i = std::floor(digits(gen));
      for (double scale : {1.0, 1e-3, 1e-9, 1e-20, 1e20, 1e300})
        same(i * scale);
    }
    same(hi - 1);  // 99...9
    same(lo + 1);  // 10...01
  }
  for (double v : {0.0, 1.0, -1.0, 0.5, 100000.0, 1e15, 1e16, 123456789012345678.0, 0.0001, 0.00001,
                   9.999999999999999e-5, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 0.1, 1.0 / 3})
    same(v);
  CHECK(compared > 1'300'000);  // every kind above was compared (a failure shows as FAIL_CHECK)
}

TEST_CASE("parse_plain_decimal gives the double from_chars gives, or leaves the text to it") {
  // expected values from libstdc++'s from_chars (an independent, general parser)
  auto from_chars = [](const std::string& s) {
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
    REQUIRE(r.ec == std::errc());
    REQUIRE(r.ptr == s.data() + s.size());
    return v;
  };
  auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  std::mt19937_64 rng(17);
  std::size_t fast = 0;
  for (int i = 0; i < 2'000'000; ++i) {
    // 1 to 20 digits, the point anywhere (or nowhere), a sign half the time
    const int digits = 1 + static_cast<int>(rng() % 20);
    std::string s = rng() % 2 ? "-" : "";
    const int point = static_cast<int>(rng() % static_cast<std::uint64_t>(digits + 1));
    for (int k = 0; k < digits; ++k) {
      if (k == point && k > 0) s += '.';
      s += static_cast<char>('0' + rng() % 10);
    }
    double v = 0;
    const char* end = parse_plain_decimal(s.data(), s.data() + s.size(), v);
    if (!end) continue;  // the general path's
    ++fast;
    INFO(s);
    REQUIRE(end == s.data() + s.size());
    REQUIRE(same_bits(v, from_chars(s)));
  }
  CHECK(fast > 1'000'000);  // most of them take the fast path
  double v = 0;
  const std::string edge[] = {"9007199254740992", "0.9007199254740992", "-0", "-0.000", "0.000000000000000001",
                              "123456789012345.6", ".5"};
  for (const std::string& s : edge) {
    INFO(s);
    REQUIRE(parse_plain_decimal(s.data(), s.data() + s.size(), v) == s.data() + s.size());
    CHECK(same_bits(v, from_chars(s)));
  }
  // beyond the exact fast path, or not its form: nullptr, from_chars decides
  for (const std::string s : {"9007199254740993", "30.000000000000004", "12345678901234567890", "0.00000000000000000000001", "5.", ".",
                              "-", "", "1e5", "+1", "x"})
    if (const char* e = parse_plain_decimal(s.data(), s.data() + s.size(), v)) CHECK(e != s.data() + s.size());
  // every length of the whole part and of the fraction (0 to 9 digits: the
  // eight-byte steps and their fall-back), at a text's end or before a
  // delimiter, in buffers of exactly the text's size (the sanitizer build
  // sees any byte read beyond them)
  for (int whole = 0; whole <= 9; ++whole)
    for (int fraction = -1; fraction <= 9; ++fraction)  // -1: no point
      for (const char* after : {"", ",", ",-1.5,2", "x"}) {
        std::string number = rng() % 2 ? "-" : "";
        for (int k = 0; k < whole; ++k) number += static_cast<char>('0' + (k == 0 ? 1 + rng() % 9 : rng() % 10));
        if (fraction >= 0) number += '.';
        for (int k = 0; k < fraction; ++k) number += static_cast<char>('0' + rng() % 10);
        const std::string text = number + after;
        const std::vector<char> exact(text.begin(), text.end());
        INFO(text);
        double got = -7;
        const char* stop = parse_plain_decimal(exact.data(), exact.data() + exact.size(), got);
        const bool plain = whole + std::max(fraction, 0) > 0 && fraction != 0;  // not "", "-", "5." or "."
        if (!plain) {
          CHECK((stop == nullptr || stop != exact.data() + number.size()));
          continue;
        }
        if (!stop) continue;  // left to from_chars (9 digits a part may be)
        CHECK(stop == exact.data() + number.size());
        CHECK(same_bits(got, from_chars(number)));
      }
  // the caller sees where it stopped
  const std::string field = "12.5,3";
  CHECK(parse_plain_decimal(field.data(), field.data() + field.size(), v) == field.data() + 4);
  CHECK(v == 12.5);
}
