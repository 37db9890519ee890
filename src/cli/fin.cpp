// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe fin: the fin in sideslip (alpha = 0), lateral lift Cy_a and
// drag Cx from the quadratic of the reference, §6.
#include "aeroframe/forces.hpp"
#include "app.hpp"

namespace aeroframe::cli {

namespace {

struct Fin {
  std::string per = "rad";

  io::Planner planner(const Globals&) const {
    const bool per_degree = per == "deg";
    return [=](const std::vector<std::string>& known) -> io::Spec {
      const std::vector<std::string> in = {"cy_beta", "cx0", "k", "beta"};
      if (!all_known(in, known)) throw io::MissingInputs("fin needs " + needs(in, known));
      io::Spec s;
      s.inputs = {io::plain("cy_beta"), io::plain("cx0"), io::plain("k"), angle_in("beta")};
      io::Field other = io::plain("cy_a_other");
      other.optional = true;
      s.outputs = {io::plain("cy_a"), io::plain("cx"),   io::plain("cy"),  io::plain("discriminant"),
                   io::plain("fx_b"), io::plain("fy_b"), other};
      s.kernel = [per_degree](const double* i, double* o) {
        const FinResult r = fin(i[0], i[1], i[2], i[3], per_degree);
        o[0] = r.cy_a, o[1] = r.cx, o[2] = r.cy, o[3] = r.discriminant;
        o[4] = r.fx_b, o[5] = r.fy_b;
        o[6] = r.other_root ? *r.other_root : std::nan("");  // absent: the equation is linear
      };
      return s;
    };
  }
};

}  // namespace

Command& add_fin(CLI::App& root, Globals&, std::vector<Command*>& all) {
  static Fin f;
  Command& c = new_command(root, all, "fin", "fin in sideslip (alpha = 0 only): lateral lift Cy_a and drag Cx");
  c.app->footer(
      "Solves k sin(beta) Cy_a^2 - cos(beta) Cy_a + (Cy_beta beta + Cx0 sin(beta)) = 0 for the root that\n"
      "goes to 0 with beta (the other goes to infinity); Cx = Cx0 + k Cy_a^2.  Outputs cy_a, cx, cy = Cy_beta beta,\n"
      "the discriminant, the body components fx_b fy_b, and the other root (absent when linear).\n"
      "The source model has alpha = 0 only.  A negative discriminant is an error for that row.\n"
      "Example:\n"
      "  aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -10:10:1");
  add_value(c, "cy-beta", "lateral force slope dCy/dbeta (per radian; see --cy-beta-per)");
  add_value(c, "cx0", "drag at zero lateral lift");
  add_value(c, "k", "induced drag factor: Cx = Cx0 + k Cy_a^2");
  add_value(c, "beta", "sideslip [angle], |beta| <= 90");
  c.app->add_option("--cy-beta-per", f.per, "rad|deg: the unit Cy_beta is per (default rad)")
      ->check(CLI::IsMember({"rad", "deg"}))
      ->group("Inputs");
  c.planner = [](const Globals& g) { return f.planner(g); };
  return c;
}

}  // namespace aeroframe::cli
