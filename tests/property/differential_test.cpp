// Differential tests: seeded random triangles and random lit scenes rendered by
// Backend::Reference (scalar code only, no kernel) and by Backend::Tiled with every kernel table
// this CPU runs at 1, 2 and 3 threads, on framebuffers that are not multiples of the 64-pixel
// tile. Coverage and depth must be identical (depth bit for bit), colour within 1/255 of the
// reference, and the tiled image identical at every thread count of one ISA.
#include "support/raster_probe.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <memory>

namespace shade::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Size {
  int width, height;
};
const Size kSizes[] = {{1, 1}, {63, 65}, {130, 70}, {200, 129}};

struct Config {
  Backend backend;
  int threads;
  Isa isa;
  std::string name() const {
    return std::string(backend == Backend::Reference ? "reference" : std::string("tiled ") + to_string(isa)) + "/" +
           std::to_string(threads);
  }
};
// The reference, then each ISA this CPU runs at 1, 2 and 3 threads.
std::vector<Config> configs() {
  std::vector<Config> out{{Backend::Reference, 1, Isa::Auto}};
  for (Isa isa : {Isa::Baseline, Isa::Avx2, Isa::Avx512})
    if (isa_available(isa))
      for (int threads : {1, 2, 3}) out.push_back({Backend::Tiled, threads, isa});
  return out;
}
const std::vector<Config> kConfigs = configs();

// Renders `frame` with every configuration into a framebuffer of `size` and compares each with
// the reference (depth identical, colour within `tolerance`) and the tiled ones among
// themselves (identical).
void compare_configs(Size size, const std::function<void(Renderer&, Framebuffer&)>& frame, const std::string& what,
                     int tolerance = 1, const FramebufferOptions& options = {}) {
  std::vector<Framebuffer> images;
  for (const Config& c : kConfigs) {
    auto r = Renderer::create({c.threads, c.backend, c.isa});
    ASSERT_TRUE(r) << r.message();
    ASSERT_EQ(r->backend(), c.backend);
    auto fb = Framebuffer::create(size.width, size.height, options);
    ASSERT_TRUE(fb);
    frame(*r, *fb);
    images.push_back(std::move(*fb));
  }
  const std::string where = what + " " + std::to_string(size.width) + "x" + std::to_string(size.height);
  for (std::size_t i = 1; i < images.size(); ++i) {
    const FramebufferDiff d = compare(images[0], images[i]);
    EXPECT_EQ(d.depth_pixels, 0) << where << ", " << kConfigs[i].name() << " vs reference: " << d.first;
    EXPECT_EQ(d.stencil_pixels, 0) << where << ", " << kConfigs[i].name() << " vs reference: " << d.first;
    EXPECT_LE(d.max_color, tolerance) << where << ", " << kConfigs[i].name() << " vs reference: " << d.first;
    if (d.depth_pixels || d.max_color > tolerance) {
      save_png(images[0], "differential_" + what + "_reference");
      save_png(images[i], "differential_" + what + "_" + std::to_string(i));
    }
    if (kConfigs[i].threads > 1) {  // the same ISA at 1 thread is the config before
      const std::size_t one = i - std::size_t(kConfigs[i].threads - 1);
      const FramebufferDiff t = compare(images[one], images[i]);
      EXPECT_EQ(t.depth_pixels + t.color_pixels + t.stencil_pixels, 0) << where << ", " << kConfigs[i].name() << " vs " << kConfigs[one].name()
                                                    << ": " << t.first;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Random window-space triangles: sizes from 1/8 pixel to 30 times the screen, depths in and
// beyond [0, 1] (near and far clipping), in draws of 1 to 8 with random depth function,
// depth write, colour mask, shading, culling and scissor.
struct TriangleFrame {
  std::vector<glm::vec4> positions;
  std::vector<glm::vec4> colors;
  struct Draw {
    std::size_t first, count;
    CompareFunc func;
    bool depth_test, depth_write, cull, flat;
    std::array<bool, 4> mask;
    std::optional<Rect> scissor;
  };
  std::vector<Draw> draws;
  float clear_depth;
};

TriangleFrame random_frame(Rng& rng, Size size, int triangles, double max_log2_screens = 5) {
  TriangleFrame f;
  f.clear_depth = float(rng.uniform(0.3, 1.0));
  const CompareFunc funcs[] = {CompareFunc::Never,   CompareFunc::Less,     CompareFunc::Equal,
                               CompareFunc::LessEqual, CompareFunc::Greater, CompareFunc::NotEqual,
                               CompareFunc::GreaterEqual, CompareFunc::Always};
  const double screen = std::max(size.width, size.height);
  for (int t = 0; t < triangles;) {
    TriangleFrame::Draw d;
    d.first = f.positions.size();
    d.count = std::size_t(std::min(rng.integer(1, 8), triangles - t));
    // Mostly the common functions, so that depth actually decides.
    d.func = rng.chance(0.5) ? (rng.chance(0.5) ? CompareFunc::Less : CompareFunc::LessEqual) : funcs[rng.integer(0, 7)];
    d.depth_test = !rng.chance(0.1);
    d.depth_write = !rng.chance(0.15);
    d.cull = rng.chance(0.2);
    d.flat = rng.chance(0.3);
    d.mask = {true, true, true, true};
    if (rng.chance(0.1)) d.mask[std::size_t(rng.integer(0, 3))] = false;
    if (rng.chance(0.1))
      d.scissor = Rect{rng.integer(-5, size.width), rng.integer(-5, size.height), rng.integer(0, size.width + 5),
                       rng.integer(0, size.height + 5)};
    for (std::size_t k = 0; k < d.count; ++k, ++t) {
      const double extent = screen * std::pow(2.0, rng.uniform(-10, max_log2_screens));  // from 1/1024 screen
      const glm::dvec2 c(rng.uniform(-0.2, 1.2) * size.width, rng.uniform(-0.2, 1.2) * size.height);
      const double z = rng.uniform(-0.1, 1.1);
      for (int v = 0; v < 3; ++v) {
        f.positions.push_back(window_point(c.x + rng.uniform(-extent, extent), c.y + rng.uniform(-extent, extent),
                                           z + rng.uniform(-0.3, 0.3)));
        f.colors.push_back({float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)),
                            float(rng.uniform(0, 1))});
      }
    }
    f.draws.push_back(d);
  }
  return f;
}

void draw_frame(const TriangleFrame& f, Renderer& r, Framebuffer& fb, bool coverage_only) {
  r.clear(fb, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), f.clear_depth);
  std::vector<glm::vec4> ids;
  for (const TriangleFrame::Draw& d : f.draws) {
    const std::span<const glm::vec4> positions(f.positions.data() + d.first, 3 * d.count);
    DrawCall call = window_call(positions, fb.width(), fb.height());
    call.depth_test = d.depth_test;
    call.depth_func = d.func;
    call.depth_write = d.depth_write;
    call.cull = d.cull;
    call.scissor = d.scissor;
    if (coverage_only) {
      // Each triangle its own flat colour: its index in the frame, in RGB (exact in 8 bits).
      ids.assign(3 * d.count, glm::vec4(0.0f));
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const std::size_t id = (d.first + k) / 3 + 1;
        ids[k] = {float(id & 255) / 255.0f, float((id >> 8) & 255) / 255.0f, 0.0f, 1.0f};
      }
      call.colors = ids;
      call.shading = Shading::Flat;
      call.depth_test = false;
    } else {
      call.colors = std::span<const glm::vec4>(f.colors.data() + d.first, 3 * d.count);
      call.shading = d.flat ? Shading::Flat : Shading::Gouraud;
      call.color_mask = d.mask;
    }
    const Status s = r.draw(fb, call);
    ASSERT_TRUE(s) << s.message();
  }
  r.finish();
}

