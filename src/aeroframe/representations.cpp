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
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/norm.hpp"

namespace aeroframe {

namespace {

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

// The conversions between representations are those of GivenRotation
// (given_rotation.hpp): each evaluated from its input and rounded once.

Mat3 matrix(const Quaternion& q) { return GivenRotation(q).matrix(); }

void check_unit(const Quaternion& q, double tol) {
  const detail::Scaled<4> s = detail::scaled(checked(q));
  const double n = std::ldexp(s.norm, -s.k);  // |q|: +inf only beyond the largest double
  if (!(std::fabs(n - 1) <= tol)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "quaternion is not a unit quaternion: |q| = %.10g, off by %.3g, more than the tolerance %.3g",
                  n, n - 1, tol);
    throw Error(buf, Error::Parameter::tolerance);
  }
}

Quaternion normalised(const Quaternion& q, double tol) {
  check_unit(q, tol);
  return GivenRotation(q).quaternion();
}

Quaternion unit(const Quaternion& q) { return GivenRotation(q).quaternion(); }

Quaternion quaternion(const AxisAngle& aa) { return GivenRotation(aa).quaternion(); }

AxisAngle axis_angle(const Quaternion& q) { return GivenRotation(q).axis_angle(); }

Quaternion quaternion(const RotationVector& rv) { return GivenRotation(rv).quaternion(); }

RotationVector rotation_vector(const Quaternion& q) { return GivenRotation(q).rotation_vector(); }

}  // namespace aeroframe
