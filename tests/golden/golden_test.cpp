// Golden images: the demo (all three panels) and small scenes for the shading models, two-sided
// lighting and separate specular, each rendered through the reference and the tiled back end
// and compared with one reviewed PNG in tests/golden/images (SHADE_UPDATE_GOLDEN=1 rewrites).
#include "demo_scene.hpp"
#include "support/image_compare.hpp"

#include <gtest/gtest.h>
#include <shade/shade.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>
#include <ostream>
#include <string>

namespace {

using shade::test::matches_golden;
using shade::test::Tolerance;

// The golden files come from this renderer and were checked by eye, so the tolerance only has
// to absorb float differences between compilers, libm versions and instruction sets (powf and
// cosf results, SIMD versus scalar evaluation order). Those move a lit colour by well under one
// 8-bit step, which rounding can turn into 1/255, and two stacked roundings (lighting, then
// interpolation) into 2/255: so 2/255 per channel. A pixel centre that lands within a rounding
// error of an edge after the 28.4 fixed-point snap can change owner; 0.5% of the pixels covers
// those (~80 pixels of a 128x128 image, more than the few an edge flip can cause) while any
// real change in shading (a highlight, a spot edge, a facet) touches far more.
constexpr Tolerance kTolerance{2, 0.005};

struct BackendCase {
  shade::Backend backend;
  const char* name;
};
void PrintTo(const BackendCase& c, std::ostream* os) { *os << c.name; }

class Golden : public ::testing::TestWithParam<BackendCase> {
protected:
  shade::Renderer renderer() const {
    shade::RendererOptions o;
    o.backend = GetParam().backend;
    o.threads = 2;
    auto r = shade::Renderer::create(o);
    EXPECT_TRUE(r) << r.message();
    return std::move(*r);
  }
  std::string variant() const { return std::string(".") + GetParam().name; }
};

shade::Framebuffer render(shade::Renderer& r, const shade::Scene& scene, int width, int height) {
  auto fb = shade::Framebuffer::create(width, height);
  EXPECT_TRUE(fb) << fb.message();
  const shade::Status s = r.render(scene, *fb);
  EXPECT_TRUE(s) << s.message();
  return std::move(*fb);
}

shade::SceneObject object_of(shade::Mesh mesh, const shade::Material& front, const shade::Material& back) {
  shade::SceneObject o;
  o.mesh = std::make_shared<const shade::Mesh>(std::move(mesh));
  o.front_material = front;
  o.back_material = back;
  return o;
}

shade::Material plastic(glm::vec3 colour, float shininess) {
  shade::Material m;
  m.ambient = glm::vec4(colour, 1.0f);
  m.diffuse = glm::vec4(colour, 1.0f);
  m.specular = {0.8f, 0.8f, 0.8f, 1.0f};
  m.shininess = shininess;
  return m;
}

// Window coordinates (x, y up) of the pixel a world point lands on.
glm::ivec2 pixel_of(const shade::Camera& camera, glm::vec3 world, int width, int height) {
  const glm::vec4 clip = camera.clip_from_eye * camera.eye_from_world * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {int(std::floor((ndc.x + 1.0f) * 0.5f * float(width))), int(std::floor((ndc.y + 1.0f) * 0.5f * float(height)))};
}

// ---------------------------------------------------------------------------------------------
// The demo exactly as `shade demo --size 384x128` draws it: flat, Gouraud, Phong, labelled.
TEST_P(Golden, DemoAllPanels) {
  shade::Renderer r = renderer();
  const shade::Shading panels[] = {shade::Shading::Flat, shade::Shading::Gouraud, shade::Shading::Phong};
  auto image = shade_demo::render_demo(r, 384, 128, panels);
  ASSERT_TRUE(image) << image.message();
  EXPECT_TRUE(matches_golden(*image, "demo_all", kTolerance, variant()));
}

// ---------------------------------------------------------------------------------------------
// A 16 x 12 sphere whose upper right is inside a narrow spot cone: flat shows facets cut off
// whole at the cone's edge, Gouraud a blurred polygonal pool and highlight, Phong a round pool
// with a sharp edge and a round highlight.
shade::Scene spot_sphere_scene(shade::Shading shading) {
  shade::Scene s;
  s.shading = shading;
  s.background = {0.1f, 0.1f, 0.1f, 1.0f};
  s.camera = shade::Camera::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 34.0f, 1.0f, 1.0f, 10.0f);
  s.objects.push_back(object_of(shade::make_sphere(1.0f, 16, 12), plastic({0.25f, 0.45f, 0.9f}, 30.0f), {}));
  // From the upper right front towards a point a little right of and above the sphere's centre.
  const glm::vec3 from{2.0f, 2.0f, 3.0f};
  s.lights.push_back(shade::Light::spot(from, glm::vec3(0.25f, 0.25f, 0.0f) - from, 14.0f, 2.0f));
  return s;
}

TEST_P(Golden, SpotSphereFlat) {
  shade::Renderer r = renderer();
  EXPECT_TRUE(matches_golden(render(r, spot_sphere_scene(shade::Shading::Flat), 96, 96), "spot_sphere_flat",
                             kTolerance, variant()));
}
TEST_P(Golden, SpotSphereGouraud) {
  shade::Renderer r = renderer();
  EXPECT_TRUE(matches_golden(render(r, spot_sphere_scene(shade::Shading::Gouraud), 96, 96),
                             "spot_sphere_gouraud", kTolerance, variant()));
}
TEST_P(Golden, SpotSpherePhong) {
  shade::Renderer r = renderer();
  EXPECT_TRUE(matches_golden(render(r, spot_sphere_scene(shade::Shading::Phong), 96, 96), "spot_sphere_phong",
                             kTolerance, variant()));
}

