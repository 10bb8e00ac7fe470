#pragma once
// The panel's rendering controls (ImGui): the compositing mode and its parameters, loopback
// culling, and the transfer-function editor over the global and the vessels' histograms.
// Each returns true when it changed something (the caller re-renders) and fills `event` with
// a line for --log-events when an edit is complete.
#include <string>

#include "model/transfer_function.h"
#include "model/vessel_histogram.h"
#include "model/volume.h"
#include "renderer/modes/render_mode.h"

namespace tc {

bool modeControls(ModeSettings& mode, const Volume& volume, bool blockPath, std::string& event);

struct TransferEditorState {
  int selected = -1;        // control point or widget being edited
  int dragging = -1;        // control point under the mouse drag
  bool logScale = true;     // histograms drawn on a log scale
};

// `tf` is edited in place. The histograms share the volume's value range.
bool transferFunctionEditor(TransferFunction& tf, const Histogram& global, const Histogram& local, TransferEditorState& st,
                            std::string& event);

}  // namespace tc
