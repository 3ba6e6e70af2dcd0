// Stage benchmarks: vertex lighting per light count, triangle setup, rasterization per shading
// model and whole frames, reported as Mtri/s and Mpix/s (Google Benchmark counters).
#include "core/arena.hpp"
#include "lighting/lighting.hpp"
#include "setup/setup.hpp"
#include "vertex/vertex.hpp"

#include <shade/shade.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using namespace shade;

std::vector<Light> make_lights(int count) {
  std::vector<Light> lights;
  for (int i = 0; i < count; ++i) {
    Light l = Light::directional({std::cos(0.7f * float(i)), std::sin(0.9f * float(i)), 1.0f}, glm::vec3(0.3f));
    if (i % 2) {
      l = Light::point({std::cos(float(i)), 1.0f, 2.0f}, glm::vec3(0.3f));
      l.linear_attenuation = 0.1f;
    }
    l.eye_space = true;
    lights.push_back(l);
  }
  return lights;
}

Scene sphere_scene(int segments, int lights, Shading shading) {
  Scene s;
  s.camera = Camera::look_at({0, 0, 2.9f}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.1f, 20);
  s.lights = make_lights(lights);
  SceneObject o;
  o.mesh = std::make_shared<Mesh>(make_sphere(1, segments, segments / 2 + 1));
  o.front_material.specular = {1, 1, 1, 1};
  o.front_material.shininess = 40;
  s.objects.push_back(o);
  s.shading = shading;
  return s;
}

// Whole frames: range(0) = shading, range(1) = lights, range(2) = threads.
void BM_SphereFrame(benchmark::State& state) {
  const auto shading = Shading(state.range(0));
  Scene scene = sphere_scene(708, int(state.range(1)), shading);
  auto fb = Framebuffer::create(1024, 1024);
  auto r = Renderer::create({int(state.range(2)), Backend::Tiled});
  const double tris = double(scene.objects[0].mesh->indices.size() / 3);
  for (auto _ : state) {
    (void)r->render(scene, *fb);
  }
  state.counters["Mtri/s"] = benchmark::Counter(tris * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(to_string(shading));
}
BENCHMARK(BM_SphereFrame)->ArgsProduct({{0, 1, 2}, {1, 8}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

// Vertex stage alone: range(0) = lights.
void BM_VertexLighting(benchmark::State& state) {
  const Mesh mesh = make_sphere(1, 256, 128);
  const std::vector<Light> lights = make_lights(int(state.range(0)));
  DrawCall c;
  c.positions3 = mesh.positions;
  c.normals = mesh.normals;
  c.lights = lights;
  c.front_material.specular = {1, 1, 1, 1};
  c.front_material.shininess = 40;
  std::vector<detail::EyeLight> eye;
  for (const Light& l : lights) eye.push_back(detail::prepare_light(l, false));
  detail::LightingSetup setup;
  setup.lights = eye;
  const detail::VaryingLayout layout = detail::make_layout(c, false);
  const detail::NormalTransform nt = detail::make_normal_transform(c.eye_from_object);
  std::vector<float> out(mesh.positions.size() * std::size_t(4 + layout.count));
  for (auto _ : state) {
    detail::process_vertices(c, setup, layout, nt, 0, mesh.positions.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["Mvert/s"] =
      benchmark::Counter(double(mesh.positions.size()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VertexLighting)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);

// Triangle setup alone (small triangles of a dense sphere).
void BM_Setup(benchmark::State& state) {
  const Mesh mesh = make_sphere(1, 708, 355);
  const glm::mat4 clip_from_world = Camera::look_at({0, 0, 2.9f}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.1f, 20).clip_from_eye *
                                    Camera::look_at({0, 0, 2.9f}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.1f, 20).eye_from_world;
  detail::DrawState st;
  st.shading = Shading::Gouraud;
  st.layout.count = 4;
  st.layout.front_color = 0;
  st.raster_rect = {0, 0, 1024, 1024};
  st.vw = st.vh = 1024;
  st.cull_back = true;
  std::vector<float> verts(mesh.positions.size() * 8, 0.5f);
  std::vector<detail::WindowVertex> windows(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec4 c = clip_from_world * glm::vec4(mesh.positions[i], 1.0f);
    for (int k = 0; k < 4; ++k) verts[i * 8 + std::size_t(k)] = c[k];
    windows[i] = detail::window_vertex(st, &verts[i * 8]);
  }
  detail::FrameArena arena;
  std::uint64_t culled = 0;
  const std::size_t triangles = mesh.indices.size() / 3;
  for (auto _ : state) {
    arena.reset();
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::uint32_t* i = &mesh.indices[3 * t];
      benchmark::DoNotOptimize(detail::setup_triangle(arena, st, windows[i[0]], windows[i[1]], windows[i[2]],
                                                      &verts[i[0] * 8], &verts[i[1] * 8], &verts[i[2] * 8],
                                                      &verts[i[2] * 8], culled));
    }
  }
  state.counters["Mtri/s"] = benchmark::Counter(double(triangles) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Setup)->Unit(benchmark::kMillisecond);

}  // namespace
