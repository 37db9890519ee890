// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/given_rotation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "aeroframe/error.hpp"

using namespace aeroframe;
using Catch::Matchers::Contains;

// Expected values: mpmath at 40 digits of the exact rotation of the given
// doubles (the formulas of representations.hpp), each rounded once.  The
// old conversions, through a rounded quaternion, printed the marked ones
// 1 to 3 ulp off.

TEST_CASE("GivenRotation: an axis-angle's matrix from the axis-angle itself") {
  // 90 degrees about (1, 1, 1): diagonal 1/3, off-diagonal 1/3 +- 1/sqrt 3
  const Mat3 T = GivenRotation(AxisAngle{Vec3(1, 1, 1), 90}).matrix();
  for (int i = 0; i < 3; ++i) CHECK(T(i, i) == 0.3333333333333333);
  CHECK(T(0, 1) == 0.9106836025229591);  // through the quaternion: ...959
  CHECK(T(1, 2) == 0.9106836025229591);
  CHECK(T(2, 0) == 0.9106836025229591);
  CHECK(T(1, 0) == -0.24401693585629244);  // through the quaternion: ...236
  CHECK(T(2, 1) == -0.24401693585629244);
  CHECK(T(0, 2) == -0.24401693585629244);
}

TEST_CASE("GivenRotation: a rotation vector's matrix and quaternion") {
  // (30, -40, 0): 50 degrees about (0.6, -0.8, 0)
  const GivenRotation r(RotationVector{Vec3(30, -40, 0)});
  const Mat3 T = r.matrix();
  CHECK(T(0, 0) == 0.7713840701993852);  // through the quaternion: ...385
  CHECK(T(0, 1) == -0.17146194735046114);
  CHECK(T(1, 0) == -0.17146194735046114);
  CHECK(T(0, 2) == 0.6128355544951825);
  CHECK(T(2, 0) == -0.6128355544951825);
  CHECK(T(1, 1) == 0.8714035394871542);
  CHECK(T(1, 2) == 0.45962666587138684);
  CHECK(T(2, 1) == -0.45962666587138684);
  CHECK(T(2, 2) == 0.6427876096865394);  // through the quaternion: ...393
  const Quaternion q = r.quaternion();
  CHECK(q.q0 == 0.9063077870366499);
  CHECK(q.q1 == 0.2535709570444197);
  CHECK(q.q2 == -0.33809460939255953);  // through the rounded axis: ...596
  CHECK(q.q3 == 0);
}

TEST_CASE("GivenRotation: a quaternion's axis, angle and Euler angles") {
  // (1/2, 1/2, 1/2, 1/2): 120 degrees about (1, 1, 1) / sqrt 3
  const AxisAngle a = GivenRotation(Quaternion{0.5, 0.5, 0.5, 0.5}).axis_angle();
  CHECK(a.angle == 120);
  CHECK(a.axis.x() == 0.5773502691896257);  // 1 / (sqrt 3 rounded) is ...258
  CHECK(a.axis.y() == 0.5773502691896257);
  CHECK(a.axis.z() == 0.5773502691896257);
  const RotationVector v = GivenRotation(Quaternion{0.5, 0.5, 0.5, 0.5}).rotation_vector();
  CHECK(v.r.x() == 69.2820323027551);
  // a quaternion not quite unit, taken as q / |q|
  const EulerAngles e =
      GivenRotation(Quaternion{0.9227, -0.0191, 0.0462, 0.3822}).euler_angles(Sequence::parse("zyx"),
                                                                             GimbalPolicy::zero_last, 1e-9);
  CHECK(e.angle1 == 45.00074191387426);  // through the rounded matrix: ...265
  CHECK(e.angle2 == 5.731245493601618);
  CHECK(e.angle3 == 0.0039239390009279795);  // through the rounded matrix: ...928125
  CHECK_FALSE(e.gimbal_lock);
  // the size of q does not matter: 2^-600 q and 2^600 q are the same rotation
  for (double s : {0x1p-600, 0x1p600}) {
    const EulerAngles f = GivenRotation(Quaternion{0.9227 * s, -0.0191 * s, 0.0462 * s, 0.3822 * s})
                              .euler_angles(Sequence::parse("zyx"), GimbalPolicy::zero_last, 1e-9);
    CHECK(f.angle1 == e.angle1);
    CHECK(f.angle3 == e.angle3);
  }
}

TEST_CASE("GivenRotation: a matrix and a chain of turns come back as given, exact values exactly") {
  Mat3 T;
  T << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  const GivenRotation m(T);
  CHECK(m.matrix() == T);
  const Quaternion q = m.quaternion();
  CHECK((q.q0 == 0.5 && q.q1 == 0.5 && q.q2 == 0.5 && q.q3 == 0.5));
  const GivenRotation t(euler_turns(Sequence::parse("zyx"), 30, 10, 20));
  const EulerAngles e = t.euler_angles(Sequence::parse("zyx"), GimbalPolicy::zero_last, 1e-9);
  CHECK((e.angle1 == 30 && e.angle2 == 10 && e.angle3 == 20));
  // 90 about z in every form: the matrix (0 1 0; -1 0 0; 0 0 1) exactly
  Mat3 Z;
  Z << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  CHECK(GivenRotation(AxisAngle{Vec3(0, 0, 5), 90}).matrix() == Z);
  CHECK(GivenRotation(RotationVector{Vec3(0, 0, 90)}).matrix() == Z);
  CHECK(GivenRotation(axis_turns(Axis::z, 90)).matrix() == Z);
  const Quaternion h = GivenRotation(RotationVector{Vec3(0, 0, 90)}).quaternion();
  CHECK((h.q0 == 0.7071067811865476 && h.q3 == 0.7071067811865476 && h.q1 == 0 && h.q2 == 0));
  // the identity
  const AxisAngle id = GivenRotation(RotationVector{Vec3(0, 0, 0)}).axis_angle();
  CHECK((id.angle == 0 && id.axis == Vec3(1, 0, 0)));
}

