// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "representations.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "aeroframe/degrees.hpp"
#include "slots.hpp"

namespace aeroframe::cli {

namespace {

constexpr std::array<RotationForm, 4> all_forms = {RotationForm::quat, RotationForm::dcm, RotationForm::axis_angle,
                                                   RotationForm::rotvec};

const char* describe(RotationForm f) {
  switch (f) {
    case RotationForm::quat: return "a quaternion";
    case RotationForm::dcm: return "a matrix";
    case RotationForm::axis_angle: return "an axis and angle";
    default: return "a rotation vector";
  }
}

}  // namespace

const char* rotation_option(RotationForm f) {
  switch (f) {
    case RotationForm::quat: return "quat";
    case RotationForm::dcm: return "dcm";
    case RotationForm::axis_angle: return "axis-angle";
    default: return "rotvec";
  }
}

const std::vector<std::string>& rotation_names(RotationForm form) {
  static const std::vector<std::string> quat = {"q0", "q1", "q2", "q3"},
                                        dcm(io::matrix_names.begin(), io::matrix_names.end()),
                                        aa = {"ax", "ay", "az", "angle"}, rv = {"rx", "ry", "rz"};
  switch (form) {
    case RotationForm::quat: return quat;
    case RotationForm::dcm: return dcm;
    case RotationForm::axis_angle: return aa;
    default: return rv;
  }
}

namespace {

// The fields of a form, in or out: an angle (and a rotation vector's
// components, angles too) follows --units; the rest are plain numbers.
std::vector<io::Field> rotation_fields(RotationForm f) {
  std::vector<io::Field> fields;
  for (const auto& n : rotation_names(f))
    fields.push_back(f == RotationForm::rotvec || n == "angle" ? io::angle(n) : io::plain(n));
  return fields;
}

}  // namespace

io::In RotationInput::declare(io::Spec& spec) const {
  std::optional<io::In> first;
  for (const auto& f : fields) {
    const io::In in = spec.input(f);
    if (!first) first = in;
  }
  return *first;
}

GivenRotation RotationInput::read(const double* in, double tol, bool normalize, const Units& units) const {
  switch (form) {
    case RotationForm::quat: {
      const Quaternion q{in[0], in[1], in[2], in[3]};
      if (!normalize) check_unit(q, tol);  // q / |q| is GivenRotation's
      return GivenRotation(q, units);
    }
    case RotationForm::dcm: {
      Mat3 T;
      for (int k = 0; k < 9; ++k) T(k / 3, k % 3) = in[k];
      check_rotation(T, tol);
      return GivenRotation(T, units);
    }
    case RotationForm::axis_angle: return GivenRotation(AxisAngle{Vec3(in[0], in[1], in[2]), in[3]}, units);
    default: return GivenRotation(RotationVector{Vec3(in[0], in[1], in[2])}, units);
  }
}

std::optional<RotationInput> plan_rotation(const std::vector<std::string>& known) {
  std::optional<RotationInput> found;
  for (RotationForm f : all_forms) {
    const auto& names = rotation_names(f);
    bool any = false;
    for (const auto& n : names) any = any || io::has(known, n);
    // "angle" alone is matrix x's input, not a partial axis-angle
    if (f == RotationForm::axis_angle) any = any && (io::has(known, "ax") || io::has(known, "ay") || io::has(known, "az"));
    if (!any) continue;
    if (!io::all_known(names, known)) {
      std::vector<std::string> missing;
      for (const auto& n : names)
        if (!io::has(known, n)) missing.push_back(n);
      throw io::MissingInputs(fmt::format("{} (--{}, or the columns {}) lacks {}", describe(f), rotation_option(f),
                                          fmt::join(names, " "), fmt::join(missing, " ")));
    }
    if (found)
      throw io::UsageError(fmt::format("the rotation is given twice: as {} ({}) and as {} ({})", describe(found->form),
                                       fmt::join(rotation_names(found->form), " "), describe(f),
                                       fmt::join(names, " ")));
    found = RotationInput{f, rotation_fields(f)};
  }
  return found;
}

void add_rotation_options(Command& c, const std::string& subject) {
  add_vector(c, "quat", rotation_names(RotationForm::quat), subject + " as a unit quaternion, scalar first");
  add_vector(c, "dcm", rotation_names(RotationForm::dcm), subject + " as a matrix, row by row");
  add_vector(c, "axis-angle", rotation_names(RotationForm::axis_angle),
             subject + " as an axis (any length) and an angle [angle]");
  add_vector(c, "rotvec", rotation_names(RotationForm::rotvec), subject + " as a rotation vector, angle x axis [angle]");
}

io::Spec with_attitude_forms(const io::Known& known, const io::Planner& inner, double tol, GimbalPolicy policy,
                             bool normalize) {
  const auto rot = plan_rotation(known);
  if (!rot) return inner(known);
  for (const auto& n : attitude_names)
    if (io::has(known, n))
      throw io::UsageError(fmt::format("the attitude is given twice: as {} and as {}", n, describe(rot->form)));
  io::Known known2;
  for (const auto& n : known)
    if (!io::has(rotation_names(rot->form), n)) known2.push_back(n);
  known2.insert(known2.end(), attitude_names.begin(), attitude_names.end());
  const io::Spec in = inner(known2);

  // the same inputs, the attitude angles replaced by the rotation's fields
  // where the first of them stood; each inner input is a slot of the new
  // spec, or attitude angle k (coded -1 - k)
  io::Spec spec;
  std::vector<int> from;
  std::optional<io::In> rotation;
  for (const auto& f : in.inputs()) {
    const auto a = std::find(attitude_names.begin(), attitude_names.end(), f.name);
    if (a == attitude_names.end()) {
      from.push_back(static_cast<int>(spec.input(f).slot));
      continue;
    }
    if (!rotation) rotation = rot->declare(spec);
    from.push_back(-1 - static_cast<int>(a - attitude_names.begin()));
  }
  // a way that needs no attitude: the form's components are values it does
  // not use, said and ignored as any other (bind_columns)
  if (!rotation) return in;
  for (const auto& f : in.outputs()) spec.output(f);  // the same order: the inner kernel's handles hold
  const std::size_t n = from.size();
  if (n > 32) throw Error("internal: too many inputs");
  const io::Kernel kernel = in.kernel;
  const RotationInput r = *rot;
  const std::uint32_t first = rotation->slot;
  // The inner kernel gets the rotation itself (RowRef::T_b0), which the
  // library's conversions, rates and transfers evaluate unrounded, and its
  // zyx angles rounded in the attitude's slots, for what takes angles (the
  // small-angle formulas, a picture).  Both in the unit of the row's
  // angles: the rotation's fields are read as the inner spec reads angles.
  spec.units_inside = in.units_inside;
  spec.kernel = [=](io::RowRef row) {
    static const Sequence zyx = Sequence::parse("zyx");
    const Units same{row.units().in, row.units().in, false};
    const GivenRotation T_b0 = r.read(row.inputs() + first, tol, normalize, same);
    const EulerAngles e = T_b0.euler_angles(zyx, policy, tol);
    const double att[3] = {e.angle1, e.angle2, e.angle3};
    double buf[32];
    for (std::size_t k = 0; k < n; ++k) buf[k] = from[k] >= 0 ? row.inputs()[from[k]] : att[-1 - from[k]];
    kernel(row.with_inputs(buf, &T_b0));
  };
  return spec;
}

io::Planner with_attitude_forms(io::Planner inner, const Globals& g) {
  const double tol = g.tol;
  const GimbalPolicy policy = gimbal_policy(g);
  const bool normalize = g.normalize;
  return [=](const io::Known& known) { return with_attitude_forms(known, inner, tol, policy, normalize); };
}

std::vector<Representation> parse_representations(const std::string& text) {
  std::vector<Representation> reps;
  for (std::string item : split_list(text)) {
    for (char& ch : item) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));  // choices ignore case, as everywhere
    Representation r;
    if (item == "matrix") r.kind = Representation::matrix;
    else if (item == "quat") r.kind = Representation::quat;
    else if (item == "axis-angle") r.kind = Representation::axis_angle;
    else if (item == "rotvec") r.kind = Representation::rotvec;
    else if (item.rfind("euler:", 0) == 0) {
      r.kind = Representation::euler;
      r.seq = Sequence::parse(item.substr(6));
    } else {
      throw io::UsageError("--as: unknown representation \"" + item + "\" (matrix, quat, axis-angle, rotvec, euler:SEQ)");
    }
    for (const auto& e : reps)
      if (e.kind == r.kind)
        throw io::UsageError(r.kind == Representation::euler
                                 ? "--as: one euler:SEQ at a time (each names its fields angle1 angle2 angle3)"
                                 : "--as: " + item + " is asked twice");
    reps.push_back(r);
  }
  if (reps.empty()) reps.push_back(Representation{});
  return reps;
}

