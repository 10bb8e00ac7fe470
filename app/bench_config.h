#pragma once
// What one benchmark configuration renders: a path (selective, or block over the vessels' box
// or the volume), a rendering mode, and the settings varied about the defaults. Chosen by enum;
// the names are those of the JSON output and the --render-modes option.
#include <memory>
#include <string>

#include "image_size.h"
#include "model/transfer_function.h"
#include "renderer/view_settings.h"

namespace tc {

enum class BenchPath { Selective, BlockVessels, BlockVolume };

// Which cameras a configuration times: a full turn at 20 degrees elevation about the tree, or
// the anterior view held still (the view `render` and the window opened with before they chose
// the widest standard view), which for a vessel running front to back, like the aorta, looks
// along it: the worst case of both passes.
enum class BenchView { Turn, Default };

// The rendering modes the benchmark times against their step-1/16 reference.
enum class BenchMode { Mip, Cvp, Dvr, DvrPre, DvrShaded, Mida, Peel, LoopbackMip, LoopbackDvr };

const char* benchPathName(BenchPath path);  // selective, block-vessels, block-volume
// The path of a name, or InputError naming --paths.
BenchPath parseBenchPath(const std::string& name);
const char* benchModeName(BenchMode mode);  // mip, cvp, dvr, dvr-pre, ...
// The mode of a name, or InputError naming --render-modes.
BenchMode parseBenchMode(const std::string& name);

struct BenchConfig {
  BenchPath path = BenchPath::Selective;
  BenchMode rendering = BenchMode::Mip;
  BenchView view = BenchView::Turn;
  int width = 500, height = 500;
  int threads = 2;
  TubeSettings tubes{1.0, 0.0, kDefaultSimplifyTolerance, true};
  SampleSettings sampling;

  static BenchConfig make(BenchPath path, ImageSize size, double stepVoxels, double margin, int threads);

  std::string key() const;    // unique per configuration
  std::string label() const;  // "<path>" for MIP, "<path>-<mode>" otherwise; "-nearest" for the paper's rule
  std::string sizeName() const;  // "500" for a square, "1920x1080" otherwise
};

// The mode's settings (the transfer function is the scene's automatic one, for the colour modes).
ModeSettings benchModeSettings(BenchMode mode, std::shared_ptr<const TransferFunction> tf);

// The view settings of a configuration.
ViewSettings benchView(const BenchConfig& c, const std::shared_ptr<const TransferFunction>& tf);

}  // namespace tc
