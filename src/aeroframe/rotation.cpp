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
#include "aeroframe/validate.hpp"

namespace aeroframe {

namespace detail {

template <class T>
Mat3T<T> axis_matrix(Axis axis, T angle) {
  T s, c;
  sincosd(angle, s, c);
  Mat3T<T> M = Mat3T<T>::Zero();
  const int i = static_cast<int>(axis), j = (i + 1) % 3, k = (i + 2) % 3;
  // the frame turned about axis i: rows j, k are (c s) and (-s c) in the
  // cyclic order (x: y z, y: z x, z: x y)
  M(i, i) = 1;
  M(j, j) = c;
  M(j, k) = s;
  M(k, j) = -s;
  M(k, k) = c;
  return M;
}

template <class T>
Mat3T<T> zyx_matrix(T a1, T a2, T a3) {
  T s1, c1, s2, c2, s3, c3;
  sincosd(a1, s1, c1);
  sincosd(a2, s2, c2);
  sincosd(a3, s3, c3);
  // Tx(a3) Ty(a2) Tz(a1) written out, each element associated as the
  // product computes it, so that both give the same bits.
  const T s2c1 = s2 * c1, s2s1 = s2 * s1;
  Mat3T<T> M;
  M(0, 0) = c2 * c1;
  M(0, 1) = c2 * s1;
  M(0, 2) = -s2;
  M(1, 0) = s3 * s2c1 - c3 * s1;
  M(1, 1) = s3 * s2s1 + c3 * c1;
  M(1, 2) = s3 * c2;
  M(2, 0) = c3 * s2c1 + s3 * s1;
  M(2, 1) = c3 * s2s1 - s3 * c1;
  M(2, 2) = c3 * c2;
  return M;
}

template Mat3T<double> axis_matrix(Axis, double);
template Mat3T<long double> axis_matrix(Axis, long double);
template Mat3T<double> zyx_matrix(double, double, double);
template Mat3T<long double> zyx_matrix(long double, long double, long double);

}  // namespace detail

Mat3 Tx(double a) { return T_axis(Axis::x, a); }
Mat3 Ty(double b) { return T_axis(Axis::y, b); }
Mat3 Tz(double c) { return T_axis(Axis::z, c); }
Mat3 T_axis(Axis axis, double angle) {
  detail::check_finite(angle, "angle");
  return detail::axis_matrix(axis, angle);
}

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

Mat3 euler_matrix(Sequence seq, double angle1, double angle2, double angle3) {
  detail::check_finite(angle1, "angle1");
  detail::check_finite(angle2, "angle2");
  detail::check_finite(angle3, "angle3");
  if (seq.axes[0] == Axis::z && seq.axes[1] == Axis::y && seq.axes[2] == Axis::x)
    return detail::zyx_matrix(angle1, angle2, angle3);
  return T_axis(seq.axes[2], angle3) * T_axis(seq.axes[1], angle2) * T_axis(seq.axes[0], angle1);
}

namespace {

// +1 when (i, j, k) is a cyclic permutation of (0, 1, 2), -1 otherwise.
int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }

}  // namespace

namespace detail {

// The extraction works on the active matrix R = T^T, which for the sequence
// (i, j, k) is the intrinsic product R_i(a1) R_j(a2) R_k(a3).  The formulas
// are the classic ones (Shoemake, Graphics Gems IV) written for any axes
// with the parity sign s of (i, j, third axis).
template <class T>
std::array<T, 4> euler_angles(const Mat3T<T>& T_, Sequence seq, GimbalPolicy policy, double tol) {
  const Mat3T<T> R = T_.transpose();
  const int i = static_cast<int>(seq.axes[0]);
  const int j = static_cast<int>(seq.axes[1]);
  const int m = 3 - i - j;  // the axis that is neither i nor j
  const T s = parity(i, j);
  T a1, a2, a3;
  T lock_measure;  // cos a2 (Tait-Bryan) or sin a2 (proper), >= 0
  if (!seq.proper()) {
    const int k = m;
    lock_measure = std::sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j));  // elements <= 1: no overflow
    a2 = atan2d(s * R(i, k), lock_measure);
    a1 = atan2d(-s * R(j, k), R(k, k));
    a3 = atan2d(-s * R(i, j), R(i, i));
  } else {
    lock_measure = std::sqrt(R(i, j) * R(i, j) + R(i, m) * R(i, m));
    a2 = atan2d(lock_measure, R(i, i));
    a1 = atan2d(R(j, i), -s * R(m, i));
    a3 = atan2d(R(i, j), s * R(i, m));
  }
  if (lock_measure <= tol) {
    // Only a1 ± a3 is defined.  With a3 = 0, R = R_i(a1) R_j(a2) and its
    // column j is R_i(a1) e_j = e_j cos a1 + s e_m sin a1.  With a1 = 0,
    // R = R_j(a2) R_k(a3) and its row j is e_j^T R_k(a3), whose m-th
    // element is -s' sin a3 with s' the parity of (k, j, m).
    if (policy == GimbalPolicy::zero_last) {
      a3 = 0;
      a1 = atan2d(s * R(m, j), R(j, j));
    } else {
      const int k = static_cast<int>(seq.axes[2]);
      const int o = 3 - k - j;
      a1 = 0;
      a3 = atan2d(T(-parity(k, j)) * R(j, o), R(j, j));
    }
  }
  return {a1, a2, a3, lock_measure};
}

template std::array<double, 4> euler_angles(const Mat3T<double>&, Sequence, GimbalPolicy, double);
template std::array<long double, 4> euler_angles(const Mat3T<long double>&, Sequence, GimbalPolicy, double);

}  // namespace detail

EulerAngles euler_angles(const Mat3& T, Sequence seq, GimbalPolicy policy, double tol) {
  const auto a = detail::euler_angles(T, seq, policy, tol);
  return {wrap180(a[0]), a[1] + 0.0, wrap180(a[2]), a[3] <= tol};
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
