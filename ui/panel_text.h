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

namespace tc {

// What a control does, in clinical words, when the pointer rests on it. `tipped(ImGui::X(...),
// text)` keeps the control's return value (the control is drawn before the tip is asked for).
inline bool tipped(bool result, const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
  return result;
}

}  // namespace tc
