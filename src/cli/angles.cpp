// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe angles: conversions between the attitude, incidence and path
// angle sets, and from velocities; exact, small-angle, or both.
#include <fmt/format.h>

#include "aeroframe/conversions.hpp"
#include "aeroframe/frames.hpp"
#include "app.hpp"
#include "representations.hpp"

namespace aeroframe::cli {

namespace {

using Names = std::vector<std::string>;
const Names attitude_names = {"psi", "theta", "phi"};
const Names path_names = {"chi", "gamma", "mu"};
const Names incidence_names = {"alpha", "beta"};
const Names direction_names = {"chi", "gamma"};
const Names body_velocity = {"u", "v", "w"};
const Names ned_velocity = {"vn", "ve", "vd"};
const Names wind = {"wn", "we", "wd"};

std::vector<io::Field> angle_inputs(std::initializer_list<const Names*> sets) {
  std::vector<io::Field> f;
  for (const Names* s : sets)
    for (const auto& n : *s) f.push_back(angle_in(n));
  return f;
}

std::vector<io::Field> plain_fields(const Names& names) {
  std::vector<io::Field> f;
  for (const auto& n : names) f.push_back(io::plain(n));
  return f;
}

std::vector<io::Field> angle_outputs(const Names& names) {
  std::vector<io::Field> f;
  for (const auto& n : names) f.push_back(angle_out(n));
  return f;
}

// Checks that attitude, path and incidence close the frame loop (an
// over-determined row): transfer() throws with the size of the disagreement.
void check_loop(const Attitude& a, const Path& p, const Incidence& i, double tol) {
  FrameAngles k{a, p, i.alpha, i.beta};
  (void)transfer(Frame::aero, Frame::earth, k, tol);
}

// wind: none, or all three components
bool wind_given(const Names& known) {
  bool any = false;
  for (const auto& n : wind) any = any || io::has(known, n);
  if (any && !all_known(wind, known)) throw io::MissingInputs("the wind needs all of " + needs(wind, known));
  return any;
}

Vec3 ned(const double* in) { return {in[0], in[1], in[2]}; }

struct Angles {
  std::string to;
  bool approx = false, compare = false;

