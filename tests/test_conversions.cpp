// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/conversions.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <optional>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/frames.hpp"

using namespace aeroframe;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinAbs;

namespace {
double angle_diff(double a, double b) { return std::fabs(wrap180(a - b)); }
}  // namespace

TEST_CASE("the issue's reference case: attitude (30, 10, 20) with incidence (5, 2)") {
  const Path p = path_from({30, 10, 20}, {5, 2});
  CHECK_THAT(p.chi, WithinAbs(30.172674, 5e-7));
  CHECK_THAT(p.gamma, WithinAbs(4.618501, 5e-7));
  CHECK_THAT(p.mu, WithinAbs(19.934662, 5e-7));
  CHECK_THAT(path_from_approx({30, 10, 20}, {5, 2}).gamma, WithinAbs(4.6175, 5e-5));
}

TEST_CASE("exact conversions agree with the reference's closed forms") {
  const double psi = GENERATE(take(10, random(-180.0, 180.0)));
  const double theta = GENERATE(take(4, random(-80.0, 80.0)));
  const double phi = GENERATE(take(3, random(-180.0, 180.0)));
  const double alpha = GENERATE(take(2, random(-30.0, 30.0)));
  const double beta = GENERATE(take(2, random(-30.0, 30.0)));
  const Path p = path_from({psi, theta, phi}, {alpha, beta});
  const double ca = cosd(alpha), sa = sind(alpha), cb = cosd(beta), sb = sind(beta), ct = cosd(theta),
               st = sind(theta), cp = cosd(phi), sp = sind(phi);
  // sin gamma = ca cb st - sb ct sp - sa cb ct cp
  CHECK_THAT(sind(p.gamma), WithinAbs(ca * cb * st - sb * ct * sp - sa * cb * ct * cp, 1e-15));
  // cos gamma sin mu = cb ct sp + ca sb st - sa sb ct cp
  CHECK_THAT(cosd(p.gamma) * sind(p.mu), WithinAbs(cb * ct * sp + ca * sb * st - sa * sb * ct * cp, 1e-15));
  // x_a in Rb = (ca cb, sb, sa cb): the velocity direction in R0 seen from the body
  const Vec3 xa0(cosd(p.gamma) * cosd(p.chi), cosd(p.gamma) * sind(p.chi), -sind(p.gamma));
  const Vec3 xab = T_b0({psi, theta, phi}) * xa0;
  CHECK((xab - Vec3(ca * cb, sb, sa * cb)).norm() <= 1e-15);
}

// Near a pitch of ±90 only psi ∓ phi is well determined: half an ulp of the
// intermediate (double) angles moves psi and phi by about ulp / cos theta.
// So the round trips hold to 1e-12 degrees while |theta|, |gamma| <= 89
// degrees, and to 1e-13 / cos degrees beyond (8e-12 at 89.9), where the
// matrices still agree to a few ulp.
double bound(double pitch) { return std::max(1e-12, 1e-13 / cosd(pitch)); }

