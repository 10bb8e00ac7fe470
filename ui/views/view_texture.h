#pragma once
// A picture of a vessel view as a GL texture for ImGui::Image, re-uploaded when it changes
// (allocated again only when its size does).
#include <cstdint>

#include "../gl_functions.h"
#include "renderer/reformat/reformat_picture.h"

namespace tc {

class ViewTexture {
 public:
  void upload(GlFunctions& gl, const Picture& picture);
  void release(GlFunctions& gl);
  std::uint64_t id() const { return id_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace tc
