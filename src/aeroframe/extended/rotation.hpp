// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): the rotation formulas of rotation.hpp and
// representations.hpp written once for any number type of the extended
// evaluation (extended/rounding.hpp): the passive elementary matrices,
// their products, the Euler angles of a matrix and its quaternion.  The
// conventions are those of rotation.hpp (doc/conventions.md §2).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

#include "aeroframe/extended/bounded.hpp"
#include "aeroframe/extended/quick.hpp"
#include "aeroframe/extended/trig.hpp"
#include "aeroframe/extended/units.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe::extended {

template <class R>
struct M3 {
  Bounded<R> m[3][3];
  Bounded<R>& operator()(int i, int j) { return m[i][j]; }
  const Bounded<R>& operator()(int i, int j) const { return m[i][j]; }
};

template <class R>
M3<R> identity() {
  M3<R> M;
  for (int i = 0; i < 3; ++i) M(i, i) = Bounded<R>(1.0);
  return M;
}

template <class R>
M3<R> exact(const Mat3& T) {
  M3<R> M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = Bounded<R>(T(i, j));
  return M;
}

template <class R>
M3<R> transpose(const M3<R>& A) {
  M3<R> M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = A(j, i);
  return M;
}

template <class R>
M3<R> operator*(const M3<R>& A, const M3<R>& B) {
  M3<R> M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = (A(i, 0) * B(0, j) + A(i, 1) * B(1, j)) + A(i, 2) * B(2, j);
  return M;
}

/// T_axis(axis, angle) M, formed as the two rows it mixes: row j becomes
/// c row_j + s row_k and row k becomes c row_k - s row_j, (j, k) the
/// cyclic successors of the axis; the axis's own row is unchanged.
/// An angle argument: a bounded value in degrees, or a given angle
/// (extended/units.hpp); either has a sincosd.
template <class A, class R>
concept AngleOf = std::same_as<A, Bounded<R>> || std::same_as<A, GivenAngle<R>>;

template <class R, class Angle>
  requires AngleOf<Angle, R>
M3<R> turned(Axis axis, const Angle& angle, const M3<R>& A) {
  Bounded<R> s, c;
  sincosd(angle, s, c);
  const int i = static_cast<int>(axis), j = (i + 1) % 3, k = (i + 2) % 3;
  M3<R> M;
  for (int n = 0; n < 3; ++n) {
    M(i, n) = A(i, n);
    M(j, n) = c * A(j, n) + s * A(k, n);
    M(k, n) = c * A(k, n) - s * A(j, n);
  }
  return M;
}

/// T_axis(axis, angle).
template <class R, class Angle>
  requires AngleOf<Angle, R>
M3<R> axis_matrix(Axis axis, const Angle& angle) {
  Bounded<R> s, c;
  sincosd(angle, s, c);
  const int i = static_cast<int>(axis), j = (i + 1) % 3, k = (i + 2) % 3;
  M3<R> M;
  M(i, i) = Bounded<R>(1.0);
  M(j, j) = c;
  M(j, k) = s;
  M(k, j) = -s;
  M(k, k) = c;
  return M;
}

/// Tx(a3) Ty(a2) Tz(a1) written out (T_b0 for psi theta phi, T_a0 for chi gamma mu).
template <class R, class Angle>
  requires AngleOf<Angle, R>
M3<R> zyx_matrix(const Angle& a1, const Angle& a2, const Angle& a3) {
  Bounded<R> s1, c1, s2, c2, s3, c3;
  sincosd(a1, s1, c1);
  sincosd(a2, s2, c2);
  sincosd(a3, s3, c3);
  const Bounded<R> s2c1 = s2 * c1, s2s1 = s2 * s1;
  M3<R> M;
  M(0, 0) = c2 * c1;
  M(0, 1) = c2 * s1;
  M(0, 2) = -s2;
  M(1, 0) = s3 * s2c1 - c3 * s1;
  M(1, 1) = s3 * s2s1 + c3 * c1;
  M(1, 2) = s3 * c2;
  M(2, 0) = c3 * s2c1 + s3 * s1;
  M(2, 1) = c3 * s2s1 - s3 * c1;
  M(2, 2) = c3 * c2;
  return M;
}

