// Triangle setup (see setup.hpp). Numbers: window x, y in 24.8 fixed point (int32, kept small
// by the clipper's guard band); edge functions in int64; planes in float relative to the
// triangle's pixel origin so that they stay precise far from the window origin.
#include "setup/setup.hpp"

#include "core/arena.hpp"

#include <algorithm>
#include <cmath>

namespace shade::detail {
namespace {

std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
  std::int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

std::int32_t snap(double window) {
  // Round to nearest 1/256 pixel. The guard band keeps |window| < 2^15.
  double s = std::nearbyint(window * kSubpixels);
  s = std::clamp(s, -double(1 << 30), double(1 << 30));
  return static_cast<std::int32_t>(s);
}

}  // namespace

const TriangleSetup* setup_triangle(FrameArena& arena, const DrawState& st, const float* va,
                                    const float* vb, const float* vc, const float* provoking,
                                    std::uint64_t& stats_culled) {
  const float* v[3] = {va, vb, vc};
  double wx[3], wy[3], wz[3], iw[3];
  std::int32_t X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    const double w = v[k][3];
    iw[k] = 1.0 / w;
    const double nx = double(v[k][0]) * iw[k], ny = double(v[k][1]) * iw[k], nz = double(v[k][2]) * iw[k];
    wx[k] = (nx + 1.0) * 0.5 * double(st.vw) + double(st.vx);
    wy[k] = (ny + 1.0) * 0.5 * double(st.vh) + double(st.vy);
    const double n = st.depth_near, f = st.depth_far;
    wz[k] = (nz * (f - n) + (n + f)) * 0.5;
    X[k] = snap(wx[k]);
    Y[k] = snap(wy[k]);
  }
  std::int64_t area2 = std::int64_t(X[1] - X[0]) * (Y[2] - Y[0]) - std::int64_t(X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) {
    ++stats_culled;
    return nullptr;
  }
  const bool ccw = area2 > 0;
  const bool front = ccw == st.front_is_ccw;
  if ((front && st.cull_front) || (!front && st.cull_back)) {
    ++stats_culled;
    return nullptr;
  }
  // Rasterize counter-clockwise: swap vertices 1 and 2 of a clockwise triangle.
  int order[3] = {0, 1, 2};
  if (!ccw) {
    std::swap(order[1], order[2]);
    area2 = -area2;
  }
  std::int32_t x[3], y[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = X[order[k]];
    y[k] = Y[order[k]];
  }

  // Pixel bounds: centres 256 * px + 128 inside [min, max].
  const std::int32_t minx = std::min({x[0], x[1], x[2]}), maxx = std::max({x[0], x[1], x[2]});
  const std::int32_t miny = std::min({y[0], y[1], y[2]}), maxy = std::max({y[0], y[1], y[2]});
  const Rect& r = st.raster_rect;
  std::int32_t x0 = static_cast<std::int32_t>(floor_div(minx - kSubpixels / 2 + kSubpixels - 1, kSubpixels));
  std::int32_t x1 = static_cast<std::int32_t>(floor_div(maxx - kSubpixels / 2, kSubpixels)) + 1;
  std::int32_t y0 = static_cast<std::int32_t>(floor_div(miny - kSubpixels / 2 + kSubpixels - 1, kSubpixels));
  std::int32_t y1 = static_cast<std::int32_t>(floor_div(maxy - kSubpixels / 2, kSubpixels)) + 1;
  x0 = std::max(x0, r.x);
  y0 = std::max(y0, r.y);
  x1 = std::min(x1, r.x + r.width);
  y1 = std::min(y1, r.y + r.height);
  if (x0 >= x1 || y0 >= y1) return nullptr;

