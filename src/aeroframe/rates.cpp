// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/rates.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/extended/forms.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/extended/trig.hpp"
#include "aeroframe/extended/units.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

namespace {

void check_rate(double x, const char* angle) {
  if (!std::isfinite(x)) detail::throw_not_finite((std::string(angle) + "dot").c_str());
}

void check_angles(double phi, double theta, const EulerNames& n, AngleUnit u) {
  detail::check_finite(phi, n.roll);
  detail::check_pitch(theta, n.pitch, u);
}

void check_body(const BodyRates& b, const EulerNames& n) {
  detail::check_finite(b.p, n.p);
  detail::check_finite(b.q, n.q);
  detail::check_finite(b.r, n.r);
}

}  // namespace

namespace {

// The sines and cosines of phi and theta from the angles given (in u).
struct GivenAngles {
  double phi, theta;
  AngleUnit u;
  template <class R>
  AEROFRAME_EXT_INLINE void operator()(extended::Bounded<R>& sp, extended::Bounded<R>& cp, extended::Bounded<R>& st,
                                       extended::Bounded<R>& ct) const {
    extended::sincosd(extended::given<R>(phi, u), sp, cp);
    extended::sincosd(extended::given<R>(theta, u), st, ct);
  }
};

// The same from the zyx angles of a rotation, unrounded (degrees, each with
// its bound), as euler_angles defines them at gimbal lock.
struct RotationAngles {
  const GivenRotation& T_b0;
  GimbalPolicy policy;
  double tol;
  template <class R>
  AEROFRAME_EXT_INLINE void operator()(extended::Bounded<R>& sp, extended::Bounded<R>& cp, extended::Bounded<R>& st,
                                       extended::Bounded<R>& ct) const {
    static const Sequence zyx = Sequence::parse("zyx");
    const auto a = extended::euler_angles<R>(extended::matrix_of<R>(T_b0), zyx, policy, tol);  // psi theta phi lock
    extended::sincosd(a[2], sp, cp);
    extended::sincosd(a[1], st, ct);
  }
};

template <class Angles>
BodyRates body_rates_of(const Angles& angles, const EulerRates& e, const Units& units) {
  const auto r = extended::round_once<3>([&](auto zero) {
    using B = decltype(zero);
    using R = decltype(zero.v);
    using extended::rate;
    B sp, cp, st, ct;
    angles.template operator()<R>(sp, cp, st, ct);
    const B phidot = rate<R>(e.phidot, units), thetadot = rate<R>(e.thetadot, units), psidot = rate<R>(e.psidot, units);
    return std::array<B, 3>{phidot - psidot * st, psidot * sp * ct + thetadot * cp, psidot * cp * ct - thetadot * sp};
  });
  return {r[0], r[1], r[2]};
}

// theta(): the pitch angle for the message at gimbal lock.
template <class Angles, class Theta>
EulerRates euler_rates_of(const Angles& angles, const Theta& theta, const BodyRates& b, double tol,
                          const EulerNames& names, const Units& units) {
  const auto r = extended::round_once<3>([&](auto zero) {
    using B = decltype(zero);
    using R = decltype(zero.v);
    using extended::rate;
    B sp, cp, st, ct;
    angles.template operator()<R>(sp, cp, st, ct);
    const long double cos_theta = extended::to_long_double(ct.v);
    if (std::fabs(cos_theta) <= tol) {
      const char* n = names.pitch;
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "%s = %.17g: the rates are singular at cos %s = 0 (gimbal lock), |cos %s| = %.3g is not above "
                    "the tolerance %.3g",
                    n, theta(), n, n, static_cast<double>(std::fabs(cos_theta)), tol);
      throw Error(buf, Error::Parameter::tolerance);
    }
    const B p = rate<R>(b.p, units), q = rate<R>(b.q, units), rr = rate<R>(b.r, units);
    const B psidot = (q * sp + rr * cp) / ct;
    return std::array<B, 3>{p + psidot * st, q * cp - rr * sp, psidot};
  });
  EulerRates e{};
  e.phidot = r[0];
  e.thetadot = r[1];
  e.psidot = r[2];
  return e;
}

