// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): double-double numbers, hi + lo with |lo| <=
// ulp(hi) / 2, about 106 bits.  The second tier of the extended evaluation
// (extended/rounding.hpp): slower than the first (quick.hpp), used for the
// few values the first cannot round with certainty.
//
// Error-free transformations of Knuth (two_sum) and Dekker (split,
// two_prod; the second tier is compiled for the baseline x86-64, which
// has no fused multiply-add).  Each operation
// below is within 2^-104 |result| of the exact operation on its operands
// (the accurate sum of Shewchuk and Bailey's QD library, not the sloppy
// one that loses everything to cancellation).  Components must stay below
// 2^995, where Dekker's split would overflow: callers fall back to the
// first tier when a result is not finite.
#pragma once

#include <cmath>

/// Forced inlining for the small operations of the extended evaluation:
/// the compiler otherwise leaves some as calls, which cost more than them.
#define AEROFRAME_EXT_INLINE inline __attribute__((always_inline))

namespace aeroframe::extended {

struct DoubleDouble {
  double hi = 0, lo = 0;
  constexpr DoubleDouble() = default;
  constexpr DoubleDouble(double h) : hi(h) {}  // NOLINT: every double is one exactly
  constexpr DoubleDouble(int h) : hi(h) {}  // NOLINT: small constants
  constexpr DoubleDouble(double h, double l) : hi(h), lo(l) {}
  explicit DoubleDouble(long double x) : hi(static_cast<double>(x)), lo(static_cast<double>(x - hi)) {}
  /// The double nearest hi + lo: one rounding of the exact sum.
  explicit operator double() const { return hi + lo; }
  explicit operator long double() const { return static_cast<long double>(hi) + lo; }
};

namespace dd {

AEROFRAME_EXT_INLINE DoubleDouble two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
AEROFRAME_EXT_INLINE DoubleDouble quick_two_sum(double a, double b) {  // |a| >= |b|
  const double s = a + b;
  return {s, b - (s - a)};
}
AEROFRAME_EXT_INLINE void split(double a, double& hi, double& lo) {
  const double t = 134217729.0 * a;  // 2^27 + 1
  hi = t - (t - a);
  lo = a - hi;
}
AEROFRAME_EXT_INLINE DoubleDouble two_prod(double a, double b) {
  const double p = a * b;
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

}  // namespace dd

inline DoubleDouble operator+(DoubleDouble a, DoubleDouble b) {
  DoubleDouble s = dd::two_sum(a.hi, b.hi);
  const DoubleDouble t = dd::two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = dd::quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return dd::quick_two_sum(s.hi, s.lo);
}
inline DoubleDouble operator-(DoubleDouble a) { return {-a.hi, -a.lo}; }
inline DoubleDouble operator-(DoubleDouble a, DoubleDouble b) { return a + -b; }
inline DoubleDouble operator*(DoubleDouble a, DoubleDouble b) {
  DoubleDouble p = dd::two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return dd::quick_two_sum(p.hi, p.lo);
}
inline DoubleDouble operator/(DoubleDouble a, DoubleDouble b) {
  // three quotient digits: each step takes the remainder exactly enough
  const double q1 = a.hi / b.hi;
  DoubleDouble r = a - b * q1;
  const double q2 = r.hi / b.hi;
  r = r - b * q2;
  const double q3 = r.hi / b.hi;
  return dd::quick_two_sum(q1, q2) + q3;
}
inline DoubleDouble sqrt(DoubleDouble a) {
  if (a.hi <= 0) return {std::sqrt(a.hi), 0};
  const double s = std::sqrt(a.hi);  // one Newton step doubles its 53 bits
  return dd::two_sum(s, 0) + (a - dd::two_prod(s, s)) / (2 * s);
}
inline double magnitude(DoubleDouble a) { return std::fabs(a.hi); }
inline bool operator<(DoubleDouble a, DoubleDouble b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
inline bool operator>(DoubleDouble a, DoubleDouble b) { return b < a; }
inline bool operator<=(DoubleDouble a, DoubleDouble b) { return !(b < a); }
inline bool operator==(DoubleDouble a, DoubleDouble b) { return a.hi == b.hi && a.lo == b.lo; }
inline bool signbit(DoubleDouble a) { return std::signbit(a.hi); }

}  // namespace aeroframe::extended
