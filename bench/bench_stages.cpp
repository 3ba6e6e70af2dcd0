// Stage benchmarks: vertex lighting per light count, triangle setup, rasterization per shading
// model and whole frames, reported as Mtri/s and Mpix/s (Google Benchmark counters).
#include "core/arena.hpp"
#include "kernels/kernels.hpp"
#include "lighting/lighting.hpp"
#include "pipeline/draw_state.hpp"
#include "setup/setup.hpp"
#include "vertex/vertex.hpp"

#include <shade/shade.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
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

// The scene draw's back-to-front sort of a blended object (scene_draw_list), a sphere of
// range(0) segments (256: 65 000 triangles, 512: 261 000); range(1): the sort on or off.
void BM_BlendedSort(benchmark::State& state) {
  Scene scene = sphere_scene(int(state.range(0)), 1, Shading::Gouraud);
  scene.objects[0].alpha_mode = AlphaMode::Blend;
  scene.sort_blended_primitives = state.range(1) != 0;
  const double tris = double(scene.objects[0].mesh->indices.size() / 3);
  for (auto _ : state) benchmark::DoNotOptimize(scene_draw_list(scene));
  state.counters["Mtri/s"] = benchmark::Counter(tris * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BlendedSort)->ArgsProduct({{256, 512}, {0, 1}})->Unit(benchmark::kMillisecond);

// Renderer::index_range (what glDrawElements scans before it can draw) over the 3M indices of
// a 1M-triangle sphere (bench/compare.sh's): range(0) = threads. The same indices every
// iteration, so they come from the caches where they fit (12 MB).
void BM_IndexRange(benchmark::State& state) {
  const std::vector<std::uint32_t> indices = make_sphere(1, 1000, 501).indices;
  auto renderer = Renderer::create({int(state.range(0))});
  if (!renderer) {
    state.SkipWithError(renderer.message().c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(renderer->index_range(indices));
  state.counters["indices"] = benchmark::Counter(double(indices.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_IndexRange)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Vertex stage alone: range(0) = lights.
void BM_VertexLighting(benchmark::State& state) {
  const Mesh mesh = make_sphere(1, 256, 128);
  const std::vector<Light> lights = make_lights(int(state.range(0)));
  DrawCall c;
  c.positions = mesh.positions;
  c.normals = mesh.normals;
  c.lights = lights;
  c.front_material.specular = {1, 1, 1, 1};
  c.front_material.shininess = 40;
  std::vector<detail::EyeLight> eye;
  for (const Light& l : lights) eye.push_back(detail::prepare_light(l, false));
  detail::LightingSetup setup;
  setup.lights = eye;
  const detail::VaryingLayout layout = detail::make_layout(c, false, false);
  const detail::NormalTransform nt = detail::make_normal_transform(c.eye_from_object);
  std::vector<float> out(mesh.positions.size() * std::size_t(4 + layout.count));
  for (auto _ : state) {
    detail::process_vertices(detail::kernels(), c, setup, layout, nt, 0, mesh.positions.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["Mvert/s"] =
      benchmark::Counter(double(mesh.positions.size()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VertexLighting)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);

// The draw state of unlit Gouraud triangles (colours per vertex) over a size x size viewport,
// made as the renderer makes it (in `arena`), for this CPU's kernel table.
detail::DrawState* gouraud_state(detail::FrameArena& arena, int size, bool cull_back) {
  DrawCall c;
  c.shading = Shading::Gouraud;
  c.cull = cull_back;
  return detail::make_draw_state(arena, c, size, size, &detail::kernels());
}

// Triangle setup alone (small triangles of a dense sphere).
void BM_Setup(benchmark::State& state) {
  const Mesh mesh = make_sphere(1, 708, 355);
  const glm::mat4 clip_from_world = Camera::look_at({0, 0, 2.9f}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.1f, 20).clip_from_eye *
                                    Camera::look_at({0, 0, 2.9f}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.1f, 20).eye_from_world;
  detail::FrameArena state_arena;
  const detail::DrawState& st = *gouraud_state(state_arena, 1024, true);
  std::vector<float> verts(mesh.positions.size() * 8, 0.5f);
  std::vector<detail::WindowVertex> windows(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec4 c = clip_from_world * glm::vec4(mesh.positions[i], 1.0f);
    for (int k = 0; k < 4; ++k) verts[i * 8 + std::size_t(k)] = c[k];
    windows[i] = detail::window_vertex(st.setup, &verts[i * 8]);
  }
  detail::FrameArena arena;
  std::uint64_t culled = 0;
  const std::size_t triangles = mesh.indices.size() / 3;
  for (auto _ : state) {
    arena.reset();
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::uint32_t* i = &mesh.indices[3 * t];
      benchmark::DoNotOptimize(detail::setup_triangle(arena, st.setup, windows[i[0]], windows[i[1]], windows[i[2]],
                                                      &verts[i[0] * 8], &verts[i[1] * 8], &verts[i[2] * 8],
                                                      &verts[i[2] * 8], culled));
    }
  }
  state.counters["Mtri/s"] = benchmark::Counter(double(triangles) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Setup)->Unit(benchmark::kMillisecond);

// The triangle kernel (this CPU's table) on 4096 Gouraud triangles inside one 64x64 tile,
// range(0) pixels across (about range(0)^2 / 2 pixels each), depth test on, a fresh depth
// buffer every pass: Mtri/s and Mpix/s of covered pixels.
void BM_RasterTriangle(benchmark::State& state) {
  const float size = float(state.range(0));
  detail::FrameArena state_arena;
  const detail::DrawState& st = *gouraud_state(state_arena, 64, false);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  detail::FrameArena arena;
  std::vector<const detail::TriangleSetup*> setups;
  std::uint64_t culled = 0;
  double pixels = 0;
  while (setups.size() < 4096) {
    const float ox = u(rng) * (64 - size), oy = u(rng) * (64 - size);
    float v[3][8];
    for (auto& vert : v) {
      vert[0] = (ox + u(rng) * size) / 32.0f - 1.0f;
      vert[1] = (oy + u(rng) * size) / 32.0f - 1.0f;
      vert[2] = u(rng) * 2 - 1;
      vert[3] = 1.0f;
      for (int c = 0; c < 4; ++c) vert[4 + c] = u(rng);
    }
    if (const detail::TriangleSetup* t = detail::setup_triangle(arena, st.setup, v[0], v[1], v[2], v[2], culled)) {
      setups.push_back(t);
      // Covered pixels on average: the area in pixels (NDC x 32 at 64 pixels a side).
      const double ax = double(v[1][0] - v[0][0]), ay = double(v[1][1] - v[0][1]);
      const double bx = double(v[2][0] - v[0][0]), by = double(v[2][1] - v[0][1]);
      pixels += std::fabs(ax * by - bx * ay) * 32.0 * 32.0 / 2.0;
    }
  }
  std::vector<std::uint8_t> color(64 * 64 * 4);
  std::vector<float> depth(64 * 64);
  std::vector<std::int32_t> winners(64 * 64, 0);
  const detail::KernelTarget target{color.data(), 64 * 4, depth.data(), 64};
  const detail::KernelTile tile{0, 0, 64, 64, winners.data(), 0};
  const detail::Kernels& k = detail::kernels();
  for (auto _ : state) {
    std::fill(depth.begin(), depth.end(), 1.0f);
    for (const detail::TriangleSetup* t : setups) k.raster_triangle(*t, st.kernel.fragment, tile, target, 0);
    benchmark::DoNotOptimize(color.data());
  }
  state.counters["Mtri/s"] = benchmark::Counter(double(setups.size()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["Mpix/s"] = benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(k.isa);
}
BENCHMARK(BM_RasterTriangle)->Arg(2)->Arg(4)->Arg(8)->Arg(32)->Unit(benchmark::kMicrosecond);

// Per-pixel lighting, the work of deferred Phong: the lighting kernel on 256 points (one batch)
// with range(0) lights (directional and attenuated positional): Mpix/s.
void BM_PixelLighting(benchmark::State& state) {
  const std::vector<Light> lights = make_lights(int(state.range(0)));
  detail::LightingSetup setup;
  std::vector<detail::EyeLight> eye;
  for (const Light& l : lights) eye.push_back(detail::prepare_light(l, false));
  setup.lights = eye;
  std::vector<detail::KernelLight> kl(eye.size());
  const detail::KernelLighting kernel_lighting = detail::kernel_lighting(setup, kl.data());
  constexpr int n = 256;
  std::vector<float> columns(std::size_t(n) * 10);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& c : columns) c = u(rng);
  float material[detail::kMaterialFloats];
  detail::pack_material(detail::surface_of(Material{}), material);
  detail::KernelSurface surf{};
  for (int c = 0; c < 3; ++c) {
    surf.position[c] = columns.data() + c * n;
    surf.normal[c] = columns.data() + (3 + c) * n;
  }
  for (int c = 0; c < detail::kMaterialFloats; ++c) surf.material[c] = material + c;
  surf.material_stride = 0;
  surf.normal_sign = 1.0f;
  surf.normalize_normals = 1;
  std::vector<float> out(std::size_t(n) * 4);
  const detail::KernelOutput o{{out.data(), out.data() + n, out.data() + 2 * n, out.data() + 3 * n}};
  const detail::Kernels& k = detail::kernels();
  for (auto _ : state) {
    k.light_points(kernel_lighting, surf, n, o);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["Mpix/s"] = benchmark::Counter(double(n) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(k.isa);
}
BENCHMARK(BM_PixelLighting)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
