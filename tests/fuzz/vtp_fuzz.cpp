// Fuzz target: the .vtp reader (XML through expat, base64, zlib, appended data), from memory.
#include "fuzz_checks.h"
#include "model/io/tree_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tc::fuzz::checkTree(tc::parseVtp(std::string(reinterpret_cast<const char*>(data), size), "fuzz.vtp", tc::fuzz::fuzzLimits()));
  } catch (const tc::InputError&) {
  }
  return 0;
}
