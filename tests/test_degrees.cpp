// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/degrees.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace aeroframe;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinULP;

TEST_CASE("sincosd is exact at the multiples of 30 and 45 degrees") {
  const double h = std::sqrt(3.0) / 2, r = std::sqrt(0.5);
  struct Case { double x, s, c; };
  const Case cases[] = {
      {0, 0, 1},      {30, 0.5, h},   {45, r, r},     {60, h, 0.5},     {90, 1, 0},      {120, h, -0.5},
      {135, r, -r},   {150, 0.5, -h}, {180, 0, -1},   {210, -0.5, -h},  {225, -r, -r},   {270, -1, 0},
      {300, -h, 0.5}, {315, -r, r},   {360, 0, 1},    {-30, -0.5, h},   {-90, -1, 0},    {-180, 0, -1},
      {-270, 1, 0},   {720, 0, 1},    {540, 0, -1},   {-45, -r, r},     {1e6 * 360, 0, 1}};
  for (const auto& k : cases) {
    double s, c;
    sincosd(k.x, s, c);
    INFO("x = " << k.x);
    CHECK(s == k.s);
    CHECK(c == k.c);
    if (s == 0) CHECK_FALSE(std::signbit(s));
    if (c == 0) CHECK_FALSE(std::signbit(c));
  }
}

TEST_CASE("sind and cosd never return -0") {
  for (double x : {-0.0, -180.0, -360.0, 180.0, 90.0, -90.0, 270.0, -270.0}) {
    CHECK_FALSE((sind(x) == 0 && std::signbit(sind(x))));
    CHECK_FALSE((cosd(x) == 0 && std::signbit(cosd(x))));
  }
}

TEST_CASE("sincosd agrees with sin and cos in radians elsewhere") {
  const double x = GENERATE(take(200, random(-720.0, 720.0)));
  CHECK_THAT(sind(x), WithinAbs(std::sin(x * degree), 2e-16 * (1 + std::fabs(x) / 90)));
  CHECK_THAT(cosd(x), WithinAbs(std::cos(x * degree), 2e-16 * (1 + std::fabs(x) / 90)));
}

TEST_CASE("atan2d is exact at the octants and inverts sincosd") {
  CHECK(atan2d(1, 1) == 45);
  CHECK(atan2d(1, 0) == 90);
  CHECK(atan2d(0, -1) == 180);
  CHECK(atan2d(-1, -1) == -135);
  CHECK(atan2d(-1, 0) == -90);
  CHECK(atan2d(-1, 1) == -45);
  CHECK(atan2d(0, 1) == 0);
  const double x = GENERATE(take(200, random(-179.9, 179.9)));
  double s, c;
  sincosd(x, s, c);
  CHECK_THAT(atan2d(s, c), WithinAbs(x, 1e-13));
}

TEST_CASE("asind reaches ±90 exactly") {
  CHECK(asind(1) == 90);
  CHECK(asind(-1) == -90);
  CHECK_THAT(asind(0.5), WithinAbs(30, 1e-13));
}

TEST_CASE("wrap180 gives -180 < x <= 180 and wrap360 0 <= x < 360, exactly") {
  CHECK(wrap180(180) == 180);
  CHECK(wrap180(-180) == 180);
  CHECK(wrap180(540) == 180);
  CHECK(wrap180(190) == -170);
  CHECK(wrap180(-190) == 170);
  CHECK(wrap180(359.5) == -0.5);
  CHECK(wrap180(-0.0) == 0);
  CHECK_FALSE(std::signbit(wrap180(-0.0)));
  CHECK_FALSE(std::signbit(wrap180(-360.0)));
  CHECK(wrap360(-10) == 350);
  CHECK(wrap360(360) == 0);
  CHECK(wrap360(-1e-20) == 0);
  CHECK(wrap360(725) == 5);
  CHECK(wrap360(180) == 180);
  CHECK(wrap360(-180) == 180);
}

TEST_CASE("the reduction is exact: whole turns change no bit, huge arguments fall back to remquo") {
  const double x = GENERATE(take(100, random(-180.0, 180.0)));
  const double k = GENERATE(1.0, -1.0, 7.0, -1000.0, 123456.0);
  double s0, c0, s1, c1;
  sincosd(x, s0, c0);
  sincosd(x + 360 * k, s1, c1);
  if (x + 360 * k - 360 * k == x) {  // x + 360k itself was exact
    CHECK(s1 == s0);
    CHECK(c1 == c0);
  }
  CHECK(sind(1e15 + 90) == sind(1e15 + 90 - 360));  // past 1e12: remquo
  CHECK(sind(3.6e14) == 0);
  long double s, c;
  sincosd(135.0L, s, c);
  CHECK(s == std::sqrt(0.5L));
  CHECK(c == -std::sqrt(0.5L));
}
