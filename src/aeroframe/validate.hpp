// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): the argument checks of the public functions.
//
// A check is one or two compares on the path that passes; building the
// message is out of line (validate.cpp), so the formulas that call these
// stay as cheap and as readable as without them.
#pragma once

#include <cmath>

#include "aeroframe/units.hpp"

namespace aeroframe::detail {

/// The largest |theta|, |gamma|, |beta| accepted, in degrees: 90 and a slack
/// of 1e-9, because pi/2 rad converted to degrees is 90.00000000000001.
inline constexpr double max_pitch = 90 + 1e-9;

[[noreturn]] void throw_not_finite(const char* name);
[[noreturn]] void throw_out_of_range(const char* name, double value, AngleUnit unit = AngleUnit::degrees);

/// Throws Error "NAME is not a finite number" for NaN and ±inf.
inline void check_finite(double x, const char* name) {
  if (!std::isfinite(x)) throw_not_finite(name);
}

/// Throws Error for a non-finite x, and for |x| > 90 degrees (+1e-9): the
/// limit of theta, gamma and beta.  x is in `unit`, and so is the message.
inline void check_pitch(double x, const char* name, AngleUnit unit = AngleUnit::degrees) {
  if (!(std::fabs(degrees_of(x, unit)) <= max_pitch)) {
    if (std::isnan(x)) throw_not_finite(name);
    throw_out_of_range(name, x, unit);
  }
}

}  // namespace aeroframe::detail
