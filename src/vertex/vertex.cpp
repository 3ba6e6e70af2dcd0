// Vertex stage (see vertex.hpp): spec/lighting.md sections 2, 5 (normals, colour material,
// clamping) applied per vertex in eye coordinates.
#include "vertex/vertex.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace shade::detail {

namespace {

VaryingLayout colour_layout(const DrawCall& call, bool pixel_lighting, bool textured) {
  VaryingLayout l;
  const bool two_sided = call.lighting && call.light_model.two_sided;
  // Texture coordinates come last, after the colours or Phong's values.
  auto add_texcoord = [&] {
    if (!textured) return;
    l.texcoord = l.count;
    l.count += 4;
  };
  if (!pixel_lighting) {
    const bool secondary = textured && call.lighting && call.light_model.separate_specular;
    l.front_color = l.count;
    l.count += 4;
    if (secondary) {
      l.front_secondary = l.count;
      l.count += 3;
    }
    if (two_sided) {
      l.back_color = l.count;
      l.count += 4;
      if (secondary) {
        l.back_secondary = l.count;
        l.count += 3;
      }
    }
    add_texcoord();
    return l;
  }
  l.eye = 0;
  l.normal = 3;
  l.count = 6;
  if (!call.material_index.empty()) {
    l.front_material = l.count;
    l.count += kMaterialFloats;
    if (two_sided) {
      l.back_material = l.count;
      l.count += kMaterialFloats;
    }
  } else if (call.color_material.enabled) {
    l.color = l.count;
    l.count += 4;
  }
  add_texcoord();
  return l;
}

}  // namespace

VaryingLayout make_layout(const DrawCall& call, bool pixel_lighting, bool textured) {
  VaryingLayout l = colour_layout(call, pixel_lighting, textured);
  if (call.fog.enabled) l.fog = l.count++;
  l.clip_distances = int(call.clip_planes.size());
  return l;
}

NormalTransform make_normal_transform(const glm::mat4& eye_from_object) {
  NormalTransform nt;
  glm::mat3 m(eye_from_object);
  float det = glm::determinant(m);
  if (det != 0.0f && std::isfinite(det)) {
    glm::mat3 inv = glm::inverse(m);
    nt.matrix = glm::transpose(inv);
    // GL 2.1 eq. 2.1: f = 1 / sqrt(m31^2 + m32^2 + m33^2), the third row of M^-1.
    glm::vec3 row3(inv[0][2], inv[1][2], inv[2][2]);
    float len = glm::length(row3);
    nt.rescale = len > 0.0f ? 1.0f / len : 1.0f;
  } else {
    // A singular modelview has no inverse; the cofactor matrix (det x inverse transpose)
    // still maps normals to a direction, so nothing becomes NaN.
    glm::mat3 c;
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) {
        int c0 = (col + 1) % 3, c1 = (col + 2) % 3, r0 = (row + 1) % 3, r1 = (row + 2) % 3;
        c[col][row] = m[c0][r0] * m[c1][r1] - m[c1][r0] * m[c0][r1];
      }
    nt.matrix = c;
  }
  return nt;
}

namespace {

glm::vec4 clamp_color(const glm::vec4& c) {
  auto f = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };  // NaN -> 0
  return {f(c.r), f(c.g), f(c.b), f(c.a)};
}

glm::vec3 transform_normal(const NormalTransform& nt, NormalMode mode, const glm::vec3& n) {
  glm::vec3 e = nt.matrix * n;
  if (mode == NormalMode::Rescale) e *= nt.rescale;
  if (mode == NormalMode::Normalize) {
    float len2 = glm::dot(e, e);
    if (len2 > 0.0f) e /= std::sqrt(len2);
  }
  return e;
}

}  // namespace

namespace {

// Vertices lit per block through the SIMD kernel: positions, normals and (when they vary)
// materials gathered into SoA arrays, lit, and the colours scattered back.
constexpr int kBlock = 256;

struct Block {
  alignas(64) float clip[4][kBlock];
  alignas(64) float p[3][kBlock];
  alignas(64) float n[3][kBlock];
  alignas(64) float front[14][kBlock];
  alignas(64) float back[14][kBlock];
  alignas(64) float out[4][kBlock];
  alignas(64) float secondary[3][kBlock];
  alignas(64) float eye_z[kBlock];
  alignas(64) float distance[kMaxClipDistances][kBlock];

