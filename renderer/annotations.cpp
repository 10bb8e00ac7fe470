#include "renderer/annotations.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>

#include "renderer/glyphs.h"

namespace tc {

namespace {

struct ScreenAxes {
  glm::dvec3 right, up;
};
ScreenAxes screenAxes(const Camera& c) {
  const glm::dvec3 f = c.forward();
  const glm::dvec3 right = glm::normalize(glm::cross(f, c.viewUp));
  return {right, glm::cross(right, f)};
}

char axisLetter(int axis, double sign) {
  static constexpr char kPlus[3] = {'L', 'P', 'S'}, kMinus[3] = {'R', 'A', 'I'};
  return sign > 0 ? kPlus[axis] : kMinus[axis];
}

// An RGB picture with bounds-checked pixels.
struct Picture {
  std::vector<std::uint8_t>& rgb;
  int w, h;
  void set(int x, int y, const std::uint8_t c[3]) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x))];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  // Text with a one-pixel dark shadow, so it reads over bright vessels too.
  void text(const std::string& s, int x, int y, int scale) {
    static constexpr std::uint8_t kShadow[3] = {0, 0, 0}, kText[3] = {255, 240, 160};
    drawText(s, x + 1, y + 1, scale, [&](int px, int py) { set(px, py, kShadow); });
    drawText(s, x, y, scale, [&](int px, int py) { set(px, py, kText); });
  }
  void line(glm::dvec2 a, glm::dvec2 b, const std::uint8_t c[3]) {
    const int n = static_cast<int>(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))) + 1;
    for (int k = 0; k <= n; ++k) {
      const glm::dvec2 p = a + (b - a) * (static_cast<double>(k) / n);
      set(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)), c);
    }
  }
};

}  // namespace

std::string directionLetters(const glm::dvec3& v) {
  const double len = glm::length(v);
  if (!(len > 0)) return "";
  const glm::dvec3 u = v / len;
  int order[3] = {0, 1, 2};
  std::stable_sort(order, order + 3, [&](int a, int b) { return std::abs(u[a]) > std::abs(u[b]); });  // ties: x, then y
  std::string s(1, axisLetter(order[0], u[order[0]]));
  if (std::abs(u[order[1]]) > std::sin(22.5 * M_PI / 180.0)) s += axisLetter(order[1], u[order[1]]);
  return s;
}

EdgeLabels edgeLabels(const Camera& c) {
  const ScreenAxes a = screenAxes(c);
  return {directionLetters(-a.right), directionLetters(a.right), directionLetters(a.up), directionLetters(-a.up)};
}

AxisMarker axisMarker(const Camera& c) {
  const ScreenAxes a = screenAxes(c);
  const auto onScreen = [&](const glm::dvec3& axis) { return glm::dvec2(glm::dot(axis, a.right), -glm::dot(axis, a.up)); };
  return {onScreen({1, 0, 0}), onScreen({0, 1, 0}), onScreen({0, 0, 1})};
}

ScaleBar scaleBar(const Camera& c, int targetPx) {
  ScaleBar bar;
  const double mmPerPx = c.pixelSizeAtFocalMm();
  if (!(mmPerPx > 0) || !std::isfinite(mmPerPx) || targetPx <= 0) return bar;
  const double want = mmPerPx * targetPx;
  const double decade = std::pow(10.0, std::floor(std::log10(want)));
  double length = decade;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade <= want) length = m * decade;
  bar.lengthMm = length;
  bar.lengthPx = static_cast<int>(std::lround(length / mmPerPx));
  char text[32];
  std::snprintf(text, sizeof text, "%g mm", length);
  bar.label = text;
  return bar;
}

void depthLegendColour(const DisplayOptions& d, double fraction, float rgb[3]) {
  DisplayOptions o = d;
  o.highlightVesselId = -1;
  o.depthCue = true;
  const float white = static_cast<float>(o.level + 0.5 * o.window);
  displayPixel(white, static_cast<float>(o.depthNearMm + fraction * (o.depthFarMm - o.depthNearMm)), -1, o, rgb);
}