TEST_CASE("round trips between the angle sets: 1e-12 degrees, to the conditioning limit near ±90") {
  const double psi = GENERATE(take(10, random(-180.0, 180.0)));
  const double theta = GENERATE(take(5, random(-89.9, 89.9)), 89.0, -89.0, 89.9, -89.9, 0.0, 1e-9);
  const double phi = GENERATE(take(3, random(-180.0, 180.0)));
  const double alpha = GENERATE(take(2, random(-40.0, 40.0)));
  const double beta = GENERATE(take(2, random(-40.0, 40.0)));
  const Attitude att{psi, theta, phi};
  const Incidence inc{alpha, beta};
  const Path p = path_from(att, inc);
  if (std::fabs(p.gamma) > 89.9) return;  // the other set at its own singularity
  INFO(psi << " " << theta << " " << phi << " / " << alpha << " " << beta << " -> gamma " << p.gamma);
  // attitude + incidence -> path -> attitude
  const Attitude back = attitude_from(p, inc);
  CHECK(angle_diff(back.psi, psi) <= bound(theta));
  CHECK_THAT(back.theta, WithinAbs(theta, 1e-12));
  CHECK(angle_diff(back.phi, phi) <= bound(theta));
  CHECK((T_b0(back) - T_b0(att)).cwiseAbs().maxCoeff() <= 4e-15);
  // attitude + path -> incidence -> path
  const IncidenceBank ib = incidence_from(att, p.chi, p.gamma);
  CHECK(angle_diff(ib.incidence.alpha, alpha) <= 1e-12);
  CHECK_THAT(ib.incidence.beta, WithinAbs(beta, 1e-12));
  CHECK(angle_diff(ib.mu, p.mu) <= bound(p.gamma));
  // path + incidence -> attitude -> path
  const Path again = path_from(attitude_from(p, inc), inc);
  CHECK(angle_diff(again.chi, p.chi) <= bound(p.gamma));
  CHECK_THAT(again.gamma, WithinAbs(p.gamma, 1e-12));
  CHECK(angle_diff(again.mu, p.mu) <= bound(p.gamma));
  CHECK((T_a0(again) - T_a0(p)).cwiseAbs().maxCoeff() <= 4e-15);
}

TEST_CASE("the long-double path near the singularity: gamma = 89.99 from an exact case") {
  // theta = 89.99 with zero incidence: the path is the attitude itself
  const Path p = path_from({123.456, 89.99, -33.3}, {0, 0});
  CHECK_THAT(p.chi, WithinAbs(123.456, 2e-13));
  CHECK_THAT(p.gamma, WithinAbs(89.99, 1e-13));
  CHECK_THAT(p.mu, WithinAbs(-33.3, 2e-13));
}

TEST_CASE("air data from body velocity: MATLAB alphabeta values and the undefined cases") {
  const AirData a = air_data({84.3905, 33.7562, 10.1269});
  CHECK_THAT(to_radians(a.incidence.alpha), WithinAbs(0.1194, 5e-5));
  CHECK_THAT(to_radians(a.incidence.beta), WithinAbs(0.3780, 5e-5));
  const AirData b = air_data({5, 0.5, 2});
  CHECK_THAT(to_radians(b.incidence.alpha), WithinAbs(0.3805, 5e-5));
  CHECK_THAT(to_radians(b.incidence.beta), WithinAbs(0.0926, 5e-5));
  CHECK_THAT(b.V, WithinAbs(std::sqrt(29.25), 1e-14));
  CHECK(air_data({0, 0, -3}).incidence.alpha == -90);
  CHECK(air_data({-1, 0, 0}).incidence.alpha == 180);
  CHECK_THROWS_WITH(air_data({0, 0, 0}), Contains("V = 0"));
  CHECK_THROWS_WITH(air_data({0, 2, 0}), Contains("u = w = 0"));
}

TEST_CASE("path from NED velocity, with wind") {
  const PathVelocity p = path_from_velocity({100, 100, -10});
  CHECK(p.chi == 45);
  CHECK_THAT(p.gamma, WithinAbs(to_degrees(std::atan(10 / std::sqrt(20000.0))), 1e-13));
  CHECK(p.gamma > 0);  // climbing: vD < 0
  // air velocity = ground - wind: flying north at 100 in a 20 westward... wind blowing towards east
  const PathVelocity w = path_from_velocity({100, 20, 0}, {0, 20, 0});
  CHECK(w.chi == 0);
  CHECK(w.V == 100);
  CHECK_THROWS_WITH(path_from_velocity({5, 5, 0}, {5, 5, 0}), Contains("V = 0"));
  CHECK_THROWS_WITH(path_from_velocity({0, 0, 5}), Contains("vertical flight"));
}

