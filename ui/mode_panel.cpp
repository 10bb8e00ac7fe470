#include "mode_panel.h"
#include "panel_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace tc {

namespace {
std::string formatted(const char* fmt, double v) {
  char line[96];
  std::snprintf(line, sizeof line, fmt, v);
  return line;
}
}  // namespace

bool modeControls(ModeSettings& m, const Volume& volume, bool blockPath, std::string& event) {
  bool changed = false;
  int mode = static_cast<int>(m.compositing);
  if (tipped(ImGui::Combo("rendering (M)", &mode, "MIP\0closest vessel (CVP)\0DVR\0MIDA\0opacity peeling\0"), "MIP: the brightest value on each ray. CVP: the first value above a threshold (closest vessel). DVR: the transfer function's colours and opacities blended. MIDA: between DVR and MIP, keeps the brightest structures visible through others. Opacity peeling: removes the first layers to see behind them")) {
    m.compositing = static_cast<Compositing>(mode);
    event = std::string("mode ") + compositingName(m.compositing);
    changed = true;
  }
  const auto slider = [&](const char* label, double& value, float lo, float hi, const char* fmt, const char* logFmt, const char* tip) {
    float f = static_cast<float>(value);
    if (tipped(ImGui::SliderFloat(label, &f, lo, hi, fmt), tip)) {
      value = f;
      changed = true;
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) event = formatted(logFmt, value);
  };
  switch (m.compositing) {
    case Compositing::Cvp: {
      slider("threshold", m.cvpFraction, 0.0f, 1.0f, "%.2f of range", "cvp threshold %.2f",
             "Closest vessel projection shows, on each ray, the first value above this fraction of the range: the nearest contrast-filled vessel, not the brightest");
      m.cvpThreshold = std::nan("");
      ImGui::TextDisabled("= %.1f (data units)", volume.valueMin() + m.cvpFraction * (volume.valueMax() - volume.valueMin()));
      break;
    }
    case Compositing::Mida: slider("gamma", m.midaGamma, -1.0f, 1.0f, "%.2f (-1 DVR, 0 MIDA, 1 MIP)", "mida gamma %.2f",
                                          "From -1 (DVR: structures occlude what is behind) through 0 (MIDA) to 1 (MIP: only the brightest value counts)"); break;
    case Compositing::Peel: {
      if (tipped(ImGui::SliderInt("layers peeled", &m.peelLayers, 0, 8), "Opacity peeling: how many front layers to remove, to see what lies behind them")) changed = true;
      if (ImGui::IsItemDeactivatedAfterEdit()) event = "peel layers " + std::to_string(m.peelLayers);
      slider("layer rise", m.peelRise, 0.0f, 1.0f, "%.2f opacity", "peel rise %.2f", "A layer starts where the accumulated opacity rises past this");
      slider("layer fall", m.peelFall, 0.0f, 1.0f, "%.2f opacity", "peel fall %.2f", "A layer ends where the opacity of a sample falls below this");
      m.peelFall = std::min(m.peelFall, m.peelRise);
      break;
    }
    default: break;
  }
  if (compositesColour(m.compositing)) {
    if (tipped(ImGui::Checkbox("shading", &m.shading), "Light the surfaces by their gradient, so shape and depth read better")) changed = true, event = m.shading ? "shading on" : "shading off";
    ImGui::SameLine();
    const bool twoD = m.transferFunction && m.transferFunction->kind == TransferFunction::Kind::TwoD;
    ImGui::BeginDisabled(twoD);
    if (tipped(ImGui::Checkbox("pre-integrated", &m.preIntegrated), "Blend between samples exactly: fewer rings and gaps at a larger step")) changed = true, event = m.preIntegrated ? "pre-integration on" : "pre-integration off";
    ImGui::EndDisabled();
    if (twoD) m.preIntegrated = false;
    slider("early termination", m.earlyTermination, 0.5f, 1.0f, "%.3f", "early termination %.3f",
           "A ray stops once this much opacity has gathered: what lies behind is hidden anyway, so stopping saves time");
  }
  if (tipped(ImGui::Checkbox("loopback front-face culling (L)", &m.loopback.enabled), "Cut away the near vessel wall so the inside of the lumen (and the blood flow there) can be seen")) {
    changed = true;
    event = m.loopback.enabled ? "loopback on" : "loopback off";
  }
  if (m.loopback.enabled) {
    const double diagonal = glm::length(volume.spacingMm);
    if (std::isnan(m.loopback.distanceMm)) m.loopback.distanceMm = diagonal;
    slider("loopback distance", m.loopback.distanceMm, 0.0f, static_cast<float>(10 * diagonal), "%.2f mm", "loopback distance %.2f",
           "How much of the vessel before its back wall is kept: larger shows more of the lumen");
    slider("min thickness", m.loopback.minThicknessMm, 0.0f, static_cast<float>(4 * diagonal), "%.2f mm", "loopback min thickness %.2f",
           "Structures thinner than this along the ray are passed over, so a thin front vessel does not count as the wall");
    if (blockPath && !m.loopback.mask) {
      if (std::isnan(m.loopback.thresholdValue)) {
        ImGui::TextDisabled("mask: the volume's median");
        ImGui::SameLine();
        if (ImGui::SmallButton("set")) m.loopback.thresholdValue = 0.5 * (volume.valueMin() + volume.valueMax()), changed = true;
      } else {
        slider("mask threshold", m.loopback.thresholdValue, static_cast<float>(volume.valueMin()), static_cast<float>(volume.valueMax()), "%.1f",
               "loopback threshold %.1f", "Block view: voxels above this value count as the vessel whose near wall is cut away");
        ImGui::SameLine();
        if (ImGui::SmallButton("median")) m.loopback.thresholdValue = std::nan(""), changed = true;
      }
    } else {
      ImGui::TextDisabled(blockPath ? "mask: the given mask volume" : "structure: the vessels' solids");
    }
  }
  return changed;
}