  // Vertices [first, first + m) through the transform kernel: clip positions into the
  // `records` (`stride` floats each), eye positions and normals into p and n, and where the
  // layout has a fog varying, that (from the eye-space z not divided by w), and the distances to
  // the user clip planes.
  void transform(const Kernels& kern, const KernelVertexIn& vin, std::size_t first, int m, float* records,
                 std::size_t stride, const VaryingLayout& layout, const FogState& fog) {
    KernelVertexOut vout{{clip[0], clip[1], clip[2], clip[3]}, {p[0], p[1], p[2]}, {n[0], n[1], n[2]},
                         layout.fog >= 0 ? eye_z : nullptr};
    for (int i = 0; i < vin.clip_plane_count; ++i) vout.clip_distance[i] = distance[i];
    kern.transform_vertices(vin, first, m, vout);
    for (int k = 0; k < m; ++k)
      for (int c = 0; c < 4; ++c) records[std::size_t(k) * stride + std::size_t(c)] = clip[c][k];
    if (layout.fog >= 0)
      for (int k = 0; k < m; ++k) records[std::size_t(k) * stride + 4 + std::size_t(layout.fog)] = fog_varying(fog, eye_z[k]);
    for (int i = 0; i < vin.clip_plane_count; ++i)
      for (int k = 0; k < m; ++k) records[std::size_t(k) * stride + 4 + std::size_t(layout.count + i)] = distance[i][k];
  }
};

// What the transform kernel reads of a draw.
KernelVertexIn vertex_in(const DrawCall& call, const NormalTransform& nt) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec4) == 4 * sizeof(float));
  KernelVertexIn vin;
  vin.positions = call.positions.data;
  vin.position_size = call.positions.components;
  vin.position_stride = int(call.positions.stride_bytes() / sizeof(float));
  vin.normals = call.normals.empty() ? nullptr : call.normals.data;
  vin.normal_stride = int(call.normals.stride_bytes() / sizeof(float));
  for (int c = 0; c < 3; ++c) vin.normal[c] = call.normal[c];
  std::memcpy(vin.eye_from_object, &call.eye_from_object[0][0], sizeof vin.eye_from_object);
  std::memcpy(vin.clip_from_eye, &call.clip_from_eye[0][0], sizeof vin.clip_from_eye);
  std::memcpy(vin.normal_matrix, &nt.matrix[0][0], sizeof vin.normal_matrix);
  vin.rescale = nt.rescale;
  vin.normal_mode = static_cast<int>(call.normal_mode);
  vin.clip_plane_count = int(call.clip_planes.size());
  for (int i = 0; i < vin.clip_plane_count; ++i)
    for (int c = 0; c < 4; ++c) vin.clip_planes[i][c] = call.clip_planes[std::size_t(i)][c];
  return vin;
}

}  // namespace

namespace {

// The materials of a block's vertices that vary (per-vertex materials, colour material), packed
// into the block's front and back columns.
struct BlockMaterials {
  bool cm_front, cm_back;          // colour material on each face
  bool vary_front, vary_back;      // the face's material varies per vertex
  SurfaceMaterial draw_front, draw_back;
  float uniform_front[kMaterialFloats], uniform_back[kMaterialFloats];

  BlockMaterials(const DrawCall& call) {
    const bool cm = call.color_material.enabled;
    cm_front = cm && call.color_material.face != Face::Back;
    cm_back = cm && call.color_material.face != Face::Front;
    const bool per_vertex = !call.material_index.empty();
    vary_front = per_vertex || cm_front;
    vary_back = per_vertex || cm_back;
    draw_front = surface_of(call.front_material);
    draw_back = surface_of(call.back_material);
    pack_material(draw_front, uniform_front);
    pack_material(draw_back, uniform_back);
  }

