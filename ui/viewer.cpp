// The window and its frame loop: load scenes in the background, hand frames to the render
// worker, show the newest one through the display shaders, take screenshots.
#include "viewer_window.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <malloc.h>
#include <utility>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "image_output.h"
#include "file_listing.h"
#include "screenshot_names.h"
#include "renderer/annotations.h"
#include "model/io/file_access.h"
#include "model/transfer_presets.h"
#include "renderer/camera_json.h"
#include "renderer/view_defaults.h"

namespace tc {

namespace {

constexpr double kSmoothFrameMs = 33.0;  // slower than this while dragging: reduce resolution

double msSince(ViewerClock::time_point t) { return std::chrono::duration<double, std::milli>(ViewerClock::now() - t).count(); }

}  // namespace

Viewer::Viewer(const ViewerOptions& o) : options_(o) {
  tf_.spec = o.transferFunction;
  std::snprintf(volumeField_, sizeof volumeField_, "%s", o.volume.c_str());
  std::snprintf(tubesField_, sizeof tubesField_, "%s", o.tubes.c_str());
  st_.settings.mode = o.mode;
  if (tf_.spec != "auto") std::snprintf(tf_.pathField, sizeof tf_.pathField, "%s", tf_.spec.c_str());
}

void Viewer::log(const std::string& line) const {
  if (!options_.logEvents || line.empty()) return;
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

void Viewer::openWindow() {
  glfwSetErrorCallback([](int, const char*) {});
  if (!glfwInit()) throw NoDisplayError("cannot open a window (no display?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(options_.width + static_cast<int>(kPanelWidth), options_.height, "tubecast", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDisplayError("cannot create an OpenGL 3.3 core window (no display?)");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  gl_.load([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
  pass_ = std::make_unique<GlDisplayPass>(gl_);
  installCallbacks();
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's data
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  holdEarlyKeyReleases();
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
}

void Viewer::installCallbacks() {
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
    self->redraw_.wake();
    for (int i = 0; i < count; ++i) self->dropped_.emplace_back(paths[i]);
  });
  // Keys and the left button are also queued with the modifiers GLFW reports for each event:
  // a fast Alt+click or Ctrl+Z can press and release everything within one frame, after which
  // ImGui's own modifier state no longer shows it. ImGui chains to these callbacks.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
    self->redraw_.wake();
    if (action != GLFW_PRESS) return;
    self->keys_.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_ALT) != 0, (mods & GLFW_MOD_SHIFT) != 0});
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
    self->redraw_.wake();
    if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_RELEASE) self->pointer_.releaseMods = mods;
  });
  // Every other event only wakes the window to draw (ImGui chains to the input ones).
  static constexpr auto wake = [](GLFWwindow* w) { static_cast<Viewer*>(glfwGetWindowUserPointer(w))->redraw_.wake(); };
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { wake(w); });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double) { wake(w); });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { wake(w); });
  glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { wake(w); });
  glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { wake(w); });
  glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int) { wake(w); });
  glfwSetWindowSizeCallback(window_, [](GLFWwindow* w, int, int) { wake(w); });
  glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { wake(w); });
  glfwSetWindowRefreshCallback(window_, wake);
}

// Between GLFW and ImGui's key callback (which chains to ours above): see held_key_releases.h.
void Viewer::holdEarlyKeyReleases() {
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    HeldKeyReleases& held = static_cast<Viewer*>(glfwGetWindowUserPointer(w))->heldReleases_;
    if (action == GLFW_PRESS) held.pressed(key);
    if (action == GLFW_RELEASE && held.hold({key, scancode, mods})) return;
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  });
}

void Viewer::releaseHeldKeys() {
  for (const HeldKeyReleases::Release& r : heldReleases_.frameDrawn()) ImGui_ImplGlfw_KeyCallback(window_, r.key, r.scancode, GLFW_RELEASE, r.mods);
}

void Viewer::shutdown() {
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    imgui_ = false;
  }
  pass_.reset();
  if (window_) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    window_ = nullptr;
  }
}

