// `tubecast render`: one frame to an image file, headless. With no inputs, the built-in phantom.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "model/input_error.h"
#include "model/io/tree_io.h"
#include "model/scene_loader.h"
#include "renderer/block_mip.h"
#include "renderer/display.h"

namespace tc {

namespace {

void writeImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError(path + ": cannot write this image format: " + OIIO::geterror());
  const OIIO::ImageSpec spec(w, h, channels, type);
  if (!out->open(path, spec) || !out->write_image(type, pixels)) throw InputError(path + ": " + out->geterror());
  out->close();
}

void writeCameraJson(const std::string& path, const Camera& c) {
  const nlohmann::json j = {{"position", {c.position.x, c.position.y, c.position.z}},
                            {"focal_point", {c.focalPoint.x, c.focalPoint.y, c.focalPoint.z}},
                            {"view_up", {c.viewUp.x, c.viewUp.y, c.viewUp.z}},
                            {"view_angle", c.viewAngleDeg},
                            {"parallel_projection", c.parallel},
                            {"parallel_scale", c.parallelScale},
                            {"image_size", {c.width, c.height}}};
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render one frame headless to an image (no inputs: the built-in phantom)");
  struct Options {
    std::string volume, tubes, output, frame = "lps", size = "500x500", path = "block", mode = "mip", blockBox = "volume";
    std::string valueOut, depthOut, cameraOut;
    double fov = 20, azimuth = 0, elevation = 0, zoom = 1, step = 0.5;
    double window = std::nan(""), level = std::nan("");
    bool depthCue = false, stats = false, parallel = false;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("volume", o->volume, "Volume file or DICOM folder");
  cmd->add_option("--tubes", o->tubes, "Vessel tree (.tre .vtp .swc .vtk)");
  cmd->add_option("--tubes-frame", o->frame, "Frame of the tree's points: lps, ras, vtk, index or auto")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Output image (.png, .tif, .exr, ...)")->required();
  cmd->add_option("--path", o->path, "Rendering path: block (the whole box; the selective path comes with the tube renderer)")
      ->check(CLI::IsMember({"block"}))->capture_default_str();
  cmd->add_option("--mode", o->mode, "Compositing along the ray")->check(CLI::IsMember({"mip"}))->capture_default_str();
  cmd->add_option("--block-box", o->blockBox, "Box for block rendering: volume or vessels")->check(CLI::IsMember({"volume", "vessels"}))->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--fov", o->fov, "Vertical field of view in degrees")->check(CLI::Range(0.1, 179.0))->capture_default_str();
  cmd->add_flag("--parallel", o->parallel, "Orthographic projection");
  cmd->add_option("--azimuth", o->azimuth, "Degrees about the superior axis (0: anterior view)")->capture_default_str();
  cmd->add_option("--elevation", o->elevation, "Degrees towards superior")->check(CLI::Range(-90.0, 90.0))->capture_default_str();
  cmd->add_option("--zoom", o->zoom, "Zoom factor (1 fits the tree, or the volume)")->check(CLI::Range(1e-3, 1e3))->capture_default_str();
  cmd->add_option("--step", o->step, "Sample step in units of the smallest voxel spacing")->check(CLI::Range(1e-3, 100.0))->capture_default_str();
  cmd->add_option("--window", o->window, "Display window (value units; default from the volume's percentiles)");
  cmd->add_option("--level", o->level, "Display level (value units)");
  cmd->add_flag("--depth-cue", o->depthCue, "Colour each pixel by the depth of its maximum");
  cmd->add_option("--value-out", o->valueOut, "Float image of MIP values in data units (NaN where no ray), e.g. .tif or .exr");
  cmd->add_option("--depth-out", o->depthOut, "Float image of the depth of the maximum in mm");
  cmd->add_option("--camera-out", o->cameraOut, "Write the camera as JSON (VTK's fields)");
  cmd->add_option("--threads", o->threads, "Threads (0: all cores)")->check(CLI::Range(0, 256));
  cmd->add_flag("--stats", o->stats, "Print rays cast, samples and time");
  return [o] {
    int w = 0, h = 0;
    if (std::sscanf(o->size.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
      throw InputError("--size: '" + o->size + "', expected WxH with 1..16384 each");
    SceneRequest req;
    req.volumePath = o->volume;
    req.treePath = o->tubes;
    // Long loads show their progress on a terminal, one updating line.
    if (isatty(STDERR_FILENO))
      req.progress = [last = -1](double f) mutable {
        const int pct = static_cast<int>(100 * f);
        if (pct / 10 != last / 10) std::fprintf(stderr, "\rloading %d%%%s", pct, pct >= 100 ? "\n" : "");
        last = pct;
      };
    if (o->frame != "auto") {
      const auto f = parseTubesFrame(o->frame);
      if (!f) throw InputError("--tubes-frame: '" + o->frame + "', expected lps, ras, vtk, index or auto");
      req.frame = f;
    }
    LoadedScene loaded = loadScene(req);
    if (o->frame == "auto" && !o->tubes.empty() && !o->volume.empty()) {
      req.frame = bestFrame(readTree(o->tubes), loaded.scene.volume);
      loaded = loadScene(req);
    }
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "tubecast: warning: %s\n", warning.c_str());
    const Scene& s = loaded.scene;
    // Fit the tree when there is one, else the volume box.
    Bounds fit = s.tree.empty() ? Bounds{} : s.tree.bounds(true);
    if (fit.empty)
      for (int c = 0; c < 8; ++c)
        fit.add(s.volume.worldFromIndex(glm::dvec3(c & 1 ? s.volume.dims[0] - 0.5 : -0.5, c & 2 ? s.volume.dims[1] - 0.5 : -0.5,
                                                   c & 4 ? s.volume.dims[2] - 0.5 : -0.5)));
    const Camera camera = Camera::fitted(fit, o->azimuth, o->elevation, o->zoom, o->fov, w, h, o->parallel);
    Frame frame;
    BlockMipOptions bo;
    bo.stepVoxels = o->step;
    bo.vesselBox = o->blockBox == "vessels";
    bo.threads = o->threads;
    const CastStats stats = castBlockMip(s.volume, &s.tree, camera, bo, frame);

    DisplayOptions d;
    const double p50 = s.volume.toStored(volumePercentile(s.volume, 0.5)), p999 = s.volume.toStored(volumePercentile(s.volume, 0.999));
    d.window = std::isnan(o->window) ? std::max(1.0, p999 - p50) : o->window / s.volume.valueScale;
    d.level = std::isnan(o->level) ? 0.5 * (p50 + p999) : s.volume.toStored(o->level);
    d.depthCue = o->depthCue;
    const double dist = glm::distance(camera.position, camera.focalPoint), radius = 0.5 * glm::length(fit.size());
    d.depthNearMm = dist - radius;
    d.depthFarMm = dist + radius;
    const auto rgb = displayFrame(frame, d);
    writeImage(o->output, w, h, 3, OIIO::TypeDesc::UINT8, rgb.data());
    if (!o->valueOut.empty()) {
      std::vector<float> values(frame.value.size());
      for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::isnan(frame.value[i]) ? frame.value[i] : static_cast<float>(s.volume.toValue(frame.value[i]));
      writeImage(o->valueOut, w, h, 1, OIIO::TypeDesc::FLOAT, values.data());
    }
    if (!o->depthOut.empty()) writeImage(o->depthOut, w, h, 1, OIIO::TypeDesc::FLOAT, frame.depthMm.data());
    if (!o->cameraOut.empty()) writeCameraJson(o->cameraOut, camera);
    std::printf("wrote %s (%dx%d, %s %s of %s)\n", o->output.c_str(), w, h, o->path.c_str(), o->mode.c_str(), loaded.name.c_str());
    if (o->stats)
      std::printf("rays cast %llu, samples %llu, cast %.2f ms\n", static_cast<unsigned long long>(stats.raysCast),
                  static_cast<unsigned long long>(stats.samples), stats.castMs);
    return 0;
  };
}

}  // namespace tc