/// The matrix of a chain: T = T_axis(turn[0]) T_axis(turn[1]) ..., the
/// rightmost first; the angles in u.
template <class R>
M3<R> chain_matrix(const Turns& t, AngleUnit u = AngleUnit::degrees) {
  if (t.count == 0) return identity<R>();
  M3<R> M = axis_matrix<R>(t.turn[t.count - 1].axis, given<R>(t.turn[t.count - 1].angle, u));
  for (int n = t.count - 2; n >= 0; --n) M = turned<R>(t.turn[n].axis, given<R>(t.turn[n].angle, u), M);
  return M;
}

/// {angle1, angle2, angle3, lock (1 or 0)} of seq for the passive T, as
/// rotation.cpp documents them: the extraction works on R = T^T, the
/// intrinsic product R_i(a1) R_j(a2) R_k(a3), by the classic formulas
/// (Shoemake, Graphics Gems IV) with the parity sign s of (i, j, third
/// axis).  angle1 and angle3 in [-180, 180], for wrap180 after rounding.
template <class R>
std::array<Bounded<R>, 4> euler_angles(const M3<R>& T, Sequence seq, GimbalPolicy policy, double tol) {
  const M3<R> A = transpose(T);
  auto sgn = [](int s, const Bounded<R>& x) { return s > 0 ? x : -x; };
  auto parity = [](int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; };
  const int i = static_cast<int>(seq.axes[0]);
  const int j = static_cast<int>(seq.axes[1]);
  const int m = 3 - i - j;  // the axis that is neither i nor j
  const int s = parity(i, j);
  Bounded<R> a1, a2, a3, lock_measure;  // cos a2 (Tait-Bryan) or sin a2 (proper), >= 0
  if (!seq.proper()) {
    const int k = m;
    lock_measure = sqrt(A(i, i) * A(i, i) + A(i, j) * A(i, j));
    a2 = atan2d(sgn(s, A(i, k)), lock_measure);
    a1 = atan2d(sgn(-s, A(j, k)), A(k, k));
    a3 = atan2d(sgn(-s, A(i, j)), A(i, i));
  } else {
    lock_measure = sqrt(A(i, j) * A(i, j) + A(i, m) * A(i, m));
    a2 = atan2d(lock_measure, A(i, i));
    a1 = atan2d(A(j, i), sgn(-s, A(m, i)));
    a3 = atan2d(A(i, j), sgn(s, A(i, m)));
  }
  const bool lock = to_long_double(lock_measure.v) <= tol;
  if (lock) {
    // Only a1 ± a3 is defined.  With a3 = 0, R = R_i(a1) R_j(a2) and its
    // column j is R_i(a1) e_j = e_j cos a1 + s e_m sin a1.  With a1 = 0,
    // R = R_j(a2) R_k(a3) and its row j is e_j^T R_k(a3), whose m-th
    // element is -s' sin a3 with s' the parity of (k, j, m).
    if (policy == GimbalPolicy::zero_last) {
      a3 = Bounded<R>(0.0);
      a1 = atan2d(sgn(s, A(m, j)), A(j, j));
    } else {
      const int k = static_cast<int>(seq.axes[2]);
      const int o = 3 - k - j;
      a1 = Bounded<R>(0.0);
      a3 = atan2d(sgn(-parity(k, j), A(j, o)), A(j, j));
    }
  }
  return {a1, a2, a3, Bounded<R>(lock ? 1.0 : 0.0)};
}

