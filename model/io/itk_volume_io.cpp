// NIfTI, NRRD and DICOM series through ITK. ITK stays inside this file so that the rest of the
// build does not see its headers.
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkImageSeriesReader.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include "../input_error.h"
#include "file_access.h"
#include "volume_io.h"

namespace tc {

namespace {

// ITK's description on one line (its reasons, e.g. teem's for NRRD, follow on further lines).
std::string firstLine(const itk::ExceptionObject& e) {
  std::string d;
  for (const char c : std::string(e.GetDescription())) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space && (d.empty() || d.back() == ' ')) continue;
    d.push_back(space ? ' ' : c);
  }
  while (!d.empty() && d.back() == ' ') d.pop_back();
  if (d.size() > 400) d = d.substr(0, 400) + "...";
  return d.empty() ? "ITK could not read it" : d;
}

ElementType fromItk(itk::IOComponentEnum c, const std::string& path) {
  using C = itk::IOComponentEnum;
  switch (c) {
    case C::UCHAR: return ElementType::UInt8;
    case C::CHAR: return ElementType::Int8;
    case C::USHORT: return ElementType::UInt16;
    case C::SHORT: return ElementType::Int16;
    case C::UINT: return ElementType::UInt32;
    case C::INT: return ElementType::Int32;
    case C::ULONG:
    case C::ULONGLONG: return ElementType::UInt64;
    case C::LONG:
    case C::LONGLONG: return ElementType::Int64;
    case C::FLOAT: return ElementType::Float32;
    case C::DOUBLE: return ElementType::Float64;
    default: break;
  }
  throw InputError(path + ": element type: not a supported scalar type");
}

void setGeometry(Volume& v, const itk::ImageIOBase& io) {
  const unsigned nd = io.GetNumberOfDimensions();
  for (unsigned a = 0; a < 3; ++a) {
    v.dims[a] = a < nd ? static_cast<std::int64_t>(io.GetDimensions(a)) : 1;
    v.spacingMm[static_cast<int>(a)] = a < nd ? io.GetSpacing(a) : 1.0;
    v.originMm[static_cast<int>(a)] = a < nd ? io.GetOrigin(a) : 0.0;
  }
  v.direction = glm::dmat3(1.0);
  for (unsigned axis = 0; axis < std::min(nd, 3u); ++axis) {
    const auto d = io.GetDirection(axis);
    for (unsigned r = 0; r < std::min(nd, 3u); ++r) v.direction[static_cast<int>(axis)][static_cast<int>(r)] = d[r];
  }
}

// The voxels a header claims must fit in what is on disk: raw NIfTI holds them as they are;
// .nii.gz and NRRD (possibly gzip, possibly in a detached file beside an .nhdr) expand at most
// zlib's ratio. Checked before anything is allocated.
void checkAgainstDisk(const LoadLimits& limits, std::uint64_t bytes, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string ext = lowercaseExtension(path);
  std::uint64_t disk = regularFileSize(path);
  if (ext == ".nhdr") {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path(), ec))
      if (entry.is_regular_file(ec) && entry.path() != fs::path(path)) disk += entry.file_size(ec);
  }
  const bool raw = ext == ".nii";
  if (raw ? bytes > disk : bytes / limits.maxInflateRatio > disk)
    throw InputError(path + ": image size claims " + std::to_string(bytes) + " bytes of voxels, but the file holds " + std::to_string(disk) +
                     (raw ? " bytes" : " bytes (compressed data expand at most ~1032x)"));
}

Volume readSingleFile(const std::string& path, itk::ImageIOBase* io, const LoadLimits& limits) {
  io->SetFileName(path);
  if (!io->CanReadFile(path.c_str())) throw InputError(path + ": not a readable " + io->GetNameOfClass() + " file");
  io->ReadImageInformation();
  const unsigned nd = io->GetNumberOfDimensions();
  if (nd < 2 || nd > 4) throw InputError(path + ": " + std::to_string(nd) + " dimensions, expected 2 or 3");
  for (unsigned a = 3; a < nd; ++a)
    if (io->GetDimensions(a) != 1) throw InputError(path + ": a 4th dimension of " + std::to_string(io->GetDimensions(a)) + ", expected 1");
  if (io->GetNumberOfComponents() != 1)
    throw InputError(path + ": " + std::to_string(io->GetNumberOfComponents()) + " components per voxel, expected 1 (scalar images only)");
  const ElementType type = fromItk(io->GetComponentType(), path);
  Volume v;
  setGeometry(v, *io);
  const std::uint64_t count = checkedMul(checkedMul(static_cast<std::uint64_t>(v.dims[0]), static_cast<std::uint64_t>(v.dims[1]), path, "image size"),
                                         static_cast<std::uint64_t>(v.dims[2]), path, "image size");
  const std::uint64_t bytes = checkedMul(count, elementTypeBytes(type), path, "image size");
  checkAllocation(limits, std::max<std::uint64_t>(bytes, 2 * count), path, "image size");
  checkAgainstDisk(limits, bytes, path);
  itk::ImageIORegion region(nd);
  for (unsigned a = 0; a < nd; ++a) {
    region.SetIndex(a, 0);
    region.SetSize(a, io->GetDimensions(a));
  }
  io->SetIORegion(region);
  std::unique_ptr<void, FreeDeleter> buffer(allocateConversionBuffer(type, count));
  io->Read(buffer.get());
  try {
    adoptAndQuantize(v, buffer.release(), type, count);
  } catch (const InputError& e) {
    throw withContext(path, e);
  }
  return v;
}