TEST(Differential, RandomTriangles) {
  Rng rng(2024);
  for (const Size size : kSizes) {
    for (int frame = 0; frame < 2; ++frame) {
      const TriangleFrame f = random_frame(rng, size, size.width == 1 ? 200 : 300);
      const std::string name = "triangles" + std::to_string(frame);
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) { draw_frame(f, r, fb, false); }, name);
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) { draw_frame(f, r, fb, true); }, name + "_ids", 0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Random lit scenes: spheres, tori, boxes and cylinders with random materials (some per
// vertex), colour material, lights of every kind, light model flags, flat / Gouraud / Phong,
// culling, normal modes, and a camera some objects come close to or pass behind.
Material random_material(Rng& rng) {
  Material m;
  auto c = [&](double lo, double hi) {
    return glm::vec4(float(rng.uniform(lo, hi)), float(rng.uniform(lo, hi)), float(rng.uniform(lo, hi)),
                     float(rng.uniform(0.5, 1)));
  };
  m.ambient = c(0, 0.5);
  m.diffuse = c(0, 1);
  m.specular = c(0, 1);
  m.emission = rng.chance(0.3) ? c(0, 0.3) : glm::vec4(0, 0, 0, 1);
  m.shininess = float(rng.uniform(0, 128));
  return m;
}

Light random_light(Rng& rng) {
  const glm::vec3 color(float(rng.uniform(0.2, 1)), float(rng.uniform(0.2, 1)), float(rng.uniform(0.2, 1)));
  const glm::vec3 where(float(rng.uniform(-4, 4)), float(rng.uniform(-4, 4)), float(rng.uniform(-2, 5)));
  Light l;
  switch (rng.integer(0, 2)) {
    case 0: l = Light::directional(where, color); break;
    case 1: l = Light::point(where, color); break;
    default: l = Light::spot(where, -where, float(rng.uniform(10, 90)), float(rng.uniform(0, 64)), color); break;
  }
  l.ambient = glm::vec4(color * 0.1f, 1.0f);
  if (rng.chance(0.4)) {
    l.constant_attenuation = float(rng.uniform(0.5, 1.5));
    l.linear_attenuation = float(rng.uniform(0, 0.3));
    l.quadratic_attenuation = float(rng.uniform(0, 0.1));
  }
  l.eye_space = rng.chance(0.2);
  return l;
}

Scene random_scene(Rng& rng, Size size, std::vector<std::shared_ptr<Mesh>>& keep) {
  Scene s;
  const float aspect = float(size.width) / float(size.height);
  s.camera = Camera::look_at({float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(3, 6))},
                             {0, 0, 0}, {0, 1, 0}, float(rng.uniform(30, 70)), aspect, 0.3f, 30.0f);
  const int lights = rng.integer(1, 4);
  for (int i = 0; i < lights; ++i) s.lights.push_back(random_light(rng));
  s.light_model.local_viewer = rng.chance(0.5);
  s.light_model.two_sided = rng.chance(0.5);
  s.light_model.separate_specular = rng.chance(0.3);
  s.light_model.ambient = glm::vec4(float(rng.uniform(0, 0.3)));
  s.shading = Shading(rng.integer(0, 2));
  s.cull_back_faces = rng.chance(0.3);
  s.normal_mode = NormalMode(rng.integer(0, 2));
  s.background = {0.05f, 0.1f, 0.15f, 1.0f};
  const int objects = rng.integer(2, 5);
  for (int i = 0; i < objects; ++i) {
    auto mesh = std::make_shared<Mesh>();
    switch (rng.integer(0, 3)) {
      case 0: *mesh = make_sphere(float(rng.uniform(0.5, 1.5)), rng.integer(6, 24), rng.integer(4, 12)); break;
      case 1: *mesh = make_torus(float(rng.uniform(0.6, 1.2)), float(rng.uniform(0.15, 0.4)), rng.integer(8, 24), rng.integer(6, 12)); break;
      case 2: *mesh = make_box(glm::vec3(float(rng.uniform(0.3, 1)), float(rng.uniform(0.3, 1)), float(rng.uniform(0.3, 1)))); break;
      default: *mesh = make_cylinder(float(rng.uniform(0.3, 0.8)), float(rng.uniform(0.5, 2)), rng.integer(6, 20)); break;
    }
    if (rng.chance(0.3)) {
      for (std::size_t k = 0; k < mesh->positions.size(); ++k)
        mesh->colors.push_back({float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), 1.0f});
    } else if (rng.chance(0.2)) {
      // A small palette, each vertex taking one of its entries.
      const int palette = rng.integer(1, 4);
      for (int k = 0; k < palette; ++k) mesh->materials.push_back({random_material(rng), random_material(rng)});
      for (std::size_t k = 0; k < mesh->positions.size(); ++k)
        mesh->material_index.push_back(std::uint32_t(rng.integer(0, palette - 1)));
    }
    keep.push_back(mesh);
    SceneObject o;
    o.mesh = mesh;
    // Within reach of the camera: some objects come near or pass the near plane.
    const glm::vec3 at(float(rng.uniform(-2, 2)), float(rng.uniform(-1.5, 1.5)), float(rng.uniform(-2, 4.5)));
    o.world_from_object = glm::translate(glm::mat4(1.0f), at) *
                          glm::rotate(glm::mat4(1.0f), float(rng.uniform(0, 2 * kPi)),
                                      glm::normalize(glm::vec3(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), 0.5f))) *
                          glm::scale(glm::mat4(1.0f), glm::vec3(float(rng.uniform(0.6, 1.4)), float(rng.uniform(0.6, 1.4)),
                                                                float(rng.uniform(0.6, 1.4))));
    o.front_material = random_material(rng);
    o.back_material = random_material(rng);
    if (!mesh->colors.empty()) {
      o.color_material.enabled = true;
      o.color_material.mode = ColorMaterialMode(rng.integer(0, 4));
    }
    if (rng.chance(0.5)) o.shading = Shading(rng.integer(0, 2));
    o.lighting = !rng.chance(0.1);
    s.objects.push_back(o);
  }
  return s;
}

