// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/forces.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

Vec3 wind_vector(const WindCoefficients& w) { return {-w.cd, w.cy_a, -w.cl}; }
WindCoefficients wind_coefficients(const Vec3& F) { return {-F.x() + 0.0, F.y() + 0.0, -F.z() + 0.0}; }

namespace {

void check(const Vec3& v, const std::array<std::string_view, 3>& names) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(v[k])) detail::throw_not_finite(std::string(names[static_cast<std::size_t>(k)]).c_str());
}

}  // namespace

Vec3 force_vector(const WindCoefficients& w) { return wind_vector(w); }
Vec3 force_vector(const BodyCoefficients& b) { return {b.cx, b.cy, b.cz}; }
Vec3 force_vector(const StabilityCoefficients& s) { return {s.cx_i, s.cy_i, s.cz_i}; }
BodyCoefficients body_coefficients(const Vec3& F_b) { return {F_b.x(), F_b.y(), F_b.z()}; }
StabilityCoefficients stability_coefficients(const Vec3& F_i) { return {F_i.x(), F_i.y(), F_i.z()}; }

Vec3 force_vector(CoefficientSet set, const Vec3& c) {
  switch (set) {
    case CoefficientSet::wind: return wind_vector({c.x(), c.y(), c.z()});
    case CoefficientSet::axial: return force_vector(BodyCoefficients::from_axial(c.x(), c.y(), c.z()));
    default: return c;  // body and stability: the components themselves
  }
}

Vec3 coefficients(CoefficientSet set, const Vec3& F) {
  switch (set) {
    case CoefficientSet::wind: {
      const WindCoefficients w = wind_coefficients(F);
      return {w.cd, w.cy_a, w.cl};
    }
    case CoefficientSet::axial: {
      const BodyCoefficients b = body_coefficients(F);
      return {b.ca(), b.cy, b.cn()};
    }
    default: return F;
  }
}

Vec3 resolve_coefficients(const Vec3& c, CoefficientSet from, Frame to, const FrameAngles& known, double tol) {
  check(c, coefficient_sets[static_cast<std::size_t>(from)].names);
  return resolve(force_vector(from, c), to, coefficient_sets[static_cast<std::size_t>(from)].frame, known, tol);
}

BodyCoefficients body_from_wind(const WindCoefficients& w, const Incidence& inc) {
  check({w.cd, w.cy_a, w.cl}, coefficient_sets[0].names);
  const Vec3 F = T_ba(inc) * wind_vector(w);
  return {F.x() + 0.0, F.y() + 0.0, F.z() + 0.0};
}

WindCoefficients wind_from_body(const BodyCoefficients& b, const Incidence& inc) {
  check({b.cx, b.cy, b.cz}, coefficient_sets[1].names);
  return wind_coefficients(T_ba(inc).transpose() * Vec3(b.cx, b.cy, b.cz));
}

FinResult fin(double cy_beta, double cx0, double k, double beta, bool per_degree) {
  detail::check_finite(cy_beta, "cy_beta");
  detail::check_finite(cx0, "cx0");
  detail::check_finite(k, "k");
  detail::check_pitch(beta, "beta");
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
