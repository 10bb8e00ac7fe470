// Vessel extraction: the simple-point test, thinning of known shapes, the skeleton made into a
// tree, radii from the distance map, Frangi's vesselness against VMTK's own output, and the
// phantom extracted end to end.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "model/extraction/centerline_correction.h"
#include "model/extraction/extract.h"
#include "model/extraction/image_filters.h"
#include "model/extraction/thinning.h"
#include "model/extraction/tree_evaluation.h"
#include "model/input_error.h"
#include "model/load_limits.h"
#include "model/io/volume_io.h"
#include "model/phantom.h"
#include "extraction_targets.h"
#include "render_fixtures.h"
#include "test_paths.h"

namespace tc {
namespace {

struct Shape {
  Volume grid;
  VoxelMask mask;
};

// A mask of the voxels whose centre satisfies `inside` (world mm), on a grid of n voxels.
Shape shapeOf(std::array<std::int64_t, 3> n, glm::dvec3 spacing, const std::function<bool(glm::dvec3)>& inside) {
  Shape s;
  s.grid = test::volumeOf(n, spacing, glm::dvec3(0), glm::dmat3(1.0), [&](glm::dvec3 p) { return inside(p) ? 1000.0 : 0.0; });
  for (std::uint16_t v : s.grid.stored()) s.mask.push_back(v > s.grid.storedMin ? 1 : 0);
  return s;
}

// The skeleton's voxels by their number of 26-neighbours in the skeleton.
std::array<int, 27> neighbourCounts(const Shape& s, const VoxelMask& skel) {
  std::array<int, 27> counts{};
  const auto n = s.grid.dims;
  for (std::int64_t z = 0; z < n[2]; ++z)
    for (std::int64_t y = 0; y < n[1]; ++y)
      for (std::int64_t x = 0; x < n[0]; ++x) {
        if (!skel[static_cast<std::size_t>(x + n[0] * (y + n[1] * z))]) continue;
        int k = 0;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const std::int64_t xx = x + dx, yy = y + dy, zz = z + dz;
              if ((dx || dy || dz) && xx >= 0 && yy >= 0 && zz >= 0 && xx < n[0] && yy < n[1] && zz < n[2])
                k += skel[static_cast<std::size_t>(xx + n[0] * (yy + n[1] * zz))];
            }
        ++counts[static_cast<std::size_t>(k)];
      }
  return counts;
}

// The world position of voxel i (x fastest).
glm::dvec3 worldOf(const Volume& grid, std::size_t i) {
  const auto n = grid.dims;
  const auto k = static_cast<std::int64_t>(i);
  return grid.worldFromIndex(glm::dvec3(static_cast<double>(k % n[0]), static_cast<double>(k / n[0] % n[1]), static_cast<double>(k / (n[0] * n[1]))));
}

VoxelMask thinned(const Shape& s) {
  VoxelMask skel = s.mask;
  thin3d(skel, s.grid.dims, insideDistanceMm(s.grid, s.mask));
  return skel;
}

double distanceToSegment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
  return glm::distance(p, a + t * (b - a));
}

TEST(Thinning, SimplePointsOfSmallNeighbourhoods) {
  std::array<std::uint8_t, 27> nb{};
  nb[13] = 1;
  nb[12] = 1;
  EXPECT_TRUE(isSimplePoint(nb)) << "the end of a line";
  nb[14] = 1;
  EXPECT_FALSE(isSimplePoint(nb)) << "the middle of a line joins two parts";
  nb.fill(1);
  EXPECT_FALSE(isSimplePoint(nb)) << "an interior voxel would open a cavity";
  nb[4] = 0;
  EXPECT_TRUE(isSimplePoint(nb)) << "a voxel on a flat face";
}

TEST(Thinning, StraightCylinderGivesOneLine) {
  const Shape s = shapeOf({40, 21, 21}, glm::dvec3(0.5), [](glm::dvec3 p) { return p.x > 2 && p.x < 17 && std::hypot(p.y - 5, p.z - 5) < 3.0; });
  const VoxelMask skel = thinned(s);
  const auto counts = neighbourCounts(s, skel);
  EXPECT_EQ(counts[1], 2) << "two ends";
  for (int k = 3; k < 27; ++k) EXPECT_EQ(counts[static_cast<std::size_t>(k)], 0) << "no branch point: " << k << " neighbours";
  EXPECT_GE(counts[2], 16) << "the line runs the cylinder's length less about a radius at each end";
  for (std::size_t i = 0; i < skel.size(); ++i)
    if (skel[i]) {
      const glm::dvec3 p = worldOf(s.grid, i);
      EXPECT_LE(std::hypot(p.y - 5, p.z - 5), 0.75) << "skeleton voxel off the axis";
    }
}

