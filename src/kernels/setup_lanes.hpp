// The in-tile triangle setup of setup/setup.cpp for several triangles of one draw at once, one
// triangle per double lane (8 with AVX-512, 4 with AVX2, 2 on baseline builds, 1 in a scalar
// build), shared by the setup kernel (setup_kernel.cpp: every triangle to a KernelTriangle) and
// the triangle kernel (raster_kernel.cpp: small triangles drawn straight from the lanes, without
// one). Included by kernel sources only, inside nothing (it opens the per-ISA namespace itself,
// as simd.hpp does). Reads a draw's KernelSetup and its vertex records: a record starts with the
// vertex's window position (X, Y as int32 in 24.8 fixed point, z and 1 / w as float), then its
// varyings (setup.hpp).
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

#include <algorithm>
#include <new>

namespace shade::detail::SHADE_ISA {

namespace {

constexpr int kSubpixels = 1 << kKernelSubpixelBits;

inline vd splat_d(double x) { return vd{} + x; }
inline vd sel(vl m, vd a, vd b) { return m ? a : b; }

inline vd vmin(vd a, vd b) { return a < b ? a : b; }
inline vd vmax(vd a, vd b) { return a > b ? a : b; }

// Up to kD triangles set up, field by field in small arrays (lane j of each is triangle j).
struct Lanes {
  const float* rec[3][kD];  // the vertices' setup records, as given
  alignas(64) std::int64_t c[3][kD];
  alignas(64) std::int32_t a[3][kD], b[3][kD], bounds[4][kD];
  // Edge coefficients within |c| < 2^30, |a|, |b| < 2^14 (see raster_kernel.cpp): the edges are
  // int32 at every pixel of the framebuffer.
  alignas(64) std::int32_t fits[kD];
  std::int32_t front[kD], ccw[kD];
  // Planes: [0] at the origin, [1] per pixel in x, [2] per pixel in y.
  alignas(64) float zp[3][kD], ip[3][kD], b1p[3][kD], b2p[3][kD];
};

// Sets up `count` (<= kD) triangles; false when one of them would be rejected (binning lets
// through only triangles whose bounds hold a pixel centre, so this is rare).
// Long: one pass over a group of triangles in registers, from the window positions to the
// planes; split, its dozens of vectors would go through memory.
inline bool compute_lanes(const KernelSetup& ks, const std::uint32_t* indices, std::size_t index_stride, int count,
                          Lanes& L) {
  // The window positions: lane j's vertex k is the first 16 bytes of rec[k][j], transposed
  // into vectors.
  for (int j = 0; j < kD; ++j) {
    const std::uint32_t* idx = indices + std::size_t(j < count ? j : 0) * index_stride;
    for (int k = 0; k < 3; ++k) L.rec[k][j] = ks.records + std::size_t(idx[k]) * std::size_t(ks.record_stride);
  }
  vd vx[3], vy[3], vz[3], vw[3];
  for (int k = 0; k < 3; ++k) {
    vfh w[4];
    transpose_rows4(L.rec[k], w);
    vx[k] = __builtin_convertvector(reinterpret_cast<vih>(w[0]), vd);
    vy[k] = __builtin_convertvector(reinterpret_cast<vih>(w[1]), vd);
    vz[k] = __builtin_convertvector(w[2], vd);
    vw[k] = __builtin_convertvector(w[3], vd);
  }
  const vd xa = vx[0], xb = vx[1], xc = vx[2];
  const vd ya = vy[0], yb = vy[1], yc = vy[2];

  // triangle_bounds(): area, facing, culling, pixel bounds.
  const vd area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya);
  const vl ccw = area > 0.0;
  const vl front = ks.front_is_ccw ? ccw : ~ccw;
  vl rejected = area == 0.0;
  if (ks.cull_front) rejected |= front;
  if (ks.cull_back) rejected |= ~front;
  constexpr double kInvSub = 1.0 / kSubpixels;
  const vd x0 = vmax(floor_d((vmin(xa, vmin(xb, xc)) + double(kSubpixels / 2 - 1)) * kInvSub), splat_d(ks.rx0));
  const vd y0 = vmax(floor_d((vmin(ya, vmin(yb, yc)) + double(kSubpixels / 2 - 1)) * kInvSub), splat_d(ks.ry0));
  const vd x1 = vmin(floor_d((vmax(xa, vmax(xb, xc)) - double(kSubpixels / 2)) * kInvSub) + 1.0, splat_d(ks.rx1));
  const vd y1 = vmin(floor_d((vmax(ya, vmax(yb, yc)) - double(kSubpixels / 2)) * kInvSub) + 1.0, splat_d(ks.ry1));
  rejected |= ~(x0 < x1) | ~(y0 < y1);
  if (bits_d(rejected) & ((1u << count) - 1u)) return false;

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
    // cd is a whole number under 2^51 in magnitude, so its int64 is the low bits of
    // cd + 1.5 * 2^52 (exact, with the exponent of 2^52) less those of 1.5 * 2^52: two
    // operations where AVX2 and SSE2, lacking a double to int64 conversion, would go lane by lane.
    const vd magic = splat_d(0x1.8p52);
    const vl ck = reinterpret_cast<vl>(cd + magic) - reinterpret_cast<vl>(magic);
    std::memcpy(L.c[k], &ck, sizeof ck);
    fits &= (cd < kC) & (cd > -kC) & (dy < kAB) & (dy > -kAB) & (dx < kAB) & (dx > -kAB);
    put_i(L.a[k], -dy);
    put_i(L.b[k], dx);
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
  if (ks.offset) {
    // setup.cpp's polygon_offset(), the same double operations.
    const vd dzdx = lambda_dx[0] * zv[0] + lambda_dx[1] * zv[1] + lambda_dx[2] * zv[2];
    const vd dzdy = lambda_dy[0] * zv[0] + lambda_dy[1] * zv[1] + lambda_dy[2] * zv[2];
    const vl no_sign = vl{} + 0x7fffffffffffffff;  // fabs
    const vd ax = reinterpret_cast<vd>(reinterpret_cast<vl>(dzdx) & no_sign);
    const vd ay = reinterpret_cast<vd>(reinterpret_cast<vl>(dzdy) & no_sign);
    const vd o = (ax < ay ? ay : ax) * double(ks.offset_factor) + double(ks.offset_units);
    put_f(L.zp[0], lambda0[0] * zv[0] + lambda0[1] * zv[1] + lambda0[2] * zv[2] + o);
  }
  if (!ks.no_planes) {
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
inline const float* lane_flat_color(const KernelSetup& ks, const Lanes& L, int j) {
  return L.rec[2][j] + 4 + ks.flat_color_offset[L.front[j] ? 0 : 1];
}

// The attribute at record offset o of a triangle with vertices v0, v1, v2 (counter-clockwise) as
// setup_triangle() lays it out: its value at v0 and the differences to v1 and v2.
__attribute__((always_inline)) inline void triangle_attribute(const float* v0, const float* v1, const float* v2, int o,
                                                              float* to) {
  const float a0 = v0[o];
  to[0] = a0;
  to[1] = v1[o] - a0;
  to[2] = v2[o] - a0;
}

// Attributes [first, first + n) of a triangle with vertices v0, v1, v2 (counter-clockwise) as
// setup_triangle() lays them out: for each, the value at v0 and the differences to v1 and v2.
// Four at a time where their offsets are consecutive (the common case), interleaved in registers.
__attribute__((always_inline)) inline void triangle_attributes(const float* v0, const float* v1, const float* v2,
                                                               const std::int32_t* offsets, int first, int n,
                                                               float* out) {
  typedef float f4 __attribute__((vector_size(16)));
  int i = first;
  for (; i + 4 <= first + n; i += 4) {
    const int o = 4 + offsets[i];
    if (offsets[i + 1] != offsets[i] + 1 || offsets[i + 2] != offsets[i] + 2 || offsets[i + 3] != offsets[i] + 3) break;
    f4 a, b, c;
    std::memcpy(&a, v0 + o, sizeof a);
    std::memcpy(&b, v1 + o, sizeof b);
    std::memcpy(&c, v2 + o, sizeof c);
    b -= a;
    c -= a;
    const f4 ab_lo = __builtin_shufflevector(a, b, 0, 4, 1, 5);  // a0 b0 a1 b1
    const f4 ab_hi = __builtin_shufflevector(a, b, 2, 6, 3, 7);  // a2 b2 a3 b3
    const f4 r0 = __builtin_shufflevector(ab_lo, c, 0, 1, 4, 2);  // a0 b0 c0 a1
    const f4 r1 = __builtin_shufflevector(__builtin_shufflevector(ab_lo, c, 3, 5, 3, 5), ab_hi, 0, 1, 4, 5);  // b1 c1 a2 b2
    const f4 r2 = __builtin_shufflevector(ab_hi, c, 6, 2, 3, 7);  // c2 a3 b3 c3
    float* to = out + 3 * (i - first);
    std::memcpy(to, &r0, sizeof r0);
    std::memcpy(to + 4, &r1, sizeof r1);
    std::memcpy(to + 8, &r2, sizeof r2);
  }
  for (; i < first + n; ++i) triangle_attribute(v0, v1, v2, 4 + offsets[i], out + 3 * (i - first));
}

// Lane j as setup_triangle() lays a triangle out (attributes after it), in `arena`.
inline const KernelTriangle* materialize(const KernelDraw& d, const Lanes& L, int j, FrameArena& arena) {
  const KernelSetup& ks = d.setup;
  const bool is_front = L.front[j] != 0;
  const int face = is_front ? 0 : 1;
  const int n = ks.attribute_count[face];
  const std::int32_t* offsets = ks.attribute_offset[face];
  const std::size_t floats = n ? 3 * std::size_t(n) + kKernelAttributeSlack : 0;
  void* memory = arena.allocate(sizeof(KernelTriangle) + sizeof(float) * floats, alignof(KernelTriangle));
  auto* t = new (memory) KernelTriangle;
  float* attr = n ? reinterpret_cast<float*>(static_cast<unsigned char*>(memory) + sizeof(KernelTriangle)) : nullptr;
  t->draw = &d;
  t->x0 = L.bounds[0][j];
  t->y0 = L.bounds[1][j];
  t->x1 = L.bounds[2][j];
  t->y1 = L.bounds[3][j];
  t->back_face = is_front ? 0 : 1;
  for (int k = 0; k < 3; ++k) {
    t->c[k] = L.c[k][j];
    t->a[k] = L.a[k][j];
    t->b[k] = L.b[k][j];
  }
  t->z = KernelPlane{L.zp[0][j], L.zp[1][j], L.zp[2][j]};
  const float* v0 = L.rec[0][j];
  const float* v1 = lane_v1(L, j);
  const float* v2 = lane_v2(L, j);
  std::memset(t->flat_color, 0, sizeof t->flat_color);
  std::memset(t->flat_secondary, 0, sizeof t->flat_secondary);
  if (ks.flat) {
    std::memcpy(t->flat_color, lane_flat_color(ks, L, j), sizeof t->flat_color);
    const std::int32_t sec = ks.flat_secondary_offset[is_front ? 0 : 1];
    if (sec >= 0) std::memcpy(t->flat_secondary, L.rec[2][j] + 4 + sec, sizeof t->flat_secondary);
  }
  if (ks.no_planes) {
    t->inv_w = t->bw1 = t->bw2 = KernelPlane{0.0f, 0.0f, 0.0f};
  } else {
    t->inv_w = KernelPlane{L.ip[0][j], L.ip[1][j], L.ip[2][j]};
    t->bw1 = KernelPlane{L.b1p[0][j], L.b1p[1][j], L.b1p[2][j]};
    t->bw2 = KernelPlane{L.b2p[0][j], L.b2p[1][j], L.b2p[2][j]};
  }
  t->attribute_count = n;
  triangle_attributes(v0, v1, v2, offsets, 0, n, attr);
  if (n) std::memset(attr + 3 * n, 0, sizeof(float) * kKernelAttributeSlack);
  t->attributes = attr;
  return t;
}

}  // namespace

}  // namespace shade::detail::SHADE_ISA
