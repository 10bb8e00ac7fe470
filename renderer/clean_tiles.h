#pragma once
// Which tiles of an image the last pass left all background, so that the next pass need not
// clear them again: a full-window frame is mostly background, and rewriting all its buffers
// every frame took about a tenth of a 1920x1080 frame's profile. The record holds for one tile
// grid; whatever writes the image without keeping it must forget it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer/tile_pool.h"

namespace tc {

class CleanTiles {
 public:
  // Keeps the record if it was made for this grid, else starts one that knows no tile.
  void begin(int width, int height, int tileSize) {
    if (holdsFor(width, height, tileSize)) return;
    width_ = width, height_ = height, tileSize_ = tileSize;
    tilesY_ = (height + tileSize - 1) / tileSize;
    clean_.assign(static_cast<std::size_t>((width + tileSize - 1) / tileSize) * static_cast<std::size_t>(tilesY_), 0);
  }
  void forget() {
    width_ = height_ = tileSize_ = 0;
    clean_.clear();
  }
  int tileSize() const { return tileSize_; }  // 0 while it knows no tile
  bool holdsFor(int width, int height, int tileSize) const { return tileSize_ > 0 && width == width_ && height == height_ && tileSize == tileSize_; }
  // Tiles of the grid given to begin; each tile's flag is its own byte, so threads set theirs freely.
  bool clean(const Tile& t) const { return clean_[index(t)] != 0; }
  void set(const Tile& t, bool clean) { clean_[index(t)] = clean ? 1 : 0; }

 private:
  std::size_t index(const Tile& t) const {
    return static_cast<std::size_t>(t.x0 / tileSize_) * static_cast<std::size_t>(tilesY_) + static_cast<std::size_t>(t.y0 / tileSize_);
  }
  int width_ = 0, height_ = 0, tileSize_ = 0, tilesY_ = 0;
  std::vector<std::uint8_t> clean_;
};

}  // namespace tc