TEST(Differential, RandomScenes) {
  Rng rng(77);
  for (const Size size : kSizes) {
    for (int i = 0; i < 4; ++i) {
      std::vector<std::shared_ptr<Mesh>> meshes;
      const Scene scene = random_scene(rng, size, meshes);
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        const Status s = r.render(scene, fb);
        ASSERT_TRUE(s) << s.message();
        // One image per size to look at.
        if (i == 0 && r.backend() == Backend::Reference)
          save_png(fb, "differential_scene_" + std::to_string(size.width) + "x" + std::to_string(size.height));
      }, "scene" + std::to_string(i));
    }
  }
}

// Draws large enough for the renderer to set up their triangles in parallel (thousands of
// triangles in one draw): the tiles must still see them in submission order.
TEST(Differential, LargeDraws) {
  Rng rng(31);
  const Size size{130, 70};
  TriangleFrame f = random_frame(rng, size, 6000, -3);
  // One draw of all of them: depth Less, written, Gouraud.
  f.draws.assign(1, TriangleFrame::Draw{0, 6000, CompareFunc::Less, true, true, false, false,
                                        {true, true, true, true}, std::nullopt});
  compare_configs(size, [&](Renderer& r, Framebuffer& fb) { draw_frame(f, r, fb, false); }, "large_draw");
  compare_configs(size, [&](Renderer& r, Framebuffer& fb) { draw_frame(f, r, fb, true); }, "large_draw_ids", 0);
  // Large, small, large, large, without the depth test (the last writer wins): a large draw's
  // entries wait in the binning tasks' bins until the next draw, which must come after them
  // in every tile.
  // (Draws of 4096 triangles or more are binned in parallel.)
  TriangleFrame mixed = random_frame(rng, size, 13600, -3);
  mixed.draws.clear();
  for (const auto& [first, count] : {std::pair<std::size_t, std::size_t>{0, 4500}, {4500, 100}, {4600, 4500}, {9100, 4500}})
    mixed.draws.push_back(TriangleFrame::Draw{first, count, CompareFunc::Always, false, true, false, false,
                                              {true, true, true, true}, std::nullopt});
  compare_configs(size, [&](Renderer& r, Framebuffer& fb) { draw_frame(mixed, r, fb, false); }, "large_draws_mixed");
  std::vector<std::shared_ptr<Mesh>> meshes;
  Scene scene = random_scene(rng, size, meshes);
  auto fine = std::make_shared<Mesh>(make_sphere(1.2f, 100, 50));  // 9800 triangles
  meshes.push_back(fine);
  scene.objects.front().mesh = fine;
  compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
    const Status s = r.render(scene, fb);
    ASSERT_TRUE(s) << s.message();
  }, "large_scene");
}

// ---------------------------------------------------------------------------------------------
// The per-fragment operations (spec/fragment.md), one at a time and all together, through every
// path the tiled back end has for them: the triangle kernel's operation path (flat, Gouraud),
// deferred Phong where nearest_fragment_suffices() keeps it (stencil, any depth function, depth
// writes off, fog in the resolve), Phong lit per fragment where it does not (blending, the alpha
// test, a logic op, a partial colour mask), against the reference; stencil compared too.
enum class Op { Fog, AlphaTest, Stencil, Blend, LogicOp, Stipple, Offset, DepthFuncs, ClipPlanes, All };
const char* op_name(Op o) {
  switch (o) {
    case Op::Fog: return "fog";
    case Op::AlphaTest: return "alpha_test";
    case Op::Stencil: return "stencil";
    case Op::Blend: return "blend";
    case Op::LogicOp: return "logic_op";
    case Op::Stipple: return "stipple";
    case Op::Offset: return "offset";
    case Op::DepthFuncs: return "depth_funcs";
    case Op::ClipPlanes: return "clip_planes";
    case Op::All: return "all";
  }
  return "?";
}

// One draw's random state for `op` (and, for Op::All, every operation at random); user clip
// planes through random points of the box of half-size `extent` around `centre` (eye space).
struct DrawOps {
  Fog fog;
  AlphaTest alpha;
  StencilTest stencil;
  Blend blend;
  std::optional<LogicOp> logic;
  std::optional<std::array<std::uint32_t, 32>> stipple;
  PolygonOffset offset;
  bool depth_test = true, depth_write = true;
  CompareFunc depth_func = CompareFunc::Less;
  std::array<bool, 4> mask{true, true, true, true};
  std::vector<glm::vec4> clip_planes;