TEST_CASE("small-angle forms: exact in longitudinal flight, second order otherwise") {
  // beta = phi = 0: theta = alpha + gamma, chi = psi, mu = 0, exactly
  const Path lon = path_from_approx({40, 12, 0}, {5, 0});
  CHECK(lon.gamma == 7);
  CHECK(lon.chi == 40);
  CHECK(lon.mu == 0);
  CHECK_THAT(path_from({40, 12, 0}, {5, 0}).gamma, WithinAbs(7, 1e-13));
  // halving every small angle divides the errors by at least 4: they are
  // second order or better (a wrong sign in a first-order term would leave
  // a first-order error, divided by 2); mu's form is itself second order,
  // so its error is third: divided by about 8
  auto err = [](double h) {
    const Attitude a{25, 6 * h, 5 * h};
    const Incidence i{4 * h, 3 * h};
    const Path e = path_from(a, i), x = path_from_approx(a, i);
    return Vec3(std::fabs(wrap180(x.chi - e.chi)), std::fabs(x.gamma - e.gamma), std::fabs(wrap180(x.mu - e.mu)));
  };
  const Vec3 e1 = err(1), e2 = err(0.5), e4 = err(0.25);
  INFO(e1.transpose() << " / " << e2.transpose() << " / " << e4.transpose());
  for (int k = 0; k < 2; ++k) {
    CHECK(e1[k] / e2[k] > 3.5);  // at least second order (measured: ~7.5, third)
    CHECK(e2[k] / e4[k] > 3.5);
  }
  CHECK(e2[2] / e4[2] > 6.5);
}

TEST_CASE("approximate incidence inverts the approximate path exactly in its linear terms") {
  const Attitude a{10, 4, 3};
  const IncidenceBank ib = incidence_from_approx(a, 12, 1);
  const Path p = path_from_approx(a, ib.incidence);
  CHECK_THAT(p.chi, WithinAbs(12, 1e-13));
  CHECK_THAT(p.gamma, WithinAbs(1, 1e-13));
  CHECK(ib.mu == p.mu);
}

TEST_CASE("small-angle mu keeps the side of phi and refuses sin mu beyond 1") {
  const Path p = path_from_approx({0, 2, 170}, {1, 1});
  CHECK(std::fabs(p.mu) > 90);
  CHECK_THROWS_WITH(path_from_approx({0, 80, 89}, {0, 60}), Contains("outside [-1, 1]"));
}

TEST_CASE("all_from_ground_velocity: V and the path of the air velocity, then the incidence and mu") {
  // air along chi = 30, gamma = 5 at V = 100 (cos and sin of 5 and 30 degrees
  // written out), plus a wind (3, -2, 1); attitude psi 30, theta 10, phi 0:
  // longitudinal flight, so alpha = theta - gamma = 5, beta = mu = 0
  const double c5 = 0.99619469809174553, s5 = 0.087155742747658174, c30 = 0.86602540378443865;
  const Vec3 wind(3, -2, 1);
  const Vec3 ground = Vec3(100 * c5 * c30, 100 * c5 * 0.5, -100 * s5) + wind;
  const AirState s = all_from_ground_velocity({30, 10, 0}, ground, wind, 1e-9);
  CHECK_THAT(s.V, WithinAbs(100, 1e-12));
  CHECK_THAT(s.path.chi, WithinAbs(30, 1e-12));
  CHECK_THAT(s.path.gamma, WithinAbs(5, 1e-12));
  CHECK_THAT(s.incidence.alpha, WithinAbs(5, 1e-12));
  CHECK_THAT(s.incidence.beta, WithinAbs(0, 1e-12));
  CHECK_THAT(s.path.mu, WithinAbs(0, 1e-12));
  // level air along north, the aircraft rolled 30: mu = phi, no incidence
  const AirState r = all_from_ground_velocity({0, 0, 30}, {50, 0, 0});
  CHECK_THAT(r.path.mu, WithinAbs(30, 1e-13));
  CHECK_THAT(r.incidence.alpha, WithinAbs(0, 1e-13));
  CHECK_THAT(r.incidence.beta, WithinAbs(0, 1e-13));
  // the same bits as the two calls it stands for (what angles --to all computes)
  const Attitude att{-41, 17, 63};
  const Vec3 g(120, -35, 8), w(4, 9, -1);
  const PathVelocity pv = path_from_velocity(g, w);
  const IncidenceBank ib = incidence_from(att, pv.chi, pv.gamma, 1e-9);
  const AirState a = all_from_ground_velocity(att, g, w, 1e-9);
  CHECK(a.V == pv.V);
  CHECK(a.path.chi == pv.chi);
  CHECK(a.path.gamma == pv.gamma);
  CHECK(a.incidence.alpha == ib.incidence.alpha);
  CHECK(a.incidence.beta == ib.incidence.beta);
  CHECK(a.path.mu == ib.mu);
  CHECK_THROWS_WITH(all_from_ground_velocity({0, 95, 0}, g, w), Contains("theta = 95 is out of range"));
  CHECK_THROWS_WITH(all_from_ground_velocity(att, g, Vec3(0, NAN, 0)), Equals("we is not a finite number"));
  CHECK_THROWS_WITH(all_from_ground_velocity(att, w, w), Contains("V = 0"));
}

