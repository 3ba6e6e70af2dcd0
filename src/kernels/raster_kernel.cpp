// raster_triangle: coverage, depth test and colour of one triangle inside one tile, a vector
// of pixels of a row at a time (compiled once per instruction set). Bit-identical to the
// scalar tiled path (raster/raster.cpp): the same reduced edge equations, the same plane and
// colour arithmetic in the same order; the tests compare them.
// Numbers: reduced edge values in int32 (an edge that crosses the tile stays below 2^30 in it,
// see clip.hpp's guard band); planes in float relative to the triangle's (x0, y0).
#include "kernels/kernels.hpp"
#include "kernels/simd.hpp"
#include "setup/setup.hpp"

namespace shade::detail::SHADE_ISA {

namespace {

inline vi depth_compare(std::int32_t func, vf z, vf stored) {
  switch (func) {
    case 0: return splat_i(0);                 // Never
    case 1: return z < stored;                 // Less
    case 2: return z == stored;                // Equal
    case 3: return z <= stored;                // LessEqual
    case 4: return z > stored;                 // Greater
    case 5: return z != stored;                // NotEqual
    case 6: return z >= stored;                // GreaterEqual
    default: return splat_i(-1);               // Always
  }
}

inline vi unorm8(vf c) {
  c = clamp01(c);
  return to_int_trunc(c * 255.0f + 0.5f);
}

}  // namespace

void raster_triangle(const TriangleSetup& t, const KernelRasterState& rs, const KernelTile& tile,
                     const KernelTarget& target, std::int32_t winner_id) {
  const std::int32_t rx0 = t.x0 > tile.x ? t.x0 : tile.x;
  const std::int32_t ry0 = t.y0 > tile.y ? t.y0 : tile.y;
  const std::int32_t rx1 = t.x1 < tile.x + tile.width ? t.x1 : tile.x + tile.width;
  const std::int32_t ry1 = t.y1 < tile.y + tile.height ? t.y1 : tile.y + tile.height;
  if (rx0 >= rx1 || ry0 >= ry1) return;

  // Chunks start at multiples of kLanes inside the tile, so a vector never reaches into the
  // neighbouring tile (another thread's pixels).
  const std::int32_t xs = tile.x + ((rx0 - tile.x) / kLanes) * kLanes;
  // Edges that cross the rectangle are stepped in int32; edges it lies inside are dropped.
  std::int32_t row_e[3], step_a[3], step_b[3];
  int active = 0;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t a = t.a[k], b = t.b[k];
    const std::int64_t e0 = t.c[k] + a * rx0 + b * ry0;
    const std::int64_t w = rx1 - 1 - rx0, h = ry1 - 1 - ry0;
    const std::int64_t emax = e0 + (a > 0 ? a * w : 0) + (b > 0 ? b * h : 0);
    const std::int64_t emin = e0 + (a < 0 ? a * w : 0) + (b < 0 ? b * h : 0);
    if (emax <= 0) return;
    if (emin > 0) continue;
    row_e[active] = std::int32_t(e0 + a * (xs - rx0));
    step_a[active] = std::int32_t(a);
    step_b[active] = std::int32_t(b);
    ++active;
  }
  const vi lanes_i = lane_index_i();
  const vf lanes_f = lane_index();
  vi lane_step[3];
  for (int k = 0; k < active; ++k) lane_step[k] = lanes_i * step_a[k];

  // Colour constants.
  vi flat = splat_i(0);
  if (rs.mode == kRasterFlat) {
    const float* f = &t.flat_color.x;
    std::int32_t packed = 0;
    for (int c = 0; c < 4; ++c) {
      float v = f[c];
      v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
      packed |= std::int32_t(static_cast<std::uint32_t>(v * 255.0f + 0.5f) << (8 * c));
    }
    flat = splat_i(packed);
  }
  const vi keep_mask = splat_i(std::int32_t(~rs.color_mask));
  const vi write_mask = splat_i(std::int32_t(rs.color_mask));
  const float* at = t.attributes;

