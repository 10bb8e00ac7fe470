#include "reformat_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "renderer/annotations.h"
#include "renderer/glyphs.h"

namespace tc {

namespace {

struct Rgb {
  std::uint8_t r, g, b;
};
constexpr Rgb kPath{255, 210, 0}, kCursor{60, 220, 90}, kLumen{255, 60, 60}, kWhite{255, 255, 255}, kShadow{0, 0, 0};

class Canvas {
 public:
  explicit Canvas(Picture& p) : p_(p) {}
  void blend(int x, int y, Rgb c, double alpha = 1.0) {
    if (x < 0 || y < 0 || x >= p_.width || y >= p_.height) return;
    std::uint8_t* px = &p_.rgb[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(p_.width) + static_cast<std::size_t>(x))];
    const Rgb from{px[0], px[1], px[2]};
    px[0] = static_cast<std::uint8_t>(std::lround(from.r + alpha * (c.r - from.r)));
    px[1] = static_cast<std::uint8_t>(std::lround(from.g + alpha * (c.g - from.g)));
    px[2] = static_cast<std::uint8_t>(std::lround(from.b + alpha * (c.b - from.b)));
  }
  void line(glm::dvec2 a, glm::dvec2 b, Rgb c, double alpha = 1.0) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))));
    if (n > 20000) return;  // far off the picture
    for (int i = 0; i <= n; ++i) {
      const glm::dvec2 q = a + (static_cast<double>(i) / n) * (b - a);
      blend(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)), c, alpha);
    }
  }
  void text(const std::string& s, int x, int y, int scale) {
    drawText(s, x + 1, y + 1, scale, [&](int px, int py) { blend(px, py, kShadow); });
    drawText(s, x, y, scale, [&](int px, int py) { blend(px, py, kWhite); });
  }
  int width() const { return p_.width; }
  int height() const { return p_.height; }

 private:
  Picture& p_;
};

bool isPlane(ReformatView v) { return v == ReformatView::Cross || v == ReformatView::Axial || v == ReformatView::Coronal || v == ReformatView::Sagittal; }

void drawPath(Canvas& c, const ReformatLayout& l) {
  for (std::size_t i = 0; i + 1 < l.pathPixels.size(); ++i) c.line(l.pathPixels[i], l.pathPixels[i + 1], kPath, 0.45);
}

// A tick across a CPR at the cursor, or a crosshair through it in a plane, leaving the vessel free.
void drawCursor(Canvas& c, const ReformatLayout& l) {
  const glm::dvec2 p = l.cursorPixel;
  const double gap = 12, reach = isPlane(l.view) ? 1e4 : 40;
  const auto seg = [&](glm::dvec2 dir) {
    const glm::dvec2 a = p + gap * dir, b = p + std::min(reach, static_cast<double>(c.width() + c.height())) * dir;
    c.line(a, b, kCursor, 0.8);
  };
  seg({1, 0}), seg({-1, 0});
  if (isPlane(l.view)) seg({0, 1}), seg({0, -1});
}

void drawLumen(Canvas& c, const ReformatLayout& l, const std::vector<std::optional<glm::dvec3>>& hits) {
  std::vector<glm::dvec2> ring;
  for (const auto& h : hits)
    if (h) ring.push_back(planePixel(l, *h));
  for (std::size_t i = 0; i < ring.size(); ++i) c.line(ring[i], ring[(i + 1) % ring.size()], kLumen);
}

void drawLabels(Canvas& c, const ReformatLayout& l) {
  const int s = 2, h = kGlyphHeight * s, w = kGlyphWidth * s;
  const auto letter = [](const glm::dvec3& d) { return std::string(1, orientationLetter(d)); };
  c.text(letter(l.rightWorld), c.width() - w - 4, c.height() / 2 - h / 2, s);
  c.text(letter(-l.rightWorld), 4, c.height() / 2 - h / 2, s);
  c.text(letter(-l.downWorld), c.width() / 2 - w / 2, 4, s);
  c.text(letter(l.downWorld), c.width() / 2 - w / 2, c.height() - h - 4, s);
}

// The longest of 1, 2, 5 x 10^k mm that fits in a quarter of the picture's width.
void drawScaleBar(Canvas& c, const ReformatLayout& l) {
  const double limit = 0.25 * c.width() * l.pixelMm;
  double bar = 0.1;
  for (double decade = 0.1; decade < 1e5; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= limit) bar = m * decade;
  const int px = static_cast<int>(std::lround(bar / l.pixelMm)), x0 = 12, y0 = c.height() - 14;
  for (int t = 0; t < 3; ++t) c.line({x0, y0 + t}, {x0 + px, y0 + t}, kWhite);
  char label[32];
  std::snprintf(label, sizeof label, bar < 1 ? "%.1f mm" : "%.0f mm", bar);
  c.text(label, x0, y0 - 18, 2);
}

}  // namespace

char orientationLetter(const glm::dvec3& d) {
  const std::string letters = directionLetters(d);
  return letters.empty() ? 'S' : letters[0];
}

WindowLevel defaultWindow(const Volume& volume, const VesselPath& path) {
  std::vector<double> blood;
  for (const PathSample& p : path.samples) blood.push_back(volume.sampleValue(volume.indexFromWorld(p.positionMm)));
  std::nth_element(blood.begin(), blood.begin() + static_cast<std::ptrdiff_t>(blood.size() / 2), blood.end());
  const double lo = volumePercentile(volume, 0.5);
  return blood.empty() ? WindowLevel{lo, volume.valueMax() > lo ? volume.valueMax() : lo + 1} : defaultWindow(lo, blood[blood.size() / 2]);
}

WindowLevel defaultWindow(double backgroundValue, double bloodValue) {
  const double hi = 1.25 * bloodValue;
  return {backgroundValue, hi > backgroundValue ? hi : backgroundValue + 1};
}

void drawReformat(const ReformatImage& image, const ReformatLayout& layout, const WindowLevel& window, const ReformatOverlays& overlays,
                  Picture& out) {
  out.width = image.width, out.height = image.height;
  out.rgb.assign(3 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height), 0);
  const double scale = 255.0 / (window.hi - window.lo);
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    const float v = image.values[i];
    const auto g = std::isnan(v) ? std::uint8_t{0} : static_cast<std::uint8_t>(std::clamp((v - window.lo) * scale, 0.0, 255.0) + 0.5);
    out.rgb[3 * i] = out.rgb[3 * i + 1] = out.rgb[3 * i + 2] = g;
    if (overlays.colours && !std::isnan(v)) {
      const Rgba c = overlays.colours->classify(v);
      const auto mix = [&](float channel) { return static_cast<std::uint8_t>(std::lround(g + c.a * (255.0f * channel - g))); };
      out.rgb[3 * i] = mix(c.r), out.rgb[3 * i + 1] = mix(c.g), out.rgb[3 * i + 2] = mix(c.b);
    }
  }
  Canvas c(out);
  if (overlays.path && !isPlane(layout.view)) drawPath(c, layout);
  if (!overlays.lumenHits.empty()) drawLumen(c, layout, overlays.lumenHits);
  if (overlays.cursor) drawCursor(c, layout);
  if (overlays.labels) drawLabels(c, layout);
  if (overlays.scaleBar) drawScaleBar(c, layout);
}

}  // namespace tc
