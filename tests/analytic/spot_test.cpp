// Analytic test: a spot light at height h pointing straight down at the plane y = 0 (Phong
// shading, spec sections 2 and 5) lights a disc of radius h tan(cutoff); inside, a point at
// distance d from the light has t = cos a = h / d = n.l, so its colour is
// t^e (a_m a_l + t d_m d_l); outside it is 0, the light's ambient term included.
// Seen from above by an orthographic camera, so each pixel's world position is known exactly.
#include "support/analytic_scene.hpp"

#include <gtest/gtest.h>
#include <shade/shade.hpp>

#include <glm/glm.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace {

using namespace shade::test::analytic;

constexpr int kSize = 128;
constexpr float kHalfExtent = 2.0f;                           // the view is [-2, 2]^2 in x, z
constexpr double kPixel = 2.0 * double(kHalfExtent) / double(kSize);  // 1/32 world units
// One 8-bit step: the expectation is rounded from the exact value, the renderer rounds a float.
constexpr int kTolerance = 1;
constexpr float kDiffuse = 0.9f;
constexpr float kAmbient = 0.5f;       // a_m
constexpr float kLightAmbient = 0.2f;  // a_l

struct SpotCase {
  float height, cutoff_degrees, exponent;
};

class SpotDisc : public testing::TestWithParam<BackendCase> {};

TEST_P(SpotDisc, RadiusAndFallOff) {
  auto renderer = shade::Renderer::create(options_of(GetParam()));
  ASSERT_TRUE(renderer) << renderer.message();
  auto fb = shade::Framebuffer::create(kSize, kSize);
  ASSERT_TRUE(fb) << fb.message();

  // Radii h tan c: 2 tan 30 = 1.1547 (36.9 px), 1 tan 45 = 1 (32 px), 1 tan 60 = 1.7321
  // (55.4 px), 1.5 tan 20 = 0.5460 (17.5 px); all inside the 64 px half view.
  const SpotCase cases[] = {{2.0f, 30.0f, 0.0f}, {1.0f, 45.0f, 4.0f}, {1.0f, 60.0f, 2.0f}, {1.5f, 20.0f, 32.0f}};
  shade::Material material;
  material.ambient = {kAmbient, kAmbient, kAmbient, 1.0f};
  material.diffuse = {kDiffuse, kDiffuse, kDiffuse, 1.0f};
  material.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  shade::SceneObject plane;
  plane.mesh = std::make_shared<shade::Mesh>(shade::make_plane(4.0f * kHalfExtent, 4.0f * kHalfExtent, 1));
  plane.front_material = material;

  for (const SpotCase& k : cases) {
    const std::string name = "spot_h" + std::to_string(int(k.height * 10)) + "_c" +
                             std::to_string(int(k.cutoff_degrees)) + "_e" + std::to_string(int(k.exponent));
    SCOPED_TRACE(name);
    shade::Scene scene;
    scene.camera = shade::Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, kHalfExtent, 1.0f, 0.1f, 20.0f);
    scene.light_model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
    scene.lights = {shade::Light::spot({0, k.height, 0}, {0, -1, 0}, k.cutoff_degrees, k.exponent)};
    scene.lights[0].ambient = {kLightAmbient, kLightAmbient, kLightAmbient, 1.0f};
    scene.objects = {plane};
    scene.shading = shade::Shading::Phong;
    ASSERT_TRUE(renderer->render(scene, *fb));

    const glm::mat4 clip_from_world = scene.camera.clip_from_eye * scene.camera.eye_from_world;
    const double radius = double(k.height) * std::tan(glm::radians(double(k.cutoff_degrees)));
    PixelReport inside, outside, edge;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::dvec3 p = pixel_on_plane(clip_from_world, kSize, kSize, x, y, {0, 1, 0}, 0.0);
        const double rho = std::hypot(p.x, p.z);
        const double d = std::hypot(rho, double(k.height));
        const double t = double(k.height) / d;  // cos a = n.l
        const int lit = unorm8(std::pow(t, double(k.exponent)) *
                               (double(kAmbient * kLightAmbient) + t * double(kDiffuse)));
        const auto px = fb->pixel(x, y);
        if (rho < radius - kPixel) {
          inside.expect(x, y, px, {lit, lit, lit}, kTolerance);
        } else if (rho > radius + kPixel) {
          outside.expect(x, y, px, {0, 0, 0}, 0);  // no global ambient: nothing else lights it
        } else {
          // Within one pixel of the predicted edge: either lit as predicted or dark.
          if (px[0] != 0) edge.expect(x, y, px, {lit, lit, lit}, kTolerance);
        }
      }
    EXPECT_TRUE(inside.result()) << "inside the disc, radius " << radius;
    EXPECT_TRUE(outside.result()) << "outside the disc, radius " << radius;
    EXPECT_TRUE(edge.result()) << "on the edge, radius " << radius;
    EXPECT_GT(inside.checked(), 0);
    EXPECT_GT(outside.checked(), 0);
    save_image(*fb, name, inside.failed() + outside.failed() + edge.failed() > 0);

    // Along the +x axis (screen row through the centre, world z ~ 0): the pixel whose centre is
    // one pixel inside the predicted radius is lit, the one a pixel beyond it is dark. Column
    // of world x: (x + 0.5) * kPixel - kHalfExtent.
    const int row = kSize / 2;
    const int inner = int(std::floor((radius - kPixel) / kPixel + kSize / 2 - 0.5));
    const int outer = int(std::ceil((radius + kPixel) / kPixel + kSize / 2 - 0.5));
    EXPECT_GT(fb->pixel(inner, row)[0], 0) << "column " << inner;
    EXPECT_EQ(fb->pixel(outer, row)[0], 0) << "column " << outer;
  }
}

