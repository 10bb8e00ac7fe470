// `tubecast bench`: speed against error. For each scene and configuration, a full turn of N
// frames (perspective, 20 degrees, fitted to the tree) gives median / p10 / p90 ms per frame
// and the split into passes; the first frame is compared with the reference renderer (the
// same definition brute force at step 1/16 voxel) for the error figures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench_config.h"
#include "bench_plots.h"
#include "bench_flow.h"
#include "bench_reformat.h"
#include "bench_scaling.h"
#include "bench_scenes.h"
#include "commands.h"
#include "scene_setup.h"
#include "image_size.h"
#include "model/input_error.h"
#include "renderer/display.h"
#include "renderer/frame_compare.h"
#include "renderer/frame_renderer.h"
#include "renderer/reference_renderer.h"
#include "model/transfer_presets.h"
#include "renderer/view_defaults.h"
#include "system_info.h"

namespace tc {

namespace {

struct Result {
  BenchConfig config;
  int frames = 0;
  double medianMs = 0, p10Ms = 0, p90Ms = 0, projectMs = 0, castMs = 0, displayMs = 0;
  double coveredPx = 0, rays = 0, samples = 0, nsPerSampleCore = 0, testsPerCoveredPx = 0;
  FrameError error;
  double peakRssMb = 0;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double k = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(k)), hi = static_cast<std::size_t>(std::ceil(k));
  return v[lo] + (k - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::vector<double> parseList(const std::string& s, const char* what) {
  std::vector<double> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      out.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw InputError(std::string(what) + ": '" + item + "' is not a number");
    }
  }
  if (out.empty()) throw InputError(std::string(what) + ": empty list");
  return out;
}

std::vector<ImageSize> parseSizes(const std::string& list) {
  std::vector<ImageSize> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(parseImageSizeOrSide(item, "--sizes"));
  if (out.empty()) throw InputError("--sizes: empty list");
  return out;
}

// The sweeps: each parameter varied about the default (500 px, step 0.5, margin 1, all cores),
// the paper's nearest-vessel rule at every size, and the selective path from the default view at
// every size.
std::vector<BenchConfig> configurations(const std::vector<ImageSize>& sizes, const std::vector<double>& steps, const std::vector<double>& margins,
                                        const std::vector<double>& threads, int defaultThreads, ImageSize defaultSize) {
  std::vector<BenchConfig> out;
  std::map<std::string, bool> seen;
  const auto add = [&](BenchConfig c) {
    if (!seen[c.key()]) {
      seen[c.key()] = true;
      out.push_back(c);
    }
  };
  for (BenchPath mode : {BenchPath::Selective, BenchPath::BlockVessels, BenchPath::BlockVolume}) {
    for (double s : steps) add(BenchConfig::make(mode, defaultSize, s, 1.0, defaultThreads));
    for (ImageSize px : sizes) add(BenchConfig::make(mode, px, 0.5, 1.0, defaultThreads));
    for (double t : threads) add(BenchConfig::make(mode, defaultSize, 0.5, 1.0, static_cast<int>(t)));
  }
  for (double m : margins) add(BenchConfig::make(BenchPath::Selective, defaultSize, 0.5, m, defaultThreads));
  for (ImageSize px : sizes) {
    BenchConfig c = BenchConfig::make(BenchPath::Selective, px, 0.5, 1.0, defaultThreads);
    c.sampling.vessels = RayVessels::Nearest;  // the paper's rule beside the default
    add(c);
    c.sampling.vessels = RayVessels::Every;
    c.view = BenchView::Default;
    add(c);
  }
  return out;
}

// Frame `frame` of `frames`: a step of the turn, or the anterior view held still.
Camera benchCamera(const Scene& s, const BenchConfig& c, int frame, int frames) {
  if (c.view == BenchView::Default) return defaultCamera(s, 0.0, 0.0, 1.0, 20.0, c.width, c.height);
  return defaultCamera(s, 360.0 * frame / frames, 20.0, 1.0, 20.0, c.width, c.height);
}

// The reference frame of the first camera, brute force at step 1/16, strided so that it stays
// affordable (about 2e9 pixel x primitive tests, or 250k rays for the block).
struct Reference {
  Frame frame;
  int stride = 1;
  double seconds = 0;
};

Reference makeReference(const BenchScene& scene, const BenchConfig& c, const std::shared_ptr<const TransferFunction>& tf, TilePool& pool) {
  const auto t0 = std::chrono::steady_clock::now();
  Reference ref;
  const Camera camera = benchCamera(scene.scene, c, 0, 1);
  const double pixels = static_cast<double>(c.width) * c.height;
  if (c.rendering != BenchMode::Mip) {
    // The rendering modes: the same definition with exact solids (no simplification) at step
    // 1/16, every pixel (the projector's exact footprint equals the brute-force one, tested).
    ViewSettings v = benchView(c, tf);
    v.sampling.stepVoxels = 1.0 / 16.0;
    v.tubes.simplifyTolerance = 0;
    v.tubes.coarseToFine = false;
    FrameRenderer renderer(pool);
    renderer.render(scene.scene, {}, camera, v, ref.frame);
  } else if (c.path == BenchPath::Selective) {
    std::size_t prims = 0;
    for (const Vessel& v : scene.scene.tree.vessels()) prims += std::max<std::size_t>(1, v.pointCount - 1);
    ref.stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(prims) * pixels / 2e9))));
    ReferenceOptions o;
    o.tubes.margin = c.tubes.margin;
    o.sampling.vessels = c.sampling.vessels;
    o.stride = ref.stride;
    Footprint fp;
    renderReferenceSelective(scene.scene.volume, scene.scene.tree, {}, camera, o, pool, fp, ref.frame);
  } else {
    ref.stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(pixels / 250000.0))));
    // The same cast without bricks at step 1/16, on the strided pixels only.
    const SampleSettings definition{1.0 / 16.0, false};  // the maximum of the samples at the fine step
    const VesselTree* boxTree = c.path == BenchPath::BlockVessels ? &scene.scene.tree : nullptr;
    castBlockMip(scene.scene.volume, nullptr, boxTree, camera, definition, pool, ref.frame, ref.stride);
  }
  ref.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ref;
}

