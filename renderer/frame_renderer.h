#pragma once
// One frame from a view state, for the window, the command line and the benchmark alike:
// project the visible tubes, cast through them (selective path), or cast the block. Holds the
// per-volume bricks and the projector's buffers between frames.
#include <cstdint>
#include <span>

#include "renderer/cast/block_mip.h"
#include "renderer/cast/box_replay.h"
#include "renderer/modes/classification.h"
#include "renderer/modes/render_mode.h"
#include "renderer/camera.h"
#include "renderer/projection/footprint.h"
#include "renderer/frame.h"
#include "renderer/cast/min_max_bricks.h"
#include "model/scene.h"
#include "renderer/tile_pool.h"
#include "renderer/view_settings.h"

namespace tc {

struct RenderStats {
  ProjectStats project;
  CastStats cast;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(TilePool& pool) : pool_(&pool) {}

  // `visible`: one flag per vessel index, empty for all. The scene must outlive the renderer's
  // use of it; call forgetVolume() when the volume changes. `rayEndMm` (per pixel, empty for
  // none) ends each ray there: the depth of flow lines drawn first (renderer/lines).
  RenderStats render(const Scene& scene, std::span<const std::uint8_t> visible, const Camera& camera, const ViewSettings& view,
                     Frame& frame, std::span<const float> rayEndMm = {});
  void forgetVolume() {
    bricksFor_ = nullptr;
    replay_.forget();
  }

  const Footprint& footprint() const { return footprint_; }
  // The block loopback cast kept for cine replay (box_replay.h): its memory, and its budget.
  std::size_t replayBytes() const { return replay_.bytes(); }
  void setReplayBudget(std::size_t bytes) { replay_.setBudget(bytes); }
  TilePool& pool() { return *pool_; }

 private:
  TilePool* pool_;
  TubeProjector projector_;
  Footprint footprint_;
  MinMaxBricks bricks_;
  BoxReplay replay_;  // the last block cast with loopback and ray ends (cine playback)
  const std::uint16_t* bricksFor_ = nullptr;
  // The classifier of the last colour frame, and what it was built from.
  Classifier classifier_;
  TransferFunction classifierFunction_;
  const std::uint16_t* classifierVolume_ = nullptr;
  double classifierStep_ = -1;
  bool classifierPre_ = false;
  const Classifier* classifierFor(const Scene& scene, const ViewSettings& view);
  ModeConstants modeConstantsFor(const Scene& scene, const ModeSettings& mode);
  RenderStats renderSelective(const Scene& scene, std::span<const std::uint8_t> visible, const Camera& camera,
                              const ViewSettings& view, Frame& frame, std::span<const float> rayEndMm);
  CastStats renderBlock(const Scene& scene, const Camera& camera, const ViewSettings& view, Frame& frame, std::span<const float> rayEndMm);
  // The volume's median (value units), for the block path's loopback mask; computed once per volume.
  double median_ = 0;
  const std::uint16_t* medianFor_ = nullptr;
};

}  // namespace tc
