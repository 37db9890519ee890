// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// units.hpp, and the exact conversions taking their angles in radians and
// returning headings in [0, 360).  The expected doubles are the nearest to
// values computed with mpmath at 50 digits (tests/accuracy's formulas),
// for rows where converting at the edge (to_degrees before the call,
// to_radians or wrap360 after it) gives another double.
#include "aeroframe/units.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "aeroframe/conversions.hpp"
#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/forces.hpp"
#include "aeroframe/quaternion_rates.hpp"
#include "aeroframe/rates.hpp"
#include "aeroframe/rotation.hpp"

using namespace aeroframe;
using Catch::Matchers::Equals;

namespace {
constexpr Units radians{AngleUnit::radians, AngleUnit::radians, false};
constexpr Units heading360{AngleUnit::degrees, AngleUnit::degrees, true};
}  // namespace

TEST_CASE("degrees_of: radians times 180 / pi, degrees as they are") {
  CHECK(degrees_of(30, AngleUnit::degrees) == 30);
  CHECK(degrees_of(std::numbers::pi, AngleUnit::radians) == 180);
  CHECK(degrees_of(-std::numbers::pi / 2, AngleUnit::radians) == -90);
  CHECK(Units{}.in == AngleUnit::degrees);
  CHECK(Units{}.out == AngleUnit::degrees);
  CHECK_FALSE(Units{}.heading360);
}

TEST_CASE("path_from in radians: each angle the double nearest the exact one, not the edge's conversion") {
  // mpmath: chi 0.1765525380191583128213814, gamma 0.5838513681777527371803623, mu 1.390693314155224528675526
  const Path p = path_from({0.73741, 0.725361, 1.771161}, {0.44245, 0.143939}, 1e-9, radians);
  CHECK(p.chi == 0.17655253801915832);
  CHECK(p.gamma == 0.5838513681777527);
  CHECK(p.mu == 1.3906933141552245);
  // the edge's conversion is 1 ulp off on chi and mu here
  const Path edge = path_from({to_degrees(0.73741), to_degrees(0.725361), to_degrees(1.771161)},
                              {to_degrees(0.44245), to_degrees(0.143939)});
  CHECK(to_radians(edge.chi) != p.chi);
  // mpmath: -1.211425177703725064681947, -1.257689878979722224273012, -2.749913554450334369700024
  const Path q = path_from({2.53395, -1.412984, -0.206264}, {0.443357, 0.089385}, 1e-9, radians);
  CHECK(q.chi == -1.211425177703725);
  CHECK(q.gamma == -1.2576898789797222);
  CHECK(q.mu == -2.7499135544503344);
}

TEST_CASE("with no incidence the path is the attitude, exactly, in radians too") {
  // x 180 / pi then times pi / 180 is x in exact arithmetic: a correctly
  // rounded conversion gives x back, which a rounded to_degrees does not
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> circle(-3.14, 3.14), pitch(-1.5, 1.5);
  int edge_differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const Attitude att{circle(rng), pitch(rng), circle(rng)};
    const Path p = path_from(att, {0, 0}, 1e-9, radians);
    REQUIRE(p.chi == att.psi);
    REQUIRE(p.gamma == att.theta);
    REQUIRE(p.mu == att.phi);
    const Attitude back = attitude_from({att.psi, att.theta, att.phi}, {0, 0}, 1e-9, radians);
    REQUIRE(back.psi == att.psi);
    REQUIRE(back.theta == att.theta);
    REQUIRE(back.phi == att.phi);
    edge_differs += to_radians(to_degrees(att.theta)) != att.theta;
  }
  CHECK(edge_differs > 100);  // what the edge's two roundings would lose
}

TEST_CASE("radians out: pi, not -pi, and never a value beyond the range") {
  const Path p = path_from({180, 0, -180}, {0, 0}, 1e-9, {AngleUnit::degrees, AngleUnit::radians, false});
  CHECK(p.chi == std::numbers::pi);
  CHECK(p.mu == std::numbers::pi);
  const Path q = path_from({std::numbers::pi, 0, -std::numbers::pi}, {0, 0}, 1e-9, radians);
  CHECK(q.chi == std::numbers::pi);
  CHECK(q.mu == -std::numbers::pi);  // -pi_double is above -pi: in range, and the exact value
}

