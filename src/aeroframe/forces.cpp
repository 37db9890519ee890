// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/forces.hpp"

#include <cmath>
#include <cstdio>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/frames.hpp"

namespace aeroframe {

Vec3 wind_vector(const WindCoefficients& w) { return {-w.cd, w.cy_a, -w.cl}; }
WindCoefficients wind_coefficients(const Vec3& F) { return {-F.x() + 0.0, F.y() + 0.0, -F.z() + 0.0}; }

BodyCoefficients body_from_wind(const WindCoefficients& w, const Incidence& inc) {
  const Vec3 F = T_ba(inc) * wind_vector(w);
  return {F.x() + 0.0, F.y() + 0.0, F.z() + 0.0};
}

WindCoefficients wind_from_body(const BodyCoefficients& b, const Incidence& inc) {
  return wind_coefficients(T_ba(inc).transpose() * Vec3(b.cx, b.cy, b.cz));
}

FinResult fin(double cy_beta, double cx0, double k, double beta, bool per_degree) {
  double sb, cb;
  sincosd(beta, sb, cb);
  FinResult r{};
  r.cy = cy_beta * (per_degree ? beta : to_radians(beta));
  const double c = r.cy + cx0 * sb;
  r.discriminant = cb * cb - 4 * k * sb * c;
  if (r.discriminant < 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "no real root: the discriminant cos^2 beta - 4 k sin beta c = %.6g is negative",
                  r.discriminant);
    throw Error(buf);
  }
  const double d = cb + std::sqrt(r.discriminant);  // > 0 for |beta| < 90
  r.cy_a = 2 * c / d + 0.0;
  if (k * sb != 0) r.other_root = d / (2 * k * sb);  // product of the roots: c / (k sb)
  r.cx = cx0 + k * r.cy_a * r.cy_a;
  r.fx_b = -r.cx * cb - r.cy_a * sb + 0.0;
  r.fy_b = -r.cx * sb + r.cy_a * cb + 0.0;
  return r;
}

}  // namespace aeroframe