TEST(Thinning, AnisotropicCylinderStaysOnItsAxis) {
  const Shape s = shapeOf({50, 25, 10}, glm::dvec3(0.4, 0.4, 1.2), [](glm::dvec3 p) { return p.x > 2 && p.x < 17 && std::hypot(p.y - 5, p.z - 5.4) < 3.0; });
  const VoxelMask skel = thinned(s);
  const auto counts = neighbourCounts(s, skel);
  EXPECT_EQ(counts[1], 2);
  for (std::size_t i = 0; i < skel.size(); ++i)
    if (skel[i]) {
      const glm::dvec3 p = worldOf(s.grid, i);
      EXPECT_LE(std::hypot(p.y - 5, p.z - 5.4), 1.2) << "skeleton voxel off the axis by more than the largest spacing (mm)";
    }
}

TEST(SkeletonTree, YGivesOneBranchPointAndTorusLoopIsBroken) {
  const glm::dvec3 o(10, 10, 5), a(2, 10, 5), b(17, 16, 5), c(17, 4, 5);
  const Shape y = shapeOf({40, 40, 20}, glm::dvec3(0.5), [&](glm::dvec3 p) {
    return distanceToSegment(p, a, o) < 1.6 || distanceToSegment(p, o, b) < 1.6 || distanceToSegment(p, o, c) < 1.6;
  });
  const VoxelMask ys = thinned(y);
  const VesselTree yt = skeletonToTree(y.grid, ys, insideDistanceMm(y.grid, y.mask), {a});
  EXPECT_EQ(yt.vesselCount(), 2u) << "a trunk from the root through the fork, and one branch";
  EXPECT_EQ(yt.roots().size(), 1u);
  const Shape torus = shapeOf({50, 50, 16}, glm::dvec3(0.5), [](glm::dvec3 p) {
    return std::hypot(std::hypot(p.x - 12.5, p.y - 12.5) - 8.0, p.z - 4.0) < 1.8;
  });
  const VoxelMask ts = thinned(torus);
  const auto counts = neighbourCounts(torus, ts);
  EXPECT_EQ(counts[1], 0) << "a closed loop has no ends";
  EXPECT_GT(counts[2], 40);
  const VesselTree tt = skeletonToTree(torus.grid, ts, insideDistanceMm(torus.grid, torus.mask), {glm::dvec3(20.5, 12.5, 4)});
  EXPECT_EQ(tt.roots().size(), 1u) << "the loop is broken into a tree";
  EXPECT_GE(tt.pointCount(), 40u);
}

// A thick vessel along x and a thin one, a voxel wide, that leaves it, runs beside it and comes
// back (two vessels touching): the skeleton's cycle, all its thin edges the same width.
Shape thickAndThinLoop(bool flipped, double zSpacing) {
  return shapeOf({64, 44, static_cast<std::int64_t>(3.0 / zSpacing)}, glm::dvec3(0.25, 0.25, zSpacing), [flipped](glm::dvec3 p) {
    if (flipped) p.x = 15.75 - p.x;
    const bool thick = std::hypot(p.y - 3.0, p.z - 1.5) < 1.0;
    const auto on = [](double v, double at) { return std::abs(v - at) < 0.126; };
    const bool leftLeg = on(p.x, 4.0) && p.y >= 3.0 && p.y <= 9.0, top = on(p.y, 9.0) && p.x >= 4.0 && p.x <= 13.0;
    const bool rightLeg = on(p.x, 13.0) && p.y >= 3.0 && p.y <= 9.0;
    return thick || ((leftLeg || top || rightLeg) && on(p.z, 1.5));
  });
}