TEST_CASE("heading360: psi and chi wrapped to 0 ... 360 before they are rounded") {
  // mpmath: 261.9758057392359352545303, 254.2112674857067060081522, 297.2598367505056845105184
  struct Case {
    Attitude att;
    Incidence inc;
    double chi;
  };
  const Case cases[] = {{{-90.972965, -23.469777, 164.552782}, {-0.520907, 6.73896}, 261.9758057392359},
                        {{-97.768902, -52.460696, 59.179269}, {3.373923, -4.365545}, 254.2112674857067},
                        {{-58.58709, -47.426436, -67.087801}, {-0.287028, -5.80845}, 297.2598367505057}};
  for (const Case& c : cases) {
    CHECK(path_from(c.att, c.inc, 1e-9, heading360).chi == c.chi);
    CHECK(wrap360(path_from(c.att, c.inc).chi) != c.chi);  // wrapping the rounded value is 1 ulp off
  }
  // mu stays in (-180, 180]
  CHECK(path_from({-90, 0, -30}, {0, 0}, 1e-9, heading360).mu == -30);
  CHECK(path_from({-90, 0, -30}, {0, 0}, 1e-9, heading360).chi == 270);
  // a heading of -1e-20 is 360 - 1e-20, whose nearest double is 360: 0, the same direction
  CHECK(attitude_from({-1e-20, 0, 0}, {0, 0}, 1e-9, heading360).psi == 0);
  CHECK(attitude_from({-1e-20, 0, 0}, {0, 0}).psi == -1e-20);
  // in radians, [0, 2 pi)
  const Units both{AngleUnit::radians, AngleUnit::radians, true};
  CHECK(path_from({-1, 0.2, 0.1}, {0, 0}, 1e-9, both).chi == 2 * std::numbers::pi - 1);
  CHECK(path_from_velocity({-1, -1, 0}, {0, 0, 0}, both).chi == 1.25 * std::numbers::pi);
  CHECK(path_from_velocity({-1, -1, 0}, {0, 0, 0}, heading360).chi == 225);
}

TEST_CASE("velocities: the angles in radians are the doubles nearest atan2") {
  // alpha = atan2(w, u) = atan2(1, 1) = pi / 4 exactly: the double nearest it
  CHECK(air_data({1, 0, 1}, radians).incidence.alpha == std::numbers::pi / 4);
  CHECK(air_data({1, 1, 0}, radians).incidence.beta == std::numbers::pi / 4);
  CHECK(air_data({-1, 0, 0}, radians).incidence.alpha == std::numbers::pi);
  // a tiny angle (the subnormal path) in radians: w / u itself
  CHECK(air_data({1, 0, 1e-310}, radians).incidence.alpha == 1e-310);
  // the air velocity (1, -1, 0) at a zero attitude: chi = beta = -45 degrees, alpha = mu = 0
  const AirState s = all_from_ground_velocity({0, 0, 0}, {1, -1, 0}, {0, 0, 0}, 1e-9, radians);
  CHECK(s.path.chi == -std::numbers::pi / 4);
  CHECK(s.incidence.beta == -std::numbers::pi / 4);
  CHECK(s.incidence.alpha == 0);
  CHECK(s.path.mu == 0);
}

TEST_CASE("a range is checked in the unit given, and said in it") {
  CHECK_THROWS_WITH(path_from({0, 1.6, 0}, {0, 0}, 1e-9, radians),
                    Equals("theta = 1.6 is out of range: |theta| must be at most pi/2 rad"));
  CHECK_THROWS_WITH(path_from({0, 100, 0}, {0, 0}), Equals("theta = 100 is out of range: |theta| must be at most 90 degrees"));
  // pi/2 as a double is 90.0000000000000035 degrees: within the slack
  CHECK_NOTHROW(path_from({0, std::numbers::pi / 2, 0}, {0, 0}, 1e-9, radians));
  CHECK_THROWS_WITH(attitude_from({0, 0, 0}, {0, -1.6}, 1e-9, radians),
                    Equals("beta = -1.6 is out of range: |beta| must be at most pi/2 rad"));
  CHECK_THROWS_WITH(incidence_from({0, 0, 0}, 0, 2, 1e-9, radians),
                    Equals("gamma = 2 is out of range: |gamma| must be at most pi/2 rad"));
}

