#pragma once
// Resource limits applied by every reader before it allocates from a file's claims.
#include <cstdint>
#include <string>

namespace tc {

struct LoadLimits {
  // Largest buffer a single file may make us allocate; default: physical memory.
  std::uint64_t maxBytes = physicalMemoryBytes();
  // Largest decompressed/compressed ratio accepted from zlib data (zlib's own bound is ~1032).
  std::uint64_t maxInflateRatio = 1100;

  static std::uint64_t physicalMemoryBytes();
};

// Throws InputError "<file>: <what> claims N bytes, more than ..." when bytes exceeds the cap.
void checkAllocation(const LoadLimits& limits, std::uint64_t bytes, const std::string& file,
                     const std::string& what);

// a * b, throwing InputError on 64-bit overflow (header claims are untrusted).
std::uint64_t checkedMul(std::uint64_t a, std::uint64_t b, const std::string& file,
                         const std::string& what);

}  // namespace tc
