// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A measurement for issue 17, not part of the tool: path_from's first tier
// evaluated for four rows at once, one row per lane of the kernels of
// src/aeroframe/extended/quick.hpp, against path_from one row at a time.
// The engine calls the library one row at a time; this is what a batch
// call would cost.  Build (from the repository, after a build in build/):
//   g++ -O2 -ffp-contract=off -fno-math-errno -std=c++20 -Isrc -I/usr/include/eigen3 \
//       bench/batch_lanes.cpp build/libaeroframe.a -lfmt -o /tmp/batch_lanes
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>
#include <cmath>
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/conversions.hpp"
#include <algorithm>
using namespace aeroframe::extended;
using lanes::V4; using lanes::Pair;
template <class V> struct QV { V hi, lo; };
#define I inline __attribute__((always_inline))
I QV<V4> mul(QV<V4> a, QV<V4> b) { auto p = lanes::two_prod<true>(a.hi, b.hi); auto r = lanes::fast_two_sum(p.hi, lanes::mul_add<true>(a.hi, b.lo, lanes::mul_add<true>(a.lo, b.hi, p.lo))); return {r.hi, r.lo}; }
I QV<V4> add(QV<V4> a, QV<V4> b) { auto s = lanes::two_sum(a.hi, b.hi); auto r = lanes::fast_two_sum(s.hi, s.lo + (a.lo + b.lo)); return {r.hi, r.lo}; }
I QV<V4> neg(QV<V4> a) { return {-a.hi, -a.lo}; }
I QV<V4> sub(QV<V4> a, QV<V4> b) { return add(a, neg(b)); }
I QV<V4> sqrtq(QV<V4> a) { V4 s; for (int i = 0; i < 4; ++i) s[i] = std::sqrt(a.hi[i]); auto ss = lanes::two_prod<true>(s, s); auto r = lanes::fast_two_sum(s, (((a.hi - ss.hi) - ss.lo) + a.lo) / (2 * s)); return {r.hi, r.lo}; }
struct Out { V4 hi[3], lo[3], e[3]; };
__attribute__((target("avx2,fma"), flatten, noinline)) void path4(const double* psi, const double* th, const double* ph, const double* al, const double* be, Out& o) {
  QV<V4> s[5], c[5]; V4 eps{};
  const double* in[5] = {psi, th, ph, al, be};
  for (int j = 0; j < 5; ++j) {
    V4 x{in[j][0], in[j][1], in[j][2], in[j][3]}; lanes::U4 q; V4 d = quick::reduce90_near(x, q);
    auto r = quick::sincos_lanes<true>(d, V4{}, q);
    s[j] = {r.s.hi, r.s.lo}; c[j] = {r.c.hi, r.c.lo};
    for (int i = 0; i < 4; ++i) eps[i] = std::max(eps[i], std::max(double(r.es[i]), double(r.ec[i])));
  }
  auto &s1 = s[0], &c1 = c[0], &s2 = s[1], &c2 = c[1], &s3 = s[2], &c3 = c[2], &sa = s[3], &ca = c[3], &sb = s[4], &cb = c[4];
  auto x = mul(ca, cb), y = sb, z = mul(sa, cb);
  auto uy = sub(mul(c3, y), mul(s3, z)), uz = add(mul(s3, y), mul(c3, z));
  auto wx = add(mul(c2, x), mul(s2, uz)), a02 = sub(mul(c2, uz), mul(s2, x));
  auto a00 = sub(mul(c1, wx), mul(s1, uy)), a01 = add(mul(s1, wx), mul(c1, uy));
  auto b12 = mul(s3, c2), b22 = mul(c3, c2);
  auto a12 = sub(add(mul(mul(ca, sb), s2), mul(cb, b12)), mul(mul(sa, sb), b22));
  auto a22 = add(mul(sa, s2), mul(ca, b22));
  auto lock = sqrtq(add(mul(a22, a22), mul(a12, a12)));
  QV<V4> ys[3] = {a01, neg(a02), a12}, xs[3] = {a00, lock, a22};
  for (int j = 0; j < 3; ++j) { auto r = quick::atan2_lanes<true>(ys[j].hi, ys[j].lo, xs[j].hi, xs[j].lo); o.hi[j] = r.a.hi; o.lo[j] = r.a.lo; o.e[j] = r.e + eps * 8.1 * 57.3; }
}
int main() {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 1000000;
  std::vector<double> a[5];
  for (int i = 0; i < n; ++i) { a[0].push_back(std::round(u(g) * 180e6) / 1e6); a[1].push_back(std::round(u(g) * 89e6) / 1e6); a[2].push_back(std::round(u(g) * 180e6) / 1e6); a[3].push_back(std::round(u(g) * 20e6) / 1e6); a[4].push_back(std::round(u(g) * 20e6) / 1e6); }
  double best = 1e9, sink = 0; long agree = 0;
  for (int rep = 0; rep < 5; ++rep) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; i += 4) { Out o; path4(&a[0][i], &a[1][i], &a[2][i], &a[3][i], &a[4][i], o); sink += o.hi[0][0] + o.hi[1][1] + o.hi[2][2] + o.e[0][3]; }
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); if (t < best) best = t;
  }
  for (int i = 0; i < 40000; i += 4) { Out o; path4(&a[0][i], &a[1][i], &a[2][i], &a[3][i], &a[4][i], o);
    for (int l = 0; l < 4; ++l) { auto p = aeroframe::path_from({a[0][i+l], a[1][i+l], a[2][i+l]}, {a[3][i+l], a[4][i+l]}, 1e-9);
      double chi = o.hi[0][l] + o.lo[0][l]; agree += (chi == p.chi || chi - 360 == p.chi || chi + 360 == p.chi); } }
  std::printf("4 rows in lanes: %.1f ns/row; chi agrees on %ld of 40000 (%g)\n", best * 1e9 / n, agree, sink);
}
