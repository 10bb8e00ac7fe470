// The window's keys and drags as actions on the view state, without a window.
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "renderer/view_defaults.h"

#include "render_fixtures.h"
#include "ui/input_actions.h"

namespace tc {
namespace {

struct Fixture {
  const Scene& scene = test::smallPhantom();
  ViewerState st;
  Fixture() { st.reset(scene, 200, 150); }
};

TEST(InputActions, KeysMapToTheirActions) {
  EXPECT_EQ(actionForKey({'R'}), ViewerAction::ResetView);
  EXPECT_EQ(actionForKey({'H'}), ViewerAction::HideSelected);
  EXPECT_EQ(actionForKey({'S'}), ViewerAction::Screenshot);
  EXPECT_EQ(actionForKey({'S', false, false, true}), ViewerAction::WindowScreenshot);
  EXPECT_EQ(actionForKey({'Z', true}), ViewerAction::Undo);
  EXPECT_EQ(actionForKey({'Q', true}), ViewerAction::Quit);
  EXPECT_EQ(actionForKey({'R', true}), ViewerAction::None) << "Ctrl+R is not R";
  EXPECT_EQ(actionForKey({'H', false, true}), ViewerAction::None) << "Alt+key is the window manager's";
  EXPECT_EQ(actionForKey({']'}), ViewerAction::MarginUp);
  EXPECT_EQ(actionForKey({'3'}), ViewerAction::ViewSideBySide);
  EXPECT_EQ(actionForKey({kKeyEscape}), ViewerAction::ClearSelection);
  EXPECT_EQ(actionForKey({'X'}), ViewerAction::None);
  EXPECT_EQ(actionForKey({'E'}), ViewerAction::Extract);
  EXPECT_EQ(actionForKey({'V'}), ViewerAction::ToggleVesselViews);
  EXPECT_EQ(actionForKey({'S', true}), ViewerAction::SaveSession);
  EXPECT_EQ(actionForKey({'S', true, false, true}), ViewerAction::SaveTree);
}

// F1 or ? opens the help, and the help names every key that does something.
TEST(InputActions, TheHelpListsEveryKey) {
  EXPECT_EQ(actionForKey({kKeyF1}), ViewerAction::ToggleHelp);
  EXPECT_EQ(actionForKey({kKeySlash, false, false, true}), ViewerAction::ToggleHelp);
  EXPECT_EQ(actionForKey({kKeySlash}), ViewerAction::None);
  std::set<std::string> tokens;
  for (const Binding& b : viewerBindings()) {
    std::istringstream in(b.input);
    for (std::string t; in >> t;) tokens.insert(t);
  }
  for (int key = 32; key < 128; ++key)
    for (bool ctrl : {false, true})
      for (bool shift : {false, true}) {
        if (actionForKey({key, ctrl, false, shift}) == ViewerAction::None) continue;
        const std::string name = key == ' ' ? "Space" : std::string(1, static_cast<char>(key == kKeySlash && shift ? '?' : key));
        EXPECT_TRUE(tokens.count(name)) << "key '" << name << "' (ctrl " << ctrl << ", shift " << shift << ") is not in the help";
      }
  EXPECT_TRUE(tokens.count("Escape"));
  EXPECT_TRUE(tokens.count("F1"));
}

TEST(InputActions, ClicksSeedWhileExtractingAndPickOtherwise) {
  EXPECT_EQ(clickActionFor(false), ClickAction::Pick);
  EXPECT_EQ(clickActionFor(true), ClickAction::HideSubtree);
  EXPECT_EQ(clickActionFor(false, true), ClickAction::SeedVessel);
  EXPECT_EQ(clickActionFor(true, true), ClickAction::SeedBone);
}

TEST(InputActions, HideUndoAndShowAllChangeTheVisibility) {
  Fixture f;
  EXPECT_TRUE(applyAction(ViewerAction::HideSelected, f.scene, f.st).event.empty()) << "nothing selected";
  const int root = f.scene.tree.roots().front();
  f.st.selected = root;
  const ActionResult hid = applyAction(ViewerAction::HideSelected, f.scene, f.st);
  EXPECT_TRUE(hid.rerender);
  EXPECT_FALSE(f.st.visibility.visible(root));
  EXPECT_EQ(f.st.selected, -1) << "a hidden vessel is no longer selected";
  EXPECT_TRUE(applyAction(ViewerAction::Undo, f.scene, f.st).rerender);
  EXPECT_TRUE(f.st.visibility.visible(root));
  EXPECT_FALSE(applyAction(ViewerAction::Undo, f.scene, f.st).rerender) << "nothing left to undo";
  f.st.visibility.hideSubtree(f.scene.tree, root);
  applyAction(ViewerAction::ShowAll, f.scene, f.st);
  EXPECT_EQ(f.st.visibility.visibleCount(), static_cast<int>(f.scene.tree.vesselCount()));
}

TEST(InputActions, MarginModeAndViewKeys) {
  Fixture f;
  EXPECT_EQ(f.st.settings.tubes.margin, openingMargin(f.scene)) << "a scene opens at its wall profile's margin";
  EXPECT_GT(f.st.settings.tubes.margin, 1.0);
  f.st.settings.tubes.margin = 1.0;
  EXPECT_EQ(applyAction(ViewerAction::MarginUp, f.scene, f.st).event, "margin 1.25");
  for (int i = 0; i < 20; ++i) applyAction(ViewerAction::MarginUp, f.scene, f.st);
  EXPECT_EQ(f.st.settings.tubes.margin, 3.0) << "clamped";
  const ActionResult m = applyAction(ViewerAction::NextMode, f.scene, f.st);
  EXPECT_EQ(f.st.settings.mode.compositing, Compositing::Cvp);
  EXPECT_EQ(m.event, "mode cvp");
  for (int i = 0; i < 4; ++i) applyAction(ViewerAction::NextMode, f.scene, f.st);
  EXPECT_EQ(f.st.settings.mode.compositing, Compositing::Mip) << "the modes cycle";
  EXPECT_EQ(applyAction(ViewerAction::ToggleLoopback, f.scene, f.st).event, "loopback on");
  applyAction(ViewerAction::ViewBlock, f.scene, f.st);
  EXPECT_EQ(f.st.mode, ViewMode::Block);
  const bool parallel = f.st.camera.parallel;
  EXPECT_TRUE(applyAction(ViewerAction::ToggleParallel, f.scene, f.st).cameraMoved);
  EXPECT_NE(f.st.camera.parallel, parallel);
  f.st.camera.orbit(40, 10);
  EXPECT_TRUE(applyAction(ViewerAction::ResetView, f.scene, f.st).cameraMoved);
  EXPECT_EQ(f.st.camera.position, f.st.home.position);
}

TEST(InputActions, DragsRotatePanZoomAndSetTheWindow) {
  EXPECT_EQ(dragActionFor(0, false, false), DragAction::Rotate);
  EXPECT_EQ(dragActionFor(0, true, false), DragAction::Pan);
  EXPECT_EQ(dragActionFor(2, false, false), DragAction::Pan);
  EXPECT_EQ(dragActionFor(1, false, true), DragAction::WindowLevel);
  EXPECT_EQ(dragActionFor(1, false, false), DragAction::Zoom);
  EXPECT_EQ(dragActionFor(-1, false, false), DragAction::None);
  Fixture f;
  const Camera before = f.st.camera;
  EXPECT_TRUE(applyDrag(DragAction::Rotate, 120, 75, 20, 0, 200, 150, f.st));
  EXPECT_NE(f.st.camera.position, before.position);
  EXPECT_NEAR(f.st.camera.distance(), before.distance(), 1e-6 * before.distance()) << "rotation keeps the distance";
  f.st.camera = before;
  EXPECT_TRUE(applyDrag(DragAction::Zoom, 100, 75, 0, -30, 200, 150, f.st));
  EXPECT_LT(f.st.camera.distance(), before.distance()) << "dragging up zooms in";
  const double window = f.st.display.window;
  EXPECT_FALSE(applyDrag(DragAction::WindowLevel, 100, 75, 50, 0, 200, 150, f.st)) << "the camera stays";
  EXPECT_GT(f.st.display.window, window);
  EXPECT_FALSE(f.st.autoWindowPending);
  EXPECT_EQ(clickActionFor(true), ClickAction::HideSubtree);
  EXPECT_EQ(clickActionFor(false), ClickAction::Pick);
}

}  // namespace
}  // namespace tc
