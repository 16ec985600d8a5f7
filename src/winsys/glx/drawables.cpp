// GLX drawables: windows, pixmaps and pbuffers, their sizes and presentation.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>

#include "winsys/glx/backend.h"
#include "winsys/glx/state.h"

namespace fgl::glx {

namespace {

// Never destroyed: at exit the program has closed its displays, and a
// drawable's presenter would talk to a closed one.
std::map<std::pair<Display*, XID>, DrawablePtr>& drawables() {
  static auto* registry = new std::map<std::pair<Display*, XID>, DrawablePtr>;
  return *registry;
}

const Config* known_config(GLXFBConfig config) {
  for (const Config* c : all_configs())
    if (c == config) return c;
  return nullptr;
}

// The Visual to convert pixels for: a window's own, else the config's.
Visual* presentation_visual(const Xlib& x, const GlxDrawable& d, int screen) {
  if (d.kind == DrawableKind::kWindow) {
    XWindowAttributes attrs{};
    ErrorTrap trap(x, d.dpy);
    if (x.XGetWindowAttributes(d.dpy, d.id, &attrs) && !trap.failed()) return attrs.visual;
  }
  XVisualInfo tmpl{};
  tmpl.visualid = config_visual(x, d.dpy, screen, *d.config);
  int n = 0;
  XVisualInfo* vis = x.XGetVisualInfo(d.dpy, VisualIDMask, &tmpl, &n);
  Visual* visual = vis && n > 0 ? vis->visual : nullptr;
  if (vis) x.XFree(vis);
  return visual;
}

// Registers a drawable the program made with a config; its id, or None.
XID create_drawable(Display* dpy, GLXFBConfig config, XID id, DrawableKind kind) {
  const Xlib* x = x_for(dpy);
  const Config* c = known_config(config);
  if (!x || !c || id == None) return None;
  auto d = std::make_shared<GlxDrawable>();
  d->dpy = dpy;
  d->id = id;
  d->kind = kind;
  d->config = c;
  if (!refresh_size(*x, *d)) {  // GLXBadWindow / BadPixmap: no such drawable
    debug_note("the X drawable does not exist");
    return None;
  }
  register_drawable(d);
  return id;
}

int attrib_value(const int* attrib_list, int attribute, int fallback) {
  for (int i = 0; attrib_list && attrib_list[i] != None; i += 2)
    if (attrib_list[i] == attribute) return attrib_list[i + 1];
  return fallback;
}

}  // namespace

DrawablePtr find_drawable(Display* dpy, XID id) {
  std::lock_guard lock(registry_mutex());
  auto it = drawables().find({dpy, id});
  return it == drawables().end() ? nullptr : it->second;
}

DrawablePtr drawable_for_binding(Display* dpy, XID id, const Config* config) {
  if (DrawablePtr d = find_drawable(dpy, id)) return d;
  auto d = std::make_shared<GlxDrawable>();
  d->dpy = dpy;
  d->id = id;
  d->config = config;
  register_drawable(d);
  return d;
}

void register_drawable(DrawablePtr d) {
  std::lock_guard lock(registry_mutex());
  drawables()[{d->dpy, d->id}] = std::move(d);
}

void unregister_drawable(Display* dpy, XID id) {
  std::lock_guard lock(registry_mutex());
  drawables().erase({dpy, id});
}

bool refresh_size(const Xlib& x, GlxDrawable& d) {
  if (d.kind == DrawableKind::kPbuffer) return !d.gone;
  Window root;
  int px, py;
  unsigned w = 0, h = 0, border, depth;
  ErrorTrap trap(x, d.dpy);
  if (!x.XGetGeometry(d.dpy, d.id, &root, &px, &py, &w, &h, &border, &depth) || trap.failed()) {
    d.gone = true;
    return false;
  }
  d.width = int(w);
  d.height = int(h);
  d.depth = int(depth);
  return true;
}

namespace {

// Shows `image` in `d`. Under the registry lock: threads whose contexts
// draw into one drawable, or swap it, present through its one presenter.
void present_image(const Xlib& x, GlxDrawable& d, const Image& image, int screen) {
  capture_frame(image.pixels.data(), image.width, image.height);
  if (d.kind == DrawableKind::kPbuffer || d.gone) return;
  if (!d.presenter)
    d.presenter = std::make_unique<Presenter>(x, d.dpy, d.id,
                                              presentation_visual(x, d, screen), d.depth);
  if (!d.presenter->put(image.pixels.data(), image.width, image.height)) {
    d.gone = true;  // GLXBadDrawable: drawing goes on into the buffer
    debug_note("the drawable is gone; frames are no longer shown");
  }
}

}  // namespace

void present(GLXContext ctx) {
  const Xlib* x = x_for(ctx->dpy);
  std::lock_guard lock(registry_mutex());
  if (x && ctx->draw && ctx->image) present_image(*x, *ctx->draw, *ctx->image, ctx->screen);
}

void note_swap(GlxDrawable& d, backend::BackBuffer back) {
  std::lock_guard lock(registry_mutex());
  if (back == backend::BackBuffer::kNoSwap) return;
  // The old front holds the frame the swap before showed, if there was one
  // at this size (before it, only what was drawn into the front).
  if (back == backend::BackBuffer::kKept)
    d.back_age = 1;
  else
    d.back_age = d.swaps > 0 ? 2 : 0;
  ++d.swaps;
}

void copy_sub_buffer(GlxDrawable& d, const backend::Rect& rect) {
  const Xlib* x = x_for(d.dpy);
  std::lock_guard lock(registry_mutex());
  const std::shared_ptr<Image> image = d.image;
  if (!x || !d.config->double_buffer || !image) return;
  // The image is what the window shows: outside the rectangle it stays so.
  if (backend::copy_sub_buffer(d.buffers, image->pixels.data(), image->width, image->height, rect))
    present_image(*x, d, *image, x->XDefaultScreen(d.dpy));
}

void swap_drawable(GlxDrawable& d) {
  const Xlib* x = x_for(d.dpy);
  std::lock_guard lock(registry_mutex());
  // The image the contexts bound to it receive; none before the first bind.
  const std::shared_ptr<Image> image = d.image;
  if (!x || !d.config->double_buffer || !image) return;
  const backend::BackBuffer back =
      backend::swap_drawable_buffers(d.buffers, image->pixels.data(), image->width, image->height);
  note_swap(d, back);
  if (back != backend::BackBuffer::kNoSwap) present_image(*x, d, *image, x->XDefaultScreen(d.dpy));
}

void debug_note(const char* what) {
  static const bool debug = std::getenv("FIXEDGL_DEBUG") != nullptr;
  if (debug) std::fprintf(stderr, "FixedGL GLX: %s\n", what);
}

}  // namespace fgl::glx

