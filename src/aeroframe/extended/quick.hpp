// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): the first tier of the extended evaluation
// (extended/rounding.hpp), a quick double-double.
//
// Quick{hi, lo} is a double-double whose operations are the cheap ones:
// the sum adds the low parts without a second error-free step (the
// "sloppy" sum, exact to about 2^-104 of |a| + |b| rather than of the
// result), the product drops lo * lo; the kernels below use one table step
// and short series with their leading terms as pairs (sin and cos within
// 2^-87, atan2 within 2^-67, 14 bits beyond a double), branch-free, on one
// lane or four (lanes.hpp).  The rounding test of rounding.hpp decides all
// but a few results in ten thousand, and those go to the second tier
// (DoubleDouble, double_double.hpp, and the kernels of trig.hpp), which is
// several times slower.
//
// The bounds stay rigorous: each operation adds a bound on its own
// rounding, and each kernel a bound on its own, as worked out at the
// kernel.  The error terms are written out so that a reader can check
// them; tests/test_extended.cpp checks each kernel's bound against the
// second tier on 600,000 arguments, for both builds and four lanes.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <utility>

#include "aeroframe/extended/bounded.hpp"
#include "aeroframe/extended/double_double.hpp"
#include "aeroframe/extended/lanes.hpp"
#include "aeroframe/extended/trig_tables.hpp"