TEST(SkeletonTree, ATiedCycleIsCutInTheMiddleOfItsThinStretch) {
  for (const auto& [flipped, zSpacing] : {std::pair{false, 0.25}, std::pair{true, 0.25}, std::pair{false, 0.5}}) {
    const Shape loop = thickAndThinLoop(flipped, zSpacing);
    const VoxelMask skel = thinned(loop);
    const DistanceMap d = insideDistanceMm(loop.grid, loop.mask);
    // Where the cycle was cut: the x of the vessels' ends on the thin vessel's top (y = 9).
    const auto cutEnds = [&](const SkeletonTreeSettings& settings) {
      const VesselTree t = skeletonToTree(loop.grid, skel, d, {glm::dvec3(0.5, 3.0, 1.5)}, settings);
      std::vector<double> xs;
      for (std::size_t v = 0; v < t.vesselCount(); ++v)
        if (const glm::dvec3 end = t.pointsOf(static_cast<int>(v)).back().positionMm; end.y > 8.5) xs.push_back(end.x);
      return xs;
    };
    // The tied run: both legs from where they leave the thick vessel's wall, and the top.
    const double middle = flipped ? 15.75 - 8.5 : 8.5;
    const std::vector<double> centred = cutEnds({});
    ASSERT_EQ(centred.size(), 2u) << "the cycle is cut once, on the top";
    for (double x : centred) EXPECT_NEAR(x, middle, 0.75) << "flipped " << flipped << ", z spacing " << zSpacing;
    SkeletonTreeSettings voxelOrder;
    voxelOrder.centreTiedCuts = false;
    const std::vector<double> swept = cutEnds(voxelOrder);
    ASSERT_EQ(swept.size(), 2u);
    EXPECT_GT(std::abs(swept[0] - middle), 2.0) << "without it one side's growth sweeps through the tie";
  }
}

TEST(InsideDistance, SlabsEqualTheWholeVolume) {
  // Thick and thin tubes along and across z, so that slabs cut them and need their padding.
  const Shape s = shapeOf({40, 40, 70}, glm::dvec3(0.5, 0.5, 0.4), [](glm::dvec3 p) {
    return std::hypot(p.x - 10, p.y - 10) < 6.0 || std::hypot(p.x - 3, p.z - 14) < 1.2 || std::hypot(p.y - 16, p.z - 20) < 2.5;
  });
  const DistanceMap whole = insideDistanceMm(s.grid, s.mask, s.grid.dims[2]), slabs = insideDistanceMm(s.grid, s.mask, 4);
  double worst = 0, largest = 0;
  for (std::size_t i = 0; i < s.mask.size(); ++i) worst = std::max(worst, std::abs(double(whole[i]) - slabs[i])), largest = std::max(largest, double(whole[i]));
  EXPECT_LE(worst, 2 * 0.4 / 256) << "equal but for the map's rounding (a 256th of a voxel)";
  EXPECT_GT(largest, 5.0) << "the thick tube's axis is deeper than a 4-slice slab and its first padding";
}

TEST(InsideDistance, KeepsOnlyTheMaskVoxelsAndReadsZeroElsewhere) {
  // Two mask voxels far apart in a long line: most of the line holds no mask voxel.
  std::vector<std::uint8_t> mask(100000, 0);
  mask[10] = mask[90000] = 1;
  DistanceMap map(mask, 0.5);
  map.set(10, 1.25), map.set(90000, 0.75), map.set(50000, 3.0);
  EXPECT_NEAR(map[10], 1.25, 0.5 / 256);
  EXPECT_NEAR(map[90000], 0.75, 0.5 / 256);
  EXPECT_EQ(map[50000], 0.0f) << "a voxel whose run holds no mask voxel keeps nothing";
  EXPECT_EQ(map[11], 0.0f) << "an unset voxel beside a mask voxel reads 0";
  EXPECT_EQ(map.size(), mask.size());
}

TEST(SkeletonTree, RadiusFromTheDistanceMap) {
  for (glm::dvec3 spacing : {glm::dvec3(0.25), glm::dvec3(0.25, 0.25, 0.75)}) {
    const double r = 2.0;
    const std::array<std::int64_t, 3> dims{static_cast<std::int64_t>(22 / spacing.x), static_cast<std::int64_t>(10.5 / spacing.y),
                                        static_cast<std::int64_t>(10.5 / spacing.z)};
    const Shape s = shapeOf(dims, spacing, [&](glm::dvec3 p) { return p.x > 2 && p.x < 20 && std::hypot(p.y - 5, p.z - 5.25) < r; });
    const VoxelMask skel = thinned(s);
    const VesselTree t = skeletonToTree(s.grid, skel, insideDistanceMm(s.grid, s.mask), {glm::dvec3(2, 5, 5)});
    double sum = 0;
    int n = 0;
    for (const TubePoint& p : t.points())
      if (p.positionMm.x > 5 && p.positionMm.x < 17) sum += p.radiusMm, ++n;
    ASSERT_GT(n, 5);
    EXPECT_NEAR(sum / n, r, 0.15 * r) << "spacing " << spacing.x << ", " << spacing.z;
  }
}

