#include "load_limits.h"

#include <unistd.h>

#include "input_error.h"

namespace tc {

std::uint64_t LoadLimits::physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return std::uint64_t{8} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
}

void checkAllocation(const LoadLimits& limits, std::uint64_t bytes, const std::string& file,
                     const std::string& what) {
  if (bytes > limits.maxBytes)
    throw InputError(file + ": " + what + " claims " + std::to_string(bytes) +
                     " bytes, more than the memory cap of " + std::to_string(limits.maxBytes) +
                     " bytes");
}

std::uint64_t checkedMul(std::uint64_t a, std::uint64_t b, const std::string& file,
                         const std::string& what) {
  std::uint64_t product = 0;
  if (__builtin_mul_overflow(a, b, &product))
    throw InputError(file + ": " + what + " overflows 64 bits");
  return product;
}

}  // namespace tc
