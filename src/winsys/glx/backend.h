// The offscreen renderer under the GLX layer. The GLX layer renders through
// the OSMesa API (OSMesaCreateContextExt, OSMesaMakeCurrent into a buffer it
// owns, OSMesaPixelStore, OSMesaDestroyContext, OSMesaGetProcAddress), which
// FixedGL and Mesa's libOSMesa.so.8 both implement; what differs is here:
//   - libfixedgl.so: FixedGL's OSMesa, whose contexts take hooks
//     (winsys/glx_backend_fixedgl.cpp);
//   - the reference shim libglx_over_mesa_osmesa.so: Mesa's OSMesa, with
//     glFlush/glFinish/glViewport wrapped (winsys/glx/mesa_shim/backend_mesa.cpp).
// The same GLX source builds both, so FixedGL and Mesa are compared through
// the same windowing code.
#pragma once

#include <GL/glx.h>
#include <GL/osmesa.h>

#include <memory>

namespace fgl::glx {

// Called by the backend after the current context's glFlush/glFinish has put
// the image into its OSMesa buffer: single-buffered windows show it then.
void after_flush();
// Called by the backend (FixedGL's) when glFlush/glFinish has put the front
// buffer of a double-buffered drawable, drawn since last shown, into the
// OSMesa buffer: the window shows it.
void front_buffer_flushed();
// Called by the backend when glViewport is called: the drawable's size is
// re-read, as Mesa's xlib driver does.
void viewport_changed();

namespace backend {

// Makes `c`'s glFlush/glFinish and glViewport reach the functions above,
// and gives it a back buffer beside the front where the config has one
// (FixedGL; Mesa's OSMesa contexts have one buffer, so behind the reference
// shim GL_FRONT and GL_BACK are the same pixels).
void observe(OSMesaContext c, bool double_buffered);
// A drawable's colour, depth and stencil buffers, for every context bound to
// it (FixedGL's); nullptr where each context keeps its own (Mesa's OSMesa:
// behind the reference shim two contexts never draw into one window's
// pixels).
std::shared_ptr<void> drawable_buffers();
// A drawable's buffers (from drawable_buffers) and its size.
struct Buffers {
  std::shared_ptr<void> buffers;
  int width, height;
};
// OSMesaMakeCurrent into `draw`'s buffers, with `image` (RGBA8, of draw's
// size) receiving what glFlush/glFinish and swaps show, and
// glReadPixels/glCopyPixels/glAccum reading `read`'s (FixedGL's; Mesa's
// OSMesa context reads the buffer it draws).
bool make_current(OSMesaContext c, const Buffers& draw, void* image, const Buffers& read);
// The backend's own glFinish: the image drawn so far lands in the buffer.
void finish();
// What a swap left in the back buffer, for GLX_EXT_buffer_age: nothing (no
// swap was made), the image just shown, or the front of before the swap.
enum class BackBuffer { kNoSwap, kKept, kOldFront };
// glXSwapBuffers' part: glFinish, then the back buffer lands in the OSMesa
// buffer and becomes the front.
BackBuffer swap_buffers();
// The same for a drawable's `buffers` (from drawable_buffers) without a
// context: the back buffer lands in `image` (its size, RGBA8, row 0 on top)
// and becomes the front. No swap when the buffers are not of that size.
// Behind the reference shim each context keeps its buffer, and the image
// already holds what the last glFinish of a context bound to it finished.
BackBuffer swap_drawable_buffers(const std::shared_ptr<void>& buffers, void* image, int width,
                                 int height);
// A rectangle in GL window coordinates (x, y from the bottom left).
struct Rect {
  int x, y, width, height;
};
// glXCopySubBufferMESA's part, after the flush: `rect` of the back buffer
// lands in the front buffer and in `image` (the drawable's size). Behind
// the reference shim the image already holds the one buffer's image.
bool copy_sub_buffer(const std::shared_ptr<void>& buffers, void* image, int width, int height,
                     const Rect& rect);
// glXCopyContext's copy: the attribute groups of `mask` (glPushAttrib's
// bits) from src to dst, neither current elsewhere, src's pending vertices
// flushed first when current. False where the backend cannot (Mesa's OSMesa
// exposes no such copy).
bool copy_context(OSMesaContext src, OSMesaContext dst, unsigned long mask);
// Records a GL error in the current context, as a GLX function that fails
// on the GL side does (glXUseXFont's bad font: GL_INVALID_VALUE).
void record_gl_error(GLenum error);
// The backend's function for a GL name where it differs from what
// OSMesaGetProcAddress returns (the shim's wrappers), else nullptr.
__GLXextFuncPtr override_proc(const char* name);

}  // namespace backend

}  // namespace fgl::glx
