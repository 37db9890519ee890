// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Angular rates (reference §5), in degrees per second, angles in degrees.
//
// Body rates Omega_b0 = (p, q, r) in Rb from the Euler rates of the
// attitude; the same relations give the aerodynamic rates (p_a, q_a, r_a)
// in Ra from the rates of the path angles, with (phi, theta, psi) ->
// (mu, gamma, chi).  The aerodynamic rates follow from the body rates with
// Omega_ab = beta' z_a - alpha' y_b and Omega_a0 = Omega_ab + Omega_b0.
#pragma once

namespace aeroframe {

struct EulerRates {
  double phidot, thetadot, psidot;  ///< of (phi, theta, psi), or of (mu, gamma, chi)
};

struct BodyRates {
  double p, q, r;  ///< in Rb, or (p_a, q_a, r_a) in Ra
};

/// p = phi' - psi' sin theta;  q = psi' sin phi cos theta + theta' cos phi;
/// r = psi' cos phi cos theta - theta' sin phi.
BodyRates body_rates(double phi, double theta, const EulerRates& rates);

/// The inverse: psi' cos theta = q sin phi + r cos phi; theta' = q cos phi -
/// r sin phi; phi' = p + psi' sin theta.  Throws Error when |cos theta| <=
/// tol (gimbal lock: the Euler rates are singular there); the message
/// calls the pitch angle `pitch_name` ("gamma" for the path set).
EulerRates euler_rates(double phi, double theta, const BodyRates& body, double tol = 1e-9,
                       const char* pitch_name = "theta");

/// Aerodynamic rates in Ra from the body rates and the incidence rates:
///   p_a = (p ca + r sa) cb + (q - alpha') sb
///   q_a = -(p ca + r sa) sb + (q - alpha') cb
///   r_a = beta' + r ca - p sa
BodyRates aero_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& body);

/// Small-angle forms: p_a ~ p + r alpha, q_a ~ q - alpha', r_a ~ r - p alpha + beta'
/// (alpha in radians in the products).
BodyRates aero_rates_approx(double alpha, double beta, double alphadot, double betadot, const BodyRates& body);

}  // namespace aeroframe
