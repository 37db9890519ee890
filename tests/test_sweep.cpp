// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/sweep.hpp"

#include <catch2/catch.hpp>

#include "aeroframe/error.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;

TEST_CASE("a sweep is inclusive and does not drift") {
  const Sweep s = parse_sweep("0:1:0.1");
  REQUIRE(s.count == 11);
  CHECK(s.at(0) == 0);
  CHECK(s.at(3) == 3 * 0.1);  // computed afresh, not 0.1 + 0.1 + 0.1
  CHECK(s.at(10) == 1);       // the end is STOP itself
  const Sweep d = parse_sweep("10:-10:-5");
  REQUIRE(d.count == 5);
  CHECK(d.at(4) == -10);
  const Sweep n = parse_sweep("0:1:0.3");  // does not land on STOP
  REQUIRE(n.count == 4);
  CHECK(n.at(3) == 0.3 * 3);
  CHECK_FALSE(n.lands);
  CHECK(parse_sweep("5:5:1").count == 1);
  CHECK(parse_sweep("5:5:1").at(0) == 5);
  // found by fuzz_sweep: a step so large that STOP is "0 steps" away
  const Sweep huge = parse_sweep("0:30:4e79");
  REQUIRE(huge.count == 1);
  CHECK(huge.at(0) == 0);
  CHECK(parse_sweep("-20:20:0.5").count == 81);
}

TEST_CASE("bad sweeps are errors that say why") {
  CHECK_THROWS_WITH(parse_sweep("0:10:0"), Contains("STEP is 0"));
  CHECK_THROWS_WITH(parse_sweep("0:10:-1"), Contains("leads away from STOP"));
  CHECK_THROWS_WITH(parse_sweep("0:1e9:1"), Contains("more than the limit"));
  CHECK_THROWS_WITH(parse_sweep("0:10"), Contains("START:STOP:STEP"));
  CHECK_THROWS_WITH(parse_sweep("0:10:1:2"), Contains("START:STOP:STEP"));
  CHECK_THROWS_WITH(parse_sweep("a:10:1"), Contains("START: not a number: \"a\""));
  CHECK_THROWS_WITH(parse_sweep("0::1"), Contains("STOP: empty value"));
  CHECK_THROWS_WITH(parse_sweep("0:nan:1"), Contains("STOP: not a finite number"));
  CHECK_THROWS_WITH(parse_constant("12abc"), Contains("not a number: \"12abc\""));
}