TEST_CASE("path_from on many rows in any units gives path_from's doubles, row by row") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> circle(-180, 180), pitch(-89, 89), small(-20, 20);
  std::vector<Attitude> att;
  std::vector<Incidence> inc;
  for (int i = 0; i < 403; ++i) {
    att.push_back({circle(rng), pitch(rng), circle(rng)});
    inc.push_back({small(rng), small(rng)});
  }
  att[7].theta = 91;  // an error in the middle
  for (const Units u : {Units{}, heading360, Units{AngleUnit::degrees, AngleUnit::radians, true}}) {
    std::vector<Path> out(att.size());
    std::vector<std::optional<Error>> err(att.size());
    path_from(att, inc, out, err, 1e-9, u);
    for (std::size_t i = 0; i < att.size(); ++i) {
      if (i == 7) {
        REQUIRE(err[i]);
        continue;
      }
      REQUIRE_FALSE(err[i]);
      const Path one = path_from(att[i], inc[i], 1e-9, u);
      REQUIRE(out[i].chi == one.chi);
      REQUIRE(out[i].gamma == one.gamma);
      REQUIRE(out[i].mu == one.mu);
    }
  }
  // radians in: one by one inside, the same doubles
  std::vector<Attitude> ra;
  std::vector<Incidence> ri;
  for (std::size_t i = 0; i < 40; ++i) {
    ra.push_back({to_radians(att[i].psi), to_radians(att[i].theta), to_radians(att[i].phi)});
    ri.push_back({to_radians(inc[i].alpha), to_radians(inc[i].beta)});
  }
  std::vector<Path> out(ra.size());
  std::vector<std::optional<Error>> err(ra.size());
  path_from(ra, ri, out, err, 1e-9, radians);
  for (std::size_t i = 0; i < ra.size(); ++i) {
    if (i == 7) continue;
    REQUIRE(out[i].chi == path_from(ra[i], ri[i], 1e-9, radians).chi);
  }
}

TEST_CASE("rates in radians: the angles converted inside, the rates too where the units differ") {
  // mpmath: -0.3398763551125269190416128, -0.3010377014931721743681519, 0.4374698555964021604303221
  const EulerRates e = euler_rates(0.4, -1.1, {0.05, -0.2, 0.3}, 1e-9, attitude_euler_names, radians);
  CHECK(e.phidot == -0.3398763551125269);
  CHECK(e.thetadot == -0.30103770149317216);
  CHECK(e.psidot == 0.43746985559640217);
  const EulerRates edge =
      euler_rates(to_degrees(0.4), to_degrees(-1.1), {to_degrees(0.05), to_degrees(-0.2), to_degrees(0.3)});
  CHECK(to_radians(edge.phidot) != e.phidot);  // the edge's conversions are an ulp off here
  // radians in, degrees out; mpmath: 18.18351509640896623149295, -7.518386788377099361799974, 11.64368136111541122020874
  const BodyRates b = body_rates(0.4, -1.1, {0.05, -0.2, 0.3}, attitude_euler_names, {AngleUnit::radians, AngleUnit::degrees, false});
  CHECK(b.p == 18.183515096408968);
  CHECK(b.q == -7.518386788377099);
  CHECK(b.r == 11.64368136111541);
  // at a zero attitude the body rates are the Euler rates, exactly, in radians too
  const BodyRates same = body_rates(0, 0, {0.05, -0.2, 0.3}, attitude_euler_names, radians);
  CHECK(same.p == 0.05);
  CHECK(same.q == -0.2);
  CHECK(same.r == 0.3);
  CHECK_THROWS_WITH(body_rates(0, 1.6, {0, 0, 0}, attitude_euler_names, radians),
                    Equals("theta = 1.6 is out of range: |theta| must be at most pi/2 rad"));
}

TEST_CASE("quaternion kinematics in radians: rad/s taken as they are") {
  // q' = 1/2 q (x) (0, w): at the identity, q1' = p / 2 exactly in rad/s
  const QuaternionRates d = quaternion_rates(Quaternion{1, 0, 0, 0}, {0.2, -0.6, 0.1}, 1e-9, QuaternionSize::unit, radians);
  CHECK(d.q0dot == 0);
  CHECK(d.q1dot == 0.1);
  CHECK(d.q2dot == -0.3);
  CHECK(d.q3dot == 0.05);
  // and back: omega = 2 q* (x) q'
  const BodyRates w = body_rates(Quaternion{1, 0, 0, 0}, d, 1e-9, QuaternionSize::unit, radians);
  CHECK(w.p == 0.2);
  CHECK(w.q == -0.6);
  CHECK(w.r == 0.1);
  // from psi theta phi in radians: a zero attitude is the identity
  const QuaternionRates z = quaternion_rates(Attitude{0, 0, 0}, {0.2, -0.6, 0.1}, radians);
  CHECK(z.q1dot == 0.1);
  CHECK(z.q2dot == -0.3);
}

