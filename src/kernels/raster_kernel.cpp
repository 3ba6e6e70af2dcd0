// raster_triangle: coverage, depth test and colour of one triangle inside one tile, a block of
// pixels at a time (one row of 16, 8 or 4, or 2 or 4 rows of a narrower block, whichever
// covers the triangle in fewest; compiled once per instruction set). Bit-identical to the
// scalar tiled path (raster/raster.cpp and fragment/): the same reduced edge equations, the same
// plane and colour arithmetic in the same order, the fragment operations of fragment_ops.hpp;
// the tests compare them.
// Numbers: reduced edge values in int32 (an edge that crosses the tile stays below 2^30 in it,
// see clip.hpp's guard band); planes in float relative to the triangle's (x0, y0).
#include "kernels/color_material.hpp"
#include "kernels/kernels.hpp"
#include "kernels/setup_lanes.hpp"
#include "kernels/simd.hpp"

namespace shade::detail::SHADE_ISA {

#include "kernels/fragment_ops.hpp"
#include "kernels/texture_ops.hpp"

void light_points(const KernelLighting&, const KernelSurface&, int, const KernelOutput&);

namespace {

using fragment_ops::block_col;
using fragment_ops::block_row;

// The edges that cross the triangle's rectangle in the tile: value at the rectangle's origin
// (rx0, ry0) and steps per pixel, int32.
struct ActiveEdges {
  int count = 0;
  std::int32_t e0[3], a[3], b[3];
};

// The pixels of a triangle to draw, inside the tile.
struct Span {
  std::int32_t rx0, ry0, rx1, ry1;
};

inline std::int32_t pack_flat(const float* f) { return std::int32_t(::shade::detail::pack_rgba8(f[0], f[1], f[2], f[3])); }

// What shade_block reads of a triangle, from a KernelTriangle ...
struct FromSetup {
  const KernelTriangle& t;
  std::int32_t id;
  std::int32_t flat;  // the packed flat colour (kRasterFlat)
  std::int32_t x0() const { return t.x0; }
  std::int32_t y0() const { return t.y0; }
  const KernelPlane& z() const { return t.z; }
  const KernelPlane& inv_w() const { return t.inv_w; }
  const KernelPlane& bw1() const { return t.bw1; }
  const KernelPlane& bw2() const { return t.bw2; }
  std::int32_t flat_rgba() const { return flat; }
  const float* flat_color() const { return t.flat_color; }
  const float* flat_secondary() const { return t.flat_secondary; }
  // Attributes [first, first + n): value at vertex 0 and differences to vertices 1 and 2 (3
  // floats each).
  const float* attributes(int first, int) const { return t.attributes + 3 * first; }
  // Attribute c's value at vertex 0 and differences to vertices 1 and 2 (3 floats a channel).
  const float* colors() const { return t.attributes; }
  const float* attribute(int i) const { return t.attributes + 3 * i; }
  int attribute_count() const { return t.attribute_count; }
  bool back_face() const { return t.back_face != 0; }
  const KernelDraw& draw() const { return *t.draw; }
  std::int32_t winner() const { return id; }
};

// ... or from lane j of a setup done in lanes (setup_lanes.hpp), where nothing is written to
// memory unless a pixel needs it: deferred shading's winners need a KernelTriangle, made then.
struct FromLanes {
  const KernelDraw& d;
  const Lanes& L;
  int j;
  std::int32_t id;
  FrameArena& arena;
  const KernelTriangle** out;
  // (A constructor, not aggregate initialization, which would zero the scratch arrays below
  // for every triangle; they are written before they are read, and most triangles read none.)
  FromLanes(const KernelDraw& d_, const Lanes& L_, int j_, std::int32_t id_, FrameArena& arena_,
            const KernelTriangle** out_)
      : d(d_), L(L_), j(j_), id(id_), arena(arena_), out(out_) {}
  float at[12];
  std::int32_t x0() const { return L.bounds[0][j]; }
  std::int32_t y0() const { return L.bounds[1][j]; }
  KernelPlane z() const { return {L.zp[0][j], L.zp[1][j], L.zp[2][j]}; }
  KernelPlane inv_w() const { return {L.ip[0][j], L.ip[1][j], L.ip[2][j]}; }
  KernelPlane bw1() const { return {L.b1p[0][j], L.b1p[1][j], L.b1p[2][j]}; }
  KernelPlane bw2() const { return {L.b2p[0][j], L.b2p[1][j], L.b2p[2][j]}; }
  float secondary[3];
  // The packed flat colour, worked out at the triangle's first block and kept for the others.
  std::int32_t flat_packed = 0;
  bool flat_known = false;
  std::int32_t flat_rgba() {
    if (!flat_known) {
      flat_packed = pack_flat(lane_flat_color(d.setup, L, j));
      flat_known = true;
    }
    return flat_packed;
  }
  const float* flat_color() const { return lane_flat_color(d.setup, L, j); }
  // Attribute i as materialize() computes it, in `one` (valid until the next call).
  float one[3];
  const float* attribute(int i) {
    triangle_attribute(L.rec[0][j], lane_v1(L, j), lane_v2(L, j), 4 + d.setup.attribute_offset[L.front[j] ? 0 : 1][i], one);
    return one;
  }
  int attribute_count() const { return d.setup.attribute_count[L.front[j] ? 0 : 1]; }
  bool back_face() const { return !L.front[j]; }
  const KernelDraw& draw() const { return d; }
  const float* flat_secondary() {
    const std::int32_t off = d.setup.flat_secondary_offset[L.front[j] ? 0 : 1];
    if (off >= 0) std::memcpy(secondary, L.rec[2][j] + 4 + off, sizeof secondary);
    else std::memset(secondary, 0, sizeof secondary);
    return secondary;
  }
  // Attributes [first, first + n) (n <= 4) as materialize() computes them.
  __attribute__((always_inline)) const float* attributes(int first, int n) {
    const std::int32_t* offsets = d.setup.attribute_offset[L.front[j] ? 0 : 1];
    const float* v1 = lane_v1(L, j);
    const float* v2 = lane_v2(L, j);
    // (One at a time: triangle_attributes()' groups of four made GCC unroll the colours less.)
    for (int c = 0; c < n; ++c) triangle_attribute(L.rec[0][j], v1, v2, 4 + offsets[first + c], at + 3 * c);
    return at;
  }
  // The four colour attributes, worked out at the triangle's first block and kept for the
  // others (the short Gouraud path reads them at every block).
  float color_at[12];
  bool colors_known = false;
  __attribute__((always_inline)) const float* colors() {
    if (!colors_known) {
      std::memcpy(color_at, attributes(0, 4), sizeof color_at);
      colors_known = true;
    }
    return color_at;
  }
  std::int32_t winner() {
    if (!*out) *out = materialize(d, L, j, arena);
    return id;
  }
};

// Attribute i at the lanes' perspective weights.
template <class Tri> inline vf lane_attribute(Tri& t, int i, vf b1, vf b2) {
  const float* a = t.attribute(i);
  return a[0] + b1 * a[1] + b2 * a[2];
}

// Phong lit per fragment (kRasterPhong): the eye position, normal and material or colour
// interpolated at the lanes, through light_points (fragment/inputs.hpp's phong_color(), within the
// lighting kernel's tolerance).
template <class Tri> inline void phong_lanes(Tri& t, vf b1, vf b2, vf* c) {
  const KernelPhong& p = t.draw().phong;
  const bool back = t.back_face() && p.two_sided;
  alignas(64) float position[3][kKernelPadding], normal[3][kKernelPadding];
  alignas(64) float material[kKernelMaterialFloats][kKernelPadding], out[4][kKernelPadding];
  for (int k = 0; k < 3; ++k) {
    store(position[k], lane_attribute(t, k, b1, b2));
    store(normal[k], lane_attribute(t, 3 + k, b1, b2));
  }
  KernelSurface surf;
  for (int k = 0; k < 3; ++k) {
    surf.position[k] = position[k];
    surf.normal[k] = normal[k];
  }
  const float* uniform = p.material[back ? 1 : 0];
  const bool tracked = p.color_material[back ? 1 : 0] != 0;
  if (p.per_pixel_material || tracked) {
    vf m[kKernelMaterialFloats];
    if (p.per_pixel_material) {
      for (int k = 0; k < kKernelMaterialFloats; ++k) m[k] = lane_attribute(t, 6 + k, b1, b2);
    } else {
      vf color[4];
      for (int k = 0; k < 4; ++k) color[k] = lane_attribute(t, 6 + k, b1, b2);
      for (int k = 0; k < kKernelMaterialFloats; ++k) m[k] = splat(uniform[k]);
      apply_packed_color_material(m, p.color_material_mode, color);
    }
    for (int k = 0; k < kKernelMaterialFloats; ++k) {
      store(material[k], m[k]);
      surf.material[k] = material[k];
    }
    surf.material_stride = 1;
  } else {
    for (int k = 0; k < kKernelMaterialFloats; ++k) surf.material[k] = uniform + k;
    surf.material_stride = 0;
  }
  surf.normal_sign = back ? -1.0f : 1.0f;
  surf.normalize_normals = 1;
  light_points(p.lighting, surf, kLanes, KernelOutput{{out[0], out[1], out[2], out[3]}});
  for (int k = 0; k < 4; ++k) c[k] = load(out[k]);
}

// The perspective-correct barycentrics at some pixels, for several attributes there
// (inputs.hpp's perspective_weights()).
struct Bary {
  vf b1, b2;
};
template <class Tri>
inline Bary bary_at(Tri& t, vf fx, vf fy) {
  const KernelPlane iw = t.inv_w(), p1 = t.bw1(), p2 = t.bw2();
  const vf r = 1.0f / (iw.c + iw.dx * fx + iw.dy * fy);
  return {(p1.c + p1.dx * fx + p1.dy * fy) * r, (p2.c + p2.dx * fx + p2.dy * fy) * r};
}
template <class Tri>
inline vf attribute_at(Tri& t, const Bary& b, int index) {
  const float* at = t.attributes(index, 1);
  return at[0] + b.b1 * at[1] + b.b2 * at[2];
}
// s / q and t / q at some pixels (r is not read by 1D and 2D textures).
template <class Tri>
inline void projected_at(Tri& t, int texcoord, const Bary& b, vf& ps, vf& pt) {
  const vf inv_q = 1.0f / attribute_at(t, b, texcoord + 3);
  ps = attribute_at(t, b, texcoord) * inv_q;
  pt = attribute_at(t, b, texcoord + 1) * inv_q;
}

// The textured colour of a block's lanes (fragment/inputs.cpp and fragment.hpp's
// textured_color(), lane by lane): the flat or interpolated colour and secondary colour, the
// texture coordinates at the pixel, the level of detail from the pixel's quad, the texel and
// the environment, the secondary colour added; returns the pixels' barycentrics (for fog) ...
template <class Tri>
inline Bary textured_colors(Tri& t, const KernelTexture& tx, bool flat, vf fx, vf fy, vi px, vi py, vf* c) {
  vf sec[3] = {splat(0.0f), splat(0.0f), splat(0.0f)};
  if (flat) {
    const float* fc = t.flat_color();
    for (int k = 0; k < 4; ++k) c[k] = splat(fc[k]);
    const float* fs = t.flat_secondary();
    for (int k = 0; k < 3; ++k) sec[k] = splat(fs[k]);
  }
  const Bary here = bary_at(t, fx, fy);
  if (!flat) {
    for (int k = 0; k < 4; ++k) c[k] = attribute_at(t, here, k);
    if (tx.secondary >= 0)
      for (int k = 0; k < 3; ++k) sec[k] = attribute_at(t, here, tx.secondary + k);
  }
  vf ps, pt;
  projected_at(t, tx.texcoord, here, ps, pt);
  // The quad's pixel and its right and upper neighbours.
  const vi qx = px & ~1, qy = py & ~1;
  const vf qfx = to_float(qx - t.x0()), qfy = to_float(qy - t.y0());
  vf p[3][2];
  projected_at(t, tx.texcoord, bary_at(t, qfx, qfy), p[0][0], p[0][1]);
  projected_at(t, tx.texcoord, bary_at(t, qfx + 1.0f, qfy), p[1][0], p[1][1]);
  projected_at(t, tx.texcoord, bary_at(t, qfx, qfy + 1.0f), p[2][0], p[2][1]);
  const vf lam = texture_ops::lambda(tx, p[0][0], p[0][1], p[1][0], p[1][1], p[2][0], p[2][1]);
  texture_ops::textured_projected(tx, c, sec, ps, pt, lam);
  return here;
}
// ... packed to RGBA8.
template <class Tri>
inline vi textured_block(Tri& t, const KernelTexture& tx, bool flat, vf fx, vf fy, vi px, vi py) {
  vf c[4];
  textured_colors(t, tx, flat, fx, fy, px, py, c);
  return pack_rgba8(c[0], c[1], c[2], c[3]);
}

// The lanes' colour after steps 1-3 (fragment/fragment.hpp's shaded_color()): flat, Gouraud or
// Phong lit here, or flat or Gouraud textured (not Phong: such draws take the scalar path, see
// draw_state.cpp), then fog.
template <class Tri> __attribute__((always_inline)) inline void lane_colors(Tri& t, const KernelFragment& f, vf fx, vf fy, vi px, vi py, vf* c) {
  if (f.texture) {
    const Bary here = textured_colors(t, *f.texture, f.mode == kRasterFlat, fx, fy, px, py, c);
    if (f.fog != kFogOff) fragment_ops::apply_fog(f, attribute_at(t, here, f.fog_attribute), c);
    return;
  }
  vf b1 = splat(0.0f), b2 = splat(0.0f);
  if (f.mode != kRasterFlat || f.fog != kFogOff) {
    // inputs.hpp's perspective_weights().
    const KernelPlane iw = t.inv_w(), p1 = t.bw1(), p2 = t.bw2();
    const vf r = 1.0f / (iw.c + iw.dx * fx + iw.dy * fy);
    b1 = (p1.c + p1.dx * fx + p1.dy * fy) * r;
    b2 = (p2.c + p2.dx * fx + p2.dy * fy) * r;
  }
  if (f.mode == kRasterFlat) {
    const float* flat = t.flat_color();
    for (int k = 0; k < 4; ++k) c[k] = splat(flat[k]);
  } else if (f.mode == kRasterPhong) {
    phong_lanes(t, b1, b2, c);
  } else {
    const float* at = t.colors();  // (lane_attribute()'s arithmetic)
    for (int k = 0; k < 4; ++k) c[k] = at[3 * k] + b1 * at[3 * k + 1] + b2 * at[3 * k + 2];
  }
  if (f.fog != kFogOff) fragment_ops::apply_fog(f, lane_attribute(t, f.fog_attribute, b1, b2), c);
}

// A block through every fragment operation (fragment/fragment.hpp's process_fragment(), lane by
// lane): the polygon stipple, the colour (where the alpha test needs it first), the alpha,
// stencil and depth tests with the stencil updates, then the colour with fog, blended or
// combined by the logic op, written under the colour mask; deferred Phong records the winners.
// Out of line: the blocks of draws without these operations keep their short path.
template <int BW, class Tri>
__attribute__((noinline)) void shade_block_ops(Tri& t, const KernelFragment& f, const KernelTile& tile,
                                               const KernelTarget& target, vi mask, std::int32_t bx, std::int32_t y,
                                               int rows) {
  const vi col = block_col<BW>(), row = block_row<BW>();
  const vi px = col + bx, py = row + y;
  const bool full = bx + BW <= target.width;
  const vf fx = to_float(px - t.x0()), fy = to_float(py - t.y0());
  if (f.polygon_stipple) {
    mask &= fragment_ops::stipple_mask(f.polygon_stipple, px, py);
    if (!any(mask)) return;
  }
  vf c[4];
  bool shaded = false;
  if (f.alpha_test) {
    lane_colors(t, f, fx, fy, px, py, c);
    shaded = true;
    mask &= fragment_ops::alpha_test(f, c[3]);
    if (!any(mask)) return;
  }
  std::uint8_t* sp = nullptr;
  vi stored = splat_i(0);
  if (f.stencil_test && target.stencil) {
    sp = target.stencil + std::ptrdiff_t(target.width) * y + bx;
    stored = fragment_ops::load_stencil<BW>(sp, target.width, mask);
    const vi pass = fragment_ops::stencil_pass(f, stored);
    const vi failed = mask & ~pass;
    if (any(failed))
      fragment_ops::store_stencil<BW>(sp, target.width, failed, fragment_ops::stencil_update(f, f.stencil_fail, stored));
    mask &= pass;
    if (!any(mask)) return;
  }
  vi passed = mask;
  if (f.depth_test) {
    const KernelPlane zp = t.z();
    passed = fragment_ops::depth_test<BW>(f, target.depth + std::ptrdiff_t(target.width) * y + bx, target.width, rows,
                                          full, mask, zp.c + zp.dx * fx + zp.dy * fy);
  }
  if (sp) {
    const vi depth_failed = mask & ~passed;
    if (any(depth_failed))
      fragment_ops::store_stencil<BW>(sp, target.width, depth_failed,
                                      fragment_ops::stencil_update(f, f.stencil_depth_fail, stored));
    if (any(passed))
      fragment_ops::store_stencil<BW>(sp, target.width, passed, fragment_ops::stencil_update(f, f.stencil_depth_pass, stored));
  }
  mask = passed;
  if (!any(mask) || f.mode == kRasterDepthOnly) return;
  std::int32_t* win = tile.winners + (y - tile.y) * kKernelTileSize + (bx - tile.x);
  if (f.mode == kRasterDeferred) {
    store_rows_i<BW>(win, kKernelTileSize, rows,
                     select_i(mask, splat_i(t.winner()), load_rows_i<BW>(win, kKernelTileSize, rows)));
    return;
  }
  if (!shaded) lane_colors(t, f, fx, fy, px, py, c);
  std::int32_t* dst = reinterpret_cast<std::int32_t*>(target.color + target.color_stride * y) + bx;
  const std::ptrdiff_t stride = target.color_stride / 4;
  vi rgba;
  if (f.logic_op >= 0) {
    rgba = fragment_ops::logic_op(f.logic_op, pack_rgba8(c[0], c[1], c[2], c[3]),
                                  fragment_ops::load_pixels<BW>(dst, stride, rows, full, mask));
  } else if (f.blend) {
    rgba = fragment_ops::blend(f, c, fragment_ops::load_pixels<BW>(dst, stride, rows, full, mask));
  } else {
    rgba = pack_rgba8(c[0], c[1], c[2], c[3]);
  }
  if (tile.winners_live)
    store_rows_i<BW>(win, kKernelTileSize, rows, select_i(mask, splat_i(0), load_rows_i<BW>(win, kKernelTileSize, rows)));
  fragment_ops::write_color<BW>(dst, stride, rows, full, mask, rgba, f.color_mask);
}

// One block whose first pixel is (bx, y), `rows` rows of it inside the rectangle: the covered
// lanes `mask` through the fragment operations (fragment_ops.hpp): the depth test, then their
// colour (or, deferred, the winner) written; draws with more operations on go through
// shade_block_ops(). The colour is computed after the depth test, since
// no operation before it reads the colour. Only in a tile narrower than a block (the last tile
// column of a narrow framebuffer) can lanes fall outside the framebuffer; those blocks go lane
// by lane. `OneBlock`: the small-triangle path's own copy (one call site, so that the compiler
// inlines it there; shared with the stepping loop, it stays out of line).
// `Ops`: false when the caller knows the draw has no more operations (f.ops == 0), so that a
// loop over blocks carries no test of it.
template <int BW, class Tri, bool OneBlock = false, bool Ops = true>
inline void shade_block(Tri& t, const KernelFragment& f, const KernelTile& tile, const KernelTarget& target,
                        vi mask, std::int32_t bx, std::int32_t y, int rows) {
  if (Ops && f.ops) return shade_block_ops<BW>(t, f, tile, target, mask, bx, y, rows);
  const vi col = block_col<BW>(), row = block_row<BW>();
  const vi px = col + bx, py = row + y;
  const bool full = bx + BW <= target.width;
  const vf fx = to_float(px - t.x0()), fy = to_float(py - t.y0());
  if (f.depth_test) {
    // The scalar path's plane evaluation: c + dx * fx + dy * fy.
    const KernelPlane zp = t.z();
    mask = fragment_ops::depth_test<BW>(f, target.depth + std::ptrdiff_t(target.width) * y + bx, target.width, rows,
                                        full, mask, zp.c + zp.dx * fx + zp.dy * fy);
    if (!any(mask)) return;
  }
  if (f.mode == kRasterDepthOnly) return;
  // Winners: 64 int32 a tile row; the block's lanes are inside the tile's rows and columns
  // (or, in a narrow last tile, inside the row's 64 entries).
  std::int32_t* win = tile.winners + (y - tile.y) * kKernelTileSize + (bx - tile.x);
  if (f.mode == kRasterDeferred) {
    store_rows_i<BW>(win, kKernelTileSize, rows,
                     select_i(mask, splat_i(t.winner()), load_rows_i<BW>(win, kKernelTileSize, rows)));
    return;
  }
  vi rgba;
  if (f.short_extras && (f.fog != kFogOff || f.blend)) {  // fog and blending are on the short path too
    vf c[4];
    lane_colors(t, f, fx, fy, px, py, c);
    if (f.blend) {
      const std::int32_t* dst = reinterpret_cast<const std::int32_t*>(target.color + target.color_stride * y) + bx;
      rgba = fragment_ops::blend(f, c, fragment_ops::load_pixels<BW>(dst, target.color_stride / 4, rows, full, mask));
    } else {
      rgba = pack_rgba8(c[0], c[1], c[2], c[3]);
    }
  } else if (f.short_extras && f.texture) {
    rgba = textured_block(t, *f.texture, f.mode == kRasterFlat, fx, fy, px, py);
  } else if (f.mode == kRasterFlat) {
    rgba = splat_i(t.flat_rgba());
  } else {
    const float* at = t.colors();
    const KernelPlane iw = t.inv_w(), p1 = t.bw1(), p2 = t.bw2();
    const vf r = 1.0f / (iw.c + iw.dx * fx + iw.dy * fy);
    const vf b1 = (p1.c + p1.dx * fx + p1.dy * fy) * r;
    const vf b2 = (p2.c + p2.dx * fx + p2.dy * fy) * r;
    vf c[4];
    for (int k = 0; k < 4; ++k) c[k] = at[3 * k] + b1 * at[3 * k + 1] + b2 * at[3 * k + 2];
    rgba = pack_rgba8(c[0], c[1], c[2], c[3]);
  }
  // A written pixel is no deferred triangle's any more.
  if (tile.winners_live)
    store_rows_i<BW>(win, kKernelTileSize, rows, select_i(mask, splat_i(0), load_rows_i<BW>(win, kKernelTileSize, rows)));
  fragment_ops::write_color<BW>(reinterpret_cast<std::int32_t*>(target.color + target.color_stride * y) + bx,
                                target.color_stride / 4, rows, full, mask, rgba, f.color_mask);
}

// The rectangle in blocks of BW x (kLanes / BW) pixels, left to right, bottom to top. A block
// starts at its first pixel (unaligned loads), but never reaches past the tile's right edge into
// the next tile, which another thread owns: the last block of a row moves left to end at the
// tile's edge and masks the lanes the block before it drew. `Ops`: rs.ops, as a template
// argument (each block goes through shade_block_ops() or the short path, chosen once).
template <int BW, bool Ops, class Tri>
void raster_blocks(Tri& t, const KernelFragment& rs, const KernelTile& tile, const KernelTarget& target,
                   const ActiveEdges& ed, const Span& sp) {
  constexpr int BH = kLanes / BW;
  const vi col = block_col<BW>(), row = block_row<BW>();
  vi lane_edge[3];
  for (int k = 0; k < ed.count; ++k) lane_edge[k] = col * ed.a[k] + row * ed.b[k];
  const std::int32_t tile_x1 = tile.x + tile.width;
  for (std::int32_t y = sp.ry0; y < sp.ry1; y += BH) {
    const int rows = sp.ry1 - y < BH ? sp.ry1 - y : BH;
    const vi rows_in = (row + y) < sp.ry1;
    std::int32_t row_base[3];  // the edges at the row's first block
    for (int k = 0; k < ed.count; ++k) row_base[k] = ed.e0[k] + ed.b[k] * (y - sp.ry0);
    for (std::int32_t x = sp.rx0; x < sp.rx1; x += BW) {
      std::int32_t bx = x;
      if (bx + BW > tile_x1 && tile.width >= BW) bx = tile_x1 - BW;
      const vi px = col + bx;
      vi mask = rows_in & (px >= x) & (px < sp.rx1);
      for (int k = 0; k < ed.count; ++k) mask &= (lane_edge[k] + (row_base[k] + ed.a[k] * (bx - sp.rx0))) > 0;
      if (!any(mask)) continue;
      if constexpr (Ops) shade_block_ops<BW>(t, rs, tile, target, mask, bx, y, rows);
      else shade_block<BW, Tri, false, false>(t, rs, tile, target, mask, bx, y, rows);
    }
  }
}

// The plain draws, the most common state by far (every benchmark scene): no fragment operation
// but the depth test (LESS or LEQUAL) with depth writes; a flat or Gouraud colour written to all
// four channels, or deferred shading's winner, or (kPlainExtras) a flat or Gouraud colour, maybe
// textured, that is fogged or blended (with shade_block()'s helpers); a tile at least a block
// wide, so that every block lies inside the framebuffer. raster_blocks() and shade_block() read
// the state from memory at every block (their stores to the depth and colour buffers may alias
// it, so the compiler reloads it) and branch on it; plain_blocks() holds it in locals and knows
// it at compile time. The same arithmetic in the same order as shade_block(), so the same bytes
// (the tests compare them).
enum PlainShade : int { kPlainFlat = 0, kPlainGouraud = 1, kPlainDeferred = 2, kPlainExtras = 3 };

// 0 when the draw is not plain in this tile, else 1 + 2 * PlainShade + (LEQUAL ? 1 : 0).
inline int plain_kind(const KernelFragment& f, const KernelTile& tile) {
  if (f.ops || !f.depth_test || !f.depth_write || tile.width < kLanes) return 0;
  if (f.depth_func != kCompareLess && f.depth_func != kCompareLessEqual) return 0;
  int shade;
  if (f.mode == kRasterDeferred) shade = kPlainDeferred;
  else if (f.mode != kRasterFlat && f.mode != kRasterGouraud) return 0;
  else if (!f.short_extras) shade = f.mode == kRasterFlat ? kPlainFlat : kPlainGouraud;
  else if (f.fog != kFogOff || f.blend) shade = kPlainExtras;
  else return 0;  // textured only: such a draw is deferred where it could be plain
  if (shade != kPlainDeferred && f.color_mask != 0xffffffffu) return 0;
  return 1 + 2 * shade + (f.depth_func == kCompareLessEqual ? 1 : 0);
}

// What plain_block() reads, in locals of its caller (registers): the draw's state and the
// triangle's planes and colour.
template <int Shade, class Tri> struct PlainState {
  Tri& t;
  const KernelFragment& f;
  float depth_min, depth_max;
  bool clear_winners;
  float* depth;
  std::ptrdiff_t depth_stride;
  std::int32_t* color;
  std::ptrdiff_t color_stride;
  std::int32_t* winners;
  std::int32_t tile_x, tile_y;
  std::int32_t x0, y0;
  // Read at the first block that passes the depth test (a quarter of a dense mesh's triangles
  // cover no pixel, another quarter is hidden): Gouraud's planes and colour attributes, or the
  // packed flat colour.
  KernelPlane iw{}, p1{}, p2{};
  float at[12];
  std::int32_t flat = 0;
  bool colored = false;
  PlainState(Tri& t_, const KernelFragment& rs, const KernelTile& tile, const KernelTarget& target)
      : t(t_), f(rs), depth_min(rs.depth_min), depth_max(rs.depth_max),
        clear_winners(Shade != kPlainDeferred && tile.winners_live), depth(target.depth), depth_stride(target.width),
        color(reinterpret_cast<std::int32_t*>(target.color)), color_stride(target.color_stride / 4),
        winners(tile.winners), tile_x(tile.x), tile_y(tile.y), x0(t_.x0()), y0(t_.y0()) {}
};

// The covered lanes `mask` of the block whose first pixel is (bx, y), `rows` rows of it in the
// rectangle (fy: the lanes' y - y0): shade_block()'s short path for a plain draw.
template <int BW, int Shade, bool LessEqual, class Tri>
inline void plain_block(PlainState<Shade, Tri>& s, vi mask, std::int32_t bx, std::int32_t y, int rows, vf fy,
                        float* depth_row, std::int32_t* color_row) {
  const vf fx = to_float(block_col<BW>() + bx - s.x0);
  float* const dp = depth_row + bx;
  const KernelPlane zp = s.t.z();
  const vf z = zp.c + zp.dx * fx + zp.dy * fy;
  const vf zc = select(z > s.depth_min, select(z < s.depth_max, z, splat(s.depth_max)), splat(s.depth_min));
  const vf stored = load_rows<BW>(dp, s.depth_stride, rows);
  if constexpr (LessEqual) mask &= zc <= stored;
  else mask &= zc < stored;
  if (!any(mask)) return;
  store_rows<BW>(dp, s.depth_stride, rows, select(mask, zc, stored));
  std::int32_t* const win = s.winners + (y - s.tile_y) * kKernelTileSize + (bx - s.tile_x);
  if constexpr (Shade == kPlainDeferred) {
    store_rows_i<BW>(win, kKernelTileSize, rows,
                     select_i(mask, splat_i(s.t.winner()), load_rows_i<BW>(win, kKernelTileSize, rows)));
    return;
  }
  vi rgba;
  if constexpr (Shade == kPlainExtras) {  // shade_block()'s short path with fog or blending
    const vi px = block_col<BW>() + bx, py = block_row<BW>() + y;
    const KernelFragment& f = s.f;
    vf c[4];
    lane_colors(s.t, f, fx, fy, px, py, c);
    rgba = f.blend ? fragment_ops::blend(f, c, load_rows_i<BW>(color_row + bx, s.color_stride, rows))
                   : pack_rgba8(c[0], c[1], c[2], c[3]);
  } else if constexpr (Shade == kPlainFlat) {
    if (!s.colored) {
      s.flat = s.t.flat_rgba();
      s.colored = true;
    }
    rgba = splat_i(s.flat);
  } else {
    if (!s.colored) {
      std::memcpy(s.at, s.t.colors(), sizeof s.at);
      s.iw = s.t.inv_w();
      s.p1 = s.t.bw1();
      s.p2 = s.t.bw2();
      s.colored = true;
    }
    const KernelPlane iw = s.iw, p1 = s.p1, p2 = s.p2;
    const vf r = 1.0f / (iw.c + iw.dx * fx + iw.dy * fy);
    const vf b1 = (p1.c + p1.dx * fx + p1.dy * fy) * r;
    const vf b2 = (p2.c + p2.dx * fx + p2.dy * fy) * r;
    vf c[4];
    for (int k = 0; k < 4; ++k) c[k] = s.at[3 * k] + b1 * s.at[3 * k + 1] + b2 * s.at[3 * k + 2];
    rgba = pack_rgba8(c[0], c[1], c[2], c[3]);
  }
  if (s.clear_winners)
    store_rows_i<BW>(win, kKernelTileSize, rows, select_i(mask, splat_i(0), load_rows_i<BW>(win, kKernelTileSize, rows)));
  std::int32_t* const dst = color_row + bx;
  store_rows_i<BW>(dst, s.color_stride, rows, select_i(mask, rgba, load_rows_i<BW>(dst, s.color_stride, rows)));
}

// The rectangle of a triangle whose three edges fit int32 in blocks of BW x (kLanes / BW), as
// raster_blocks() steps it (the same blocks, the same coverage): an edge's values are stepped
// from block to block, and a lane is covered when none of (edge - 1) is negative, one sign test.
template <int BW, int Shade, bool LessEqual, class Tri>
void plain_blocks(Tri& t, const KernelFragment& rs, const KernelTile& tile, const KernelTarget& target,
                  const ActiveEdges& ed, const Span& sp) {
  constexpr int BH = kLanes / BW;
  const vi col = block_col<BW>(), row = block_row<BW>();
  PlainState<Shade, Tri> s(t, rs, tile, target);
  const std::int32_t tile_x1 = tile.x + tile.width;
  vi row_edge[3], step[3], row_step[3];  // edge - 1 at the row's first block; steps per block and per row
  for (int k = 0; k < 3; ++k) {
    row_edge[k] = col * ed.a[k] + row * ed.b[k] + (ed.e0[k] - 1);
    step[k] = splat_i(ed.a[k] * BW);
    row_step[k] = splat_i(ed.b[k] * BH);
  }
  vi py = row + sp.ry0;
  float* depth_row = s.depth + s.depth_stride * sp.ry0;
  std::int32_t* color_row = s.color + s.color_stride * sp.ry0;
  for (std::int32_t y = sp.ry0; y < sp.ry1; y += BH, py += BH, depth_row += s.depth_stride * BH,
                    color_row += s.color_stride * BH) {
    const int rows = sp.ry1 - y < BH ? sp.ry1 - y : BH;
    const vi rows_out = py >= sp.ry1;
    const vf fy = to_float(py - s.y0);
    vi e[3];  // edge - 1 at the block whose first pixel is (x, y)
    for (int k = 0; k < 3; ++k) {
      e[k] = row_edge[k];
      row_edge[k] += row_step[k];
    }
    for (std::int32_t x = sp.rx0; x < sp.rx1; x += BW) {
      std::int32_t bx = x;
      vi e0 = e[0], e1 = e[1], e2 = e[2];
      for (int k = 0; k < 3; ++k) e[k] += step[k];
      if (bx + BW > tile_x1) {  // the row's last block, moved left to end at the tile's edge
        bx = tile_x1 - BW;
        e0 -= ed.a[0] * (x - bx);
        e1 -= ed.a[1] * (x - bx);
        e2 -= ed.a[2] * (x - bx);
      }
      const vi px = col + bx;
      // All ones where not covered (the sign bit of any term; bits() is only defined on masks).
      const vi out = (rows_out | (px < x) | (px >= sp.rx1) | e0 | e1 | e2) >> 31;
      if (bits(out) == (1u << kLanes) - 1u) continue;
      plain_block<BW, Shade, LessEqual>(s, ~out, bx, y, rows, fy, depth_row, color_row);
    }
  }
}

// The rectangle through plain_blocks() of the block shape with the fewest blocks.
template <class Tri>
inline void plain_edges(Tri& t, int plain, const ActiveEdges& ed, const Span& sp, const KernelFragment& rs,
                        const KernelTile& tile, const KernelTarget& target) {
  with_block_width(sp.rx1 - sp.rx0, sp.ry1 - sp.ry0, [&](auto bw) {
    constexpr int BW = decltype(bw)::value;
    switch (plain) {
      case 1 + 2 * kPlainFlat: return plain_blocks<BW, kPlainFlat, false>(t, rs, tile, target, ed, sp);
      case 2 + 2 * kPlainFlat: return plain_blocks<BW, kPlainFlat, true>(t, rs, tile, target, ed, sp);
      case 1 + 2 * kPlainGouraud: return plain_blocks<BW, kPlainGouraud, false>(t, rs, tile, target, ed, sp);
      case 2 + 2 * kPlainGouraud: return plain_blocks<BW, kPlainGouraud, true>(t, rs, tile, target, ed, sp);
      case 1 + 2 * kPlainDeferred: return plain_blocks<BW, kPlainDeferred, false>(t, rs, tile, target, ed, sp);
      case 2 + 2 * kPlainDeferred: return plain_blocks<BW, kPlainDeferred, true>(t, rs, tile, target, ed, sp);
      case 1 + 2 * kPlainExtras: return plain_blocks<BW, kPlainExtras, false>(t, rs, tile, target, ed, sp);
      default: return plain_blocks<BW, kPlainExtras, true>(t, rs, tile, target, ed, sp);
    }
  });
}

// The pixels of [x0, x1) x [y0, y1) inside the tile; false when none.
inline bool span_in_tile(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1, const KernelTile& tile,
                         Span& sp) {
  sp.rx0 = x0 > tile.x ? x0 : tile.x;
  sp.ry0 = y0 > tile.y ? y0 : tile.y;
  sp.rx1 = x1 < tile.x + tile.width ? x1 : tile.x + tile.width;
  sp.ry1 = y1 < tile.y + tile.height ? y1 : tile.y + tile.height;
  return sp.rx0 < sp.rx1 && sp.ry0 < sp.ry1;
}

// A small triangle (the common case in a dense mesh) whose rectangle fits a column of up to four
// blocks of 4 x (kLanes / 4) pixels and whose edge coefficients fit int32 (|c| < 2^30, |a|,
// |b| < 2^14, pixel coordinates below 2^14: every sum stays below 2^31): its edges evaluated
// straight at each block's pixels, without the edge analysis and block choice of larger
// triangles. The same integers as the reduced edge equations stepped in raster_blocks(), so the
// same coverage (and each pixel's depth and colour do not depend on the block it is in).
// tiny_fits(): whether the rectangle fits such a column; tiny_triangle() draws it, when it does.
// (Two columns were measured: GCC then inlined less, and the sphere ran 4 % more instructions.)
inline bool tiny_fits(const Span& sp, const KernelTile& tile) {
  if constexpr (kLanes < 4) {  // a scalar build: no block of 4 x 1
    (void)sp, (void)tile;
    return false;
  } else {
    return sp.rx1 - sp.rx0 <= 4 && sp.ry1 - sp.ry0 <= 4 * (kLanes / 4) && tile.width >= 4;
  }
}
template <class Tri>
inline void tiny_triangle(Tri& t, const std::int32_t* c, const std::int32_t* a, const std::int32_t* b, const Span& sp,
                          const KernelFragment& rs, const KernelTile& tile, const KernelTarget& target) {
  if constexpr (kLanes < 4) {
    (void)t, (void)c, (void)a, (void)b, (void)sp, (void)rs, (void)tile, (void)target;
  } else {
  constexpr int TW = 4;
  const std::int32_t tile_x1 = tile.x + tile.width;
  const std::int32_t bx = sp.rx0 + TW > tile_x1 ? tile_x1 - TW : sp.rx0;
  const vi px = block_col<TW>() + bx;
  const vi columns = (px >= sp.rx0) & (px < sp.rx1);
  for (std::int32_t y = sp.ry0; y < sp.ry1; y += kLanes / TW) {
    const vi py = block_row<TW>() + y;
    vi mask = columns & (py < sp.ry1);
    for (int k = 0; k < 3; ++k) mask &= (c[k] + a[k] * px + b[k] * py) > 0;
    if (any(mask))
      shade_block<TW, Tri, true>(t, rs, tile, target, mask, bx, y, sp.ry1 - y < kLanes / TW ? sp.ry1 - y : kLanes / TW);
  }
  }
}

// The rectangle through the block shape with the fewest blocks (simd.hpp's with_block_width).
template <class Tri>
inline void raster_edges(Tri& t, const ActiveEdges& ed, const Span& sp, const KernelFragment& rs,
                         const KernelTile& tile, const KernelTarget& target) {
  with_block_width(sp.rx1 - sp.rx0, sp.ry1 - sp.ry0, [&](auto bw) {
    if (rs.ops) raster_blocks<decltype(bw)::value, true>(t, rs, tile, target, ed, sp);
    else raster_blocks<decltype(bw)::value, false>(t, rs, tile, target, ed, sp);
  });
}

// A triangle whose edge coefficients fit int32 (see tiny_triangle): all three edges, in int32
// from the start (its edge values at any pixel of the framebuffer fit), without the int64
// analysis of raster_triangle(). Not inlined: the callers' inlining budget is kept for the
// small-triangle path (tiny_triangle), the common case.
// `plain`: plain_kind() of the draw in this tile.
template <class Tri>
__attribute__((noinline)) void raster_fitting(Tri& t, const std::int32_t* c, const std::int32_t* a, const std::int32_t* b,
                           const Span& sp, const KernelFragment& rs, const KernelTile& tile,
                           const KernelTarget& target, int plain) {
  ActiveEdges ed;
  ed.count = 3;
  for (int k = 0; k < 3; ++k) {
    ed.a[k] = a[k];
    ed.b[k] = b[k];
    ed.e0[k] = c[k] + a[k] * sp.rx0 + b[k] * sp.ry0;
  }
  if (plain) plain_edges(t, plain, ed, sp, rs, tile, target);
  else raster_edges(t, ed, sp, rs, tile, target);
}

}  // namespace

void raster_triangle(const KernelTriangle& t, const KernelFragment& rs, const KernelTile& tile,
                     const KernelTarget& target, std::int32_t winner_id) {
  Span sp;
  if (!span_in_tile(t.x0, t.y0, t.x1, t.y1, tile, sp)) return;
  FromSetup from{t, winner_id, rs.mode == kRasterFlat ? pack_flat(t.flat_color) : 0};

  bool fits = true;
  for (int k = 0; k < 3; ++k)
    fits &= t.c[k] < (std::int64_t(1) << 30) && t.c[k] > -(std::int64_t(1) << 30) && t.a[k] < (1 << 14) &&
            t.a[k] > -(1 << 14) && t.b[k] < (1 << 14) && t.b[k] > -(1 << 14);
  if (fits) {
    const std::int32_t c[3] = {std::int32_t(t.c[0]), std::int32_t(t.c[1]), std::int32_t(t.c[2])};
    if (tiny_fits(sp, tile)) tiny_triangle(from, c, t.a, t.b, sp, rs, tile, target);
    else raster_fitting(from, c, t.a, t.b, sp, rs, tile, target, plain_kind(rs, tile));
    return;
  }

  // Edges that cross the rectangle are stepped in int32; edges it lies inside are dropped.
  ActiveEdges ed;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t a = t.a[k], b = t.b[k];
    const std::int64_t e0 = t.c[k] + a * sp.rx0 + b * sp.ry0;
    const std::int64_t w = sp.rx1 - 1 - sp.rx0, h = sp.ry1 - 1 - sp.ry0;
    const std::int64_t emax = e0 + (a > 0 ? a * w : 0) + (b > 0 ? b * h : 0);
    const std::int64_t emin = e0 + (a < 0 ? a * w : 0) + (b < 0 ? b * h : 0);
    if (emax <= 0) return;
    if (emin > 0) continue;
    ed.e0[ed.count] = std::int32_t(e0);
    ed.a[ed.count] = std::int32_t(a);
    ed.b[ed.count] = std::int32_t(b);
    ++ed.count;
  }

