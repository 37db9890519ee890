// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/representations.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "matrices.hpp"

using namespace aeroframe;
using aeroframe::test::max_diff;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

double qdiff(const Quaternion& a, const Quaternion& b) {
  // a half turn is canonical only up to the rounding that decides the sign
  // of q0 (a rotation vector of 180.00000000000003 degrees is a turn by a
  // little less about the opposite axis) or breaks a tie of its largest
  // components (0, r, -r): there q and -q both count
  if (std::fabs(a.q0) <= 4 * eps && std::fabs(b.q0) <= 4 * eps &&
      std::fabs(a.q0 + b.q0) + std::fabs(a.q1 + b.q1) + std::fabs(a.q2 + b.q2) + std::fabs(a.q3 + b.q3) <= 4 * eps)
    return 0;
  return std::max({std::fabs(a.q0 - b.q0), std::fabs(a.q1 - b.q1), std::fabs(a.q2 - b.q2), std::fabs(a.q3 - b.q3)});
}

// Rotations as axis and angle: the hard cases named, then random ones.
AxisAngle rotation_case() {
  const double r2 = std::sqrt(0.5), r3 = std::sqrt(1.0 / 3);
  const AxisAngle hard[] = {
      {Vec3(1, 0, 0), 0},         {Vec3(1, 0, 0), 180},         {Vec3(0, 1, 0), 180},
      {Vec3(0, 0, 1), 180},       {Vec3(r2, r2, 0), 180},       {Vec3(r3, -r3, r3), 180},
      {Vec3(0, r2, -r2), 180},    {Vec3(r3, r3, r3), 1e-9},     {Vec3(0, 0, 1), 1e-9},
      {Vec3(r3, r3, r3), 120},    {Vec3(0.6, 0, 0.8), 179.9999999}, {Vec3(0.6, 0.8, 0), 90},
      {Vec3(r2, 0, r2), 45},
  };
  const int k = GENERATE(range(0, 13 + 60));
  if (k < 13) return hard[k];
  std::mt19937_64 gen(static_cast<unsigned>(k));
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> a(0, 180);
  Vec3 axis(n(gen), n(gen), n(gen));
  return {axis.normalized(), a(gen)};
}

}  // namespace

TEST_CASE("quaternions: MATLAB angle2quat value, q0 >= 0, unit norm, round trip through Shepperd") {
  const Quaternion q = quaternion(euler_matrix(Sequence::parse("zyx"), to_degrees(0.7854), to_degrees(0.1), 0));
  CHECK_THAT(q.q0, WithinAbs(0.9227, 5e-5));
  CHECK_THAT(q.q1, WithinAbs(-0.0191, 5e-5));
  CHECK_THAT(q.q2, WithinAbs(0.0462, 5e-5));
  CHECK_THAT(q.q3, WithinAbs(0.3822, 5e-5));

  const double a = GENERATE(-180.0, -90.0, 0.0, 1e-9, 30.0, 179.999999, 180.0);
  const double b = GENERATE(-90.0, -45.0, 0.0, 10.0, 90.0);
  const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
  const Mat3 T = euler_matrix(Sequence::parse(name), a, b, 20);
  const Quaternion p = quaternion(T);
  CHECK(p.q0 >= 0);
  CHECK_THAT(p.q0 * p.q0 + p.q1 * p.q1 + p.q2 * p.q2 + p.q3 * p.q3, WithinAbs(1, 4 * eps));
  CHECK(max_diff(matrix(p), T) <= 1e-15);
}

