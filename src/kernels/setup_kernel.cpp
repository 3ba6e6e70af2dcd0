// setup_triangles: the in-tile triangle setup of setup/setup.cpp for several triangles of one
// draw at once, one triangle per double lane (8 with AVX-512, 4 with AVX2, 2 on baseline
// builds). Bit-identical to setup_triangle() from window vertices: the fixed-point edge
// arithmetic, which setup.cpp does in int64, is done here in double, where it is exact (an
// unclipped vertex is inside the guard band, |X|, |Y| < 2^24 subpixels, so every product and
// sum below stays under 2^53), and the plane arithmetic is the same double operations in the
// same order. The tests hold it to setup_triangle().
#include "core/arena.hpp"
#include "kernels/kernels.hpp"
#include "kernels/simd.hpp"
#include "setup/setup.hpp"

#include <algorithm>

namespace shade::detail::SHADE_ISA {

namespace {

constexpr int kD = kLanes / 2;  // doubles a vector
typedef double vd __attribute__((vector_size(kLanes * 4)));
typedef std::int64_t vl __attribute__((vector_size(kLanes * 4)));  // masks of vd comparisons

inline vd splat_d(double x) { return vd{} + x; }
inline vd load_d(const double* p) {
  vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store_d(double* p, vd v) { std::memcpy(p, &v, sizeof v); }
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

// Up to kD triangles: false (nothing allocated) when one of them would be rejected (binning
// lets through only triangles whose bounds hold a pixel centre, so this is rare).
bool setup_lanes(const DrawState& st, const std::uint32_t* indices, std::size_t index_stride, int count,
                 FrameArena& arena, const TriangleSetup** out) {
  // The window positions: lane j's vertex k is the first 16 bytes of rec[k][j] (X, Y as int32,
  // z, 1 / w as float), transposed into vectors (loads and shuffles: building vectors from
  // scalars stored to memory would stall on store forwarding).
  const float* rec[3][kD];
  for (int j = 0; j < kD; ++j) {
    const std::uint32_t* idx = indices + std::size_t(j < count ? j : 0) * index_stride;
    for (int k = 0; k < 3; ++k) rec[k][j] = record_of(st, idx[k]);
  }
  vd vx[3], vy[3], vz[3], vw[3];
  for (int k = 0; k < 3; ++k) {
#if defined(__AVX512F__)
    __m256 r[4];
    for (int i = 0; i < 4; ++i)
      r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(rec[k][i])), _mm_loadu_ps(rec[k][i + 4]), 1);
    const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    typedef std::int32_t v8i __attribute__((vector_size(32)));
    typedef float v8f __attribute__((vector_size(32)));
    vx[k] = __builtin_convertvector(reinterpret_cast<v8i>(_mm256_shuffle_ps(t0, t2, 0x44)), vd);
    vy[k] = __builtin_convertvector(reinterpret_cast<v8i>(_mm256_shuffle_ps(t0, t2, 0xee)), vd);
    vz[k] = __builtin_convertvector(reinterpret_cast<v8f>(_mm256_shuffle_ps(t1, t3, 0x44)), vd);
    vw[k] = __builtin_convertvector(reinterpret_cast<v8f>(_mm256_shuffle_ps(t1, t3, 0xee)), vd);
#elif defined(__AVX__)
    __m128 r0 = _mm_loadu_ps(rec[k][0]), r1 = _mm_loadu_ps(rec[k][1]);
    __m128 r2 = _mm_loadu_ps(rec[k][2]), r3 = _mm_loadu_ps(rec[k][3]);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    typedef std::int32_t v4i __attribute__((vector_size(16)));
    typedef float v4f __attribute__((vector_size(16)));
    vx[k] = __builtin_convertvector(reinterpret_cast<v4i>(r0), vd);
    vy[k] = __builtin_convertvector(reinterpret_cast<v4i>(r1), vd);
    vz[k] = __builtin_convertvector(reinterpret_cast<v4f>(r2), vd);
    vw[k] = __builtin_convertvector(reinterpret_cast<v4f>(r3), vd);
#else
    for (int j = 0; j < kD; ++j) {
      const WindowVertex w = record_window(rec[k][j]);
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

  // Results are converted a vector at a time into small arrays, from which each triangle's
  // setup is copied (converting lane by lane would cost a few instructions a field).
  typedef std::int32_t vih __attribute__((vector_size(kLanes * 2)));  // kD int32
  typedef float vfh __attribute__((vector_size(kLanes * 2)));         // kD floats
  auto put_i = [](std::int32_t* to, vd v) {
    const vih w = __builtin_convertvector(v, vih);
    std::memcpy(to, &w, sizeof w);
  };
  auto put_f = [](float* to, vd v) {
    const vfh w = __builtin_convertvector(v, vfh);
    std::memcpy(to, &w, sizeof w);
  };
  alignas(64) std::int64_t c[3][kD];
  alignas(64) std::int32_t a[3][kD], b[3][kD], owns[3][kD], X[3][kD], Y[3][kD], bounds[4][kD];
  put_i(bounds[0], x0);
  put_i(bounds[1], y0);
  put_i(bounds[2], x1);
  put_i(bounds[3], y1);
  vd lambda0[3], lambda_dx[3], lambda_dy[3];
  constexpr double half = kSubpixels / 2;
  for (int k = 0; k < 3; ++k) {
    const int i = k == 2 ? 0 : k + 1, jj = k == 0 ? 2 : k - 1;
    const vd dx = x[jj] - x[i], dy = y[jj] - y[i];
    const vl own = (dy < 0.0) | ((dy == 0.0) & (dx > 0.0));
    const vd cprime = dx * (half - y[i]) - dy * (half - x[i]);
    const vd q = floor_d(cprime * kInvSub);
    const vd rem = cprime - q * double(kSubpixels);
    const vl ck = __builtin_convertvector(q + sel((rem > 0.0) | own, splat_d(1.0), splat_d(0.0)), vl);
    std::memcpy(c[k], &ck, sizeof ck);
    put_i(a[k], -dy);
    put_i(b[k], dx);
    put_i(owns[k], sel(own, splat_d(1.0), splat_d(0.0)));
    put_i(X[k], x[k]);
    put_i(Y[k], y[k]);
    const vd e0 = double(kSubpixels) * (dx * y0 - dy * x0) + cprime;
    lambda0[k] = e0 * inv_area;
    lambda_dx[k] = (-dy * double(kSubpixels)) * inv_area;
    lambda_dy[k] = (dx * double(kSubpixels)) * inv_area;
  }
  // Planes: [0] at the origin, [1] per pixel in x, [2] per pixel in y.
  alignas(64) float zp[3][kD], ip[3][kD], b1p[3][kD], b2p[3][kD];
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
  const bool flat = st.shading == Shading::Flat;
  plane(zv, zp);
  if (!flat) {
    plane(wv, ip);
    single(1, b1p);
    single(2, b2p);
  }

  // One setup per triangle, laid out as setup_triangle() does (attributes after the setup).
  const VaryingLayout& L = st.layout;
  for (int j = 0; j < count; ++j) {
    const bool is_front = front[j] != 0, is_ccw = ccw[j] != 0;
    const int face = is_front ? 0 : 1;
    const int n = st.attribute_count[face];
    const int* offsets = st.attribute_offset[face];
    void* memory = arena.allocate(sizeof(TriangleSetup) + 3 * sizeof(float) * std::size_t(n), alignof(TriangleSetup));
    auto* t = new (memory) TriangleSetup;
    float* attr = n ? reinterpret_cast<float*>(static_cast<unsigned char*>(memory) + sizeof(TriangleSetup)) : nullptr;
    t->state = &st;
    t->kind = SetupKind::Triangle;
    t->x0 = bounds[0][j];
    t->y0 = bounds[1][j];
    t->x1 = bounds[2][j];
    t->y1 = bounds[3][j];
    t->back_face = !is_front;
    for (int k = 0; k < 3; ++k) {
      t->c[k] = c[k][j];
      t->a[k] = a[k][j];
      t->b[k] = b[k][j];
      t->X[k] = X[k][j];
      t->Y[k] = Y[k][j];
      t->owns_edge[k] = owns[k][j] != 0;
    }
    t->z = Plane{zp[0][j], zp[1][j], zp[2][j]};
    const float* v0 = rec[0][j];
    const float* v1 = is_ccw ? rec[1][j] : rec[2][j];
    const float* v2 = is_ccw ? rec[2][j] : rec[1][j];
    t->flat_color = glm::vec4(0.0f);
    if (flat) {
      t->inv_w = t->bw1 = t->bw2 = Plane{0.0f, 0.0f, 0.0f};
      const int color = (t->back_face && L.back_color >= 0) ? L.back_color : L.front_color;
      const float* p = rec[2][j] + 4 + color;  // the provoking vertex: the last one as given
      t->flat_color = {p[0], p[1], p[2], p[3]};
    } else {
      t->inv_w = Plane{ip[0][j], ip[1][j], ip[2][j]};
      t->bw1 = Plane{b1p[0][j], b1p[1][j], b1p[2][j]};
      t->bw2 = Plane{b2p[0][j], b2p[1][j], b2p[2][j]};
    }
    t->attribute_count = n;
    for (int i = 0; i < n; ++i) {
      const float a0 = v0[4 + offsets[i]];
      attr[3 * i + 0] = a0;
      attr[3 * i + 1] = v1[4 + offsets[i]] - a0;
      attr[3 * i + 2] = v2[4 + offsets[i]] - a0;
    }
    t->attributes = attr;
    out[j] = t;
  }
  return true;
}

}  // namespace

int setup_triangles(const DrawState& st, const std::uint32_t* indices, std::size_t index_stride, int count,
                    FrameArena& arena, const TriangleSetup** out) {
  if (!st.attributes_ready || !st.records) return 0;
  for (int first = 0; first < count; first += kD) {
    const int m = count - first < kD ? count - first : kD;
    if (!setup_lanes(st, indices + std::size_t(first) * index_stride, index_stride, m, arena, out + first)) return first;
  }
  return count;
}

}  // namespace shade::detail::SHADE_ISA
