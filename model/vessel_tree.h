#pragma once
// A flat vessel tree: vessels in one list, their points in one array, children derived.
//
// A vessel is a polyline of points (world position in mm, radius in mm). A child vessel's first
// point is a copy of the parent point it attaches to (parentPoint), so that every vessel is a
// closed tube on its own and the renderer needs no special joints.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tc {

struct TubePoint {
  glm::dvec3 positionMm{0.0};
  double radiusMm = 0.0;
};

struct Vessel {
  static constexpr int kNoParent = -1;
  int id = 0;
  int parentId = kNoParent;
  int parentPoint = -1;       // index of the attachment point in the parent vessel; -1 unknown
  std::uint32_t firstPoint = 0;  // into VesselTree::points()
  std::uint32_t pointCount = 0;
};

struct Bounds {
  glm::dvec3 lo{0.0}, hi{0.0};
  bool empty = true;
  void add(const glm::dvec3& p, double pad = 0.0);
  glm::dvec3 centre() const { return 0.5 * (lo + hi); }
  glm::dvec3 size() const { return hi - lo; }
};

class VesselTree {
 public:
  VesselTree() = default;

  std::span<const Vessel> vessels() const { return vessels_; }
  std::span<const TubePoint> points() const { return points_; }
  std::span<const TubePoint> pointsOf(int vesselIndex) const {
    const Vessel& v = vessels_[static_cast<std::size_t>(vesselIndex)];
    return {points_.data() + v.firstPoint, v.pointCount};
  }
  std::size_t vesselCount() const { return vessels_.size(); }
  std::size_t pointCount() const { return points_.size(); }
  bool empty() const { return vessels_.empty(); }

  // Derived topology, by vessel index (not id).
  int indexOfId(int id) const;  // -1 if absent
  int parentIndex(int vesselIndex) const { return parentIndex_[static_cast<std::size_t>(vesselIndex)]; }
  std::span<const int> children(int vesselIndex) const;
  std::span<const int> roots() const { return roots_; }
  std::vector<int> subtree(int vesselIndex) const;  // the vessel and all its descendants, preorder
  int depth(int vesselIndex) const;                 // 0 for a root
  int treeDepth() const;                            // generations: 1 for roots only, 0 if empty

  Bounds bounds(bool includeRadius = true) const;
  double radiusMin() const;
  double radiusMax() const;

  // Load-time warnings (e.g. a missing parent turned the vessel into a root).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // A copy with every vessel resampled along its polyline at `spacingMm` (radius interpolated
  // linearly); each vessel keeps its first and last points. Attachment indices are remapped to
  // the nearest resampled point.
  VesselTree resampled(double spacingMm) const;

  // A copy with every point transformed (radius scaled by `radiusScale`).
  template <typename F>
  VesselTree transformed(F&& worldFromPoint, double radiusScale = 1.0) const {
    VesselTree out = *this;
    for (TubePoint& p : out.points_) {
      p.positionMm = worldFromPoint(p.positionMm);
      p.radiusMm *= radiusScale;
    }
    out.revision_ = nextRevision();
    return out;
  }

  std::string describe() const;

  // Changes whenever the content does (each build or transform gets a new one); copies share
  // it. Caches key on it rather than on addresses, which a new tree may reuse.
  std::uint64_t revision() const { return revision_; }

 private:
  static std::uint64_t nextRevision();
  friend class VesselTreeBuilder;
  std::vector<Vessel> vessels_;
  std::vector<TubePoint> points_;
  std::vector<int> parentIndex_;
  std::vector<int> childOffsets_;  // CSR: children of i are childList_[childOffsets_[i] .. [i+1])
  std::vector<int> childList_;
  std::vector<int> roots_;
  std::vector<std::string> warnings_;
  std::uint64_t revision_ = 0;  // 0: the empty tree
};

// Collects vessels, then validates and derives the topology in build().
// build() throws InputError for: duplicate ids, a vessel that is its own parent, parent cycles,
// an empty vessel, a radius <= 0, NaN or Inf in a position or radius, an attachment index out
// of range. A parent id that does not exist makes the vessel a root, with a warning.
class VesselTreeBuilder {
 public:
  void addVessel(int id, int parentId, int parentPoint, std::span<const TubePoint> points);
  std::size_t vesselCount() const { return tree_.vessels_.size(); }
  void addWarning(std::string warning) { tree_.warnings_.push_back(std::move(warning)); }
  VesselTree build() &&;

 private:
  VesselTree tree_;
};

}  // namespace tc
