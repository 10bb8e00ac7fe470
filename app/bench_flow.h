#pragma once
// Flow in the benchmark: the integrator's error against its step (solid-body rotation, whose
// circles must close), 10,000 particles advanced and their trails rebuilt per frame on the flow
// phantom, their lines drawn, and the composited frame (the TMIP's DVR with loopback plus the
// lines) at 500x500, on the phantom and the real carotid.
#include <string>

#include <nlohmann/json.hpp>

namespace tc {

nlohmann::ordered_json runFlowBench(const std::string& dataDir, int particles, int threads, int repeats);

}  // namespace tc