namespace {

// 2D widgets: their boxes as sliders.
bool widgetEditor(TransferFunction& tf, std::string& event) {
  bool changed = false;
  for (std::size_t i = 0; i < tf.widgets.size(); ++i) {
    Widget2D& w = tf.widgets[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("widget %zu (%s)", i, w.shape == WidgetShape::Rectangle ? "rectangle" : "trapezoid");
    float v[2] = {static_cast<float>(w.valueLo), static_cast<float>(w.valueHi)};
    float g[2] = {static_cast<float>(w.gradientLo), static_cast<float>(w.gradientHi)};
    if (ImGui::DragFloat2("value", v, 1.0f)) w.valueLo = v[0], w.valueHi = std::max(v[1], v[0] + 1e-3f), changed = true;
    if (ImGui::DragFloat2("gradient", g, 1.0f)) w.gradientLo = g[0], w.gradientHi = std::max(g[1], g[0] + 1e-3f), changed = true;
    if (w.shape == WidgetShape::Trapezoid) {
      float t[2] = {static_cast<float>(w.topLo), static_cast<float>(w.topHi)};
      if (ImGui::DragFloat2("top", t, 1.0f)) w.topLo = std::clamp<double>(t[0], w.valueLo, w.valueHi), w.topHi = std::clamp<double>(t[1], w.topLo, w.valueHi), changed = true;
    }
    changed |= ImGui::ColorEdit3("colour", w.color.data());
    changed |= ImGui::SliderFloat("opacity", &w.opacity, 0.0f, 1.0f);
    ImGui::PopID();
  }
  if (changed) event = "transfer function edited";
  return changed;
}

// The 1D editor's canvas: where it is on the screen and the value range it spans.
struct Canvas {
  ImVec2 p0, size;
  double lo, hi;
  float xOf(double value) const { return p0.x + static_cast<float>((value - lo) / (hi - lo)) * size.x; }
  float yOf(double opacity) const { return p0.y + size.y - static_cast<float>(opacity) * size.y; }
};

void drawHistogram(const Canvas& cv, const Histogram& h, bool logScale, ImU32 colour) {
  if (h.counts.empty()) return;
  double peak = 0;
  for (double c : h.counts) peak = std::max(peak, logScale ? std::log1p(c) : c);
  if (peak <= 0) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float bw = cv.size.x / static_cast<float>(h.counts.size());
  for (std::size_t k = 0; k < h.counts.size(); ++k) {
    const double c = logScale ? std::log1p(h.counts[k]) : h.counts[k];
    if (c <= 0) continue;
    const float x = cv.p0.x + bw * static_cast<float>(k);
    dl->AddRectFilled(ImVec2(x, cv.yOf(c / peak)), ImVec2(x + std::max(1.0f, bw), cv.p0.y + cv.size.y), colour);
  }
}

void drawCurve(const Canvas& cv, const TransferFunction& tf, int selected) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (std::size_t i = 0; i + 1 < tf.points.size(); ++i)
    dl->AddLine(ImVec2(cv.xOf(tf.points[i].value), cv.yOf(tf.points[i].opacity)),
                ImVec2(cv.xOf(tf.points[i + 1].value), cv.yOf(tf.points[i + 1].opacity)), IM_COL32(255, 255, 255, 230), 1.5f);
  for (std::size_t i = 0; i < tf.points.size(); ++i) {
    const ControlPoint& p = tf.points[i];
    const ImU32 fill = IM_COL32(static_cast<int>(255 * p.color[0]), static_cast<int>(255 * p.color[1]), static_cast<int>(255 * p.color[2]), 255);
    dl->AddCircleFilled(ImVec2(cv.xOf(p.value), cv.yOf(p.opacity)), 5.0f, fill);
    dl->AddCircle(ImVec2(cv.xOf(p.value), cv.yOf(p.opacity)), 5.0f, static_cast<int>(i) == selected ? IM_COL32(255, 255, 0, 255) : IM_COL32(0, 0, 0, 255));
  }
}

// Mouse on the canvas: a click picks a point, a double-click adds one, a drag moves it.
bool editPointsWithMouse(const Canvas& cv, bool hovered, TransferFunction& tf, TransferEditorState& st, std::string& event) {
  bool changed = false;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const double mouseValue = cv.lo + (mouse.x - cv.p0.x) / cv.size.x * (cv.hi - cv.lo);
  const double mouseOpacity = std::clamp(1.0 - (mouse.y - cv.p0.y) / cv.size.y, 0.0, 1.0);
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    st.dragging = -1;
    for (std::size_t i = 0; i < tf.points.size(); ++i)
      if (std::abs(cv.xOf(tf.points[i].value) - mouse.x) < 7 && std::abs(cv.yOf(tf.points[i].opacity) - mouse.y) < 7) st.dragging = st.selected = static_cast<int>(i);
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && st.dragging < 0) {
    ControlPoint p;
    p.value = mouseValue;
    const Rgba c = tf.classify(mouseValue);
    p.color = {c.r, c.g, c.b};
    p.opacity = static_cast<float>(mouseOpacity);
    auto at = std::upper_bound(tf.points.begin(), tf.points.end(), p.value, [](double v, const ControlPoint& q) { return v < q.value; });
    if ((at == tf.points.end() || at->value != p.value) && (at == tf.points.begin() || (at - 1)->value != p.value)) {
      st.selected = static_cast<int>(tf.points.insert(at, p) - tf.points.begin());
      changed = true;
      event = "transfer function point added";
    }
  }
  if (st.dragging >= 0 && ImGui::IsMouseDown(ImGuiMouseButton_Left) && static_cast<std::size_t>(st.dragging) < tf.points.size()) {
    const std::size_t i = static_cast<std::size_t>(st.dragging);
    const double span = cv.hi - cv.lo;
    const double left = i > 0 ? tf.points[i - 1].value + 1e-6 * span : cv.lo - span;
    const double right = i + 1 < tf.points.size() ? tf.points[i + 1].value - 1e-6 * span : cv.hi + span;
    const double v = std::clamp(mouseValue, left, right);
    const auto a = static_cast<float>(mouseOpacity);
    if (v != tf.points[i].value || a != tf.points[i].opacity) tf.points[i].value = v, tf.points[i].opacity = a, changed = true;
  }
  if (st.dragging >= 0 && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    st.dragging = -1;
    event = "transfer function edited";
  }
  return changed;
}

