// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/conversions.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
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

// Near its singularity (gamma or theta at ±90) an angle read from a matrix
// loses bits as 1/cos: at 89.9 degrees one ulp of an element is 4e-12
// degrees, at 87 degrees 2.4e-13.  Beyond 87 the matrices are computed
// again in long double (64-bit mantissa), which keeps the angles to 1e-14.
constexpr double precise_beyond = 87;

template <class T>
detail::Mat3T<T> euler_T(const Attitude& a) {  // Tx(phi) Ty(theta) Tz(psi)
  return detail::zyx_matrix<T>(a.psi, a.theta, a.phi);
}

template <class T>
detail::Mat3T<T> incidence_T(const Incidence& i) {  // T_ba = Ty(alpha) Tz(-beta), written out
  T sa, ca, sb, cb;
  sincosd<T>(i.alpha, sa, ca);
  sincosd<T>(i.beta, sb, cb);
  detail::Mat3T<T> M;
  M(0, 0) = ca * cb;
  M(0, 1) = -(ca * sb);
  M(0, 2) = -sa;
  M(1, 0) = sb;
  M(1, 1) = cb;
  M(1, 2) = 0;
  M(2, 0) = sa * cb;
  M(2, 1) = -(sa * sb);
  M(2, 2) = ca;
  return M;
}

template <class A, class T>
A zyx_of(const detail::Mat3T<T>& M, double tol) {
  const auto e = detail::euler_angles<T>(M, zyx, GimbalPolicy::zero_last, tol);
  return {wrap180(static_cast<double>(e[0])), static_cast<double>(e[1]) + 0.0, wrap180(static_cast<double>(e[2]))};
}

}  // namespace

Path path_from(const Attitude& att, const Incidence& inc, double tol) {
  // T_a0 = T_ab T_b0, and the path angles are its zyx sequence.  The batch
  // conversion's hot path: only the five elements the zyx angles read are
  // formed (as the full product would, term for term, so the results are
  // the same to the bit), and the general code runs where it must -- at
  // gimbal lock, where it needs the other elements, and near gamma = ±90.
  check(att);
  check(inc);
  const detail::Mat3T<double> B = euler_T<double>(att), M = incidence_T<double>(inc);  // T_b0, T_ba
  auto a = [&](int i, int j) { return (M(0, i) * B(0, j) + M(1, i) * B(1, j)) + M(2, i) * B(2, j); };
  const double a00 = a(0, 0), a01 = a(0, 1), a02 = a(0, 2), a12 = a(1, 2), a22 = a(2, 2);
  // detail::euler_angles for zyx, whose parity sign is -1
  const double lock = std::sqrt(a22 * a22 + a12 * a12);
  Path p;
  if (lock > tol) {
    p = {wrap180(atan2d(a01, a00)), atan2d(-a02, lock) + 0.0, wrap180(atan2d(a12, a22))};
  } else {
    p = zyx_of<Path, double>(M.transpose() * B, tol);
  }
  if (std::fabs(p.gamma) > precise_beyond)
    p = zyx_of<Path, long double>(incidence_T<long double>(inc).transpose() * euler_T<long double>(att), tol);
  return p;
}

Attitude attitude_from(const Path& path, const Incidence& inc, double tol) {
  // T_b0 = T_ba T_a0, with T_a0 of the same form as T_b0
  check(path);
  check(inc);
  const Attitude as_path{path.chi, path.gamma, path.mu};
  Attitude a = zyx_of<Attitude, double>(incidence_T<double>(inc) * euler_T<double>(as_path), tol);
  if (std::fabs(a.theta) > precise_beyond)
    a = zyx_of<Attitude, long double>(incidence_T<long double>(inc) * euler_T<long double>(as_path), tol);
  return a;
}

IncidenceBank incidence_from(const Attitude& att, double chi, double gamma, double tol) {
  check(att);
  check_direction(chi, gamma);
  double sc, cc, sg, cg;
  sincosd(chi, sc, cc);
  sincosd(gamma, sg, cg);
  const Mat3 Tb0 = T_b0(att);
  const Vec3 xa = Tb0 * Vec3(cg * cc, cg * sc, -sg);  // (ca cb, sb, sa cb)
  const double cb = std::hypot(xa.x(), xa.z());
  if (cb <= tol)
    throw Error("the air velocity is along y_b (beta = ±90 degrees): alpha and mu are undefined");
  IncidenceBank r{};
  r.incidence.alpha = atan2d(xa.z(), xa.x());
  r.incidence.beta = atan2d(xa.y(), cb);
  // Tx(mu) = T_a0 (Ty(gamma) Tz(chi))^T with T_a0 = T_ab T_b0
  const Mat3 M = T_ba(r.incidence).transpose() * Tb0 * (Ty(gamma) * Tz(chi)).transpose();
  r.mu = atan2d(M(1, 2), M(1, 1));
  return r;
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