  for (std::int32_t y = ry0; y < ry1; ++y) {
    vi e[3];
    for (int k = 0; k < active; ++k) e[k] = row_e[k] + lane_step[k];
    const float fy = float(y - t.y0);
    float* depth_row = target.depth + std::ptrdiff_t(target.width) * y;
    std::uint8_t* color_row = target.color + target.color_stride * y;
    std::int32_t* win_row = tile.winners + (y - tile.y) * 64;
    for (std::int32_t x = xs; x < rx1; x += kLanes) {
      const vi px = lanes_i + x;
      vi mask = (px >= rx0) & (px < rx1);
      for (int k = 0; k < active; ++k) {
        mask &= e[k] > 0;
        e[k] += step_a[k] * kLanes;
      }
      if (!any(mask)) continue;
      const bool full = x + kLanes <= target.width;
      const vf fx = lanes_f + float(x - t.x0);
      // Depth (the scalar path's plane evaluation: c + dx * fx + dy * fy).
      if (rs.depth_test) {
        const vf z = t.z.c + t.z.dx * fx + t.z.dy * fy;
        const vf zc = select(z > rs.depth_min, select(z < rs.depth_max, z, splat(rs.depth_max)), splat(rs.depth_min));
        vf stored;
        if (full) {
          stored = load(depth_row + x);
        } else {
          for (int i = 0; i < kLanes; ++i) stored[i] = x + i < target.width ? depth_row[x + i] : 0.0f;
        }
        mask &= depth_compare(rs.depth_func, zc, stored);
        if (!any(mask)) continue;
        if (rs.depth_write) {
          const vf nz = select(mask, zc, stored);
          if (full) {
            store(depth_row + x, nz);
          } else {
            for (int i = 0; i < kLanes; ++i)
              if (mask[i]) depth_row[x + i] = nz[i];
          }
        }
      }
      if (rs.mode == kRasterDepthOnly) continue;
      // Tile-relative lanes [x - tile.x, ...) are inside the tile's 64 columns (chunks start at
      // multiples of kLanes from tile.x and 64 is a multiple of kLanes).
      std::int32_t* win = win_row + (x - tile.x);
      if (rs.mode == kRasterDeferred) {
        store_i(win, select_i(mask, splat_i(winner_id), load_i(win)));
        continue;
      }
      vi rgba;
      if (rs.mode == kRasterFlat) {
        rgba = flat;
      } else {
        const vf r = 1.0f / (t.inv_w.c + t.inv_w.dx * fx + t.inv_w.dy * fy);
        const vf b1 = (t.bw1.c + t.bw1.dx * fx + t.bw1.dy * fy) * r;
        const vf b2 = (t.bw2.c + t.bw2.dx * fx + t.bw2.dy * fy) * r;
        rgba = splat_i(0);
        for (int c = 0; c < 4; ++c) {
          const vf v = at[3 * c] + b1 * at[3 * c + 1] + b2 * at[3 * c + 2];
          rgba |= unorm8(v) << (8 * c);
        }
      }
      store_i(win, select_i(mask, splat_i(0), load_i(win)));
      std::uint8_t* dst = color_row + 4 * std::ptrdiff_t(x);
      if (full) {
        vi old;
        std::memcpy(&old, dst, sizeof old);
        const vi merged = (rgba & write_mask) | (old & keep_mask);
        const vi out = select_i(mask, merged, old);
        std::memcpy(dst, &out, sizeof out);
      } else {
        for (int i = 0; i < kLanes; ++i) {
          if (!mask[i]) continue;
          std::int32_t old;
          std::memcpy(&old, dst + 4 * i, 4);
          const std::int32_t merged = (rgba[i] & std::int32_t(rs.color_mask)) | (old & ~std::int32_t(rs.color_mask));
          std::memcpy(dst + 4 * i, &merged, 4);
        }
      }
    }
    for (int k = 0; k < active; ++k) row_e[k] += step_b[k];
  }
}

}  // namespace shade::detail::SHADE_ISA
