// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/quaternion_rates.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/extended/forms.hpp"
#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/extended/units.hpp"
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

// Each result is the double nearest its exact value: q / |q| is taken in
// the extended evaluation, not rounded first, and so is the quaternion of
// psi theta phi (extended/rounding.hpp).

namespace {

template <class R>
using B = extended::Bounded<R>;
using extended::Q4;

// q / |q| rounded, with its sign (unit() makes it canonical, which
// kinematics must not): for the tangent check only.
Quaternion unit_attitude(const Quaternion& q) {
  const Quaternion u = unit(q);
  const bool flipped = u.q0 * q.q0 + u.q1 * q.q1 + u.q2 * q.q2 + u.q3 * q.q3 < 0;
  return flipped ? Quaternion{-u.q0, -u.q1, -u.q2, -u.q3} : u;
}

// The check of q's size (QuaternionSize::unit), and GivenRotation's of a
// quaternion (finite, not 0).
void check_size(const Quaternion& q, double tol, QuaternionSize size) {
  if (size == QuaternionSize::unit) check_unit(q, tol);
  (void)GivenRotation(q);
}

// q / |q| and qdot / |q|, from q and qdot scaled by the same power of two
// (exact; a qdot that overflows there is one whose qdot / |q| is beyond the
// largest double, and the result is not finite).
template <class R>
void unit_with_rates(const Quaternion& q, const QuaternionRates& d, Q4<R>& u, Q4<R>& du) {
  const std::array<double, 4> c = {q.q0, q.q1, q.q2, q.q3}, dc = {d.q0dot, d.q1dot, d.q2dot, d.q3dot};
  const int k = extended::scale_of(c);
  for (std::size_t i = 0; i < 4; ++i) u[i] = B<R>(extended::times_pow2(c[i], k));
  const B<R> n = sqrt(((u[0] * u[0] + u[1] * u[1]) + u[2] * u[2]) + u[3] * u[3]);
  for (std::size_t i = 0; i < 4; ++i) {
    u[i] = u[i] / n;
    du[i] = B<R>(extended::times_pow2(dc[i], k)) / n;
  }
}

void check(const BodyRates& body) {
  detail::check_finite(body.p, "p");
  detail::check_finite(body.q, "q");
  detail::check_finite(body.r, "r");
}

void check(const QuaternionRates& d) {
  for (double c : {d.q0dot, d.q1dot, d.q2dot, d.q3dot})
    if (!std::isfinite(c)) detail::throw_not_finite("quatdot");
}

// The quaternion of T_b0 = Tx(phi) Ty(theta) Tz(psi) from the half angles,
// negated where `flip` (the canonical sign, decided on its rounding); the
// angles in u.
template <class R>
Q4<R> zyx_quaternion(const Attitude& a, bool flip, AngleUnit u) {
  using extended::given, extended::halved;
  B<R> sy, cy, st, ct, sr, cr;
  extended::sincosd(halved(given<R>(a.psi, u)), sy, cy);
  extended::sincosd(halved(given<R>(a.theta, u)), st, ct);
  extended::sincosd(halved(given<R>(a.phi, u)), sr, cr);
  const B<R> cc = cy * ct, ss = sy * st, cs = cy * st, sc = sy * ct;
  Q4<R> q = {cc * cr + ss * sr, cc * sr - ss * cr, cs * cr + sc * sr, sc * cr - cs * sr};
  if (flip)
    for (B<R>& x : q) x = -x;
  return q;
}

// 1/2 (q0, v) (x) (0, w) = 1/2 (-v.w, q0 w + v x w), w in rad/s (the body
// rates given in u per second).
template <class R>
Q4<R> derivative(const Q4<R>& q, const BodyRates& body, AngleUnit u) {
  using extended::given_radians;
  const B<R> w1 = given_radians<R>(body.p, u), w2 = given_radians<R>(body.q, u), w3 = given_radians<R>(body.r, u);
  const B<R> h(0.5);
  return {-(h * ((q[1] * w1 + q[2] * w2) + q[3] * w3)), h * ((q[0] * w1 + q[2] * w3) - q[3] * w2),
          h * ((q[0] * w2 + q[3] * w1) - q[1] * w3), h * ((q[0] * w3 + q[1] * w2) - q[2] * w1)};
}

// 2 (q0, -v) (x) (d0, d), vector part: 2 (q0 d - d0 v - v x d), in u per
// second.
template <class R>
std::array<B<R>, 3> omega(const Q4<R>& q, const Q4<R>& qd, AngleUnit u) {
  const B<R> &d0 = qd[0], &d1 = qd[1], &d2 = qd[2], &d3 = qd[3];
  const B<R> x = (q[0] * d1 - d0 * q[1]) - (q[2] * d3 - q[3] * d2);
  const B<R> y = (q[0] * d2 - d0 * q[2]) - (q[3] * d1 - q[1] * d3);
  const B<R> z = (q[0] * d3 - d0 * q[3]) - (q[1] * d2 - q[2] * d1);
  const B<R> two(2.0), k = u == AngleUnit::radians ? two : extended::degrees(two);
  return {k * x, k * y, k * z};
}
template <class R>
std::array<B<R>, 3> omega(const Q4<R>& q, const QuaternionRates& d, AngleUnit u) {
  return omega<R>(q, Q4<R>{B<R>(d.q0dot), B<R>(d.q1dot), B<R>(d.q2dot), B<R>(d.q3dot)}, u);
}

// q . qdot = 0 within tol |qdot| (on the rounded unit quaternion: a check)
void check_tangent(const Quaternion& q, const QuaternionRates& d, double tol) {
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
}

// Whether the quaternion of att is negated to be canonical (q0 >= 0), on
// its rounding, as GivenRotation and canonical() decide it.
bool flips(const Attitude& att, AngleUnit u) {
  const auto q = extended::round_once<4>([&](auto zero) { return zyx_quaternion<decltype(zero.v)>(att, false, u); });
  const Quaternion raw{q[0], q[1], q[2], q[3]}, c = canonical(raw);
  return c.q0 != raw.q0 || c.q1 != raw.q1 || c.q2 != raw.q2 || c.q3 != raw.q3;
}

QuaternionRates rates_of(const std::array<double, 4>& d) { return {d[0] + 0.0, d[1] + 0.0, d[2] + 0.0, d[3] + 0.0}; }

}  // namespace

