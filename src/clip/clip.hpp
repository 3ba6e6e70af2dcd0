// Homogeneous clipping in clip space (spec section 7, GL 2.1 section 2.12): near and far
// exactly, x and y against a guard band around the framebuffer (pixels outside it are
// scissored, so the image equals clipping to the view volume), and w > 0 so that nothing is
// divided by w <= 0. A vertex is `stride` floats: clip x y z w, then varyings, all interpolated
// linearly in clip space.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace shade::detail {

constexpr int kClipPlanes = 7;
constexpr int kMaxClipVertices = 3 + kClipPlanes;
// Window coordinates are kept within this many pixels outside the framebuffer, so that
// fixed-point setup (24.8) and 32-bit edge stepping in a tile cannot overflow.
constexpr float kGuardBand = 8192.0f;

struct ClipPlanes {
  // inside when dot(p, v) + d >= 0
  glm::vec4 p[kClipPlanes];
  float d[kClipPlanes];
};

// Planes for a viewport (x, y, w, h) and a framebuffer of fb_w x fb_h pixels.
ClipPlanes make_clip_planes(float vx, float vy, float vw, float vh, int fb_w, int fb_h);

// Bit i set: the vertex is outside plane i.
std::uint32_t outcode(const ClipPlanes& planes, const float* clip_xyzw);

// Clips triangle (a, b, c) against the planes named in `mask`. Writes up to
// kMaxClipVertices vertices of `stride` floats to `out` (a convex polygon, same winding) and
// returns their count (0 when nothing is left). `scratch` holds 2 * kMaxClipVertices vertices.
int clip_triangle(const ClipPlanes& planes, std::uint32_t mask, const float* a, const float* b,
                  const float* c, int stride, float* out, float* scratch);

// Clips segment (a, b) against the planes in `mask`; writes the kept part to out_a, out_b
// (`stride` floats each). Returns false when nothing is left.
bool clip_line(const ClipPlanes& planes, std::uint32_t mask, const float* a, const float* b, int stride,
               float* out_a, float* out_b);

// A point is kept when it lies inside the view volume itself (-w <= x, y, z <= w, w > 0).
bool point_in_view_volume(const float* clip_xyzw);

}  // namespace shade::detail
