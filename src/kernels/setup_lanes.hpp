// The in-tile triangle setup of setup/setup.cpp for several triangles of one draw at once, one
// triangle per double lane (8 with AVX-512, 4 with AVX2, 2 on baseline builds), shared by the
// setup kernel (setup_kernel.cpp: every triangle to a TriangleSetup) and the triangle kernel
// (raster_kernel.cpp: small triangles drawn straight from the lanes, without one). Included by
// kernel sources only, inside nothing (it opens the per-ISA namespace itself, as simd.hpp does).
//
// Bit-identical to setup_triangle() from window vertices: the fixed-point edge arithmetic,
// which setup.cpp does in int64, is done here in double, where it is exact (an unclipped vertex
// is inside the guard band, |X|, |Y| < 2^24 subpixels, so every product and sum below stays
// under 2^53), and the plane arithmetic is the same double operations in the same order. The
// tests hold it to setup_triangle().
#pragma once

#include "core/arena.hpp"
#include "kernels/kernels.hpp"
#include "kernels/simd.hpp"
#include "setup/setup.hpp"

#include <algorithm>
#include <new>

namespace shade::detail::SHADE_ISA {

namespace {

inline vd splat_d(double x) { return vd{} + x; }
inline vd sel(vl m, vd a, vd b) { return m ? a : b; }

// Exact floor of integral-valued or dyadic doubles well inside the int64 range.
inline vd floor_d(vd a) {
#if defined(__AVX512DQ__)
  const vd t = __builtin_convertvector(__builtin_convertvector(a, vl), vd);  // truncated
  return t > a ? t - 1.0 : t;
#elif defined(__AVX__)
  return reinterpret_cast<vd>(_mm256_floor_pd(reinterpret_cast<__m256d>(a)));
#else
  vd r;
  for (int i = 0; i < kD; ++i) r[i] = __builtin_floor(a[i]);
  return r;
#endif
}

inline vd vmin(vd a, vd b) { return a < b ? a : b; }
inline vd vmax(vd a, vd b) { return a > b ? a : b; }

// Up to kD triangles set up, field by field in small arrays (lane j of each is triangle j).
struct Lanes {
  const float* rec[3][kD];  // the vertices' setup records, as given
  alignas(64) std::int64_t c[3][kD];
  alignas(64) std::int32_t a[3][kD], b[3][kD], owns[3][kD], X[3][kD], Y[3][kD], bounds[4][kD];
  // Edge coefficients within |c| < 2^30, |a|, |b| < 2^14 (see raster_kernel.cpp): the edges are
  // int32 at every pixel of the framebuffer.
  alignas(64) std::int32_t fits[kD];
  std::int32_t front[kD], ccw[kD];
  // Planes: [0] at the origin, [1] per pixel in x, [2] per pixel in y.
  alignas(64) float zp[3][kD], ip[3][kD], b1p[3][kD], b2p[3][kD];
};

// Sets up `count` (<= kD) triangles; false when one of them would be rejected (binning lets
// through only triangles whose bounds hold a pixel centre, so this is rare).
inline bool compute_lanes(const DrawState& st, const std::uint32_t* indices, std::size_t index_stride, int count,
                          Lanes& L) {
  // The window positions: lane j's vertex k is the first 16 bytes of rec[k][j] (X, Y as int32,
  // z, 1 / w as float), transposed into vectors (loads and shuffles: building vectors from
  // scalars stored to memory would stall on store forwarding).
  for (int j = 0; j < kD; ++j) {
    const std::uint32_t* idx = indices + std::size_t(j < count ? j : 0) * index_stride;
    for (int k = 0; k < 3; ++k) L.rec[k][j] = record_of(st, idx[k]);
  }
  vd vx[3], vy[3], vz[3], vw[3];
  for (int k = 0; k < 3; ++k) {
#if defined(__AVX512F__)
    __m256 r[4];
    for (int i = 0; i < 4; ++i)
      r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(L.rec[k][i])), _mm_loadu_ps(L.rec[k][i + 4]), 1);
    const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    typedef std::int32_t v8i __attribute__((vector_size(32)));
    typedef float v8f __attribute__((vector_size(32)));
    vx[k] = __builtin_convertvector(reinterpret_cast<v8i>(_mm256_shuffle_ps(t0, t2, 0x44)), vd);
    vy[k] = __builtin_convertvector(reinterpret_cast<v8i>(_mm256_shuffle_ps(t0, t2, 0xee)), vd);
    vz[k] = __builtin_convertvector(reinterpret_cast<v8f>(_mm256_shuffle_ps(t1, t3, 0x44)), vd);
    vw[k] = __builtin_convertvector(reinterpret_cast<v8f>(_mm256_shuffle_ps(t1, t3, 0xee)), vd);
#elif defined(__AVX__)
    __m128 r0 = _mm_loadu_ps(L.rec[k][0]), r1 = _mm_loadu_ps(L.rec[k][1]);
    __m128 r2 = _mm_loadu_ps(L.rec[k][2]), r3 = _mm_loadu_ps(L.rec[k][3]);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    typedef std::int32_t v4i __attribute__((vector_size(16)));
    typedef float v4f __attribute__((vector_size(16)));
    vx[k] = __builtin_convertvector(reinterpret_cast<v4i>(r0), vd);
    vy[k] = __builtin_convertvector(reinterpret_cast<v4i>(r1), vd);
    vz[k] = __builtin_convertvector(reinterpret_cast<v4f>(r2), vd);
    vw[k] = __builtin_convertvector(reinterpret_cast<v4f>(r3), vd);
#else
    for (int j = 0; j < kD; ++j) {
      const WindowVertex w = record_window(L.rec[k][j]);
      vx[k][j] = w.X;
      vy[k][j] = w.Y;
      vz[k][j] = w.z;
      vw[k][j] = w.inv_w;
    }
#endif
  }
  const vd xa = vx[0], xb = vx[1], xc = vx[2];
  const vd ya = vy[0], yb = vy[1], yc = vy[2];