void Viewer::requestLoad(const std::string& volume, const std::string& tubes) {
  SceneRequest r;
  r.volumePath = volume;
  r.treePath = tubes;
  pendingVolume_ = volume;
  pendingTubes_ = tubes;
  if (!dicomSeries_.empty() && volume == dicomSeriesDir_) r.dicomSeries = dicomSeries_;
  if (options_.frame == "auto") r.chooseFrame = true;
  else if (const auto f = parseTubesFrame(options_.frame)) r.frame = f;
  // The flow plays on the first scene only: a scene opened later is anatomy alone.
  std::optional<FlowSetup> flow;
  if (initialLoad_ && options_.flow.given()) flow = options_.flow;
  std::string what = volume.empty() ? (tubes.empty() ? std::string("built-in phantom") : tubes) : volume + (tubes.empty() ? "" : " + " + tubes);
  if (flow) what = (volume.empty() ? "the TMIP of " : volume + " + ") + flow->firstFile();
  if (!loader_.start(std::move(r), what, flow)) error_ = "still loading; try again when it is done";
}

void Viewer::pollLoad() {
  auto result = loader_.take();
  if (!result) return;
  // Each load runs on its own thread, so glibc serves it from that thread's arena; what the
  // load (and the scene it replaces) freed stays in those arenas unless trimmed, and over many
  // loads the window's resident memory would creep up although nothing leaks.
  struct TrimAfter {
    ~TrimAfter() { malloc_trim(0); }
  } trim;
  if (result->scene) {
    adoptScene(*result);
    return;
  }
  error_ = result->error;
  log("load failed " + result->what + ": " + result->error);
  if (initialLoad_) {
    std::fprintf(stderr, "tubecast: %s\n", result->error.c_str());
    exitStatus_ = 2;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }
}