  io::Planner planner(const Globals& g) const {
    const Approximation mode = approximation(approx, compare);
    const double tol = g.tol;
    const std::string to_ = to;
    return [=](const Names& known) -> io::Spec {
      auto exact_only = [&](const char* what) {
        if (mode != Approximation::exact)
          throw io::UsageError(fmt::format("--approx and --compare: the reference has no small-angle form for {}", what));
      };
      if (to_ == "path") {
        if (all_known(attitude_names, known) && all_known(incidence_names, known)) {
          const bool over = all_known(path_names, known);
          auto inputs = over ? angle_inputs({&attitude_names, &incidence_names, &path_names})
                             : angle_inputs({&attitude_names, &incidence_names});
          Kernel exact = [=](const double* in, double* out) {
            const Attitude a{in[0], in[1], in[2]};
            const Incidence i{in[3], in[4]};
            if (over) check_loop(a, {in[5], in[6], in[7]}, i, tol);
            const Path p = path_from(a, i, tol);
            out[0] = p.chi, out[1] = p.gamma, out[2] = p.mu;
          };
          Kernel approx_k = [](const double* in, double* out) {
            const Path p = path_from_approx({in[0], in[1], in[2]}, {in[3], in[4]});
            out[0] = p.chi, out[1] = p.gamma, out[2] = p.mu;
          };
          // an over-determined row is checked, and carries the given path once
          return approximated(inputs, over ? std::vector<io::Field>{} : angle_outputs(path_names),
                              over ? Kernel([=](const double* in, double*) {
                                check_loop({in[0], in[1], in[2]}, {in[5], in[6], in[7]}, {in[3], in[4]}, tol);
                              })
                                   : exact,
                              approx_k, over ? Approximation::exact : mode);
        }
        if (all_known(ned_velocity, known)) {
          exact_only("velocities");
          const bool w = wind_given(known);
          io::Spec s;
          s.inputs = plain_fields(ned_velocity);
          if (w) for (auto& f : plain_fields(wind)) s.inputs.push_back(f);
          s.outputs = {io::plain("V"), angle_out("chi"), angle_out("gamma")};
          s.kernel = [w](const double* in, double* out) {
            const PathVelocity pv = path_from_velocity(ned(in), w ? ned(in + 3) : Vec3::Zero());
            out[0] = pv.V, out[1] = pv.chi, out[2] = pv.gamma;
          };
          return s;
        }
        throw io::MissingInputs("angles --to path needs " + needs({"psi", "theta", "phi", "alpha", "beta"}, known) +
                                "; or " + needs(ned_velocity, known) + " [--wn --we --wd]");
      }
      if (to_ == "attitude") {
        if (!all_known(path_names, known) || !all_known(incidence_names, known))
          throw io::MissingInputs("angles --to attitude needs " +
                                  needs({"chi", "gamma", "mu", "alpha", "beta"}, known));
        exact_only("--to attitude");
        const bool over = all_known(attitude_names, known);
        io::Spec s;
        s.inputs = over ? angle_inputs({&path_names, &incidence_names, &attitude_names})
                        : angle_inputs({&path_names, &incidence_names});
        if (!over) s.outputs = angle_outputs(attitude_names);  // else: checked, given once
        s.kernel = [=](const double* in, double* out) {
          const Path p{in[0], in[1], in[2]};
          const Incidence i{in[3], in[4]};
          if (over) return check_loop({in[5], in[6], in[7]}, p, i, tol);
          const Attitude a = attitude_from(p, i, tol);
          out[0] = a.psi, out[1] = a.theta, out[2] = a.phi;
        };
        return s;
      }
      if (to_ == "incidence") {
        if (all_known(attitude_names, known) && all_known(direction_names, known)) {
          const bool over = io::has(known, "mu");
          auto inputs = angle_inputs({&attitude_names, &direction_names});
          if (over) inputs.push_back(angle_in("mu"));
          // with mu given the row is over-determined: mu is checked, not computed again
          Kernel exact = [=](const double* in, double* out) {
            const Attitude a{in[0], in[1], in[2]};
            const IncidenceBank r = incidence_from(a, in[3], in[4], tol);
            if (over) check_loop(a, {in[3], in[4], in[5]}, r.incidence, tol);
            out[0] = r.incidence.alpha, out[1] = r.incidence.beta;
            if (!over) out[2] = r.mu;
          };
          Kernel approx_k = [over](const double* in, double* out) {
            const IncidenceBank r = incidence_from_approx({in[0], in[1], in[2]}, in[3], in[4]);
            out[0] = r.incidence.alpha, out[1] = r.incidence.beta;
            if (!over) out[2] = r.mu;
          };
          return approximated(inputs, angle_outputs(over ? Names{"alpha", "beta"} : Names{"alpha", "beta", "mu"}),
                              exact, approx_k, mode);
        }
        if (all_known(body_velocity, known)) {
          exact_only("velocities");
          io::Spec s;
          s.inputs = plain_fields(body_velocity);
          s.outputs = {io::plain("V"), angle_out("alpha"), angle_out("beta")};
          s.kernel = [](const double* in, double* out) {
            const AirData d = air_data(ned(in));
            out[0] = d.V, out[1] = d.incidence.alpha, out[2] = d.incidence.beta;
          };
          return s;
        }
        throw io::MissingInputs("angles --to incidence needs " + needs({"psi", "theta", "phi", "chi", "gamma"}, known) +
                                "; or " + needs(body_velocity, known));
      }
      // all
      if (!all_known(attitude_names, known) || !all_known(ned_velocity, known))
        throw io::MissingInputs("angles --to all needs " + needs({"psi", "theta", "phi", "vn", "ve", "vd"}, known) +
                                " [--wn --we --wd]");
      exact_only("--to all");
      const bool w = wind_given(known);
      io::Spec s;
      s.inputs = angle_inputs({&attitude_names});
      for (auto& f : plain_fields(ned_velocity)) s.inputs.push_back(f);
      if (w) for (auto& f : plain_fields(wind)) s.inputs.push_back(f);
      s.outputs = {io::plain("V"), angle_out("alpha"), angle_out("beta"), angle_out("chi"), angle_out("gamma"),
                   angle_out("mu")};
      s.kernel = [=](const double* in, double* out) {
        const Attitude a{in[0], in[1], in[2]};
        const PathVelocity pv = path_from_velocity(ned(in + 3), w ? ned(in + 6) : Vec3::Zero());
        const IncidenceBank r = incidence_from(a, pv.chi, pv.gamma, tol);
        out[0] = pv.V, out[1] = r.incidence.alpha, out[2] = r.incidence.beta;
        out[3] = pv.chi, out[4] = pv.gamma, out[5] = r.mu;
      };
      return s;
    };
  }
};

}  // namespace

Command& add_angles(CLI::App& root, Globals&, std::vector<Command*>& all) {
  static Angles a;
  Command& c = new_command(root, all, "angles", "convert between angle sets: attitude, incidence, path, velocities");
  CLI::App* app = c.app;
  app->footer(
      "--to path:      --psi --theta --phi --alpha --beta -> chi gamma mu;  --vn --ve --vd [wind] -> V chi gamma\n"
      "--to attitude:  --chi --gamma --mu --alpha --beta -> psi theta phi\n"
      "--to incidence: --psi --theta --phi --chi --gamma -> alpha beta mu;  --u --v --w -> V alpha beta\n"
      "--to all:       --psi --theta --phi --vn --ve --vd [--wn --we --wd] -> V alpha beta chi gamma mu\n"
      "Example:\n"
      "  aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --compare");
  app->add_option("--to", a.to, "path|attitude|incidence|all: what is wanted")
      ->required()
      ->check(CLI::IsMember({"path", "attitude", "incidence", "all"}))
      ->group("Inputs");
  for (const char* n : {"psi", "theta", "phi"}) add_value(c, n, std::string("attitude angle ") + n + " [angle]");
  add_rotation_options(c, "the attitude T_b0");
  for (const char* n : {"chi", "gamma", "mu"}) add_value(c, n, std::string("path angle ") + n + " [angle]");
  add_value(c, "alpha", "angle of attack [angle]");
  add_value(c, "beta", "sideslip, > 0 with wind from the right [angle]");
  for (const char* n : {"u", "v", "w"}) add_value(c, n, std::string("air velocity along ") + n + " body axis (any unit)");
  add_value(c, "vn", "ground velocity north (any unit)");
  add_value(c, "ve", "ground velocity east");
  add_value(c, "vd", "ground velocity down");
  add_value(c, "wn", "wind velocity north (air moves with it; air velocity = ground - wind)");
  add_value(c, "we", "wind velocity east");
  add_value(c, "wd", "wind velocity down");
  app->add_flag("--approx", a.approx, "the slides' small-angle formulas instead of the exact ones")->group("Output");
  app->add_flag("--compare", a.compare, "exact, approximate and their difference (NAME, NAME_approx, NAME_diff)")
      ->group("Output");
  c.planner = [](const Globals& g) { return with_attitude_forms(a.planner(g), g); };
  return c;
}

}  // namespace aeroframe::cli
