// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// map.hpp: --map NAME=COLUMN and map files.
#include "aeroframe/io/map.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "aeroframe/io/spec.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

void check_entry(const MapEntry& e, const std::string& name, const std::string& column, bool from_file) {
  CHECK(e.name == name);
  CHECK(e.column == column);
  CHECK(e.from_file == from_file);
}

}  // namespace

TEST_CASE("parse_map_option: one entry, a list, a comma in the column, #N", "[map]") {
  auto m = parse_map_option("psi=Yaw");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "psi", "Yaw", false);

  m = parse_map_option("psi=Yaw,theta=Pitch");
  REQUIRE(m.size() == 2);
  check_entry(m[0], "psi", "Yaw", false);
  check_entry(m[1], "theta", "Pitch", false);

  m = parse_map_option("psi=Yaw,theta=Pitch,phi=Roll");
  REQUIRE(m.size() == 3);
  check_entry(m[2], "phi", "Roll", false);

  // "b" is no NAME=: the comma belongs to the column
  m = parse_map_option("psi=a,b");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "psi", "a,b", false);

  m = parse_map_option("psi=#18");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "psi", "#18", false);

  // the name is normalised, the column kept as written (but for blanks around it)
  m = parse_map_option(" PSI = eulerAngle_deg_Yaw ");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "psi", "eulerAngle_deg_Yaw", false);
  m = parse_map_option("Cy-Beta=CYB");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "cy_beta", "CYB", false);
  m = parse_map_option("phi=Phi (deg)");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "phi", "Phi (deg)", false);
  // everything after the first '=' is the column
  m = parse_map_option("psi=a=b");
  REQUIRE(m.size() == 1);
  check_entry(m[0], "psi", "a=b", false);
}

TEST_CASE("parse_map_option: errors", "[map]") {
  for (const char* bad : {"psi", "=Yaw", "psi=", "", "=", " = "}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_map_option(bad), UsageError);
  }
  CHECK_THROWS_WITH(parse_map_option("psi"),
                    Equals("--map takes NAME=COLUMN (psi=Yaw, or psi=#18 for the 18th column), not \"psi\""));
  CHECK_THROWS_WITH(parse_map_option("=Yaw"), Contains("not \"=Yaw\""));
  CHECK_THROWS_WITH(parse_map_option("psi="), Contains("not \"psi=\""));
  // in a list, the bad entry is named
  CHECK_THROWS_WITH(parse_map_option("psi=Yaw,theta="), Contains("not \"theta=\""));
  CHECK_THROWS_WITH(parse_map_option("psi=Yaw,=Pitch"), Contains("not \"=Pitch\""));
}

TEST_CASE("parse_map_file: entries, comments, blank lines, CRLF", "[map]") {
  const std::string text =
      "# the NESC check cases\n"
      "psi = eulerAngle_deg_Yaw\n"
      "\n"
      "theta=eulerAngle_deg_Pitch\r\n"
      "   # an indented comment\r\n"
      "\t\r\n"
      "  PHI\t=  Phi (deg)  \n"
      "p = #21";  // no newline at the end
  const ColumnMap m = parse_map_file(text, "nesc.map");
  REQUIRE(m.entries.size() == 4);
  check_entry(m.entries[0], "psi", "eulerAngle_deg_Yaw", true);
  check_entry(m.entries[1], "theta", "eulerAngle_deg_Pitch", true);  // no '\r' left
  check_entry(m.entries[2], "phi", "Phi (deg)", true);
  check_entry(m.entries[3], "p", "#21", true);
  CHECK_FALSE(m.input_radians.has_value());

  const ColumnMap none = parse_map_file("", "empty.map");
  CHECK(none.entries.empty());
  CHECK_FALSE(none.input_radians.has_value());
  CHECK(parse_map_file("# nothing\n\n", "c.map").entries.empty());
}

TEST_CASE("parse_map_file: input-units", "[map]") {
  ColumnMap m = parse_map_file("input-units = rad\npsi = eulerAngle_rad_Yaw\n", "si.map");
  REQUIRE(m.input_radians.has_value());
  CHECK(*m.input_radians);
  REQUIRE(m.entries.size() == 1);  // input-units is no entry
  check_entry(m.entries[0], "psi", "eulerAngle_rad_Yaw", true);

  m = parse_map_file("psi = Yaw\r\ninput-units = deg\r\n", "en.map");
  REQUIRE(m.input_radians.has_value());
  CHECK_FALSE(*m.input_radians);
  REQUIRE(m.entries.size() == 1);

  m = parse_map_file("input_units=rad", "x.map");  // the name is normalised like any other
  REQUIRE(m.input_radians.has_value());
  CHECK(*m.input_radians);

  CHECK_THROWS_AS(parse_map_file("psi = Yaw\ninput-units = radians\n", "bad.map"), UsageError);
  CHECK_THROWS_WITH(parse_map_file("psi = Yaw\ninput-units = radians\n", "bad.map"),
                    Equals("bad.map: line 2: input-units is deg or rad, not \"radians\""));
}

TEST_CASE("parse_map_file: a bad line says which", "[map]") {
  const std::string text = "# map\npsi = Yaw\n\ntheta Pitch\nphi = Roll\n";
  CHECK_THROWS_AS(parse_map_file(text, "my.map"), UsageError);
  CHECK_THROWS_WITH(parse_map_file(text, "my.map"), Equals("my.map: line 4: expected NAME = COLUMN, not \"theta Pitch\""));
  // CRLF lines are counted the same, and the message holds no '\r'
  CHECK_THROWS_WITH(parse_map_file("psi = Yaw\r\n\r\n = Pitch\r\n", "w.map"),
                    Equals("w.map: line 3: expected NAME = COLUMN, not \"= Pitch\""));
  CHECK_THROWS_WITH(parse_map_file("psi =\n", "e.map"), Equals("e.map: line 1: expected NAME = COLUMN, not \"psi =\""));
}