  DrawOps(Rng& rng, Op op, glm::vec3 centre, glm::vec3 extent) {
    const bool all = op == Op::All;
    auto on = [&](Op o) { return op == o || (all && rng.chance(0.5)); };
    auto func = [&] { return CompareFunc(rng.integer(0, 7)); };
    if (on(Op::Fog)) {
      fog.enabled = true;
      fog.mode = FogMode(rng.integer(0, 2));
      fog.per_vertex = rng.chance(0.3);
      fog.density = float(rng.uniform(0.05, 0.6));
      fog.start = float(rng.uniform(0, 3));
      fog.end = fog.start + float(rng.uniform(0.5, 6));
      fog.color = {float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), 1.0f};
    }
    if (on(Op::AlphaTest)) alpha = {true, func(), float(rng.uniform(0, 1))};
    if (on(Op::Stencil)) {
      stencil.enabled = true;
      stencil.func = func();
      stencil.reference = rng.integer(0, 5);
      stencil.value_mask = rng.chance(0.7) ? 0xff : std::uint8_t(rng.integer(0, 255));
      stencil.write_mask = rng.chance(0.7) ? 0xff : std::uint8_t(rng.integer(0, 255));
      stencil.fail = StencilOp(rng.integer(0, 7));
      stencil.depth_fail = StencilOp(rng.integer(0, 7));
      stencil.depth_pass = StencilOp(rng.integer(0, 7));
    }
    if (on(Op::Blend)) {
      blend.enabled = true;
      if (rng.chance(0.5)) {
        blend.src_rgb = blend.src_alpha = BlendFactor::SrcAlpha;
        blend.dst_rgb = blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
      } else {
        blend.src_rgb = BlendFactor(rng.integer(0, 14));
        blend.dst_rgb = BlendFactor(rng.integer(0, 14));
        blend.src_alpha = BlendFactor(rng.integer(0, 14));
        blend.dst_alpha = BlendFactor(rng.integer(0, 14));
        blend.equation_rgb = BlendEquation(rng.integer(0, 4));
        blend.equation_alpha = BlendEquation(rng.integer(0, 4));
      }
      blend.color = {float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1))};
    }
    if (on(Op::LogicOp)) logic = LogicOp(rng.integer(0, 15));
    if (on(Op::Stipple)) {
      std::array<std::uint32_t, 32> rows;
      for (std::uint32_t& r : rows) r = std::uint32_t(rng.next());
      stipple = rows;
    }
    if (on(Op::Offset)) offset = {true, false, false, float(rng.uniform(-2, 2)), float(rng.integer(-50, 50))};
    if (on(Op::DepthFuncs)) {
      depth_func = func();
      depth_write = rng.chance(0.5);
      depth_test = !rng.chance(0.1);
    }
    if (on(Op::ClipPlanes)) {
      const int n = rng.integer(1, 3);
      for (int i = 0; i < n; ++i) {
        const glm::vec3 normal = glm::normalize(glm::vec3(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)),
                                                          float(rng.uniform(-1, 1))) + glm::vec3(0, 0, 1e-3f));
        const glm::vec3 through = centre + extent * glm::vec3(float(rng.uniform(-0.6, 0.6)), float(rng.uniform(-0.6, 0.6)),
                                                              float(rng.uniform(-0.6, 0.6)));
        clip_planes.push_back(glm::vec4(normal, -glm::dot(normal, through)));
      }
    }
    if (all && rng.chance(0.2)) mask[std::size_t(rng.integer(0, 3))] = false;
  }

  void apply(DrawCall& c) const {
    c.fog = fog;
    c.alpha_test = alpha;
    c.stencil = stencil;
    c.blend = blend;
    c.logic_op = logic;
    c.polygon_stipple = stipple;
    c.polygon_offset = offset;
    c.depth_test = depth_test;
    c.depth_write = depth_write;
    c.depth_func = depth_func;
    c.color_mask = mask;
    c.clip_planes = clip_planes;
  }
};

// Random window-space triangles (random_frame's), each draw with random operations; depths in
// [0.05, 0.95] so that fog's eye depth (here the identity modelview's |z| = window depth mapped
// by the projection) varies.
// (`texcoords` and `texturings`, when given: each draw textured.)
void draw_ops_frame(const TriangleFrame& f, const std::vector<DrawOps>& ops, Renderer& r, Framebuffer& fb,
                    const std::vector<glm::vec4>* texcoords = nullptr, const std::vector<Texturing>* texturings = nullptr) {
  r.clear(fb, glm::vec4(0.3f, 0.5f, 0.2f, 0.6f), f.clear_depth, std::nullopt, {true, true, true, true}, std::uint8_t(2));
  for (std::size_t i = 0; i < f.draws.size(); ++i) {
    const TriangleFrame::Draw& d = f.draws[i];
    const std::span<const glm::vec4> positions(f.positions.data() + d.first, 3 * d.count);
    DrawCall call = window_call(positions, fb.width(), fb.height());
    call.cull = d.cull;
    call.scissor = d.scissor;
    call.colors = std::span<const glm::vec4>(f.colors.data() + d.first, 3 * d.count);
    call.shading = d.flat ? Shading::Flat : Shading::Gouraud;
    if (texcoords && texturings) {
      call.texcoords = std::span<const glm::vec4>(texcoords->data() + d.first, 3 * d.count);
      call.texturing = (*texturings)[i];
    }
    ops[i].apply(call);
    const Status s = r.draw(fb, call);
    ASSERT_TRUE(s) << s.message();
  }
  r.finish();
}

// Lit spheres and tori in perspective with Phong (and some Gouraud and flat), each with random
// operations: deferred Phong where nearest_fragment_suffices(), lit per fragment where not.
struct LitObject {
  std::shared_ptr<Mesh> mesh;
  glm::mat4 eye_from_object;
  Material material;
  Shading shading;
  DrawOps ops;
};
void draw_lit_frame(const std::vector<LitObject>& objects, const std::vector<Light>& lights, Size size, Renderer& r,
                    Framebuffer& fb) {
  r.clear(fb, glm::vec4(0.1f, 0.1f, 0.2f, 1.0f), 1.0f, std::nullopt, {true, true, true, true}, std::uint8_t(1));
  const glm::mat4 projection =
      glm::perspective(glm::radians(50.0f), float(size.width) / float(size.height), 0.5f, 20.0f);
  for (const LitObject& o : objects) {
    DrawCall call;
    call.positions = o.mesh->positions;
    call.normals = o.mesh->normals;
    call.indices = o.mesh->indices;
    call.eye_from_object = o.eye_from_object;
    call.clip_from_eye = projection;
    call.lights = lights;
    call.front_material = call.back_material = o.material;
    call.shading = o.shading;
    call.normal_mode = NormalMode::Normalize;
    o.ops.apply(call);
    const Status s = r.draw(fb, call);
    ASSERT_TRUE(s) << s.message();
  }
  r.finish();
}

