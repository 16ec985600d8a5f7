// What a window system built on FixedGL's OSMesa (winsys/glx) hooks into an
// OSMesa context: Mesa's OSMesa has no such hooks, so the GLX shim over Mesa
// wraps glFlush/glFinish/glViewport instead (winsys/glx/backend.h).
#pragma once

#include <GL/osmesa.h>

#include <memory>

#include "raster/framebuffer.h"

namespace fgl::winsys {

struct OSMesaHooks {
  // After glFlush/glFinish copied the image into the OSMesa buffer.
  void (*after_present)() = nullptr;
  // When glViewport is called, before it takes effect.
  void (*viewport_changed)() = nullptr;
  // A GLX double-buffered config: GL_BACK exists and is the initial draw
  // and read buffer (GLX 1.4 section 3.3.7), where an OSMesa buffer has only
  // GL_FRONT. The OSMesa buffer then receives the front buffer at
  // glFlush/glFinish when it was drawn (after_present follows), and the back
  // buffer at swap_osmesa_buffers.
  bool double_buffered = false;
};

// Set before the context is first made current.
void set_osmesa_hooks(OSMesaContext c, const OSMesaHooks& hooks);

// A separate framebuffer to read from (GLX's read drawable), at its size;
// `fb` nullptr or the draw framebuffer: reads use the draw framebuffer.
struct ReadFramebuffer {
  std::shared_ptr<Framebuffer> fb;
  int width = 0, height = 0;
};

// OSMesaMakeCurrent into a framebuffer the window system owns (a GLX
// drawable's colour, depth and stencil buffers, which every context bound
// to the drawable draws into), with `buffer` receiving its image as RGBA8,
// and glReadPixels/glCopyPixels/glAccum reading `read`.
GLboolean make_osmesa_current(OSMesaContext c, std::shared_ptr<Framebuffer> fb, void* buffer,
                              GLsizei width, GLsizei height, const ReadFramebuffer& read = {});

// glXCopyContext: glPushAttrib's groups of `mask` copied from src to dst,
// as a push on src and a pop on dst would (Mesa's _mesa_copy_context).
void copy_osmesa_context(OSMesaContext src, OSMesaContext dst, unsigned long mask);

// What a swap left in the back buffer (Framebuffer::swap_buffers): nothing
// (no swap was made), the image it just showed, or the front it had.
enum class SwappedBack { kNoSwap, kKept, kOldFront };

// glXSwapBuffers for a double-buffered context, after its glFinish: the back
// buffer lands in the OSMesa buffer and becomes the front.
SwappedBack swap_osmesa_buffers(OSMesaContext c);

// The same for a framebuffer no context of the calling thread draws into
// (glXSwapBuffers of a drawable current in another thread, or in none):
// the back buffer lands in `image` (width x height RGBA8, row 0 on top) and
// becomes the front. No swap when the framebuffer is not double-buffered or
// not of that size.
SwappedBack swap_framebuffer(Framebuffer& fb, void* image, int width, int height);

// glXCopySubBufferMESA: the rectangle (GL window coordinates, cut to the
// framebuffer) of the back buffer copied into the front buffer and into
// `image`, as swap_framebuffer's image. False as swap_framebuffer's.
struct FramebufferRect {
  int x, y, width, height;
};
bool copy_framebuffer_rect(Framebuffer& fb, void* image, int width, int height,
                           const FramebufferRect& rect);

}  // namespace fgl::winsys
