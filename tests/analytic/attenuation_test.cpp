// Analytic test: a point light above the plane y = 0 (Phong shading, spec sections 2 and 5):
// each pixel's colour is d_m d_l (n.l) / (k0 + k1 d + k2 d^2), with d and n.l from that
// pixel's own world position (the ray through its centre meets the plane there).
#include "support/analytic_scene.hpp"

#include <gtest/gtest.h>
#include <shade/shade.hpp>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace shade::test::analytic;

constexpr int kSize = 96;
// One 8-bit step: the expectation is rounded from the exact value, the renderer rounds a float.
constexpr int kTolerance = 1;

struct AttenuationCase {
  const char* name;
  glm::vec3 light;
  float k0, k1, k2;
};

struct CameraCase {
  const char* name;
  shade::Camera camera;
};

std::vector<CameraCase> cameras() {
  return {
      {"orthographic", shade::Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 2.0f, 1.0f, 0.1f, 20.0f)},
      // Oblique perspective: the plane is seen at 45 degrees and the near plane cuts it.
      {"perspective", shade::Camera::look_at({0, 3, 3}, {0, 0, 0}, {0, 1, 0}, 50.0f, 1.0f, 0.1f, 100.0f)},
  };
}

class PointLightPlane : public testing::TestWithParam<BackendCase> {};

TEST_P(PointLightPlane, InverseQuadraticAttenuation) {
  auto renderer = shade::Renderer::create(options_of(GetParam()));
  ASSERT_TRUE(renderer) << renderer.message();
  auto fb = shade::Framebuffer::create(kSize, kSize);
  ASSERT_TRUE(fb) << fb.message();

  const glm::vec4 diffuse{0.9f, 0.7f, 1.0f, 1.0f};
  const glm::vec3 light_color{1.0f, 0.8f, 0.6f};
  // Below the light (d = h, n.l = 1) these give: 1 / (0.5 + 0.4 + 0.3) = 0.833;
  // 1 / (0 + 0 + 0.25 * 4) = 1 at h = 2 (pure inverse square); 1 / (1 + 1.5) = 0.4 at h = 1.5.
  const AttenuationCase cases[] = {
      {"mixed", {0.3f, 1.0f, -0.2f}, 0.5f, 0.4f, 0.3f},
      {"quadratic", {-0.4f, 2.0f, 0.5f}, 0.0f, 0.0f, 0.25f},
      {"linear", {0.0f, 1.5f, 0.0f}, 1.0f, 1.0f, 0.0f},
  };
  shade::Material material;
  material.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  material.diffuse = diffuse;
  material.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  shade::SceneObject plane;
  plane.mesh = std::make_shared<shade::Mesh>(shade::make_plane(200.0f, 200.0f, 1));
  plane.front_material = material;

  for (const CameraCase& cam : cameras()) {
    for (const AttenuationCase& k : cases) {
      const std::string name = std::string("attenuation_") + cam.name + "_" + k.name;
      SCOPED_TRACE(name);
      shade::Light light = shade::Light::point(k.light, light_color);
      light.constant_attenuation = k.k0;
      light.linear_attenuation = k.k1;
      light.quadratic_attenuation = k.k2;
      shade::Scene scene;
      scene.camera = cam.camera;
      scene.light_model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
      scene.lights = {light};
      scene.objects = {plane};
      scene.shading = shade::Shading::Phong;
      ASSERT_TRUE(renderer->render(scene, *fb));

      const glm::mat4 clip_from_world = scene.camera.clip_from_eye * scene.camera.eye_from_world;
      PixelReport report;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          const glm::dvec3 p = pixel_on_plane(clip_from_world, kSize, kSize, x, y, {0, 1, 0}, 0.0);
          const glm::dvec3 to_light = glm::dvec3(k.light) - p;
          const double d = glm::length(to_light);
          const double n_dot_l = to_light.y / d;  // n = (0,1,0)
          const double att = 1.0 / (double(k.k0) + double(k.k1) * d + double(k.k2) * d * d);
          const std::array<int, 3> expected{unorm8(double(diffuse.r * light_color.r) * n_dot_l * att),
                                            unorm8(double(diffuse.g * light_color.g) * n_dot_l * att),
                                            unorm8(double(diffuse.b * light_color.b) * n_dot_l * att)};
          report.expect(x, y, fb->pixel(x, y), expected, kTolerance);
        }
      EXPECT_TRUE(report.result());
      save_image(*fb, name, report.failed() > 0);
    }
  }
}

