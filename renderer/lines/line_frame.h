#pragma once
// The lines into the frame cast with their depths as ray ends (section 2.1 of the loopback
// paper): the display then shows what each ray sampled in front of its line over the line, by
// the samples' opacity (renderer/display.h), or the lines on top (`inFront`: as in front of a
// MIP, the option the paper's radiologist asked to keep).
#include "renderer/frame.h"
#include "renderer/lines/line_image.h"

namespace tc {

void attachLines(const LineImage& lines, bool inFront, Frame& frame);

}  // namespace tc