TEST_CASE("MATLAB's documented quat2angle and angle2quat values") {
  // quat2angle([1 0 1 0]) = (0, 1.5708, 0) rad: MATLAB normalises first
  const double r = std::sqrt(0.5);
  const EulerAngles e = euler_angles(matrix({r, 0, r, 0}), Sequence::parse("zyx"), GimbalPolicy::zero_last, 1e-9);
  CHECK_THAT(e.angle1, WithinAbs(0, 1e-12));
  CHECK_THAT(to_radians(e.angle2), WithinAbs(1.5708, 5e-5));
  CHECK_THAT(e.angle3, WithinAbs(0, 1e-12));
  CHECK(e.gimbal_lock);
  // quat2angle([1 0.5 0.3 0.1], 'YXZ') = (0.8073, 0.7702, 0.5422) rad
  const double n = std::sqrt(1 + 0.25 + 0.09 + 0.01);
  const Quaternion q = normalised({1 / n, 0.5 / n, 0.3 / n, 0.1 / n}, 1e-15);
  const EulerAngles y = euler_angles(matrix(q), Sequence::parse("yxz"), GimbalPolicy::zero_last, 1e-9);
  CHECK_THAT(to_radians(y.angle1), WithinAbs(0.8073, 5e-5));
  CHECK_THAT(to_radians(y.angle2), WithinAbs(0.7702, 5e-5));
  CHECK_THAT(to_radians(y.angle3), WithinAbs(0.5422, 5e-5));
  // angle2quat(0.3, 0.1, 0.5, 'YXZ') = (0.9587, 0.0848, 0.1324, 0.2371)
  const Quaternion p =
      quaternion(euler_matrix(Sequence::parse("yxz"), to_degrees(0.3), to_degrees(0.1), to_degrees(0.5)));
  CHECK_THAT(p.q0, WithinAbs(0.9587, 5e-5));
  CHECK_THAT(p.q1, WithinAbs(0.0848, 5e-5));
  CHECK_THAT(p.q2, WithinAbs(0.1324, 5e-5));
  CHECK_THAT(p.q3, WithinAbs(0.2371, 5e-5));
}

TEST_CASE("axis-angle about x, y, z is Tx, Ty, Tz: the frame turned by +angle") {
  const double a = GENERATE(-170.0, -90.0, -1e-9, 0.0, 33.3, 90.0, 180.0, 270.0);
  INFO(a);
  CHECK(max_diff(matrix(quaternion(AxisAngle{Vec3(1, 0, 0), a})), Tx(a)) <= 2 * eps);
  CHECK(max_diff(matrix(quaternion(AxisAngle{Vec3(0, 2, 0), a})), Ty(a)) <= 2 * eps);  // any length
  CHECK(max_diff(matrix(quaternion(AxisAngle{Vec3(0, 0, 0.5), a})), Tz(a)) <= 2 * eps);
  CHECK(max_diff(matrix(quaternion(RotationVector{Vec3(0, 0, a)})), Tz(a)) <= 2 * eps);
}

TEST_CASE("quarter and half turns come out exact, though sqrt 0.5 is rounded in q") {
  const double a = GENERATE(-180.0, -90.0, 0.0, 90.0, 180.0, 270.0);
  CHECK(matrix(quaternion(AxisAngle{Vec3(1, 0, 0), a})) == Tx(a));
  CHECK(matrix(quaternion(AxisAngle{Vec3(0, 1, 0), a})) == Ty(a));
  CHECK(matrix(quaternion(RotationVector{Vec3(0, 0, a)})) == Tz(a));
}

TEST_CASE("half turns: q0 = 0 exactly, the largest component made positive, axis likewise") {
  const double r = std::sqrt(0.5);
  const Quaternion qx = quaternion(Tx(180)), qy = quaternion(Ty(180)), qz = quaternion(Tz(180));
  CHECK((qx.q0 == 0 && qx.q1 == 1 && qx.q2 == 0 && qx.q3 == 0));
  CHECK((qy.q0 == 0 && qy.q1 == 0 && qy.q2 == 1 && qy.q3 == 0));
  CHECK((qz.q0 == 0 && qz.q1 == 0 && qz.q2 == 0 && qz.q3 == 1));
  const Quaternion qd{0, r, r, 0};  // 180 degrees about (1,1,0)/sqrt 2
  const Quaternion back = quaternion(matrix(qd));
  CHECK(qdiff(back, qd) <= 2 * eps);
  // -y and +y give the same half turn: one output
  const AxisAngle m = axis_angle(quaternion(AxisAngle{Vec3(0, -1, 0), 180}));
  CHECK((m.axis == Vec3(0, 1, 0) && m.angle == 180));
  const AxisAngle d = axis_angle(quaternion(AxisAngle{Vec3(-0.6, 0, 0.8), 180}));
  CHECK(max_diff(Mat3(d.axis.asDiagonal()), Mat3(Vec3(-0.6, 0, 0.8).asDiagonal())) <= eps);
  CHECK(d.angle == 180);
  const Quaternion c = canonical({0, -0.6, 0, -0.8});
  CHECK((c.q1 == 0.6 && c.q3 == 0.8));
}

