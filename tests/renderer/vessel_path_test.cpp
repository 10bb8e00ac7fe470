// The path along the tree and its parallel-transport frames: straight lines keep their frame,
// helices and inflections do not twist or flip it, paths run from the root or between two
// picks, and the frames agree with VMTK's own centerline geometry on the aorta.
#include <gtest/gtest.h>

#include <cmath>

#include "model/input_error.h"
#include "model/io/tree_io.h"
#include "model/cerebral_tree.h"
#include "model/phantom.h"
#include "model/tubes_frame.h"
#include "render_fixtures.h"
#include "renderer/reformat/vessel_path.h"
#include "test_paths.h"

namespace tc {
namespace {

double degrees(const glm::dvec3& a, const glm::dvec3& b) { return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / M_PI; }

void expectOrthonormal(const VesselPath& path) {
  for (const PathSample& p : path.samples) {
    ASSERT_NEAR(glm::length(p.tangent), 1, 1e-9);
    ASSERT_NEAR(glm::length(p.normal), 1, 1e-9);
    ASSERT_NEAR(glm::dot(p.tangent, p.normal), 0, 1e-9);
    ASSERT_NEAR(glm::dot(glm::cross(p.tangent, p.normal), p.binormal), 1, 1e-9);
  }
}

// The largest angle between consecutive normals.
double largestNormalJump(const VesselPath& path) {
  double worst = 0;
  for (std::size_t i = 1; i < path.samples.size(); ++i) worst = std::max(worst, degrees(path.samples[i - 1].normal, path.samples[i].normal));
  return worst;
}

std::vector<TubePoint> curve(int n, const std::function<glm::dvec3(double)>& f) {
  std::vector<TubePoint> pts;
  for (int i = 0; i < n; ++i) pts.push_back({f(static_cast<double>(i) / (n - 1)), 1.0});
  return pts;
}

TEST(VesselPath, StraightLineKeepsItsFrameAndLength) {
  const VesselPath path = pathThrough(curve(5, [](double t) { return glm::dvec3(3, -2, 1) + t * glm::dvec3(10, 20, -5); }), {0.1, 1.0});
  expectOrthonormal(path);
  EXPECT_NEAR(path.lengthMm(), std::sqrt(100.0 + 400 + 25), 1e-9);
  for (const PathSample& p : path.samples) EXPECT_LT(degrees(p.normal, path.samples[0].normal), 1e-6);
  for (std::size_t i = 1; i < path.samples.size(); ++i) EXPECT_NEAR(path.samples[i].arcMm - path.samples[i - 1].arcMm, 0.1, 1e-6 + (i + 1 == path.samples.size() ? 0.1 : 0));
}

TEST(VesselPath, HelixFrameRotatesLeastAboutTheTangent) {
  // A rotation-minimising frame: the normal's change has no part along the binormal.
  const VesselPath path = pathThrough(curve(2000, [](double t) { return glm::dvec3(10 * std::cos(6 * M_PI * t), 10 * std::sin(6 * M_PI * t), 40 * t); }), {0.1, 0.5});
  expectOrthonormal(path);
  for (std::size_t i = 1; i < path.samples.size(); ++i) {
    const double twist = glm::dot(path.samples[i].normal - path.samples[i - 1].normal, path.samples[i - 1].binormal);
    ASSERT_LT(std::abs(twist), 2e-4) << "at " << path.samples[i].arcMm << " mm";
  }
}

TEST(VesselPath, InflectionDoesNotFlipTheNormal) {
  // An S curve in a plane: Frenet's normal flips at the inflection; the transported one stays
  // normal to the plane's in-plane turn and changes by no more than the tangent does.
  const VesselPath path = pathThrough(curve(400, [](double t) { return glm::dvec3(20 * t, 5 * std::sin(2 * M_PI * t), 0); }), {0.1, 0.5});
  expectOrthonormal(path);
  for (std::size_t i = 1; i < path.samples.size(); ++i)
    ASSERT_LE(degrees(path.samples[i - 1].normal, path.samples[i].normal), degrees(path.samples[i - 1].tangent, path.samples[i].tangent) + 1e-6);
}

TEST(VesselPath, RunsFromTheRootOrBetweenTwoPicks) {
  const VesselTree tree = makePhantomTree({});
  const int leaf = [&] {
    for (int v = 0; v < static_cast<int>(tree.vesselCount()); ++v)
      if (tree.children(v).empty() && tree.depth(v) >= 2) return v;
    return -1;
  }();
  ASSERT_GE(leaf, 0);
  const int leafId = tree.vessels()[static_cast<std::size_t>(leaf)].id;
  const VesselPath path = pathAlongTree(tree, {leafId, -1});
  int root = leaf;
  while (tree.parentIndex(root) >= 0) root = tree.parentIndex(root);
  EXPECT_LT(glm::distance(path.samples.front().positionMm, tree.pointsOf(root)[0].positionMm), 1e-9);
  EXPECT_LT(glm::distance(path.samples.back().positionMm, tree.pointsOf(leaf).back().positionMm), 1e-9);
  EXPECT_EQ(path.samples.back().vesselIndex, leaf);
  // Between the leaf and its sibling: up to the shared parent and down again, shorter than
  // the two ways from the root together.
  const int parent = tree.parentIndex(leaf);
  const auto siblings = tree.children(parent);
  ASSERT_GE(siblings.size(), 2u);
  const int other = siblings[0] == leaf ? siblings[1] : siblings[0];
  const TreePlace from{tree.vessels()[static_cast<std::size_t>(other)].id, -1};
  const VesselPath between = pathAlongTree(tree, {leafId, -1}, &from);
  const VesselPath otherPath = pathAlongTree(tree, from);
  EXPECT_LT(glm::distance(between.samples.front().positionMm, tree.pointsOf(other).back().positionMm), 1e-9);
  EXPECT_LT(between.lengthMm(), path.lengthMm() + otherPath.lengthMm() - 1.0);
  expectOrthonormal(between);
}

TEST(VesselPath, BadPlacesNameTheIdAndPoint) {
  const VesselTree tree = makePhantomTree({});
  try {
    pathAlongTree(tree, {9999, -1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vessel 9999 is not in the tree"), std::string::npos) << e.what();
  }
  try {
    pathAlongTree(tree, {tree.vessels()[0].id, 100000});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 100000"), std::string::npos) << e.what();
  }
  const VesselTree forest = growCerebralTree({});  // three roots
  ASSERT_GE(forest.roots().size(), 2u);
  const TreePlace otherTree{forest.vessels()[static_cast<std::size_t>(forest.roots()[1])].id, -1};
  EXPECT_THROW(pathAlongTree(forest, {forest.vessels()[static_cast<std::size_t>(forest.roots()[0])].id, -1}, &otherTree), InputError);
}

// Every root-to-leaf path of a tree.
std::vector<VesselPath> leafPaths(const VesselTree& tree, const PathSettings& settings = {}) {
  std::vector<VesselPath> out;
  for (int v = 0; v < static_cast<int>(tree.vesselCount()); ++v)
    if (tree.children(v).empty()) out.push_back(pathAlongTree(tree, {tree.vessels()[static_cast<std::size_t>(v)].id, -1}, nullptr, settings));
  return out;
}

TEST(VesselPath, NoJumpAboveTwoDegreesOnTheAortaAndTheCoronaries) {
  for (const char* file : {"vmtk-aorta-cta/aorta-centerline.vtp", "coronary-centrelines-vtk/721A_Centreline.vtk"}) {
    const VesselTree tree = readTree(test::dataPath(file));
    for (const VesselPath& path : leafPaths(tree)) {
      expectOrthonormal(path);
      std::printf("%s: path of %.1f mm, largest normal jump %.2f degrees\n", file, path.lengthMm(), largestNormalJump(path));
      EXPECT_LE(largestNormalJump(path), 2.0) << file << ", path of " << path.lengthMm() << " mm";
    }
  }
}

TEST(VesselPath, AgreesWithVmtksCenterlineGeometry) {
  // VMTK's Frenet tangents (centerline-geometry.vtp) and its parallel-transport normals
  // (aorta-centerline-attribute-branches.vtp), both on the points of its own centrelines.
  const std::string dir = test::dataPath("vmtk-aorta-cta/");
  const VtpPointArray tangents = readVtpPointArray(dir + "vmtk-references/centerline-geometry.vtp", "FrenetTangent");
  const VesselTree tree = readTree(dir + "aorta-centerline.vtp");
  // VMTK differentiates its points locally: compared like for like, with little smoothing.
  const PathSettings local{0.25, 0.5};
  double sum = 0;
  int n = 0;
  for (const VesselPath& path : leafPaths(tree, local))
    for (std::size_t i = 0; i < tangents.points.size(); ++i) {
      const std::size_t k = path.nearestSample(tangents.points[i]);
      if (glm::distance(path.samples[k].positionMm, tangents.points[i]) > 0.2) continue;  // on the other branch
      const glm::dvec3 t(tangents.values[3 * i], tangents.values[3 * i + 1], tangents.values[3 * i + 2]);
      if (glm::length(t) < 0.5) continue;
      sum += degrees(path.samples[k].tangent, t), ++n;
    }
  ASSERT_GT(n, 300);
  std::printf("mean angle to VMTK's Frenet tangents %.2f degrees over %d points\n", sum / n, n);
  EXPECT_LT(sum / n, 3.0) << "mean angle to VMTK's tangents over " << n << " points";

  // Transported normals differ from VMTK's by a rotation about the tangent that stays the same
  // along each branch (both frames are rotation-minimising; they start differently).
  const VtpPointArray normals = readVtpPointArray(dir + "aorta-centerline-attribute-branches.vtp", "ParallelTransportNormals");
  const VesselTree branches = readTree(dir + "aorta-centerline-attribute-branches.vtp");
  for (int v = 0; v < static_cast<int>(branches.vesselCount()); ++v) {
    const auto pts = branches.pointsOf(v);
    const VesselPath path = pathThrough({pts.begin(), pts.end()}, local);
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < normals.points.size(); ++i) {
      const std::size_t k = path.nearestSample(normals.points[i]);
      const PathSample& s = path.samples[k];
      if (glm::distance(s.positionMm, normals.points[i]) > 0.2 || s.arcMm < 2 || s.arcMm > path.lengthMm() - 2) continue;
      glm::dvec3 m(normals.values[3 * i], normals.values[3 * i + 1], normals.values[3 * i + 2]);
      m -= glm::dot(m, s.tangent) * s.tangent;
      const double a = std::atan2(glm::dot(glm::cross(s.normal, m), s.tangent), glm::dot(s.normal, m)) * 180 / M_PI;
      lo = std::min(lo, a), hi = std::max(hi, a);
    }
    if (lo > hi) continue;
    std::printf("branch %d: offset to VMTK's transported normals %.2f .. %.2f degrees\n", v, lo, hi);
    EXPECT_LT(hi - lo, 5.0) << "branch " << v << ": the offset to VMTK's normals varies from " << lo << " to " << hi << " degrees";
  }
}

}  // namespace
}  // namespace tc
