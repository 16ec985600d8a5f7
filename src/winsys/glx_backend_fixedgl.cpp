// The GLX layer's backend in libfixedgl.so: FixedGL's own OSMesa.
#include "winsys/glx/backend.h"
#include "state/context.h"
#include "winsys/osmesa_hooks.h"

namespace fgl::glx::backend {

void observe(OSMesaContext c, bool double_buffered) {
  winsys::OSMesaHooks hooks;
  hooks.double_buffered = double_buffered;
  hooks.after_present = double_buffered ? &front_buffer_flushed : &after_flush;
  hooks.viewport_changed = &glx::viewport_changed;
  winsys::set_osmesa_hooks(c, hooks);
}

std::shared_ptr<void> drawable_buffers() { return std::make_shared<Framebuffer>(); }

bool make_current(OSMesaContext c, const Buffers& draw, void* image, const Buffers& read) {
  const winsys::ReadFramebuffer read_fb{std::static_pointer_cast<Framebuffer>(read.buffers),
                                        read.width, read.height};
  return winsys::make_osmesa_current(c, std::static_pointer_cast<Framebuffer>(draw.buffers), image,
                                     draw.width, draw.height, read_fb);
}

void finish() { glFinish(); }

namespace {

BackBuffer back_buffer(winsys::SwappedBack s) {
  switch (s) {
    case winsys::SwappedBack::kKept: return BackBuffer::kKept;
    case winsys::SwappedBack::kOldFront: return BackBuffer::kOldFront;
    default: return BackBuffer::kNoSwap;
  }
}

}  // namespace

BackBuffer swap_buffers() {
  glFinish();
  return back_buffer(winsys::swap_osmesa_buffers(OSMesaGetCurrentContext()));
}

BackBuffer swap_drawable_buffers(const std::shared_ptr<void>& buffers, void* image, int width,
                                 int height) {
  if (!buffers) return BackBuffer::kNoSwap;
  return back_buffer(winsys::swap_framebuffer(*std::static_pointer_cast<Framebuffer>(buffers),
                                              image, width, height));
}

bool copy_sub_buffer(const std::shared_ptr<void>& buffers, void* image, int width, int height,
                     const Rect& rect) {
  const winsys::FramebufferRect r{rect.x, rect.y, rect.width, rect.height};
  return buffers && winsys::copy_framebuffer_rect(*std::static_pointer_cast<Framebuffer>(buffers),
                                                  image, width, height, r);
}

bool copy_context(OSMesaContext src, OSMesaContext dst, unsigned long mask) {
  winsys::copy_osmesa_context(src, dst, mask);
  return true;
}

void record_gl_error(GLenum error) {
  if (fgl::Context* ctx = fgl::current_context()) ctx->record_error(error);
}

__GLXextFuncPtr override_proc(const char*) { return nullptr; }

}  // namespace fgl::glx::backend