  // triangle_bounds(): area, facing, culling, pixel bounds.
  const vd area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya);
  const vl ccw = area > 0.0;
  const vl front = st.front_is_ccw ? ccw : ~ccw;
  vl rejected = area == 0.0;
  if (st.cull_front) rejected |= front;
  if (st.cull_back) rejected |= ~front;
  const Rect& r = st.raster_rect;
  constexpr double kInvSub = 1.0 / kSubpixels;
  const vd x0 = vmax(floor_d((vmin(xa, vmin(xb, xc)) + double(kSubpixels / 2 - 1)) * kInvSub), splat_d(r.x));
  const vd y0 = vmax(floor_d((vmin(ya, vmin(yb, yc)) + double(kSubpixels / 2 - 1)) * kInvSub), splat_d(r.y));
  const vd x1 = vmin(floor_d((vmax(xa, vmax(xb, xc)) - double(kSubpixels / 2)) * kInvSub) + 1.0, splat_d(r.x + r.width));
  const vd y1 = vmin(floor_d((vmax(ya, vmax(yb, yc)) - double(kSubpixels / 2)) * kInvSub) + 1.0, splat_d(r.y + r.height));
  rejected |= ~(x0 < x1) | ~(y0 < y1);
  for (int j = 0; j < count; ++j)
    if (rejected[j]) return false;

  // Counter-clockwise order: vertices 1 and 2 swap in a clockwise triangle.
  const vd x[3] = {xa, sel(ccw, xb, xc), sel(ccw, xc, xb)};
  const vd y[3] = {ya, sel(ccw, yb, yc), sel(ccw, yc, yb)};
  const vd zv[3] = {vz[0], sel(ccw, vz[1], vz[2]), sel(ccw, vz[2], vz[1])};
  const vd wv[3] = {vw[0], sel(ccw, vw[1], vw[2]), sel(ccw, vw[2], vw[1])};
  const vd area2 = sel(ccw, area, -area);
  const vd inv_area = 1.0 / area2;

  // Results are converted a vector at a time into the small arrays (converting lane by lane
  // would cost a few instructions a field).
  auto put_i = [](std::int32_t* to, vd v) {
    const vih w = __builtin_convertvector(v, vih);
    std::memcpy(to, &w, sizeof w);
  };
  auto put_mask = [](std::int32_t* to, vl m) {
    const vih w = __builtin_convertvector(m, vih);
    std::memcpy(to, &w, sizeof w);
  };
  auto put_f = [](float* to, vd v) {
    const vfh w = __builtin_convertvector(v, vfh);
    std::memcpy(to, &w, sizeof w);
  };
  put_i(L.bounds[0], x0);
  put_i(L.bounds[1], y0);
  put_i(L.bounds[2], x1);
  put_i(L.bounds[3], y1);
  put_mask(L.front, front);
  put_mask(L.ccw, ccw);
  vd lambda0[3], lambda_dx[3], lambda_dy[3];
  constexpr double half = kSubpixels / 2;
  constexpr double kC = double(1 << 30), kAB = double(1 << 14);
  vl fits = area == area;  // all ones
  for (int k = 0; k < 3; ++k) {
    const int i = k == 2 ? 0 : k + 1, jj = k == 0 ? 2 : k - 1;
    const vd dx = x[jj] - x[i], dy = y[jj] - y[i];
    const vl own = (dy < 0.0) | ((dy == 0.0) & (dx > 0.0));
    const vd cprime = dx * (half - y[i]) - dy * (half - x[i]);
    const vd q = floor_d(cprime * kInvSub);
    const vd rem = cprime - q * double(kSubpixels);
    const vd cd = q + sel((rem > 0.0) | own, splat_d(1.0), splat_d(0.0));
    const vl ck = __builtin_convertvector(cd, vl);
    std::memcpy(L.c[k], &ck, sizeof ck);
    fits &= (cd < kC) & (cd > -kC) & (dy < kAB) & (dy > -kAB) & (dx < kAB) & (dx > -kAB);
    put_i(L.a[k], -dy);
    put_i(L.b[k], dx);
    put_i(L.owns[k], sel(own, splat_d(1.0), splat_d(0.0)));
    put_i(L.X[k], x[k]);
    put_i(L.Y[k], y[k]);
    const vd e0 = double(kSubpixels) * (dx * y0 - dy * x0) + cprime;
    lambda0[k] = e0 * inv_area;
    lambda_dx[k] = (-dy * double(kSubpixels)) * inv_area;
    lambda_dy[k] = (dx * double(kSubpixels)) * inv_area;
  }
  put_mask(L.fits, fits);
  auto plane = [&](const vd* value, float (*to)[kD]) {
    put_f(to[0], lambda0[0] * value[0] + lambda0[1] * value[1] + lambda0[2] * value[2]);
    put_f(to[1], lambda_dx[0] * value[0] + lambda_dx[1] * value[1] + lambda_dx[2] * value[2]);
    put_f(to[2], lambda_dy[0] * value[0] + lambda_dy[1] * value[1] + lambda_dy[2] * value[2]);
  };
  auto single = [&](int k, float (*to)[kD]) {
    put_f(to[0], lambda0[k] * wv[k]);
    put_f(to[1], lambda_dx[k] * wv[k]);
    put_f(to[2], lambda_dy[k] * wv[k]);
  };
  plane(zv, L.zp);
  if (st.shading != Shading::Flat) {
    plane(wv, L.ip);
    single(1, L.b1p);
    single(2, L.b2p);
  }
  return true;
}

