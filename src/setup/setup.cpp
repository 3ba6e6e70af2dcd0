// Triangle, line and point setup (see setup.hpp). Numbers: window x, y in 24.8 fixed point (int32, kept small
// by the clipper's guard band); edge functions in int64; planes in float relative to the
// triangle's pixel origin so that they stay precise far from the window origin.
#include "setup/setup.hpp"

#include "clip/clip.hpp"
#include "core/arena.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace shade::detail {
namespace {


std::int32_t snap(double window) {
  // Round to nearest 1/256 pixel. The guard band keeps |window| < 2^15.
  double s = std::nearbyint(window * kSubpixels);
  if (!(s == s)) s = 0.0;  // NaN (callers reject non-finite vertices; this keeps the cast defined)
  // 2^29 keeps differences of two coordinates within int32 (edge coefficients a, b).
  s = std::clamp(s, -double(1 << 29), double(1 << 29));
  return static_cast<std::int32_t>(s);
}

void window_of(const SetupState& st, const float* v, double& x, double& y, double& z, double& inv_w) {
  inv_w = 1.0 / double(v[3]);
  x = (double(v[0]) * inv_w + 1.0) * 0.5 * double(st.vw) + double(st.vx);
  y = (double(v[1]) * inv_w + 1.0) * 0.5 * double(st.vh) + double(st.vy);
  const double n = double(st.depth_near), f = double(st.depth_far);
  z = (double(v[2]) * inv_w * (f - n) + (n + f)) * 0.5;
}

float* copy_attributes(FrameArena& arena, const int* offsets, int n, const float* a, const float* b) {
  if (n == 0) return nullptr;
  float* out = arena.allocate_array<float>(std::size_t(b ? 2 : 1) * std::size_t(n));
  for (int i = 0; i < n; ++i) {
    if (b) {
      out[2 * i] = a[4 + offsets[i]];
      out[2 * i + 1] = b[4 + offsets[i]] - a[4 + offsets[i]];
    } else {
      out[i] = a[4 + offsets[i]];
    }
  }
  return out;
}

// The provoking vertex's colours of face `face` for flat shading (zeros otherwise).
void copy_flat(const KernelSetup& k, int face, const float* provoking, float* color, float* secondary) {
  std::memset(color, 0, 4 * sizeof(float));
  std::memset(secondary, 0, 3 * sizeof(float));
  if (!k.flat) return;
  std::memcpy(color, provoking + 4 + k.flat_color_offset[face], 4 * sizeof(float));
  if (k.flat_secondary_offset[face] >= 0)
    std::memcpy(secondary, provoking + 4 + k.flat_secondary_offset[face], 3 * sizeof(float));
}

}  // namespace

void prepare_attributes(Shading shading, bool pixel_lighting, const VaryingLayout& L, KernelSetup& out) {
  for (int face = 0; face < 2; ++face) {
    const bool back = face == 1;
    int n = 0;
    auto add = [&](int first, int count) {
      for (int i = 0; i < count; ++i) out.attribute_offset[face][n++] = first + i;
    };
    const int color = (back && L.back_color >= 0) ? L.back_color : L.front_color;
    const int secondary = (back && L.back_secondary >= 0) ? L.back_secondary : L.front_secondary;
    if (shading == Shading::Flat) {
      // No colour is interpolated: the provoking vertex's colours of the face shown.
    } else if (!pixel_lighting) {
      add(color, 4);
      if (secondary >= 0) add(secondary, 3);
    } else {
      add(L.eye, 3);
      add(L.normal, 3);
      if (L.front_material >= 0)
        add((back && L.back_material >= 0) ? L.back_material : L.front_material, kMaterialFloats);
      else if (L.color >= 0)
        add(L.color, 4);
    }
    if (L.texcoord >= 0) add(L.texcoord, 4);
    if (L.fog >= 0) add(L.fog, 1);  // the fog varying last (FragmentState::fog_attribute)
    out.attribute_count[face] = n;
    out.flat_color_offset[face] = color;
    out.flat_secondary_offset[face] = secondary;
  }
  out.flat = shading == Shading::Flat ? 1 : 0;
  out.no_planes = out.attribute_count[0] == 0 ? 1 : 0;
}

