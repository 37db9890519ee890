// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe angles: conversions between the attitude, incidence and path
// angle sets, and from velocities; exact, small-angle, or both.
#include <fmt/format.h>

#include <optional>
#include <span>
#include <vector>

#include "aeroframe/conversions.hpp"
#include "aeroframe/frames.hpp"
#include "app.hpp"
#include "representations.hpp"
#include "slots.hpp"

namespace aeroframe::cli {

namespace {

struct Angles : Command {
  std::string to;
  bool approx = false, compare = false;
};

io::Spec to_path(const io::Known& known, Approximation mode, double tol) {
  if (io::all_known(attitude_names, known) && io::all_known(incidence_names, known)) {
    io::Spec s;
    const AttitudeIn att(s);
    const IncidenceIn inc(s);
    if (io::all_known(path_names, known)) {  // over-determined: checked, and the given path carried once
      const PathIn path(s);
      s.kernel = [=](io::RowRef r) {
        att.visit(r, [&](const auto& a) { check_loop(a, path(r), inc(r), tol, r.units().in); });
      };
      s.units_inside = true;
      return s;
    }
    const PathOut out(s);
    io::Spec spec = approximated(
        s, [=](io::RowRef r) { out(r, att.visit(r, [&](const auto& a) { return path_from(a, inc(r), tol, r.units()); })); },
        [=](io::RowRef r) { out(r, path_from_approx(att(r), inc(r), r.units())); }, mode);
    spec.units_inside = true;
    if (mode == Approximation::exact) {
      // the library's batch form: the same doubles, four rows a time
      spec.batch = [=](std::span<const io::RowRef> rows, std::span<std::optional<Error>> errors) {
        thread_local std::vector<Attitude> a;
        thread_local std::vector<Incidence> b;
        thread_local std::vector<Path> p;
        a.clear();
        b.clear();
        for (const io::RowRef& r : rows) {
          a.push_back(att(r));
          b.push_back(inc(r));
        }
        p.resize(rows.size());
        path_from(a, b, p, errors, tol, rows.empty() ? Units{} : rows[0].units());
        for (std::size_t i = 0; i < rows.size(); ++i)
          if (!errors[i]) out(rows[i], p[i]);
      };
    }
    return spec;
  }
  if (io::all_known(ned_velocity, known)) {
    if (mode != Approximation::exact)
      throw io::UsageError("--approx and --compare: the reference has no small-angle form for velocities");
    io::Spec s;
    const VectorIn ground(s, ned_velocity);
    const bool w = wind_given(known);
    const VectorIn air_wind(s, wind, &known);
    const io::Out V = s.output(io::plain("V")), chi = s.output(angle_out("chi")), gamma = s.output(angle_out("gamma"));
    s.kernel = [=](io::RowRef r) {
      const PathVelocity pv = path_from_velocity(ground(r), w ? air_wind(r) : Vec3::Zero(), r.units());
      r[V] = pv.V, r[chi] = pv.chi, r[gamma] = pv.gamma;
    };
    s.units_inside = true;
    return s;
  }
  io::throw_missing("angles --to path", {{"psi", "theta", "phi", "alpha", "beta"}, ned_velocity}, known,
                    " [--wn --we --wd]");
}

io::Spec to_attitude(const io::Known& known, Approximation mode, double tol) {
  if (!io::all_known(path_names, known) || !io::all_known(incidence_names, known))
    io::throw_missing("angles --to attitude", {{"chi", "gamma", "mu", "alpha", "beta"}}, known);
  if (mode != Approximation::exact)
    throw io::UsageError("--approx and --compare: the reference has no small-angle form for --to attitude");
  io::Spec s;
  const PathIn path(s);
  const IncidenceIn inc(s);
  if (io::all_known(attitude_names, known)) {  // over-determined: checked, given once
    const AttitudeIn att(s);
    s.kernel = [=](io::RowRef r) {
      att.visit(r, [&](const auto& a) { check_loop(a, path(r), inc(r), tol, r.units().in); });
    };
    s.units_inside = true;
    return s;
  }
  const AttitudeOut out(s);
  s.kernel = [=](io::RowRef r) { out(r, attitude_from(path(r), inc(r), tol, r.units())); };
  s.units_inside = true;
  return s;
}

io::Spec to_incidence(const io::Known& known, Approximation mode, double tol) {
  if (io::all_known(attitude_names, known) && io::all_known(direction_names, known)) {
    io::Spec s;
    const AttitudeIn att(s);
    const io::In chi = s.input(angle_in("chi")), gamma = s.input(angle_in("gamma"));
    // with mu given the row is over-determined: mu is checked, not computed again
    const std::optional<io::In> mu = io::has(known, "mu") ? std::optional(s.input(angle_in("mu"))) : std::nullopt;
    const io::Out alpha = s.output(angle_out("alpha")), beta = s.output(angle_out("beta"));
    const std::optional<io::Out> mu_out = mu ? std::nullopt : std::optional(s.output(angle_out("mu")));
    auto write = [=](io::RowRef r, const IncidenceBank& ib) {
      r[alpha] = ib.incidence.alpha, r[beta] = ib.incidence.beta;
      if (mu_out) r[*mu_out] = ib.mu;
    };
    s.units_inside = true;
    return approximated(
        s,
        [=](io::RowRef r) {
          const Units& u = r.units();
          att.visit(r, [&](const auto& a) {
            const IncidenceBank ib = incidence_from(a, r[chi], r[gamma], tol, u);
            if (mu) {  // the loop checked with the incidence in the unit of the given angles
              const Units same{u.in, u.in, false};
              const bool differ = u.out != u.in || u.heading360;
              check_loop(a, {r[chi], r[gamma], r[*mu]},
                         differ ? incidence_from(a, r[chi], r[gamma], tol, same).incidence : ib.incidence, tol, u.in);
            }
            write(r, ib);
          });
        },
        [=](io::RowRef r) { write(r, incidence_from_approx(att(r), r[chi], r[gamma], r.units())); }, mode);
  }
  if (io::all_known(body_velocity, known)) {
    if (mode != Approximation::exact)
      throw io::UsageError("--approx and --compare: the reference has no small-angle form for velocities");
    io::Spec s;
    const VectorIn uvw(s, body_velocity);
    const io::Out V = s.output(io::plain("V")), alpha = s.output(angle_out("alpha")), beta = s.output(angle_out("beta"));
    s.kernel = [=](io::RowRef r) {
      const AirData d = air_data(uvw(r), r.units());
      r[V] = d.V, r[alpha] = d.incidence.alpha, r[beta] = d.incidence.beta;
    };
    s.units_inside = true;
    return s;
  }
  io::throw_missing("angles --to incidence", {{"psi", "theta", "phi", "chi", "gamma"}, body_velocity}, known);
}

io::Spec to_all(const io::Known& known, Approximation mode, double tol) {
  if (!io::all_known(attitude_names, known) || !io::all_known(ned_velocity, known))
    io::throw_missing("angles --to all", {{"psi", "theta", "phi", "vn", "ve", "vd"}}, known, " [--wn --we --wd]");
  if (mode != Approximation::exact)
    throw io::UsageError("--approx and --compare: the reference has no small-angle form for --to all");
  io::Spec s;
  const AttitudeIn att(s);
  const VectorIn ground(s, ned_velocity);
  const bool w = wind_given(known);
  const VectorIn air_wind(s, wind, &known);
  const io::Out V = s.output(io::plain("V")), alpha = s.output(angle_out("alpha")), beta = s.output(angle_out("beta"));
  const PathOut path(s);
  s.kernel = [=](io::RowRef r) {
    const AirState a = att.visit(r, [&](const auto& T_b0) {
      return all_from_ground_velocity(T_b0, ground(r), w ? air_wind(r) : Vec3::Zero(), tol, r.units());
    });
    r[V] = a.V, r[alpha] = a.incidence.alpha, r[beta] = a.incidence.beta;
    path(r, a.path);
  };
  s.units_inside = true;
  return s;
}

io::Planner planner(const Angles& a, const Globals& g) {
  return [mode = approximation(a.approx, a.compare), tol = g.tol, to = a.to](const io::Known& known) -> io::Spec {
    if (to == "path") return to_path(known, mode, tol);
    if (to == "attitude") return to_attitude(known, mode, tol);
    if (to == "incidence") return to_incidence(known, mode, tol);
    return to_all(known, mode, tol);
  };
}

}  // namespace

void add_state_values(Command& a) {
  for (const char* n : {"psi", "theta", "phi"}) add_value(a, n, std::string("attitude angle ") + n + " [angle]");
  add_rotation_options(a, "the attitude T_b0");
  for (const char* n : {"chi", "gamma", "mu"}) add_value(a, n, std::string("path angle ") + n + " [angle]");
  add_value(a, "alpha", "angle of attack [angle]");
  add_value(a, "beta", "sideslip, > 0 with wind from the right [angle]");
  for (const char* n : {"u", "v", "w"}) add_value(a, n, std::string("air velocity along ") + n + " body axis (any unit)");
  const char* const axes[] = {"north", "east", "down"};
  for (std::size_t k = 0; k < 3; ++k) {
    add_value(a, ned_velocity[k], std::string("ground velocity ") + axes[k] + " (any unit)");
    add_value(a, wind[k], std::string("wind velocity ") + axes[k] + ": air velocity = ground - wind; 0 when not given");
  }
}

Command& add_angles(CLI::App& root, Globals&, Commands& all) {
  Angles& a = new_command<Angles>(root, all, "angles", "convert between angle sets: attitude, incidence, path, velocities",
      R"(--to path:      --psi --theta --phi --alpha --beta -> chi gamma mu;  --vn --ve --vd [wind] -> V chi gamma
--to attitude:  --chi --gamma --mu --alpha --beta -> psi theta phi
--to incidence: --psi --theta --phi --chi --gamma -> alpha beta mu;  --u --v --w -> V alpha beta
--to all:       --psi --theta --phi --vn --ve --vd [--wn --we --wd] -> V alpha beta chi gamma mu
Example:
  aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --compare)");
  if (a.bare) return a;
  CLI::App* app = a.app;
  app->add_option("--to", a.to, "path|attitude|incidence|all: what is wanted")
      ->required()
      ->transform(CLI::IsMember({"path", "attitude", "incidence", "all"}, CLI::ignore_case))
      ->group("Inputs");
  add_state_values(a);
  app->add_flag("--approx", a.approx, "the slides' small-angle formulas instead of the exact ones")->group("Output");
  app->add_flag("--compare", a.compare, "exact, approximate and their difference (NAME, NAME_approx, NAME_diff)")
      ->group("Output");
  a.planner = [&a](const Globals& g) { return with_attitude_forms(planner(a, g), g); };
  return a;
}

}  // namespace aeroframe::cli
