// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/rates.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/frames.hpp"

using namespace aeroframe;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("body rates from Euler rates, checked against the rotation vectors") {
  const double psi = GENERATE(take(5, random(-180.0, 180.0)));
  const double theta = GENERATE(take(4, random(-89.0, 89.0)));
  const double phi = GENERATE(take(4, random(-180.0, 180.0)));
  const double pd = 3, td = -2, sd = 5;
  // Omega_b0 = psi' z_0 + theta' y_1 + phi' x_b, each expressed in Rb
  const Vec3 expect = T_b0({psi, theta, phi}) * Vec3(0, 0, sd) + Tx(phi) * Vec3(0, td, 0) + Vec3(pd, 0, 0);
  const BodyRates b = body_rates(phi, theta, {pd, td, sd});
  CHECK((Vec3(b.p, b.q, b.r) - expect).norm() <= 1e-14);
}

TEST_CASE("body -> euler -> body to 1e-12 relative") {
  const double theta = GENERATE(take(10, random(-89.9, 89.9)));
  const double phi = GENERATE(take(10, random(-180.0, 180.0)));
  const double p = GENERATE(take(2, random(-50.0, 50.0)));
  const BodyRates in{p, 7, -11};
  const EulerRates e = euler_rates(phi, theta, in);
  const BodyRates back = body_rates(phi, theta, e);
  CHECK_THAT(back.p, WithinRel(in.p, 1e-12) || WithinAbs(in.p, 1e-12));
  CHECK_THAT(back.q, WithinRel(in.q, 1e-12));
  CHECK_THAT(back.r, WithinRel(in.r, 1e-12));
}

TEST_CASE("the inverse is singular at cos theta = 0, detected with the tolerance") {
  CHECK_THROWS_WITH(euler_rates(10, 90, {1, 2, 3}), Contains("theta = 90: the rates are singular at cos theta = 0"));
  CHECK_THROWS_AS(euler_rates(10, -90, {1, 2, 3}), Error);
  CHECK_THROWS_AS(euler_rates(10, 90 - 1e-12, {1, 2, 3}), Error);
  CHECK_THROWS_WITH(euler_rates(0, 90, {1, 2, 3}, 1e-9, "gamma"), Contains("cos gamma = 0"));
  CHECK_NOTHROW(euler_rates(10, 90 - 1e-3, {1, 2, 3}));
}

TEST_CASE("aerodynamic rates: the closed form equals Omega_ab + Omega_b0 built from vectors") {
  const double alpha = GENERATE(take(8, random(-30.0, 30.0)));
  const double beta = GENERATE(take(8, random(-30.0, 30.0)));
  const double ad = 2, bd = -3;
  const BodyRates b{10, 4, -6};
  // In Ra: Omega_a0 = T_ab Omega_b0 + beta' z_a - alpha' T_ab y_b
  const Mat3 Tab = T_ba({alpha, beta}).transpose();
  const Vec3 expect = Tab * Vec3(b.p, b.q, b.r) + Vec3(0, 0, bd) - ad * (Tab * Vec3(0, 1, 0));
  const BodyRates a = aero_rates(alpha, beta, ad, bd, b);
  CHECK((Vec3(a.p, a.q, a.r) - expect).norm() <= 1e-13);
}

TEST_CASE("small-angle aerodynamic rates: pa and ra second order, qa drops -p sin beta") {
  auto err = [](double h) -> Vec3 {  // a Vec3, not an expression of a dead temporary
    const BodyRates b{10, 2, 8};     // q = alpha' = 2: the (q - alpha') sin beta term vanishes
    const BodyRates e = aero_rates(4 * h, 3 * h, 2, 1, b), x = aero_rates_approx(4 * h, 3 * h, 2, 1, b);
    return Vec3(x.p - e.p, x.q - e.q, x.r - e.r);
  };
  const Vec3 e1 = err(1), e2 = err(0.5);
  INFO(e1.transpose() << " / " << e2.transpose());
  CHECK(std::fabs(e1[0] / e2[0]) > 3.5);
  CHECK(std::fabs(e1[2] / e2[2]) > 3.5);
  // the slides' q_a ~ q - alpha' leaves out -(p ca + r sa) sb: first order in beta
  for (double h : {1.0, 0.5}) {
    const double a = 4 * h, b = 3 * h;
    CHECK_THAT(err(h)[1], WithinAbs((10 * cosd(a) + 8 * sind(a)) * sind(b), 1e-14));
  }
  // and the first-order terms are there with their sign: p_a - p ~ + r alpha, r_a - r ~ - p alpha
  const BodyRates x = aero_rates_approx(2, 0, 0, 0, {10, 0, 8});
  CHECK_THAT(x.p, WithinAbs(10 + 8 * to_radians(2), 1e-15));
  CHECK_THAT(x.r, WithinAbs(8 - 10 * to_radians(2), 1e-15));
  CHECK(aero_rates_approx(2, 0, 3, 1, {10, 5, 8}).q == 2);
}

