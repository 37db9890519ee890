// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/conversions.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/norm.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

namespace {

const Sequence zyx = Sequence::parse("zyx");

std::string fmt3(const char* f, double v) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// mu from the approximate sin mu, on the side of phi.
double approx_mu(double sin_mu, double phi) {
  if (!(std::fabs(sin_mu) <= 1))
    throw Error(fmt3("the small-angle sin mu = %.6g is outside [-1, 1]: the approximation does not hold here", sin_mu));
  const double m = asind(sin_mu);
  return std::fabs(wrap180(phi)) > 90 ? wrap180(180 - m) : m;
}

void check(const Attitude& a) {
  detail::check_finite(a.psi, "psi");
  detail::check_pitch(a.theta, "theta");
  detail::check_finite(a.phi, "phi");
}

void check(const Incidence& i) {
  detail::check_finite(i.alpha, "alpha");
  detail::check_pitch(i.beta, "beta");
}

void check(const Path& p) {
  detail::check_finite(p.chi, "chi");
  detail::check_pitch(p.gamma, "gamma");
  detail::check_finite(p.mu, "mu");
}

void check_direction(double chi, double gamma) {
  detail::check_finite(chi, "chi");
  detail::check_pitch(gamma, "gamma");
}

void check(const Vec3& v, const char* x, const char* y, const char* z) {
  detail::check_finite(v.x(), x);
  detail::check_finite(v.y(), y);
  detail::check_finite(v.z(), z);
}

}  // namespace

namespace {

template <class R>
using B = extended::Bounded<R>;

template <class R>
extended::M3<R> incidence_T(const Incidence& i) {  // T_ba = Ty(alpha) Tz(-beta), written out
  B<R> sa, ca, sb, cb;
  extended::sincosd(B<R>(i.alpha), sa, ca);
  extended::sincosd(B<R>(i.beta), sb, cb);
  extended::M3<R> M;
  M(0, 0) = ca * cb;
  M(0, 1) = -(ca * sb);
  M(0, 2) = -sa;
  M(1, 0) = sb;
  M(1, 1) = cb;
  M(1, 2) = B<R>(0.0);
  M(2, 0) = sa * cb;
  M(2, 1) = -(sa * sb);
  M(2, 2) = ca;
  return M;
}

template <class R>
std::array<B<R>, 3> zyx_of(const extended::M3<R>& M, double tol) {
  const auto e = extended::euler_angles<R>(M, zyx, GimbalPolicy::zero_last, tol);
  return {e[0], e[1], e[2]};
}

}  // namespace

Path path_from(const Attitude& att, const Incidence& inc, double tol) {
  // T_a0 = T_ab T_b0, and the path angles are its zyx sequence.  The batch
  // conversion's hot path: only the five elements the zyx angles read are
  // formed, and the general extraction runs at gimbal lock, where it needs
  // the others.
  check(att);
  check(inc);
  const auto r = extended::round_once<3>([&](auto zero) {
    using R = decltype(zero.v);
    const extended::M3<R> Bm = extended::zyx_matrix<R>(att.psi, att.theta, att.phi), M = incidence_T<R>(inc);
    auto a = [&](int i, int j) { return (M(0, i) * Bm(0, j) + M(1, i) * Bm(1, j)) + M(2, i) * Bm(2, j); };
    const B<R> a00 = a(0, 0), a01 = a(0, 1), a02 = a(0, 2), a12 = a(1, 2), a22 = a(2, 2);
    // extended::euler_angles for zyx, whose parity sign is -1
    const B<R> lock = sqrt(a22 * a22 + a12 * a12);
    if (extended::to_long_double(lock.v) > tol)
      return std::array<B<R>, 3>{atan2d(a01, a00), atan2d(-a02, lock), atan2d(a12, a22)};
    return zyx_of<R>(extended::transpose(M) * Bm, tol);
  });
  return {wrap180(r[0]), r[1] + 0.0, wrap180(r[2])};
}

