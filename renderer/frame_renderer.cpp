#include "renderer/frame_renderer.h"

#include <stdexcept>

#include "renderer/cast/composite_cast.h"
#include "model/volume.h"
#include "renderer/cast/selective_mip.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {

const Classifier* FrameRenderer::classifierFor(const Scene& scene, const ViewSettings& view) {
  if (!compositesColour(view.mode.compositing)) return nullptr;
  if (!view.mode.transferFunction) throw std::invalid_argument(std::string(compositingName(view.mode.compositing)) + " needs a transfer function");
  const VolumeSampler sampler(scene.volume);
  const double stepMm = std::max(1e-6, view.stepVoxels) * sampler.minSpacingMm();
  const TransferFunction& tf = *view.mode.transferFunction;
  if (classifierVolume_ != scene.volume.voxels.get() || classifierStep_ != stepMm || classifierPre_ != view.mode.preIntegrated ||
      !(classifierFunction_ == tf)) {
    classifier_ = Classifier(tf, scene.volume, stepMm, sampler.minSpacingMm(), view.mode.preIntegrated);
    classifierFunction_ = tf;
    classifierVolume_ = scene.volume.voxels.get();
    classifierStep_ = stepMm;
    classifierPre_ = view.mode.preIntegrated;
  }
  return &classifier_;
}

RenderStats FrameRenderer::render(const Scene& scene, std::span<const std::uint8_t> visible, const Camera& camera,
                                  const ViewSettings& view, Frame& frame) {
  RenderStats stats;
  // Plain MIP keeps its own kernels (bricks in the block path, the front interval in the
  // selective one); every other mode goes through the compositing cast.
  const bool plainMip = view.mode.compositing == Compositing::Mip && !view.mode.loopback.enabled;
  CompositeCast cc;
  if (!plainMip) {
    cc.mode = view.mode;
    cc.classifier = classifierFor(scene, view);
    cc.stepVoxels = view.stepVoxels;
    cc.tileSize = view.tileSize;
    cc.vesselBox = view.blockVesselBox;
    double median = std::nan("");
    if (view.mode.loopback.enabled && !view.mode.loopback.mask && std::isnan(view.mode.loopback.thresholdValue)) {
      if (medianFor_ != scene.volume.voxels.get()) {
        median_ = volumePercentile(scene.volume, 0.5);
        medianFor_ = scene.volume.voxels.get();
      }
      median = median_;
    }
    resolveModeConstants(scene.volume, cc, median);
  }
  if (view.path == RenderPath::Selective) {
    FootprintOptions fo;
    fo.margin = view.margin;
    fo.extraMm = view.extraMarginMm;
    fo.tileSize = view.tileSize;
    fo.simplifyTolerance = view.simplifyTolerance;
    fo.layers = !plainMip;
    stats.project = projector_.project(scene.tree, visible, camera, fo, *pool_, footprint_);
    if (!plainMip) {
      stats.cast = castSelectiveComposite(scene.volume, scene.tree, footprint_, camera, cc, *pool_, frame);
      return stats;
    }
    CastOptions co;
    co.stepVoxels = view.stepVoxels;
    co.tileSize = view.tileSize;
    co.refinePeak = view.refinePeak;
    frame.setColour(false);
    stats.cast = castSelectiveMip(scene.volume, scene.tree, footprint_, camera, co, *pool_, frame);
    return stats;
  }
  if (!plainMip) {
    stats.cast = castBlockComposite(scene.volume, &scene.tree, camera, cc, *pool_, frame);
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
  bo.refinePeak = view.refinePeak;
  frame.setColour(false);
  stats.cast = castBlockMip(scene.volume, &bricks_, &scene.tree, camera, bo, *pool_, frame);
  return stats;
}

}  // namespace tc
