#include "viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "arcball.h"
#include "async_loader.h"
#include "gl_display.h"
#include "image_output.h"
#include "mode_panel.h"
#include "model/io/file_access.h"
#include "pick.h"
#include "render_worker.h"
#include "renderer/camera_json.h"
#include "model/transfer_presets.h"
#include "renderer/view_defaults.h"
#include "viewer_state.h"

namespace tc {

namespace {

constexpr float kPanelWidth = 360.0f;
constexpr double kSmoothFrameMs = 33.0;  // slower than this while dragging: reduce resolution

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

bool isTreeFile(const std::string& path) {
  const std::string ext = lowercaseExtension(path);
  return ext == ".tre" || ext == ".vtp" || ext == ".swc";
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& o) : options_(o), tfSpec_(o.transferFunction) {
    std::snprintf(volumeField_, sizeof volumeField_, "%s", o.volume.c_str());
    std::snprintf(tubesField_, sizeof tubesField_, "%s", o.tubes.c_str());
    st_.settings.mode = o.mode;
    if (tfSpec_ != "auto") std::snprintf(tfPathField_, sizeof tfPathField_, "%s", tfSpec_.c_str());
  }
  ~Viewer() { shutdown(); }

  int run();

 private:
  void openWindow();
  void shutdown();
  void log(const std::string& line) const {
    if (!options_.logEvents || line.empty()) return;
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  void requestLoad(const std::string& volume, const std::string& tubes);
  void pollLoad();
  void handleInput();
  void handleKeys();
  void panel();
  void renderingPanel();
  // The scene's transfer function from tfSpec_ ("auto", a preset or a file); on failure the
  // automatic one, with the error shown.
  void loadTransferFunction();
  void transferFunctionChanged() {
    st_.settings.mode.transferFunction = std::make_shared<const TransferFunction>(tf_);
    dirty_ = true;
  }
  void submitFrame(bool interacting);
  void receiveFrames();
  void drawImage();
  void takeScreenshot();
  void saveRegion(int width, int height, const std::string& path);
  void cameraChanged() {
    st_.camera.clipTo(sceneBounds(*scene_));
    dirty_ = true;
  }
  void setView(double azimuth, double elevation) {
    Camera c = defaultCamera(*scene_, azimuth, elevation, 1.0, st_.camera.viewAngleDeg, st_.camera.width,
                              st_.camera.height, st_.camera.parallel);
    st_.camera = c;
    cameraChanged();
  }
  // The highlight is part of the display pass: no new render.
  void select(int vesselIndex) {
    st_.selected = vesselIndex;
    st_.display.highlightVesselId = vesselIndex >= 0 ? scene_->tree.vessels()[static_cast<std::size_t>(vesselIndex)].id : -1;
  }
  // The image area in window coordinates, and the frame pixel under a window point.
  float areaWidth() const { return std::max(1.0f, static_cast<float>(winW_) - kPanelWidth); }
  bool frameAt(double mx, double my, const Frame*& frame, int& x, int& y) const;
  int renderWidth() const;
  int renderHeight() const;

  ViewerOptions options_;
  GLFWwindow* window_ = nullptr;
  bool imgui_ = false;
  GlFunctions gl_;
  std::unique_ptr<GlDisplayPass> pass_;
  std::unique_ptr<RenderWorker> worker_;
  std::uint64_t submittedId_ = 0, displayedId_ = 0;
  int fullWidth_ = 0, fullHeight_ = 0;  // the size of the last full-resolution job

  std::shared_ptr<Scene> scene_ = std::make_shared<Scene>();
  std::string sceneName_;
  bool haveScene_ = false;
  ViewerState st_;
  Frame frame_, blockFrame_;  // blockFrame_: the right half when side by side
  bool dirty_ = true, reduced_ = false;
  double reduction_ = 1.0;
  double lastFullMs_ = 0, lastProjectMs_ = 0, lastCastMs_ = 0, lastDisplayMs_ = 0, fps_ = 0;
  std::uint64_t lastRays_ = 0;
  Clock::time_point lastInput_ = Clock::now(), lastLoop_ = Clock::now();

  PickInfo pick_;
  AsyncSceneLoader loader_;
  std::string error_;
  bool initialLoad_ = true;
  int exitStatus_ = 0;
  char volumeField_[2048] = {}, tubesField_[2048] = {};
  bool focusFileField_ = false;
  bool screenshotPending_ = false, windowShotPending_ = false, screenshotDepth_ = false, screenshotIds_ = false;
  int screenshotCount_ = 0;
  std::string tfSpec_;
  TransferFunction tf_;
  Histogram globalHistogram_, localHistogram_;
  std::vector<std::uint8_t> localHistogramMask_;  // the visibility the local histogram was made for
  bool localHistogramValid_ = false;
  TransferEditorState tfEditor_;
  char tfPathField_[2048] = {};
  bool dragging_ = false, dragMoved_ = false;
  double pressX_ = 0, pressY_ = 0;
  int winW_ = 0, winH_ = 0, fbW_ = 0, fbH_ = 0;
  bool hidden_ = false;  // minimised or zero-sized
  std::vector<std::string> dropped_;
  struct KeyPress {
    int key, mods;
  };
  std::vector<KeyPress> keys_;
  int releaseMods_ = 0;
  std::vector<double> fullFrameMs_;  // render time of every full-resolution frame, for the exit summary
};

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
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
    for (int i = 0; i < count; ++i) self->dropped_.emplace_back(paths[i]);
  });
  // Keys and the left button are also queued with the modifiers GLFW reports for each event:
  // a fast Alt+click or Ctrl+Z can press and release everything within one frame, after which
  // ImGui's own modifier state no longer shows it. ImGui chains to these callbacks.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_PRESS) static_cast<Viewer*>(glfwGetWindowUserPointer(w))->keys_.push_back({key, mods});
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
    if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_RELEASE) self->releaseMods_ = mods;
  });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's data
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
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
  if (const auto f = parseTubesFrame(options_.frame)) r.frame = f;
  const std::string what = volume.empty() ? std::string("built-in phantom") : volume + (tubes.empty() ? "" : " + " + tubes);
  if (!loader_.start(std::move(r), what)) error_ = "still loading; try again when it is done";
}