namespace aeroframe::extended {

/// Fma: whether the products' errors come from the fused multiply-add
/// (x86-64-v3 and later) or from Dekker's split (the baseline); the
/// numbers are the same, the choice is rounding.hpp's, at run time.
template <bool Fma>
struct Quick {
  double hi = 0, lo = 0;
  constexpr Quick() = default;
  constexpr Quick(double h) : hi(h) {}  // NOLINT: every double is one exactly
  constexpr Quick(int h) : hi(h) {}     // NOLINT: small constants
  constexpr Quick(double h, double l) : hi(h), lo(l) {}
  explicit operator double() const { return hi + lo; }
};

/// Whether R is a first-tier number (Quick<true> or Quick<false>).
template <class R>
inline constexpr bool is_quick = false;
template <bool Fma>
inline constexpr bool is_quick<Quick<Fma>> = true;

template <bool Fma>
struct Unit<Quick<Fma>> {  // a product's rounding, 2^-102 of it (with room), see operator*
  static constexpr double value = 0x1p-101;
};

namespace quick {

/// A lane pair (lanes.hpp, whose error-free transformations serve both
/// the one-lane and the four-lane code) as a first-tier number.
template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> number(lanes::Pair<double> p) {
  return {p.hi, p.lo};
}

}  // namespace quick

template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> operator-(Quick<Fma> a) { return {-a.hi, -a.lo}; }
template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> operator+(Quick<Fma> a, Quick<Fma> b) {
  const lanes::Pair<double> s = lanes::two_sum(a.hi, b.hi);
  return quick::number<Fma>(lanes::fast_two_sum(s.hi, s.lo + (a.lo + b.lo)));
}
template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> operator-(Quick<Fma> a, Quick<Fma> b) { return a + -b; }
template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> operator*(Quick<Fma> a, Quick<Fma> b) {
  const lanes::Pair<double> p = lanes::two_prod<Fma>(a.hi, b.hi);
  return quick::number<Fma>(
      lanes::fast_two_sum(p.hi, lanes::mul_add<Fma>(a.hi, b.lo, lanes::mul_add<Fma>(a.lo, b.hi, p.lo))));
}
template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> operator/(Quick<Fma> a, Quick<Fma> b) {
  const double q = a.hi / b.hi;
  const lanes::Pair<double> qb = lanes::two_prod<Fma>(q, b.hi);
  // the remainder a - q b, of which (a.hi - qb.hi) is exact (Sterbenz)
  const double r = ((a.hi - qb.hi) - qb.lo) + (a.lo - q * b.lo);
  return quick::number<Fma>(lanes::fast_two_sum(q, r / b.hi));
}
template <bool Fma>
AEROFRAME_EXT_INLINE Quick<Fma> sqrt(Quick<Fma> a) {
  if (a.hi <= 0) return {std::sqrt(a.hi), 0};
  const double s = std::sqrt(a.hi);
  const lanes::Pair<double> ss = lanes::two_prod<Fma>(s, s);
  return quick::number<Fma>(lanes::fast_two_sum(s, (((a.hi - ss.hi) - ss.lo) + a.lo) / (2 * s)));
}
template <bool Fma>
AEROFRAME_EXT_INLINE double magnitude(Quick<Fma> a) { return std::fabs(a.hi); }
template <bool Fma>
AEROFRAME_EXT_INLINE double to_long_double(Quick<Fma> x) { return x.hi + x.lo; }
template <bool Fma>
AEROFRAME_EXT_INLINE double nearest(Quick<Fma> x) { return x.hi + x.lo; }
template <bool Fma>
AEROFRAME_EXT_INLINE bool operator<(Quick<Fma> a, Quick<Fma> b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
template <bool Fma>
AEROFRAME_EXT_INLINE bool operator>(Quick<Fma> a, Quick<Fma> b) { return b < a; }

#if AEROFRAME_EXT_LANES
/// Four first-tier numbers, one a lane: Quick<true>'s arithmetic on
/// lanes::V4, for a formula written once for its number type and evaluated
/// for four rows at a time (conversions.cpp's batch path_from).  Only the
/// FMA tier uses it (the lanes are compiled for AVX2 there).
struct Quick4 {
  // no default member initializers: path_lanes declares arrays of these and
  // fills every one, and zeroing them first was 4% of its time (rep stos)
  lanes::V4 hi, lo;
};
AEROFRAME_EXT_INLINE Quick4 operator-(Quick4 a) { return {-a.hi, -a.lo}; }
AEROFRAME_EXT_INLINE Quick4 operator+(Quick4 a, Quick4 b) {
  const lanes::Pair<lanes::V4> s = lanes::two_sum(a.hi, b.hi);
  const lanes::Pair<lanes::V4> r = lanes::fast_two_sum(s.hi, s.lo + (a.lo + b.lo));
  return {r.hi, r.lo};
}
AEROFRAME_EXT_INLINE Quick4 operator-(Quick4 a, Quick4 b) { return a + -b; }
AEROFRAME_EXT_INLINE Quick4 operator*(Quick4 a, Quick4 b) {
  const lanes::Pair<lanes::V4> p = lanes::two_prod<true>(a.hi, b.hi);
  const lanes::Pair<lanes::V4> r =
      lanes::fast_two_sum(p.hi, lanes::mul_add<true>(a.hi, b.lo, lanes::mul_add<true>(a.lo, b.hi, p.lo)));
  return {r.hi, r.lo};
}
/// As sqrt(Quick): 0 (or NaN) where a.hi <= 0 (or NaN).
AEROFRAME_EXT_INLINE Quick4 sqrt(Quick4 a) {
  lanes::V4 s;
  for (int i = 0; i < 4; ++i) s[i] = std::sqrt(a.hi[i]);
  const lanes::Pair<lanes::V4> ss = lanes::two_prod<true>(s, s);
  const lanes::Pair<lanes::V4> r = lanes::fast_two_sum(s, (((a.hi - ss.hi) - ss.lo) + a.lo) / (2 * s));
  const auto positive = lanes::mask(a.hi > 0);
  return {lanes::select(positive, r.hi, s), lanes::select(positive, r.lo, lanes::V4{})};
}

#endif  // AEROFRAME_EXT_LANES

// The sum and the difference of Bounded<Quick<Fma>>: the sloppy sum's rounding
// is 2^-104 of the operands, not of the result (two roundings of the low
// parts, each within 2^-53 of a value below 2^-51 |a| + |b|), so the bound
// takes the operands' magnitudes.
template <bool Fma>
AEROFRAME_EXT_INLINE Bounded<Quick<Fma>> operator+(const Bounded<Quick<Fma>>& a, const Bounded<Quick<Fma>>& b) {
  return {a.v + b.v, (a.e + b.e) + 0x1p-101 * (magnitude(a.v) + magnitude(b.v))};
}
template <bool Fma>
AEROFRAME_EXT_INLINE Bounded<Quick<Fma>> operator-(const Bounded<Quick<Fma>>& a, const Bounded<Quick<Fma>>& b) {
  return {a.v - b.v, (a.e + b.e) + 0x1p-101 * (magnitude(a.v) + magnitude(b.v))};
}
/// The product: |a| eb + |b| ea + ea eb, as (|a| + ea) eb + |b| ea, and the
/// product's own rounding (Unit).
template <bool Fma>
AEROFRAME_EXT_INLINE Bounded<Quick<Fma>> operator*(const Bounded<Quick<Fma>>& a, const Bounded<Quick<Fma>>& b) {
  const Quick<Fma> v = a.v * b.v;
  const double e = lanes::mul_add<Fma>(magnitude(a.v) + a.e, b.e,
                                       lanes::mul_add<Fma>(magnitude(b.v), a.e, Unit<Quick<Fma>>::value * magnitude(v)));
  return {v, e};
}

namespace quick {

/// x = d + 90 q, d exact, |d| <= 45 and a hair; q mod 4 in q's two low
/// bits.  Below 10^12 the integer n nearest x / 90 comes from the 1.5 * 2^52
/// shift, whose low bits are n's (no libm call, and the same on four
/// lanes), and 90 n and x - 90 n are exact.
template <class V, class U>
AEROFRAME_EXT_INLINE V reduce90_near(V x, U& q) {
  constexpr double shift = 0x1.8p52;
  const V t = x * (1.0 / 90) + shift;
  q = lanes::bits(t);
  return x - 90 * (t - shift);
}
AEROFRAME_EXT_INLINE double reduce90(double x, std::uint64_t& q) {
  if (std::fabs(x) < 1e12) return reduce90_near(x, q);
  int n = 0;
  const double d = std::remquo(x, 90.0, &n);
  q = static_cast<std::uint64_t>(n);
  return d;
}

template <class V>
AEROFRAME_EXT_INLINE V broadcast(double c) {
  return V{} + c;
}

/// Sines and cosines of one lane or four, with their kernel's bounds.
template <class V>
struct SinCos {
  lanes::Pair<V> s, c;
  V es, ec;
};

/// sin and cos of 90 q + d degrees (d from reduce90, d_lo the low part of
/// the angle), the first tier's kernel, one lane or four.
///
/// |d| = k/4 + b exactly, |b| <= 1/8 degree, and rho = b pi/180 (with the
/// low part) is the pair r + rl, within 2^-104 |rho|, |r| <= 2^-8.8.  Then
///   sin(k/4 + b) = S + C r + S tc + C ts + [the rest],
///   cos(k/4 + b) = C - S r + C tc - S ts + [the rest],
/// with S, C the table's sin and cos of k/4 degrees, tc = cos rho - 1 and
/// ts = sin rho - rho.  The leading terms of tc and ts, -rho^2/2 and
/// -rho^3/6, are pairs (rho^2 and rho^3 from two_prod), the rest of their
/// series (below 2^-39.8 and 2^-50) in double; the four large products
/// are split exactly (two_prod) and summed exactly (fast_two_sum: each
/// term is below half the one before), and what is left, below 2^-50 of
/// the result, is summed in double.  The errors, in units of |S| + |C r|:
/// the series' tails about 2^-91 (the rounding of the r^4 / 24 ... part,
/// with S or C), the table's low parts times tc and ts (kept: C_lo ts_hi is
/// 2^-83), the remainders below 2^-108, the table's and r's 2^-104, the
/// final sum 2^-100; the largest seen on 2 million angles is 2^-90.3
/// (tests/test_extended.cpp), and the bound says 2^-87.  Exact where sin and cos are: at
/// multiples of 30 and 45 degrees r = 0 and the result is the table's
/// value, exact where the table is.  Signs and quadrants are applied bit by
/// bit, not by branches: with random angles a branch here is mispredicted
/// one time in two.
template <bool Fma, class V, class U>
AEROFRAME_EXT_INLINE SinCos<V> sincos_lanes(V d, V d_lo, U q) {
  using lanes::fast_two_sum;
  using lanes::Pair;
  using lanes::two_prod;
  auto fma = [](V x, V y, V z) { return lanes::mul_add<Fma>(x, y, z); };
  // the sign of the reduced angle, with the low part (which decides only
  // at d = 0: below 2^-53 |x| <= ulp(x) / 2 otherwise, and d is a multiple
  // of ulp(x))
  const U negative = lanes::bits(d + d_lo);
  const V a = lanes::abs(d), a_lo = lanes::flip(d_lo, negative);
  // k: the integer nearest 4 a (which is exact), by the 1.5 * 2^52 shift.
  // Not trunc(4 a + 0.5): at a = 1/8 - 2^-56 that sum rounds up to 1, and
  // a - 1/4 is then not a double.  With |4 a - k| <= 1/2, b below is exact
  // (Sterbenz: k/4 <= 2 a for k >= 1, or k = 0).
  constexpr double shift = 0x1.8p52;
  const auto k = lanes::min(lanes::to_index((a * tables::sin_steps + shift) - shift), tables::sin_last);
  const V b = a - lanes::to_real(k) * (1.0 / tables::sin_steps);
  const double P = tables::rad_per_deg.hi, P_lo = tables::rad_per_deg.lo;
  const Pair<V> rb = two_prod<Fma>(b, broadcast<V>(P));
  const V r = rb.hi, rl = rb.lo + fma(b, broadcast<V>(P_lo), a_lo * P);
  // rho^2 = r2 + r2e (with 2 r rl), rho^3 = r3 + r3e
  const Pair<V> rr = two_prod<Fma>(r, r);
  const V r2 = rr.hi, r2e = fma(2 * r, rl, rr.lo);
  const Pair<V> rrr = two_prod<Fma>(r2, r);
  const V r3 = rrr.hi, r3e = rrr.lo + fma(r, r2e, rl * r2);
  // tc = tc_hi + tc_lo: -rho^2/2 exactly, then r^4/24 - r^6/720 + r^8/40320
  // and the first-order part of rl in rho^4/24, r^3 rl / 6.  That part
  // matters where the angle has a low part of its own (a radian angle's
  // remainder, a rotation vector's |r|): rl is then up to 2^-47 of the step
  // (half an ulp of 45 degrees), not 2^-53 of r, and r^3 rl / 6 reaches
  // 2^-84 (a rotation vector's angle of 148.6 degrees was 2^-86 off, four
  // times its bound)
  const V tc_hi = -0.5 * r2;
  const V tc_lo = fma(r2 * r2, fma(r2, fma(r2, broadcast<V>(1.0 / 40320), broadcast<V>(-1.0 / 720)), broadcast<V>(1.0 / 24)),
                      fma(r3, rl * (1.0 / 6), -0.5 * r2e));
  // ts = ts_hi + ts_lo: -rho^3/6 as a pair (1/6 as one too), then
  // r^5/120 - r^7/5040 + r^9/362880, and r^4 rl / 24 of rho^5 / 120
  constexpr double sixth = 0x1.5555555555555p-3, sixth_lo = 0x1.5555555555555p-57;
  const Pair<V> t6 = two_prod<Fma>(r3, broadcast<V>(sixth));
  const V ts_hi = -t6.hi;
  const V ts_lo = fma(r2 * r2 * r, fma(r2, fma(r2, broadcast<V>(1.0 / 362880), broadcast<V>(-1.0 / 5040)), broadcast<V>(1.0 / 120)),
                      fma(r2 * r2, rl * (1.0 / 24), -(t6.lo + fma(r3, broadcast<V>(sixth_lo), r3e * sixth))));
  V SC[4];  // {sin hi, sin lo, cos hi, cos lo} of k / 4 degrees
  lanes::gather4(&tables::sin_cos[0][0].hi, k, SC);
  const V S = SC[0], S_lo = SC[1], C = SC[2], C_lo = SC[3];
  const V rest = rl + ts_lo;  // rho - r + ts - ts_hi
  // sin: S, C r, S tc_hi, C ts_hi, each below half the one before (k >= 1:
  // S >= sin 1/4 degree > 2 |r|; or S = 0)
  const Pair<V> Cr = two_prod<Fma>(C, r), St = two_prod<Fma>(S, tc_hi), Ct = two_prod<Fma>(C, ts_hi);
  const Pair<V> s1 = fast_two_sum(S, Cr.hi), s2 = fast_two_sum(s1.hi, St.hi), s3 = fast_two_sum(s2.hi, Ct.hi);
  const V s_rest = ((s1.lo + s2.lo) + (s3.lo + Cr.lo)) + ((St.lo + Ct.lo) + fma(S, tc_lo, fma(C, rest, fma(S_lo, tc_hi, fma(C_lo, r + ts_hi, S_lo)))));
  const Pair<V> sa = fast_two_sum(s3.hi, s_rest);
  // cos: C, -S r, C tc_hi, -S ts_hi (C >= cos 45 degrees > 2 |S r|)
  const Pair<V> Sr = two_prod<Fma>(S, r), Ctc = two_prod<Fma>(C, tc_hi), Sts = two_prod<Fma>(S, ts_hi);
  const Pair<V> c1 = fast_two_sum(C, -Sr.hi), c2 = fast_two_sum(c1.hi, Ctc.hi), c3 = fast_two_sum(c2.hi, -Sts.hi);
  const V c_rest = ((c1.lo + c2.lo) + (c3.lo - Sr.lo)) + ((Ctc.lo - Sts.lo) + fma(C, tc_lo, fma(-S, rest, fma(C_lo, tc_hi, fma(-S_lo, r + ts_hi, C_lo)))));
  const Pair<V> ca = fast_two_sum(c3.hi, c_rest);
  const V mr = lanes::abs(r);
  const V es = 0x1p-87 * (S + C * mr), ec = 0x1p-87 * (C + S * mr);
  // sin(90 q + d), cos(90 q + d): q odd swaps them; sin flips where q mod 4
  // is 2 or 3, cos where it is 1 or 2; and sin |d| has d's sign
  const auto odd = lanes::mask((q & 1) != 0);
  const Pair<V> sd{lanes::flip(sa.hi, negative), lanes::flip(sa.lo, negative)};
  const U s_flip = q << 62, c_flip = (q + 1) << 62;
  SinCos<V> out;
  out.s = {lanes::flip(lanes::select(odd, ca.hi, sd.hi), s_flip) + 0.0,
           lanes::flip(lanes::select(odd, ca.lo, sd.lo), s_flip) + 0.0};
  out.c = {lanes::flip(lanes::select(odd, sd.hi, ca.hi), c_flip) + 0.0,
           lanes::flip(lanes::select(odd, sd.lo, ca.lo), c_flip) + 0.0};
  out.es = lanes::select(odd, ec, es);
  out.ec = lanes::select(odd, es, ec);
  return out;
}

/// An angle of one lane or four and its kernel's bound.
template <class V>
struct Angle {
  lanes::Pair<V> a;
  V e;
};

/// The angle of (x, y) in degrees, in [-180, 180], never -0 (as atan2), the
/// first tier's kernel, one lane or four (the bound for exact x, y: the
/// caller adds theirs).
///
/// Folded into the first octant, num <= den; k = round(256 num / den),
/// atan(num / den) = atan(k/256) + atan w, w = (256 num - k den) /
/// (256 den + k num), |w| <= 2^-8.9.  The numerator is exact to 2^-104 of
/// itself: 256 num.hi - k den.hi is summed exactly and k den.hi's rounding
/// is taken from two_prod; the denominator, with no cancellation, is a pair
/// as well, and w a pair within 2^-102 of itself.  atan w - w = w^3 (-1/3 +
/// w^2/5 - w^4/7), its remainder below 2^-75 |w| and its rounding 2^-70 |w|;
/// in degrees, added to the table's atan(k/256) (exact to 2^-106) with the
/// large product split exactly: the angle is within 2^-68 of itself.  The
/// bound says 2^-67 of the table's value and the product, then the
/// unfolding (an exact sum of 0, 90 or 180 and the angle, rounded to
/// 2^-104 of the result).  Branch-free, as sincos_lanes.
template <bool Fma, class V>
AEROFRAME_EXT_INLINE Angle<V> atan2_lanes(V y, V y_lo, V x, V x_lo) {
  using lanes::Pair;
  using U = typename lanes::Types<V>::U;
  auto fma = [](V a, V b, V c) { return lanes::mul_add<Fma>(a, b, c); };
  const U y_sign = lanes::bits(y), x_sign = lanes::bits(x);
  const Pair<V> ay{lanes::abs(y), lanes::flip(y_lo, y_sign)}, ax{lanes::abs(x), lanes::flip(x_lo, x_sign)};
  const U swapped = lanes::mask(ay.hi > ax.hi) | (lanes::mask(ay.hi == ax.hi) & lanes::mask(ay.lo > ax.lo));
  const V num = lanes::select(swapped, ax.hi, ay.hi), num_lo = lanes::select(swapped, ax.lo, ay.lo);
  // den = 0 only with num = 0 (atan2(0, 0) = 0): 1 instead gives w = 0, k = 0
  V den = lanes::select(swapped, ay.hi, ax.hi);
  const V den_lo = lanes::select(swapped, ay.lo, ax.lo);
  den = lanes::select(lanes::mask(den == 0), broadcast<V>(1), den);
  const auto k = lanes::to_index(num / den * tables::atan_steps + 0.5);
  const V kd = lanes::to_real(k);
  const Pair<V> kden = lanes::two_prod<Fma>(kd, den), knum = lanes::two_prod<Fma>(kd, num);
  const Pair<V> n = lanes::two_sum(256 * num, -kden.hi);
  const V n_lo = n.lo + ((256 * num_lo - kd * den_lo) - kden.lo);
  const Pair<V> dn = lanes::fast_two_sum(256 * den, knum.hi);
  const V d_lo = dn.lo + (knum.lo + (256 * den_lo + kd * num_lo));
  const V w = n.hi / dn.hi;
  const Pair<V> wd = lanes::two_prod<Fma>(w, dn.hi);
  const V w_lo = (((n.hi - wd.hi) - wd.lo) + (n_lo - w * d_lo)) / dn.hi;
  const V w2 = w * w;
  const V tail = w * w2 * fma(w2, fma(w2, broadcast<V>(-1.0 / 7), broadcast<V>(1.0 / 5)), broadcast<V>(-1.0 / 3));
  const double* table = &tables::atan_deg[0].hi;  // {hi, lo} per k
  const V A = lanes::gather(table, k, 2), A_lo = lanes::gather(table + 1, k, 2);
  const double D = tables::deg_per_rad.hi, D_lo = tables::deg_per_rad.lo;
  const Pair<V> p = lanes::two_prod<Fma>(w, broadcast<V>(D));
  const Pair<V> h = lanes::fast_two_sum(A, p.hi);  // A >= 2 |p| or A = 0
  const V ang_lo = h.lo + (A_lo + (p.lo + fma(w, broadcast<V>(D_lo), (w_lo + tail) * D)));
  // atan2(|y|, |x|) = base + f a: (0, 1), swapped (90, -1), x < 0 (180, -1), both (90, 1)
  const U x_negative = lanes::mask((x_sign & lanes::sign_bit) != 0);
  const V base = lanes::select(swapped, broadcast<V>(90), lanes::select(x_negative, broadcast<V>(180), V{}));
  const U f = (swapped ^ x_negative) & lanes::sign_bit;
  const Pair<V> u = lanes::two_sum(base, lanes::flip(h.hi, f));
  const Pair<V> ang = lanes::fast_two_sum(u.hi, u.lo + lanes::flip(ang_lo, f));
  Angle<V> out;
  out.a = {lanes::flip(ang.hi, y_sign) + 0.0, lanes::flip(ang.lo, y_sign) + 0.0};
  out.e = 0x1p-67 * (A + lanes::abs(p.hi)) + 0x1p-101 * lanes::abs(ang.hi);
  return out;
}

/// The angle's bound from the errors of x and y: |d angle| <= (|x| dy +
/// |y| dx) / (x^2 + y^2), with the smallest x^2 + y^2 the errors allow.
template <bool Fma>
AEROFRAME_EXT_INLINE double atan2_propagated(const Bounded<Quick<Fma>>& y, const Bounded<Quick<Fma>>& x) {
  if (!(y.e > 0 || x.e > 0)) return 0;
  const double mx = magnitude(x.v), my = magnitude(y.v);
  const double lx = mx > x.e ? mx - x.e : 0.0, ly = my > y.e ? my - y.e : 0.0;  // not fmax: a call
  const double Dn = lx * lx + ly * ly;
  return Dn > 0 ? (mx * y.e + my * x.e) / Dn * 0x1.ca5dc1a63c1f9p+5 * (1 + 0x1p-50)  // 180 / pi rounded up
                : std::numeric_limits<double>::infinity();
}

constexpr double rad_per_deg_up = 0x1.1df46a2529d3ap-6;  // pi / 180 rounded up

}  // namespace quick

/// sin and cos of x degrees, the first tier (quick::sincos_lanes).
template <bool Fma>
AEROFRAME_EXT_INLINE void sincosd(const Bounded<Quick<Fma>>& x, Bounded<Quick<Fma>>& s, Bounded<Quick<Fma>>& c) {
  std::uint64_t q = 0;
  // the kernel takes a low part below half an ulp of the reduced angle: a
  // large angle's low part (a rotation vector's |r| of 1e9 degrees has one
  // of 1e-7) is folded into it first, exactly
  const lanes::Pair<double> d = lanes::two_sum(quick::reduce90(x.v.hi, q), x.v.lo);
  const quick::SinCos<double> r = quick::sincos_lanes<Fma>(d.hi, d.lo, q);
  const double prop = x.e * quick::rad_per_deg_up;  // |d sin / dx| <= pi / 180 per degree
  s = {Quick<Fma>{r.s.hi, r.s.lo}, r.es + prop};
  c = {Quick<Fma>{r.c.hi, r.c.lo}, r.ec + prop};
}

#if AEROFRAME_EXT_LANES
/// sin and cos of four angles at once (four lanes), as four sincosd.
template <bool Fma>
AEROFRAME_EXT_INLINE void sincosd4(const Bounded<Quick<Fma>>* x, Bounded<Quick<Fma>>* s, Bounded<Quick<Fma>>* c) {
  using lanes::V4;
  const V4 hi{x[0].v.hi, x[1].v.hi, x[2].v.hi, x[3].v.hi}, lo{x[0].v.lo, x[1].v.lo, x[2].v.lo, x[3].v.lo};
  const auto near = lanes::abs(hi) < 1e12;  // false for NaN, as reduce90's test
  if (!(near[0] && near[1] && near[2] && near[3])) {
    for (int i = 0; i < 4; ++i) sincosd(x[i], s[i], c[i]);
    return;
  }
  lanes::U4 q;
  const lanes::Pair<V4> d = lanes::two_sum(quick::reduce90_near(hi, q), lo);  // as sincosd
  const quick::SinCos<V4> r = quick::sincos_lanes<Fma>(d.hi, d.lo, q);
  for (int i = 0; i < 4; ++i) {
    const double prop = x[i].e * quick::rad_per_deg_up;
    s[i] = {Quick<Fma>{r.s.hi[i], r.s.lo[i]}, r.es[i] + prop};
    c[i] = {Quick<Fma>{r.c.hi[i], r.c.lo[i]}, r.ec[i] + prop};
  }
}

#endif  // AEROFRAME_EXT_LANES

/// The angle of (x, y) in degrees, the first tier (quick::atan2_lanes).
template <bool Fma>
AEROFRAME_EXT_INLINE Bounded<Quick<Fma>> atan2d(const Bounded<Quick<Fma>>& y, const Bounded<Quick<Fma>>& x) {
  const quick::Angle<double> r = quick::atan2_lanes<Fma>(y.v.hi, y.v.lo, x.v.hi, x.v.lo);
  return on_branch_cut(y, x, {Quick<Fma>{r.a.hi, r.a.lo}, r.e + quick::atan2_propagated(y, x)});
}

#if AEROFRAME_EXT_LANES
/// Up to four angles at once (four lanes), as atan2d; unused lanes are (0, 1).
template <bool Fma>
AEROFRAME_EXT_INLINE void atan2d4(const Bounded<Quick<Fma>>* y, const Bounded<Quick<Fma>>* x, int count,
                                  Bounded<Quick<Fma>>* out) {
  using lanes::V4;
  V4 yh{}, yl{}, xh = V4{} + 1, xl{};
  for (int i = 0; i < count; ++i) {
    yh[i] = y[i].v.hi;
    yl[i] = y[i].v.lo;
    xh[i] = x[i].v.hi;
    xl[i] = x[i].v.lo;
  }
  const quick::Angle<V4> r = quick::atan2_lanes<Fma>(yh, yl, xh, xl);
  for (int i = 0; i < count; ++i)
    out[i] = on_branch_cut(y[i], x[i], {Quick<Fma>{r.a.hi[i], r.a.lo[i]}, r.e[i] + quick::atan2_propagated(y[i], x[i])});
}

#endif  // AEROFRAME_EXT_LANES

/// N sines and cosines: four lanes at a time, the rest one by one (a
/// four-lane run for one angle costs more than the one-lane kernel).
template <bool Fma, std::size_t N>
AEROFRAME_EXT_INLINE void sincosd_n(const std::array<Bounded<Quick<Fma>>, N>& x, std::array<Bounded<Quick<Fma>>, N>& s,
                                    std::array<Bounded<Quick<Fma>>, N>& c) {
  std::size_t i = 0;
#if AEROFRAME_EXT_LANES
  for (; i + 4 <= N; i += 4) sincosd4(&x[i], &s[i], &c[i]);
#endif
  for (; i < N; ++i) sincosd(x[i], s[i], c[i]);
}

/// N angles (N <= 4) in one four-lane run.
template <bool Fma, std::size_t N>
AEROFRAME_EXT_INLINE std::array<Bounded<Quick<Fma>>, N> atan2d_n(const std::array<Bounded<Quick<Fma>>, N>& y,
                                                                 const std::array<Bounded<Quick<Fma>>, N>& x) {
  static_assert(N <= 4);
  std::array<Bounded<Quick<Fma>>, N> out;
#if AEROFRAME_EXT_LANES
  atan2d4(y.data(), x.data(), static_cast<int>(N), out.data());
#else
  for (std::size_t i = 0; i < N; ++i) out[i] = atan2d(y[i], x[i]);
#endif
  return out;
}

}  // namespace aeroframe::extended