TEST_CASE("the conversions check their inputs: domains at 90, 90 + 1e-9 and 90 + 2e-9 degrees, and NaN") {
  // the example: theta = 120 used to give gamma = 60 silently
  CHECK_THROWS_WITH(path_from({0, 120, 0}, {0, 0}),
                    Equals("theta = 120 is out of range: |theta| must be at most 90 degrees"));
  CHECK_NOTHROW(path_from({0, 90, 0}, {0, 0}));
  CHECK_NOTHROW(path_from({0, 90 + 1e-9, 0}, {0, 0}));
  CHECK_THROWS_AS(path_from({0, 90 + 2e-9, 0}, {0, 0}), Error);
  CHECK_THROWS_AS(path_from({0, -90 - 2e-9, 0}, {0, 0}), Error);
  CHECK_THROWS_WITH(path_from({0, 0, 0}, {0, 90 + 2e-9}), Contains("beta = 90.000000002 is out of range"));
  CHECK_THROWS_WITH(path_from({NAN, 0, 0}, {0, 0}), Equals("psi is not a finite number"));
  CHECK_THROWS_WITH(path_from({0, 0, 0}, {INFINITY, 0}), Equals("alpha is not a finite number"));
  CHECK_THROWS_WITH(attitude_from({0, -100, 0}, {0, 0}), Contains("gamma = -100 is out of range"));
  CHECK_THROWS_WITH(attitude_from({0, 0, NAN}, {0, 0}), Equals("mu is not a finite number"));
  CHECK_THROWS_WITH(incidence_from({0, 0, 0}, NAN, 0), Equals("chi is not a finite number"));
  CHECK_THROWS_WITH(incidence_from({0, 0, 0}, 0, 90 + 2e-9), Contains("|gamma| must be at most 90 degrees"));
  CHECK_THROWS_WITH(air_data({1, NAN, 0}), Equals("v is not a finite number"));
  CHECK_THROWS_WITH(path_from_velocity({1, 0, INFINITY}), Equals("vd is not a finite number"));
  CHECK_THROWS_WITH(path_from_approx({0, 0, 0}, {0, -91}), Contains("beta = -91 is out of range"));
  CHECK_THROWS_WITH(incidence_from_approx({0, 0, NAN}, 0, 0), Equals("phi is not a finite number"));
  // pi/2 rad in degrees, 90.00000000000001, is inside the slack
  CHECK_NOTHROW(attitude_from({0, to_degrees(std::numbers::pi / 2), 0}, {0, 0}));
}

