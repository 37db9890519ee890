// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// compute.hpp: one row through the stage alone: units in, range checks,
// the kernel, the finite check, wrapping, units out.
#include "aeroframe/io/compute.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "aeroframe/error.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinULP;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();

// What a kernel saw of its inputs.
struct Seen {
  double a = -1, w = -1, k = -1;
  int calls = 0;
};

// a (angle), w (rate), k (plain) in; the same three out, plus a flag.
Spec pass_through(std::shared_ptr<Seen> seen) {
  Spec s;
  const In a = s.input(angle("a")), w = s.input(rate("w")), k = s.input(plain("k"));
  const Out oa = s.output(angle("oa")), ow = s.output(rate("ow")), ok = s.output(plain("ok")),
            f = s.output(flag("f"));
  s.kernel = [=](RowRef r) {
    seen->a = r[a];
    seen->w = r[w];
    seen->k = r[k];
    ++seen->calls;
    r[oa] = r[a];
    r[ow] = r[w];
    r[ok] = r[k];
    r[f] = 1;
  };
  return s;
}

std::vector<SlotSource> rows(std::size_t n) { return std::vector<SlotSource>(n); }

// A stage and its record buffers.
struct Run {
  ComputeStage stage;
  RowData row;
  std::vector<double> rec;
  std::vector<char> present;
  Run(Spec s, std::vector<SlotSource> src, UnitOptions u = {}, DescribeError d = {})
      : stage(std::move(s), std::move(src), u, std::move(d)) {
    row.value.assign(stage.inputs(), 0);
    row.present.assign(stage.inputs(), 1);
    rec.assign(stage.width(), -12345);
    present.assign(stage.width(), 0);
    stage.init(rec.data(), present.data());
  }
  // one row: `values` for the row slots (in slot order)
  const std::string& apply(std::vector<double> values) {
    for (std::size_t s = 0; s < values.size(); ++s) row.value[s] = values[s];
    row.error.clear();
    stage.apply(row, rec.data(), present.data());
    return row.error;
  }
  double out(std::size_t k) const { return rec[stage.inputs() + k]; }
  bool out_present(std::size_t k) const { return present[stage.inputs() + k] != 0; }
};

// x (an angle, |x| <= 90) in; y = x + shift out, wrapped as asked.
Spec shifted(Wrap wrap, double shift, bool optional = false) {
  Spec s;
  const In x = s.input(limited_angle("x", 90));
  Field y = angle("y", wrap);
  y.optional = optional;
  const Out o = s.output(y);
  s.kernel = [=](RowRef r) { r[o] = r[x] + shift; };
  return s;
}

// The value of y for x = 0 with y = shift, wrapped as asked.
double wrapped(Wrap wrap, double value, UnitOptions u = {}) {
  Run r(shifted(wrap, value), rows(1), u);
  REQUIRE(r.apply({0}).empty());
  return r.out(0);
}

}  // namespace

TEST_CASE("compute: degrees in and out by default, the record holds inputs then results", "[compute]") {
  auto seen = std::make_shared<Seen>();
  Run r(pass_through(seen), rows(3));
  CHECK(r.stage.inputs() == 3);
  CHECK(r.stage.width() == 7);
  REQUIRE(r.apply({30, -4, 2.5}).empty());
  CHECK(seen->a == 30);
  CHECK(seen->w == -4);
  CHECK(seen->k == 2.5);
  CHECK(r.rec[0] == 30);
  CHECK(r.rec[1] == -4);
  CHECK(r.rec[2] == 2.5);
  CHECK(r.out(0) == 30);
  CHECK(r.out(1) == -4);
  CHECK(r.out(2) == 2.5);
  CHECK(r.out(3) == 1);
  for (std::size_t k = 0; k < 7; ++k) CHECK(r.present[k] == 1);
}

TEST_CASE("compute: radians in: the kernel sees degrees, the record keeps the input", "[compute]") {
  auto seen = std::make_shared<Seen>();
  UnitOptions u;
  u.input_radians = true;
  Run r(pass_through(seen), rows(3), u);
  REQUIRE(r.apply({pi / 2, 1, 3}).empty());
  CHECK_THAT(seen->a, WithinULP(90.0, 2));
  CHECK_THAT(seen->w, WithinRel(57.29577951308232, 1e-15));  // 1 rad/s in deg/s
  CHECK(seen->k == 3);                                       // plain: no conversion
  CHECK(r.rec[0] == pi / 2);                                 // as given
  CHECK(r.rec[1] == 1);
  // the outputs in degrees: only the input side is radians
  CHECK_THAT(r.out(0), WithinULP(90.0, 2));
  CHECK_THAT(r.out(1), WithinRel(57.29577951308232, 1e-15));
  CHECK(r.out(2) == 3);
  CHECK(r.out(3) == 1);
}

