#include "mask_filters.h"

#include <itkBinaryDilateImageFilter.h>
#include <itkBinaryFillholeImageFilter.h>
#include <itkConnectedComponentImageFilter.h>
#include <itkFlatStructuringElement.h>
#include <itkImage.h>

#include "itk_grid.h"

namespace tc {

namespace {

using ByteImage = itk::Image<std::uint8_t, 3>;

// The mask as an ITK image without a copy (ITK only reads it).
ByteImage::Pointer byteImageViewOf(const Volume& grid, const VoxelMask& mask) {
  auto image = ByteImage::New();
  setItkGrid(*image, grid);
  image->GetPixelContainer()->SetImportPointer(const_cast<std::uint8_t*>(mask.data()), mask.size(), false);
  return image;
}

// The components of `mask` with labels of type `Label`; throws itk::ExceptionObject when there
// are more components than `Label` holds.
template <class Label>
ChosenComponents chooseLabelled(const Volume& grid, VoxelMask& mask, std::uint64_t minVoxels,
                                const std::function<std::vector<char>(const std::vector<ComponentBox>&)>& choose) {
  using LabelImage = itk::Image<Label, 3>;
  auto connected = itk::ConnectedComponentImageFilter<ByteImage, LabelImage>::New();
  connected->SetInput(byteImageViewOf(grid, mask));
  connected->SetFullyConnected(true);
  connected->Update();
  VoxelMask().swap(mask);  // the labels hold it now; the chosen mask takes its place below
  const Label* labels = connected->GetOutput()->GetBufferPointer();
  const std::size_t labelCount = static_cast<std::size_t>(connected->GetObjectCount()) + 1;  // 0: background
  std::vector<std::uint64_t> voxels(labelCount, 0);
  std::vector<ComponentBox> box(labelCount, ComponentBox{glm::dvec3(1e300), glm::dvec3(-1e300)});
  std::size_t i = 0;
  for (std::int64_t z = 0; z < grid.dims[2]; ++z)
    for (std::int64_t y = 0; y < grid.dims[1]; ++y)
      for (std::int64_t x = 0; x < grid.dims[0]; ++x, ++i) {
        const Label l = labels[i];
        if (!l) continue;
        ++voxels[l];
        box[l].lo = glm::min(box[l].lo, glm::dvec3(x, y, z));
        box[l].hi = glm::max(box[l].hi, glm::dvec3(x, y, z));
      }
  std::vector<std::uint32_t> kept(labelCount, 0);  // label -> index among the kept, + 1
  std::vector<ComponentBox> keptBoxes;
  for (std::size_t l = 1; l < labelCount; ++l)
    if (voxels[l] >= minVoxels) keptBoxes.push_back(box[l]), kept[l] = static_cast<std::uint32_t>(keptBoxes.size());
  ChosenComponents out;
  out.components = static_cast<std::uint32_t>(keptBoxes.size());
  const std::size_t n = grid.voxelCount();
  if (keptBoxes.empty()) {
    out.mask.assign(n, 0);
    return out;
  }
  const std::vector<char> flags = choose(keptBoxes);
  out.chosen = static_cast<std::uint32_t>(std::count(flags.begin(), flags.end(), char{1}));
  out.mask.resize(n);
  for (std::size_t v = 0; v < n; ++v) out.mask[v] = kept[labels[v]] && flags[kept[labels[v]] - 1];
  return out;
}

}  // namespace

ChosenComponents chooseComponents(const Volume& grid, VoxelMask mask, std::uint64_t minVoxels,
                                  const std::function<std::vector<char>(const std::vector<ComponentBox>&)>& choose) {
  try {
    return chooseLabelled<std::uint16_t>(grid, mask, minVoxels, choose);
  } catch (const itk::ExceptionObject&) {
    // More than 65,535 components (noise specks): the mask is intact, label them in 32 bits.
    return chooseLabelled<std::uint32_t>(grid, mask, minVoxels, choose);
  }
}

VoxelMask fillHoles(const Volume& grid, const VoxelMask& mask) {
  auto fill = itk::BinaryFillholeImageFilter<ByteImage>::New();
  fill->SetInput(byteImageViewOf(grid, mask));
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
  dilate->SetInput(byteImageViewOf(grid, mask));
  dilate->SetKernel(Kernel::Box(radius));
  dilate->SetForegroundValue(1);
  dilate->SetBackgroundValue(0);
  dilate->Update();
  const std::uint8_t* m = dilate->GetOutput()->GetBufferPointer();
  return VoxelMask(m, m + mask.size());
}

}  // namespace tc
