// The GLX layer's backend in the reference shim libglx_over_mesa_osmesa.so:
// Mesa's libOSMesa.so.8. Mesa's OSMesa takes no hooks, so the shim exports
// glFlush, glFinish and glViewport ahead of Mesa's (it precedes libOSMesa in
// symbol search order) and calls Mesa's own after telling the GLX layer.
#include <dlfcn.h>

#include <cstring>

#include "winsys/glx/backend.h"

namespace {

using FlushFn = void(GLAPIENTRY*)(void);
using ViewportFn = void(GLAPIENTRY*)(GLint, GLint, GLsizei, GLsizei);

// Mesa's function: OSMesaGetProcAddress answers from Mesa's own table, so
// it never returns the wrappers below.
template <class F>
F mesa_proc(const char* name) {
  return reinterpret_cast<F>(OSMesaGetProcAddress(name));
}

FlushFn mesa_flush() {
  static const FlushFn f = mesa_proc<FlushFn>("glFlush");
  return f;
}
FlushFn mesa_finish() {
  static const FlushFn f = mesa_proc<FlushFn>("glFinish");
  return f;
}
ViewportFn mesa_viewport() {
  static const ViewportFn f = mesa_proc<ViewportFn>("glViewport");
  return f;
}

}  // namespace

#define FGL_SHIM_EXPORT extern "C" __attribute__((visibility("default")))

FGL_SHIM_EXPORT void GLAPIENTRY glFlush(void) {
  mesa_flush()();
  fgl::glx::after_flush();
}

FGL_SHIM_EXPORT void GLAPIENTRY glFinish(void) {
  mesa_finish()();
  fgl::glx::after_flush();
}

FGL_SHIM_EXPORT void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  fgl::glx::viewport_changed();
  mesa_viewport()(x, y, width, height);
}

namespace fgl::glx::backend {

void observe(OSMesaContext, bool) {}  // the wrappers above see every context

std::shared_ptr<void> drawable_buffers() { return nullptr; }

// A separate read drawable is not reachable through Mesa's OSMesa: reads
// come from the draw drawable's buffer.
bool make_current(OSMesaContext c, const Buffers& draw, void* image, const Buffers&) {
  return OSMesaMakeCurrent(c, image, GL_UNSIGNED_BYTE, draw.width, draw.height);
}

void finish() { mesa_finish()(); }

// Mesa's OSMesa context has one colour buffer: the finished image is the one
// to show, and stays in the buffer.
BackBuffer swap_buffers() {
  mesa_finish()();
  return BackBuffer::kKept;
}

BackBuffer swap_drawable_buffers(const std::shared_ptr<void>&, void*, int, int) {
  return BackBuffer::kKept;
}

bool copy_sub_buffer(const std::shared_ptr<void>&, void*, int, int, const Rect&) { return true; }

// Mesa's OSMesa has no context copy (and Mesa's own GLX leaves
// glXCopyContext undone for direct contexts).
bool copy_context(OSMesaContext, OSMesaContext, unsigned long) { return false; }

// Mesa's context is not reachable from here; a call Mesa answers with the
// error does the same: glNewList's list 0 is GL_INVALID_VALUE before any
// other check. GL_OUT_OF_MEMORY has no such call and is dropped.
void record_gl_error(GLenum error) {
  if (error == GL_INVALID_VALUE) glNewList(0, GL_COMPILE);
}

__GLXextFuncPtr override_proc(const char* name) {
  if (std::strcmp(name, "glFlush") == 0) return reinterpret_cast<__GLXextFuncPtr>(&glFlush);
  if (std::strcmp(name, "glFinish") == 0) return reinterpret_cast<__GLXextFuncPtr>(&glFinish);
  if (std::strcmp(name, "glViewport") == 0)
    return reinterpret_cast<__GLXextFuncPtr>(&glViewport);
  return nullptr;
}

}  // namespace fgl::glx::backend