Attitude attitude_from(const Path& path, const Incidence& inc, double tol) {
  // T_b0 = T_ba T_a0, with T_a0 of the same form as T_b0
  check(path);
  check(inc);
  const auto r = extended::round_once<3>([&](auto zero) {
    using R = decltype(zero.v);
    return zyx_of<R>(incidence_T<R>(inc) * extended::zyx_matrix<R>(path.chi, path.gamma, path.mu), tol);
  });
  return {wrap180(r[0]), r[1] + 0.0, wrap180(r[2])};
}

IncidenceBank incidence_from(const Attitude& att, double chi, double gamma, double tol) {
  check(att);
  check_direction(chi, gamma);
  const auto r = extended::round_once<3>([&](auto zero) {
    using R = decltype(zero.v);
    B<R> sc, cc, sg, cg;
    extended::sincosd(B<R>(chi), sc, cc);
    extended::sincosd(B<R>(gamma), sg, cg);
    const extended::M3<R> T = extended::zyx_matrix<R>(att.psi, att.theta, att.phi);  // T_b0
    // x_a in R0 is (cg cc, cg sc, -sg); in Rb it is (ca cb, sb, sa cb)
    const B<R> d[3] = {cg * cc, cg * sc, -sg};
    B<R> xa[3];
    for (int i = 0; i < 3; ++i) xa[i] = (T(i, 0) * d[0] + T(i, 1) * d[1]) + T(i, 2) * d[2];
    const B<R> cb = sqrt(xa[0] * xa[0] + xa[2] * xa[2]);
    if (extended::to_long_double(cb.v) <= tol)
      throw Error("the air velocity is along y_b (beta = ±90 degrees): alpha and mu are undefined");
    // Tx(mu) = T_a0 (Ty(gamma) Tz(chi))^T with T_a0 = T_ab T_b0: mu is the
    // angle of rows 1 and 2 of Ty(gamma) Tz(chi) seen from y_a, whose
    // components in R0 are (T_ba column 1)^T T_b0, with cos alpha, sin
    // alpha = xa_x / cb, xa_z / cb, and sin beta = xa_y
    const B<R> ca = xa[0] / cb, sa = xa[2] / cb;
    const B<R> col[3] = {-(ca * xa[1]), cb, -(sa * xa[1])};
    B<R> ya[3];
    for (int j = 0; j < 3; ++j) ya[j] = (col[0] * T(0, j) + col[1] * T(1, j)) + col[2] * T(2, j);
    const B<R> m11 = ya[1] * cc - ya[0] * sc;
    const B<R> m12 = (ya[0] * (sg * cc) + ya[1] * (sg * sc)) + ya[2] * cg;
    return std::array<B<R>, 3>{atan2d(xa[2], xa[0]), atan2d(xa[1], cb), atan2d(m12, m11)};
  });
  IncidenceBank b{};
  b.incidence = {r[0], r[1] + 0.0};
  b.mu = r[2];
  return b;
}

namespace {

// atan2d(z, |(x, y)|): the elevation of (x, y, z) above the x-y plane, with
// |(x, y)| correctly rounded.  Where |(x, y)| would be subnormal (fewer
// bits) or beyond the largest double, all three are scaled by a power of
// two first: the angle depends on their ratios only.
double elevation(double z, double x, double y) {
  const double m = std::fmax(std::fabs(x), std::fabs(y));
  if (m == 0) return atan2d(z, 0.0);
  if (m < 0x1p-1000) {
    // up: exact, or z overflows, which is an angle of ±90 all the same
    const int k = -std::ilogb(m);
    return atan2d(std::ldexp(z, k), detail::norm<2>({std::ldexp(x, k), std::ldexp(y, k)}));
  }
  const double h = detail::norm<2>({x, y});
  if (std::isfinite(h)) return atan2d(z, h);
  // down by 4: exact for x and y; a z that loses bits is an angle below
  // 2^-2000 degrees, which is 0 all the same
  return atan2d(z / 4, detail::norm<2>({x / 4, y / 4}));
}

// |v|, correctly rounded; an Error when it exceeds the largest double.
double speed(const Vec3& v, const char* what) {
  const double V = detail::norm<3>({v.x(), v.y(), v.z()});
  if (!std::isfinite(V))
    throw Error(std::string("V = ") + what + " is more than the largest double (1.8e308): the air velocity is not representable");
  return V;
}

}  // namespace

