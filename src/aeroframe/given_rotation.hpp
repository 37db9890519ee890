// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A rotation as it was given -- a chain of turns (Euler angles), a matrix,
// a quaternion, an axis and angle, or a rotation vector -- and each of its
// representations evaluated from what was given and rounded once.
//
// Why a class: converting through an intermediate rounds twice.  The
// quaternion of an axis-angle, rounded, then turned into a matrix, gives
// matrix elements up to an ulp or two from the matrix of the axis-angle
// itself; a GivenRotation keeps the axis-angle and evaluates the matrix
// from it (README, Accuracy).  The conventions are representations.hpp's:
// passive transfers, scalar-first quaternions, canonical forms.
#pragma once

#include <utility>
#include <variant>

#include "aeroframe/representations.hpp"
#include "aeroframe/rotation.hpp"
#include "aeroframe/units.hpp"

namespace aeroframe {

class GivenRotation {
 public:
  // Every constructor takes the units (units.hpp) of what it is given
  // (units.in: the angles of turns, axis-angle, rotation vector) and of
  // what the methods return (units.out: the angle of axis_angle(), the
  // components of rotation_vector(), the Euler angles, with
  // units.heading360 for a first angle about z).

  /// The rotation of a chain of turns (euler_turns, axis_turns).
  explicit GivenRotation(const Turns& t, const Units& units = {});
  /// A rotation matrix, as it is: the caller checks it (check_rotation,
  /// with its tolerance); its elements are taken as exact.
  /// @throws Error for a non-finite element.
  explicit GivenRotation(const Mat3& T, const Units& units = {});
  /// A quaternion of any non-zero size, taken as the direction q / |q|
  /// (normalised() is the check of a unit quaternion, for callers that
  /// want one).
  /// @throws Error as unit() does.
  explicit GivenRotation(const Quaternion& q, const Units& units = {});
  /// An axis of any non-zero length and any finite angle, degrees (or
  /// units.in).
  /// @throws Error as quaternion(AxisAngle) does.
  explicit GivenRotation(const AxisAngle& aa, const Units& units = {});
  /// A rotation vector, degrees (or units.in), finite components.
  /// @throws Error as quaternion(RotationVector) does.
  explicit GivenRotation(const RotationVector& rv, const Units& units = {});

  /// A rotation given in a form other than turns, inside a product.
  using Middle = std::variant<Mat3, Quaternion, AxisAngle, RotationVector>;
  /// left * T * right, or left * T^T * right with `transposed`: a chain of
  /// turns through a rotation T given in another form.  This is a transfer
  /// through the attitude T_b0 given as a quaternion, matrix, axis-angle or
  /// rotation vector (frames.hpp, transfer_rotation): T_a0 = T_ab T_b0.
  struct Product {
    Turns left;
    Middle middle;
    bool transposed = false;
    Turns right;
  };
  /// The product left * T * right (T^T with `transposed`), evaluated as a
  /// whole and rounded once by each method.  A T given as turns is spliced
  /// into the chain.
  /// @param left, right turns whose angles are in units.in.
  /// @param T any rotation that is not itself a product, its angles in
  ///   units.in too (T.units().in == units.in).
  /// @param units of the product, as the constructors take them.
  /// @throws Error when T is a product or its unit is not units.in, or when
  ///   the turns of all three are more than nine.
  static GivenRotation product(const Turns& left, const GivenRotation& T, bool transposed, const Turns& right,
                               const Units& units);

  /// Each element the double nearest the exact element (a matrix as given
  /// comes back as it is).
  Mat3 matrix() const;
  /// The canonical unit quaternion, each component the double nearest the
  /// exact one (the sign rule applies to the rounded components).
  Quaternion quaternion() const;
  /// The canonical axis-angle: angle in [0, 180] ([0, pi] in radians) and the unit axis, each
  /// the double nearest the exact value; axis (1, 0, 0) and angle 0 for
  /// the identity.
  AxisAngle axis_angle() const;
  /// The canonical rotation vector, angle times axis, each component the
  /// double nearest the exact one; (0, 0, 0) for the identity.
  RotationVector rotation_vector() const;
  /// The Euler angles of seq, each the double nearest the exact angle, as
  /// euler_angles(Mat3, ...) defines them.
  /// @param tol gimbal lock where the lock measure is at most tol.
  EulerAngles euler_angles(Sequence seq, GimbalPolicy policy, double tol) const;

  /// What was given.
  using Form = std::variant<Turns, Mat3, Quaternion, AxisAngle, RotationVector, Product>;
  const Form& given() const { return given_; }
  const Units& units() const { return units_; }

 private:
  GivenRotation(Form f, const Units& units) : given_(std::move(f)), units_(units) {}
  Form given_;
  Units units_;
};

}  // namespace aeroframe
