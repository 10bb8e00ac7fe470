// Where one vessel passes in front of another, the paper's nearest-vessel rule samples only the
// front vessel's interval, which at its silhouette grazes the wall: the back vessel shows a dark
// arc there. Through every vessel, no pixel is darker than either vessel's own MIP, and the
// pixel is named after the vessel that shows.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "model/tree_rasterizer.h"
#include "render_fixtures.h"
#include "renderer/frame_renderer.h"
#include "renderer/view_defaults.h"

namespace tc {
namespace {

// A thin vessel (radius 1 mm, along x at y = -6) crossing in front of a wide one (radius 3 mm,
// along z at y = +6), seen along +y.
struct Crossing {
  Scene scene;
  Camera camera;
  Crossing() {
    scene.tree = test::treeOf({test::straight(1, {-15, -6, 0}, {15, -6, 0}, 16, 1.0), test::straight(2, {0, 6, -15}, {0, 6, 15}, 16, 3.0)});
    AngiogramStyle style;
    style.noiseSigma = 0;
    style.biasAmplitude = 0;
    scene.volume = volumeAround(scene.tree, 0.4, 3.0);
    rasterizeAngiogram(scene.volume, scene.tree, style);
    camera = defaultCamera(scene, 0, 0, 1.0, 20, 96, 96);
    camera.position = glm::dvec3(0, -90, 0);
    camera.focalPoint = glm::dvec3(0, 0, 0);
    camera.viewUp = glm::dvec3(0, 0, 1);
    camera.clipTo(sceneBounds(scene));
  }
  Frame render(RayVessels rule, std::vector<std::uint8_t> visible = {}) const {
    TilePool pool(2);
    FrameRenderer r(pool);
    ViewSettings v;
    v.sampling.vessels = rule;
    Frame f;
    r.render(scene, visible, camera, v, f);
    return f;
  }
};

float valueOr(const Frame& f, std::size_t i, float none) { return std::isnan(f.value[i]) ? none : f.value[i]; }

TEST(Seams, NoPixelDarkerThanEitherVesselsOwnMip) {
  const Crossing c;
  const double target = 0.02 * (c.scene.volume.storedMax - c.scene.volume.storedMin);  // the benchmark's p99 error target
  const Frame front = c.render(RayVessels::Every, {1, 0}), back = c.render(RayVessels::Every, {0, 1});
  for (RayVessels rule : {RayVessels::Every, RayVessels::Nearest}) {
    const Frame both = c.render(rule);
    int onBoth = 0, dark = 0, namedBack = 0, backShows = 0;
    for (std::size_t i = 0; i < both.value.size(); ++i) {
      if (std::isnan(back.value[i]) || std::isnan(front.value[i])) continue;  // only where the two overlap
      ++onBoth;
      const float own = std::max(front.value[i], back.value[i]);
      if (valueOr(both, i, -1.0f) < own - target) ++dark;
      if (back.value[i] > front.value[i] + target) {
        ++backShows;
        namedBack += both.vesselId[i] == 2;
      }
    }
    ASSERT_GT(onBoth, 100);
    ASSERT_GT(backShows, 50);
    if (rule == RayVessels::Every) {
      EXPECT_EQ(dark, 0) << "pixels darker than both vessels' own MIP";
      EXPECT_EQ(namedBack, backShows) << "where the back vessel shows, it is the one named";
    } else {
      // The paper's rule keeps the front vessel's interval: the seam this option brings back.
      EXPECT_GT(dark, 20) << "the nearest rule should show the front vessel's dark silhouette";
      EXPECT_EQ(namedBack, 0);
    }
  }
}

TEST(Seams, EveryVesselMatchesTheNearestRuleWhereOnlyOneVesselIsOnTheRay) {
  const Crossing c;
  const Frame every = c.render(RayVessels::Every), nearest = c.render(RayVessels::Nearest);
  const Frame front = c.render(RayVessels::Every, {1, 0}), back = c.render(RayVessels::Every, {0, 1});
  int alone = 0;
  for (std::size_t i = 0; i < every.value.size(); ++i) {
    if (std::isnan(front.value[i]) == std::isnan(back.value[i])) continue;  // none, or both
    ++alone;
    EXPECT_EQ(every.vesselId[i], nearest.vesselId[i]) << i;
    EXPECT_EQ(valueOr(every, i, -1), valueOr(nearest, i, -1)) << i;
    EXPECT_EQ(std::isnan(every.depthMm[i]), std::isnan(nearest.depthMm[i])) << i;
  }
  EXPECT_GT(alone, 500);
}

}  // namespace
}  // namespace tc
