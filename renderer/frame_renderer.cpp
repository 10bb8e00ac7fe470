#include "renderer/frame_renderer.h"

#include <stdexcept>

#include "renderer/cast/composite_cast.h"
#include "model/volume.h"
#include "renderer/cast/selective_mip.h"
#include "renderer/cast/block_mip.h"

namespace tc {

const Classifier* FrameRenderer::classifierFor(const Scene& scene, const ViewSettings& view) {
  if (!compositesColour(view.mode.compositing)) return nullptr;
  if (!view.mode.transferFunction) throw std::invalid_argument(std::string(compositingName(view.mode.compositing)) + " needs a transfer function");
  const VolumeSampler sampler(scene.volume);
  const double stepMm = stepMmFor(sampler, view.sampling.stepVoxels);
  const TransferFunction& tf = *view.mode.transferFunction;
  if (classifierVolume_ != scene.volume.voxels.get() || classifierStep_ != stepMm || classifierPre_ != view.mode.preIntegrated ||
      !(classifierFunction_ == tf)) {
    classifier_ = Classifier(tf, scene.volume, stepMm, sampler.minSpacingMm(), view.mode.preIntegrated);
    classifierFunction_ = tf;
    classifierVolume_ = scene.volume.voxels.get();
    classifierStep_ = stepMm;
    classifierPre_ = view.mode.preIntegrated;
    replay_.forget();  // the classifier is rebuilt in place
  }
  return &classifier_;
}

// Plain MIP keeps its own kernels (bricks in the block path, the front interval in the selective
// one); every other mode goes through the compositing cast.
static bool plainMip(const ModeSettings& mode) { return mode.compositing == Compositing::Mip && !mode.loopback.enabled; }

ModeConstants FrameRenderer::modeConstantsFor(const Scene& scene, const ModeSettings& mode) {
  double median = std::nan("");
  if (mode.loopback.enabled && !mode.loopback.mask && std::isnan(mode.loopback.thresholdValue)) {
    if (medianFor_ != scene.volume.voxels.get()) {
      median_ = volumePercentile(scene.volume, 0.5);
      medianFor_ = scene.volume.voxels.get();
    }
    median = median_;
  }
  return deriveModeConstants(scene.volume, mode, median);
}

RenderStats FrameRenderer::render(const Scene& scene, std::span<const std::uint8_t> visible, const Camera& camera,
                                  const ViewSettings& view, Frame& frame, std::span<const float> rayEndMm) {
  std::vector<float>().swap(frame.lines);  // a frame shows lines only when they are attached after its cast
  if (view.path == RenderPath::Selective) return renderSelective(scene, visible, camera, view, frame, rayEndMm);
  RenderStats stats;
  stats.cast = renderBlock(scene, camera, view, frame, rayEndMm);
  return stats;
}

RenderStats FrameRenderer::renderSelective(const Scene& scene, std::span<const std::uint8_t> visible, const Camera& camera,
                                           const ViewSettings& view, Frame& frame, std::span<const float> rayEndMm) {
  RenderStats stats;
  const bool mip = plainMip(view.mode);
  const bool intervals = !mip || view.sampling.vessels == RayVessels::Every;
  stats.project = projector_.project(scene.tree, visible, camera, view.tubes, intervals, *pool_, footprint_);
  if (mip) {
    frame.setColour(false);
    stats.cast = castSelectiveMip(scene.volume, scene.tree, footprint_, camera, view.sampling, *pool_, frame, rayEndMm);
    return stats;
  }
  const CompositeSetup setup{view.mode, modeConstantsFor(scene, view.mode), classifierFor(scene, view), view.sampling.vessels};
  stats.cast = castSelectiveComposite(scene.volume, scene.tree, footprint_, camera, setup, view.sampling.stepVoxels, *pool_, frame, rayEndMm);
  return stats;
}

CastStats FrameRenderer::renderBlock(const Scene& scene, const Camera& camera, const ViewSettings& view, Frame& frame, std::span<const float> rayEndMm) {
  const VesselTree* boxTree = view.blockBox == BlockBox::Vessels ? &scene.tree : nullptr;
  if (bricksFor_ != scene.volume.voxels.get()) {
    bricks_ = MinMaxBricks(scene.volume);
    bricksFor_ = scene.volume.voxels.get();
  }
  if (!plainMip(view.mode)) {
    CompositeSetup setup{view.mode, modeConstantsFor(scene, view.mode), classifierFor(scene, view)};
    setup.bricks = &bricks_;
    setup.replay = &replay_;
    return castBlockComposite(scene.volume, boxTree, camera, setup, view.sampling.stepVoxels, *pool_, frame, 1, rayEndMm);
  }
  frame.setColour(false);
  return castBlockMip(scene.volume, &bricks_, boxTree, camera, view.sampling, *pool_, frame, 1, rayEndMm);
}

}  // namespace tc
