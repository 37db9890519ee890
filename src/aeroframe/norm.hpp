// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): Euclidean norms without spurious overflow or
// underflow, the one place where the library forms them from user data.
//
// Two kinds, for two uses:
// - scaled(): the plain formula sqrt(x0^2 + x1^2 + ...), summed left to
//   right as Eigen's norm() does, on the components scaled by a power of two
//   (exact) when the plain sums could overflow or lose bits to underflow.
//   For components in [2^-500, 2^500] nothing is scaled, so the results are
//   those of the plain formula to the bit; outside, they are what the plain
//   formula would give with an unbounded exponent range.  For directions
//   (a quaternion, an axis divided by its norm).
// - norm(): the correctly rounded norm, for magnitudes that are outputs
//   (an airspeed).  glibc's hypot is not correctly rounded (2.36: about 2
//   results in 1000 are 1 ulp off), and libstdc++'s 3-argument std::hypot
//   divides each component by the largest one (a rounding each), so neither
//   is used for them.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace aeroframe::detail {

/// Components scaled by 2^k, and the plain norm of the scaled components:
/// |x| = norm * 2^-k.
template <std::size_t N>
struct Scaled {
  std::array<double, N> x;
  double norm;  ///< sqrt(sum of x[i]^2), plain, of the scaled components
  int k;        ///< 0 when the components are in the plain range
};

/// @param x finite components (not checked).
/// @return x scaled by 2^k (k = 0 when max |x_i| is in [2^-500, 2^500],
///   else so that max |x_i| * 2^k is in [1, 2)), and its plain norm; for
///   x = 0, k = 0 and norm = 0.
template <std::size_t N>
Scaled<N> scaled(const std::array<double, N>& x) {
  double m = 0;
  for (double v : x) m = std::fmax(m, std::fabs(v));
  Scaled<N> s{};
  s.k = (m == 0 || (m >= 0x1p-500 && m <= 0x1p500)) ? 0 : -std::ilogb(m);
  double sum = 0;
  for (std::size_t i = 0; i < N; ++i) {
    s.x[i] = s.k == 0 ? x[i] : std::ldexp(x[i], s.k);
    sum += s.x[i] * s.x[i];
  }
  s.norm = std::sqrt(sum);
  return s;
}

/// The correctly rounded sqrt(x0^2 + ... + x_{N-1}^2): the components are
/// scaled by a power of two into [1, 2) (exact, except that a component
/// below 2^-1022 times the largest one loses bits it cannot contribute),
/// their squares summed exactly in two parts (fma), and the square root
/// taken with one Newton correction.  The result before its final rounding
/// is within about 2^-100 of the norm, so it rounds correctly unless the
/// norm lies that close to a midpoint between two doubles (a norm exactly
/// at a midpoint, which only constructed Pythagorean inputs reach, may
/// round either way).  A subnormal result is rounded once, to its own grid.
/// @param x finite components (not checked).
/// @return the norm; +inf only when it exceeds the largest double.
template <std::size_t N>
double norm(const std::array<double, N>& x) {
  double m = 0;
  for (double v : x) m = std::fmax(m, std::fabs(v));
  if (m == 0) return 0;
  const int k = -std::ilogb(m);
  double hi = 0, lo = 0;
  for (double v : x) {
    const double a = std::ldexp(v, k);
    const double p = a * a, e = std::fma(a, a, -p);  // a^2 = p + e exactly
    const double s = hi + p, bb = s - hi;             // two-sum: hi + p = s + t
    const double t = (hi - (s - bb)) + (p - bb);
    hi = s;
    lo += t + e;
  }
  const double r = std::sqrt(hi);                 // hi in [1, 4N)
  const double d = (std::fma(-r, r, hi) + lo) / (2 * r);  // hi - r^2 is exact
  const double scaled_norm = r + d;
  double n = std::ldexp(scaled_norm, -k);
  if (n < std::numeric_limits<double>::min()) {
    // ldexp rounded r + d a second time, to the subnormal grid: decide that
    // rounding from r + d itself, whose error is far below the grid step h
    constexpr double tiny = std::numeric_limits<double>::denorm_min();
    const double h = std::ldexp(tiny, k), back = std::ldexp(n, k);
    const double off = (r - back) + d;  // r - back is exact
    const bool odd = std::fmod(std::ldexp(n, 1074), 2) == 1;
    if (off > h / 2 || (off == h / 2 && odd)) n += tiny;
    else if (off < -h / 2 || (off == -h / 2 && odd)) n -= tiny;
  }
  return n;
}

}  // namespace aeroframe::detail
