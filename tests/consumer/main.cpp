// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Uses the installed library as a C++ user would: the issue-3 reference case.
#include <aeroframe/conversions.hpp>
#include <aeroframe/error.hpp>
#include <aeroframe/frames.hpp>
#include <aeroframe/version.hpp>

#include <cstdio>

int main() {
  using namespace aeroframe;
  const Path p = path_from(Attitude{30, 10, 20}, Incidence{5, 2});
  const Mat3 T = T_b0({30, 10, 20});
  std::printf("aeroframe %s: chi %.6f gamma %.6f mu %.6f m13 %.6f\n", version, p.chi, p.gamma, p.mu, T(0, 2));
  try {
    check_rotation(2 * T, 1e-9);
  } catch (const Error& e) {
    std::printf("error: %s\n", e.what());
  }
}
