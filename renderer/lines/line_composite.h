#pragma once
// The displayed volume over the lines (section 2.1 of the loopback paper): the casts stopped
// each ray at its line's depth, so what they show lies in front of the line and covers it by
// its opacity. A colour frame's opacity is its alpha; a MIP or CVP frame's is its displayed
// grey (bright tissue hides the line, dark lets it through). `inFront` draws the lines over
// the picture instead, as in front of a MIP (the option the paper's radiologist asked for).
#include <cstdint>
#include <vector>

#include "renderer/display.h"
#include "renderer/frame.h"
#include "renderer/lines/line_image.h"

namespace tc {

void compositeLines(std::vector<std::uint8_t>& rgb, const Frame& frame, const DisplayOptions& display, const LineImage& lines, bool inFront);

}  // namespace tc
