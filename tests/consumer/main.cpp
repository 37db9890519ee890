// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Uses the installed library as a C++ user would, through the umbrella
// header: the issue-3 reference case, a rejected matrix and an angle out of
// its domain.
#include <aeroframe/aeroframe.hpp>

#include <cstdio>

int main() {
  using namespace aeroframe;
  const Path p = path_from(Attitude{30, 10, 20}, Incidence{5, 2});
  const Mat3 T = T_b0({30, 10, 20});
  std::printf("aeroframe %s: chi %.6f gamma %.6f mu %.6f m13 %.6f\n", version, p.chi, p.gamma, p.mu, T(0, 2));
  try {
    check_rotation(2 * T, 1e-9);
  } catch (const Error& e) {
    std::printf("error: %s%s\n", e.what(), e.parameter() == Error::Parameter::tolerance ? " [tolerance]" : "");
  }
  try {
    (void)path_from(Attitude{0, 120, 0}, Incidence{0, 0});
  } catch (const Error& e) {
    std::printf("error: %s\n", e.what());
  }
}
