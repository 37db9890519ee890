// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Quaternion kinematics against the time derivative of the quaternion of a
// rotating attitude, taken by central differences: the attitude moves with
// given Euler rates, its body rates come from the Euler-rate relation
// (rates.hpp, tested on its own), and its quaternion from T_b0.
#include "aeroframe/quaternion_rates.hpp"
#include "aeroframe/given_rotation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "aeroframe/error.hpp"
#include "aeroframe/frames.hpp"

using namespace aeroframe;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

Quaternion q_of(const Attitude& a) { return quaternion(T_b0(a)); }

double dot(const Quaternion& a, const QuaternionRates& d) {
  return a.q0 * d.q0dot + a.q1 * d.q1dot + a.q2 * d.q2dot + a.q3 * d.q3dot;
}

}  // namespace

TEST_CASE("quaternion_rates is the derivative of the attitude quaternion (central differences)") {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> angle(-170, 170), pitch(-80, 80), rate(-50, 50);
  for (int i = 0; i < 500; ++i) {
    const Attitude a{angle(rng), pitch(rng), angle(rng)};
    const EulerRates e{rate(rng), rate(rng), rate(rng)};  // degrees/s
    const BodyRates w = body_rates(a.phi, a.theta, e);
    const double h = 1e-5;  // s
    auto at = [&](double t) { return q_of({a.psi + e.psidot * t, a.theta + e.thetadot * t, a.phi + e.phidot * t}); };
    Quaternion q = at(0), qp = at(h), qm = at(-h);
    // the canonical quaternions of nearby attitudes share their sign, except across q0 = 0
    if (qp.q0 * q.q0 + qp.q1 * q.q1 + qp.q2 * q.q2 + qp.q3 * q.q3 < 0) qp = {-qp.q0, -qp.q1, -qp.q2, -qp.q3};
    if (qm.q0 * q.q0 + qm.q1 * q.q1 + qm.q2 * q.q2 + qm.q3 * q.q3 < 0) qm = {-qm.q0, -qm.q1, -qm.q2, -qm.q3};
    const QuaternionRates d = quaternion_rates(q, w);
    const QuaternionRates fd{(qp.q0 - qm.q0) / (2 * h), (qp.q1 - qm.q1) / (2 * h), (qp.q2 - qm.q2) / (2 * h),
                             (qp.q3 - qm.q3) / (2 * h)};
    const double size = std::sqrt(fd.q0dot * fd.q0dot + fd.q1dot * fd.q1dot + fd.q2dot * fd.q2dot + fd.q3dot * fd.q3dot);
    INFO("psi theta phi " << a.psi << " " << a.theta << " " << a.phi);
    CHECK_THAT(d.q0dot, WithinAbs(fd.q0dot, 1e-7 * size));
    CHECK_THAT(d.q1dot, WithinAbs(fd.q1dot, 1e-7 * size));
    CHECK_THAT(d.q2dot, WithinAbs(fd.q2dot, 1e-7 * size));
    CHECK_THAT(d.q3dot, WithinAbs(fd.q3dot, 1e-7 * size));
    // tangent to the unit sphere, and back to the body rates
    CHECK_THAT(dot(q, d), WithinAbs(0, 1e-15 * (size + 1)));
    const BodyRates back = body_rates(q, d);
    const double wsize = std::hypot(w.p, w.q, w.r);
    CHECK_THAT(back.p, WithinAbs(w.p, 1e-14 * wsize));
    CHECK_THAT(back.q, WithinAbs(w.q, 1e-14 * wsize));
    CHECK_THAT(back.r, WithinAbs(w.r, 1e-14 * wsize));
  }
}

