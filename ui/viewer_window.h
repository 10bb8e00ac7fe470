#pragma once
// The window's own state, shared by its files: viewer.cpp (the window and the frame loop: load,
// render in the background, display, screenshots), viewer_panels.cpp (the ImGui panel, one
// function per section), viewer_input.cpp (GLFW and ImGui events turned into the actions of
// input_actions.h), viewer_menus.cpp (right-click menu, help), viewer_extract.cpp (the Extract
// panel), viewer_session.cpp (sessions) and viewer_annotations.cpp (orientation and scale over
// the image). Internal to ui/.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "async_loader.h"
#include "flow_playback.h"
#include "extraction_job.h"
#include "file_listing.h"
#include "held_key_releases.h"
#include "model/io/volume_io.h"
#include "gl_display.h"
#include "input_actions.h"
#include "mode_panel.h"
#include "pick.h"
#include "redraw_gate.h"
#include "render_worker.h"
#include "viewer.h"
#include "viewer_state.h"
#include "vessel_view_state.h"
#include "views/view_texture.h"

struct GLFWwindow;
struct ImDrawList;

namespace tc {

using ViewerClock = std::chrono::steady_clock;

// How long the last frames took, for the status lines and the exit summary.
struct FrameTimes {
  double lastFullMs = 0, projectMs = 0, castMs = 0, displayMs = 0;
  std::uint64_t rays = 0;
  std::vector<double> fullFrameMs;  // every full-resolution frame, for the exit summary
  std::size_t reducedFrames = 0;     // frames rendered at reduced resolution during a drag
  std::vector<ViewerClock::time_point> received;  // when the frames of the last second arrived
  // Frames rendered and shown in the last second (not the UI loop's rate); 0 when idle.
  int renderedPerSecond(ViewerClock::time_point now) {
    std::erase_if(received, [&](ViewerClock::time_point t) { return now - t > std::chrono::seconds(1); });
    return static_cast<int>(received.size());
  }
};

// The transfer function being edited, what it was loaded from, and the histograms under it.
struct TransferState {
  std::string spec;  // "auto", a preset name or a file
  TransferFunction function;
  Histogram global, local;
  std::vector<std::uint8_t> localMask;  // the visibility the local histogram was made for
  bool localValid = false;
  TransferEditorState editor;
  char pathField[2048] = {};
};

// A press, drag or click of the mouse in the image area.
struct PointerState {
  bool dragging = false, moved = false;
  double pressX = 0, pressY = 0;
  int releaseMods = 0;  // the modifiers GLFW reported with the last left-button release
};

// The right-click menu: what was under the pointer when it opened.
struct ContextMenuState {
  bool opening = false;     // open it this frame
  bool loggedItems = false; // its items' places logged once (--log-events), for tests to click
  PickInfo pick;
  const Frame* frame = nullptr;
  int x = 0, y = 0;         // the frame pixel
  bool seeding = false;     // on the block view while clicks seed an extraction
  const Scene* scene = nullptr;  // the scene it was opened on
};

struct ScreenshotState {
  bool pending = false, windowPending = false, withDepth = false, withIds = false, withLabels = false;
  int count = 0, windowCount = 0;  // the last numbers used (names skip files already there)
  std::string lastSaved;           // confirmed in the panel
};

// The file browser: one folder's entries, and its DICOM series once asked for.
struct BrowserState {
  bool open = false;
  std::string dir, error;
  std::vector<FolderEntry> entries;
  std::vector<DicomSeries> series;
  bool seriesScanned = false;
  // --log-events: where each entry is drawn, once per folder, on its second frame (when a new
  // window has settled); window tests click there.
  int logPositions = 0;
};

// The Extract panel: the clicks gathered, the job in the background, where the tree is saved.
struct ExtractPanelState {
  bool clickSeeds = false;  // clicks on the block view seed (Alt+click: bone) instead of picking
  ExtractSettings settings;
  ExtractionJob job;
  std::string lastResult;
  char savePath[2048] = {};
};

// The vessel views' pictures (their textures and layouts) and the 3D marker's last place.
struct VesselViewsWindow {
  VesselViewState state;
  ViewTexture cpr, cross, slice;
  ReformatLayout cprLayout, crossLayout, sliceLayout;
  std::unique_ptr<TilePool> pool;  // the views are drawn on the window's thread
  glm::dvec2 markerWindow{-1.0};
  double drawMs = 0;  // the last redraw of the three views
};

class Viewer {
 public:
  static constexpr float kPanelWidth = 360.0f;

  explicit Viewer(const ViewerOptions& o);
  ~Viewer() { shutdown(); }
  int run();

