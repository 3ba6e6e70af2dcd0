// Draw validation and the DrawCall -> DrawState translation (draw_state.hpp).
#include "pipeline/draw_state.hpp"

#include "core/arena.hpp"
#include "core/color.hpp"
#include "fragment/deferred.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <string>

namespace shade::detail {

namespace {

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// An attribute stream's shape: `components` in [lo, hi], a stride of whole floats that holds
// them, data behind a non-empty view, one entry per position.
Status check_attribute(const AttributeView& a, const char* name, int lo, int hi, std::size_t n) {
  if (a.empty()) return Status::success();
  if (a.size() != n)
    return Status::error(std::string("draw: ") + name + " has " + std::to_string(a.size()) + " entries for " +
                         std::to_string(n) + " positions");
  if (a.components < lo || a.components > hi)
    return Status::error(std::string("draw: ") + name + " has " + std::to_string(a.components) + " components, not " +
                         std::to_string(lo) + (lo == hi ? "" : " to " + std::to_string(hi)));
  if (a.data == nullptr) return Status::error(std::string("draw: ") + name + " has no data");
  if (a.stride != 0 && (a.stride % sizeof(float) != 0 || a.stride < std::size_t(a.components) * sizeof(float)))
    return Status::error(std::string("draw: ") + name + " stride " + std::to_string(a.stride) +
                         " is not a multiple of 4 bytes holding " + std::to_string(a.components) + " floats");
  if (a.stride_bytes() / sizeof(float) * n >= (std::size_t(1) << 31))
    return Status::error(std::string("draw: ") + name + " spans more than 2^31 floats", ErrorCode::LimitExceeded);
  return Status::success();
}

Status check_materials(const DrawCall& c, std::size_t n) {
  if (c.material_index.empty()) return Status::success();
  if (c.material_index.size() != n)
    return Status::error("draw: material_index has " + std::to_string(c.material_index.size()) + " entries for " +
                         std::to_string(n) + " positions");
  for (std::size_t i = 0; i < n; ++i)
    if (c.material_index[i] >= c.materials.size())
      return Status::error("draw: material_index " + std::to_string(c.material_index[i]) + " of vertex " +
                           std::to_string(i) + " is out of range (" + std::to_string(c.materials.size()) +
                           " materials)");
  for (std::size_t i = 0; i < c.materials.size(); ++i) {
    if (Status s = validate(c.materials[i].front); !s)
      return Status::error("draw: materials " + std::to_string(i) + " front: " + s.message());
    if (Status s = validate(c.materials[i].back); !s)
      return Status::error("draw: materials " + std::to_string(i) + " back: " + s.message());
  }
  return Status::success();
}

Status check_texturing(const Texturing& t) {
  if (t.sampler.mag_filter != TextureFilter::Nearest && t.sampler.mag_filter != TextureFilter::Linear)
    return Status::error("draw: texturing: the magnification filter must be Nearest or Linear");
  if (!finite(t.texture_matrix)) return Status::error("draw: texturing: the texture matrix has a NaN or infinite entry");
  static const char* const names[4] = {"s", "t", "r", "q"};
  for (int c = 0; c < 4; ++c) {
    const TexGen& g = t.texgen[std::size_t(c)];
    if (!g.enabled) continue;
    if (g.mode == TexGenMode::SphereMap && c >= 2)
      return Status::error(std::string("draw: texturing: texgen ") + names[c] + ": SphereMap is for s and t only");
    if (!std::isfinite(g.plane.x) || !std::isfinite(g.plane.y) || !std::isfinite(g.plane.z) || !std::isfinite(g.plane.w))
      return Status::error(std::string("draw: texturing: texgen ") + names[c] + ": the plane is not finite");
  }
  return Status::success();
}

// The raster rectangle: framebuffer & viewport & scissor. In 64 bits: a viewport or scissor
// box near INT_MAX or INT_MIN overflows x + width and x1 - x0 in an int.
Rect raster_rect(const DrawCall& c, const Viewport& vp, int width, int height) {
  using I = std::int64_t;
  I x0 = std::max<I>(0, vp.x), y0 = std::max<I>(0, vp.y);
  I x1 = std::min<I>(width, I(vp.x) + vp.width), y1 = std::min<I>(height, I(vp.y) + vp.height);
  if (c.scissor) {
    x0 = std::max<I>(x0, c.scissor->x);
    y0 = std::max<I>(y0, c.scissor->y);
    x1 = std::min<I>(x1, I(c.scissor->x) + c.scissor->width);
    y1 = std::min<I>(y1, I(c.scissor->y) + c.scissor->height);
  }
  return {int(x0), int(y0), int(std::max<I>(0, x1 - x0)), int(std::max<I>(0, y1 - y0))};
}

// The operations after lighting (spec/fragment.md sections 5-8) and the polygon stipple.
void make_fragment_operations(const DrawCall& c, DrawState& st, FrameArena& arena, bool stencil_buffer) {
  FragmentState& f = st.fragment;
  f.fog = make_fog_state(c.fog);
  f.fog_attribute = -1;
  if (st.layout.fog >= 0) {
    // The fog varying is the last attribute setup hands over (prepare_attributes()).
    f.fog_attribute = st.kernel.setup.attribute_count[0] - 1;
  }
  f.alpha.enabled = c.alpha_test.enabled;
  f.alpha.func = c.alpha_test.func;
  f.alpha.reference = unorm8(c.alpha_test.reference);
  const StencilTest& t = c.stencil;
  f.stencil.enabled = t.enabled && stencil_buffer;
  f.stencil.func = t.func;
  f.stencil.reference = std::clamp(t.reference, 0, 255);
  f.stencil.value_mask = t.value_mask;
  f.stencil.write_mask = t.write_mask;
  f.stencil.fail = t.fail;
  f.stencil.depth_fail = t.depth_fail;
  f.stencil.depth_pass = t.depth_pass;
  f.logic_op.enabled = c.logic_op.has_value();
  f.logic_op.op = c.logic_op.value_or(LogicOp::Copy);
  f.blend.enabled = c.blend.enabled && !f.logic_op.enabled;
  f.blend.src_rgb = c.blend.src_rgb;
  f.blend.dst_rgb = c.blend.dst_rgb;
  f.blend.src_alpha = c.blend.src_alpha;
  f.blend.dst_alpha = c.blend.dst_alpha;
  f.blend.equation_rgb = c.blend.equation_rgb;
  f.blend.equation_alpha = c.blend.equation_alpha;
  for (int k = 0; k < 4; ++k) f.blend.color[k] = clamp_unit(c.blend.color[k]);
  f.polygon_stipple = nullptr;
  if (c.polygon_stipple && c.primitive == Primitive::Triangles) {
    std::uint32_t* rows = arena.allocate_array<std::uint32_t>(32);
    std::copy(c.polygon_stipple->begin(), c.polygon_stipple->end(), rows);
    f.polygon_stipple = rows;
  }
}

// The fragment stage's state: the shading model's inputs and the operations.
void make_fragment_state(const DrawCall& c, DrawState& st, FrameArena& arena, bool stencil_buffer) {
  FragmentState& f = st.fragment;
  f.shader = c.shading == Shading::Flat ? PixelShader::Flat : st.pixel_lighting ? PixelShader::Phong : PixelShader::Gouraud;
  f.lighting = st.lighting;
  f.front_material = surface_of(c.front_material);
  f.back_material = surface_of(c.back_material);
  f.per_pixel_material = st.layout.front_material >= 0;
  const bool tracked = st.layout.color >= 0 && c.color_material.enabled;
  f.color_material_front = tracked && c.color_material.face != Face::Back;
  f.color_material_back = tracked && c.color_material.face != Face::Front;
  f.color_material_mode = c.color_material.mode;
  const float dn = std::clamp(c.depth_near, 0.0f, 1.0f), df = std::clamp(c.depth_far, 0.0f, 1.0f);
  f.depth.enabled = c.depth_test;
  f.depth.func = c.depth_func;
  f.depth.write = c.depth_write;
  f.depth.min = std::min(dn, df);
  f.depth.max = std::max(dn, df);
  f.color_mask = byte_mask(c.color_mask[0], c.color_mask[1], c.color_mask[2], c.color_mask[3]);
  make_fragment_operations(c, st, arena, stencil_buffer);
}

bool finite(float v) { return std::isfinite(v); }
bool finite(const glm::vec4& v) { return finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w); }

// The state of points, lines, polygons and the fragment operations (spec/fragment.md).
Status validate_operations(const DrawCall& c, std::size_t primitives) {
  if (!(c.point_size > 0.0f) || !finite(c.point_size))
    return Status::error("draw: point_size " + std::to_string(c.point_size) + " is not a positive number");
  if (!(c.line_width > 0.0f) || !finite(c.line_width))
    return Status::error("draw: line_width " + std::to_string(c.line_width) + " is not a positive number");
  if (c.line_stipple && (c.line_stipple->factor < 1 || c.line_stipple->factor > 256))
    return Status::error("draw: line_stipple factor " + std::to_string(c.line_stipple->factor) + " is not in [1, 256]");
  if (!c.line_continues.empty() && (c.primitive != Primitive::Lines || c.line_continues.size() != primitives))
    return Status::error("draw: line_continues has " + std::to_string(c.line_continues.size()) + " entries for " +
                         std::to_string(primitives) + (c.primitive == Primitive::Lines ? " lines" : " primitives that are not lines"));
  if (!c.offset_slopes.empty() && (c.primitive == Primitive::Triangles || c.offset_slopes.size() != primitives))
    return Status::error("draw: offset_slopes has " + std::to_string(c.offset_slopes.size()) + " entries for " +
                         std::to_string(primitives) + (c.primitive == Primitive::Triangles ? " triangles (lines and points only)" : " primitives"));
  for (std::size_t i = 0; i < c.offset_slopes.size(); ++i)
    if (!finite(c.offset_slopes[i])) return Status::error("draw: offset_slopes " + std::to_string(i) + " is not finite");
  const PolygonOffset& po = c.polygon_offset;
  if (!finite(po.factor) || !finite(po.units) || !finite(po.unit))
    return Status::error("draw: polygon_offset has a NaN or infinite value");
  if (c.clip_planes.size() > std::size_t(DrawCall::kMaxClipPlanes))
    return Status::error("draw: " + std::to_string(c.clip_planes.size()) + " clip planes, more than " +
                         std::to_string(DrawCall::kMaxClipPlanes));
  for (std::size_t i = 0; i < c.clip_planes.size(); ++i)
    if (!finite(c.clip_planes[i])) return Status::error("draw: clip plane " + std::to_string(i) + " is not finite");
  const Fog& fog = c.fog;
  if (!finite(fog.start) || !finite(fog.end) || !finite(fog.density) || !finite(fog.color))
    return Status::error("draw: fog has a NaN or infinite value");
  if (fog.density < 0.0f) return Status::error("draw: fog density " + std::to_string(fog.density) + " is negative");
  if (!finite(c.alpha_test.reference)) return Status::error("draw: alpha_test reference is not finite");
  if (!finite(c.blend.color)) return Status::error("draw: blend color has a NaN or infinite value");
  return Status::success();
}

}  // namespace

