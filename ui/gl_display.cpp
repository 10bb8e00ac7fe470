#include "gl_display.h"

#include <stdexcept>
#include <string>

#include "embedded_shaders.h"

namespace tc {

namespace {

// Throws with the info log of a shader or program whose compile or link status is false.
template <typename GetIv, typename GetLog>
void checkStatus(GLuint object, GLenum status, GetIv getIv, GetLog getLog, const std::string& what) {
  GLint ok = 0;
  getIv(object, status, &ok);
  if (ok) return;
  char log[2048] = {};
  getLog(object, sizeof log, nullptr, log);
  throw std::runtime_error(what + ": " + log);
}

GLuint compile(const GlFunctions& gl, GLenum kind, const char* source, const char* name) {
  const GLuint s = gl.CreateShader(kind);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  try {
    checkStatus(s, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, std::string("shader ") + name);
  } catch (...) {
    gl.DeleteShader(s);
    throw;
  }
  return s;
}

}  // namespace

GlDisplayPass::GlDisplayPass(const GlFunctions& gl) : gl_(gl) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, kDisplayVertexShader, "display.vert");
  const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, kDisplayFragmentShader, "display.frag");
  program_ = gl.CreateProgram();
  gl.AttachShader(program_, vs);
  gl.AttachShader(program_, fs);
  gl.LinkProgram(program_);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  checkStatus(program_, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, "display shaders");
  gl.GenVertexArrays(1, &vao_);
  gl.GenTextures(kPlanes, textures_);
}

GlDisplayPass::~GlDisplayPass() {
  gl_.DeleteTextures(kPlanes, textures_);
  if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
  if (fboColour_) gl_.DeleteTextures(1, &fboColour_);
  gl_.DeleteVertexArrays(1, &vao_);
  gl_.DeleteProgram(program_);
}

void GlDisplayPass::upload(const Frame& f) {
  const struct {
    GLint internal;
    GLenum format, type;
    const void* data;
    bool present;
    int unit;  // 3 is the offscreen target's
  } planes[kPlanes] = {{GL_R32F, GL_RED, GL_FLOAT, f.value.data(), true, 0},
                       {GL_R32F, GL_RED, GL_FLOAT, f.depthMm.data(), true, 1},
                       {GL_R32I, GL_RED_INTEGER, GL_INT, f.vesselId.data(), true, 2},
                       {GL_RGBA32F, GL_RGBA, GL_FLOAT, f.rgba.data(), f.hasColour(), 4},
                       {GL_RGBA32F, GL_RGBA, GL_FLOAT, f.lines.data(), f.hasLines(), 5}};
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // The colour and line planes are uploaded only when the frame has them.
  for (int i = 0; i < kPlanes; ++i) {
    if (!planes[i].present) continue;
    gl_.ActiveTexture(GL_TEXTURE0 + planes[i].unit);
    gl_.BindTexture(GL_TEXTURE_2D, textures_[i]);
    if (texSize_[i][0] != f.width || texSize_[i][1] != f.height) {
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl_.TexImage2D(GL_TEXTURE_2D, 0, planes[i].internal, f.width, f.height, 0, planes[i].format, planes[i].type, planes[i].data);
      texSize_[i][0] = f.width;
      texSize_[i][1] = f.height;
    } else {
      gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.width, f.height, planes[i].format, planes[i].type, planes[i].data);
    }
  }
}

void GlDisplayPass::draw(const Frame& f, const DisplayOptions& o, int viewportX, int viewportY, int viewportW, int viewportH) {
  if (viewportW <= 0) viewportW = f.width;
  if (viewportH <= 0) viewportH = f.height;
  upload(f);
  gl_.UseProgram(program_);
  const auto loc = [&](const char* n) { return gl_.GetUniformLocation(program_, n); };
  gl_.Uniform1i(loc("valueTex"), 0);
  gl_.Uniform1i(loc("depthTex"), 1);
  gl_.Uniform1i(loc("vesselTex"), 2);
  gl_.Uniform1i(loc("colourTex"), 4);
  gl_.Uniform1i(loc("colourMode"), f.hasColour() ? 1 : 0);
  gl_.Uniform1i(loc("linesTex"), 5);
  gl_.Uniform1i(loc("linesMode"), f.hasLines() ? 1 : 0);
  gl_.Uniform1i(loc("linesInFront"), f.linesInFront ? 1 : 0);
  gl_.Uniform2i(loc("frameSize"), f.width, f.height);
  gl_.Uniform2i(loc("viewOrigin"), viewportX, viewportY);
  gl_.Uniform2i(loc("viewSize"), viewportW, viewportH);
  gl_.Uniform1f(loc("windowWidth"), static_cast<float>(o.window));
  gl_.Uniform1f(loc("windowLevel"), static_cast<float>(o.level));
  gl_.Uniform1i(loc("depthCue"), o.depthCue ? 1 : 0);
  gl_.Uniform1f(loc("depthNear"), static_cast<float>(o.depthNearMm));
  gl_.Uniform1f(loc("depthFar"), static_cast<float>(o.depthFarMm));
  gl_.Uniform1i(loc("highlightId"), o.highlightVesselId);
  gl_.Uniform3f(loc("background"), o.background[0], o.background[1], o.background[2]);
  gl_.Viewport(viewportX, viewportY, viewportW, viewportH);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
}

std::vector<std::uint8_t> GlDisplayPass::renderToMemory(const Frame& f, const DisplayOptions& o) {
  if (!fbo_) {
    gl_.GenFramebuffers(1, &fbo_);
    gl_.GenTextures(1, &fboColour_);
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  if (f.width != fboWidth_ || f.height != fboHeight_) {
    gl_.ActiveTexture(GL_TEXTURE3);
    gl_.BindTexture(GL_TEXTURE_2D, fboColour_);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, f.width, f.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fboColour_, 0);
    fboWidth_ = f.width;
    fboHeight_ = f.height;
  }
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("offscreen framebuffer incomplete");
  draw(f, o, 0, 0);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(f.width) * f.height * 4);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, f.width, f.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(e));
  // GL's rows start at the bottom; ours at the top.
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(f.width) * f.height * 3);
  for (int y = 0; y < f.height; ++y) {
    const std::uint8_t* src = &rgba[static_cast<std::size_t>(f.height - 1 - y) * f.width * 4];
    std::uint8_t* dst = &rgb[static_cast<std::size_t>(y) * f.width * 3];
    for (int x = 0; x < f.width; ++x)
      for (int c = 0; c < 3; ++c) dst[3 * x + c] = src[4 * x + c];
  }
  return rgb;
}

}  // namespace tc