TEST(Differential, FragmentOperations) {
  Rng rng(4096);
  const FramebufferOptions stencil{true};
  for (const Op op : {Op::Fog, Op::AlphaTest, Op::Stencil, Op::Blend, Op::LogicOp, Op::Stipple, Op::Offset,
                      Op::DepthFuncs, Op::ClipPlanes, Op::All}) {
    for (const Size size : {Size{63, 65}, Size{130, 70}}) {
      TriangleFrame f = random_frame(rng, size, 150, 0);
      std::vector<DrawOps> ops;
      // Window-space triangles: eye space is window space (x, y in pixels, z the depth).
      const glm::vec3 window_centre(0.5f * float(size.width), 0.5f * float(size.height), 0.5f);
      const glm::vec3 window_extent(0.5f * float(size.width), 0.5f * float(size.height), 0.5f);
      for (std::size_t i = 0; i < f.draws.size(); ++i) ops.emplace_back(rng, op, window_centre, window_extent);
      const std::string name = std::string("ops_") + op_name(op);
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        draw_ops_frame(f, ops, r, fb);
        if (size.width == 130 && r.backend() == Backend::Reference) save_png(fb, "differential_" + name);
      }, name, 1, stencil);

      std::vector<std::shared_ptr<Mesh>> meshes = {std::make_shared<Mesh>(make_sphere(1.0f, 24, 12)),
                                                   std::make_shared<Mesh>(make_torus(0.8f, 0.3f, 24, 12))};
      std::vector<Light> lights;
      for (int i = 0; i < 3; ++i) lights.push_back(random_light(rng));
      for (Light& l : lights) l.eye_space = true;
      std::vector<LitObject> objects;
      for (int i = 0; i < 5; ++i) {
        Material m = random_material(rng);
        m.diffuse.a = float(rng.uniform(0.3, 1.0));
        const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(float(rng.uniform(-1.5, 1.5)),
                                                                         float(rng.uniform(-1, 1)),
                                                                         float(rng.uniform(-6, -3)))) *
                                glm::rotate(glm::mat4(1.0f), float(rng.uniform(0, 6)), glm::vec3(0.3f, 1.0f, 0.2f));
        const Shading shading = rng.chance(0.7) ? Shading::Phong : Shading(rng.integer(0, 1));
        objects.push_back({meshes[std::size_t(i % 2)], model, m, shading,
                           DrawOps(rng, op, glm::vec3(0, 0, -4.5f), glm::vec3(2.5f, 2.0f, 1.5f))});
      }
      // Blended layers of lit colours may each round the other way: 2/255 after several.
      const int tolerance = op == Op::Blend || op == Op::All ? 2 : 1;
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        draw_lit_frame(objects, lights, size, r, fb);
        if (size.width == 130 && r.backend() == Backend::Reference) save_png(fb, "differential_" + name + "_lit");
      }, name + "_lit", tolerance, stencil);
    }
  }
}

// Lines and points cut by user clip planes (eye space is window space here): random segments
// from a pixel long to far beyond the screen and random points, Gouraud coloured, depth tested,
// with one to three random planes per draw.
TEST(Differential, LinesAndPointsUnderClipPlanes) {
  Rng rng(5150);
  for (const Size size : {Size{63, 65}, Size{130, 70}}) {
    std::vector<glm::vec4> positions, colors;
    const double screen = std::max(size.width, size.height);
    for (int i = 0; i < 600; ++i) {
      const double extent = screen * std::pow(2.0, rng.uniform(-6, 2));
      const glm::dvec2 c(rng.uniform(-0.2, 1.2) * size.width, rng.uniform(-0.2, 1.2) * size.height);
      positions.push_back(window_point(c.x + rng.uniform(-extent, extent), c.y + rng.uniform(-extent, extent),
                                       rng.uniform(-0.1, 1.1)));
      colors.push_back({float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), 1.0f});
    }
    const glm::vec3 centre(0.5f * float(size.width), 0.5f * float(size.height), 0.5f);
    const glm::vec3 extent(0.5f * float(size.width), 0.5f * float(size.height), 0.5f);
    std::vector<DrawOps> ops;
    for (int d = 0; d < 12; ++d) ops.emplace_back(rng, Op::ClipPlanes, centre, extent);
    compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
      r.clear(fb, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f), 1.0f);
      for (int d = 0; d < 12; ++d) {
        const std::size_t first = std::size_t(d) * 50;
        DrawCall call = window_call(std::span<const glm::vec4>(positions.data() + first, 50), fb.width(), fb.height());
        call.colors = std::span<const glm::vec4>(colors.data() + first, 50);
        call.primitive = d % 3 == 2 ? Primitive::Points : Primitive::Lines;
        call.shading = d % 4 == 1 ? Shading::Flat : Shading::Gouraud;
        call.depth_test = true;
        ops[std::size_t(d)].apply(call);
        const Status s = r.draw(fb, call);
        ASSERT_TRUE(s) << s.message();
      }
      r.finish();
      if (size.width == 130 && r.backend() == Backend::Reference) save_png(fb, "differential_clip_lines_points");
    }, "clip_lines_points");
  }
}

