// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/forces.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"

using namespace aeroframe;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("the issue's fin case: k 0.2, Cy_beta -1.5, Cx0 0.3, beta 0.1 rad") {
  const FinResult r = fin(-1.5, 0.3, 0.2, to_degrees(0.1));
  CHECK_THAT(r.cy_a, WithinAbs(-0.120362026, 5e-10));
  CHECK_THAT(r.cx, WithinAbs(0.302897403, 5e-10));
  REQUIRE(r.other_root);
  CHECK_THAT(*r.other_root, WithinAbs(49.95, 5e-3));
  CHECK_THAT(r.cy, WithinAbs(-0.15, 1e-16));
}

TEST_CASE("fin: the root solves the quadratic and gives Cy_beta beta along y_b") {
  const double cy_beta = GENERATE(take(10, random(-6.0, 6.0)));
  const double cx0 = GENERATE(take(3, random(0.0, 1.0)));
  const double k = GENERATE(take(3, random(0.0, 2.0)));
  const double beta = GENERATE(take(6, random(-30.0, 30.0)));
  FinResult r{};
  try {
    r = fin(cy_beta, cx0, k, beta);
  } catch (const Error&) {
    return;  // no real root for this draw: covered below
  }
  const double sb = sind(beta), cb = cosd(beta), c = cy_beta * to_radians(beta) + cx0 * sb;
  // residual of k sb y^2 - cb y + c, relative to the size of its terms
  const double scale = std::fabs(k * sb * r.cy_a * r.cy_a) + std::fabs(cb * r.cy_a) + std::fabs(c) + 1e-300;
  CHECK(std::fabs(k * sb * r.cy_a * r.cy_a - cb * r.cy_a + c) / scale <= 1e-14);
  // the definition the quadratic comes from: the body y component is Cy_beta beta
  CHECK_THAT(r.fy_b, WithinAbs(r.cy, 1e-14 * (1 + std::fabs(r.cy))));
  CHECK_THAT(-r.cx * sb + r.cy_a * cb, WithinAbs(cy_beta * to_radians(beta), 1e-14 * (1 + std::fabs(r.cy))));
  CHECK_THAT(r.fx_b, WithinAbs(-r.cx * cb - r.cy_a * sb, 1e-15));
  CHECK_THAT(r.cx, WithinAbs(cx0 + k * r.cy_a * r.cy_a, 1e-15));
  if (r.other_root) {  // the other root solves it too
    const double y = *r.other_root;
    CHECK(std::fabs(k * sb * y * y - cb * y + c) / (std::fabs(cb * y) + std::fabs(c)) <= 1e-13);
  }
}

TEST_CASE("fin: exact at beta = 0 and at k = 0; the physical root tends to Cy_beta beta") {
  const FinResult z = fin(-1.5, 0.3, 0.2, 0);
  CHECK(z.cy_a == 0);
  CHECK(z.cx == 0.3);
  CHECK_FALSE(z.other_root);  // linear
  CHECK_FALSE(std::signbit(z.cy_a));
  const double beta = 7;
  const FinResult lin = fin(-1.5, 0.3, 0, beta);
  CHECK(lin.cy_a == (-1.5 * to_radians(beta) + 0.3 * sind(beta)) / cosd(beta));
  CHECK_FALSE(lin.other_root);
  // As beta -> 0 the physical root goes to 0 with c = Cy_beta beta + Cx0 sb
  // (to first order (Cy_beta + Cx0) beta), the other root to infinity.
  const FinResult tiny = fin(-1.5, 0.3, 0.2, 1e-9);
  CHECK_THAT(tiny.cy_a, WithinRel((-1.5 + 0.3) * to_radians(1e-9), 1e-8));
  REQUIRE(tiny.other_root);
  CHECK(std::fabs(*tiny.other_root) > 1e10);
}

TEST_CASE("fin: Cy_beta per degree, and no real root is an error naming the discriminant") {
  const FinResult d = fin(-1.5 * degree, 0.3, 0.2, 5, true);
  const FinResult r = fin(-1.5, 0.3, 0.2, 5);
  CHECK_THAT(d.cy_a, WithinAbs(r.cy_a, 1e-15));
  // k sb c large and positive: cb^2 - 4 k sb c < 0
  CHECK_THROWS_WITH(fin(30, 0.3, 50, 20), Contains("no real root: the discriminant"));
  CHECK_THROWS_WITH(fin(30, 0.3, 50, 20), Contains("is negative"));
}

TEST_CASE("wind and body coefficients: beta = 0 gives the textbook CL and CD; round trip") {
  const double alpha = GENERATE(take(20, random(-30.0, 30.0)));
  const WindCoefficients w{0.03, 0, 0.5};
  const BodyCoefficients b = body_from_wind(w, {alpha, 0});
  const double ca = cosd(alpha), sa = sind(alpha);
  // CL = CN cos a - CA sin a, CD = CA cos a + CN sin a
  CHECK_THAT(w.cl, WithinAbs(b.cn() * ca - b.ca() * sa, 1e-15));
  CHECK_THAT(w.cd, WithinAbs(b.ca() * ca + b.cn() * sa, 1e-15));
  CHECK(b.cy == 0);
  const double beta = GENERATE(take(5, random(-20.0, 20.0)));
  const WindCoefficients w2{0.04, -0.07, 0.8};
  const WindCoefficients back = wind_from_body(body_from_wind(w2, {alpha, beta}), {alpha, beta});
  CHECK_THAT(back.cd, WithinAbs(w2.cd, 1e-15));
  CHECK_THAT(back.cy_a, WithinAbs(w2.cy_a, 1e-15));
  CHECK_THAT(back.cl, WithinAbs(w2.cl, 1e-15));
}

TEST_CASE("the wind-axis force has the reference's signs: drag along -x_a, lift along -z_a") {
  CHECK(wind_vector({1, 0, 0}) == Vec3(-1, 0, 0));
  CHECK(wind_vector({0, 1, 0}) == Vec3(0, 1, 0));
  CHECK(wind_vector({0, 0, 1}) == Vec3(0, 0, -1));
  // At alpha = 90 the air moves along z_b (x_a = (ca, 0, sa) = z_b), so
  // z_a = (-sa, 0, ca) = -x_b and the lift, along -z_a, is along +x_b.
  const BodyCoefficients b = body_from_wind({0, 0, 1}, {90, 0});
  CHECK(b.cx == 1);
  CHECK(b.cz == 0);
  // and the drag at alpha = 90 acts along -z_b
  CHECK(body_from_wind({1, 0, 0}, {90, 0}).cz == -1);
}
