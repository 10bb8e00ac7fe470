// Golden images: the built-in phantom and the real aorta pair, selective and block, with and
// without depth cue, with a hidden subtree, and in every rendering mode (the automatic
// transfer function of each scene). Per-pixel tolerance: 99.5% of channel values
// within 2 grey levels of the golden. Regenerate with TUBECAST_UPDATE_GOLDEN=1 (then look at
// them before committing).
#include <cstdlib>
#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "model/flow/flow_phantom.h"
#include "model/flow/particles.h"
#include "model/flow/tmip.h"
#include "renderer/lines/line_frame.h"
#include "renderer/lines/line_raster.h"

#include "model/scene_loader.h"
#include "renderer/frame_renderer.h"
#include "model/transfer_presets.h"
#include "renderer/view_defaults.h"
#include "model/visibility.h"
#include "model/lumen_section.h"
#include "renderer/reformat/lumen_profile.h"
#include "renderer/reformat/reformat_picture.h"
#include "flow_fixtures.h"
#include "test_paths.h"

namespace tc {
namespace {

const std::string kGoldenDir = std::string(TUBECAST_SOURCE_DIR) + "/tests/golden/";

const Scene& phantom() {
  static const Scene s = loadScene({}).scene;
  return s;
}

const Scene& aorta() {
  static const Scene s = [] {
    SceneRequest r;
    r.volumePath = test::dataPath("vmtk-aorta-cta/aorta.mha");
    r.treePath = test::dataPath("vmtk-aorta-cta/aorta-centerline-branches.vtp");
    r.frame = TubesFrame::Ras;
    return loadScene(r).scene;
  }();
  return s;
}

struct GoldenCase {
  const char* name;
  const Scene& (*scene)();
  RenderPath path;
  bool depthCue;
  bool hideLargestBranch;
  double elevation;
  Compositing mode = Compositing::Mip;
  bool loopback = false, shading = false, preIntegrated = false;
};

// Hides the first root's branch with the largest subtree: a change the eye sees.
void hideLargestBranch(const VesselTree& t, Visibility& vis) {
  int best = -1;
  for (int r : t.roots()) {
    for (int c : t.children(r))
      if (best < 0 || t.subtree(c).size() > t.subtree(best).size()) best = c;
    if (best >= 0) break;
  }
  if (best >= 0) vis.hideSubtree(t, best);
}

std::shared_ptr<const TransferFunction> functionFor(const Scene& s) {
  return std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
}

std::vector<std::uint8_t> render(const GoldenCase& g) {
  const Scene& s = g.scene();
  const Camera camera = defaultCamera(s, 30, g.elevation, 1.0, 20, 160, 160);
  Visibility vis(s.tree);
  if (g.hideLargestBranch) hideLargestBranch(s.tree, vis);
  TilePool pool(2);
  FrameRenderer renderer(pool);
  ViewSettings view;
  view.path = g.path;
  view.mode.compositing = g.mode;
  view.mode.loopback.enabled = g.loopback;
  view.mode.shading = g.shading;
  view.mode.preIntegrated = g.preIntegrated;
  if (compositesColour(g.mode)) view.mode.transferFunction = functionFor(s);
  Frame f;
  renderer.render(s, vis.mask(), camera, view, f);
  DisplayOptions d = displayForFrame(s, camera, f, g.path == RenderPath::Selective, NAN, NAN);
  d.depthCue = g.depthCue;
  return displayFrame(f, d);
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

void expectMatchesGolden(const std::string& name, const std::vector<std::uint8_t>& rgb, int width, int height) {
  const std::string path = kGoldenDir + name + ".png";
  if (std::getenv("TUBECAST_UPDATE_GOLDEN")) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
    out->close();
    std::printf("wrote %s\n", path.c_str());  // and compare it below, as always
  }
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << "missing golden " << path << " (run with TUBECAST_UPDATE_GOLDEN=1)";
  ASSERT_EQ(in->spec().width, width);
  ASSERT_EQ(in->spec().height, height);
  std::vector<std::uint8_t> golden(rgb.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, golden.data()));
  std::size_t off = 0;
  int worst = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const int d = std::abs(int(rgb[i]) - int(golden[i]));
    off += d > 2;
    worst = std::max(worst, d);
  }
  EXPECT_LE(off * 200, rgb.size()) << off << " channel values differ by more than 2 (worst " << worst << ") from " << path;
}

TEST_P(Golden, MatchesWithinTolerance) {
  const GoldenCase& g = GetParam();
  expectMatchesGolden(g.name, render(g), 160, 160);
}

