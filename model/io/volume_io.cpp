#include "volume_io.h"

#include <filesystem>

#include "../input_error.h"
#include "file_access.h"
#include "tree_io.h"

namespace tc {

Volume readVolume(const std::string& path, const LoadLimits& limits, const ProgressFn& progress) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return readVolumeWithItk(path, limits);
  const std::string ext = lowercaseExtension(path);
  if (ext == ".tre" || ext == ".vtp" || ext == ".swc") throw InputError(path + ": a vessel tree, not a volume (pass it with --tubes)");
  if (ext == ".mha" || ext == ".mhd") return readMetaImage(path, limits, progress);
  if (ext == ".vtk") {
    LegacyVtkContent c = readLegacyVtk(path, limits);
    if (!c.isVolume) throw InputError(path + ": DATASET POLYDATA is a tree, not a volume (pass it with --tubes)");
    return std::move(c.volume);
  }
  return readVolumeWithItk(path, limits);
}

void writeVolume(const std::string& path, const Volume& volume, bool compress) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".mha" || ext == ".mhd") return writeMetaImage(path, volume, compress);
  writeVolumeWithItk(path, volume);
}

}  // namespace tc