// Velocities of any size: the expected values are from Python, V by exact
// integer arithmetic (the correctly rounded norm of the exact components),
// the angles in decimal (100 digits) from the exact components, which is
// the same as scaling them by a power of two.
TEST_CASE("air_data: V and beta of tiny, huge and subnormal components") {
  using Catch::Matchers::WithinRel;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  // (30, 5, 2) s: alpha = atan(2/30), beta = atan(5 / sqrt(904)) at every scale
  const double alpha = 3.8140748342903543, beta = 9.441742419083349;
  struct Case {
    double s, V;
  };
  const Case cases[] = {
      {1e-200, 0x1.7549eed7907f7p-660},   // 3.0479501308256338e-199: squares underflow to 0
      {1e-160, 0x1.56cfc6793ba0dp-527},   // 3.0479501308256343e-159: squares subnormal
      {1e155, 0x1.c6a72bcddbe12p+519},    // 3.0479501308256342e+156: squares overflow
      {1e300, 0x1.6c19eb1f16008p+1001},   // 3.047950130825634e+301
  };
  for (const Case& c : cases) {
    const AirData d = air_data({30 * c.s, 5 * c.s, 2 * c.s});
    CHECK(d.V == c.V);  // correctly rounded
    CHECK_THAT(d.incidence.alpha, WithinRel(alpha, 2 * eps));
    CHECK_THAT(d.incidence.beta, WithinRel(beta, 2 * eps));
  }
  // subnormal: (30, 5, 2) times 4.9e-324; V = sqrt(929) = 30.48 of them, rounded to 30;
  // beta from |(u, w)| = sqrt(904) of them, not from its rounding to 30
  const double tiny = std::numeric_limits<double>::denorm_min();
  const AirData sub = air_data({30 * tiny, 5 * tiny, 2 * tiny});
  CHECK(sub.V == 30 * tiny);
  CHECK_THAT(sub.incidence.alpha, WithinRel(alpha, 2 * eps));
  CHECK_THAT(sub.incidence.beta, WithinRel(beta, 2 * eps));
  // the tester's cases
  const AirData a = air_data({1e-200, 0, 1e-200});
  CHECK(a.V == 1.414213562373095e-200);
  CHECK(a.incidence.alpha == 45);
  CHECK(a.incidence.beta == 0);
  const AirData b = air_data({1e155, 1e155, 1e155});
  CHECK(b.V == 1.7320508075688772e+155);
  CHECK(b.incidence.alpha == 45);
  CHECK_THAT(b.incidence.beta, WithinRel(35.264389682754654, 2 * eps));
  // the largest finite components: V = sqrt(3) 1.8e308 is not representable
  CHECK(air_data({1e308, 1e308, 1e308}).V == 1.7320508075688772e+308);
  CHECK_THROWS_WITH(air_data({1.5e308, 0, -1.5e308}), Contains("the air velocity is not representable"));
  // beta at ±90 with u, w subnormal and v huge: the ratio decides
  CHECK(air_data({tiny, 1e300, 0}).incidence.beta == 90);
}

TEST_CASE("path_from_velocity: V and gamma of tiny, huge and subnormal components, wind overflow") {
  using Catch::Matchers::WithinRel;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  // ground (3, 4, -12) s: V = 13 s, chi = atan2(4, 3), gamma = atan(12/5) (climbing)
  const double chi = 53.13010235415598, gamma = 67.38013505195957;
  const double tiny = std::numeric_limits<double>::denorm_min();
  struct Case {
    double s, V;
  };
  const Case cases[] = {{1e-200, 1.3e-199}, {1e-160, 1.3e-159}, {1e300, 1.3000000000000001e+301}, {tiny, 6.4e-323}};
  for (const Case& c : cases) {
    const PathVelocity p = path_from_velocity({3 * c.s, 4 * c.s, -12 * c.s});
    CHECK(p.V == c.V);
    CHECK_THAT(p.chi, WithinRel(chi, 2 * eps));
    CHECK_THAT(p.gamma, WithinRel(gamma, 2 * eps));
  }
  // the same through a wind: (3, 4, -12) s = ground - wind
  const PathVelocity w = path_from_velocity({4e-200, 4e-200, -12e-200}, {1e-200, 0, 0});
  CHECK_THAT(w.V, WithinRel(1.3e-199, 2 * eps));
  CHECK_THAT(w.gamma, WithinRel(gamma, 4 * eps));
  // 1e308 - (-1e308) is beyond the largest double: an error, not inf
  CHECK_THROWS_WITH(path_from_velocity({1e308, 0, 0}, {-1e308, 0, 0}),
                    Equals("the air velocity ground - wind is not representable: vn - wn is more than the "
                           "largest double (1.8e308)"));
  CHECK_THROWS_WITH(path_from_velocity({1.5e308, 1.5e308, 0}), Contains("the air velocity is not representable"));
  const AirState s = all_from_ground_velocity({0, 0, 0}, {3e-200, 4e-200, -12e-200});
  CHECK(s.V == 1.3e-199);
}

