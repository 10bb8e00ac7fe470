#include "display_pass.h"

#include <memory>
#include <stdexcept>

#include "gl_display.h"
#include "headless_gl.h"

namespace tc {

DisplayBackend parseDisplayBackend(const std::string& name) {
  if (name == "egl") return DisplayBackend::Egl;
  if (name == "none" || name == "cpu") return DisplayBackend::Cpu;
  return DisplayBackend::OsMesa;
}

std::vector<std::uint8_t> runDisplayPass(const Frame& frame, const DisplayOptions& options, DisplayBackend backend,
                                         std::string* used) {
  if (backend != DisplayBackend::Cpu) {
    const char* name = backend == DisplayBackend::Egl ? "egl" : "osmesa";
    try {
      auto context = HeadlessGl::create(backend == DisplayBackend::Egl ? HeadlessBackend::Egl : HeadlessBackend::OsMesa);
      GlDisplayPass pass(context->gl());
      auto rgb = pass.renderToMemory(frame, options);
      if (used) *used = std::string(name) + " (" + context->renderer() + ")";
      return rgb;
    } catch (const std::exception& e) {
      if (used) *used = std::string("none (") + name + " failed: " + e.what() + ")";
      return displayFrame(frame, options);
    }
  }
  if (used) *used = "none (CPU)";
  return displayFrame(frame, options);
}

}  // namespace tc