TEST_CASE("rates: the singular case carries the tolerance tag, inputs are checked and named per set") {
  try {
    (void)euler_rates(10, 90, {1, 2, 3}, 1e-9, attitude_euler_names);
    FAIL("no Error");
  } catch (const Error& e) {
    CHECK(e.parameter() == Error::Parameter::tolerance);
    CHECK_THAT(std::string(e.what()), Contains("|cos theta| = 0 is not above the tolerance 1e-09"));
  }
  // near the tolerance: cos theta = sin(90 - theta) ~ (90 - theta) degree
  CHECK_NOTHROW(euler_rates(0, 90 - 2e-7, {1, 2, 3}, 1e-9));   // cos ~ 3.5e-9
  CHECK_THROWS_AS(euler_rates(0, 90 - 5e-8, {1, 2, 3}, 1e-9), Error);  // cos ~ 8.7e-10
  CHECK_THROWS_WITH(body_rates(0, 91, {1, 2, 3}), Contains("theta = 91 is out of range"));
  CHECK_THROWS_WITH(body_rates(0, 91, {1, 2, 3}, path_euler_names), Contains("gamma = 91 is out of range"));
  CHECK_THROWS_WITH(body_rates(NAN, 0, {1, 2, 3}, path_euler_names), Equals("mu is not a finite number"));
  CHECK_THROWS_WITH(body_rates(0, 0, {1, INFINITY, 3}), Equals("thetadot is not a finite number"));
  CHECK_THROWS_WITH(body_rates(0, 0, {1, 2, NAN}, path_euler_names), Equals("chidot is not a finite number"));
  CHECK_THROWS_WITH(euler_rates(0, 0, {1, NAN, 3}, 1e-9, path_euler_names), Equals("qa is not a finite number"));
  CHECK_THROWS_WITH(euler_rates(0, 0, {NAN, 2, 3}, 1e-9, "gamma"), Equals("pa is not a finite number"));
  CHECK_THROWS_WITH(aero_rates(0, 90 + 2e-9, 0, 0, {1, 2, 3}), Contains("|beta| must be at most 90 degrees"));
  CHECK_NOTHROW(aero_rates(0, 90 + 1e-9, 0, 0, {1, 2, 3}));
  CHECK_THROWS_WITH(aero_rates_approx(0, 0, NAN, 0, {1, 2, 3}), Equals("alphadot is not a finite number"));
  CHECK_THROWS_WITH(aero_rates(0, 0, 0, 0, {1, 2, -INFINITY}), Equals("r is not a finite number"));
}

TEST_CASE("aero_rates_approx is a correctly rounded evaluation of its formula") {
  // expected: mpmath at 40 digits (tests/accuracy); double arithmetic
  // printed each 1 ulp off
  CHECK(aero_rates_approx(3.92863, -8.020563, -83.282849, 76.752335, {70.335115, -31.093423, -49.752396}).r ==
        22.17723399117195);
  CHECK(aero_rates_approx(6.904594, -8.741016, 58.398007, -48.555712, {2.865319, -34.076741, -85.215219}).p ==
        -7.403787988617587);
}

// The attitude given as a rotation: theta and phi are its zyx angles,
// unrounded.  Expected values: mpmath at 50 digits (Rodrigues' matrix of
// the axis (1, 2, 3) and 40 degrees, its zyx angles, the rate equations).
TEST_CASE("body_rates and euler_rates: the attitude as a rotation (T_b0)") {
  const GivenRotation T(AxisAngle{Vec3(1, 2, 3), 40});
  const EulerRates e = euler_rates(T, BodyRates{1, 2, 3});
  CHECK(e.phidot == 2.0575349154112867);
  CHECK(e.thetadot == 1.063535357245972);
  CHECK(e.psidot == 3.6037858761587986);
  const BodyRates b = body_rates(T, EulerRates{1, 2, 3});
  CHECK(b.p == 0.11964671174762628);
  CHECK(b.q == 2.733476407492343);
  CHECK(b.r == 2.1801570625865443);
  SECTION("at gimbal lock the Euler rates are refused, naming theta") {
    const GivenRotation lock(AxisAngle{Vec3(0, 1, 0), 90});
    CHECK_THROWS_WITH(euler_rates(lock, BodyRates{1, 2, 3}), Catch::Matchers::Contains("theta = 90"));
    // and the body rates take phi = 0 (zero_last): p = phidot - psidot, q = thetadot, r = 0
    const BodyRates at = body_rates(lock, EulerRates{1, 2, 3});
    CHECK(at.p == -2);
    CHECK(at.q == 2);
    CHECK(at.r == 0);
  }
}
