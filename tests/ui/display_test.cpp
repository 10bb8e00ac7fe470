// The display pass: GLSL under OSMesa (and EGL when available) against the CPU fallback.
#include <cmath>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/frame_renderer.h"
#include "renderer/view_defaults.h"
#include "ui/display_pass.h"

namespace tc {
namespace {

// A phantom frame with every kind of pixel: background, grey, depth-cued, highlighted, and a
// vessel pixel without data.
Frame testFrame(DisplayOptions& d) {
  const Scene& s = test::smallPhantom();
  const Camera c = Camera::fitted(s.tree.bounds(true), 30, 20, 1.0, 20, 123, 97);
  TilePool pool(2);
  FrameRenderer r(pool);
  Frame f;
  r.render(s, {}, c, {}, f);
  d = defaultDisplay(s, c, NAN, NAN);
  autoWindowFromFrame(f, 0.01, 0.998, d);
  d.depthCue = true;
  for (std::size_t i = 0; i < f.vesselId.size(); ++i)
    if (f.vesselId[i] >= 0) {
      if (d.highlightVesselId < 0) d.highlightVesselId = f.vesselId[i];
      if (i % 37 == 0) f.value[i] = NAN;  // no image data under this vessel pixel
    }
  d.background[0] = 0.1f;
  d.background[2] = 0.2f;
  return f;
}

void expectWithinOneLevel(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  ASSERT_EQ(a.size(), b.size());
  int worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
  EXPECT_LE(worst, 1);
}

TEST(DisplayPass, OsMesaMatchesTheCpuWithinOneLevel) {
  DisplayOptions d;
  const Frame f = testFrame(d);
  std::string used;
  const auto gl = runDisplayPass(f, d, DisplayBackend::OsMesa, &used);
  ASSERT_EQ(used.rfind("osmesa", 0), 0u) << used;
  const auto cpu = runDisplayPass(f, d, DisplayBackend::Cpu);
  expectWithinOneLevel(gl, cpu);
  // Without depth cue and highlight too.
  d.depthCue = false;
  d.highlightVesselId = -1;
  expectWithinOneLevel(runDisplayPass(f, d, DisplayBackend::OsMesa), runDisplayPass(f, d, DisplayBackend::Cpu));
}

TEST(DisplayPass, FlowLinesBehindTheSamplesMatchTheCpu) {
  DisplayOptions d;
  Frame f = testFrame(d);
  // Lines over every third row: behind grey, colour-less, background and no-data pixels.
  f.lines.assign(4 * f.value.size(), 0.0f);
  for (int y = 0; y < f.height; y += 3)
    for (int x = 0; x < f.width; ++x) {
      float* l = &f.lines[4 * f.index(x, y)];
      l[0] = 0.9f, l[1] = 0.3f * static_cast<float>(x % 3), l[2] = 0.1f, l[3] = 1.0f;
    }
  for (bool front : {false, true}) {
    f.linesInFront = front;
    expectWithinOneLevel(runDisplayPass(f, d, DisplayBackend::OsMesa), runDisplayPass(f, d, DisplayBackend::Cpu));
  }
  // A colour frame too (its alpha covers the line).
  f.setColour(true);
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const float a = static_cast<float>(i % 5) / 4.0f;
    f.rgba[4 * i] = 0.5f * a, f.rgba[4 * i + 1] = 0.2f * a, f.rgba[4 * i + 2] = 0.7f * a, f.rgba[4 * i + 3] = a;
  }
  f.linesInFront = false;
  expectWithinOneLevel(runDisplayPass(f, d, DisplayBackend::OsMesa), runDisplayPass(f, d, DisplayBackend::Cpu));
}

TEST(DisplayPass, EglMatchesTheCpu) {
  // Mesa's EGL runs surfaceless on llvmpipe without a GPU, so CI must have it.
  DisplayOptions d;
  const Frame f = testFrame(d);
  std::string used;
  const auto gl = runDisplayPass(f, d, DisplayBackend::Egl, &used);
  ASSERT_EQ(used.rfind("egl", 0), 0u) << "EGL did not start: " << used;
  expectWithinOneLevel(gl, runDisplayPass(f, d, DisplayBackend::Cpu));
}

TEST(DisplayPass, RowsStartAtTheTop) {
  Frame f;
  f.resize(3, 2);
  f.value = {1000, 1000, 1000, 0, 0, 0};  // top row bright
  f.vesselId = {1, 1, 1, 1, 1, 1};
  DisplayOptions d;
  d.window = 1000;
  d.level = 500;
  for (DisplayBackend b : {DisplayBackend::OsMesa, DisplayBackend::Cpu}) {
    const auto rgb = runDisplayPass(f, d, b);
    EXPECT_EQ(rgb[0], 255);
    EXPECT_EQ(rgb[9], 0);
  }
}

}  // namespace
}  // namespace tc
