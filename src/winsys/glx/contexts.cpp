// GLX contexts: creation over the backend's OSMesa, binding to drawables per
// thread, buffer swaps and the drawable size that follows the window.
#include <set>

#include "winsys/glx/backend.h"
#include "winsys/glx/state.h"

namespace fgl::glx {

namespace {

// GLX 1.3 section 3.3.7: a context is current to one thread at a time.
thread_local GLXContext t_current = nullptr;

// Never destroyed, like the drawables: programs destroy contexts from
// atexit handlers (freeglut), after static destructors may have run.
std::set<GLXContext>& contexts() {
  static auto* registry = new std::set<GLXContext>;
  return *registry;
}

GLXContext create_context(Display* dpy, int screen, const Config* config, GLXContext share) {
  if (share && !is_context(share)) return nullptr;  // GLXBadContext
  OSMesaContext osmesa = OSMesaCreateContextExt(OSMESA_RGBA, config->depth_bits,
                                                config->stencil_bits, config->accum_bits,
                                                share ? share->osmesa : nullptr);
  if (!osmesa) return nullptr;
  backend::observe(osmesa, config->double_buffer);
  auto* ctx = new __GLXcontextRec;
  ctx->dpy = dpy;
  ctx->screen = screen;
  ctx->config = config;
  ctx->osmesa = osmesa;
  std::lock_guard lock(registry_mutex());
  contexts().insert(ctx);
  return ctx;
}

void destroy_now(GLXContext ctx) {
  {
    std::lock_guard lock(registry_mutex());
    contexts().erase(ctx);
  }
  OSMesaDestroyContext(ctx->osmesa);
  delete ctx;
}

// Points OSMesa at the draw drawable's buffers and an image of its current
// size, reading from the read drawable's buffers. OSMesa keeps the
// context's state (and its viewport) across buffers, as a resized X window
// keeps them under Mesa's xlib driver.
bool bind_buffer(GLXContext ctx) {
  std::lock_guard lock(registry_mutex());  // the drawables' images and buffers
  GlxDrawable& d = *ctx->draw;
  GlxDrawable& r = *ctx->read;
  if (d.width < 1 || d.height < 1 || r.width < 1 || r.height < 1) return false;
  if (!d.image || d.image->width != d.width || d.image->height != d.height) {
    d.image = std::make_shared<Image>(d.width, d.height);
    d.swaps = 0;  // the buffers are made anew at the new size
    d.back_age = 0;
  }
  if (!d.buffers) d.buffers = backend::drawable_buffers();
  if (!r.buffers) r.buffers = backend::drawable_buffers();
  // The old image is let go only once OSMesa has the new one: it may
  // still flush into the one it has while switching.
  const backend::Buffers read{r.buffers, r.width, r.height};
  if (!backend::make_current(ctx->osmesa, {d.buffers, d.width, d.height}, d.image->pixels.data(),
                             read))
    return false;
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 on top, as X images are
  ctx->image = d.image;
  ctx->read_width = r.width;
  ctx->read_height = r.height;
  return true;
}

// Re-reads the drawables' sizes and follows them (Mesa's xlib driver checks
// at glViewport and at swaps: xmesa_check_and_update_buffer_size).
void follow_drawable_size(GLXContext ctx) {
  const Xlib* x = x_for(ctx->dpy);
  std::lock_guard lock(registry_mutex());  // the drawables may be bound elsewhere too
  if (!x || !ctx->draw || !ctx->read || !refresh_size(*x, *ctx->draw)) return;
  if (ctx->read != ctx->draw && !refresh_size(*x, *ctx->read)) return;
  const GlxDrawable &d = *ctx->draw, &r = *ctx->read;
  if (!ctx->image || d.width != ctx->image->width || d.height != ctx->image->height ||
      r.width != ctx->read_width || r.height != ctx->read_height)
    bind_buffer(ctx);
}

// Drops the thread's binding; a context whose destruction was asked for
// while bound goes now (GLX 1.3 section 3.3.7).
void unbind_current() {
  GLXContext old = t_current;
  if (!old) return;
  t_current = nullptr;
  old->bound = false;
  old->draw.reset();
  old->read.reset();
  if (old->destroy_requested) destroy_now(old);
}

// The calling thread's context when `drawable` is its draw drawable.
GLXContext drawing_into(Display* dpy, GLXDrawable drawable) {
  GLXContext ctx = t_current;
  return ctx && ctx->dpy == dpy && ctx->draw && ctx->draw->id == drawable ? ctx : nullptr;
}

// An X error to report, when `failed` (GLXBadContext's code is 0).
struct XError {
  bool failed = false;
  int code = Success;
  bool glx_error = false;
  XID resource = None;
};

constexpr XError kNoError{};

XError release_current() {
  if (t_current) backend::finish();  // the implicit glFlush of a context switch
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  unbind_current();
  return kNoError;
}

// The drawable to bind `id` as, its size read from X; nullptr when X says
// there is no such drawable (an XID first seen here is then forgotten).
DrawablePtr existing_drawable(const Xlib& x, Display* dpy, GLXDrawable id, const Config* config) {
  const bool known = find_drawable(dpy, id) != nullptr;
  DrawablePtr d = drawable_for_binding(dpy, id, config);
  if (refresh_size(x, *d)) return d;
  if (!known) unregister_drawable(dpy, id);
  debug_note("glXMakeCurrent: the drawable does not exist");
  return nullptr;
}

// glXMakeContextCurrent's checks (GLX 1.4 section 3.3.7) and the binding.
XError make_current(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx) {
  if (!ctx) {
    if (draw != None || read != None) return {true, BadMatch, false, draw ? draw : read};
    return release_current();
  }
  const Xlib* x = x_for(dpy);
  std::lock_guard lock(registry_mutex());
  // The thread's binding again: nothing to do, even for a context whose
  // destruction waits for its release (Mesa's MakeContextCurrent).
  if (ctx == t_current && ctx->dpy == dpy && ctx->draw && ctx->draw->id == draw &&
      ctx->read && ctx->read->id == read)
    return kNoError;
  if (!x || !is_context(ctx) || ctx->destroy_requested) return {true, kGlxBadContext, true};
  if (ctx->bound && ctx != t_current) return {true, BadAccess, false};
  if (draw == None || read == None) return {true, BadMatch, false, draw ? draw : read};
  DrawablePtr d = existing_drawable(*x, dpy, draw, ctx->config);
  if (!d) return {true, kGlxBadDrawable, true, draw};
  DrawablePtr r = read == draw ? d : existing_drawable(*x, dpy, read, ctx->config);
  if (!r) return {true, kGlxBadDrawable, true, read};
  if (t_current && t_current != ctx) backend::finish();
  DrawablePtr keep_draw = ctx->draw, keep_read = ctx->read;
  ctx->draw = d;
  ctx->read = r;
  if (!bind_buffer(ctx)) {  // a drawable of no pixels, which X does not make
    ctx->draw = keep_draw;
    ctx->read = keep_read;
    return {true, BadAlloc, false};
  }
  if (t_current != ctx) unbind_current();
  t_current = ctx;
  ctx->bound = true;
  return kNoError;
}

// The binding, reporting its error as an X error of request `minor_opcode`.
Bool make_current_reporting(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx,
                            int minor_opcode) {
  const XError e = make_current(dpy, draw, read, ctx);
  if (!e.failed) return True;
  if (const Xlib* x = x_for(dpy))
    send_x_error(*x, dpy, e.code, e.glx_error, e.resource, minor_opcode);
  return False;
}

// glXCopyContext's checks (GLX 1.4 section 3.3.7) and the copy: contexts
// that are not ones are GLXBadContext, contexts of different displays or
// screens BadMatch, a destination current to any thread BadAccess.
XError copy_context(GLXContext src, GLXContext dst, unsigned long mask) {
  std::lock_guard lock(registry_mutex());
  if (!is_context(src) || !is_context(dst)) return {true, kGlxBadContext, true};
  if (src->dpy != dst->dpy || src->screen != dst->screen) return {true, BadMatch, false};
  if (dst->bound) return {true, BadAccess, false};
  if (!backend::copy_context(src->osmesa, dst->osmesa, mask))
    debug_note("glXCopyContext: the backend cannot copy contexts");
  return {};
}

}  // namespace

std::recursive_mutex& registry_mutex() {
  static auto* m = new std::recursive_mutex;
  return *m;
}

const Xlib* x_for(Display* dpy) { return dpy ? xlib() : nullptr; }

bool is_context(GLXContext ctx) {
  std::lock_guard lock(registry_mutex());
  return ctx && contexts().count(ctx) != 0;
}

GLXContext current_context() { return t_current; }

void after_flush() {
  GLXContext ctx = t_current;
  if (!ctx || ctx->config->double_buffer) return;
  present(ctx);  // single-buffered: the front buffer is the window
}

void front_buffer_flushed() {
  if (GLXContext ctx = t_current) present(ctx);
}

void viewport_changed() {
  if (GLXContext ctx = t_current) follow_drawable_size(ctx);
}

}  // namespace fgl::glx

