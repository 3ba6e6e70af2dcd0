// The one place that knows instruction sets: float and int32 lanes (GCC vector extensions), the
// operations that need intrinsics, and the few building blocks several kernels share (the
// transpose of small rows into vectors, RGBA8 quantisation, block rows and the choice of block
// shape). Kernel files include this inside their per-ISA namespace (SHADE_ISA, set by the build
// for each copy of a kernel), so the same algorithm source compiles to scalar, baseline, AVX2 and
// AVX-512 objects that never share a symbol.
// Width: 16 lanes with AVX-512, 8 with AVX2, 4 on baseline builds (SSE2, NEON), 1 in a scalar
// build (SHADE_KERNELS_SCALAR: plain C++, no intrinsic at all).
// No estimates, no fused multiply-adds: every operation here is one IEEE single-precision
// operation, correctly rounded (division and sqrt included), or exact (comparisons, selects,
// conversions, integer arithmetic), so a lane computes the same bits whatever the width and the
// CPU; with the build's -ffp-contract=off (and no -mfma) that makes every kernel's pixels the same
// on every instruction set (README, "The same bytes on every CPU").
#pragma once

#include "core/color.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

#if !defined(SHADE_KERNELS_SCALAR)
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__)
#define SHADE_SIMD_AVX512 1
#endif
#if defined(__AVX2__)
#define SHADE_SIMD_AVX2 1
#endif
#if defined(__SSE2__)
#define SHADE_SIMD_SSE2 1
#endif
#if defined(__ARM_NEON) && defined(__aarch64__)
#define SHADE_SIMD_NEON 1
#endif
#if defined(SHADE_SIMD_SSE2)
#include <immintrin.h>
#elif defined(SHADE_SIMD_NEON)
#include <arm_neon.h>
#endif
#endif

#ifndef SHADE_ISA
#error "SHADE_ISA must name the instruction-set namespace of this kernel object"
#endif

namespace shade::detail::SHADE_ISA {

#if defined(SHADE_KERNELS_SCALAR)
constexpr int kLanes = 1;
#elif defined(SHADE_SIMD_AVX512)
constexpr int kLanes = 16;
#elif defined(SHADE_SIMD_AVX2)
constexpr int kLanes = 8;
#else
constexpr int kLanes = 4;  // one SSE2 / NEON register
#endif

typedef float vf __attribute__((vector_size(kLanes * 4)));
typedef std::int32_t vi __attribute__((vector_size(kLanes * 4)));  // masks: all ones or zero
// Half as many lanes of twice the width (the exact fixed-point and window arithmetic in double),
// and kD-lane float and int32 vectors to convert them to and from (one lane when kLanes is 1).
constexpr int kD = kLanes > 1 ? kLanes / 2 : 1;
typedef double vd __attribute__((vector_size(kD * 8)));
typedef std::int64_t vl __attribute__((vector_size(kD * 8)));  // masks of vd comparisons
typedef float vfh __attribute__((vector_size(kD * 4)));         // kD floats
typedef std::int32_t vih __attribute__((vector_size(kD * 4)));  // kD int32

inline vf splat(float x) { return vf{} + x; }
inline vi splat_i(std::int32_t x) { return vi{} + x; }
inline vf load(const float* p) {
  vf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline vi load_i(const std::int32_t* p) {
  vi v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, vf v) { std::memcpy(p, &v, sizeof v); }
// base[idx[i]] for every lane (idx >= 0).
inline vf gather(const float* base, vi idx) {
#if defined(SHADE_SIMD_AVX512)
  return reinterpret_cast<vf>(_mm512_mask_i32gather_ps(_mm512_setzero_ps(), __mmask16(0xffff), reinterpret_cast<__m512i>(idx), base, 4));
#elif defined(SHADE_SIMD_AVX2)
  return reinterpret_cast<vf>(_mm256_i32gather_ps(base, reinterpret_cast<__m256i>(idx), 4));
#else
  vf v;
  for (int i = 0; i < kLanes; ++i) v[i] = base[idx[i]];
  return v;
#endif
}
inline vi gather_i(const std::int32_t* base, vi idx) {
#if defined(SHADE_SIMD_AVX512)
  return reinterpret_cast<vi>(_mm512_i32gather_epi32(reinterpret_cast<__m512i>(idx), base, 4));
#elif defined(SHADE_SIMD_AVX2)
  return reinterpret_cast<vi>(_mm256_i32gather_epi32(base, reinterpret_cast<__m256i>(idx), 4));
#else
  vi v;
  for (int i = 0; i < kLanes; ++i) v[i] = base[idx[i]];
  return v;
#endif
}
inline void store_i(std::int32_t* p, vi v) { std::memcpy(p, &v, sizeof v); }
// base[idx[i]] and base[idx[i] + 1] for every lane, neighbours in memory: with AVX2 one 64-bit
// load per lane, which on Zen 3 beats two 8-lane gathers (docs/performance.md); elsewhere two
// gathers (kPairLoads false: callers need not look for pairs).
#if defined(SHADE_SIMD_AVX2) && !defined(SHADE_SIMD_AVX512)
constexpr bool kPairLoads = true;
#else
constexpr bool kPairLoads = false;
#endif
inline void gather_pairs_i(const std::int32_t* base, vi idx, vi& first, vi& second) {
#if defined(SHADE_SIMD_AVX2) && !defined(SHADE_SIMD_AVX512)
  alignas(32) std::int32_t at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), reinterpret_cast<__m256i>(idx));
  // Lanes a and b's pairs: (first a, second a, first b, second b).
  const auto two = [&](int a, int b) {
    const __m128d lo = _mm_castsi128_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(base + at[a])));
    return _mm_castpd_ps(_mm_loadh_pd(lo, reinterpret_cast<const double*>(base + at[b])));
  };
  const __m256 l0145 = _mm256_insertf128_ps(_mm256_castps128_ps256(two(0, 1)), two(4, 5), 1);
  const __m256 l2367 = _mm256_insertf128_ps(_mm256_castps128_ps256(two(2, 3)), two(6, 7), 1);
  first = reinterpret_cast<vi>(_mm256_shuffle_ps(l0145, l2367, 0x88));
  second = reinterpret_cast<vi>(_mm256_shuffle_ps(l0145, l2367, 0xdd));