TEST_CASE("quaternion_rates: hand values, -q gives -qdot, and the checks") {
  // a roll at p = 180 deg/s from level, north: q = (1, 0, 0, 0), qdot = 1/2 (0, pi, 0, 0)
  const QuaternionRates d = quaternion_rates({1, 0, 0, 0}, {180, 0, 0});
  CHECK_THAT(d.q0dot, WithinAbs(0, 0));
  CHECK_THAT(d.q1dot, WithinAbs(M_PI / 2, 1e-15));
  CHECK_THAT(d.q2dot, WithinAbs(0, 0));
  // yaw at r = 90 deg/s from psi = 90: q = (cos 45, 0, 0, sin 45), qdot = 1/2 q (x) (0, 0, 0, pi/2)
  const double c = std::sqrt(0.5);
  const QuaternionRates y = quaternion_rates({c, 0, 0, c}, {0, 0, 90});
  CHECK_THAT(y.q0dot, WithinAbs(-c * M_PI / 4, 1e-15));
  CHECK_THAT(y.q3dot, WithinAbs(c * M_PI / 4, 1e-15));
  // q and -q are the same attitude: the sign of q is kept (JSBSim's q0 < 0)
  const QuaternionRates n = quaternion_rates({-c, 0, 0, -c}, {0, 0, 90});
  CHECK(n.q0dot == -y.q0dot);
  CHECK(n.q3dot == -y.q3dot);
  const BodyRates back = body_rates({-c, 0, 0, -c}, n);
  CHECK_THAT(back.r, WithinAbs(90, 1e-13));
  CHECK_THROWS_WITH(quaternion_rates({0.9, 0, 0, 0}, {1, 2, 3}), Contains("not a unit quaternion"));
  CHECK_THROWS_WITH(quaternion_rates({1, 0, 0, 0}, {NAN, 2, 3}), Contains("p is not a finite number"));
  CHECK_THROWS_WITH(body_rates(Quaternion{1, 0, 0, 0}, QuaternionRates{0.5, 0, 0, 0}), Contains("changes |q|"));
  try {
    body_rates(Quaternion{1, 0, 0, 0}, QuaternionRates{0.5, 0, 0, 0});
  } catch (const Error& e) {
    CHECK(e.parameter() == Error::Parameter::tolerance);
  }
}

TEST_CASE("quaternion kinematics are correctly rounded, from psi theta phi and from q as given") {
  // expected: mpmath at 40 digits (tests/accuracy); the double formulas,
  // through the rounded quaternion, printed each 1 ulp off
  const QuaternionRates a = quaternion_rates(Attitude{-51.700091, -2.677228, 4.697268}, BodyRates{27.219621, 6.597684, 84.425871});
  CHECK(a.q0dot == 0.31614321242643806);
  const QuaternionRates b = quaternion_rates(Attitude{92.582472, 61.68833, 17.600538}, BodyRates{-81.41528, -43.532759, -50.271535});
  CHECK(b.q0dot == 0.21862997653778496);
  CHECK(b.q1dot == -0.43966564680768316);
  const BodyRates w = body_rates(Quaternion{0.8993543180363986, 0.02669204521732677, -0.038868961987354206, -0.43467062144274954},
                                 QuaternionRates{0.22220306738231818, 0.3545801114917449, 0.6255962947393942, 0.4255808163125022});
  CHECK(w.p == 6.5976839999999966);
  const BodyRates v = body_rates(Quaternion{-0.07140526633474208, 0.4723020173181998, 0.8301754595708315, -0.28747312692351285},
                                 QuaternionRates{-0.06349564030962146, -0.5090854640841626, 0.4418464780533544, 0.4553536388311075});
  CHECK(v.q == 10.299307);
  // the angles' quaternion is the canonical one: (180, -90, 180) has q0 < 0
  // before its sign is made canonical
  const QuaternionRates c = quaternion_rates(Attitude{180, -90, 180}, BodyRates{0, 0, 0});
  CHECK((c.q0dot == 0 && c.q1dot == 0 && c.q2dot == 0 && c.q3dot == 0));
  // the angles' quaternion is the one GivenRotation rounds (the same sign)
  const Quaternion q = GivenRotation(euler_turns(Sequence::parse("zyx"), 30, 10, 20)).quaternion();
  const BodyRates back = body_rates(q, quaternion_rates(Attitude{30, 10, 20}, BodyRates{1, 2, 3}));
  CHECK_THAT(back.p, Catch::Matchers::WithinULP(1.0, 2));
  CHECK_THAT(back.r, Catch::Matchers::WithinULP(3.0, 2));
  CHECK_THROWS_WITH(quaternion_rates(Attitude{NAN, 0, 0}, BodyRates{0, 0, 0}), Catch::Matchers::Contains("not a finite"));
}

