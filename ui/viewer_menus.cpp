// The window's menus over the image: the right-click menu on the vessel under the pointer, and
// the help overlay with every key and mouse action.
#include "viewer_window.h"

#include <imgui.h>

namespace tc {

// Moves the eye with the focal point, so that the view turns about `pointMm` from now on.
void Viewer::centreOn(const glm::dvec3& pointMm) {
  const glm::dvec3 shift = pointMm - st_.camera.focalPoint;
  st_.camera.position += shift;
  st_.camera.focalPoint += shift;
  cameraChanged();
  log("centred on " + std::to_string(pointMm.x) + "," + std::to_string(pointMm.y) + "," + std::to_string(pointMm.z));
}

void Viewer::contextMenu() {
  if (menu_.opening) ImGui::OpenPopup("##vessel-menu");
  menu_.opening = false;
  if (!ImGui::BeginPopup("##vessel-menu")) return;
  if (menu_.scene != scene_.get()) {  // another scene came in while it was open: its pick is stale
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  // Each item's centre, once, for --log-events (the window tests click them).
  const auto placed = [&](const char* label) {
    if (menu_.loggedItems) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    log(std::string("menu item '") + label + "' at " + std::to_string(static_cast<int>(0.5f * (a.x + b.x))) + "," + std::to_string(static_cast<int>(0.5f * (a.y + b.y))));
  };
  const auto item = [&](const char* label, bool enabled = true) {
    const bool chosen = ImGui::MenuItem(label, nullptr, false, enabled);
    placed(label);
    return chosen;
  };
  const PickInfo& p = menu_.pick;
  if (menu_.seeding) {
    ImGui::TextDisabled("extraction seeds");
    if (item("Seed a vessel here")) seedAt(*menu_.frame, menu_.x, menu_.y, false);
    if (item("Remove the bone here")) seedAt(*menu_.frame, menu_.x, menu_.y, true);
  } else {
    if (p.hit) ImGui::TextDisabled("vessel %d (parent %d, %d points)", p.vesselId, p.parentId, p.pointCount);
    else ImGui::TextDisabled("no vessel here");
    if (item("Hide subtree", p.hit)) {
      log(st_.hideSubtree(*scene_, p.vesselIndex));
      select(-1);
      dirty_ = true;
    }
    if (item("Isolate subtree", p.hit)) {
      log(st_.isolateSubtree(*scene_, p.vesselIndex));
      dirty_ = true;
    }
    if (item("Centre here", p.hit)) centreOn(p.positionMm);
  }
  if (item("Show all")) {
    log(st_.showAll());
    dirty_ = true;
  }
  menu_.loggedItems = true;
  ImGui::EndPopup();
}

// Every key and mouse action, over the image until F1, ? or its close button.
void Viewer::helpOverlay() {
  if (!helpOpen_) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * static_cast<float>(areaWidth()), vp->Pos.y + 0.5f * vp->Size.y), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (ImGui::Begin("Keys and mouse (F1 or ? to close)", &helpOpen_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("##bindings", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const Binding& b : viewerBindings()) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(b.input);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(b.action);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace tc
