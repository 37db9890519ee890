// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Force resolution between frames and the fin sideslip problem (doc/conventions.md §6).
//
// A force, a coefficient vector or a moment resolves between frames with
// the transfer matrices: F_b = T_ba F_a.  In Ra the aerodynamic force is
// (-Cx, Cy_a, -Cz) in the reference's notation: drag along -x_a, lateral
// lift along y_a, lift along -z_a; here they are named cd, cy_a, cl.  The
// sign flips are the only thing that distinguishes a named coefficient set
// from the plain components of a vector; they live here, once.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "aeroframe/angles.hpp"
#include "aeroframe/frames.hpp"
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
  /// @return the body coefficients of axial ca, side cy and normal cn: (-ca, cy, -cn).
  static BodyCoefficients from_axial(double ca, double cy, double cn) { return {-ca, cy, -cn}; }
};

/// The force vector of wind coefficients in Ra, (-cd, cy_a, -cl), and back,
/// (-F_x, F_y, -F_z) + 0.0 (no -0 escapes).  No checks: only signs change.
/// The other sets: force_vector and coefficients with a CoefficientSet below.
Vec3 wind_vector(const WindCoefficients& w);
WindCoefficients wind_coefficients(const Vec3& F_a);

/// The named coefficient sets, for code that handles them uniformly.
enum class CoefficientSet { wind, body, axial, stability };

struct CoefficientSetInfo {
  CoefficientSet set;
  Frame frame;                             ///< the frame whose axes the set is measured along
  std::array<std::string_view, 3> names;  ///< in the order of the Vec3 of force_vector / coefficients
};

/// Indexed by CoefficientSet.
inline constexpr std::array<CoefficientSetInfo, 4> coefficient_sets = {{
    {CoefficientSet::wind, Frame::aero, {"cd", "cy_a", "cl"}},
    {CoefficientSet::body, Frame::body, {"cx", "cy", "cz"}},
    {CoefficientSet::axial, Frame::body, {"ca", "cy", "cn"}},
    {CoefficientSet::stability, Frame::stability, {"cx_i", "cy_i", "cz_i"}},
}};

/// @param set which coefficients c holds, in the order of coefficient_sets.
/// @param c the three coefficients (dimensionless).
/// @return the force vector in the set's frame: wind (-cd, cy_a, -cl),
///   axial (-ca, cy, -cn), body and stability c itself.
Vec3 force_vector(CoefficientSet set, const Vec3& c);
/// The inverse of force_vector: the coefficients of `set` of a vector F in
/// the set's frame (wind through wind_coefficients, with its +0.0).
Vec3 coefficients(CoefficientSet set, const Vec3& F);

/// A coefficient set resolved in another frame:
/// resolve(force_vector(from, c), to, frame of `from`, known, tol).
/// @param c the coefficients of `from`, finite.
/// @param to the frame wanted; its components, to be read with coefficients()
///   of a set of that frame, or as they are.
/// @param known, tol, unit as for transfer.
/// @return the force vector in `to`.
/// @throws Error naming a non-finite coefficient, and as transfer does.
Vec3 resolve_coefficients(const Vec3& c, CoefficientSet from, Frame to, const FrameAngles& known, double tol,
                          AngleUnit unit = AngleUnit::degrees);

/// F_b = T_ba (-cd, cy_a, -cl).  For beta = 0: cn = cl cos a + cd sin a and
/// ca = cd cos a - cl sin a, i.e. CL = CN cos a - CA sin a, CD = CA cos a + CN sin a.
/// @param w the wind coefficients, finite.
/// @param inc alpha finite, |beta| <= 90 (+1e-9), degrees.
/// @return the body coefficients (+0.0: no -0).
/// @throws Error for a non-finite coefficient or angle, or |beta| > 90.
BodyCoefficients body_from_wind(const WindCoefficients& w, const Incidence& inc);
/// F_a = T_ba^T (cx, cy, cz); the inverse of body_from_wind.
/// @throws Error for a non-finite coefficient or angle, or |beta| > 90.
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
  /// The far root (cb + sqrt(disc)) / (2 k sb).  None when the equation is
  /// linear (k sb = 0), and when the root exists but its magnitude exceeds
  /// the largest double (other_root_overflows), as it does for tiny k sb:
  /// fin(-1.5, 0.3, 0.2, 1e-320).
  std::optional<double> other_root;
  /// True when the far root exists (k sb != 0) but is beyond the largest
  /// double, so other_root is none: a caller leaves it empty and says why.
  bool other_root_overflows = false;
};

/// The root is 2c / (cb + sqrt(disc)), free of cancellation, exact at
/// beta = 0 and k = 0 (there c / cb); within the slack beyond |beta| = 90,
/// where cb < 0, the same root is (cb - sqrt(disc)) / (2 k sb).
/// Every result is the double nearest its exact value (fy_b is cy exactly)
/// where the inputs are 0 or of magnitudes 1e-120 to 1e30 and the results
/// 0 or 1e-256 to 1e270; outside, and at |beta| = 90 exactly, they are
/// double arithmetic's (README, Accuracy).
/// @param cy_beta lateral force slope, per radian of beta (per degree when
///   per_degree), finite.
/// @param cx0 zero-lift drag, finite.  @param k induced-drag factor, finite.
/// @param beta sideslip, degrees (or `unit`), |beta| <= 90 degrees (+1e-9).
/// @param per_degree cy_beta is per degree, not per radian.
/// @param unit the unit of beta (the results have none).
/// @return the root, the forces and the discriminant; the far root, or
///   other_root_overflows.
/// @throws Error when disc < 0 (no real root), for a non-finite input, or
///   |beta| > 90; at |beta| = 90 with k = 0 (the equation is c = 0: no root,
///   or every cy_a); and, naming it, when finite inputs make cy, c, the
///   discriminant, cy_a, cx, fx_b or fy_b exceed the largest double (cy_beta
///   1e308 at beta = 60: "cy = cy_beta beta is more than the largest double").
FinResult fin(double cy_beta, double cx0, double k, double beta, bool per_degree = false,
              AngleUnit unit = AngleUnit::degrees);

}  // namespace aeroframe
