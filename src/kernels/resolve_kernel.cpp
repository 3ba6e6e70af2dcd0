// resolve_deferred: the second half of deferred Phong shading (fragment/deferred.hpp), compiled
// once per instruction set. Each tile pixel whose winner id is not 0 is lit once: a batch's
// pixels are gathered with their winners (row by row, whatever triangle each is of) and their
// eye positions and normals interpolated a vector of pixels at a time from the triangles'
// records (the arithmetic of fragment/inputs.hpp's perspective_weights() and interpolate(), lane
// by lane in the same order, so the values are the scalar path's to the bit); pixels with a
// material of their own (per-vertex materials, colour material) are interpolated one at a time.
// Batches of pixels of one draw and face go through light_points, and the colours are written
// under the draw's colour mask. Textured draws also interpolate each pixel's texture coordinates
// and its quad's level of detail, split the lit colour into primary and secondary, and texture
// the batch a vector at a time (texture_ops.hpp); textured flat and Gouraud draws are deferred
// too, their colours taken (flat) or interpolated instead of lit. Draws with fog interpolate the
// fog varying too and fog the colour last (GL's order: texturing, the colour sum, fog). The
// tests hold it to resolve_deferred_reference().
#include "kernels/color_material.hpp"
#include "kernels/kernels.hpp"
#include "kernels/simd.hpp"

namespace shade::detail::SHADE_ISA {

#include "kernels/fragment_ops.hpp"
#include "kernels/texture_ops.hpp"

void light_points(const KernelLighting&, const KernelSurface&, int, const KernelOutput&);

namespace {

constexpr int kBatch = KernelResolveScratch::kBatch;

// flush_unlit() reads a triangle's planes and flat colours as one record of 16 floats from inv_w
// on.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"
static_assert(sizeof(KernelPlane) == 12 && offsetof(KernelTriangle, bw1) == offsetof(KernelTriangle, inv_w) + 12 &&
              offsetof(KernelTriangle, bw2) == offsetof(KernelTriangle, inv_w) + 24 &&
              offsetof(KernelTriangle, flat_color) == offsetof(KernelTriangle, inv_w) + 36 &&
              offsetof(KernelTriangle, flat_secondary) == offsetof(KernelTriangle, inv_w) + 52);
#pragma GCC diagnostic pop
constexpr int kMaterial = kKernelMaterialFloats;

// The perspective-correct weights of vertices 1 and 2 of t at pixel offsets (fx, fy)
// (fragment/inputs.hpp's perspective_weights()).
inline void weights(const KernelTriangle& t, vf fx, vf fy, vf& b1, vf& b2) {
  const vf r = 1.0f / (t.inv_w.c + t.inv_w.dx * fx + t.inv_w.dy * fy);
  b1 = (t.bw1.c + t.bw1.dx * fx + t.bw1.dy * fy) * r;
  b2 = (t.bw2.c + t.bw2.dx * fx + t.bw2.dy * fy) * r;
}

inline vf attribute(const KernelTriangle& t, int i, vf b1, vf b2) {
  const float* a = t.attributes + 3 * i;
  return a[0] + b1 * a[1] + b2 * a[2];
}

// The level of detail of the 2 x 2 quads of pixels (px, py) of t (fragment/inputs.cpp's
// triangle_lambda(): the projected coordinates at each quad's first pixel and its right and
// upper neighbours).
inline vf quad_lambda(const KernelTriangle& t, const KernelTexture& tx, vi px, vi py) {
  const vf qfx = to_float((px & ~1) - t.x0), qfy = to_float((py & ~1) - t.y0);
  vf s[3], tc[3];
  for (int k = 0; k < 3; ++k) {
    vf b1, b2;
    weights(t, k == 1 ? qfx + 1.0f : qfx, k == 2 ? qfy + 1.0f : qfy, b1, b2);
    const vf inv_q = 1.0f / attribute(t, tx.texcoord + 3, b1, b2);
    s[k] = attribute(t, tx.texcoord, b1, b2) * inv_q;
    tc[k] = attribute(t, tx.texcoord + 1, b1, b2) * inv_q;
  }
  return texture_ops::lambda(tx, s[0], tc[0], s[1], tc[1], s[2], tc[2]);
}

class Resolver {
public:
  Resolver(const KernelTile& tile, const KernelTarget& target, const KernelTriangle* const* triangles,
           KernelResolveScratch& s)
      : tile_(tile), target_(target), triangles_(triangles), s_(s) {}

