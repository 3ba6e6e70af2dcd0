// Texturing and the colour sum on a vector of fragments (one per lane): the kernels' form of
// fragment/texturing.cpp, the same operations lane by lane in the same order, so the same bits:
// the level of detail from the quad's coordinates, the magnification / minification choice and
// the mipmap level(s) per lane, wrap, four texels gathered per level (a nearest filter weighs the
// first 1 and the others 0, which leaves its texel exact), the environment per base format, the
// secondary colour. Included by kernel sources inside their SHADE_ISA namespace, after simd.hpp.
#pragma once

namespace texture_ops {

// KernelTexture's enumerations (shade::TextureFilter, TextureWrap, TextureFormat, TextureFunction).
enum : std::int32_t { kNearest = 0, kLinear, kNearestMipmapNearest, kLinearMipmapNearest, kNearestMipmapLinear, kLinearMipmapLinear };
enum : std::int32_t { kRepeat = 0, kClamp, kClampToEdge };
enum : std::int32_t { kAlpha = 0, kLuminance, kLuminanceAlpha, kIntensity, kRgb, kRgba };
enum : std::int32_t { kModulate = 0, kReplace, kDecal, kBlend };

inline vf vfloor(vf a) { return floor_exact(a); }
inline vf vceil(vf a) { return ceil_exact(a); }
inline vf vabs(vf a) { return select(a < 0.0f, -a, a); }
// std::max's choice: b where a < b.
inline vf vmax(vf a, vf b) { return select(a < b, b, a); }
inline vf vmin(vf a, vf b) { return select(b < a, b, a); }
inline vi vmin_i(vi a, vi b) { return select_i(b < a, b, a); }
inline vf clamp(vf x, float lo, float hi) { return vmin(vmax(x, splat(lo)), splat(hi)); }  // std::clamp's order

// fragment/texturing.cpp's texture_lambda() from the projected coordinates at a quad's pixel and
// its right and upper neighbours.
inline vf lambda(const KernelTexture& t, vf s0, vf t0, vf sr, vf tr, vf su, vf tu) {
  const float w = float(t.width[0]), h = t.dimensions == 2 ? float(t.height[0]) : 0.0f;
  vf rho = vabs((sr - s0) * w);
  rho = vmax(rho, vabs((tr - t0) * h));
  rho = vmax(rho, vabs((su - s0) * w));
  rho = vmax(rho, vabs((tu - t0) * h));
  return lod_log2(rho);
}

// wrap_coordinate(): what the wrap mode hands the filter, for sides of n texels (per lane).
inline vf wrap_coordinate(std::int32_t mode, vf s, vf n) {
  vf r;
  if (mode == kRepeat) {
    r = s - vfloor(s);
  } else if (mode == kClamp) {
    r = vmin(vmax(s, splat(0.0f)), splat(1.0f));
  } else {
    const vf e = 0.5f / n;
    r = vmin(vmax(s, e), 1.0f - e);
  }
  return select(r == r, r, splat(0.0f));
}

// wrap_index() for indices the filters make, for wrap mode M: REPEAT and CLAMP_TO_EDGE within
// [0, n); CLAMP keeps -1 and n (the border), `inside` false there.
template <std::int32_t M> inline vi wrap_index(vi i, vi n, vi& inside) {
  inside = splat_i(-1);
  if constexpr (M == kRepeat) {
    // Within [-1, n] here: the fractional coordinate times n, minus one half at most.
    const vi m = select_i(i < 0, i + n, i);
    return select_i(m >= n, m - n, m);
  } else if constexpr (M == kClampToEdge) {
    return select_i(i < 0, splat_i(0), select_i(i >= n, n - 1, i));
  } else {
    const vi c = select_i(i < -1, splat_i(-1), select_i(i > n, n, i));
    inside = (c >= 0) & (c < n);
    return c;
  }
}

// One level's geometry per lane: its size and where its texels start in the array, read once
// for the level's four texels.
struct LevelLanes {
  vi width, height, origin, row;
};
// (Most vectors read one level in all lanes: neighbouring pixels have nearly the same level of
// detail.)
inline LevelLanes level_lanes(const KernelTexture& t, vi level) {
  const std::int32_t l0 = level[0];
  if (bits(level == l0) == (1u << kLanes) - 1u) return {splat_i(t.width[l0]), splat_i(t.height[l0]), splat_i(t.origin[l0]), splat_i(t.row[l0])};
  return {lookup16(t.width, level), lookup16(t.height, level), lookup16(t.origin, level), lookup16(t.row, level)};
}

// The texels `packed` as floats in [0, 1]; the border colour outside
// (`inside` false) where CLAMP may reach a border the image lacks.
inline void texel(const KernelTexture& t, vi packed, vi inside, bool may_border, vf out[4]) {
  for (int c = 0; c < 4; ++c) {
    const vf v = to_float((packed >> (8 * c)) & 0xff) * (1.0f / 255.0f);
    out[c] = may_border ? select(inside, v, splat(t.border_color[c])) : v;
  }
}

// filter_level(): nearest or linear (per lane) within one level (per lane), for a texture of
// `Dims` dimensions wrapped WS and WT. A texel's wrapped column and row are shared by the two
// texels on it.
template <int Dims, std::int32_t WS, std::int32_t WT>
__attribute__((always_inline)) inline void filter_level(const KernelTexture& t, vi level, vi linear, bool all_linear, vf s,
                                                        vf tc, vf out[4]) {
  constexpr bool two = Dims == 2;
  const LevelLanes lv = level_lanes(t, level);
  const vf wf = to_float(lv.width), hf = to_float(lv.height);
  const vf u = wrap_coordinate(WS, s, wf) * wf;
  const vf v = two ? wrap_coordinate(WT, tc, hf) * hf : splat(0.0f);
  // Nearest: floor(u), the last texel for u = n; linear: floor(u - 1/2) and its fraction.
  const vf fu = u - 0.5f, fv = v - 0.5f;
  const vf flu = vfloor(fu), flv = vfloor(fv);
  vi i0 = to_int_trunc(flu), j0 = two ? to_int_trunc(flv) : splat_i(0);
  vf a = fu - flu, b = two ? fv - flv : splat(0.0f);
  if (!all_linear) {  // (linear filters in every lane, the common case, need no nearest texel)
    const vi ni = vmin_i(to_int_trunc(vfloor(u)), lv.width - 1), nj = vmin_i(to_int_trunc(vfloor(v)), lv.height - 1);
    i0 = select_i(linear, i0, ni);
    if (two) j0 = select_i(linear, j0, nj);
    a = select(linear, a, splat(0.0f));
    if (two) b = select(linear, b, splat(0.0f));
  }
  // Only CLAMP without an image border can reach the border colour.
  const bool may_border = (WS == kClamp || (two && WT == kClamp)) && t.border == 0;
  vi in_s0, in_s1, in_t0 = splat_i(-1), in_t1 = splat_i(-1);
  const vi c0 = wrap_index<WS>(i0, lv.width, in_s0), c1 = wrap_index<WS>(i0 + 1, lv.width, in_s1);
  vi r0 = lv.origin, r1 = lv.origin;  // the rows' first texels
  if constexpr (two) {
    r0 += wrap_index<WT>(j0, lv.height, in_t0) * lv.row;
    r1 += wrap_index<WT>(j0 + 1, lv.height, in_t1) * lv.row;
  }
  // The four texels, as pairs of neighbours in a row where no lane's pair wraps.
  const std::int32_t* texels = reinterpret_cast<const std::int32_t*>(t.texels);
  vi p00, p10, p01, p11;
  const bool pairs = kPairLoads && bits(c1 == c0 + 1) == (1u << kLanes) - 1u;
  if (pairs) {
    gather_pairs_i(texels, r0 + c0, p00, p10);
    if constexpr (two) gather_pairs_i(texels, r1 + c0, p01, p11);
  } else {
    p00 = gather_i(texels, r0 + c0);
    p10 = gather_i(texels, r0 + c1);
    if constexpr (two) {
      p01 = gather_i(texels, r1 + c0);
      p11 = gather_i(texels, r1 + c1);
    }
  }
  vf t00[4], t10[4];
  texel(t, p00, in_s0 & in_t0, may_border, t00);
  texel(t, p10, in_s1 & in_t0, may_border, t10);
  if constexpr (!two) {
    for (int c = 0; c < 4; ++c) out[c] = (1.0f - a) * t00[c] + a * t10[c];
  } else {
    vf t01[4], t11[4];
    texel(t, p01, in_s0 & in_t1, may_border, t01);
    texel(t, p11, in_s1 & in_t1, may_border, t11);
    for (int c = 0; c < 4; ++c)
      out[c] = (1.0f - a) * (1.0f - b) * t00[c] + a * (1.0f - b) * t10[c] + (1.0f - a) * b * t01[c] + a * b * t11[c];
  }
}

// sample_texture(): the texel at (s, t) for level of detail `lam`, per lane, for a texture of
// `Dims` dimensions wrapped WS and WT (out of line: one copy per kind of texture).
template <int Dims, std::int32_t WS, std::int32_t WT>
__attribute__((noinline)) void sample_as(const KernelTexture& t, const vf& s, const vf& tc, const vf& lam, vf out[4]) {
  const vi mag = ~(lam > t.lod_switch);
  const float q = float(t.levels - 1);
  const std::int32_t f = t.min_filter;
  // Minification: the level(s) and filter of the min filter.
  vi d1 = splat_i(0), d2 = splat_i(0);
  vf weight = splat(0.0f);
  vi min_linear = splat_i(f == kLinear || f == kLinearMipmapNearest || f == kLinearMipmapLinear ? -1 : 0);
  if (f == kNearestMipmapNearest || f == kLinearMipmapNearest) {
    const vf d = vceil(vmin(lam, splat(q + 1.0f)) + 0.5f) - 1.0f;
    d1 = select_i(lam <= 0.5f, splat_i(0), vmin_i(to_int_trunc(d), splat_i(t.levels - 1)));
  } else if (f == kNearestMipmapLinear || f == kLinearMipmapLinear) {
    const vf fl = vfloor(lam);
    d1 = to_int_trunc(vmin(fl, splat(q)));
    d2 = vmin_i(d1 + 1, splat_i(t.levels - 1));
    weight = lam - fl;
  }
  // Magnification lanes: level 0 with the mag filter.
  const vi linear = select_i(mag, splat_i(t.mag_filter == kLinear ? -1 : 0), min_linear);
  d1 = select_i(mag, splat_i(0), d1);
  d2 = select_i(mag, splat_i(0), d2);
  const bool all_linear = t.mag_filter == kLinear && (f == kLinear || f == kLinearMipmapNearest || f == kLinearMipmapLinear);
  filter_level<Dims, WS, WT>(t, d1, linear, all_linear, s, tc, out);
  const vi two_levels = d2 != d1;
  if (!any(two_levels)) return;
  vf second[4];
  filter_level<Dims, WS, WT>(t, d2, linear, all_linear, s, tc, second);
  for (int c = 0; c < 4; ++c) out[c] = select(two_levels, (1.0f - weight) * out[c] + weight * second[c], out[c]);
}

template <int Dims, std::int32_t WS>
inline void sample_wrap_t(const KernelTexture& t, const vf& s, const vf& tc, const vf& lam, vf out[4]) {
  if (Dims == 1 || t.wrap_t == kRepeat) return sample_as<Dims, WS, kRepeat>(t, s, tc, lam, out);
  if (t.wrap_t == kClamp) return sample_as<Dims, WS, kClamp>(t, s, tc, lam, out);
  return sample_as<Dims, WS, kClampToEdge>(t, s, tc, lam, out);
}
template <int Dims> inline void sample_wrap(const KernelTexture& t, const vf& s, const vf& tc, const vf& lam, vf out[4]) {
  if (t.wrap_s == kRepeat) return sample_wrap_t<Dims, kRepeat>(t, s, tc, lam, out);
  if (t.wrap_s == kClamp) return sample_wrap_t<Dims, kClamp>(t, s, tc, lam, out);
  return sample_wrap_t<Dims, kClampToEdge>(t, s, tc, lam, out);
}
inline void sample(const KernelTexture& t, vf s, vf tc, vf lam, vf out[4]) {
  if (t.dimensions == 2) return sample_wrap<2>(t, s, tc, lam, out);
  return sample_wrap<1>(t, s, tc, lam, out);
}

// texture_function(): the environment with the fragment's colour c (rgba) and the texel.
inline void environment(const KernelTexture& t, vf c[4], const vf tex[4]) {
  const vf cc[3] = {splat(t.env_color[0]), splat(t.env_color[1]), splat(t.env_color[2])};
  const vf af = c[3], ac = splat(t.env_color[3]);
  const vf lt = tex[0], at = tex[3];
  auto rgb = [&](auto f) {
    for (int k = 0; k < 3; ++k) c[k] = f(k);
  };
  switch (t.format) {
    case kAlpha:
      if (t.function == kReplace) c[3] = at;
      else if (t.function == kDecal) rgb([&](int k) { return c[k] * (1.0f - at); });
      else c[3] = af * at;  // Modulate, Blend
      return;
    case kLuminance:
    case kLuminanceAlpha: {
      const bool la = t.format == kLuminanceAlpha;
      switch (t.function) {
        case kReplace: rgb([&](int) { return lt; }); if (la) c[3] = at; return;
        case kModulate: rgb([&](int k) { return c[k] * lt; }); if (la) c[3] = af * at; return;
        case kDecal:
          if (la) rgb([&](int k) { return c[k] * (1.0f - at) + lt * at; });
          else rgb([&](int) { return lt; });
          return;
        default: rgb([&](int k) { return c[k] * (1.0f - lt) + cc[k] * lt; }); if (la) c[3] = af * at; return;  // Blend
      }
    }
    case kIntensity: {
      const vf it = tex[0];
      switch (t.function) {
        case kReplace: rgb([&](int) { return it; }); c[3] = it; return;
        case kModulate: rgb([&](int k) { return c[k] * it; }); c[3] = af * it; return;
        case kDecal: rgb([&](int k) { return c[k] * (1.0f - it) + it * it; }); return;
        default: rgb([&](int k) { return c[k] * (1.0f - it) + cc[k] * it; }); c[3] = af * (1.0f - it) + ac * it; return;
      }
    }
    case kRgb:
      switch (t.function) {
        case kReplace:
        case kDecal: rgb([&](int k) { return tex[k]; }); return;
        case kModulate: rgb([&](int k) { return c[k] * tex[k]; }); return;
        default: rgb([&](int k) { return c[k] * (1.0f - tex[k]) + cc[k] * tex[k]; }); return;
      }
    default:  // kRgba
      switch (t.function) {
        case kReplace: rgb([&](int k) { return tex[k]; }); c[3] = at; return;
        case kModulate: rgb([&](int k) { return c[k] * tex[k]; }); c[3] = af * at; return;
        case kDecal: rgb([&](int k) { return c[k] * (1.0f - at) + tex[k] * at; }); return;
        default: rgb([&](int k) { return c[k] * (1.0f - tex[k]) + cc[k] * tex[k]; }); c[3] = af * at; return;
      }
  }
}

// Steps 1 and 2 on the lanes: the texel at (s / q, t / q) with the environment, then the
// secondary colour added and everything clamped (color_sum()).
// ps = s / q and pt = t / q.
inline void textured_projected(const KernelTexture& t, vf c[4], const vf sec[3], vf ps, vf pt, vf lam) {
  vf tex[4];
  sample(t, ps, pt, lam, tex);
  environment(t, c, tex);
  for (int k = 0; k < 3; ++k) c[k] = clamp(c[k] + sec[k], 0.0f, 1.0f);
  c[3] = clamp(c[3], 0.0f, 1.0f);
}
inline void textured_color(const KernelTexture& t, vf c[4], const vf sec[3], vf s, vf tc, vf q, vf lam) {
  const vf inv_q = 1.0f / q;
  textured_projected(t, c, sec, s * inv_q, tc * inv_q, lam);
}

}  // namespace texture_ops
