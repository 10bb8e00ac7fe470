#include "input_actions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arcball.h"

namespace tc {

ViewerAction actionForKey(const KeyChord& k) {
  if (k.ctrl) {
    switch (k.key) {
      case 'Z': return ViewerAction::Undo;
      case 'Q': return ViewerAction::Quit;
      case 'O': return ViewerAction::FocusOpen;
      case 'S': return ViewerAction::SaveTree;
      default: return ViewerAction::None;
    }
  }
  if (k.alt) return ViewerAction::None;
  switch (k.key) {
    case 'R': return ViewerAction::ResetView;
    case 'H': return ViewerAction::HideSelected;
    case 'I': return ViewerAction::IsolateSelected;
    case 'A': return ViewerAction::ShowAll;
    case 'S': return k.shift ? ViewerAction::WindowScreenshot : ViewerAction::Screenshot;
    case 'D': return ViewerAction::ToggleDepthCue;
    case 'P': return ViewerAction::ToggleParallel;
    case ']': return ViewerAction::MarginUp;
    case '[': return ViewerAction::MarginDown;
    case 'M': return ViewerAction::NextMode;
    case 'L': return ViewerAction::ToggleLoopback;
    case 'E': return ViewerAction::Extract;
    case 'V': return ViewerAction::ToggleVesselViews;
    case '1': return ViewerAction::ViewSelective;
    case '2': return ViewerAction::ViewBlock;
    case '3': return ViewerAction::ViewSideBySide;
    case kKeyEscape: return ViewerAction::ClearSelection;
    default: return ViewerAction::None;
  }
}

namespace {

ActionResult changeMargin(ViewerState& st, double by) {
  st.settings.tubes.margin = std::clamp(st.settings.tubes.margin + by, 1.0, 3.0);
  char line[64];
  std::snprintf(line, sizeof line, "margin %.2f", st.settings.tubes.margin);
  return {line, true, false};
}

ActionResult toggleParallel(ViewerState& st) {
  st.camera.parallel = !st.camera.parallel;
  // The orthographic view keeps the size of the focal plane the perspective one shows.
  st.camera.parallelScale = st.camera.distance() * std::tan(0.5 * st.camera.viewAngleDeg * M_PI / 180.0);
  return {"", true, true};
}

ActionResult nextMode(ViewerState& st) {
  ModeSettings& m = st.settings.mode;
  m.compositing = static_cast<Compositing>((static_cast<int>(m.compositing) + 1) % 5);
  return {std::string("mode ") + compositingName(m.compositing), true, false};
}

}  // namespace

ActionResult applyAction(ViewerAction action, const Scene& scene, ViewerState& st) {
  switch (action) {
    case ViewerAction::ResetView: st.camera = st.home; return {"reset view", true, true};
    case ViewerAction::HideSelected:
      if (st.selected < 0) return {};
      return {st.hideSubtree(scene, st.selected), true, false};
    case ViewerAction::IsolateSelected:
      if (st.selected < 0) return {};
      return {st.isolateSubtree(scene, st.selected), true, false};
    case ViewerAction::ShowAll: return {st.showAll(), true, false};
    case ViewerAction::Undo: {
      std::string s = st.undoVisibility();
      const bool changed = !s.empty();
      return {std::move(s), changed, false};
    }
    case ViewerAction::ToggleDepthCue: st.display.depthCue = !st.display.depthCue; return {};
    case ViewerAction::ToggleParallel: return toggleParallel(st);
    case ViewerAction::MarginUp: return changeMargin(st, 0.25);
    case ViewerAction::MarginDown: return changeMargin(st, -0.25);
    case ViewerAction::NextMode: return nextMode(st);
    case ViewerAction::ToggleLoopback:
      st.settings.mode.loopback.enabled = !st.settings.mode.loopback.enabled;
      return {st.settings.mode.loopback.enabled ? "loopback on" : "loopback off", true, false};
    case ViewerAction::ViewSelective: st.mode = ViewMode::Selective; return {"", true, false};
    case ViewerAction::ViewBlock: st.mode = ViewMode::Block; return {"", true, false};
    case ViewerAction::ViewSideBySide: st.mode = ViewMode::SideBySide; return {"", true, false};
    default: return {};
  }
}

DragAction dragActionFor(int button, bool shift, bool ctrl) {
  if ((button == 0 && !shift)) return DragAction::Rotate;
  if (button == 2 || (button == 0 && shift)) return DragAction::Pan;
  if (button == 1 && ctrl) return DragAction::WindowLevel;
  if (button == 1) return DragAction::Zoom;
  return DragAction::None;
}

bool applyDrag(DragAction action, double x, double y, double dx, double dy, double width, double height, ViewerState& st) {
  const double scaleToRender = static_cast<double>(st.camera.height) / std::max(1.0, height);
  switch (action) {
    case DragAction::Rotate: {
      const double x0 = std::fmod(x - dx, width);  // side by side: both halves turn alike
      arcballDrag(st.camera, x0, y - dy, x0 + dx, y, width, height);
      return true;
    }
    case DragAction::Pan: st.camera.pan(dx * scaleToRender, dy * scaleToRender); return true;
    case DragAction::WindowLevel:
      // Radiology-style window/level: horizontal widens the window, vertical moves the level.
      st.display.window = std::max(1.0, st.display.window * std::exp(dx * 0.005));
      st.display.level += dy * st.display.window * 0.003;
      st.autoWindowPending = false;
      return false;
    case DragAction::Zoom: st.camera.zoom(std::exp(-dy * 0.01)); return true;
    case DragAction::None: return false;
  }
  return false;
}

}  // namespace tc