void Viewer::adoptScene(AsyncSceneLoader::Result& result) {
  std::string warnings;
  for (const std::string& w : result.scene->warnings) {
    std::fprintf(stderr, "tubecast: warning: %s\n", w.c_str());
    log("warning " + w);
    warnings += (warnings.empty() ? "" : "\n") + w;
  }
  if (!result.scene->frameNote.empty()) {
    std::fprintf(stderr, "tubecast: %s\n", result.scene->frameNote.c_str());
    log(result.scene->frameNote);
  }
  scene_ = std::make_shared<Scene>(std::move(result.scene->scene));
  sceneName_ = result.scene->name;
  sceneTitle_ = result.scene->title;
  sceneVolume_ = pendingVolume_;
  sceneTubes_ = pendingTubes_;
  sceneFrame_ = sceneTubes_.empty() ? "" : tubesFrameName(result.scene->frameUsed);
  haveScene_ = true;
  Camera given;
  bool useGiven = false;
  if (initialLoad_ && !options_.camera.empty()) {
    try {
      bool hasClip = false;
      given = readCamera(options_.camera, Camera{}, &hasClip);
      if (!hasClip) given.clipTo(sceneBounds(*scene_));
      useGiven = true;
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  st_.reset(*scene_, renderWidth(), renderHeight(), useGiven ? &given : nullptr);
  applyOpeningMargin();
  pick_ = {};
  error_ = warnings;  // shown in the panel until dismissed; empty clears an old error
  tf_.global = globalHistogram(scene_->volume, 256);
  tf_.localValid = false;
  loadTransferFunction();
  if (initialLoad_ && !options_.session.empty()) restoreSession();
  startFlow(result);
  initialLoad_ = false;
  resetExtraction();
  views_.state.clear();
  dirty_ = true;
  glfwSetWindowTitle(window_, ("tubecast: " + sceneName_).c_str());
  log("loaded " + result.what);
}

// The margin a new tree opens with: --margin's, else where the scene's wall profile reaches the
// background (set by ViewerState::reset).
void Viewer::applyOpeningMargin() {
  if (options_.margin > 0) st_.settings.tubes.margin = options_.margin;
  if (scene_->tree.empty()) return;
  char line[80];
  std::snprintf(line, sizeof line, "margin %.2f%s", st_.settings.tubes.margin, options_.margin > 0 ? "" : " (where the wall reaches the background)");
  log(line);
}

// Dropped files: a tree goes to the tubes, anything else to the volume; a tree alone keeps the
// current volume.
void Viewer::openDropped() {
  if (dropped_.empty()) return;
  std::string volume, tubes;
  for (const std::string& p : dropped_) (isTreeFile(p) ? tubes : volume) = p;
  dropped_.clear();
  if (volume.empty() && haveScene_) volume = volumeField_;
  std::snprintf(volumeField_, sizeof volumeField_, "%s", volume.c_str());
  std::snprintf(tubesField_, sizeof tubesField_, "%s", tubes.c_str());
  requestLoad(volume, tubes);
}

// The scene's transfer function from its spec ("auto", a preset or a file); on failure the
// automatic one, with the error shown.
void Viewer::loadTransferFunction() {
  try {
    tf_.function = resolveTransferFunction(tf_.spec, scene_->volume, scene_->tree);
    if (const std::string w = presetUnitsWarning(tf_.spec, scene_->volume); !w.empty()) {
      error_ += (error_.empty() ? "warning: " : "\nwarning: ") + w;
      log("warning " + w);
    }
  } catch (const std::exception& e) {
    error_ += (error_.empty() ? "" : "\n") + std::string(e.what());
    log(std::string("transfer function failed: ") + e.what());
    tf_.spec = "auto";
    tf_.function = defaultTransferFunction(scene_->volume, scene_->tree);
  }
  if (tf_.function.kind == TransferFunction::Kind::TwoD) st_.settings.mode.preIntegrated = false;
  tf_.editor = {};
  transferFunctionChanged();
}

void Viewer::transferFunctionChanged() {
  st_.settings.mode.transferFunction = std::make_shared<const TransferFunction>(tf_.function);
  dirty_ = true;
}

void Viewer::cameraChanged() {
  st_.camera.clipTo(sceneBounds(*scene_));
  dirty_ = true;
}

void Viewer::setView(double azimuth, double elevation) {
  st_.camera = defaultCamera(*scene_, azimuth, elevation, 1.0, st_.camera.viewAngleDeg, st_.camera.width, st_.camera.height,
                             st_.camera.parallel);
  cameraChanged();
}

// The highlight is part of the display pass: no new render.
void Viewer::select(int vesselIndex) {
  st_.selected = vesselIndex;
  st_.display.highlightVesselId = vesselIndex >= 0 ? scene_->tree.vessels()[static_cast<std::size_t>(vesselIndex)].id : -1;
}

int Viewer::areaFramebufferWidth() const {
  return static_cast<int>(std::lround(areaWidth() * static_cast<float>(fbW_) / std::max(1, winW_)));
}

int Viewer::renderWidth() const {
  const int full = areaFramebufferWidth();
  const int w = st_.mode == ViewMode::SideBySide ? full / 2 : full;
  return std::max(1, static_cast<int>(std::lround(w * st_.resolutionScale * reduction_)));
}

int Viewer::renderHeight() const {
  return std::max(1, static_cast<int>(std::lround(fbH_ * st_.resolutionScale * reduction_)));
}

bool Viewer::frameAt(double mx, double my, const Frame*& frame, int& x, int& y) const {
  const double aw = areaWidth();
  if (mx < 0 || my < 0 || mx >= aw || my >= winH_) return false;
  double u = mx / aw;
  frame = &frame_;
  if (st_.mode == ViewMode::SideBySide) {
    if (u >= 0.5) frame = &blockFrame_;
    u = std::fmod(u * 2.0, 1.0);
  }
  if (frame->width == 0) return false;
  x = std::clamp(static_cast<int>(u * frame->width), 0, frame->width - 1);
  y = std::clamp(static_cast<int>(my / winH_ * frame->height), 0, frame->height - 1);
  return true;
}

// Takes the worker's newest frame, then asks for the next one when the view changed, the window
// was resized, or a reduced frame can now be refined.
void Viewer::updateFrame() {
  receiveFrames();
  const bool interacting = pointer_.dragging && pointer_.moved;
  // The image size follows the window (resizing re-renders at the new size).
  const double keep = reduction_;
  reduction_ = 1.0;
  if (renderWidth() != fullWidth_ || renderHeight() != fullHeight_) dirty_ = true;
  reduction_ = keep;
  // Refine to full resolution when the view is still.
  if (!interacting && reduced_ && displayedId_ == submittedId_ && worker_->idle()) dirty_ = true;
  if (dirty_) submitFrame(interacting);
}

void Viewer::submitFrame(bool interacting) {
  // While the user drags and a full frame is slower than smooth, render fewer pixels.
  reduction_ = interacting && times_.lastFullMs > kSmoothFrameMs ? std::clamp(std::sqrt(kSmoothFrameMs / times_.lastFullMs), 0.25, 1.0) : 1.0;
  RenderJob job;
  job.scene = scene_;
  // The image size follows the window; the view keeps its vertical field.
  st_.camera.width = renderWidth();
  st_.camera.height = renderHeight();
  job.camera = st_.camera;
  job.settings = st_.settings;
  job.block = st_.mode == ViewMode::Block || scene_->tree.empty();
  job.sideBySide = st_.mode == ViewMode::SideBySide && !job.block;
  job.visibility.assign(st_.visibility.mask().begin(), st_.visibility.mask().end());
  job.reduced = reduction_ < 1.0;
  job.id = ++submittedId_;
  if (flow_.active()) {
    job.lines = flow_.lines();
    job.lineStyle = flow_.setup().style;
    job.linesInFront = flow_.setup().linesInFront;
  }
  if (!job.reduced) {
    fullWidth_ = job.camera.width;
    fullHeight_ = job.camera.height;
  }
  worker_->submit(std::move(job));
  dirty_ = false;
}

void Viewer::receiveFrames() {
  std::optional<RenderedFrames> r = worker_->take();
  if (!r) return;
  if (!r->error.empty()) {  // the settings were refused: say so, keep the last picture
    if (error_ != r->error) log("render failed: " + r->error);
    error_ = r->error;
    return;
  }
  // The frames shown until now go back to the worker, to be rendered into again.
  Frame shown = std::exchange(frame_, std::move(r->frame));
  Frame shownBlock = std::exchange(blockFrame_, std::move(r->blockFrame));
  worker_->recycle(std::move(shown), std::move(shownBlock));
  displayedId_ = r->id;
  reduced_ = r->reduced;
  times_.received.push_back(ViewerClock::now());
  if (!reduced_) {
    times_.lastFullMs = r->ms;
    times_.fullFrameMs.push_back(r->ms);
  } else {
    ++times_.reducedFrames;
    times_.lastFullMs = std::max(times_.lastFullMs * 0.9, r->ms / (reduction_ * reduction_));
  }
  times_.projectMs = r->stats.project.projectMs + r->blockStats.project.projectMs;
  times_.castMs = r->stats.cast.castMs + r->blockStats.cast.castMs;
  times_.rays = r->stats.cast.raysCast + r->blockStats.cast.raysCast;
  if (st_.autoWindowPending && !reduced_) {
    const DisplayOptions d = displayForFrame(*scene_, r->camera, frame_, st_.mode != ViewMode::Block && !scene_->tree.empty(), NAN, NAN);
    st_.display.window = d.window;
    st_.display.level = d.level;
    st_.autoWindowPending = false;
  }
  const DisplayOptions near = defaultDisplay(*scene_, r->camera, NAN, NAN);
  st_.display.depthNearMm = near.depthNearMm;
  st_.display.depthFarMm = near.depthFarMm;
}

void Viewer::drawImage() {
  const auto t0 = ViewerClock::now();
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, fbW_, fbH_);
  gl_.ClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  if (!haveScene_ || frame_.width == 0) return;
  const int areaFb = areaFramebufferWidth();
  if (st_.mode == ViewMode::SideBySide && blockFrame_.width > 0) {
    pass_->draw(frame_, st_.display, 0, 0, areaFb / 2, fbH_);
    pass_->draw(blockFrame_, st_.display, areaFb / 2, 0, areaFb - areaFb / 2, fbH_);
  } else {
    pass_->draw(frame_, st_.display, 0, 0, areaFb, fbH_);
  }
  times_.displayMs = msSince(t0);
  // A screenshot shows the current state: the newest job's full-resolution frame.
  if (shots_.pending && !reduced_ && !dirty_ && displayedId_ == submittedId_ && worker_->idle()) takeScreenshot();
}

void Viewer::saveRegion(int width, int height, const std::string& path, bool annotate) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4), rgb(static_cast<std::size_t>(width) * height * 3);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c)
        rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c] = rgba[(static_cast<std::size_t>(height - 1 - y) * width + x) * 4 + c];
  if (annotate) {
    Camera c = st_.camera;
    c.width = width;
    c.height = height;
    burnAnnotations(rgb, c, st_.display, annotationLines());
  }
  writeImage(path, width, height, 3, PixelType::UInt8, rgb.data());
  std::printf("screenshot %s\n", path.c_str());
  std::fflush(stdout);
}