void check_euler_rates(const EulerRates& e, const EulerNames& names) {
  check_rate(e.phidot, names.roll);
  check_rate(e.thetadot, names.pitch);
  check_rate(e.psidot, names.yaw);
}

}  // namespace

BodyRates body_rates(double phi, double theta, const EulerRates& e, const EulerNames& names, const Units& units) {
  check_angles(phi, theta, names, units.in);
  check_euler_rates(e, names);
  return body_rates_of(GivenAngles{phi, theta, units.in}, e, units);
}

BodyRates body_rates(const GivenRotation& T_b0, const EulerRates& e, double tol, GimbalPolicy policy,
                     const Units& units) {
  check_euler_rates(e, attitude_euler_names);
  return body_rates_of(RotationAngles{T_b0, policy, tol}, e, units);
}

EulerRates euler_rates(double phi, double theta, const BodyRates& b, double tol, const EulerNames& names,
                       const Units& units) {
  check_angles(phi, theta, names, units.in);
  check_body(b, names);
  return euler_rates_of(GivenAngles{phi, theta, units.in}, [&] { return theta; }, b, tol, names, units);
}

EulerRates euler_rates(const GivenRotation& T_b0, const BodyRates& b, double tol, const Units& units) {
  check_body(b, attitude_euler_names);
  static const Sequence zyx = Sequence::parse("zyx");
  return euler_rates_of(RotationAngles{T_b0, GimbalPolicy::zero_last, tol},
                        [&] { return T_b0.euler_angles(zyx, GimbalPolicy::zero_last, tol).angle2; }, b, tol,
                        attitude_euler_names, units);
}

EulerRates euler_rates(double phi, double theta, const BodyRates& b, double tol, const char* pitch_name,
                       const Units& units) {
  if (std::strcmp(pitch_name, "gamma") == 0) return euler_rates(phi, theta, b, tol, path_euler_names, units);
  EulerNames n = attitude_euler_names;
  n.pitch = pitch_name;
  return euler_rates(phi, theta, b, tol, n, units);
}

namespace {

void check_incidence_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& b,
                           AngleUnit u = AngleUnit::degrees) {
  detail::check_finite(alpha, "alpha");
  detail::check_pitch(beta, "beta", u);
  detail::check_finite(alphadot, "alphadot");
  detail::check_finite(betadot, "betadot");
  check_body(b, attitude_euler_names);
}

}  // namespace

BodyRates aero_rates(double alpha, double beta, double alphadot, double betadot, const BodyRates& b,
                     const Units& units) {
  check_incidence_rates(alpha, beta, alphadot, betadot, b, units.in);
  const auto r = extended::round_once<3>([&](auto zero) {
    using B = decltype(zero);
    using R = decltype(zero.v);
    using extended::given, extended::rate;
    B sa, ca, sb, cb;
    extended::sincosd(given<R>(alpha, units.in), sa, ca);
    extended::sincosd(given<R>(beta, units.in), sb, cb);
    const B p = rate<R>(b.p, units), rr = rate<R>(b.r, units);
    const B x = p * ca + rr * sa, q = rate<R>(b.q, units) - rate<R>(alphadot, units);
    return std::array<B, 3>{x * cb + q * sb, q * cb - x * sb, (rate<R>(betadot, units) + rr * ca) - p * sa};
  });
  return {r[0], r[1], r[2]};
}

BodyRates aero_rates_approx(double alpha, double beta, double alphadot, double betadot, const BodyRates& b,
                            const Units& units) {
  check_incidence_rates(alpha, beta, alphadot, betadot, b, units.in);
  // the approximate formulas, each rounded once (as the exact ones)
  const auto r = extended::round_once<3>([&](auto zero) {
    using B = decltype(zero);
    using R = decltype(zero.v);
    using extended::rate;
    const B a = units.in == AngleUnit::radians ? B(alpha) : extended::radians(B(alpha));
    const B p = rate<R>(b.p, units), rr = rate<R>(b.r, units);
    return std::array<B, 3>{p + rr * a, rate<R>(b.q, units) - rate<R>(alphadot, units),
                            (rr - p * a) + rate<R>(betadot, units)};
  });
  return {r[0] + 0.0, r[1] + 0.0, r[2] + 0.0};
}

}  // namespace aeroframe