TEST_CASE("compute: radians out, flags and plain values unconverted", "[compute]") {
  auto seen = std::make_shared<Seen>();
  UnitOptions u;
  u.output_radians = true;
  Run r(pass_through(seen), rows(3), u);
  REQUIRE(r.apply({90, 180, 3}).empty());
  CHECK(seen->a == 90);  // degrees in
  CHECK(seen->w == 180);
  CHECK(r.rec[0] == 90);
  CHECK_THAT(r.out(0), WithinULP(pi / 2, 1));
  CHECK_THAT(r.out(1), WithinULP(pi, 1));
  CHECK(r.out(2) == 3);
  CHECK(r.out(3) == 1);
  // both sides: a round trip
  UnitOptions both;
  both.input_radians = both.output_radians = true;
  Run b(pass_through(seen), rows(3), both);
  REQUIRE(b.apply({0.25, -2, 3}).empty());
  CHECK_THAT(b.out(0), WithinULP(0.25, 2));
  CHECK_THAT(b.out(1), WithinULP(-2.0, 2));
  CHECK(b.out(2) == 3);
}

TEST_CASE("compute: limits with a slack of 1e-9 degrees", "[compute]") {
  Run r(shifted(Wrap::none, 0), rows(1));
  CHECK(r.apply({90}).empty());
  CHECK(r.apply({-90}).empty());
  CHECK(r.apply({90 + 1e-9}).empty());
  CHECK(r.apply({-90 - 1e-9}).empty());
  CHECK(r.out(0) == -90 - 1e-9);
  CHECK(r.out_present(0));
  CHECK(r.apply({90 + 2e-9}) == "x: 90.000000002 is out of range: |x| must be at most 90 degrees");
  CHECK_FALSE(r.out_present(0));
  CHECK(r.present[0] == 1);  // the input is known and shown
  CHECK(r.rec[0] == 90 + 2e-9);
  CHECK(r.apply({-90 - 2e-9}) == "x: -90.000000002 is out of range: |x| must be at most 90 degrees");
  CHECK(r.apply({1e300}) == "x: 1e+300 is out of range: |x| must be at most 90 degrees");
  CHECK(r.apply({45}).empty());  // and the next row is fine again
  CHECK(r.out_present(0));

  UnitOptions u;
  u.input_radians = true;
  Run rad(shifted(Wrap::none, 0), rows(1), u);
  CHECK(rad.apply({pi / 2}).empty());  // 90.00000000000001 degrees
  CHECK(rad.apply({-pi / 2}).empty());
  CHECK(rad.apply({1.5707963268}) == "");  // pi/2 + 2e-11: within the slack
  CHECK(rad.apply({1.5708}) == "x: 1.5708 is out of range: |x| must be at most pi/2 rad");
}

TEST_CASE("compute: a limit applies to a constant input too", "[compute]") {
  std::vector<SlotSource> src(1);
  src[0] = {SlotSource::Kind::constant, 91};
  Run r(shifted(Wrap::none, 0), src);
  CHECK(r.apply({}) == "x: 91 is out of range: |x| must be at most 90 degrees");
}

// Fixed (found by this test): with --input-units rad the range message always says "pi/2 rad"
// (compute.cpp), whatever the field's limit: limited_angle("x", 45) and
// x = 1 rad gives "|x| must be at most pi/2 rad"; expected the limit of
// 45 degrees (pi/4 rad).  Only limits of 90 are used by the CLI today.
TEST_CASE("compute: the range message names the field's own limit in radians", "[compute]") {
  Spec s;
  const In x = s.input(limited_angle("x", 45));
  const Out y = s.output(angle("y"));
  s.kernel = [=](RowRef r) { r[y] = r[x]; };
  UnitOptions u;
  u.input_radians = true;
  Run r(s, rows(1), u);
  const std::string e = r.apply({1});
  CHECK_FALSE(e.empty());
  CHECK_THAT(e, !Contains("pi/2"));
}

