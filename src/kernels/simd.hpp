// The one place that knows instruction sets: float and int32 lanes (GCC vector extensions) and
// the few operations that need intrinsics. Kernel files include this inside their per-ISA
// namespace (SHADE_ISA, set by the build for each copy of a kernel), so the same algorithm
// source compiles to baseline, AVX2 and AVX-512 objects that never share a symbol.
// Width: 16 lanes with AVX-512, 8 with AVX2, 4 on baseline builds (SSE2, NEON).
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#elif defined(__ARM_NEON)
#include <arm_neon.h>
#endif

#ifndef SHADE_ISA
#error "SHADE_ISA must name the instruction-set namespace of this kernel object"
#endif

namespace shade::detail::SHADE_ISA {

#if defined(__AVX512F__)
constexpr int kLanes = 16;
#elif defined(__AVX__)
constexpr int kLanes = 8;
#else
constexpr int kLanes = 4;  // one SSE2 / NEON register
#endif

typedef float vf __attribute__((vector_size(kLanes * 4)));
typedef std::int32_t vi __attribute__((vector_size(kLanes * 4)));  // masks: all ones or zero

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
inline void store_i(std::int32_t* p, vi v) { std::memcpy(p, &v, sizeof v); }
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
#if defined(__AVX512F__)
  return reinterpret_cast<vf>(_mm512_sqrt_ps(reinterpret_cast<__m512>(a)));
#elif defined(__AVX__)
  return reinterpret_cast<vf>(_mm256_sqrt_ps(reinterpret_cast<__m256>(a)));
#elif defined(__SSE2__)
  return reinterpret_cast<vf>(_mm_sqrt_ps(reinterpret_cast<__m128>(a)));
#elif defined(__ARM_NEON) && defined(__aarch64__)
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
// One bit per lane of a mask.
inline unsigned bits(vi m) {
#if defined(__AVX512F__)
  return _mm512_movepi32_mask(reinterpret_cast<__m512i>(m));
#elif defined(__AVX__)
  return unsigned(_mm256_movemask_ps(reinterpret_cast<__m256>(m)));
#elif defined(__SSE2__)
  return unsigned(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
#else
  unsigned b = 0;
  for (int i = 0; i < kLanes; ++i) b |= (m[i] ? 1u : 0u) << i;
  return b;
#endif
}
inline bool any(vi m) { return bits(m) != 0; }

// log2 for x > 0 (finite): exponent plus a polynomial in the mantissa, |error| < 1e-6.
inline vf log2(vf x) {
  vi bits_x = reinterpret_cast<vi>(x);
  vi e = ((bits_x >> 23) & 0xff) - 127;
  vf m = reinterpret_cast<vf>((bits_x & 0x007fffff) | 0x3f800000);  // [1, 2)
  // Move m to [sqrt(1/2), sqrt(2)) for a symmetric series.
  vi big = m > 1.41421356f;
  m = select(big, m * 0.5f, m);
  e = select_i(big, e + 1, e);
  const vf t = (m - 1.0f) / (m + 1.0f);
  const vf t2 = t * t;
  // 2 atanh(t) / ln 2 = log2(m); series to t^11.
  vf p = splat(2.0f / 11.0f);
  p = p * t2 + 2.0f / 9.0f;
  p = p * t2 + 2.0f / 7.0f;
  p = p * t2 + 2.0f / 5.0f;
  p = p * t2 + 2.0f / 3.0f;
  p = p * t2 + 2.0f;
  return to_float(e) + p * t * 1.44269504088896341f;
}

// 2^y, y clamped to [-126, 127]: the nearest integer goes to the exponent, the rest
// (in [-0.5, 0.5]) to a Taylor polynomial of degree 7 (relative error < 1e-8).
inline vf exp2(vf y) {
  y = min(max(y, splat(-126.0f)), splat(127.0f));
  const vf n = floor(y + 0.5f);
  const vf f = y - n;
  vf p = splat(1.525273380405984e-05f);
  p = p * f + 1.5403530393381608e-04f;
  p = p * f + 1.3333558146428443e-03f;
  p = p * f + 9.618129107628477e-03f;
  p = p * f + 5.550410866482158e-02f;
  p = p * f + 2.402265069591007e-01f;
  p = p * f + 6.931471805599453e-01f;
  p = p * f + 1.0f;
  const vi e = (to_int_trunc(n) + 127) << 23;
  return p * reinterpret_cast<vf>(e);
}

// x^e for x >= 0, e >= 0, with 0^0 = 1 and 0^e = 0 (as the scalar std::pow).
inline vf pow(vf x, vf e) {
  const vf r = exp2(e * log2(max(x, splat(1e-30f))));
  return select(e == 0.0f, splat(1.0f), select(x > 0.0f, r, splat(0.0f)));
}

}  // namespace shade::detail::SHADE_ISA