// A tree rooted mid-vessel (an SWC's soma) has a root of one point with two children: one vessel
// passing through, not a branch point; with a third child it is one.
TEST(TreeEvaluation, ARootMidVesselIsNoBranchPoint) {
  const auto line = [](glm::dvec3 from, glm::dvec3 to) {
    std::vector<TubePoint> pts;
    for (int k = 0; k <= 20; ++k) pts.push_back({glm::mix(from, to, k / 20.0), 1.0});
    return pts;
  };
  const auto rootedMidVessel = [&](bool third) {
    VesselTreeBuilder b;
    const std::vector<TubePoint> root{{glm::dvec3(0), 1.0}};
    b.addVessel(1, Vessel::kNoParent, -1, root);
    b.addVessel(2, 1, 0, line(glm::dvec3(0), glm::dvec3(10, 0, 0)));
    b.addVessel(3, 1, 0, line(glm::dvec3(0), glm::dvec3(-10, 0, 0)));
    if (third) b.addVessel(4, 1, 0, line(glm::dvec3(0), glm::dvec3(0, 10, 0)));
    return std::move(b).build();
  };
  VesselTreeBuilder straight;
  straight.addVessel(1, Vessel::kNoParent, -1, line(glm::dvec3(-10, 0, 0), glm::dvec3(10, 0, 0)));
  const VesselTree extracted = std::move(straight).build();
  EXPECT_EQ(evaluateTree(extracted, rootedMidVessel(false), 0.5, 0.25).truthBranchPoints, 0u);
  EXPECT_EQ(evaluateTree(extracted, rootedMidVessel(true), 0.5, 0.25).truthBranchPoints, 3u);
}

TEST(Vesselness, EqualsVmtksFrangiOnTheAorta) {
  const Volume aorta = readVolume(test::dataPath("vmtk-aorta-cta/aorta.mha"));
  for (double gamma : {5.0, 8.0}) {
    const Volume reference = readVolume(test::dataPath(gamma == 5.0 ? "vmtk-aorta-cta/vmtk-references/frangi-scaled-a0.5-b0.5-g5.mha"
                                                                     : "vmtk-aorta-cta/vmtk-references/frangi-scaled-a0.5-b0.5-g8.mha"));
    const Volume v = vesselnessOfFile(test::dataPath("vmtk-aorta-cta/aorta.mha"), aorta, {{1.0}, 0.5, 0.5, gamma, true});
    ASSERT_EQ(v.dims, reference.dims);
    const double range = reference.valueMax() - reference.valueMin();
    double worst = 0, dot = 0, rr = 0;
    std::size_t bad = 0, worstAt = 0;
    for (std::size_t i = 0; i < v.voxelCount(); ++i) {
      const double ours = v.toValue(v.stored()[i]), theirs = reference.toValue(reference.stored()[i]);
      if (std::abs(ours - theirs) > worst) worst = std::abs(ours - theirs), worstAt = i;
      bad += std::abs(ours - theirs) > 1e-4 * range;
      dot += ours * theirs;
      rr += theirs * theirs;
    }
    EXPECT_LE(worst, 1e-4 * range) << "gamma " << gamma << ": largest difference " << worst << " of a range " << range << " at voxel "
                                   << worstAt % 157 << "," << worstAt / 157 % 393 << "," << worstAt / (157 * 393) << " (ours "
                                   << v.toValue(v.stored()[worstAt]) << ", VMTK's " << reference.toValue(reference.stored()[worstAt]) << "); "
                                   << bad << " voxels over; ours / VMTK's by least squares " << dot / rr << "; our range " << v.valueMin()
                                   << " .. " << v.valueMax();
  }
}