// The selected point's fields, and its deletion.
bool selectedPointControls(const Canvas& cv, TransferFunction& tf, TransferEditorState& st, std::string& event) {
  if (st.selected < 0 || static_cast<std::size_t>(st.selected) >= tf.points.size()) {
    hintText("click a point to edit it; double-click to add one");
    return false;
  }
  bool changed = false;
  ControlPoint& p = tf.points[static_cast<std::size_t>(st.selected)];
  ImGui::Text("point %d", st.selected);
  float value = static_cast<float>(p.value);
  if (ImGui::DragFloat("value", &value, static_cast<float>((cv.hi - cv.lo) / 500))) {
    const std::size_t i = static_cast<std::size_t>(st.selected);
    const double left = i > 0 ? tf.points[i - 1].value : -1e300, right = i + 1 < tf.points.size() ? tf.points[i + 1].value : 1e300;
    if (value > left && value < right) p.value = value, changed = true;
  }
  changed |= ImGui::SliderFloat("opacity", &p.opacity, 0.0f, 1.0f);
  changed |= ImGui::ColorEdit3("colour", p.color.data());
  if (ImGui::IsItemDeactivatedAfterEdit()) event = "transfer function edited";
  if (tf.points.size() > 1 && ImGui::Button("delete point")) {
    tf.points.erase(tf.points.begin() + st.selected);
    st.selected = -1;
    changed = true;
    event = "transfer function point deleted";
  }
  return changed;
}

}  // namespace

bool transferFunctionEditor(TransferFunction& tf, const Histogram& global, const Histogram& local, TransferEditorState& st,
                            std::string& event) {
  if (tf.kind == TransferFunction::Kind::TwoD) return widgetEditor(tf, event);
  // 1D: a canvas with both histograms behind the opacity curve.
  Canvas cv{ImGui::GetCursorScreenPos(), ImVec2(ImGui::GetContentRegionAvail().x, 140.0f), global.lo, std::max(global.hi, global.lo + 1e-9)};
  ImGui::InvisibleButton("tf canvas", cv.size);
  const bool hovered = ImGui::IsItemHovered();
  ImGui::GetWindowDrawList()->AddRectFilled(cv.p0, ImVec2(cv.p0.x + cv.size.x, cv.p0.y + cv.size.y), IM_COL32(25, 25, 30, 255));
  drawHistogram(cv, global, st.logScale, IM_COL32(110, 110, 120, 150));
  drawHistogram(cv, local, st.logScale, IM_COL32(230, 140, 60, 150));
  drawCurve(cv, tf, st.selected);
  bool changed = editPointsWithMouse(cv, hovered, tf, st, event);
  hintText("grey: all voxels; orange: inside the visible vessels");
  tipped(ImGui::Checkbox("log scale", &st.logScale), "Histogram counts on a log scale, so rare values (contrast in small vessels) show");
  changed |= selectedPointControls(cv, tf, st, event);
  return changed;
}

}  // namespace tc