TEST_CASE("radians of any size: reduced with enough bits of 180 / pi") {
  // mpmath at 4000 bits: atan2(sin x, cos x) for x = 1e17, -8214979875401241, 1e20, 1e300 rad
  struct Case {
    double x, wrapped;
  };
  for (const Case c : {Case{1e17, -2.6584887370946806}, Case{-8214979875401241, 0.33006274285763193},
                       Case{1e20, -0.7013521577153454}, Case{1e300, -2.1838724841522326},
                       Case{1073741824, -0.6653397029163253}, Case{1e12, -0.6576247591367864}}) {
    INFO(c.x);
    CHECK(path_from({c.x, 0, 0}, {0, 0}, 1e-9, radians).chi == c.wrapped);
  }
  // pi as a double is not pi: sin of it is pi - pi_double = 1.2246467991473532e-16 (mpmath)
  const Mat3 T = matrix(axis_turns(Axis::x, std::numbers::pi), AngleUnit::radians);
  CHECK(T(1, 2) == 1.2246467991473532e-16);
  CHECK(T(1, 1) == -1);
}

TEST_CASE("velocities in radians: a half turn keeps the sign of a y that underflowed, and a tiny negative heading is 2 pi") {
  // atan2(-5e-324, -2) = -pi + 2.5e-324: the double nearest it is -pi's (above -pi)
  CHECK(air_data({-2, 0, -5e-324}, radians).incidence.alpha == -std::numbers::pi);
  CHECK(air_data({-2, 0, 5e-324}, radians).incidence.alpha == std::numbers::pi);
  CHECK(air_data({-2, 0, -0.0}, radians).incidence.alpha == std::numbers::pi);  // -0 is 0: pi, in (-pi, pi]
  CHECK(air_data({-2, 0, -5e-324}).incidence.alpha == 180);  // one direction, one double in degrees
  CHECK(path_from_velocity({-3, -5e-324, 0}, {0, 0, 0}, radians).chi == -std::numbers::pi);
  // 2 pi - 5e-624 rad: the double nearest it is below 2 pi, in range
  const Units both{AngleUnit::radians, AngleUnit::radians, true};
  CHECK(path_from_velocity({1e300, -5e-324, 0}, {0, 0, 0}, both).chi == 2 * std::numbers::pi);
  CHECK(path_from_velocity({1e300, -5e-324, 0}, {0, 0, 0}, heading360).chi == 0);  // 360 - tiny rounds to 360: 0
  CHECK_FALSE(std::signbit(path_from_velocity({1e300, -5e-324, 0}, {0, 0, 0}, radians).chi));  // -0 is not printed
}

TEST_CASE("radians near a multiple of pi/2: the remainder keeps 106 bits of its own") {
  // mpmath at 5000 bits; a double-double of the whole angle in degrees
  // left these up to an ulp off
  CHECK(euler_matrix(Sequence::parse("zyx"), 0, 0, 0)(0, 0) == 1);
  const Units rad{AngleUnit::radians, AngleUnit::radians, false};
  auto m = [&](Axis a, double x) { return matrix(axis_turns(a, x), AngleUnit::radians); };
  CHECK(m(Axis::x, 14461176.67027838)(1, 1) == -1.6985038298986004e-18);    // below 2^30: 180/pi as three doubles
  CHECK(m(Axis::x, 43799237342.726166)(1, 1) == -8.624944140705218e-17);    // beyond: Payne and Hanek
  CHECK(m(Axis::x, 1426668733016935.2)(1, 1) == 1.0593866161281405e-16);
  CHECK(matrix(euler_turns(Sequence::parse("zyx"), std::numbers::pi, -0.2601145154776363, 0), AngleUnit::radians)(0, 1) ==
        1.1834503324535362e-16);  // cos theta sin psi
  // the half angle of the quaternion kinematics: q at psi = pi (as a double) is (6.1e-17, 0, 0, 1)
  const QuaternionRates d = quaternion_rates(Attitude{std::numbers::pi, 0, 0}, {0, 0, 2}, rad);
  CHECK(d.q0dot == -1);                         // -1/2 q3 r
  CHECK(d.q3dot == 6.123233995736766e-17);      // 1/2 q0 r, q0 = cos(pi_double / 2) (mpmath)
}

