// The GL entry points the renderer uses, looked up by name through the backend, so the library
// never links a GL dispatch library (docs/render.md). Internal header.
#pragma once

#include <GL/glcorearb.h>

#include "gl_context.h"

namespace phplan::render {

#define PHPLAN_GL_FUNCTIONS(X)                                                               \
  X(PFNGLGETERRORPROC, GetError)                                                             \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                       \
  X(PFNGLVIEWPORTPROC, Viewport)                                                             \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                                         \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                                         \
  X(PFNGLCLEARPROC, Clear)                                                                   \
  X(PFNGLENABLEPROC, Enable)                                                                 \
  X(PFNGLDISABLEPROC, Disable)                                                               \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                                           \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                           \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                                           \
  X(PFNGLSCISSORPROC, Scissor)                                                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                       \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                                         \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                               \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                               \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                 \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)                 \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                               \
  X(PFNGLCREATESHADERPROC, CreateShader)                                                     \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                     \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                                   \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                             \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                                     \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                       \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                           \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                         \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                                           \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                               \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                               \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                                       \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                                       \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                   \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                         \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                                   \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)

// Every entry point resolved, or std::runtime_error naming the first one missing.
struct GlFunctions {
#define PHPLAN_GL_MEMBER(type, name) type name = nullptr;
  PHPLAN_GL_FUNCTIONS(PHPLAN_GL_MEMBER)
#undef PHPLAN_GL_MEMBER

  explicit GlFunctions(const OffscreenContext& context);
};

}  // namespace phplan::render