void Viewer::takeScreenshot() {
  shots_.pending = false;
  try {
    std::filesystem::create_directories(options_.screenshotDir);
    const std::string base = nextFreeShotBase(options_.screenshotDir, "tubecast-", shots_.count);
    if (shots_.withDepth) writeImage(base + "-depth.exr", frame_.width, frame_.height, 1, PixelType::Float, frame_.depthMm.data());
    if (shots_.withIds) writeImage(base + "-ids.tif", frame_.width, frame_.height, 1, PixelType::Int32, frame_.vesselId.data());
    saveRegion(areaFramebufferWidth(), fbH_, base + ".png", shots_.withLabels);
    shots_.lastSaved = base + ".png";
  } catch (const std::exception& e) {
    error_ = std::string("screenshot failed: ") + e.what();
    log(error_);
  }
}

// The whole window, panel included, once the newest full-resolution frame is shown.
void Viewer::takeWindowShot() {
  if (!shots_.windowPending || reduced_ || dirty_ || displayedId_ != submittedId_ || !worker_->idle()) return;
  shots_.windowPending = false;
  try {
    std::filesystem::create_directories(options_.screenshotDir);
    const std::string path = nextFreeShotBase(options_.screenshotDir, "tubecast-window-", shots_.windowCount) + ".png";
    saveRegion(fbW_, fbH_, path);
    shots_.lastSaved = path;
  } catch (const std::exception& e) {
    error_ = std::string("screenshot failed: ") + e.what();
    log(error_);
  }
}