// ---------------------------------------------------------------------------------------------
// Texturing: random textures (1D and 2D, 1 to 64 texels a side, with and without mipmaps and a
// border, every base format), samplers (every filter, wrap mode, border colour), environments
// and texture matrices, on random window-space triangles with random (s, t, r, q) per vertex
// (magnification to heavy minification, q not 1, coordinates far outside [0, 1]) and on lit
// scenes (every shading model, separate specular, given or generated coordinates). The kernels
// texture the same arithmetic as the scalar path, so only the lighting's last bit may differ.
Texture random_texture(Rng& rng) {
  const int dimensions = rng.chance(0.2) ? 1 : 2;
  const int width = 1 << rng.integer(0, 6), height = dimensions == 1 ? 1 : 1 << rng.integer(0, 6);
  const TextureFormat format = TextureFormat(rng.integer(0, 5));
  auto texels = [&](int w, int h) {
    std::vector<std::uint8_t> px(std::size_t(w) * std::size_t(h) * 4);
    for (auto& b : px) b = std::uint8_t(rng.integer(0, 255));
    return px;
  };
  if (dimensions == 2 && rng.chance(0.8)) {
    const std::vector<std::uint8_t> px = texels(width, height);
    auto t = Texture::from_rgba8(px, width, height, format, rng.chance(0.8));
    EXPECT_TRUE(t) << t.message();
    return *t;
  }
  // Levels given one by one, with a border or not, all of them or only the first.
  const int border = rng.integer(0, 1);
  std::vector<TextureImage> levels;
  const bool mipmaps = rng.chance(0.6);
  for (int w = width, h = height;; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
    TextureImage im;
    im.width = w;
    im.height = h;
    im.border = border;
    im.rgba = texels(w + 2 * border, dimensions == 1 ? 1 : h + 2 * border);
    levels.push_back(std::move(im));
    if (!mipmaps || (w == 1 && h == 1)) break;
  }
  auto t = Texture::create(std::move(levels), format, dimensions);
  EXPECT_TRUE(t) << t.message();
  return *t;
}

Texturing random_texturing(Rng& rng) {
  Texturing tx;
  tx.texture = random_texture(rng);
  tx.sampler.min_filter = TextureFilter(rng.integer(0, 5));
  tx.sampler.mag_filter = rng.chance(0.5) ? TextureFilter::Nearest : TextureFilter::Linear;
  tx.sampler.wrap_s = TextureWrap(rng.integer(0, 2));
  tx.sampler.wrap_t = TextureWrap(rng.integer(0, 2));
  tx.sampler.border_color = {float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)),
                             float(rng.uniform(0, 1))};
  tx.function = TextureFunction(rng.integer(0, 3));
  tx.env_color = {float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1))};
  if (rng.chance(0.3))
    tx.texture_matrix = glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(float(rng.uniform(0.2, 4)), float(rng.uniform(0.2, 4)), 1.0f)),
                                    float(rng.uniform(0, 2 * kPi)), glm::vec3(0, 0, 1));
  return tx;
}

// Random texture coordinates, some projective, repeating the texture up to 128 times across.
std::vector<glm::vec4> random_texcoords(Rng& rng, std::size_t n) {
  std::vector<glm::vec4> texcoords(n);
  const double spread = std::pow(2.0, rng.uniform(-2, 7));  // texture repeats across a triangle
  for (glm::vec4& tc : texcoords) {
    const float q = rng.chance(0.5) ? 1.0f : float(rng.uniform(0.25, 2));
    tc = glm::vec4(float(rng.uniform(-spread, spread)), float(rng.uniform(-spread, spread)),
                   float(rng.uniform(0, 1)), 1.0f) * q;
  }
  return texcoords;
}

TEST(Differential, RandomTexturedTriangles) {
  Rng rng(4242);
  for (const Size size : kSizes) {
    for (int frame = 0; frame < 3; ++frame) {
      const TriangleFrame f = random_frame(rng, size, size.width == 1 ? 60 : 120, 1);
      const std::vector<glm::vec4> texcoords = random_texcoords(rng, f.positions.size());
      std::vector<Texturing> texturings;
      for (std::size_t d = 0; d < f.draws.size(); ++d) texturings.push_back(random_texturing(rng));
      const std::string name = "textured" + std::to_string(frame);
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        r.clear(fb, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), f.clear_depth);
        for (std::size_t i = 0; i < f.draws.size(); ++i) {
          const TriangleFrame::Draw& d = f.draws[i];
          const std::span<const glm::vec4> positions(f.positions.data() + d.first, 3 * d.count);
          DrawCall call = window_call(positions, fb.width(), fb.height());
          call.depth_test = d.depth_test;
          call.depth_func = d.func;
          call.depth_write = d.depth_write;
          call.cull = d.cull;
          call.scissor = d.scissor;
          call.colors = std::span<const glm::vec4>(f.colors.data() + d.first, 3 * d.count);
          call.texcoords = std::span<const glm::vec4>(texcoords.data() + d.first, 3 * d.count);
          call.shading = d.flat ? Shading::Flat : Shading::Gouraud;
          call.color_mask = d.mask;
          call.texturing = texturings[i];
          const Status s = r.draw(fb, call);
          ASSERT_TRUE(s) << s.message();
        }
        r.finish();
      }, name, 0);
    }
  }
}

// Textured flat and Gouraud draws with each fragment operation, then all: the triangle kernel
// textures the fragments of blended, alpha-tested and logic-op draws itself (shade_block_ops)
// and defers those with fog, the stencil test or the stipple to the resolve; all against the
// reference back end.
TEST(Differential, TexturedFragmentOperations) {
  Rng rng(4343);
  const FramebufferOptions stencil{true};
  for (const Op op : {Op::Fog, Op::AlphaTest, Op::Stencil, Op::Blend, Op::LogicOp, Op::Stipple, Op::All}) {
    for (const Size size : {Size{63, 65}, Size{130, 70}}) {
      const TriangleFrame f = random_frame(rng, size, 150, 0);
      const glm::vec3 window_centre(0.5f * float(size.width), 0.5f * float(size.height), 0.5f);
      const glm::vec3 window_extent(0.5f * float(size.width), 0.5f * float(size.height), 0.5f);
      std::vector<DrawOps> ops;
      std::vector<Texturing> texturings;
      for (std::size_t i = 0; i < f.draws.size(); ++i) {
        ops.emplace_back(rng, op, window_centre, window_extent);
        texturings.push_back(random_texturing(rng));
      }
      const std::vector<glm::vec4> texcoords = random_texcoords(rng, f.positions.size());
      const std::string name = std::string("textured_ops_") + op_name(op);
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        draw_ops_frame(f, ops, r, fb, &texcoords, &texturings);
        if (size.width == 130 && r.backend() == Backend::Reference) save_png(fb, "differential_" + name);
      }, name, 1, stencil);
    }
  }
}

