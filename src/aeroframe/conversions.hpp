// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Conversions between the attitude, incidence and path angle sets, and
// from velocities (reference §3 and §4).  Angles in degrees.
//
// The exact conversions come from the matrices, T_a0 = T_ab T_b0 and its
// siblings, so they hold at any attitude; the small-angle forms are the
// slides' first-order formulas, for comparison.
#pragma once

#include "aeroframe/angles.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe {

/// Path angles from attitude and incidence: T_a0 = T_ab T_b0, read as the
/// zyx sequence.  At gamma = ±90° only chi ± mu is defined: mu is set to 0
/// (lock detected with `tol`).
Path path_from(const Attitude& att, const Incidence& inc, double tol = 1e-9);

/// Attitude from path and incidence: T_b0 = T_ba T_a0.  At theta = ±90°,
/// phi is set to 0.
Attitude attitude_from(const Path& path, const Incidence& inc, double tol = 1e-9);

/// Incidence and bank from attitude and the direction of the air velocity
/// (chi, gamma): x_a is known in R0, so x_a(Rb) = T_b0 x_a(R0) =
/// (ca cb, sb, sa cb) gives alpha and beta, and Tx(mu) = T_ab T_b0 (Ty(gamma) Tz(chi))^T
/// gives mu.  Throws Error where alpha is undefined (x_a along y_b).
struct IncidenceBank {
  Incidence incidence;
  double mu;
};
IncidenceBank incidence_from(const Attitude& att, double chi, double gamma, double tol = 1e-9);

/// Airspeed, alpha and beta from the air velocity in body axes (u, v, w):
/// V = |(u, v, w)|, alpha = atan2(w, u), beta = asin(v / V).  Throws Error
/// for V = 0, and for u = w = 0 (the air velocity along y_b: alpha undefined).
struct AirData {
  double V;
  Incidence incidence;
};
AirData air_data(const Vec3& uvw);

/// Airspeed and path angles from the NED velocity of the air relative to
/// the aircraft's ground velocity: air = ground - wind; chi = atan2(vE, vN),
/// gamma = -asin(vD / V).  Throws Error for V = 0 and for vertical flight
/// (vN = vE = 0: chi undefined).
struct PathVelocity {
  double V, chi, gamma;
};
PathVelocity path_from_velocity(const Vec3& ground_ned, const Vec3& wind_ned = Vec3::Zero());

/// The slides' small-angle forms (alpha, beta, theta small; degrees):
///   chi   ~ psi + beta cos phi - alpha sin phi
///   gamma ~ theta - alpha cos phi - beta sin phi
///   sin mu ~ sin phi + beta (theta - alpha cos phi)   (products in radians)
/// mu is taken on the side of phi (|mu| > 90° when |phi| > 90°).  Exact for
/// longitudinal flight (beta = phi = 0: theta = alpha + gamma).  Throws
/// Error when the approximate sin mu falls outside [-1, 1].
Path path_from_approx(const Attitude& att, const Incidence& inc);

/// The inverse of the linear forms above (a rotation by phi):
///   alpha ~ (theta - gamma) cos phi - (chi - psi) sin phi
///   beta  ~ (chi - psi) cos phi + (theta - gamma) sin phi
/// and mu from sin mu ~ sin phi + beta (theta - alpha cos phi).
IncidenceBank incidence_from_approx(const Attitude& att, double chi, double gamma);

}  // namespace aeroframe