INSTANTIATE_TEST_SUITE_P(Images, Golden,
                         ::testing::Values(GoldenCase{"phantom_selective", phantom, RenderPath::Selective, false, false, 20},
                                           GoldenCase{"phantom_selective_depth", phantom, RenderPath::Selective, true, false, 20},
                                           GoldenCase{"phantom_block", phantom, RenderPath::Block, false, false, 20},
                                           GoldenCase{"phantom_block_depth", phantom, RenderPath::Block, true, false, 20},
                                           GoldenCase{"phantom_hidden_subtree", phantom, RenderPath::Selective, false, true, 20},
                                           GoldenCase{"aorta_selective", aorta, RenderPath::Selective, false, false, 80},
                                           GoldenCase{"aorta_block", aorta, RenderPath::Block, false, false, 80},
                                           GoldenCase{"aorta_selective_depth", aorta, RenderPath::Selective, true, false, 80},
                                           GoldenCase{"aorta_block_depth", aorta, RenderPath::Block, true, false, 80},
                                           GoldenCase{"aorta_hidden_subtree", aorta, RenderPath::Selective, false, true, 80},
                                           GoldenCase{"phantom_cvp", phantom, RenderPath::Selective, false, false, 20, Compositing::Cvp},
                                           GoldenCase{"phantom_dvr", phantom, RenderPath::Selective, false, false, 20, Compositing::Dvr},
                                           GoldenCase{"phantom_dvr_shaded", phantom, RenderPath::Selective, false, false, 20, Compositing::Dvr, false, true},
                                           GoldenCase{"phantom_dvr_preintegrated", phantom, RenderPath::Selective, false, false, 20, Compositing::Dvr, false, false, true},
                                           GoldenCase{"phantom_mida", phantom, RenderPath::Selective, false, false, 20, Compositing::Mida},
                                           GoldenCase{"phantom_peel", phantom, RenderPath::Selective, false, false, 20, Compositing::Peel},
                                           GoldenCase{"phantom_loopback_dvr", phantom, RenderPath::Selective, false, false, 20, Compositing::Dvr, true},
                                           GoldenCase{"phantom_loopback_mip", phantom, RenderPath::Selective, false, false, 20, Compositing::Mip, true},
                                           GoldenCase{"phantom_block_cvp", phantom, RenderPath::Block, false, false, 20, Compositing::Cvp},
                                           GoldenCase{"phantom_block_dvr", phantom, RenderPath::Block, false, false, 20, Compositing::Dvr},
                                           GoldenCase{"phantom_block_mida", phantom, RenderPath::Block, false, false, 20, Compositing::Mida},
                                           GoldenCase{"phantom_block_peel", phantom, RenderPath::Block, false, false, 20, Compositing::Peel},
                                           GoldenCase{"phantom_block_loopback_mip", phantom, RenderPath::Block, false, false, 20, Compositing::Mip, true},
                                           GoldenCase{"aorta_cvp", aorta, RenderPath::Selective, false, false, 80, Compositing::Cvp},
                                           GoldenCase{"aorta_dvr", aorta, RenderPath::Selective, false, false, 80, Compositing::Dvr},
                                           GoldenCase{"aorta_dvr_shaded", aorta, RenderPath::Selective, false, false, 80, Compositing::Dvr, false, true},
                                           GoldenCase{"aorta_mida", aorta, RenderPath::Selective, false, false, 80, Compositing::Mida},
                                           GoldenCase{"aorta_peel", aorta, RenderPath::Selective, false, false, 80, Compositing::Peel},
                                           GoldenCase{"aorta_loopback_dvr", aorta, RenderPath::Selective, false, false, 80, Compositing::Dvr, true},
                                           GoldenCase{"aorta_block_dvr", aorta, RenderPath::Block, false, false, 80, Compositing::Dvr, false, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// The vessel views: each view of the scene's longest root-to-leaf path, the cursor half way,
// with its overlays (path, cursor, lumen outline, orientation letters, scale bar).
struct ViewCase {
  const char* name;
  const Scene& (*scene)();
  ReformatView view;
};

std::vector<std::uint8_t> renderView(const ViewCase& c) {
  const Scene& s = c.scene();
  const VesselPath path = longestLeafPath(s.tree, {0.25, 0});
  ReformatSettings settings;
  settings.view = c.view, settings.width = settings.height = 160, settings.cursorArcMm = 0.5 * path.lengthMm();
  const ReformatLayout layout = layoutReformat(path, s.volume, settings);
  TilePool pool(2);
  ReformatImage image;
  renderReformat(s.volume, layout, {}, pool, image);
  ReformatOverlays overlays;
  const LumenProfile profile = measureLumen(s.volume, path);
  if (c.view == ReformatView::Cross) {
    const PathSample p = path.at(layout.cursorArcMm);
    overlays.lumenHits = wallHits(s.volume, p.positionMm, layout.rightWorld, layout.downWorld, {32, profile.wallValue, 3 * p.radiusMm + 1, 0.05});
  }
  Picture picture;
  drawReformat(image, layout, defaultWindow(s.volume, path), overlays, picture);
  return picture.rgb;
}

class ViewGolden : public ::testing::TestWithParam<ViewCase> {};

TEST_P(ViewGolden, MatchesWithinTolerance) { expectMatchesGolden(GetParam().name, renderView(GetParam()), 160, 160); }

INSTANTIATE_TEST_SUITE_P(
    Views, ViewGolden,
    ::testing::Values(ViewCase{"phantom_view_cross", phantom, ReformatView::Cross}, ViewCase{"phantom_view_straightened", phantom, ReformatView::Straightened},
                      ViewCase{"phantom_view_stretched", phantom, ReformatView::Stretched}, ViewCase{"phantom_view_projected", phantom, ReformatView::Projected},
                      ViewCase{"phantom_view_axial", phantom, ReformatView::Axial}, ViewCase{"phantom_view_coronal", phantom, ReformatView::Coronal},
                      ViewCase{"phantom_view_sagittal", phantom, ReformatView::Sagittal}, ViewCase{"aorta_view_cross", aorta, ReformatView::Cross},
                      ViewCase{"aorta_view_straightened", aorta, ReformatView::Straightened}, ViewCase{"aorta_view_stretched", aorta, ReformatView::Stretched},
                      ViewCase{"aorta_view_projected", aorta, ReformatView::Projected}, ViewCase{"aorta_view_axial", aorta, ReformatView::Axial},
                      ViewCase{"aorta_view_coronal", aorta, ReformatView::Coronal}, ViewCase{"aorta_view_sagittal", aorta, ReformatView::Sagittal}),
    [](const auto& info) { return std::string(info.param.name); });

// Flow: the flow phantom's path lines at phase 5 inside the TMIP of its magnitude images (block
// path), without loopback (the near wall covers them), with it (DVR and MIP), and drawn in front.
struct FlowCase {
  const char* name;
  Compositing mode;
  bool loopback, inFront;
};

std::vector<std::uint8_t> renderFlow(const FlowCase& c) {
  const FlowPhantom& ph = test::flowPhantom();
  Scene s;
  s.volume = temporalMaximum(ph.field.grid, ph.magnitude);
  ParticleOptions po;
  po.count = 600;
  ParticleSystem particles(ph.field, FlowMask(ph.field.grid, ph.lumen), po, 5 * ph.field.phaseMs - po.trailMs);
  particles.advanceTo(5 * ph.field.phaseMs);
  FlowLines lines;
  particles.trails(lines);
  const Camera camera = defaultCamera(s, 0, 60, 1.0, 20, 160, 160);
  TilePool pool(2);
  LineImage image;
  LineStyle style;
  style.colour = LineColour::Class;
  rasterizeLines(lines, camera, style, pool, image);
  FrameRenderer renderer(pool);
  ViewSettings view;
  view.path = RenderPath::Block;
  view.mode.compositing = c.mode;
  view.mode.loopback.enabled = c.loopback;
  view.mode.transferFunction = functionFor(s);
  Frame f;
  renderer.render(s, {}, camera, view, f, c.inFront ? std::span<const float>() : std::span<const float>(image.depthMm));
  attachLines(image, c.inFront, f);
  return displayFrame(f, displayForFrame(s, camera, f, false, NAN, NAN));
}

class FlowGolden : public ::testing::TestWithParam<FlowCase> {};

TEST_P(FlowGolden, MatchesWithinTolerance) { expectMatchesGolden(GetParam().name, renderFlow(GetParam()), 160, 160); }

INSTANTIATE_TEST_SUITE_P(Flow, FlowGolden,
                         ::testing::Values(FlowCase{"flow_dvr", Compositing::Dvr, false, false}, FlowCase{"flow_loopback_dvr", Compositing::Dvr, true, false},
                                           FlowCase{"flow_loopback_mip", Compositing::Mip, true, false}, FlowCase{"flow_mip_lines_in_front", Compositing::Mip, false, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tc
