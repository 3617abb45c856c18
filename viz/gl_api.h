// A GL function table filled at run time from a context's loader (glfwGetProcAddress or
// OSMesaGetProcAddress), so one executable draws in a GLFW window and headless: nothing
// here links libGL's or libOSMesa's gl* symbols: both define them, and whichever is linked
// first would win for the whole process (viz/README.md).
//
// Include this header instead of any GL header. After it, `glClear(...)` etc. are macros
// that call through the calling thread's table; Dear ImGui's imgui_impl_opengl3.cpp is
// compiled with this header force-included (target sl_imgui_gl), so it calls it too.
// Load the table on the thread that makes the context current, with it current:
//   viz::gl_load(reinterpret_cast<viz::GlLoaderFn>(glfwGetProcAddress));
#pragma once

// Types and enums only: glcorearb.h declares no prototypes unless GL_GLEXT_PROTOTYPES is set.
#ifdef GL_GLEXT_PROTOTYPES
#error "viz/gl_api.h: GL_GLEXT_PROTOTYPES must not be defined (gl* are table calls here)"
#endif
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE  // keeps <GLFW/glfw3.h> from including <GL/gl.h>
#endif
#include <GL/glcorearb.h>
// <GL/gl.h> after this point would redeclare gl* as functions; its own guards keep it out.
#ifndef __gl_h_
#define __gl_h_
#endif
#ifndef __GL_H__
#define __GL_H__
#endif

#include <string>
#include <vector>

namespace viz {

// Every entry point used by viz/ and by imgui_impl_opengl3.cpp (1.86).
// X(name without the "gl" prefix, PFN typedef of glcorearb.h)
#define SL_GL_FUNCTIONS(X) \
  X(ActiveTexture, PFNGLACTIVETEXTUREPROC) \
  X(AttachShader, PFNGLATTACHSHADERPROC) \
  X(BindBuffer, PFNGLBINDBUFFERPROC) \
  X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC) \
  X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC) \
  X(BindSampler, PFNGLBINDSAMPLERPROC) \
  X(BindTexture, PFNGLBINDTEXTUREPROC) \
  X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC) \
  X(BlendColor, PFNGLBLENDCOLORPROC) \
  X(BlendEquation, PFNGLBLENDEQUATIONPROC) \
  X(BlendEquationSeparate, PFNGLBLENDEQUATIONSEPARATEPROC) \
  X(BlendFunc, PFNGLBLENDFUNCPROC) \
  X(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC) \
  X(BlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC) \
  X(BufferData, PFNGLBUFFERDATAPROC) \
  X(BufferSubData, PFNGLBUFFERSUBDATAPROC) \
  X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC) \
  X(Clear, PFNGLCLEARPROC) \
  X(ClearColor, PFNGLCLEARCOLORPROC) \
  X(ClipControl, PFNGLCLIPCONTROLPROC) \
  X(ColorMask, PFNGLCOLORMASKPROC) \
  X(CompileShader, PFNGLCOMPILESHADERPROC) \
  X(CreateProgram, PFNGLCREATEPROGRAMPROC) \
  X(CreateShader, PFNGLCREATESHADERPROC) \
  X(DeleteBuffers, PFNGLDELETEBUFFERSPROC) \
  X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC) \
  X(DeleteProgram, PFNGLDELETEPROGRAMPROC) \
  X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC) \
  X(DeleteShader, PFNGLDELETESHADERPROC) \
  X(DeleteTextures, PFNGLDELETETEXTURESPROC) \
  X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC) \
  X(DepthMask, PFNGLDEPTHMASKPROC) \
  X(DetachShader, PFNGLDETACHSHADERPROC) \
  X(Disable, PFNGLDISABLEPROC) \
  X(DisableVertexAttribArray, PFNGLDISABLEVERTEXATTRIBARRAYPROC) \
  X(DrawArrays, PFNGLDRAWARRAYSPROC) \
  X(DrawArraysInstanced, PFNGLDRAWARRAYSINSTANCEDPROC) \
  X(DrawBuffer, PFNGLDRAWBUFFERPROC) \
  X(DrawBuffers, PFNGLDRAWBUFFERSPROC) \
  X(DrawElements, PFNGLDRAWELEMENTSPROC) \
  X(DrawElementsBaseVertex, PFNGLDRAWELEMENTSBASEVERTEXPROC) \
  X(Enable, PFNGLENABLEPROC) \
  X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC) \
  X(Finish, PFNGLFINISHPROC) \
  X(Flush, PFNGLFLUSHPROC) \
  X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC) \
  X(FramebufferTexture2D, PFNGLFRAMEBUFFERTEXTURE2DPROC) \
  X(GenBuffers, PFNGLGENBUFFERSPROC) \
  X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC) \
  X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC) \
  X(GenTextures, PFNGLGENTEXTURESPROC) \
  X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC) \
  X(GetAttribLocation, PFNGLGETATTRIBLOCATIONPROC) \
  X(GetBooleanv, PFNGLGETBOOLEANVPROC) \
  X(GetError, PFNGLGETERRORPROC) \
  X(GetFloatv, PFNGLGETFLOATVPROC) \
  X(GetIntegerv, PFNGLGETINTEGERVPROC) \
  X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC) \
  X(GetProgramiv, PFNGLGETPROGRAMIVPROC) \
  X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC) \
  X(GetShaderiv, PFNGLGETSHADERIVPROC) \
  X(GetString, PFNGLGETSTRINGPROC) \
  X(GetStringi, PFNGLGETSTRINGIPROC) \
  X(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC) \
  X(IsBuffer, PFNGLISBUFFERPROC) \
  X(IsEnabled, PFNGLISENABLEDPROC) \
  X(IsProgram, PFNGLISPROGRAMPROC) \
  X(IsVertexArray, PFNGLISVERTEXARRAYPROC) \
  X(LineWidth, PFNGLLINEWIDTHPROC) \
  X(LinkProgram, PFNGLLINKPROGRAMPROC) \
  X(MapBufferRange, PFNGLMAPBUFFERRANGEPROC) \
  X(PixelStorei, PFNGLPIXELSTOREIPROC) \
  X(PointSize, PFNGLPOINTSIZEPROC) \
  X(PolygonMode, PFNGLPOLYGONMODEPROC) \
  X(ReadBuffer, PFNGLREADBUFFERPROC) \
  X(ReadPixels, PFNGLREADPIXELSPROC) \
  X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC) \
  X(RenderbufferStorageMultisample, PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC) \
  X(Scissor, PFNGLSCISSORPROC) \
  X(ShaderSource, PFNGLSHADERSOURCEPROC) \
  X(StencilMask, PFNGLSTENCILMASKPROC) \
  X(TexImage2D, PFNGLTEXIMAGE2DPROC) \
  X(TexParameteri, PFNGLTEXPARAMETERIPROC) \
  X(TexSubImage2D, PFNGLTEXSUBIMAGE2DPROC) \
  X(Uniform1f, PFNGLUNIFORM1FPROC) \
  X(Uniform1i, PFNGLUNIFORM1IPROC) \
  X(Uniform2f, PFNGLUNIFORM2FPROC) \
  X(Uniform2fv, PFNGLUNIFORM2FVPROC) \
  X(Uniform3f, PFNGLUNIFORM3FPROC) \
  X(Uniform4f, PFNGLUNIFORM4FPROC) \
  X(Uniform4fv, PFNGLUNIFORM4FVPROC) \
  X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC) \
  X(UnmapBuffer, PFNGLUNMAPBUFFERPROC) \
  X(UseProgram, PFNGLUSEPROGRAMPROC) \
  X(VertexAttribDivisor, PFNGLVERTEXATTRIBDIVISORPROC) \
  X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC) \
  X(Viewport, PFNGLVIEWPORTPROC)

