// The vessel views' geometry as properties: the straightened CPR keeps arc length, the stretched
// one the distances between path points, the cross-section shows the true area, slabs order
// min <= mean <= max, slices follow the radiological convention, and the picture is the same
// for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "model/input_error.h"
#include "model/phantom.h"
#include "model/stenosis_phantom.h"
#include "renderer/reformat/lumen_profile.h"
#include "renderer/reformat/reformat_picture.h"
#include "renderer/reformat/reformat_render.h"

namespace tc {
namespace {

const Scene& stenosis() {
  static const Scene s = makeStenosisPhantom({});
  return s;
}

const Scene& phantom() {
  static const Scene s = makePhantom({});
  return s;
}

// The phantom's longest root-to-leaf path: curved, through branch points.
const VesselPath& curvedPath() {
  static const VesselPath p = longestLeafPath(phantom().tree, {0.1, 0});
  return p;
}

ReformatImage render(const Scene& s, const ReformatLayout& l, SlabSettings slab = {}, int threads = 2) {
  TilePool pool(threads);
  ReformatImage image;
  renderReformat(s.volume, l, slab, pool, image);
  return image;
}

// The world point a pixel of a CPR samples.
glm::dvec3 worldOf(const ReformatLayout& l, double x, int row) {
  const ReformatRow& r = l.rows[static_cast<std::size_t>(row)];
  return r.originMm + x * l.pixelMm * r.across;
}

TEST(Reformat, StraightenedCprKeepsArcLength) {
  ReformatSettings s;
  s.view = ReformatView::Straightened;
  const VesselPath& path = curvedPath();
  const ReformatLayout l = layoutReformat(path, phantom().volume, s);
  double drawn = 0;
  for (std::size_t i = 1; i < l.pathPixels.size(); ++i) drawn += glm::distance(l.pathPixels[i], l.pathPixels[i - 1]) * l.pixelMm;
  EXPECT_NEAR(drawn, path.lengthMm(), 0.005 * path.lengthMm());
  // Each valid row samples the path's point at its arc length on the centre column.
  for (int y = 0; y < l.height; ++y) {
    const ReformatRow& r = l.rows[static_cast<std::size_t>(y)];
    if (!r.valid || r.arcMm < 0 || r.arcMm > path.lengthMm()) continue;
    ASSERT_LT(glm::distance(worldOf(l, 0.5 * l.width - 0.5, y), path.at(r.arcMm).positionMm), 1e-9);
    ASSERT_NEAR(glm::dot(r.across, path.at(r.arcMm).tangent), 0, 1e-9);
  }
}

TEST(Reformat, StretchedCprKeepsTheLengthsBetweenPathPoints) {
  ReformatSettings s;
  s.view = ReformatView::Stretched;
  s.angleDeg = 30;
  const VesselPath& path = curvedPath();
  const ReformatLayout l = layoutReformat(path, phantom().volume, s);
  ASSERT_EQ(l.pathPixels.size(), path.samples.size());
  for (std::size_t i = 1; i < path.samples.size(); ++i) {
    const double image = glm::distance(l.pathPixels[i], l.pathPixels[i - 1]) * l.pixelMm;
    const double world = glm::distance(path.samples[i].positionMm, path.samples[i - 1].positionMm);
    ASSERT_NEAR(image, world, 0.005 * world) << "between samples " << i - 1 << " and " << i;
  }
  // Every row's line passes through the path's point at the row's arc length.
  for (const ReformatRow& r : l.rows) {
    if (!r.valid) continue;
    const glm::dvec3 p = path.at(r.arcMm).positionMm;
    const glm::dvec3 onRow = r.originMm + glm::dot(p - r.originMm, r.across) * r.across;
    ASSERT_LT(glm::distance(onRow, p), 1e-6) << "at " << r.arcMm << " mm";
  }
}

// The lumen's width in each row of a straightened CPR, from the picture's values (pixels above
// the wall value), as a profile along the path.
std::vector<double> rowWidths(const ReformatImage& im, const ReformatLayout& l, double wall) {
  std::vector<double> w(static_cast<std::size_t>(im.height), 0);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) w[static_cast<std::size_t>(y)] += im.at(x, y) > wall ? l.pixelMm : 0;
  return w;
}

TEST(Reformat, StraightenedCprShowsTheStenosesAtTheirTrueDistances) {
  const Scene& sc = stenosis();
  const VesselPath path = pathAlongTree(sc.tree, {1, -1}, nullptr, {0.1, 0});
  ReformatSettings s;
  s.view = ReformatView::Straightened;
  s.height = 1024;
  const ReformatLayout l = layoutReformat(path, sc.volume, s);
  const ReformatImage im = render(sc, l);
  const std::vector<double> w = rowWidths(im, l, measureLumen(sc.volume, path).wallValue);
  // The narrowest row near each stenosis, refined by a parabola through its neighbours.
  const auto narrowestArc = [&](double near) {
    int best = -1;
    for (int y = 1; y + 1 < l.height; ++y)
      if (l.rows[static_cast<std::size_t>(y)].valid && std::abs(l.rows[static_cast<std::size_t>(y)].arcMm - near) < 3 && (best < 0 || w[static_cast<std::size_t>(y)] < w[static_cast<std::size_t>(best)]))
        best = y;
    const double a = w[static_cast<std::size_t>(best - 1)], b = w[static_cast<std::size_t>(best)], c = w[static_cast<std::size_t>(best + 1)];
    const double shift = a + c - 2 * b > 0 ? 0.5 * (a - c) / (a + c - 2 * b) : 0.0;
    return l.rows[static_cast<std::size_t>(best)].arcMm + shift * l.pixelMm;
  };
  EXPECT_NEAR(narrowestArc(60) - narrowestArc(20), 40.0, 0.2);
  int healthy = 0;
  while (l.rows[static_cast<std::size_t>(healthy)].arcMm < 30) ++healthy;
  EXPECT_NEAR(w[static_cast<std::size_t>(healthy)], 6.0, 0.3) << "the healthy width at 30 mm";
}

TEST(Reformat, CrossSectionShowsTheTrueArea) {
  const Scene& sc = stenosis();
  const VesselPath path = pathAlongTree(sc.tree, {1, -1}, nullptr, {0.1, 0});
  ReformatSettings s;
  s.view = ReformatView::Cross;
  s.cursorArcMm = 30;
  const ReformatLayout l = layoutReformat(path, sc.volume, s);
  const ReformatImage im = render(sc, l);
  const double wall = measureLumen(sc.volume, path).wallValue;
  double area = 0;
  for (float v : im.values) area += v > wall ? l.pixelMm * l.pixelMm : 0;
  EXPECT_NEAR(area, M_PI * 9, 0.02 * M_PI * 9);
  EXPECT_NEAR(glm::dot(l.planeNormal, path.at(30).tangent), 1, 1e-9);
}

TEST(Reformat, SlabModesOrderAndAThinSlabIsThePlane) {
  ReformatSettings s;
  s.view = ReformatView::Straightened;
  s.width = s.height = 128;
  const ReformatLayout l = layoutReformat(curvedPath(), phantom().volume, s);
  const ReformatImage plane = render(phantom(), l), mip = render(phantom(), l, {3.0, SlabMode::Mip}), mean = render(phantom(), l, {3.0, SlabMode::Mean}),
                      lo = render(phantom(), l, {3.0, SlabMode::Min});
  int compared = 0;
  for (std::size_t i = 0; i < plane.values.size(); ++i) {
    if (std::isnan(plane.values[i])) continue;
    ++compared;
    ASSERT_LE(lo.values[i], mean.values[i] + 1e-3);
    ASSERT_LE(mean.values[i], mip.values[i] + 1e-3);
    ASSERT_LE(lo.values[i], plane.values[i] + 1e-3);
    ASSERT_LE(plane.values[i], mip.values[i] + 1e-3);
  }
  EXPECT_GT(compared, 1000);
}

TEST(Reformat, SameForAnyThreadCount) {
  for (ReformatView v : {ReformatView::Cross, ReformatView::Stretched, ReformatView::Projected, ReformatView::Sagittal}) {
    ReformatSettings s;
    s.view = v;
    s.width = 200, s.height = 150;
    const ReformatLayout l = layoutReformat(curvedPath(), phantom().volume, s);
    const ReformatImage a = render(phantom(), l, {2.0, SlabMode::Mean}, 1), b = render(phantom(), l, {2.0, SlabMode::Mean}, 3);
    ASSERT_EQ(std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)), 0) << reformatViewName(v);
  }
}

