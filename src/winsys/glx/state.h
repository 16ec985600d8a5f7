// The GLX layer's objects: contexts, drawables, and the thread's current
// binding. Shared by the entry-point files of winsys/glx.
#pragma once

#include <GL/glx.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "winsys/glx/backend.h"
#include "winsys/glx/configs.h"
#include "winsys/glx/present.h"
#include "winsys/glx/xlib.h"

#define FGL_GLX_EXPORT extern "C" __attribute__((visibility("default")))

namespace fgl::glx {

enum class DrawableKind { kWindow, kPixmap, kPbuffer };

// A drawable's image as shown: RGBA8, row 0 on top (OSMESA_Y_UP off), the
// buffer OSMesaMakeCurrent is given.
struct Image {
  Image(int w, int h) : pixels(size_t(w) * size_t(h) * 4), width(w), height(h) {}
  std::vector<uint8_t> pixels;
  int width, height;
};

// A GLX drawable: an X window or pixmap the program made, or a pbuffer,
// backed by an X pixmap of our own so that it has a unique XID.
struct GlxDrawable {
  Display* dpy = nullptr;
  XID id = None;  // the GLXDrawable, also the X drawable it shows in
  DrawableKind kind = DrawableKind::kWindow;
  const Config* config = nullptr;
  int width = 0, height = 0;
  int depth = 0;       // the X drawable's depth, from XGetGeometry
  bool gone = false;   // X said the drawable no longer exists
  unsigned long event_mask = 0;  // glXSelectEvent's, kept to be returned
  // GLX_EXT_buffer_age: swaps since the buffers got their size, and the
  // age of the back buffer's image (0: no image of a frame).
  int swaps = 0;
  unsigned back_age = 0;
  std::unique_ptr<Presenter> presenter;  // made at the first presentation
  // The image the contexts bound to the drawable flush into. A new size
  // makes a new one; a context still bound to the old one flushes there
  // until it follows the size.
  std::shared_ptr<Image> image;
  // The backend's colour, depth and stencil buffers of the drawable, which
  // every context bound to it draws into (backend::drawable_buffers).
  std::shared_ptr<void> buffers;
};

using DrawablePtr = std::shared_ptr<GlxDrawable>;

}  // namespace fgl::glx

// A GLX context: an OSMesa context of the backend, bound to a drawable's
// buffers and image.
struct __GLXcontextRec {
  Display* dpy = nullptr;
  int screen = 0;
  const fgl::glx::Config* config = nullptr;
  OSMesaContext osmesa = nullptr;
  std::shared_ptr<fgl::glx::Image> image;  // the one given to OSMesaMakeCurrent
  // Held while bound, so a drawable destroyed meanwhile lives until unbound.
  fgl::glx::DrawablePtr draw, read;
  int read_width = 0, read_height = 0;  // the read drawable's size when bound
  bool bound = false;              // current to some thread
  bool destroy_requested = false;  // glXDestroyContext while bound
};

namespace fgl::glx {

// One lock for the context and drawable registries. Recursive: the
// backend's glFinish calls back into after_flush().
std::recursive_mutex& registry_mutex();

// libX11 for a display the program gave, or nullptr (no display, no X).
const Xlib* x_for(Display* dpy);

bool is_context(GLXContext ctx);
GLXContext current_context();

// The registered drawable, or nullptr.
DrawablePtr find_drawable(Display* dpy, XID id);
// The drawable for glXMakeCurrent: registered, or a plain X window taken as
// one (GLX 1.2 allows windows without glXCreateWindow), with `config`.
DrawablePtr drawable_for_binding(Display* dpy, XID id, const Config* config);
void register_drawable(DrawablePtr d);
void unregister_drawable(Display* dpy, XID id);

// Re-reads a window's or pixmap's size from X (pbuffers keep theirs); false
// and `gone` set when X says the drawable is no longer there.
bool refresh_size(const Xlib& x, GlxDrawable& d);

// Shows the context's buffer in the drawable it draws to, and captures it
// when FIXEDGL_CAPTURE is set.
void present(GLXContext ctx);
// glXSwapBuffers of a drawable that is not the calling thread's draw
// drawable: its back buffer becomes the front and is shown, without a
// flush of any context; no effect where it has no back buffer.
void swap_drawable(GlxDrawable& d);
// Counts a swap of `d`, for GLX_EXT_buffer_age.
void note_swap(GlxDrawable& d, backend::BackBuffer back);
// glXCopySubBufferMESA's copy of `rect` (GL window coordinates) from the
// back buffer to the front, shown; no effect where there is no back buffer.
void copy_sub_buffer(GlxDrawable& d, const backend::Rect& rect);

// FIXEDGL_DEBUG: the reason a GLX call failed, on stderr.
void debug_note(const char* what);

}  // namespace fgl::glx
