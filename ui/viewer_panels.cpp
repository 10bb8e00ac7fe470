// The panel on the right of the window: panel() only dispatches, one function per section, as
// Dear ImGui's demo does. Each section edits the view state and marks the frame dirty when the
// picture must change.
#include "viewer_window.h"
#include "panel_text.h"

#include <cmath>
#include <filesystem>
#include <cstdio>

#include <imgui.h>

#include "model/transfer_presets.h"

namespace tc {

void Viewer::panel() {
  ImGui::SetNextWindowPos(ImVec2(areaWidth(), 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, static_cast<float>(winH_)));
  ImGui::Begin("tubecast", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar);
  // The sections scroll; the status lines below them stay in view.
  const float statusHeight = haveScene_ ? 3 * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y + 2 : 0;
  ImGui::BeginChild("##sections", ImVec2(0, -statusHeight));
  errorSection();
  if (loader_.busy()) {
    ImGui::Text("loading...");
    ImGui::ProgressBar(static_cast<float>(loader_.progress()));
  }
  if (haveScene_) ImGui::TextWrapped("%s", sceneName_.c_str());
  if (focusFileField_) ImGui::SetNextItemOpen(true);  // Ctrl+O opens the section if it was folded
  if (ImGui::CollapsingHeader("Open", ImGuiTreeNodeFlags_DefaultOpen)) openSection();
  if (haveScene_) {
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) viewSection();
    if (ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) renderingSection();
    if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) selectionSection();
    if (ImGui::CollapsingHeader("Vessels")) vesselsSection();
    if (!scene_->tree.empty() && ImGui::CollapsingHeader("Vessel views (V)")) vesselViewsSection();
    if (flow_.active() && ImGui::CollapsingHeader("Flow", ImGuiTreeNodeFlags_DefaultOpen)) flowSection();
    if (ImGui::CollapsingHeader("Extract", scene_->tree.empty() && !flow_.active() ? ImGuiTreeNodeFlags_DefaultOpen : 0)) extractSection();
    if (ImGui::CollapsingHeader("Screenshot")) screenshotSection();
  }
  ImGui::EndChild();
  if (haveScene_) statusSection();
  ImGui::End();
}