Result runConfig(const BenchScene& scene, const BenchConfig& c, int frames, const Reference& ref, const std::shared_ptr<const TransferFunction>& tf,
                 TilePool& pool) {
  // The peak resident memory of this configuration alone: what is resident when it starts (the
  // scene, the references kept for later configurations) and what its frames add.
  resetPeakResident();
  Result r;
  r.config = c;
  r.frames = frames;
  FrameRenderer renderer(pool);
  const ViewSettings view = benchView(c, tf);
  Frame frame;
  std::vector<double> total, project, cast, display;
  double covered = 0, rays = 0, samples = 0, tests = 0;
  DisplayOptions d;
  std::vector<std::uint8_t> rgb;  // kept from frame to frame, as a window keeps its image
  renderer.render(scene.scene, {}, benchCamera(scene.scene, c, 0, frames), view, frame);  // warm-up: buffers, caches
  for (int k = 0; k < frames; ++k) {
    const Camera camera = benchCamera(scene.scene, c, k, frames);
    const auto t0 = std::chrono::steady_clock::now();
    const RenderStats st = renderer.render(scene.scene, {}, camera, view, frame);
    const auto t1 = std::chrono::steady_clock::now();
    if (k == 0) d = displayForFrame(scene.scene, camera, frame, view.path == RenderPath::Selective, NAN, NAN);
    displayFrameInto(frame, d, rgb, &pool);
    const auto t2 = std::chrono::steady_clock::now();
    const double renderMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double displayMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
    total.push_back(renderMs + displayMs);
    project.push_back(st.project.projectMs);
    cast.push_back(st.cast.castMs);
    display.push_back(displayMs);
    covered += static_cast<double>(view.path == RenderPath::Selective ? st.project.covered : st.cast.raysCast);
    rays += static_cast<double>(st.cast.raysCast);
    tests += static_cast<double>(st.project.pixelTests);
    samples += static_cast<double>(st.cast.samples);
    if (k == 0) r.error = compareFrames(frame, ref.frame, scene.scene.volume.storedMax - scene.scene.volume.storedMin, ref.stride);
  }
  r.medianMs = quantile(total, 0.5);
  r.p10Ms = quantile(total, 0.1);
  r.p90Ms = quantile(total, 0.9);
  r.projectMs = quantile(project, 0.5);
  r.castMs = quantile(cast, 0.5);
  r.displayMs = quantile(display, 0.5);
  r.coveredPx = covered / frames;
  r.rays = rays / frames;
  r.samples = samples / frames;
  r.testsPerCoveredPx = covered > 0 && view.path == RenderPath::Selective ? tests / covered : 0;
  r.nsPerSampleCore = r.samples > 0 ? r.castMs * 1e6 * pool.threads() / r.samples : 0;
  r.peakRssMb = peakResidentMb();
  return r;
}