#else
  first = gather_i(base, idx);
  second = gather_i(base, idx + 1);
#endif
}
// table[idx[i]] for every lane from a table of 16 (0 <= idx < 16): register permutes where the
// ISA has them (cheaper than a gather's memory accesses).
inline vi lookup16(const std::int32_t* table, vi idx) {
#if defined(SHADE_SIMD_AVX512)
  return reinterpret_cast<vi>(_mm512_permutexvar_epi32(reinterpret_cast<__m512i>(idx), _mm512_loadu_si512(table)));
#elif defined(SHADE_SIMD_AVX2)
  const __m256i i = reinterpret_cast<__m256i>(idx);
  const __m256i lo = _mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(table)), i);
  const __m256i hi = _mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(table + 8)), i);
  return reinterpret_cast<vi>(_mm256_blendv_epi8(lo, hi, _mm256_cmpgt_epi32(i, _mm256_set1_epi32(7))));
#else
  vi v;
  for (int k = 0; k < kLanes; ++k) v[k] = table[idx[k]];
  return v;
#endif
}
inline vf select(vi mask, vf a, vf b) { return mask ? a : b; }
inline vi select_i(vi mask, vi a, vi b) { return mask ? a : b; }
inline vf min(vf a, vf b) { return a < b ? a : b; }
inline vf max(vf a, vf b) { return a > b ? a : b; }
// Clamp to [0, 1] with NaN going to 0 (as the scalar path's comparisons do).
inline vf clamp01(vf a) { return select(a > 0.0f, select(a < 1.0f, a, splat(1.0f)), splat(0.0f)); }
inline vf lane_index() {
  vf v;
  for (int i = 0; i < kLanes; ++i) v[i] = float(i);
  return v;
}
inline vi lane_index_i() {
  vi v;
  for (int i = 0; i < kLanes; ++i) v[i] = i;
  return v;
}

