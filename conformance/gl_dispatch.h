// A table of GL 1.x and OSMesa entry points resolved from one shared library.
//
// The conformance runner loads two libraries that export the same names
// (FixedGL and Mesa's OSMesa) into one process, so it can never call gl*
// directly: every call goes through the GLDispatch of the library under test.
#pragma once

#include <GL/osmesa.h>

#include <string>

struct GLDispatch {
  // One member per exported GL entry point, named without the "gl" prefix:
  // gl.Begin(GL_TRIANGLES), gl.Vertex3f(...).
#define FGL_ENTRY(ret, name, params, args) ret(GLAPIENTRY* name) params = nullptr;
#include <GL/fixedgl_entrypoints.h>
#undef FGL_ENTRY

  // The OSMesa window-system API the runner needs, under their own names.
  OSMesaContext(GLAPIENTRY* OSMesaCreateContextExt)(GLenum format, GLint depthBits,
                                                    GLint stencilBits, GLint accumBits,
                                                    OSMesaContext sharelist) = nullptr;
  GLboolean(GLAPIENTRY* OSMesaMakeCurrent)(OSMesaContext ctx, void* buffer, GLenum type,
                                           GLsizei width, GLsizei height) = nullptr;
  void(GLAPIENTRY* OSMesaDestroyContext)(OSMesaContext ctx) = nullptr;
  GLboolean(GLAPIENTRY* OSMesaGetDepthBuffer)(OSMesaContext c, GLint* width, GLint* height,
                                              GLint* bytesPerValue, void** buffer) = nullptr;
  GLboolean(GLAPIENTRY* OSMesaGetColorBuffer)(OSMesaContext c, GLint* width, GLint* height,
                                              GLint* format, void** buffer) = nullptr;
  void(GLAPIENTRY* OSMesaPixelStore)(GLint pname, GLint value) = nullptr;
  void(GLAPIENTRY* OSMesaGetIntegerv)(GLint pname, GLint* value) = nullptr;
  OSMesaContext(GLAPIENTRY* OSMesaGetCurrentContext)(void) = nullptr;

  // The path given to load(), for messages.
  std::string path;

  // dlopen()s `path` privately and resolves every member. Fails (with a
  // message in *err) if the library cannot be opened, a symbol is missing, or
  // a symbol resolves into some other library than `path` itself. The library
  // stays loaded for the rest of the process: Mesa's llvmpipe keeps threads
  // and LLVM state that do not survive dlclose() reliably.
  bool load(const std::string& path, std::string* err);
};

// gl.load(path), printing the reason to stderr when it fails.
bool load_reporting(GLDispatch& gl, const std::string& path);
