// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// names.hpp: how a column name is matched to an input, and the hint that
// names a likely column when an input is missing.  Nothing is ever mapped
// silently, so the cases that must never be suggested matter as much as
// the ones that must.
#include "aeroframe/io/names.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace aeroframe::io;

namespace {

std::vector<std::string> split(const std::string& header) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (;;) {
    const std::size_t c = header.find(',', b);
    out.push_back(header.substr(b, c == std::string::npos ? std::string::npos : c - b));
    if (c == std::string::npos) return out;
    b = c + 1;
  }
}

// The names of the likely columns, best first.
std::vector<std::string> suggested(const std::string& name, const std::vector<std::string>& cols) {
  std::vector<std::string> out;
  for (const std::size_t c : likely_columns(name, cols)) {
    REQUIRE(c < cols.size());
    out.push_back(cols[c]);
  }
  return out;
}

bool offers(const std::string& name, const std::vector<std::string>& cols, const std::string& col) {
  const auto s = suggested(name, cols);
  return std::find(s.begin(), s.end(), col) != s.end();
}

// The header rows of the NASA NESC 6-DOF check cases (atmospheric cases),
// as published: the F-16 cases of sim 05 (English units, feVelocity_ft_s_Z
// twice), sim 02 (English units), sim 01 (SI units, angles in radians).
const std::string nesc_sim05 =
    "time,eiPosition_ft_X,eiPosition_ft_Y,eiPosition_ft_Z,gePosition_ft_X,gePosition_ft_Y,"
    "gePosition_ft_Z,eiVelocity_ft_s_X,eiVelocity_ft_s_Y,eiVelocity_ft_s_Z,feVelocity_ft_s_X,"
    "feVelocity_ft_s_Y,feVelocity_ft_s_Z,altitudeMsl_ft,longitude_deg,latitude_deg,"
    "localGravity_ft_s2,eulerAngle_deg_Yaw,eulerAngle_deg_Pitch,eulerAngle_deg_Roll,"
    "bodyAngularRateWrtEi_deg_s_Roll,bodyAngularRateWrtEi_deg_s_Pitch,bodyAngularRateWrtEi_deg_s_Yaw,"
    "altitudeRateWrtMsl_ft_min,speedOfSound_ft_s,airDensity_slug_ft3,ambientPressure_lbf_ft2,"
    "ambientTemperature_dgR,aero_bodyForce_lbf_X,aero_bodyForce_lbf_Y,aero_bodyForce_lbf_Z,"
    "aero_bodyMoment_ftlbf_L,aero_bodyMoment_ftlbf_M,aero_bodyMoment_ftlbf_N,mach,"
    "dynamicPressure_lbf_ft2,trueAirspeed_nmi_h,feVelocity_ft_s_Z";
const std::string nesc_sim02 =
    "time,feVelocity_ft_s_X,feVelocity_ft_s_Y,feVelocity_ft_s_Z,altitudeMsl_ft,longitude_deg,"
    "latitude_deg,localGravity_ft_s2,eulerAngle_deg_Yaw,eulerAngle_deg_Pitch,eulerAngle_deg_Roll,"
    "bodyAngularRateWrtEi_deg_s_Roll,bodyAngularRateWrtEi_deg_s_Pitch,bodyAngularRateWrtEi_deg_s_Yaw,"
    "altitudeRateWrtMsl_ft_min,speedOfSound_ft_s,airDensity_slug_ft3,ambientPressure_lbf_ft2,"
    "ambientTemperature_dgR,aero_bodyForce_lbf_X,aero_bodyForce_lbf_Y,aero_bodyForce_lbf_Z,"
    "aero_bodyMoment_ftlbf_L,aero_bodyMoment_ftlbf_M,aero_bodyMoment_ftlbf_N,mach,trueAirspeed_nmi_h";
const std::string nesc_si =
    "time,gePosition_m_X,gePosition_m_Y,gePosition_m_Z,feVelocity_m_s_X,feVelocity_m_s_Y,"
    "feVelocity_m_s_Z,altitudeMsl_m,longitude_rad,latitude_rad,localGravity_m_s2,eulerAngle_rad_Yaw,"
    "eulerAngle_rad_Pitch,eulerAngle_rad_Roll,bodyAngularRateWrtEi_rad_s_Roll,"
    "bodyAngularRateWrtEi_rad_s_Pitch,bodyAngularRateWrtEi_rad_s_Yaw,altitudeRateWrtMsl_m_s,"
    "speedOfSound_m_s,airDensity_kg_m3,ambientPressure_Pa,ambientTemperature_K,aero_bodyForce_N_X,"
    "aero_bodyForce_N_Y,aero_bodyForce_N_Z,aero_bodyMoment_Nm_L,aero_bodyMoment_Nm_M,"
    "aero_bodyMoment_Nm_N,mach,dynamicPressure_Pa,trueAirspeed_m_s";

