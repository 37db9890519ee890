// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Transfer matrices (doc/conventions.md §2): elementary rotations, the twelve Euler
// sequences, angle extraction with a gimbal-lock policy, DCM validation.
// Quaternions, axis-angle and rotation vectors: representations.hpp.
//
// Convention: every matrix here is *passive*.  T_{2/1} takes the coordinates
// of a vector in frame 1 to its coordinates in frame 2, T_{2/1}[i][j] =
// e_i(2) . e_j(1); chains compose right to left, T_31 = T_32 T_21; the
// reverse transfer is the transpose.  Angles are in degrees.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

#include "aeroframe/units.hpp"

namespace aeroframe {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

enum class Axis { x = 0, y = 1, z = 2 };

/// Elementary transfer matrices: the frame turned by +a degrees about one axis.
///   Tx(a) = [1 0 0; 0 ca sa; 0 -sa ca], Ty(b) = [cb 0 -sb; 0 1 0; sb 0 cb],
///   Tz(c) = [cc sc 0; -sc cc 0; 0 0 1].
/// @param a, b, c, angle degrees, any finite value.
/// @return the passive matrix T_{turned/original}.
/// @throws Error ("angle is not a finite number") for NaN or inf.
Mat3 Tx(double a);
Mat3 Ty(double b);
Mat3 Tz(double c);
/// @param axis x, y or z.  @param angle as for Tx.
Mat3 T_axis(Axis axis, double angle);

/// An Euler sequence such as "zyx": the first letter is the first rotation.
/// The twelve valid ones are the six Tait-Bryan (xyz xzy yxz yzx zxy zyx)
/// and the six proper Euler sequences (xyx xzx yxy yzy zxz zyz).
struct Sequence {
  std::array<Axis, 3> axes;

  /// @param name one of sequence_names, in any case.
  /// @return the sequence.
  /// @throws Error for any other name; the message lists the valid ones.
  static Sequence parse(std::string_view name);
  /// @return the lower-case name, e.g. "zyx".
  std::string name() const;
  /// @return true for the proper Euler sequences (first axis = last axis).
  bool proper() const { return axes[0] == axes[2]; }
};

/// The twelve names, in the order of the contract.
inline constexpr std::array<std::string_view, 12> sequence_names = {
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

/// T = T_{a3}(angle3) T_{a2}(angle2) T_{a1}(angle1) for the sequence a1 a2 a3:
/// "zyx 30 10 20" is Tx(20) Ty(10) Tz(30), i.e. T_b0 for (psi, theta, phi).
/// No range is imposed: a generic sequence has no pitch limit of its own.
/// @param seq the sequence.  @param angle1, angle2, angle3 degrees, finite,
///   first rotation first.
/// @return the passive transfer matrix, each element the double nearest its
///   exact value (as T_axis, T_b0 and the other matrices of the library).
/// @throws Error naming angle1, angle2 or angle3 when it is not finite.
Mat3 euler_matrix(Sequence seq, double angle1, double angle2, double angle3);

/// What to do with the free angle at gimbal lock, where only the sum or the
/// difference of the first and third angles is defined.
enum class GimbalPolicy {
  zero_last,   ///< angle3 = 0 (MATLAB's ZeroR3, scipy)
  zero_first,  ///< angle1 = 0
};

struct EulerAngles {
  double angle1, angle2, angle3;  ///< degrees, first rotation first
  bool gimbal_lock;               ///< the middle rotation is at a singularity
};

/// Angles of `seq` that reproduce T.
/// @param T a rotation matrix (check it with check_rotation first: the
///   angles of anything else are not defined, and no check is made here).
/// @param seq the sequence.  @param policy the free angle at gimbal lock.
/// @param tol lock is declared when the cosine (Tait-Bryan) or sine
///   (proper) of angle2 is at most tol.
/// @param units units.out is the unit of the angles (units.in is not read);
///   with units.heading360 the first angle of a sequence that starts with z
///   (a heading) is in [0, 360) ([0, 2 pi)).
/// @return angle1, angle3 in (-180, 180]; angle2 in [-90, 90] (Tait-Bryan)
///   or [0, 180] (proper Euler), degrees (or in radians), each the double
///   nearest the exact angle of the given elements; and whether lock was
///   declared.
EulerAngles euler_angles(const Mat3& T, Sequence seq, GimbalPolicy policy, double tol, const Units& units = {});

/// How far T is from a rotation.
struct RotationDefect {
  double orthonormality;  ///< max_ij |(T^T T - I)_ij|
  double determinant;
};
/// @param T any matrix.  @return max |T^T T - I| over the elements, and det T.
RotationDefect rotation_defect(const Mat3& T);

/// @param T the matrix to check.  @param tol the largest max |T^T T - I| accepted.
/// @throws Error for a non-finite element or a negative determinant (a
///   reflection); Error (Parameter::tolerance) when max |T^T T - I| > tol.
///   The message says by how much T fails.
void check_rotation(const Mat3& T, double tol);

/// One elementary rotation of a chain: T_axis(axis, angle), degrees.
struct Turn {
  Axis axis;
  double angle;
};

/// A rotation as the elementary rotations that make it, so that each of
/// its forms (the matrix, its Euler angles, its quaternion) is evaluated
/// from the angles themselves and rounded once (see "Accuracy" in the
/// README): T = T_axis(turn[0]) T_axis(turn[1]) ... T_axis(turn[count - 1]).
struct Turns {
  std::array<Turn, 9> turn{};
  int count = 0;
  /// Appends T_axis(axis, angle) on the right.
  /// @throws Error when all nine places are taken.
  void push(Axis axis, double angle);
};

/// The one turn of T_axis(axis, angle).
/// @throws Error ("angle is not a finite number") for NaN or inf.
Turns axis_turns(Axis axis, double angle);

/// The turns of euler_matrix(seq, angle1, angle2, angle3): the rotation
/// about seq's third axis on the left.
/// @throws Error naming angle1, angle2 or angle3 when it is not finite.
Turns euler_turns(Sequence seq, double angle1, double angle2, double angle3);

/// @param t the turns (finite angles: the functions that make turns check).
/// @param unit the unit of t's angles.
/// @return the matrix of t, each element the double nearest its exact value.
Mat3 matrix(const Turns& t, AngleUnit unit = AngleUnit::degrees);

/// The Euler angles of the matrix of t, as euler_angles(matrix(t), ...)
/// would give them for the exact matrix: each the double nearest its exact
/// value (integer angles come back exactly).
/// @param units units.in is the unit of t's angles, units.out of the
///   result's; with units.heading360 the first angle of a sequence that
///   starts with z (a heading) is in [0, 360) ([0, 2 pi)).
EulerAngles euler_angles(const Turns& t, Sequence seq, GimbalPolicy policy, double tol, const Units& units = {});

}  // namespace aeroframe
