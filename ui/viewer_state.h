#pragma once
// What the window shows and the user's changes to it, without any GL: camera, rendering
// settings, visibility with undo, selection, display. Every completed action returns a line
// for --log-events.
#include <string>
#include <vector>

#include "model/scene.h"
#include "renderer/camera.h"
#include "renderer/display.h"
#include "renderer/frame_renderer.h"
#include "model/visibility.h"

namespace tc {

enum class ViewMode { Selective, Block, SideBySide };

struct ViewerState {
  Camera camera, home;
  ViewSettings settings;
  ViewMode mode = ViewMode::Selective;
  Visibility visibility;
  std::vector<Visibility> undo;
  int selected = -1;  // vessel index
  DisplayOptions display;
  bool autoWindowPending = true;  // fit window/level to the first frame
  double resolutionScale = 1.0;

  // A fresh state for a scene: the default camera (or `camera` if given) for an image area.
  void reset(const Scene& scene, int width, int height, const Camera* camera = nullptr);

  std::string hideSubtree(const Scene& s, int vesselIndex);
  std::string isolateSubtree(const Scene& s, int vesselIndex);
  std::string showAll();
  std::string setVisible(const Scene& s, int vesselIndex, bool visible);
  std::string undoVisibility();  // empty if nothing to undo
};

}  // namespace tc
