#include "image_filters.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <cctype>

#include <itkConnectedThresholdImageFilter.h>
#include <itkImageFileReader.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkHessianToObjectnessMeasureImageFilter.h>
#include <itkImage.h>
#include <itkMultiScaleHessianBasedMeasureImageFilter.h>
#include <itkSignedMaurerDistanceMapImageFilter.h>
#include <itkSymmetricSecondRankTensor.h>

#include "itk_grid.h"

namespace tc {

namespace {

using FloatImage = itk::Image<float, 3>;
using ByteImage = itk::Image<std::uint8_t, 3>;

FloatImage::Pointer valuesOf(const Volume& v) {
  auto image = itkImageLike<FloatImage>(v);
  float* out = image->GetBufferPointer();
  const auto stored = v.stored();
  for (std::size_t i = 0; i < stored.size(); ++i) out[i] = static_cast<float>(v.toValue(stored[i]));
  return image;
}

}  // namespace

namespace {

// The measure of `input` (on `volume`'s grid) as a volume.
Volume vesselnessOf(const FloatImage::Pointer& input, const Volume& volume, const VesselnessSettings& s, const ExtractionControl& control) {
  using Hessian = itk::SymmetricSecondRankTensor<double, 3>;
  using HessianImage = itk::Image<Hessian, 3>;
  using Objectness = itk::HessianToObjectnessMeasureImageFilter<HessianImage, FloatImage>;
  using MultiScale = itk::MultiScaleHessianBasedMeasureImageFilter<FloatImage, HessianImage, FloatImage>;
  std::vector<float> best(volume.voxelCount(), 0.0f);
  for (std::size_t k = 0; k < s.scalesMm.size(); ++k) {
    control.checkCancel();
    control.report("vesselness", static_cast<double>(k) / static_cast<double>(s.scalesMm.size()));
    auto objectness = Objectness::New();
    objectness->SetAlpha(s.alpha);
    objectness->SetBeta(s.beta);
    objectness->SetGamma(s.gamma);
    objectness->SetScaleObjectnessMeasure(s.scaled);
    objectness->SetBrightObject(true);
    objectness->SetObjectDimension(1);
    auto multi = MultiScale::New();
    multi->SetInput(input);
    multi->SetHessianToMeasureFilter(objectness);
    multi->SetSigmaMinimum(s.scalesMm[k]);
    multi->SetSigmaMaximum(s.scalesMm[k]);
    multi->SetNumberOfSigmaSteps(1);
    multi->SetNonNegativeHessianBasedMeasure(true);
    multi->Update();
    const float* v = multi->GetOutput()->GetBufferPointer();
    for (std::size_t i = 0; i < best.size(); ++i) best[i] = std::max(best[i], std::isfinite(v[i]) ? v[i] : 0.0f);
  }
  control.report("vesselness", 1.0);
  return volumeOnGrid(volume, std::span<const float>(best));
}

}  // namespace

Volume vesselness(const Volume& volume, const VesselnessSettings& s, const ExtractionControl& control) {
  return vesselnessOf(valuesOf(volume), volume, s, control);
}

Volume vesselnessOfFile(const std::string& path, const Volume& volume, const VesselnessSettings& s, const ExtractionControl& control) {
  std::string ext = path.size() > 7 && path.substr(path.size() - 7) == ".nii.gz" ? ".nii.gz" : path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  itk::ImageIOBase::Pointer io;
  if (ext == ".mha" || ext == ".mhd") io = itk::MetaImageIO::New();
  else if (ext == ".nii" || ext == ".nii.gz") io = itk::NiftiImageIO::New();
  else if (ext == ".nrrd" || ext == ".nhdr") io = itk::NrrdImageIO::New();
  if (!io) return vesselness(volume, s, control);
  auto reader = itk::ImageFileReader<FloatImage>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject&) {
    return vesselness(volume, s, control);  // the volume was read already: its samples will do
  }
  FloatImage::Pointer input = reader->GetOutput();
  const auto size = input->GetLargestPossibleRegion().GetSize();
  for (unsigned a = 0; a < 3; ++a)
    if (static_cast<std::int64_t>(size[a]) != volume.dims[a]) return vesselness(volume, s, control);
  return vesselnessOf(input, volume, s, control);
}

VoxelMask growRegion(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& seeds, double lo, double hi,
                     const VoxelMask* excluded) {
  using Grow = itk::ConnectedThresholdImageFilter<FloatImage, ByteImage>;
  auto grow = Grow::New();
  FloatImage::Pointer values = valuesOf(volume);
  if (excluded) {
    float* v = values->GetBufferPointer();
    for (std::size_t i = 0; i < excluded->size(); ++i)
      if ((*excluded)[i]) v[i] = std::numeric_limits<float>::lowest();  // below any interval
  }
  grow->SetInput(values);
  grow->SetLower(static_cast<float>(lo));
  grow->SetUpper(static_cast<float>(hi));
  grow->SetReplaceValue(1);
  grow->SetConnectivity(Grow::ConnectivityEnum::FaceConnectivity);
  for (const auto& s : seeds) {
    FloatImage::IndexType index;
    for (unsigned a = 0; a < 3; ++a) index[a] = static_cast<itk::IndexValueType>(s[a]);
    grow->AddSeed(index);
  }
  grow->Update();
  const std::uint8_t* m = grow->GetOutput()->GetBufferPointer();
  return VoxelMask(m, m + volume.voxelCount());
}

namespace {

// Maurer's signed distance (mm, spacing honoured) of the voxels with value `object`: from each
// voxel outside the object to the nearest contour voxel of the object, taken positive.
std::vector<float> distanceToContour(const Volume& grid, const VoxelMask& mask, std::uint8_t object) {
  using Distance = itk::SignedMaurerDistanceMapImageFilter<ByteImage, FloatImage>;
  auto image = itkImageLike<ByteImage>(grid);
  std::uint8_t* p = image->GetBufferPointer();
  for (std::size_t i = 0; i < mask.size(); ++i) p[i] = mask[i] == object ? 1 : 0;
  auto distance = Distance::New();
  distance->SetInput(image);
  distance->SetUseImageSpacing(true);
  distance->SetSquaredDistance(false);
  distance->SetInsideIsPositive(false);
  distance->SetBackgroundValue(0);
  distance->Update();
  const float* d = distance->GetOutput()->GetBufferPointer();
  return std::vector<float>(d, d + mask.size());
}

}  // namespace

std::vector<float> insideDistanceMm(const Volume& grid, const VoxelMask& mask) {
  // The wall lies between the mask's own contour voxels and the first outside voxels: the mean
  // of the distances to both is the distance to the wall, whichever axis it is nearest along (a
  // half-voxel correction would depend on that axis's spacing).
  const std::vector<float> toFirstOutside = distanceToContour(grid, mask, 0);  // the outside's contour: the first outside voxels
  const std::vector<float> toOwnContour = distanceToContour(grid, mask, 1);   // negative inside the mask
  std::vector<float> out(mask.size(), 0.0f);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (mask[i]) out[i] = 0.5f * (std::max(0.0f, toFirstOutside[i]) + std::max(0.0f, -toOwnContour[i]));
  return out;
}

}  // namespace tc