void prepare_primitive_sizes(SetupState& st) {
  st.point_pixels = std::max(1, int(std::ceil(std::min(st.point_size, kMaxPrimitiveSize) - 0.5f)));
  st.line_pixels = std::max(1, int(std::floor(std::min(st.line_width, kMaxPrimitiveSize) + 0.5f)));
}

double polygon_offset(const KernelSetup& k, double dzdx, double dzdy) {
  return std::max(std::fabs(dzdx), std::fabs(dzdy)) * double(k.offset_factor) + double(k.offset_units);
}

namespace {

// A smooth size or width as rasterization takes it: at most kMaxPrimitiveSize.
float smooth_size(float size) { return std::min(size, kMaxPrimitiveSize); }

// A window coordinate on the 1/256 pixel grid of the triangles' vertices (and Mesa's): a point
// at 16.0 that the viewport transform puts at 15.99999 takes the pixels of 16.0. Rounded to
// nearest (even) by adding and taking away 1.5 * 2^52, which leaves no fraction bits: two
// additions where std::nearbyint is a library call in the baseline build (this runs for every
// point and line end; the project builds without -ffast-math, so the sum is not folded away).
// Values beyond 2^30 and non-finite ones stay as they are; callers clamp before converting.
double on_subpixel_grid(double v) {
  if (!(std::fabs(v) < double(1 << 30))) return v;
  constexpr double kRound = 6755399441055744.0;
  return ((v * kSubpixels + kRound) - kRound) * (1.0 / kSubpixels);
}

std::int32_t pixel_index(double v) { return std::int32_t(std::clamp(v, -1e9, 1e9)); }

// The polygon offset of a polygon-mode edge or vertex (0 unless the draw's mode enables it).
double primitive_offset(const KernelSetup& k, float offset_slope) {
  return k.offset ? polygon_offset(k, double(offset_slope), 0.0) : 0.0;
}

// The part of the window-space segment a -> b inside the viewport: GL clips a line to the view
// volume before it widens it (and Mesa's stipple counts from the clipped start), so a wide line
// ends where its centre line leaves the viewport. Into ca, cb (x, y; on the 1/256 grid); false
// when nothing is left.
bool clip_to_viewport(const SetupState& st, const double* a, const double* b, double* ca, double* cb) {
  const double lo[2] = {double(st.vx), double(st.vy)}, hi[2] = {double(st.vx + st.vw), double(st.vy + st.vh)};
  if (a[0] >= lo[0] && a[0] <= hi[0] && a[1] >= lo[1] && a[1] <= hi[1] && b[0] >= lo[0] && b[0] <= hi[0] &&
      b[1] >= lo[1] && b[1] <= hi[1]) {  // inside: the common case
    ca[0] = a[0]; ca[1] = a[1];
    cb[0] = b[0]; cb[1] = b[1];
    return true;
  }
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d, tb = (hi[i] - a[i]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 < t1)) return false;
  for (int i = 0; i < 2; ++i) {
    ca[i] = t0 == 0.0 ? a[i] : on_subpixel_grid(a[i] + t0 * (b[i] - a[i]));
    cb[i] = t1 == 1.0 ? b[i] : on_subpixel_grid(a[i] + t1 * (b[i] - a[i]));
  }
  return true;
}

