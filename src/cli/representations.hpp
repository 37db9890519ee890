// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A rotation given as something else than Euler angles -- a quaternion, a
// matrix, an axis and angle, a rotation vector -- and shown that way (--as).
// Shared by `matrix` (the rotation itself) and the commands that take an
// attitude (where the rotation is T_b0, in place of psi theta phi).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aeroframe/given_rotation.hpp"
#include "aeroframe/representations.hpp"
#include "aeroframe/io/engine.hpp"
#include "app.hpp"

namespace aeroframe::cli {

/// The forms a rotation can be given in, with their input names:
/// q0 q1 q2 q3 (--quat), m11 ... m33 (--dcm), ax ay az angle (--axis-angle),
/// rx ry rz (--rotvec).
enum class RotationForm { quat, dcm, axis_angle, rotvec };

struct RotationInput {
  RotationForm form;
  std::vector<io::Field> fields;
  /// Declares the fields as inputs of spec, one after the other; the first's handle.
  io::In declare(io::Spec& spec) const;
  /// The rotation of the row from its fields (in[0] the first), kept as it
  /// was given: each representation is evaluated from it (GivenRotation).
  /// Throws Error for a quaternion off unit norm by more than tol (any
  /// non-zero one with `normalize`), a matrix that is no rotation within
  /// tol, a zero axis.
  GivenRotation read(const double* in, double tol, bool normalize, const Units& units = {}) const;
};

/// The names of a form, and the option that gives them.
const std::vector<std::string>& rotation_names(RotationForm form);

/// "quat", "dcm", "axis-angle", "rotvec": the option without its dashes.
const char* rotation_option(RotationForm form);

/// The form whose names are known, if any.  Throws MissingInputs for a form
/// partly known, UsageError for two forms.
std::optional<RotationInput> plan_rotation(const std::vector<std::string>& known);

/// Registers --quat, --dcm, --axis-angle and --rotvec on a command; each
/// help line starts with `subject`.
void add_rotation_options(Command& c, const std::string& subject);

/// Plans `inner` with the attitude given as any rotation form instead of
/// psi theta phi: `inner`'s kernel sees the rotation as RowRef::T_b0, which
/// the library takes unrounded (AttitudeIn::visit), and its zyx angles,
/// each rounded, as psi, theta and phi (at theta = ±90 the free angle
/// follows `policy`).  Without a rotation form, inner(known) as it is.
io::Spec with_attitude_forms(const io::Known& known, const io::Planner& inner, double tol, GimbalPolicy policy,
                             bool normalize);

/// A planner that takes any rotation form for the attitude (above), with
/// --tol and --gimbal from the command line.
io::Planner with_attitude_forms(io::Planner inner, const Globals& g);

/// One output representation of --as: matrix, quat, axis-angle, rotvec, euler:SEQ.
struct Representation {
  enum Kind { matrix, quat, axis_angle, rotvec, euler } kind = matrix;
  Sequence seq{};
};
/// Parses "quat,euler:zyx"; throws UsageError.  Empty text: matrix.
std::vector<Representation> parse_representations(const std::string& text);
/// The names --as completes to.
std::vector<std::string> representation_names();
/// Declares the output fields of each representation, in order, on spec;
/// the first's handle.
io::Out declare_representations(io::Spec& spec, const std::vector<Representation>& reps, GimbalPolicy policy);
/// Writes the outputs that declare_representations declared, from out[0] on.
void write_representations(const std::vector<Representation>& reps, const GivenRotation& r, GimbalPolicy policy,
                           double tol, double* out);

}  // namespace aeroframe::cli
