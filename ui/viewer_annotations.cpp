// The 3D view's orientation and scale, drawn over the image with the panel's font: the patient
// directions at the four edges, the orientation marker, the scale bar at the focal plane and the
// depth legend; and the same burned into screenshots when asked.
#include <cstdio>

#include <imgui.h>

#include "renderer/annotations.h"
#include "viewer_window.h"

namespace tc {

namespace {

constexpr ImU32 kText = IM_COL32(255, 240, 160, 255), kBackdrop = IM_COL32(0, 0, 0, 140);

// Text on a dim backdrop, so it reads over bright vessels too.
void shadowedText(ImDrawList* dl, ImVec2 at, const std::string& s) {
  const ImVec2 size = ImGui::CalcTextSize(s.c_str());
  dl->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(at.x + size.x + 2, at.y + size.y + 1), kBackdrop, 2.0f);
  dl->AddText(at, kText, s.c_str());
}

ImVec2 textSize(const std::string& s) { return ImGui::CalcTextSize(s.c_str()); }

}  // namespace

void Viewer::annotationsOverlay() {
  if (haveScene_ && frame_.width != 0) selectionNote();
  if (!annotate_ || !haveScene_ || frame_.width == 0) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float w = mainAreaWidth(), h = static_cast<float>(winH_), pad = 6.0f;
  Camera c = st_.camera;  // in window pixels, as the image is shown
  c.width = std::max(1, static_cast<int>(w));
  c.height = std::max(1, winH_);
  const EdgeLabels e = edgeLabels(c);
  shadowedText(dl, ImVec2(0.5f * (w - textSize(e.top).x), pad), e.top);
  shadowedText(dl, ImVec2(0.5f * (w - textSize(e.bottom).x), h - pad - textSize(e.bottom).y), e.bottom);
  shadowedText(dl, ImVec2(pad, 0.5f * (h - textSize(e.left).y)), e.left);
  shadowedText(dl, ImVec2(w - pad - textSize(e.right).x, 0.5f * (h - textSize(e.right).y)), e.right);

  const ScaleBar bar = scaleBar(c, static_cast<int>(w / 5));
  if (bar.lengthPx > 0) {
    const float y = h - pad - 2.0f * ImGui::GetTextLineHeight();
    dl->AddLine(ImVec2(pad, y), ImVec2(pad + static_cast<float>(bar.lengthPx), y), kText, 2.0f);
    dl->AddLine(ImVec2(pad, y - 4), ImVec2(pad, y + 3), kText, 2.0f);
    dl->AddLine(ImVec2(pad + static_cast<float>(bar.lengthPx), y - 4), ImVec2(pad + static_cast<float>(bar.lengthPx), y + 3), kText, 2.0f);
    shadowedText(dl, ImVec2(pad, y + 4), bar.label + (st_.camera.parallel ? "" : " at the focal plane"));
  }

  const AxisMarker m = axisMarker(c);
  const float arm = 22.0f;
  const ImVec2 centre(w - pad - arm - 12.0f, h - pad - arm - ImGui::GetTextLineHeight());
  const struct {
    glm::dvec2 dir;
    const char* name;
    ImU32 colour;
  } arms[3] = {{m.left, "L", IM_COL32(255, 110, 90, 255)}, {m.posterior, "P", IM_COL32(110, 220, 110, 255)}, {m.superior, "S", IM_COL32(120, 160, 255, 255)}};
  for (const auto& a : arms) {
    const ImVec2 tip(centre.x + arm * static_cast<float>(a.dir.x), centre.y + arm * static_cast<float>(a.dir.y));
    dl->AddLine(centre, tip, a.colour, 2.0f);
    if (glm::length(a.dir) > 0.3) dl->AddText(ImVec2(tip.x - 3, tip.y - 7), a.colour, a.name);
  }

  if (st_.display.depthCue) depthLegend(dl, w, h);
}

// Near (top) to far (bottom), in mm from the eye, upper right (clear of the right edge's letter).
// The selective view shows the image only inside the tubes: said at the top left, always, so
// that what the margin cut away is not read as absent.
void Viewer::selectionNote() {
  if (st_.mode != ViewMode::Selective || scene_->volume.voxelCount() == 0) return;
  shadowedText(ImGui::GetBackgroundDrawList(), ImVec2(6.0f, 6.0f), selectionNoteText(st_.settings.tubes.margin, st_.settings.tubes.extraMarginMm) + "  ([ ] widen or narrow)");
}

void Viewer::depthLegend(ImDrawList* dl, float w, float h) {
  const float x = w - 26.0f, top = 0.1f * h, len = 0.33f * h;
  constexpr int kSteps = 32;
  for (int k = 0; k < kSteps; ++k) {
    float a[3], b[3];
    depthLegendColour(st_.display, static_cast<double>(k) / kSteps, a);
    depthLegendColour(st_.display, static_cast<double>(k + 1) / kSteps, b);
    const auto col = [](const float* c) { return IM_COL32(static_cast<int>(255 * c[0]), static_cast<int>(255 * c[1]), static_cast<int>(255 * c[2]), 255); };
    dl->AddRectFilledMultiColor(ImVec2(x, top + len * k / kSteps), ImVec2(x + 10, top + len * (k + 1) / kSteps), col(a), col(a), col(b), col(b));
  }
  char near[48], far[48];
  std::snprintf(near, sizeof near, "near %.0f mm", st_.display.depthNearMm);
  std::snprintf(far, sizeof far, "far %.0f mm", st_.display.depthFarMm);
  shadowedText(dl, ImVec2(x - 4 - textSize(near).x, top), near);
  shadowedText(dl, ImVec2(x - 4 - textSize(far).x, top + len - ImGui::GetTextLineHeight()), far);
}

// What a burned-in screenshot says beside the labels: the file and the window/level.
std::vector<std::string> Viewer::annotationLines() const {
  char wl[96];
  std::snprintf(wl, sizeof wl, "W %.0f L %.0f  %s", st_.display.window * scene_->volume.valueScale, scene_->volume.toValue(st_.display.level),
                compositingName(st_.settings.mode.compositing));
  return {sceneTitle_, wl};
}

}  // namespace tc