// What every line setup fills in the same way: the endpoints, depth, 1/w, attributes, colours
// (inlined: it runs for every line, and a call with its ten arguments costs a tenth of it).
[[gnu::always_inline]] inline LineSetup* new_line(FrameArena& arena, const SetupState& st, const float* a, const float* b, const float* provoking,
                    const double* wa, const double* wb, const double* ca, const double* cb, double offset) {
  const KernelSetup& k = st.k();
  auto* l = new (arena.allocate(sizeof(LineSetup), alignof(LineSetup))) LineSetup;
  l->state = st.draw;
  l->kind = SetupKind::Line;
  l->start[0] = float(wa[0]); l->start[1] = float(wa[1]);
  l->end[0] = float(wb[0]); l->end[1] = float(wb[1]);
  l->drawn_start[0] = float(ca[0]); l->drawn_start[1] = float(ca[1]);
  l->drawn_end[0] = float(cb[0]); l->drawn_end[1] = float(cb[1]);
  l->z0 = float(wa[2] + offset); l->z1 = float(wb[2] + offset);
  l->inv_w0 = float(wa[3]); l->inv_w1 = float(wb[3]);
  l->stipple_factor = st.stipple_factor;
  l->stipple_pattern = st.stipple_pattern;
  l->smooth = false;
  l->open_below = false;
  l->width = 1;
  l->half_width = 0.5f;
  // Lines and points show their front face.
  const int n = k.attribute_count[0];
  l->attribute_count = n;
  l->attributes = copy_attributes(arena, k.attribute_offset[0], n, a, b);
  copy_flat(k, 0, provoking, l->flat_color, l->flat_secondary);
  return l;
}

// A smooth line: the rectangle of length + 1 and width + 1 around the segment (LineSetup).
const LineSetup* setup_smooth_line(FrameArena& arena, const SetupState& st, const float* a, const float* b,
                                   const float* provoking, const double* wa, const double* wb, const double* ca,
                                   const double* cb, std::uint32_t& stipple_counter, double offset) {
  const KernelSetup& k = st.k();
  const double dx = cb[0] - ca[0], dy = cb[1] - ca[1];
  const double length = std::sqrt(dx * dx + dy * dy);
  if (!std::isfinite(length) || length == 0.0) return nullptr;
  // Mesa's stipple stage counts a smooth line's length in pixels, rounded up.
  const std::uint32_t counter = stipple_counter;
  if (st.stipple_factor) stipple_counter += std::uint32_t(std::min(std::ceil(length), 1e9));
  const double hw = 0.5 * double(smooth_size(st.line_width)) + 0.5, hl = 0.5 * length + 0.5;
  const double ux = dx / length, uy = dy / length;
  const double cx = 0.5 * (ca[0] + cb[0]), cy = 0.5 * (ca[1] + cb[1]);
  const double ex = std::fabs(ux) * hl + std::fabs(uy) * hw, ey = std::fabs(uy) * hl + std::fabs(ux) * hw;
  const std::int32_t x0 = std::max(pixel_index(std::ceil(cx - ex - 0.5)), k.rx0);
  const std::int32_t x1 = std::min(pixel_index(std::floor(cx + ex - 0.5) + 1), k.rx1);
  const std::int32_t y0 = std::max(pixel_index(std::ceil(cy - ey - 0.5)), k.ry0);
  const std::int32_t y1 = std::min(pixel_index(std::floor(cy + ey - 0.5) + 1), k.ry1);
  if (x0 >= x1 || y0 >= y1) return nullptr;
  LineSetup* l = new_line(arena, st, a, b, provoking, wa, wb, ca, cb, offset);
  l->smooth = true;
  l->x_major = std::fabs(dx) >= std::fabs(dy);
  l->forward = true;
  l->half_width = float(hw);
  l->stipple_first = 0;
  l->stipple_counter = counter;
  l->major_begin = 0;
  l->major_end = 0;
  l->x0 = x0; l->x1 = x1; l->y0 = y0; l->y1 = y1;
  return l;
}

}  // namespace

