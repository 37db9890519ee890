// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/quaternion_rates.hpp"

#include <cmath>
#include <cstdio>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

namespace {

// q / |q| with its sign: normalised() checks it and scales it (without
// overflow), and makes it canonical, which kinematics must not
Quaternion unit_attitude(const Quaternion& q, double tol) {
  const Quaternion u = normalised(q, tol);
  const bool flipped = u.q0 * q.q0 + u.q1 * q.q1 + u.q2 * q.q2 + u.q3 * q.q3 < 0;
  return flipped ? Quaternion{-u.q0, -u.q1, -u.q2, -u.q3} : u;
}

}  // namespace

QuaternionRates quaternion_rates(const Quaternion& attitude, const BodyRates& body, double tol) {
  detail::check_finite(body.p, "p");
  detail::check_finite(body.q, "q");
  detail::check_finite(body.r, "r");
  const Quaternion q = unit_attitude(attitude, tol);
  const double w1 = to_radians(body.p), w2 = to_radians(body.q), w3 = to_radians(body.r);
  // 1/2 (q0, v) (x) (0, w) = 1/2 (-v.w, q0 w + v x w)
  return {-0.5 * (q.q1 * w1 + q.q2 * w2 + q.q3 * w3), 0.5 * (q.q0 * w1 + q.q2 * w3 - q.q3 * w2),
          0.5 * (q.q0 * w2 + q.q3 * w1 - q.q1 * w3), 0.5 * (q.q0 * w3 + q.q1 * w2 - q.q2 * w1)};
}

BodyRates body_rates(const Quaternion& attitude, const QuaternionRates& d, double tol) {
  for (double c : {d.q0dot, d.q1dot, d.q2dot, d.q3dot})
    if (!std::isfinite(c)) detail::throw_not_finite("quatdot");
  const Quaternion q = unit_attitude(attitude, tol);
  const double along = q.q0 * d.q0dot + q.q1 * d.q1dot + q.q2 * d.q2dot + q.q3 * d.q3dot;
  const double size = std::sqrt(d.q0dot * d.q0dot + d.q1dot * d.q1dot + d.q2dot * d.q2dot + d.q3dot * d.q3dot);
  if (!(std::fabs(along) <= tol * size)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "q . qdot = %.3g is not 0 (within the tolerance %.3g of |qdot| = %.3g): such a qdot changes |q|, "
                  "which no rotation does",
                  along, tol, size);
    throw Error(buf, Error::Parameter::tolerance);
  }
  // 2 (q0, -v) (x) (d0, d), vector part: 2 (q0 d - d0 v - v x d)
  const double x = q.q0 * d.q1dot - d.q0dot * q.q1 - (q.q2 * d.q3dot - q.q3 * d.q2dot);
  const double y = q.q0 * d.q2dot - d.q0dot * q.q2 - (q.q3 * d.q1dot - q.q1 * d.q3dot);
  const double z = q.q0 * d.q3dot - d.q0dot * q.q3 - (q.q1 * d.q2dot - q.q2 * d.q1dot);
  return {to_degrees(2 * x), to_degrees(2 * y), to_degrees(2 * z)};
}

}  // namespace aeroframe
