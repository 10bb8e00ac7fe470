#pragma once
// A session: what the window shows, saved as JSON and loaded again (the window's Ctrl+S and
// --session, `render --session`): the files, the camera, the hidden vessels, the rendering
// settings with the transfer function itself, and window/level. Paths are stored absolute.
#include <string>
#include <vector>

#include "model/scene.h"
#include "renderer/camera.h"
#include "renderer/view_settings.h"
#include "viewer_state.h"

namespace tc {

// How the window was laid out: kept by the window only (render has none of it).
struct SessionLayout {
  bool annotate = true;          // orientation labels, marker, scale bar
  bool rasCoordinates = false;   // positions shown in RAS instead of LPS
  bool vesselViews = false;      // the CPR, cross-section and slice views open
  double resolutionScale = 1.0;  // render resolution / window resolution
};

struct Session {
  std::string volume, tubes;  // empty volume (and tubes): the built-in phantom
  std::string tubesFrame;     // the frame the tree was placed with (lps, ras, vtk, index); empty: the format's own
  bool hasCamera = false;
  Camera camera;
  std::vector<int> hiddenIds;  // vessels hidden one by one (ids)
  ViewMode view = ViewMode::Selective;
  ViewSettings settings;       // with the transfer function, if the session has one
  double windowValue = std::nan(""), levelValue = std::nan("");  // data units; NaN: automatic
  bool depthCue = false;
  SessionLayout layout;
};

std::string sessionToJson(const Session& s);
// Throws InputError naming `source` and the field. Relative paths are taken from `baseDir`.
Session sessionFromJson(const std::string& text, const std::string& source, const std::string& baseDir = "");
Session readSession(const std::string& path);
void writeSession(const std::string& path, const Session& s);  // atomic

// The session of a window's state and scene.
Session sessionOf(const ViewerState& st, const Scene& scene, const std::string& volume, const std::string& tubes,
                  const std::string& tubesFrame);
// Applies a session's camera, visibility, settings and window/level to a state freshly reset for
// `scene`; throws InputError naming the session if a hidden id is not in the tree.
void applySession(const Session& session, const Scene& scene, const std::string& source, ViewerState& st);

}  // namespace tc
