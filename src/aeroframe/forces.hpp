// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Force resolution between frames and the fin sideslip problem (reference §6).
//
// A force, a coefficient vector or a moment resolves between frames with
// the transfer matrices: F_b = T_ba F_a.  In Ra the aerodynamic force is
// (-Cx, Cy_a, -Cz) in the reference's notation: drag along -x_a, lateral
// lift along y_a, lift along -z_a; here they are named cd, cy_a, cl.
#pragma once

#include <optional>

#include "aeroframe/angles.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe {

/// Wind-axis coefficients: cd drag along -x_a, cy_a lateral along y_a, cl lift along -z_a.
struct WindCoefficients {
  double cd, cy_a, cl;
};

/// Body-axis force coefficients along x_b, y_b, z_b; axial ca = -cx, normal cn = -cz.
struct BodyCoefficients {
  double cx, cy, cz;
  double ca() const { return -cx; }
  double cn() const { return -cz; }
};

/// The force vector of wind coefficients, in Ra: (-cd, cy_a, -cl).
Vec3 wind_vector(const WindCoefficients& w);
/// And back from a vector in Ra.
WindCoefficients wind_coefficients(const Vec3& F_a);

/// F_b = T_ba (-cd, cy_a, -cl).  For beta = 0: cn = cl cos a + cd sin a and
/// ca = cd cos a - cl sin a, i.e. CL = CN cos a - CA sin a, CD = CA cos a + CN sin a.
BodyCoefficients body_from_wind(const WindCoefficients& w, const Incidence& inc);
WindCoefficients wind_from_body(const BodyCoefficients& b, const Incidence& inc);

/// The fin in sideslip at alpha = 0 (the source model has no other case).
/// Its lateral force along y_b is Cy = Cy_beta beta, its drag along -x_a is
/// Cx = Cx0 + k Cy_a^2, with Cy_a its lateral lift.  Resolving (-Cx, Cy_a, 0)
/// into Rb and equating the y_b component to Cy gives
///     k sb Cy_a^2 - cb Cy_a + (Cy_beta beta + Cx0 sb) = 0.
struct FinResult {
  double cy_a;          ///< the physical root: tends to Cy_beta beta as beta -> 0
  double cx;            ///< Cx0 + k cy_a^2
  double cy;            ///< Cy_beta beta
  double discriminant;  ///< cb^2 - 4 k sb c, c = Cy_beta beta + Cx0 sb
  double fx_b, fy_b;    ///< body components: -Cx cb - Cy_a sb, -Cx sb + Cy_a cb (= cy)
  std::optional<double> other_root;  ///< none when the equation is linear (k sb = 0)
};

/// beta in degrees; cy_beta per radian of beta, or per degree when
/// per_degree.  The root is 2c / (cb + sqrt(disc)), free of cancellation,
/// exact at beta = 0 and k = 0.  Throws Error when disc < 0 (no real root).
FinResult fin(double cy_beta, double cx0, double k, double beta, bool per_degree = false);

}  // namespace aeroframe
