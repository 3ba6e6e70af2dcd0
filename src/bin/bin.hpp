// Binning: the frame is cut into square tiles; each tile keeps, in submission order, the
// primitives that may cover it. A tile is rasterized by one worker at a time, so every pixel
// has one writer and the image does not depend on the thread count.
// Small unclipped triangles are binned by their bounds only and set up in their tile (16 bytes
// a triangle in memory instead of a whole TriangleSetup); clipped triangles, large triangles,
// lines and points are set up at draw time and binned as setups.
#pragma once

#include "setup/setup.hpp"

#include <cstdint>
#include <vector>

namespace shade::detail {

constexpr int kTileSize = 64;

struct BinEntry {
  static constexpr std::uint32_t kPrebuilt = 0xffffffffu;
  const void* item;        // a SetupHeader (triangle == kPrebuilt) or the triangle's DrawState
  std::uint32_t triangle;  // the triangle's index in its draw, or kPrebuilt
  std::uint32_t unused = 0;

  bool prebuilt() const { return triangle == kPrebuilt; }
  const SetupHeader& setup() const { return *static_cast<const SetupHeader*>(item); }
  const DrawState& state() const { return *static_cast<const DrawState*>(item); }
};

class TileBins {
public:
  void resize(int width, int height);  // keeps capacity; drops contents
  void clear();
  // A primitive set up at draw time.
  void add(const SetupHeader* p);
  // A triangle to set up in each tile its pixel bounds [x0, x1) x [y0, y1) touch.
  void add(const DrawState* st, std::uint32_t triangle, const TriangleBounds& b);
  // Appends the entries `other` (same grid) holds for one tile.
  void append(int tile, const TileBins& other);
  int tile_count() const { return cols_ * rows_; }
  Rect tile_rect(int index) const;
  const std::vector<BinEntry>& bin(int index) const { return bins_[std::size_t(index)]; }
  bool empty() const { return entries_ == 0; }

private:
  int width_ = 0, height_ = 0, cols_ = 0, rows_ = 0;
  std::size_t entries_ = 0;
  std::vector<std::vector<BinEntry>> bins_;
};

}  // namespace shade::detail