// The fall-off alone: the same light as a plain point light (cutoff 180) and as a spot
// (cutoff 60, exponent 4), h = 1. At radius r, t = cos a = n.l = 1 / sqrt(1 + r^2): the point
// light gives t, the spot t * t^4, so spot = point * t^4: r = 0.25 -> t^4 = 0.8858,
// r = 0.5 -> 0.64, r = 0.75 -> 0.4096, r = 1 -> 0.25.
TEST_P(SpotDisc, FallOffIsCosinePowerOfAngle) {
  auto renderer = shade::Renderer::create(options_of(GetParam()));
  ASSERT_TRUE(renderer) << renderer.message();
  auto spot_fb = shade::Framebuffer::create(kSize, kSize);
  auto point_fb = shade::Framebuffer::create(kSize, kSize);
  ASSERT_TRUE(spot_fb && point_fb);
  shade::Material material;
  material.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  material.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
  shade::SceneObject plane;
  plane.mesh = std::make_shared<shade::Mesh>(shade::make_plane(16.0f, 16.0f, 1));
  plane.front_material = material;
  shade::Scene scene;
  scene.camera = shade::Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, kHalfExtent, 1.0f, 0.1f, 20.0f);
  scene.light_model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  scene.objects = {plane};
  scene.shading = shade::Shading::Phong;
  scene.lights = {shade::Light::spot({0, 1, 0}, {0, -1, 0}, 60.0f, 4.0f)};
  ASSERT_TRUE(renderer->render(scene, *spot_fb));
  scene.lights = {shade::Light::point({0, 1, 0})};
  ASSERT_TRUE(renderer->render(scene, *point_fb));
  const glm::mat4 clip_from_world = scene.camera.clip_from_eye * scene.camera.eye_from_world;
  const int row = kSize / 2;
  for (double r : {0.25, 0.5, 0.75, 1.0}) {
    // The column whose centre (x + 0.5) * kPixel - kHalfExtent is nearest to r; t from that
    // centre's own position (r +- half a pixel, z = half a pixel).
    const int column = int(std::lround((r + double(kHalfExtent)) / kPixel - 0.5));
    const glm::dvec3 p = pixel_on_plane(clip_from_world, kSize, kSize, column, row, {0, 1, 0}, 0.0);
    const double t = 1.0 / std::sqrt(1.0 + p.x * p.x + p.z * p.z);
    const int spot = spot_fb->pixel(column, row)[0], point = point_fb->pixel(column, row)[0];
    SCOPED_TRACE("r = " + std::to_string(r));
    EXPECT_NEAR(point, unorm8(t), kTolerance);
    EXPECT_NEAR(spot, unorm8(std::pow(t, 5.0)), kTolerance);
    // The ratio: both values are rounded (+-0.5 each, the point's scaled by t^4 <= 1) and may
    // each be a step off, so 2 steps.
    EXPECT_NEAR(double(spot), double(point) * std::pow(t, 4.0), 2.0);
  }
  save_image(*spot_fb, "spot_falloff", HasFailure());
}

INSTANTIATE_TEST_SUITE_P(Backends, SpotDisc, testing::ValuesIn(all_backend_cases()), backend_case_name);

}  // namespace
