// Fuzz target: the legacy .vtk reader (STRUCTURED_POINTS volumes and POLYDATA trees), from memory.
#include "fuzz_checks.h"
#include "model/io/tree_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const tc::LegacyVtkContent content =
        tc::parseLegacyVtk(std::string(reinterpret_cast<const char*>(data), size), "fuzz.vtk", tc::fuzz::fuzzLimits());
    if (content.isVolume) tc::fuzz::checkVolume(content.volume);
    else tc::fuzz::checkTree(content.tree);
  } catch (const tc::InputError&) {
  }
  return 0;
}
