// Helpers shared by the exported entry points. The entry points stay thin:
// find the context, check arguments, record the GL error, call into state/
// or tnl/.
#pragma once

#include <GL/gl.h>

#include "state/context.h"
#include "lists/display_list.h"
#include "tnl/assembly.h"

// Definitions of exported functions use this (the prototype in GL/gl.h
// already carries the default visibility).
#define FGL_EXPORT extern "C" __attribute__((visibility("default")))

// While a display list is compiled, records this very call (arguments
// captured by value) to be re-issued when the list runs, and returns from the
// entry point under GL_COMPILE. Pointer arguments must be copied by the caller.
#define FGL_COMPILE(ctx, ...)                                              \
  do {                                                                     \
    if (::fgl::lists::record(*(ctx), [=] { __VA_ARGS__; })) return;        \
  } while (0)
// glCallList and glCallLists, legal between glBegin and glEnd.
#define FGL_COMPILE_CALL(ctx, ...)                                         \
  do {                                                                     \
    if (::fgl::lists::record_call(*(ctx), [=] { __VA_ARGS__; })) return;   \
  } while (0)

namespace fgl::api {

// The current context, or nullptr when the thread has none. GL calls without
// a current context are silently ignored, as with every libGL.
inline Context* context() { return current_context(); }

// The current context for a command that is illegal between glBegin and
// glEnd: records GL_INVALID_OPERATION and returns nullptr there. Between a
// glBegin and glEnd being compiled into a list the error is compiled into
// the list instead (and raised now under GL_COMPILE_AND_EXECUTE), as for
// every command a list records.
inline Context* context_outside_begin_end() {
  Context* ctx = current_context();
  if (ctx && lists::inside_compiled_begin_end(*ctx)) {
    lists::compile_error(*ctx, GL_INVALID_OPERATION);
    return nullptr;
  }
  if (ctx && ctx->inside_begin_end) {
    ctx->record_error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return ctx;
}

// The same for the commands a list never records, which execute at once
// even while a list is compiled (GL 1.5 spec 5.4: glGet*, glIsEnabled,
// pointers and client state, glPixelStore, glReadPixels, glFlush, list and
// buffer object management).
inline Context* immediate_context_outside_begin_end() {
  Context* ctx = current_context();
  if (ctx && ctx->inside_begin_end) {
    ctx->record_error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return ctx;
}

// Mesa's FLUSH_VERTICES: a command about to change drawing state (or to draw
// or read) first draws the stored vertices. Commands that find the state
// already equal return before flushing, as Mesa's setters do, which keeps
// the same glBegin/glEnd pairs merged (tnl/assembly.h).
inline void flush_vertices(Context& ctx) { tnl::flush_vertices(ctx); }

// Sets `field` to `value`, flushing first only when it changes.
template <class T, class U>
void set_state(Context& ctx, T& field, const U& value) {
  if (field == value) return;
  flush_vertices(ctx);
  field = value;
  ctx.dirty = true;
}

// GL_EXTENSIONS: the advertised names, space-separated (api/extensions.cpp).
const char* extension_string();

}  // namespace fgl::api
