// Branch points fitted to the image: a Y of vessels a voxel or two wide, drawn with blurred
// walls, and a tree whose branch point the skeleton left a couple of voxels downstream.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "model/extraction/junction_fit.h"
#include "render_fixtures.h"

namespace tc {
namespace {

constexpr double kRadius = 0.6, kVoxel = 0.5, kSigma = 0.3;
const glm::dvec3 kJunction{12, 10, 10}, kUpstream{2, 10, 10};
const glm::dvec3 kAlong = kJunction + 8.0 * glm::dvec3(std::cos(M_PI / 6), std::sin(M_PI / 6), 0);
const glm::dvec3 kBranchEnd = kJunction + 8.0 * glm::dvec3(std::cos(M_PI / 6), -std::sin(M_PI / 6), 0);

// Blood 1100, tissue 100, the walls' partial volume a Gaussian of sigma 0.3 mm; optionally a
// bright ball beside the junction (an aneurysm).
double yValue(glm::dvec3 p, double blobRadius) {
  double d = std::min({test::distanceToSegment(p, kUpstream, kJunction), test::distanceToSegment(p, kJunction, kAlong), test::distanceToSegment(p, kJunction, kBranchEnd)}) - kRadius;
  if (blobRadius > 0) d = std::min(d, glm::distance(p, kJunction + glm::dvec3(-0.5, 0, blobRadius + 0.3)) - blobRadius);
  return 100.0 + 1000.0 * 0.5 * std::erfc(d / (std::sqrt(2.0) * kSigma));
}

Volume yAngiogram(glm::dvec3 spacing = glm::dvec3(kVoxel), glm::dmat3 direction = glm::dmat3(1.0), double blobRadius = 0) {
  return test::boxVolumeOf({24, 20, 20}, spacing, direction, [&](glm::dvec3 p) { return yValue(p, blobRadius); });
}

std::vector<TubePoint> polyline(std::initializer_list<glm::dvec3> corners, double radius) {
  std::vector<TubePoint> pts;
  const glm::dvec3* prev = nullptr;
  for (const glm::dvec3& c : corners) {
    if (prev) {
      const int n = std::max(1, static_cast<int>(std::lround(glm::distance(*prev, c) / 0.25)));
      for (int k = pts.empty() ? 0 : 1; k <= n; ++k) pts.push_back({glm::mix(*prev, c, static_cast<double>(k) / n), radius});
    }
    prev = &c;
  }
  return pts;
}

// Adds the parent through `corners` (vessel `id`, leaving `grandparent` at its point
// `grandparentPoint`) and the branch (vessel id + 1) from the parent's point nearest `from` to
// kBranchEnd.
void addParentAndBranch(VesselTreeBuilder& b, int id, int grandparent, int grandparentPoint, std::initializer_list<glm::dvec3> corners, glm::dvec3 from,
                        double branchRadius) {
  const auto parent = polyline(corners, kRadius);
  std::size_t k = 0;
  for (std::size_t i = 0; i < parent.size(); ++i)
    if (glm::distance(parent[i].positionMm, from) < glm::distance(parent[k].positionMm, from)) k = i;
  auto branch = polyline({from, kBranchEnd}, branchRadius);
  branch[0] = parent[k];
  b.addVessel(id, grandparent, grandparentPoint, parent);
  b.addVessel(id + 1, id, static_cast<int>(k), branch);
}

// The parent runs up the stem and on down one arm through `at`; the branch leaves from `at`.
VesselTree yTree(glm::dvec3 at, double branchRadius = kRadius) {
  VesselTreeBuilder b;
  addParentAndBranch(b, 1, Vessel::kNoParent, -1, {kUpstream, at, kAlong}, at, branchRadius);
  return std::move(b).build();
}

// Where the skeleton of such a Y leaves its junction: downstream, between the arms.
const glm::dvec3 kSkeletonJunction = kJunction + glm::dvec3(1.0, 0.25, 0);

TEST(JunctionFit, MovesTheBranchPointToWhereTheVesselsMeet) {
  const Volume v = yAngiogram();
  JunctionReport report;
  const VesselTree fitted = fitJunctions(yTree(kSkeletonJunction), v, {}, {}, &report);
  const auto branch = fitted.pointsOf(1);
  EXPECT_EQ(report.moved, 1u);
  EXPECT_LE(glm::distance(branch[0].positionMm, kJunction), 0.5 * kVoxel) << "it started " << glm::distance(kSkeletonJunction, kJunction) << " mm off";
  const auto parent = fitted.pointsOf(0);
  EXPECT_EQ(glm::distance(parent[static_cast<std::size_t>(fitted.vessels()[1].parentPoint)].positionMm, branch[0].positionMm), 0.0)
      << "the branch starts on its parent's point";
}

TEST(JunctionFit, AnisotropicAndFlippedAxesFindTheSamePoint) {
  const glm::dmat3 flipped(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
  for (const Volume& v : {yAngiogram({0.5, 0.5, 0.8}), yAngiogram(glm::dvec3(kVoxel), flipped)}) {
    const VesselTree fitted = fitJunctions(yTree(kSkeletonJunction), v, {});
    EXPECT_LE(glm::distance(fitted.pointsOf(1)[0].positionMm, kJunction), 0.5 * kVoxel) << v.describe();
  }
}

TEST(JunctionFit, ABlobBesideTheJunctionDoesNotDrawItAway) {
  const Volume v = yAngiogram(glm::dvec3(kVoxel), glm::dmat3(1.0), 2.5 * kRadius);
  const VesselTree fitted = fitJunctions(yTree(kJunction), v, {});
  EXPECT_LE(glm::distance(fitted.pointsOf(1)[0].positionMm, kJunction), 0.5 * kVoxel);
}

TEST(JunctionFit, ExcludedVoxelsAreLeftOut) {
  // The blob, marked as removed (bone): the fit sees the Y alone and finds its junction.
  const Volume v = yAngiogram(glm::dvec3(kVoxel), glm::dmat3(1.0), 2.5 * kRadius);
  std::vector<std::uint8_t> exclude(v.voxelCount(), 0);
  const glm::dvec3 blob = kJunction + glm::dvec3(-0.5, 0, 2.5 * kRadius + 0.3);
  for (std::int64_t z = 0; z < v.dims[2]; ++z)
    for (std::int64_t y = 0; y < v.dims[1]; ++y)
      for (std::int64_t x = 0; x < v.dims[0]; ++x)
        if (glm::distance(v.worldFromIndex(glm::dvec3(x, y, z)), blob) < 2.5 * kRadius + 3 * kSigma)
          exclude[static_cast<std::size_t>(x + v.dims[0] * (y + v.dims[1] * z))] = 1;
  const VesselTree fitted = fitJunctions(yTree(kSkeletonJunction), v, exclude);
  EXPECT_LE(glm::distance(fitted.pointsOf(1)[0].positionMm, kJunction), 0.5 * kVoxel);
}

TEST(JunctionFit, KeepsTheBranchPointWhereItsParentStartsWithinTheBall) {
  // The parent leaves a vessel of its own 1.2 mm upstream of the branch point, within the fit's
  // arms (1 mm) and a parent radius (0.6 mm): that second junction's vessels would fill the
  // fitted ball, so the branch point stays where the skeleton left it.
  VesselTreeBuilder b;
  const glm::dvec3 parentStart = kSkeletonJunction - glm::dvec3(1.2, 0, 0);
  b.addVessel(1, Vessel::kNoParent, -1, polyline({parentStart - glm::dvec3(0, 6, 0), parentStart + glm::dvec3(0, 6, 0)}, kRadius));
  addParentAndBranch(b, 2, 1, 24, {parentStart, kSkeletonJunction, kAlong}, kSkeletonJunction, kRadius);  // point 24: parentStart
  const VesselTree tree = std::move(b).build();
  const Volume v = yAngiogram();
  JunctionFitSettings noNarrow;
  noNarrow.narrowForks = false;
  EXPECT_EQ(fitJunctions(tree, v, {}, noNarrow).pointsOf(2)[0].positionMm, tree.pointsOf(2)[0].positionMm);
  noNarrow.parentStartClearRadii = -1e9;  // the guard off: the same fit moves the point
  EXPECT_NE(fitJunctions(tree, v, {}, noNarrow).pointsOf(2)[0].positionMm, tree.pointsOf(2)[0].positionMm);
}

TEST(JunctionFit, AnExclusionMaskOfTheWrongSizeIsRefused) {
  const std::vector<std::uint8_t> wrong(10, 0);
  EXPECT_THROW(fitJunctions(yTree(kJunction), yAngiogram(), wrong), std::invalid_argument);
}

TEST(JunctionFit, KeepsTheBranchPointsOfThinBranchesAndThickParents) {
  const VesselTree thinBranch = yTree(kSkeletonJunction, 0.4 * kRadius);
  EXPECT_EQ(fitJunctions(thinBranch, yAngiogram(), {}).pointsOf(1)[0].positionMm, thinBranch.pointsOf(1)[0].positionMm);
  JunctionFitSettings thick;
  thick.maxParentVoxels = 0.5 * kRadius / kVoxel;  // the parent, 1.2 voxels, counts as thick
  const VesselTree y = yTree(kSkeletonJunction);
  EXPECT_EQ(fitJunctions(y, yAngiogram(), {}, thick).pointsOf(1)[0].positionMm, y.pointsOf(1)[0].positionMm);
}

TEST(JunctionFit, AFlatImageOrABadTreeMovesNothing) {
  const Volume flat = test::volumeOf({49, 41, 41}, glm::dvec3(kVoxel), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3) { return 300.0; });
  const VesselTree tree = yTree(kSkeletonJunction);
  JunctionReport report;
  const VesselTree fitted = fitJunctions(tree, flat, {}, {}, &report);
  EXPECT_EQ(fitted.pointsOf(1)[0].positionMm, tree.pointsOf(1)[0].positionMm) << "no contrast: nothing to fit";
  EXPECT_EQ(report.moved, 0u) << report.kept << " " << report.meanMoveMm << " " << fitted.vesselCount();
  // A branch point outside the volume, and one far beyond any index: nothing to sample, nothing
  // moves (a tree holds no NaN: VesselTreeBuilder refuses it).
  for (const glm::dvec3 at : {glm::dvec3(500, 10, 10), glm::dvec3(1e300, 10, 10)}) {
    auto parent = polyline({kUpstream, kJunction, kAlong}, kRadius);
    auto branch = polyline({kJunction, kBranchEnd}, kRadius);
    parent[40].positionMm = at;
    branch[0] = parent[40];
    VesselTreeBuilder b;
    b.addVessel(1, Vessel::kNoParent, -1, parent);
    b.addVessel(2, 1, 40, branch);
    const VesselTree odd = std::move(b).build();
    const VesselTree out = fitJunctions(odd, yAngiogram(), {});
    const glm::dvec3 start = out.pointsOf(1)[0].positionMm;
    EXPECT_EQ(start, at) << "stays where it was";
  }
}

}  // namespace
}  // namespace tc