TEST_CASE("axis-angle and rotation vector: canonical ranges, identity, angles past 180") {
  const AxisAngle id = axis_angle({1, 0, 0, 0});
  CHECK((id.axis == Vec3(1, 0, 0) && id.angle == 0));
  CHECK(rotation_vector({1, 0, 0, 0}).r == Vec3::Zero());
  const Quaternion q0 = quaternion(RotationVector{Vec3::Zero()});
  CHECK((q0.q0 == 1 && q0.q1 == 0 && q0.q2 == 0 && q0.q3 == 0));
  // 270 about z is 90 about -z
  const AxisAngle w = axis_angle(quaternion(AxisAngle{Vec3(0, 0, 1), 270}));
  CHECK(max_diff(Mat3(w.axis.asDiagonal()), Mat3(Vec3(0, 0, -1).asDiagonal())) <= eps);
  CHECK_THAT(w.angle, WithinAbs(90, 1e-13));
  // -30 about x is 30 about -x
  const AxisAngle n = axis_angle(quaternion(AxisAngle{Vec3(1, 0, 0), -30}));
  CHECK((n.axis == Vec3(-1, 0, 0)));
  CHECK_THAT(n.angle, WithinAbs(30, 1e-13));
  // a 1e-9 degree rotation keeps its size and direction to full precision
  const RotationVector t = rotation_vector(quaternion(RotationVector{Vec3(3e-10, -4e-10, 0)}));
  CHECK_THAT(t.r.x(), WithinAbs(3e-10, 1e-24));
  CHECK_THAT(t.r.y(), WithinAbs(-4e-10, 1e-24));
  CHECK(t.r.z() == 0);
}

TEST_CASE("round trips among matrix, quaternion, axis-angle, rotation vector and Euler angles") {
  const AxisAngle given = rotation_case();
  INFO(given.axis.transpose() << " " << given.angle);
  const Quaternion q = quaternion(given);
  const Mat3 T = matrix(q);
  CHECK((T.transpose() * T - Mat3::Identity()).cwiseAbs().maxCoeff() <= 4 * eps);
  // matrix -> quaternion -> matrix
  CHECK(max_diff(matrix(quaternion(T)), T) <= 1e-15);
  CHECK(qdiff(quaternion(T), q) <= 1e-15);
  // quaternion -> axis-angle -> quaternion, and the angle itself
  const AxisAngle aa = axis_angle(q);
  CHECK(aa.angle >= 0);
  CHECK(aa.angle <= 180);
  CHECK_THAT(aa.angle, WithinAbs(given.angle, 1e-12));
  CHECK(max_diff(matrix(quaternion(aa)), T) <= 1e-15);
  CHECK(qdiff(quaternion(aa), q) <= 1e-15);
  CHECK_THAT(axis_angle(quaternion(aa)).angle, WithinAbs(aa.angle, 1e-12));
  // rotation vector
  const RotationVector rv = rotation_vector(q);
  CHECK_THAT(rv.r.norm(), WithinAbs(given.angle, 1e-12));
  CHECK(max_diff(matrix(quaternion(rv)), T) <= 1e-15);
  CHECK(qdiff(quaternion(rv), q) <= 1e-15);
  // axis-angle from the matrix, the way the CLI goes
  const AxisAngle am = axis_angle(quaternion(T));
  CHECK_THAT(am.angle, WithinAbs(given.angle, 1e-12));
  if (given.angle > 1e-6 && given.angle < 180) CHECK((am.axis - given.axis).cwiseAbs().maxCoeff() <= 1e-12);
  // Euler angles of every sequence and back; lock is declared within tol,
  // which trades ~tol of the matrix for a defined free angle: tight here
  const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
  const Sequence seq = Sequence::parse(name);
  const EulerAngles e = euler_angles(T, seq, GimbalPolicy::zero_last, 1e-14);
  INFO(name << " " << e.angle1 << " " << e.angle2 << " " << e.angle3 << " lock " << e.gimbal_lock << " diff "
            << max_diff(euler_matrix(seq, e.angle1, e.angle2, e.angle3), T));
  CHECK(max_diff(euler_matrix(seq, e.angle1, e.angle2, e.angle3), T) <= 1e-15);
}

