// The window's sessions: Ctrl+S writes one beside the screenshots, --session restores one on
// the first scene.
#include <cstdio>
#include <filesystem>

#include "session.h"
#include "viewer_window.h"

namespace tc {

namespace {

// "<dir>/session-<n>.json" for the least n not taken: a save never overwrites.
std::string nextFreeSessionPath(const std::string& dir) {
  for (int n = 1;; ++n) {
    const std::filesystem::path p = std::filesystem::path(dir) / ("session-" + std::to_string(n) + ".json");
    if (!std::filesystem::exists(p)) return p.string();
  }
}

}  // namespace

void Viewer::saveSession() {
  if (!haveScene_) return;
  try {
    std::filesystem::create_directories(options_.screenshotDir);
    const std::string path = nextFreeSessionPath(options_.screenshotDir);
    Session session = sessionOf(st_, *scene_, sceneVolume_, sceneTubes_, sceneFrame_);
    session.layout.annotate = annotate_;
    session.layout.rasCoordinates = rasCoordinates_;
    session.layout.vesselViews = views_.state.open;
    writeSession(path, session);
    lastSession_ = path;
    log("saved session " + path);
  } catch (const std::exception& e) {
    error_ = std::string("Save session: ") + e.what();
    log("save failed: " + std::string(e.what()));
  }
}

// The files came from the session already (the command line read it); the rest applies here.
void Viewer::restoreSession() {
  try {
    const Session s = readSession(options_.session);
    applySession(s, *scene_, options_.session, st_);
    annotate_ = s.layout.annotate;
    rasCoordinates_ = s.layout.rasCoordinates;
    views_.state.open = s.layout.vesselViews;
    if (s.settings.mode.transferFunction) {
      tf_.function = *s.settings.mode.transferFunction;
      transferFunctionChanged();
    }
    log("restored session " + options_.session);
  } catch (const std::exception& e) {
    error_ = e.what();
    log("session failed: " + std::string(e.what()));
  }
}

}  // namespace tc
