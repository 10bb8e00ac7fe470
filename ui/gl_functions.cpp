#include "gl_functions.h"

#include <stdexcept>

namespace tc {

void GlFunctions::load(GlProcLoader loader) {
#define TC_GL_LOAD(type, name)                                                         \
  name = reinterpret_cast<type>(loader("gl" #name));                                   \
  if (!name) throw std::runtime_error("OpenGL function gl" #name " is not available");
  TC_GL_FUNCTIONS(TC_GL_LOAD)
#undef TC_GL_LOAD
}

}  // namespace tc
