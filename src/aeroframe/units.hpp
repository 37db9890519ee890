// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The units a function takes its angles in and returns them in.
//
// The library works in degrees.  A function that takes Units reads its
// angle arguments (and rates, per second) in units.in and returns its
// angles in units.out, converting inside its own evaluation: the result
// is the double nearest the exact value of the function of the doubles as
// given, in either unit.  Converting at the edge instead, to_degrees(x)
// before the call and to_radians(y) after it, rounds twice more, and the
// first rounding is amplified by the conversion's condition (up to about
// 30 ulp near theta = ±85 degrees).
#pragma once

#include "aeroframe/degrees.hpp"

namespace aeroframe {

enum class AngleUnit {
  degrees,
  radians,
};

struct Units {
  AngleUnit in = AngleUnit::degrees;   ///< of the angles and rates given
  AngleUnit out = AngleUnit::degrees;  ///< of the angles and rates returned
  /// The headings psi and chi returned in [0, 360) degrees ([0, 2 pi)
  /// rad), wrapped before they are rounded; else in (-180, 180] (-pi, pi]
  /// as every other angle on the circle.
  bool heading360 = false;
};

/// x in the unit u, in degrees (a double: for checks and decisions, not
/// for results).
inline double degrees_of(double x, AngleUnit u) { return u == AngleUnit::radians ? to_degrees(x) : x; }

}  // namespace aeroframe
