// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): each form of a GivenRotation (given_rotation.hpp)
// evaluated as a matrix and as a unit quaternion, for any number type of the
// extended evaluation (extended/rounding.hpp), so that whoever takes a
// rotation as given (GivenRotation's own methods, and the conversions,
// rates and transfers that take an attitude as a rotation) evaluates it
// from what was given and rounds once.  Conventions: representations.hpp's.
#pragma once

#include <array>
#include <cstddef>

#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/units.hpp"
#include "aeroframe/given_rotation.hpp"

namespace aeroframe::extended {

namespace forms {

template <class R>
using B = Bounded<R>;

// axis / |axis|, from the axis scaled by a power of two (exact).
template <class R>
AEROFRAME_EXT_INLINE std::array<B<R>, 3> unit_axis(const std::array<double, 3>& axis) {
  const int k = scale_of(axis);
  std::array<B<R>, 3> x;
  for (std::size_t i = 0; i < 3; ++i) x[i] = B<R>(times_pow2(axis[i], k));
  const B<R> n = sqrt((x[0] * x[0] + x[1] * x[1]) + x[2] * x[2]);
  for (B<R>& v : x) v = v / n;
  return x;
}

// (cos(a/2), sin(a/2) n) for the unit axis n and a/2 in degrees (a bounded
// value, or a given angle: AngleOf).
template <class R, class Angle>
  requires AngleOf<Angle, R>
AEROFRAME_EXT_INLINE Q4<R> turn_about(const std::array<B<R>, 3>& n, const Angle& half) {
  B<R> s, c;
  sincosd(half, s, c);
  return {c, s * n[0], s * n[1], s * n[2]};
}

// The matrix of a turn by a degrees about the unit axis n, by Rodrigues:
// T = cos a I + (1 - cos a) n n^T - sin a [n]x (passive), with 1 - cos a
// = 2 sin^2(a/2).  From the angle itself rather than through the
// quaternion, whose products cancel where an element is small (at a = 90
// the diagonal element n_i^2 would come out of 1/2 - 1/2 (1 - n_i^2)).
template <class R, class Angle>
  requires AngleOf<Angle, R>
AEROFRAME_EXT_INLINE M3<R> rodrigues(const std::array<B<R>, 3>& n, const Angle& angle, const Angle& half) {
  B<R> s, c, sh, ch;
  sincosd(angle, s, c);
  sincosd(half, sh, ch);
  const B<R> k = B<R>(2.0) * (sh * sh);
  M3<R> T;
  for (int i = 0; i < 3; ++i) T(i, i) = c + k * (n[i] * n[i]);
  const B<R> k01 = k * (n[0] * n[1]), k02 = k * (n[0] * n[2]), k12 = k * (n[1] * n[2]);
  T(0, 1) = k01 + s * n[2];
  T(1, 0) = k01 - s * n[2];
  T(0, 2) = k02 - s * n[1];
  T(2, 0) = k02 + s * n[1];
  T(1, 2) = k12 + s * n[0];
  T(2, 1) = k12 - s * n[0];
  return T;
}

// The angle of a rotation vector, |r|, and its unit axis, from r scaled
// by 2^k and back (exact).
template <class R>
AEROFRAME_EXT_INLINE void angle_and_axis(const RotationVector& rv, B<R>& angle, std::array<B<R>, 3>& n) {
  const std::array<double, 3> r = {rv.r.x(), rv.r.y(), rv.r.z()};
  const int k = scale_of(r);
  for (std::size_t i = 0; i < 3; ++i) n[i] = B<R>(times_pow2(r[i], k));
  const B<R> norm = sqrt((n[0] * n[0] + n[1] * n[1]) + n[2] * n[2]);
  angle = times_pow2(norm, -k);
  for (B<R>& v : n) v = v / norm;
}

// quat2dcm of a quaternion that is unit in exact arithmetic.
template <class R>
AEROFRAME_EXT_INLINE M3<R> matrix_of(const Q4<R>& q) {
  const B<R> &a = q[0], &b = q[1], &c = q[2], &d = q[3];
  const B<R> aa = a * a, bb = b * b, cc = c * c, dd = d * d, two(2.0);
  M3<R> T;
  T(0, 0) = (aa + bb) - (cc + dd);
  T(0, 1) = two * (b * c + a * d);
  T(0, 2) = two * (b * d - a * c);
  T(1, 0) = two * (b * c - a * d);
  T(1, 1) = (aa - bb) + (cc - dd);
  T(1, 2) = two * (c * d + a * b);
  T(2, 0) = two * (b * d + a * c);
  T(2, 1) = two * (c * d - a * b);
  T(2, 2) = (aa - bb) - (cc - dd);
  return T;
}

}  // namespace forms

/// The matrix of what was given, its angles in `in`.
template <class R>
struct MatrixOf {
  AngleUnit in;
  AEROFRAME_EXT_INLINE M3<R> operator()(const Turns& t) const { return chain_matrix<R>(t, in); }
  AEROFRAME_EXT_INLINE M3<R> operator()(const Mat3& T) const { return exact<R>(T); }
  AEROFRAME_EXT_INLINE M3<R> operator()(const Quaternion& q) const {
    return forms::matrix_of<R>(unit_quaternion<R>({q.q0, q.q1, q.q2, q.q3}));
  }
  AEROFRAME_EXT_INLINE M3<R> operator()(const AxisAngle& aa) const {
    const auto angle = given<R>(aa.angle, in);
    return forms::rodrigues<R>(forms::unit_axis<R>({aa.axis.x(), aa.axis.y(), aa.axis.z()}), angle, halved(angle));
  }
  AEROFRAME_EXT_INLINE M3<R> operator()(const RotationVector& rv) const {
    Bounded<R> r;
    std::array<Bounded<R>, 3> n;
    forms::angle_and_axis<R>(rv, r, n);
    const auto angle = given(r, in);
    return forms::rodrigues<R>(n, angle, halved(angle));
  }
  // left * (T or T^T) * right, each factor evaluated from what was given
  AEROFRAME_EXT_INLINE M3<R> operator()(const GivenRotation::Product& p) const {
    M3<R> T = visit_middle(p.middle);
    if (p.transposed) T = transpose(T);
    if (p.right.count > 0) T = T * chain_matrix<R>(p.right, in);
    if (p.left.count > 0) T = chain_matrix<R>(p.left, in) * T;
    return T;
  }

