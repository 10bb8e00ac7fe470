#pragma once
// What every fuzz target asserts beyond "no crash": a file is either refused with an InputError
// (one line that names it) or yields a model that keeps its invariants. A violation aborts, so
// libFuzzer and the ctest replay both report it.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "model/input_error.h"
#include "model/load_limits.h"
#include "model/vessel_tree.h"
#include "model/volume.h"

namespace tc::fuzz {

// Readers must refuse claims above this (libFuzzer's default RSS limit is 2 GB).
inline LoadLimits fuzzLimits() {
  LoadLimits limits;
  limits.maxBytes = std::uint64_t{256} << 20;
  return limits;
}

[[noreturn]] inline void violated(const char* what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
  std::abort();
}

inline void expect(bool ok, const char* what) {
  if (!ok) violated(what);
}

inline void checkTree(const VesselTree& tree) {
  for (const TubePoint& p : tree.points()) {
    expect(std::isfinite(p.positionMm.x) && std::isfinite(p.positionMm.y) && std::isfinite(p.positionMm.z), "finite position");
    expect(std::isfinite(p.radiusMm) && p.radiusMm > 0, "finite radius > 0");
  }
  std::size_t reached = 0;
  for (const int root : tree.roots()) reached += tree.subtree(root).size();
  expect(reached == tree.vesselCount(), "every vessel below exactly one root");
  for (std::size_t i = 0; i < tree.vesselCount(); ++i) {
    const int parent = tree.parentIndex(static_cast<int>(i));
    expect(parent >= -1 && parent < static_cast<int>(tree.vesselCount()), "parent index in range");
    expect(tree.pointsOf(static_cast<int>(i)).size() > 0, "vessel has points");
  }
  (void)tree.bounds();
  (void)tree.describe();
}

inline void checkVolume(const Volume& v) {
  expect(v.dims[0] >= 1 && v.dims[1] >= 1 && v.dims[2] >= 1, "dims >= 1");
  // Touch both ends of the voxel buffer so that a short allocation shows under ASan.
  const auto voxels = v.stored();
  volatile std::uint16_t ends = static_cast<std::uint16_t>(voxels.front() + voxels.back());
  (void)ends;
  for (int a = 0; a < 3; ++a) expect(std::isfinite(v.spacingMm[a]) && v.spacingMm[a] > 0, "spacing > 0");
  expect(std::isfinite(v.valueMin()) && std::isfinite(v.valueMax()), "finite value range");
}

}  // namespace tc::fuzz
