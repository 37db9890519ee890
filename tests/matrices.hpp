// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Helpers shared by the tests of rotation.hpp and frames.hpp.
#pragma once

#include <initializer_list>

#include "aeroframe/rotation.hpp"

namespace aeroframe::test {

/// max_ij |a_ij - b_ij|
inline double max_diff(const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff(); }

/// A matrix written row by row, as the reference writes them.
inline Mat3 rows(std::initializer_list<double> v) {
  Mat3 m;
  auto it = v.begin();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = *it++;
  return m;
}

}  // namespace aeroframe::test
