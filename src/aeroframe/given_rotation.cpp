// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/given_rotation.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/extended/forms.hpp"
#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/extended/units.hpp"
#include "aeroframe/norm.hpp"

namespace aeroframe {

namespace {

template <class R>
using B = extended::Bounded<R>;
using extended::Q4;

constexpr const char* no_direction = "quaternion (0, 0, 0, 0) has no direction";

// ---- the double formulas, for the ends of the range where double-double's
// bounds do not hold: turns below 2^-900 degrees (within an ulp or two of
// the exact values), rotation vectors beyond 2^50 degrees (see the
// constructor)

// (cos(a/2), sin(a/2) n) for a unit axis n, in exact degree trigonometry.
Quaternion about(const Vec3& n, double angle) {
  double s, c;
  sincosd(angle / 2, s, c);
  return {c, s * n.x(), s * n.y(), s * n.z()};
}

Quaternion double_quaternion(const AxisAngle& aa) {
  const detail::Scaled<3> s = detail::scaled<3>({aa.axis.x(), aa.axis.y(), aa.axis.z()});
  return about(Vec3(s.x[0], s.x[1], s.x[2]) / s.norm, aa.angle);
}

Quaternion double_quaternion(const RotationVector& rv) {
  const detail::Scaled<3> s = detail::scaled<3>({rv.r.x(), rv.r.y(), rv.r.z()});
  const double a = std::ldexp(s.norm, -s.k);  // the angle, degrees
  if (a >= 0x1p-1000) return about(Vec3(s.x[0], s.x[1], s.x[2]) / s.norm, a);
  // a / 2 in radians is below 2^-1005: sin is the angle, cos is 1, so that
  // q_i = sin(a/2) r_i / a = r_i (pi / 360), formed at scale (a/2 and its
  // radians would be subnormal, with few bits)
  return {1, std::ldexp(to_radians(s.x[0]), -s.k - 1), std::ldexp(to_radians(s.x[1]), -s.k - 1),
          std::ldexp(to_radians(s.x[2]), -s.k - 1)};
}

// The axis-angle of a canonical quaternion whose angle is below 2^-1000
// degrees: atan2 is the ratio |v| / q0 itself, formed at scale and scaled
// back once, so that the angle (in u) keeps the bits its radians would lose.
AxisAngle tiny_axis_angle(const Quaternion& c, AngleUnit u) {
  const detail::Scaled<3> v = detail::scaled<3>({c.q1, c.q2, c.q3});
  const Vec3 axis = Vec3(v.x[0], v.x[1], v.x[2]) / v.norm;
  const double half = v.norm / c.q0;  // radians, scaled by 2^k
  return {axis, std::ldexp(2 * (u == AngleUnit::radians ? half : to_degrees(half)), -v.k)};
}

// A turn below 2^-900 degrees (1e-271): its half angle's sine and the
// products of it are too small for double-double's low halves.
constexpr double tiny_turn = 0x1p-900;

// ---- the extended evaluation: every form as a unit quaternion and as a
// matrix (extended/forms.hpp)

using extended::MatrixOf;
using extended::QuaternionOf;
using extended::visit_form;

// Whether canonical() negates q (on rounded components): the sign of its
// largest component against canonical's.
bool flips(const Quaternion& q) {
  const double v[4] = {q.q0, q.q1, q.q2, q.q3};
  const Quaternion c = canonical(q);
  const double w[4] = {c.q0, c.q1, c.q2, c.q3};
  int big = 0;
  for (int k = 1; k < 4; ++k)
    if (std::fabs(v[k]) > std::fabs(v[big])) big = k;
  return std::signbit(v[big]) != std::signbit(w[big]);
}

}  // namespace

GivenRotation::GivenRotation(const Turns& t, const Units& units) : given_(t), units_(units) {}

GivenRotation::GivenRotation(const Mat3& T, const Units& units) : given_(T), units_(units) {
  if (!T.allFinite()) throw Error("matrix has a non-finite element");
}

GivenRotation::GivenRotation(const Quaternion& q, const Units& units) : given_(q), units_(units) {
  for (double v : {q.q0, q.q1, q.q2, q.q3})
    if (!std::isfinite(v)) throw Error("quaternion has a non-finite component");
  if (q.q0 == 0 && q.q1 == 0 && q.q2 == 0 && q.q3 == 0) throw Error(no_direction);
}

GivenRotation::GivenRotation(const AxisAngle& aa, const Units& units) : given_(aa), units_(units) {
  if (!aa.axis.allFinite() || !std::isfinite(aa.angle)) throw Error("axis-angle has a non-finite component");
  if (aa.axis.x() == 0 && aa.axis.y() == 0 && aa.axis.z() == 0)
    throw Error("axis-angle: the axis (0, 0, 0) has no direction");
  // a tiny angle (whose half and its sine double-double cannot hold): the
  // double quaternion, from which the rest is evaluated
  const double angle = degrees_of(aa.angle, units.in);
  if (aa.angle != 0 && std::fabs(angle) < tiny_turn) given_ = double_quaternion(AxisAngle{aa.axis, angle});
}

GivenRotation::GivenRotation(const RotationVector& rv, const Units& units) : given_(rv), units_(units) {
  if (!rv.r.allFinite()) throw Error("rotation vector has a non-finite component");
  const detail::Scaled<3> s = detail::scaled<3>({rv.r.x(), rv.r.y(), rv.r.z()});
  if (s.norm == 0) {
    given_ = Quaternion{1, 0, 0, 0};
    return;
  }
  const double a = degrees_of(std::ldexp(s.norm, -s.k), units.in);
  if (!std::isfinite(a)) throw Error("rotation vector: the angle |r| is more than the largest double");
  // a tiny angle, or one beyond 2^50 degrees (1e15), whose double-double
  // low part would no longer be small beside the reduction by 90 degrees:
  // the double quaternion, whose angle |r| as a double is off by up to
  // half its ulp (1/8 degree at 2^50), so that its components are that far
  // from the exact ones (README, Accuracy)
  if (a < tiny_turn || a > 0x1p50)
    given_ = double_quaternion(units.in == AngleUnit::radians ? RotationVector{rv.r * to_degrees(1.0)} : rv);
}

namespace {

// The turns of T given as turns, or of T^T (reversed, each angle negated).
void append_turns(Turns& to, const Turns& t, bool transposed) {
  for (int k = 0; k < t.count; ++k) {
    const Turn& x = t.turn[static_cast<std::size_t>(transposed ? t.count - 1 - k : k)];
    to.push(x.axis, transposed ? -x.angle : x.angle);
  }
}

}  // namespace

GivenRotation GivenRotation::product(const Turns& left, const GivenRotation& T, bool transposed, const Turns& right,
                                     const Units& units) {
  if (T.units_.in != units.in) throw Error("internal: a product of rotations whose angles are in different units");
  const Form& g = T.given_;
  if (const Turns* t = std::get_if<Turns>(&g)) {
    Turns all;
    append_turns(all, left, false);
    append_turns(all, *t, transposed);
    append_turns(all, right, false);
    return GivenRotation(all, units);
  }
  Product p{left, Mat3::Identity(), transposed, right};
  switch (g.index()) {
    case 1: p.middle = std::get<Mat3>(g); break;
    case 2: p.middle = std::get<Quaternion>(g); break;
    case 3: p.middle = std::get<AxisAngle>(g); break;
    case 4: p.middle = std::get<RotationVector>(g); break;
    default: throw Error("internal: a product of rotations inside another product");
  }
  return GivenRotation(Form(std::move(p)), units);
}

// Each method dispatches on the form first and then rounds: one small
// computation per form, which the first tier's flatten compiles into it
// whole (one computation over the five forms would be left out of line).

namespace {

template <class F>
Mat3 rounded_matrix(const F& form, AngleUnit in) {
  const auto e = extended::round_once<9>([&](auto zero) {
    const auto M = MatrixOf<decltype(zero.v)>{in}(form);
    std::array<decltype(zero), 9> out;
    for (int k = 0; k < 9; ++k) out[static_cast<std::size_t>(k)] = M(k / 3, k % 3);
    return out;
  });
  Mat3 M;
  for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = e[static_cast<std::size_t>(k)] + 0.0;
  return M;
}

// The quaternion of what was given, rounded, before canonical()'s sign.
template <class F>
Quaternion rounded_quaternion(const F& form, AngleUnit in) {
  const auto q = extended::round_once<4>([&](auto zero) { return QuaternionOf<decltype(zero.v)>{in}(form); });
  return {q[0], q[1], q[2], q[3]};
}

// The vector part of the canonical q scaled by 2^k (exact), its norm, and
// the angle 2 atan2(|v|, q0): the scale keeps a tiny vector part's squares
// from underflowing, and the ratio is the same.
template <class R>
struct ScaledAxis {
  B<R> y[3], norm, angle;
};

template <class R, class F>
AEROFRAME_EXT_INLINE ScaledAxis<R> scaled_axis(const F& form, AngleUnit in, bool flip, int k) {
  const Q4<R> q = QuaternionOf<R>{in}(form);
  ScaledAxis<R> a;
  auto times = [&](const B<R>& x) {  // x 2^k, negated where canonical() negates
    const B<R> y = extended::times_pow2(x, k);
    return flip ? -y : y;
  };
  for (std::size_t i = 0; i < 3; ++i) a.y[i] = times(q[i + 1]);
  a.norm = sqrt((a.y[0] * a.y[0] + a.y[1] * a.y[1]) + a.y[2] * a.y[2]);
  a.angle = B<R>(2.0) * atan2d(a.norm, times(q[0]));
  return a;
}

// The canonical quaternion's sign and the scale of its vector part, or
// the answer where the rotation is the identity or a tiny turn.
struct AxisPlan {
  bool flip = false;
  int k = 0;
  std::optional<AxisAngle> done;
};

template <class F>
AxisPlan plan_axis(const F& form, const Units& units) {
  // the sign canonical() gives the rounded quaternion, on the exact one
  const Quaternion raw = rounded_quaternion(form, units.in), c = canonical(raw);
  AxisPlan p;
  if (c.q1 == 0 && c.q2 == 0 && c.q3 == 0) {
    p.done = AxisAngle{Vec3(1, 0, 0), 0};
    return p;
  }
  if (tiny_axis_angle(c, AngleUnit::degrees).angle < tiny_turn) p.done = tiny_axis_angle(c, units.out);
  p.flip = flips(raw);
  p.k = extended::scale_of<3>({c.q1, c.q2, c.q3});
  return p;
}

template <class F>
AxisAngle rounded_axis_angle(const F& form, const Units& units) {
  const AxisPlan p = plan_axis(form, units);
  if (p.done) return *p.done;
  const auto r = extended::round_once<4>([&](auto zero) {
    const ScaledAxis<decltype(zero.v)> a = scaled_axis<decltype(zero.v)>(form, units.in, p.flip, p.k);
    return std::array{a.y[0] / a.norm, a.y[1] / a.norm, a.y[2] / a.norm, extended::returned(a.angle, units.out)};
  });
  return {Vec3(r[0] + 0.0, r[1] + 0.0, r[2] + 0.0), r[3]};
}

template <class F>
RotationVector rounded_rotation_vector(const F& form, const Units& units) {
  const AxisPlan p = plan_axis(form, units);
  if (p.done) return {p.done->axis * p.done->angle + Vec3::Zero()};
  const auto r = extended::round_once<3>([&](auto zero) {
    const ScaledAxis<decltype(zero.v)> a = scaled_axis<decltype(zero.v)>(form, units.in, p.flip, p.k);
    const auto per = extended::returned(a.angle, units.out) / a.norm;  // the angle over |v|
    return std::array{per * a.y[0], per * a.y[1], per * a.y[2]};
  });
  return {Vec3(r[0] + 0.0, r[1] + 0.0, r[2] + 0.0)};
}

template <class F>
EulerAngles rounded_euler_angles(const F& form, Sequence seq, GimbalPolicy policy, double tol, const Units& units) {
  const auto a = extended::round_once<4>([&](auto zero) {
    return extended::euler_in_units(extended::euler_angles(MatrixOf<decltype(zero.v)>{units.in}(form), seq, policy, tol),
                                    seq, units);
  });
  return extended::euler_rounded(a, seq, units);
}

}  // namespace

Mat3 GivenRotation::matrix() const {
  if (const Mat3* T = std::get_if<Mat3>(&given_)) return *T;
  return visit_form([&](const auto& form) { return rounded_matrix(form, units_.in); }, given_);
}

Quaternion GivenRotation::quaternion() const {
  return canonical(visit_form([&](const auto& form) { return rounded_quaternion(form, units_.in); }, given_));
}

AxisAngle GivenRotation::axis_angle() const {
  return visit_form([&](const auto& form) { return rounded_axis_angle(form, units_); }, given_);
}

RotationVector GivenRotation::rotation_vector() const {
  return visit_form([&](const auto& form) { return rounded_rotation_vector(form, units_); }, given_);
}

EulerAngles GivenRotation::euler_angles(Sequence seq, GimbalPolicy policy, double tol) const {
  if (const Mat3* T = std::get_if<Mat3>(&given_)) return aeroframe::euler_angles(*T, seq, policy, tol, units_);
  if (const Turns* t = std::get_if<Turns>(&given_)) return aeroframe::euler_angles(*t, seq, policy, tol, units_);
  return visit_form([&](const auto& form) { return rounded_euler_angles(form, seq, policy, tol, units_); }, given_);
}

namespace extended {

bool canonical_flip(const GivenRotation& g) {
  return visit_form([&](const auto& form) { return flips(rounded_quaternion(form, g.units().in)); }, g.given());
}

}  // namespace extended

}  // namespace aeroframe
