#include "image_filters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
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

#include "../load_limits.h"
#include "itk_grid.h"
#include "streamed_vesselness.h"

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

using Hessian = itk::SymmetricSecondRankTensor<double, 3>;
using HessianImage = itk::Image<Hessian, 3>;
using Objectness = itk::HessianToObjectnessMeasureImageFilter<HessianImage, FloatImage>;
using MultiScale = itk::MultiScaleHessianBasedMeasureImageFilter<FloatImage, HessianImage, FloatImage>;
using Index3 = std::array<std::int64_t, 3>;

struct Box {
  Index3 lo{}, hi{};  // voxel index ranges [lo, hi) per axis
  std::int64_t voxels() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
};
struct PaddedBox {
  Box core, padded;
};

// Cores that tile the volume, each with its padding of kVesselnessPaddingSigmas scales (clipped at
// the volume's faces, where the whole volume's filter meets the same boundary). The core is the
// whole volume, halved along its longest axis while the padded box exceeds `budget` voxels and
// the padding would not outweigh the core eightfold.
std::vector<PaddedBox> vesselnessBoxes(const Volume& v, double sigmaMm, std::int64_t budget) {
  Index3 pad{}, core = v.dims;
  for (int a = 0; a < 3; ++a)
    pad[a] = std::min<std::int64_t>(v.dims[a], static_cast<std::int64_t>(std::ceil(kVesselnessPaddingSigmas * sigmaMm / v.spacingMm[a])));
  const auto paddedVoxels = [&](const Index3& c) {
    std::int64_t n = 1;
    for (int a = 0; a < 3; ++a) n *= c[a] == v.dims[a] ? v.dims[a] : std::min(v.dims[a], c[a] + 2 * pad[a]);
    return n;
  };
  for (;;) {
    if (paddedVoxels(core) <= budget) break;
    const int a = static_cast<int>(std::max_element(core.begin(), core.end()) - core.begin());
    Index3 half = core;
    half[a] = (core[a] + 1) / 2;
    if (half[a] == core[a] || paddedVoxels(half) > 8 * half[0] * half[1] * half[2]) break;
    core = half;
  }
  std::vector<PaddedBox> boxes;
  for (std::int64_t z = 0; z < v.dims[2]; z += core[2])
    for (std::int64_t y = 0; y < v.dims[1]; y += core[1])
      for (std::int64_t x = 0; x < v.dims[0]; x += core[0]) {
        PaddedBox b;
        b.core.lo = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          b.core.hi[a] = std::min(v.dims[a], b.core.lo[a] + core[a]);
          b.padded.lo[a] = std::max<std::int64_t>(0, b.core.lo[a] - pad[a]);
          b.padded.hi[a] = std::min(v.dims[a], b.core.hi[a] + pad[a]);
        }
        boxes.push_back(b);
      }
  return boxes;
}

// An empty image of `box`'s size at its place in `v`'s grid.
FloatImage::Pointer imageOfBox(const Volume& v, const Box& box) {
  auto image = FloatImage::New();
  setItkGrid(*image, v);
  FloatImage::IndexType at;
  FloatImage::SizeType size;
  for (unsigned a = 0; a < 3; ++a) {
    at[a] = box.lo[a];
    size[a] = static_cast<itk::SizeValueType>(box.hi[a] - box.lo[a]);
  }
  FloatImage::PointType origin;
  image->TransformIndexToPhysicalPoint(at, origin);
  image->SetOrigin(origin);
  image->SetRegions(FloatImage::RegionType(size));
  image->Allocate();
  return image;
}

// Where a box's samples come from: a function called with each run of x in the box, filling it.
using RowSource = std::function<void(std::int64_t x0, std::int64_t y, std::int64_t z, std::int64_t n, float* to)>;

FloatImage::Pointer boxOf(const Volume& v, const Box& box, const RowSource& rows) {
  FloatImage::Pointer image = imageOfBox(v, box);
  float* to = image->GetBufferPointer();
  const std::int64_t n = box.hi[0] - box.lo[0];
  for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
    for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, to += n) rows(box.lo[0], y, z, n, to);
  return image;
}