std::vector<std::string> representation_names() {
  std::vector<std::string> v = {"matrix", "quat", "axis-angle", "rotvec"};
  for (auto n : sequence_names) v.push_back("euler:" + std::string(n));
  return v;
}

namespace {

// The input form whose names an output representation (not euler) has.
RotationForm form_of(Representation::Kind k) {
  switch (k) {
    case Representation::quat: return RotationForm::quat;
    case Representation::axis_angle: return RotationForm::axis_angle;
    case Representation::rotvec: return RotationForm::rotvec;
    default: return RotationForm::dcm;
  }
}

}  // namespace

io::Out declare_representations(io::Spec& spec, const std::vector<Representation>& reps, GimbalPolicy policy) {
  std::vector<io::Field> out;
  for (const auto& r : reps) {
    switch (r.kind) {
      case Representation::matrix:
      case Representation::quat:
      case Representation::axis_angle:
      case Representation::rotvec: {
        const auto f = rotation_fields(form_of(r.kind));
        out.insert(out.end(), f.begin(), f.end());
        break;
      }
      case Representation::euler:
        // a first rotation about z is a heading: --heading 360 puts it in [0, 360)
        out.push_back(io::angle("angle1", r.seq.name().front() == 'z' ? io::Wrap::heading : io::Wrap::none));
        for (const char* n : {"angle2", "angle3"}) out.push_back(io::angle(n));
        out.push_back(io::flag(
            "gimbal_lock", fmt::format("gimbal lock in {}: only the sum or difference of angle1 and angle3 is "
                                       "defined; {} set to 0 (--gimbal {})",
                                       r.seq.name(), policy == GimbalPolicy::zero_last ? "angle3" : "angle1",
                                       policy == GimbalPolicy::zero_last ? "zero-last" : "zero-first")));
    }
  }
  std::optional<io::Out> first;
  for (auto& f : out) {
    const io::Out o = spec.output(std::move(f));
    if (!first) first = o;
  }
  return *first;
}

