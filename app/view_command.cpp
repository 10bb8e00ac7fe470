// `tubecast [view] [VOLUME --tubes TREE]`: the interactive window. Without a display it renders
// the scene headless to a PNG and says where.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "commands.h"
#include "image_size.h"
#include "model/input_error.h"
#include "renderer/frame_renderer.h"
#include "renderer/view_defaults.h"
#include "flow_options.h"
#include "margin_option.h"
#include "renderer/lines/line_frame.h"
#include "mode_options.h"
#include "scene_setup.h"
#include "ui/display_pass.h"
#include "ui/image_output.h"
#include "ui/session.h"
#include "ui/viewer_state.h"
#ifdef TUBECAST_HAVE_VIEWER
#include "ui/viewer.h"
#endif

namespace tc {

namespace {

struct ViewArgs {
  std::string volume, tubes, frame, size = "500x500", camera, screenshots = "out", session, margin = "auto";
  bool logEvents = false;
  int threads = 0;
  ModeOptions mode;
  FlowOptions flow;
};

void addViewOptions(CLI::App& app, ViewArgs& a) {
  app.add_option("volume", a.volume, "Volume file or DICOM folder (none: the built-in phantom)");
  app.add_option("--tubes", a.tubes, "Vessel tree (.tre .vtp .swc .vtk)");
  app.add_option("--tubes-frame", a.frame, kTubesFrameHelp);
  app.add_option("--size", a.size, "Image area WxH in window pixels")->check(imageSizeCheck())->capture_default_str();
  app.add_option("--camera", a.camera, "Start from this camera (JSON with VTK's fields)");
  addMarginOption(app, a.margin);
  app.add_option("--session", a.session, "Open this session (saved with Ctrl+S): its files, view, hidden vessels and settings")
      ->excludes(app.get_option("volume"))->excludes(app.get_option("--tubes"))->excludes(app.get_option("--tubes-frame"))
      ->excludes(app.get_option("--camera"))->excludes(app.get_option("--margin"));
  app.add_option("--screenshots", a.screenshots, "Folder for screenshots (S)")->capture_default_str();
  app.add_flag("--log-events", a.logEvents, "Print one line per completed user action");
  app.add_option("--threads", a.threads, "Render threads (0: all cores)")->check(CLI::Range(0, 256));
  addModeOptions(app, a.mode);
  addFlowOptions(app, a.flow, false);
}

// No display: the same scene, default view, rendered to a PNG.
int renderHeadless(const ViewArgs& a, const std::string& why) {
  const std::optional<VelocityField> field = a.flow.given() ? std::optional(readFlowField(a.flow)) : std::nullopt;
  const LoadedScene loaded = loadCommandScene(a.volume, a.tubes, a.frame, a.flow, field ? &*field : nullptr);
  const Scene& s = loaded.scene;
  int w = 500, h = 500;
  std::sscanf(a.size.c_str(), "%dx%d", &w, &h);
  w = std::clamp(w, 1, 16384);
  h = std::clamp(h, 1, 16384);
  // The state the window would open with (and restore from a session).
  ViewerState st;
  st.reset(s, w, h);
  st.settings.tubes.margin = resolveMargin(a.margin, s);
  st.settings.path = s.tree.empty() ? RenderPath::Block : RenderPath::Selective;
  st.settings.mode = resolveModeOptions(a.mode, s);
  Session session;
  if (!a.session.empty()) {
    session = readSession(a.session);
    applySession(session, s, a.session, st);
    if (s.tree.empty()) st.settings.path = RenderPath::Block;
  }
  FrameRenderer renderer(sharedPool(a.threads));
  Frame frame;
  const std::optional<FlowFrame> flow =
      field ? std::optional(drawFlow(a.flow, *field, s, st.settings.mode, st.camera, sharedPool(a.threads))) : std::nullopt;
  renderer.render(s, st.visibility.mask(), st.camera, st.settings, frame, flow ? flow->rayEnds(a.flow.linesInFront) : std::span<const float>());
  if (flow) attachLines(flow->image, a.flow.linesInFront, frame);
  DisplayOptions d = displayForFrame(s, st.camera, frame, st.settings.path == RenderPath::Selective, session.windowValue, session.levelValue);
  d.depthCue = session.depthCue;
  const auto rgb = runDisplayPass(frame, d, DisplayBackend::OsMesa);
  std::filesystem::create_directories(a.screenshots);
  const std::string path = (std::filesystem::path(a.screenshots) / "tubecast-headless.png").string();
  writeImage(path, w, h, 3, PixelType::UInt8, rgb.data());
  std::printf("%s; rendered %s headless to %s\n", why.c_str(), loaded.name.c_str(), std::filesystem::absolute(path).c_str());
  return 0;
}

int runView(ViewArgs a) {
  if (!a.session.empty()) {  // the files first (read again by the window, for the rest)
    const Session s = readSession(a.session);
    a.volume = s.volume;
    a.tubes = s.tubes;
    a.frame = s.tubesFrame;
  }
#ifdef TUBECAST_HAVE_VIEWER
  ViewerOptions o;
  o.volume = a.volume;
  o.tubes = a.tubes;
  o.frame = a.frame;
  o.camera = a.camera;
  o.margin = a.margin == "auto" ? 0.0 : std::stod(a.margin);
  o.session = a.session;
  o.logEvents = a.logEvents;
  o.screenshotDir = a.screenshots;
  o.threads = a.threads;
  o.mode = modeSettingsFrom(a.mode);
  o.transferFunction = a.mode.transferFunction;
  o.flow = a.flow;
  const ImageSize size = parseImageSize(a.size, "--size");
  o.width = size.width;
  o.height = size.height;
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) return renderHeadless(a, "no display");
  try {
    return runViewer(o);
  } catch (const NoDisplayError& e) {
    return renderHeadless(a, e.what());
  }
#else
  return renderHeadless(a, "built without the window (TUBECAST_BUILD_UI=OFF)");
#endif
}

}  // namespace

Command addViewCommand(CLI::App& app) {
  auto top = std::make_shared<ViewArgs>();
  auto sub = std::make_shared<ViewArgs>();
  addViewOptions(app, *top);
  auto* cmd = app.add_subcommand("view", "Open the interactive window (the default with no subcommand)");
  addViewOptions(*cmd, *sub);
  return [&app, cmd, top, sub] { return runView(cmd->parsed() ? *sub : *top); };
}

}  // namespace tc