// ---------------------------------------------------------------------------------------------
// An open tube (no caps) seen from above its rim: the outside of the near wall shows its front
// faces (orange front material), the inside of the far wall its back faces (teal back material).
shade::Mesh open_tube(float radius, float height, int segments) {
  shade::Mesh m;
  for (int i = 0; i <= segments; ++i) {
    const float t = float(i) / float(segments) * 6.2831853f;
    const glm::vec3 n(std::cos(t), 0.0f, -std::sin(t));
    m.positions.push_back(radius * n + glm::vec3(0.0f, -0.5f * height, 0.0f));
    m.positions.push_back(radius * n + glm::vec3(0.0f, 0.5f * height, 0.0f));
    m.normals.push_back(n);
    m.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    // bottom i, bottom i+1, top i+1, top i: counter-clockwise seen from outside.
    const std::uint32_t a = std::uint32_t(2 * i);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 3, a, a + 3, a + 1});
  }
  return m;
}

shade::Scene two_sided_scene(bool two_sided) {
  shade::Scene s;
  s.shading = shade::Shading::Phong;
  s.background = {0.1f, 0.1f, 0.1f, 1.0f};
  s.light_model.two_sided = two_sided;
  s.camera = shade::Camera::look_at({0.0f, 2.4f, 3.0f}, {0.0f, -0.1f, 0.0f}, {0, 1, 0}, 40.0f, 1.0f, 1.0f, 10.0f);
  s.objects.push_back(object_of(open_tube(1.0f, 1.6f, 24), plastic({0.9f, 0.5f, 0.15f}, 20.0f),
                                plastic({0.15f, 0.6f, 0.8f}, 20.0f)));
  s.lights.push_back(shade::Light::directional({0.4f, 1.0f, 0.9f}));
  return s;
}

TEST_P(Golden, TwoSidedOpenTubeSeenFromAbove) {
  shade::Renderer r = renderer();
  const shade::Scene scene = two_sided_scene(true);
  const shade::Framebuffer image = render(r, scene, 128, 128);
  EXPECT_TRUE(matches_golden(image, "two_sided_tube", kTolerance, variant()));

  // Worked out by hand: a point low on the inside of the far wall, (0, -0.3, -1), is seen from
  // the inside, a back face. Two-sided, it takes the back material (teal: blue > red) and the
  // flipped normal (0, 0, 1), which faces the light: lit. One-sided, the front material
  // (orange: red > blue) with the normal (0, 0, -1) facing away from the light: only ambient,
  // 0.2 * 0.9 * 255 = 46 red and 0.2 * 0.15 * 255 = 8 blue.
  const glm::ivec2 inside = pixel_of(scene.camera, {0.0f, -0.3f, -1.0f}, 128, 128);
  const auto lit = image.pixel(inside.x, inside.y);
  EXPECT_GT(lit[2], lit[0] + 40) << "two-sided inside pixel " << int(lit[0]) << "," << int(lit[1]) << "," << int(lit[2]);
  const shade::Framebuffer one_sided = render(r, two_sided_scene(false), 128, 128);
  const auto dark = one_sided.pixel(inside.x, inside.y);
  EXPECT_NEAR(dark[0], 46, 1);
  EXPECT_NEAR(dark[2], 8, 1);
}

// ---------------------------------------------------------------------------------------------
// Separate specular on a Gouraud sphere whose diffuse colour saturates near the highlight.
shade::Scene specular_scene(bool separate) {
  shade::Scene s;
  s.shading = shade::Shading::Gouraud;
  s.background = {0.1f, 0.1f, 0.1f, 1.0f};
  s.light_model.separate_specular = separate;
  s.camera = shade::Camera::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 34.0f, 1.0f, 1.0f, 10.0f);
  shade::Material m = plastic({0.9f, 0.2f, 0.1f}, 10.0f);
  m.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  s.objects.push_back(object_of(shade::make_sphere(1.0f, 14, 10), m, m));
  s.lights.push_back(shade::Light::directional({-0.5f, 0.6f, 1.0f}));
  return s;
}

TEST_P(Golden, SeparateSpecularGouraudSphere) {
  shade::Renderer r = renderer();
  const shade::Framebuffer separate = render(r, specular_scene(true), 96, 96);
  EXPECT_TRUE(matches_golden(separate, "separate_specular", kTolerance, variant()));

  // By hand: with primary p >= 0 and specular s >= 0 at each vertex, separate specular stores
  // clamp(p) + clamp(s) and single colour clamp(p + s); the first is never smaller, and linear
  // interpolation and the final clamp keep the order. So separate >= single at every pixel (up
  // to one rounding step), and strictly brighter where p + s > 1 at some vertex of a triangle
  // but not at all three: the red channel is saturated near the highlight already.
  const shade::Framebuffer single = render(r, specular_scene(false), 96, 96);
  int brighter = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const auto a = separate.pixel(x, y), b = single.pixel(x, y);
      for (int k = 0; k < 3; ++k) ASSERT_GE(int(a[std::size_t(k)]) + 1, int(b[std::size_t(k)])) << x << "," << y;
      if (int(a[1]) > int(b[1]) + 8) ++brighter;
    }
  // A floor well below the few hundred such pixels this sphere has; without separate specular
  // there are none.
  EXPECT_GT(brighter, 100);
}

INSTANTIATE_TEST_SUITE_P(Backends, Golden,
                         ::testing::Values(BackendCase{shade::Backend::Reference, "reference"},
                                           BackendCase{shade::Backend::Tiled, "tiled"}),
                         [](const ::testing::TestParamInfo<BackendCase>& param_info) { return std::string(param_info.param.name); });

}  // namespace
