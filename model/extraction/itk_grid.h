#pragma once
// For the ITK files of extraction only: an ITK image on a volume's grid.
#include <algorithm>
#include <cstdint>

#include <itkImage.h>

#include "../volume.h"

namespace tc {

// Gives an ITK image the volume's grid (size, spacing, origin, direction); no buffer.
template <class Image>
void setItkGrid(Image& image, const Volume& v) {
  typename Image::RegionType region;
  typename Image::SizeType size;
  typename Image::SpacingType spacing;
  typename Image::PointType origin;
  typename Image::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    size[a] = static_cast<itk::SizeValueType>(v.dims[a]);
    spacing[a] = v.spacingMm[static_cast<int>(a)];
    origin[a] = v.originMm[static_cast<int>(a)];
    for (unsigned b = 0; b < 3; ++b) direction[a][b] = v.direction[static_cast<int>(b)][static_cast<int>(a)];  // glm: column-major
  }
  region.SetSize(size);
  image.SetRegions(region);
  image.SetSpacing(spacing);
  image.SetOrigin(origin);
  image.SetDirection(direction);
}

// An ITK image with the volume's grid, buffer allocated.
template <class Image>
typename Image::Pointer itkImageLike(const Volume& v) {
  auto image = Image::New();
  setItkGrid(*image, v);
  image->Allocate();
  return image;
}

// A half-open box of a grid's voxels.
struct VoxelBox {
  std::int64_t lo[3], hi[3];
  std::int64_t size(int axis) const { return hi[axis] - lo[axis]; }
  std::size_t count() const { return static_cast<std::size_t>(size(0) * size(1) * size(2)); }
};

// f(index in the box, index in the grid) for every voxel of the box, x fastest: the order of an
// ITK buffer of the box.
template <class F>
void forEachBoxVoxel(const Volume& grid, const VoxelBox& box, F&& f) {
  std::size_t j = 0;
  for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
    for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y) {
      auto i = static_cast<std::size_t>((z * grid.dims[1] + y) * grid.dims[0] + box.lo[0]);
      for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x) f(j++, i++);
    }
}

// An ITK image of the box's size with the grid's spacing (origin 0), buffer allocated.
template <class Image>
typename Image::Pointer itkImageOfBox(const Volume& grid, const VoxelBox& box) {
  auto image = Image::New();
  typename Image::RegionType region;
  typename Image::SizeType size;
  typename Image::SpacingType spacing;
  for (unsigned a = 0; a < 3; ++a) {
    size[a] = static_cast<itk::SizeValueType>(box.size(static_cast<int>(a)));
    spacing[a] = grid.spacingMm[static_cast<int>(a)];
  }
  region.SetSize(size);
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->Allocate();
  return image;
}

// The box of the mask's voxels in slices [z0, z1), grown by `margin` voxels on every side within
// the grid; count() 0 where those slices hold none.
template <class Mask>
VoxelBox maskBox(const Volume& grid, const Mask& mask, std::int64_t z0, std::int64_t z1, std::int64_t margin) {
  VoxelBox b{{grid.dims[0], grid.dims[1], z1}, {0, 0, z0}};
  for (std::int64_t z = z0; z < z1; ++z)
    for (std::int64_t y = 0; y < grid.dims[1]; ++y) {
      const auto* row = &mask[static_cast<std::size_t>((z * grid.dims[1] + y) * grid.dims[0])];
      for (std::int64_t x = 0; x < grid.dims[0]; ++x)
        if (row[x]) {
          const std::int64_t p[3] = {x, y, z};
          for (int a = 0; a < 3; ++a) b.lo[a] = std::min(b.lo[a], p[a]), b.hi[a] = std::max(b.hi[a], p[a] + 1);
        }
    }
  if (b.hi[0] <= b.lo[0]) return VoxelBox{{0, 0, 0}, {0, 0, 0}};
  for (int a = 0; a < 3; ++a) b.lo[a] = std::max<std::int64_t>(0, b.lo[a] - margin), b.hi[a] = std::min(grid.dims[a], b.hi[a] + margin);
  return b;
}

}  // namespace tc