  void run() {
    for (int y = 0; y < tile_.height; ++y) {
      const std::int32_t* row = tile_.winners + y * kKernelTileSize;
      for (int x = 0; x < tile_.width;) {
        const std::int32_t w = row[x];
        if (w == 0) {
          // Pixels no deferred triangle won, a vector at a time.
          ++x;
          for (; x + kLanes <= tile_.width; x += kLanes)
            if (any(load_i(row + x) != 0)) break;
          continue;
        }
        int end = x + 1;
        while (end < tile_.width && row[end] == w) ++end;
        add_run(*triangles_[w - 1], tile_.x + x, tile_.x + end, tile_.y + y);
        x = end;
        if (!lit_) x = add_pixels<false>(row, x, y);
        else if (gathered_) x = add_pixels<true>(row, x, y);
      }
    }
    flush();
    // The winners are forgotten: every row at once.
    std::memset(tile_.winners, 0, sizeof(std::int32_t) * std::size_t(kKernelTileSize) * std::size_t(tile_.height));
  }

private:
  // Starts a batch for this triangle's draw and face unless the current one fits, with room for
  // `room` more pixels.
  void begin(const KernelTriangle& t, int room) {
    const KernelPhong& p = t.draw->phong;
    // (Unlit batches take their colours from each triangle: the face does not split them.)
    const bool back = t.back_face && p.two_sided && p.shader == kShaderPhong;
    if (draw_ != t.draw || back != back_ || n_ + room > kBatch) {
      flush();
      draw_ = t.draw;
      back_ = back;
      lit_ = p.shader == kShaderPhong;
      per_pixel_material_ = lit_ && (p.per_pixel_material || p.color_material[back ? 1 : 0]);
      fog_ = t.draw->fragment.fog != kFogOff ? t.draw->fragment.fog_attribute : -1;
      texture_ = t.draw->fragment.texture;
      // Phong with only the eye position and normal (then the texture coordinates, then the fog
      // varying) to interpolate. (Every triangle of a draw has the same attributes: setup.cpp's
      // prepare_attributes() gives both faces of a pixel-lit draw lists of the same length.)
      const int plain = (texture_ ? 10 : 6) + (fog_ >= 0 ? 1 : 0);
      gathered_ = lit_ && !per_pixel_material_ && (!texture_ || texture_->texcoord == 6) && t.attribute_count == plain;
    }
  }

  // Pixels [x0, x1) of row y.
  void add_run(const KernelTriangle& t, int x0, int x1, int y) {
    begin(t, 1);
    // Textured flat and Gouraud, and Phong with the plain attributes: gathered; Phong pixels with
    // a material of their own (or other attributes) one at a time.
    if (!lit_ || gathered_) return add_pixel_run(t, x0, x1, y);
    for (int x = x0; x < x1; ++x) add(t, x, y);
  }

  // A textured flat or Gouraud triangle's pixels [x0, x1) of row y, or a gathered Phong batch's,
  // each with its winner: in a dense mesh a winner's runs are a few pixels long, so
  // flush_unlit() and interpolate_gathered() interpolate a vector of pixels of different
  // triangles at a time.
  void add_pixel_run(const KernelTriangle& t, int x0, int x1, int y) {
    for (int x = x0; x < x1;) {
      begin(t, 1);  // (again only where the batch is full)
      int n = n_;
      const int end = x1 - x < kBatch - n ? x1 : x + (kBatch - n);
      for (; x < end; ++x, ++n) {
        s_.triangle[n] = &t;
        s_.pixel_x[n] = x;
        s_.pixel_y[n] = y;
      }
      n_ = n;
    }
  }