inline vf sqrt(vf a) {
#if defined(SHADE_SIMD_AVX512)
  return reinterpret_cast<vf>(_mm512_sqrt_ps(reinterpret_cast<__m512>(a)));
#elif defined(SHADE_SIMD_AVX2)
  return reinterpret_cast<vf>(_mm256_sqrt_ps(reinterpret_cast<__m256>(a)));
#elif defined(SHADE_SIMD_SSE2)
  return reinterpret_cast<vf>(_mm_sqrt_ps(reinterpret_cast<__m128>(a)));
#elif defined(SHADE_SIMD_NEON)
  return reinterpret_cast<vf>(vsqrtq_f32(reinterpret_cast<float32x4_t>(a)));
#else
  vf r;
  for (int i = 0; i < kLanes; ++i) r[i] = __builtin_sqrtf(a[i]);
  return r;
#endif
}

inline vi to_int_trunc(vf a) { return __builtin_convertvector(a, vi); }
inline vf to_float(vi a) { return __builtin_convertvector(a, vf); }
inline vf floor(vf a) {
  vf t = to_float(to_int_trunc(a));
  return select(t > a, t - 1.0f, t);  // |a| < 2^31 expected
}
// floorf and ceilf lane by lane, for any float (NaN, infinities and |a| >= 2^31 included).
inline vf floor_exact(vf a) {
#if defined(SHADE_SIMD_AVX512)
  return reinterpret_cast<vf>(_mm512_roundscale_ps(reinterpret_cast<__m512>(a), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
#elif defined(SHADE_SIMD_AVX2)
  return reinterpret_cast<vf>(_mm256_round_ps(reinterpret_cast<__m256>(a), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
#else
  vf r;
  for (int i = 0; i < kLanes; ++i) r[i] = __builtin_floorf(a[i]);
  return r;
#endif
}
inline vf ceil_exact(vf a) {
#if defined(SHADE_SIMD_AVX512)
  return reinterpret_cast<vf>(_mm512_roundscale_ps(reinterpret_cast<__m512>(a), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
#elif defined(SHADE_SIMD_AVX2)
  return reinterpret_cast<vf>(_mm256_round_ps(reinterpret_cast<__m256>(a), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
#else
  vf r;
  for (int i = 0; i < kLanes; ++i) r[i] = __builtin_ceilf(a[i]);
  return r;
#endif
}
// One bit per lane of a mask.
inline unsigned bits(vi m) {
#if defined(SHADE_SIMD_AVX512)
  return _mm512_movepi32_mask(reinterpret_cast<__m512i>(m));
#elif defined(SHADE_SIMD_AVX2)
  return unsigned(_mm256_movemask_ps(reinterpret_cast<__m256>(m)));
#elif defined(SHADE_SIMD_SSE2)
  return unsigned(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
#else
  unsigned b = 0;
  for (int i = 0; i < kLanes; ++i) b |= (m[i] ? 1u : 0u) << i;
  return b;
#endif
}
inline bool any(vi m) { return bits(m) != 0; }
// The same for the kD lanes of a vd comparison.
inline unsigned bits_d(vl m) {
#if defined(SHADE_SIMD_AVX512)
  return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m));
#elif defined(SHADE_SIMD_AVX2)
  return unsigned(_mm256_movemask_pd(reinterpret_cast<__m256d>(m)));
#elif defined(SHADE_SIMD_SSE2)
  return unsigned(_mm_movemask_pd(reinterpret_cast<__m128d>(m)));
#else
  unsigned b = 0;
  for (int i = 0; i < kD; ++i) b |= (m[i] ? 1u : 0u) << i;
  return b;
#endif
}

// Blocks of pixels: the lanes as BW columns by kLanes / BW rows, row r in lanes
// [r * BW, (r + 1) * BW). load_rows reads `rows` rows of BW values, `stride` elements apart
// (the other lanes are 0 and their memory is not touched); store_rows writes `rows` rows.
template <int BW> inline vf load_rows(const float* p, std::ptrdiff_t stride, int rows) {
  static_assert(kLanes % BW == 0);
  if constexpr (BW == kLanes) {
    (void)stride;
    (void)rows;
    return load(p);
  } else {
#if defined(SHADE_SIMD_AVX512)
    if constexpr (BW == 8) {
      const __m256 lo = _mm256_loadu_ps(p);
      const __m256 hi = rows > 1 ? _mm256_loadu_ps(p + stride) : _mm256_setzero_ps();
      return reinterpret_cast<vf>(_mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1));
    } else if constexpr (BW == 4) {
      const __m128 z = _mm_setzero_ps();
      const __m128 r0 = _mm_loadu_ps(p);
      const __m128 r1 = rows > 1 ? _mm_loadu_ps(p + stride) : z;
      const __m128 r2 = rows > 2 ? _mm_loadu_ps(p + 2 * stride) : z;
      const __m128 r3 = rows > 3 ? _mm_loadu_ps(p + 3 * stride) : z;
      __m512 v = _mm512_castps128_ps512(r0);
      v = _mm512_insertf32x4(v, r1, 1);
      v = _mm512_insertf32x4(v, r2, 2);
      v = _mm512_insertf32x4(v, r3, 3);
      return reinterpret_cast<vf>(v);
    }
#elif defined(SHADE_SIMD_AVX2)
    if constexpr (BW == 4) {
      const __m128 r0 = _mm_loadu_ps(p);
      const __m128 r1 = rows > 1 ? _mm_loadu_ps(p + stride) : _mm_setzero_ps();
      return reinterpret_cast<vf>(_mm256_insertf128_ps(_mm256_castps128_ps256(r0), r1, 1));
    }
#endif
    vf v{};
    for (int r = 0; r < rows; ++r) std::memcpy(reinterpret_cast<float*>(&v) + r * BW, p + r * stride, BW * sizeof(float));
    return v;
  }
}

template <int BW> inline void store_rows(float* p, std::ptrdiff_t stride, int rows, vf v) {
  if constexpr (BW == kLanes) {
    (void)stride;
    (void)rows;
    store(p, v);
  } else {
#if defined(SHADE_SIMD_AVX512)
    const __m512 x = reinterpret_cast<__m512>(v);
    if constexpr (BW == 8) {
      _mm256_storeu_ps(p, _mm512_castps512_ps256(x));
      if (rows > 1) _mm256_storeu_ps(p + stride, _mm512_extractf32x8_ps(x, 1));
      return;
    } else if constexpr (BW == 4) {
      _mm_storeu_ps(p, _mm512_castps512_ps128(x));
      if (rows > 1) _mm_storeu_ps(p + stride, _mm512_extractf32x4_ps(x, 1));
      if (rows > 2) _mm_storeu_ps(p + 2 * stride, _mm512_extractf32x4_ps(x, 2));
      if (rows > 3) _mm_storeu_ps(p + 3 * stride, _mm512_extractf32x4_ps(x, 3));
      return;
    }
#elif defined(SHADE_SIMD_AVX2)
    if constexpr (BW == 4) {
      const __m256 x = reinterpret_cast<__m256>(v);
      _mm_storeu_ps(p, _mm256_castps256_ps128(x));
      if (rows > 1) _mm_storeu_ps(p + stride, _mm256_extractf128_ps(x, 1));
      return;
    }
#endif
    for (int r = 0; r < rows; ++r) std::memcpy(p + r * stride, reinterpret_cast<const float*>(&v) + r * BW, BW * sizeof(float));
  }
}

// The same for int32 lanes (RGBA8 pixels), bit for bit.
template <int BW> inline vi load_rows_i(const std::int32_t* p, std::ptrdiff_t stride, int rows) {
  float* f = reinterpret_cast<float*>(const_cast<std::int32_t*>(p));
  return reinterpret_cast<vi>(load_rows<BW>(f, stride, rows));
}
template <int BW> inline void store_rows_i(std::int32_t* p, std::ptrdiff_t stride, int rows, vi v) {
  store_rows<BW>(reinterpret_cast<float*>(p), stride, rows, reinterpret_cast<vf>(v));
}

// log2 for x > 0 (finite): exponent plus a polynomial in the mantissa, |error| < 1e-6. The
// division is the correctly rounded one, not a reciprocal estimate (_mm_rcp_ps and its kin give
// other bits on each instruction set and CPU vendor): see the top of this file.
inline vf log2(vf x) {
  vi bits_x = reinterpret_cast<vi>(x);
  vi e = ((bits_x >> 23) & 0xff) - 127;
  vf m = reinterpret_cast<vf>((bits_x & 0x007fffff) | 0x3f800000);  // [1, 2)
  // Move m to [sqrt(1/2), sqrt(2)) for a symmetric series.
  vi big = m > 1.41421356f;
  m = select(big, m * 0.5f, m);
  e = select_i(big, e + 1, e);
  const vf t = (m - 1.0f) / (m + 1.0f);  // m + 1 in [1.7, 2.5]
  const vf t2 = t * t;
  // 2 atanh(t) / ln 2 = log2(m); series to t^11, evaluated in pairs (Estrin's scheme: a
  // shorter chain of dependent operations than Horner's).
  const vf t4 = t2 * t2;
  const vf q01 = 2.0f + t2 * (2.0f / 3.0f), q23 = 2.0f / 5.0f + t2 * (2.0f / 7.0f);
  const vf q45 = 2.0f / 9.0f + t2 * (2.0f / 11.0f);
  const vf p = q01 + t4 * (q23 + t4 * q45);
  return to_float(e) + p * t * 1.44269504088896341f;
}

// 2^y, y clamped to [-126, 127]: the nearest integer goes to the exponent, the rest
// (in [-0.5, 0.5]) to a Taylor polynomial of degree 7 (relative error < 1e-8).
inline vf exp2(vf y) {
  y = min(max(y, splat(-126.0f)), splat(127.0f));
  const vf n = floor(y + 0.5f);
  const vf f = y - n;
  // Estrin's scheme, as in log2.
  const vf f2 = f * f, f4 = f2 * f2;
  const vf q01 = 1.0f + f * 6.931471805599453e-01f, q23 = 2.402265069591007e-01f + f * 5.550410866482158e-02f;
  const vf q45 = 9.618129107628477e-03f + f * 1.3333558146428443e-03f;
  const vf q67 = 1.5403530393381608e-04f + f * 1.525273380405984e-05f;
  const vf p = (q01 + f2 * q23) + f4 * (q45 + f2 * q67);
  const vi e = (to_int_trunc(n) + 127) << 23;
  return p * reinterpret_cast<vf>(e);
}

// core/lod_log2.hpp's lod_log2, lane by lane the same operations (so the same bits): texturing's
// level of detail.
inline vf lod_log2(vf x) {
  const vi small = ~(x >= 1.17549435e-38f), nan = x != x, huge = x > 3.40282347e38f;
  const vf safe = select(small | huge | nan, splat(1.0f), x);
  const vi bits_x = reinterpret_cast<vi>(safe);
  vi e = ((bits_x >> 23) & 0xff) - 127;
  vf m = reinterpret_cast<vf>((bits_x & 0x007fffff) | 0x3f800000);
  const vi big = m > 1.41421356f;
  m = select(big, m * 0.5f, m);
  e = select_i(big, e + 1, e);
  const vf t = (m - 1.0f) / (m + 1.0f);
  const vf t2 = t * t;
  const vf t4 = t2 * t2;
  const vf q01 = 2.0f + t2 * (2.0f / 3.0f), q23 = 2.0f / 5.0f + t2 * (2.0f / 7.0f);
  const vf q45 = 2.0f / 9.0f + t2 * (2.0f / 11.0f);
  const vf p = q01 + t4 * (q23 + t4 * q45);
  const vf r = to_float(e) + p * t * 1.44269504088896341f;
  return select(nan, x, select(huge, splat(1e30f), select(small, splat(-1e30f), r)));
}

// x^e for x >= 0 and a whole exponent e >= 0 the same for every lane, by squaring (as many
// multiplies as e has bits, and its set bits: a few ulp from the correctly rounded power, and
// several times cheaper than exp2(e log2 x)). 0^0 = 1, 0^e = 0.
inline vf pow_int(vf x, int e) {
  vf r = splat(1.0f);
  for (vf b = x; e != 0; e >>= 1) {
    if (e & 1) r *= b;
    if (e > 1) b *= b;
  }
  return r;
}

// x^e for x >= 0, e >= 0, with 0^0 = 1 and 0^e = 0 (as the scalar std::pow).
inline vf pow(vf x, vf e) {
  const vf r = exp2(e * log2(max(x, splat(1e-30f))));
  return select(e == 0.0f, splat(1.0f), select(x > 0.0f, r, splat(0.0f)));
}

// A vector stored past the caches (non-temporal), to memory aligned to a vector; stream_fence()
// orders such stores before the stores that follow.
inline void stream_store_i(std::int32_t* p, vi v) {
#if defined(SHADE_SIMD_AVX512)
  _mm512_stream_si512(reinterpret_cast<__m512i*>(p), reinterpret_cast<__m512i>(v));
#elif defined(SHADE_SIMD_AVX2)
  _mm256_stream_si256(reinterpret_cast<__m256i*>(p), reinterpret_cast<__m256i>(v));
#elif defined(SHADE_SIMD_SSE2)
  _mm_stream_si128(reinterpret_cast<__m128i*>(p), reinterpret_cast<__m128i>(v));
#else
  store_i(p, v);
#endif
}
inline void stream_fence() {
#if defined(SHADE_SIMD_SSE2)
  _mm_sfence();
#else
  __atomic_thread_fence(__ATOMIC_SEQ_CST);
#endif
}

// ---------------------------------------------------------------------------------------------
// Shared building blocks.

// Exact floor of integral-valued or dyadic doubles well inside the int64 range.
inline vd floor_d(vd a) {
#if defined(SHADE_SIMD_AVX512)
  const vd t = __builtin_convertvector(__builtin_convertvector(a, vl), vd);  // truncated
  return t > a ? t - 1.0 : t;
#elif defined(SHADE_SIMD_AVX2)
  return reinterpret_cast<vd>(_mm256_floor_pd(reinterpret_cast<__m256d>(a)));
#else
  vd r;
  for (int i = 0; i < kD; ++i) r[i] = __builtin_floor(a[i]);
  return r;
#endif
}

#if defined(SHADE_SIMD_SSE2)
// The first 4 floats of each of 4 rows as 4 vectors of 4 (lane j of out[c] is rows[j][c]).
inline void transpose4x4(const float* const* rows, __m128 out[4]) {
  __m128 r0 = _mm_loadu_ps(rows[0]), r1 = _mm_loadu_ps(rows[1]), r2 = _mm_loadu_ps(rows[2]), r3 = _mm_loadu_ps(rows[3]);
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  out[0] = r0;
  out[1] = r1;
  out[2] = r2;
  out[3] = r3;
}
#endif

#if defined(SHADE_SIMD_AVX2)
// The first 4 floats of each of 8 rows as 4 vectors of 8 (lane j of out[c] is rows[j][c]):
// rows j and j + 4 share a register, then the 4 x 4 transpose in each 128-bit half.
inline void transpose8x4(const float* const* rows, __m256 out[4]) {
  __m256 r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(rows[i])), _mm_loadu_ps(rows[i + 4]), 1);
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  out[0] = _mm256_shuffle_ps(t0, t2, 0x44);
  out[1] = _mm256_shuffle_ps(t0, t2, 0xee);
  out[2] = _mm256_shuffle_ps(t1, t3, 0x44);
  out[3] = _mm256_shuffle_ps(t1, t3, 0xee);
}
#endif

// The first 4 floats of each of kD rows as 4 vectors of kD lanes (lane j of out[c] is
// rows[j][c]): the window position at the start of a vertex record, or a clip position. Loads
// and shuffles: building vectors from scalars stored to memory would stall on store forwarding.
inline void transpose_rows4(const float* const* rows, vfh out[4]) {
#if defined(SHADE_SIMD_AVX512)
  __m256 r[4];
  transpose8x4(rows, r);
  for (int c = 0; c < 4; ++c) out[c] = reinterpret_cast<vfh>(r[c]);
#elif defined(SHADE_SIMD_AVX2)
  __m128 r[4];
  transpose4x4(rows, r);
  for (int c = 0; c < 4; ++c) out[c] = reinterpret_cast<vfh>(r[c]);
#else
  for (int c = 0; c < 4; ++c)
    for (int j = 0; j < kD; ++j) std::memcpy(reinterpret_cast<float*>(&out[c]) + j, rows[j] + c, sizeof(float));
#endif
}

// The same for kLanes rows into full vectors (lane j of out[c] is rows[j][c]): per-lane records
// (each lane's triangle) as vectors. AVX-512: rows j, j + 4, j + 8 and j + 12 share a register.
inline void transpose_columns4(const float* const* rows, vf out[4]) {
#if defined(SHADE_SIMD_AVX512)
  __m512 r[4];
  for (int i = 0; i < 4; ++i) {
    __m512 v = _mm512_castps128_ps512(_mm_loadu_ps(rows[i]));
    v = _mm512_insertf32x4(v, _mm_loadu_ps(rows[i + 4]), 1);
    v = _mm512_insertf32x4(v, _mm_loadu_ps(rows[i + 8]), 2);
    r[i] = _mm512_insertf32x4(v, _mm_loadu_ps(rows[i + 12]), 3);
  }
  const __m512 t0 = _mm512_unpacklo_ps(r[0], r[1]), t1 = _mm512_unpackhi_ps(r[0], r[1]);
  const __m512 t2 = _mm512_unpacklo_ps(r[2], r[3]), t3 = _mm512_unpackhi_ps(r[2], r[3]);
  out[0] = reinterpret_cast<vf>(_mm512_shuffle_ps(t0, t2, 0x44));
  out[1] = reinterpret_cast<vf>(_mm512_shuffle_ps(t0, t2, 0xee));
  out[2] = reinterpret_cast<vf>(_mm512_shuffle_ps(t1, t3, 0x44));
  out[3] = reinterpret_cast<vf>(_mm512_shuffle_ps(t1, t3, 0xee));
#elif defined(SHADE_SIMD_AVX2)
  __m256 r[4];
  transpose8x4(rows, r);
  for (int c = 0; c < 4; ++c) out[c] = reinterpret_cast<vf>(r[c]);
#elif defined(SHADE_SIMD_SSE2)
  __m128 r[4];
  transpose4x4(rows, r);
  for (int c = 0; c < 4; ++c) out[c] = reinterpret_cast<vf>(r[c]);
#else
  for (int c = 0; c < 4; ++c)
    for (int j = 0; j < kLanes; ++j) std::memcpy(reinterpret_cast<float*>(&out[c]) + j, rows[j] + c, sizeof(float));
#endif
}

// RGBA8 quantisation, lane by lane exactly core/color.hpp's unorm8(): clamp to [0, 1] (NaN to
// 0), then truncate c * 255 + 0.5.
inline vi unorm8(vf c) { return to_int_trunc(clamp01(c) * 255.0f + 0.5f); }
__attribute__((always_inline)) inline vi pack_rgba8(vf r, vf g, vf b, vf a) { return unorm8(r) | (unorm8(g) << 8) | (unorm8(b) << 16) | (unorm8(a) << 24); }

// Blocks of a rectangle: the widths this ISA draws blocks in (BW columns by kLanes / BW rows),
// and the one that covers a w x h rectangle in fewest blocks (ties: the wider). `draw` is called
// with std::integral_constant<int, BW>.
constexpr int blocks(int w, int h, int bw) { return ((w + bw - 1) / bw) * ((h + kLanes / bw - 1) / (kLanes / bw)); }
template <class Draw> inline void with_block_width(int w, int h, Draw&& draw) {
  if constexpr (kLanes == 16) {
    const int b16 = blocks(w, h, 16), b8 = blocks(w, h, 8), b4 = blocks(w, h, 4);
    if (b16 <= b8 && b16 <= b4) return draw(std::integral_constant<int, 16>{});
    if (b8 <= b4) return draw(std::integral_constant<int, 8>{});
    return draw(std::integral_constant<int, 4>{});
  } else if constexpr (kLanes == 8) {
    if (blocks(w, h, 8) <= blocks(w, h, 4)) return draw(std::integral_constant<int, 8>{});
    return draw(std::integral_constant<int, 4>{});
  } else {
    (void)w;
    (void)h;
    return draw(std::integral_constant<int, kLanes>{});
  }
}

}  // namespace shade::detail::SHADE_ISA
