// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Fuzzes --dcm: nine numbers from the bytes (as the CLI splits them) are
// checked as a rotation; an accepted one must give finite Euler angles for
// every sequence that rebuild it, a unit quaternion with q0 >= 0, and an
// axis-angle and rotation vector that rebuild it.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "aeroframe/error.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/representations.hpp"

using namespace aeroframe;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> parts(1);
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == ' ' || c == ',') parts.emplace_back();
    else parts.back() += c;
  }
  if (parts.size() != 9) return 0;
  Mat3 T;
  for (int k = 0; k < 9; ++k) {
    double v;
    if (io::parse_number(parts[k], v) != io::NumStatus::ok) return 0;
    T(k / 3, k % 3) = v;
  }
  try {
    check_rotation(T, 1e-9);  // the CLI default: a defect d moves angles near lock by ~sqrt(d)
  } catch (const Error&) {
    return 0;
  }
  for (auto name : sequence_names) {
    const Sequence seq = Sequence::parse(name);
    for (auto policy : {GimbalPolicy::zero_last, GimbalPolicy::zero_first}) {
      const EulerAngles e = euler_angles(T, seq, policy, 1e-9);
      if (!std::isfinite(e.angle1) || !std::isfinite(e.angle2) || !std::isfinite(e.angle3)) std::abort();
      if ((euler_matrix(seq, e.angle1, e.angle2, e.angle3) - T).cwiseAbs().maxCoeff() > 1e-4) std::abort();
    }
  }
  const Quaternion q = quaternion(T);
  if (!(q.q0 >= 0) || std::fabs(q.q0 * q.q0 + q.q1 * q.q1 + q.q2 * q.q2 + q.q3 * q.q3 - 1) > 1e-12) std::abort();
  // within 1e-9 of orthonormal, the rebuilt matrices are within ~1e-9 too
  const AxisAngle aa = axis_angle(q);
  if (!(aa.angle >= 0 && aa.angle <= 180) || std::fabs(aa.axis.norm() - 1) > 1e-12) std::abort();
  if ((matrix(quaternion(aa)) - T).cwiseAbs().maxCoeff() > 1e-8) std::abort();
  if ((matrix(quaternion(rotation_vector(q))) - T).cwiseAbs().maxCoeff() > 1e-8) std::abort();
  return 0;
}
