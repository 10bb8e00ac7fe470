#include "bench_scenes.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "model/input_error.h"
#include "model/io/tree_io.h"
#include "scene_setup.h"

namespace tc {

BenchScene makeBenchScene(const std::string& name, const std::string& dataDir) {
  const auto t0 = std::chrono::steady_clock::now();
  BenchScene b;
  b.name = name;
  if (name == "aorta") {
    SceneRequest r;
    r.volumePath = dataDir + "/vmtk-aorta-cta/aorta.mha";
    r.treePath = dataDir + "/vmtk-aorta-cta/aorta-centerline-branches.vtp";
    r.frame = TubesFrame::Ras;  // VMTK wrote the centerlines in RAS (see README)
    b.scene = loadScene(r).scene;
  } else if (name == "brava") {
    b.scene = makeAngiogramAround(readTree(dataDir + "/brava-cerebral-arteries-swc/BG0003_ColorCoded.CNG.swc"), 0.5);
  } else if (name == "neuron") {
    // A large tree: the MouseLight axon G-001 (22,935 points, 1,194 branches). Its positions are
    // in micrometres: read as hundredths of a millimetre, the tree is magnified to the size of a
    // head (about 100 x 66 x 80 mm); its placeholder radii (0.5 and 1) are read as millimetres.
    const VesselTree axon = readTree(dataDir + "/mouselight-neurons-swc/2014-06-24_G-001_consensus.ccf.swc");
    b.scene = makeAngiogramAround(axon.transformed([](const glm::dvec3& p) { return 0.01 * p; }), 0.5);
  } else if (name == "brain") {
    PhantomOptions o;
    o.size = 512;
    b.scene = makePhantom(o);
  } else if (name == "phantom") {
    b.scene = makePhantom();
  } else {
    throw InputError("--scenes: unknown scene '" + name + "' (expected aorta, brava, neuron, brain or phantom)");
  }
  std::fprintf(stderr, "bench: scene %s: %lld x %lld x %lld voxels, %zu vessels, %zu points (ready in %.1f s)\n", name.c_str(),
               static_cast<long long>(b.scene.volume.dims[0]), static_cast<long long>(b.scene.volume.dims[1]),
               static_cast<long long>(b.scene.volume.dims[2]), b.scene.tree.vesselCount(), b.scene.tree.pointCount(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return b;
}

BenchScene loadBenchScene(const std::string& volume, const std::string& tubes, const std::string& frame) {
  if (tubes.empty()) throw InputError("bench: a volume needs --tubes TREE");
  BenchScene b;
  b.name = std::filesystem::path(volume).stem().string();
  b.scene = loadSceneForCommand(volume, tubes, frame).scene;
  return b;
}

}  // namespace tc
