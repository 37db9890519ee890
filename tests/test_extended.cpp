// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Results that are exact in mathematics come out exact (extended/rounding.hpp):
// the expected values are the integers themselves, not the code's output.
#include <catch2/catch.hpp>

#include "aeroframe/conversions.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/representations.hpp"
#include "aeroframe/rotation.hpp"

using namespace aeroframe;

TEST_CASE("every integer attitude: psi theta phi -> T_b0 -> psi theta phi gives the integers back") {
  // psi -179 ... 180, theta -89 ... 89, phi 30 values over (-180, 180]; the
  // same through the rounded matrix fails for about one state in five
  const Sequence zyx = Sequence::parse("zyx");
  long wrong = 0, wrong_path = 0;
  for (int psi = -179; psi <= 180; ++psi)
    for (int theta = -89; theta <= 89; ++theta)
      for (int k = 0; k < 30; ++k) {
        const int phi = -179 + 12 * k + (k % 7);
        FrameAngles a;
        a.attitude = Attitude{double(psi), double(theta), double(phi)};
        const EulerAngles e =
            euler_angles(transfer_turns(Frame::body, Frame::earth, a, 1e-9), zyx, GimbalPolicy::zero_last, 1e-9);
        if (e.angle1 != psi || e.angle2 != theta || e.angle3 != phi) ++wrong;
        // chi gamma mu with alpha = beta = 0 is the attitude itself
        const Attitude t = attitude_from({double(psi), double(theta), double(phi)}, {0, 0}, 1e-9);
        if (t.psi != psi || t.theta != theta || t.phi != phi) ++wrong_path;
      }
  CHECK(wrong == 0);
  CHECK(wrong_path == 0);
}

TEST_CASE("exact values: sin 30 = 0.5, cos 90 = 0, sqrt 0.5 rounded, a zero incidence leaves the path the attitude") {
  CHECK(T_axis(Axis::z, 30)(0, 1) == 0.5);
  CHECK(T_axis(Axis::z, 90)(0, 0) == 0);
  CHECK(T_axis(Axis::x, 45)(1, 1) == 0x1.6a09e667f3bcdp-1);  // sqrt 0.5 to nearest (...476, not ...475)
  const Quaternion q = quaternion(axis_turns(Axis::z, 90));
  CHECK(q.q0 == 0x1.6a09e667f3bcdp-1);
  CHECK(q.q3 == 0x1.6a09e667f3bcdp-1);
  const Path p = path_from({30.25, -12.5, 77.125}, {0, 0}, 1e-9);
  CHECK(p.chi == 30.25);
  CHECK(p.gamma == -12.5);
  CHECK(p.mu == 77.125);
}

TEST_CASE("an exact midpoint rounds to even: chi = 90 + alpha needs one bit more than a double") {
  // 90 + (-20.732177) is exactly halfway between two doubles (checked with
  // Python's fractions); IEEE rounding to even gives 69.26782299999999
  const Path p = path_from({90, 0, -90}, {-20.732177, -30}, 1e-9);
  CHECK(p.chi == 69.26782299999999);
}
