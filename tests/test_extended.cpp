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

// ---------------------------------------------------------------------------
// The first tier's kernels (extended/quick.hpp) against the second tier's
// (extended/trig.hpp, double-double, bounds near 2^-100): each first-tier
// value must lie within its own bound of the second's, on both the FMA and
// the baseline build of the kernels, one lane and four.

#include <random>

#include "aeroframe/extended/rounding.hpp"

namespace {

using namespace aeroframe::extended;

template <bool Fma>
double distance(Quick<Fma> q, DoubleDouble d) {
  return std::fabs((q.hi - d.hi) + (q.lo - d.lo));
}

std::vector<double> kernel_angles() {
  std::mt19937_64 g(20261215);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x;
  for (int i = 0; i < 200000; ++i) {
    x.push_back(u(g) * 400);                               // any double
    x.push_back(std::round(u(g) * 360e6) / 1e6);           // six decimals
    x.push_back(std::ldexp(u(g), -static_cast<int>(i % 60)));  // small, to 1e-18 degrees
  }
  for (int k = -24; k <= 24; ++k) x.push_back(15.0 * k);  // multiples of 15 degrees
  for (double v : {1e-300, -1e-300, 0.0, -0.0, 1e11, -1e11, 1e13, 3e15, 0.125, 44.875, 45.125})
    x.push_back(v);
  // the neighbours of every table step's edge, k/4 +- 1/8 (an independent
  // review found 1/8 - 2^-56 reduced inexactly): a few ulps either side
  for (int k = 0; k <= 180; ++k)
    for (double edge : {k / 4.0 - 0.125, k / 4.0 + 0.125})
      for (int n = -3; n <= 3; ++n) {
        double v = edge;
        for (int j = 0; j < n; ++j) v = std::nextafter(v, 1e9);
        for (int j = 0; j > n; --j) v = std::nextafter(v, -1e9);
        x.push_back(v);
        x.push_back(-v);
        x.push_back(v + 90);
      }
  while (x.size() % 8) x.push_back(1);
  return x;
}

// Counts the values outside their bound, and checks the four-lane kernel
// gives the one-lane kernel's values bit for bit.
template <bool Fma>
struct KernelCheck {
  long outside = 0, lanes_differ = 0;
  void sincos(const std::vector<double>& x) {
    for (std::size_t i = 0; i + 4 <= x.size(); i += 4) {
      Bounded<Quick<Fma>> in[4], s4[4], c4[4];
      for (int l = 0; l < 4; ++l) in[l] = Bounded<Quick<Fma>>(x[i + l]);
      sincosd4(in, s4, c4);
      for (int l = 0; l < 4; ++l) {
        Bounded<Quick<Fma>> s, c;
        sincosd(in[l], s, c);
        Bounded<DoubleDouble> S, C;
        sincosd(Bounded<DoubleDouble>(x[i + l]), S, C);
        if (distance(s.v, S.v) > s.e + S.e || distance(c.v, C.v) > c.e + C.e) ++outside;
        if (s.v.hi != s4[l].v.hi || s.v.lo != s4[l].v.lo || c.v.hi != c4[l].v.hi || c.v.lo != c4[l].v.lo ||
            s.e != s4[l].e || c.e != c4[l].e)
          ++lanes_differ;
      }
    }
  }
  // The same with a low part: angles that are pairs, as a radian angle's
  // remainder or a rotation vector's |r| gives them, the low part anywhere
  // below half an ulp of the high one (the kernel once left out the low
  // part's share of rho^4 / 24: 2^-86, four times its bound, at 148.6
  // degrees plus 1.2e-14).
  void sincos_low(const std::vector<double>& x) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double frac = static_cast<double>((i * 2654435761u) % 1000) / 1000 - 0.5;  // in [-0.5, 0.5)
      if (x[i] == 0 || !std::isfinite(x[i]) || std::fabs(x[i]) > 1e11) continue;
      const double lo = frac * std::ldexp(1.0, std::ilogb(x[i]) - 52);  // of an ulp of x
      Bounded<Quick<Fma>> s, c;
      sincosd(Bounded<Quick<Fma>>(Quick<Fma>{x[i], lo}, 0.0), s, c);
      Bounded<DoubleDouble> S, C;
      sincosd(Bounded<DoubleDouble>(DoubleDouble{x[i], lo}, 0.0), S, C);
      if (distance(s.v, S.v) > s.e + S.e || distance(c.v, C.v) > c.e + C.e) ++outside;
    }
  }
  void atan2_low(const std::vector<double>& x) {
    auto pair = [](double v, std::size_t i) {  // v with a low part below half its ulp
      const double frac = static_cast<double>((i * 40503u) % 1000) / 1000 - 0.5;
      return v == 0 ? Quick<Fma>{v} : Quick<Fma>{v, frac * std::ldexp(1.0, std::ilogb(v) - 52)};
    };
    for (std::size_t i = 0; i + 1 < x.size(); i += 2) {
      if (!(std::fabs(x[i]) < 1e11 && std::fabs(x[i + 1]) < 1e11)) continue;
      const Quick<Fma> y = pair(x[i] / 400, i), w = pair(x[i + 1] / 400, i + 1);
      const Bounded<Quick<Fma>> a = atan2d(Bounded<Quick<Fma>>(y, 0.0), Bounded<Quick<Fma>>(w, 0.0));
      const Bounded<DoubleDouble> A =
          atan2d(Bounded<DoubleDouble>(DoubleDouble{y.hi, y.lo}, 0.0), Bounded<DoubleDouble>(DoubleDouble{w.hi, w.lo}, 0.0));
      if (distance(a.v, A.v) > a.e + A.e) ++outside;
    }
  }
  void atan2(const std::vector<double>& x) {
    for (std::size_t i = 0; i + 8 <= x.size(); i += 8) {
      Bounded<Quick<Fma>> y4[4], x4[4], a4[4];
      for (int l = 0; l < 4; ++l) {
        y4[l] = Bounded<Quick<Fma>>(x[i + l] / 400);
        x4[l] = Bounded<Quick<Fma>>(x[i + 4 + l] / 400);
      }
      atan2d4(y4, x4, 4, a4);
      for (int l = 0; l < 4; ++l) {
        const Bounded<Quick<Fma>> a = atan2d(y4[l], x4[l]);
        const Bounded<DoubleDouble> A = atan2d(Bounded<DoubleDouble>(y4[l].v.hi), Bounded<DoubleDouble>(x4[l].v.hi));
        if (distance(a.v, A.v) > a.e + A.e) ++outside;
        if (a.v.hi != a4[l].v.hi || a.v.lo != a4[l].v.lo || a.e != a4[l].e) ++lanes_differ;
      }
    }
  }
};

