// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe resolve: a vector, a force or its coefficients, or a moment,
// in another frame: v_to = T_{to/from} v_from.
#include <fmt/format.h>

#include "aeroframe/forces.hpp"
#include "app.hpp"
#include "representations.hpp"
#include "slots.hpp"

namespace aeroframe::cli {

namespace {

struct Resolve : Command {
  std::string from, to;
};

const Names generic_names = {"x", "y", "z"};

io::Planner planner(const Resolve& rs, const Globals& g) {
  const double tol = g.tol;
  const std::string from_ = rs.from, to_ = rs.to;
  return [=](const io::Known& known) -> io::Spec {
    // which vector is given: a generic one, or a named coefficient set
    std::vector<std::pair<std::optional<CoefficientSet>, Names>> given;
    if (io::all_known(generic_names, known)) given.emplace_back(std::nullopt, generic_names);
    for (const auto& info : coefficient_sets) {
      const Names names(info.names.begin(), info.names.end());
      if (io::all_known(names, known)) given.emplace_back(info.set, names);
    }
    if (given.size() == 2 && given[0].first == CoefficientSet::body && given[1].first == CoefficientSet::axial)
      throw io::UsageError("give the body force as --cx --cy --cz or as --ca --cy --cn, not both");
    if (given.empty())
      throw io::MissingInputs(
          "resolve needs a vector: --x --y --z (with --from), or wind coefficients --cd --cy-a --cl, or body "
          "coefficients --cx --cy --cz (or --ca --cy --cn), or stability coefficients --cx-i --cy-i --cz-i");
    if (given.size() > 1)
      throw io::UsageError(fmt::format("resolve takes one vector a row; got {} and {}", fmt::join(given[0].second, ","),
                                       fmt::join(given[1].second, ",")));
    const std::optional<CoefficientSet> set = given[0].first;
    const Names& vec = given[0].second;
    Frame f;
    if (set) {
      f = coefficient_sets[static_cast<std::size_t>(*set)].frame;
      if (!from_.empty() && parse_frame(from_) != f)
        throw io::UsageError(fmt::format("{} are coefficients in frame {}, not --from {}", fmt::join(vec, ", "),
                                         symbol(f), from_));
    } else {
      if (from_.empty()) throw io::UsageError("resolve --x --y --z needs --from FRAME");
      f = parse_frame(from_);
    }
    const Frame t = parse_frame(to_);
    if (set && t == f) throw io::UsageError(fmt::format("--to {} is the frame the coefficients are in already", to_));
    FramePath frames = plan_frames(t, f, known, fmt::format("resolve from {} to {}", symbol(f), symbol(t)));

    io::Spec s;
    const VectorIn v(s, vec);
    frames.declare(s);
    // the output names: coefficients stay coefficients in a, b and i
    const bool named = set && t != Frame::earth;
    Names out;
    if (!named) {
      for (const char* c : {"x_", "y_", "z_"}) out.push_back(c + std::string(symbol(t)));
    } else if (t == Frame::aero) {
      out = {"cd", "cy_a", "cl"};
    } else if (t == Frame::body) {
      out = {"cx", "cy", "cz", "ca", "cn"};
    } else {
      out = {"cx_i", "cy_i", "cz_i"};
    }
    std::vector<io::Out> o;
    for (const auto& n : out) o.push_back(s.output(io::plain(n)));
    s.kernel = [=](io::RowRef r) {
      const FrameAngles known_angles = frames.read(r);
      const AngleUnit u = r.units().in;
      const Vec3 F = set ? resolve_coefficients(v(r), *set, t, known_angles, tol, u)
                         : resolve(v(r), t, f, known_angles, tol, u);
      // read back as the target frame's coefficients: wind with its signs, body also axial/normal
      const Vec3 c = named && t == Frame::aero ? coefficients(CoefficientSet::wind, F) : F;
      r[o[0]] = c.x(), r[o[1]] = c.y(), r[o[2]] = c.z();
      if (named && t == Frame::body) r[o[3]] = -F.x(), r[o[4]] = -F.z();
    };
    s.units_inside = true;  // the angles read in r.units().in; the outputs are plain
    return s;
  };
}

}  // namespace

Command& add_resolve(CLI::App& root, Globals&, Commands& all) {
  Resolve& r = new_command<Resolve>(root, all, "resolve", "components of a vector, a force or its coefficients in another frame",
      R"(A vector (--x --y --z, with --from) comes out as x_T y_T z_T in the --to frame T.  Named
coefficients keep their names: wind cd (drag, along -x_a), cy_a (along y_a), cl (lift,
along -z_a); body cx cy cz (axial ca = -cx, normal cn = -cz); stability cx_i cy_i cz_i.
A moment resolves as a vector: give its components with --x --y --z.
Examples:
  aeroframe resolve --from wind --to body --alpha 5 --beta 2 --cd 0.03 --cy-a 0.1 --cl 0.5
  aeroframe resolve --from 0 --to b --psi 0 --theta 10 --phi 20 --x 0 --y 0 --z 1)");
  if (r.bare) return r;
  CLI::App* app = r.app;
  const std::vector<std::string> frames = frame_choices();
  add_completion_choices(
      app->add_option("--from", r.from, "the frame of the given components: 0|b|a|i (implied by named coefficients)")
          ->group("Inputs"),
      frames);
  add_completion_choices(app->add_option("--to", r.to, "the frame wanted: 0|b|a|i")->required()->group("Inputs"),
                         frames);
  for (const char* n : {"x", "y", "z"}) add_value(r, n, std::string("vector component along ") + n + " of --from");
  add_value(r, "cd", "drag coefficient, along -x_a");
  add_value(r, "cy-a", "lateral coefficient, along y_a");
  add_value(r, "cl", "lift coefficient, along -z_a");
  add_value(r, "cx", "body force coefficient along x_b");
  add_value(r, "cy", "body force coefficient along y_b");
  add_value(r, "cz", "body force coefficient along z_b");
  add_value(r, "ca", "axial force coefficient, -cx");
  add_value(r, "cn", "normal force coefficient, -cz");
  for (const char* n : {"cx-i", "cy-i", "cz-i"}) add_value(r, n, "stability-axis force coefficient");
  for (const char* n : {"psi", "theta", "phi"}) add_value(r, n, std::string("attitude angle ") + n + " [angle]");
  add_rotation_options(r, "the attitude T_b0");
  for (const char* n : {"chi", "gamma", "mu"}) add_value(r, n, std::string("path angle ") + n + " [angle]");
  add_value(r, "alpha", "angle of attack [angle]");
  add_value(r, "beta", "sideslip, > 0 with wind from the right [angle]");
  r.planner = [&r](const Globals& g) { return with_attitude_forms(planner(r, g), g); };
  return r;
}

}  // namespace aeroframe::cli
