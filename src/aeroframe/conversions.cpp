// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/conversions.hpp"

#include <algorithm>
#include <array>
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

namespace {

/// The elements of T_a0 the zyx angles read, and the lock measure, from
/// the sines and cosines of psi, theta, phi, alpha, beta (in that order):
/// row 0 of T_a0 is x_a in R0, T_0b (ca cb, sb, sa cb) turned by Tx(phi)^T,
/// Ty(theta)^T, Tz(psi)^T in turn; a12 and a22 are columns 1 and 2 of T_ba
/// dotted with column 2 of T_b0, (-s theta, s phi c theta, c phi c theta).
/// T is a number with or without its bound (extended::Bounded).
/// @return {a00, a01, a02, a12, a22, sqrt(a22^2 + a12^2)}
template <class T>
std::array<T, 6> path_elements(const std::array<T, 5>& s, const std::array<T, 5>& c) {
  const T &s1 = s[0], &c1 = c[0], &s2 = s[1], &c2 = c[1], &s3 = s[2], &c3 = c[2];
  const T &sa = s[3], &ca = c[3], &sb = s[4], &cb = c[4];
  const T x = ca * cb, y = sb, z = sa * cb;                    // x_a in Rb
  const T uy = c3 * y - s3 * z, uz = s3 * y + c3 * z;          // Tx(phi)^T
  const T wx = c2 * x + s2 * uz, a02 = c2 * uz - s2 * x;       // Ty(theta)^T
  const T a00 = c1 * wx - s1 * uy, a01 = s1 * wx + c1 * uy;    // Tz(psi)^T
  const T b12 = s3 * c2, b22 = c3 * c2;                        // T_b0 column 2, and -s2
  const T a12 = ((ca * sb) * s2 + cb * b12) - (sa * sb) * b22;  // T_ba column 1: (-ca sb, cb, -sa sb)
  const T a22 = sa * s2 + ca * b22;                            // T_ba column 2: (-sa, 0, ca)
  // extended::euler_angles for zyx, whose parity sign is -1
  return {a00, a01, a02, a12, a22, sqrt(a22 * a22 + a12 * a12)};
}

/// Bounds on the errors of path_elements when each sine and cosine is
/// within eps and the operations are the first tier's (extended::Quick,
/// each within 2^-100 of its operands' magnitudes, which are at most 2).
/// First order in eps, with |c| a + |s| b <= sqrt(a^2 + b^2) for a sine and
/// cosine and |u| + |v| <= sqrt 2 for two components of a unit vector:
///   x, z: 2 eps; y: eps;
///   uy, uz: sqrt(1 + 2^2) + sqrt 2 = 3.65 eps (each);
///   wx, a02: sqrt(2^2 + 3.65^2) + sqrt 2 = 5.58 eps;
///   a00, a01: sqrt(5.58^2 + 3.65^2) + sqrt 2 = 8.09 eps;
///   a12: three products of three, 3 eps each, 9 eps; a22: 2 + 3 = 5 eps;
///   the lock measure: sqrt(9^2 + 5^2) = 10.3 eps.
/// Each is rounded up, times 1.01 for the second-order terms, plus 2^-94
/// for the roundings (at most sixteen in a chain).
std::array<double, 6> path_elements_bound(double eps) {
  const double u = eps * 1.01;
  constexpr double r = 0x1p-94;
  return {8.1 * u + r, 8.1 * u + r, 5.6 * u + r, 9 * u + r, 5 * u + r, 10.3 * u + r};
}

}  // namespace

Path path_from(const Attitude& att, const Incidence& inc, double tol) {
  // T_a0 = T_ab T_b0, and the path angles are its zyx sequence.  The batch
  // conversion's hot path forms only what those angles read
  // (path_elements); at gimbal lock the general extraction runs, which
  // needs the others.
  check(att);
  check(inc);
  const auto r = extended::round_once<3>([&](auto zero) {
    using R = decltype(zero.v);
    const std::array<B<R>, 5> angles{att.psi, att.theta, att.phi, inc.alpha, inc.beta};
    std::array<B<R>, 5> s, c;
    extended::sincosd_n(angles, s, c);
    std::array<B<R>, 6> e;  // a00, a01, a02, a12, a22, lock
    if constexpr (extended::is_quick<R>) {
      // The first tier: the elements without a bound each, then the bounds
      // worked out once (path_elements_bound), which is a quarter of the
      // operations.
      std::array<R, 5> sv, cv;
      double eps = 0;  // the largest bound of a sine or cosine
      for (std::size_t i = 0; i < 5; ++i) {
        sv[i] = s[i].v;
        cv[i] = c[i].v;
        eps = std::max({eps, s[i].e, c[i].e});
      }
      const std::array<R, 6> v = path_elements(sv, cv);
      const std::array<double, 6> bound = path_elements_bound(eps);
      for (std::size_t i = 0; i < 6; ++i) e[i] = {v[i], bound[i]};
    } else {
      e = path_elements(s, c);
    }
    // one angle at a time: four lanes for three (atan2d_n) measured slower
    // here, the packing costing more than the lanes save
    if (extended::to_long_double(e[5].v) > tol)
      return std::array<B<R>, 3>{atan2d(e[1], e[0]), atan2d(-e[2], e[5]), atan2d(e[3], e[4])};
    return zyx_of<R>(extended::transpose(incidence_T<R>(inc)) * extended::zyx_matrix<R>(att.psi, att.theta, att.phi),
                     tol);
  });
  return {wrap180(r[0]), r[1] + 0.0, wrap180(r[2])};
}

