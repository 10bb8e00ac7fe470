// A key pressed and released before a frame has seen it still reaches ImGui for one frame; a
// release after a frame has seen the press goes through at once.
#include "ui/held_key_releases.h"

#include <gtest/gtest.h>

namespace tc {
namespace {

constexpr int kEnter = 257;

TEST(HeldKeyReleases, AReleaseBeforeAnyFrameSawThePressWaitsOneFrame) {
  HeldKeyReleases h;
  h.pressed(kEnter);
  EXPECT_TRUE(h.hold({kEnter, 36, 0}));
  const auto out = h.frameDrawn();  // that frame saw the key down
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].key, kEnter);
  EXPECT_EQ(out[0].scancode, 36);
  EXPECT_TRUE(h.frameDrawn().empty()) << "handed over once";
}

TEST(HeldKeyReleases, AReleaseAfterAFrameGoesThroughAtOnce) {
  HeldKeyReleases h;
  h.pressed(kEnter);
  EXPECT_TRUE(h.frameDrawn().empty());
  EXPECT_FALSE(h.hold({kEnter, 36, 0}));
  EXPECT_FALSE(h.hold({'A', 38, 0})) << "a key never pressed here (pressed before the window had focus)";
}

TEST(HeldKeyReleases, PressedAgainBeforeTheFrameTheKeyStaysDown) {
  HeldKeyReleases h;
  h.pressed(kEnter);
  EXPECT_TRUE(h.hold({kEnter, 36, 0}));
  h.pressed(kEnter);  // still held at the frame: no release goes out
  EXPECT_TRUE(h.frameDrawn().empty());
  EXPECT_FALSE(h.hold({kEnter, 36, 0}));
}

}  // namespace
}  // namespace tc
