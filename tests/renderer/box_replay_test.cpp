// Cine playback's block casts: a frame replayed from the kept cast equals the same frame cast
// afresh, bit for bit, whatever the rays' ends; anything else that changes casts afresh.
#include <cstring>
#include <limits>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "flow_fixtures.h"
#include "model/flow/tmip.h"
#include "model/transfer_presets.h"
#include "renderer/frame_renderer.h"
#include "renderer/view_defaults.h"

namespace tc {
namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool sameFrames(const Frame& a, const Frame& b) {
  return sameBits(a.value, b.value) && sameBits(a.depthMm, b.depthMm) && sameBits(a.vesselId, b.vesselId) && sameBits(a.pointId, b.pointId) &&
         sameBits(a.rgba, b.rgba);
}

struct PlaybackScene {
  Scene s;
  Camera camera;
  TilePool pool{2};
  PlaybackScene() {
    const FlowPhantom& p = test::flowPhantom();
    s.volume = temporalMaximum(p.field.grid, p.magnitude);
    camera = defaultCamera(s, 0, 30, 1.0, 20, 120, 96);
  }
  // Ends for every pixel: none (infinity), none (NaN), or anywhere from before the volume to past it.
  std::vector<float> rayEnds(unsigned seed) const {
    std::mt19937 g(seed);
    const double far = camera.distance() + 2 * glm::length(s.volume.worldFromIndex(glm::dvec3(s.volume.dims[0], s.volume.dims[1], s.volume.dims[2])) - s.volume.originMm);
    std::uniform_real_distribution<double> depth(0.0, far), pick(0.0, 1.0);
    std::vector<float> ends(static_cast<std::size_t>(camera.width * camera.height));
    for (float& e : ends) {
      const double u = pick(g);
      e = u < 0.3 ? std::numeric_limits<float>::infinity() : u < 0.35 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(depth(g));
    }
    return ends;
  }
};

ViewSettings loopbackView(const Scene& s, Compositing mode) {
  ViewSettings v;
  v.path = RenderPath::Block;
  v.mode.compositing = mode;
  v.mode.loopback.enabled = true;
  v.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
  return v;
}

// Frames of one still view with changing ray ends, from one renderer, against each cast by a
// fresh one.
void expectReplaysMatch(PlaybackScene& p, const ViewSettings& view, const char* what, std::size_t budget = 0) {
  FrameRenderer kept(p.pool);
  if (budget) kept.setReplayBudget(budget);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<float> ends = p.rayEnds(seed);
    Frame replayed, fresh;
    const RenderStats st = kept.render(p.s, {}, p.camera, view, replayed, ends);
    FrameRenderer once(p.pool);
    once.render(p.s, {}, p.camera, view, fresh, ends);
    EXPECT_TRUE(sameFrames(replayed, fresh)) << what << ", frame " << seed;
    if (seed >= 3 && !budget) {
      EXPECT_EQ(st.cast.samples, 0u) << what << ", frame " << seed << " was replayed";
    }
    if (seed >= 3 && budget) {
      EXPECT_GT(st.cast.samples, 0u) << what << ", frame " << seed << ": some pixels cast afresh";
      // The states within twice the budget (a store may reserve up to twice what it holds), the
      // pixels' records besides.
      EXPECT_LE(kept.replayBytes(), 2 * budget + ends.size() * sizeof(BoxReplay::Pixel) + (std::size_t{64} << 10)) << what;
    }
  }
}

TEST(BoxReplay, ReplayedFramesEqualFreshOnesWhateverTheRayEnds) {
  PlaybackScene p;
  expectReplaysMatch(p, loopbackView(p.s, Compositing::Dvr), "DVR, the median as the structure");
  expectReplaysMatch(p, loopbackView(p.s, Compositing::Mip), "MIP, the median as the structure");
  ViewSettings thick = loopbackView(p.s, Compositing::Dvr);
  thick.mode.loopback.minThicknessMm = 3.0;
  expectReplaysMatch(p, thick, "DVR, thin structures culled");
  ViewSettings masked = loopbackView(p.s, Compositing::Dvr);
  const FlowPhantom& ph = test::flowPhantom();
  masked.mode.loopback.mask = std::make_shared<const Volume>(temporalMaximum(ph.field.grid, {std::vector<float>(ph.lumen.begin(), ph.lumen.end())}));
  expectReplaysMatch(p, masked, "DVR, the lumen mask as the structure");
  expectReplaysMatch(p, loopbackView(p.s, Compositing::Dvr), "DVR, a store too small for every pixel", 64 << 10);
}

TEST(BoxReplay, AChangedViewIsCastAfresh) {
  PlaybackScene p;
  ViewSettings view = loopbackView(p.s, Compositing::Dvr);
  FrameRenderer kept(p.pool);
  const std::vector<float> ends = p.rayEnds(7);
  Frame f;
  for (int k = 0; k < 3; ++k) kept.render(p.s, {}, p.camera, view, f, ends);  // kept and replayed
  const auto expectFresh = [&](const Camera& c, const ViewSettings& v, const char* what) {
    Frame replayed, fresh;
    kept.render(p.s, {}, c, v, replayed, ends);
    FrameRenderer once(p.pool);
    once.render(p.s, {}, c, v, fresh, ends);
    EXPECT_TRUE(sameFrames(replayed, fresh)) << what;
  };
  Camera turned = p.camera;
  turned.position += glm::dvec3(3.0, 0.0, 0.0);
  expectFresh(turned, view, "the camera moved");
  expectFresh(p.camera, view, "the camera back");
  ViewSettings brighter = view;
  TransferFunction tf = *view.mode.transferFunction;
  for (auto& point : tf.points) point.opacity = std::min(1.0f, 2.0f * point.opacity);
  brighter.mode.transferFunction = std::make_shared<const TransferFunction>(tf);
  expectFresh(p.camera, brighter, "another transfer function");
  ViewSettings nearer = view;
  nearer.mode.loopback.distanceMm = 0.5;
  expectFresh(p.camera, nearer, "another loopback distance");
  ViewSettings finer = view;
  finer.sampling.stepVoxels = 0.25;
  expectFresh(p.camera, finer, "another step");
}

}  // namespace
}  // namespace tc
