// Straight runs of an axis and the point nearest to lines: known shapes.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "model/extraction/axis_lines.h"

namespace tc {
namespace {

// Points every 0.5 mm along x for 5 mm, then along y for 5 mm (an L).
std::vector<glm::dvec3> lShape() {
  std::vector<glm::dvec3> pts;
  for (int k = 0; k <= 10; ++k) pts.push_back({0.5 * k, 0, 0});
  for (int k = 1; k <= 10; ++k) pts.push_back({5, 0.5 * k, 0});
  return pts;
}

TEST(AxisLines, AStraightRunStopsAtTheBend) {
  const std::vector<glm::dvec3> pts = lShape();
  const auto run = straightRun(pts, {1.0, 100.0, 0.01});
  ASSERT_TRUE(run.has_value());
  EXPECT_NEAR(std::abs(run->direction.x), 1.0, 1e-9);
  EXPECT_NEAR(run->point.y, 0.0, 1e-9) << "none of the second leg's points";
  EXPECT_NEAR(run->point.x, 3.0, 1e-9) << "the centroid of x = 1 .. 5";
}

TEST(AxisLines, AStraightRunFromPastTheBendIsTheSecondLeg) {
  const std::vector<glm::dvec3> pts = lShape();
  const auto run = straightRun(pts, {5.5, 2.0, 0.01});
  ASSERT_TRUE(run.has_value());
  EXPECT_NEAR(std::abs(run->direction.y), 1.0, 1e-9);
  EXPECT_NEAR(run->point.y, 1.5, 1e-9) << "y = 0.5 .. 2.5: at most 2 mm long";
}

TEST(AxisLines, TooFewPointsPastTheSkipGiveNoRun) {
  const std::vector<glm::dvec3> pts = lShape();
  EXPECT_FALSE(straightRun(pts, {9.8, 2.0, 0.01}).has_value());
  EXPECT_FALSE(straightRun(std::vector<glm::dvec3>{{0, 0, 0}}, {0.0, 2.0, 0.01}).has_value());
}

TEST(AxisLines, NearestToLinesIsWhereTheyCrossOrNoneWhenParallel) {
  const glm::dvec3 at(1, 2, 3);
  const std::vector<AxisLine> crossing{{at + glm::dvec3(4, 0, 0), {1, 0, 0}}, {at - glm::dvec3(0, 2, 2), glm::normalize(glm::dvec3(0, 1, 1))},
                                       {at + glm::dvec3(0, 0, 7), {0, 0, 1}}};
  const auto p = nearestToLines(crossing);
  ASSERT_TRUE(p.has_value());
  EXPECT_LE(glm::distance(*p, at), 1e-9);
  // Two skew lines: the midpoint of their common perpendicular.
  const auto skew = nearestToLines(std::vector<AxisLine>{{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 2}, {0, 1, 0}}});
  ASSERT_TRUE(skew.has_value());
  EXPECT_LE(glm::distance(*skew, glm::dvec3(0, 0, 1)), 1e-9);
  EXPECT_FALSE(nearestToLines(std::vector<AxisLine>{{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}}}).has_value());
}

TEST(AxisLines, NaNPointsGiveNoLineAndNaNLinesNoPoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<glm::dvec3> pts{{0, 0, 0}, {nan, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_FALSE(straightRun(pts, {0.0, 10.0, 0.01}).has_value());
  EXPECT_FALSE(nearestToLines(std::vector<AxisLine>{{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {nan, 1, 0}}}).has_value());
}

}  // namespace
}  // namespace tc
