#pragma once
// The display pass for headless renders: the GLSL pass on OSMesa or EGL, or the CPU fallback.
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/display.h"
#include "renderer/frame.h"

namespace tc {

enum class DisplayBackend { OsMesa, Egl, Cpu };

DisplayBackend parseDisplayBackend(const std::string& name);  // osmesa, egl, none

// RGB, row 0 at the top. If the GL backend cannot start, falls back to the CPU pass and says
// why in `used` (e.g. "none (egl failed: ...)"); `used` otherwise names the GL renderer.
std::vector<std::uint8_t> runDisplayPass(const Frame& frame, const DisplayOptions& options, DisplayBackend backend,
                                         std::string* used = nullptr);

}  // namespace tc
