// Orientation and scale for known cameras: the letters at each edge, the marker's arms, the
// scale bar's length at the focal plane, and the burn-in drawing where it says.
#include <cmath>

#include <gtest/gtest.h>

#include "renderer/annotations.h"

namespace tc {
namespace {

// Looking from `eye` towards the origin with `up`, 400x300, 30 degrees.
Camera cameraFrom(glm::dvec3 eye, glm::dvec3 up) {
  Camera c;
  c.position = eye;
  c.focalPoint = glm::dvec3(0);
  c.viewUp = up;
  c.viewAngleDeg = 30;
  c.width = 400;
  c.height = 300;
  return c;
}

TEST(Annotations, EdgeLettersOfTheStandardViews) {
  // Anterior view (eye in front, at -y in LPS): the patient's right is on the image's left.
  EdgeLabels e = edgeLabels(cameraFrom({0, -100, 0}, {0, 0, 1}));
  EXPECT_EQ(e.left, "R");
  EXPECT_EQ(e.right, "L");
  EXPECT_EQ(e.top, "S");
  EXPECT_EQ(e.bottom, "I");
  // From the patient's left (+x), head up: anterior on the image's left.
  e = edgeLabels(cameraFrom({100, 0, 0}, {0, 0, 1}));
  EXPECT_EQ(e.left, "A");
  EXPECT_EQ(e.right, "P");
  // From above the head (superior), anterior up: as if standing behind the head, the patient's
  // right is on the image's right (the radiological axial view is from the feet: the mirror).
  e = edgeLabels(cameraFrom({0, 0, 100}, {0, -1, 0}));
  EXPECT_EQ(e.top, "A");
  EXPECT_EQ(e.bottom, "P");
  EXPECT_EQ(e.left, "L");
  EXPECT_EQ(e.right, "R");
  // From the feet (inferior), anterior up: the radiological convention, right on the left.
  e = edgeLabels(cameraFrom({0, 0, -100}, {0, -1, 0}));
  EXPECT_EQ(e.left, "R");
  EXPECT_EQ(e.right, "L");
  // Turned 45 degrees about the vertical: two letters.
  e = edgeLabels(cameraFrom({70.7, -70.7, 0}, {0, 0, 1}));
  EXPECT_EQ(e.right.size(), 2u);
  EXPECT_EQ(directionLetters({0, 0, 0}), "");
  EXPECT_EQ(directionLetters({-1, 0.1, 0}), "R");
  EXPECT_EQ(directionLetters({1, -1, 0}), "LA");
}

TEST(Annotations, TheStandardViewsFromAboveAndBelowPutAnteriorAtTheTop) {
  Bounds b;
  b.add({-10, -10, -10});
  b.add({10, 10, 10});
  for (const double elevation : {90.0, -90.0}) {
    const EdgeLabels e = edgeLabels(Camera::fitted(b, 0, elevation, 1, 30, 300, 300, false));
    EXPECT_EQ(e.top, "A") << elevation;
    EXPECT_EQ(e.bottom, "P") << elevation;
  }
  EXPECT_EQ(edgeLabels(Camera::fitted(b, 0, 0, 1, 30, 300, 300, false)).top, "S");
}

TEST(Annotations, MarkerArmsPointAlongTheScreen) {
  const AxisMarker m = axisMarker(cameraFrom({0, -100, 0}, {0, 0, 1}));
  EXPECT_NEAR(m.left.x, 1.0, 1e-9);  // patient left: image right
  EXPECT_NEAR(m.superior.y, -1.0, 1e-9);  // up, y down on screen
  EXPECT_NEAR(glm::length(m.posterior), 0.0, 1e-9);  // along the view
}

TEST(Annotations, ScaleBarIsTrueAtTheFocalPlane) {
  Camera c = cameraFrom({0, -100, 0}, {0, 0, 1});
  const ScaleBar b = scaleBar(c, 80);
  // 300 px span 2 * 100 * tan(15 deg) = 53.6 mm: 0.179 mm per px, 80 px = 14.3 mm -> 10 mm.
  EXPECT_EQ(b.lengthMm, 10.0);
  EXPECT_NEAR(b.lengthPx, 10.0 / (2 * 100 * std::tan(15 * M_PI / 180) / 300), 1.0);
  EXPECT_EQ(b.label, "10 mm");
  c.parallel = true;
  c.parallelScale = 150;  // half height 150 mm: 1 mm per px
  EXPECT_EQ(scaleBar(c, 80).lengthMm, 50.0);
  EXPECT_EQ(scaleBar(c, 80).lengthPx, 50);
  EXPECT_EQ(scaleBar(c, 0).lengthPx, 0);
}

TEST(Annotations, BurnInDrawsAtTheEdgesAndLeavesTheMiddle) {
  const Camera c = cameraFrom({0, -100, 0}, {0, 0, 1});
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(c.width) * c.height * 3, 0);
  DisplayOptions d;
  d.depthCue = true;
  d.depthNearMm = 80;
  d.depthFarMm = 120;
  burnAnnotations(rgb, c, d, {"phantom", "W 400 L 900"});
  const auto lit = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += rgb[3 * (static_cast<std::size_t>(y) * c.width + x)] > 0;
    return n;
  };
  EXPECT_GT(lit(190, 0, 210, 20), 0) << "top letter";
  EXPECT_GT(lit(0, 140, 20, 160), 0) << "left letter";
  EXPECT_GT(lit(380, 140, 400, 160), 0) << "right letter";
  EXPECT_GT(lit(0, 260, 100, 300), 0) << "scale bar";
  EXPECT_GT(lit(340, 240, 400, 300), 0) << "marker";
  EXPECT_GT(lit(0, 10, 100, 40), 0) << "text lines";
  EXPECT_GT(lit(360, 30, 400, 130), 0) << "depth legend";
  EXPECT_EQ(lit(120, 100, 280, 200), 0) << "the middle of the image stays clear";
}

}  // namespace
}  // namespace tc
