#pragma once
// Facts about this machine and build, for benchmark reports.
#include <string>

#include <nlohmann/json.hpp>

namespace tc {

double peakResidentMb();                   // VmHWM of this process since the last reset
void resetPeakResident();                  // VmHWM := current resident size (Linux >= 4.0)
nlohmann::ordered_json machineDescription();  // cpu model, cores, compiler, build type
std::string sourceCommit();                // git HEAD of the source tree, or "unknown"

}  // namespace tc