QuaternionRates quaternion_rates(const Quaternion& attitude, const BodyRates& body, double tol, QuaternionSize size,
                                 const Units& units) {
  check(body);
  check_size(attitude, tol, size);
  return rates_of(extended::round_once<4>([&](auto zero) {
    using R = decltype(zero.v);
    return derivative<R>(extended::unit_quaternion<R>({attitude.q0, attitude.q1, attitude.q2, attitude.q3}), body,
                         units.in);
  }));
}

QuaternionRates quaternion_rates(const Attitude& att, const BodyRates& body, const Units& units) {
  check(body);
  for (double a : {att.psi, att.theta, att.phi})
    if (!std::isfinite(a)) detail::throw_not_finite("attitude angle");
  const bool flip = flips(att, units.in);
  return rates_of(extended::round_once<4>([&](auto zero) {
    using R = decltype(zero.v);
    return derivative<R>(zyx_quaternion<R>(att, flip, units.in), body, units.in);
  }));
}

QuaternionRates quaternion_rates(const GivenRotation& T_b0, const BodyRates& body, const Units& units) {
  check(body);
  const bool flip = extended::canonical_flip(T_b0);
  return rates_of(extended::round_once<4>([&](auto zero) {
    using R = decltype(zero.v);
    return derivative<R>(extended::canonical_quaternion_of<R>(T_b0, flip), body, units.in);
  }));
}

BodyRates body_rates(const Quaternion& attitude, const QuaternionRates& d, double tol, QuaternionSize size,
                     const Units& units) {
  check(d);
  check_size(attitude, tol, size);
  check_tangent(unit_attitude(attitude), d, tol);
  const auto w = extended::round_once<3>([&](auto zero) {
    using R = decltype(zero.v);
    if (size == QuaternionSize::unit)
      return omega<R>(extended::unit_quaternion<R>({attitude.q0, attitude.q1, attitude.q2, attitude.q3}), d, units.out);
    Q4<R> u, du;
    unit_with_rates<R>(attitude, d, u, du);
    return omega<R>(u, du, units.out);
  });
  for (double v : w)
    if (!std::isfinite(v)) throw Error("qdot / |q| is beyond the largest double: the body rates are not representable");
  return {w[0] + 0.0, w[1] + 0.0, w[2] + 0.0};
}

}  // namespace aeroframe
