#include "system_info.h"

#include <malloc.h>

#include <cstdio>
#include <fstream>
#include <thread>

namespace tc {

double peakResidentMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void resetPeakResident() {
  // Freed heap memory goes back to the system first (glibc keeps it mapped otherwise, so an
  // earlier, bigger configuration would count against this one); then "5" resets the peak
  // resident set size to the current one (proc(5), clear_refs). Ignored where the kernel does
  // not offer it, and the peak is then the process's.
  ::malloc_trim(0);
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

nlohmann::ordered_json machineDescription() {
  std::string cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return {{"cpu", cpu},
          {"cores", std::thread::hardware_concurrency()},
          {"compiler", std::string("g++ ") + __VERSION__},
          {"build_type", TUBECAST_BUILD_TYPE}};
}

std::string sourceCommit() {
  const std::string cmd = std::string("git -C '") + TUBECAST_SOURCE_DIR + "' rev-parse HEAD 2>/dev/null";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  char buf[64] = {};
  const bool ok = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  std::string s = ok ? buf : "unknown";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

}  // namespace tc
