// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The angle sets of the reference as named slots of a spec: declared once
// at plan time, read and written by name in a kernel.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aeroframe/angles.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/io/spec.hpp"
#include "aeroframe/rotation.hpp"
#include "app.hpp"

namespace aeroframe::cli {

using Names = std::vector<std::string>;
inline const Names attitude_names = {"psi", "theta", "phi"};
inline const Names path_names = {"chi", "gamma", "mu"};
inline const Names incidence_names = {"alpha", "beta"};
inline const Names direction_names = {"chi", "gamma"};
inline const Names body_velocity = {"u", "v", "w"};
inline const Names ned_velocity = {"vn", "ve", "vd"};
inline const Names wind = {"wn", "we", "wd"};

/// Checks that attitude, path and incidence (all in `unit`) close the frame
/// loop (an over-determined row): transfer() throws with the size of the
/// disagreement.
inline void check_loop(const Attitude& a, const Path& p, const Incidence& i, double tol,
                       AngleUnit unit = AngleUnit::degrees) {
  FrameAngles k{a, p, i.alpha, i.beta};
  (void)transfer(Frame::aero, Frame::earth, k, tol, unit);
}
/// The same with the attitude as a rotation (RowRef::T_b0).
inline void check_loop(const GivenRotation& T_b0, const Path& p, const Incidence& i, double tol,
                       AngleUnit unit = AngleUnit::degrees) {
  FrameAngles k{std::nullopt, p, i.alpha, i.beta, T_b0};
  (void)transfer(Frame::aero, Frame::earth, k, tol, unit);
}

/// Any of --wn --we --wd: the wind, the components not given being zero.
inline bool wind_given(const io::Known& known) {
  for (const auto& n : wind)
    if (io::has(known, n)) return true;
  return false;
}

/// The options of a flight state, as `angles` and `draw` take it: the
/// attitude (or a rotation form for it), the path, the incidence, the air
/// velocity in body axes, the ground velocity and the wind (angles.cpp).
void add_state_values(Command& c);

struct AttitudeIn {
  io::In psi, theta, phi;
  explicit AttitudeIn(io::Spec& s)
      : psi(s.input(angle_in("psi"))), theta(s.input(angle_in("theta"))), phi(s.input(angle_in("phi"))) {}
  /// The angles (rounded, where the row gave the attitude as a rotation).
  Attitude operator()(io::RowRef r) const { return {r[psi], r[theta], r[phi]}; }
  /// f(the attitude as the library takes it): the rotation where the row
  /// gave one (RowRef::T_b0, unrounded), else the angles.
  template <class F>
  decltype(auto) visit(io::RowRef r, F&& f) const {
    if (const GivenRotation* T_b0 = r.T_b0()) return f(*T_b0);
    return f((*this)(r));
  }
};

struct PathIn {
  io::In chi, gamma, mu;
  explicit PathIn(io::Spec& s)
      : chi(s.input(angle_in("chi"))), gamma(s.input(angle_in("gamma"))), mu(s.input(angle_in("mu"))) {}
  Path operator()(io::RowRef r) const { return {r[chi], r[gamma], r[mu]}; }
};

struct IncidenceIn {
  io::In alpha, beta;
  explicit IncidenceIn(io::Spec& s) : alpha(s.input(angle_in("alpha"))), beta(s.input(angle_in("beta"))) {}
  Incidence operator()(io::RowRef r) const { return {r[alpha], r[beta]}; }
};

/// Three plain inputs as a vector (u v w, vn ve vd, x y z).  With
/// `optional`, names that are not known are left out and read as 0 (the
/// wind: any of wn we wd given, the others are zero).
struct VectorIn {
  std::optional<io::In> c[3];
  VectorIn(io::Spec& s, const Names& names, const io::Known* optional = nullptr) {
    for (int k = 0; k < 3; ++k)
      if (!optional || io::has(*optional, names[static_cast<std::size_t>(k)]))
        c[k] = s.input(io::plain(names[static_cast<std::size_t>(k)]));
  }
  Vec3 operator()(io::RowRef r) const {
    return {c[0] ? r[*c[0]] : 0.0, c[1] ? r[*c[1]] : 0.0, c[2] ? r[*c[2]] : 0.0};
  }
};

struct AttitudeOut {
  io::Out psi, theta, phi;
  explicit AttitudeOut(io::Spec& s)
      : psi(s.output(angle_out("psi"))), theta(s.output(angle_out("theta"))), phi(s.output(angle_out("phi"))) {}
  void operator()(io::RowRef r, const Attitude& a) const { r[psi] = a.psi, r[theta] = a.theta, r[phi] = a.phi; }
};

struct PathOut {
  io::Out chi, gamma, mu;
  explicit PathOut(io::Spec& s)
      : chi(s.output(angle_out("chi"))), gamma(s.output(angle_out("gamma"))), mu(s.output(angle_out("mu"))) {}
  void operator()(io::RowRef r, const Path& p) const { r[chi] = p.chi, r[gamma] = p.gamma, r[mu] = p.mu; }
};

}  // namespace aeroframe::cli
