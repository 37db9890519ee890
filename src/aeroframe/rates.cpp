// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/rates.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

namespace {

void check_rate(double x, const char* angle) {
  if (!std::isfinite(x)) detail::throw_not_finite((std::string(angle) + "dot").c_str());
}

void check_angles(double phi, double theta, const EulerNames& n) {
  detail::check_finite(phi, n.roll);
  detail::check_pitch(theta, n.pitch);
}

void check_body(const BodyRates& b, const EulerNames& n) {
  detail::check_finite(b.p, n.p);
  detail::check_finite(b.q, n.q);
  detail::check_finite(b.r, n.r);
}

}  // namespace

BodyRates body_rates(double phi, double theta, const EulerRates& e, const EulerNames& names) {
  check_angles(phi, theta, names);
  check_rate(e.phidot, names.roll);
  check_rate(e.thetadot, names.pitch);
  check_rate(e.psidot, names.yaw);
  double sp, cp, st, ct;
  sincosd(phi, sp, cp);
  sincosd(theta, st, ct);
  return {e.phidot - e.psidot * st, e.psidot * sp * ct + e.thetadot * cp, e.psidot * cp * ct - e.thetadot * sp};
}

EulerRates euler_rates(double phi, double theta, const BodyRates& b, double tol, const EulerNames& names) {
  check_angles(phi, theta, names);
  check_body(b, names);
  double sp, cp, st, ct;
  sincosd(phi, sp, cp);
  sincosd(theta, st, ct);
  if (std::fabs(ct) <= tol) {
    const char* n = names.pitch;
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%s = %.17g: the rates are singular at cos %s = 0 (gimbal lock), |cos %s| = %.3g is not above "
                  "the tolerance %.3g",
                  n, theta, n, n, std::fabs(ct), tol);
    throw Error(buf, Error::Parameter::tolerance);
  }
  EulerRates e{};
  e.psidot = (b.q * sp + b.r * cp) / ct;
  e.thetadot = b.q * cp - b.r * sp;
  e.phidot = b.p + e.psidot * st;
  return e;
}

EulerRates euler_rates(double phi, double theta, const BodyRates& b, double tol, const char* pitch_name) {
  if (std::strcmp(pitch_name, "gamma") == 0) return euler_rates(phi, theta, b, tol, path_euler_names);
  EulerNames n = attitude_euler_names;
  n.pitch = pitch_name;
  return euler_rates(phi, theta, b, tol, n);
}

namespace {

void check_incidence_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& b) {
  detail::check_finite(alpha, "alpha");
  detail::check_pitch(beta, "beta");
  detail::check_finite(alphadot, "alphadot");
  detail::check_finite(betadot, "betadot");
  check_body(b, attitude_euler_names);
}

}  // namespace

BodyRates aero_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& b) {
  check_incidence_rates(alpha, beta, alphadot, betadot, b);
  double sa, ca, sb, cb;
  sincosd(alpha, sa, ca);
  sincosd(beta, sb, cb);
  const double x = b.p * ca + b.r * sa, q = b.q - alphadot;
  return {x * cb + q * sb, -x * sb + q * cb, betadot + b.r * ca - b.p * sa};
}

BodyRates aero_rates_approx(double alpha, double beta, double alphadot, double betadot, const BodyRates& b) {
  check_incidence_rates(alpha, beta, alphadot, betadot, b);
  const double a = to_radians(alpha);
  return {b.p + b.r * a, b.q - alphadot, b.r - b.p * a + betadot};
}

}  // namespace aeroframe