using namespace fgl::glx;

FGL_GLX_EXPORT GLXWindow glXCreateWindow(Display* dpy, GLXFBConfig config, Window win,
                                         const int* /*attrib_list: none are defined*/) {
  return create_drawable(dpy, config, win, DrawableKind::kWindow);
}

// A GLXWindow goes with its X window (GLX 1.4 section 3.3.5): destroying
// it after the X window is GLXBadWindow.
FGL_GLX_EXPORT void glXDestroyWindow(Display* dpy, GLXWindow window) {
  const Xlib* x = x_for(dpy);
  DrawablePtr d = find_drawable(dpy, window);
  if (!x) return;
  if (!d || d->kind != DrawableKind::kWindow || !refresh_size(*x, *d))
    send_x_error(*x, dpy, kGlxBadWindow, true, window, kGlxDestroyWindowRequest);
  if (d) unregister_drawable(dpy, window);
}

FGL_GLX_EXPORT GLXPixmap glXCreatePixmap(Display* dpy, GLXFBConfig config, Pixmap pixmap,
                                         const int* /*attrib_list: none are defined*/) {
  return create_drawable(dpy, config, pixmap, DrawableKind::kPixmap);
}

FGL_GLX_EXPORT void glXDestroyPixmap(Display* dpy, GLXPixmap pixmap) {
  unregister_drawable(dpy, pixmap);
}

