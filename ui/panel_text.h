#pragma once
// A hint under a control: greyed, and wrapped at the panel's edge so no word is cut off at the
// default window size.
#include <string>

#include <imgui.h>

namespace tc {

inline void hintText(const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

}  // namespace tc