TEST_CASE("small-angle forms in radians: the same formulas, rounded once, and refused beyond ±1 exactly") {
  const Units rad{AngleUnit::radians, AngleUnit::radians, false};
  // chi = psi - alpha sin phi = -pi_double + 2e-27: -pi's double, which is in range, not pi + an ulp
  // (the double of the sum is -180 degrees, whose turns were taken as -360)
  CHECK(path_from_approx({-std::numbers::pi, 0.5235987755982989, -std::numbers::pi}, {1.7453292519943298e-11, 0}, rad)
            .chi == -std::numbers::pi);
  // |sin mu| = 1 + 1.9e-28 (mpmath): refused, though the double of sin mu is -1
  CHECK_THROWS_WITH(path_from_approx({0.7853981633974483, 0, -1.5707963267948966}, {-0.17453292519943295, -1.7453292519943298e-11}, rad),
                    Catch::Matchers::StartsWith("the small-angle sin mu = -(1 + 1.86522e-28) is outside [-1, 1]"));
  // the rates: linear, exact where nothing rounds (alpha = 0: pa = p, qa = q - alphadot, ra = r + betadot)
  const BodyRates a = aero_rates_approx(0, 0, 0.25, 0.5, {0.1, 0.2, 0.3}, rad);
  CHECK(a.p == 0.1);
  CHECK(a.q == 0.2 - 0.25);
  CHECK(a.r == 0.3 + 0.5);
}

TEST_CASE("fin with beta in radians: pi/2 as a double is below pi/2, cos beta > 0, so a root exists") {
  // mpmath: c / cos beta = -3.358020437605271e16
  const FinResult f = fin(-1.5, 0.3, 0, 1.5707963267948966, false, AngleUnit::radians);
  CHECK(f.cy_a == -3.358020437605271e16);
  CHECK(f.cy == -1.5 * 1.5707963267948966);  // cy_beta beta, radians as given
  CHECK(fin(-1.5, 0.3, 0.2, 0.1, false, AngleUnit::radians).cy == -1.5 * 0.1);
}

TEST_CASE("small-angle forms in radians: mu's side and chi's turns from the reduced phi and psi") {
  // mpmath (3000 bits), review of 867891f
  const Units rad{AngleUnit::radians, AngleUnit::radians, false};
  // 3 pi / 2 as a double is 270 - 1e-14 degrees: beyond -90 once wrapped, so mu is -pi - asin(sin mu)
  CHECK(path_from_approx({0, 0.3, 4.71238898038469}, {0, 0.3}, rad).mu == -1.9983085917397663);
  CHECK(path_from_approx({0, 0, 4.71238898038469}, {0, 0}, rad).mu == -1.5707963267948968);
  // phi = 1e20 rad is -0.7013521577153454 rad on the circle (to_degrees of it is no angle)
  CHECK(path_from_approx({0, 0, 1e20}, {0, 0}, rad).mu == -0.7013521577153454);
  CHECK(path_from_approx({0.294, 1.3736, 4.511702752825394e20}, {-3.14159, -1.5707}, rad).chi == -2.477032017795666);
  // a heading near a multiple of 2 pi keeps its remainder's bits: 2 pi_double - 2 pi + beta
  CHECK(path_from_approx({6.283185307179586, 0, 0}, {0, 2.4492935982947064e-16}, rad).chi == 5.989539619436679e-33);
  CHECK(path_from_approx({43.98229715025712, 0, 0}, {0, 0}, rad).chi == 1.2496349196395708e-14);  // 14 pi as a double
}

TEST_CASE("the small-angle alpha is wrapped to -180 ... 180 by the library, before it is rounded") {
  // (theta - gamma) cos phi - (chi - psi) sin phi = -183.477 degrees here; mpmath: 176.5229914834667415
  const IncidenceBank b = incidence_from_approx({-176.915523, 63.272086, -107.316002}, 10, 2);
  CHECK(b.incidence.alpha == 176.52299148346674);
  const IncidenceBank r = incidence_from_approx({to_radians(-176.915523), to_radians(63.272086), to_radians(-107.316002)},
                                                to_radians(10), to_radians(2), {AngleUnit::radians, AngleUnit::degrees});
  CHECK(std::fabs(r.incidence.alpha - 176.523) < 1e-3);  // in range from radians too
}