// Box by box (each padded by kVesselnessPaddingSigmas scales) equals the whole volume at once.
TEST(Vesselness, BoxByBoxEqualsTheWholeVolumeAtOnce) {
  const Volume aorta = readVolume(test::dataPath("vmtk-aorta-cta/aorta.mha"));
  VesselnessSettings s{{1.0, 2.0}, 0.5, 0.5, 5.0, true};
  s.boxVoxels = std::int64_t{1} << 62;
  const Volume whole = vesselness(aorta, s);
  s.boxVoxels = 400000;  // a fifth of the volume: each scale is cut into many boxes
  const Volume boxed = vesselness(aorta, s);
  const double range = whole.valueMax() - whole.valueMin();
  double worst = 0;
  for (std::size_t i = 0; i < whole.voxelCount(); ++i) worst = std::max(worst, std::abs(whole.toValue(whole.stored()[i]) - boxed.toValue(boxed.stored()[i])));
  EXPECT_LE(worst, 1e-4 * range) << "largest difference " << worst << " of a range " << range;
}

// From the 16-bit store (the source's floats rounded by at most 0.02 HU), only voxels whose
// Hessian eigenvalue is near zero can differ: a few in a million.
TEST(Vesselness, FromTheStoredValuesDiffersOnlyWhereAnEigenvalueFlips) {
  const Volume aorta = readVolume(test::dataPath("vmtk-aorta-cta/aorta.mha"));
  const Volume reference = readVolume(test::dataPath("vmtk-aorta-cta/vmtk-references/frangi-scaled-a0.5-b0.5-g5.mha"));
  const Volume v = vesselness(aorta, {{1.0}, 0.5, 0.5, 5.0, true});
  const double range = reference.valueMax() - reference.valueMin();
  std::size_t bad = 0;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) bad += std::abs(v.toValue(v.stored()[i]) - reference.toValue(reference.stored()[i])) > 1e-4 * range;
  EXPECT_LE(bad, v.voxelCount() / 10000) << bad << " voxels differ";
}

namespace {

struct VolumeGap {
  double worst = 0, share1e3 = 0, share1e2 = 0, ratio = 0;  // in the reference's range; ours / its by least squares
};
VolumeGap gapOf(const Volume& ours, const Volume& reference) {
  const double range = reference.valueMax() - reference.valueMin();
  VolumeGap g;
  double dot = 0, rr = 0;
  std::size_t over3 = 0, over2 = 0;
  for (std::size_t i = 0; i < ours.voxelCount(); ++i) {
    const double a = ours.toValue(ours.stored()[i]), b = reference.toValue(reference.stored()[i]), d = std::abs(a - b) / range;
    g.worst = std::max(g.worst, d);
    over3 += d > 1e-3, over2 += d > 1e-2;
    dot += a * b, rr += b * b;
  }
  g.share1e3 = static_cast<double>(over3) / static_cast<double>(ours.voxelCount());
  g.share1e2 = static_cast<double>(over2) / static_cast<double>(ours.voxelCount());
  g.ratio = dot / rr;
  return g;
}

}  // namespace

// A slice at a time (a sampled Gaussian along z, ITK's recursive one in the slice) against
// VMTK's own output and against ITK's whole pipeline at three scales: the two Gaussians differ
// where a scale spans under a slice (1 mm here is 0.67 of the aorta's 1.5 mm slices).
TEST(Vesselness, StreamedSliceBySliceStaysCloseToVmtksAndItks) {
  const Volume aorta = readVolume(test::dataPath("vmtk-aorta-cta/aorta.mha"));
  const Volume vmtk = readVolume(test::dataPath("vmtk-aorta-cta/vmtk-references/frangi-scaled-a0.5-b0.5-g5.mha"));
  VesselnessSettings s{{1.0}, 0.5, 0.5, 5.0, true};
  s.engine = VesselnessSettings::Engine::Streamed;
  const VolumeGap one = gapOf(vesselness(aorta, s), vmtk);
  s.scalesMm = {1.0, 2.0, 4.0};
  const Volume streamed = vesselness(aorta, s);
  s.engine = VesselnessSettings::Engine::Itk;
  const VolumeGap three = gapOf(streamed, vesselness(aorta, s));
  for (const auto& [name, g] : {std::pair{"VMTK's, 1 mm", one}, std::pair{"ITK's, 1, 2, 4 mm", three}}) {
    const std::string what = std::string("against ") + name + ": worst " + std::to_string(g.worst) + " of the range, " +
                             std::to_string(100 * g.share1e3) + " % of voxels over 1e-3, " + std::to_string(100 * g.share1e2) +
                             " % over 1e-2, ours / theirs " + std::to_string(g.ratio);
    RecordProperty(name, what);
    EXPECT_LE(g.share1e2, 1e-3) << what;
    EXPECT_LE(g.share1e3, 0.03) << what;
    EXPECT_NEAR(g.ratio, 1.0, 0.01) << what;
    EXPECT_LE(g.worst, 0.15) << what;
  }
}

