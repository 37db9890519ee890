// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/rates.hpp"

#include <cmath>
#include <cstdio>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"

namespace aeroframe {

BodyRates body_rates(double phi, double theta, const EulerRates& e) {
  double sp, cp, st, ct;
  sincosd(phi, sp, cp);
  sincosd(theta, st, ct);
  return {e.phidot - e.psidot * st, e.psidot * sp * ct + e.thetadot * cp, e.psidot * cp * ct - e.thetadot * sp};
}

EulerRates euler_rates(double phi, double theta, const BodyRates& b, double tol, const char* pitch_name) {
  double sp, cp, st, ct;
  sincosd(phi, sp, cp);
  sincosd(theta, st, ct);
  if (std::fabs(ct) <= tol) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%s = %.17g: the rates are singular at cos %s = 0 (gimbal lock), |cos %s| = %.3g <= --tol",
                  pitch_name, theta, pitch_name, pitch_name, std::fabs(ct));
    throw Error(buf);
  }
  EulerRates e{};
  e.psidot = (b.q * sp + b.r * cp) / ct;
  e.thetadot = b.q * cp - b.r * sp;
  e.phidot = b.p + e.psidot * st;
  return e;
}

BodyRates aero_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& b) {
  double sa, ca, sb, cb;
  sincosd(alpha, sa, ca);
  sincosd(beta, sb, cb);
  const double x = b.p * ca + b.r * sa, q = b.q - alphadot;
  return {x * cb + q * sb, -x * sb + q * cb, betadot + b.r * ca - b.p * sa};
}

BodyRates aero_rates_approx(double alpha, double, double alphadot, double betadot, const BodyRates& b) {
  const double a = to_radians(alpha);
  return {b.p + b.r * a, b.q - alphadot, b.r - b.p * a + betadot};
}

}  // namespace aeroframe
