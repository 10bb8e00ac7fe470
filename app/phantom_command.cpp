// `tubecast phantom`: writes the built-in phantom, or a synthetic angiogram around a real tree.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "model/input_error.h"
#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "model/load_limits.h"
#include "model/phantom.h"
#include "model/stenosis_phantom.h"
#include "model/tree_rasterizer.h"
#include "model/coronary_phantom.h"
#include "model/flow/flow_phantom.h"

namespace tc {

namespace {

// The real inlet waveform in the data beside the repository unless --waveform names another folder.
constexpr const char* kDefaultWaveform = TUBECAST_SHARED_DATA "/flow4d-inlet-profiles";

int writeFlowPhantomTo(const std::string& dir, std::string waveform, double voxelMm) {
  if (waveform.empty()) waveform = kDefaultWaveform;
  if (!std::filesystem::is_directory(waveform))
    throw InputError("--flow: the inlet waveform folder " + waveform +
                     " is missing: give --waveform DIR (../shared/data/flow4d-inlet-profiles)");
  const auto t0 = std::chrono::steady_clock::now();
  FlowPhantomOptions po;
  po.inletMeanMS = readInletWaveform(waveform);
  po.voxelMm = voxelMm;
  const FlowPhantom ph = makeFlowPhantom(po);
  writeFlowPhantom(dir, ph);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wrote the flow phantom to %s: %s, %zu phases %.0f ms apart, peak %.2f m/s, divergence %.2g (mean |div v| h / |v|, phase 5); %.0f ms\n",
              dir.c_str(), ph.field.grid.describe().c_str(), ph.field.phases.size(), ph.field.phaseMs, ph.field.maxSpeedMmS() / 1000,
              relativeDivergence(ph.field, std::min<std::size_t>(5, ph.field.phases.size() - 1), ph.lumen), ms);
  std::printf("files: velocity_NN.mha (3 channels, m/s), velocity.nii.gz (4D), vx/vy/vz.nrrd (4D), magnitude_NN.mha, mask.mha, velocity.vtk (phase 0)\n");
  return 0;
}

// A tree in micrometres read as millimetres (a neuron's SWC) would ask for terabytes: say so, with
// the sizes, before allocating anything.
void checkAngiogramFits(const std::string& file, const VesselTree& tree, double spacingMm) {
  const Volume grid = volumeAround(tree, spacingMm, kAngiogramPadMm);
  const double bytes = 2.0 * static_cast<double>(grid.dims[0]) * static_cast<double>(grid.dims[1]) * static_cast<double>(grid.dims[2]);
  const double limit = static_cast<double>(LoadLimits::defaultMaxBytes());
  if (bytes <= limit) return;
  const glm::dvec3 size = tree.bounds(true).size();
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: the tree spans %.0f x %.0f x %.0f mm, so its angiogram at --spacing %g mm would be %lld x %lld x %lld voxels "
                "(%.1f GB), more than the memory limit (%.1f GB): give a coarser --spacing, or a tree in millimetres",
                file.c_str(), size.x, size.y, size.z, spacingMm, static_cast<long long>(grid.dims[0]), static_cast<long long>(grid.dims[1]),
                static_cast<long long>(grid.dims[2]), bytes / 1e9, limit / 1e9);
  throw InputError(line);
}

}  // namespace

