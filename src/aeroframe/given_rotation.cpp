// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/given_rotation.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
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
// matrix, for any number type of extended/rounding.hpp

// axis / |axis|, from the axis scaled by a power of two (exact).
template <class R>
AEROFRAME_EXT_INLINE std::array<B<R>, 3> unit_axis(const std::array<double, 3>& axis) {
  const int k = extended::scale_of(axis);
  std::array<B<R>, 3> x;
  for (std::size_t i = 0; i < 3; ++i) x[i] = B<R>(extended::times_pow2(axis[i], k));
  const B<R> n = sqrt((x[0] * x[0] + x[1] * x[1]) + x[2] * x[2]);
  for (B<R>& v : x) v = v / n;
  return x;
}

// (cos(a/2), sin(a/2) n) for the unit axis n and a/2 in degrees (a bounded
// value, or a given angle: extended::AngleOf).
template <class R, class Angle>
  requires extended::AngleOf<Angle, R>
AEROFRAME_EXT_INLINE Q4<R> turn_about(const std::array<B<R>, 3>& n, const Angle& half) {
  B<R> s, c;
  extended::sincosd(half, s, c);
  return {c, s * n[0], s * n[1], s * n[2]};
}

// The matrix of a turn by a degrees about the unit axis n, by Rodrigues:
// T = cos a I + (1 - cos a) n n^T - sin a [n]x (passive), with 1 - cos a
// = 2 sin^2(a/2).  From the angle itself rather than through the
// quaternion, whose products cancel where an element is small (at a = 90
// the diagonal element n_i^2 would come out of 1/2 - 1/2 (1 - n_i^2)).
template <class R, class Angle>
  requires extended::AngleOf<Angle, R>
AEROFRAME_EXT_INLINE extended::M3<R> rodrigues(const std::array<B<R>, 3>& n, const Angle& angle, const Angle& half) {
  B<R> s, c, sh, ch;
  extended::sincosd(angle, s, c);
  extended::sincosd(half, sh, ch);
  const B<R> k = B<R>(2.0) * (sh * sh);
  extended::M3<R> T;
  for (int i = 0; i < 3; ++i) T(i, i) = c + k * (n[i] * n[i]);
  const B<R> k01 = k * (n[0] * n[1]), k02 = k * (n[0] * n[2]), k12 = k * (n[1] * n[2]);
  T(0, 1) = k01 + s * n[2];
  T(1, 0) = k01 - s * n[2];
  T(0, 2) = k02 - s * n[1];
  T(2, 0) = k02 + s * n[1];
  T(1, 2) = k12 + s * n[0];
  T(2, 1) = k12 - s * n[0];
  return T;
}

// The angle of a rotation vector, |r|, and its unit axis, from r scaled
// by 2^k and back (exact).
template <class R>
AEROFRAME_EXT_INLINE void angle_and_axis(const RotationVector& rv, B<R>& angle, std::array<B<R>, 3>& n) {
  const std::array<double, 3> r = {rv.r.x(), rv.r.y(), rv.r.z()};
  const int k = extended::scale_of(r);
  for (std::size_t i = 0; i < 3; ++i) n[i] = B<R>(extended::times_pow2(r[i], k));
  const B<R> norm = sqrt((n[0] * n[0] + n[1] * n[1]) + n[2] * n[2]);
  angle = extended::times_pow2(norm, -k);
  for (B<R>& v : n) v = v / norm;
}

// quat2dcm of a quaternion that is unit in exact arithmetic.
template <class R>
AEROFRAME_EXT_INLINE extended::M3<R> matrix_of(const Q4<R>& q) {
  const B<R> &a = q[0], &b = q[1], &c = q[2], &d = q[3];
  const B<R> aa = a * a, bb = b * b, cc = c * c, dd = d * d, two(2.0);
  extended::M3<R> T;
  T(0, 0) = (aa + bb) - (cc + dd);
  T(0, 1) = two * (b * c + a * d);
  T(0, 2) = two * (b * d - a * c);
  T(1, 0) = two * (b * c - a * d);
  T(1, 1) = (aa - bb) + (cc - dd);
  T(1, 2) = two * (c * d + a * b);
  T(2, 0) = two * (b * d + a * c);
  T(2, 1) = two * (c * d - a * b);
  T(2, 2) = (aa - bb) - (cc - dd);
  return T;
}

// The quaternion of what was given (not yet canonical: q0 may be < 0), its
// angles in `in`.
template <class R>
struct QuaternionOf {
  AngleUnit in;
  AEROFRAME_EXT_INLINE Q4<R> operator()(const Turns& t) const {
    return extended::quaternion(extended::chain_matrix<R>(t, in));
  }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const Mat3& T) const { return extended::quaternion(extended::exact<R>(T)); }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const Quaternion& q) const { return extended::unit_quaternion<R>({q.q0, q.q1, q.q2, q.q3}); }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const AxisAngle& aa) const {
    return turn_about<R>(unit_axis<R>({aa.axis.x(), aa.axis.y(), aa.axis.z()}),
                         extended::halved(extended::given<R>(aa.angle, in)));
  }
  AEROFRAME_EXT_INLINE Q4<R> operator()(const RotationVector& rv) const {
    B<R> angle;
    std::array<B<R>, 3> n;
    angle_and_axis<R>(rv, angle, n);
    return turn_about<R>(n, extended::halved(extended::given(angle, in)));
  }
};

// The matrix of what was given, its angles in `in`.
template <class R>
struct MatrixOf {
  AngleUnit in;
  AEROFRAME_EXT_INLINE extended::M3<R> operator()(const Turns& t) const { return extended::chain_matrix<R>(t, in); }
  AEROFRAME_EXT_INLINE extended::M3<R> operator()(const Mat3& T) const { return extended::exact<R>(T); }
  AEROFRAME_EXT_INLINE extended::M3<R> operator()(const Quaternion& q) const { return matrix_of<R>(extended::unit_quaternion<R>({q.q0, q.q1, q.q2, q.q3})); }
  AEROFRAME_EXT_INLINE extended::M3<R> operator()(const AxisAngle& aa) const {
    const auto angle = extended::given<R>(aa.angle, in);
    return rodrigues<R>(unit_axis<R>({aa.axis.x(), aa.axis.y(), aa.axis.z()}), angle, extended::halved(angle));
  }
  AEROFRAME_EXT_INLINE extended::M3<R> operator()(const RotationVector& rv) const {
    B<R> r;
    std::array<B<R>, 3> n;
    angle_and_axis<R>(rv, r, n);
    const auto angle = extended::given(r, in);
    return rodrigues<R>(n, angle, extended::halved(angle));
  }
};

// std::visit by a switch: direct calls, which the first tier's flatten
// compiles into it (std::visit's table of pointers would leave them out of
// line, at the baseline, with calls to fma)
template <class F>
AEROFRAME_EXT_INLINE auto visit_form(const F& f, const GivenRotation::Form& form) {
  switch (form.index()) {
    case 0: return f(*std::get_if<0>(&form));
    case 1: return f(*std::get_if<1>(&form));
    case 2: return f(*std::get_if<2>(&form));
    case 3: return f(*std::get_if<3>(&form));
    default: return f(*std::get_if<4>(&form));
  }
}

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

}  // namespace aeroframe
