// ITK's image IO for float images of 1 or 3 components, 3D or 4D.
#include "model/flow/float_image_io.h"

#include <algorithm>
#include <cstring>
#include <mutex>

#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageIOFactory.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>
#include <itkVectorImage.h>

#include "model/input_error.h"
#include "model/io/file_access.h"

namespace tc {

namespace {

using Image4 = itk::VectorImage<float, 4>;

// ITK finds a format's IO through its factories; this build registers the three it reads.
void registerFactories() {
  static std::once_flag once;
  std::call_once(once, [] {
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
  });
}

// The header alone: sizes checked against the limits and the file before anything is read.
void checkHeader(const std::string& path, const LoadLimits& limits) {
  registerFactories();
  itk::ImageIOBase::Pointer io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::IOFileModeEnum::ReadMode);
  if (!io) throw InputError(path + ": not a MetaImage, NIfTI or NRRD file ITK can read");
  io->SetFileName(path);
  io->ReadImageInformation();
  const unsigned nd = io->GetNumberOfDimensions();
  if (nd < 3 || nd > 4) throw InputError(path + ": " + std::to_string(nd) + " dimensions, expected 3 or 4 (x, y, z, phase)");
  const unsigned c = io->GetNumberOfComponents();
  if (c != 1 && c != 3) throw InputError(path + ": " + std::to_string(c) + " components per voxel, expected 1 or 3");
  std::uint64_t count = c;
  for (unsigned a = 0; a < nd; ++a) count = checkedMul(count, io->GetDimensions(a), path, "image size");
  checkAllocation(limits, checkedMul(count, 8, path, "image size"), path, "image size");
  const std::uint64_t disk = regularFileSize(path);
  if (count * io->GetComponentSize() / limits.maxInflateRatio > disk)
    throw InputError(path + ": image size claims " + std::to_string(count * io->GetComponentSize()) + " bytes, but the file holds " +
                     std::to_string(disk) + " bytes");
}

}  // namespace

FloatImage readFloatImage(const std::string& path, const LoadLimits& limits) {
  regularFileSize(path);  // a missing or empty file: its own message
  try {
    checkHeader(path, limits);
    auto reader = itk::ImageFileReader<Image4>::New();
    reader->SetFileName(path);
    reader->Update();
    const Image4* img = reader->GetOutput();
    const auto size = img->GetLargestPossibleRegion().GetSize();
    FloatImage out;
    out.components = static_cast<int>(img->GetNumberOfComponentsPerPixel());
    out.frames = static_cast<int>(size[3]);
    out.frameSpacing = size[3] > 1 ? img->GetSpacing()[3] : 0;
    for (unsigned a = 0; a < 3; ++a) {
      out.grid.dims[a] = static_cast<std::int64_t>(size[a]);
      out.grid.spacingMm[static_cast<int>(a)] = img->GetSpacing()[a];
      out.grid.originMm[static_cast<int>(a)] = img->GetOrigin()[a];
      for (unsigned r = 0; r < 3; ++r) out.grid.direction[static_cast<int>(a)][static_cast<int>(r)] = img->GetDirection()[r][a];
    }
    const std::size_t n = out.grid.voxelCount() * static_cast<std::size_t>(out.components) * static_cast<std::size_t>(out.frames);
    out.values.assign(img->GetBufferPointer(), img->GetBufferPointer() + n);
    return out;
  } catch (const itk::ExceptionObject& e) {
    std::string d = e.GetDescription();
    d = d.substr(0, d.find('\n'));
    throw InputError(path + ": " + (d.empty() ? "ITK could not read it" : d));
  }
}

void writeFloatImage(const std::string& path, const FloatImage& image) {
  registerFactories();
  auto img = Image4::New();
  Image4::SizeType size;
  Image4::SpacingType sp;
  Image4::PointType org;
  Image4::DirectionType dir;
  dir.SetIdentity();
  for (unsigned a = 0; a < 3; ++a) {
    size[a] = static_cast<itk::SizeValueType>(image.grid.dims[a]);
    sp[a] = image.grid.spacingMm[static_cast<int>(a)];
    org[a] = image.grid.originMm[static_cast<int>(a)];
    for (unsigned r = 0; r < 3; ++r) dir[r][a] = image.grid.direction[static_cast<int>(a)][static_cast<int>(r)];
  }
  size[3] = static_cast<itk::SizeValueType>(image.frames);
  sp[3] = image.frameSpacing > 0 ? image.frameSpacing : 1.0;
  org[3] = 0;
  Image4::RegionType region;
  region.SetSize(size);
  img->SetRegions(region);
  img->SetSpacing(sp);
  img->SetOrigin(org);
  img->SetDirection(dir);
  img->SetNumberOfComponentsPerPixel(static_cast<unsigned>(image.components));
  img->Allocate();
  std::copy(image.values.begin(), image.values.end(), img->GetBufferPointer());
  auto writer = itk::ImageFileWriter<Image4>::New();
  writer->SetFileName(path);
  writer->SetInput(img);
  writer->SetUseCompression(true);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    std::string d = e.GetDescription();
    throw InputError(path + ": " + d.substr(0, d.find('\n')));
  }
}

}  // namespace tc