void Viewer::pollLoad() {
  auto result = loader_.take();
  if (!result) return;
  if (!result->scene) {
    error_ = result->error;
    log("load failed " + result->what + ": " + result->error);
    if (initialLoad_) {
      std::fprintf(stderr, "tubecast: %s\n", result->error.c_str());
      exitStatus_ = 2;
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    return;
  }
  std::string warnings;
  for (const std::string& w : result->scene->warnings) {
    std::fprintf(stderr, "tubecast: warning: %s\n", w.c_str());
    log("warning " + w);
    warnings += (warnings.empty() ? "" : "\n") + w;
  }
  scene_ = std::make_shared<Scene>(std::move(result->scene->scene));
  sceneName_ = result->scene->name;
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
  pick_ = {};
  error_ = warnings;  // shown in the panel until dismissed; empty clears an old error
  globalHistogram_ = globalHistogram(scene_->volume, 256);
  localHistogramValid_ = false;
  loadTransferFunction();
  initialLoad_ = false;
  dirty_ = true;
  glfwSetWindowTitle(window_, ("tubecast: " + sceneName_).c_str());
  log("loaded " + result->what);
}

void Viewer::loadTransferFunction() {
  try {
    tf_ = resolveTransferFunction(tfSpec_, scene_->volume, scene_->tree);
  } catch (const std::exception& e) {
    error_ += (error_.empty() ? "" : "\n") + std::string(e.what());
    log(std::string("transfer function failed: ") + e.what());
    tfSpec_ = "auto";
    tf_ = defaultTransferFunction(scene_->volume, scene_->tree);
  }
  if (tf_.kind == TransferFunction::Kind::TwoD) st_.settings.mode.preIntegrated = false;
  tfEditor_ = {};
  transferFunctionChanged();
}

void Viewer::renderingPanel() {
  std::string event;
  const bool blockPath = st_.mode == ViewMode::Block || scene_->tree.empty();
  if (modeControls(st_.settings.mode, scene_->volume, blockPath, event)) dirty_ = true;
  log(event);
  if (!ImGui::CollapsingHeader("Transfer function", compositesColour(st_.settings.mode.compositing) ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  ImGui::TextDisabled("DVR, MIDA and peeling; now: %s", tfSpec_.c_str());
  // A preset, "auto" or a file; one that fails to load leaves the current function as it is.
  const auto usePreset = [&](const std::string& spec) {
    try {
      tf_ = resolveTransferFunction(spec, scene_->volume, scene_->tree);
    } catch (const std::exception& e) {
      error_ = e.what();
      log(std::string("transfer function failed: ") + e.what());
      return;
    }
    tfSpec_ = spec;
    if (tf_.kind == TransferFunction::Kind::TwoD) st_.settings.mode.preIntegrated = false;
    tfEditor_ = {};
    transferFunctionChanged();
    log("transfer function " + spec);
  };
  if (ImGui::Button("auto")) usePreset("auto");
  for (const std::string& name : transferPresetNames()) {
    ImGui::SameLine();
    if (ImGui::Button(name.c_str())) usePreset(name);
  }
  ImGui::InputText("file", tfPathField_, sizeof tfPathField_);
  if (ImGui::Button("Load")) usePreset(tfPathField_);
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    try {
      writeTransferFunction(tfPathField_, tf_);
      log(std::string("saved transfer function ") + tfPathField_);
    } catch (const std::exception& e) {
      error_ = std::string("save failed: ") + e.what();
      log(error_);
    }
  }
  // The local histogram follows the visible vessels.
  const auto mask = st_.visibility.mask();
  if (!localHistogramValid_ || !std::equal(mask.begin(), mask.end(), localHistogramMask_.begin(), localHistogramMask_.end())) {
    localHistogram_ = vesselHistogram(scene_->volume, scene_->tree, mask, 256);
    localHistogramMask_.assign(mask.begin(), mask.end());
    localHistogramValid_ = true;
  }
  if (ImGui::Button("fit to the visible vessels")) {
    const GaussianFit fit = fitGaussian(localHistogram_);
    if (fit.ok) {
      tf_ = automaticTransferFunction(fit);
      tfEditor_ = {};
      transferFunctionChanged();
      char line[128];
      std::snprintf(line, sizeof line, "transfer function fitted: mu %.1f sigma %.1f", fit.mu, fit.sigma);
      log(line);
    }
  }
  event.clear();
  if (transferFunctionEditor(tf_, globalHistogram_, localHistogram_, tfEditor_, event)) transferFunctionChanged();
  log(event);
}

int Viewer::renderWidth() const {
  const int full = static_cast<int>(std::lround(areaWidth() * static_cast<float>(fbW_) / std::max(1, winW_)));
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

void Viewer::handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x, my = io.MousePos.y;
  const bool overImage = mx >= 0 && my >= 0 && mx < areaWidth() && my < winH_;
  const bool free = !io.WantCaptureMouse && overImage;
  bool changed = false;
  // Press, drag, release; a release without a drag is a click.
  for (int b = 0; b < 3; ++b)
    if (ImGui::IsMouseClicked(b) && free) {
      dragging_ = true;
      dragMoved_ = false;
      pressX_ = mx;
      pressY_ = my;
    }
  if (dragging_ && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    if (std::hypot(mx - pressX_, my - pressY_) > 3.0) dragMoved_ = true;
    if (dragMoved_) {
      const double dx = io.MouseDelta.x, dy = io.MouseDelta.y;
      const double scaleToRender = static_cast<double>(st_.camera.height) / std::max(1, winH_);
      if (ImGui::IsMouseDown(0) && !io.KeyShift) {
        const double w = st_.mode == ViewMode::SideBySide ? areaWidth() / 2 : areaWidth();
        arcballDrag(st_.camera, std::fmod(mx - dx, w), my - dy, std::fmod(mx - dx, w) + dx, my, w, winH_);
        changed = true;
      } else if (ImGui::IsMouseDown(2) || (ImGui::IsMouseDown(0) && io.KeyShift)) {
        st_.camera.pan(dx * scaleToRender, dy * scaleToRender);
        changed = true;
      } else if (ImGui::IsMouseDown(1) && io.KeyCtrl) {
        // Radiology-style window/level: horizontal widens the window, vertical moves the level.
        st_.display.window = std::max(1.0, st_.display.window * std::exp(dx * 0.005));
        st_.display.level += dy * st_.display.window * 0.003;
        st_.autoWindowPending = false;
      } else if (ImGui::IsMouseDown(1)) {
        st_.camera.zoom(std::exp(-dy * 0.01));
        changed = true;
      }
    }
  }
  if (dragging_ && (ImGui::IsMouseReleased(0) || ImGui::IsMouseReleased(1) || ImGui::IsMouseReleased(2))) {
    if (!dragMoved_ && ImGui::IsMouseReleased(0)) {
      const Frame* f;
      int x, y;
      if (frameAt(mx, my, f, x, y)) {
        const auto t0 = Clock::now();
        pick_ = pickAt(*f, *scene_, x, y);
        if (pick_.hit && (io.KeyAlt || (releaseMods_ & GLFW_MOD_ALT))) {
          log(st_.hideSubtree(*scene_, pick_.vesselIndex));
          pick_ = {};
          select(-1);
          dirty_ = true;
        } else if (pick_.hit) {
          select(pick_.vesselIndex);
          log("picked vessel " + std::to_string(pick_.vesselId) + " point " + std::to_string(pick_.pointIndex) + " (" +
              std::to_string(msSince(t0)).substr(0, 5) + " ms)");
        } else {
          if (st_.selected >= 0) log("cleared selection");
          select(-1);
        }
      }
    }
    dragging_ = false;
  }
  if (free && io.MouseWheel != 0) {
    st_.camera.zoom(std::pow(1.1, io.MouseWheel));
    changed = true;
  }
  if (changed) {
    cameraChanged();
    lastInput_ = Clock::now();
  }
}

void Viewer::handleKeys() {
  ImGuiIO& io = ImGui::GetIO();
  std::vector<KeyPress> keys;
  keys.swap(keys_);
  if (io.WantCaptureKeyboard) return;  // typing into a field
  for (const KeyPress& k : keys) {
    const bool ctrl = k.mods & GLFW_MOD_CONTROL;
    if (ctrl && k.key == GLFW_KEY_Z) {
      const std::string s = st_.undoVisibility();
      if (!s.empty()) {
        log(s);
        dirty_ = true;
      }
      continue;
    }
    if (ctrl && k.key == GLFW_KEY_Q) {
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
      continue;
    }
    if (ctrl && k.key == GLFW_KEY_O) {
      focusFileField_ = true;
      continue;
    }
    if (ctrl || (k.mods & GLFW_MOD_ALT)) continue;
    switch (k.key) {
      case GLFW_KEY_R:
        st_.camera = st_.home;
        cameraChanged();
        log("reset view");
        break;
      case GLFW_KEY_H:
        if (st_.selected >= 0) log(st_.hideSubtree(*scene_, st_.selected)), dirty_ = true;
        break;
      case GLFW_KEY_I:
        if (st_.selected >= 0) log(st_.isolateSubtree(*scene_, st_.selected)), dirty_ = true;
        break;
      case GLFW_KEY_A:
        log(st_.showAll());
        dirty_ = true;
        break;
      case GLFW_KEY_S:
        if (k.mods & GLFW_MOD_SHIFT) windowShotPending_ = true;  // the whole window, panel included
        else screenshotPending_ = true;
        break;
      case GLFW_KEY_D:
        st_.display.depthCue = !st_.display.depthCue;
        break;
      case GLFW_KEY_P:
        st_.camera.parallel = !st_.camera.parallel;
        st_.camera.parallelScale = st_.camera.distance() * std::tan(0.5 * st_.camera.viewAngleDeg * M_PI / 180.0);
        cameraChanged();
        break;
      case GLFW_KEY_RIGHT_BRACKET:
      case GLFW_KEY_LEFT_BRACKET: {
        st_.settings.tubes.margin = std::clamp(st_.settings.tubes.margin + (k.key == GLFW_KEY_RIGHT_BRACKET ? 0.25 : -0.25), 1.0, 3.0);
        dirty_ = true;
        char line[64];
        std::snprintf(line, sizeof line, "margin %.2f", st_.settings.tubes.margin);
        log(line);
        break;
      }
      case GLFW_KEY_M: {
        ModeSettings& m = st_.settings.mode;
        m.compositing = static_cast<Compositing>((static_cast<int>(m.compositing) + 1) % 5);
        dirty_ = true;
        log(std::string("mode ") + compositingName(m.compositing));
        break;
      }
      case GLFW_KEY_L:
        st_.settings.mode.loopback.enabled = !st_.settings.mode.loopback.enabled;
        dirty_ = true;
        log(st_.settings.mode.loopback.enabled ? "loopback on" : "loopback off");
        break;
      case GLFW_KEY_1: st_.mode = ViewMode::Selective, dirty_ = true; break;
      case GLFW_KEY_2: st_.mode = ViewMode::Block, dirty_ = true; break;
      case GLFW_KEY_3: st_.mode = ViewMode::SideBySide, dirty_ = true; break;
      case GLFW_KEY_ESCAPE:
        select(-1);
        pick_ = {};
        break;
      default: break;
    }
  }
}

void Viewer::submitFrame(bool interacting) {
  // While the user drags and a full frame is slower than smooth, render fewer pixels.
  reduction_ = interacting && lastFullMs_ > kSmoothFrameMs ? std::clamp(std::sqrt(kSmoothFrameMs / lastFullMs_), 0.25, 1.0) : 1.0;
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
  frame_ = std::move(r->frame);
  blockFrame_ = std::move(r->blockFrame);
  displayedId_ = r->id;
  reduced_ = r->reduced;
  if (!reduced_) {
    lastFullMs_ = r->ms;
    fullFrameMs_.push_back(r->ms);
  } else {
    lastFullMs_ = std::max(lastFullMs_ * 0.9, r->ms / (reduction_ * reduction_));
  }
  lastProjectMs_ = r->stats.project.projectMs + r->blockStats.project.projectMs;
  lastCastMs_ = r->stats.cast.castMs + r->blockStats.cast.castMs;
  lastRays_ = r->stats.cast.raysCast + r->blockStats.cast.raysCast;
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
  const auto t0 = Clock::now();
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, fbW_, fbH_);
  gl_.ClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  if (!haveScene_ || frame_.width == 0) return;
  const int areaFb = static_cast<int>(std::lround(areaWidth() * static_cast<float>(fbW_) / std::max(1, winW_)));
  if (st_.mode == ViewMode::SideBySide && blockFrame_.width > 0) {
    pass_->draw(frame_, st_.display, 0, 0, areaFb / 2, fbH_);
    pass_->draw(blockFrame_, st_.display, areaFb / 2, 0, areaFb - areaFb / 2, fbH_);
  } else {
    pass_->draw(frame_, st_.display, 0, 0, areaFb, fbH_);
  }
  lastDisplayMs_ = msSince(t0);
  // A screenshot shows the current state: the newest job's full-resolution frame.
  if (screenshotPending_ && !reduced_ && !dirty_ && displayedId_ == submittedId_ && worker_->idle()) takeScreenshot();
}

void Viewer::saveRegion(int width, int height, const std::string& path) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4), rgb(static_cast<std::size_t>(width) * height * 3);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c)
        rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c] = rgba[(static_cast<std::size_t>(height - 1 - y) * width + x) * 4 + c];
  writeImage(path, width, height, 3, PixelType::UInt8, rgb.data());
  std::printf("screenshot %s\n", path.c_str());
  std::fflush(stdout);
}

