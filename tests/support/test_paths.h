#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace tc::test {

inline std::string dataPath(const std::string& relative) { return std::string(TUBECAST_SHARED_DATA) + "/" + relative; }

// A fresh folder under the system temp dir, unique per test.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tubecast-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace tc::test