  // Vertices [first, first + m) into b.front / b.back (the back when `two_faces`).
  void gather(const DrawCall& call, std::size_t first, int m, bool two_faces, Block& b) const {
    if (!vary_front && !vary_back) return;
    const bool per_vertex = !call.material_index.empty();
    for (int k = 0; k < m; ++k) {
      const std::size_t i = first + std::size_t(k);
      const glm::vec4 color = call.colors.empty() ? call.color : call.colors.at(i, glm::vec4(0, 0, 0, 1));
      float packed[kMaterialFloats];
      if (vary_front) {
        SurfaceMaterial f = per_vertex ? surface_of(call.materials[call.material_index[i]].front) : draw_front;
        if (cm_front) apply_color_material(f, call.color_material.mode, color);
        pack_material(f, packed);
        for (int c = 0; c < kMaterialFloats; ++c) b.front[c][k] = packed[c];
      }
      if (vary_back && two_faces) {
        SurfaceMaterial bk = per_vertex ? surface_of(call.materials[call.material_index[i]].back) : draw_back;
        if (cm_back) apply_color_material(bk, call.color_material.mode, color);
        pack_material(bk, packed);
        for (int c = 0; c < kMaterialFloats; ++c) b.back[c][k] = packed[c];
      }
    }
    // Padding lanes of varying materials: copy lane 0 so they stay finite.
    for (int k = m; k < padded(m); ++k)
      for (int c = 0; c < kMaterialFloats; ++c) {
        if (vary_front) b.front[c][k] = b.front[c][0];
        if (vary_back && two_faces) b.back[c][k] = b.back[c][0];
      }
  }
};

// One face of a block's m vertices lit through the kernel, its colours into the records' `slot`.
void light_face(const Kernels& kern, const KernelLighting& lighting, const BlockMaterials& mats, bool back_face, int m,
                Block& b, float* out, std::size_t stride, int slot, int secondary_slot) {
  KernelSurface surf;
  for (int c = 0; c < 3; ++c) {
    surf.position[c] = b.p[c];
    surf.normal[c] = b.n[c];
  }
  const bool vary = back_face ? mats.vary_back : mats.vary_front;
  for (int c = 0; c < kMaterialFloats; ++c)
    surf.material[c] = vary ? (back_face ? b.back[c] : b.front[c])
                            : (back_face ? &mats.uniform_back[c] : &mats.uniform_front[c]);
  surf.material_stride = vary ? 1 : 0;
  surf.normal_sign = back_face ? -1.0f : 1.0f;
  surf.normalize_normals = 0;
  const bool split = secondary_slot >= 0;
  kern.light_points(lighting, surf, m,
                    KernelOutput{{b.out[0], b.out[1], b.out[2], b.out[3]},
                                 {split ? b.secondary[0] : nullptr, split ? b.secondary[1] : nullptr,
                                  split ? b.secondary[2] : nullptr}});
  for (int k = 0; k < m; ++k) {
    float* v = out + std::size_t(k) * stride + 4;
    for (int c = 0; c < 4; ++c) v[slot + c] = b.out[c][k];
    if (split)
      for (int c = 0; c < 3; ++c) v[secondary_slot + c] = b.secondary[c][k];
  }
}

// Phong with the draw's materials: positions and normals through the transform kernel, the eye
// position and normal into the varyings (lighting waits for the pixels).
void transform_for_pixel_lighting(const Kernels& kern, const DrawCall& call, const VaryingLayout& layout,
                                  const NormalTransform& nt, std::size_t first, std::size_t count, float* out,
                                  const FogState& fog) {
  const std::size_t stride = std::size_t(layout.stride());
  const KernelVertexIn vin = vertex_in(call, nt);
  Block b;
  for (std::size_t done = 0; done < count; done += kBlock) {
    const int m = int(std::min<std::size_t>(kBlock, count - done));
    b.transform(kern, vin, first + done, m, out + done * stride, stride, layout, fog);
    for (int k = 0; k < m; ++k) {
      float* o = out + (done + std::size_t(k)) * stride;
      for (int c = 0; c < 3; ++c) {
        o[4 + layout.eye + c] = b.p[c][k];
        o[4 + layout.normal + c] = b.n[c][k];
      }
    }
  }
}

}  // namespace

