// The Extract panel: clicks on the block view gather vessel seeds (Alt+click: bone), the tree is
// extracted on a worker thread with a progress bar and a cancel, then replaces the scene's tree
// (and, where bone was removed, its volume); Save tree writes it.
#include "viewer_window.h"
#include "panel_text.h"

#include <cstdio>
#include <filesystem>

#include <imgui.h>

#include "model/io/tree_io.h"

namespace tc {

namespace {

std::string mmText(const glm::dvec3& p) {
  char s[96];
  std::snprintf(s, sizeof s, "%.2f,%.2f,%.2f", p.x, p.y, p.z);
  return s;
}

}  // namespace

// A fresh panel for a new scene: a volume without a tree seeds on click.
void Viewer::resetExtraction() {
  extract_.clickSeeds = scene_->tree.empty();
  extract_.settings.seedsMm.clear();
  extract_.settings.boneSeedsMm.clear();
  if (extract_.savePath[0] == 0) std::snprintf(extract_.savePath, sizeof extract_.savePath, "%s/extracted.tre", options_.screenshotDir.c_str());
}

void Viewer::seedAt(const Frame& frame, int x, int y, bool bone) {
  const std::optional<glm::dvec3> p = pointOfMaximum(frame, st_.camera, x, y);
  if (!p) return;
  (bone ? extract_.settings.boneSeedsMm : extract_.settings.seedsMm).push_back(*p);
  log(std::string(bone ? "bone at " : "seed at ") + mmText(*p));
}

void Viewer::startOrCancelExtraction() {
  if (extract_.job.busy()) {
    extract_.job.cancel();
    return;
  }
  if (extract_.settings.method != ExtractMethod::MraMask && extract_.settings.seedsMm.empty()) {
    error_ = "Extract: click on a vessel in the block view first (Alt+ or Ctrl+click on a bone removes it)";
    return;
  }
  extract_.job.start(scene_, extract_.settings);
  log("extracting (seeds " + std::to_string(extract_.settings.seedsMm.size()) + ", bones " + std::to_string(extract_.settings.boneSeedsMm.size()) + ")");
}

void Viewer::pollExtraction() {
  std::optional<ExtractionJob::Outcome> o = extract_.job.take();
  if (!o) return;
  if (o->cancelled) return log("extraction cancelled");
  if (!o->error.empty()) {
    error_ = "Extract: " + o->error;
    return log("extract failed: " + o->error);
  }
  if (o->source != scene_) return log("extraction discarded: another scene was opened");
  const Camera keep = st_.camera;
  scene_ = std::make_shared<Scene>(sceneFromExtraction(*o->source, *o->result));
  st_.reset(*scene_, renderWidth(), renderHeight(), &keep);
  applyOpeningMargin();
  pick_ = {};
  views_.state.clear();
  tf_.localValid = false;
  extract_.clickSeeds = false;
  dirty_ = true;
  char line[160];
  std::snprintf(line, sizeof line, "extracted %zu vessels, %zu points in %.1f s", scene_->tree.vesselCount(), scene_->tree.pointCount(), o->seconds);
  extract_.lastResult = line;
  log(line);
}

void Viewer::saveTree() {
  if (scene_->tree.empty()) {
    error_ = "Save tree: there is no tree to save";
    return;
  }
  try {
    const std::filesystem::path p(extract_.savePath);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    writeTree(extract_.savePath, scene_->tree);
    // The scene's tree is now this file: a session saved from here names it.
    sceneTubes_ = std::filesystem::absolute(p).string();
    sceneFrame_ = "lps";
    log(std::string("saved tree ") + extract_.savePath);
  } catch (const std::exception& e) {
    error_ = std::string("Save tree: ") + e.what();
    log("save failed: " + std::string(e.what()));
  }
}

void Viewer::extractSection() {
  tipped(ImGui::Checkbox("clicks seed (block view)", &extract_.clickSeeds), "A click on the block view marks a vessel to extract (Alt+ or Ctrl+click: a bone to remove) instead of picking");
  hintText("click: a vessel; Alt+ or Ctrl+click: a bone to remove; right-click: menu");
  int method = static_cast<int>(extract_.settings.method);
  if (tipped(ImGui::Combo("method", &method, "region growing\0vesselness\0cerebral MRA mask\0region growing + level set\0"), "Region growing from the clicks; the vesselness filter (tube-like structures); the cerebral MRA mask (no click needed); region growing smoothed by a level set where it leaks into noise")) extract_.settings.method = static_cast<ExtractMethod>(method);
  if (extract_.settings.method == ExtractMethod::Vesselness) {
    bool streamed = extract_.settings.vesselness.engine == VesselnessSettings::Engine::Streamed;
    if (tipped(ImGui::Checkbox("vesselness a slice at a time", &streamed),
               "In a float a voxel besides the volume (ITK's whole pipeline holds some 80 bytes a voxel); close to VMTK's output, not equal to it. Off: ITK's pipeline where memory holds it, else a slice at a time"))
      extract_.settings.vesselness.engine = streamed ? VesselnessSettings::Engine::Streamed : VesselnessSettings::Engine::Auto;
  }
  tipped(ImGui::Checkbox("centerline correction", &extract_.settings.correction), "Move each centreline point to the middle of the vessel's cross-section (the radii follow)");
  ImGui::Text("%zu seeds, %zu bones", extract_.settings.seedsMm.size(), extract_.settings.boneSeedsMm.size());
  ImGui::SameLine();
  if (ImGui::SmallButton("clear")) {
    extract_.settings.seedsMm.clear();
    extract_.settings.boneSeedsMm.clear();
  }
  if (extract_.job.busy()) {
    const ExtractionJob::Progress p = extract_.job.progress();
    ImGui::ProgressBar(static_cast<float>(p.fraction), ImVec2(-1, 0), p.stage.c_str());
    if (ImGui::Button("Cancel (E)")) startOrCancelExtraction();
  } else if (ImGui::Button("Extract (E)")) {
    startOrCancelExtraction();
  }
  if (!extract_.lastResult.empty()) ImGui::TextWrapped("%s", extract_.lastResult.c_str());
  ImGui::InputText("##treepath", extract_.savePath, sizeof extract_.savePath);
  ImGui::SameLine();
  if (ImGui::Button("Save tree")) saveTree();
}

}  // namespace tc