// Every input name the commands take (a column so named is that input).
const std::vector<std::string> input_names = {
    "psi",  "theta", "phi", "chi", "gamma", "mu", "alpha", "beta", "p",  "q",  "r",  "pa", "qa", "ra",
    "u",    "v",     "w",   "vn",  "ve",    "vd", "wn",    "we",   "wd", "x",  "y",  "z",  "cl", "cd",
    "cy",   "cx",    "cz",  "ca",  "cn",    "k",  "q0",    "q1",   "q2", "q3", "angle", "phidot",
    "thetadot", "psidot", "cy_beta"};

}  // namespace

TEST_CASE("normalise_name: blanks and quotes off, lower case, '-' is '_'", "[names]") {
  CHECK(normalise_name("psi") == "psi");
  CHECK(normalise_name("PSI") == "psi");
  CHECK(normalise_name("  Theta\t") == "theta");
  CHECK(normalise_name("\"Phi\"") == "phi");
  CHECK(normalise_name(" \"Cy-Beta\" ") == "cy_beta");
  CHECK(normalise_name("cy_beta") == normalise_name("Cy-Beta"));
  CHECK(normalise_name("eulerAngle_deg_Yaw") == "eulerangle_deg_yaw");
  CHECK(normalise_name("Phi (deg)") == "phi (deg)");  // inner blanks stay: only the ends are trimmed
  CHECK(normalise_name("\"") == "\"");                // a lone quote is not a pair
  CHECK(normalise_name("") == "");
}

TEST_CASE("likely_columns: synonyms of a short header", "[names]") {
  const auto cols = split("Yaw,Pitch,Roll,AoA,AoS");
  CHECK(suggested("psi", cols) == std::vector<std::string>{"Yaw"});
  CHECK(suggested("theta", cols) == std::vector<std::string>{"Pitch"});
  CHECK(suggested("phi", cols) == std::vector<std::string>{"Roll"});
  // no rates in this header: p, q, r get nothing (Roll is an angle)
  CHECK(suggested("p", cols).empty());
  CHECK(suggested("q", cols).empty());
  CHECK(suggested("r", cols).empty());
  CHECK(suggested("chi", cols).empty());
  CHECK(suggested("gamma", cols).empty());
}

// Fixed (found by this test): "AoA" splits into the words "ao" and "a" at its camelCase turn
// (words() in names.cpp), so the synonyms aoa and aos never match AoA and
// AoS as they are commonly written.
TEST_CASE("likely_columns: AoA is alpha and AoS is beta", "[names]") {
  const auto cols = split("Yaw,Pitch,Roll,AoA,AoS");
  CHECK(suggested("alpha", cols) == std::vector<std::string>{"AoA"});
  CHECK(suggested("beta", cols) == std::vector<std::string>{"AoS"});
}

TEST_CASE("likely_columns: aoa, AOA and aoa_deg are alpha", "[names]") {
  CHECK(suggested("alpha", split("t,aoa,x_m")) == std::vector<std::string>{"aoa"});
  CHECK(suggested("alpha", split("t,AOA,x_m")) == std::vector<std::string>{"AOA"});
  CHECK(suggested("alpha", split("t,aoa_deg")) == std::vector<std::string>{"aoa_deg"});
  CHECK(suggested("beta", split("t,Sideslip_deg")) == std::vector<std::string>{"Sideslip_deg"});
  CHECK(suggested("beta", split("t,aos")) == std::vector<std::string>{"aos"});
}