  // The pixels from x on of tile row y whose winners are of the textured flat or Gouraud batch's
  // draw (Lit: of the gathered Phong batch's draw and face), while the batch has room (whatever
  // triangle each is of: no runs needed); returns the first pixel left.
  template <bool Lit> int add_pixels(const std::int32_t* row, int x, int y) {
    const KernelDraw* draw = draw_;
    const bool two_sided = Lit && draw->phong.two_sided;
    const std::int32_t px = tile_.x, py = tile_.y + y;
    int n = n_;
    for (; x < tile_.width && n < kBatch; ++x) {
      const std::int32_t w = row[x];
      if (w == 0) break;
      const KernelTriangle* t = triangles_[w - 1];
      if (t->draw != draw) break;
      if (Lit && two_sided && (t->back_face != 0) != back_) break;
      s_.triangle[n] = t;
      s_.pixel_x[n] = px + x;
      s_.pixel_y[n] = py;
      ++n;
    }
    n_ = n;
    return x;
  }

  void add(const KernelTriangle& t, int x, int y) {
    begin(t, 1);
    const KernelPhong& p = t.draw->phong;
    const float fx = float(x - t.x0), fy = float(y - t.y0);
    const float r = 1.0f / t.inv_w.at(fx, fy);
    const float b1 = t.bw1.at(fx, fy) * r, b2 = t.bw2.at(fx, fy) * r;
    float v[kKernelMaxVaryings];
    for (int i = 0; i < t.attribute_count; ++i) {
      const float* a = t.attributes + 3 * i;
      v[i] = a[0] + b1 * a[1] + b2 * a[2];
    }
    const int n = n_++;
    for (int c = 0; c < 3; ++c) {
      s_.position[c][n] = v[c];
      s_.normal[c][n] = v[3 + c];
    }
    if (fog_ >= 0) s_.fog[n] = v[fog_];
    if (per_pixel_material_) {
      float m[kMaterial];
      if (p.per_pixel_material) {
        std::memcpy(m, v + 6, sizeof m);
      } else {
        std::memcpy(m, p.material[back_ ? 1 : 0], sizeof m);
        apply_packed_color_material(m, p.color_material_mode, v + 6);
      }
      for (int c = 0; c < kMaterial; ++c) s_.material[c][n] = m[c];
    }
    if (texture_) {
      const int k = texture_->texcoord;
      const float inv_q = 1.0f / v[k + 3];
      s_.texcoord[0][n] = v[k] * inv_q;
      s_.texcoord[1][n] = v[k + 1] * inv_q;
      s_.texcoord[2][n] = quad_lambda(t, *texture_, splat_i(x), splat_i(y))[0];
    }
    s_.pixel_x[n] = x;
    s_.pixel_y[n] = y;
  }

  // Phong: the batch's pixels lit (their colours, and secondary colours where textured).
  void light(const KernelDraw& d) {
    KernelSurface surf;
    for (int c = 0; c < 3; ++c) {
      surf.position[c] = s_.position[c];
      surf.normal[c] = s_.normal[c];
    }
    const float* uniform = d.phong.material[back_ ? 1 : 0];
    for (int c = 0; c < kMaterial; ++c) surf.material[c] = per_pixel_material_ ? s_.material[c] : uniform + c;
    surf.material_stride = per_pixel_material_ ? 1 : 0;
    surf.normal_sign = back_ ? -1.0f : 1.0f;
    surf.normalize_normals = 1;
    KernelOutput out{{s_.out[0], s_.out[1], s_.out[2], s_.out[3]}};
    if (texture_)
      for (int c = 0; c < 3; ++c) out.secondary[c] = s_.secondary[c];
    light_points(d.phong.lighting, surf, n_, out);
  }