TEST_CASE("bad inputs are errors that say what is wrong") {
  CHECK_THROWS_WITH(normalised({1.5, 0, 0, 0}, 1e-9),
                    "quaternion is not a unit quaternion: |q| = 1.5, off by 0.5, more than the tolerance 1e-09");
  CHECK_THROWS_WITH(normalised({0.9227, -0.0191, 0.0462, 0.3822}, 1e-9), Contains("|q| = 0.9999756897, off by -2.43e-05"));
  const Quaternion ok = normalised({0.9227, -0.0191, 0.0462, 0.3822}, 1e-4);
  CHECK_THAT(ok.q0 * ok.q0 + ok.q1 * ok.q1 + ok.q2 * ok.q2 + ok.q3 * ok.q3, WithinAbs(1, 4 * eps));
  const Quaternion flipped = normalised({-1, 0, 0, 0}, 1e-9);
  CHECK(flipped.q0 == 1);
  CHECK_THROWS_WITH(normalised({std::nan(""), 0, 0, 0}, 1e-9), "quaternion has a non-finite component");
  CHECK_THROWS_WITH(quaternion(AxisAngle{Vec3::Zero(), 30}), "axis-angle: the axis (0, 0, 0) has no direction");
  CHECK_THROWS_WITH(quaternion(AxisAngle{Vec3(1, 0, 0), INFINITY}), "axis-angle has a non-finite component");
  CHECK_THROWS_WITH(quaternion(RotationVector{Vec3(1, std::nan(""), 0)}), "rotation vector has a non-finite component");
}

// Expected values below are from Python: fractions for exact norms,
// decimal (100 digits) for the trigonometry of the exact inputs.
namespace {
constexpr double tiny = std::numeric_limits<double>::denorm_min();  // 4.9e-324
}  // namespace

