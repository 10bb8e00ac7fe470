// Fuzz target: camera JSON (VTK's camera fields).
#include <cmath>

#include "fuzz_checks.h"
#include "renderer/camera_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const tc::Camera c = tc::cameraFromJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", tc::Camera{});
    tc::fuzz::expect(std::isfinite(c.viewAngleDeg) && c.viewAngleDeg > 0 && c.viewAngleDeg < 180, "view angle in (0, 180)");
    tc::fuzz::expect(c.width >= 1 && c.height >= 1, "image size >= 1");
    (void)tc::cameraToJson(c);
  } catch (const tc::InputError&) {
  }
  return 0;
}
