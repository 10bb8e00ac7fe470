#pragma once
// Reading velocity fields: a 3-component image per phase (MetaImage ElementNumberOfChannels 3,
// NIfTI, NRRD; or one 4D image holding every phase), three component images per phase
// (vx, vy, vz; or one 4D image each), or legacy VTK STRUCTURED_POINTS with VECTORS. Components
// lie along the image's axes (rotated into the world by its direction) in the unit given.
#include <limits>
#include <string>
#include <vector>

#include "model/flow/velocity_field.h"
#include "model/io/volume_io.h"
#include "model/load_limits.h"

namespace tc {

enum class VelocityUnit { MetresPerSecond, CentimetresPerSecond, MillimetresPerSecond };
double mmPerSecondIn(VelocityUnit unit);

struct VelocitySources {
  std::vector<std::string> fields;      // 3-component files, one per phase in order (or one 4D file)
  std::vector<std::string> vx, vy, vz;  // or component files, one per phase each (or one 4D file each)
  VelocityUnit unit = VelocityUnit::MetresPerSecond;
  // The interval between phases; NaN: a 4D image's 4th spacing (ms), else required for several phases.
  double phaseMs = std::numeric_limits<double>::quiet_NaN();
};

// Throws InputError with one line naming the file: unreadable, the wrong number of components,
// phases or components on different grids, a missing phase (numbered files with a gap), several
// phases with no interval. NaN and Inf components are counted and set to zero.
VelocityField readVelocityField(const VelocitySources& sources, const LoadLimits& limits = {}, const ProgressFn& progress = {});

// Phase files named with a number (…_00.mha, …_01.mha): a gap in the numbers is a missing phase.
void checkPhaseNumbering(const std::vector<std::string>& files);

}  // namespace tc
