// The window's file browser: folders and files of one folder at a time, and a DICOM folder's
// series to choose from (description, modality, size). A choice fills the Open fields.
#include <filesystem>

#include <imgui.h>

#include "model/io/volume_io.h"
#include "panel_text.h"
#include "viewer_window.h"

namespace tc {

// From the folder of the volume field's file, else the last folder browsed, else here.
void Viewer::openBrowser() {
  browser_.open = true;
  const std::string fromField = std::filesystem::path(volumeField_).parent_path().string();
  browseTo(!fromField.empty() ? fromField : browser_.dir);
}

void Viewer::browseTo(const std::string& dir) {
  std::error_code ec;
  browser_.dir = std::filesystem::weakly_canonical(dir.empty() ? "." : dir, ec).string();
  if (ec) browser_.dir = dir;
  browser_.entries = listFolder(browser_.dir, browser_.error);
  browser_.series.clear();
  browser_.seriesScanned = false;
  browser_.logPositions = options_.logEvents ? 2 : 0;
  log("browsing " + browser_.dir);
}

void Viewer::fileBrowser() {
  if (!browser_.open) return;
  ImGui::SetNextWindowSize(ImVec2(520, 440), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Open a file", &browser_.open)) {
    ImGui::End();
    return;
  }
  ImGui::TextWrapped("%s", browser_.dir.c_str());
  if (ImGui::Button("Up")) browseTo(std::filesystem::path(browser_.dir).parent_path().string());
  ImGui::SameLine();
  if (tipped(ImGui::Button("DICOM series here"), "Read the headers of this folder's DICOM files and list their series to choose one"))
    browser_.series = listDicomSeries(browser_.dir), browser_.seriesScanned = true;
  ImGui::SameLine();
  if (tipped(ImGui::Button("Open this folder"), "Open the folder as a DICOM volume (its largest series)")) chooseFile(browser_.dir, "");
  if (!browser_.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", browser_.error.c_str());
  if (browser_.seriesScanned) seriesList();
  const bool logNow = browser_.logPositions == 1;
  if (browser_.logPositions > 0) --browser_.logPositions;
  ImGui::BeginChild("##entries");
  std::string enter, pick;
  for (const FolderEntry& e : browser_.entries) {
    const std::string label = e.folder ? e.name + "/" : e.name + "  (" + sizeText(e.bytes) + ")";
    if (ImGui::Selectable(label.c_str())) (e.folder ? enter : pick) = (std::filesystem::path(browser_.dir) / e.name).string();
    if (logNow) {
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      log("browser entry '" + e.name + "' at " + std::to_string(static_cast<int>(0.5f * (a.x + b.x))) + "," + std::to_string(static_cast<int>(0.5f * (a.y + b.y))));
    }
  }
  ImGui::EndChild();
  ImGui::End();
  if (!enter.empty()) browseTo(enter);
  if (!pick.empty()) chooseFile(pick, "");
}

void Viewer::seriesList() {
  if (browser_.series.empty()) {
    ImGui::TextDisabled("no DICOM series in this folder");
    return;
  }
  if (!ImGui::BeginTable("##series", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("series");
  ImGui::TableSetupColumn("modality");
  ImGui::TableSetupColumn("size");
  ImGui::TableHeadersRow();
  std::string chosen;
  for (const DicomSeries& s : browser_.series) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const std::string label = (s.description.empty() ? s.uid : s.description) + "##" + s.uid;
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_SpanAllColumns)) chosen = s.uid;
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(s.modality.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%d x %d x %d", s.columns, s.rows, s.slices);
  }
  ImGui::EndTable();
  if (!chosen.empty()) chooseFile(browser_.dir, chosen);
}

// A tree goes to the tubes field, anything else (a folder too) to the volume field; then Open.
void Viewer::chooseFile(const std::string& path, const std::string& series) {
  const bool tree = isTreeFile(path);
  std::snprintf(tree ? tubesField_ : volumeField_, sizeof volumeField_, "%s", path.c_str());
  if (!tree) {
    dicomSeries_ = series;
    dicomSeriesDir_ = series.empty() ? "" : path;
  }
  browser_.open = false;
  log("chose " + path + (series.empty() ? "" : " series " + series));
}

}  // namespace tc
