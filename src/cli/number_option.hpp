// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The numeric options (--precision, --threads, --line-offset, --tol): their
// ranges, and the one validator that reads them in the syntax of data.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <limits>

namespace aeroframe::cli {

struct NumberRange {
  double lo, hi;  ///< the value must be in [lo, hi]
  bool integer;   ///< and whole
};

inline constexpr NumberRange precision_range{1, 17, true};
inline constexpr NumberRange threads_range{1, 1024, true};
/// Integers beyond 2^53 - 1 are not all doubles: a larger text could not be
/// told from its neighbour.
inline constexpr NumberRange line_offset_range{0, 9007199254740991.0, true};
inline constexpr NumberRange tol_range{std::numeric_limits<double>::denorm_min(), HUGE_VAL, false};

/// A numeric option's value in the syntax of data (io::parse_number: no
/// hex, no nan or inf, blanks around it), within the range, whole when
/// asked.  A transform: the text is replaced by the value it was read as
/// (10 for 1e1; a double in hexadecimal), so that CLI11's own conversion,
/// which takes neither exponents for integers nor blanks and reads doubles
/// through long double, sees exactly that value.
CLI::Validator number_in(NumberRange range);

/// --chunk K/N: two whole numbers, 0 <= K < N <= 2^32, in the syntax of
/// data.  Throws io::UsageError saying what is wrong.
std::pair<std::uint64_t, std::uint64_t> parse_chunk(const std::string& text);

}  // namespace aeroframe::cli