Command addPhantomCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("phantom", "Write the built-in phantom (.mha + .tre), or an angiogram around a real tree");
  struct Options {
    std::string outDir;
    int size = 128;
    std::string fromTree;
    double spacingMm = 0.5;
    std::uint64_t seed = 20011;
    PhantomOptions harder;
    bool stenosis = false, coronary = false, flow = false;
    std::string waveform;
    double flowVoxelMm = 0.75;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("-o,--output", o->outDir, "Output folder")->required();
  cmd->add_option("--size", o->size, "Voxels along x (volume size x size x size/2); 512 is brain scale")->capture_default_str()->check(CLI::Range(8, 2048));
  cmd->add_option("--from-tree", o->fromTree, "Rasterize this tree (.tre .vtp .swc .vtk) instead of the phantom's");
  cmd->add_option("--spacing", o->spacingMm, "Voxel spacing in mm for --from-tree")->capture_default_str()->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--seed", o->seed, "Noise and tree seed")->capture_default_str();
  cmd->add_option("--noise", o->harder.noiseScale, "Noise, times the default (sigma 35 against a contrast of 1200)")->capture_default_str()->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--bias", o->harder.biasAmplitude, "Smooth intensity inhomogeneity, +- this share")->capture_default_str()->check(CLI::Range(0.0, 0.9));
  cmd->add_flag("--touching", o->harder.touching, "Add a vessel touching the first root's wall (it is in the tree)");
  cmd->add_flag("--bone", o->harder.bone, "Add a bone-like blob touching the first root (bright shell, marrow like blood)");
  cmd->add_flag("--head", o->harder.head, "Add skin patches and noise specks about the vessels (for --method mra-mask)");
  cmd->add_flag("--stenosis", o->stenosis, "A straight vessel (radius 3 mm) with stenoses of 30, 50 and 70 % at 20, 40 and 60 mm, for measuring");
  cmd->add_flag("--coronary", o->coronary, "With --from-tree (a coronary tree): a CTA in HU with wall, fat, a 50 % soft and a 70 % calcified stenosis and a calcified spot");
  cmd->add_flag("--flow", o->flow, "A 4D flow phantom instead: a curved tube with a saccular aneurysm (a vortex) and a branch, pulsatile over 19 phases");
  cmd->add_option("--waveform", o->waveform, "--flow: the folder of the inlet profiles meanProf_NN.vtp (default: ../shared/data/flow4d-inlet-profiles)");
  cmd->add_option("--flow-voxel", o->flowVoxelMm, "--flow: voxel size in mm")->capture_default_str()->check(CLI::Range(0.2, 4.0));
  return [o] {
    namespace fs = std::filesystem;
    if (o->flow) return writeFlowPhantomTo(o->outDir, o->waveform, o->flowVoxelMm);
    std::error_code ec;
    fs::create_directories(o->outDir, ec);
    if (ec) throw InputError(o->outDir + ": cannot create folder: " + ec.message());
    const auto t0 = std::chrono::steady_clock::now();
    Scene scene;
    std::string stem = "phantom";
    if (o->stenosis) {
      StenosisPhantomOptions so;
      so.noiseScale = o->harder.noiseScale;
      scene = makeStenosisPhantom(so);
      stem = "stenosis";
    } else if (o->coronary) {
      if (o->fromTree.empty()) throw InputError("--coronary needs --from-tree TREE (e.g. ../shared/data/coronary-centrelines-vtk/721A_Centreline.vtk)");
      CoronaryPhantom ph = makeCoronaryPhantom(readTree(o->fromTree), o->spacingMm == 0.5 ? 0.4 : o->spacingMm);
      for (const PlaqueSite& p : ph.plaques)
        std::printf("plaque: vessel %d at %.2f mm (%.2f, %.2f, %.2f): %s, stenosis %.0f %%\n", ph.scene.tree.vessels()[static_cast<std::size_t>(p.vesselIndex)].id, p.arcMm,
                    p.centreMm.x, p.centreMm.y, p.centreMm.z, p.kind == PlaqueKind::Soft ? "soft" : "calcified", 100 * p.degree);
      scene = std::move(ph.scene);
      stem = "coronary";
    } else if (o->fromTree.empty()) {
      PhantomOptions po = o->harder;
      po.size = o->size;
      po.seed = o->seed;
      scene = makePhantom(po);
    } else {
      VesselTree tree = readTree(o->fromTree);
      checkAngiogramFits(o->fromTree, tree, o->spacingMm);
      scene = makeAngiogramAround(std::move(tree), o->spacingMm, o->seed, o->harder.head);
      stem = fs::path(o->fromTree).stem().string() + "-angiogram";
    }
    const auto t1 = std::chrono::steady_clock::now();
    const std::string volumePath = (fs::path(o->outDir) / (stem + ".mha")).string();
    const std::string treePath = (fs::path(o->outDir) / (stem + ".tre")).string();
    writeVolume(volumePath, scene.volume);
    writeTree(treePath, scene.tree);
    const auto t2 = std::chrono::steady_clock::now();
    const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    std::printf("wrote %s (%lld x %lld x %lld voxels) and %s (%zu vessels, %zu points); generated in %.0f ms, written in %.0f ms\n",
                volumePath.c_str(), static_cast<long long>(scene.volume.dims[0]), static_cast<long long>(scene.volume.dims[1]),
                static_cast<long long>(scene.volume.dims[2]), treePath.c_str(), scene.tree.vesselCount(), scene.tree.pointCount(), ms(t0, t1),
                ms(t1, t2));
    return 0;
  };
}

}  // namespace tc