  // The batch's pixels [k, k + count) (count <= kLanes) as lanes: their triangles (the padding
  // lanes the first pixel's again), pixels and the triangles' origins, and groups of 4 floats of
  // the triangles' records as vectors (transposed, four floats at a time).
  struct Lanes {
    Lanes(const KernelResolveScratch& s, int k, int count) {
      for (int i = 0; i < kLanes; ++i) tri[i] = s.triangle[k + (i < count ? i : 0)];
      vf origin[4];
      columns([](const KernelTriangle& t) { return reinterpret_cast<const float*>(&t.x0); }, 0, origin);
      x0 = reinterpret_cast<vi>(origin[0]);
      y0 = reinterpret_cast<vi>(origin[1]);
      const vi first = lane_index_i() < count;
      px = select_i(first, load_i(&s.pixel_x[k]), splat_i(s.pixel_x[k]));
      py = select_i(first, load_i(&s.pixel_y[k]), splat_i(s.pixel_y[k]));
    }
    // Groups of 4 floats from `offset` floats into each lane's record at `base`.
    template <class Base> void columns(Base base, int offset, vf* out) const {
      const float* rows[kLanes];
      for (int i = 0; i < kLanes; ++i) rows[i] = base(*tri[i]) + offset;
      transpose_columns4(rows, out);
    }
    // The planes and flat colours (16 floats from inv_w on), and the attributes.
    static const float* record(const KernelTriangle& t) { return &t.inv_w.c; }
    static const float* attributes(const KernelTriangle& t) { return t.attributes; }

    const KernelTriangle* tri[kLanes];
    vi x0, y0, px, py;
  };
  // weights() with the lanes' planes inv_w, bw1 and bw2 (pl[0..8]).
  __attribute__((always_inline)) static void lane_weights(const vf* pl, vf fx, vf fy, vf& b1, vf& b2) {
    const vf r = 1.0f / (pl[0] + pl[1] * fx + pl[2] * fy);
    b1 = (pl[3] + pl[4] * fx + pl[5] * fy) * r;
    b2 = (pl[6] + pl[7] * fx + pl[8] * fy) * r;
  }
  // attribute() with the lanes' values at vertex 0 and differences a[0..2].
  static vf interpolate(const vf* a, vf b1, vf b2) { return a[0] + b1 * a[1] + b2 * a[2]; }
  // The lanes' projected texture coordinates at weights (b1, b2) and their quads' level of
  // detail (quad_lambda()'s arithmetic), from the planes pl and s, t, r, q's values st.
  __attribute__((always_inline)) static void lane_texcoords(const Lanes& l, const KernelTexture& tx, const vf* pl, const vf* st, vf b1, vf b2, vf& ps,
                             vf& pt, vf& lam) {
    const vf inv_q = 1.0f / interpolate(st + 9, b1, b2);
    ps = interpolate(st, b1, b2) * inv_q;
    pt = interpolate(st + 3, b1, b2) * inv_q;
    // The quad's first pixel and its right and upper neighbours.
    const vf qfx = to_float((l.px & ~1) - l.x0), qfy = to_float((l.py & ~1) - l.y0);
    vf qs[3], qt[3];
    for (int q = 0; q < 3; ++q) {
      vf w1, w2;
      lane_weights(pl, q == 1 ? qfx + 1.0f : qfx, q == 2 ? qfy + 1.0f : qfy, w1, w2);
      const vf qinv = 1.0f / interpolate(st + 9, w1, w2);
      qs[q] = interpolate(st, w1, w2) * qinv;
      qt[q] = interpolate(st + 3, w1, w2) * qinv;
    }
    lam = texture_ops::lambda(tx, qs[0], qt[0], qs[1], qt[1], qs[2], qt[2]);
  }

