#pragma once
// What the user's keys and mouse mean, without a window: a key chord or a drag maps to an
// action, and an action changes the ViewerState. The window (viewer_input.cpp) only turns GLFW's
// and ImGui's events into these calls, so the mapping is tested without a display.
#include <span>
#include <string>

#include "model/scene.h"
#include "viewer_state.h"

namespace tc {

enum class ViewerAction {
  None,
  ResetView,         // R
  HideSelected,      // H
  IsolateSelected,   // I
  ShowAll,           // A
  Screenshot,        // S: the image area
  WindowScreenshot,  // Shift+S: the whole window, panel included
  ToggleDepthCue,    // D
  ToggleParallel,    // P
  MarginUp,          // ]
  MarginDown,        // [
  NextMode,          // M: the next compositing mode
  ToggleLoopback,    // L
  ViewSelective,     // 1
  ViewBlock,         // 2
  ViewSideBySide,    // 3
  ClearSelection,    // Escape
  Undo,              // Ctrl+Z
  Quit,              // Ctrl+Q
  FocusOpen,         // Ctrl+O: the file field
  Browse,            // Ctrl+B: the file browser
  Extract,           // E: extract a tree from the seeds clicked (again: cancel)
  SaveTree,          // Ctrl+Shift+S: write the tree to the Extract panel's path
  SaveSession,       // Ctrl+S: the files, camera, hidden vessels and settings as a numbered JSON
  ToggleVesselViews, // V: the vessel views (CPR, cross-section, slice) of the picked path
  ToggleHelp,        // F1 or ?: every key and mouse action
  PlayFlow,          // Space: play or pause the flow's cine
  NextPhase,         // . : the flow's next phase
  PreviousPhase,     // , : the flow's previous phase
};

// A key press: the key by GLFW's codes (letters and digits are their upper-case ASCII, Escape
// 256) and the modifiers held.
struct KeyChord {
  int key = 0;
  bool ctrl = false, alt = false, shift = false;
};
inline constexpr int kKeyEscape = 256;
inline constexpr int kKeyF1 = 290;
inline constexpr int kKeySlash = '/';  // with Shift: '?' on most layouts

// Every key and mouse action of the window, in clinical words, for the help overlay (and
// README's table).
struct Binding {
  const char* input;
  const char* action;
};
std::span<const Binding> viewerBindings();

ViewerAction actionForKey(const KeyChord& chord);

// What applying an action did: a line for --log-events (empty: nothing to say), and whether the
// frame must be rendered again or the camera moved (its near/far follow the scene).
struct ActionResult {
  std::string event;
  bool rerender = false;
  bool cameraMoved = false;
};

// Applies the actions that change only the view state. The window handles the rest
// (screenshots, quitting, focus, the pick shown in the panel) and gets an empty result here.
ActionResult applyAction(ViewerAction action, const Scene& scene, ViewerState& state);

// What a mouse drag does, by the button held (0 left, 1 right, 2 middle) and the modifiers.
enum class DragAction { None, Rotate, Pan, WindowLevel, Zoom };
DragAction dragActionFor(int button, bool shift, bool ctrl);

// A drag by (dx, dy) window pixels from (x, y), the image area `width` x `height` window pixels
// (one half when side by side): the camera or the window/level moved. True if the camera moved.
bool applyDrag(DragAction action, double x, double y, double dx, double dy, double width, double height, ViewerState& state);

// A click without a drag: a plain click picks, Alt+click (or Ctrl+click: `alt` is either)
// hides the picked vessel's subtree; while clicks seed an extraction (on the block view), a
// click seeds a vessel and Alt+click a bone.
enum class ClickAction { Pick, HideSubtree, SeedVessel, SeedBone };
inline ClickAction clickActionFor(bool alt, bool seeding = false) {
  if (seeding) return alt ? ClickAction::SeedBone : ClickAction::SeedVessel;
  return alt ? ClickAction::HideSubtree : ClickAction::Pick;
}

}  // namespace tc