using namespace fgl::glx;

FGL_GLX_EXPORT GLXContext glXCreateContext(Display* dpy, XVisualInfo* vis, GLXContext share_list,
                                           Bool /*direct: always, rendering is client-side*/) {
  const Xlib* x = x_for(dpy);
  const Config* config = x && vis ? visual_config(*x, dpy, *vis) : nullptr;
  if (!config) return nullptr;  // BadValue: not a GLX visual
  return create_context(dpy, vis->screen, config, share_list);
}

FGL_GLX_EXPORT GLXContext glXCreateNewContext(Display* dpy, GLXFBConfig config, int render_type,
                                              GLXContext share_list, Bool /*direct*/) {
  const Xlib* x = x_for(dpy);
  if (!x || render_type != GLX_RGBA_TYPE) return nullptr;
  for (const Config* c : all_configs())
    if (c == config) return create_context(dpy, x->XDefaultScreen(dpy), c, share_list);
  send_x_error(*x, dpy, kGlxBadFBConfig, true, None, kGlxCreateNewContextRequest);
  return nullptr;
}

FGL_GLX_EXPORT void glXDestroyContext(Display* /*dpy*/, GLXContext ctx) {
  std::lock_guard lock(registry_mutex());
  if (!is_context(ctx)) return;  // GLXBadContext
  if (ctx->bound)
    ctx->destroy_requested = true;
  else
    destroy_now(ctx);
}