  // The gathered Phong batch's eye positions and normals (and the texture coordinates with their
  // level of detail, the fog varyings), a vector of pixels of different triangles at a time, in
  // the arithmetic of add_run()'s runs.
  void interpolate_gathered() {
    for (int k = 0; k < n_; k += kLanes) {
      const Lanes l(s_, k, n_ - k < kLanes ? n_ - k : kLanes);
      vf pl[12], at[20];
      for (int g = 0; g < 3; ++g) l.columns(Lanes::record, 4 * g, pl + 4 * g);
      for (int g = 0; g < 5; ++g) l.columns(Lanes::attributes, 4 * g, at + 4 * g);  // eye position, normal
      vf b1, b2;
      lane_weights(pl, to_float(l.px - l.x0), to_float(l.py - l.y0), b1, b2);
      for (int c = 0; c < 3; ++c) {
        store(&s_.position[c][k], interpolate(at + 3 * c, b1, b2));
        store(&s_.normal[c][k], interpolate(at + 3 * (3 + c), b1, b2));
      }
      if (texture_) {
        vf st[12], ps, pt, lam;
        for (int g = 0; g < 3; ++g) l.columns(Lanes::attributes, 18 + 4 * g, st + 4 * g);  // s, t, r, q
        lane_texcoords(l, *texture_, pl, st, b1, b2, ps, pt, lam);
        store(&s_.texcoord[0][k], ps);
        store(&s_.texcoord[1][k], pt);
        store(&s_.texcoord[2][k], lam);
      }
      if (fog_ >= 0) {
        vf fg[4];
        l.columns(Lanes::attributes, 3 * fog_, fg);
        store(&s_.fog[k], interpolate(fg, b1, b2));
      }
    }
  }

  // The textured flat or Gouraud batch: each vector's lanes take their triangles' planes and
  // attributes (transposed from the triangles' records, four floats at a time), then the colours
  // (flat, or interpolated as fragment/inputs.cpp's gouraud_inputs()), the texture coordinates
  // and the quad's level of detail in the arithmetic of weights(), attribute() and
  // quad_lambda(); textured and written under the colour mask.
  void flush_unlit() {
    const KernelDraw& d = *draw_;
    const KernelTexture& tx = *texture_;
    const bool flat = d.phong.shader == kShaderFlat;
    const int sec = tx.secondary, tc = tx.texcoord;
    const int fog = fog_;
    const std::uint32_t mask = d.fragment.color_mask;
    for (int k = 0; k < n_; k += kLanes) {
      const int count = n_ - k < kLanes ? n_ - k : kLanes;
      Lanes l(s_, k, count);
      // The planes inv_w, bw1, bw2, then (flat) the flat colour and secondary colour.
      vf pl[16];
      for (int g = 0; g < (flat ? 4 : 3); ++g) l.columns(Lanes::record, 4 * g, pl + 4 * g);
      // Each attribute's value at vertex 0 and differences: 3 floats.
      vf rgba[12], second[12], st[12], fg[4];
      if (!flat)
        for (int g = 0; g < 3; ++g) l.columns(Lanes::attributes, 4 * g, rgba + 4 * g);
      if (!flat && sec >= 0)
        for (int g = 0; g < 3; ++g) l.columns(Lanes::attributes, 3 * sec + 4 * g, second + 4 * g);
      for (int g = 0; g < 3; ++g) l.columns(Lanes::attributes, 3 * tc + 4 * g, st + 4 * g);  // s, t, r, q
      if (fog >= 0) l.columns(Lanes::attributes, 3 * fog, fg);
      vf b1, b2;
      lane_weights(pl, to_float(l.px - l.x0), to_float(l.py - l.y0), b1, b2);
      vf c[4], secondary[3];
      for (int q = 0; q < 4; ++q) c[q] = flat ? pl[9 + q] : interpolate(rgba + 3 * q, b1, b2);
      for (int q = 0; q < 3; ++q)
        secondary[q] = flat ? pl[13 + q] : sec < 0 ? splat(0.0f) : interpolate(second + 3 * q, b1, b2);
      vf ps, pt, lam;
      lane_texcoords(l, tx, pl, st, b1, b2, ps, pt, lam);
      texture_ops::textured_projected(tx, c, secondary, ps, pt, lam);
      if (fog >= 0) fragment_ops::apply_fog(d.fragment, interpolate(fg, b1, b2), c);  // after the colour sum
      const vi packed = pack_rgba8(c[0], c[1], c[2], c[3]);
      write_pixels(packed, &s_.pixel_x[k], &s_.pixel_y[k], count, mask);  // (px, py's first `count` lanes)
    }
    n_ = 0;
  }

