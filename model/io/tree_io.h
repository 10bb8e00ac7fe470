#pragma once
// Reading and writing vessel trees. Formats by extension:
//   .tre  TubeTK / ITK SpatialObject text (Tube objects, ID, ParentID, ParentPoint, transforms)
//   .vtp  VMTK centerlines, VTK XML PolyData (ascii, base64, appended, zlib; radius array
//         MaximumInscribedSphereRadius); overlapping per-outlet lines are merged into branches,
//         and branch-split files (CenterlineIds, TractIds, GroupIds, Blanking) are used as such
//   .swc  SWC (id type x y z radius parent), '# OFFSET x y z' honoured
//   .vtk  legacy VTK POLYDATA polylines with a radius point array
// Trees come out in the coordinates the file holds; see tubes_frame.h for placing them in a
// volume's world frame.
#include <string>

#include "../load_limits.h"
#include "../vessel_tree.h"
#include "volume_io.h"

namespace tc {

VesselTree readTree(const std::string& path, const LoadLimits& limits = {});
void writeTree(const std::string& path, const VesselTree& tree);  // .tre only

VesselTree readTre(const std::string& path, const LoadLimits& limits);
void writeTre(const std::string& path, const VesselTree& tree);
VesselTree readVtp(const std::string& path, const LoadLimits& limits);
VesselTree readSwc(const std::string& path, const LoadLimits& limits);

// One point array of a .vtp file with its points, as stored (e.g. VMTK's FrenetTangent or
// ParallelTransportNormals, for checking against VMTK's own geometry).
struct VtpPointArray {
  std::vector<glm::dvec3> points;
  std::size_t components = 1;
  std::vector<double> values;  // components per point
};
VtpPointArray readVtpPointArray(const std::string& path, const std::string& name, const LoadLimits& limits = {});

// Legacy VTK holds either kind of data.
struct LegacyVtkContent {
  bool isVolume = false;
  Volume volume;
  VesselTree tree;
};
LegacyVtkContent readLegacyVtk(const std::string& path, const LoadLimits& limits);

// Parses from memory; `name` is used in messages. For fuzzing and tests.
VesselTree parseTre(const std::string& bytes, const std::string& name);
VesselTree parseVtp(const std::string& bytes, const std::string& name, const LoadLimits& limits);
VesselTree parseSwc(const std::string& bytes, const std::string& name);
LegacyVtkContent parseLegacyVtk(const std::string& bytes, const std::string& name, const LoadLimits& limits);

}  // namespace tc
