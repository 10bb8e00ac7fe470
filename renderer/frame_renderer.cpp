#include "frame_renderer.h"

#include "selective_mip.h"

namespace tc {

RenderStats FrameRenderer::render(const Scene& scene, std::span<const std::uint8_t> visible, const Camera& camera,
                                  const ViewSettings& view, Frame& frame) {
  RenderStats stats;
  if (view.path == RenderPath::Selective) {
    FootprintOptions fo;
    fo.margin = view.margin;
    fo.extraMm = view.extraMarginMm;
    fo.tileSize = view.tileSize;
    fo.simplifyTolerance = view.simplifyTolerance;
    stats.project = projector_.project(scene.tree, visible, camera, fo, *pool_, footprint_);
    CastOptions co;
    co.stepVoxels = view.stepVoxels;
    co.tileSize = view.tileSize;
    stats.cast = castSelectiveMip(scene.volume, scene.tree, footprint_, camera, co, *pool_, frame);
    return stats;
  }
  if (bricksFor_ != scene.volume.voxels.get()) {
    bricks_ = MinMaxBricks(scene.volume);
    bricksFor_ = scene.volume.voxels.get();
  }
  BlockMipOptions bo;
  bo.stepVoxels = view.stepVoxels;
  bo.vesselBox = view.blockVesselBox;
  bo.tileSize = view.tileSize;
  stats.cast = castBlockMip(scene.volume, &bricks_, &scene.tree, camera, bo, *pool_, frame);
  return stats;
}

}  // namespace tc