 private:
  // viewer.cpp: the window and the frame loop.
  void openWindow();
  void installCallbacks();
  void holdEarlyKeyReleases();
  void releaseHeldKeys();
  void shutdown();
  void log(const std::string& line) const;
  void requestLoad(const std::string& volume, const std::string& tubes);
  void pollLoad();
  void adoptScene(AsyncSceneLoader::Result& result);
  void openDropped();
  void applyOpeningMargin();
  void loadTransferFunction();
  void transferFunctionChanged();
  void updateFrame();
  void submitFrame(bool interacting);
  void receiveFrames();
  void drawImage();
  void takeScreenshot();
  void takeWindowShot();
  // `annotate`: burn the orientation labels, marker, scale bar and annotationLines() in.
  void saveRegion(int width, int height, const std::string& path, bool annotate = false);
  void logExitSummary() const;
  void cameraChanged();
  void setView(double azimuth, double elevation);
  void select(int vesselIndex);
  float areaWidth() const { return std::max(1.0f, static_cast<float>(winW_) - kPanelWidth); }
  int areaFramebufferWidth() const;
  bool frameAt(double mx, double my, const Frame*& frame, int& x, int& y) const;
  int renderWidth() const;
  int renderHeight() const;

  // viewer_panels.cpp: one function per section of the panel.
  void panel();
  void errorSection();
  void openSection();
  void viewSection();
  void cameraControls();
  void samplingControls();
  void windowLevelControls();
  void renderingSection();
  void transferFunctionSection();
  void useTransferFunction(const std::string& spec);
  void selectionSection();
  void vesselsSection();
  void screenshotSection();
  void statusSection();

  // viewer_flow.cpp: the Flow panel and the cine of particles.
  void startFlow(AsyncSceneLoader::Result& result);
  void flowSection();
  void playFlow();

  // viewer_extract.cpp: the Extract panel and its background job.
  void resetExtraction();
  void extractSection();
  void seedAt(const Frame& frame, int x, int y, bool bone);
  void startOrCancelExtraction();
  void pollExtraction();
  void saveTree();
  void saveSession();
  void openBrowser();
  void browseTo(const std::string& dir);
  void fileBrowser();
  void seriesList();
  void chooseFile(const std::string& path, const std::string& series);
  void restoreSession();

  // views/vessel_views.cpp: the linked vessel views and the 3D overlays.
  void vesselViewsSection();
  void vesselViewsWindow();
  void redrawVesselViews();
  void cprInput();
  void exportProfile();
  void pickPath();
  std::optional<glm::dvec3> windowPointOf(const glm::dvec3& p) const;
  float mainAreaWidth() const { return st_.mode == ViewMode::SideBySide ? areaWidth() / 2 : areaWidth(); }
  void drawCentreline(std::span<const TubePoint> points, std::uint32_t bright, std::uint32_t dim, float thickness);
  void drawOverlay3D();

  // viewer_input.cpp: events to actions.
  void handleInput();
  void handleDrag(double mx, double my);
  void handleClick(double mx, double my);
  void openContextMenu(double mx, double my);
  void contextMenu();
  void helpOverlay();
  void annotationsOverlay();
  void selectionNote();
  void depthLegend(ImDrawList* dl, float w, float h);
  std::vector<std::string> annotationLines() const;
  void centreOn(const glm::dvec3& pointMm);
  void handleKeys();
  void apply(ViewerAction action);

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
  std::string sceneTitle_;  // file names only: for labels burned into screenshots
  bool haveScene_ = false;
  ViewerState st_;
  Frame frame_, blockFrame_;  // blockFrame_: the right half when side by side
  bool dirty_ = true, reduced_ = false;
  double reduction_ = 1.0;
  FrameTimes times_;
  ViewerClock::time_point lastInput_ = ViewerClock::now();

  PickInfo pick_;
  AsyncSceneLoader loader_;
  std::string error_;
  bool initialLoad_ = true;
  int exitStatus_ = 0;
  char volumeField_[2048] = {}, tubesField_[2048] = {};
  // The files and tree frame of the scene shown (for sessions), and the last session saved.
  BrowserState browser_;
  std::string dicomSeries_, dicomSeriesDir_;  // the series chosen in the browser, for that folder
  bool annotate_ = true;         // orientation labels, marker, scale bar over the 3D view
  bool rasCoordinates_ = false;  // show positions in RAS (Slicer's) instead of LPS (ITK's, the files')
  std::string sceneVolume_, sceneTubes_, sceneFrame_, pendingVolume_, pendingTubes_, lastSession_;
  bool focusFileField_ = false;   // Ctrl+O: focus the volume field on the next panel pass
  bool announceFieldFocus_ = false;  // log once the field really takes the keyboard
  HeldKeyReleases heldReleases_;
  ScreenshotState shots_;
  TransferState tf_;
  ExtractPanelState extract_;
  FlowPlayback flow_;
  ViewerClock::time_point lastFlowTick_ = ViewerClock::now();
  VesselViewsWindow views_;
  PointerState pointer_;
  ContextMenuState menu_;
  bool helpOpen_ = false;
  int winW_ = 0, winH_ = 0, fbW_ = 0, fbH_ = 0;
  bool hidden_ = false;  // minimised or zero-sized
  RedrawGate redraw_;  // the window is drawn only when something may have changed
  std::vector<std::string> dropped_;
  std::vector<KeyChord> keys_;  // queued by the key callback with GLFW's modifiers
};

}  // namespace tc
