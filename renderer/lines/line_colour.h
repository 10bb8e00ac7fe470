#pragma once
// How flow lines are coloured: by speed on a scale, or by the line's class. A segment carries
// one value at each end (its speed in mm/s, or its line's class), and a pixel's colour is the
// blend of the two ends' colours.
#include "model/flow/flow_lines.h"

namespace tc {

enum class LineColour { Speed, Class };

// The colour of a speed on the scale [0, top]: dark blue through cyan and yellow to red.
void speedColour(double fraction, float rgb[3]);
// Vortex red, laminar green (the paper's figure 2).
void classColour(FlowClass c, float rgb[3]);

struct LineColouring {
  LineColour by = LineColour::Speed;
  double speedTopMmS = 1;  // the top of the speed scale

  // The value of point i of line l: its speed, or its line's class.
  float valueOf(const FlowLines& lines, std::size_t l, std::size_t i) const {
    return by == LineColour::Class ? static_cast<float>(static_cast<int>(lines.lineClass[l])) : lines.speedMmS[i];
  }
  void rgb(float value, float out[3]) const {
    if (by == LineColour::Class) classColour(static_cast<FlowClass>(static_cast<int>(value)), out);
    else speedColour(value / speedTopMmS, out);
  }
};

}  // namespace tc
