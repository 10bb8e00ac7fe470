#pragma once
// How samples along a ray become a pixel (sections 5.1 and 5.1.1 of the vessel-visualization
// paper, and the loopback paper's front-face culling). One set of settings serves the selective
// path (through the vessels' solids) and the block path (the whole box).
#include <cmath>
#include <memory>
#include <string>

#include "model/transfer_function.h"
#include "model/volume.h"

namespace tc {

enum class Compositing {
  Mip,   // the global maximum
  Cvp,   // closest vessel projection: the first local maximum above a threshold
  Dvr,   // emission-absorption, front to back, post-classified (or pre-integrated) samples
  Mida,  // maximum intensity difference accumulation, gamma blends DVR (-1), MIDA (0), MIP (1)
  Peel,  // opacity peeling: DVR after skipping the first k layers
};

const char* compositingName(Compositing c);
bool parseCompositing(const std::string& name, Compositing& out);  // false if unknown
// Modes that composite colour (the frame gets an rgba plane).
inline bool compositesColour(Compositing c) { return c == Compositing::Dvr || c == Compositing::Mida || c == Compositing::Peel; }

// Loopback-based front-face culling: per ray, b1 (a structure was hit, at P1) and b2 (render
// from now on). On leaving the structure at P2 the ray jumps back to P3 = max(P1, P2 - distance)
// and renders from there, so only the structure's back wall (and what lies behind) contributes.
// A structure traversed for less than minThicknessMm is culled (b1 reset). The structure is the
// vessels' solid in the selective path; in the block path a binary mask: a mask volume (value
// >= 0.5, nearest voxel) if given, else samples at or above an intensity threshold.
struct LoopbackSettings {
  bool enabled = false;
  double distanceMm = std::nan("");      // NaN: one voxel diagonal of the volume
  double minThicknessMm = 0.0;
  double thresholdValue = std::nan("");  // block path, volume units; NaN: the volume's median
  std::shared_ptr<const Volume> mask;    // block path; overrides the threshold
};

struct ModeSettings {
  Compositing compositing = Compositing::Mip;
  // CVP threshold in volume units; NaN: cvpFraction of the way from the volume's minimum to its
  // maximum (the paper's rule of thumb: a percentage of the dataset's maximum).
  double cvpThreshold = std::nan("");
  double cvpFraction = 0.4;
  // Classification of DVR, MIDA and peeling. Opacities are those of a slab one reference
  // length thick (the smallest voxel spacing) and are corrected for the step.
  std::shared_ptr<const TransferFunction> transferFunction;
  bool preIntegrated = false;   // 1D functions only: segment integrals between front and back values
  bool shading = false;         // gradient (central differences) headlight shading
  double earlyTermination = 0.99;  // stop a ray once its opacity reaches this
  double midaGamma = 0.0;       // -1 DVR, 0 MIDA, 1 MIP
  int peelLayers = 1;           // layers skipped; 0 is DVR
  // A layer starts where a sample's classified opacity rises to peelRise and ends where it falls
  // back to peelFall (opacities before step correction).
  double peelRise = 0.1, peelFall = 0.05;
  LoopbackSettings loopback;
};

// What a mode's settings come to for one volume (stored units, mm): derived once per frame, in
// one place, by deriveModeConstants.
struct ModeConstants {
  float cvpThresholdStored = 0;
  float loopbackThresholdStored = 0;  // block path without a mask volume
  double loopbackDistanceMm = 1;
};

// The CVP threshold, the loopback threshold (the volume's median unless given) and distance (a
// voxel diagonal unless given). `volumeMedian` (value units) saves a pass over the voxels when
// the caller has it; NaN: computed here when loopback needs it.
ModeConstants deriveModeConstants(const Volume& volume, const ModeSettings& mode, double volumeMedian = std::nan(""));

}  // namespace tc
