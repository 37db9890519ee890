// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): an angle given in radians, in degrees, for the
// extended evaluation (extended/units.hpp).
//
// x 180 / pi as a double-double has 106 bits, but sincosd then takes its
// remainder by 90 degrees: where x lies near a multiple of pi / 2 (pi as a
// double is 180 - 7e-15 degrees) the remainder is tiny and would keep only
// the bits the product had beyond the cancelled ones, 50 for pi.  So the
// reduction gives the quarter turns and the remainder apart, the remainder
// with 106 bits of its own, formed with more bits of 180 / pi than it needs:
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

/// An angle x given in radians as 90 quarter + rem degrees: quarter in
/// [-4, 4] (x less a multiple of 720 degrees, which neither an angle nor
/// its half can tell), rem in [-45, 45] with 106 bits of its own, and
/// |exact rem - rem| <= e.
struct RadianReduction {
  DoubleDouble rem;
  int quarter;
  double e;
};

namespace radian_detail {

/// 8 frac(|x| / (4 pi)) = |x| / (90 degrees), its integer part mod 8 and
/// its remainder, for |x| >= 2^30 rad (finite), from 192 bits of the
/// fraction (those past them add less than 2^-139 of a turn of 720).
inline RadianReduction payne_hanek(double x) {
  __extension__ using u128 = unsigned __int128;
  int ex;
  const double f = std::frexp(std::fabs(x), &ex);  // |x| = f 2^ex, f in [0.5, 1)
  const auto m = static_cast<std::uint64_t>(std::ldexp(f, 53));  // |x| = m 2^(ex - 53), exactly
  const int skip = ex - 53;  // the bits of 1 / (4 pi) at or above 2^-skip make whole turns
  const std::uint64_t w0 = radian_tables::bits(skip), w1 = radian_tables::bits(skip + 64),
                      w2 = radian_tables::bits(skip + 128);
  // m (w0 w1 w2) mod 2^192: the fraction of a turn of 720 degrees
  const u128 t2 = static_cast<u128>(m) * w2;
  const u128 t1 = static_cast<u128>(m) * w1 + static_cast<std::uint64_t>(t2 >> 64);
  std::uint64_t r0 = m * w0 + static_cast<std::uint64_t>(t1 >> 64);
  std::uint64_t r1 = static_cast<std::uint64_t>(t1), r2 = static_cast<std::uint64_t>(t2);
  // times 8: the top three bits are the quarters, the rest the remainder,
  // taken in [-1/2, 1/2) of a quarter (negated, two's complement, above)
  int quarter = static_cast<int>(r0 >> 61);
  r0 = (r0 << 3) | (r1 >> 61);
  r1 = (r1 << 3) | (r2 >> 61);
  r2 <<= 3;
  const bool negative = (r0 >> 63) != 0;
  if (negative) {
    ++quarter;
    r2 = ~r2 + 1;
    r1 = ~r1 + (r2 == 0 ? 1 : 0);
    r0 = ~r0 + (r2 == 0 && r1 == 0 ? 1 : 0);
  }
  // the remainder of a quarter as a double-double, from pieces of 53 bits
  // and fewer, each exact, then in degrees
  auto piece = [](std::uint64_t bits, int shift) { return std::ldexp(static_cast<double>(bits), shift); };
  DoubleDouble frac = dd::two_sum(piece(r0 >> 11, -53), piece(r0 & 0x7ff, -64));
  frac = frac + DoubleDouble(piece(r1 >> 11, -117));
  frac = frac + DoubleDouble(piece(r1 & 0x7ff, -128));
  frac = frac + DoubleDouble(piece(r2 >> 11, -181));
  DoubleDouble rem = frac * DoubleDouble(90.0);
  if (negative) rem = -rem;
  quarter &= 7;
  if (quarter > 4) quarter -= 8;
  if (x < 0) {
    rem = -rem;
    quarter = -quarter;
  }
  return {rem, quarter, 90 * 0x1p-136 + 0x1p-101 * std::fabs(rem.hi)};
}

}  // namespace radian_detail

/// See above: below 2^30 rad from 180 / pi as three doubles, beyond by
/// Payne and Hanek's reduction.
inline RadianReduction reduce_radians(double x) {
  if (!(std::fabs(x) < 0x1p30)) return radian_detail::payne_hanek(x);
  constexpr const double* K = radian_tables::deg_per_rad_3;
  const DoubleDouble p = dd::two_prod(x, K[0]);  // exact
  const double n = std::nearbyint(p.hi / 90);    // quarters, |n| < 2^30
  // exact: p.hi and 90 n are multiples of ulp(p.hi) <= 2^-16, |difference| <= 45
  const DoubleDouble head = dd::two_sum(p.hi - 90 * n, p.lo);
  const DoubleDouble rem = (head + dd::two_prod(x, K[1])) + DoubleDouble(x * K[2]);
  // two sums of double-double (2^-104 each, of the result), the product
  // x K[2] (half its ulp, below 2^-123 here) and the constant's truncation
  // (1e-50 of x 180 / pi, below 2^-128)
  int quarter = static_cast<int>(static_cast<long long>(n) & 7);
  if (quarter > 4) quarter -= 8;
  return {rem, quarter, 0x1p-102 * std::fabs(rem.hi) + std::fabs(x) * 0x1p-150};
}

}  // namespace aeroframe::extended
