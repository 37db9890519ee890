// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/rotation.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <tuple>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "matrices.hpp"

using namespace aeroframe;
using aeroframe::test::max_diff;
using aeroframe::test::rows;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();


}  // namespace

TEST_CASE("elementary matrices match their written forms") {
  const double a = GENERATE(-170.0, -90.0, -33.3, 0.0, 1e-9, 17.0, 90.0, 180.0);
  const double s = std::sin(a * degree), c = std::cos(a * degree);
  const double tol = 4 * eps;
  CHECK(max_diff(Tx(a), rows({1, 0, 0, 0, c, s, 0, -s, c})) <= tol);
  CHECK(max_diff(Ty(a), rows({c, 0, -s, 0, 1, 0, s, 0, c})) <= tol);
  CHECK(max_diff(Tz(a), rows({c, s, 0, -s, c, 0, 0, 0, 1})) <= tol);
}

TEST_CASE("a passive Tz(90) takes the x axis of the old frame to -y of the new") {
  // e_x(0) seen from a frame turned +90 degrees about z lies along -y.
  const Vec3 v = Tz(90) * Vec3(1, 0, 0);
  CHECK(v == Vec3(0, -1, 0));
  CHECK(Tx(90) * Vec3(0, 1, 0) == Vec3(0, 0, -1));
  CHECK(Ty(90) * Vec3(0, 0, 1) == Vec3(-1, 0, 0));
}

TEST_CASE("sequence names parse and print") {
  for (auto n : sequence_names) CHECK(Sequence::parse(n).name() == n);
  CHECK(Sequence::parse("ZYX").name() == "zyx");
  CHECK(Sequence::parse("zxz").proper());
  CHECK_FALSE(Sequence::parse("zyx").proper());
  CHECK_THROWS_WITH(Sequence::parse("zzx"), Contains("unknown Euler sequence \"zzx\""));
  CHECK_THROWS_AS(Sequence::parse("xy"), Error);
}

TEST_CASE("euler_matrix composes the first letter first") {
  // rounded once from the angles, the products of rounded factors within a
  // few ulp; the wrong order is 0.01 or more away
  CHECK(max_diff(euler_matrix(Sequence::parse("zyx"), 30, 10, 20), Tx(20) * Ty(10) * Tz(30)) <= 1e-15);
  CHECK(max_diff(euler_matrix(Sequence::parse("zxz"), 30, 10, 20), Tz(20) * Tx(10) * Tz(30)) <= 1e-15);
  CHECK(max_diff(euler_matrix(Sequence::parse("yxz"), 1, 2, 3), Tz(3) * Tx(2) * Ty(1)) <= 1e-15);
  CHECK(max_diff(euler_matrix(Sequence::parse("zyx"), 30, 10, 20), Tz(30) * Ty(10) * Tx(20)) > 0.01);
}

namespace {
// Random angles plus the hand-picked hard ones: the pitch singularity,
// the ±180 wrap, and tiny angles.
auto angle_triples() {
  using T = std::tuple<double, double, double>;
  return GENERATE(
      T{0, 0, 0}, T{30, 10, 20}, T{180, 0, 0}, T{-180, 0, 0}, T{0, 90, 0}, T{0, -90, 0}, T{45, 90, 30},
      T{-120, -90, 170}, T{1e-9, 1e-9, 1e-9}, T{179.999999, 89.999999, -179.999999}, T{90, 45, -90},
      T{180, 180, 180}, T{-0.0, -0.0, -0.0});
}
}  // namespace

