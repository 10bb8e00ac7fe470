#pragma once
// A 5x7 pixel font for the labels drawn into pictures without a GL context: digits, capitals
// (other lower-case letters are drawn as capitals; 'm' and 'x' have their own), ' ' and
// . - / _ : , ( ) + = %. Characters it lacks are left blank.
#include <cstdint>
#include <string_view>

namespace tc {

// Calls set(x, y) for every lit pixel of `text` at (x0, y0) (top-left), each font pixel drawn
// as scale x scale pixels, one font column between characters.
template <class Set>
void drawText(std::string_view text, int x0, int y0, int scale, Set&& set);

// The seven rows of a glyph, the leftmost column in bit 4; null if the font lacks it.
const std::uint8_t* glyphRows(char c);

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;

inline int textWidth(std::string_view text, int scale) { return static_cast<int>(text.size()) * (kGlyphWidth + 1) * scale - scale; }

template <class Set>
void drawText(std::string_view text, int x0, int y0, int scale, Set&& set) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::uint8_t* rows = glyphRows(text[i]);
    if (!rows) continue;
    const int cx = x0 + static_cast<int>(i) * (kGlyphWidth + 1) * scale;
    for (int r = 0; r < kGlyphHeight; ++r)
      for (int c = 0; c < kGlyphWidth; ++c)
        if (rows[r] >> (kGlyphWidth - 1 - c) & 1)
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) set(cx + c * scale + dx, y0 + r * scale + dy);
  }
}

}  // namespace tc
