// Pixel colours for Gouraud and Phong shading (see fragment.hpp).
#include "fragment/fragment.hpp"

#include <cmath>

namespace shade::detail {

glm::vec4 shade_gouraud(const TriangleSetup& t, float fx, float fy) {
  float b1, b2;
  perspective_weights(t, fx, fy, b1, b2);
  const float* a = t.attributes;
  return {interpolate(a, 0, b1, b2), interpolate(a, 1, b1, b2), interpolate(a, 2, b1, b2),
          interpolate(a, 3, b1, b2)};
}

glm::vec4 shade_phong(const TriangleSetup& t, float fx, float fy) {
  const DrawState& s = *t.state;
  float b1, b2;
  perspective_weights(t, fx, fy, b1, b2);
  const float* a = t.attributes;
  const glm::vec3 eye(interpolate(a, 0, b1, b2), interpolate(a, 1, b1, b2), interpolate(a, 2, b1, b2));
  glm::vec3 n(interpolate(a, 3, b1, b2), interpolate(a, 4, b1, b2), interpolate(a, 5, b1, b2));
  const float len2 = glm::dot(n, n);
  if (len2 > 0.0f) n /= std::sqrt(len2);
  // Two-sided lighting lights a back face with the back material and -n; otherwise both
  // faces take the front colour.
  const bool back = t.back_face && s.lighting.two_sided;
  if (back) n = -n;
  SurfaceMaterial m;
  if (s.layout.front_material >= 0) {
    float packed[kMaterialFloats];
    for (int i = 0; i < kMaterialFloats; ++i) packed[i] = interpolate(a, 6 + i, b1, b2);
    m = unpack_material(packed);
  } else {
    m = back ? s.back_material : s.front_material;
    if (s.layout.color >= 0 && (back ? s.color_material_back : s.color_material_front)) {
      const glm::vec4 color(interpolate(a, 6, b1, b2), interpolate(a, 7, b1, b2),
                            interpolate(a, 8, b1, b2), interpolate(a, 9, b1, b2));
      apply_color_material(m, s.color_material_mode, color);
    }
  }
  return light_surface(s.lighting, m, eye, n);
}

}  // namespace shade::detail