void process_vertices(const Kernels& kern, const DrawCall& call, const LightingSetup& lighting,
                      const VaryingLayout& layout, const NormalTransform& nt, std::size_t first,
                      std::size_t count, float* out, const FogState& fog) {
  if (!(call.lighting && layout.eye < 0)) {
    // Not lit per vertex: Phong (its vertices transformed only, through the kernel where the
    // materials are the draw's), or unlit colours.
    if (call.lighting && layout.front_material < 0 && layout.color < 0)
      transform_for_pixel_lighting(kern, call, layout, nt, first, count, out, fog);
    else
      light_vertices_scalar(call, lighting, layout, nt, first, count, out, fog);
    write_texcoords(call, layout, nt, first, count, out);
    return;
  }
  const std::size_t stride = std::size_t(layout.stride());
  const BlockMaterials mats(call);
  KernelLight kl[64];
  std::vector<KernelLight> many;
  KernelLight* klp = kl;
  if (lighting.lights.size() > 64) {
    many.resize(lighting.lights.size());
    klp = many.data();
  }
  const KernelLighting kernel_setup = kernel_lighting(lighting, klp);
  // Positions and normals through the transform kernel (GLM's arithmetic, lane by lane).
  const KernelVertexIn vin = vertex_in(call, nt);
  const bool two_faces = layout.back_color >= 0;
  Block b;
  for (std::size_t done = 0; done < count; done += kBlock) {
    const int m = int(std::min<std::size_t>(kBlock, count - done));
    float* block_out = out + done * stride;
    b.transform(kern, vin, first + done, m, block_out, stride, layout, fog);
    mats.gather(call, first + done, m, two_faces, b);
    for (int k = m; k < padded(m); ++k)
      for (int c = 0; c < 3; ++c) b.p[c][k] = b.n[c][k] = 0.0f;  // padding lanes: harmless values
    light_face(kern, kernel_setup, mats, false, m, b, block_out, stride, layout.front_color, layout.front_secondary);
    if (two_faces)
      light_face(kern, kernel_setup, mats, true, m, b, block_out, stride, layout.back_color, layout.back_secondary);
  }
  write_texcoords(call, layout, nt, first, count, out);
}

void light_vertices_scalar(const DrawCall& call, const LightingSetup& lighting,
                      const VaryingLayout& layout, const NormalTransform& nt, std::size_t first,
                      std::size_t count, float* out, const FogState& fog) {
  const std::size_t stride = std::size_t(layout.stride());
  const bool cm = call.color_material.enabled;
  const bool cm_front = cm && call.color_material.face != Face::Back;
  const bool cm_back = cm && call.color_material.face != Face::Front;
  const SurfaceMaterial draw_front = surface_of(call.front_material);
  const SurfaceMaterial draw_back = surface_of(call.back_material);

  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = first + k;
    float* o = out + k * stride;
    const glm::vec4 position = call.positions.at(i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const glm::vec4 eye = call.eye_from_object * position;
    const glm::vec4 clip = call.clip_from_eye * eye;
    o[0] = clip.x; o[1] = clip.y; o[2] = clip.z; o[3] = clip.w;
    float* v = o + 4;
    if (layout.fog >= 0) v[layout.fog] = fog_varying(fog, eye.z);
    // The transform kernel's arithmetic, in its order.
    for (int j = 0; j < layout.clip_distances; ++j) {
      const glm::vec4& pl = call.clip_planes[std::size_t(j)];
      v[layout.count + j] = (pl.x * eye.x + pl.y * eye.y) + (pl.z * eye.z + pl.w * eye.w);
    }
    const glm::vec4 color = call.colors.empty() ? call.color : call.colors.at(i, glm::vec4(0, 0, 0, 1));
    if (!call.lighting) {
      glm::vec4 c = clamp_color(color);
      for (int j = 0; j < 4; ++j) v[layout.front_color + j] = c[j];
      continue;
    }
    const glm::vec3 n_obj = call.normals.empty() ? call.normal : glm::vec3(call.normals.at(i, glm::vec4(0.0f)));
    const glm::vec3 n = transform_normal(nt, call.normal_mode, n_obj);
    const glm::vec3 p = eye.w != 0.0f ? glm::vec3(eye) / eye.w : glm::vec3(eye);

    const bool per_vertex = !call.material_index.empty();
    SurfaceMaterial front = per_vertex ? surface_of(call.materials[call.material_index[i]].front) : draw_front;
    SurfaceMaterial back = per_vertex ? surface_of(call.materials[call.material_index[i]].back) : draw_back;
    const bool per_vertex_materials = layout.front_material >= 0;
    if (layout.color >= 0) {
      // Phong with colour material: the colour is applied per pixel.
      for (int j = 0; j < 4; ++j) v[layout.color + j] = color[j];
    } else {
      if (cm_front) apply_color_material(front, call.color_material.mode, color);
      if (cm_back) apply_color_material(back, call.color_material.mode, color);
    }

    if (layout.eye >= 0) {
      v[layout.eye + 0] = p.x; v[layout.eye + 1] = p.y; v[layout.eye + 2] = p.z;
      v[layout.normal + 0] = n.x; v[layout.normal + 1] = n.y; v[layout.normal + 2] = n.z;
      if (per_vertex_materials) {
        pack_material(front, v + layout.front_material);
        if (layout.back_material >= 0) pack_material(back, v + layout.back_material);
      }
      continue;
    }
    glm::vec3 sf, sb;
    const glm::vec4 cf = light_surface(lighting, front, p, n, layout.front_secondary >= 0 ? &sf : nullptr);
    for (int j = 0; j < 4; ++j) v[layout.front_color + j] = cf[j];
    if (layout.front_secondary >= 0)
      for (int j = 0; j < 3; ++j) v[layout.front_secondary + j] = sf[j];
    if (layout.back_color >= 0) {
      const glm::vec4 cb = light_surface(lighting, back, p, -n, layout.back_secondary >= 0 ? &sb : nullptr);
      for (int j = 0; j < 4; ++j) v[layout.back_color + j] = cb[j];
      if (layout.back_secondary >= 0)
        for (int j = 0; j < 3; ++j) v[layout.back_secondary + j] = sb[j];
    }
  }
}

