// `tubecast render`: one frame to an image file, headless. With no inputs, the built-in phantom.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <unistd.h>


#include "cli_enum.h"
#include "commands.h"
#include "image_size.h"
#include "ui/image_output.h"
#include "model/input_error.h"
#include "model/load_limits.h"
#include "model/io/tree_io.h"
#include "model/scene_loader.h"
#include "renderer/camera_json.h"
#include "renderer/display.h"
#include "renderer/frame_renderer.h"
#include "model/visibility.h"
#include "flow_options.h"
#include "margin_option.h"
#include "mode_options.h"
#include "scene_setup.h"
#include "ui/display_pass.h"
#include "ui/session.h"
#include "renderer/annotations.h"
#include "renderer/lines/line_frame.h"
#include "model/transfer_presets.h"

namespace tc {

namespace {

struct RenderOptions {
  std::string volume, tubes, output, frame, size = "500x500";
  std::string valueOut, depthOut, idsOut, cameraIn, cameraOut, gl = "osmesa";
  double fov = 20, azimuth = 0, elevation = 0, zoom = 1;
  double window = std::nan(""), level = std::nan("");
  std::vector<int> hide;
  int isolate = -1, highlight = -1;
  bool depthCue = false, stats = false, parallel = false, annotate = false;
  int threads = 0, rotation = 0;
  ViewSettings view;  // the options bind straight into it (the mode's: through `mode`)
  ModeOptions mode;
  bool pathGiven = false;  // --path on the command line
  bool viewGiven = false;  // --azimuth or --elevation on the command line
  std::string session;     // a session JSON: its files, camera, hidden vessels, settings, window/level
  std::string margin = "auto";
  FlowOptions flow;
};

// Registers the options; returns --size's, whose count says whether the size was given.
CLI::Option* addRenderOptions(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("volume", o.volume, "Volume file or DICOM folder");
  cmd.add_option("--tubes", o.tubes, "Vessel tree (.tre .vtp .swc .vtk)");
  cmd.add_option("--tubes-frame", o.frame, kTubesFrameHelp);
  cmd.add_option("-o,--output", o.output, "Output image (.png, .tif, .exr, ...)")->required();
  addEnumOption(cmd, "--path", o.view.path, {{"selective", RenderPath::Selective}, {"block", RenderPath::Block}},
                "selective (through the vessels' footprints) or block (the whole box)");
  addModeOptions(cmd, o.mode);
  addEnumOption(cmd, "--block-box", o.view.blockBox, {{"volume", BlockBox::Volume}, {"vessels", BlockBox::Vessels}},
                "Box for block rendering: the volume's or the vessels'");
  CLI::Option* sizeOpt = cmd.add_option("--size", o.size, "Image size WxH")->check(imageSizeCheck())->capture_default_str();
  cmd.add_option("--fov", o.fov, "Vertical field of view in degrees")->check(CLI::Range(0.1, 179.0))->capture_default_str();
  cmd.add_flag("--parallel", o.parallel, "Orthographic projection");
  cmd.add_option("--azimuth", o.azimuth, "Degrees about the superior axis (0: anterior view; default: the standard view the tree spreads widest across)")->capture_default_str();
  cmd.add_option("--elevation", o.elevation, "Degrees towards superior")->check(CLI::Range(-90.0, 90.0))->capture_default_str();
  cmd.add_option("--zoom", o.zoom, "Zoom factor (1 fits the tree, or the volume)")->check(CLI::Range(1e-3, 1e3))->capture_default_str();
  cmd.add_option("--camera", o.cameraIn, "Camera JSON with VTK's fields (overrides azimuth/elevation/zoom/fov)");
  cmd.add_option("--camera-out", o.cameraOut, "Write the camera used as JSON (VTK's fields)");
  addMarginOption(cmd, o.margin);
  addFlowOptions(cmd, o.flow, true);
  cmd.add_option("--extra-margin", o.view.tubes.extraMarginMm, "Extra margin in mm added to every radius")->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  cmd.add_option("--simplify", o.view.tubes.simplifyTolerance, "Projection: drop centreline points within this fraction of their radius of the simplified tube (0: exact)")
      ->check(CLI::Range(0.0, 0.5))->capture_default_str();
  cmd.add_flag_callback("--no-coarse", [&o] { o.view.tubes.coarseToFine = false; },
                        "Projection: resolve every pixel (no interpolating between the pixels of even x and y)");
  cmd.add_flag_callback("--exact", [&o] { o.view.tubes.coarseToFine = false; o.view.tubes.simplifyTolerance = 0; },
                        "Projection: the exact definition at every pixel (--simplify 0 --no-coarse)");
  addEnumOption(cmd, "--vessels", o.view.sampling.vessels, {{"every", RayVessels::Every}, {"nearest", RayVessels::Nearest}},
                "Selective path: sample every vessel on a ray (no dark seams where vessels cross) or only the nearest one (the paper's rule)");
  cmd.add_flag_callback("--no-refine-peak", [&o] { o.view.sampling.refinePeak = false; },
                        "MIP: keep the maximum of the samples at the step (no refinement about it)");
  cmd.add_option("--step", o.view.sampling.stepVoxels, "Sample step in units of the smallest voxel spacing")->check(CLI::Range(1e-3, 100.0))->capture_default_str();
  cmd.add_option("--session", o.session, "Render what this session (saved with Ctrl+S in the window) shows");
  cmd.add_option("--window", o.window, "Display window (value units; default: the frame's 1st (selective) or 50th (block) to 99.8th percentile)");
  cmd.add_option("--level", o.level, "Display level (value units)");
  cmd.add_flag("--depth-cue", o.depthCue, "Colour each pixel by the depth of its maximum");
  cmd.add_flag("--annotate", o.annotate, "Burn in the orientation letters, marker, scale bar (at the focal plane), the depth legend, the file and window/level");
  cmd.add_option("--hide", o.hide, "Hide these vessels and their subtrees (ids, comma separated)")->delimiter(',');
  cmd.add_option("--isolate", o.isolate, "Show only this vessel's subtree");
  cmd.add_option("--highlight", o.highlight, "Highlight this vessel");
  cmd.add_option("--value-out", o.valueOut, "Float image of the chosen sample's value (MIP, CVP: the maximum; colour modes: the largest contribution) in data units (NaN where no value), e.g. .tif or .exr");
  cmd.add_option("--depth-out", o.depthOut, "Float image of the depth of the maximum in mm");
  cmd.add_option("--ids-out", o.idsOut, "32-bit image of the vessel id per pixel (-1 none), e.g. .tif");
  cmd.add_option("--gl", o.gl, "Display pass: osmesa, egl (headless GL) or none (CPU)")
      ->check(CLI::IsMember({"osmesa", "egl", "none"}))->capture_default_str();
  cmd.add_option("--threads", o.threads, "Threads (0: all cores)")->check(CLI::Range(0, 256));
  cmd.add_option("--rotation", o.rotation, "Also time N frames of a full turn about the focal point and print medians")
      ->check(CLI::Range(0, 3600));
  cmd.add_flag("--stats", o.stats, "Print pixels covered, rays cast, samples and the time of each pass");
  return sizeOpt;
}

// Fitted to the tree's bounding sphere (or the volume's), or read from JSON (then resized only
// if --size was given, and clipped to the scene if the file has no clipping range).
// `viewName`: the standard view chosen when none was given (said in the "wrote" line).
Camera cameraFor(const RenderOptions& o, const Scene& s, int w, int h, bool sizeGiven, std::string& viewName) {
  double azimuth = o.azimuth, elevation = o.elevation;
  if (!o.viewGiven && o.cameraIn.empty()) {  // the window's opening view: the tree's widest spread
    const StandardView v = widestStandardView(s);
    azimuth = v.azimuthDeg;
    elevation = v.elevationDeg;
    viewName = v.name;
  }
  Camera camera = defaultCamera(s, azimuth, elevation, o.zoom, o.fov, w, h, o.parallel);
  if (o.cameraIn.empty()) return camera;
  bool hasClip = false;
  camera = readCamera(o.cameraIn, camera, &hasClip);
  if (sizeGiven) {
    camera.width = w;
    camera.height = h;
  }
  if (!hasClip) camera.clipTo(sceneBounds(s));
  return camera;
}

Visibility visibilityFor(const RenderOptions& o, const Scene& s) {
  Visibility visibility(s.tree);
  for (int id : o.hide) visibility.hideSubtree(s.tree, vesselIndexOrThrow(s.tree, id, "--hide"));
  if (o.isolate >= 0 || o.isolate < -1) visibility.isolateSubtree(s.tree, vesselIndexOrThrow(s.tree, o.isolate, "--isolate"));
  if (o.highlight != -1) vesselIndexOrThrow(s.tree, o.highlight, "--highlight");
  return visibility;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The same view turned about the view up in N steps; medians of each pass.
void timeRotation(FrameRenderer& renderer, const Scene& s, const Visibility& visibility, Camera c, const ViewSettings& view, int frames) {
  std::vector<double> project, cast, total;
  Frame f;
  for (int k = 0; k < frames; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const RenderStats st = renderer.render(s, visibility.mask(), c, view, f);
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    project.push_back(st.project.projectMs);
    cast.push_back(st.cast.castMs);
    c.orbit(360.0 / frames, 0.0);
  }
  std::printf("rotation of %d frames: median %.2f ms per frame (project %.2f ms, cast %.2f ms), min %.2f, max %.2f\n", frames,
              medianOf(total), medianOf(project), medianOf(cast), *std::min_element(total.begin(), total.end()),
              *std::max_element(total.begin(), total.end()));
}

// The float and id planes and the camera, where asked for.
void writeExtras(const RenderOptions& o, const Scene& s, const Frame& frame, const Camera& camera) {
  const int w = frame.width, h = frame.height;
  if (!o.valueOut.empty()) {
    std::vector<float> values(frame.value.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = std::isnan(frame.value[i]) ? frame.value[i] : static_cast<float>(s.volume.toValue(frame.value[i]));
    writeImage(o.valueOut, w, h, 1, PixelType::Float, values.data());
  }
  if (!o.depthOut.empty()) writeImage(o.depthOut, w, h, 1, PixelType::Float, frame.depthMm.data());
  if (!o.idsOut.empty()) writeImage(o.idsOut, w, h, 1, PixelType::Int32, frame.vesselId.data());
  if (!o.cameraOut.empty()) writeCamera(o.cameraOut, camera);
}

void printStats(const RenderStats& stats, const DisplayOptions& d, const Scene& s, double displayMs, int threads) {
  std::printf("window %.9g level %.9g (data units)\n", d.window * s.volume.valueScale, s.volume.toValue(d.level));
  // Every-vessel MIP and the compositing modes cast through at most Footprint::kMaxIntervals intervals per pixel.
  const std::string dropped = stats.project.intervalsDropped ? ", intervals beyond " + std::to_string(Footprint::kMaxIntervals) +
                                                                " per pixel dropped: " + std::to_string(stats.project.intervalsDropped)
                                                          : "";
  std::printf("primitives %llu, pixel tests %llu (%llu hits), pixels covered %llu, rays cast %llu, samples %llu; project %.2f ms, cast %.2f ms, display %.2f ms; threads %d%s\n",
              static_cast<unsigned long long>(stats.project.primitives), static_cast<unsigned long long>(stats.project.pixelTests),
              static_cast<unsigned long long>(stats.project.pixelHits), static_cast<unsigned long long>(stats.project.covered),
              static_cast<unsigned long long>(stats.cast.raysCast), static_cast<unsigned long long>(stats.cast.samples), stats.project.projectMs,
              stats.cast.castMs, displayMs, threads, dropped.c_str());
}

// A session sets the scene and everything about the view; only what the output is stays with the
// command line (a second source for the same setting would leave one silently ignored).
void excludeWhatTheSessionSets(CLI::App& cmd) {
  static const std::set<std::string> kWithSession = {"--session", "--output", "--size", "--value-out", "--depth-out", "--ids-out",
                                                     "--camera-out", "--gl", "--stats", "--threads", "--rotation", "--help", "--memory-limit",
                                                     "--annotate"};
  CLI::Option* session = cmd.get_option("--session");
  for (CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (opt != session && !kWithSession.count(name)) session->excludes(opt);
  }
}

// The session's view, as the window would restore it, on the loaded scene.
struct SessionView {
  ViewerState state;
  Session session;
};
SessionView sessionView(const std::string& path, const Scene& s, int w, int h) {
  SessionView v;
  v.session = readSession(path);
  v.state.reset(s, w, h);
  applySession(v.session, s, path, v.state);
  return v;
}

int runRender(RenderOptions o, bool sizeGiven) {
  std::optional<SessionView> fromSession;
  if (!o.session.empty()) {
    const Session s = readSession(o.session);
    o.volume = s.volume;
    o.tubes = s.tubes;
    o.frame = s.tubesFrame;
  }
  const ImageSize size = parseImageSize(o.size, "--size");
  const int w = size.width, h = size.height;
  // A frame and a footprint hold about 40 bytes per pixel.
  checkAllocation(LoadLimits{}, std::uint64_t{40} * static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h), "--size " + o.size, "the image");
  const std::optional<VelocityField> field = o.flow.given() ? std::optional(readFlowField(o.flow)) : std::nullopt;
  const LoadedScene loaded = loadCommandScene(o.volume, o.tubes, o.frame, o.flow, field ? &*field : nullptr);
  const Scene& s = loaded.scene;
  if (!o.session.empty()) fromSession = sessionView(o.session, s, w, h);
  ViewSettings view = fromSession ? fromSession->state.settings : o.view;
  if (!fromSession) view.tubes.margin = resolveMargin(o.margin, s);
  if (view.path == RenderPath::Selective && s.tree.empty()) {
    if (o.pathGiven) throw InputError("--path selective needs a vessel tree (--tubes TREE); use --path block for the volume alone");
    // A volume alone: the block view of all of it, said so, with the way to a tree.
    std::fprintf(stderr, "tubecast: %s: no vessel tree: the block MIP of the whole volume (`tubecast extract` makes a tree)\n", loaded.name.c_str());
    view.path = RenderPath::Block;
  }
  const RenderPath path = view.path;
  std::string viewName;
  const Camera camera = fromSession ? fromSession->state.camera : cameraFor(o, s, w, h, sizeGiven, viewName);
  const Visibility visibility = fromSession ? fromSession->state.visibility : visibilityFor(o, s);
  if (!fromSession) view.mode = resolveModeOptions(o.mode, s);
  else if (compositesColour(view.mode.compositing) && !view.mode.transferFunction)
    view.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
  TilePool& pool = sharedPool(o.threads);
  FrameRenderer renderer(pool);
  Frame frame;
  const std::optional<FlowFrame> flow = field ? std::optional(drawFlow(o.flow, *field, s, view.mode, camera, pool)) : std::nullopt;
  const RenderStats stats = renderer.render(s, visibility.mask(), camera, view, frame, flow ? flow->rayEnds(o.flow.linesInFront) : std::span<const float>());
  if (flow) attachLines(flow->image, o.flow.linesInFront, frame);

  const double window = fromSession ? fromSession->session.windowValue : o.window;
  const double level = fromSession ? fromSession->session.levelValue : o.level;
  DisplayOptions d = displayForFrame(s, camera, frame, path == RenderPath::Selective, window, level);
  d.depthCue = fromSession ? fromSession->session.depthCue : o.depthCue;
  d.highlightVesselId = o.highlight;
  const auto displayStart = std::chrono::steady_clock::now();
  std::string backend;
  auto rgb = runDisplayPass(frame, d, parseDisplayBackend(o.gl), &backend);
  if (o.annotate) {
    char wl[96];
    std::snprintf(wl, sizeof wl, "W %.0f L %.0f  %s", d.window * s.volume.valueScale, s.volume.toValue(d.level), compositingName(view.mode.compositing));
    std::vector<std::string> lines{loaded.title, wl};
    if (path == RenderPath::Selective && s.volume.voxelCount() > 0) lines.push_back(selectionNoteText(view.tubes.margin, view.tubes.extraMarginMm));
    burnAnnotations(rgb, camera, d, lines);
  }
  const double displayMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - displayStart).count();
  if (o.rotation > 0) timeRotation(renderer, s, visibility, camera, view, o.rotation);
  writeImage(o.output, w, h, 3, PixelType::UInt8, rgb.data());
  writeExtras(o, s, frame, camera);
  const std::string seen = viewName.empty() ? "" : ", " + viewName + " view (the widest; --azimuth/--elevation for another)";
  char margin[48] = "";
  if (path == RenderPath::Selective) std::snprintf(margin, sizeof margin, ", margin %.3g%s", view.tubes.margin, o.margin == "auto" && !fromSession ? " (auto)" : "");
  std::printf("wrote %s (%dx%d, %s %s of %s%s%s, display %s)\n", o.output.c_str(), w, h, path == RenderPath::Block ? "block" : "selective",
              compositingName(view.mode.compositing), loaded.name.c_str(), seen.c_str(), margin, backend.c_str());
  if (flow) std::printf("%s\n", flowSummary(*flow).c_str());
  if (o.stats) printStats(stats, d, s, displayMs, pool.threads());
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render one frame headless to an image (no inputs: the built-in phantom)");
  auto o = std::make_shared<RenderOptions>();
  CLI::Option* sizeOpt = addRenderOptions(*cmd, *o);
  excludeWhatTheSessionSets(*cmd);
  return [o, sizeOpt, cmd] {
    o->pathGiven = cmd->get_option("--path")->count() > 0;
    o->viewGiven = cmd->get_option("--azimuth")->count() > 0 || cmd->get_option("--elevation")->count() > 0;
    return runRender(*o, sizeOpt->count() > 0);
  };
}

}  // namespace tc
