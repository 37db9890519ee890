// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe.hpp alone is enough to use the library.
#include "aeroframe/aeroframe.hpp"

#include <catch2/catch.hpp>
#include <string>

using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

TEST_CASE("the umbrella header: one include gives frames, conversions, forces, rates and errors") {
  namespace af = aeroframe;
  // longitudinal flight: gamma = theta - alpha, chi = psi, mu = phi = 0
  const af::Path p = af::path_from(af::Attitude{30, 10, 0}, af::Incidence{4, 0});
  CHECK_THAT(p.gamma, WithinAbs(6, 1e-13));
  CHECK_THAT(p.chi, WithinAbs(30, 1e-13));
  CHECK(af::parse_frame("wind") == af::Frame::aero);
  CHECK(af::frame_angle_names[7] == "beta");
  CHECK(af::sind(30) == 0.5);
  const af::BodyRates b = af::body_rates(0, 0, {1, 2, 3});
  CHECK(b.p == 1);
  CHECK(b.q == 2);
  CHECK(b.r == 3);
  CHECK(std::string(af::version).size() > 0);
  CHECK_THROWS_WITH(af::path_from({0, 120, 0}, {0, 0}),
                    Equals("theta = 120 is out of range: |theta| must be at most 90 degrees"));
  CHECK(af::symbolic::transfer(af::Frame::body, af::Frame::earth).angles.size() == 3);
}
