// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe fin: the fin in sideslip (alpha = 0), lateral lift Cy_a and
// drag Cx from the quadratic of doc/conventions.md, §6.
#include "aeroframe/forces.hpp"
#include "app.hpp"

#include <cmath>

namespace aeroframe::cli {

namespace {

struct Fin : Command {
  std::string per = "rad";
};

io::Planner planner(const Fin& fin_cmd) {
  const bool per_degree = fin_cmd.per == "deg";
  return [=](const io::Known& known) -> io::Spec {
    const std::vector<std::string> in = {"cy_beta", "cx0", "k", "beta"};
    if (!io::all_known(in, known)) io::throw_missing("fin", {in}, known);
    io::Spec s;
    const io::In cy_beta = s.input(io::plain("cy_beta")), cx0 = s.input(io::plain("cx0")), k = s.input(io::plain("k")),
                 beta = s.input(angle_in("beta"));
    io::Field other = io::plain("cy_a_other");
    other.optional = true;
    const io::Out cy_a = s.output(io::plain("cy_a")), cx = s.output(io::plain("cx")), cy = s.output(io::plain("cy")),
                  disc = s.output(io::plain("discriminant")), fx_b = s.output(io::plain("fx_b")),
                  fy_b = s.output(io::plain("fy_b")), cy_a_other = s.output(other);
    s.kernel = [=](io::RowRef r) {
      const FinResult f = fin(r[cy_beta], r[cx0], r[k], r[beta], per_degree, r.units().in);
      r[cy_a] = f.cy_a, r[cx] = f.cx, r[cy] = f.cy, r[disc] = f.discriminant;
      r[fx_b] = f.fx_b, r[fy_b] = f.fy_b;
      r[cy_a_other] = f.other_root ? *f.other_root : std::nan("");  // absent: the equation is linear, or
      if (f.other_root_overflows) r.note("cy_a_other: the other root exceeds the largest double; left empty");
    };
    s.units_inside = true;  // beta read in r.units().in; the outputs have no unit
    return s;
  };
}

}  // namespace

Command& add_fin(CLI::App& root, Globals&, Commands& all) {
  Fin& f = new_command<Fin>(root, all, "fin", "fin in sideslip (alpha = 0 only): lateral lift Cy_a and drag Cx",
      R"(Solves k sin(beta) Cy_a^2 - cos(beta) Cy_a + (Cy_beta beta + Cx0 sin(beta)) = 0 for the root that
goes to 0 with beta (the other goes to infinity); Cx = Cx0 + k Cy_a^2.  Outputs cy_a, cx, cy = Cy_beta beta,
the discriminant, the body components fx_b fy_b, and the other root (absent when linear).
The source model has alpha = 0 only.  A negative discriminant is an error for that row.
Example:
  aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -10:10:1)");
  if (f.bare) return f;
  add_value(f, "cy-beta", "lateral force slope dCy/dbeta (per radian; see --cy-beta-per)");
  add_value(f, "cx0", "drag at zero lateral lift");
  add_value(f, "k", "induced drag factor: Cx = Cx0 + k Cy_a^2");
  add_value(f, "beta", "sideslip [angle], |beta| <= 90");
  f.app->add_option("--cy-beta-per", f.per, "rad|deg: the unit Cy_beta is per (default rad)")
      ->transform(CLI::IsMember({"rad", "deg"}, CLI::ignore_case))
      ->group("Inputs");
  f.planner = [&f](const Globals&) { return planner(f); };
  return f;
}

}  // namespace aeroframe::cli
