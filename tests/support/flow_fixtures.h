#pragma once
// The flow phantom as every flow test and benchmark uses it: its inflow following the real inlet
// waveform in ../shared/data/flow4d-inlet-profiles, made once per process.
#include "model/flow/flow_phantom.h"
#include "model/flow/velocity_io.h"
#include "test_paths.h"

namespace tc::test {

inline const FlowPhantom& flowPhantom() {
  static const FlowPhantom p = [] {
    FlowPhantomOptions o;
    o.inletMeanMS = readInletWaveform(dataPath("flow4d-inlet-profiles"));
    return makeFlowPhantom(o);
  }();
  return p;
}

}  // namespace tc::test
