// The fragment stage's operations on a block of pixels (one per lane, masked), the kernels'
// form of fragment/*.hpp, held to them bit for bit by the tests: the polygon stipple, 3. fog
// (fog.hpp), 5. the alpha test (alpha.hpp), 6. the stencil test and its updates (stencil.hpp),
// 7. the depth test (depth.hpp), 8. blending (blend.hpp), 10. the logic op (logic_op.hpp) and
// 11. the colour write under the colour mask (write.hpp). A block is BW columns by
// kLanes / BW rows (simd.hpp's block rows); `rows` of them are inside the rectangle drawn, and
// lanes past them are neither read nor written. Only in a tile narrower than a block (the last
// tile column of a narrow framebuffer) can a block reach past the framebuffer (`full` false):
// such blocks go lane by lane. Included by kernel sources inside their SHADE_ISA namespace,
// after simd.hpp.
#pragma once

namespace fragment_ops {

__attribute__((always_inline)) inline vi compare(std::int32_t func, vf value, vf stored) {
  switch (func) {
    case kCompareNever: return splat_i(0);
    case kCompareLess: return value < stored;
    case kCompareEqual: return value == stored;
    case kCompareLessEqual: return value <= stored;
    case kCompareGreater: return value > stored;
    case kCompareNotEqual: return value != stored;
    case kCompareGreaterEqual: return value >= stored;
    default: return splat_i(-1);  // kCompareAlways
  }
}

inline vi compare_i(std::int32_t func, vi value, vi stored) {
  switch (func) {
    case kCompareNever: return splat_i(0);
    case kCompareLess: return value < stored;
    case kCompareEqual: return value == stored;
    case kCompareLessEqual: return value <= stored;
    case kCompareGreater: return value > stored;
    case kCompareNotEqual: return value != stored;
    case kCompareGreaterEqual: return value >= stored;
    default: return splat_i(-1);  // kCompareAlways
  }
}

// Lane i of a block of BW columns is pixel (i % BW, i / BW) of the block.
template <int BW> inline vi block_col() {
  vi v;
  for (int i = 0; i < kLanes; ++i) v[i] = i % BW;
  return v;
}
template <int BW> inline vi block_row() {
  vi v;
  for (int i = 0; i < kLanes; ++i) v[i] = i / BW;
  return v;
}

// 7. The depth test of the lanes in `mask` with window depth z (unclamped), the block's first
// depth at `dp` (rows `stride` floats apart); returns the lanes that pass, their depth written
// where writes are on. With the test off, every lane passes and nothing is written.
template <int BW>
__attribute__((always_inline)) inline vi depth_test(const KernelFragment& f, float* dp, std::ptrdiff_t stride, int rows, bool full, vi mask, vf z) {
  if (!f.depth_test) return mask;
  const vf zc = select(z > f.depth_min, select(z < f.depth_max, z, splat(f.depth_max)), splat(f.depth_min));
  const vi col = block_col<BW>(), row = block_row<BW>();
  vf stored;
  if (full) {
    stored = load_rows<BW>(dp, stride, rows);
  } else {
    for (int i = 0; i < kLanes; ++i) stored[i] = mask[i] ? dp[std::ptrdiff_t(row[i]) * stride + col[i]] : 0.0f;
  }
  mask &= compare(f.depth_func, zc, stored);
  if (f.depth_write && any(mask)) {
    const vf nz = select(mask, zc, stored);
    if (full) {
      store_rows<BW>(dp, stride, rows, nz);
    } else {
      for (int i = 0; i < kLanes; ++i)
        if (mask[i]) dp[std::ptrdiff_t(row[i]) * stride + col[i]] = nz[i];
    }
  }
  return mask;
}

// Rasterization of filled polygons: the lanes at pixels (px, py) whose polygon stipple bit is set.
inline vi stipple_mask(const std::uint32_t* rows, vi px, vi py) {
  vi m;
  for (int i = 0; i < kLanes; ++i) m[i] = (rows[py[i] & 31] >> (px[i] & 31)) & 1u ? -1 : 0;
  return m;
}

// 3. Fog (fog.hpp's fog_factor() and apply_fog()): RGB towards the fog colour by the factor of
// the interpolated fog varying.
inline vf fog_factor(const KernelFragment& f, vf z) {
  vf v;
  switch (f.fog) {
    case kFogLinear: v = (f.fog_a - z) * f.fog_b; break;
    case kFogExp: v = exp2(f.fog_a * z); break;
    default: {
      const vf t = z * f.fog_b;
      v = exp2((t * t) * f.fog_a);
      break;
    }
  }
  return clamp01(v);
}
inline void apply_fog(const KernelFragment& f, vf varying, vf* c) {
  const vf factor = f.fog_per_vertex ? varying : fog_factor(f, varying);
  const vf g = 1.0f - factor;
  for (int k = 0; k < 3; ++k) c[k] = c[k] * factor + f.fog_color[k] * g;
}

// 5. The alpha test at the framebuffer's precision: the lanes that pass.
inline vi alpha_test(const KernelFragment& f, vf alpha) {
  return compare_i(f.alpha_func, unorm8(alpha), splat_i(f.alpha_reference));
}

// 6. The stencil values of the lanes in `mask` of the block whose first pixel is at `sp` (rows
// `stride` bytes apart); the other lanes are 0 and their memory is not touched.
template <int BW> inline vi load_stencil(const std::uint8_t* sp, std::ptrdiff_t stride, vi mask) {
  vi v = splat_i(0);
  for (int i = 0; i < kLanes; ++i)
    if (mask[i]) v[i] = sp[std::ptrdiff_t(i / BW) * stride + i % BW];
  return v;
}
template <int BW> inline void store_stencil(std::uint8_t* sp, std::ptrdiff_t stride, vi mask, vi values) {
  for (int i = 0; i < kLanes; ++i)
    if (mask[i]) sp[std::ptrdiff_t(i / BW) * stride + i % BW] = std::uint8_t(values[i]);
}
inline vi stencil_pass(const KernelFragment& f, vi stored) {
  const vi m = splat_i(f.stencil_value_mask);
  return compare_i(f.stencil_func, splat_i(f.stencil_reference) & m, stored & m);
}
// The stored values after `op` (a KernelStencilOp), under the write mask.
inline vi stencil_update(const KernelFragment& f, std::int32_t op, vi stored) {
  vi v;
  switch (op) {
    case kStencilKeep: return stored;
    case kStencilZero: v = splat_i(0); break;
    case kStencilReplace: v = splat_i(f.stencil_reference); break;
    case kStencilIncrement: v = select_i(stored < 255, stored + 1, splat_i(255)); break;
    case kStencilDecrement: v = select_i(stored > 0, stored - 1, splat_i(0)); break;
    case kStencilIncrementWrap: v = (stored + 1) & 0xff; break;
    case kStencilDecrementWrap: v = (stored - 1) & 0xff; break;
    default: v = ~stored & 0xff; break;  // kStencilInvert
  }
  const vi w = splat_i(f.stencil_write_mask);
  return (v & w) | (stored & ~w);
}

// 8. Blending (blend.hpp): factor `factor` for channel k of the clamped source s and the
// destination d, then the equation, clamped.
inline vf blend_factor(std::int32_t factor, int k, const vf* s, const vf* d, const float* constant) {
  switch (factor) {
    case kBlendZero: return splat(0.0f);
    case kBlendOne: return splat(1.0f);
    case kBlendSrcColor: return s[k];
    case kBlendOneMinusSrcColor: return 1.0f - s[k];
    case kBlendDstColor: return d[k];
    case kBlendOneMinusDstColor: return 1.0f - d[k];
    case kBlendSrcAlpha: return s[3];
    case kBlendOneMinusSrcAlpha: return 1.0f - s[3];
    case kBlendDstAlpha: return d[3];
    case kBlendOneMinusDstAlpha: return 1.0f - d[3];
    case kBlendSrcAlphaSaturate: {
      if (k == 3) return splat(1.0f);
      const vf inv = 1.0f - d[3];
      return select(s[3] < inv, s[3], inv);
    }
    case kBlendConstantColor: return splat(constant[k]);
    case kBlendOneMinusConstantColor: return splat(1.0f - constant[k]);
    case kBlendConstantAlpha: return splat(constant[3]);
    default: return splat(1.0f - constant[3]);  // kBlendOneMinusConstantAlpha
  }
}
inline vf blend_channel(std::int32_t equation, vf cs, vf cd, vf sf, vf df) {
  vf v;
  switch (equation) {
    case kBlendAdd: v = cs * sf + cd * df; break;
    case kBlendSubtract: v = cs * sf - cd * df; break;
    case kBlendReverseSubtract: v = cd * df - cs * sf; break;
    case kBlendMin: v = select(cs < cd, cs, cd); break;
    default: v = select(cs > cd, cs, cd); break;  // kBlendMax
  }
  return clamp01(v);
}
// The colour `c` (four channels) blended with the packed destination pixels: RGBA8.
inline vi blend(const KernelFragment& f, const vf* c, vi dst) {
  vf s[4], d[4];
  for (int k = 0; k < 4; ++k) {
    s[k] = clamp01(c[k]);
    d[k] = to_float((dst >> (8 * k)) & 0xff) / 255.0f;
  }
  if (f.blend_over) {  // blend_factor's and blend_channel's arithmetic for these factors, without their switches
    const vf sa = s[3], one_minus_sa = 1.0f - s[3];
    return pack_rgba8(clamp01(s[0] * sa + d[0] * one_minus_sa), clamp01(s[1] * sa + d[1] * one_minus_sa),
                      clamp01(s[2] * sa + d[2] * one_minus_sa), clamp01(s[3] * sa + d[3] * one_minus_sa));
  }
  vf out[4];
  for (int k = 0; k < 4; ++k) {
    const bool alpha = k == 3;
    const vf sf = blend_factor(alpha ? f.blend_src_alpha : f.blend_src_rgb, k, s, d, f.blend_color);
    const vf df = blend_factor(alpha ? f.blend_dst_alpha : f.blend_dst_rgb, k, s, d, f.blend_color);
    out[k] = blend_channel(alpha ? f.blend_equation_alpha : f.blend_equation_rgb, s[k], d[k], sf, df);
  }
  return pack_rgba8(out[0], out[1], out[2], out[3]);
}

// 10. The logic op (GL's op - GL_CLEAR) on packed pixels.
inline vi logic_op(std::int32_t op, vi s, vi d) {
  switch (op) {
    case 0: return splat_i(0);
    case 1: return s & d;
    case 2: return s & ~d;
    case 3: return s;
    case 4: return ~s & d;
    case 5: return d;
    case 6: return s ^ d;
    case 7: return s | d;
    case 8: return ~(s | d);
    case 9: return ~(s ^ d);
    case 10: return ~d;
    case 11: return s | ~d;
    case 12: return ~s;
    case 13: return ~s | d;
    case 14: return ~(s & d);
    default: return splat_i(-1);
  }
}

// The packed pixels of the lanes in `mask` of the block whose first pixel is at `dst` (rows
// `stride` pixels apart): every lane of a block inside the framebuffer, else those in mask.
template <int BW> inline vi load_pixels(const std::int32_t* dst, std::ptrdiff_t stride, int rows, bool full, vi mask) {
  if (full) return load_rows_i<BW>(dst, stride, rows);
  vi v = splat_i(0);
  for (int i = 0; i < kLanes; ++i)
    if (mask[i]) {
      std::int32_t p;
      std::memcpy(&p, dst + std::ptrdiff_t(i / BW) * stride + i % BW, 4);
      v[i] = p;
    }
  return v;
}

// 11. The colour write: packed RGBA8 `rgba` into the lanes in `mask` of the block whose first
// pixel is at `dst` (rows `stride` pixels apart), the bytes `color_mask` names.
template <int BW>
__attribute__((always_inline)) inline void write_color(std::int32_t* dst, std::ptrdiff_t stride, int rows, bool full,
                                                       vi mask, vi rgba, std::uint32_t color_mask) {
  if (full) {
    const vi old = load_rows_i<BW>(dst, stride, rows);
    const vi merged = (rgba & splat_i(std::int32_t(color_mask))) | (old & splat_i(std::int32_t(~color_mask)));
    store_rows_i<BW>(dst, stride, rows, select_i(mask, merged, old));
    return;
  }
  const vi col = block_col<BW>(), row = block_row<BW>();
  for (int i = 0; i < kLanes; ++i) {
    if (!mask[i]) continue;
    std::int32_t* p = dst + std::ptrdiff_t(row[i]) * stride + col[i];
    std::int32_t old;
    std::memcpy(&old, p, 4);
    const std::int32_t merged = (rgba[i] & std::int32_t(color_mask)) | (old & ~std::int32_t(color_mask));
    std::memcpy(p, &merged, 4);
  }
}

}  // namespace fragment_ops
