// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Conversions between the attitude, incidence and path angle sets, and
// from velocities (doc/conventions.md §3 and §4).  Angles in degrees, or
// for the exact conversions in the units of their Units argument
// (units.hpp): given in units.in, returned in units.out, each result the
// double nearest the exact value in that unit.
//
// The exact conversions come from the matrices, T_a0 = T_ab T_b0 and its
// siblings, so they hold at any attitude; the small-angle forms are the
// slides' first-order formulas, for comparison.
//
// Every function checks its inputs: angles and velocities must be finite,
// and |theta|, |gamma|, |beta| at most 90 degrees, with a slack of 1e-9
// (pi/2 rad in degrees is 90.00000000000001).  An Error names the quantity
// (and, for a range, says the limit in units.in: "pi/2 rad").
#pragma once

#include <optional>
#include <span>

#include "aeroframe/angles.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/rotation.hpp"
#include "aeroframe/units.hpp"

namespace aeroframe {

/// Path angles from attitude and incidence: T_a0 = T_ab T_b0, read as the
/// zyx sequence, correctly rounded (README, Accuracy).  At gamma = ±90°
/// only chi ± mu is defined: mu is set to 0.
/// @param att the attitude, units.in.  @param inc the incidence, units.in.
/// @param tol gimbal lock is declared when cos gamma <= tol.
/// @param units of att and inc, and of the result; with units.heading360
///   chi is in [0, 360) degrees ([0, 2 pi) rad).
/// @return chi, mu in (-180, 180], gamma in [-90, 90] (degrees; in radians
///   (-pi, pi] and [-pi/2, pi/2]).
/// @throws Error for a non-finite angle or |theta|, |beta| > 90 degrees.
Path path_from(const Attitude& att, const Incidence& inc, double tol = 1e-9, const Units& units = {});

/// The same with the attitude given as a rotation T_b0 in any form (a
/// quaternion, a matrix, an axis-angle, a rotation vector): evaluated from
/// the rotation as given, not from its rounded angles, so that each path
/// angle is the double nearest the exact one.
/// @param T_b0 the attitude, its angles (if any) in T_b0.units().in.
/// @param inc, tol, units as above.
/// @throws Error for a non-finite angle or |beta| > 90 degrees.
Path path_from(const GivenRotation& T_b0, const Incidence& inc, double tol = 1e-9, const Units& units = {});

/// path_from for many rows: out[i] = path_from(att[i], inc[i], tol), the
/// same doubles, where error[i] is left empty; where path_from would throw,
/// error[i] holds what it would throw and out[i] is untouched.  Four rows
/// at a time go through the evaluation together (one a vector lane), which
/// is what makes it faster than a loop of path_from.
/// @throws Error when the four spans differ in length.
void path_from(std::span<const Attitude> att, std::span<const Incidence> inc, std::span<Path> out,
               std::span<std::optional<Error>> error, double tol = 1e-9, const Units& units = {});

/// Attitude from path and incidence: T_b0 = T_ba T_a0.  At theta = ±90°,
/// phi is set to 0.
/// @param path, inc units.in.  @param tol gimbal lock when cos theta <= tol.
/// @param units as for path_from (heading360: psi in [0, 360)).
/// @return psi, phi in (-180, 180], theta in [-90, 90] (or in radians).
/// @throws Error for a non-finite angle or |gamma|, |beta| > 90 degrees.
Attitude attitude_from(const Path& path, const Incidence& inc, double tol = 1e-9, const Units& units = {});

/// Incidence and bank from attitude and the direction of the air velocity
/// (chi, gamma): x_a is known in R0, so x_a(Rb) = T_b0 x_a(R0) =
/// (ca cb, sb, sa cb) gives alpha and beta, and Tx(mu) = T_ab T_b0 (Ty(gamma) Tz(chi))^T
/// gives mu.
struct IncidenceBank {
  Incidence incidence;
  double mu;
};
/// @param att the attitude, units.in.  @param chi, gamma the direction of
///   the air velocity, units.in, |gamma| <= 90 degrees.
/// @param tol alpha is undefined when cos beta <= tol.
/// @param units as for path_from.
/// @return alpha, mu in (-180, 180], beta in [-90, 90] (or in radians).
/// @throws Error where alpha is undefined (x_a along y_b), for a non-finite
///   angle or |theta|, |gamma| > 90 degrees.
IncidenceBank incidence_from(const Attitude& att, double chi, double gamma, double tol = 1e-9,
                             const Units& units = {});
/// The same with the attitude given as a rotation (as path_from takes it).
IncidenceBank incidence_from(const GivenRotation& T_b0, double chi, double gamma, double tol = 1e-9,
                             const Units& units = {});

/// Airspeed, alpha and beta from the air velocity in body axes (u, v, w):
/// V = |(u, v, w)|, alpha = atan2(w, u), beta = asin(v / V).
struct AirData {
  double V;
  Incidence incidence;
};
/// V, alpha and beta are each the double nearest the exact value
/// (README, Accuracy), formed without overflow or underflow, so any finite
/// components work: 1e-200, 1e155, 1e300 or subnormal alike.
/// @param uvw (u, v, w), any unit of speed, finite, of any size.
/// @param units units.out is the unit of alpha and beta (units.in is not
///   read: there is no angle to give).
/// @return V in that unit; alpha in (-180, 180], beta in [-90, 90] (or in
///   radians).
/// @throws Error for V = 0, for u = w = 0 (the air velocity along y_b:
///   alpha undefined), for a non-finite component, and when V exceeds the
///   largest double (components near 1e308: "the air velocity is not
///   representable").
AirData air_data(const Vec3& uvw, const Units& units = {});

/// Airspeed and path angles from the NED velocity of the air relative to
/// the aircraft's ground velocity: air = ground - wind; chi = atan2(vE, vN),
/// gamma = -asin(vD / V).
struct PathVelocity {
  double V, chi, gamma;
};
/// V, chi and gamma are each the double nearest the exact value of the
/// formula on ground - wind taken exactly (not rounded first), formed
/// without overflow or underflow, as in air_data.
/// @param ground_ned (vn, ve, vd), the ground velocity; @param wind_ned
///   (wn, we, wd), the wind; one unit of speed, finite, of any size.
/// @param units units.out is the unit of chi and gamma; with
///   units.heading360 chi is in [0, 360) ([0, 2 pi)).
/// @return V in that unit; chi in (-180, 180], gamma in [-90, 90] (or in
///   radians).
/// @throws Error for V = 0, for vertical flight (vN = vE = 0 relative to
///   the air: chi undefined), for a non-finite component, and when the air
///   velocity is not representable: a component of ground - wind (1e308 -
///   (-1e308)) or V exceeds the largest double.
PathVelocity path_from_velocity(const Vec3& ground_ned, const Vec3& wind_ned = Vec3::Zero(), const Units& units = {});

/// Everything a ground velocity, a wind and an attitude fix: V, chi and
/// gamma by path_from_velocity, then alpha, beta and mu as incidence_from
/// gives them, but from the air velocity itself rather than from the
/// rounded chi and gamma: each the double nearest the exact value.
struct AirState {
  double V;
  Incidence incidence;  ///< alpha, beta
  Path path;            ///< chi, gamma (of the air velocity), mu
};
/// @param att the attitude, units.in.  @param ground_ned, wind_ned as for
///   path_from_velocity.  @param tol as for incidence_from.
/// @param units as for path_from.
/// @return V, alpha, beta, chi, gamma, mu (the angles in units.out).
/// @throws Error as path_from_velocity and incidence_from do.
AirState all_from_ground_velocity(const Attitude& att, const Vec3& ground_ned, const Vec3& wind_ned = Vec3::Zero(),
                                  double tol = 1e-9, const Units& units = {});
/// The same with the attitude given as a rotation (as path_from takes it).
AirState all_from_ground_velocity(const GivenRotation& T_b0, const Vec3& ground_ned,
                                  const Vec3& wind_ned = Vec3::Zero(), double tol = 1e-9, const Units& units = {});

/// The slides' small-angle forms (alpha, beta, theta small; degrees):
///   chi   ~ psi + beta cos phi - alpha sin phi
///   gamma ~ theta - alpha cos phi - beta sin phi
///   sin mu ~ sin phi + beta (theta - alpha cos phi)   (products in radians)
/// mu is taken on the side of phi (|mu| > 90° when |phi| > 90°).  Exact for
/// longitudinal flight (beta = phi = 0: theta = alpha + gamma).
/// @param att, inc degrees (or units.in).
/// @param units as for path_from: the formulas hold in either unit.
/// @return the approximate path angles: chi and mu in (-180, 180] (chi
///   wrapped before it is rounded; [0, 360) with units.heading360), gamma
///   not wrapped; in units.out.
/// @throws Error when the approximate sin mu falls outside [-1, 1], for a
///   non-finite angle or |theta|, |beta| > 90.
Path path_from_approx(const Attitude& att, const Incidence& inc, const Units& units = {});

/// The inverse of the linear forms above (a rotation by phi):
///   alpha ~ (theta - gamma) cos phi - (chi - psi) sin phi
///   beta  ~ (chi - psi) cos phi + (theta - gamma) sin phi
/// and mu from sin mu ~ sin phi + beta (theta - alpha cos phi).
/// @param att degrees; @param chi, gamma degrees, |gamma| <= 90 (or units.in).
/// @param units as for path_from.
/// @return the approximate incidence and mu, in units.out.
/// @throws Error as path_from_approx does.
IncidenceBank incidence_from_approx(const Attitude& att, double chi, double gamma, const Units& units = {});

}  // namespace aeroframe
