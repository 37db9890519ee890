// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Quaternion kinematics (doc/conventions.md §5): the time derivative of the
// attitude quaternion from the body rates, and back.
//
// q is the attitude T_b0 as a unit quaternion, scalar first, as everywhere
// in aeroframe (T_b0 = quat2dcm(q), MATLAB's convention), and omega =
// (p, q, r) the body rates Omega_b0 in Rb.  Then
//     q' = 1/2 q (x) (0, omega)        (Hamilton product, omega in rad/s)
// which is JSBSim's and Stevens & Lewis's relation.  q and -q are the same
// attitude and give q' and -q': nothing here makes q canonical, so a
// simulation's q (q0 < 0 included) keeps its sign.
#pragma once

#include "aeroframe/angles.hpp"
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/rates.hpp"
#include "aeroframe/representations.hpp"
#include "aeroframe/units.hpp"

namespace aeroframe {

/// How a quaternion's size is taken: a unit quaternion, | |q| - 1 | <= tol
/// (checked), or any non-zero size, as the direction q / |q| with its sign
/// (the CLI's --normalize), its derivative then being qdot / |q|.
enum class QuaternionSize { unit, any };

/// The derivative of the attitude quaternion, per second.
struct QuaternionRates {
  double q0dot, q1dot, q2dot, q3dot;
};

/// q' = 1/2 q (x) (0, omega).
/// @param q the attitude T_b0, | |q| - 1 | <= tol (taken as q / |q|, sign
///   kept), or of any non-zero size with QuaternionSize::any.
/// @param body (p, q, r) in Rb, degrees/s, finite.
/// @param tol the accepted distance of |q| from 1 (1e-9 as a rule).
/// @param units units.in is the unit of body (per second) (units.hpp).
/// @return q' of q / |q|, per second; q . q' = 0.
/// @throws Error for a non-finite input, for q = 0, and (Parameter::tolerance)
///   when | |q| - 1 | > tol for QuaternionSize::unit.
QuaternionRates quaternion_rates(const Quaternion& q, const BodyRates& body, double tol = 1e-9,
                                 QuaternionSize size = QuaternionSize::unit, const Units& units = {});
/// The same for the attitude psi theta phi (degrees, or units.in, finite):
/// q is the canonical quaternion of T_b0 (q0 >= 0), evaluated from the
/// angles with q' rather than rounded first.
/// @throws Error for a non-finite input.
QuaternionRates quaternion_rates(const Attitude& att, const BodyRates& body, const Units& units = {});
/// The same for the attitude given as a rotation in any form (a matrix, an
/// axis-angle...): q is its canonical quaternion (GivenRotation::quaternion),
/// evaluated from what was given with q' rather than rounded first.
/// @param T_b0 the attitude, its angles (if any) in T_b0.units().in.
/// @param units units.in is the unit of body (per second).
/// @throws Error for a non-finite rate.
QuaternionRates quaternion_rates(const GivenRotation& T_b0, const BodyRates& body, const Units& units = {});

/// omega = 2 q* (x) q' (its vector part): the body rates of a quaternion
/// and its derivative.  Every result of this file is the double nearest its
/// exact value (README, Accuracy).
/// @param q the attitude T_b0, | |q| - 1 | <= tol (taken as q / |q|), or
///   of any non-zero size with QuaternionSize::any (then qdot / |q| goes
///   with q / |q|: omega = 2 q* (x) q' / |q|^2).
/// @param qdot q', per second, finite, tangent to the unit sphere:
///   |q . q'| <= tol |q'| (a q' with a part along q changes |q|, which no
///   rotation does).
/// @param tol as above.
/// @param units units.out is the unit of the result (per second).
/// @return (p, q, r) in Rb, degrees/s (or units.out per second).
/// @throws Error for a non-finite input, for q = 0; Error
///   (Parameter::tolerance) when |q| is off 1 (QuaternionSize::unit) or q'
///   not tangent, by more than tol.
BodyRates body_rates(const Quaternion& q, const QuaternionRates& qdot, double tol = 1e-9,
                     QuaternionSize size = QuaternionSize::unit, const Units& units = {});


}  // namespace aeroframe