nlohmann::ordered_json toJson(const std::string& scene, const Result& r) {
  return {{"scene", scene},
          {"mode", r.config.label()},
          {"view", r.config.view == BenchView::Default ? "default" : "turn"},
          {"width", r.config.width},
          {"height", r.config.height},
          {"step_vox", r.config.sampling.stepVoxels},
          {"margin", r.config.tubes.margin},
          {"threads", r.config.threads},
          {"frames", r.frames},
          {"median_ms", r.medianMs},
          {"p10_ms", r.p10Ms},
          {"p90_ms", r.p90Ms},
          {"project_ms", r.projectMs},
          {"cast_ms", r.castMs},
          {"display_ms", r.displayMs},
          {"covered_px", r.coveredPx},
          {"rays", r.rays},
          {"samples", r.samples},
          {"tests_per_covered_px", r.testsPerCoveredPx},
          {"ns_per_sample_core", r.nsPerSampleCore},
          {"err_mean_pct", r.error.meanPct},
          {"err_p99_pct", r.error.p99Pct},
          {"err_max_pct", r.error.maxPct},
          {"coverage_mismatch_pct", r.error.coverageMismatchPct()},
          {"name_mismatch_pct", r.error.nameMismatchPct()},
          {"ray_vessels", rayVesselsName(r.config.sampling.vessels)},
          {"depth_err_mm", r.error.depthMeanMm},
          {"peak_rss_mb", r.peakRssMb}};
}

struct BenchOptions {
  std::string scenes = "aorta,brava,brain", sizes = "250,500,1000,2000", steps = "0.25,0.5,1,2", margins = "1,2,2.5",
              threads = "1,2", json, csv, plot, scaling = "aorta", volume, tubes, frame, data = TUBECAST_SHARED_DATA,
              renderModes = "cvp,dvr,dvr-pre,dvr-shaded,mida,peel,loopback-mip,loopback-dvr", modeSteps = "0.5,1,2",
              paths = "selective,block-vessels,block-volume";
  int frames = 36, modeFrames = 12, reformatSize = 512, flowParticles = 10000;
  double simplify = kDefaultSimplifyTolerance;
  bool quick = false, noRefine = false, noCoarse = false;
};

