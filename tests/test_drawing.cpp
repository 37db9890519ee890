// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// io/drawing.hpp: the projection worked out by hand, and the document's
// structure (the pixels are tests/draw_test.py's).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "aeroframe/error.hpp"
#include "aeroframe/io/drawing.hpp"

using namespace aeroframe;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

TEST_CASE("the eye from the south, level: north into the screen, east to the right, down down") {
  const Mat3 T = io::camera_matrix({180, 0});
  const double S = io::picture_scale, cx = io::picture_cx, cy = io::picture_cy;
  const io::Pixel n = io::project(T, Vec3(1, 0, 0), S, cx, cy), e = io::project(T, Vec3(0, 1, 0), S, cx, cy),
                  d = io::project(T, Vec3(0, 0, 1), S, cx, cy);
  CHECK_THAT(n.x, WithinAbs(cx, 1e-12));  // along the line of sight: the centre
  CHECK_THAT(n.y, WithinAbs(cy, 1e-12));
  CHECK_THAT(e.x, WithinAbs(cx + S, 1e-12));
  CHECK_THAT(e.y, WithinAbs(cy, 1e-12));
  CHECK_THAT(d.x, WithinAbs(cx, 1e-12));
  CHECK_THAT(d.y, WithinAbs(cy + S, 1e-12));
}

TEST_CASE("the default eye, south-east and 30 degrees up: north to the upper right, east to the lower right") {
  const Mat3 T = io::camera_matrix({});
  const double S = io::picture_scale, cx = io::picture_cx, cy = io::picture_cy;
  // looking north-west and down 30: right is north-east, (1, 1, 0)/sqrt 2;
  // screen down is (sin 30 / sqrt 2) (1, -1, 0)... worked out: north is
  // (S/sqrt2, -S sin30/sqrt2) from the centre, east (S/sqrt2, +S sin30/sqrt2),
  // down (0, S cos 30)
  const double r = S / std::sqrt(2.0), h = S * 0.5 / std::sqrt(2.0);
  const io::Pixel n = io::project(T, Vec3(1, 0, 0), S, cx, cy), e = io::project(T, Vec3(0, 1, 0), S, cx, cy),
                  d = io::project(T, Vec3(0, 0, 1), S, cx, cy);
  CHECK_THAT(n.x - cx, WithinAbs(r, 1e-9));
  CHECK_THAT(n.y - cy, WithinAbs(-h, 1e-9));
  CHECK_THAT(e.x - cx, WithinAbs(r, 1e-9));
  CHECK_THAT(e.y - cy, WithinAbs(h, 1e-9));
  CHECK_THAT(d.x - cx, WithinAbs(0, 1e-9));
  CHECK_THAT(d.y - cy, WithinAbs(S * std::sqrt(3.0) / 2, 1e-9));
}

TEST_CASE("svg: a title, a description, the values as printed, and errors for frames without their angles") {
  io::Drawing d;
  d.attitude = Attitude{30, 10, 20};
  d.incidence = Incidence{5, 2};
  d.printed = {{"psi", "30"}, {"theta", "10"}, {"phi", "20"}, {"alpha", "5"}, {"beta", "2"},
               {"chi", "30.17"}, {"gamma", "4.62"}, {"mu", "19.93"}};
  const std::string s = io::svg(d);
  CHECK(s.rfind("<?xml", 0) == 0);
  CHECK_THAT(s, Contains("<title>aeroframe draw: attitude (0 → b): psi 30°"));
  CHECK_THAT(s, Contains("<desc>Earth frame 0"));
  CHECK_THAT(s, Contains("χ = 30.17°"));
  CHECK_THAT(s, Contains("width=\"600\" height=\"450\""));
  CHECK(s.find("href") == std::string::npos);  // self-contained: nothing linked
  io::Drawing no_incidence;
  no_incidence.attitude = Attitude{0, 0, 0};
  CHECK_THROWS_AS(io::svg(no_incidence), Error);  // frame a asked for, no incidence
  no_incidence.aero = false;
  CHECK_NOTHROW(io::svg(no_incidence));
}
