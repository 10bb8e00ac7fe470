// `tubecast extract`: from an angiogram alone to a vessel tree (.tre), with the vesselness and
// the mask on request, and an evaluation against a known tree.
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <unistd.h>

#include "cli_enum.h"
#include "commands.h"
#include "model/extraction/extract.h"
#include "model/extraction/tree_evaluation.h"
#include "model/input_error.h"
#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "model/tubes_frame.h"

namespace tc {

namespace {

struct ExtractOptions {
  std::string volume, output, maskOut, vesselnessOut, volumeOut, evaluate, evaluateFrame = "lps", threshold = "auto", scaled = "on", focus;
  std::vector<std::string> seeds, bones;
  std::vector<double> scales{1.0, 2.0, 4.0};
  ExtractSettings settings;
};

void addExtractOptions(CLI::App& cmd, ExtractOptions& o) {
  cmd.add_option("volume", o.volume, "The angiogram (a volume file or DICOM folder)")->required();
  cmd.add_option("-o,--output", o.output, "The vessel tree to write (.tre)");
  cmd.add_option("--seed", o.seeds, "A seed point X,Y,Z in mm in the volume's LPS frame (repeat for more; none: the voxel of largest vesselness)");
  addEnumOption(cmd, "--method", o.settings.method,
                {{"region", ExtractMethod::Region}, {"vesselness", ExtractMethod::Vesselness}, {"mra-mask", ExtractMethod::MraMask}, {"level-set", ExtractMethod::LevelSet}},
                "Grow the region on the intensities or on the vesselness, take the cerebral MRA mask's arteries, or grow it and then move its surface by a level set (where region growing leaks)");
  cmd.add_option("--curvature", o.settings.levelSet.curvature, "level-set: the curvature term's weight against the propagation's")->capture_default_str()->check(CLI::Range(0.0, 100.0));
  cmd.add_option("--smoothing", o.settings.levelSet.smoothingMm, "level-set: its speed from the image smoothed by a Gaussian of this sigma in mm (0: none; default: half the smallest voxel spacing)")->check(CLI::Range(0.0, 100.0));
  cmd.add_option("--iterations", o.settings.levelSet.iterations, "level-set: at most this many iterations")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd.add_option("--bone", o.bones, "A point X,Y,Z (mm, LPS) on a bone to remove from the region and the rendering (repeat for more)");
  cmd.add_option("--focus", o.focus, "mra-mask: the proximity region's centre X,Y,Z (mm, LPS), e.g. the aneurysm");
  cmd.add_option("--focus-radius", o.settings.mra.focusRadiusMm, "mra-mask: the proximity region's radius in mm")->capture_default_str()->check(CLI::Range(0.0, 1e4));
  cmd.add_option("--volume-out", o.volumeOut, "Write the volume with the bone removed (and, for mra-mask, weighted by its mask), for rendering");
  cmd.add_option("--scales", o.scales, "Vesselness scales in mm")->delimiter(',')->capture_default_str();
  cmd.add_option("--alpha", o.settings.vesselness.alpha, "Vesselness: plate-like against line-like")->capture_default_str();
  cmd.add_option("--beta", o.settings.vesselness.beta, "Vesselness: blob-like against line-like")->capture_default_str();
  cmd.add_option("--gamma", o.settings.vesselness.gamma, "Vesselness: second-order structureness")->capture_default_str();
  cmd.add_option("--scaled", o.scaled, "Vesselness scaled by the largest eigenvalue (VMTK's ScaledVesselness)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd.add_option("--vesselness-engine", o.settings.vesselness.engine,
                 "Vesselness by ITK's whole pipeline (VMTK's output; some 80 bytes a voxel), a slice at a time (a float a voxel besides the volume), or auto: ITK's where the memory cap holds it, else a slice at a time")
      ->transform(CLI::CheckedTransformer(std::map<std::string, VesselnessSettings::Engine>{
          {"auto", VesselnessSettings::Engine::Auto}, {"itk", VesselnessSettings::Engine::Itk}, {"streamed", VesselnessSettings::Engine::Streamed}}))
      ->default_str("auto");
  cmd.add_option("--threshold", o.threshold, "The interval the region grows over: auto (from the seeds' neighbourhood) or LO,HI")->capture_default_str();
  cmd.add_flag_callback("--no-correction", [&o] { o.settings.correction = false; }, "Keep the skeleton's points and radii (no centerline correction)");
  cmd.add_flag_callback("--keep-junctions", [&o] { o.settings.junctions = false; }, "Keep the skeleton's branch points (not moved to where the straight parts of the branch's and its parent's axes cross, nor fitted to the image)");
  cmd.add_flag_callback("--no-junction-fit", [&o] { o.settings.junctionFit = false; }, "Leave the branch points where the axes cross (not fitted to the image about them)");
  cmd.add_option("--mask-out", o.maskOut, "Write the segmentation mask (e.g. .mha; mra-mask: its weights in 0..1), for render --mask");
  cmd.add_option("--vesselness-out", o.vesselnessOut, "Write the vesselness (e.g. .mha); without -o, only the vesselness");
  cmd.add_option("--evaluate", o.evaluate, "Compare the tree with this known tree (overlap, distances, radii, branch points)");
  cmd.add_option("--evaluate-frame", o.evaluateFrame, "Frame of the known tree's points: lps, ras, vtk or index")->capture_default_str();
}

glm::dvec3 parsePoint(const std::string& text, const char* option) {
  glm::dvec3 p;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.z) || c1 != ',' || c2 != ',' || !std::isfinite(p.x + p.y + p.z))
    throw InputError(std::string(option) + ": '" + text + "', expected X,Y,Z in mm");
  return p;
}

