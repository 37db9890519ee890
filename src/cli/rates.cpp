// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe rates: Euler rates <-> body rates, path rates <-> aerodynamic
// rates, and aerodynamic rates from body rates (exact and small-angle).
#include <fmt/format.h>

#include "aeroframe/frames.hpp"
#include "aeroframe/quaternion_rates.hpp"
#include "aeroframe/rates.hpp"
#include "app.hpp"
#include "representations.hpp"
#include "slots.hpp"

namespace aeroframe::cli {

namespace {

struct Rates : Command {
  std::string to;
  bool approx = false, compare = false;
};

// Three rates in, or out, by name.
struct RatesIn {
  io::In a, b, c;
  RatesIn(io::Spec& s, const Names& n) : a(s.input(io::rate(n[0]))), b(s.input(io::rate(n[1]))), c(s.input(io::rate(n[2]))) {}
};
struct RatesOut {
  io::Out a, b, c;
  RatesOut(io::Spec& s, const Names& n)
      : a(s.output(io::rate(n[0]))), b(s.output(io::rate(n[1]))), c(s.output(io::rate(n[2]))) {}
  void operator()(io::RowRef r, double x, double y, double z) const { r[a] = x, r[b] = y, r[c] = z; }
};

// The Euler-rate relations, for the attitude (phi theta; p q r) or the path
// set (mu gamma; pa qa ra): from the two angles and the three rates in.
// An attitude given as a rotation (RowRef::T_b0) is taken as it is, unrounded.
io::Spec euler_to_body(const Names& angles, const Names& in, const Names& out, const EulerNames& names, double tol,
                       GimbalPolicy policy) {
  io::Spec s;
  const io::In roll = s.input(angle_in(angles[0])), pitch = s.input(angle_in(angles[1]));
  const RatesIn e(s, in);
  const RatesOut o(s, out);
  s.kernel = [=](io::RowRef r) {
    const EulerRates rates{r[e.a], r[e.b], r[e.c]};
    const BodyRates b = r.T_b0() ? body_rates(*r.T_b0(), rates, tol, policy, r.units())
                                 : body_rates(r[roll], r[pitch], rates, names, r.units());
    o(r, b.p, b.q, b.r);
  };
  s.units_inside = true;
  return s;
}

io::Spec body_to_euler(const Names& angles, const Names& in, const Names& out, const EulerNames& names, double tol) {
  io::Spec s;
  const io::In roll = s.input(angle_in(angles[0])), pitch = s.input(angle_in(angles[1]));
  const RatesIn b(s, in);
  const RatesOut o(s, out);
  s.kernel = [=](io::RowRef r) {
    const BodyRates body{r[b.a], r[b.b], r[b.c]};
    const EulerRates e = r.T_b0() ? euler_rates(*r.T_b0(), body, tol, r.units())
                                  : euler_rates(r[roll], r[pitch], body, tol, names, r.units());
    o(r, e.phidot, e.thetadot, e.psidot);
  };
  s.units_inside = true;
  return s;
}

const Names quat_names = {"q0", "q1", "q2", "q3"}, quatdot_names = {"q0dot", "q1dot", "q2dot", "q3dot"};

// The attitude of a row: --quat as given (its sign kept: q and qdot go
// together; any non-zero size with --normalize, as the direction q / |q|),
// or psi theta phi, whose quaternion the library takes canonical (q0 >= 0).
struct AttitudeQuat {
  std::vector<io::In> in;
  bool given = false;
  QuaternionSize size = QuaternionSize::unit;
  AttitudeQuat(io::Spec& s, const io::Known& known, bool normalize)
      : size(normalize ? QuaternionSize::any : QuaternionSize::unit) {
    given = io::all_known(quat_names, known);
    for (const auto& n : given ? quat_names : Names{"psi", "theta", "phi"})
      in.push_back(s.input(given ? io::plain(n) : angle_in(n)));
  }
  Attitude angles(io::RowRef r) const { return {r[in[0]], r[in[1]], r[in[2]]}; }
  Quaternion quaternion(io::RowRef r) const { return {r[in[0]], r[in[1]], r[in[2]], r[in[3]]}; }
};

io::Spec quaternion_to_rates(const io::Known& known, double tol, bool normalize) {
  io::Spec s;
  const AttitudeQuat att(s, known, normalize);
  const RatesIn w(s, {"p", "q", "r"});
  std::vector<io::Out> out;
  for (const auto& n : quatdot_names) out.push_back(s.output(io::plain(n)));
  s.kernel = [=](io::RowRef r) {
    const BodyRates body{r[w.a], r[w.b], r[w.c]};
    const QuaternionRates d = att.given  ? quaternion_rates(att.quaternion(r), body, tol, att.size, r.units())
                              : r.T_b0() ? quaternion_rates(*r.T_b0(), body, r.units())
                                         : quaternion_rates(att.angles(r), body, r.units());
    r[out[0]] = d.q0dot, r[out[1]] = d.q1dot, r[out[2]] = d.q2dot, r[out[3]] = d.q3dot;
  };
  s.units_inside = true;
  return s;
}

io::Spec rates_from_quaternion(const io::Known& known, double tol, bool normalize) {
  io::Spec s;
  const AttitudeQuat att(s, known, normalize);
  std::vector<io::In> d;
  for (const auto& n : quatdot_names) d.push_back(s.input(io::plain(n)));
  const RatesOut o(s, {"p", "q", "r"});
  s.kernel = [=](io::RowRef r) {
    const QuaternionRates qdot{r[d[0]], r[d[1]], r[d[2]], r[d[3]]};
    const BodyRates b = body_rates(att.quaternion(r), qdot, tol, att.size, r.units());
    o(r, b.p, b.q, b.r);
  };
  s.units_inside = true;
  return s;
}

io::Planner planner(const Rates& rt, const Globals& g) {
  const Approximation mode = approximation(rt.approx, rt.compare);
  const double tol = g.tol;
  const bool normalize = g.normalize;
  const GimbalPolicy policy = gimbal_policy(g);
  const std::string to = rt.to;
  return [=](const io::Known& known) -> io::Spec {
    auto exact_only = [&] {
      if (mode != Approximation::exact)
        throw io::UsageError("--approx and --compare: the reference's small-angle forms are for --to aero from "
                             "body rates");
    };
    auto require = [&](const char* what, const Names& in) {
      if (!io::all_known(in, known)) io::throw_missing(what, {in}, known);
    };
    // quaternion kinematics: q is --quat (or psi theta phi, never both), the
    // body rates come from p q r or from qdot, never both
    auto once = [&](const char* subject, const Names& a, const char* as_a, const Names& b, const char* as_b) {
      bool any_b = false;
      for (const auto& n : b) any_b = any_b || io::has(known, n);
      if (io::all_known(a, known) && any_b)
        throw io::UsageError(fmt::format("the {} is given twice: as {} and as {}", subject, as_a, as_b));
    };
    if (to == "quatdot") {
      once("attitude", quat_names, "a quaternion", {"psi", "theta", "phi"}, "psi theta phi");
      exact_only();
      const Names angles = {"psi", "theta", "phi"}, body = {"p", "q", "r"};
      if (!(io::all_known(quat_names, known) || io::all_known(angles, known)) || !io::all_known(body, known)) {
        Names missing;
        for (const auto& n : io::all_known(quat_names, known) ? body : Names{"psi", "theta", "phi", "p", "q", "r"})
          if (!io::has(known, n)) missing.push_back(n);
        throw io::MissingInputs("rates --to quatdot needs the attitude (--psi --theta --phi, or --quat, --dcm, "
                                "--axis-angle, --rotvec) and --p --q --r (missing " + fmt::format("{}", fmt::join(missing, ", ")) + ")",
                                {angles, body});
      }
      return quaternion_to_rates(known, tol, normalize);
    }
    if (to == "body" && io::all_known(quatdot_names, known)) {
      once("attitude", quat_names, "a quaternion", {"psi", "theta", "phi"}, "psi theta phi");
      once("rate of the attitude", quatdot_names, "qdot", {"phidot", "thetadot", "psidot"}, "Euler rates");
      exact_only();
      if (!io::all_known(quat_names, known))  // q and qdot go together, sign and all: only --quat
        throw io::MissingInputs("rates --to body from --q0dot ... --q3dot needs the attitude as --quat q0,q1,q2,q3 "
                                "(the quaternion whose derivative they are)",
                                {quat_names});
      return rates_from_quaternion(known, tol, normalize);
    }
    if (to == "body") {
      require("rates --to body", {"phi", "theta", "phidot", "thetadot", "psidot"});
      exact_only();
      return euler_to_body({"phi", "theta"}, {"phidot", "thetadot", "psidot"}, {"p", "q", "r"}, attitude_euler_names,
                           tol, policy);
    }
    if (to == "euler") {
      require("rates --to euler", {"phi", "theta", "p", "q", "r"});
      exact_only();
      return body_to_euler({"phi", "theta"}, {"p", "q", "r"}, {"phidot", "thetadot", "psidot"}, attitude_euler_names, tol);
    }
    if (to == "path") {
      require("rates --to path", {"mu", "gamma", "pa", "qa", "ra"});
      exact_only();
      return body_to_euler({"mu", "gamma"}, {"pa", "qa", "ra"}, {"mudot", "gammadot", "chidot"}, path_euler_names, tol);
    }
    // aero: from body rates and incidence rates, or from the path rates
    const Names from_body = {"alpha", "beta", "alphadot", "betadot", "p", "q", "r"};
    const Names from_path = {"mu", "gamma", "mudot", "gammadot", "chidot"};
    if (io::all_known(from_path, known) && !io::all_known(from_body, known)) {
      exact_only();
      return euler_to_body({"mu", "gamma"}, {"mudot", "gammadot", "chidot"}, {"pa", "qa", "ra"}, path_euler_names, tol,
                           policy);
    }
    if (!io::all_known(from_body, known)) io::throw_missing("rates --to aero", {from_body, from_path}, known);
    io::Spec s;
    const IncidenceIn inc(s);
    const io::In alphadot = s.input(io::rate("alphadot")), betadot = s.input(io::rate("betadot"));
    const RatesIn body(s, {"p", "q", "r"});
    const RatesOut o(s, {"pa", "qa", "ra"});
    auto kernel = [=](auto rates) {
      return [=](io::RowRef r) {
        const BodyRates a =
            rates(r[inc.alpha], r[inc.beta], r[alphadot], r[betadot], {r[body.a], r[body.b], r[body.c]}, r.units());
        o(r, a.p, a.q, a.r);
      };
    };
    s.units_inside = true;
    return approximated(s, kernel(aero_rates), kernel(aero_rates_approx), mode);
  };
}

}  // namespace

Command& add_rates(CLI::App& root, Globals&, Commands& all) {
  Rates& r = new_command<Rates>(root, all, "rates", "angular rates: Euler <-> body, path <-> aerodynamic, body -> aerodynamic",
      R"(--to body:  --phi --theta --phidot --thetadot --psidot -> p q r
--to euler: --phi --theta --p --q --r -> phidot thetadot psidot (singular at cos theta = 0)
--to aero:  --alpha --beta --alphadot --betadot --p --q --r -> pa qa ra (--approx, --compare)
            --mu --gamma --mudot --gammadot --chidot -> pa qa ra
--to path:  --mu --gamma --pa --qa --ra -> mudot gammadot chidot (singular at cos gamma = 0)
--to quatdot: the attitude (--psi --theta --phi, or --quat, --dcm ...) --p --q --r -> q0dot q1dot q2dot q3dot
            (qdot = 1/2 q (x) (0, omega), per second; --quat keeps its sign, the others give q0 >= 0)
--to body:  --quat --q0dot --q1dot --q2dot --q3dot -> p q r
Rates are in the angle unit per second (deg/s, or rad/s with --units rad).
Example:
  aeroframe rates --to body --phi 30 --theta 10 --phidot 1 --thetadot 2 --psidot 3)");
  if (r.bare) return r;
  CLI::App* app = r.app;
  app->add_option("--to", r.to, "body|euler|aero|path|quatdot: what is wanted")
      ->required()
      ->transform(CLI::IsMember({"body", "euler", "aero", "path", "quatdot"}, CLI::ignore_case))
      ->group("Inputs");
  add_value(r, "psi", "yaw angle (--to quatdot) [angle]");
  add_value(r, "phi", "roll angle [angle]");
  add_value(r, "theta", "pitch angle [angle]");
  add_rotation_options(r, "the attitude T_b0");
  add_value(r, "mu", "bank angle about the air velocity [angle]");
  add_value(r, "gamma", "flight-path angle [angle]");
  add_value(r, "alpha", "angle of attack [angle]");
  add_value(r, "beta", "sideslip [angle]");
  for (const char* n : {"phidot", "thetadot", "psidot", "mudot", "gammadot", "chidot", "alphadot", "betadot"})
    add_value(r, n, std::string("rate of ") + std::string(n).substr(0, std::string(n).size() - 3) + " [angle/s]");
  for (const char* n : {"p", "q", "r"}) add_value(r, n, std::string("body rate ") + n + " [angle/s]");
  for (const char* n : {"pa", "qa", "ra"}) add_value(r, n, std::string("aerodynamic rate ") + n + " [angle/s]");
  for (const char* n : {"q0dot", "q1dot", "q2dot", "q3dot"})
    add_value(r, n, std::string("rate of the attitude quaternion's ") + std::string(n).substr(0, 2) + " [1/s]");
  app->add_flag("--approx", r.approx, "small-angle forms: pa ~ p + r alpha, qa ~ q - alphadot, ra ~ r - p alpha + betadot")
      ->group("Output");
  app->add_flag("--compare", r.compare, "exact, approximate and their difference")->group("Output");
  // quaternion kinematics take --quat as it is (its sign goes with qdot's);
  // every other way reads any attitude form as psi theta phi
  r.planner = [&r](const Globals& g) {
    const io::Planner inner = planner(r, g), forms = with_attitude_forms(inner, g);
    return io::Planner([&r, inner, forms](const io::Known& known) {
      const bool kinematics = r.to == "quatdot" || (r.to == "body" && io::all_known(quatdot_names, known));
      return kinematics && io::all_known(quat_names, known) ? inner(known) : forms(known);
    });
  };
  return r;
}

}  // namespace aeroframe::cli