// The single-scale measure of `input` (ITK's filters, VMTK's settings).
FloatImage::Pointer measureAtScale(const FloatImage::Pointer& input, const VesselnessSettings& s, double sigmaMm) {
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
  multi->SetSigmaMinimum(sigmaMm);
  multi->SetSigmaMaximum(sigmaMm);
  multi->SetNumberOfSigmaSteps(1);
  multi->SetNonNegativeHessianBasedMeasure(true);
  multi->Update();
  return multi->GetOutput();
}

// The voxels ITK's pipeline may hold at once under the memory cap: the volume, the float samples
// and the result hold 10 bytes a voxel besides.
std::int64_t boxBudget(const Volume& volume) {
  const auto held = static_cast<double>(volume.voxelCount()) * 10.0;
  const double left = std::max(0.0, static_cast<double>(LoadLimits::defaultMaxBytes()) - held) / kVesselnessBytesPerVoxel;
  return static_cast<std::int64_t>(std::min(left, 4e18));
}

// The measure of `input` (on `volume`'s grid) as a volume: the largest over the scales, box by
// box, into one float a voxel that becomes the volume's store in place.
// `whole`, when given, holds the rows already (a box that is the whole volume uses it as it is).
Volume vesselnessOf(const RowSource& rows, const FloatImage::Pointer& whole, const Volume& volume, const VesselnessSettings& s,
                    const ExtractionControl& control) {
  const std::int64_t budget = s.boxVoxels > 0 ? s.boxVoxels : std::max<std::int64_t>(std::int64_t{1} << 20, boxBudget(volume));
  auto* best = static_cast<float*>(allocateConversionBuffer(ElementType::Float32, volume.voxelCount()));
  std::fill(best, best + volume.voxelCount(), 0.0f);
  Volume out = withGridOf(volume);
  try {
    for (std::size_t k = 0; k < s.scalesMm.size(); ++k) {
      const std::vector<PaddedBox> boxes = vesselnessBoxes(volume, s.scalesMm[k], budget);
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        control.checkCancel();
        control.report("vesselness", (static_cast<double>(k) + static_cast<double>(b) / static_cast<double>(boxes.size())) / static_cast<double>(s.scalesMm.size()));
        const PaddedBox& box = boxes[b];
        const bool all = box.padded.voxels() == static_cast<std::int64_t>(volume.voxelCount());
        const FloatImage::Pointer measure = measureAtScale(all && whole ? whole : boxOf(volume, box.padded, rows), s, s.scalesMm[k]);
        const float* m = measure->GetBufferPointer();
        const Index3 n{box.padded.hi[0] - box.padded.lo[0], box.padded.hi[1] - box.padded.lo[1], box.padded.hi[2] - box.padded.lo[2]};
        for (std::int64_t z = box.core.lo[2]; z < box.core.hi[2]; ++z)
          for (std::int64_t y = box.core.lo[1]; y < box.core.hi[1]; ++y)
            for (std::int64_t x = box.core.lo[0]; x < box.core.hi[0]; ++x) {
              const float v = m[(x - box.padded.lo[0]) + n[0] * ((y - box.padded.lo[1]) + n[1] * (z - box.padded.lo[2]))];
              float& into = best[static_cast<std::size_t>(x + volume.dims[0] * (y + volume.dims[1] * z))];
              into = std::max(into, std::isfinite(v) ? v : 0.0f);
            }
      }
    }
  } catch (...) {
    std::free(best);
    throw;
  }
  control.report("vesselness", 1.0);
  adoptAndQuantize(out, best, ElementType::Float32, volume.voxelCount());
  return out;
}

}  // namespace

bool autoStreamsVesselness(const Volume& volume, const VesselnessSettings& s) {
  return s.boxVoxels <= 0 && boxBudget(volume) < static_cast<std::int64_t>(volume.voxelCount());
}

namespace {

bool streams(const Volume& volume, const VesselnessSettings& s) {
  using Engine = VesselnessSettings::Engine;
  return s.engine == Engine::Streamed || (s.engine == Engine::Auto && autoStreamsVesselness(volume, s));
}

}  // namespace

Volume vesselness(const Volume& volume, const VesselnessSettings& s, const ExtractionControl& control) {
  if (streams(volume, s)) return streamedVesselness(volume, s, control);
  const auto stored = volume.stored();
  return vesselnessOf(
      [&](std::int64_t x0, std::int64_t y, std::int64_t z, std::int64_t n, float* to) {
        const std::uint16_t* from = stored.data() + x0 + volume.dims[0] * (y + volume.dims[1] * z);
        for (std::int64_t i = 0; i < n; ++i) to[i] = static_cast<float>(volume.toValue(from[i]));
      },
      nullptr, volume, s, control);
}