std::optional<std::pair<double, double>> parseThreshold(const std::string& text) {
  if (text == "auto") return std::nullopt;
  double lo = 0, hi = 0;
  char comma = 0;
  std::istringstream in(text);
  if (!(in >> lo >> comma >> hi) || comma != ',' || !(lo <= hi)) throw InputError("--threshold: '" + text + "', expected auto or LO,HI with LO <= HI");
  return std::make_pair(lo, hi);
}

// Progress on stderr, a line per stage (rewritten in place on a terminal).
ExtractionControl progressOnStderr() {
  ExtractionControl c;
  const bool tty = isatty(2);
  c.progress = [tty, last = std::string()](const char* stage, double f) mutable {
    if (!tty && stage == last) return;
    last = stage;
    std::fprintf(stderr, tty ? "\rextract: %s %3.0f %%   " : "extract: %s\n", stage, 100 * f);
    if (tty && f >= 1.0) std::fprintf(stderr, "\n");
  };
  return c;
}

void printEvaluation(const ExtractOptions& o, const Volume& volume, const VesselTree& tree) {
  const auto frame = parseTubesFrame(o.evaluateFrame);
  if (!frame) throw InputError("--evaluate-frame: '" + o.evaluateFrame + "', expected lps, ras, vtk or index");
  const VesselTree truth = placeTree(readTree(o.evaluate), *frame, volume);
  const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  const TreeEvaluation all = evaluateTree(tree, truth, 0.0, 0.25 * voxel), thick = evaluateTree(tree, truth, voxel, 0.25 * voxel);
  std::printf("against %s, vessels of radius >= 1 voxel (%.3f mm): %s\n", o.evaluate.c_str(), voxel, thick.toString().c_str());
  std::printf("against %s, all vessels: %s\n", o.evaluate.c_str(), all.toString().c_str());
}

// The mask (the MRA weights for mra-mask), the vesselness and the cleaned volume, as asked.
void writeOutputs(const ExtractOptions& o, const Volume& volume, const ExtractResult& r, const ExtractionControl& control) {
  const bool mra = o.settings.method == ExtractMethod::MraMask;
  WeightMask weights;
  if (mra && (!o.maskOut.empty() || !o.volumeOut.empty())) weights = mraWeights(volume, r.mask, o.settings.mra, r.bone.empty() ? nullptr : &r.bone);
  if (!o.maskOut.empty()) writeVolume(o.maskOut, mra ? weightVolume(volume, weights) : volumeOnGrid(volume, std::span<const std::uint8_t>(r.mask)));
  if (!o.vesselnessOut.empty()) {
    if (r.vesselness) writeVolume(o.vesselnessOut, *r.vesselness);
    else writeVolume(o.vesselnessOut, vesselnessOfFile(o.volume, volume, o.settings.vesselness, control));
  }
  if (!o.volumeOut.empty()) writeVolume(o.volumeOut, cleanedVolume(volume, r.bone, mra ? &weights : nullptr));
}

int runExtract(ExtractOptions o) {
  if (o.output.empty() && o.vesselnessOut.empty()) throw InputError("extract: give -o TREE.tre, --vesselness-out V.mha, or both");
  const auto t0 = std::chrono::steady_clock::now();
  const Volume volume = readVolume(o.volume);
  for (const std::string& s : o.seeds) o.settings.seedsMm.push_back(parsePoint(s, "--seed"));
  for (const std::string& s : o.bones) o.settings.boneSeedsMm.push_back(parsePoint(s, "--bone"));
  if (!o.focus.empty()) o.settings.mra.focusMm = parsePoint(o.focus, "--focus");
  o.settings.threshold = parseThreshold(o.threshold);
  o.settings.vesselness.scalesMm = o.scales;
  o.settings.vesselness.scaled = o.scaled == "on";
  for (double s : o.scales)
    if (!(s > 0)) throw InputError("--scales: " + std::to_string(s) + ", expected scales > 0 mm");
  o.settings.sourcePath = o.volume;
  const ExtractionControl control = progressOnStderr();
  if (o.output.empty()) {
    writeVolume(o.vesselnessOut, vesselnessOfFile(o.volume, volume, o.settings.vesselness, control));
    std::printf("wrote %s\n", o.vesselnessOut.c_str());
    return 0;
  }
  const ExtractResult r = extractTree(volume, o.settings, control);
  writeTree(o.output, r.tree);
  writeOutputs(o, volume, r, control);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wrote %s (%zu vessels, %zu points; interval %.6g .. %.6g; %.1f s)\n", o.output.c_str(), r.tree.vesselCount(), r.tree.pointCount(),
              r.threshold.first, r.threshold.second, s);
  if (o.settings.correction)
    std::printf("centerline correction: moved %zu points (mean %.3f mm, max %.3f mm over all points), %zu kept\n", r.correction.corrected,
                r.correction.meanMoveMm, r.correction.maxMoveMm, r.correction.kept);
  if (o.settings.junctions)
    std::printf("branch points: %zu moved to where the axes cross (mean %.3f mm), %zu kept\n", r.junctions.moved, r.junctions.meanMoveMm, r.junctions.kept);
  if (o.settings.junctions && o.settings.junctionFit)
    std::printf("branch points fitted to the image: %zu moved (mean %.3f mm), %zu kept\n", r.junctionFit.moved, r.junctionFit.meanMoveMm, r.junctionFit.kept);
  if (!o.evaluate.empty()) printEvaluation(o, volume, r.tree);
  return 0;
}

}  // namespace

Command addExtractCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("extract", "A vessel tree from an angiogram alone: region growing from seeds, 3D thinning, radii");
  auto o = std::make_shared<ExtractOptions>();
  addExtractOptions(*cmd, *o);
  return [o] { return runExtract(*o); };
}

}  // namespace tc
