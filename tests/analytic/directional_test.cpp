// Analytic test: a large plane lit by one directional light, no ambient and no specular, has
// the colour round(255 * max(n.l, 0) * d_m * d_l) at every pixel (spec section 5), whatever the
// shading model (flat, Gouraud, Phong), camera (orthographic, perspective), back end and threads.
// Through the public Scene API: the light is given in world space and moved by the camera.
#include "support/analytic_scene.hpp"

#include <gtest/gtest.h>
#include <shade/shade.hpp>

#include <glm/glm.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace {

using namespace shade::test::analytic;

constexpr int kSize = 64;
// Tolerance: one 8-bit step. The expected value is rounded from the exact n.l; the renderer
// rounds a float result, so a value within float error of a .5 boundary may land one step off.
constexpr int kTolerance = 1;

const glm::vec4 kDiffuse{0.8f, 0.6f, 1.0f, 1.0f};
const glm::vec3 kLightColor{1.0f, 0.5f, 0.75f};

struct CameraCase {
  const char* name;
  shade::Camera camera;
};

// Both look straight down at the plane y = 0 from (0, 4, 0).
std::vector<CameraCase> cameras() {
  return {
      {"orthographic", shade::Camera::orthographic({0, 4, 0}, {0, 0, 0}, {0, 0, -1}, 2.0f, 1.0f, 0.1f, 20.0f)},
      {"perspective", shade::Camera::look_at({0, 4, 0}, {0, 0, 0}, {0, 0, -1}, 60.0f, 1.0f, 0.1f, 20.0f)},
      // Oblique: looking at the plane at 45 degrees; the plane still fills the view.
      {"oblique", shade::Camera::look_at({0, 3, 3}, {0, 0, 0}, {0, 1, 0}, 50.0f, 1.0f, 0.1f, 100.0f)},
  };
}

class DirectionalPlane : public testing::TestWithParam<BackendCase> {};

TEST_P(DirectionalPlane, ColourIsNDotLTimesDiffuse) {
  auto renderer = shade::Renderer::create(options_of(GetParam()));
  ASSERT_TRUE(renderer) << renderer.message();
  auto fb = shade::Framebuffer::create(kSize, kSize);
  ASSERT_TRUE(fb) << fb.message();

  // World directions towards the light and n.l with n = (0,1,0) (the y component once
  // normalized): (0,1,0) -> 1; (0,4,3)/5 -> 0.8; (1,1,1)/sqrt3 -> 0.57735; (-2,2,1)/3 -> 0.6667;
  // (3,1,0)/sqrt10 -> 0.31623; (0,-1,1)/sqrt2 (below the plane) -> 0.
  const glm::vec3 directions[] = {{0, 1, 0}, {0, 4, 3}, {1, 1, 1}, {-2, 2, 1}, {3, 1, 0}, {0, -1, 1}};
  shade::Material material;
  material.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  material.diffuse = kDiffuse;
  material.specular = {0.0f, 0.0f, 0.0f, 1.0f};

  shade::SceneObject plane;
  plane.mesh = std::make_shared<shade::Mesh>(shade::make_plane(200.0f, 200.0f, 2));
  plane.front_material = material;
  plane.back_material = material;

  for (const CameraCase& cam : cameras()) {
    for (shade::Shading shading : {shade::Shading::Flat, shade::Shading::Gouraud, shade::Shading::Phong}) {
      for (const glm::vec3& dir : directions) {
        const float n_dot_l = std::max(glm::normalize(dir).y, 0.0f);
        const std::string name = std::string("directional_") + cam.name + "_" + shade::to_string(shading) + "_" +
                                 std::to_string(int(std::lround(n_dot_l * 1000.0f)));
        SCOPED_TRACE(name);
        shade::Scene scene;
        scene.camera = cam.camera;
        scene.light_model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
        scene.lights = {shade::Light::directional(dir, kLightColor)};
        scene.objects = {plane};
        scene.shading = shading;
        ASSERT_TRUE(renderer->render(scene, *fb));

        const std::array<int, 3> expected{unorm8(double(n_dot_l * kDiffuse.r * kLightColor.r)),
                                          unorm8(double(n_dot_l * kDiffuse.g * kLightColor.g)),
                                          unorm8(double(n_dot_l * kDiffuse.b * kLightColor.b))};
        PixelReport report;
        for (int y = 0; y < kSize; ++y)
          for (int x = 0; x < kSize; ++x) {
            report.expect(x, y, fb->pixel(x, y), expected, kTolerance);
            ASSERT_EQ(fb->pixel(x, y)[3], 255) << "alpha = d_m.a = 1 at (" << x << ", " << y << ")";
          }
        EXPECT_TRUE(report.result());
        save_image(*fb, name, report.failed() > 0);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, DirectionalPlane, testing::ValuesIn(all_backend_cases()), backend_case_name);

}  // namespace
