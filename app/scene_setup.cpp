#include "scene_setup.h"

#include <cstdio>
#include <unistd.h>

#include "model/input_error.h"

namespace tc {

namespace {

SceneRequest commandRequest(const std::string& volumePath, const std::string& treePath, const std::string& frame) {
  SceneRequest req;
  req.volumePath = volumePath;
  req.treePath = treePath;
  // Long loads show their progress on a terminal, one updating line.
  if (isatty(STDERR_FILENO))
    req.progress = [last = -1](double f) mutable {
      const int pct = static_cast<int>(100 * f);
      if (pct / 10 != last / 10) std::fprintf(stderr, "\rloading %d%%%s", pct, pct >= 100 ? "\n" : "");
      last = pct;
    };
  if (frame == "auto") req.chooseFrame = true;
  else if (!frame.empty()) {
    const auto f = parseTubesFrame(frame);
    if (!f) throw InputError("--tubes-frame: '" + frame + "', expected lps, ras, vtk, index or auto");
    req.frame = f;
  }
  return req;
}

void printNotes(const LoadedScene& loaded) {
  if (!loaded.frameNote.empty()) std::fprintf(stderr, "tubecast: %s\n", loaded.frameNote.c_str());
  for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "tubecast: warning: %s\n", warning.c_str());
}

}  // namespace

LoadedScene loadSceneForCommand(const std::string& volumePath, const std::string& treePath, const std::string& frame) {
  LoadedScene loaded = loadScene(commandRequest(volumePath, treePath, frame));
  printNotes(loaded);
  return loaded;
}

void addTreeForCommand(LoadedScene& loaded, const std::string& treePath, const std::string& frame) {
  if (treePath.empty()) return;
  addTree(loaded, commandRequest("", treePath, frame));
  printNotes(loaded);
}

LoadedScene loadCommandScene(const std::string& volumePath, const std::string& treePath, const std::string& frame, const FlowSetup& flow,
                             const VelocityField* field) {
  if (!field || !volumePath.empty()) return loadSceneForCommand(volumePath, treePath, frame);
  LoadedScene loaded = flowAnatomyScene(flow, *field);
  addTreeForCommand(loaded, treePath, frame);
  return loaded;
}

}  // namespace tc