[[gnu::flatten]] __attribute__((target("avx2,fma"))) KernelCheck<true> check_fma(const std::vector<double>& x) {
  KernelCheck<true> k;
  k.sincos(x);
  k.sincos_low(x);
  k.atan2(x);
  k.atan2_low(x);
  return k;
}
[[gnu::flatten]] KernelCheck<false> check_baseline(const std::vector<double>& x) {
  KernelCheck<false> k;
  k.sincos(x);
  k.sincos_low(x);
  k.atan2(x);
  k.atan2_low(x);
  return k;
}

}  // namespace

TEST_CASE("first-tier kernels: within their bounds of the double-double ones, four lanes as one") {
  const std::vector<double> x = kernel_angles();
  const KernelCheck<false> b = check_baseline(x);
  CHECK(b.outside == 0);
  CHECK(b.lanes_differ == 0);
  if (tier::has_fma) {
    const KernelCheck<true> f = check_fma(x);
    CHECK(f.outside == 0);
    CHECK(f.lanes_differ == 0);
  }
}

TEST_CASE("the FMA and the baseline first tier give the same correctly rounded path angles") {
  if (!tier::has_fma) return;  // one tier only on this processor
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  long differ = 0;
  for (int i = 0; i < 100000; ++i) {
    const Attitude a{std::round(u(g) * 180e6) / 1e6, std::round(u(g) * 89e6) / 1e6, std::round(u(g) * 180e6) / 1e6};
    const Incidence in{std::round(u(g) * 30e6) / 1e6, std::round(u(g) * 30e6) / 1e6};
    tier::use_fma = true;
    const Path p = path_from(a, in, 1e-9);
    tier::use_fma = false;
    const Path q = path_from(a, in, 1e-9);
    tier::use_fma = tier::has_fma;
    if (p.chi != q.chi || p.gamma != q.gamma || p.mu != q.mu) ++differ;
  }
  CHECK(differ == 0);
}

TEST_CASE("path angles at a table step's edge: psi = -(1/8 - 2^-56) degree (an independent review's row)") {
  // chi from mpmath at 420 digits: 0.047673956945427447058...
  const Path p = path_from({-0.12499999999999999, 10, 20}, {5, 2}, 1e-9);
  CHECK(p.chi == 0.04767395694542745);
}
