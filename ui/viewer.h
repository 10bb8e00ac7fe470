#pragma once
// The interactive window: GLFW + OpenGL 3.3 core, the CPU renderer's Frame shown through the
// display shaders, a Dear ImGui panel on the right.
#include <stdexcept>
#include <string>

#include "renderer/modes/render_mode.h"
#include "ui/flow_setup.h"

namespace tc {

struct ViewerOptions {
  std::string volume, tubes, frame;  // empty volume: the built-in phantom; empty frame: the format's own
  int width = 500, height = 500;             // the image area, in window pixels
  std::string camera;                        // camera JSON (VTK's fields), optional
  double margin = 0;                         // fuzzy margin for every scene; 0: each scene's opening margin
  bool logEvents = false;                    // one line per completed user action on stdout
  std::string screenshotDir = "out";         // where S writes screenshots
  int threads = 0;
  ModeSettings mode;                         // the rendering mode to start in (its transfer function: below)
  std::string transferFunction = "auto";     // "auto", a preset name or a JSON file, resolved per scene
  std::string session;                       // a session JSON to restore on the first scene (its files: above)
  FlowSetup flow;                            // a velocity field to play on the first scene (none: no flow)
};

// Thrown when no window can be opened (no display): the caller renders headless instead.
struct NoDisplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs until the window is closed; returns the exit status.
int runViewer(const ViewerOptions& options);

}  // namespace tc
