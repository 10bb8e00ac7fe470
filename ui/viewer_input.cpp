// The window's events turned into the actions of input_actions.h: mouse drags and clicks in the
// image area, and the queued key presses.
#include "viewer_window.h"

#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace tc {

static_assert(GLFW_KEY_A == 'A' && GLFW_KEY_1 == '1' && GLFW_KEY_LEFT_BRACKET == '[' && GLFW_KEY_RIGHT_BRACKET == ']' &&
                  GLFW_KEY_ESCAPE == kKeyEscape && GLFW_KEY_F1 == kKeyF1 && GLFW_KEY_SLASH == kKeySlash && GLFW_KEY_SPACE == ' ' && GLFW_KEY_PERIOD == '.' && GLFW_KEY_COMMA == ',',
              "KeyChord uses GLFW's key codes");

void Viewer::handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x, my = io.MousePos.y;
  const bool overImage = mx >= 0 && my >= 0 && mx < areaWidth() && my < winH_;
  const bool free = !io.WantCaptureMouse && overImage;
  // Press, drag, release; a release without a drag is a click.
  for (int b = 0; b < 3; ++b)
    if (ImGui::IsMouseClicked(b) && free) pointer_ = {true, false, mx, my, pointer_.releaseMods};
  if (pointer_.dragging && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) handleDrag(mx, my);
  if (pointer_.dragging && (ImGui::IsMouseReleased(0) || ImGui::IsMouseReleased(1) || ImGui::IsMouseReleased(2))) {
    if (!pointer_.moved && ImGui::IsMouseReleased(0)) handleClick(mx, my);
    if (!pointer_.moved && ImGui::IsMouseReleased(1)) openContextMenu(mx, my);
    pointer_.dragging = false;
  }
  if (free && io.MouseWheel != 0) {
    st_.camera.zoom(std::pow(1.1, io.MouseWheel));
    cameraChanged();
    lastInput_ = ViewerClock::now();
  }
}

void Viewer::handleDrag(double mx, double my) {
  if (std::hypot(mx - pointer_.pressX, my - pointer_.pressY) > 3.0) pointer_.moved = true;
  if (!pointer_.moved) return;
  const ImGuiIO& io = ImGui::GetIO();
  // The button that decides, when several are held: left, then middle, then right.
  const int button = ImGui::IsMouseDown(0) ? 0 : ImGui::IsMouseDown(2) ? 2 : ImGui::IsMouseDown(1) ? 1 : -1;
  const double width = st_.mode == ViewMode::SideBySide ? areaWidth() / 2 : areaWidth();
  if (applyDrag(dragActionFor(button, io.KeyShift, io.KeyCtrl), mx, my, io.MouseDelta.x, io.MouseDelta.y, width, winH_, st_)) {
    cameraChanged();
    lastInput_ = ViewerClock::now();
  }
}

void Viewer::handleClick(double mx, double my) {
  const Frame* f;
  int x, y;
  if (!frameAt(mx, my, f, x, y)) return;
  const auto t0 = ViewerClock::now();
  // Ctrl+click does what Alt+click does: most window managers take Alt+click to move windows.
  const ImGuiIO& io = ImGui::GetIO();
  const bool alt = io.KeyAlt || io.KeyCtrl || (pointer_.releaseMods & (GLFW_MOD_ALT | GLFW_MOD_CONTROL));
  const bool onBlock = f == &blockFrame_ || st_.mode == ViewMode::Block || scene_->tree.empty();
  const ClickAction action = clickActionFor(alt, extract_.clickSeeds && onBlock);
  if (action == ClickAction::SeedVessel || action == ClickAction::SeedBone) return seedAt(*f, x, y, action == ClickAction::SeedBone);
  pick_ = pickNear(*f, *scene_, x, y);
  if (pick_.hit && action == ClickAction::HideSubtree) {
    log(st_.hideSubtree(*scene_, pick_.vesselIndex));
    pick_ = {};
    select(-1);
    dirty_ = true;
  } else if (pick_.hit) {
    select(pick_.vesselIndex);
    if (views_.state.open) pickPath();
    const double ms = std::chrono::duration<double, std::milli>(ViewerClock::now() - t0).count();
    log("picked vessel " + std::to_string(pick_.vesselId) + " point " + std::to_string(pick_.pointIndex) + " (" +
        std::to_string(ms).substr(0, 5) + " ms)");
  } else {
    if (st_.selected >= 0) log("cleared selection");
    select(-1);
  }
}

// A right-click without a drag: the menu of what is under the pointer (the same actions as the
// keys and Alt/Ctrl+click, for window managers that take Alt+click).
void Viewer::openContextMenu(double mx, double my) {
  const Frame* f;
  int x, y;
  if (!frameAt(mx, my, f, x, y)) return;
  const bool onBlock = f == &blockFrame_ || st_.mode == ViewMode::Block || scene_->tree.empty();
  menu_ = {true, false, pickNear(*f, *scene_, x, y), f, x, y, extract_.clickSeeds && onBlock, scene_.get()};
  log(menu_.pick.hit ? "menu on vessel " + std::to_string(menu_.pick.vesselId) : std::string("menu"));
}

void Viewer::handleKeys() {
  std::vector<KeyChord> keys;
  keys.swap(keys_);
  if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing into a field
  for (const KeyChord& k : keys) apply(actionForKey(k));
}

// The actions on the window itself here; those on the view state through applyAction.
void Viewer::apply(ViewerAction action) {
  switch (action) {
    case ViewerAction::Quit: glfwSetWindowShouldClose(window_, GLFW_TRUE); return;
    case ViewerAction::FocusOpen: focusFileField_ = true; return;
    case ViewerAction::Browse: openBrowser(); return;
    case ViewerAction::Screenshot: shots_.pending = true; return;
    case ViewerAction::WindowScreenshot: shots_.windowPending = true; return;
    case ViewerAction::Extract: startOrCancelExtraction(); return;
    case ViewerAction::SaveTree: saveTree(); return;
    case ViewerAction::SaveSession: saveSession(); return;
    case ViewerAction::ToggleVesselViews:
      views_.state.open = !views_.state.open;
      views_.state.changed = true;
      log(views_.state.open ? "vessel views shown" : "vessel views hidden");
      return;
    case ViewerAction::ClearSelection:
      select(-1);
      pick_ = {};
      return;
    case ViewerAction::PlayFlow:
      if (!flow_.active()) return;
      flow_.setPlaying(!flow_.playing());
      log(flow_.playing() ? "flow play" : "flow pause");
      return;
    case ViewerAction::NextPhase:
    case ViewerAction::PreviousPhase:
      if (!flow_.active()) return;
      flow_.seekPhase((flow_.phase() + (action == ViewerAction::NextPhase ? 1 : flow_.phaseCount() - 1)) % std::max(1, flow_.phaseCount()));
      dirty_ = true;
      log("flow phase " + std::to_string(flow_.phase()));
      return;
    case ViewerAction::ToggleHelp:
      helpOpen_ = !helpOpen_;
      log(helpOpen_ ? "help shown" : "help hidden");
      return;
    default: break;
  }
  const ActionResult r = applyAction(action, *scene_, st_);
  log(r.event);
  if (r.cameraMoved) cameraChanged();
  if (r.rerender) dirty_ = true;
}

}  // namespace tc
