#include "level_set.h"

#include <algorithm>

#include <itkImage.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>
#include <itkThresholdSegmentationLevelSetImageFilter.h>

#include "../input_error.h"
#include "itk_grid.h"

namespace tc {

namespace {

using FloatImage = itk::Image<float, 3>;

// An ITK image of the box, each voxel f(its index in the grid).
template <class F>
FloatImage::Pointer boxImage(const Volume& v, const VoxelBox& box, F&& f) {
  auto image = itkImageOfBox<FloatImage>(v, box);
  float* p = image->GetBufferPointer();
  forEachBoxVoxel(v, box, [&](std::size_t j, std::size_t i) { p[j] = f(i); });
  return image;
}

}  // namespace

VoxelMask levelSetRegion(const Volume& volume, const VoxelMask& initial, double lo, double hi, double vessel, const LevelSetSettings& s,
                         const ExtractionControl& control) {
  const VoxelBox box = maskBox(volume, initial, 0, volume.dims[2], s.marginVoxels);
  if (box.count() == 0) throw InputError("no vessels found: the region for the level set is empty");
  // Speed in about -1..1: the intensity relative to the span from the interval's bottom to the
  // vessels' value, so that the curvature weight means the same on every volume.
  const double span = std::max({1e-9, vessel - lo, 0.25 * (hi - lo)});  // seeds at the interval's bottom: its width instead
  const auto stored = volume.stored();
  FloatImage::Pointer feature = boxImage(volume, box, [&](std::size_t i) { return static_cast<float>((volume.toValue(stored[i]) - lo) / span); });
  const double sigma = s.smoothingMm < 0 ? 0.5 * std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z}) : s.smoothingMm;
  if (sigma > 0) {  // the speed from a smoothed image: noise no longer holes the surface or grows hairs on it
    auto smooth = itk::SmoothingRecursiveGaussianImageFilter<FloatImage, FloatImage>::New();
    smooth->SetInput(feature);
    smooth->SetSigma(sigma);
    smooth->Update();
    feature = smooth->GetOutput();
  }
  // The initial surface halfway between the region's voxels and the first ones outside it.
  auto initialSurface = boxImage(volume, box, [&](std::size_t i) { return initial[i] ? -0.5f : 0.5f; });
  using LevelSet = itk::ThresholdSegmentationLevelSetImageFilter<FloatImage, FloatImage>;
  auto ls = LevelSet::New();
  ls->SetInput(initialSurface);
  ls->SetFeatureImage(feature);
  ls->SetLowerThreshold(0.0);
  ls->SetUpperThreshold(static_cast<float>((hi - lo) / span));
  ls->SetPropagationScaling(1.0);
  ls->SetCurvatureScaling(s.curvature);
  ls->SetMaximumRMSError(s.maxRmsChange);
  ls->SetNumberOfIterations(static_cast<itk::IdentifierType>(s.iterations));
  ls->SetIsoSurfaceValue(0.0);
  ls->AddObserver(itk::IterationEvent(), [&](const itk::EventObject&) {
    control.report("level set", static_cast<double>(ls->GetElapsedIterations()) / std::max(1, s.iterations));
    if (control.cancel && control.cancel->load()) ls->AbortGenerateDataOn();
  });
  try {
    ls->Update();
  } catch (const itk::ProcessAborted&) {
    throw ExtractionCancelled();
  }
  control.checkCancel();
  control.report("level set", 1.0);
  VoxelMask out(initial.size(), 0);
  const float* phi = ls->GetOutput()->GetBufferPointer();
  forEachBoxVoxel(volume, box, [&](std::size_t j, std::size_t i) { out[i] = phi[j] < 0.0f; });
  return out;
}

}  // namespace tc
