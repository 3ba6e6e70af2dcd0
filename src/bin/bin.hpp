// Binning: the frame is cut into square tiles; each tile keeps, in submission order, the
// triangles that may cover it. A tile is rasterized by one worker at a time, so every pixel
// has one writer and the image does not depend on the thread count.
#pragma once

#include "setup/setup.hpp"

#include <vector>

namespace shade::detail {

constexpr int kTileSize = 64;

class TileBins {
public:
  void resize(int width, int height);  // keeps capacity; drops contents
  void clear();
  void add(const SetupHeader* p);
  // Appends the entries `other` (same grid) holds for one tile.
  void append(int tile, const TileBins& other);
  int tile_count() const { return cols_ * rows_; }
  Rect tile_rect(int index) const;
  const std::vector<const SetupHeader*>& bin(int index) const { return bins_[std::size_t(index)]; }
  bool empty() const { return entries_ == 0; }

private:
  int width_ = 0, height_ = 0, cols_ = 0, rows_ = 0;
  std::size_t entries_ = 0;
  std::vector<std::vector<const SetupHeader*>> bins_;
};

}  // namespace shade::detail
