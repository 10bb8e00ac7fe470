#pragma once
// An OpenGL 3.3 core context without a window: OSMesa (Mesa's software GL, the default) or
// EGL on a surfaceless display (a GPU if the machine has one, else Mesa's llvmpipe).
#include <memory>
#include <string>

#include "gl_functions.h"

namespace tc {

enum class HeadlessBackend { OsMesa, Egl };

class HeadlessGl {
 public:
  // Creates the context and makes it current on this thread; throws std::runtime_error with
  // the reason when the backend is not available.
  static std::unique_ptr<HeadlessGl> create(HeadlessBackend backend);
  virtual ~HeadlessGl() = default;

  const GlFunctions& gl() const { return gl_; }
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 protected:
  GlFunctions gl_;
};

}  // namespace tc
