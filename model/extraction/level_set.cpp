#include "level_set.h"

#include <algorithm>

#include <itkImage.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>
#include <itkThresholdSegmentationLevelSetImageFilter.h>

#include "../input_error.h"

namespace tc {

namespace {

using FloatImage = itk::Image<float, 3>;

struct Box {
  std::int64_t lo[3], hi[3];  // half-open
  std::int64_t size(int a) const { return hi[a] - lo[a]; }
};

Box boxOf(const Volume& v, const VoxelMask& mask, int margin) {
  Box b{{v.dims[0], v.dims[1], v.dims[2]}, {0, 0, 0}};
  std::size_t i = 0;
  for (std::int64_t z = 0; z < v.dims[2]; ++z)
    for (std::int64_t y = 0; y < v.dims[1]; ++y)
      for (std::int64_t x = 0; x < v.dims[0]; ++x, ++i)
        if (mask[i]) {
          const std::int64_t p[3] = {x, y, z};
          for (int a = 0; a < 3; ++a) b.lo[a] = std::min(b.lo[a], p[a]), b.hi[a] = std::max(b.hi[a], p[a] + 1);
        }
  if (b.hi[0] <= b.lo[0]) throw InputError("no vessels found: the region for the level set is empty");
  for (int a = 0; a < 3; ++a) b.lo[a] = std::max<std::int64_t>(0, b.lo[a] - margin), b.hi[a] = std::min(v.dims[a], b.hi[a] + margin);
  return b;
}

// An ITK image of the box (index space of the box, the volume's spacing), filled by f(grid index).
template <class Image, class F>
typename Image::Pointer boxImage(const Volume& v, const Box& b, F&& f) {
  auto image = Image::New();
  typename Image::RegionType region;
  typename Image::SizeType size;
  typename Image::SpacingType spacing;
  for (unsigned a = 0; a < 3; ++a) size[a] = static_cast<itk::SizeValueType>(b.size(static_cast<int>(a))), spacing[a] = v.spacingMm[static_cast<int>(a)];
  region.SetSize(size);
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->Allocate();
  auto* p = image->GetBufferPointer();
  for (std::int64_t z = b.lo[2]; z < b.hi[2]; ++z)
    for (std::int64_t y = b.lo[1]; y < b.hi[1]; ++y)
      for (std::int64_t x = b.lo[0]; x < b.hi[0]; ++x) *p++ = f(static_cast<std::size_t>((z * v.dims[1] + y) * v.dims[0] + x));
  return image;
}

}  // namespace

VoxelMask levelSetRegion(const Volume& volume, const VoxelMask& initial, double lo, double hi, double vessel, const LevelSetSettings& s,
                         const ExtractionControl& control) {
  const Box box = boxOf(volume, initial, s.marginVoxels);
  // Speed in about -1..1: the intensity relative to the span from the interval's bottom to the
  // vessels' value, so that the curvature weight means the same on every volume.
  const double span = std::max({1e-9, vessel - lo, 0.25 * (hi - lo)});  // seeds at the interval's bottom: its width instead
  const auto stored = volume.stored();
  FloatImage::Pointer feature = boxImage<FloatImage>(volume, box, [&](std::size_t i) { return static_cast<float>((volume.toValue(stored[i]) - lo) / span); });
  const double sigma = s.smoothingMm < 0 ? 0.5 * std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z}) : s.smoothingMm;
  if (sigma > 0) {  // the speed from a smoothed image: noise no longer holes the surface or grows hairs on it
    auto smooth = itk::SmoothingRecursiveGaussianImageFilter<FloatImage, FloatImage>::New();
    smooth->SetInput(feature);
    smooth->SetSigma(sigma);
    smooth->Update();
    feature = smooth->GetOutput();
  }
  // The initial surface halfway between the region's voxels and the first ones outside it.
  auto initialSurface = boxImage<FloatImage>(volume, box, [&](std::size_t i) { return initial[i] ? -0.5f : 0.5f; });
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
  for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
    for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y)
      for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x) out[static_cast<std::size_t>((z * volume.dims[1] + y) * volume.dims[0] + x)] = *phi++ < 0.0f;
  return out;
}

}  // namespace tc