// Both engines against Frangi's measure computed by hand from a quadratic's exact Hessian, on
// anisotropic voxels: an intensity 1000 - (a x^2 + b y^2 + c z^2) / 2 (mm) has the Hessian
// diag(-a, -b, -c) at every scale, times sigma^2 normalised.
TEST(Vesselness, BothEnginesGiveFrangisMeasureOfAQuadratic) {
  const double alpha = 0.5, beta = 0.5, gamma = 5.0;
  for (const glm::dvec3 c : {glm::dvec3(1, 10, 10), glm::dvec3(10, 1, 10), glm::dvec3(10, 10, 1), glm::dvec3(3, 5, 7)}) {
    Volume grid;
    grid.dims = {40, 36, 30};
    grid.spacingMm = glm::dvec3(0.8, 0.9, 1.5);
    std::vector<float> v(static_cast<std::size_t>(40 * 36 * 30));
    for (int z = 0; z < 30; ++z)
      for (int y = 0; y < 36; ++y)
        for (int x = 0; x < 40; ++x) {
          const glm::dvec3 p = (glm::dvec3(x, y, z) - glm::dvec3(20, 18, 15)) * grid.spacingMm;
          v[static_cast<std::size_t>(x + 40 * (y + 36 * z))] = static_cast<float>(1000 - 0.5 * glm::dot(c, p * p));
        }
    const Volume volume = volumeOnGrid(grid, v);
    // |l1| <= |l2| <= |l3|, all negative: a bright tube's signs.
    std::array<double, 3> l{c.x, c.y, c.z};
    std::sort(l.begin(), l.end());
    const double ra = l[1] / l[2], rb = l[0] / std::sqrt(l[1] * l[2]), s2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    const double expected = (1 - std::exp(-ra * ra / (2 * alpha * alpha))) * std::exp(-rb * rb / (2 * beta * beta)) *
                            (1 - std::exp(-s2 / (2 * gamma * gamma))) * l[2];
    for (const auto engine : {VesselnessSettings::Engine::Itk, VesselnessSettings::Engine::Streamed}) {
      VesselnessSettings s{{1.0}, alpha, beta, gamma, true};
      s.engine = engine;
      const Volume m = vesselness(volume, s);
      const std::size_t centre = 20 + 40 * (18 + 36 * 15);
      EXPECT_NEAR(m.toValue(m.stored()[centre]), expected, 2e-3 * expected)
          << "c " << c.x << "," << c.y << "," << c.z << (engine == VesselnessSettings::Engine::Itk ? " ITK" : " streamed");
    }
  }
}

// Auto takes ITK's pipeline where the memory cap holds it for the whole volume, else a slice at a
// time (given boxes, ITK's box by box).
TEST(Vesselness, AutoStreamsWhereTheMemoryCapCannotHoldItksPipeline) {
  PhantomOptions po;
  po.size = 32;
  const Scene s = makePhantom(po);
  VesselnessSettings settings;
  EXPECT_FALSE(autoStreamsVesselness(s.volume, settings));
  const std::uint64_t cap = LoadLimits::defaultMaxBytes();
  LoadLimits::setDefaultMaxBytes(s.volume.voxelCount() * 20);  // a quarter of what ITK's holds
  const bool streams = autoStreamsVesselness(s.volume, settings);
  settings.boxVoxels = 4096;
  const bool boxed = !autoStreamsVesselness(s.volume, settings);
  settings.boxVoxels = 0;
  const Volume automatic = vesselness(s.volume, settings);
  LoadLimits::setDefaultMaxBytes(cap);
  EXPECT_TRUE(streams);
  EXPECT_TRUE(boxed);
  settings.engine = VesselnessSettings::Engine::Streamed;
  const Volume streamed = vesselness(s.volume, settings);
  EXPECT_TRUE(std::equal(automatic.stored().begin(), automatic.stored().end(), streamed.stored().begin()));
}

// The streamed engine stops between slices when asked.
TEST(Vesselness, StreamedStopsWhenCancelled) {
  PhantomOptions po;
  po.size = 32;
  const Scene s = makePhantom(po);
  std::atomic<bool> cancel{true};
  ExtractionControl control;
  control.cancel = &cancel;
  VesselnessSettings settings;
  settings.engine = VesselnessSettings::Engine::Streamed;
  EXPECT_THROW(vesselness(s.volume, settings, control), ExtractionCancelled);
}

