#include "renderer/lines/line_frame.h"

#include <stdexcept>

namespace tc {

void attachLines(const LineImage& lines, bool inFront, Frame& frame) {
  if (lines.width != frame.width || lines.height != frame.height) throw std::invalid_argument("attachLines: the line image and the frame differ in size");
  frame.lines.assign(4 * lines.depthMm.size(), 0.0f);
  for (std::size_t i = 0; i < lines.depthMm.size(); ++i) {
    if (!lines.covered(i)) continue;
    for (int k = 0; k < 3; ++k) frame.lines[4 * i + static_cast<std::size_t>(k)] = lines.rgb[3 * i + static_cast<std::size_t>(k)];
    frame.lines[4 * i + 3] = 1.0f;
  }
  frame.linesInFront = inFront;
}

}  // namespace tc
