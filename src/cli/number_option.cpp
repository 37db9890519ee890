// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "number_option.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "aeroframe/io/number.hpp"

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
        // shortest round trip for a double; an integer's digits (|v| < 2^53: exact)
        text = range.integer ? fmt::format("{}", static_cast<std::int64_t>(v)) : fmt::format("{}", v);
        return {};
      },
      range.integer ? "INT" : "NUMBER");
}

}  // namespace aeroframe::cli