// The phantom's own tree is the truth. The bounds are what the pipeline reaches today, as a guard
// (the extraction's targets are higher: docs/extraction.md).
TEST(Extract, PhantomEndToEnd) {
  PhantomOptions po;
  po.size = 96;
  const Scene s = makePhantom(po);
  ExtractSettings settings;
  settings.seedsMm = {s.tree.pointsOf(s.tree.roots().front())[2].positionMm};
  const double voxel = s.volume.spacingMm.x;
  const ExtractResult corrected = extractTree(s.volume, settings);
  settings.correction = false;
  const ExtractResult raw = extractTree(s.volume, settings);
  const TreeEvaluation e = evaluateTree(corrected.tree, s.tree, voxel, 0.25 * voxel), e0 = evaluateTree(raw.tree, s.tree, voxel, 0.25 * voxel);
  RecordProperty("evaluation", e.toString());
  EXPECT_GE(e.overlap, 0.85) << e.toString();
  EXPECT_LE(e.meanDistanceMm, 0.75 * voxel) << e.toString();
  EXPECT_LE(e.meanRadiusError, 0.3) << e.toString();
  EXPECT_GE(e0.overlap, 0.85) << "without the correction: " << e0.toString();
  EXPECT_GT(corrected.correction.corrected, corrected.correction.kept);
}

// The default phantom against the targets of docs/extraction.md (extraction_targets.h; BraVa's
// angiogram: brava_extraction_test.cpp).
TEST(Extract, DefaultPhantomMeetsTheOverlapDistanceRadiusAndBranchPointTargets) {
  const Scene s = makePhantom();
  ExtractSettings settings;
  settings.seedsMm = {s.tree.pointsOf(s.tree.roots().front())[2].positionMm};
  const double voxel = s.volume.spacingMm.x;
  const TreeEvaluation e = evaluateTree(extractTree(s.volume, settings).tree, s.tree, voxel, 0.25 * voxel);
  RecordProperty("evaluation", e.toString());
  test::expectExtractionTargets(e, voxel);
}

// Equation 1 on a cylinder whose centreline was given 1 mm off its axis: the points move back
// onto the axis and the radius becomes the cylinder's.
TEST(CenterlineCorrection, OffCentreCylinderMovesOntoItsAxis) {
  const double r = 2.5;
  const Volume v = test::volumeOf({80, 40, 40}, glm::dvec3(0.25), glm::dvec3(0), glm::dmat3(1.0), [&](glm::dvec3 p) {
    return 100.0 + 900.0 / (1.0 + std::exp((std::hypot(p.y - 5, p.z - 5) - r) / 0.2));  // a soft wall at radius r
  });
  std::vector<TubePoint> pts;
  for (int i = 0; i <= 20; ++i) pts.push_back({glm::dvec3(2 + 0.8 * i, 6.0, 5.0), 1.0});
  const VesselTree off = test::treeOf({{1, -1, -1, pts}});
  CorrectionReport report;
  const VesselTree fixed = correctCenterlines(off, v, {}, &report);
  for (const TubePoint& p : fixed.points())
    if (p.positionMm.x > 4 && p.positionMm.x < 16) {
      EXPECT_LE(std::hypot(p.positionMm.y - 5, p.positionMm.z - 5), 0.1) << "at x " << p.positionMm.x;
      EXPECT_NEAR(p.radiusMm, r, 0.1 * r) << "at x " << p.positionMm.x;
    }
  EXPECT_NEAR(report.meanMoveMm, 1.0, 0.2);
}

TEST(Extract, RefusesASeedOutsideAndAVolumeWithoutVessels) {
  const Scene& s = test::smallPhantom();
  ExtractSettings outside;
  outside.seedsMm = {glm::dvec3(1e4, 0, 0)};
  EXPECT_THROW(extractTree(s.volume, outside), InputError);
  const Volume flat = test::volumeOf({20, 20, 20}, glm::dvec3(1.0), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3) { return 100.0; });
  ExtractSettings seeded;
  seeded.seedsMm = {glm::dvec3(10, 10, 10)};
  try {
    extractTree(flat, seeded);
    ADD_FAILURE() << "a flat volume has no vessels";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no vessels found"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tc

