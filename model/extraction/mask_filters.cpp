#include "mask_filters.h"

#include <itkBinaryDilateImageFilter.h>
#include <itkBinaryFillholeImageFilter.h>
#include <itkConnectedComponentImageFilter.h>
#include <itkFlatStructuringElement.h>
#include <itkImage.h>
#include <itkRelabelComponentImageFilter.h>

#include "itk_grid.h"

namespace tc {

namespace {

using ByteImage = itk::Image<std::uint8_t, 3>;
using LabelImage = itk::Image<std::uint32_t, 3>;

ByteImage::Pointer byteImageOf(const Volume& grid, const VoxelMask& mask) {
  auto image = itkImageLike<ByteImage>(grid);
  std::copy(mask.begin(), mask.end(), image->GetBufferPointer());
  return image;
}

}  // namespace

Components labelComponents(const Volume& grid, const VoxelMask& mask, std::uint64_t minVoxels) {
  auto connected = itk::ConnectedComponentImageFilter<ByteImage, LabelImage>::New();
  connected->SetInput(byteImageOf(grid, mask));
  connected->SetFullyConnected(true);
  auto relabel = itk::RelabelComponentImageFilter<LabelImage, LabelImage>::New();
  relabel->SetInput(connected->GetOutput());
  relabel->SetMinimumObjectSize(minVoxels);
  relabel->Update();
  const std::uint32_t* l = relabel->GetOutput()->GetBufferPointer();
  Components c;
  c.labels.assign(l, l + mask.size());
  c.count = static_cast<std::uint32_t>(relabel->GetNumberOfObjects());
  return c;
}

VoxelMask fillHoles(const Volume& grid, const VoxelMask& mask) {
  auto fill = itk::BinaryFillholeImageFilter<ByteImage>::New();
  fill->SetInput(byteImageOf(grid, mask));
  fill->SetForegroundValue(1);
  fill->SetFullyConnected(false);
  fill->Update();
  const std::uint8_t* m = fill->GetOutput()->GetBufferPointer();
  return VoxelMask(m, m + mask.size());
}

VoxelMask dilateBox(const Volume& grid, const VoxelMask& mask) {
  using Kernel = itk::FlatStructuringElement<3>;
  Kernel::RadiusType radius;
  radius.Fill(1);
  auto dilate = itk::BinaryDilateImageFilter<ByteImage, ByteImage, Kernel>::New();
  dilate->SetInput(byteImageOf(grid, mask));
  dilate->SetKernel(Kernel::Box(radius));
  dilate->SetForegroundValue(1);
  dilate->SetBackgroundValue(0);
  dilate->Update();
  const std::uint8_t* m = dilate->GetOutput()->GetBufferPointer();
  return VoxelMask(m, m + mask.size());
}

}  // namespace tc