TEST(Reformat, SlicesFollowTheRadiologicalConvention) {
  const auto axes = [](ReformatView v) {
    ReformatSettings s;
    s.view = v;
    const ReformatLayout l = layoutReformat(curvedPath(), phantom().volume, s);
    return std::string{orientationLetter(l.rightWorld), orientationLetter(l.downWorld)};
  };
  EXPECT_EQ(axes(ReformatView::Axial), "LP");     // the patient's left on the right, anterior up
  EXPECT_EQ(axes(ReformatView::Coronal), "LI");   // superior up
  EXPECT_EQ(axes(ReformatView::Sagittal), "PI");  // anterior on the left
}

TEST(Reformat, SlicePassesThroughTheCursor) {
  for (ReformatView v : {ReformatView::Axial, ReformatView::Coronal, ReformatView::Sagittal}) {
    ReformatSettings s;
    s.view = v;
    s.cursorArcMm = 12;
    const ReformatLayout l = layoutReformat(curvedPath(), phantom().volume, s);
    const glm::dvec3 c = curvedPath().at(12).positionMm;
    const glm::dvec2 px = planePixel(l, c);
    const int row = static_cast<int>(std::lround(px.y));
    ASSERT_GE(row, 0);
    ASSERT_LT(row, l.height);
    EXPECT_LT(glm::distance(worldOf(l, px.x, row), c), l.pixelMm) << reformatViewName(v);
    EXPECT_LT(glm::distance(l.cursorPixel, px), 1e-6);
  }
}

TEST(Reformat, OutsideTheVolumeIsNotANumber) {
  ReformatSettings s;
  s.view = ReformatView::Cross;
  s.halfWidthMm = 200;  // far wider than the volume
  s.width = s.height = 64;
  const ReformatLayout l = layoutReformat(curvedPath(), phantom().volume, s);
  const ReformatImage im = render(phantom(), l);
  EXPECT_TRUE(std::isnan(im.at(0, 0)));
  EXPECT_FALSE(std::isnan(im.at(static_cast<int>(std::lround(l.cursorPixel.x)), static_cast<int>(std::lround(l.cursorPixel.y))))) << "the vessel itself";
}

TEST(Reformat, BadSettingsThrow) {
  ReformatSettings s;
  s.width = 0;
  EXPECT_THROW(layoutReformat(curvedPath(), phantom().volume, s), InputError);
  s.width = 64, s.slabMm = -1;
  EXPECT_THROW(layoutReformat(curvedPath(), phantom().volume, s), InputError);
  s.slabMm = 0, s.angleDeg = NAN;
  EXPECT_THROW(layoutReformat(curvedPath(), phantom().volume, s), InputError);
  EXPECT_THROW(layoutReformat(VesselPath{}, phantom().volume, {}), InputError);
}

}  // namespace
}  // namespace tc
