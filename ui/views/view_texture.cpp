#include "view_texture.h"

namespace tc {

void ViewTexture::upload(GlFunctions& gl, const Picture& p) {
  if (p.width <= 0 || p.height <= 0) return;
  if (!id_) gl.GenTextures(1, &id_);
  gl.BindTexture(GL_TEXTURE_2D, id_);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (p.width != width_ || p.height != height_) {
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, p.width, p.height, 0, GL_RGB, GL_UNSIGNED_BYTE, p.rgb.data());
    width_ = p.width, height_ = p.height;
  } else {
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, p.width, p.height, GL_RGB, GL_UNSIGNED_BYTE, p.rgb.data());
  }
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

void ViewTexture::release(GlFunctions& gl) {
  if (id_) gl.DeleteTextures(1, &id_);
  id_ = 0, width_ = height_ = 0;
}

}  // namespace tc