 private:
  AEROFRAME_EXT_INLINE M3<R> visit_middle(const GivenRotation::Middle& m) const {
    switch (m.index()) {
      case 0: return (*this)(*std::get_if<0>(&m));
      case 1: return (*this)(*std::get_if<1>(&m));
      case 2: return (*this)(*std::get_if<2>(&m));
      default: return (*this)(*std::get_if<3>(&m));
    }
  }
};

/// The quaternion of what was given (not yet canonical: q0 may be < 0), its
/// angles in `in`.
template <class R>
struct QuaternionOf {
  AngleUnit in;
  AEROFRAME_EXT_INLINE Q4<R> operator()(const Turns& t) const { return quaternion(chain_matrix<R>(t, in)); }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const Mat3& T) const { return quaternion(exact<R>(T)); }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const Quaternion& q) const {
    return unit_quaternion<R>({q.q0, q.q1, q.q2, q.q3});
  }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const AxisAngle& aa) const {
    return forms::turn_about<R>(forms::unit_axis<R>({aa.axis.x(), aa.axis.y(), aa.axis.z()}),
                                halved(given<R>(aa.angle, in)));
  }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const RotationVector& rv) const {
    Bounded<R> angle;
    std::array<Bounded<R>, 3> n;
    forms::angle_and_axis<R>(rv, angle, n);
    return forms::turn_about<R>(n, halved(given(angle, in)));
  }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const GivenRotation::Product& p) const {
    return quaternion(MatrixOf<R>{in}(p));
  }
};

/// std::visit by a switch: direct calls, which the first tier's flatten
/// compiles into it (std::visit's table of pointers would leave them out of
/// line, at the baseline, with calls to fma).
template <class F>
AEROFRAME_EXT_INLINE auto visit_form(const F& f, const GivenRotation::Form& form) {
  switch (form.index()) {
    case 0: return f(*std::get_if<0>(&form));
    case 1: return f(*std::get_if<1>(&form));
    case 2: return f(*std::get_if<2>(&form));
    case 3: return f(*std::get_if<3>(&form));
    case 4: return f(*std::get_if<4>(&form));
    default: return f(*std::get_if<5>(&form));
  }
}

/// The matrix of a given rotation, evaluated from what was given (its
/// angles in g.units().in).
template <class R>
AEROFRAME_EXT_INLINE M3<R> matrix_of(const GivenRotation& g) {
  return visit_form(MatrixOf<R>{g.units().in}, g.given());
}

/// Whether g.quaternion() is the negative of the quaternion QuaternionOf
/// evaluates (canonical()'s sign rule, decided on the rounded components,
/// as GivenRotation decides it).  given_rotation.cpp.
bool canonical_flip(const GivenRotation& g);

/// The unit quaternion of a given rotation, negated with `flip`
/// (canonical_flip(g): the sign of g.quaternion()).
template <class R>
AEROFRAME_EXT_INLINE Q4<R> canonical_quaternion_of(const GivenRotation& g, bool flip) {
  Q4<R> q = visit_form(QuaternionOf<R>{g.units().in}, g.given());
  if (flip)
    for (Bounded<R>& x : q) x = -x;
  return q;
}

}  // namespace aeroframe::extended