TEST_CASE("likely_columns: the name as a word with its unit", "[names]") {
  const auto cols = split("phi_deg,theta_deg,psi_deg");
  CHECK(suggested("psi", cols) == std::vector<std::string>{"psi_deg"});
  CHECK(suggested("theta", cols) == std::vector<std::string>{"theta_deg"});
  CHECK(suggested("phi", cols) == std::vector<std::string>{"phi_deg"});
  CHECK(likely_columns("psi", cols) == std::vector<std::size_t>{2});  // the index into the header
  CHECK(likely_columns("phi", cols) == std::vector<std::size_t>{0});
  CHECK(suggested("phi", {"Phi (deg)"}) == std::vector<std::string>{"Phi (deg)"});
  // one- and two-letter names: only that name with units
  CHECK(suggested("u", split("t,u_mps,mu")) == std::vector<std::string>{"u_mps"});
  CHECK(suggested("mu", split("t,mu_deg,u_mps")) == std::vector<std::string>{"mu_deg"});
  CHECK(suggested("p", split("t,p_rad_s")) == std::vector<std::string>{"p_rad_s"});
  CHECK(suggested("u", split("t,u_body_mps")).empty());  // u is not the only word
}

TEST_CASE("likely_columns: the column that is the name itself is no suggestion", "[names]") {
  CHECK(likely_columns("psi", {"psi"}).empty());
  CHECK(likely_columns("psi", {"PSI"}).empty());
  CHECK(likely_columns("cy_beta", {"Cy-Beta"}).empty());
}

TEST_CASE("likely_columns: best first", "[names]") {
  // a synonym beats the name as a word, which beats a misspelling
  CHECK(suggested("beta", split("bta,beta_deg,Sideslip")) == std::vector<std::string>{"Sideslip", "beta_deg", "bta"});
  // equally good: in header order
  CHECK(suggested("psi", split("heading,Yaw")) == std::vector<std::string>{"heading", "Yaw"});
}

TEST_CASE("likely_columns: the NESC check-case headers", "[names]") {
  for (const std::string* header : {&nesc_sim05, &nesc_sim02}) {
    const auto cols = split(*header);
    INFO(cols.size() << " columns");
    CHECK(suggested("psi", cols) == std::vector<std::string>{"eulerAngle_deg_Yaw"});
    CHECK(suggested("theta", cols) == std::vector<std::string>{"eulerAngle_deg_Pitch"});
    CHECK(suggested("phi", cols) == std::vector<std::string>{"eulerAngle_deg_Roll"});
    CHECK(suggested("p", cols) == std::vector<std::string>{"bodyAngularRateWrtEi_deg_s_Roll"});
    CHECK(suggested("q", cols) == std::vector<std::string>{"bodyAngularRateWrtEi_deg_s_Pitch"});
    CHECK(suggested("r", cols) == std::vector<std::string>{"bodyAngularRateWrtEi_deg_s_Yaw"});
  }
  const auto si = split(nesc_si);
  REQUIRE(si.size() == 31);
  CHECK(suggested("psi", si) == std::vector<std::string>{"eulerAngle_rad_Yaw"});
  CHECK(suggested("theta", si) == std::vector<std::string>{"eulerAngle_rad_Pitch"});
  CHECK(suggested("phi", si) == std::vector<std::string>{"eulerAngle_rad_Roll"});
  CHECK(suggested("p", si) == std::vector<std::string>{"bodyAngularRateWrtEi_rad_s_Roll"});
  CHECK(suggested("q", si) == std::vector<std::string>{"bodyAngularRateWrtEi_rad_s_Pitch"});
  CHECK(suggested("r", si) == std::vector<std::string>{"bodyAngularRateWrtEi_rad_s_Yaw"});
}

