// `tubecast reformat`: a 2D view along a vessel path (cross-section, curved planar reformation,
// axial/coronal/sagittal slices through the cursor) written as a picture, and as values.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "cli_enum.h"
#include "commands.h"
#include "image_size.h"
#include "model/input_error.h"
#include "model/lumen_section.h"
#include "model/transfer_presets.h"
#include "path_options.h"
#include "renderer/reformat/lumen_profile.h"
#include "renderer/reformat/reformat_picture.h"
#include "ui/image_output.h"

namespace tc {

namespace {

struct ReformatOptions {
  PathOptions path;
  ReformatSettings settings;
  std::string size = "512x512", output, valueOut, window, tf;
  double cursorMm = -1;
  int threads = 0;
};

void addReformatOptions(CLI::App& cmd, ReformatOptions& o) {
  addPathOptions(cmd, o.path);
  addEnumOption(cmd, "--view", o.settings.view,
                {{"cross", ReformatView::Cross}, {"straightened", ReformatView::Straightened}, {"stretched", ReformatView::Stretched},
                 {"projected", ReformatView::Projected}, {"axial", ReformatView::Axial}, {"coronal", ReformatView::Coronal},
                 {"sagittal", ReformatView::Sagittal}},
                "The view: a cross-section at the cursor, a CPR (straightened, stretched, projected) or a slice through the cursor");
  cmd.add_option("--angle", o.settings.angleDeg, "Rotation about the path in degrees (cross-section and CPRs)")->capture_default_str();
  cmd.add_option("--cursor", o.cursorMm, "The cursor's arc length along the path in mm (default: the path's end, the picked point)");
  cmd.add_option("--slab", o.settings.slabMm, "Slab thickness in mm (0: a thin plane)")->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  addEnumOption(cmd, "--slab-mode", o.settings.slabMode, {{"mip", SlabMode::Mip}, {"mean", SlabMode::Mean}, {"min", SlabMode::Min}},
                "How a slab's samples combine");
  cmd.add_option("--half-width", o.settings.halfWidthMm, "Width either side of the path in mm (default: 3 radii, at least 5 mm)");
  cmd.add_option("--size", o.size, "Image size WxH")->check(imageSizeCheck())->capture_default_str();
  cmd.add_option("--window", o.window, "Values shown black and white, LO,HI (default: the background to 1.25 x the blood)");
  cmd.add_option("-o,--output", o.output, "The picture to write (.png), with the path, cursor, orientation letters and scale bar")->required();
  cmd.add_option("--tf", o.tf, "Colour the view by a transfer function (a JSON file, e.g. plaque-tf's TF_2D, or a preset), over the grey");
  cmd.add_option("--value-out", o.valueOut, "Also write the sampled values (float .tif; NaN outside the volume)");
  cmd.add_option("--threads", o.threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 256));
}

WindowLevel parseWindow(const std::string& text, const Volume& volume, const VesselPath& path) {
  if (text.empty()) return defaultWindow(volume, path);
  WindowLevel w;
  char comma = 0;
  std::istringstream in(text);
  if (!(in >> w.lo >> comma >> w.hi) || comma != ',' || !(w.lo < w.hi)) throw InputError("--window: '" + text + "', expected LO,HI with LO < HI");
  return w;
}

int runReformat(ReformatOptions o) {
  const ImageSize size = parseImageSize(o.size, "--size");
  o.settings.width = size.width;
  o.settings.height = size.height;
  const LoadedPath lp = loadPath(o.path);
  const Volume& volume = lp.loaded.scene.volume;
  if (o.cursorMm >= 0) o.settings.cursorArcMm = o.cursorMm;
  const WindowLevel window = parseWindow(o.window, volume, lp.path);
  TilePool pool(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  const ReformatLayout layout = layoutReformat(lp.path, volume, o.settings);
  ReformatImage image;
  renderReformat(volume, layout, {o.settings.slabMm, o.settings.slabMode}, pool, image);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ReformatOverlays overlays;
  if (o.settings.view == ReformatView::Cross) {
    const PathSample c = lp.path.at(layout.cursorArcMm);
    const LumenProfile profile = measureLumen(volume, lp.path);
    const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
    const double angle = o.settings.angleDeg * M_PI / 180;
    overlays.lumenHits = wallHits(volume, c.positionMm, std::cos(angle) * c.normal + std::sin(angle) * c.binormal, layout.downWorld,
                                  {32, profile.wallValue, 3 * c.radiusMm + 2 * voxel, 0.125 * voxel, profile.calciumValue});
  }
  TransferFunction colours;
  if (!o.tf.empty()) colours = resolveTransferFunction(o.tf, volume, lp.loaded.scene.tree), overlays.colours = &colours;
  Picture picture;
  drawReformat(image, layout, window, overlays, picture);
  writeImage(o.output, picture.width, picture.height, 3, PixelType::UInt8, picture.rgb.data());
  if (!o.valueOut.empty()) writeImage(o.valueOut, image.width, image.height, 1, PixelType::Float, image.values.data());
  std::printf("wrote %s (%s, %dx%d, %.4g mm per pixel, path %.1f mm, cursor at %.1f mm; sampled in %.2f ms on %d threads)\n", o.output.c_str(),
              reformatViewName(o.settings.view), image.width, image.height, layout.pixelMm, lp.path.lengthMm(), layout.cursorArcMm, ms,
              pool.threads());
  return 0;
}

}  // namespace

Command addReformatCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("reformat", "A 2D view along a vessel: cross-section, curved planar reformation, slices through the cursor");
  auto o = std::make_shared<ReformatOptions>();
  addReformatOptions(*cmd, *o);
  return [o] { return runReformat(*o); };
}

}  // namespace tc
