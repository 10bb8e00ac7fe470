#pragma once
// The temporal maximum intensity projection (TMIP): per voxel the largest value over the
// phases, high wherever blood flowed fast at least once in the cycle; the anatomy the flow is
// shown in (section 2.1 of the loopback paper).
#include <string>
#include <vector>

#include "model/flow/velocity_field.h"
#include "model/load_limits.h"
#include "model/volume.h"

namespace tc {

// Of the speed |v| (mm/s) of every phase.
Volume speedTmip(const VelocityField& field);

// Of magnitude images: each file 3D (one phase) or 4D (several), all on one grid (and on the
// field's, when one is given). Throws InputError naming the file that differs.
Volume magnitudeTmip(const std::vector<std::string>& files, const FieldGrid* mustMatch, const LoadLimits& limits = {});

// Of phases held in memory (one float per voxel each), as a phantom's magnitude images.
Volume temporalMaximum(const FieldGrid& grid, const std::vector<std::vector<float>>& phases);

// A Volume on `grid` holding `values` (float, one per voxel).
Volume volumeOnFieldGrid(const FieldGrid& grid, const std::vector<float>& values);

}  // namespace tc
