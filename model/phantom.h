#pragma once
// The built-in phantom, the default scene: a deterministic arterial tree (one root rising from
// below and branching by space colonisation, radii by Murray's law down to about 0.4 mm, 0.64 at
// 512; no vessel entering another, crossing in projection; model/cerebral_tree.h)
// rasterized into an MRA-like volume, with a bright clot beside some vessels and an
// aneurysm bulge on one vessel that the tree does not include (so it shows only with wider
// fuzzy margins, as in the paper's figure 4).
#include <cstdint>

#include "scene.h"
#include "tree_rasterizer.h"
#include "vessel_tree.h"
#include "volume.h"

namespace tc {

struct PhantomOptions {
  int size = 128;            // voxels along x; the volume is size x size x size/2
  double spacingMm = 0.4;    // isotropic
  std::uint64_t seed = 20011;
  // Harder variants, for how extraction degrades (the tree stays the truth):
  double noiseScale = 1.0;      // x the default noise (sigma 35 against a contrast of 1200)
  double biasAmplitude = 0.12;  // the smooth intensity inhomogeneity, +- this share
  bool touching = false;        // a vessel alongside the first root, touching its wall (in the tree)
  bool bone = false;            // a bone-like blob (bright shell, marrow like blood) touching a root
  bool head = false;            // skin and specks about the vessels (the MRA mask's context)
};

// The tree's detail grows with the size: 128 gives about 100 vessels, 512 (brain scale:
// 512x512x256) >= 200 vessels and >= 20k points.
Scene makePhantom(const PhantomOptions& options = {});

// Where the bone of `bone` lies: beside the first root, touching its wall (as a vertebra beside
// the aorta).
Sphere phantomBone(const VesselTree& tree, const PhantomOptions& options);

// The tree alone (fast; used by tests that need no volume).
VesselTree makePhantomTree(const PhantomOptions& options, AngiogramStyle* pathology = nullptr);

// A synthetic angiogram of a real tree that has no image (e.g. the BraVa cerebral arteries):
// the volume box around it (kAngiogramPadMm beyond its radii) at `spacingMm`, with a clot placed
// beside one of its larger vessels.
inline constexpr double kAngiogramPadMm = 6.0;
Scene makeAngiogramAround(VesselTree tree, double spacingMm, std::uint64_t seed = 20011, bool head = false);

}  // namespace tc