void Viewer::errorSection() {
  if (error_.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
  ImGui::TextWrapped("%s", error_.c_str());
  ImGui::PopStyleColor();
  if (ImGui::SmallButton("dismiss")) error_.clear();
  ImGui::Separator();
}

void Viewer::openSection() {
  if (focusFileField_) {
    ImGui::SetKeyboardFocusHere();
    focusFileField_ = false;
    announceFieldFocus_ = true;
  }
  // Ctrl+O selects the field's text, so that a typed path replaces it rather than extending it.
  bool go = ImGui::InputText("volume", volumeField_, sizeof volumeField_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  // The focus lands a frame or more after the request (later on a loaded machine): say so only
  // once keys typed now go into the field, since tests type right after this line.
  if (announceFieldFocus_ && ImGui::IsItemActive()) {
    announceFieldFocus_ = false;
    log("open field focused");
  }
  go |= ImGui::InputText("tubes", tubesField_, sizeof tubesField_, ImGuiInputTextFlags_EnterReturnsTrue);
  // The tree's frame: the format's own (lps for .tre, chosen from the points for the others), or one named.
  static constexpr const char* kFrames[] = {"", "auto", "lps", "ras", "vtk", "index"};
  int frame = 0;
  for (int k = 0; k < 6; ++k)
    if (options_.frame == kFrames[k]) frame = k;
  if (tipped(ImGui::Combo("tree frame", &frame, "format's own\0auto (most points inside)\0LPS (ITK, .tre)\0RAS (Slicer, VMTK)\0VTK (the volume's own axes)\0index (voxels)\0"),
             "How the tree's coordinates are read: .tre files are LPS; .vtp, .swc and .vtk declare nothing, so by default the frame that puts the most points inside the volume is chosen. Applies at the next Open"))
    options_.frame = kFrames[frame];
  if (haveScene_ && !sceneFrame_.empty()) ImGui::TextDisabled("tree placed in %s", sceneFrame_.c_str());
  if (ImGui::Button("Open##load") || go) requestLoad(volumeField_, tubesField_);  // its own id: the section header is "Open" too
  ImGui::SameLine();
  if (tipped(ImGui::Button("Browse..."), "Choose a volume, a tree or a DICOM folder (and its series) from the disk (Ctrl+B)")) openBrowser();
  ImGui::SameLine();
  if (ImGui::Button("Phantom")) requestLoad("", "");
  ImGui::TextDisabled("or drop files on the window");
}

void Viewer::viewSection() {
  int mode = static_cast<int>(st_.mode);
  if (tipped(ImGui::Combo("mode", &mode, "selective\0block\0side by side\0"), "What is drawn: the image inside the vessels only (selective), the whole box of the volume (block), or both side by side")) {
    st_.mode = static_cast<ViewMode>(mode);
    dirty_ = true;
  }
  tipped(ImGui::Checkbox("orientation and scale", &annotate_), "Patient directions at the image edges (R/L, A/P, S/I), the orientation marker, a scale bar valid at the focal plane, and the depth legend when depth colouring is on");
  ImGui::SameLine();
  tipped(ImGui::Checkbox("RAS", &rasCoordinates_), "Show positions in RAS (3D Slicer's convention) instead of LPS (ITK's and DICOM's, the frame the files are read in)");
  cameraControls();
  samplingControls();
  windowLevelControls();
}

void Viewer::cameraControls() {
  if (tipped(ImGui::Button("Anterior"), "Look at the patient from the front")) setView(0, 0);
  ImGui::SameLine();
  if (tipped(ImGui::Button("Lateral"), "Look from the patient's left side")) setView(90, 0);
  ImGui::SameLine();
  if (tipped(ImGui::Button("Superior"), "Look down from above the head")) setView(0, 90);
  ImGui::SameLine();
  if (tipped(ImGui::Button("Reset (R)"), "Back to the view the scene opened with")) {
    st_.camera = st_.home;
    cameraChanged();
  }
  if (tipped(ImGui::Checkbox("orthographic (P)", &st_.camera.parallel), "Parallel projection: sizes do not shrink with depth, so lengths compare across the image")) {
    st_.camera.parallelScale = st_.camera.distance() * std::tan(0.5 * st_.camera.viewAngleDeg * M_PI / 180.0);
    cameraChanged();
  }
  float fov = static_cast<float>(st_.camera.viewAngleDeg);
  if (!st_.camera.parallel && tipped(ImGui::SliderFloat("field of view", &fov, 1.0f, 120.0f, "%.0f deg"), "The camera's opening angle; small is like a telephoto lens")) {
    st_.camera.viewAngleDeg = fov;
    cameraChanged();
  }
}

void Viewer::samplingControls() {
  float margin = static_cast<float>(st_.settings.tubes.margin);
  if (tipped(ImGui::SliderFloat("fuzzy margin", &margin, 1.0f, 3.0f, "%.2f x r"), "How far around each segmented vessel the image is shown, in vessel radii: widen it to check the segmentation against the image (a missed aneurysm neck or stenosis shows)")) {
    st_.settings.tubes.margin = margin;
    dirty_ = true;
    lastInput_ = ViewerClock::now();
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    char line[64];
    std::snprintf(line, sizeof line, "margin %.2f", st_.settings.tubes.margin);
    log(line);
  }
  float extra = static_cast<float>(st_.settings.tubes.extraMarginMm);
  if (tipped(ImGui::SliderFloat("extra margin", &extra, 0.0f, 5.0f, "%.1f mm"), "Image shown beyond every vessel's wall, in mm, added to the fuzzy margin")) {
    st_.settings.tubes.extraMarginMm = extra;
    dirty_ = true;
  }
  bool nearest = st_.settings.sampling.vessels == RayVessels::Nearest;
  if (tipped(ImGui::Checkbox("nearest vessel only", &nearest),
             "Each ray samples only the vessel nearest the eye (the original method). Off: every vessel the ray meets, so a vessel "
             "passing in front of another leaves no dark seam on it, and a click names the vessel that shows")) {
    st_.settings.sampling.vessels = nearest ? RayVessels::Nearest : RayVessels::Every;
    dirty_ = true;
    log(nearest ? "rays: nearest vessel only" : "rays: every vessel");
  }
  float step = static_cast<float>(st_.settings.sampling.stepVoxels);
  if (tipped(ImGui::SliderFloat("step", &step, 0.125f, 2.0f, "%.3f voxel"), "Distance between the samples along each ray, in voxels: smaller is more exact and slower")) {
    st_.settings.sampling.stepVoxels = step;
    dirty_ = true;
  }
  bool vesselsBox = st_.settings.blockBox == BlockBox::Vessels;
  if (tipped(ImGui::Checkbox("block: vessels' box only", &vesselsBox), "The block view renders only the box around the vessels, not the whole volume")) {
    st_.settings.blockBox = vesselsBox ? BlockBox::Vessels : BlockBox::Volume;
    dirty_ = true;
  }
  float scale = static_cast<float>(st_.resolutionScale);
  if (tipped(ImGui::SliderFloat("resolution", &scale, 0.25f, 1.0f, "%.2f"), "Render at a fraction of the window's pixels: faster, coarser")) {
    st_.resolutionScale = scale;
    dirty_ = true;
  }
}

void Viewer::windowLevelControls() {
  const double lo = scene_->volume.valueMin(), hi = scene_->volume.valueMax();
  float window = static_cast<float>(st_.display.window * scene_->volume.valueScale);
  float level = static_cast<float>(scene_->volume.toValue(st_.display.level));
  bool wl = tipped(ImGui::SliderFloat("window", &window, static_cast<float>((hi - lo) * 0.001 + 1e-6), static_cast<float>(hi - lo), "%.1f"), "The range of image values spread from black to white (contrast)");
  wl |= tipped(ImGui::SliderFloat("level", &level, static_cast<float>(lo), static_cast<float>(hi), "%.1f"), "The image value shown as mid grey (brightness)");
  if (wl) {
    st_.display.window = window / scene_->volume.valueScale;
    st_.display.level = scene_->volume.toStored(level);
    st_.autoWindowPending = false;
    dirty_ = true;
  }
  ImGui::TextDisabled("Ctrl + right drag: window / level");
  if (tipped(ImGui::Button("Auto window"), "Fit window and level to the values inside the visible vessels")) {
    st_.autoWindowPending = true;
    dirty_ = true;
  }
  ImGui::SameLine();
  tipped(ImGui::Checkbox("depth cue (D)", &st_.display.depthCue), "Colour each pixel by the depth of its brightest point: near warm, far cool");
}

void Viewer::renderingSection() {
  std::string event;
  const bool blockPath = st_.mode == ViewMode::Block || scene_->tree.empty();
  if (modeControls(st_.settings.mode, scene_->volume, blockPath, event)) dirty_ = true;
  log(event);
  if (ImGui::CollapsingHeader("Transfer function", compositesColour(st_.settings.mode.compositing) ? ImGuiTreeNodeFlags_DefaultOpen : 0))
    transferFunctionSection();
}

// A preset, "auto" or a file; one that fails to load leaves the current function as it is.
void Viewer::useTransferFunction(const std::string& spec) {
  try {
    tf_.function = resolveTransferFunction(spec, scene_->volume, scene_->tree);
  } catch (const std::exception& e) {
    error_ = e.what();
    log(std::string("transfer function failed: ") + e.what());
    return;
  }
  tf_.spec = spec;
  if (const std::string w = presetUnitsWarning(spec, scene_->volume); !w.empty()) {
    error_ = "warning: " + w;
    log("warning " + w);
  }
  if (tf_.function.kind == TransferFunction::Kind::TwoD) st_.settings.mode.preIntegrated = false;
  tf_.editor = {};
  transferFunctionChanged();
  log("transfer function " + spec);
}

void Viewer::transferFunctionSection() {
  hintText("DVR, MIDA and peeling; now: " + tf_.spec);
  if (ImGui::Button("auto")) useTransferFunction("auto");
  for (const std::string& name : transferPresetNames()) {
    ImGui::SameLine();
    if (ImGui::Button(name.c_str())) useTransferFunction(name);
  }
  ImGui::InputText("file", tf_.pathField, sizeof tf_.pathField);
  if (ImGui::Button("Load")) useTransferFunction(tf_.pathField);
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    try {
      writeTransferFunction(tf_.pathField, tf_.function);
      log(std::string("saved transfer function ") + tf_.pathField);
    } catch (const std::exception& e) {
      error_ = std::string("save failed: ") + e.what();
      log(error_);
    }
  }
  // The local histogram follows the visible vessels.
  const auto mask = st_.visibility.mask();
  if (!tf_.localValid || !std::equal(mask.begin(), mask.end(), tf_.localMask.begin(), tf_.localMask.end())) {
    tf_.local = vesselHistogram(scene_->volume, scene_->tree, mask, 256);
    tf_.localMask.assign(mask.begin(), mask.end());
    tf_.localValid = true;
  }
  if (ImGui::Button("fit to the visible vessels")) {
    const GaussianFit fit = fitGaussian(tf_.local);
    if (fit.ok) {
      tf_.function = automaticTransferFunction(fit);
      tf_.editor = {};
      transferFunctionChanged();
      char line[128];
      std::snprintf(line, sizeof line, "transfer function fitted: mu %.1f sigma %.1f", fit.mu, fit.sigma);
      log(line);
    }
  }
  std::string event;
  if (transferFunctionEditor(tf_.function, tf_.global, tf_.local, tf_.editor, event)) transferFunctionChanged();
  log(event);
}

void Viewer::selectionSection() {
  if (pick_.hit) {
    ImGui::Text("vessel %d  (parent %d, generation %d)", pick_.vesselId, pick_.parentId, pick_.depthInTree);
    ImGui::Text("points %d, point %d", pick_.pointCount, pick_.pointIndex);
    const double flip = rasCoordinates_ ? -1.0 : 1.0;  // RAS: x and y point the other way
    ImGui::Text("at %.1f, %.1f, %.1f mm %s", flip * pick_.positionMm.x, flip * pick_.positionMm.y, pick_.positionMm.z, rasCoordinates_ ? "RAS" : "LPS");
    ImGui::Text("radius %.2f mm", pick_.radiusMm);
    if (std::isnan(pick_.value)) ImGui::Text("no image data here");
    else ImGui::Text("%s %.1f, %.1f mm from the eye", st_.settings.mode.compositing == Compositing::Mip ? "MIP" : "value", pick_.value, pick_.depthMm);
    if (tipped(ImGui::Button("Hide subtree (H)"), "Hide this vessel and everything it feeds")) log(st_.hideSubtree(*scene_, pick_.vesselIndex)), dirty_ = true;
    ImGui::SameLine();
    if (tipped(ImGui::Button("Isolate (I)"), "Show only this vessel and everything it feeds")) log(st_.isolateSubtree(*scene_, pick_.vesselIndex)), dirty_ = true;
  } else {
    hintText("click a vessel; Alt+ or Ctrl+click hides its subtree; right-click: menu; F1: every key");
  }
  if (tipped(ImGui::Button("Show all (A)"), "Show every vessel again")) apply(ViewerAction::ShowAll);
  ImGui::SameLine();
  if (tipped(ImGui::Button("Undo (Ctrl+Z)"), "Undo the last hide, isolate or show")) apply(ViewerAction::Undo);
}

void Viewer::vesselsSection() {
  ImGui::BeginChild("vessels", ImVec2(0, 220), true);
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(scene_->tree.vesselCount()));
  while (clipper.Step())
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const Vessel& v = scene_->tree.vessels()[static_cast<std::size_t>(i)];
      ImGui::PushID(i);
      bool on = st_.visibility.visible(i);
      if (ImGui::Checkbox("##visible", &on)) log(st_.setVisible(*scene_, i, on)), dirty_ = true;
      ImGui::SameLine();
      char label[96];
      std::snprintf(label, sizeof label, "%*svessel %d (%u points)", 2 * std::min(scene_->tree.depth(i), 8), "", v.id, v.pointCount);
      if (ImGui::Selectable(label, st_.selected == i)) {
        select(i);
        pick_ = {};
        pick_.hit = true;
        pick_.vesselIndex = i;
        pick_.vesselId = v.id;
        pick_.parentId = v.parentId;
        pick_.depthInTree = scene_->tree.depth(i);
        pick_.pointCount = static_cast<int>(v.pointCount);
        pick_.value = NAN;
        log("selected vessel " + std::to_string(v.id));
      }
      ImGui::PopID();
    }
  ImGui::EndChild();
}