  auto* t = arena.make<TriangleSetup>();
  t->state = &st;
  t->x0 = x0; t->y0 = y0; t->x1 = x1; t->y1 = y1;
  t->back_face = !front;
  double lambda0[3], lambda_dx[3], lambda_dy[3];  // l_k at (x0, y0) and per pixel
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t dx = std::int64_t(x[j]) - x[i], dy = std::int64_t(y[j]) - y[i];
    // Fill rule (llvmpipe's, measured with OSMesa): a centre exactly on an edge belongs to the
    // triangle when the edge is a left edge (going down) or a bottom edge (going right), in
    // window coordinates with y up.
    const bool owns = dy < 0 || (dy == 0 && dx > 0);
    // E(P) = dx (Py - yi) - dy (Px - xi) at Px = 256 px + 128, Py = 256 py + 128
    //      = 256 (dx py - dy px) + C',   C' = dx (128 - yi) - dy (128 - xi).
    // With C' = 256 q + r (0 <= r < 256): E > 0, or E == 0 on an owned edge, exactly when
    // (dx py - dy px) + q + (r > 0 || owns ? 1 : 0) > 0.
    const std::int64_t cprime = dx * (kSubpixels / 2 - y[i]) - dy * (kSubpixels / 2 - x[i]);
    const std::int64_t q = floor_div(cprime, kSubpixels);
    const std::int64_t rem = cprime - q * kSubpixels;
    t->c[k] = q + ((rem > 0 || owns) ? 1 : 0);
    t->a[k] = static_cast<std::int32_t>(-dy);
    t->b[k] = static_cast<std::int32_t>(dx);
    t->X[k] = x[k];
    t->Y[k] = y[k];
    t->owns_edge[k] = owns;
    const double e0 = double(kSubpixels) * double(dx * y0 - dy * x0) + double(cprime);
    lambda0[k] = e0 / double(area2);
    lambda_dx[k] = double(kSubpixels) * double(-dy) / double(area2);
    lambda_dy[k] = double(kSubpixels) * double(dx) / double(area2);
  }
  auto plane = [&](const double* value) {
    double c = 0, ddx = 0, ddy = 0;
    for (int k = 0; k < 3; ++k) {
      c += lambda0[k] * value[k];
      ddx += lambda_dx[k] * value[k];
      ddy += lambda_dy[k] * value[k];
    }
    return Plane{float(c), float(ddx), float(ddy)};
  };
  double z[3], w_inv[3], only1[3] = {0, 0, 0}, only2[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    z[k] = wz[order[k]];
    w_inv[k] = iw[order[k]];
  }
  only1[1] = w_inv[1];
  only2[2] = w_inv[2];
  t->z = plane(z);
  t->inv_w = plane(w_inv);
  t->bw1 = plane(only1);
  t->bw2 = plane(only2);

  // Attributes of the face this triangle shows.
  const VaryingLayout& L = st.layout;
  int offsets[kMaxVaryings];
  int n = 0;
  auto add = [&](int first, int count) {
    for (int i = 0; i < count; ++i) offsets[n++] = first + i;
  };
  t->flat_color = glm::vec4(0.0f);
  if (st.shading == Shading::Flat || !st.pixel_lighting) {
    const int color = (t->back_face && L.back_color >= 0) ? L.back_color : L.front_color;
    if (st.shading == Shading::Flat) {
      const float* p = provoking + 4 + color;
      t->flat_color = {p[0], p[1], p[2], p[3]};
    } else {
      add(color, 4);
    }
  } else {
    add(L.eye, 3);
    add(L.normal, 3);
    if (L.front_material >= 0)
      add((t->back_face && L.back_material >= 0) ? L.back_material : L.front_material, kMaterialFloats);
    else if (L.color >= 0)
      add(L.color, 4);
  }
  t->attribute_count = n;
  float* attr = n ? arena.allocate_array<float>(3 * static_cast<std::size_t>(n)) : nullptr;
  for (int i = 0; i < n; ++i) {
    const float a0 = v[order[0]][4 + offsets[i]];
    attr[3 * i + 0] = a0;
    attr[3 * i + 1] = v[order[1]][4 + offsets[i]] - a0;
    attr[3 * i + 2] = v[order[2]][4 + offsets[i]] - a0;
  }
  t->attributes = attr;
  return t;
}

}  // namespace shade::detail