template <typename T>
Volume readSeriesAs(const std::vector<std::string>& files, const std::string& dir, ElementType type, const LoadLimits& limits) {
  using Image = itk::Image<T, 3>;
  auto reader = itk::ImageSeriesReader<Image>::New();
  auto dicom = itk::GDCMImageIO::New();
  reader->SetImageIO(dicom);
  reader->SetFileNames(files);
  reader->UpdateOutputInformation();
  const auto size = reader->GetOutput()->GetLargestPossibleRegion().GetSize();
  const std::uint64_t count = checkedMul(checkedMul(size[0], size[1], dir, "series size"), size[2], dir, "series size");
  checkAllocation(limits, count * (sizeof(T) + 2), dir, "series size");
  std::uint64_t disk = 0;
  for (const std::string& f : files) disk += regularFileSize(f);
  if (count * sizeof(T) / limits.maxInflateRatio > disk)
    throw InputError(dir + ": series size claims " + std::to_string(count * sizeof(T)) + " bytes of voxels, but its files hold " +
                     std::to_string(disk) + " bytes");
  reader->Update();
  const Image* img = reader->GetOutput();
  Volume v;
  for (int a = 0; a < 3; ++a) {
    v.dims[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(size[static_cast<unsigned>(a)]);
    v.spacingMm[a] = img->GetSpacing()[static_cast<unsigned>(a)];
    v.originMm[a] = img->GetOrigin()[static_cast<unsigned>(a)];
    for (int r = 0; r < 3; ++r) v.direction[a][r] = img->GetDirection()[static_cast<unsigned>(r)][static_cast<unsigned>(a)];
  }
  void* buffer = allocateConversionBuffer(type, count);
  std::memcpy(buffer, img->GetBufferPointer(), count * sizeof(T));
  try {
    adoptAndQuantize(v, buffer, type, count);
  } catch (const InputError& e) {
    throw withContext(dir, e);
  }
  return v;
}

itk::GDCMSeriesFileNames::Pointer seriesNames(const std::string& dir) {
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(true);
  names->SetDirectory(dir);
  return names;
}

Volume readDicomSeriesFiles(const std::string& dir, const std::string& uid, const LoadLimits& limits) {
  auto names = seriesNames(dir);
  const auto& uids = names->GetSeriesUIDs();
  if (uids.empty()) throw InputError(dir + ": is a directory without a DICOM series");
  // The series with the most slices is the one a user means when pointing at a study folder.
  std::vector<std::string> files;
  for (const auto& u : uids) {
    auto f = names->GetFileNames(u);
    if (uid.empty() ? f.size() > files.size() : u == uid) files = f;
  }
  if (files.empty()) throw InputError(dir + ": no DICOM series " + uid);
  auto probe = itk::GDCMImageIO::New();
  probe->SetFileName(files.front());
  probe->ReadImageInformation();
  switch (probe->GetComponentType()) {
    case itk::IOComponentEnum::SHORT: return readSeriesAs<std::int16_t>(files, dir, ElementType::Int16, limits);
    case itk::IOComponentEnum::USHORT: return readSeriesAs<std::uint16_t>(files, dir, ElementType::UInt16, limits);
    case itk::IOComponentEnum::UCHAR: return readSeriesAs<std::uint8_t>(files, dir, ElementType::UInt8, limits);
    default: return readSeriesAs<float>(files, dir, ElementType::Float32, limits);
  }
}

template <typename T>
void writeAs(const std::string& path, const Volume& v, itk::ImageIOBase* io) {
  using Image = itk::Image<T, 3>;
  auto img = Image::New();
  typename Image::RegionType region;
  typename Image::SizeType size;
  for (unsigned a = 0; a < 3; ++a) size[a] = static_cast<itk::SizeValueType>(v.dims[a]);
  region.SetSize(size);
  img->SetRegions(region);
  typename Image::SpacingType sp;
  typename Image::PointType org;
  typename Image::DirectionType dir;
  for (unsigned a = 0; a < 3; ++a) {
    sp[a] = v.spacingMm[static_cast<int>(a)];
    org[a] = v.originMm[static_cast<int>(a)];
    for (unsigned r = 0; r < 3; ++r) dir[r][a] = v.direction[static_cast<int>(a)][static_cast<int>(r)];
  }
  img->SetSpacing(sp);
  img->SetOrigin(org);
  img->SetDirection(dir);
  img->Allocate();
  T* out = img->GetBufferPointer();
  const auto s = v.stored();
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = static_cast<T>(v.toValue(s[i]));
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetImageIO(io);
  writer->SetInput(img);
  // ITK writes in place; write beside the target, then rename, so a failure keeps the old file.
  const std::string ext = lowercaseExtension(path);
  const std::string tmp = path + ".tmp" + ext;
  writer->SetFileName(tmp);
  writer->UseCompressionOn();
  writer->Update();
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path + ": cannot replace: " + ec.message());
}

}  // namespace

