#pragma once
// The display pass on the GPU (or Mesa's software GL): uploads a Frame's value, depth and
// vessel-id planes as textures and runs shaders/display.frag over the viewport. The same
// object draws into the window (ui/) and into an offscreen framebuffer (headless renders).
#include <cstdint>
#include <vector>

#include "gl_functions.h"
#include "renderer/display.h"
#include "renderer/frame.h"

namespace tc {

class GlDisplayPass {
 public:
  // Needs a current OpenGL 3.3 core context; compiles the embedded shaders.
  explicit GlDisplayPass(const GlFunctions& gl);
  ~GlDisplayPass();
  GlDisplayPass(const GlDisplayPass&) = delete;
  GlDisplayPass& operator=(const GlDisplayPass&) = delete;

  // Draws the frame into the current framebuffer's viewport at (x, y) of size w x h (0: the
  // frame's size; a smaller frame is stretched, nearest pixel).
  void draw(const Frame& frame, const DisplayOptions& options, int viewportX = 0, int viewportY = 0, int viewportW = 0,
            int viewportH = 0);

  // Draws into an offscreen RGBA8 framebuffer and reads it back: RGB, row 0 at the top.
  std::vector<std::uint8_t> renderToMemory(const Frame& frame, const DisplayOptions& options);

 private:
  void upload(const Frame& frame);

  const GlFunctions& gl_;
  GLuint program_ = 0, vao_ = 0;
  static constexpr int kPlanes = 5;
  GLuint textures_[kPlanes] = {0, 0, 0, 0, 0};  // value, depth, vessel id, colour, lines
  int texSize_[kPlanes][2] = {};                 // each texture's allocated size
  GLuint fbo_ = 0, fboColour_ = 0;
  int fboWidth_ = 0, fboHeight_ = 0;
};

}  // namespace tc
