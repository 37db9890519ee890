// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/symbolic.hpp"

#include <catch2/catch.hpp>
#include <map>
#include <random>

#include "aeroframe/error.hpp"
#include "matrices.hpp"

using namespace aeroframe;
using aeroframe::test::max_diff;
namespace sym = aeroframe::symbolic;

namespace {

std::vector<std::string> entries(const sym::Matrix& M, sym::Notation n = sym::Notation::short_form) {
  std::vector<std::string> v;
  for (const auto& e : M.m) v.push_back(to_string(e, M.angles, n));
  return v;
}

}  // namespace

TEST_CASE("T_b0, T_a0 and T_ba expand to the reference's written matrices, entry by entry") {
  // doc/conventions.md §3, T_b0 written out (with spaces between the factors)
  const std::vector<std::string> b0 = {"cθ cψ",           "cθ sψ",           "−sθ",
                                       "sφ sθ cψ − cφ sψ", "sφ sθ sψ + cφ cψ", "sφ cθ",
                                       "cφ sθ cψ + sφ sψ", "cφ sθ sψ − sφ cψ", "cφ cθ"};
  CHECK(entries(sym::transfer(Frame::body, Frame::earth)) == b0);
  const std::vector<std::string> a0 = {"cγ cχ",           "cγ sχ",           "−sγ",
                                       "sμ sγ cχ − cμ sχ", "sμ sγ sχ + cμ cχ", "sμ cγ",
                                       "cμ sγ cχ + sμ sχ", "cμ sγ sχ − sμ cχ", "cμ cγ"};
  CHECK(entries(sym::transfer(Frame::aero, Frame::earth)) == a0);
  const std::vector<std::string> ba = {"cα cβ", "−cα sβ", "−sα", "sβ", "cβ", "0", "sα cβ", "−sα sβ", "cα"};
  CHECK(entries(sym::transfer(Frame::body, Frame::aero)) == ba);
  CHECK(to_string(sym::transfer(Frame::body, Frame::aero).product, sym::Notation::short_form) == "Ty(α) Tz(−β)");
  CHECK(to_string(sym::transfer(Frame::body, Frame::earth).product, sym::Notation::ascii) == "Tx(phi) Ty(theta) Tz(psi)");
}

TEST_CASE("every sequence and every frame pair, evaluated, is the numeric matrix to 1e-15") {
  std::mt19937_64 gen(GENERATE(range(1, 21)));
  std::uniform_real_distribution<double> any(-180, 180), half(-90, 90);
  SECTION("sequences") {
    const std::string_view name = GENERATE(from_range(sequence_names.begin(), sequence_names.end()));
    const Sequence seq = Sequence::parse(name);
    const double a = any(gen), b = half(gen), c = any(gen);
    const sym::Matrix M = sym::sequence(seq, {"a1", "a2", "a3"});
    REQUIRE(M.angles == std::vector<std::string>{"a3", "a2", "a1"});  // leftmost matrix first
    INFO(name << " " << a << " " << b << " " << c);
    CHECK(max_diff(M.evaluate({c, b, a}), euler_matrix(seq, a, b, c)) <= 1e-15);
  }
  SECTION("frame pairs, each way round") {
    const int to = GENERATE(0, 1, 2, 3), from = GENERATE(0, 1, 2, 3), v = GENERATE(-1, 0, 1, 2, 3);
    if (to == from || v == to || v == from) return;
    std::optional<Frame> via;
    if (v >= 0) via = static_cast<Frame>(v);
    const sym::Matrix M = sym::transfer(static_cast<Frame>(to), static_cast<Frame>(from), via);
    std::map<std::string, double> value = {{"psi", any(gen)},   {"theta", half(gen)}, {"phi", any(gen)},
                                           {"chi", any(gen)},   {"gamma", half(gen)}, {"mu", any(gen)},
                                           {"alpha", any(gen)}, {"beta", half(gen)}};
    // the numeric transfer with exactly the angles of this way known
    FrameAngles k;
    std::vector<double> at;
    for (const auto& n : M.angles) at.push_back(value.at(n));
    auto has = [&](const char* n) { return std::find(M.angles.begin(), M.angles.end(), n) != M.angles.end(); };
    if (has("psi")) k.attitude = Attitude{value["psi"], value["theta"], value["phi"]};
    if (has("chi")) k.path = Path{value["chi"], value["gamma"], value["mu"]};
    if (has("alpha")) k.alpha = value["alpha"];
    if (has("beta")) k.beta = value["beta"];
    INFO(to << "/" << from << " via " << v);
    CHECK(max_diff(M.evaluate(at), transfer(static_cast<Frame>(to), static_cast<Frame>(from), k, 1e-9)) <= 1e-15);
  }
}

