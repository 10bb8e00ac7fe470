#include "tree_io.h"

#include "../input_error.h"
#include "file_access.h"

namespace tc {

VesselTree readTree(const std::string& path, const LoadLimits& limits) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".tre") return readTre(path, limits);
  if (ext == ".vtp") return readVtp(path, limits);
  if (ext == ".swc") return readSwc(path, limits);
  if (ext == ".vtk") {
    LegacyVtkContent c = readLegacyVtk(path, limits);
    if (c.isVolume) throw InputError(path + ": DATASET STRUCTURED_POINTS is a volume, not a tree");
    return std::move(c.tree);
  }
  regularFileSize(path);
  throw InputError(path + ": unknown tree format (expected .tre, .vtp, .swc or .vtk)");
}

void writeTree(const std::string& path, const VesselTree& tree) {
  if (lowercaseExtension(path) != ".tre") throw InputError(path + ": trees are written as .tre");
  writeTre(path, tree);
}

}  // namespace tc