// Lane j's vertices 1 and 2 in counter-clockwise order.
inline const float* lane_v1(const Lanes& L, int j) { return L.ccw[j] ? L.rec[1][j] : L.rec[2][j]; }
inline const float* lane_v2(const Lanes& L, int j) { return L.ccw[j] ? L.rec[2][j] : L.rec[1][j]; }

// Lane j's flat colour: the provoking vertex's (the last one as given), of the face it shows.
inline const float* lane_flat_color(const DrawState& st, const Lanes& L, int j) {
  const VaryingLayout& VL = st.layout;
  const int color = (!L.front[j] && VL.back_color >= 0) ? VL.back_color : VL.front_color;
  return L.rec[2][j] + 4 + color;
}

// Lane j as setup_triangle() lays a setup out (attributes after the setup), in `arena`.
inline const TriangleSetup* materialize(const DrawState& st, const Lanes& L, int j, FrameArena& arena) {
  const bool is_front = L.front[j] != 0;
  const int face = is_front ? 0 : 1;
  const int n = st.attribute_count[face];
  const int* offsets = st.attribute_offset[face];
  void* memory = arena.allocate(sizeof(TriangleSetup) + 3 * sizeof(float) * std::size_t(n), alignof(TriangleSetup));
  auto* t = new (memory) TriangleSetup;
  float* attr = n ? reinterpret_cast<float*>(static_cast<unsigned char*>(memory) + sizeof(TriangleSetup)) : nullptr;
  t->state = &st;
  t->kind = SetupKind::Triangle;
  t->x0 = L.bounds[0][j];
  t->y0 = L.bounds[1][j];
  t->x1 = L.bounds[2][j];
  t->y1 = L.bounds[3][j];
  t->back_face = !is_front;
  for (int k = 0; k < 3; ++k) {
    t->c[k] = L.c[k][j];
    t->a[k] = L.a[k][j];
    t->b[k] = L.b[k][j];
    t->X[k] = L.X[k][j];
    t->Y[k] = L.Y[k][j];
    t->owns_edge[k] = L.owns[k][j] != 0;
  }
  t->z = Plane{L.zp[0][j], L.zp[1][j], L.zp[2][j]};
  const float* v0 = L.rec[0][j];
  const float* v1 = lane_v1(L, j);
  const float* v2 = lane_v2(L, j);
  t->flat_color = glm::vec4(0.0f);
  if (st.shading == Shading::Flat) {
    t->inv_w = t->bw1 = t->bw2 = Plane{0.0f, 0.0f, 0.0f};
    const float* p = lane_flat_color(st, L, j);
    t->flat_color = {p[0], p[1], p[2], p[3]};
  } else {
    t->inv_w = Plane{L.ip[0][j], L.ip[1][j], L.ip[2][j]};
    t->bw1 = Plane{L.b1p[0][j], L.b1p[1][j], L.b1p[2][j]};
    t->bw2 = Plane{L.b2p[0][j], L.b2p[1][j], L.b2p[2][j]};
  }
  t->attribute_count = n;
  for (int i = 0; i < n; ++i) {
    const float a0 = v0[4 + offsets[i]];
    attr[3 * i + 0] = a0;
    attr[3 * i + 1] = v1[4 + offsets[i]] - a0;
    attr[3 * i + 2] = v2[4 + offsets[i]] - a0;
  }
  t->attributes = attr;
  return t;
}

}  // namespace

}  // namespace shade::detail::SHADE_ISA
