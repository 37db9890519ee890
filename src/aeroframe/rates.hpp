// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Angular rates (doc/conventions.md §5), in degrees per second, angles in
// degrees; or in the units of a Units argument (units.hpp): angles and
// rates given in units.in (per second), rates returned in units.out per
// second, each result the double nearest the exact value in that unit.
//
// Body rates Omega_b0 = (p, q, r) in Rb from the Euler rates of the
// attitude; the same relations give the aerodynamic rates (p_a, q_a, r_a)
// in Ra from the rates of the path angles, with (phi, theta, psi) ->
// (mu, gamma, chi).  The aerodynamic rates follow from the body rates with
// Omega_ab = beta' z_a - alpha' y_b and Omega_a0 = Omega_ab + Omega_b0.
#pragma once

#include "aeroframe/given_rotation.hpp"
#include "aeroframe/units.hpp"

namespace aeroframe {

struct EulerRates {
  double phidot, thetadot, psidot;  ///< of (phi, theta, psi), or of (mu, gamma, chi); degrees/s
};

struct BodyRates {
  double p, q, r;  ///< in Rb, or (p_a, q_a, r_a) in Ra; degrees/s
};

/// What the quantities of body_rates and euler_rates are called in their
/// messages: the same relations serve the attitude and the path set.  The
/// Euler rates are named after their angle with "dot" ("phidot").
struct EulerNames {
  const char* roll;   ///< phi or mu
  const char* pitch;  ///< theta or gamma
  const char* yaw;    ///< psi or chi
  const char* p;      ///< p or pa
  const char* q;      ///< q or qa
  const char* r;      ///< r or ra
};
inline constexpr EulerNames attitude_euler_names{"phi", "theta", "psi", "p", "q", "r"};
inline constexpr EulerNames path_euler_names{"mu", "gamma", "chi", "pa", "qa", "ra"};

/// p = phi' - psi' sin theta;  q = psi' sin phi cos theta + theta' cos phi;
/// r = psi' cos phi cos theta - theta' sin phi.
/// @param phi roll (or mu), degrees, finite.
/// @param theta pitch (or gamma), degrees, |theta| <= 90 (+1e-9).
/// @param rates the Euler rates, degrees/s, finite.
/// @param names what the messages call the quantities.
/// @param units of the angles and rates given (units.in) and returned
///   (units.out).
/// @return (p, q, r) in Rb (or (p_a, q_a, r_a) in Ra), degrees/s.
/// @throws Error for a non-finite input or |theta| > 90 degrees.
BodyRates body_rates(double phi, double theta, const EulerRates& rates, const EulerNames& names = attitude_euler_names,
                     const Units& units = {});

/// body_rates with the attitude given as a rotation T_b0 in any form (a
/// quaternion, a matrix...): theta and phi are T_b0's zyx angles, taken
/// unrounded, as euler_angles(zyx, policy, tol) defines them (at gimbal
/// lock, where cos theta <= tol, phi is 0 with zero_last).
/// @param T_b0 the attitude, its angles (if any) in T_b0.units().in.
/// @param rates, units as for body_rates (units.in: of the rates only).
/// @throws Error for a non-finite rate.
BodyRates body_rates(const GivenRotation& T_b0, const EulerRates& rates, double tol = 1e-9,
                     GimbalPolicy policy = GimbalPolicy::zero_last, const Units& units = {});

/// The inverse: psi' cos theta = q sin phi + r cos phi; theta' = q cos phi -
/// r sin phi; phi' = p + psi' sin theta.  Singular at cos theta = 0 (gimbal
/// lock), where psi' and phi' are not defined by the body rates.
/// @param phi, theta as for body_rates.
/// @param body (p, q, r), degrees/s, finite.
/// @param tol |cos theta| at or below which the rates are refused.
/// @param names what the messages call the quantities.
/// @param units as for body_rates.
/// @return the Euler rates, degrees/s.
/// @throws Error (Parameter::tolerance) when |cos theta| <= tol; Error for a
///   non-finite input or |theta| > 90 degrees.
EulerRates euler_rates(double phi, double theta, const BodyRates& body, double tol, const EulerNames& names,
                       const Units& units = {});
/// euler_rates with the attitude given as a rotation (as body_rates takes
/// it): theta and phi are T_b0's zyx angles, unrounded.
/// @throws Error (Parameter::tolerance) when |cos theta| <= tol; Error for a
///   non-finite rate.
EulerRates euler_rates(const GivenRotation& T_b0, const BodyRates& body, double tol = 1e-9, const Units& units = {});
/// The same, naming the pitch angle only: "gamma" selects path_euler_names, any
/// other name attitude_euler_names with that pitch name.  Kept for existing callers.
EulerRates euler_rates(double phi, double theta, const BodyRates& body, double tol = 1e-9,
                       const char* pitch_name = "theta", const Units& units = {});

/// Aerodynamic rates in Ra from the body rates and the incidence rates:
///   p_a = (p ca + r sa) cb + (q - alpha') sb
///   q_a = -(p ca + r sa) sb + (q - alpha') cb
///   r_a = beta' + r ca - p sa
/// @param alpha degrees, finite; @param beta degrees, |beta| <= 90 (+1e-9).
/// @param alphadot, betadot degrees/s, finite.
/// @param body (p, q, r), degrees/s, finite.
/// @param units as for body_rates.
/// @return (p_a, q_a, r_a), degrees/s.
/// @throws Error for a non-finite input or |beta| > 90 degrees.
BodyRates aero_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& body,
                     const Units& units = {});

/// Small-angle forms: p_a ~ p + r alpha, q_a ~ q - alpha', r_a ~ r - p alpha + beta'
/// (alpha in radians in the products).  beta does not enter them.
/// @param alpha, beta, alphadot, betadot, body, units as for aero_rates.
/// @return the approximate (p_a, q_a, r_a), degrees/s.
/// @throws Error for a non-finite input or |beta| > 90.
BodyRates aero_rates_approx(double alpha, double beta, double alphadot, double betadot, const BodyRates& body,
                            const Units& units = {});

}  // namespace aeroframe