std::string selectionNoteText(double margin, double extraMarginMm) {
  char text[96];
  if (extraMarginMm > 0) std::snprintf(text, sizeof text, "image inside the vessels x %.2f + %.2g mm only", margin, extraMarginMm);
  else std::snprintf(text, sizeof text, "image inside the vessels x %.2f only", margin);
  return text;
}

void burnAnnotations(std::vector<std::uint8_t>& rgb, const Camera& c, const DisplayOptions& d, const std::vector<std::string>& lines) {
  Picture pic{rgb, c.width, c.height};
  const int scale = std::clamp(std::min(c.width, c.height) / 250, 1, 4);
  const int gh = kGlyphHeight * scale, pad = 4 * scale;
  const EdgeLabels e = edgeLabels(c);
  pic.text(e.top, (c.width - textWidth(e.top, scale)) / 2, pad, scale);
  pic.text(e.bottom, (c.width - textWidth(e.bottom, scale)) / 2, c.height - pad - gh, scale);
  pic.text(e.left, pad, (c.height - gh) / 2, scale);
  pic.text(e.right, c.width - pad - textWidth(e.right, scale), (c.height - gh) / 2, scale);
  // The text lines, top left, below the row of the top label, in capitals (the font's 'm' is
  // for the unit).
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string upper = lines[i];
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    pic.text(upper, pad, pad + static_cast<int>(i + 1) * (gh + 2 * scale), scale);
  }

  // The scale bar, bottom left, with end ticks.
  static constexpr std::uint8_t kBar[3] = {255, 240, 160};
  const ScaleBar bar = scaleBar(c, c.width / 5);
  if (bar.lengthPx > 0) {
    const int y = c.height - pad - gh - 3 * scale;
    for (int t = 0; t < scale; ++t) pic.line({pad, y + t}, {pad + bar.lengthPx, y + t}, kBar);
    pic.line({pad, y - 2 * scale}, {pad, y + scale}, kBar);
    pic.line({pad + bar.lengthPx, y - 2 * scale}, {pad + bar.lengthPx, y + scale}, kBar);
    pic.text(bar.label, pad, y + 2 * scale, scale);
  }
  // The orientation marker, bottom right: three arms with their letters.
  const AxisMarker m = axisMarker(c);
  const double arm = 12.0 * scale;
  const glm::dvec2 centre(c.width - pad - arm - textWidth("S", scale), c.height - pad - gh - arm - 6 * scale);
  const std::pair<glm::dvec2, const char*> arms[3] = {{m.left, "L"}, {m.posterior, "P"}, {m.superior, "S"}};
  static constexpr std::uint8_t kArm[3][3] = {{255, 110, 90}, {110, 220, 110}, {120, 160, 255}};
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 tip = centre + arm * arms[k].first;
    pic.line(centre, tip, kArm[k]);
    if (glm::length(arms[k].first) > 0.3) pic.text(arms[k].second, static_cast<int>(tip.x) - 2 * scale, static_cast<int>(tip.y) - 3 * scale, scale);
  }
  // The depth legend, upper right (clear of the right edge's letter): near at the top (warm) to
  // far (cool).
  if (d.depthCue) {
    const int x = c.width - pad - 6 * scale, top = c.height / 10, len = c.height / 3;
    for (int k = 0; k < len; ++k) {
      float col[3];
      depthLegendColour(d, static_cast<double>(k) / std::max(1, len - 1), col);
      const std::uint8_t px[3] = {static_cast<std::uint8_t>(255 * col[0]), static_cast<std::uint8_t>(255 * col[1]), static_cast<std::uint8_t>(255 * col[2])};
      for (int t = 0; t < 5 * scale; ++t) pic.set(x + t, top + k, px);
    }
    char near[32], far[32];
    std::snprintf(near, sizeof near, "%.0f mm", d.depthNearMm);
    std::snprintf(far, sizeof far, "%.0f mm", d.depthFarMm);
    pic.text(near, x - textWidth(near, scale) - 2 * scale, top, scale);
    pic.text(far, x - textWidth(far, scale) - 2 * scale, top + len - gh, scale);
  }
}

}  // namespace tc
