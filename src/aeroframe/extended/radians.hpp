// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): an angle given in radians, in degrees, for the
// extended evaluation (extended/units.hpp).
//
// x 180 / pi as a double-double has 106 bits, but sincosd then takes its
// remainder by 90 degrees: where x lies near a multiple of pi / 2 (pi as a
// double is 180 - 7e-15 degrees) the remainder is tiny and keeps only the
// bits the product had beyond the cancelled ones, 50 for pi.  So the
// remainder by 720 degrees (which neither an angle nor its half can tell)
// is formed with more bits of 180 / pi than the result needs:
// - |x| < 2^30: 180 / pi as three doubles (159 bits), each product exact;
// - beyond: Payne and Hanek's reduction, x = m 2^e times the bits of
//   1 / (4 pi) that reach the fraction (those above it give whole turns of
//   720 degrees), in integer arithmetic, to 139 bits.
#pragma once

#include <cmath>
#include <cstdint>

#include "aeroframe/extended/bounded.hpp"
#include "aeroframe/extended/double_double.hpp"

namespace aeroframe::extended {

namespace radian_tables {

/// 180 / pi as three doubles, each the nearest to what the ones before
/// leave (the rest is below 1e-50 of it).
inline constexpr double deg_per_rad_3[3] = {0x1.ca5dc1a63c1f8p+5, -0x1.1e7ab456405f9p-49, -0x1.b505196fabb41p-103};

/// 1 / (4 pi), 1280 bits after the point, 64 a word (mpmath at 1600 bits).
inline constexpr std::uint64_t quarter_turn_per_rad[20] = {
    0x145f306dc9c882a5ULL, 0x3f84eafa3ea69bb8ULL, 0x1b6c52b327887208ULL, 0x3fca2c757bd778acULL,
    0x36e48dc74849ba5cULL, 0x00c925dd413a3243ULL, 0x9fc3bd63962534e7ULL, 0xdd1046bea5d76890ULL,
    0x9d338e04d68befc8ULL, 0x27323ac7306a673eULL, 0x93908bf177bf2507ULL, 0x63ff12fffbc0b301ULL,
    0xfde5e2316b414da3ULL, 0xeda6cfd9e4f96136ULL, 0xe9e8c7ecd3cbfd45ULL, 0xaea4f758fd7cbe2fULL,
    0x67a0e73ef14a525dULL, 0x4d7f6bf623f1aba1ULL, 0x0ac06608df8f6d75ULL, 0x7e19f784135e86c3ULL};

/// 64 bits of 1 / (4 pi) from the bit after `skip` bits past the point
/// (zeros before the point, for a negative skip).
inline std::uint64_t bits(int skip) {
  constexpr const std::uint64_t* W = quarter_turn_per_rad;
  if (skip <= -64) return 0;
  if (skip < 0) return W[0] >> -skip;
  const int q = skip / 64, r = skip % 64;
  const std::uint64_t hi = q < 20 ? W[q] : 0, lo = q + 1 < 20 ? W[q + 1] : 0;
  return r == 0 ? hi : (hi << r) | (lo >> (64 - r));
}

}  // namespace radian_tables

/// frac(|x| / (4 pi)) 720: |x| in degrees less a multiple of 720, for
/// |x| >= 2^30 rad (finite); within 2^-129 of the exact value plus the
/// double-double sums' 2^-102 of it.
inline DoubleDouble huge_radians_in_degrees(double x) {
  __extension__ using u128 = unsigned __int128;
  int ex;
  const double f = std::frexp(std::fabs(x), &ex);  // |x| = f 2^ex, f in [0.5, 1)
  const auto m = static_cast<std::uint64_t>(std::ldexp(f, 53));  // |x| = m 2^(ex - 53), exactly
  const int skip = ex - 53;  // the bits of 1 / (4 pi) at or above 2^-skip make whole turns
  const std::uint64_t w0 = radian_tables::bits(skip), w1 = radian_tables::bits(skip + 64),
                      w2 = radian_tables::bits(skip + 128);
  // m (w0 w1 w2) mod 2^192: the fraction, 192 bits (those past w2 add less than m 2^-192 < 2^-139)
  const u128 t2 = static_cast<u128>(m) * w2;
  const u128 t1 = static_cast<u128>(m) * w1 + static_cast<std::uint64_t>(t2 >> 64);
  const std::uint64_t r0 = static_cast<std::uint64_t>(m * w0 + static_cast<std::uint64_t>(t1 >> 64));
  const auto r1 = static_cast<std::uint64_t>(t1), r2 = static_cast<std::uint64_t>(t2);
  // the fraction as a double-double, from pieces of 53 bits and fewer, each exact
  const DoubleDouble frac = ((dd::two_sum(std::ldexp(static_cast<double>(r0 >> 11), -53),
                                          std::ldexp(static_cast<double>(r0 & 0x7ff), -64)) +
                              DoubleDouble(std::ldexp(static_cast<double>(r1 >> 11), -117))) +
                             DoubleDouble(std::ldexp(static_cast<double>(r1 & 0x7ff), -128))) +
                            DoubleDouble(std::ldexp(static_cast<double>(r2 >> 11), -181));
  return frac * DoubleDouble(720.0);
}

/// An angle x given in radians, in degrees less a multiple of 720, with a
/// bound (see above).
template <class R>
AEROFRAME_EXT_INLINE Bounded<R> radians_in_degrees(double x) {
  if (!(std::fabs(x) < 0x1p30)) {
    const DoubleDouble d = huge_radians_in_degrees(x);
    const double e = 720 * 0x1p-129 + 0x1p-101 * std::fabs(d.hi);
    return {x < 0 ? R(-d.hi, -d.lo) : R(d.hi, d.lo), e};
  }
  constexpr const double* K = radian_tables::deg_per_rad_3;
  const DoubleDouble p = dd::two_prod(x, K[0]);  // exact
  const double n = std::nearbyint(p.hi / 720);
  // exact: p.hi and 720 n are multiples of ulp(p.hi) <= 2^-16, |difference| <= 360
  const DoubleDouble head = dd::two_sum(p.hi - 720 * n, p.lo);
  const DoubleDouble d = (head + dd::two_prod(x, K[1])) + DoubleDouble(x * K[2]);
  // two sums of double-double (2^-104 each, of the result), the product
  // x K[2] (half its ulp, below 2^-123 here) and the constant's truncation
  // (1e-50 of x 180 / pi)
  const double e = 0x1p-102 * std::fabs(d.hi) + std::fabs(x) * 0x1p-150;
  return {R(d.hi, d.lo), e};
}

}  // namespace aeroframe::extended