FGL_GLX_EXPORT Bool glXMakeCurrent(Display* dpy, GLXDrawable drawable, GLXContext ctx) {
  return make_current_reporting(dpy, drawable, drawable, ctx, kGlxMakeCurrentRequest);
}

FGL_GLX_EXPORT Bool glXMakeContextCurrent(Display* dpy, GLXDrawable draw, GLXDrawable read,
                                          GLXContext ctx) {
  return make_current_reporting(dpy, draw, read, ctx, kGlxMakeContextCurrentRequest);
}

// GLX_SGI_make_current_read: glXMakeContextCurrent before GLX 1.3.
FGL_GLX_EXPORT Bool glXMakeCurrentReadSGI(Display* dpy, GLXDrawable draw, GLXDrawable read,
                                          GLXContext ctx) {
  return make_current_reporting(dpy, draw, read, ctx, kGlxVendorPrivateWithReplyRequest);
}

FGL_GLX_EXPORT GLXDrawable glXGetCurrentReadDrawableSGI(void) {
  return glXGetCurrentReadDrawable();
}

// GLX 1.4 section 3.3.10: the drawable's buffers are swapped whichever
// thread's context (if any) draws into it; only the calling thread's
// context, when the drawable is its draw drawable, is flushed first.
FGL_GLX_EXPORT void glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
  const Xlib* x = x_for(dpy);
  if (!x) return;
  if (GLXContext ctx = drawing_into(dpy, drawable)) {
    if (!ctx->config->double_buffer) return;  // no back buffer: no effect
    note_swap(*ctx->draw, backend::swap_buffers());
    present(ctx);
    follow_drawable_size(ctx);
    return;
  }
  DrawablePtr d = find_drawable(dpy, drawable);
  if (!d) return send_x_error(*x, dpy, kGlxBadDrawable, true, drawable, kGlxSwapBuffersRequest);
  swap_drawable(*d);
}

// GLX_MESA_copy_sub_buffer: a rectangle of the back buffer (x, y from the
// bottom left) is copied to the front and shown, flushing as
// glXSwapBuffers does; the back buffer keeps its image.
FGL_GLX_EXPORT void glXCopySubBufferMESA(Display* dpy, GLXDrawable drawable, int x, int y,
                                         int width, int height) {
  const Xlib* xl = x_for(dpy);
  if (!xl) return;
  DrawablePtr d;
  if (GLXContext ctx = drawing_into(dpy, drawable)) {
    backend::finish();
    d = ctx->draw;
  } else {
    d = find_drawable(dpy, drawable);
  }
  if (!d) return send_x_error(*xl, dpy, kGlxBadDrawable, true, drawable, kGlxVendorPrivateRequest);
  copy_sub_buffer(*d, {x, y, width, height});
}

FGL_GLX_EXPORT GLXContext glXGetCurrentContext(void) { return t_current; }

FGL_GLX_EXPORT Display* glXGetCurrentDisplay(void) { return t_current ? t_current->dpy : nullptr; }

FGL_GLX_EXPORT GLXDrawable glXGetCurrentDrawable(void) {
  return t_current && t_current->draw ? t_current->draw->id : None;
}

FGL_GLX_EXPORT GLXDrawable glXGetCurrentReadDrawable(void) {
  return t_current && t_current->read ? t_current->read->id : None;
}

FGL_GLX_EXPORT Bool glXIsDirect(Display* /*dpy*/, GLXContext ctx) { return is_context(ctx); }

FGL_GLX_EXPORT int glXQueryContext(Display* /*dpy*/, GLXContext ctx, int attribute, int* value) {
  if (!is_context(ctx)) return GLX_BAD_CONTEXT;
  switch (attribute) {
    case GLX_FBCONFIG_ID: *value = ctx->config->id; return Success;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_TYPE; return Success;
    case GLX_SCREEN: *value = ctx->screen; return Success;
    default: return GLX_BAD_ATTRIBUTE;
  }
}

FGL_GLX_EXPORT void glXCopyContext(Display* dpy, GLXContext src, GLXContext dst,
                                   unsigned long mask) {
  const Xlib* x = x_for(dpy);
  if (!x) return;
  if (const XError e = copy_context(src, dst, mask); e.failed)
    send_x_error(*x, dpy, e.code, e.glx_error, None, kGlxCopyContextRequest);
}

FGL_GLX_EXPORT void glXWaitGL(void) {
  if (t_current) backend::finish();
}

FGL_GLX_EXPORT void glXWaitX(void) {
  if (const Xlib* x = t_current ? x_for(t_current->dpy) : nullptr) x->XSync(t_current->dpy, False);
}
