// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Other representations of a rotation than the transfer matrix: unit
// quaternions, axis-angle and rotation vectors.
//
// All describe the same passive transfer T_{2/1} as rotation.hpp: frame 2 is
// frame 1 turned by `angle` degrees about the unit axis n (components in
// either frame: the axis is the one direction both share).  So
//   Tx(a) = matrix(AxisAngle{(1, 0, 0), a}),
//   q     = (cos(a/2), sin(a/2) n)           (scalar first, MATLAB's angle2quat),
//   r     = a n                              (a rotation vector, degrees).
//
// Canonical forms, so that every rotation has one output:
// - a quaternion has q0 >= 0; at q0 = 0 (a half turn) its largest |q_i| is
//   made positive (exact ties: the first of them; a tie that rounding breaks
//   may come out either way, both being the same rotation);
// - an axis-angle has angle in [0, 180] and a unit axis; at 0 the axis is
//   undefined and given as (1, 0, 0); at 180 it follows the quaternion rule;
// - a rotation vector has |r| in [0, 180], (0, 0, 0) for the identity.
//
// Every conversion below returns the doubles nearest the exact values of
// its input taken as given (given_rotation.hpp; README, Accuracy).
#pragma once

#include "aeroframe/rotation.hpp"

namespace aeroframe {

/// Scalar first: q0 = cos(a/2), (q1, q2, q3) = sin(a/2) n.  T = quat2dcm(q),
/// so zyx (45°, 5.73°, 0) gives (0.9227, -0.0191, 0.0462, 0.3822).
struct Quaternion {
  double q0, q1, q2, q3;
};

/// An axis (unit length in outputs; any non-zero length in inputs) and an
/// angle in degrees.
struct AxisAngle {
  Vec3 axis;
  double angle;
};

/// The axis scaled by the angle, in degrees: |r| is the angle.
struct RotationVector {
  Vec3 r;
};

/// The quaternion of a rotation matrix by Shepperd's method: the largest of
/// 4 q0², 4 q1², 4 q2², 4 q3² is taken from the trace and the diagonal and
/// the others divided by it, so no division is by a small number (the trace
/// formula alone loses all precision near 180°).
/// @param T a rotation matrix (checked by the caller, see check_rotation).
/// @return the canonical unit quaternion.
Quaternion quaternion(const Mat3& T);
/// The quaternion of the matrix of t (rotation.hpp), from the angles: each
/// component the double nearest its exact value (yaw 90 gives q0 = q3 =
/// 0.7071067811865476, sqrt 0.5 rounded).
Quaternion quaternion(const Turns& t);
/// The transfer matrix of a quaternion, quat2dcm(q / |q|), each element the
/// double nearest the exact one (GivenRotation: q / |q| is not rounded
/// first, so (sqrt 0.5, sqrt 0.5, 0, 0) -- each rounded up -- still gives 1
/// and 0).  A quaternion far from unit size (a component beyond 2^±400) is
/// scaled by a power of two first, exactly.
/// @param q a non-zero finite quaternion of any size, unit norm as a rule
///   (see normalised).
/// @return the passive transfer matrix T = quat2dcm(q / |q|).
/// @throws Error for a non-finite component, and for the zero quaternion
///   ("quaternion (0, 0, 0, 0) has no direction").
Mat3 matrix(const Quaternion& q);

/// q unchanged in direction, scaled to unit norm, made canonical: an input
/// that is not a unit quaternion is a mistake, not something to repair
/// silently, so only rounding (within tol) is taken out.  |q| is formed
/// without overflow or underflow (as unit() does), so the message gives it
/// for any finite q.
/// @param q the quaternion, finite components of any size.
/// @param tol the largest | |q| - 1 | accepted (1e-9 as a rule; >= 0).
/// @return the canonical unit quaternion.
/// @throws Error for a non-finite component; Error (Parameter::tolerance)
///   when | |q| - 1 | > tol (the message gives |q|, "inf" only when |q|
///   exceeds the largest double).
Quaternion normalised(const Quaternion& q, double tol);
/// The check of normalised alone, for a caller that keeps q as it is
/// (GivenRotation takes q / |q| itself).
/// @throws Error as normalised does.
void check_unit(const Quaternion& q, double tol);
/// q scaled to unit norm and made canonical, with no tolerance: any
/// non-zero quaternion is a direction (as MATLAB's quat2angle and scipy's
/// Rotation.from_quat take it).  The components are scaled by a power of
/// two (exact) before |q| is formed, so that nothing overflows or underflows:
/// (1e-200, 0, 0, 1e-200), (1e200, 1e200, 0, 0) and subnormal components
/// such as 4.9e-324 are directions like any other.
/// @param q the quaternion: finite components of any size, not all zero.
/// @return the canonical unit quaternion q / |q| (or -q / |q|).
/// @throws Error for a non-finite component, and for the zero quaternion
///   ("quaternion (0, 0, 0, 0) has no direction").
Quaternion unit(const Quaternion& q);
/// @return q or -q, whichever is canonical (the same rotation).
Quaternion canonical(const Quaternion& q);

/// @param aa any non-zero finite axis, of any length (1e155 or 1e-170
///   components alike: it is scaled by a power of two before |axis| is
///   formed); any finite angle, degrees (270 about n is 90 about -n).
/// @return the canonical unit quaternion.
/// @throws Error when the axis is (0, 0, 0) ("the axis (0, 0, 0) has no
///   direction") or not finite, or the angle is not finite.
Quaternion quaternion(const AxisAngle& aa);
/// @param q a unit quaternion (its vector part v may be tiny: |v| is formed
///   without underflow, so (1, 1e-170, 1e-170, 0) is a turn by
///   2 sqrt(2) 1e-170 radians, not the identity).
/// @return the canonical axis-angle: angle = 2 atan2(|v|, q0) in [0, 180]
///   degrees, accurate at 0 and at 180 alike; axis (1, 0, 0) when v = 0.
AxisAngle axis_angle(const Quaternion& q);

/// @param rv a rotation vector, degrees, finite components of any size
///   (|r| is formed without overflow or underflow: (1e-300, 0, 0) is a turn
///   by 1e-300 degrees about x); |r| may exceed 180.
/// @return the canonical unit quaternion; (1, 0, 0, 0) for r = 0.
/// @throws Error for a non-finite component, and when |r| exceeds the
///   largest double (components near 1e308).
Quaternion quaternion(const RotationVector& rv);
/// @param q a unit quaternion (as for axis_angle).
/// @return its canonical rotation vector, |r| in [0, 180]; (0, 0, 0) for the identity.
RotationVector rotation_vector(const Quaternion& q);

}  // namespace aeroframe
