#include <gtest/gtest.h>
#include <shade/shade.hpp>
TEST(Smoke, RendersSphere) {
  auto fb = shade::Framebuffer::create(64, 64);
  ASSERT_TRUE(fb);
  auto r = shade::Renderer::create();
  ASSERT_TRUE(r);
  shade::Scene s;
  s.camera = shade::Camera::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.1f, 10);
  s.lights.push_back(shade::Light::directional({0, 0, 1}));
  shade::SceneObject o;
  o.mesh = std::make_shared<shade::Mesh>(shade::make_sphere(1, 16, 8));
  s.objects.push_back(o);
  ASSERT_TRUE(r->render(s, *fb));
  auto p = fb->pixel(32, 32);
  EXPECT_GT(p[0], 100);
}