TEST_CASE("path_from on many rows gives path_from's doubles and messages, row by row") {
  // random six-decimal rows, integer rows, and rows that fail or lock
  // (theta 90 + 1e-9, NaN, gamma at 90, a huge psi) in among them, at every
  // position of a group of four
  std::mt19937_64 g(99);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Attitude> att;
  std::vector<Incidence> inc;
  for (int i = 0; i < 100003; ++i) {
    const int kind = static_cast<int>(g() % 23);
    if (kind == 0) {
      att.push_back({10, 90 + 2e-9, 0});
      inc.push_back({1, 2});
    } else if (kind == 1) {
      att.push_back({std::nan(""), 0, 0});
      inc.push_back({1, 2});
    } else if (kind == 2) {
      att.push_back({30, 80, 0});  // gamma = 90: gimbal lock of the path
      inc.push_back({-10, 0});
    } else if (kind == 3) {
      att.push_back({1e13 + 0.5, 10, 20});
      inc.push_back({3, 4});
    } else if (kind == 4) {
      att.push_back({double(g() % 360) - 179, double(g() % 179) - 89, double(g() % 360) - 179});
      inc.push_back({double(g() % 41) - 20, double(g() % 41) - 20});
    } else {
      att.push_back({std::round(u(g) * 180e6) / 1e6, std::round(u(g) * 90e6) / 1e6, std::round(u(g) * 180e6) / 1e6});
      inc.push_back({std::round(u(g) * 30e6) / 1e6, std::round(u(g) * 90e6) / 1e6});
    }
  }
  std::vector<Path> out(att.size(), Path{-1, -1, -1});
  std::vector<std::optional<Error>> error(att.size(), Error("stale"));
  path_from(att, inc, out, error);
  long differ = 0, failed = 0;
  for (std::size_t i = 0; i < att.size(); ++i) {
    std::string message;
    Path p{-1, -1, -1};  // where path_from throws, the batch leaves out[i] as it was
    try {
      const Path q = path_from(att[i], inc[i]);
      p = q;
    } catch (const Error& e) {
      message = e.what();
    }
    failed += !message.empty();
    if (message != (error[i] ? error[i]->what() : "") || std::memcmp(&p, &out[i], sizeof p) != 0) ++differ;
  }
  CHECK(differ == 0);
  CHECK(failed > 8000);  // the failing kinds were there
  std::vector<Path> short_out(2);
  std::vector<std::optional<Error>> short_error(3);
  CHECK_THROWS_AS(path_from(std::span(att).first(3), std::span(inc).first(3), short_out, short_error), Error);
}

