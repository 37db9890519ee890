// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Internal (not installed): the lanes of the first tier's kernels
// (extended/quick.hpp).  A kernel is written once for V = double (one
// value) and V = V4 (four values in one vector, GCC's vector extension):
// the operations below have the same meaning for both, so the four-wide
// kernel is the one-wide kernel, value for value and bound for bound.
//
// Why vectors: a row of `angles --to path` takes five sines and cosines
// and three arc tangents, independent of each other; four at once cost
// about a quarter of four in turn.  The vector type needs no intrinsics:
// where the tier is compiled for AVX2 (rounding.hpp) each operation is one
// 256-bit instruction, at the baseline a pair of SSE2 ones.
#pragma once

#include <bit>
#include <cstdint>
#include <type_traits>

#include "aeroframe/extended/double_double.hpp"

/// Whether the four-lane kernels are compiled: with GCC.  clang (which
/// builds only the fuzzing targets) refuses AVX vector arguments outside
/// AVX functions even where they are inlined; there everything runs one
/// lane at a time, with the same results.
#if defined(__GNUC__) && !defined(__clang__)
#define AEROFRAME_EXT_LANES 1
#else
#define AEROFRAME_EXT_LANES 0
#endif

namespace aeroframe::extended::lanes {

using V4 = double __attribute__((vector_size(32)));
using U4 = std::uint64_t __attribute__((vector_size(32)));  ///< a lane's bits, or a mask (all ones: true)
using I4 = std::int32_t __attribute__((vector_size(16)));   ///< a lane's table index

/// The bits, the index and the mask type of a lane type.
template <class V>
struct Types;
template <>
struct Types<double> {
  using U = std::uint64_t;
  using I = std::int32_t;
};
template <>
struct Types<V4> {
  using U = U4;
  using I = I4;
};

AEROFRAME_EXT_INLINE std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
AEROFRAME_EXT_INLINE U4 bits(V4 x) { return reinterpret_cast<U4>(x); }
AEROFRAME_EXT_INLINE double from_bits(std::uint64_t u) { return std::bit_cast<double>(u); }
AEROFRAME_EXT_INLINE V4 from_bits(U4 u) { return reinterpret_cast<V4>(u); }

/// A mask from a lane's truth: all ones where true.  (A vector comparison
/// gives such a mask already; a scalar one gives a bool.)
AEROFRAME_EXT_INLINE std::uint64_t mask(bool b) { return -static_cast<std::uint64_t>(b); }
AEROFRAME_EXT_INLINE std::uint64_t mask(std::uint64_t m) { return m; }
AEROFRAME_EXT_INLINE U4 mask(U4 m) { return m; }
/// What a comparison of V4 or U4 gives (a vector of signed 64-bit lanes,
/// whose element type GCC and clang name differently).
template <class M>
  requires(sizeof(M) == sizeof(U4) && !std::is_same_v<M, U4>)
AEROFRAME_EXT_INLINE U4 mask(M m) {
  return reinterpret_cast<U4>(m);
}

/// where m, a; elsewhere b (bit by bit: exact).
template <class V, class M>
AEROFRAME_EXT_INLINE V select(M m, V a, V b) {
  const auto k = mask(m);
  return from_bits((k & bits(a)) | (~k & bits(b)));
}

constexpr std::uint64_t sign_bit = 0x8000000000000000u;

template <class V>
AEROFRAME_EXT_INLINE V abs(V x) {
  return from_bits(bits(x) & ~sign_bit);
}
/// x with its sign flipped where flip has the sign bit.
template <class V, class U>
AEROFRAME_EXT_INLINE V flip(V x, U flip_bits) {
  return from_bits(bits(x) ^ (flip_bits & sign_bit));
}

/// The integer part of x >= 0 (below 2^31), and back.
AEROFRAME_EXT_INLINE std::int32_t to_index(double x) { return static_cast<std::int32_t>(x); }
AEROFRAME_EXT_INLINE I4 to_index(V4 x) { return __builtin_convertvector(x, I4); }
AEROFRAME_EXT_INLINE double to_real(std::int32_t k) { return k; }
AEROFRAME_EXT_INLINE V4 to_real(I4 k) { return __builtin_convertvector(k, V4); }
AEROFRAME_EXT_INLINE std::int32_t min(std::int32_t k, std::int32_t m) { return k < m ? k : m; }
AEROFRAME_EXT_INLINE I4 min(I4 k, std::int32_t m) { return k < m ? k : m; }

/// base[k * stride] for each lane.
AEROFRAME_EXT_INLINE double gather(const double* base, std::int32_t k, int stride) { return base[k * stride]; }
AEROFRAME_EXT_INLINE V4 gather(const double* base, I4 k, int stride) {
  return V4{base[k[0] * stride], base[k[1] * stride], base[k[2] * stride], base[k[3] * stride]};
}

/// The four doubles at base + 4 k, for each lane: row[j] is the j-th of
/// them (a 4 x 4 transpose of the four rows, fewer operations than four
/// gathers).
AEROFRAME_EXT_INLINE void gather4(const double* base, std::int32_t k, double (&row)[4]) {
  for (int j = 0; j < 4; ++j) row[j] = base[4 * k + j];
}
AEROFRAME_EXT_INLINE void gather4(const double* base, I4 k, V4 (&row)[4]) {
  V4 r[4];
  for (int i = 0; i < 4; ++i) __builtin_memcpy(&r[i], base + 4 * k[i], sizeof(V4));
  // __builtin_shufflevector: GCC (12 and later) and clang alike
  const V4 t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6), t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const V4 t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6), t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  row[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  row[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  row[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  row[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

/// a b + c, fused (one rounding) in the FMA tier, else two roundings;
/// every bound of the kernels holds for both.  Written out because the
/// library is compiled with -ffp-contract=off (the error-free
/// transformations need their products as written), so the compiler fuses
/// nothing by itself.  The vector form fuses lane by lane: the compiler
/// makes one vector instruction of the four.
template <bool Fma>
AEROFRAME_EXT_INLINE double mul_add(double a, double b, double c) {
  if constexpr (Fma) {
    return __builtin_fma(a, b, c);
  } else {
    return a * b + c;
  }
}
template <bool Fma>
AEROFRAME_EXT_INLINE V4 mul_add(V4 a, V4 b, V4 c) {
  if constexpr (Fma) {
    // One instruction, written as such: the intrinsic would need the FMA
    // target on every function it is inlined through, and the compiler
    // makes four scalar ones of the lane-by-lane __builtin_fma.  Only the
    // FMA tier (compiled for AVX2, rounding.hpp) instantiates this.
#if defined(__clang__)
    // clang (the fuzzing build only) checks the asm outside the AVX2 tier:
    // lane by lane there
    return V4{__builtin_fma(a[0], b[0], c[0]), __builtin_fma(a[1], b[1], c[1]), __builtin_fma(a[2], b[2], c[2]),
              __builtin_fma(a[3], b[3], c[3])};
#else
    asm("vfmadd231pd %t[b], %t[a], %t[c]" : [c] "+v"(c) : [a] "v"(a), [b] "v"(b));
    return c;
#endif
  } else {
    return a * b + c;
  }
}

/// A pair hi + lo (not normalized unless said).
template <class V>
struct Pair {
  V hi, lo;
};

/// a b = hi + lo exactly: the fused multiply-add gives the product's
/// rounding error, else Dekker's split (double_double.hpp).
template <bool Fma, class V>
AEROFRAME_EXT_INLINE Pair<V> two_prod(V a, V b) {
  const V p = a * b;
  if constexpr (Fma) {
    const V e = mul_add<true>(a, b, -p);
    return {p, e};
  } else {
    const V t = 134217729.0 * a, u = 134217729.0 * b;  // 2^27 + 1
    const V ah = t - (t - a), al = a - ah, bh = u - (u - b), bl = b - bh;
    return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
  }
}
/// a + b = hi + lo exactly (Knuth).
template <class V>
AEROFRAME_EXT_INLINE Pair<V> two_sum(V a, V b) {
  const V s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
/// hi + lo normalized, exactly when |hi| >= |lo| or hi = 0.
template <class V>
AEROFRAME_EXT_INLINE Pair<V> fast_two_sum(V hi, V lo) {
  const V s = hi + lo;
  return {s, lo - (s - hi)};
}

}  // namespace aeroframe::extended::lanes