TEST_CASE("GivenRotation: a half turn keeps the canonical sign, and the checks of the forms") {
  // 180 about -y is 180 about +y: one output
  const AxisAngle m = GivenRotation(AxisAngle{Vec3(0, -1, 0), 180}).axis_angle();
  CHECK((m.axis == Vec3(0, 1, 0) && m.angle == 180));
  const Quaternion q = GivenRotation(AxisAngle{Vec3(0, -1, 0), 180}).quaternion();
  CHECK((q.q0 == 0 && q.q2 == 1));
  CHECK_THROWS_WITH(GivenRotation(Quaternion{0, 0, 0, 0}), Contains("has no direction"));
  CHECK_THROWS_WITH(GivenRotation(Quaternion{1, NAN, 0, 0}), Contains("non-finite"));
  CHECK_THROWS_WITH(GivenRotation(AxisAngle{Vec3(0, 0, 0), 10}), Contains("the axis (0, 0, 0) has no direction"));
  CHECK_THROWS_WITH(GivenRotation(AxisAngle{Vec3(1, 0, 0), INFINITY}), Contains("non-finite"));
  CHECK_THROWS_WITH(GivenRotation(RotationVector{Vec3(1.5e308, 1.5e308, 0)}), Contains("more than the largest double"));
  Mat3 bad = Mat3::Identity();
  bad(0, 1) = NAN;
  CHECK_THROWS_WITH(GivenRotation(bad), Contains("non-finite"));
}

TEST_CASE("GivenRotation: huge angles and large rotation vectors (the review's rows, mpmath at 4000 bits)") {
  // 1e40 degrees is 112 mod 360: halving it is exact, and adds no bound
  const Quaternion q = GivenRotation(AxisAngle{Vec3(0, 0, 1), 1e40}).quaternion();
  CHECK(q.q0 == 0.5591929034707468);
  CHECK(q.q3 == 0.8290375725550417);
  const AxisAngle a = GivenRotation(AxisAngle{Vec3(0, 0, 1), 1e40}).axis_angle();
  CHECK((a.angle == 112 && a.axis == Vec3(0, 0, 1)));
  // |r| near 1e9 degrees: its double-double low part (1e-7) folded into the
  // reduced angle before the first tier's kernel
  const Mat3 T = GivenRotation(RotationVector{Vec3(-432305508.9864477, 248748625.62509406, -783829057.9412913)}).matrix();
  CHECK(T(2, 2) == 0.494966097433452);
  const Mat3 U = GivenRotation(RotationVector{Vec3(0, -524989898.01524556, 936646737.8840272)}).matrix();
  CHECK(U(0, 0) == 0.4383711424869393);
}

TEST_CASE("GivenRotation::product: turns on either side of a rotation, or of its transpose") {
  // passive elementary matrices at 90 degrees, written out: Tx(90), Ty(-90)
  Mat3 X, Y, P;
  X << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  Y << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  P << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // a rotation (a cyclic permutation)
  const Turns left = axis_turns(Axis::x, 90), right = axis_turns(Axis::y, -90);
  const Units deg{};
  CHECK(GivenRotation::product(left, GivenRotation(P), false, right, deg).matrix() == X * P * Y);
  CHECK(GivenRotation::product(left, GivenRotation(P), true, right, deg).matrix() == X * P.transpose() * Y);
  // the inverse rotation as a quaternion of any size: (1, 1, 1, 1) / 2 is P^T
  const GivenRotation q(Quaternion{2, 2, 2, 2});
  REQUIRE(q.matrix() == P.transpose());
  CHECK(GivenRotation::product(left, q, true, right, deg).matrix() == X * P * Y);
  // X P^T is the half turn about (1, 1, 0): q = (0, 1, 1, 0) / sqrt 2
  const Quaternion h = GivenRotation::product(left, q, false, Turns{}, deg).quaternion();
  CHECK(h.q0 == 0);
  CHECK(h.q1 == std::sqrt(0.5));
  CHECK(h.q2 == std::sqrt(0.5));
  CHECK(h.q3 == 0);
  SECTION("a rotation given as turns is spliced in (reversed and negated when transposed)") {
    const GivenRotation t(euler_turns(Sequence::parse("zyx"), 90, -90, 90));
    CHECK(GivenRotation::product(left, t, true, right, deg).matrix() ==
          X * matrix(euler_turns(Sequence::parse("zyx"), 90, -90, 90)).transpose() * Y);
  }
  SECTION("no product inside a product; no units apart") {
    const GivenRotation inner = GivenRotation::product(left, q, false, right, deg);
    CHECK_THROWS_WITH(GivenRotation::product(left, inner, false, right, deg), Catch::Matchers::Contains("internal"));
    CHECK_THROWS(GivenRotation::product(left, q, false, right, Units{AngleUnit::radians, AngleUnit::radians, false}));
  }
}
