#pragma once
// The OpenGL 3.3 core functions the display pass needs, loaded through whichever context is
// current (OSMesa, EGL or GLFW). Loading by name keeps us off libGL's link-time symbols, which
// would clash with OSMesa's own.
#include <string>

#include <GL/glcorearb.h>

namespace tc {

using GlProcLoader = void* (*)(const char* name);

struct GlFunctions {
#define TC_GL_FUNCTIONS(X)                                                                                           \
  X(PFNGLGETERRORPROC, GetError)                                                                                     \
  X(PFNGLGETSTRINGPROC, GetString)                                                                                   \
  X(PFNGLVIEWPORTPROC, Viewport)                                                                                     \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                                                                 \
  X(PFNGLCLEARPROC, Clear)                                                                                           \
  X(PFNGLFINISHPROC, Finish)                                                                                         \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                                               \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                                                                 \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                                                               \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                                         \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                                                               \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                                           \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                                                 \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                                                                           \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                                                           \
  X(PFNGLCREATESHADERPROC, CreateShader)                                                                             \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                                                             \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                                             \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                                                           \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                                               \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                                           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                                           \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                                                             \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                                               \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                                             \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                                                   \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                                                                 \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                                                 \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                                                                   \
  X(PFNGLUNIFORM2IPROC, Uniform2i)                                                                                   \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                                                                   \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                                                                   \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                                                       \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                                                 \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                                       \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                                                 \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                                                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                                                 \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                                       \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                                                             \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)
#define TC_GL_DECLARE(type, name) type name = nullptr;
  TC_GL_FUNCTIONS(TC_GL_DECLARE)
#undef TC_GL_DECLARE

  // Loads every function; throws std::runtime_error naming the first one missing.
  void load(GlProcLoader loader);
};

}  // namespace tc