std::size_t vertices_per(Primitive p) { return p == Primitive::Triangles ? 3 : p == Primitive::Lines ? 2 : 1; }

Status check_indices(const DrawCall& c, std::size_t n) {
  // The largest index first (a loop the compiler vectorizes); the offending one only on error.
  std::uint32_t largest = 0;
  for (const std::uint32_t i : c.indices) largest = std::max(largest, i);
  if (!c.indices.empty() && largest >= n) {
    for (std::size_t i = 0; i < c.indices.size(); ++i)
      if (c.indices[i] >= n)
        return Status::error("draw: index " + std::to_string(c.indices[i]) + " at position " + std::to_string(i) +
                             " is out of range (" + std::to_string(n) + " vertices)");
  }
  return Status::success();
}

Status validate_draw(const Framebuffer& fb, const DrawCall& c, bool indices) {
  if (fb.width() <= 0) return Status::error("draw: the framebuffer is empty");
  const std::size_t n = c.positions.size();
  if (Status s = check_attribute(c.positions, "positions", 2, 4, n); !s) return s;
  if (Status s = check_attribute(c.normals, "normals", 3, 3, n); !s) return s;
  if (Status s = check_attribute(c.colors, "colors", 3, 4, n); !s) return s;
  if (Status s = check_attribute(c.texcoords, "texcoords", 1, 4, n); !s) return s;
  if (Status s = check_materials(c, n); !s) return s;
  if (Status s = check_texturing(c.texturing); !s) return s;
  const std::size_t count = c.indices.empty() ? n : c.indices.size();
  const std::size_t per = vertices_per(c.primitive);
  if (count % per != 0)
    return Status::error("draw: " + std::to_string(count) + " vertices do not make whole " +
                         (per == 3 ? "triangles" : "lines"));
  if (indices)
    if (Status s = check_indices(c, n); !s) return s;
  if (!finite(c.eye_from_object)) return Status::error("draw: eye_from_object has a NaN or infinite entry");
  if (!finite(c.clip_from_eye)) return Status::error("draw: clip_from_eye has a NaN or infinite entry");
  if (!finite(c.eye_from_world)) return Status::error("draw: eye_from_world has a NaN or infinite entry");
  if (c.viewport.width < 0 || c.viewport.height < 0)
    return Status::error("draw: viewport size " + std::to_string(c.viewport.width) + "x" +
                         std::to_string(c.viewport.height) + " is negative");
  if (!std::isfinite(c.depth_near) || !std::isfinite(c.depth_far))
    return Status::error("draw: depth range is not finite");
  for (std::size_t i = 0; i < c.lights.size(); ++i)
    if (Status s = validate(c.lights[i]); !s)
      return Status::error("draw: light " + std::to_string(i) + ": " + s.message());
  if (Status s = validate(c.front_material); !s) return Status::error("draw: front material: " + s.message());
  if (Status s = validate(c.back_material); !s) return Status::error("draw: back material: " + s.message());
  return validate_operations(c, count / per);
}

