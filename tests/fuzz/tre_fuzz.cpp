// Fuzz target: the .tre reader, from memory.
#include "fuzz_checks.h"
#include "model/io/tree_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tc::fuzz::checkTree(tc::parseTre(std::string(reinterpret_cast<const char*>(data), size), "fuzz.tre"));
  } catch (const tc::InputError&) {
  }
  return 0;
}