TEST_CASE("every sequence gives a rotation: orthonormal to 4 ulp, det +1, inverse = transpose") {
  const auto [a, b, c] = angle_triples();
  const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
  const Mat3 T = euler_matrix(Sequence::parse(name), a, b, c);
  INFO(name << " " << a << " " << b << " " << c);
  CHECK((T.transpose() * T - Mat3::Identity()).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK_THAT(T.determinant(), WithinAbs(1, 4 * eps));
  CHECK(max_diff(T.inverse(), T.transpose()) <= 4 * eps);
}

TEST_CASE("random rotations: orthonormality, det and composition") {
  const double a = GENERATE(take(40, random(-180.0, 180.0)));
  const double b = GENERATE(take(3, random(-90.0, 90.0)));
  const double c = GENERATE(take(2, random(-180.0, 180.0)));
  const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
  const Sequence seq = Sequence::parse(name);
  const Mat3 T = euler_matrix(seq, a, b, c);
  CHECK((T.transpose() * T - Mat3::Identity()).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK_THAT(T.determinant(), WithinAbs(1, 4 * eps));
  // composition: T_{3/0} = T_{3/2} T_{2/1} T_{1/0}, one elementary step at a time
  const Mat3 T1 = T_axis(seq.axes[0], a);
  const Mat3 T2 = T_axis(seq.axes[1], b) * T1;
  CHECK(max_diff(T_axis(seq.axes[2], c) * T2, T) <= 4 * eps);
  // a rotation about an axis by a then by b is one by a + b
  CHECK(max_diff(T_axis(seq.axes[0], a) * T_axis(seq.axes[0], b), T_axis(seq.axes[0], a + b)) <= 8 * eps);
}

TEST_CASE("angle extraction inverts euler_matrix for all twelve sequences") {
  const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
  const Sequence seq = Sequence::parse(name);
  const double a = GENERATE(take(25, random(-179.0, 179.0)));
  const double c = GENERATE(take(4, random(-179.0, 179.0)));
  const double b = seq.proper() ? GENERATE(take(4, random(1.0, 179.0))) : GENERATE(take(4, random(-89.0, 89.0)));
  const EulerAngles e = euler_angles(euler_matrix(seq, a, b, c), seq, GimbalPolicy::zero_last, 1e-9);
  INFO(name << " " << a << " " << b << " " << c);
  CHECK_FALSE(e.gimbal_lock);
  CHECK_THAT(e.angle1, WithinAbs(a, 1e-12));
  CHECK_THAT(e.angle2, WithinAbs(b, 1e-12));
  CHECK_THAT(e.angle3, WithinAbs(c, 1e-12));
}

TEST_CASE("extraction near and at the singularity reproduces the matrix") {
  const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
  const Sequence seq = Sequence::parse(name);
  const double lock = seq.proper() ? GENERATE(0.0, 180.0) : GENERATE(90.0, -90.0);
  const double off = GENERATE(0.0, 1e-12, -1e-12, 1e-6);
  const double b = lock + (lock > 0 ? -1 : 1) * std::fabs(off);  // off the lock, towards the inside
  const double a = GENERATE(-150.0, 37.0, 180.0);
  const double c = GENERATE(-20.0, 110.0);
  const Mat3 T = euler_matrix(seq, a, b, c);
  const GimbalPolicy policy = GENERATE(GimbalPolicy::zero_last, GimbalPolicy::zero_first);
  const EulerAngles e = euler_angles(T, seq, policy, 1e-9);
  INFO(name << " a=" << a << " b=" << b << " c=" << c);
  CHECK(e.gimbal_lock == (std::fabs(off) < 1e-9));  // detected by tolerance, not an exact compare
  if (e.gimbal_lock) {
    if (policy == GimbalPolicy::zero_last) CHECK(e.angle3 == 0);
    else CHECK(e.angle1 == 0);
  }
  CHECK(max_diff(euler_matrix(seq, e.angle1, e.angle2, e.angle3), T) <= 2e-9);
  CHECK(e.angle1 > -180);
  CHECK(e.angle1 <= 180);
  CHECK(e.angle3 > -180);
  CHECK(e.angle3 <= 180);
}

TEST_CASE("exact lock: zyx at theta = 90 keeps psi - phi (zero-last) or phi - psi (zero-first)") {
  const Sequence zyx = Sequence::parse("zyx");
  const Mat3 T = euler_matrix(zyx, 50, 90, 20);  // only psi - phi = 30 is defined
  const EulerAngles last = euler_angles(T, zyx, GimbalPolicy::zero_last, 1e-9);
  CHECK(last.gimbal_lock);
  CHECK_THAT(last.angle1, WithinAbs(30, 1e-12));
  CHECK(last.angle2 == 90);
  CHECK(last.angle3 == 0);
  const EulerAngles first = euler_angles(T, zyx, GimbalPolicy::zero_first, 1e-9);
  CHECK(first.angle1 == 0);
  CHECK_THAT(first.angle3, WithinAbs(-30, 1e-12));
}

TEST_CASE("MATLAB angle2dcm values") {
  // angle2dcm(0.7854, 0.1, 0) (ZYX, radians)
  const Mat3 A = euler_matrix(Sequence::parse("zyx"), to_degrees(0.7854), to_degrees(0.1), 0);
  const Mat3 A_ref = rows({0.7036, 0.7036, -0.0998, -0.7071, 0.7071, 0, 0.0706, 0.0706, 0.9950});
  CHECK(max_diff(A, A_ref) <= 5e-5);
  // angle2dcm(0.3, 0.1, 0.5, 'YXZ')
  const Sequence yxz = Sequence::parse("yxz");
  const Mat3 B = euler_matrix(yxz, to_degrees(0.3), to_degrees(0.1), to_degrees(0.5));
  const Mat3 B_ref = rows({0.8525, 0.4770, -0.2136, -0.4321, 0.8732, 0.2254, 0.2940, -0.0998, 0.9506});
  CHECK(max_diff(B, B_ref) <= 5e-5);
  // extracting YXZ from the matrix written to 14 significant digits gives back (0.3, 0.1, 0.5)
  Mat3 B14;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.14g", B(i, j));
      B14(i, j) = std::strtod(buf, nullptr);
    }
  const EulerAngles e = euler_angles(B14, yxz, GimbalPolicy::zero_last, 1e-9);
  CHECK_THAT(to_radians(e.angle1), WithinAbs(0.3, 1e-13));
  CHECK_THAT(to_radians(e.angle2), WithinAbs(0.1, 1e-13));
  CHECK_THAT(to_radians(e.angle3), WithinAbs(0.5, 1e-13));
}

TEST_CASE("check_rotation accepts rotations and says by how much others fail") {
  CHECK_NOTHROW(check_rotation(euler_matrix(Sequence::parse("zxz"), 10, 20, 30), 1e-9));
  Mat3 M = Tz(30);
  M(0, 0) += 1e-6;
  CHECK_THROWS_WITH(check_rotation(M, 1e-9), Contains("max |T^T T - I| = 1.73e-06 exceeds the tolerance 1e-09"));
  CHECK_NOTHROW(check_rotation(M, 1e-5));
  CHECK_THROWS_WITH(check_rotation(-Mat3::Identity(), 1e-9), Contains("determinant is -1 (a reflection)"));
  Mat3 N = Mat3::Identity();
  N(1, 1) = std::nan("");
  CHECK_THROWS_WITH(check_rotation(N, 1e-9), Contains("non-finite"));
}


TEST_CASE("elementary and Euler matrices refuse non-finite angles, check_rotation is tagged") {
  CHECK_THROWS_WITH(Tx(NAN), Equals("angle is not a finite number"));
  CHECK_THROWS_WITH(T_axis(Axis::z, INFINITY), Equals("angle is not a finite number"));
  CHECK_THROWS_WITH(euler_matrix(Sequence::parse("zyx"), 0, NAN, 0), Equals("angle2 is not a finite number"));
  try {
    check_rotation(2 * Mat3::Identity(), 1e-9);
    FAIL("no Error");
  } catch (const Error& e) {
    CHECK(e.parameter() == Error::Parameter::tolerance);
  }
  // near the tolerance: I + e in one element has max |T^T T - I| = 2e + e^2
  Mat3 M = Mat3::Identity();
  M(0, 0) += 4e-10;
  CHECK_NOTHROW(check_rotation(M, 1e-9));
  M(0, 0) = 1 + 6e-10;
  CHECK_THROWS_AS(check_rotation(M, 1e-9), Error);
}