const LineSetup* setup_line(FrameArena& arena, const SetupState& st, const float* a, const float* b,
                            const float* provoking, std::uint32_t& stipple_counter, float offset_slope) {
  if (!(a[3] > 0.0f) || !(b[3] > 0.0f)) return nullptr;  // see setup_triangle
  double wa[4], wb[4];
  window_of(st, a, wa[0], wa[1], wa[2], wa[3]);
  window_of(st, b, wb[0], wb[1], wb[2], wb[3]);
  for (double* w : {wa, wb}) {
    w[0] = on_subpixel_grid(w[0]);
    w[1] = on_subpixel_grid(w[1]);
  }
  const double ax = wa[0], ay = wa[1], bx = wb[0], by = wb[1];
  const double dx = bx - ax, dy = by - ay;
  if (dx == 0.0 && dy == 0.0) return nullptr;
  const KernelSetup& k = st.k();
  const double offset = primitive_offset(k, offset_slope);
  double ca[2], cb[2];
  if (!clip_to_viewport(st, wa, wb, ca, cb)) return nullptr;
  if (st.line_smooth) return setup_smooth_line(arena, st, a, b, provoking, wa, wb, ca, cb, stipple_counter, offset);
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const std::int64_t lo = x_major ? k.rx0 : k.ry0, hi = x_major ? k.rx1 : k.ry1;
  // Clamped first (the range below is clamped to the raster rectangle anyway): a window
  // coordinate of 1e39 does not convert to int64. The guard band keeps drawn lines well inside.
  const auto bounded = [&](double v) { return std::clamp(v, double(lo) - 1e8, double(hi) + 1e8); };
  const double s = bounded(x_major ? ca[0] : ca[1]), e = bounded(x_major ? cb[0] : cb[1]);
  if (!std::isfinite(s) || !std::isfinite(e)) return nullptr;
  // Pixel centres i + 0.5 in [s, e) going up, or in (e, s] going down.
  std::int64_t begin, end;
  const bool forward = e > s;
  if (forward) {
    begin = std::int64_t(std::ceil(s - 0.5));
    end = std::int64_t(std::ceil(e - 0.5));
  } else {
    begin = std::int64_t(std::floor(e - 0.5)) + 1;
    end = std::int64_t(std::floor(s - 0.5)) + 1;
  }
  // Mesa's stipple stage advances the counter by the segment's length along the major axis,
  // rounded up (which is its count of fragments, but for a segment that starts and ends past
  // the pixel centres of its first and last columns).
  const std::uint32_t counter = stipple_counter;
  if (st.stipple_factor) stipple_counter += std::uint32_t(std::min(std::ceil(std::fabs(e - s)), 1e9));
  const std::int64_t first = forward ? begin : end - 1;  // the segment's first fragment
  begin = std::max(begin, lo);
  end = std::min(end, hi);
  if (begin >= end) return nullptr;
  const int width = st.line_pixels;
  // Bounds: the major range and the minor extent of the whole segment, widened by the columns,
  // inside the raster rect.
  const double spread = double(width / 2 + 1);
  const double minor_lo = std::floor(std::min(x_major ? ay : ax, x_major ? by : bx)) - 1 - spread;
  const double minor_hi = std::floor(std::max(x_major ? ay : ax, x_major ? by : bx)) + 2 + spread;
  const std::int32_t mlo = pixel_index(minor_lo), mhi = pixel_index(minor_hi);
  KernelBounds box;
  if (x_major) {
    box.x0 = std::int32_t(begin); box.x1 = std::int32_t(end);
    box.y0 = std::max(mlo, k.ry0); box.y1 = std::min(mhi, k.ry1);
  } else {
    box.y0 = std::int32_t(begin); box.y1 = std::int32_t(end);
    box.x0 = std::max(mlo, k.rx0); box.x1 = std::min(mhi, k.rx1);
  }
  if (box.x0 >= box.x1 || box.y0 >= box.y1) return nullptr;
  LineSetup* l = new_line(arena, st, a, b, provoking, wa, wb, ca, cb, offset);
  l->x_major = x_major;
  l->forward = forward;
  l->open_below = x_major && (dx > 0.0) == (dy > 0.0) && dy != 0.0;
  l->major_begin = std::int32_t(begin);
  l->major_end = std::int32_t(end);
  l->width = width;
  l->stipple_first = std::int32_t(first);
  l->stipple_counter = counter;
  static_cast<KernelBounds&>(*l) = box;
  return l;
}

