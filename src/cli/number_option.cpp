// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "number_option.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "aeroframe/io/number.hpp"
#include "aeroframe/io/spec.hpp"  // UsageError

namespace aeroframe::cli {

CLI::Validator number_in(NumberRange range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        double v = 0;
        const io::NumStatus st = io::parse_number(text, v);
        if (st != io::NumStatus::ok) return io::describe(st, text);
        if (range.integer && v != std::floor(v)) return fmt::format("{} is not a whole number", io::quote(text));
        if (!(v >= range.lo && v <= range.hi))
          return range.hi == HUGE_VAL ? fmt::format("{} must be a positive number", text)
                                      : fmt::format("{} must be from {} to {}", text, range.lo, range.hi);
        // what CLI11 reads back exactly: an integer's digits (|v| < 2^53), a
        // double in hexadecimal (CLI11 reads through strtold and rounds again,
        // so even the shortest decimal of v could come back as its neighbour)
        text = range.integer ? fmt::format("{}", static_cast<std::int64_t>(v)) : fmt::format("{:a}", v);
        return {};
      },
      range.integer ? "INT" : "NUMBER");
}

std::pair<std::uint64_t, std::uint64_t> parse_chunk(const std::string& text) {
  const auto slash = text.find('/');
  double k = -1, n = -1;
  const bool ok = slash != std::string::npos && io::parse_number(text.substr(0, slash), k) == io::NumStatus::ok &&
                  io::parse_number(text.substr(slash + 1), n) == io::NumStatus::ok && k == std::floor(k) &&
                  n == std::floor(n) && k >= 0 && n >= 1 && k < n && n <= 4294967296.0;
  if (!ok)
    throw io::UsageError(fmt::format("--chunk {}: give K/N, whole numbers with 0 <= K < N (N at most 2^32): "
                                     "--chunk 0/4 ... --chunk 3/4",
                                     io::quote(text)));
  return {static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(n)};
}

}  // namespace aeroframe::cli