TEST_CASE("unit: any non-zero finite quaternion is a direction, of any size") {
  using Catch::Matchers::WithinULP;
  const double r2 = 0.7071067811865476;  // 1/sqrt 2, correctly rounded
  // (1e-200, 0, 0, 1e-200): q0 = cos(a/2), q3 = sin(a/2): 90 degrees about z
  const Quaternion a = unit({1e-200, 0, 0, 1e-200});
  CHECK_THAT(a.q0, WithinULP(r2, 1));
  CHECK(a.q1 == 0);
  CHECK(a.q2 == 0);
  CHECK_THAT(a.q3, WithinULP(r2, 1));
  const AxisAngle aa = axis_angle(a);
  CHECK_THAT(aa.angle, WithinAbs(90, 1e-13));
  CHECK_THAT(aa.axis.z(), WithinULP(1.0, 1));
  // (1e200, 1e200, 0, 0): 90 degrees about x
  const Quaternion b = unit({1e200, 1e200, 0, 0});
  CHECK_THAT(b.q0, WithinULP(r2, 1));
  CHECK_THAT(b.q1, WithinULP(r2, 1));
  CHECK(b.q2 == 0);
  CHECK(b.q3 == 0);
  // subnormal: 3 and 4 times the smallest double scale exactly, 3/5 and 4/5
  const Quaternion c = unit({0, 0, 3 * tiny, -4 * tiny});
  CHECK(c.q0 == 0);  // a half turn, canonical: the largest |q_i| positive
  CHECK(c.q2 == -0.6);
  CHECK(c.q3 == 0.8);
  CHECK(unit({tiny, 0, 0, 0}).q0 == 1);
  // the largest doubles: |q| = 2 * 1.8e308 would overflow unscaled
  const Quaternion d = unit({-1.7976931348623157e308, 0, 0, -1.7976931348623157e308});
  CHECK_THAT(d.q0, WithinULP(r2, 1));
  CHECK_THAT(d.q3, WithinULP(r2, 1));
  // an ordinary quaternion: what normalised gives, to the bit
  const Quaternion e = unit({0.5, -0.5, 0.5, 0.5000000001});
  const Quaternion f = normalised({0.5, -0.5, 0.5, 0.5000000001}, 1e-9);
  CHECK((e.q0 == f.q0 && e.q1 == f.q1 && e.q2 == f.q2 && e.q3 == f.q3));
  // no tolerance: (2, 0, 0, 0) is the identity
  CHECK(unit({2, 0, 0, 0}).q0 == 1);
  CHECK_THROWS_WITH(unit({0, 0, 0, 0}), Catch::Matchers::Equals("quaternion (0, 0, 0, 0) has no direction"));
  CHECK_THROWS_WITH(unit({0, -0.0, 0, 0}), Contains("has no direction"));
  CHECK_THROWS_WITH(unit({NAN, 1, 0, 0}), Contains("non-finite"));
  CHECK_THROWS_WITH(unit({1, INFINITY, 0, 0}), Contains("non-finite"));
}