// Deferred winners under a draw that keeps some of their colour (a partial colour mask): a lit
// Phong triangle and a textured Gouraud one (both deferred), then a Gouraud triangle over both
// that writes red and blue only. The winners' colours must be there before it writes: its green
// and alpha are theirs.
TEST(Differential, DeferredWinnersUnderAPartiallyMaskedDraw) {
  const Size size{70, 50};
  const std::vector<glm::vec4> under = {{2, 2, 0.5f, 1}, {60, 4, 0.5f, 1}, {30, 45, 0.5f, 1}};
  const std::vector<glm::vec4> over = {{10, 0, 0.2f, 1}, {69, 20, 0.2f, 1}, {0, 40, 0.2f, 1}};
  const std::vector<glm::vec3> normals(3, glm::vec3(0.2f, 0.3f, 1.0f));
  const std::vector<glm::vec4> colors = {{1, 0, 0, 0.5f}, {0, 1, 0, 0.7f}, {0, 0, 1, 0.9f}};
  const std::vector<glm::vec4> texcoords = {{0, 0, 0, 1}, {3, 0, 0, 1}, {0, 2, 0, 1}};
  std::vector<std::uint8_t> texels(8 * 8 * 4);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = std::uint8_t(i * 37 % 251);
  auto texture = Texture::from_rgba8(texels, 8, 8);
  ASSERT_TRUE(texture) << texture.message();
  const std::vector<Light> lights = {Light::point({20, 20, 40}, glm::vec3(0.8f))};
  for (int first = 0; first < 2; ++first) {
    compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
      r.clear(fb, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), 1.0f);
      DrawCall below = window_call(under, fb.width(), fb.height());
      below.depth_test = true;
      if (first == 0) {
        below.shading = Shading::Phong;
        below.lighting = true;
        below.normals = normals;
        below.lights = lights;
      } else {
        below.shading = Shading::Gouraud;
        below.colors = colors;
        below.texcoords = texcoords;
        below.texturing.texture = *texture;
      }
      ASSERT_TRUE(r.draw(fb, below));
      DrawCall above = window_call(over, fb.width(), fb.height());
      above.depth_test = true;
      above.shading = Shading::Gouraud;
      above.colors = colors;
      above.color_mask = {true, false, true, false};
      ASSERT_TRUE(r.draw(fb, above));
      r.finish();
    }, first == 0 ? "phong under a mask" : "textured under a mask", 1);
  }
}

// The same triangles drawn twice, the second time under LEQUAL with other colours: every pixel
// of the first draw ties and is drawn over (under LESS none would be). Triangles of one pixel
// to a few blocks (the kernels' one-block and block-stepping paths), flat, Gouraud and Phong
// (deferred) in both draws.
TEST(Differential, EqualDepthsUnderLessEqual) {
  Rng rng(77);
  const Size size{130, 70};
  std::vector<glm::vec4> positions;
  std::vector<glm::vec4> first_colors, second_colors;
  std::vector<glm::vec3> normals;
  for (int t = 0; t < 400; ++t) {
    const double extent = std::pow(2.0, rng.uniform(-1, 4));
    const glm::dvec2 c(rng.uniform(0, 1) * size.width, rng.uniform(0, 1) * size.height);
    const double z = rng.uniform(0.1, 0.9);
    for (int v = 0; v < 3; ++v) {
      positions.push_back(window_point(c.x + rng.uniform(-extent, extent), c.y + rng.uniform(-extent, extent),
                                       z + rng.uniform(-0.05, 0.05)));
      first_colors.push_back({float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), 1.0f});
      second_colors.push_back({float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), 1.0f});
      normals.push_back(glm::normalize(glm::vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 1.0f)));
    }
  }
  const std::vector<Light> lights = {Light::point({60, 30, 80}, glm::vec3(0.9f))};
  const Shading shadings[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
  for (const Shading first : shadings) {
    for (const Shading second : shadings) {
      auto draw = [&](Renderer& r, Framebuffer& fb, Shading shading, CompareFunc func,
                      const std::vector<glm::vec4>& colors) {
        DrawCall call = window_call(positions, fb.width(), fb.height());
        call.depth_test = true;
        call.depth_func = func;
        call.shading = shading;
        call.colors = colors;
        if (shading == Shading::Phong) {
          call.lighting = true;
          call.normals = normals;
          call.lights = lights;
        }
        ASSERT_TRUE(r.draw(fb, call));
      };
      std::vector<Framebuffer> images;
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        r.clear(fb, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), 1.0f);
        draw(r, fb, first, CompareFunc::Less, first_colors);
        draw(r, fb, second, CompareFunc::LessEqual, second_colors);
        r.finish();
      }, "equal depths " + std::to_string(int(first)) + " then " + std::to_string(int(second)), 1);
      // And the second draw did win its ties: the frame is the second draw's alone.
      auto both = Renderer::create({1, Backend::Tiled, Isa::Auto});
      auto alone = Renderer::create({1, Backend::Tiled, Isa::Auto});
      ASSERT_TRUE(both && alone);
      auto fb_both = Framebuffer::create(size.width, size.height);
      auto fb_alone = Framebuffer::create(size.width, size.height);
      ASSERT_TRUE(fb_both && fb_alone);
      both->clear(*fb_both, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), 1.0f);
      draw(*both, *fb_both, first, CompareFunc::Less, first_colors);
      draw(*both, *fb_both, second, CompareFunc::LessEqual, second_colors);
      both->finish();
      alone->clear(*fb_alone, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), 1.0f);
      draw(*alone, *fb_alone, second, CompareFunc::Less, second_colors);
      alone->finish();
      const FramebufferDiff d = compare(*fb_alone, *fb_both);
      EXPECT_EQ(d.color_pixels, 0) << int(first) << " then " << int(second) << ": " << d.first;
      EXPECT_EQ(d.depth_pixels, 0) << int(first) << " then " << int(second) << ": " << d.first;
    }
  }
}

