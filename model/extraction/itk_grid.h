#pragma once
// For the ITK files of extraction only: an ITK image on a volume's grid.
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

}  // namespace tc
