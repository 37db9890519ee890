// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe matrix: elementary matrices, Euler sequences, the matrix between
// two named frames, or a checked DCM; shown as a matrix, a quaternion or
// Euler angles.
#include <fmt/format.h>

#include <array>

#include "aeroframe/degrees.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/representations.hpp"
#include "app.hpp"
#include "representations.hpp"
#include "symbolic.hpp"

namespace aeroframe::cli {

namespace {

struct Matrix : Command {
  std::string what;
  std::vector<std::string> positional;
  std::string as = "matrix";
  bool symbolic = false;
  std::string notation, via;
};

io::Planner planner(const Matrix& m, const Globals& g) {
  const auto reps = parse_representations(m.as);
  const double tol = g.tol;
  const GimbalPolicy policy = gimbal_policy(g);
  const bool normalize = g.normalize;
  const std::string what = m.what;
  const MatrixSubject subject = matrix_subject(what);  // with none, the rows give the rotation itself
  const bool pair = subject.kind == MatrixSubject::Kind::pair;
  // the spec with the attitude as psi theta phi (the only form a frame pair
  // sees: with_attitude_forms below turns the other forms into it)
  io::Planner base = [=](const io::Known& known) {
    io::Spec spec;
    Sequence seq{};
    Frame to = Frame::body, from = Frame::earth;
    std::optional<RotationInput> rot;
    if (!pair) rot = plan_rotation(known);
    if (subject.kind == MatrixSubject::Kind::none) {
      if (!rot)
        throw io::MissingInputs(
            "matrix needs an axis (x|y|z), a sequence (zyx ...), a frame pair (b/0 ...), or the rotation as "
            "--quat, --dcm, --axis-angle or --rotvec");
    } else if (rot) {
      throw io::UsageError(fmt::format(
          "--{} is the rotation itself: give it without {} (with a frame pair it is the attitude, T_b0)",
          rotation_option(rot->form), what));
    } else if (pair) {
      to = parse_frame(subject.to);
      from = parse_frame(subject.from);
    } else if (subject.kind == MatrixSubject::Kind::sequence) {
      seq = Sequence::parse(what);
    }
    FramePath frames;
    std::optional<io::In> first;  // the angle, the first of a1 a2 a3, or the rotation's first field
    switch (subject.kind) {
      case MatrixSubject::Kind::axis: first = spec.input(io::angle("angle")); break;
      case MatrixSubject::Kind::sequence:
        for (const char* n : {"a1", "a2", "a3"}) {
          const io::In in = spec.input(io::angle(n));
          if (!first) first = in;
        }
        break;
      case MatrixSubject::Kind::none: first = rot->declare(spec); break;
      case MatrixSubject::Kind::pair:
        frames = plan_frames(to, from, known, "matrix " + what);
        frames.declare(spec);
    }
    const io::Out out = declare_representations(spec, reps, policy);
    const std::optional<RotationInput> r = rot;
    spec.kernel = [=](io::RowRef row) {
      const double* in = first ? row.inputs() + first->slot : nullptr;
      const Units& u = row.units();
      auto given = [&] {
        switch (subject.kind) {
          case MatrixSubject::Kind::axis: return GivenRotation(axis_turns(subject.axis, in[0]), u);
          case MatrixSubject::Kind::sequence: return GivenRotation(euler_turns(seq, in[0], in[1], in[2]), u);
          case MatrixSubject::Kind::none: return r->read(in, tol, normalize, u);
          default: return transfer_rotation(to, from, frames.read(row), tol, u);
        }
      };
      write_representations(reps, given(), policy, tol, &row[out]);
    };
    spec.units_inside = true;  // GivenRotation converts: read in row.units().in, written in .out
    return spec;
  };
  if (!pair) return base;
  return [=](const io::Known& known) { return with_attitude_forms(known, base, tol, policy, normalize); };
}

}  // namespace

Command& add_matrix(CLI::App& root, Globals&, Commands& all) {
  Matrix& m = new_command<Matrix>(root, all, "matrix", "transfer matrices: elementary, Euler sequences, named frames, DCM",
      R"(Examples:
  aeroframe matrix x 30                              Tx(30 deg)
  aeroframe matrix zyx 30 10 20                      Tx(20) Ty(10) Tz(30)
  aeroframe matrix b/0 --psi 30 --theta 10 --phi 20  T_b0
  aeroframe matrix --dcm "1 0 0 0 0 1 0 -1 0" --as euler:zyx
  aeroframe matrix --quat 0.5,0.5,0.5,0.5 --as axis-angle,rotvec
  aeroframe matrix b/0 --symbolic                    T_b0 as formulas)");
  if (m.bare) return m;
  CLI::App* app = m.app;
  CLI::Option* what =
      app->add_option("what", m.what, "x|y|z, a sequence (zyx, zxz, ...), or frames TO/FROM of 0 b a i")->group("Inputs");
  std::vector<std::string> forms = {"x", "y", "z"};
  forms.insert(forms.end(), sequence_names.begin(), sequence_names.end());
  for (const char* pair : {"b/0", "0/b", "a/0", "0/a", "b/a", "a/b", "i/a", "a/i", "b/i", "i/b", "i/0", "0/i"})
    forms.emplace_back(pair);
  add_completion_choices(what, forms);
  app->add_option("angles", m.positional, "the angle (axis) or the three angles (sequence), first rotation first")
      ->group("Inputs");
  for (const char* n : {"psi", "theta", "phi"}) add_value(m, n, std::string("attitude angle ") + n + " [angle]");
  for (const char* n : {"chi", "gamma", "mu"}) add_value(m, n, std::string("path angle ") + n + " [angle]");
  add_value(m, "alpha", "angle of attack [angle]");
  add_value(m, "beta", "sideslip, > 0 with wind from the right [angle]");
  add_rotation_options(m, "the rotation (with TO/FROM: T_b0)");
  CLI::Option* as = app->add_option("--as", m.as,
                                    "matrix|quat|axis-angle|rotvec|euler:SEQ, or several: quat,euler:zyx (default matrix)")
                        ->group("Output");
  add_completion_choices(as, representation_names());
  app->add_flag("--symbolic", m.symbolic,
                "the matrix as formulas; angle names positionally (zyx psi theta phi), frames as the reference")
      ->group("Output");
  app->add_option("--notation", m.notation, "short|full|ascii: cθ sψ, cos θ sin ψ, cos(theta)*sin(psi) (--symbolic)")
      ->transform(CLI::IsMember({"short", "full", "ascii"}, CLI::ignore_case))
      ->group("Output");
  CLI::Option* via = app->add_option("--via", m.via, "--symbolic a/0 --via b: the way round the frames through b")
                         ->group("Output");
  add_completion_choices(via, {"0", "b", "a", "i"});
  m.run_instead = [&m](const Globals& g, const std::vector<std::pair<std::string, std::string>>& values)
      -> std::optional<int> {
    if (!m.symbolic) {
      if (!m.notation.empty() || !m.via.empty()) throw io::UsageError("--notation and --via go with --symbolic");
      return std::nullopt;
    }
    return run_symbolic({m.what, m.positional, m.via, m.notation, m.as}, g, values);
  };
  m.extra_values = [&m] {
    std::vector<std::pair<std::string, std::string>> v;
    const MatrixSubject::Kind kind = matrix_subject(m.what).kind;
    const bool axis = kind == MatrixSubject::Kind::axis;
    const std::size_t most = axis ? 1 : kind == MatrixSubject::Kind::sequence ? 3 : 0;
    if (m.positional.size() > most)
      throw io::UsageError(most == 0 ? "matrix " + m.what + " takes its angles as options (--psi 30 ...), not positionally"
                                     : fmt::format("matrix {} takes {} angle{}, got {}", m.what, most,
                                                   most > 1 ? "s" : "", m.positional.size()));
    for (std::size_t k = 0; k < m.positional.size(); ++k)
      v.emplace_back(axis ? std::string("angle") : fmt::format("a{}", k + 1), m.positional[k]);
    return v;
  };
  m.planner = [&m](const Globals& g) { return planner(m, g); };
  return m;
}

}  // namespace aeroframe::cli