void addBenchOptions(CLI::App& cmd, BenchOptions& o) {
  cmd.add_option("volume", o.volume, "Also bench this volume (with --tubes)");
  cmd.add_option("--tubes", o.tubes, "Vessel tree for the volume");
  cmd.add_option("--tubes-frame", o.frame, kTubesFrameHelp);
  cmd.add_option("--scenes", o.scenes, "Built-in scenes: aorta (real CTA + VMTK tree), brava (angiogram around the BraVa tree), neuron (angiogram around the MouseLight axon G-001, 22,935 points), brain (512x512x256 phantom), phantom")
      ->capture_default_str();
  cmd.add_option("--sizes", o.sizes, "Image sizes: N (square) or WxH, comma-separated")->check(imageSizeListCheck())->capture_default_str();
  cmd.add_option("--steps", o.steps, "Sample steps in voxels")->capture_default_str();
  cmd.add_option("--margins", o.margins, "Fuzzy margins (selective)")->capture_default_str();
  cmd.add_option("--threads", o.threads, "Thread counts")->capture_default_str();
  cmd.add_option("--frames", o.frames, "Frames per full turn")->check(CLI::Range(1, 3600))->capture_default_str();
  cmd.add_option("--json", o.json, "Write results as JSON");
  cmd.add_option("--csv", o.csv, "Write results as CSV");
  cmd.add_option("--plot", o.plot, "Write PNG plots (gnuplot) into this folder");
  cmd.add_option("--scaling", o.scaling, "Scene for the point and voxel scaling runs (none: skip)")->capture_default_str();
  cmd.add_option("--data", o.data, "Folder of the shared data (for the aorta, BraVa and neuron scenes)")->capture_default_str();
  cmd.add_option("--simplify", o.simplify, "The selective projection's simplification tolerance (fraction of the radius; 0 exact)")
      ->check(CLI::Range(0.0, 0.5))->capture_default_str();
  cmd.add_flag("--no-coarse", o.noCoarse, "The selective projection resolves every pixel (no interpolating between the pixels of even x and y)");
  cmd.add_flag("--no-refine-peak", o.noRefine, "MIP: keep the maximum of the samples at the step (no refinement about it)");
  cmd.add_option("--paths", o.paths, "MIP paths to sweep: selective, block-vessels, block-volume")->capture_default_str();
  cmd.add_option("--render-modes", o.renderModes, "Rendering modes to time against their step-1/16 reference (none: skip)")->capture_default_str();
  cmd.add_option("--mode-steps", o.modeSteps, "Steps for the rendering modes")->capture_default_str();
  cmd.add_option("--mode-frames", o.modeFrames, "Frames per turn for the rendering modes")->check(CLI::Range(1, 3600))->capture_default_str();
  cmd.add_option("--flow-particles", o.flowParticles, "Particles of the flow benchmark (0: skip it)")->check(CLI::Range(0, 1000000))->capture_default_str();
  cmd.add_option("--reformat-size", o.reformatSize, "Size of the vessel views timed on each scene (0: skip)")->check(CLI::Range(0, 4096))->capture_default_str();
  cmd.add_flag("--quick", o.quick, "A small subset in under a minute: phantom and aorta, 250 px, 6 frames");
}

void applyQuick(BenchOptions& o) {
  o.scenes = "phantom,aorta";
  o.sizes = "250";
  o.steps = "0.5,1";
  o.margins = "1,2";
  o.threads = std::to_string(defaultThreadCount());
  o.frames = 6;
  o.scaling = "none";
  o.renderModes = "cvp,dvr,mida";
  o.modeSteps = "0.5";
  o.modeFrames = 4;
}

std::vector<std::string> splitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) names.push_back(item);
  return names;
}