AirData air_data(const Vec3& uvw) {
  check(uvw, "u", "v", "w");
  const double V = speed(uvw, "|(u, v, w)|");
  if (V == 0) throw Error("V = 0: alpha and beta are undefined without an air velocity");
  if (uvw.x() == 0 && uvw.z() == 0)
    throw Error("u = w = 0: the air velocity is along y_b, so alpha = atan2(w, u) is undefined");
  // beta = asin(v / V) = atan2(v, |(u, w)|), accurate at ±90 too
  return {V, {atan2d(uvw.z(), uvw.x()), elevation(uvw.y(), uvw.x(), uvw.z())}};
}

PathVelocity path_from_velocity(const Vec3& ground_ned, const Vec3& wind_ned) {
  check(ground_ned, "vn", "ve", "vd");
  check(wind_ned, "wn", "we", "wd");
  const Vec3 air = ground_ned - wind_ned;
  static const char* const names[3] = {"vn - wn", "ve - we", "vd - wd"};
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(air[i]))
      throw Error(std::string("the air velocity ground - wind is not representable: ") + names[i] +
                  " is more than the largest double (1.8e308)");
  const double V = speed(air, "|ground - wind|");
  if (V == 0) throw Error("V = 0: chi and gamma are undefined without an air velocity");
  if (air.x() == 0 && air.y() == 0)
    throw Error("vertical flight (vn = ve = 0 relative to the air): chi = atan2(ve, vn) is undefined");
  // gamma = -asin(vd / V) = atan2(-vd, |(vn, ve)|)
  return {V, atan2d(air.y(), air.x()), elevation(-air.z(), air.x(), air.y())};
}

AirState all_from_ground_velocity(const Attitude& att, const Vec3& ground_ned, const Vec3& wind_ned, double tol) {
  check(att);
  const PathVelocity pv = path_from_velocity(ground_ned, wind_ned);
  const IncidenceBank r = incidence_from(att, pv.chi, pv.gamma, tol);
  return {pv.V, r.incidence, {pv.chi, pv.gamma, r.mu}};
}

Path path_from_approx(const Attitude& att, const Incidence& inc) {
  check(att);
  check(inc);
  double sp, cp;
  sincosd(att.phi, sp, cp);
  Path p{};
  p.chi = att.psi + inc.beta * cp - inc.alpha * sp;
  p.gamma = att.theta - inc.alpha * cp - inc.beta * sp;
  const double sin_mu = sp + to_radians(inc.beta) * (to_radians(att.theta) - to_radians(inc.alpha) * cp);
  p.mu = approx_mu(sin_mu, att.phi);
  return p;
}

IncidenceBank incidence_from_approx(const Attitude& att, double chi, double gamma) {
  check(att);
  check_direction(chi, gamma);
  double sp, cp;
  sincosd(att.phi, sp, cp);
  const double dchi = wrap180(chi - att.psi), dth = att.theta - gamma;
  IncidenceBank r{};
  r.incidence.alpha = dth * cp - dchi * sp;
  r.incidence.beta = dchi * cp + dth * sp;
  const double sin_mu =
      sp + to_radians(r.incidence.beta) * (to_radians(att.theta) - to_radians(r.incidence.alpha) * cp);
  r.mu = approx_mu(sin_mu, att.phi);
  return r;
}

}  // namespace aeroframe