const PointSetup* setup_point(FrameArena& arena, const SetupState& st, const float* v, float offset_slope) {
  double x, y, z, iw;
  window_of(st, v, x, y, z, iw);
  const KernelSetup& k = st.k();
  if (!std::isfinite(x) || !std::isfinite(y)) return nullptr;
  x = on_subpixel_grid(x);
  y = on_subpixel_grid(y);
  KernelBounds box;
  float r2 = 0.0f;
  if (st.point_smooth) {
    // The pixel centres within the radius's square; Mesa draws sizes below 2 as 2.
    const double r = 0.5 * double(std::max(smooth_size(st.point_size), 2.0f));
    box.x0 = pixel_index(std::ceil(x - r - 0.5));
    box.x1 = pixel_index(std::floor(x + r - 0.5) + 1);
    box.y0 = pixel_index(std::ceil(y - r - 0.5));
    box.y1 = pixel_index(std::floor(y + r - 0.5) + 1);
    r2 = float(r * r);
  } else {
    // w x w centres: around (x, y) for odd w, around the pixel corner nearest it for even w.
    const int w = st.point_pixels;
    box.x0 = pixel_index(std::floor(x - 0.5 * double(w - 1)));
    box.y0 = pixel_index(std::floor(y - 0.5 * double(w - 1)));
    box.x1 = box.x0 + w;
    box.y1 = box.y0 + w;
  }
  box.x0 = std::max(box.x0, k.rx0);
  box.y0 = std::max(box.y0, k.ry0);
  box.x1 = std::min(box.x1, k.rx1);
  box.y1 = std::min(box.y1, k.ry1);
  if (box.x0 >= box.x1 || box.y0 >= box.y1) return nullptr;
  auto* p = new (arena.allocate(sizeof(PointSetup), alignof(PointSetup))) PointSetup;
  p->state = st.draw;
  p->kind = SetupKind::Point;
  static_cast<KernelBounds&>(*p) = box;
  p->smooth = st.point_smooth;
  p->x = float(x);
  p->y = float(y);
  p->r2 = r2;
  p->z = float(z + primitive_offset(k, offset_slope));
  const int n = k.attribute_count[0];
  p->attribute_count = n;
  p->attributes = copy_attributes(arena, k.attribute_offset[0], n, v, nullptr);
  copy_flat(k, 0, v, p->flat_color, p->flat_secondary);
  return p;
}

KernelWindowIn window_kernel_input(const SetupState& st, const ClipPlanes& planes) {
  KernelWindowIn in;
  for (int i = 0; i < kClipPlanes; ++i) {
    for (int k = 0; k < 4; ++k) in.planes[i][k] = planes.p[i][k];
    in.planes[i][4] = planes.d[i];
  }
  in.user_count = planes.user_count;
  in.user_offset = planes.user_offset;
  in.vx = st.vx;
  in.vy = st.vy;
  in.vw = st.vw;
  in.vh = st.vh;
  in.depth_near = st.depth_near;
  in.depth_far = st.depth_far;
  return in;
}

void window_vertices_scalar(const SetupState& st, const ClipPlanes& planes, const float* vertices, int stride,
                            int count, std::uint32_t* codes, float* records, int record_stride, std::int32_t* xy) {
  for (int i = 0; i < count; ++i) {
    const float* v = vertices + std::size_t(i) * std::size_t(stride);
    const bool finite = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]);
    const std::uint32_t code = finite ? outcode(planes, v) : 0x80000000u;
    codes[i] = code;
    xy[2 * i] = xy[2 * i + 1] = 0;
    if (code != 0) continue;
    const WindowVertex w = window_vertex(st, v);
    std::memcpy(records + std::size_t(i) * std::size_t(record_stride), &w, sizeof w);
    xy[2 * i] = w.X;
    xy[2 * i + 1] = w.Y;
  }
}

WindowVertex window_vertex(const SetupState& st, const float* clip) {
  double x, y, z, inv_w;
  window_of(st, clip, x, y, z, inv_w);
  return {snap(x), snap(y), float(z), float(inv_w)};
}