TEST_CASE("normalised and matrix form |q| without overflow or underflow") {
  // |q| = 1e155 and 1e-170: the message gives them, not inf or 0
  CHECK_THROWS_WITH(normalised({1e155, 0, 0, 0}, 1e-9), Contains("|q| = 1e+155"));
  CHECK_THROWS_WITH(normalised({0, 1e-170, 0, 0}, 1e-9), Contains("|q| = 1e-170"));
  CHECK_THROWS_WITH(normalised({1e308, 1e308, 0, 0}, 1e-9), Contains("|q| = 1.414213562e+308"));
  CHECK_THROWS_WITH(normalised({1.5e308, 1.5e308, 0, 0}, 1e-9), Contains("|q| = inf"));  // 2.1e308: beyond
  CHECK_THROWS_WITH(normalised({NAN, 0, 0, 0}, 1e-9), Contains("non-finite"));
  // T does not depend on |q|: 2^k q gives the same matrix
  const Mat3 Tx90 = (Mat3() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();
  CHECK(max_diff(matrix({1e200, 1e200, 0, 0}), Tx90) <= 2 * eps);
  CHECK(max_diff(matrix({1e-200, 1e-200, 0, 0}), Tx90) <= 2 * eps);
  CHECK(max_diff(matrix({3 * tiny, 3 * tiny, 0, 0}), Tx90) <= 2 * eps);
  CHECK_THROWS_WITH(matrix({0, 0, 0, 0}), Contains("has no direction"));
  CHECK_THROWS_WITH(matrix({1, 0, NAN, 0}), Contains("non-finite"));
}

TEST_CASE("axis-angle: an axis of any non-zero length is a direction") {
  const double c15 = 0.9659258262890683, s15 = 0.25881904510252074, s15r2 = 0.18301270189221933;  // sin 15 / sqrt 2
  const Quaternion a = quaternion(AxisAngle{{1e155, 1e155, 0}, 30});  // |axis|^2 = 2e310 overflows unscaled
  CHECK_THAT(a.q0, WithinAbs(c15, 2e-16));
  CHECK_THAT(a.q1, WithinAbs(s15r2, 2e-16));
  CHECK_THAT(a.q2, WithinAbs(s15r2, 2e-16));
  CHECK(a.q3 == 0);
  const double axes[] = {2e-162, 1e-170, 1e-300, 5 * tiny, 1.7976931348623157e308};
  for (double x : axes) {
    const Quaternion q = quaternion(AxisAngle{{x, 0, 0}, 30});
    CHECK_THAT(q.q0, WithinAbs(c15, 2e-16));
    CHECK_THAT(q.q1, WithinAbs(s15, 2e-16));  // 0.2329 for 2e-162 before: its square is subnormal
  }
  CHECK_THROWS_WITH(quaternion(AxisAngle{{0, 0, 0}, 30}), Contains("the axis (0, 0, 0) has no direction"));
  CHECK_THROWS_WITH(quaternion(AxisAngle{{0, -0.0, 0}, 30}), Contains("the axis (0, 0, 0) has no direction"));
}

TEST_CASE("rotation vectors of tiny and huge components") {
  using Catch::Matchers::WithinRel;
  using Catch::Matchers::WithinULP;
  // 1e-300 degrees about x: q1 = sin(0.5e-300 degrees), representable
  const Quaternion a = quaternion(RotationVector{{1e-300, 0, 0}});
  CHECK(a.q0 == 1);
  CHECK_THAT(a.q1, WithinRel(8.726646259971648e-303, 4 * eps));
  // (3e-200, 0, 4e-200): 5e-200 degrees about (0.6, 0, 0.8)
  const Quaternion b = quaternion(RotationVector{{3e-200, 0, 4e-200}});
  CHECK(b.q0 == 1);
  CHECK_THAT(b.q1, WithinRel(2.617993877991494e-202, 4 * eps));
  CHECK(b.q2 == 0);
  CHECK_THAT(b.q3, WithinRel(3.490658503988659e-202, 4 * eps));
  // 1e-310 degrees: subnormal; q1 = 1e-310 pi / 360, on the subnormal grid
  CHECK_THAT(quaternion(RotationVector{{1e-310, 0, 0}}).q1, WithinULP(8.72664625995e-313, 1));
  // 1e155 degrees about x: a/2 = 5e154 = 152 (mod 360), q = -(cos 152, sin 152, 0, 0)
  const Quaternion c = quaternion(RotationVector{{1e155, 0, 0}});
  CHECK_THAT(c.q0, WithinAbs(0.882947592858927, 2e-16));
  CHECK_THAT(c.q1, WithinAbs(-0.46947156278589075, 2e-16));
  CHECK_THROWS_WITH(quaternion(RotationVector{{1.5e308, 1.5e308, 0}}), Contains("more than the largest double"));
}

TEST_CASE("axis_angle and rotation_vector of quaternions with a tiny vector part") {
  using Catch::Matchers::WithinRel;
  using Catch::Matchers::WithinULP;
  const double r2 = 0.7071067811865476;
  // |v| = sqrt(2) 1e-170, whose square underflows: 2 |v| radians
  const AxisAngle a = axis_angle({1, 1e-170, 1e-170, 0});
  CHECK_THAT(a.angle, WithinRel(1.6205693690827908e-168, 4 * eps));
  CHECK_THAT(a.axis.x(), WithinULP(r2, 1));
  CHECK_THAT(a.axis.y(), WithinULP(r2, 1));
  const RotationVector r = rotation_vector({1, 1e-170, 1e-170, 0});
  CHECK_THAT(r.r.x(), WithinRel(1.1459155902616464e-168, 4 * eps));
  CHECK_THAT(r.r.y(), WithinRel(1.1459155902616464e-168, 4 * eps));
  CHECK(r.r.z() == 0);
  // subnormal vector part (3, 4, 0) tiny: axis (0.6, 0.8, 0), angle 2 * 5 tiny
  // radians = 2.83e-321 degrees (573 tiny)
  const AxisAngle b = axis_angle({1, 3 * tiny, 4 * tiny, 0});
  CHECK(b.angle == 2.83e-321);
  CHECK(b.axis.x() == 0.6);
  CHECK(b.axis.y() == 0.8);
  // and the plain cases stay: identity, half turn
  CHECK(axis_angle({1, 0, 0, 0}).angle == 0);
  CHECK(axis_angle({0, 1e-300, 0, 0}).angle == 180);
}
