// The window draws while something changes and for a few frames after, and not at all when
// nothing does: a wake from any thread, pending work or a text field with the keyboard each
// keep it drawing.
#include "ui/redraw_gate.h"

#include <gtest/gtest.h>

#include <thread>

namespace tc {
namespace {

// How many of the next `passes` passes draw.
int drawnOf(RedrawGate& g, int passes, bool busy = false, bool typing = false) {
  int drawn = 0;
  for (int k = 0; k < passes; ++k) drawn += g.shouldDraw(busy, typing) ? 1 : 0;
  return drawn;
}

TEST(RedrawGate, AnIdleWindowStopsDrawingOnceItHasSettled) {
  RedrawGate g;
  EXPECT_EQ(drawnOf(g, 100), RedrawGate::kSettleFrames) << "the first frames, then nothing";
  EXPECT_EQ(drawnOf(g, 100), 0);
}

TEST(RedrawGate, EachWakeDrawsTheSettlingFramesAgain) {
  RedrawGate g;
  drawnOf(g, 10);
  g.wake();
  EXPECT_TRUE(g.shouldDraw(false, false));
  g.wake();  // a second event while settling starts the count again
  EXPECT_EQ(drawnOf(g, 100), RedrawGate::kSettleFrames);
}

TEST(RedrawGate, PendingWorkAndTypingKeepItDrawing) {
  RedrawGate g;
  drawnOf(g, 10);
  EXPECT_EQ(drawnOf(g, 50, true, false), 50);
  EXPECT_EQ(drawnOf(g, 50, false, true), 50);
  EXPECT_EQ(drawnOf(g, 50), 0) << "nothing woke it meanwhile";
}

TEST(RedrawGate, AWakeFromTheRenderThreadIsSeen) {
  RedrawGate g;
  drawnOf(g, 10);
  std::thread([&] { g.wake(); }).join();
  EXPECT_EQ(drawnOf(g, 100), RedrawGate::kSettleFrames);
}

}  // namespace
}  // namespace tc