const TriangleSetup* setup_triangle(FrameArena& arena, const SetupState& st, const float* va, const float* vb,
                                    const float* vc, const float* provoking, std::uint64_t& stats_culled) {
  // Clipping keeps w > 0, but with extreme inputs (|coordinates| near FLT_MAX) its float
  // interpolation can round w to 0: never divide by such a w.
  for (const float* v : {va, vb, vc})
    if (!(v[3] > 0.0f) || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) || !std::isfinite(v[3]))
      return nullptr;
  const WindowVertex wa = window_vertex(st, va), wb = window_vertex(st, vb), wc = window_vertex(st, vc);
  for (const WindowVertex* w : {&wa, &wb, &wc})
    if (!std::isfinite(w->z) || !std::isfinite(w->inv_w)) return nullptr;
  return setup_triangle(arena, st, wa, wb, wc, va, vb, vc, provoking, stats_culled);
}

const TriangleSetup* setup_triangle(FrameArena& arena, const SetupState& st, const WindowVertex& wa,
                                    const WindowVertex& wb, const WindowVertex& wc, const float* va, const float* vb,
                                    const float* vc, const float* provoking, std::uint64_t& stats_culled) {
  const KernelSetup& ks = st.k();
  TriangleBounds tb;
  if (!triangle_bounds(ks, wa, wb, wc, tb, stats_culled)) return nullptr;
  std::int64_t area2 = tb.area2;
  const bool front = tb.front;
  // Rasterize counter-clockwise: swap vertices 1 and 2 of a clockwise triangle.
  const WindowVertex* w[3] = {&wa, &wb, &wc};
  const float* v[3] = {va, vb, vc};
  if (!tb.ccw) {
    std::swap(w[1], w[2]);
    std::swap(v[1], v[2]);
    area2 = -area2;
  }
  const std::int32_t x[3] = {w[0]->X, w[1]->X, w[2]->X};
  const std::int32_t y[3] = {w[0]->Y, w[1]->Y, w[2]->Y};
  constexpr std::int32_t half = kSubpixels / 2;
  const std::int32_t x0 = tb.x0, y0 = tb.y0, x1 = tb.x1, y1 = tb.y1;

  // The setup and its attributes in one allocation.
  const int face = front ? 0 : 1;
  const int n = ks.attribute_count[face];
  const std::int32_t* offsets = ks.attribute_offset[face];
  static_assert(sizeof(TriangleSetup) % alignof(float) == 0);
  const std::size_t floats = n ? 3 * std::size_t(n) + kKernelAttributeSlack : 0;
  void* memory = arena.allocate(sizeof(TriangleSetup) + sizeof(float) * floats, alignof(TriangleSetup));
  auto* t = new (memory) TriangleSetup;
  float* attr = n ? reinterpret_cast<float*>(static_cast<unsigned char*>(memory) + sizeof(TriangleSetup)) : nullptr;
  t->state = st.draw;
  t->kind = SetupKind::Triangle;
  t->draw = st.kernel;
  t->x0 = x0; t->y0 = y0; t->x1 = x1; t->y1 = y1;
  t->back_face = front ? 0 : 1;
  const double inv_area = 1.0 / double(area2);
  double lambda0[3], lambda_dx[3], lambda_dy[3];  // l_k at (x0, y0) and per pixel
  for (int k = 0; k < 3; ++k) {
    const int i = k == 2 ? 0 : k + 1, j = k == 0 ? 2 : k - 1;
    const std::int64_t dx = std::int64_t(x[j]) - x[i], dy = std::int64_t(y[j]) - y[i];
    // Fill rule (llvmpipe's, measured with OSMesa): a centre exactly on an edge belongs to the
    // triangle when the edge is a left edge (going down) or a bottom edge (going right), in
    // window coordinates with y up.
    const bool owns = dy < 0 || (dy == 0 && dx > 0);
    // E(P) = dx (Py - yi) - dy (Px - xi) at Px = 256 px + 128, Py = 256 py + 128
    //      = 256 (dx py - dy px) + C',   C' = dx (128 - yi) - dy (128 - xi).
    // With C' = 256 q + r (0 <= r < 256): E > 0, or E == 0 on an owned edge, exactly when
    // (dx py - dy px) + q + (r > 0 || owns ? 1 : 0) > 0.
    const std::int64_t cprime = dx * (half - y[i]) - dy * (half - x[i]);
    const std::int64_t q = cprime >> kSubpixelBits;
    const std::int64_t rem = cprime & (kSubpixels - 1);
    t->c[k] = q + ((rem > 0 || owns) ? 1 : 0);
    t->a[k] = static_cast<std::int32_t>(-dy);
    t->b[k] = static_cast<std::int32_t>(dx);
    t->X[k] = x[k];
    t->Y[k] = y[k];
    t->owns_edge[k] = owns;
    const std::int64_t e0 = std::int64_t(kSubpixels) * (dx * y0 - dy * x0) + cprime;
    lambda0[k] = double(e0) * inv_area;
    lambda_dx[k] = double(-dy * kSubpixels) * inv_area;
    lambda_dy[k] = double(dx * kSubpixels) * inv_area;
  }
  const double z[3] = {double(w[0]->z), double(w[1]->z), double(w[2]->z)};
  const double iw[3] = {double(w[0]->inv_w), double(w[1]->inv_w), double(w[2]->inv_w)};
  auto plane = [&](const double* value) {
    return Plane{float(lambda0[0] * value[0] + lambda0[1] * value[1] + lambda0[2] * value[2]),
                 float(lambda_dx[0] * value[0] + lambda_dx[1] * value[1] + lambda_dx[2] * value[2]),
                 float(lambda_dy[0] * value[0] + lambda_dy[1] * value[1] + lambda_dy[2] * value[2])};
  };
  t->z = plane(z);
  if (ks.offset) {
    const double dzdx = lambda_dx[0] * z[0] + lambda_dx[1] * z[1] + lambda_dx[2] * z[2];
    const double dzdy = lambda_dy[0] * z[0] + lambda_dy[1] * z[1] + lambda_dy[2] * z[2];
    t->z.c = float(lambda0[0] * z[0] + lambda0[1] * z[1] + lambda0[2] * z[2] + polygon_offset(ks, dzdx, dzdy));
  }
  if (ks.no_planes) {
    // Nothing is interpolated: such triangles read only depth and the flat colour.
    t->inv_w = t->bw1 = t->bw2 = Plane{0.0f, 0.0f, 0.0f};
  } else {
    t->inv_w = plane(iw);
    t->bw1 = Plane{float(lambda0[1] * iw[1]), float(lambda_dx[1] * iw[1]), float(lambda_dy[1] * iw[1])};
    t->bw2 = Plane{float(lambda0[2] * iw[2]), float(lambda_dx[2] * iw[2]), float(lambda_dy[2] * iw[2])};
  }

  // Attributes of the face this triangle shows.
  copy_flat(ks, face, provoking, t->flat_color, t->flat_secondary);
  t->attribute_count = n;
  for (int i = 0; i < n; ++i) {
    const float a0 = v[0][4 + offsets[i]];
    attr[3 * i + 0] = a0;
    attr[3 * i + 1] = v[1][4 + offsets[i]] - a0;
    attr[3 * i + 2] = v[2][4 + offsets[i]] - a0;
  }
  if (n) std::memset(attr + 3 * n, 0, sizeof(float) * kKernelAttributeSlack);
  t->attributes = attr;
  return t;
}

bool may_cover(const KernelTriangle& t, const Rect& r) {
  const std::int64_t xs[2] = {r.x, r.x + r.width - 1};
  const std::int64_t ys[2] = {r.y, r.y + r.height - 1};
  for (int k = 0; k < 3; ++k) {
    // The largest value of a linear function over a rectangle is at a corner.
    const std::int64_t ex = t.a[k] > 0 ? xs[1] : xs[0];
    const std::int64_t ey = t.b[k] > 0 ? ys[1] : ys[0];
    if (t.c[k] + t.a[k] * ex + t.b[k] * ey <= 0) return false;
  }
  return true;
}

}  // namespace shade::detail