TEST_CASE("air data, path and incidence from velocities are correctly rounded where double arithmetic was not") {
  // expected: mpmath at 40 digits on the same doubles (tests/accuracy);
  // the double formulas printed each of these 1 ulp off
  CHECK(air_data({81.658863, 19.793051, 253.277614}).incidence.beta == 4.253686497818409);
  CHECK(air_data({30.89792, -234.482925, 17.236258}).incidence.alpha == 29.15475560837936);
  CHECK(air_data({183.2764, -52.966405, -11.084933}).incidence.alpha == -3.461150114902059);
  CHECK(path_from_velocity({-86.166818, -8.924093, 7.82878}, {8.165886, 1.979305, 25.327761}).gamma ==
        10.441100471145653);
  CHECK(path_from_velocity({297.16348, -30.962588, 153.735089}, {-26.194618, -26.425664, 28.297557}).chi ==
        -0.8038442308229963);
  // V of ground - wind from the exact difference, not from the rounded one
  const AirState s = all_from_ground_velocity({178.298088, -9.288776, 92.241053}, {-261.946184, -264.256638, 282.975566},
                                              {-18.489685, 12.531743, -6.593901});
  CHECK(s.V == 468.75724099004833);
  // beta from the air velocity itself, not from the rounded chi and gamma
  const AirState t = all_from_ground_velocity({-51.700091, -2.677228, 4.697268}, {81.658863, 19.793051, 253.277614},
                                              {15.430412, 20.562777, 2.933423});
  CHECK(t.incidence.beta == 16.06110324814441);
}

TEST_CASE("air data: each angle scales its own two components, and tiny angles round to their own grid") {
  // u and w far below v: alpha = atan2(w, u) is still 45 (a common scale
  // for the three would lose both below 2^-1074)
  CHECK(air_data({3e-310, -1e300, 3e-310}).incidence.alpha == 45);
  CHECK(air_data({1e-200, 1e200, 3e-310}).incidence.alpha == 1.7188733853924646e-108);
  // angles below 1e-301 degrees: normal, then subnormal results (mpmath)
  CHECK(air_data({-1e300, 1e-9, 0}).incidence.beta == 5.729577951308232e-308);
  CHECK(air_data({0.275197, 0, 3e-310}).incidence.alpha == 6.245974285302762e-308);
  CHECK(air_data({-0.88115, 3e-310, 0}).incidence.beta == 1.950715979563598e-308);
  CHECK(air_data({250, -1e300, 3e-310}).incidence.alpha == 6.87549354157e-311);
  // near 180 and 90 a tiny difference rounds away
  CHECK(air_data({-1, 0, 1e-310}).incidence.alpha == 180);
  CHECK(air_data({1e-310, 1, 0}).incidence.beta == 90);
}

TEST_CASE("the small-angle forms are correctly rounded evaluations of their formulas") {
  // expected: mpmath at 40 digits of the approximate formulas on the same
  // doubles (tests/accuracy); double arithmetic printed each 1 to 2 ulp off
  CHECK(path_from_approx({-78.358966, -15.081461, 18.538752}, {-7.816097, 0.574542}).gamma == -7.853623744175403);
  CHECK(path_from_approx({109.96584, -5.29664, -6.65096}, {9.905449, -1.032086}).chi == 110.08795513545793);
  CHECK(path_from_approx({92.241053, -26.194618, -158.553983}, {9.432519, -6.163228}).mu == -160.5533667848113);
  const IncidenceBank a = incidence_from_approx({109.96584, -5.29664, -6.65096}, 119.871289, -4.264554);
  CHECK(a.incidence.alpha == 0.1221151354579366);
  CHECK(incidence_from_approx({-51.700091, -0.892409, 4.697268}, -48.978129, -1.552177).mu == 4.633041312248987);
  // sin mu = 1 + 3e-22 is beyond 1, though its double is 1: refused, and
  // the message shows the excess
  CHECK_THROWS_WITH(path_from_approx({90, 1e-9, 90}, {0, 1e-9}),
                    Equals("the small-angle sin mu = 1 + 3.04617e-22 is outside [-1, 1]: the approximation does not "
                           "hold here"));
  CHECK_THROWS_WITH(path_from_approx({90, 1e-9, -90}, {0, -1e-9}), Contains("sin mu = -(1 + 3.04617e-22)"));
  // exactly 1 is in the domain: mu = 90
  CHECK(path_from_approx({0, 0, 90}, {0, 0}).mu == 90);
}

