// Fuzz target: the MetaImage (.mha) reader. It streams from a file, so each input is written to
// a private temporary file first.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "fuzz_checks.h"
#include "model/io/volume_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/tubecast-fuzz-" + std::to_string(::getpid()) + ".mha";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    tc::fuzz::checkVolume(tc::readMetaImage(path, tc::fuzz::fuzzLimits(), {}));
  } catch (const tc::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
