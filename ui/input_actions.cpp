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
      case 'B': return ViewerAction::Browse;
      case 'S': return k.shift ? ViewerAction::SaveTree : ViewerAction::SaveSession;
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
    case ' ': return ViewerAction::PlayFlow;
    case '.': return ViewerAction::NextPhase;
    case ',': return ViewerAction::PreviousPhase;
    case kKeyEscape: return ViewerAction::ClearSelection;
    case kKeyF1: return ViewerAction::ToggleHelp;
    case kKeySlash: return k.shift ? ViewerAction::ToggleHelp : ViewerAction::None;
    default: return ViewerAction::None;
  }
}

namespace {

constexpr Binding kBindings[] = {
    {"left drag", "turn the view about its centre"},
    {"Shift + left drag, or middle drag", "move the view"},
    {"right drag", "zoom (the mouse wheel too)"},
    {"Ctrl + right drag", "window/level: sideways the width, up and down the centre"},
    {"click", "pick the vessel under the pointer (within 4 pixels): its id, point, radius and value"},
    {"Alt + click or Ctrl + click", "hide the vessel and everything downstream of it"},
    {"right-click", "menu: hide subtree, isolate subtree, centre here, show all"},
    {"H / I / A", "hide the selected vessel's subtree / show only it / show all"},
    {"Ctrl + Z", "undo the last hide, isolate or show"},
    {"Escape", "clear the selection"},
    {"R", "back to the first view"},
    {"1 / 2 / 3", "tubes only (selective) / the whole box (block) / both side by side"},
    {"M", "next rendering: MIP, closest vessel (CVP), DVR, MIDA, opacity peeling"},
    {"L", "loopback: see through the near wall into the lumen"},
    {"D", "colour by the depth of the brightest point: near warm, far cool"},
    {"P", "perspective or parallel projection"},
    {"[ / ]", "narrower / wider margin about the segmentation (more of the image around it)"},
    {"V", "vessel views of the picked vessel: straightened (CPR), cross-section, slice"},
    {"E", "extract a tree from the seeds clicked on the block view (again: cancel)"},
    {"Space / , / .", "flow: play or pause the cine / the previous / the next phase"},
    {"S / Shift + S", "save the image / the whole window as a numbered PNG"},
    {"Ctrl + S", "save the session (files, view, hidden vessels, settings) as a numbered JSON"},
    {"Ctrl + Shift + S", "save the extracted tree"},
    {"Ctrl + O", "open a file (or drop one on the window)"},
    {"Ctrl + B", "browse the disk for a volume, a tree or a DICOM series"},
    {"F1 or ?", "show or hide this help"},
    {"Ctrl + Q", "quit"},
};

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

std::span<const Binding> viewerBindings() { return kBindings; }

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