  // The first `count` lanes of `packed` to their pixels (xs[i], ys[i]) under the colour mask
  // (all channels on, the common case: stored without reading the old pixel; a whole vector of
  // one row's neighbours in one store). A batch's pixels are in row order, x rising within a
  // row, so lanes whose first and last pixels are kLanes - 1 apart in one row are neighbours.
  void write_pixels(vi packed, const std::int32_t* xs, const std::int32_t* ys, int count, std::uint32_t mask) {
    if (mask == 0xffffffffu) {
      if (count == kLanes && ys[0] == ys[kLanes - 1] && xs[kLanes - 1] - xs[0] == kLanes - 1)
        return store_i(reinterpret_cast<std::int32_t*>(target_.color + target_.color_stride * ys[0] + 4 * xs[0]), packed);
      for (int i = 0; i < count; ++i) {
        const std::uint32_t value = std::uint32_t(packed[i]);
        std::memcpy(target_.color + target_.color_stride * ys[i] + 4 * xs[i], &value, 4);
      }
      return;
    }
    for (int i = 0; i < count; ++i) {
      std::uint8_t* p = target_.color + target_.color_stride * ys[i] + 4 * xs[i];
      std::uint32_t old;
      std::memcpy(&old, p, 4);
      const std::uint32_t value = (std::uint32_t(packed[i]) & mask) | (old & ~mask);
      std::memcpy(p, &value, 4);
    }
  }

  void flush() {
    if (n_ == 0) return;
    if (!lit_) return flush_unlit();
    if (gathered_) interpolate_gathered();
    const KernelDraw& d = *draw_;
    const int n = n_;
    for (int k = n; k < padded(n); ++k) {
      for (int c = 0; c < 3; ++c) s_.position[c][k] = s_.normal[c][k] = s_.texcoord[c][k] = s_.secondary[c][k] = 0.0f;
      for (int c = 0; c < 4; ++c) s_.out[c][k] = 0.0f;
      if (per_pixel_material_)
        for (int c = 0; c < kMaterial; ++c) s_.material[c][k] = s_.material[c][0];
    }
    if (lit_) light(d);
    // To RGBA8 a vector at a time (the outputs are padded to whole vectors), then each pixel
    // under the colour mask.
    const std::uint32_t mask = d.fragment.color_mask;
    for (int k = n; k < padded(n); ++k) s_.fog[k] = 0.0f;
    for (int k = 0; k < n; k += kLanes) {
      vf c[4] = {load(&s_.out[0][k]), load(&s_.out[1][k]), load(&s_.out[2][k]), load(&s_.out[3][k])};
      // GL's order: texturing, the colour sum, then fog.
      if (texture_) {
        const vf sec[3] = {load(&s_.secondary[0][k]), load(&s_.secondary[1][k]), load(&s_.secondary[2][k])};
        texture_ops::textured_projected(*texture_, c, sec, load(&s_.texcoord[0][k]), load(&s_.texcoord[1][k]),
                                        load(&s_.texcoord[2][k]));
      }
      if (fog_ >= 0) fragment_ops::apply_fog(d.fragment, load(&s_.fog[k]), c);
      const vi packed = pack_rgba8(c[0], c[1], c[2], c[3]);
      const int count = n - k < kLanes ? n - k : kLanes;
      write_pixels(packed, &s_.pixel_x[k], &s_.pixel_y[k], count, mask);
    }
    n_ = 0;
  }

  const KernelTile& tile_;
  const KernelTarget& target_;
  const KernelTriangle* const* triangles_;
  KernelResolveScratch& s_;
  const KernelDraw* draw_ = nullptr;
  bool back_ = false;
  bool lit_ = false;  // the batch's draw is Phong
  bool per_pixel_material_ = false;
  bool gathered_ = false;  // the batch's pixels are (triangle, x, y), interpolated in flush()
  int fog_ = -1;  // the batch's draw's fog attribute, or -1 without fog
  const KernelTexture* texture_ = nullptr;
  int n_ = 0;
};

}  // namespace

void resolve_deferred(const KernelTile& tile, const KernelTarget& target, const KernelTriangle* const* triangles,
                      KernelResolveScratch& scratch) {
  Resolver(tile, target, triangles, scratch).run();
}

}  // namespace shade::detail::SHADE_ISA