DrawState* make_draw_state(FrameArena& arena, const DrawCall& c, int width, int height, const Kernels* kernels,
                           bool stencil_buffer) {
  const Viewport vp = c.viewport.width == 0 && c.viewport.height == 0 ? Viewport{0, 0, width, height} : c.viewport;
  const Rect rect = raster_rect(c, vp, width, height);
  if (rect.width == 0 || rect.height == 0) return nullptr;

  DrawState& st = *arena.make<DrawState>();
  st.shading = c.shading;
  st.pixel_lighting = c.shading == Shading::Phong && c.lighting;
  st.fragment.texture = texture_state(c.texturing);
  const bool textured = st.fragment.texture.texture != nullptr;
  st.layout = make_layout(c, st.pixel_lighting, textured);
  st.raster_rect = rect;
  // Lights in eye coordinates, prepared once.
  EyeLight* lights = arena.allocate_array<EyeLight>(c.lights.size());
  for (std::size_t i = 0; i < c.lights.size(); ++i) {
    const Light& l = c.lights[i];
    new (lights + i) EyeLight(prepare_light(l.eye_space ? l : to_eye_space(l, c.eye_from_world), c.light_model.local_viewer));
  }
  st.lighting.lights = std::span<const EyeLight>(lights, c.lighting ? c.lights.size() : 0);
  st.lighting.global_ambient = glm::vec3(c.light_model.ambient);
  st.lighting.local_viewer = c.light_model.local_viewer;
  st.lighting.two_sided = c.light_model.two_sided;
  st.lighting.separate_specular = c.light_model.separate_specular;

  // Setup.
  KernelSetup& k = st.kernel.setup;
  k.rx0 = rect.x;
  k.ry0 = rect.y;
  k.rx1 = rect.x + rect.width;
  k.ry1 = rect.y + rect.height;
  k.front_is_ccw = c.front_face == Winding::CounterClockwise ? 1 : 0;
  k.cull_front = c.cull && c.cull_face != Face::Back ? 1 : 0;
  k.cull_back = c.cull && c.cull_face != Face::Front ? 1 : 0;
  prepare_attributes(c.shading, st.pixel_lighting, st.layout, k);
  const PolygonOffset& po = c.polygon_offset;
  const bool offset = c.primitive == Primitive::Triangles ? po.fill : c.primitive == Primitive::Lines ? po.line : po.point;
  k.offset = offset ? 1 : 0;
  k.offset_factor = offset ? po.factor : 0.0f;
  k.offset_units = offset ? float(double(po.units) * double(po.unit)) : 0.0f;
  if (textured) {
    // The texture coordinates are the last attributes but the fog varying; Gouraud's secondary
    // colour follows its colour.
    st.fragment.texture.texcoord = k.attribute_count[0] - 4 - (st.layout.fog >= 0 ? 1 : 0);
    st.fragment.texture.secondary = st.layout.front_secondary >= 0 ? 4 : -1;
  }
  SetupState& s = st.setup;
  s.point_size = c.point_size;
  s.point_smooth = c.point_smooth;
  s.line_width = c.line_width;
  s.line_smooth = c.line_smooth;
  s.stipple_factor = c.line_stipple ? c.line_stipple->factor : 0;
  s.stipple_pattern = c.line_stipple ? c.line_stipple->pattern : std::uint16_t(0xffff);
  prepare_primitive_sizes(s);
  s.vx = float(vp.x);
  s.vy = float(vp.y);
  s.vw = float(vp.width);
  s.vh = float(vp.height);
  s.depth_near = std::clamp(c.depth_near, 0.0f, 1.0f);
  s.depth_far = std::clamp(c.depth_far, 0.0f, 1.0f);
  s.kernel = &st.kernel;
  s.draw = &st;

  // The fragment stage, and the kernels' form of it.
  make_fragment_state(c, st, arena, stencil_buffer);
  st.kernels = kernels;
  const FragmentState& f = st.fragment;
  // Colour mask all off: only depth (and stencil) change, unless the alpha test needs the colour.
  const bool depth_only = f.color_mask == 0 && !f.alpha.enabled;
  std::int32_t mode = depth_only                     ? kRasterDepthOnly
                      : c.shading == Shading::Flat   ? kRasterFlat
                      : !st.pixel_lighting           ? kRasterGouraud
                      : nearest_fragment_suffices(f) ? kRasterDeferred
                                                     : kRasterPhong;
  // Textured flat and Gouraud draws texture each visible pixel once (deferred.hpp) where that
  // gives GL's picture; elsewhere the triangle kernel textures each fragment.
  if (textured && mode != kRasterDepthOnly && nearest_fragment_suffices(f)) mode = kRasterDeferred;
  st.kernel.fragment = kernel_fragment(f, mode);
  if (textured) {
    st.kernel.texture = kernel_texture(f.texture);
    st.kernel.fragment.texture = &st.kernel.texture;
    st.kernel.fragment.short_extras = 1;
  }
  // The kernels texture flat and Gouraud fragments with any operation on (the triangle kernel)
  // and deferred ones (the resolve), but do not light and texture per fragment: textured draws
  // Phong lit per fragment (blending, the alpha test, a logic op or a partial colour mask with
  // Phong) take the scalar path, as do smooth polygons (the triangle kernel has not their
  // coverage).
  st.use_kernel = kernels != nullptr && !(textured && mode == kRasterPhong) &&
                  !(c.polygon_smooth && c.primitive == Primitive::Triangles);
  st.keeps_colour_under = mode != kRasterDepthOnly && !nearest_fragment_suffices(f);
  if (mode == kRasterDeferred || mode == kRasterPhong) {
    KernelLight* kl = arena.allocate_array<KernelLight>(st.lighting.lights.size());
    st.kernel.phong = kernel_phong(st.fragment, kl);
  }
  return &st;
}

}  // namespace shade::detail
