#pragma once
// Which vessels are drawn: one flag per vessel (by index), changed a whole subtree at a time
// through the tree's parent links, as the paper's one-click hiding of a feeding subtree.
#include <cstdint>
#include <span>
#include <vector>

#include "vessel_tree.h"

namespace tc {

class Visibility {
 public:
  Visibility() = default;
  explicit Visibility(const VesselTree& tree) : visible_(tree.vesselCount(), 1) {}

  // Each returns the number of vessels whose flag changed.
  int hideSubtree(const VesselTree& tree, int vesselIndex);
  int isolateSubtree(const VesselTree& tree, int vesselIndex);  // only that subtree stays visible
  int showAll();
  void setOne(int vesselIndex, bool visible) { visible_[static_cast<std::size_t>(vesselIndex)] = visible ? 1 : 0; }

  bool visible(int vesselIndex) const { return visible_[static_cast<std::size_t>(vesselIndex)] != 0; }
  std::span<const std::uint8_t> mask() const { return visible_; }
  int visibleCount() const;
  bool operator==(const Visibility&) const = default;

 private:
  std::vector<std::uint8_t> visible_;
};

}  // namespace tc