void Viewer::takeScreenshot() {
  screenshotPending_ = false;
  const int areaFb = static_cast<int>(std::lround(areaWidth() * static_cast<float>(fbW_) / std::max(1, winW_)));
  try {
    std::filesystem::create_directories(options_.screenshotDir);
    const std::string base = options_.screenshotDir + "/tubecast-" + std::to_string(++screenshotCount_);
    if (screenshotDepth_) writeImage(base + "-depth.exr", frame_.width, frame_.height, 1, PixelType::Float, frame_.depthMm.data());
    if (screenshotIds_) writeImage(base + "-ids.tif", frame_.width, frame_.height, 1, PixelType::Int32, frame_.vesselId.data());
    saveRegion(areaFb, fbH_, base + ".png");
  } catch (const std::exception& e) {
    error_ = std::string("screenshot failed: ") + e.what();
    log(error_);
  }
}

void Viewer::panel() {
  ImGui::SetNextWindowPos(ImVec2(areaWidth(), 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, static_cast<float>(winH_)));
  ImGui::Begin("tubecast", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (!error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", error_.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) error_.clear();
    ImGui::Separator();
  }
  if (loader_.busy()) {
    ImGui::Text("loading...");
    ImGui::ProgressBar(static_cast<float>(loader_.progress()));
  }
  if (haveScene_) ImGui::TextWrapped("%s", sceneName_.c_str());
  // Files.
  if (ImGui::CollapsingHeader("Open", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (focusFileField_) {
      ImGui::SetKeyboardFocusHere();
      focusFileField_ = false;
    }
    bool go = ImGui::InputText("volume", volumeField_, sizeof volumeField_, ImGuiInputTextFlags_EnterReturnsTrue);
    go |= ImGui::InputText("tubes", tubesField_, sizeof tubesField_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Open") || go) requestLoad(volumeField_, tubesField_);
    ImGui::SameLine();
    if (ImGui::Button("Phantom")) requestLoad("", "");
    ImGui::TextDisabled("or drop files on the window");
  }
  if (!haveScene_) {
    ImGui::End();
    return;
  }
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    int mode = static_cast<int>(st_.mode);
    if (ImGui::Combo("mode", &mode, "selective\0block\0side by side\0")) {
      st_.mode = static_cast<ViewMode>(mode);
      dirty_ = true;
    }
    if (ImGui::Button("Anterior")) setView(0, 0);
    ImGui::SameLine();
    if (ImGui::Button("Lateral")) setView(90, 0);
    ImGui::SameLine();
    if (ImGui::Button("Superior")) setView(0, 90);
    ImGui::SameLine();
    if (ImGui::Button("Reset (R)")) {
      st_.camera = st_.home;
      cameraChanged();
    }
    if (ImGui::Checkbox("orthographic (P)", &st_.camera.parallel)) {
      st_.camera.parallelScale = st_.camera.distance() * std::tan(0.5 * st_.camera.viewAngleDeg * M_PI / 180.0);
      cameraChanged();
    }
    float fov = static_cast<float>(st_.camera.viewAngleDeg);
    if (!st_.camera.parallel && ImGui::SliderFloat("field of view", &fov, 1.0f, 120.0f, "%.0f deg")) {
      st_.camera.viewAngleDeg = fov;
      cameraChanged();
    }
    float margin = static_cast<float>(st_.settings.tubes.margin);
    if (ImGui::SliderFloat("fuzzy margin", &margin, 1.0f, 3.0f, "%.2f x r")) {
      st_.settings.tubes.margin = margin;
      dirty_ = true;
      lastInput_ = Clock::now();
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      char line[64];
      std::snprintf(line, sizeof line, "margin %.2f", st_.settings.tubes.margin);
      log(line);
    }
    float extra = static_cast<float>(st_.settings.tubes.extraMarginMm);
    if (ImGui::SliderFloat("extra margin", &extra, 0.0f, 5.0f, "%.1f mm")) {
      st_.settings.tubes.extraMarginMm = extra;
      dirty_ = true;
    }
    float step = static_cast<float>(st_.settings.sampling.stepVoxels);
    if (ImGui::SliderFloat("step", &step, 0.125f, 2.0f, "%.3f voxel")) {
      st_.settings.sampling.stepVoxels = step;
      dirty_ = true;
    }
    bool vesselsBox = st_.settings.blockBox == BlockBox::Vessels;
    if (ImGui::Checkbox("block: vessels' box only", &vesselsBox)) {
      st_.settings.blockBox = vesselsBox ? BlockBox::Vessels : BlockBox::Volume;
      dirty_ = true;
    }
    float scale = static_cast<float>(st_.resolutionScale);
    if (ImGui::SliderFloat("resolution", &scale, 0.25f, 1.0f, "%.2f")) {
      st_.resolutionScale = scale;
      dirty_ = true;
    }
    const double lo = scene_->volume.valueMin(), hi = scene_->volume.valueMax();
    float window = static_cast<float>(st_.display.window * scene_->volume.valueScale);
    float level = static_cast<float>(scene_->volume.toValue(st_.display.level));
    bool wl = ImGui::SliderFloat("window", &window, static_cast<float>((hi - lo) * 0.001 + 1e-6), static_cast<float>(hi - lo), "%.1f");
    wl |= ImGui::SliderFloat("level", &level, static_cast<float>(lo), static_cast<float>(hi), "%.1f");
    if (wl) {
      st_.display.window = window / scene_->volume.valueScale;
      st_.display.level = scene_->volume.toStored(level);
      st_.autoWindowPending = false;
      dirty_ = true;
    }
    ImGui::TextDisabled("Ctrl + right drag: window / level");
    if (ImGui::Button("Auto window")) {
      st_.autoWindowPending = true;
      dirty_ = true;
    }
    ImGui::SameLine();
    ImGui::Checkbox("depth cue (D)", &st_.display.depthCue);
  }
  if (ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) renderingPanel();
  if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (pick_.hit) {
      ImGui::Text("vessel %d  (parent %d, depth %d)", pick_.vesselId, pick_.parentId, pick_.depthInTree);
      ImGui::Text("points %d, point %d", pick_.pointCount, pick_.pointIndex);
      ImGui::Text("at %.1f, %.1f, %.1f mm", pick_.positionMm.x, pick_.positionMm.y, pick_.positionMm.z);
      ImGui::Text("radius %.2f mm", pick_.radiusMm);
      if (std::isnan(pick_.value)) ImGui::Text("no image data here");
      else ImGui::Text("%s %.1f at depth %.1f mm", st_.settings.mode.compositing == Compositing::Mip ? "MIP" : "value", pick_.value, pick_.depthMm);
      if (ImGui::Button("Hide subtree (H)")) log(st_.hideSubtree(*scene_, pick_.vesselIndex)), dirty_ = true;
      ImGui::SameLine();
      if (ImGui::Button("Isolate (I)")) log(st_.isolateSubtree(*scene_, pick_.vesselIndex)), dirty_ = true;
    } else {
      ImGui::TextDisabled("click a vessel; Alt+click hides its subtree");
    }
    if (ImGui::Button("Show all (A)")) log(st_.showAll()), dirty_ = true;
    ImGui::SameLine();
    if (ImGui::Button("Undo (Ctrl+Z)")) {
      const std::string s = st_.undoVisibility();
      if (!s.empty()) log(s), dirty_ = true;
    }
  }
  if (ImGui::CollapsingHeader("Vessels")) {
    ImGui::BeginChild("vessels", ImVec2(0, 220), true);
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(scene_->tree.vesselCount()));
    while (clipper.Step())
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const Vessel& v = scene_->tree.vessels()[static_cast<std::size_t>(i)];
        ImGui::PushID(i);
        bool on = st_.visibility.visible(i);
        if (ImGui::Checkbox("##visible", &on)) log(st_.setVisible(*scene_, i, on)), dirty_ = true;
        ImGui::SameLine();
        char label[96];
        std::snprintf(label, sizeof label, "%*svessel %d (%u points)", 2 * std::min(scene_->tree.depth(i), 8), "", v.id, v.pointCount);
        if (ImGui::Selectable(label, st_.selected == i)) {
          select(i);
          pick_ = {};
          pick_.hit = true;
          pick_.vesselIndex = i;
          pick_.vesselId = v.id;
          pick_.parentId = v.parentId;
          pick_.depthInTree = scene_->tree.depth(i);
          pick_.pointCount = static_cast<int>(v.pointCount);
          pick_.value = NAN;
          log("selected vessel " + std::to_string(v.id));
        }
        ImGui::PopID();
      }
    ImGui::EndChild();
  }
  if (ImGui::CollapsingHeader("Screenshot")) {
    ImGui::Checkbox("with depth (.exr)", &screenshotDepth_);
    ImGui::SameLine();
    ImGui::Checkbox("with ids (.tif)", &screenshotIds_);
    if (ImGui::Button("Screenshot (S)")) screenshotPending_ = true;
  }
  ImGui::Separator();
  ImGui::Text("%.1f fps, %.1f ms per frame%s", fps_, lastFullMs_, reduced_ ? " (reduced)" : "");
  ImGui::Text("project %.1f ms, cast %.1f ms, display %.2f ms", lastProjectMs_, lastCastMs_, lastDisplayMs_);
  ImGui::Text("%llu rays, %d x %d px, %d threads", static_cast<unsigned long long>(lastRays_), frame_.width, frame_.height, worker_->threads());
  ImGui::End();
}