// Attenuation scales every term of the bracket (spec section 5): the ambient, diffuse and
// specular parts are put in separate channels (a_m red, d_m green, s_m blue) so each shows
// alone: red a_l att, green d_l (n.l) att, blue s_l (n.h)^f att with the infinite viewer's
// h = normalize(l + e), e the eye's +z axis (in world coordinates: the third row of the
// camera's rotation).
TEST_P(PointLightPlane, EveryTermIsAttenuated) {
  auto renderer = shade::Renderer::create(options_of(GetParam()));
  ASSERT_TRUE(renderer) << renderer.message();
  auto fb = shade::Framebuffer::create(kSize, kSize);
  ASSERT_TRUE(fb) << fb.message();
  const glm::vec3 light_pos{0.3f, 1.0f, -0.2f};
  const double k0 = 0.5, k1 = 0.4, k2 = 0.3, a_l = 0.6, d_l = 0.9, s_l = 1.0, shininess = 4.0;
  shade::Light light = shade::Light::point(light_pos);
  light.ambient = {float(a_l), float(a_l), float(a_l), 1.0f};
  light.diffuse = {float(d_l), float(d_l), float(d_l), 1.0f};
  light.specular = {float(s_l), float(s_l), float(s_l), 1.0f};
  light.constant_attenuation = float(k0);
  light.linear_attenuation = float(k1);
  light.quadratic_attenuation = float(k2);
  shade::Material material;
  material.ambient = {1.0f, 0.0f, 0.0f, 1.0f};
  material.diffuse = {0.0f, 1.0f, 0.0f, 1.0f};
  material.specular = {0.0f, 0.0f, 1.0f, 1.0f};
  material.shininess = float(shininess);
  shade::SceneObject plane;
  plane.mesh = std::make_shared<shade::Mesh>(shade::make_plane(200.0f, 200.0f, 1));
  plane.front_material = material;
  for (const CameraCase& cam : cameras()) {
    SCOPED_TRACE(cam.name);
    shade::Scene scene;
    scene.camera = cam.camera;
    scene.light_model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
    scene.lights = {light};
    scene.objects = {plane};
    scene.shading = shade::Shading::Phong;
    ASSERT_TRUE(renderer->render(scene, *fb));
    const glm::mat4 clip_from_world = scene.camera.clip_from_eye * scene.camera.eye_from_world;
    const glm::dvec3 eye_z = glm::transpose(glm::dmat3(glm::mat3(scene.camera.eye_from_world))) * glm::dvec3(0, 0, 1);
    PixelReport report;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::dvec3 p = pixel_on_plane(clip_from_world, kSize, kSize, x, y, {0, 1, 0}, 0.0);
        const glm::dvec3 to_light = glm::dvec3(light_pos) - p;
        const double d = glm::length(to_light);
        const glm::dvec3 l = to_light / d;
        const double att = 1.0 / (k0 + k1 * d + k2 * d * d);
        const double n_dot_h = std::max(glm::normalize(l + eye_z).y, 0.0);  // n = (0,1,0); n.l > 0
        report.expect(x, y, fb->pixel(x, y),
                      {unorm8(a_l * att), unorm8(d_l * l.y * att), unorm8(s_l * std::pow(n_dot_h, shininess) * att)},
                      kTolerance);
      }
    EXPECT_TRUE(report.result());
    save_image(*fb, std::string("attenuation_every_term_") + cam.name, report.failed() > 0);
  }
}

// A directional light with attenuation constants set is not attenuated (w = 0): the plane
// shows n.l d_m d_l everywhere, here n.l = 1 and d_m d_l = 0.8 -> round(204) = 204.
TEST_P(PointLightPlane, DirectionalLightIgnoresAttenuation) {
  auto renderer = shade::Renderer::create(options_of(GetParam()));
  ASSERT_TRUE(renderer) << renderer.message();
  auto fb = shade::Framebuffer::create(kSize, kSize);
  ASSERT_TRUE(fb) << fb.message();
  shade::Light light = shade::Light::directional({0, 1, 0});
  light.constant_attenuation = 3.0f;
  light.linear_attenuation = 2.0f;
  light.quadratic_attenuation = 1.0f;
  shade::Material material;
  material.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  shade::SceneObject plane;
  plane.mesh = std::make_shared<shade::Mesh>(shade::make_plane(20.0f, 20.0f, 1));
  plane.front_material = material;
  shade::Scene scene;
  scene.camera = shade::Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 2.0f, 1.0f, 0.1f, 20.0f);
  scene.light_model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  scene.lights = {light};
  scene.objects = {plane};
  for (shade::Shading shading : {shade::Shading::Gouraud, shade::Shading::Phong}) {
    scene.shading = shading;
    ASSERT_TRUE(renderer->render(scene, *fb));
    PixelReport report;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) report.expect(x, y, fb->pixel(x, y), {204, 204, 204}, kTolerance);
    EXPECT_TRUE(report.result()) << shade::to_string(shading);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, PointLightPlane, testing::ValuesIn(all_backend_cases()), backend_case_name);

}  // namespace
