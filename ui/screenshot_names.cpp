#include "screenshot_names.h"

#include <filesystem>

namespace tc {

std::string nextFreeShotBase(const std::string& dir, const std::string& prefix, int& after) {
  std::error_code ec;
  for (;;) {
    const std::string base = dir + "/" + prefix + std::to_string(++after);
    bool taken = false;
    for (const char* suffix : {".png", "-depth.exr", "-ids.tif"}) taken = taken || std::filesystem::exists(base + suffix, ec);
    if (!taken) return base;
  }
}

}  // namespace tc