TEST_CASE("quaternion kinematics of any size (QuaternionSize::any): the exact function of the direction") {
  // mpmath at 40 digits (the review's row; the CLI rounded q / |q| first,
  // and printed 0.014677763664785485)
  const Quaternion q{0.0039135002839396655, -0.00048558129585484145, 0.005977510722749527, -0.0019539728130700063};
  const BodyRates w{-50.31468302849014, -64.04665008337136, 55.96592611684875};
  CHECK(quaternion_rates(q, w, 1e-9, QuaternionSize::any).q1dot == 0.01467776366478551);
  // omega = 2 q* (x) qdot / |q|^2 and the qdot of q / |q| do not change when
  // q and qdot are scaled together: by 3 (exact for these short components,
  // and not a power of two), the correctly rounded results are the same
  const Quaternion p{0.375, -0.125, 0.5, 0.25}, p3{1.125, -0.375, 1.5, 0.75};
  const QuaternionRates a = quaternion_rates(p, w, 1e-9, QuaternionSize::any);
  const QuaternionRates b = quaternion_rates(p3, w, 1e-9, QuaternionSize::any);
  CHECK((a.q0dot == b.q0dot && a.q1dot == b.q1dot && a.q2dot == b.q2dot && a.q3dot == b.q3dot));
  // d = (-q1, q0, -q3, q2) / 3 is tangent to p
  const QuaternionRates d{0.125, 0.375, -0.25, 0.5}, d3{0.375, 1.125, -0.75, 1.5};
  const BodyRates x = body_rates(p, d, 1e-9, QuaternionSize::any), y = body_rates(p3, d3, 1e-9, QuaternionSize::any);
  CHECK((x.p == y.p && x.q == y.q && x.r == y.r));
  // qdot / |q| goes with q / |q|: twice qdot is twice the rates
  const BodyRates z = body_rates(p3, {2 * d3.q0dot, 2 * d3.q1dot, 2 * d3.q2dot, 2 * d3.q3dot}, 1e-9, QuaternionSize::any);
  CHECK((z.p == 2 * x.p && z.q == 2 * x.q && z.r == 2 * x.r));
  CHECK_THROWS_WITH(quaternion_rates({0, 0, 0, 0}, w, 1e-9, QuaternionSize::any), Catch::Matchers::Contains("no direction"));
  // without ::any, the size is checked
  CHECK_THROWS_WITH(quaternion_rates(q, w), Catch::Matchers::Contains("not a unit quaternion"));
}

TEST_CASE("quaternion_rates of a huge yaw: 1e40 degrees, halved exactly") {
  // mpmath at 4000 bits (1e40 mod 360 = 112): the review's row printed 0
  const QuaternionRates d = quaternion_rates(Attitude{1e40, 0, 0}, BodyRates{1, 2, 3});
  CHECK(d.q0dot == -0.021704152895740285);
  CHECK(d.q3dot == 0.014639635979027038);
}

// Expected values: mpmath at 50 digits, q = (cos 20, sin 20 (1, 2, 3) /
// sqrt 14), qdot = 1/2 q (x) (0, omega).
TEST_CASE("quaternion_rates: the attitude as a rotation in another form") {
  const QuaternionRates d = quaternion_rates(GivenRotation(AxisAngle{Vec3(1, 2, 3), 40}), BodyRates{1, 2, 3});
  CHECK(d.q0dot == -0.011167682912907853);
  CHECK(d.q1dot == 0.008200365094704303);
  CHECK(d.q2dot == 0.016400730189408606);
  CHECK(d.q3dot == 0.02460109528411291);
  // the canonical sign (q0 >= 0): an axis-angle of -320 degrees is the same rotation
  const QuaternionRates e = quaternion_rates(GivenRotation(AxisAngle{Vec3(1, 2, 3), -320}), BodyRates{1, 2, 3});
  CHECK(e.q0dot == d.q0dot);
  CHECK(e.q3dot == d.q3dot);
}
