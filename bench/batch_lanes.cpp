// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A measurement for issue 17, not part of the tool: the library's
// path_from on 1M rows, one call a row (what the row engine does today)
// against one call for all of them (the batch form, four rows a time in
// the vector lanes), and the double-precision formula for scale.  Build
// (from the repository, after a build in build/):
//   g++ -O2 -std=c++20 -Isrc -I/usr/include/eigen3 bench/batch_lanes.cpp \
//       build/libaeroframe.a -lfmt -o /tmp/batch_lanes && /tmp/batch_lanes
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "aeroframe/conversions.hpp"

using namespace aeroframe;

int main() {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t n = 1000000;
  std::vector<Attitude> att(n);
  std::vector<Incidence> inc(n);
  for (std::size_t i = 0; i < n; ++i) {  // six decimals, as bench/run's rows
    att[i] = {std::round(u(g) * 180e6) / 1e6, std::round(u(g) * 89e6) / 1e6, std::round(u(g) * 180e6) / 1e6};
    inc[i] = {std::round(u(g) * 20e6) / 1e6, std::round(u(g) * 20e6) / 1e6};
  }
  std::vector<Path> one(n), batch(n);
  std::vector<std::optional<Error>> error(n);
  double t_one = 1e9, t_batch = 1e9;
  for (int rep = 0; rep < 7; ++rep) {
    auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) one[i] = path_from(att[i], inc[i]);
    t_one = std::min(t_one, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    t0 = std::chrono::steady_clock::now();
    path_from(att, inc, batch, error);
    t_batch = std::min(t_batch, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::size_t same = 0;
  for (std::size_t i = 0; i < n; ++i)
    same += one[i].chi == batch[i].chi && one[i].gamma == batch[i].gamma && one[i].mu == batch[i].mu;
  std::printf("path_from, best of 7 on %zu rows: one call a row %.1f ns/row, one call for all %.1f ns/row; "
              "the same doubles on %zu rows\n",
              n, t_one * 1e9 / n, t_batch * 1e9 / n, same);
}