TEST_CASE("likely_columns: what must never be suggested", "[names]") {
  // a rate is never an angle
  CHECK_FALSE(offers("psi", {"yaw_rate"}, "yaw_rate"));
  CHECK_FALSE(offers("psi", {"yawRate"}, "yawRate"));
  CHECK_FALSE(offers("psi", {"heading_rate_dps"}, "heading_rate_dps"));
  CHECK_FALSE(offers("phi", {"roll_dot"}, "roll_dot"));
  CHECK_FALSE(offers("psi", {"bodyAngularRateWrtEi_deg_s_Yaw"}, "bodyAngularRateWrtEi_deg_s_Yaw"));
  CHECK_FALSE(offers("phi", {"bodyAngularRateWrtEi_rad_s_Roll"}, "bodyAngularRateWrtEi_rad_s_Roll"));
  // ... and a rate gets no angle
  CHECK_FALSE(offers("r", {"Yaw"}, "Yaw"));
  CHECK_FALSE(offers("p", {"eulerAngle_deg_Roll"}, "eulerAngle_deg_Roll"));
  // yet the same columns are the rates
  CHECK(suggested("r", {"yaw_rate"}) == std::vector<std::string>{"yaw_rate"});
  CHECK(suggested("r", {"yawRate"}) == std::vector<std::string>{"yawRate"});
  // a real input name is never a "misspelling" of another
  CHECK(likely_columns("chi", {"phi"}).empty());
  CHECK(likely_columns("phi", {"psi"}).empty());
  CHECK(likely_columns("psi", {"phi"}).empty());
  CHECK(likely_columns("beta", {"theta"}).empty());
  CHECK(likely_columns("theta", {"beta"}).empty());
  CHECK(likely_columns("q1", {"q2"}).empty());
  // a velocity component is no position and no body velocity
  for (const std::string* header : {&nesc_sim05, &nesc_sim02, &nesc_si}) {
    const auto cols = split(*header);
    CHECK_FALSE(offers("x", cols, "feVelocity_ft_s_X"));
    CHECK_FALSE(offers("u", cols, "feVelocity_ft_s_X"));
    CHECK_FALSE(offers("x", cols, "feVelocity_m_s_X"));
    CHECK_FALSE(offers("u", cols, "feVelocity_m_s_X"));
    CHECK(suggested("x", cols).empty());
    CHECK(suggested("u", cols).empty());
    // time is nothing the commands take
    for (const auto& n : input_names) {
      INFO(n);
      CHECK_FALSE(offers(n, cols, "time"));
    }
  }
  for (const auto& n : input_names) {
    INFO(n);
    CHECK(likely_columns(n, {"time"}).empty());
  }
}

TEST_CASE("likely_columns: a misspelling is offered", "[names]") {
  CHECK(suggested("beta", split("t,bta")) == std::vector<std::string>{"bta"});
  CHECK(suggested("theta", {"thta"}) == std::vector<std::string>{"thta"});
  CHECK(suggested("gamma", {"gama"}) == std::vector<std::string>{"gama"});
  CHECK(suggested("beta", {"bxyz"}).empty());  // three edits
  CHECK(suggested("p", {"q"}).empty());        // one letter: no misspellings
}

TEST_CASE("shell_map_word: single quotes when the column needs them", "[names]") {
  CHECK(shell_map_word("psi", "Yaw") == "psi=Yaw");
  CHECK(shell_map_word("psi", "eulerAngle_deg_Yaw") == "psi=eulerAngle_deg_Yaw");
  CHECK(shell_map_word("psi", "#18") == "psi=#18");
  CHECK(shell_map_word("psi", "yaw.deg-1") == "psi=yaw.deg-1");
  CHECK(shell_map_word("phi", "Phi (deg)") == "'phi=Phi (deg)'");
  CHECK(shell_map_word("psi", "a,b") == "'psi=a,b'");
  CHECK(shell_map_word("psi", "$HOME") == "'psi=$HOME'");
  CHECK(shell_map_word("psi", "pilot's yaw") == "'psi=pilot'\\''s yaw'");
  CHECK(shell_map_word("psi", "") == "'psi='");
}

TEST_CASE("column_hint: the exact text", "[names]") {
  CHECK(column_hint({"psi"}, split("Yaw,Pitch,Roll")) == "no column psi; the input has Yaw: --map psi=Yaw");
  CHECK(column_hint({"psi", "theta"}, split("Yaw,Pitch,Roll")) ==
        "no column psi, theta; the input has Yaw for psi, Pitch for theta: --map psi=Yaw --map theta=Pitch");
  CHECK(column_hint({"psi"}, split("heading,Yaw")) == "no column psi; the input has heading (or Yaw): --map psi=heading");
  CHECK(column_hint({"phi"}, {"t", "Phi (deg)"}) == "no column phi; the input has Phi (deg): --map 'phi=Phi (deg)'");
  CHECK(column_hint({"psi"}, split(nesc_sim02)) ==
        "no column psi; the input has eulerAngle_deg_Yaw: --map psi=eulerAngle_deg_Yaw");
  CHECK(column_hint({"p"}, split(nesc_sim02)) ==
        "no column p; the input has bodyAngularRateWrtEi_deg_s_Roll: --map p=bodyAngularRateWrtEi_deg_s_Roll");
  // nothing likely: no hint
  CHECK(column_hint({"psi"}, split("time,x,y")) == "");
  CHECK(column_hint({"psi"}, {}) == "");
  CHECK(column_hint({}, split("Yaw")) == "");
}