TEST_CASE("compute: wrapping to -180 < x <= 180 and headings", "[compute]") {
  CHECK(wrapped(Wrap::pm180, 190) == -170);
  CHECK(wrapped(Wrap::pm180, 180) == 180);
  CHECK(wrapped(Wrap::pm180, -180) == 180);
  CHECK(wrapped(Wrap::pm180, -190) == 170);
  CHECK(wrapped(Wrap::pm180, 540) == 180);
  CHECK(wrapped(Wrap::pm180, 359.5) == -0.5);
  CHECK(wrapped(Wrap::pm180, 10) == 10);
  CHECK(wrapped(Wrap::pm180, 725) == 5);
  CHECK(wrapped(Wrap::none, 190) == 190);
  CHECK(wrapped(Wrap::none, -400) == -400);
  // a heading is (-180, 180] unless --heading 360
  CHECK(wrapped(Wrap::heading, 190) == -170);
  CHECK(wrapped(Wrap::heading, -10) == -10);
  UnitOptions h;
  h.heading360 = true;
  CHECK(wrapped(Wrap::heading, -10, h) == 350);
  CHECK(wrapped(Wrap::heading, 190, h) == 190);
  CHECK(wrapped(Wrap::heading, 360, h) == 0);
  CHECK(wrapped(Wrap::heading, -360, h) == 0);
  CHECK(wrapped(Wrap::heading, 720.5, h) == 0.5);
  CHECK(wrapped(Wrap::heading, 0, h) == 0);
  CHECK_FALSE(std::signbit(wrapped(Wrap::heading, -0.0, h)));
  // --heading 360 leaves the other wraps alone
  CHECK(wrapped(Wrap::pm180, 190, h) == -170);
  CHECK(wrapped(Wrap::none, -10, h) == -10);
  // wrapped in degrees, then converted
  UnitOptions rad;
  rad.output_radians = true;
  CHECK_THAT(wrapped(Wrap::pm180, 190, rad), WithinULP(-170 * pi / 180, 1));
  rad.heading360 = true;
  CHECK_THAT(wrapped(Wrap::heading, -90, rad), WithinULP(1.5 * pi, 1));
}

TEST_CASE("compute: results that are not finite are errors, but an optional NaN", "[compute]") {
  for (const double bad : {inf, -inf, qnan}) {
    INFO(bad);
    Run r(shifted(Wrap::none, bad), rows(1));
    CHECK(r.apply({0}) == "y: the result is not finite");
    CHECK_FALSE(r.out_present(0));
  }
  Run opt(shifted(Wrap::pm180, qnan, true), rows(1));
  CHECK(opt.apply({0}).empty());
  CHECK(opt.out_present(0));
  CHECK(std::isnan(opt.out(0)));  // absent: the sink writes it empty or null
  for (const double bad : {inf, -inf}) {
    Run r(shifted(Wrap::none, bad, true), rows(1));
    CHECK(r.apply({0}) == "y: the result is not finite");
  }
  UnitOptions h;
  h.heading360 = true;
  Run heading(shifted(Wrap::heading, qnan, true), rows(1), h);
  CHECK(heading.apply({0}).empty());
  CHECK(std::isnan(heading.out(0)));
}

TEST_CASE("compute: constants are written once by init, rows fill the rest", "[compute]") {
  auto seen = std::make_shared<Seen>();
  std::vector<SlotSource> src(3);
  src[1] = {SlotSource::Kind::constant, 7.5};
  src[2] = {SlotSource::Kind::constant, -2};
  Run r(pass_through(seen), src);
  CHECK(r.rec[1] == 7.5);  // by init
  CHECK(r.rec[2] == -2);
  CHECK(r.present[1] == 1);
  r.row.value[1] = 999;  // not a row slot: never read
  r.row.present[1] = 0;
  REQUIRE(r.apply({10}).empty());
  CHECK(seen->a == 10);
  CHECK(seen->w == 7.5);
  CHECK(seen->k == -2);
  CHECK(r.rec[1] == 7.5);
  CHECK(r.present[1] == 1);
  REQUIRE(r.apply({20}).empty());
  CHECK(seen->a == 20);
  CHECK(seen->w == 7.5);
  // a constant is in the user's unit
  UnitOptions u;
  u.input_radians = true;
  std::vector<SlotSource> rad(3);
  rad[0] = {SlotSource::Kind::constant, 0.5};
  Run c(pass_through(seen), rad, u);
  REQUIRE(c.apply({0, 1, 2}).empty());  // slot 0's row value is ignored
  CHECK_THAT(seen->a, WithinRel(28.64788975654116, 1e-15));
  CHECK(c.rec[0] == 0.5);
}

TEST_CASE("compute: a row that failed to parse does not reach the kernel", "[compute]") {
  auto seen = std::make_shared<Seen>();
  Run r(pass_through(seen), rows(3));
  r.row.value = {1, 2, 3};
  r.row.present = {1, 0, 1};
  r.row.error = "w: not a number: \"x\"";
  r.stage.apply(r.row, r.rec.data(), r.present.data());
  CHECK(seen->calls == 0);
  CHECK(r.row.error == "w: not a number: \"x\"");
  CHECK(r.present[0] == 1);
  CHECK(r.present[1] == 0);
  CHECK(r.present[2] == 1);
  CHECK(r.rec[0] == 1);
  CHECK(r.rec[2] == 3);
  for (std::size_t k = 0; k < 4; ++k) CHECK_FALSE(r.out_present(k));
}

