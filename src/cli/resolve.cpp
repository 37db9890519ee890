// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe resolve: a vector, a force or its coefficients, or a moment,
// in another frame: v_to = T_{to/from} v_from.
#include <fmt/format.h>

#include "aeroframe/forces.hpp"
#include "app.hpp"
#include "representations.hpp"

namespace aeroframe::cli {

namespace {

using Names = std::vector<std::string>;

// How the vector of a row is given, and so how it is named in the output.
enum class Kind { generic, wind, body, body_axial, stability };

const Names wind_names = {"cd", "cy_a", "cl"};
const Names body_names = {"cx", "cy", "cz"};
const Names axial_names = {"ca", "cy", "cn"};
const Names stability_names = {"cx_i", "cy_i", "cz_i"};

std::optional<Frame> frame_of(Kind k) {
  switch (k) {
    case Kind::wind: return Frame::aero;
    case Kind::body:
    case Kind::body_axial: return Frame::body;
    case Kind::stability: return Frame::stability;
    default: return std::nullopt;
  }
}

struct Resolve {
  std::string from, to;

  io::Planner planner(const Globals& g) const {
    const double tol = g.tol;
    const std::string from_ = from, to_ = to;
    return [=](const Names& known) -> io::Spec {
      // which vector is given
      std::vector<std::pair<Kind, const Names*>> given;
      const Names generic = {"x", "y", "z"};
      for (auto [k, names] : {std::pair{Kind::generic, &generic}, std::pair{Kind::wind, &wind_names},
                              std::pair{Kind::body, &body_names}, std::pair{Kind::body_axial, &axial_names},
                              std::pair{Kind::stability, &stability_names}})
        if (all_known(*names, known)) given.emplace_back(k, names);
      if (given.size() == 2 && given[0].first == Kind::body && given[1].first == Kind::body_axial)
        throw io::UsageError("give the body force as --cx --cy --cz or as --ca --cy --cn, not both");
      if (given.empty())
        throw io::MissingInputs(
            "resolve needs a vector: --x --y --z (with --from), or wind coefficients --cd --cy-a --cl, or body "
            "coefficients --cx --cy --cz (or --ca --cy --cn), or stability coefficients --cx-i --cy-i --cz-i");
      if (given.size() > 1)
        throw io::UsageError(fmt::format("resolve takes one vector a row; got {} and {}",
                                         fmt::join(*given[0].second, ","), fmt::join(*given[1].second, ",")));
      const Kind kind = given[0].first;
      const Names& vec = *given[0].second;
      Frame f;
      if (const auto implied = frame_of(kind)) {
        f = *implied;
        if (!from_.empty() && parse_frame(from_) != f)
          throw io::UsageError(fmt::format("{} are coefficients in frame {}, not --from {}", fmt::join(vec, ", "),
                                           symbol(f), from_));
      } else {
        if (from_.empty()) throw io::UsageError("resolve --x --y --z needs --from FRAME");
        f = parse_frame(from_);
      }
      const Frame t = parse_frame(to_);
      const FramePath frames = plan_frames(t, f, known, fmt::format("resolve from {} to {}", symbol(f), symbol(t)));

      io::Spec s;
      for (const auto& n : vec) s.inputs.push_back(io::plain(n));
      for (const auto& n : frames.angles) s.inputs.push_back(angle_in(n));
      // the output names: coefficients stay coefficients in a, b and i
      Names out;
      const bool named = kind != Kind::generic && t != Frame::earth;
      if (!named) {
        for (const char* c : {"x_", "y_", "z_"}) out.push_back(c + std::string(symbol(t)));
      } else if (t == Frame::aero) {
        out = wind_names;
      } else if (t == Frame::body) {
        out = {"cx", "cy", "cz", "ca", "cn"};
      } else {
        out = stability_names;
      }
      if (kind != Kind::generic && t == f)
        throw io::UsageError(fmt::format("--to {} is the frame the coefficients are in already", to_));
      for (const auto& n : out) s.outputs.push_back(io::plain(n));
      s.kernel = [=](const double* in, double* o) {
        // the force vector in its own frame, with the reference's signs
        Vec3 v(in[0], in[1], in[2]);
        if (kind == Kind::wind) v = wind_vector({in[0], in[1], in[2]});
        if (kind == Kind::body_axial) v = Vec3(-in[0], in[1], -in[2]);
        const Vec3 r = transfer(t, f, frames.read(in + 3), tol) * v;
        if (named && t == Frame::aero) {
          const WindCoefficients w = wind_coefficients(r);
          o[0] = w.cd, o[1] = w.cy_a, o[2] = w.cl;
        } else {
          o[0] = r.x(), o[1] = r.y(), o[2] = r.z();
          if (named && t == Frame::body) o[3] = -r.x(), o[4] = -r.z();
        }
      };
      return s;
    };
  }
};

}  // namespace

Command& add_resolve(CLI::App& root, Globals&, std::vector<Command*>& all) {
  static Resolve r;
  Command& c = new_command(root, all, "resolve", "components of a vector, a force or its coefficients in another frame");
  CLI::App* app = c.app;
  app->footer(
      "A vector (--x --y --z, with --from) comes out as x_T y_T z_T in the --to frame T.  Named\n"
      "coefficients keep their names: wind cd (drag, along -x_a), cy_a (along y_a), cl (lift,\n"
      "along -z_a); body cx cy cz (axial ca = -cx, normal cn = -cz); stability cx_i cy_i cz_i.\n"
      "A moment resolves as a vector: give its components with --x --y --z.\n"
      "Examples:\n"
      "  aeroframe resolve --from wind --to body --alpha 5 --beta 2 --cd 0.03 --cy-a 0.1 --cl 0.5\n"
      "  aeroframe resolve --from 0 --to b --psi 0 --theta 10 --phi 20 --x 0 --y 0 --z 1");
  const std::vector<std::string> frames = {"0", "earth", "ned", "b", "body", "a", "aero", "wind", "i", "stability"};
  add_completion_choices(
      app->add_option("--from", r.from, "the frame of the given components: 0|b|a|i (implied by named coefficients)")
          ->group("Inputs"),
      frames);
  add_completion_choices(app->add_option("--to", r.to, "the frame wanted: 0|b|a|i")->required()->group("Inputs"),
                         frames);
  for (const char* n : {"x", "y", "z"}) add_value(c, n, std::string("vector component along ") + n + " of --from");
  add_value(c, "cd", "drag coefficient, along -x_a");
  add_value(c, "cy-a", "lateral coefficient, along y_a");
  add_value(c, "cl", "lift coefficient, along -z_a");
  add_value(c, "cx", "body force coefficient along x_b");
  add_value(c, "cy", "body force coefficient along y_b");
  add_value(c, "cz", "body force coefficient along z_b");
  add_value(c, "ca", "axial force coefficient, -cx");
  add_value(c, "cn", "normal force coefficient, -cz");
  for (const char* n : {"cx-i", "cy-i", "cz-i"}) add_value(c, n, "stability-axis force coefficient");
  for (const char* n : {"psi", "theta", "phi"}) add_value(c, n, std::string("attitude angle ") + n + " [angle]");
  add_rotation_options(c, "the attitude T_b0");
  for (const char* n : {"chi", "gamma", "mu"}) add_value(c, n, std::string("path angle ") + n + " [angle]");
  add_value(c, "alpha", "angle of attack [angle]");
  add_value(c, "beta", "sideslip, > 0 with wind from the right [angle]");
  c.planner = [](const Globals& g) { return with_attitude_forms(r.planner(g), g); };
  return c;
}

}  // namespace aeroframe::cli
