// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Exact degree trigonometry and angle wrapping.
//
// Every angle in the library is in degrees (rates in degrees per second);
// a program that reads or writes radians converts at its edge.  Arguments are reduced
// exactly with remquo before the conversion to radians, as GeographicLib
// does, so that sind(180) == 0, cosd(90) == 0, sind(30) == 0.5 and
// cosd(45) == sqrt(0.5) hold to the last bit, and never print as 6e-17.
#pragma once

#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <utility>

namespace aeroframe {

/// One degree in radians.
inline constexpr double degree = std::numbers::pi / 180.0;

/// Radians to degrees and back (the only place the factor lives).
/// @param rad an angle in radians.  @return the angle in degrees.
inline constexpr double to_degrees(double rad) { return rad / degree; }
/// @param deg an angle in degrees.  @return the angle in radians.
inline constexpr double to_radians(double deg) { return deg * degree; }

/// sin and cos of x degrees, exact at every multiple of 30 and 45 degrees.
/// Never returns -0.  T is double, or long double where the conversions
/// need the extra bits near a singularity.
/// @param x an angle in degrees, any value (NaN and inf give NaN).
/// @param q set to the quadrant, x = d + 90 q (mod 4).
/// @return d, the remainder.
/// x = d + 90 q with |d| <= 45 (a hair more when x / 90 rounds up), exactly:
/// 90 q is exact for |q| < 2^40, and x - 90 q is exact by Sterbenz's lemma
/// (x and 90 q are within a factor 2 of each other once q != 0).  Cheaper
/// than remquo, which stays the path for huge |x|.
template <std::floating_point T>
inline T reduce90(T x, int& q) {
  if (!(std::fabs(x) < T(1e12))) return std::remquo(x, T(90), &q);
  // round to nearest (even) by adding 1.5 * 2^52 (2^63 for long double),
  // whose ulp is 1; strict IEEE arithmetic keeps (a + m) - m as it is
  constexpr T magic = T(1.5) / std::numeric_limits<T>::epsilon();
  const T n = (x * (T(1) / 90) + magic) - magic;
  q = static_cast<int>(static_cast<long long>(n) & 3);
  return x - 90 * n;
}

/// sin and cos of x degrees at once.
/// @param x degrees, any value; NaN or inf give NaN (no exception: these
///   are the elementary functions, checked by the callers that know what
///   the angle is).
/// @param s, c set to sin x and cos x, never -0.
template <std::floating_point T>
inline void sincosd(T x, T& s, T& c) {
  int q = 0;
  const T d = reduce90(x, q);  // x = d + 90 q exactly
  const T r = d * (std::numbers::pi_v<T> / 180);
  T sr = std::sin(r), cr = std::cos(r);
  if (2 * std::fabs(d) == 90) {
    cr = std::sqrt(T(0.5));
    sr = std::copysign(cr, d);
  } else if (3 * std::fabs(d) == 90) {
    cr = std::sqrt(T(3)) / 2;
    sr = std::copysign(T(0.5), d);
  }
  switch (static_cast<unsigned>(q) & 3u) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
  s += T(0);  // -0 + 0 = +0: no negative zero escapes
  c += T(0);
}

/// @param x degrees.  @return sin x (never -0).
inline double sind(double x) { double s, c; sincosd(x, s, c); return s; }
/// @param x degrees.  @return cos x (never -0).
inline double cosd(double x) { double s, c; sincosd(x, s, c); return c; }

/// atan2 in degrees, exact at multiples of 45 degrees (the argument is
/// folded into the first octant before atan2).
/// @param y, x any values, as for std::atan2.
/// @return the angle of (x, y) in [-180, 180] degrees, never -0.
template <std::floating_point T>
inline T atan2d(T y, T x) {
  int q = 0;
  if (std::fabs(y) > std::fabs(x)) { std::swap(x, y); q = 2; }
  if (std::signbit(x)) { x = -x; ++q; }
  T ang = std::atan2(y, x) / (std::numbers::pi_v<T> / 180);
  switch (q) {
    case 1: ang = std::copysign(T(180), y) - ang; break;
    case 2: ang = 90 - ang; break;
    case 3: ang = -90 + ang; break;
    default: break;
  }
  return ang + T(0);
}
inline double atan2d(double y, double x) { return atan2d<double>(y, x); }

/// asin in degrees; computed through atan2d for accuracy near ±1.
/// @param x in [-1, 1] (outside: NaN).  @return degrees in [-90, 90].
inline double asind(double x) { return atan2d(x, std::sqrt((1 - x) * (1 + x))); }

/// @param x degrees.  @return x reduced to (-180, 180], exactly, never -0.
/// One exact step of 360 covers what the
/// conversions produce (|x| <= 540: x - 360 is exact by Sterbenz's lemma);
/// remainder, also exact, covers the rest.
inline double wrap180(double x) {
  double y = x;
  if (y > 180 && y <= 540) y -= 360;
  else if (y <= -180 && y >= -540) y += 360;
  else if (!(y > -180 && y <= 180)) y = std::remainder(x, 360.0);  // in [-180, 180]
  return (y == -180 ? 180.0 : y) + 0.0;
}

/// @param x degrees.  @return x reduced to [0, 360), never -0.
inline double wrap360(double x) {
  double y = std::remainder(x, 360.0);
  if (y < 0) y += 360;
  return y == 360 ? 0.0 : y + 0.0;  // a tiny negative rounds to 360: it is 0
}

}  // namespace aeroframe
