// The vessel views in the window, linked through one cursor: a click on a vessel in 3D makes the
// path from its root (a click on the path moves the cursor), dragging in the CPR moves the
// cursor, and the cross-section, the slice and a marker in 3D follow it. The 3D view carries
// the centrelines (dimmed where the MIP's maximum lies in front of them), orientation letters
// and a scale bar.
#include "../viewer_window.h"
#include "../panel_text.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <imgui.h>

#include "model/lumen_section.h"

namespace tc {

namespace {

constexpr int kCprWidth = 200, kCprHeight = 400, kSquare = 196;

ImU32 colour(int r, int g, int b, float alpha) { return IM_COL32(r, g, b, static_cast<int>(std::lround(255 * std::clamp(alpha, 0.0f, 1.0f)))); }

template <class E>
bool enumCombo(const char* label, E& value, std::initializer_list<std::pair<const char*, E>> items) {
  const char* current = "";
  for (const auto& [name, v] : items)
    if (v == value) current = name;
  bool changed = false;
  if (ImGui::BeginCombo(label, current)) {
    for (const auto& [name, v] : items)
      if (ImGui::Selectable(name, v == value)) value = v, changed = true;
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace

void Viewer::vesselViewsSection() {
  VesselViewState& v = views_.state;
  if (ImGui::Checkbox("show the views", &v.open)) v.changed = true;
  if (!v.havePath) {
    hintText("click a vessel: the path runs from its root to the point");
    return;
  }
  ImGui::Text("path to vessel %d point %d: %.1f mm", scene_->tree.vessels()[static_cast<std::size_t>(v.targetIndex)].id, v.targetPoint, v.path.lengthMm());
  float cursor = static_cast<float>(v.cursorMm);
  if (tipped(ImGui::SliderFloat("cursor mm", &cursor, 0.0f, static_cast<float>(v.path.lengthMm()), "%.1f"), "The cursor's place along the path from the vessel's root, in mm: the cross-section and the slice are taken there")) log(v.setCursor(cursor));
  v.changed |= enumCombo("CPR", v.cpr, {{"straightened", ReformatView::Straightened}, {"stretched", ReformatView::Stretched}, {"projected", ReformatView::Projected}});
  v.changed |= enumCombo("slice", v.slice, {{"axial", ReformatView::Axial}, {"coronal", ReformatView::Coronal}, {"sagittal", ReformatView::Sagittal}});
  float angle = static_cast<float>(v.angleDeg), slab = static_cast<float>(v.slabMm);
  if (tipped(ImGui::SliderFloat("angle", &angle, -180.0f, 180.0f, "%.0f deg"), "Turn the straightened view (CPR) about the vessel's axis")) v.angleDeg = angle, v.changed = true;
  if (tipped(ImGui::SliderFloat("slab mm", &slab, 0.0f, 20.0f, "%.1f"), "Thickness of the slab averaged (or maximised) across the cut: thicker shows more of a tortuous vessel, thinner is sharper")) v.slabMm = slab, v.changed = true;
  v.changed |= enumCombo("slab mode", v.slabMode, {{"mip", SlabMode::Mip}, {"mean", SlabMode::Mean}, {"min", SlabMode::Min}});
  tipped(ImGui::SliderFloat("centrelines", &v.overlayOpacity, 0.0f, 1.0f, "%.2f"), "How strongly the centrelines are drawn over the views");
  for (const Stenosis& s : v.profile.stenoses) ImGui::Text("stenosis %.0f %% at %.1f mm (d_min %.2f of %.2f mm)", s.percent, s.arcMm, s.dMinMm, s.referenceMm);
  if (tipped(ImGui::Button("Mark"), "Keep the cursor's place, to measure the length along the path to it")) log(v.markCursor());
  ImGui::SameLine();
  if (v.markMm >= 0) ImGui::Text("mark %.1f mm: %.2f mm to the cursor along the path", v.markMm, v.markedLengthMm());
  else hintText("mark the cursor to measure a length along the path");
  if (tipped(ImGui::Button("Export CSV"), "Save the diameters along the path as a table")) exportProfile();
  ImGui::SameLine();
  if (ImGui::Button("Clear path")) v.clear(), log("path cleared");
}

// A pick while the views are shown: the path to it, or the cursor moved along the path.
void Viewer::pickPath() {
  try {
    log(views_.state.pick(*scene_, pick_.vesselIndex, pick_.pointIndex, pick_.positionMm));
  } catch (const std::exception& e) {
    error_ = std::string("vessel views: ") + e.what();
  }
}

void Viewer::exportProfile() {
  const VesselViewState& v = views_.state;
  const std::string path = options_.screenshotDir + "/profile.csv";
  std::error_code ec;
  std::filesystem::create_directories(options_.screenshotDir, ec);
  std::ofstream out(path);
  if (!out) {
    error_ = path + ": cannot write";
    return;
  }
  out << "arc_mm,x_mm,y_mm,z_mm,radius_tree_mm,d_min_mm,d_max_mm,area_mm2\n";
  for (std::size_t i = 0; i < v.path.samples.size(); ++i) {
    const PathSample& p = v.path.samples[i];
    const LumenSample& s = v.profile.samples[i];
    out << p.arcMm << ',' << p.positionMm.x << ',' << p.positionMm.y << ',' << p.positionMm.z << ',' << p.radiusMm << ',' << s.dMinMm << ',' << s.dMaxMm
        << ',' << s.areaMm2 << '\n';
  }
  log("exported " + path);
}

// The three pictures for the cursor, drawn on this thread (a few milliseconds each).
void Viewer::redrawVesselViews() {
  VesselViewState& v = views_.state;
  v.changed = false;
  if (!v.havePath) return;
  const auto t0 = ViewerClock::now();
  if (!views_.pool) views_.pool = std::make_unique<TilePool>(2);
  const WindowLevel window = defaultWindow(v.profile.backgroundValue, v.profile.bloodValue);  // no volume histogram per drag step
  const auto draw = [&](ReformatView view, int w, int h, ReformatLayout& layout, ViewTexture& texture) {
    ReformatSettings s;
    s.view = view, s.width = w, s.height = h, s.angleDeg = v.angleDeg, s.cursorArcMm = v.cursorMm, s.slabMm = v.slabMm, s.slabMode = v.slabMode;
    layout = layoutReformat(v.path, scene_->volume, s);
    ReformatImage image;
    renderReformat(scene_->volume, layout, {v.slabMm, v.slabMode}, *views_.pool, image);
    ReformatOverlays overlays;
    if (view == ReformatView::Cross) {
      const PathSample c = v.path.at(v.cursorMm);
      const double voxel = std::min({scene_->volume.spacingMm.x, scene_->volume.spacingMm.y, scene_->volume.spacingMm.z});
      overlays.lumenHits = wallHits(scene_->volume, c.positionMm, layout.rightWorld, layout.downWorld, {32, v.profile.wallValue, 3 * c.radiusMm + 2 * voxel, 0.125 * voxel, v.profile.calciumValue});
    }
    Picture picture;
    drawReformat(image, layout, window, overlays, picture);
    texture.upload(gl_, picture);
  };
  draw(v.cpr, kCprWidth, kCprHeight, views_.cprLayout, views_.cpr);
  draw(ReformatView::Cross, kSquare, kSquare, views_.crossLayout, views_.cross);
  draw(v.slice, kSquare, kSquare, views_.sliceLayout, views_.slice);
  views_.drawMs = std::chrono::duration<double, std::milli>(ViewerClock::now() - t0).count();
  if (v.announce) log("vessel views drawn in " + std::to_string(views_.drawMs).substr(0, 5) + " ms");
  v.announce = false;
}

// Dragging in the CPR moves the cursor to the row's arc length.
void Viewer::cprInput() {
  if (!ImGui::IsItemHovered() || !ImGui::IsMouseDown(ImGuiMouseButton_Left)) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
  const int row = std::clamp(static_cast<int>((ImGui::GetMousePos().y - lo.y) / size.y * views_.cprLayout.height), 0, views_.cprLayout.height - 1);
  const ReformatRow& r = views_.cprLayout.rows[static_cast<std::size_t>(row)];
  if (r.valid && std::abs(r.arcMm - views_.state.cursorMm) > 1e-9) log(views_.state.setCursor(r.arcMm));
}

void Viewer::vesselViewsWindow() {
  VesselViewState& v = views_.state;
  if (!v.open || !v.havePath) return;
  if (v.changed) redrawVesselViews();
  ImGui::SetNextWindowPos(ImVec2(8, std::max(8.0f, static_cast<float>(winH_) - 560)), ImGuiCond_FirstUseEver);
  ImGui::Begin("Vessel views", &v.open, ImGuiWindowFlags_AlwaysAutoResize);
  const auto image = [](const ViewTexture& t, float w, float h) { ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(t.id())), ImVec2(w, h)); };
  image(views_.cpr, kCprWidth, kCprHeight);
  cprInput();
  ImGui::SameLine();
  ImGui::BeginGroup();
  image(views_.cross, kSquare, kSquare);
  image(views_.slice, kSquare, kSquare);
  ImGui::EndGroup();
  std::vector<float> dMin, dMax;
  for (const LumenSample& s : v.profile.samples) dMin.push_back(std::isnan(s.dMinMm) ? 0.0f : static_cast<float>(s.dMinMm)), dMax.push_back(std::isnan(s.dMaxMm) ? 0.0f : static_cast<float>(s.dMaxMm));
  float top = 0;
  for (float d : dMax) top = std::max(top, d);
  const float width = kCprWidth + kSquare + ImGui::GetStyle().ItemSpacing.x;
  ImGui::PlotLines("##dmax", dMax.data(), static_cast<int>(dMax.size()), 0, "d_max mm along the path", 0.0f, top * 1.1f, ImVec2(width, 50));
  ImGui::PlotLines("##dmin", dMin.data(), static_cast<int>(dMin.size()), 0, "d_min mm", 0.0f, top * 1.1f, ImVec2(width, 50));
  const LumenSample& here = v.profile.samples[std::min(v.profile.samples.size() - 1, static_cast<std::size_t>(std::lround(v.cursorMm / v.path.stepMm)))];
  ImGui::Text("at %.1f mm: d_min %.2f, d_max %.2f mm, area %.1f mm2", v.cursorMm, here.dMinMm, here.dMaxMm, here.areaMm2);
  ImGui::TextDisabled("three views drawn in %.1f ms", views_.drawMs);
  ImGui::End();
}

// Where a world point lies in the window (the main frame's area), and its distance along the
// pixel's ray; empty behind the eye.
std::optional<glm::dvec3> Viewer::windowPointOf(const glm::dvec3& p) const {
  if (frame_.width == 0) return std::nullopt;
  Camera c = st_.camera;
  c.width = frame_.width, c.height = frame_.height;
  const std::optional<glm::dvec3> px = RayGenerator(c).pixelOf(p);
  if (!px) return std::nullopt;
  return glm::dvec3(px->x / frame_.width * mainAreaWidth(), px->y / frame_.height * winH_, px->z);
}

// A vessel's centreline over the 3D view, dimmed where the MIP's maximum lies in front of it.
void Viewer::drawCentreline(std::span<const TubePoint> points, std::uint32_t bright, std::uint32_t dim, float thickness) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  std::optional<glm::dvec3> prev;
  for (const TubePoint& p : points) {
    const std::optional<glm::dvec3> w = windowPointOf(p.positionMm);
    if (w && prev) {
      const int fx = std::clamp(static_cast<int>(w->x / mainAreaWidth() * frame_.width), 0, frame_.width - 1), fy = std::clamp(static_cast<int>(w->y / winH_ * frame_.height), 0, frame_.height - 1);
      const float depth = frame_.depthMm[static_cast<std::size_t>(fy) * static_cast<std::size_t>(frame_.width) + static_cast<std::size_t>(fx)];
      const bool behind = std::isfinite(depth) && depth < w->z - p.radiusMm;
      dl->AddLine(ImVec2(static_cast<float>(prev->x), static_cast<float>(prev->y)), ImVec2(static_cast<float>(w->x), static_cast<float>(w->y)), behind ? dim : bright, thickness);
    }
    prev = w;
  }
}

void Viewer::drawOverlay3D() {
  if (frame_.width == 0) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const VesselViewState& v = views_.state;
  if (v.open && v.overlayOpacity > 0)
    for (int i = 0; i < static_cast<int>(scene_->tree.vesselCount()); ++i)
      if (st_.visibility.visible(i)) drawCentreline(scene_->tree.pointsOf(i), colour(120, 200, 255, v.overlayOpacity), colour(120, 200, 255, 0.3f * v.overlayOpacity), 1.0f);
  if (v.havePath) {
    std::vector<TubePoint> pts;
    for (const PathSample& s : v.path.samples) pts.push_back({s.positionMm, s.radiusMm});
    drawCentreline(pts, colour(255, 210, 0, 0.9f), colour(255, 210, 0, 0.35f), 2.0f);
    if (const auto m = windowPointOf(v.path.at(v.cursorMm).positionMm)) {
      dl->AddCircle(ImVec2(static_cast<float>(m->x), static_cast<float>(m->y)), 7.0f, colour(60, 220, 90, 1.0f), 16, 2.0f);
      if (glm::distance(views_.markerWindow, glm::dvec2(m->x, m->y)) > 0.5) {
        views_.markerWindow = glm::dvec2(m->x, m->y);
        log("3D marker at " + std::to_string(static_cast<int>(std::lround(m->x))) + "," + std::to_string(static_cast<int>(std::lround(m->y))));
      }
    }
  }
}

}  // namespace tc