int Viewer::run() {
  openWindow();
  worker_ = std::make_unique<RenderWorker>(options_.threads, [] { glfwPostEmptyEvent(); });
  requestLoad(options_.volume, options_.tubes);
  while (!glfwWindowShouldClose(window_)) {
    // Wait for input or for the worker's frame; the loop itself never waits for a render.
    if (!dirty_ && !loader_.busy() && !screenshotPending_ && !windowShotPending_) glfwWaitEventsTimeout(loader_.busy() ? 0.05 : 0.1);
    else glfwWaitEventsTimeout(0.01);
    glfwGetWindowSize(window_, &winW_, &winH_);
    glfwGetFramebufferSize(window_, &fbW_, &fbH_);
    // Minimised or shrunk to nothing: nothing to draw; the loop goes on until it is back.
    const bool hidden = winW_ <= 0 || winH_ <= 0 || fbW_ <= 0 || fbH_ <= 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED);
    if (hidden != hidden_) log(hidden ? "window hidden" : "window shown");
    hidden_ = hidden;
    if (hidden) continue;
    pollLoad();
    if (!dropped_.empty()) {
      std::string volume, tubes;
      for (const std::string& p : dropped_) (isTreeFile(p) ? tubes : volume) = p;
      dropped_.clear();
      if (volume.empty() && haveScene_) volume = volumeField_;  // a tree alone: keep the volume
      std::snprintf(volumeField_, sizeof volumeField_, "%s", volume.c_str());
      std::snprintf(tubesField_, sizeof tubesField_, "%s", tubes.c_str());
      requestLoad(volume, tubes);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (haveScene_) {
      handleInput();
      handleKeys();
    }
    panel();
    if (haveScene_) {
      receiveFrames();
      const bool interacting = dragging_ && dragMoved_;
      // The image size follows the window (resizing re-renders at the new size).
      const double keep = reduction_;
      reduction_ = 1.0;
      if (renderWidth() != fullWidth_ || renderHeight() != fullHeight_) dirty_ = true;
      reduction_ = keep;
      // Refine to full resolution when the view is still.
      if (!interacting && reduced_ && displayedId_ == submittedId_ && worker_->idle()) dirty_ = true;
      if (dirty_) submitFrame(interacting);
    }
    drawImage();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (windowShotPending_ && !reduced_ && !dirty_ && displayedId_ == submittedId_ && worker_->idle()) {
      windowShotPending_ = false;
      try {
        std::filesystem::create_directories(options_.screenshotDir);
        saveRegion(fbW_, fbH_, options_.screenshotDir + "/tubecast-window-" + std::to_string(++screenshotCount_) + ".png");
      } catch (const std::exception& e) {
        error_ = std::string("screenshot failed: ") + e.what();
        log(error_);
      }
    }
    glfwSwapBuffers(window_);
    const double loopMs = msSince(lastLoop_);
    lastLoop_ = Clock::now();
    fps_ = fps_ == 0 ? 1000.0 / std::max(loopMs, 1e-3) : 0.9 * fps_ + 0.1 * 1000.0 / std::max(loopMs, 1e-3);
  }
  worker_.reset();
  if (!fullFrameMs_.empty()) {
    std::vector<double> v = fullFrameMs_;
    std::sort(v.begin(), v.end());
    char line[160];
    std::snprintf(line, sizeof line, "rendered %zu full frames of %dx%d: median %.2f ms, p90 %.2f ms", v.size(), frame_.width, frame_.height,
                  v[v.size() / 2], v[v.size() * 9 / 10]);
    log(line);
  }
  return exitStatus_;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace tc