TEST_CASE("a/0 through b is T_ab T_b0 with five angles, via an end frame is an error") {
  const sym::Matrix M = sym::transfer(Frame::aero, Frame::earth, Frame::body);
  CHECK(M.angles == std::vector<std::string>{"beta", "alpha", "phi", "theta", "psi"});
  CHECK(to_string(M.product, sym::Notation::short_form) == "Tz(β) Ty(−α) Tx(φ) Ty(θ) Tz(ψ)");
  // the first row of T_ab is x_a in Rb, (cα cβ, sβ, sα cβ); times the last column of T_b0,
  // (−sθ, sφ cθ, cφ cθ): four factors first, then by factor (β, α, φ, θ; sin before cos)
  CHECK(to_string(M(0, 2), M.angles, sym::Notation::short_form) == "cβ sα cφ cθ + sβ sφ cθ − cβ cα sθ");
  CHECK_THROWS_WITH(sym::transfer(Frame::aero, Frame::earth, Frame::aero),
                    "via a: the way between two frames is through another one");
  try {
    (void)transfer_chain(Frame::aero, Frame::earth, Frame::earth);
    FAIL("no Error");
  } catch (const Error& e) {
    CHECK(e.parameter() == Error::Parameter::via);
  }
}

TEST_CASE("like terms are collected, zero entries are 0, signs are clean") {
  const sym::Matrix M = sym::expand({{Axis::z, "a"}, {Axis::z, "a"}});  // Tz(2a)
  // cos 2a = c² − s², sin 2a = 2 s c; among terms of one degree, sin before cos
  CHECK(entries(M) == std::vector<std::string>{"−s²a + c²a", "2 sa ca", "0", "−2 sa ca", "−s²a + c²a", "0", "0", "0",
                                               "1"});
  CHECK(entries(M, sym::Notation::ascii)[1] == "2*sin(a)*cos(a)");
  const sym::Matrix N = sym::expand({{Axis::x, "a"}, {Axis::x, "a", true}});  // Tx(a) Tx(-a) = I
  CHECK(to_string(N(1, 1), N.angles, sym::Notation::short_form) == "s²a + c²a");  // sin² + cos², not simplified
  CHECK(to_string(N(1, 2), N.angles, sym::Notation::short_form) == "0");           // s c - c s cancels
}

TEST_CASE("notations: short, full, ASCII and LaTeX of one entry, subscripts for numbered names") {
  const sym::Matrix M = sym::transfer(Frame::body, Frame::earth);
  CHECK(to_string(M(1, 0), M.angles, sym::Notation::full) == "sin φ sin θ cos ψ − cos φ sin ψ");
  CHECK(to_string(M(1, 0), M.angles, sym::Notation::ascii) == "sin(phi)*sin(theta)*cos(psi) - cos(phi)*sin(psi)");
  CHECK(to_string(M(1, 0), M.angles, sym::Notation::latex) == "\\sin\\phi \\sin\\theta \\cos\\psi - \\cos\\phi \\sin\\psi");
  CHECK(to_string(M(0, 2), M.angles, sym::Notation::latex) == "-\\sin\\theta");
  const sym::Matrix S = sym::sequence(Sequence::parse("zxz"), {"a1", "a2", "a3"});
  CHECK(to_string(S(2, 2), S.angles, sym::Notation::short_form) == "ca₂");
  CHECK(to_string(S(2, 2), S.angles, sym::Notation::latex) == "\\cos a_{2}");
  CHECK(sym::display_name("a12", sym::Notation::short_form) == "a₁₂");
  CHECK(sym::display_name("rho", sym::Notation::latex) == "\\rho");
  CHECK(sym::display_name("roll", sym::Notation::latex) == "\\mathrm{roll}");
}