Volume vesselnessOfFile(const std::string& path, const Volume& volume, const VesselnessSettings& s, const ExtractionControl& control) {
  if (streams(volume, s)) return streamedVesselness(volume, s, control);  // the stored samples: no float copy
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
  const float* samples = input->GetBufferPointer();
  return vesselnessOf(
      [&](std::int64_t x0, std::int64_t y, std::int64_t z, std::int64_t n, float* to) {
        const float* from = samples + x0 + volume.dims[0] * (y + volume.dims[1] * z);
        std::copy(from, from + n, to);
      },
      input, volume, s, control);
}

namespace {

using StoredImage = itk::Image<std::uint16_t, 3>;

// The volume's stored values as an ITK image without a copy (ITK only reads them).
StoredImage::Pointer storedImageOf(const Volume& v) {
  auto image = StoredImage::New();
  setItkGrid(*image, v);
  image->GetPixelContainer()->SetImportPointer(const_cast<std::uint16_t*>(v.stored().data()), v.voxelCount(), false);
  return image;
}

template <class Image>
VoxelMask grow(const typename Image::Pointer& input, const std::vector<std::array<std::int64_t, 3>>& seeds, typename Image::PixelType lo,
               typename Image::PixelType hi) {
  using Grow = itk::ConnectedThresholdImageFilter<Image, ByteImage>;
  auto grow = Grow::New();
  grow->SetInput(input);
  grow->SetLower(lo);
  grow->SetUpper(hi);
  grow->SetReplaceValue(1);
  grow->SetConnectivity(Grow::ConnectivityEnum::FaceConnectivity);
  for (const auto& s : seeds) {
    typename Image::IndexType index;
    for (unsigned a = 0; a < 3; ++a) index[a] = static_cast<itk::IndexValueType>(s[a]);
    grow->AddSeed(index);
  }
  grow->Update();
  const std::uint8_t* m = grow->GetOutput()->GetBufferPointer();
  return VoxelMask(m, m + input->GetLargestPossibleRegion().GetNumberOfPixels());
}

}  // namespace

VoxelMask growRegion(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& seeds, double lo, double hi,
                     const VoxelMask* excluded) {
  if (excluded) {
    // Removed voxels below any interval: a float copy (bone removal only).
    FloatImage::Pointer values = valuesOf(volume);
    float* v = values->GetBufferPointer();
    for (std::size_t i = 0; i < excluded->size(); ++i)
      if ((*excluded)[i]) v[i] = std::numeric_limits<float>::lowest();
    return grow<FloatImage>(values, seeds, static_cast<float>(lo), static_cast<float>(hi));
  }
  // On the stored values themselves (no copy): the interval in stored units, the stored values
  // whose value lies in [lo, hi].
  const double a = volume.toStored(lo), b = volume.toStored(hi);
  const double sLo = std::ceil(std::min(a, b) - 1e-9), sHi = std::floor(std::max(a, b) + 1e-9);
  if (sLo > 65535.0 || sHi < 0.0 || sLo > sHi) return VoxelMask(volume.voxelCount(), 0);
  return grow<StoredImage>(storedImageOf(volume), seeds, static_cast<std::uint16_t>(std::max(0.0, sLo)), static_cast<std::uint16_t>(std::min(65535.0, sHi)));
}

