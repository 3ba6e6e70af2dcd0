// Fragment stage: depth test and the colour of one covered pixel for each shading model
// (spec sections 6 and 7): flat (the provoking colour), Gouraud (perspective-correct colour)
// and Phong (perspective-correct eye position, normal and material, lit per pixel).
#pragma once

#include "framebuffer/framebuffer_view.hpp"
#include "setup/setup.hpp"

#include <cstring>

namespace shade::detail {

// Perspective-correct weights of vertices 1 and 2 at a pixel (fx, fy relative to x0, y0).
inline void perspective_weights(const TriangleSetup& t, float fx, float fy, float& b1, float& b2) {
  const float r = 1.0f / t.inv_w.at(fx, fy);
  b1 = t.bw1.at(fx, fy) * r;
  b2 = t.bw2.at(fx, fy) * r;
}

inline float interpolate(const float* a, int i, float b1, float b2) {
  return a[3 * i] + b1 * a[3 * i + 1] + b2 * a[3 * i + 2];
}

inline bool depth_passes(CompareFunc f, float z, float stored) {
  switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return z < stored;
    case CompareFunc::Equal: return z == stored;
    case CompareFunc::LessEqual: return z <= stored;
    case CompareFunc::Greater: return z > stored;
    case CompareFunc::NotEqual: return z != stored;
    case CompareFunc::GreaterEqual: return z >= stored;
    case CompareFunc::Always: return true;
  }
  return false;
}

inline std::uint8_t unorm8(float c) {
  c = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;  // NaN -> 0
  return static_cast<std::uint8_t>(c * 255.0f + 0.5f);
}

inline void store_color(std::uint8_t* p, const glm::vec4& c, std::uint32_t mask) {
  const std::uint8_t bytes[4] = {unorm8(c.r), unorm8(c.g), unorm8(c.b), unorm8(c.a)};
  std::uint32_t value, old;
  std::memcpy(&value, bytes, 4);
  std::memcpy(&old, p, 4);
  value = (value & mask) | (old & ~mask);
  std::memcpy(p, &value, 4);
}

// Colour from interpolated attribute values (the layout of attribute_offsets()).
glm::vec4 phong_color(const DrawState& s, bool back_face, const float* values);

glm::vec4 shade_gouraud(const TriangleSetup& t, float fx, float fy);
glm::vec4 shade_phong(const TriangleSetup& t, float fx, float fy);

enum class PixelShader { Flat, Gouraud, Phong };

inline PixelShader pixel_shader_of(const DrawState& s) {
  if (s.shading == Shading::Flat) return PixelShader::Flat;
  return s.pixel_lighting ? PixelShader::Phong : PixelShader::Gouraud;
}

// The depth test (with write) of spec section 7; false when the fragment is discarded.
inline bool depth_test_and_write(const DrawState& s, const FramebufferView& fb, int x, int y, float z) {
  if (!s.depth_test) return true;
  float* zp = fb.depth_row(y) + x;
  z = z > s.depth_min ? (z < s.depth_max ? z : s.depth_max) : s.depth_min;
  if (!depth_passes(s.depth_func, z, *zp)) return false;
  if (s.depth_write) *zp = z;
  return true;
}

// Depth-tests and shades pixel (x, y) of triangle t.
template <PixelShader S>
inline void shade_fragment(const TriangleSetup& t, int x, int y, const FramebufferView& fb) {
  const DrawState& s = *t.state;
  const float fx = float(x - t.x0), fy = float(y - t.y0);
  if (!depth_test_and_write(s, fb, x, y, t.z.at(fx, fy))) return;
  glm::vec4 c;
  if constexpr (S == PixelShader::Flat) {
    c = t.flat_color;
  } else if constexpr (S == PixelShader::Gouraud) {
    c = shade_gouraud(t, fx, fy);
  } else {
    c = shade_phong(t, fx, fy);
  }
  store_color(fb.color_row(y) + 4 * x, c, s.color_write_mask);
}

// A fragment of a line or point whose attribute values are already interpolated.
inline void shade_values_fragment(const DrawState& s, int x, int y, float z, const glm::vec4& flat,
                                  const float* values, const FramebufferView& fb) {
  if (!depth_test_and_write(s, fb, x, y, z)) return;
  glm::vec4 c;
  switch (pixel_shader_of(s)) {
    case PixelShader::Flat: c = flat; break;
    case PixelShader::Gouraud: c = {values[0], values[1], values[2], values[3]}; break;
    case PixelShader::Phong: c = phong_color(s, false, values); break;
  }
  store_color(fb.color_row(y) + 4 * x, c, s.color_write_mask);
}

}  // namespace shade::detail
