#pragma once
// The flow phantom: 4D PC-MRI of a curved tube (an arc of a torus) with a saccular aneurysm on
// its outer wall and a branch, over a cardiac cycle. The field is divergence-free by
// construction, each part analytically so: Poiseuille flow along the arc (azimuthal about the
// bend's axis), a vortex in the sac (a rotation whose rate falls to zero at its wall), and the
// branch's axial flow drawn in from the tube (the curl of an azimuthal potential, ramped in
// along its axis). The tube's flow follows a real inlet waveform (the mean speed over the inlet
// plane, phase by phase); the vortex follows it late and never stops.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/flow/velocity_field.h"

namespace tc {

struct FlowPhantomGeometry {
  double bendRadiusMm = 20, tubeRadiusMm = 4;
  double arcFromDeg = -60, arcToDeg = 60;      // about +z, the bend's centre at the origin
  glm::dvec3 sacCentreMm{26.5, 0, 0};
  double sacRadiusMm = 5;
  double branchAngleDeg = -25;                 // where the branch leaves, along +z
  double branchRadiusMm = 2, branchLengthMm = 14;

  // Signed distance to each part's wall (negative inside), mm.
  double tubeDistance(const glm::dvec3& p) const;
  double sacDistance(const glm::dvec3& p) const;
  double branchDistance(const glm::dvec3& p) const;
  double lumenDistance(const glm::dvec3& p) const;
  glm::dvec3 branchStart() const;
};

struct FlowPhantomOptions {
  double voxelMm = 0.75;
  double phaseMs = 50;                  // 19 phases: a 950 ms cycle, 63 beats a minute
  std::vector<double> inletMeanMS;      // the waveform: mean inlet speed per phase, m/s
  double vortexRadS = 40;               // the vortex's peak rotation rate
  double magnitudeNoise = 10;           // standard deviation of the magnitude images
  std::uint64_t seed = 7;
};

struct FlowPhantom {
  FlowPhantomGeometry geometry;
  VelocityField field;                          // mm/s
  std::vector<std::vector<float>> magnitude;    // per phase
  std::vector<std::uint8_t> lumen;              // 1 inside (partial volume >= half)
};

// The analytic field at p (mm/s) with the tube's centreline speed and the vortex's rate given.
glm::dvec3 flowPhantomVelocity(const FlowPhantomGeometry& g, const glm::dvec3& p, double tubePeakMmS, double vortexRadS);

FlowPhantom makeFlowPhantom(const FlowPhantomOptions& options);

// The mean speed over each meanProf_NN.vtp inlet plane of `dir` (m/s), phase by phase.
std::vector<double> readInletWaveform(const std::string& dir);

// Writes the phantom as every input form the readers take: velocity_NN.mha (3 channels per
// phase, m/s), velocity.nii.gz (4D, 3 channels), vx/vy/vz.nrrd (4D each), magnitude_NN.mha,
// mask.mha (the lumen) and velocity.vtk (legacy VTK, phase 0, in mm/s).
void writeFlowPhantom(const std::string& dir, const FlowPhantom& phantom);

// The central-difference divergence over the lumen's interior voxels (two voxels from its wall),
// as the mean of |div v| h / |v|: 0 for a divergence-free field sampled finely.
double relativeDivergence(const VelocityField& field, std::size_t phase, const std::vector<std::uint8_t>& lumen);

}  // namespace tc