namespace {

#if AEROFRAME_EXT_LANES
/// Four rows of path_from's first tier, one a lane (the FMA tier's
/// kernels, extended/quick.hpp, and path_elements on Quick4).  decided[l]
/// is false for a row whose results the bounds do not decide, or at
/// gimbal lock: path_from takes those one by one.
[[gnu::flatten]] __attribute__((target("avx2,fma"))) void path_lanes(const Attitude* const att[4],
                                                                     const Incidence* const inc[4], double tol,
                                                                     Path out[4], bool decided[4]) {
  using extended::Quick4;
  using V4 = extended::lanes::V4;
  namespace ext = extended;
  std::array<Quick4, 5> s, c;
  V4 eps{};
  for (int j = 0; j < 5; ++j) {
    V4 x;
    for (int l = 0; l < 4; ++l) {
      const double v[5] = {att[l]->psi, att[l]->theta, att[l]->phi, inc[l]->alpha, inc[l]->beta};
      x[l] = v[j];
    }
    const auto near = ext::lanes::abs(x) < 1e12;
    if (!(near[0] && near[1] && near[2] && near[3])) {  // the reduction's rare path: one by one
      for (int l = 0; l < 4; ++l) decided[l] = false;
      return;
    }
    ext::lanes::U4 q;
    const V4 d = ext::quick::reduce90_near(x, q);
    const ext::quick::SinCos<V4> r = ext::quick::sincos_lanes<true>(d, V4{}, q);
    s[j] = {r.s.hi, r.s.lo};
    c[j] = {r.c.hi, r.c.lo};
    eps = ext::lanes::select(ext::lanes::mask(r.es > eps), r.es, eps);
    eps = ext::lanes::select(ext::lanes::mask(r.ec > eps), r.ec, eps);
  }
  const std::array<Quick4, 6> e = path_elements(s, c);
  const ext::quick::Angle<V4> chi = ext::quick::atan2_lanes<true>(e[1].hi, e[1].lo, e[0].hi, e[0].lo);
  const ext::quick::Angle<V4> gamma = ext::quick::atan2_lanes<true>(-e[2].hi, -e[2].lo, e[5].hi, e[5].lo);
  const ext::quick::Angle<V4> mu = ext::quick::atan2_lanes<true>(e[3].hi, e[3].lo, e[4].hi, e[4].lo);
  using Q = ext::Bounded<ext::Quick<true>>;
  for (int l = 0; l < 4; ++l) {
    decided[l] = false;
    if (!(e[5].hi[l] + e[5].lo[l] > tol)) continue;  // gimbal lock
    const std::array<double, 6> bound = path_elements_bound(eps[l]);
    Q el[6];
    for (int k = 0; k < 6; ++k) el[k] = Q{ext::Quick<true>{e[k].hi[l], e[k].lo[l]}, bound[k]};
    const Q a[3] = {
        Q{ext::Quick<true>{chi.a.hi[l], chi.a.lo[l]}, chi.e[l] + ext::quick::atan2_propagated(el[1], el[0])},
        Q{ext::Quick<true>{gamma.a.hi[l], gamma.a.lo[l]}, gamma.e[l] + ext::quick::atan2_propagated(-el[2], el[5])},
        Q{ext::Quick<true>{mu.a.hi[l], mu.a.lo[l]}, mu.e[l] + ext::quick::atan2_propagated(el[3], el[4])}};
    double r[3];
    if (!(ext::round_decided(a[0], r[0]) && ext::round_decided(a[1], r[1]) && ext::round_decided(a[2], r[2])))
      continue;
    out[l] = {wrap180(r[0]), r[1] + 0.0, wrap180(r[2])};
    decided[l] = true;
  }
}

#endif  // AEROFRAME_EXT_LANES

}  // namespace

void path_from(std::span<const Attitude> att, std::span<const Incidence> inc, std::span<Path> out,
               std::span<std::optional<Error>> error, double tol) {
  if (inc.size() != att.size() || out.size() != att.size() || error.size() != att.size())
    throw Error("path_from: the attitudes, incidences, paths and errors differ in number");
  std::size_t pending[4];
  int n = 0;
  // one row alone: the message, or the path
  auto one = [&](std::size_t i) {
    try {
      out[i] = path_from(att[i], inc[i], tol);
    } catch (const Error& e) {
      error[i] = e;
    }
  };
  auto four = [&] {
    const Attitude* a[4];
    const Incidence* b[4];
    for (int l = 0; l < 4; ++l) {  // fewer than four: the last one again
      a[l] = &att[pending[l < n ? l : n - 1]];
      b[l] = &inc[pending[l < n ? l : n - 1]];
    }
    Path p[4];
    bool decided[4] = {false, false, false, false};
#if AEROFRAME_EXT_LANES
    if (extended::tier::use_fma) path_lanes(a, b, tol, p, decided);
#endif
    for (int l = 0; l < n; ++l) {
      if (decided[l]) {
        out[pending[l]] = p[l];
      } else {
        one(pending[l]);
      }
    }
    n = 0;
  };
  for (std::size_t i = 0; i < att.size(); ++i) {
    error[i].reset();
    try {
      check(att[i]);
      check(inc[i]);
    } catch (const Error& e) {
      error[i] = e;
      continue;
    }
    pending[n++] = i;
    if (n == 4) four();
  }
  if (n > 0) four();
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