glm::vec4 vertex_texcoord(const DrawCall& call, const NormalTransform& nt, std::size_t i) {
  const Texturing& tx = call.texturing;
  glm::vec4 tc = call.texcoords.empty() ? call.texcoord : call.texcoords.at(i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  bool any = false;
  for (const TexGen& g : tx.texgen) any |= g.enabled;
  if (any) {
    const glm::vec4 object = call.positions.at(i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const glm::vec4 eye = call.eye_from_object * object;
    glm::vec2 sphere(0.0f);
    if ((tx.texgen[0].enabled && tx.texgen[0].mode == TexGenMode::SphereMap) ||
        (tx.texgen[1].enabled && tx.texgen[1].mode == TexGenMode::SphereMap)) {
      // u = the unit vector from the eye to the vertex, n = the eye-space normal; r = u - 2 n (n.u),
      // m = 2 sqrt(r_x^2 + r_y^2 + (r_z + 1)^2) (GL 2.1 section 2.11.4).
      const glm::vec3 n_obj = call.normals.empty() ? call.normal : glm::vec3(call.normals.at(i, glm::vec4(0.0f)));
      const glm::vec3 n = transform_normal(nt, call.normal_mode, n_obj);
      const glm::vec3 p = eye.w != 0.0f ? glm::vec3(eye) / eye.w : glm::vec3(eye);
      const float len = glm::length(p);
      const glm::vec3 u = len > 0.0f ? p / len : glm::vec3(0.0f);
      const glm::vec3 r = u - 2.0f * n * glm::dot(n, u);
      const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
      sphere = m > 0.0f ? glm::vec2(r.x / m + 0.5f, r.y / m + 0.5f) : glm::vec2(0.5f);
    }
    for (int c = 0; c < 4; ++c) {
      const TexGen& g = tx.texgen[std::size_t(c)];
      if (!g.enabled) continue;
      switch (g.mode) {
        case TexGenMode::ObjectLinear: tc[c] = glm::dot(g.plane, object); break;
        case TexGenMode::EyeLinear: tc[c] = glm::dot(g.plane, eye); break;
        case TexGenMode::SphereMap: tc[c] = c < 2 ? sphere[c] : tc[c]; break;
      }
    }
  }
  return tx.texture_matrix * tc;
}

void write_texcoords(const DrawCall& call, const VaryingLayout& layout, const NormalTransform& nt, std::size_t first,
                     std::size_t count, float* out) {
  if (layout.texcoord < 0) return;
  const std::size_t stride = std::size_t(layout.stride());
  // Without texgen and with the identity texture matrix (the common case), the coordinates as
  // given: the matrix is skipped as Mesa skips it, which keeps infinities (0 * inf would be NaN).
  bool generated = false;
  for (const TexGen& g : call.texturing.texgen) generated |= g.enabled;
  const bool as_given = !generated && call.texturing.texture_matrix == glm::mat4(1.0f);
  for (std::size_t k = 0; k < count; ++k) {
    const glm::vec4 tc = !as_given              ? vertex_texcoord(call, nt, first + k)
                         : call.texcoords.empty() ? call.texcoord
                                                  : call.texcoords.at(first + k, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    float* v = out + k * stride + 4 + layout.texcoord;
    for (int c = 0; c < 4; ++c) v[c] = tc[c];
  }
}

void process_vertices_scalar(const DrawCall& call, const LightingSetup& lighting, const VaryingLayout& layout,
                             const NormalTransform& nt, std::size_t first, std::size_t count, float* out,
                             const FogState& fog) {
  light_vertices_scalar(call, lighting, layout, nt, first, count, out, fog);
  write_texcoords(call, layout, nt, first, count, out);
}

}  // namespace shade::detail
