#pragma once
// The extraction's accuracy targets (docs/extraction.md), for vessels of at least a voxel:
// overlap >= 90 %, mean centreline distance <= 0.5 voxel, radius error <= 20 %, branch points
// found >= 90 %.
#include <gtest/gtest.h>

#include "model/extraction/tree_evaluation.h"

namespace tc::test {

inline void expectExtractionTargets(const TreeEvaluation& e, double voxelMm) {
  EXPECT_GE(e.overlap, 0.9) << e.toString();
  EXPECT_LE(e.meanDistanceMm, 0.5 * voxelMm) << e.toString();
  EXPECT_LE(e.meanRadiusError, 0.2) << e.toString();
  EXPECT_GE(e.branchPointsFound, 0.9 * e.truthBranchPoints) << e.toString();
}

}  // namespace tc::test