/// The unit quaternion of T, q0 >= 0 (canonical's sign is the caller's):
/// with the largest of 4 q0^2, 4 q1^2 ... known as r^2 / 4, each other
/// component is a sum or difference of two elements over r, and the four
/// are divided by their norm.
template <class R>
std::array<Bounded<R>, 4> quaternion(const M3<R>& T) {
  using B = Bounded<R>;
  const B one(1.0), two(2.0), four(4.0);
  const B t = (T(0, 0) + T(1, 1)) + T(2, 2);
  const long double d[4] = {to_long_double(t.v), to_long_double(T(0, 0).v), to_long_double(T(1, 1).v),
                            to_long_double(T(2, 2).v)};
  const int best = static_cast<int>(std::max_element(d, d + 4) - d);
  std::array<B, 4> q;
  if (best == 0) {
    const B r = sqrt(one + t) * two;  // 4 q0
    q = {r / four, (T(1, 2) - T(2, 1)) / r, (T(2, 0) - T(0, 2)) / r, (T(0, 1) - T(1, 0)) / r};
  } else if (best == 1) {
    const B r = sqrt(one + two * T(0, 0) - t) * two;  // 4 |q1|
    q = {(T(1, 2) - T(2, 1)) / r, r / four, (T(0, 1) + T(1, 0)) / r, (T(0, 2) + T(2, 0)) / r};
  } else if (best == 2) {
    const B r = sqrt(one + two * T(1, 1) - t) * two;
    q = {(T(2, 0) - T(0, 2)) / r, (T(0, 1) + T(1, 0)) / r, r / four, (T(1, 2) + T(2, 1)) / r};
  } else {
    const B r = sqrt(one + two * T(2, 2) - t) * two;
    q = {(T(0, 1) - T(1, 0)) / r, (T(0, 2) + T(2, 0)) / r, (T(1, 2) + T(2, 1)) / r, r / four};
  }
  const B n = sqrt(((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2]) + q[3] * q[3]);
  for (B& x : q) x = x / n;
  return q;
}

/// A k for which the components times 2^k have squares that neither
/// overflow nor underflow in double-double: 0 where max |x_i| is in
/// [2^-400, 2^400] (no scaling), else the k that brings it into [1, 2).
template <std::size_t N>
int scale_of(const std::array<double, N>& x) {
  double m = 0;
  for (double v : x) m = std::fmax(m, std::fabs(v));
  return m == 0 || (m >= 0x1p-400 && m <= 0x1p400) ? 0 : -std::ilogb(m);
}

/// A quaternion's four components, each with its bound.
template <class R>
using Q4 = std::array<Bounded<R>, 4>;

/// q / |q| for a quaternion (q0, q1, q2, q3) of any non-zero size, its
/// sign kept: the components scaled by a power of two (exact), then
/// divided by their norm.
template <class R>
AEROFRAME_EXT_INLINE Q4<R> unit_quaternion(const std::array<double, 4>& q) {
  const int k = scale_of(q);
  Q4<R> x;
  for (std::size_t i = 0; i < 4; ++i) x[i] = Bounded<R>(times_pow2(q[i], k));
  const Bounded<R> n = sqrt(((x[0] * x[0] + x[1] * x[1]) + x[2] * x[2]) + x[3] * x[3]);
  for (Bounded<R>& v : x) v = v / n;
  return x;
}

/// Whether an Euler sequence's first angle is a heading: a first rotation
/// about z (zyx: psi), which units.heading360 puts in [0, 360).
inline bool heading_first(Sequence seq) { return seq.axes[0] == Axis::z; }

/// euler_angles' results in units.out (the lock flag as it is).
template <class R>
std::array<Bounded<R>, 4> euler_in_units(const std::array<Bounded<R>, 4>& a, Sequence seq, const Units& units) {
  return {heading_first(seq) ? returned_heading(a[0], units) : returned(a[0], units.out), returned(a[1], units.out),
          returned(a[2], units.out), a[3]};
}

/// The rounded results of euler_in_units: angle1 and angle3 on the circle
/// (a -180 rounded is 180), angle1 as a heading where it is one.
inline EulerAngles euler_rounded(const std::array<double, 4>& a, Sequence seq, const Units& units) {
  return {heading_first(seq) ? on_heading(a[0], units) : on_circle(a[0], units.out), a[1] + 0.0,
          on_circle(a[2], units.out), a[3] != 0};
}

}  // namespace aeroframe::extended