FGL_GLX_EXPORT GLXPixmap glXCreateGLXPixmap(Display* dpy, XVisualInfo* visual, Pixmap pixmap) {
  const Xlib* x = x_for(dpy);
  const Config* c = x && visual ? visual_config(*x, dpy, *visual) : nullptr;
  return c ? create_drawable(dpy, const_cast<Config*>(c), pixmap, DrawableKind::kPixmap) : None;
}

FGL_GLX_EXPORT void glXDestroyGLXPixmap(Display* dpy, GLXPixmap pixmap) {
  unregister_drawable(dpy, pixmap);
}

FGL_GLX_EXPORT GLXPbuffer glXCreatePbuffer(Display* dpy, GLXFBConfig config,
                                           const int* attrib_list) {
  const Xlib* x = x_for(dpy);
  const Config* c = known_config(config);
  const int w = attrib_value(attrib_list, GLX_PBUFFER_WIDTH, 0);
  const int h = attrib_value(attrib_list, GLX_PBUFFER_HEIGHT, 0);
  if (!x || !c || w < 0 || h < 0) return None;
  auto d = std::make_shared<GlxDrawable>();
  d->dpy = dpy;
  d->kind = DrawableKind::kPbuffer;
  d->config = c;
  d->width = w;
  d->height = h;
  {
    // A 1x1 pixmap only reserves the XID; the pbuffer's pixels are ours.
    ErrorTrap trap(*x, dpy);
    d->id = x->XCreatePixmap(dpy, x->XRootWindow(dpy, x->XDefaultScreen(dpy)), 1, 1, 24);
    if (trap.failed()) return None;
  }
  register_drawable(d);
  return d->id;
}

FGL_GLX_EXPORT void glXDestroyPbuffer(Display* dpy, GLXPbuffer pbuf) {
  const Xlib* x = x_for(dpy);
  DrawablePtr d = find_drawable(dpy, pbuf);
  if (!x || !d || d->kind != DrawableKind::kPbuffer) return;
  unregister_drawable(dpy, pbuf);
  ErrorTrap trap(*x, dpy);
  x->XFreePixmap(dpy, pbuf);
}

FGL_GLX_EXPORT void glXQueryDrawable(Display* dpy, GLXDrawable draw, int attribute,
                                     unsigned int* value) {
  const Xlib* x = x_for(dpy);
  if (!x || !value) return;
  DrawablePtr d = find_drawable(dpy, draw);
  GlxDrawable plain;  // a window never given to GLX: X still knows its size
  if (!d) {
    plain.dpy = dpy;
    plain.id = draw;
  }
  GlxDrawable& q = d ? *d : plain;
  if (draw == None || (!refresh_size(*x, q) && !d))
    return send_x_error(*x, dpy, kGlxBadDrawable, true, draw, kGlxGetDrawableAttributesRequest);
  switch (attribute) {
    case GLX_WIDTH: *value = unsigned(q.width); return;
    case GLX_HEIGHT: *value = unsigned(q.height); return;
    case GLX_PRESERVED_CONTENTS: *value = True; return;
    case GLX_LARGEST_PBUFFER: *value = False; return;
    case GLX_FBCONFIG_ID: *value = q.config ? unsigned(q.config->id) : 0; return;
    case GLX_BACK_BUFFER_AGE_EXT: {
      // Of the calling thread's draw drawable only (GLX_EXT_buffer_age).
      const GLXContext ctx = current_context();
      if (!d || !ctx || ctx->draw != d)
        return send_x_error(*x, dpy, kGlxBadDrawable, true, draw,
                            kGlxGetDrawableAttributesRequest);
      std::lock_guard lock(registry_mutex());
      *value = d->back_age;
      return;
    }
    default: *value = 0;  // GLX_SWAP_INTERVAL_EXT and others not offered
  }
}

FGL_GLX_EXPORT void glXSelectEvent(Display* dpy, GLXDrawable draw, unsigned long event_mask) {
  if (DrawablePtr d = find_drawable(dpy, draw)) d->event_mask = event_mask;
}

FGL_GLX_EXPORT void glXGetSelectedEvent(Display* dpy, GLXDrawable draw,
                                        unsigned long* event_mask) {
  DrawablePtr d = find_drawable(dpy, draw);
  if (event_mask) *event_mask = d ? d->event_mask : 0;
}
