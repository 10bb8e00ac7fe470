#include "viewer_state.h"

#include "renderer/view_defaults.h"

namespace tc {

void ViewerState::reset(const Scene& scene, int width, int height, const Camera* given) {
  const StandardView widest = widestStandardView(scene);
  home = given ? *given : defaultCamera(scene, widest.azimuthDeg, widest.elevationDeg, 1.0, 20.0, width, height);
  home.width = width;
  home.height = height;
  if (!given) home.clipTo(sceneBounds(scene));
  camera = home;
  visibility = Visibility(scene.tree);
  undo.clear();
  selected = -1;
  mode = scene.tree.empty() ? ViewMode::Block : ViewMode::Selective;
  display = defaultDisplay(scene, camera, NAN, NAN);
  settings.tubes.margin = openingMargin(scene);
  autoWindowPending = true;
}

std::string ViewerState::hideSubtree(const Scene& s, int v) {
  undo.push_back(visibility);
  const int n = visibility.hideSubtree(s.tree, v);
  if (selected >= 0 && !visibility.visible(selected)) selected = -1;
  return "hid subtree " + std::to_string(s.tree.vessels()[static_cast<std::size_t>(v)].id) + " (" + std::to_string(n) + " vessels)";
}

std::string ViewerState::isolateSubtree(const Scene& s, int v) {
  undo.push_back(visibility);
  visibility.isolateSubtree(s.tree, v);
  return "isolated subtree " + std::to_string(s.tree.vessels()[static_cast<std::size_t>(v)].id) + " (" +
         std::to_string(visibility.visibleCount()) + " vessels visible)";
}

std::string ViewerState::showAll() {
  undo.push_back(visibility);
  const int n = visibility.showAll();
  return "showed all (" + std::to_string(n) + " vessels)";
}

std::string ViewerState::setVisible(const Scene& s, int v, bool on) {
  undo.push_back(visibility);
  visibility.setOne(v, on);
  if (selected == v && !on) selected = -1;
  return std::string(on ? "showed" : "hid") + " vessel " + std::to_string(s.tree.vessels()[static_cast<std::size_t>(v)].id);
}

std::string ViewerState::undoVisibility() {
  if (undo.empty()) return {};
  visibility = undo.back();
  undo.pop_back();
  return "undo (" + std::to_string(visibility.visibleCount()) + " vessels visible)";
}

}  // namespace tc