TEST_CASE("the review's rows: a subnormal alpha, and the approximate chi wrapped before it is rounded") {
  // w = 5e-324 beside u = 33: the scaled w underflows to 0, and the angle
  // is taken again as a tiny one (mpmath: 1e-323)
  CHECK(air_data({33.36239714516716, 0, 5e-324}).incidence.alpha == 1e-323);
  CHECK(air_data({-8.971882410989377e+159, -8.040992238532691e-165, -4.432698877797187e-164}).incidence.beta == -5e-323);
  // 179 + 67.32673898246314 - 360, rounded once (wrapped after rounding:
  // -113.67326101753684)
  CHECK(path_from_approx({179, 0, 0}, {0, 67.32673898246314}).chi == -113.67326101753686);
  // psi of 1e20 degrees: wrapped first, exactly (mpmath)
  CHECK(path_from_approx({1e20, 3, 10}, {2, 1}).chi == -79.36248860232165);
}

// The attitude given as a rotation: the conversions evaluate it as given,
// not through its rounded angles.  Expected values: mpmath at 50 digits
// (tests/accuracy's formulas: quat2dcm(q) / |q|^2, T_a0 = T_ab T_b0, its
// zyx angles), rounded once.
TEST_CASE("path_from, incidence_from, all_from_ground_velocity: the attitude as a rotation (T_b0)") {
  const GivenRotation q(Quaternion{0.8, 0.1, 0.5, -0.3});  // |q|^2 = 0.99: taken as q / |q|
  SECTION("path_from") {
    const Path p = path_from(q, Incidence{5, 2});
    CHECK(p.chi == -44.81660855694289);
    CHECK(p.gamma == 55.93857522170016);
    CHECK(p.mu == -11.594847855595475);
  }
  SECTION("incidence_from") {
    const IncidenceBank b = incidence_from(q, 10, 3);
    CHECK(b.incidence.alpha == 65.50846545591966);
    CHECK(b.incidence.beta == 46.215401619350246);
    CHECK(b.mu == -8.625271684415251);
  }
  SECTION("all_from_ground_velocity") {
    const AirState a = all_from_ground_velocity(q, Vec3(100, 20, -5));
    CHECK(a.V == 102.10288928331069);
    CHECK(a.incidence.alpha == 66.08008795116059);
    CHECK(a.incidence.beta == 47.47872301889807);
    CHECK(a.path.chi == 11.309932474020213);
    CHECK(a.path.gamma == 2.8069090235733998);
    CHECK(a.path.mu == -8.97595959369674);
  }
  SECTION("a rotation that is exact in doubles gives what its angles give") {
    // Tz(90) Ty(0) Tx(0) as a matrix, and T_b0 of psi theta phi = 90 0 0
    Mat3 T;
    T << 0, 1, 0, -1, 0, 0, 0, 0, 1;
    const Path a = path_from(GivenRotation(T), Incidence{5, 2}), b = path_from(Attitude{90, 0, 0}, Incidence{5, 2});
    CHECK(a.chi == b.chi);
    CHECK(a.gamma == b.gamma);
    CHECK(a.mu == b.mu);
    // and in radians, the rotation's and the incidence's units apart
    const Path r = path_from(GivenRotation(T), Incidence{5, 2}, 1e-9, {AngleUnit::degrees, AngleUnit::radians});
    CHECK(r.chi == path_from(Attitude{90, 0, 0}, Incidence{5, 2}, 1e-9, {AngleUnit::degrees, AngleUnit::radians}).chi);
  }
  SECTION("the incidence is checked") {
    CHECK_THROWS_WITH(path_from(q, Incidence{5, 91}), Catch::Matchers::Contains("beta"));
  }
}
