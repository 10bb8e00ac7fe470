// The extraction's accuracy targets on real vessel geometry: the BraVa arterial tree (real radii,
// traced from a brain MRA) drawn as a synthetic angiogram, as `phantom --from-tree` makes it,
// extracted from the image alone with the cerebral MRA mask, and scored against the tree itself
// for vessels of at least a voxel.
#include <gtest/gtest.h>

#include "model/extraction/extract.h"
#include "model/io/tree_io.h"
#include "model/phantom.h"
#include "extraction_targets.h"
#include "test_paths.h"

namespace tc {
namespace {

TEST(ExtractBraVa, MeetsTheOverlapDistanceRadiusAndBranchPointTargets) {
  const Scene s = makeAngiogramAround(readTree(test::dataPath("brava-cerebral-arteries-swc/BG0003_ColorCoded.CNG.swc")), 0.5, 20011, false);
  ExtractSettings settings;
  settings.method = ExtractMethod::MraMask;
  const double voxel = s.volume.spacingMm.x;
  const TreeEvaluation e = evaluateTree(extractTree(s.volume, settings).tree, s.tree, voxel, 0.25 * voxel);
  RecordProperty("evaluation", e.toString());
  test::expectExtractionTargets(e, voxel);
}

}  // namespace
}  // namespace tc
