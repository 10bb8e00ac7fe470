#pragma once
// Resource limits applied by every reader before it allocates from a file's claims.
#include <cstdint>
#include <string>

namespace tc {

struct LoadLimits {
  // Largest buffer a single file may make us allocate; default: the process-wide cap below.
  std::uint64_t maxBytes = defaultMaxBytes();
  // Largest decompressed/compressed ratio accepted from zlib data (zlib's own bound is ~1032).
  std::uint64_t maxInflateRatio = 1100;

  static std::uint64_t physicalMemoryBytes();
  // The memory cap every LoadLimits starts from: physical memory unless set (tubecast
  // --memory-limit, or the TUBECAST_MEMORY_LIMIT environment variable).
  static std::uint64_t defaultMaxBytes();
  static void setDefaultMaxBytes(std::uint64_t bytes);
};

// "4G", "512M", "1.5g", "800k", "1000000" (bytes); throws InputError naming `what`.
std::uint64_t parseByteSize(const std::string& text, const std::string& what);

// Throws InputError "<file>: <what> claims N bytes, more than ..." when bytes exceeds the cap.
void checkAllocation(const LoadLimits& limits, std::uint64_t bytes, const std::string& file,
                     const std::string& what);

// a * b, throwing InputError on 64-bit overflow (header claims are untrusted).
std::uint64_t checkedMul(std::uint64_t a, std::uint64_t b, const std::string& file,
                         const std::string& what);

}  // namespace tc