// Every configuration of the run: the MIP sweeps, then each rendering mode on both paths.
std::vector<BenchConfig> benchConfigs(const BenchOptions& o, int defaultSize, int& defaultThreads) {
  const auto sizes = parseSizes(o.sizes);
  const auto steps = parseList(o.steps, "--steps"), margins = parseList(o.margins, "--margins"),
             threads = parseList(o.threads, "--threads");
  for (double t : threads)
    if (t < 1 || t > 256) throw InputError("--threads: " + std::to_string(t) + " is outside 1..256");
  defaultThreads = static_cast<int>(*std::max_element(threads.begin(), threads.end()));
  std::vector<BenchConfig> configs = configurations(sizes, steps, margins, threads, defaultThreads, {defaultSize, defaultSize});
  std::vector<BenchPath> paths;
  for (const std::string& name : splitNames(o.paths)) paths.push_back(parseBenchPath(name));
  std::erase_if(configs, [&](const BenchConfig& c) { return std::find(paths.begin(), paths.end(), c.path) == paths.end(); });
  for (BenchConfig& c : configs) {
    c.tubes.simplifyTolerance = o.simplify;
    c.tubes.coarseToFine = !o.noCoarse;
    c.sampling.refinePeak = !o.noRefine;
  }
  if (o.renderModes == "none") return configs;
  const auto modeSteps = parseList(o.modeSteps, "--mode-steps");
  for (const std::string& name : splitNames(o.renderModes)) {
    const BenchMode mode = parseBenchMode(name);
    for (BenchPath path : {BenchPath::Selective, BenchPath::BlockVessels})
      for (double st : modeSteps) {
        BenchConfig c = BenchConfig::make(path, {defaultSize, defaultSize}, st, 1.0, defaultThreads);
        c.rendering = mode;
        c.tubes.simplifyTolerance = o.simplify;
        c.tubes.coarseToFine = !o.noCoarse;
        configs.push_back(c);
      }
  }
  return configs;
}

// Every configuration on one scene, each against its reference (made once per path, mode, size
// and margin); a line per configuration on stdout, a JSON row each into `results`.
void runScene(const BenchScene& scene, const std::vector<BenchConfig>& configs, const BenchOptions& o, nlohmann::ordered_json& results) {
  std::map<std::string, Reference> references;
  // The scene's automatic transfer function (fitted to its vessel voxels), for the colour modes.
  const auto tf = std::make_shared<const TransferFunction>(defaultTransferFunction(scene.scene.volume, scene.scene.tree));
  for (const BenchConfig& c : configs) {
    TilePool& pool = sharedPool(c.threads);
    // Pre-integration is judged against the definition it approximates: post-classified DVR at the fine step.
    BenchConfig refConfig = c;
    if (refConfig.rendering == BenchMode::DvrPre) refConfig.rendering = BenchMode::Dvr;
    std::ostringstream refKey;
    refKey << benchPathName(c.path) << "/" << benchModeName(refConfig.rendering) << "/" << (c.view == BenchView::Default ? "default-view/" : "")
           << rayVesselsName(c.sampling.vessels) << "/"
           << c.sizeName() << "/" << c.tubes.margin;
    auto it = references.find(refKey.str());
    if (it == references.end()) {
      std::fprintf(stderr, "bench: %s: reference for %s...\n", scene.name.c_str(), refKey.str().c_str());
      it = references.emplace(refKey.str(), makeReference(scene, refConfig, tf, sharedPool(defaultThreadCount()))).first;
    }
    const Result r = runConfig(scene, c, c.rendering == BenchMode::Mip ? o.frames : o.modeFrames, it->second, tf, pool);
    std::printf("%-8s %-26s %9s %5.2f %6.2f %3d %9.2f %9.2f %9.2f %8.1f %9.3f %9.3f %9.3f %9.3f %9.3f %8.3f\n", scene.name.c_str(), c.label().c_str(),
                c.sizeName().c_str(), c.sampling.stepVoxels, c.tubes.margin, c.threads, r.medianMs, r.projectMs, r.castMs, r.rays / 1000, r.error.meanPct, r.error.p99Pct,
                r.error.maxPct, r.error.coverageMismatchPct(), r.error.nameMismatchPct(), r.error.depthMeanMm);
    std::fflush(stdout);
    results.push_back(toJson(scene.name, r));
  }
}

