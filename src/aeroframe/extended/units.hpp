// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): angles into and out of the extended evaluation
// in the caller's units (aeroframe/units.hpp).
//
// The evaluation works in degrees.  An argument in radians enters as
// x 180 / pi, a bounded double-double (so its conversion is not rounded to a
// double first); a result leaves as its degrees times pi / 180, wrapped to
// its range before round_once rounds it.  Degrees in and out cost nothing.
#pragma once

#include <cmath>

#include "aeroframe/degrees.hpp"
#include "aeroframe/extended/bounded.hpp"
#include "aeroframe/extended/double_double.hpp"
#include "aeroframe/extended/radians.hpp"
#include "aeroframe/extended/trig.hpp"
#include "aeroframe/units.hpp"

namespace aeroframe::extended {

/// An angle given in u, in degrees; in radians less a multiple of 720
/// degrees (radians_in_degrees, extended/radians.hpp): every use of a given
/// angle is a sine or cosine of it or of its half.
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> given(double x, AngleUnit u) {
  return u == AngleUnit::radians ? radians_in_degrees<R>(x) : Bounded<R>(x);
}

/// A bounded angle in u, in degrees (an angle formed from values given in
/// u, as |r| of a rotation vector): its high part reduced as a given angle
/// is, its low part and bound converted as they are.
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> given(const Bounded<R>& x, AngleUnit u) {
  if (u == AngleUnit::degrees) return x;
  return radians_in_degrees<R>(x.v.hi) + degrees(Bounded<R>(R(x.v.lo), x.e));
}

/// A result in degrees (per second), in u.
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> returned(const Bounded<R>& deg, AngleUnit u) {
  return u == AngleUnit::radians ? radians(deg) : deg;
}

/// A rate given in units.in per second, in units.out per second: the rate
/// equations are linear in their rates, so the conversion is done on the
/// way in (none where the two units are one).
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> rate(double x, const Units& units) {
  if (units.in == units.out) return Bounded<R>(x);
  return units.in == AngleUnit::radians ? degrees(Bounded<R>(x)) : radians(Bounded<R>(x));
}

/// An angle or rate given in u, in radians (per second): for the
/// quaternion kinematics, whose rates are in rad/s.
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> given_radians(double x, AngleUnit u) {
  return u == AngleUnit::radians ? Bounded<R>(x) : radians(Bounded<R>(x));
}

/// A heading (psi, chi) in degrees in (-180, 180], in units.out: with
/// units.heading360, a negative one is carried to [0, 360) by an exact
/// turn first.  A value within its bound of 0 is left: round_once takes
/// it as 0 (or its second tier decides the sign, and this runs again).
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> returned_heading(const Bounded<R>& deg, const Units& units) {
  if (units.heading360 && deg.v < R(0) && magnitude(deg.v) > deg.e) return returned(deg + Bounded<R>(360.0), units.out);
  return returned(deg, units.out);
}

/// An angle on the circle once rounded, in (-180, 180] degrees: a result
/// that rounded to -180 is 180, the same direction (in radians the double
/// nearest -pi is above -pi, so in range already).
inline double on_circle(double r, AngleUnit u) { return u == AngleUnit::degrees ? wrap180(r) : r + 0.0; }

/// A heading once rounded: on_circle, or with heading360 a value that
/// rounded to 360 is 0, the same direction (the double nearest 2 pi is
/// below it).
inline double on_heading(double r, const Units& units) {
  if (!units.heading360) return on_circle(r, units.out);
  return units.out == AngleUnit::degrees && r == 360 ? 0.0 : r + 0.0;
}

}  // namespace aeroframe::extended