struct GlApi {
#define SL_GL_MEMBER(name, type) type name = nullptr;
  SL_GL_FUNCTIONS(SL_GL_MEMBER)
#undef SL_GL_MEMBER
  bool loaded = false;
};

// The calling thread's table (all null until gl_load succeeds on that thread). One table
// per thread, so a worker thread can own its own headless context.
GlApi& gl_api();

using GlLoaderFn = void* (*)(const char* name);

// Fills the calling thread's table from `loader` while the context is current. Returns
// false, listing the absent names in `missing`, when a required entry point is not found;
// the optional one (glClipControl, GL 4.5) may stay null.
bool gl_load(GlLoaderFn loader, std::vector<std::string>* missing = nullptr);

// Clears the calling thread's table (call after its context is destroyed).
void gl_unload();

}  // namespace viz

// gl<Name>(...) -> this thread's table entry.
#define glActiveTexture ::viz::gl_api().ActiveTexture
#define glAttachShader ::viz::gl_api().AttachShader
#define glBindBuffer ::viz::gl_api().BindBuffer
#define glBindFramebuffer ::viz::gl_api().BindFramebuffer
#define glBindRenderbuffer ::viz::gl_api().BindRenderbuffer
#define glBindSampler ::viz::gl_api().BindSampler
#define glBindTexture ::viz::gl_api().BindTexture
#define glBindVertexArray ::viz::gl_api().BindVertexArray
#define glBlendColor ::viz::gl_api().BlendColor
#define glBlendEquation ::viz::gl_api().BlendEquation
#define glBlendEquationSeparate ::viz::gl_api().BlendEquationSeparate
#define glBlendFunc ::viz::gl_api().BlendFunc
#define glBlendFuncSeparate ::viz::gl_api().BlendFuncSeparate
#define glBlitFramebuffer ::viz::gl_api().BlitFramebuffer
#define glBufferData ::viz::gl_api().BufferData
#define glBufferSubData ::viz::gl_api().BufferSubData
#define glCheckFramebufferStatus ::viz::gl_api().CheckFramebufferStatus
#define glClear ::viz::gl_api().Clear
#define glClearColor ::viz::gl_api().ClearColor
#define glClipControl ::viz::gl_api().ClipControl
#define glColorMask ::viz::gl_api().ColorMask
#define glCompileShader ::viz::gl_api().CompileShader
#define glCreateProgram ::viz::gl_api().CreateProgram
#define glCreateShader ::viz::gl_api().CreateShader
#define glDeleteBuffers ::viz::gl_api().DeleteBuffers
#define glDeleteFramebuffers ::viz::gl_api().DeleteFramebuffers
#define glDeleteProgram ::viz::gl_api().DeleteProgram
#define glDeleteRenderbuffers ::viz::gl_api().DeleteRenderbuffers
#define glDeleteShader ::viz::gl_api().DeleteShader
#define glDeleteTextures ::viz::gl_api().DeleteTextures
#define glDeleteVertexArrays ::viz::gl_api().DeleteVertexArrays
#define glDepthMask ::viz::gl_api().DepthMask
#define glDetachShader ::viz::gl_api().DetachShader
#define glDisable ::viz::gl_api().Disable
#define glDisableVertexAttribArray ::viz::gl_api().DisableVertexAttribArray
#define glDrawArrays ::viz::gl_api().DrawArrays
#define glDrawArraysInstanced ::viz::gl_api().DrawArraysInstanced
#define glDrawBuffer ::viz::gl_api().DrawBuffer
#define glDrawBuffers ::viz::gl_api().DrawBuffers
#define glDrawElements ::viz::gl_api().DrawElements
#define glDrawElementsBaseVertex ::viz::gl_api().DrawElementsBaseVertex
#define glEnable ::viz::gl_api().Enable
#define glEnableVertexAttribArray ::viz::gl_api().EnableVertexAttribArray
#define glFinish ::viz::gl_api().Finish
#define glFlush ::viz::gl_api().Flush
#define glFramebufferRenderbuffer ::viz::gl_api().FramebufferRenderbuffer
#define glFramebufferTexture2D ::viz::gl_api().FramebufferTexture2D
#define glGenBuffers ::viz::gl_api().GenBuffers
#define glGenFramebuffers ::viz::gl_api().GenFramebuffers
#define glGenRenderbuffers ::viz::gl_api().GenRenderbuffers
#define glGenTextures ::viz::gl_api().GenTextures
#define glGenVertexArrays ::viz::gl_api().GenVertexArrays
#define glGetAttribLocation ::viz::gl_api().GetAttribLocation
#define glGetBooleanv ::viz::gl_api().GetBooleanv
#define glGetError ::viz::gl_api().GetError
#define glGetFloatv ::viz::gl_api().GetFloatv
#define glGetIntegerv ::viz::gl_api().GetIntegerv
#define glGetProgramInfoLog ::viz::gl_api().GetProgramInfoLog
#define glGetProgramiv ::viz::gl_api().GetProgramiv
#define glGetShaderInfoLog ::viz::gl_api().GetShaderInfoLog
#define glGetShaderiv ::viz::gl_api().GetShaderiv
#define glGetString ::viz::gl_api().GetString
#define glGetStringi ::viz::gl_api().GetStringi
#define glGetUniformLocation ::viz::gl_api().GetUniformLocation
#define glIsBuffer ::viz::gl_api().IsBuffer
#define glIsEnabled ::viz::gl_api().IsEnabled
#define glIsProgram ::viz::gl_api().IsProgram
#define glIsVertexArray ::viz::gl_api().IsVertexArray
#define glLineWidth ::viz::gl_api().LineWidth
#define glLinkProgram ::viz::gl_api().LinkProgram
#define glMapBufferRange ::viz::gl_api().MapBufferRange
#define glPixelStorei ::viz::gl_api().PixelStorei
#define glPointSize ::viz::gl_api().PointSize
#define glPolygonMode ::viz::gl_api().PolygonMode
#define glReadBuffer ::viz::gl_api().ReadBuffer
#define glReadPixels ::viz::gl_api().ReadPixels
#define glRenderbufferStorage ::viz::gl_api().RenderbufferStorage
#define glRenderbufferStorageMultisample ::viz::gl_api().RenderbufferStorageMultisample
#define glScissor ::viz::gl_api().Scissor
#define glShaderSource ::viz::gl_api().ShaderSource
#define glStencilMask ::viz::gl_api().StencilMask
#define glTexImage2D ::viz::gl_api().TexImage2D
#define glTexParameteri ::viz::gl_api().TexParameteri
#define glTexSubImage2D ::viz::gl_api().TexSubImage2D
#define glUniform1f ::viz::gl_api().Uniform1f
#define glUniform1i ::viz::gl_api().Uniform1i
#define glUniform2f ::viz::gl_api().Uniform2f
#define glUniform2fv ::viz::gl_api().Uniform2fv
#define glUniform3f ::viz::gl_api().Uniform3f
#define glUniform4f ::viz::gl_api().Uniform4f
#define glUniform4fv ::viz::gl_api().Uniform4fv
#define glUniformMatrix4fv ::viz::gl_api().UniformMatrix4fv
#define glUnmapBuffer ::viz::gl_api().UnmapBuffer
#define glUseProgram ::viz::gl_api().UseProgram
#define glVertexAttribDivisor ::viz::gl_api().VertexAttribDivisor
#define glVertexAttribPointer ::viz::gl_api().VertexAttribPointer
#define glViewport ::viz::gl_api().Viewport