void Viewer::screenshotSection() {
  tipped(ImGui::Checkbox("with depth (.exr)", &shots_.withDepth), "Also save the depth of every pixel's brightest point, in mm, as OpenEXR");
  ImGui::SameLine();
  tipped(ImGui::Checkbox("with ids (.tif)", &shots_.withIds), "Also save which vessel covers each pixel, as a TIFF of ids");
  tipped(ImGui::Checkbox("burn in labels", &shots_.withLabels), "Write the orientation letters, marker, scale bar, file name and window/level into the picture");
  if (ImGui::Button("Screenshot (S)")) shots_.pending = true;
  if (!shots_.lastSaved.empty()) ImGui::TextWrapped("saved %s", shots_.lastSaved.c_str());
  if (tipped(ImGui::Button("Save session (Ctrl+S)"), "Keep the files, view, hidden vessels, margins, rendering and window/level in a numbered JSON beside the screenshots; open it again with tubecast --session FILE"))
    saveSession();
  if (!lastSession_.empty()) ImGui::TextWrapped("session saved %s", lastSession_.c_str());
}

void Viewer::statusSection() {
  ImGui::Separator();
  const int rendered = times_.renderedPerSecond(ViewerClock::now());
  if (rendered > 0) ImGui::Text("%d frames/s rendered, %.1f ms per frame%s", rendered, times_.lastFullMs, reduced_ ? " (reduced)" : "");
  else ImGui::Text("idle; the last frame took %.1f ms%s", times_.lastFullMs, reduced_ ? " (reduced)" : "");
  ImGui::Text("project %.1f ms, cast %.1f ms, display %.2f ms", times_.projectMs, times_.castMs, times_.displayMs);
  ImGui::Text("%llu rays, %d x %d px, %d threads", static_cast<unsigned long long>(times_.rays), frame_.width, frame_.height, worker_->threads());
}

}  // namespace tc