namespace {

// Maurer's signed distance (mm, spacing honoured) on the voxels of `box`, for the voxels with
// value `object` (negative inside it, positive outside), each given to visit(i, d) with i the
// voxel's index in the grid.
template <class Visit>
void boxDistance(const Volume& grid, const VoxelMask& mask, std::uint8_t object, const VoxelBox& box, Visit&& visit) {
  using Distance = itk::SignedMaurerDistanceMapImageFilter<ByteImage, FloatImage>;
  auto image = itkImageOfBox<ByteImage>(grid, box);
  std::uint8_t* p = image->GetBufferPointer();
  forEachBoxVoxel(grid, box, [&](std::size_t j, std::size_t i) { p[j] = mask[i] == object ? 1 : 0; });
  auto distance = Distance::New();
  distance->SetInput(image);
  distance->SetUseImageSpacing(true);
  distance->SetSquaredDistance(false);
  distance->SetInsideIsPositive(false);
  distance->SetBackgroundValue(0);
  distance->Update();
  const float* d = distance->GetOutput()->GetBufferPointer();
  forEachBoxVoxel(grid, box, [&](std::size_t j, std::size_t i) { visit(i, d[j]); });
}

// The inside distances of slices [c0, c1) from a slab padded by `pad` slices each side; false
// where a distance could reach past the slab (the nearest wall may then lie outside it).
bool slabInsideDistance(const Volume& grid, const VoxelMask& mask, std::int64_t c0, std::int64_t c1, std::int64_t pad, DistanceMap& out) {
  const std::int64_t nz = grid.dims[2], z0 = std::max<std::int64_t>(0, c0 - pad), z1 = std::min(nz, c1 + pad);
  // Cropped in x and y to the mask's voxels and one outside voxel about them: every outside voxel
  // beyond the crop is farther from an inside voxel than the crop's rim, so the distances stay.
  VoxelBox box = maskBox(grid, mask, z0, z1, 1);
  if (box.count() == 0) return true;
  box.lo[2] = z0, box.hi[2] = z1;  // the whole slab in z: `reach` below counts from its ends
  const std::size_t slice = static_cast<std::size_t>(grid.dims[0] * grid.dims[1]), core0 = static_cast<std::size_t>(c0) * slice,
                    core1 = static_cast<std::size_t>(c1) * slice;
  // A distance is exact when no voxel beyond the slab could be nearer (one slice spare, for a
  // contour the slab's own edge may have made).
  const auto reach = [&](std::size_t i) {
    const auto z = static_cast<std::int64_t>(i / slice);
    const double below = z0 > 0 ? static_cast<double>(z - z0 - 1) : 1e300, above = z1 < nz ? static_cast<double>(z1 - z - 2) : 1e300;
    return std::min(below, above) * grid.spacingMm.z;
  };
  // The wall lies between the mask's own contour voxels and the first outside voxels: the mean
  // of the distances to both is the distance to the wall, whichever axis it is nearest along (a
  // half-voxel correction would depend on that axis's spacing). The first half goes into `out`
  // until the second is known.
  bool exact = true;
  boxDistance(grid, mask, 0, box, [&](std::size_t i, float d) {  // to the outside's contour: the first outside voxels
    if (i < core0 || i >= core1 || !mask[i]) return;
    exact = exact && d <= reach(i);
    out.set(i, 0.5 * std::max(0.0f, d));
  });
  if (!exact) return false;
  boxDistance(grid, mask, 1, box, [&](std::size_t i, float d) {  // to the mask's own contour: negative inside
    if (i < core0 || i >= core1 || !mask[i]) return;
    exact = exact && -d <= reach(i);
    out.set(i, out[i] + 0.5 * std::max(0.0f, -d));
  });
  return exact;
}

}  // namespace

DistanceMap insideDistanceMm(const Volume& grid, const VoxelMask& mask, std::int64_t slabSlices) {
  // Slab by slab, so that ITK's images hold a few dozen slices rather than the whole volume. The
  // padding grows until the slab's distances are exact and the slab's own slices shrink to keep
  // it within `slabSlices`: thin vessels need little padding, a thick trunk more. The next slab
  // starts from the padding that sufficed (a trunk runs through many slabs).
  DistanceMap out(mask, std::min({grid.spacingMm.x, grid.spacingMm.y, grid.spacingMm.z}));
  constexpr std::int64_t kPadStep = 4;
  std::int64_t pad = kPadStep;
  for (std::int64_t c0 = 0, c1 = 0; c0 < grid.dims[2]; c0 = c1)
    for (;; pad += kPadStep) {
      // At least two pad steps of slices of its own: a wide blob (a clot in the region) needs a
      // padding past `slabSlices`, and slabs of a slice or two would each redo it.
      c1 = std::min(grid.dims[2], c0 + std::max<std::int64_t>(2 * kPadStep, slabSlices - 2 * pad));
      if (slabInsideDistance(grid, mask, c0, c1, pad, out)) break;
    }
  return out;
}

}  // namespace tc