void write_representations(const std::vector<Representation>& reps, const GivenRotation& rot, GimbalPolicy policy,
                           double tol, double* o) {
  for (const auto& r : reps) {
    switch (r.kind) {
      case Representation::matrix: {
        const Mat3 T = rot.matrix();
        for (int k = 0; k < 9; ++k) *o++ = T(k / 3, k % 3);
        break;
      }
      case Representation::quat: {
        const Quaternion q = rot.quaternion();
        *o++ = q.q0, *o++ = q.q1, *o++ = q.q2, *o++ = q.q3;
        break;
      }
      case Representation::axis_angle: {
        const AxisAngle a = rot.axis_angle();
        *o++ = a.axis.x(), *o++ = a.axis.y(), *o++ = a.axis.z(), *o++ = a.angle;
        break;
      }
      case Representation::rotvec: {
        const RotationVector v = rot.rotation_vector();
        *o++ = v.r.x(), *o++ = v.r.y(), *o++ = v.r.z();
        break;
      }
      case Representation::euler: {
        const EulerAngles e = rot.euler_angles(r.seq, policy, tol);
        *o++ = e.angle1, *o++ = e.angle2, *o++ = e.angle3, *o++ = e.gimbal_lock ? 1 : 0;
      }
    }
  }
}

}  // namespace aeroframe::cli
