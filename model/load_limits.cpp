#include "load_limits.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "input_error.h"

namespace tc {

std::uint64_t LoadLimits::physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return std::uint64_t{8} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
}

namespace {
std::atomic<std::uint64_t>& defaultCap() {
  static std::atomic<std::uint64_t> cap{[] {
    const char* env = std::getenv("TUBECAST_MEMORY_LIMIT");
    if (env && *env) {
      try {
        return parseByteSize(env, "TUBECAST_MEMORY_LIMIT");
      } catch (const InputError& e) {
        std::fprintf(stderr, "tubecast: warning: %s; using physical memory\n", e.what());
      }
    }
    return LoadLimits::physicalMemoryBytes();
  }()};
  return cap;
}
}  // namespace

std::uint64_t LoadLimits::defaultMaxBytes() { return defaultCap().load(); }
void LoadLimits::setDefaultMaxBytes(std::uint64_t bytes) { defaultCap().store(bytes); }

std::uint64_t parseByteSize(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  std::string unit(end ? end : "");
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit.size() == 2 && unit[1] == 'b') unit.resize(1);  // "4GB"
  double scale = 0;
  if (unit.empty() || unit == "b") scale = 1;
  else if (unit == "k") scale = 1024.0;
  else if (unit == "m") scale = 1024.0 * 1024;
  else if (unit == "g") scale = 1024.0 * 1024 * 1024;
  else if (unit == "t") scale = 1024.0 * 1024 * 1024 * 1024;
  const double bytes = number * scale;
  if (end == text.c_str() || scale == 0 || !(bytes >= 1) || bytes > 1.8e19)
    throw InputError(what + ": '" + text.substr(0, 40) + "', expected a size such as 4G, 512M or 800k");
  return static_cast<std::uint64_t>(bytes);
}

void checkAllocation(const LoadLimits& limits, std::uint64_t bytes, const std::string& file,
                     const std::string& what) {
  if (bytes > limits.maxBytes)
    throw InputError(file + ": " + what + " claims " + std::to_string(bytes) +
                     " bytes, more than the memory cap of " + std::to_string(limits.maxBytes) +
                     " bytes (--memory-limit)");
}

std::uint64_t checkedMul(std::uint64_t a, std::uint64_t b, const std::string& file,
                         const std::string& what) {
  std::uint64_t product = 0;
  if (__builtin_mul_overflow(a, b, &product))
    throw InputError(file + ": " + what + " overflows 64 bits");
  return product;
}

}  // namespace tc
