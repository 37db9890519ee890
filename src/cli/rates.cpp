// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe rates: Euler rates <-> body rates, path rates <-> aerodynamic
// rates, and aerodynamic rates from body rates (exact and small-angle).
#include <fmt/format.h>

#include "aeroframe/rates.hpp"
#include "app.hpp"
#include "representations.hpp"

namespace aeroframe::cli {

namespace {

using Names = std::vector<std::string>;

std::vector<io::Field> fields(const Names& angles, const Names& rates) {
  std::vector<io::Field> f;
  for (const auto& n : angles) f.push_back(angle_in(n));
  for (const auto& n : rates) f.push_back(io::rate(n));
  return f;
}

std::vector<io::Field> rate_fields(const Names& rates) { return fields({}, rates); }

struct Rates {
  std::string to;
  bool approx = false, compare = false;

  io::Planner planner(const Globals& g) const {
    const Approximation mode = approximation(approx, compare);
    const double tol = g.tol;
    const std::string to_ = to;
    return [=](const Names& known) -> io::Spec {
      auto exact_only = [&] {
        if (mode != Approximation::exact)
          throw io::UsageError("--approx and --compare: the reference's small-angle forms are for --to aero from "
                               "body rates");
      };
      auto spec = [](std::vector<io::Field> in, std::vector<io::Field> out, Kernel k) {
        io::Spec s;
        s.inputs = std::move(in);
        s.outputs = std::move(out);
        s.kernel = std::move(k);
        return s;
      };
      if (to_ == "body") {
        const Names in = {"phi", "theta", "phidot", "thetadot", "psidot"};
        if (!all_known(in, known)) throw io::MissingInputs("rates --to body needs " + needs(in, known));
        exact_only();
        return spec(fields({"phi", "theta"}, {"phidot", "thetadot", "psidot"}), rate_fields({"p", "q", "r"}),
                    [](const double* i, double* o) {
                      const BodyRates b = body_rates(i[0], i[1], {i[2], i[3], i[4]});
                      o[0] = b.p, o[1] = b.q, o[2] = b.r;
                    });
      }
      if (to_ == "euler") {
        const Names in = {"phi", "theta", "p", "q", "r"};
        if (!all_known(in, known)) throw io::MissingInputs("rates --to euler needs " + needs(in, known));
        exact_only();
        return spec(fields({"phi", "theta"}, {"p", "q", "r"}), rate_fields({"phidot", "thetadot", "psidot"}),
                    [tol](const double* i, double* o) {
                      const EulerRates e = euler_rates(i[0], i[1], {i[2], i[3], i[4]}, tol, "theta");
                      o[0] = e.phidot, o[1] = e.thetadot, o[2] = e.psidot;
                    });
      }
      if (to_ == "path") {
        const Names in = {"mu", "gamma", "pa", "qa", "ra"};
        if (!all_known(in, known)) throw io::MissingInputs("rates --to path needs " + needs(in, known));
        exact_only();
        return spec(fields({"mu", "gamma"}, {"pa", "qa", "ra"}), rate_fields({"mudot", "gammadot", "chidot"}),
                    [tol](const double* i, double* o) {
                      const EulerRates e = euler_rates(i[0], i[1], {i[2], i[3], i[4]}, tol, "gamma");
                      o[0] = e.phidot, o[1] = e.thetadot, o[2] = e.psidot;
                    });
      }
      // aero: from body rates and incidence rates, or from the path rates
      const Names from_body = {"alpha", "beta", "alphadot", "betadot", "p", "q", "r"};
      const Names from_path = {"mu", "gamma", "mudot", "gammadot", "chidot"};
      if (all_known(from_path, known) && !all_known(from_body, known)) {
        exact_only();
        return spec(fields({"mu", "gamma"}, {"mudot", "gammadot", "chidot"}), rate_fields({"pa", "qa", "ra"}),
                    [](const double* i, double* o) {
                      const BodyRates b = body_rates(i[0], i[1], {i[2], i[3], i[4]});
                      o[0] = b.p, o[1] = b.q, o[2] = b.r;
                    });
      }
      if (!all_known(from_body, known))
        throw io::MissingInputs("rates --to aero needs " + needs(from_body, known) + "; or " + needs(from_path, known));
      Kernel exact = [](const double* i, double* o) {
        const BodyRates a = aero_rates(i[0], i[1], i[2], i[3], {i[4], i[5], i[6]});
        o[0] = a.p, o[1] = a.q, o[2] = a.r;
      };
      Kernel approx_k = [](const double* i, double* o) {
        const BodyRates a = aero_rates_approx(i[0], i[1], i[2], i[3], {i[4], i[5], i[6]});
        o[0] = a.p, o[1] = a.q, o[2] = a.r;
      };
      return approximated(fields({"alpha", "beta"}, {"alphadot", "betadot", "p", "q", "r"}),
                          rate_fields({"pa", "qa", "ra"}), exact, approx_k, mode);
    };
  }
};

}  // namespace

Command& add_rates(CLI::App& root, Globals&, std::vector<Command*>& all) {
  static Rates r;
  Command& c = new_command(root, all, "rates", "angular rates: Euler <-> body, path <-> aerodynamic, body -> aerodynamic");
  CLI::App* app = c.app;
  app->footer(
      "--to body:  --phi --theta --phidot --thetadot --psidot -> p q r\n"
      "--to euler: --phi --theta --p --q --r -> phidot thetadot psidot (singular at cos theta = 0)\n"
      "--to aero:  --alpha --beta --alphadot --betadot --p --q --r -> pa qa ra (--approx, --compare)\n"
      "            --mu --gamma --mudot --gammadot --chidot -> pa qa ra\n"
      "--to path:  --mu --gamma --pa --qa --ra -> mudot gammadot chidot (singular at cos gamma = 0)\n"
      "Rates are in the angle unit per second (deg/s, or rad/s with --units rad).\n"
      "Example:\n"
      "  aeroframe rates --to body --phi 30 --theta 10 --phidot 1 --thetadot 2 --psidot 3");
  app->add_option("--to", r.to, "body|euler|aero|path: what is wanted")
      ->required()
      ->check(CLI::IsMember({"body", "euler", "aero", "path"}))
      ->group("Inputs");
  add_value(c, "phi", "roll angle [angle]");
  add_value(c, "theta", "pitch angle [angle]");
  add_rotation_options(c, "the attitude T_b0");
  add_value(c, "mu", "bank angle about the air velocity [angle]");
  add_value(c, "gamma", "flight-path angle [angle]");
  add_value(c, "alpha", "angle of attack [angle]");
  add_value(c, "beta", "sideslip [angle]");
  for (const char* n : {"phidot", "thetadot", "psidot", "mudot", "gammadot", "chidot", "alphadot", "betadot"})
    add_value(c, n, std::string("rate of ") + std::string(n).substr(0, std::string(n).size() - 3) + " [angle/s]");
  for (const char* n : {"p", "q", "r"}) add_value(c, n, std::string("body rate ") + n + " [angle/s]");
  for (const char* n : {"pa", "qa", "ra"}) add_value(c, n, std::string("aerodynamic rate ") + n + " [angle/s]");
  app->add_flag("--approx", r.approx, "small-angle forms: pa ~ p + r alpha, qa ~ q - alphadot, ra ~ r - p alpha + betadot")
      ->group("Output");
  app->add_flag("--compare", r.compare, "exact, approximate and their difference")->group("Output");
  c.planner = [](const Globals& g) { return with_attitude_forms(r.planner(g), g); };
  return c;
}

}  // namespace aeroframe::cli
