#pragma once
// Everything that decides how a frame is made, one object for the window, the command line and
// the benchmark. Each pass reads its own part (the projection TubeSettings, the casts
// SampleSettings, the modes ModeSettings); what the parts come to for one volume is derived in
// one place per frame (FrameRenderer: the step in mm, deriveModeConstants, the classifier).
// The tile size is the pool's (TilePool::tileSize).
#include "renderer/modes/render_mode.h"
#include "renderer/projection/footprint.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {

enum class RenderPath {
  Selective,  // through the visible vessels' footprints only
  Block,      // through a whole box
};

enum class BlockBox {
  Volume,   // the volume's box
  Vessels,  // the vessels' bounding box (with radii), within the volume
};

// The projection's default simplification: points within 0.2 % of their radius of the
// simplified tube are dropped. At most 0.04 % of covered pixels change vessel on the bench's
// scenes (the target is 0.1 %); the sweep that chose it is in docs/benchmarks.md.
inline constexpr double kDefaultSimplifyTolerance = 0.002;

struct ViewSettings {
  RenderPath path = RenderPath::Selective;
  TubeSettings tubes{1.0, 0.0, kDefaultSimplifyTolerance, true};
  SampleSettings sampling;
  BlockBox blockBox = BlockBox::Volume;  // block path
  ModeSettings mode;                     // MIP unless set; colour modes need mode.transferFunction
};

}  // namespace tc
