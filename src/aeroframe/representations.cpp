// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/representations.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/norm.hpp"

namespace aeroframe {

namespace {

constexpr const char* no_direction = "quaternion (0, 0, 0, 0) has no direction";

// The components of q, each finite.
std::array<double, 4> checked(const Quaternion& q) {
  const std::array<double, 4> c = {q.q0, q.q1, q.q2, q.q3};
  for (double v : c)
    if (!std::isfinite(v)) throw Error("quaternion has a non-finite component");
  return c;
}

}  // namespace

Quaternion canonical(const Quaternion& q) {
  bool flip = q.q0 < 0;
  if (q.q0 == 0) {  // a half turn: q and -q both have q0 = 0
    const double v[3] = {q.q1, q.q2, q.q3};
    int big = 0;
    for (int k = 1; k < 3; ++k)
      if (std::fabs(v[k]) > std::fabs(v[big])) big = k;
    flip = v[big] < 0;
  }
  // + 0.0 turns -0 into 0, so that the output never shows "-0"
  if (flip) return {-q.q0 + 0.0, -q.q1 + 0.0, -q.q2 + 0.0, -q.q3 + 0.0};
  return {q.q0 + 0.0, q.q1 + 0.0, q.q2 + 0.0, q.q3 + 0.0};
}

namespace {

template <class F>
Quaternion rounded_quaternion(const F& matrix_of) {
  const auto q = extended::round_once<4>([&](auto zero) { return extended::quaternion(matrix_of(zero)); });
  return canonical({q[0], q[1], q[2], q[3]});
}

}  // namespace

Quaternion quaternion(const Mat3& T) {
  return rounded_quaternion([&](auto zero) { return extended::exact<decltype(zero.v)>(T); });
}

Quaternion quaternion(const Turns& t) {
  return rounded_quaternion([&](auto zero) { return extended::chain_matrix<decltype(zero.v)>(t); });
}

Mat3 matrix(const Quaternion& q) {
  // quat2dcm of q / |q|: the division by |q|^2 takes out the rounding of a
  // unit quaternion's components, so that (sqrt 0.5, sqrt 0.5, 0, 0) -- each
  // rounded up -- still gives 1 and 0, not 1.0000000000000002.  T is the
  // same for q and 2^k q, so q far from unit size is scaled by a power of
  // two (exact) first; a unit-size one is used as it is.
  const detail::Scaled<4> s = detail::scaled(checked(q));
  if (s.norm == 0) throw Error(no_direction);
  const double a = s.x[0], b = s.x[1], c = s.x[2], d = s.x[3];
  const double k = 1 / (a * a + b * b + c * c + d * d);
  Mat3 T;
  T << a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c),
       2 * (b * c - a * d), a * a - b * b + c * c - d * d, 2 * (c * d + a * b),
       2 * (b * d + a * c), 2 * (c * d - a * b), a * a - b * b - c * c + d * d;
  return T * k;
}

Quaternion normalised(const Quaternion& q, double tol) {
  const detail::Scaled<4> s = detail::scaled(checked(q));
  const double n = std::ldexp(s.norm, -s.k);  // |q|: +inf only beyond the largest double
  if (!(std::fabs(n - 1) <= tol)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "quaternion is not a unit quaternion: |q| = %.10g, off by %.3g, more than the tolerance %.3g",
                  n, n - 1, tol);
    throw Error(buf, Error::Parameter::tolerance);
  }
  return canonical({s.x[0] / s.norm, s.x[1] / s.norm, s.x[2] / s.norm, s.x[3] / s.norm});
}

Quaternion unit(const Quaternion& q) {
  const detail::Scaled<4> s = detail::scaled(checked(q));
  if (s.norm == 0) throw Error(no_direction);
  return canonical({s.x[0] / s.norm, s.x[1] / s.norm, s.x[2] / s.norm, s.x[3] / s.norm});
}

namespace {

// (cos(a/2), sin(a/2) n) for a unit axis n, in exact degree trigonometry
// (so a half turn has q0 = 0 exactly).
Quaternion about(const Vec3& n, double angle) {
  double s, c;
  sincosd(angle / 2, s, c);
  return canonical({c, s * n.x(), s * n.y(), s * n.z()});
}

}  // namespace

Quaternion quaternion(const AxisAngle& aa) {
  if (!aa.axis.allFinite() || !std::isfinite(aa.angle)) throw Error("axis-angle has a non-finite component");
  // scaled by a power of two where |axis|^2 would overflow or underflow
  const detail::Scaled<3> s = detail::scaled<3>({aa.axis.x(), aa.axis.y(), aa.axis.z()});
  if (s.norm == 0) throw Error("axis-angle: the axis (0, 0, 0) has no direction");
  return about(Vec3(s.x[0], s.x[1], s.x[2]) / s.norm, aa.angle);
}

AxisAngle axis_angle(const Quaternion& q) {
  const Quaternion c = canonical(q);
  const detail::Scaled<3> v = detail::scaled<3>({c.q1, c.q2, c.q3});  // |v| = sin(a/2) = v.norm 2^-k
  if (v.norm == 0) return {Vec3(1, 0, 0), 0};
  const Vec3 axis = Vec3(v.x[0], v.x[1], v.x[2]) / v.norm;
  // atan2 needs only the ratio |v| / q0: both scaled by 2^k
  if (v.k <= 1000 || !(c.q0 >= 0.5)) {
    const double q0 = std::ldexp(c.q0, v.k);
    if (std::isfinite(q0)) return {axis, 2 * atan2d(v.norm, q0)};
  }
  // |v| < 2^-1000 and q0 >= 0.5 (a unit quaternion): atan2 is the ratio
  // itself, and its radians would be subnormal, with few bits; formed at
  // scale and scaled back once, the angle keeps them
  return {axis, std::ldexp(2 * to_degrees(v.norm / c.q0), -v.k)};
}

Quaternion quaternion(const RotationVector& rv) {
  if (!rv.r.allFinite()) throw Error("rotation vector has a non-finite component");
  const detail::Scaled<3> s = detail::scaled<3>({rv.r.x(), rv.r.y(), rv.r.z()});
  if (s.norm == 0) return {1, 0, 0, 0};
  const double a = std::ldexp(s.norm, -s.k);  // the angle, degrees
  if (!std::isfinite(a)) throw Error("rotation vector: the angle |r| is more than the largest double");
  if (a >= 0x1p-1000) return about(Vec3(s.x[0], s.x[1], s.x[2]) / s.norm, a);
  // a / 2 in radians is below 2^-1005: sin is the angle, cos is 1, so that
  // q_i = sin(a/2) r_i / a = r_i (pi / 360), formed at scale (a/2 and its
  // radians would be subnormal, with few bits)
  return canonical({1, std::ldexp(to_radians(s.x[0]), -s.k - 1), std::ldexp(to_radians(s.x[1]), -s.k - 1),
                    std::ldexp(to_radians(s.x[2]), -s.k - 1)});
}

RotationVector rotation_vector(const Quaternion& q) {
  const AxisAngle aa = axis_angle(q);
  if (aa.angle == 0) return {Vec3::Zero()};
  return {aa.axis * aa.angle};
}

}  // namespace aeroframe