TEST_CASE("compute: kernel errors, through the DescribeError hook", "[compute]") {
  Spec s;
  const In x = s.input(plain("x"));
  const Out y = s.output(plain("y"));
  s.kernel = [=](RowRef r) {
    if (r[x] < 0) throw aeroframe::Error("no solution within the tolerance");
    r[y] = 2 * r[x];
  };
  Run plain_run(s, rows(1));
  CHECK(plain_run.apply({-1}) == "no solution within the tolerance");
  CHECK_FALSE(plain_run.out_present(0));
  CHECK(plain_run.apply({4}).empty());
  CHECK(plain_run.out(0) == 8);
  CHECK(plain_run.out_present(0));

  int described = 0;
  const DescribeError hook = [&described](const aeroframe::Error& e) {
    ++described;
    return std::string(e.what()) + " (raise it with --tol)";
  };
  Run r(s, rows(1), {}, hook);
  CHECK(r.apply({-1}) == "no solution within the tolerance (raise it with --tol)");
  CHECK(described == 1);
  CHECK(r.apply({1}).empty());
  CHECK(described == 1);  // a good row asks nothing
}

TEST_CASE("compute: warnings are the flag outputs that have one", "[compute]") {
  Spec s;
  const In x = s.input(plain("x"));
  s.output(plain("y"));
  s.output(flag("gimbal", "near gimbal lock: psi and phi are not unique"));
  s.output(flag("quiet"));
  s.output(flag("clipped", "the result was clipped"));
  s.kernel = [=](RowRef) {};
  (void)x;
  Run r(s, rows(1));
  const auto& w = r.stage.warnings();
  REQUIRE(w.size() == 2);
  CHECK(w[0].first == 1);
  CHECK(w[0].second == "near gimbal lock: psi and phi are not unique");
  CHECK(w[1].first == 3);
  CHECK(w[1].second == "the result was clipped");
  CHECK(Run(shifted(Wrap::none, 0), rows(1)).stage.warnings().empty());
  CHECK(r.stage.spec().outputs().size() == 4);
}

TEST_CASE("compute: a kernel that converts units itself sees the values as given, and its results stay", "[compute]") {
  // x in, y = x out, and the units the kernel was given
  auto seen_units = std::make_shared<aeroframe::Units>();
  Spec s;
  const In x = s.input(limited_angle("x", 90));
  const Out y = s.output(angle("y", Wrap::heading));
  s.kernel = [=](RowRef r) {
    *seen_units = r.units();
    r[y] = r[x];
  };
  s.units_inside = true;
  UnitOptions u;
  u.input_radians = true;
  u.output_radians = true;
  u.heading360 = true;
  Run r(s, rows(1), u);
  REQUIRE(r.apply({-1.5}).empty());
  CHECK(r.out(0) == -1.5);  // not converted, not wrapped: the kernel returns it in range
  CHECK(r.rec[0] == -1.5);
  CHECK(seen_units->in == aeroframe::AngleUnit::radians);
  CHECK(seen_units->out == aeroframe::AngleUnit::radians);
  CHECK(seen_units->heading360);
  // the range is checked in degrees all the same, and said in radians
  CHECK(r.apply({1.6}) == "x: 1.6 is out of range: |x| must be at most pi/2 rad");
  // without units_inside the kernel sees degrees and its units() are degrees
  s.units_inside = false;
  Run edge(s, rows(1), u);
  REQUIRE(edge.apply({0.5}).empty());
  CHECK(seen_units->in == aeroframe::AngleUnit::degrees);
  CHECK(seen_units->out == aeroframe::AngleUnit::degrees);
  CHECK_FALSE(seen_units->heading360);
  CHECK_THAT(edge.out(0), WithinULP(0.5, 1));  // to degrees and back
}

TEST_CASE("compute: a printed heading in radians stays below 2 pi, and the double of -pi prints as pi", "[compute]") {
  CHECK(rounded_in_range(6.2831853, Wrap::heading, 2, true) == 0);  // 6.3 at 2 digits
  CHECK(rounded_in_range(6.2831853, Wrap::heading, 0, true) == 6.2831853);
  CHECK(rounded_in_range(1.5, Wrap::heading, 2, true) == 1.5);
  CHECK(rounded_in_range(-3.141592653589793, Wrap::pm180, 5, true) == 3.141592653589793);  // -3.1416 < -pi
  CHECK(rounded_in_range(3.141592653589793, Wrap::pm180, 5, true) == 3.141592653589793);
  CHECK(rounded_in_range(-3.1, Wrap::pm180, 5, true) == -3.1);
  // degrees as before
  CHECK(rounded_in_range(359.96, Wrap::heading, 3, false) == 0);
  CHECK(rounded_in_range(-179.96, Wrap::pm180, 3, false) == 180);
}
