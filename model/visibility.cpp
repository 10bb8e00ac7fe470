#include "visibility.h"

#include <algorithm>

namespace tc {

int Visibility::hideSubtree(const VesselTree& tree, int vesselIndex) {
  int changed = 0;
  for (int v : tree.subtree(vesselIndex)) {
    changed += visible_[static_cast<std::size_t>(v)];
    visible_[static_cast<std::size_t>(v)] = 0;
  }
  return changed;
}

int Visibility::isolateSubtree(const VesselTree& tree, int vesselIndex) {
  std::vector<std::uint8_t> next(visible_.size(), 0);
  for (int v : tree.subtree(vesselIndex)) next[static_cast<std::size_t>(v)] = 1;
  int changed = 0;
  for (std::size_t i = 0; i < next.size(); ++i) changed += next[i] != visible_[i];
  visible_ = std::move(next);
  return changed;
}

int Visibility::showAll() {
  const int changed = static_cast<int>(std::count(visible_.begin(), visible_.end(), 0));
  std::fill(visible_.begin(), visible_.end(), 1);
  return changed;
}

int Visibility::visibleCount() const { return static_cast<int>(std::count(visible_.begin(), visible_.end(), 1)); }

}  // namespace tc