void Viewer::logExitSummary() const {
  if (times_.fullFrameMs.empty()) return;
  std::vector<double> v = times_.fullFrameMs;
  std::sort(v.begin(), v.end());
  char line[200];
  std::snprintf(line, sizeof line, "rendered %zu full frames of %dx%d: median %.2f ms, p90 %.2f ms; %zu at reduced resolution", v.size(),
                frame_.width, frame_.height, v[v.size() / 2], v[v.size() * 9 / 10], times_.reducedFrames);
  log(line);
}

int Viewer::run() {
  openWindow();
  worker_ = std::make_unique<RenderWorker>(options_.threads, [this] {
    redraw_.wake();
    glfwPostEmptyEvent();
  });
  requestLoad(options_.volume, options_.tubes);
  while (!glfwWindowShouldClose(window_)) {
    // Wait for input or for the worker's frame; the loop itself never waits for a render.
    const bool busy = dirty_ || loader_.pending() || extract_.job.pending() || shots_.pending || shots_.windowPending || flow_.playing();
    glfwWaitEventsTimeout(busy ? 0.01 : 0.1);
    glfwGetWindowSize(window_, &winW_, &winH_);
    glfwGetFramebufferSize(window_, &fbW_, &fbH_);
    // Minimised or shrunk to nothing: nothing to draw; the loop goes on until it is back.
    const bool hidden = winW_ <= 0 || winH_ <= 0 || fbW_ <= 0 || fbH_ <= 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED);
    if (hidden != hidden_) log(hidden ? "window hidden" : "window shown");
    hidden_ = hidden;
    if (hidden || !redraw_.shouldDraw(busy, ImGui::GetIO().WantTextInput)) continue;
    pollLoad();
    pollExtraction();
    openDropped();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (haveScene_) {
      handleInput();
      handleKeys();
    }
    panel();
    if (haveScene_) contextMenu();
    helpOverlay();
    fileBrowser();
    annotationsOverlay();
    if (haveScene_) {
      log(views_.state.followVisibility(st_.visibility));
      playFlow();
      vesselViewsWindow();
      updateFrame();
      drawOverlay3D();
    }
    drawImage();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    takeWindowShot();
    glfwSwapBuffers(window_);
    releaseHeldKeys();
  }
  worker_.reset();
  logExitSummary();
  return exitStatus_;
}

int runViewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace tc
