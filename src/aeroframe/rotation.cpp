// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/rotation.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

namespace {

template <class R>
using B = extended::Bounded<R>;

Mat3 rounded(const std::array<double, 9>& e) {
  Mat3 M;
  for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = e[static_cast<std::size_t>(k)];
  return M;
}

template <class R>
std::array<B<R>, 9> elements(const extended::M3<R>& M) {
  std::array<B<R>, 9> e;
  for (int k = 0; k < 9; ++k) e[static_cast<std::size_t>(k)] = M(k / 3, k % 3);
  return e;
}

}  // namespace

void Turns::push(Axis axis, double angle) {
  if (count == static_cast<int>(turn.size())) throw Error("internal: more than nine turns in one rotation");
  turn[static_cast<std::size_t>(count++)] = {axis, angle};
}

Mat3 matrix(const Turns& t, AngleUnit unit) {
  return rounded(
      extended::round_once<9>([&](auto zero) { return elements(extended::chain_matrix<decltype(zero.v)>(t, unit)); }));
}

Mat3 Tx(double a) { return T_axis(Axis::x, a); }
Mat3 Ty(double b) { return T_axis(Axis::y, b); }
Mat3 Tz(double c) { return T_axis(Axis::z, c); }
Turns axis_turns(Axis axis, double angle) {
  detail::check_finite(angle, "angle");
  Turns t;
  t.push(axis, angle);
  return t;
}

Mat3 T_axis(Axis axis, double angle) { return matrix(axis_turns(axis, angle)); }

Sequence Sequence::parse(std::string_view name) {
  std::string lower(name);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (std::string_view valid : sequence_names) {
    if (lower == valid) {
      Sequence seq{};
      for (int i = 0; i < 3; ++i) seq.axes[i] = static_cast<Axis>(valid[i] - 'x');
      return seq;
    }
  }
  throw Error("unknown Euler sequence \"" + std::string(name) +
              "\" (one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz)");
}

std::string Sequence::name() const {
  std::string s(3, 'x');
  for (int i = 0; i < 3; ++i) s[i] = static_cast<char>('x' + static_cast<int>(axes[i]));
  return s;
}

Turns euler_turns(Sequence seq, double angle1, double angle2, double angle3) {
  detail::check_finite(angle1, "angle1");
  detail::check_finite(angle2, "angle2");
  detail::check_finite(angle3, "angle3");
  Turns t;
  t.push(seq.axes[2], angle3);
  t.push(seq.axes[1], angle2);
  t.push(seq.axes[0], angle1);
  return t;
}

Mat3 euler_matrix(Sequence seq, double angle1, double angle2, double angle3) {
  return matrix(euler_turns(seq, angle1, angle2, angle3));
}

EulerAngles euler_angles(const Mat3& T, Sequence seq, GimbalPolicy policy, double tol, const Units& units) {
  return extended::euler_rounded(extended::round_once<4>([&](auto zero) {
    return extended::euler_in_units(extended::euler_angles(extended::exact<decltype(zero.v)>(T), seq, policy, tol), seq,
                                    units);
  }), seq, units);
}

EulerAngles euler_angles(const Turns& t, Sequence seq, GimbalPolicy policy, double tol, const Units& units) {
  return extended::euler_rounded(extended::round_once<4>([&](auto zero) {
    return extended::euler_in_units(
        extended::euler_angles(extended::chain_matrix<decltype(zero.v)>(t, units.in), seq, policy, tol), seq, units);
  }), seq, units);
}

RotationDefect rotation_defect(const Mat3& T) {
  const Mat3 E = T.transpose() * T - Mat3::Identity();
  return {E.cwiseAbs().maxCoeff(), T.determinant()};
}

void check_rotation(const Mat3& T, double tol) {
  if (!T.allFinite()) throw Error("matrix has a non-finite element");
  const RotationDefect d = rotation_defect(T);
  char buf[160];
  if (d.determinant < 0) {
    std::snprintf(buf, sizeof buf, "matrix is not a rotation: determinant is %.6g (a reflection), not +1",
                  d.determinant);
    throw Error(buf);
  }
  if (d.orthonormality > tol) {
    std::snprintf(buf, sizeof buf,
                  "matrix is not a rotation: max |T^T T - I| = %.3g exceeds the tolerance %.3g",
                  d.orthonormality, tol);
    throw Error(buf, Error::Parameter::tolerance);
  }
}

}  // namespace aeroframe