  raster_edges(from, ed, sp, rs, tile, target);
}

namespace {

// Lane j's edge coefficients, where they fit int32 (L.fits[j]).
struct LaneEdges {
  std::int32_t c[3], a[3], b[3];
  LaneEdges(const Lanes& L, int j)
      : c{std::int32_t(L.c[0][j]), std::int32_t(L.c[1][j]), std::int32_t(L.c[2][j])},
        a{L.a[0][j], L.a[1][j], L.a[2][j]}, b{L.b[0][j], L.b[1][j], L.b[2][j]} {}
};

// Lane j of a setup in lanes whose edges fit int32 but whose rectangle is larger than
// tiny_fits() takes (out of line: see raster_fitting).
__attribute__((noinline)) void draw_lane(const KernelDraw& d, const Lanes& L, int j, std::int32_t id, FrameArena& arena,
                                         const KernelTriangle** out, Span sp, const KernelTile& tile,
                                         const KernelTarget& target, int plain) {
  FromLanes from{d, L, j, id, arena, out};
  const LaneEdges e(L, j);
  raster_fitting(from, e.c, e.a, e.b, sp, d.fragment, tile, target, plain);
}

}  // namespace

int draw_triangles(const KernelDraw& d, const std::uint32_t* indices, int count, FrameArena& arena,
                   const KernelTile& tile, const KernelTarget& target, std::int32_t first_id,
                   const KernelTriangle** out) {
  if (!d.setup.records) return 0;
  const KernelFragment& rs = d.fragment;
  const int plain = plain_kind(rs, tile);
  for (int first = 0; first < count; first += kD) {
    const int m = count - first < kD ? count - first : kD;
    Lanes L;
    if (!compute_lanes(d.setup, indices + std::size_t(first) * 3, 3, m, L)) return first;
    for (int j = 0; j < m; ++j) {
      const int i = first + j;
      out[i] = nullptr;
      Span sp;
      if (!span_in_tile(L.bounds[0][j], L.bounds[1][j], L.bounds[2][j], L.bounds[3][j], tile, sp)) continue;
      if (L.fits[j]) {
        if (tiny_fits(sp, tile)) {
          FromLanes from{d, L, j, first_id + i, arena, out + i};
          const LaneEdges e(L, j);
          tiny_triangle(from, e.c, e.a, e.b, sp, rs, tile, target);
        } else {
          draw_lane(d, L, j, first_id + i, arena, out + i, sp, tile, target, plain);
        }
        continue;
      }
      out[i] = materialize(d, L, j, arena);
      raster_triangle(*out[i], rs, tile, target, first_id + i);
    }
  }
  return count;
}

}  // namespace shade::detail::SHADE_ISA