Volume readVolumeWithItk(const std::string& path, const LoadLimits& limits) {
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return readDicomSeriesFiles(path, "", limits);
    regularFileSize(path);
    const std::string ext = lowercaseExtension(path);
    if (ext == ".nii" || ext == ".nii.gz") {
      auto io = itk::NiftiImageIO::New();
      return readSingleFile(path, io, limits);
    }
    if (ext == ".nrrd" || ext == ".nhdr") {
      auto io = itk::NrrdImageIO::New();
      return readSingleFile(path, io, limits);
    }
    if (ext == ".dcm") {
      auto io = itk::GDCMImageIO::New();
      return readSingleFile(path, io, limits);
    }
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path + ": " + firstLine(e));
  }
  throw InputError(path + ": unknown volume format (expected .mha, .mhd, .nii, .nii.gz, .nrrd, .nhdr, .vtk or a DICOM folder)");
}

std::vector<DicomSeries> listDicomSeries(const std::string& dir) {
  std::vector<DicomSeries> out;
  try {
    auto names = seriesNames(dir);
    for (const auto& uid : names->GetSeriesUIDs()) {
      const auto files = names->GetFileNames(uid);
      if (files.empty()) continue;
      auto io = itk::GDCMImageIO::New();
      io->SetFileName(files.front());
      io->ReadImageInformation();
      DicomSeries s;
      s.uid = uid;
      io->GetValueFromTag("0008|103e", s.description);
      io->GetValueFromTag("0008|0060", s.modality);
      s.columns = static_cast<int>(io->GetDimensions(0));
      s.rows = static_cast<int>(io->GetDimensions(1));
      s.slices = static_cast<int>(files.size());
      out.push_back(s);
    }
  } catch (const itk::ExceptionObject& e) {
    throw InputError(dir + ": " + firstLine(e));
  }
  return out;
}

Volume readDicomSeries(const std::string& dir, const std::string& uid, const LoadLimits& limits) {
  try {
    return readDicomSeriesFiles(dir, uid, limits);
  } catch (const itk::ExceptionObject& e) {
    throw InputError(dir + ": " + firstLine(e));
  }
}

void writeVolumeWithItk(const std::string& path, const Volume& v) {
  const std::string ext = lowercaseExtension(path);
  itk::ImageIOBase::Pointer io;
  if (ext == ".nii" || ext == ".nii.gz") io = itk::NiftiImageIO::New();
  else if (ext == ".nrrd" || ext == ".nhdr") io = itk::NrrdImageIO::New();
  else throw InputError(path + ": cannot write this format (expected .mha, .mhd, .nii, .nii.gz or .nrrd)");
  try {
    switch (exactElementType(v)) {
      case ElementType::UInt8: writeAs<std::uint8_t>(path, v, io); break;
      case ElementType::Int8: writeAs<std::int8_t>(path, v, io); break;
      case ElementType::UInt16: writeAs<std::uint16_t>(path, v, io); break;
      case ElementType::Int16: writeAs<std::int16_t>(path, v, io); break;
      case ElementType::Int32: writeAs<std::int32_t>(path, v, io); break;
      default: writeAs<float>(path, v, io); break;
    }
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path + ": " + firstLine(e));
  }
}

}  // namespace tc