TEST(Differential, RandomTexturedScenes) {
  Rng rng(1717);
  for (const Size size : kSizes) {
    for (int i = 0; i < 4; ++i) {
      std::vector<std::shared_ptr<Mesh>> meshes;
      Scene scene = random_scene(rng, size, meshes);
      for (SceneObject& o : scene.objects) {
        if (rng.chance(0.2)) continue;  // some objects untextured
        o.texturing = random_texturing(rng);
        auto mesh = std::make_shared<Mesh>(*o.mesh);
        if (rng.chance(0.3)) {
          // Generated coordinates: object or eye planes, or the sphere map.
          for (int c = 0; c < 2; ++c) {
            TexGen& g = o.texturing.texgen[std::size_t(c)];
            g.enabled = true;
            g.mode = TexGenMode(rng.integer(0, 2));
            g.plane = {float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), float(rng.uniform(-1, 1))};
          }
        } else {
          // Spherical coordinates around the mesh's centre, repeated a few times.
          const float repeat = float(rng.uniform(0.5, 6));
          mesh->texcoords.clear();
          for (const glm::vec3& p : mesh->positions) {
            const float u = std::atan2(p.z, p.x) / float(2 * kPi) + 0.5f;
            const float v = std::atan2(p.y, std::sqrt(p.x * p.x + p.z * p.z)) / float(kPi) + 0.5f;
            mesh->texcoords.push_back(glm::vec2(u, v) * repeat);
          }
        }
        meshes.push_back(mesh);
        o.mesh = mesh;
      }
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) {
        const Status s = r.render(scene, fb);
        ASSERT_TRUE(s) << s.message();
        if (i == 0 && r.backend() == Backend::Reference)
          save_png(fb, "differential_textured_scene_" + std::to_string(size.width) + "x" + std::to_string(size.height));
      }, "textured_scene" + std::to_string(i));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Points and lines of every size (spec/fragment.md section 8): random points of sizes 0.3 to 40
// and lines of widths 0.3 to 20 (across tiles, off every edge, through the near plane), smooth
// or not, stippled with random factors and patterns (strips that continue the counter), with
// polygon offset slopes, Gouraud or flat, blended where smooth; the tiles must draw each piece
// of a wide primitive exactly as the reference does.
void draw_wide_frame(Rng rng, Size size, Renderer& r, Framebuffer& fb) {
  r.clear(fb, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), 0.8f);
  const double screen = std::max(size.width, size.height);
  for (int d = 0; d < 24; ++d) {
    const bool lines = rng.chance(0.5);
    const int n = rng.integer(1, 12);
    std::vector<glm::vec4> positions, colors;
    std::vector<std::uint8_t> continues;
    std::vector<float> slopes;
    for (int k = 0; k < n; ++k) {
      const glm::dvec2 c(rng.uniform(-0.2, 1.2) * size.width, rng.uniform(-0.2, 1.2) * size.height);
      const double z = rng.uniform(-0.1, 1.1);
      positions.push_back(window_point(c.x, c.y, z));
      if (lines) {
        const double extent = screen * std::pow(2.0, rng.uniform(-6, 1));
        positions.push_back(window_point(c.x + rng.uniform(-extent, extent), c.y + rng.uniform(-extent, extent),
                                         z + rng.uniform(-0.3, 0.3)));
        continues.push_back(k > 0 && rng.chance(0.6) ? 1 : 0);
      }
      slopes.push_back(float(rng.uniform(0, 0.01)));
    }
    for (std::size_t k = 0; k < positions.size(); ++k)
      colors.push_back({float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)),
                        float(rng.uniform(0.2, 1))});
    DrawCall call = window_call(positions, fb.width(), fb.height());
    call.primitive = lines ? Primitive::Lines : Primitive::Points;
    call.colors = colors;
    call.shading = rng.chance(0.3) ? Shading::Flat : Shading::Gouraud;
    call.depth_func = rng.chance(0.5) ? CompareFunc::Less : CompareFunc::LessEqual;
    call.point_size = float(std::pow(2.0, rng.uniform(-1.7, 5.3)));
    call.line_width = float(std::pow(2.0, rng.uniform(-1.7, 4.3)));
    call.point_smooth = call.line_smooth = rng.chance(0.4);
    if (call.point_smooth || rng.chance(0.2)) {
      call.blend.enabled = true;
      call.blend.src_rgb = call.blend.src_alpha = BlendFactor::SrcAlpha;
      call.blend.dst_rgb = call.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
    }
    if (lines && rng.chance(0.5)) {
      call.line_stipple = LineStipple{rng.integer(1, 4), std::uint16_t(rng.integer(1, 0xffff))};
      call.line_continues = continues;
    }
    if (rng.chance(0.3)) {
      call.polygon_offset = {false, true, true, float(rng.uniform(-2, 2)), float(rng.uniform(-4, 4))};
      call.offset_slopes = slopes;
    }
    if (rng.chance(0.1))
      call.scissor = Rect{rng.integer(-5, size.width), rng.integer(-5, size.height), rng.integer(0, size.width + 5),
                          rng.integer(0, size.height + 5)};
    const Status s = r.draw(fb, call);
    ASSERT_TRUE(s) << s.message();
  }
  r.finish();
}

TEST(Differential, WidePointsAndLines) {
  Rng rng(812);
  for (const Size size : kSizes)
    for (int frame = 0; frame < 3; ++frame) {
      const Rng seed(rng.next());
      compare_configs(size, [&](Renderer& r, Framebuffer& fb) { draw_wide_frame(seed, size, r, fb); },
                      "wide" + std::to_string(frame), 0);
    }
}

// A scene that does not change between frames renders the same every frame on every back end
// (no state left behind by the previous frame, such as bins or arenas).
TEST(Differential, RepeatedFramesAreIdentical) {
  Rng rng(5);
  std::vector<std::shared_ptr<Mesh>> meshes;
  const Size size{130, 70};
  const Scene scene = random_scene(rng, size, meshes);
  for (const Config& c : kConfigs) {
    auto r = Renderer::create({c.threads, c.backend, c.isa});
    ASSERT_TRUE(r);
    auto first = Framebuffer::create(size.width, size.height), again = Framebuffer::create(size.width, size.height);
    ASSERT_TRUE(first && again);
    ASSERT_TRUE(r->render(scene, *first));
    ASSERT_TRUE(r->render(scene, *again));
    ASSERT_TRUE(r->render(scene, *again));
    const FramebufferDiff d = compare(*first, *again);
    EXPECT_EQ(d.depth_pixels + d.color_pixels, 0) << c.name() << ": " << d.first;
  }
}

}  // namespace
}  // namespace shade::test