nlohmann::ordered_json runScalingPart(const BenchOptions& o, int defaultSize, int defaultThreads) {
  if (o.scaling == "none") return nlohmann::ordered_json::array();
  const auto rows = runScaling(makeBenchScene(o.scaling, o.data), std::max(6, o.frames / 2), defaultSize, defaultThreads);
  std::printf("\nscaling (%s, %d px, step 0.5, margin 1): kind, factor, mode, points, voxels, median_ms, project_ms, cast_ms, covered_px, samples\n",
              o.scaling.c_str(), defaultSize);
  for (const ScalingRow& r : rows)
    std::printf("%-6s x%-5g %-13s %8llu %11llu %9.2f %9.2f %9.2f %9.0f %11.0f\n", r.kind.c_str(), r.factor, benchPathName(r.path),
                static_cast<unsigned long long>(r.points), static_cast<unsigned long long>(r.voxels), r.medianMs, r.projectMs,
                r.castMs, r.coveredPx, r.samples);
  return scalingJson(rows);
}

void writeCsv(const std::string& path, const nlohmann::ordered_json& results) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write");
  bool header = true;
  for (const auto& r : results) {
    if (header) {
      for (auto it = r.begin(); it != r.end(); ++it) out << (it == r.begin() ? "" : ",") << it.key();
      out << "\n";
      header = false;
    }
    for (auto it = r.begin(); it != r.end(); ++it) out << (it == r.begin() ? "" : ",") << (it->is_string() ? it->get<std::string>() : it->dump());
    out << "\n";
  }
  std::printf("wrote %s\n", path.c_str());
}

void writeOutputs(const BenchOptions& o, const nlohmann::ordered_json& results, const nlohmann::ordered_json& scaling, const nlohmann::ordered_json& views,
                  const nlohmann::ordered_json& flow) {
  const nlohmann::ordered_json top = {{"machine", machineDescription()}, {"commit", sourceCommit()}, {"results", results},
                                      {"scaling", scaling}, {"vessel_views", views}, {"flow", flow}};
  if (!o.plot.empty())
    for (const std::string& f : writePlots(results, scaling, o.plot)) std::printf("wrote %s\n", f.c_str());
  if (!o.json.empty()) {
    std::ofstream out(o.json);
    if (!out) throw InputError(o.json + ": cannot write");
    out << top.dump(2) << "\n";
    std::printf("wrote %s\n", o.json.c_str());
  }
  if (!o.csv.empty()) writeCsv(o.csv, results);
}

int runBench(BenchOptions o) {
  if (o.quick) applyQuick(o);
  const int defaultSize = o.quick ? 250 : 500;
  int defaultThreads = 1;
  const std::vector<BenchConfig> configs = benchConfigs(o, defaultSize, defaultThreads);
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  std::printf("%-8s %-26s %5s %5s %6s %3s %9s %9s %9s %8s %9s %9s %9s %9s %9s %8s\n", "scene", "mode", "size", "step", "margin", "thr",
              "median_ms", "project", "cast", "rays_k", "err_mean%", "err_p99%", "err_max%", "cover_mm%", "names_mm%", "depth_mm");
  nlohmann::ordered_json views = nlohmann::ordered_json::array();
  const auto bench = [&](const BenchScene& scene) {
    runScene(scene, configs, o, results);
    if (o.reformatSize > 0)
      for (auto& row : runReformatBench(scene, o.reformatSize, 2, o.quick ? 6 : 30)) views.push_back(row);
  };
  for (const std::string& name : splitNames(o.scenes)) bench(makeBenchScene(name, o.data));
  if (!o.volume.empty()) bench(loadBenchScene(o.volume, o.tubes, o.frame));
  const nlohmann::ordered_json scaling = runScalingPart(o, defaultSize, defaultThreads);
  const nlohmann::ordered_json flow = o.flowParticles > 0 ? runFlowBench(o.data, o.quick ? 2000 : o.flowParticles, 2, o.quick ? 6 : 24) : nlohmann::ordered_json::array();
  writeOutputs(o, results, scaling, views, flow);
  return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Speed against error: full turns of each scene, against the brute-force reference");
  auto o = std::make_shared<BenchOptions>();
  addBenchOptions(*cmd, *o);
  return [o] { return runBench(*o); };
}

}  // namespace tc
