// The OSMesa API: rendering into a buffer the caller owns, with Mesa 22's
// gallium OSMesa behaviour (src/gallium/frontends/osmesa/osmesa.c).
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "api/api.h"
#include "api/procs.h"
#include "state/attrib_stack.h"
#include "state/context.h"
#include "winsys/osmesa_hooks.h"
#include "tnl/assembly.h"

struct osmesa_context {
  fgl::Context gl;
  GLenum format = OSMESA_RGBA;
  fgl::DepthFormat depth_format = fgl::DepthFormat::kNone;
  // OSMESA_ACCUM_BITS > 0 gives an accumulation buffer, always 16 bits a
  // channel (osmesa.c: PIPE_FORMAT_R16G16B16A16_SNORM).
  bool accum = false;
  // The framebuffer drawn into: the context's own, or a window system's
  // (a GLX drawable's, shared by the contexts bound to it) from the next
  // OSMesaMakeCurrent on (attach_osmesa_framebuffer).
  fgl::Framebuffer own_fb;
  std::shared_ptr<fgl::Framebuffer> attached_fb, next_fb;
  fgl::Framebuffer* fb = &own_fb;
  // A window system's separate read framebuffer (glXMakeContextCurrent's
  // read drawable), held while bound; none reads `fb`.
  std::shared_ptr<fgl::Framebuffer> read_fb;
  // The bound user buffer, and the size it was bound with: another context
  // may resize an attached framebuffer under it.
  void* buffer = nullptr;
  int buffer_width = 0, buffer_height = 0;
  GLenum type = 0;
  int row_length = 0;  // OSMESA_ROW_LENGTH, 0 = the width
  bool y_up = true;    // OSMESA_Y_UP
  // OSMesaGetDepthBuffer's copy, refreshed at every flush once asked for.
  std::vector<uint8_t> depth_copy;
  fgl::winsys::OSMesaHooks hooks;  // a window system's, see osmesa_hooks.h
};

namespace {

using fgl::DepthFormat;

// llvmpipe's PIPE_CAP_MAX_TEXTURE_2D_SIZE, which OSMESA_MAX_WIDTH reports.
constexpr int kMaxSize = 16384;

// osmesa_choose_format: which (format, type) pairs have a render target.
// FixedGL renders 8-bit channels; GL_UNSIGNED_SHORT and GL_FLOAT targets are
// not implemented yet and fail as an unsupported pair would.
int bytes_per_pixel(GLenum format, GLenum type) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB: return type == GL_UNSIGNED_BYTE ? 4 : 0;
    case OSMESA_RGB: return type == GL_UNSIGNED_BYTE ? 3 : 0;
    case OSMESA_RGB_565: return type == GL_UNSIGNED_SHORT_5_6_5 ? 2 : 0;
    default: return 0;  // OSMESA_BGR and colour index have no gallium format
  }
}

// Depth/stencil format choice of OSMesaCreateContextAttribs.
DepthFormat choose_depth_format(int depth_bits, int stencil_bits) {
  if (depth_bits > 0 && stencil_bits > 0) return DepthFormat::kZ24S8;
  if (stencil_bits > 0) return DepthFormat::kS8;
  if (depth_bits >= 24) return DepthFormat::kZ24X8;
  if (depth_bits >= 16) return DepthFormat::kZ16;
  return DepthFormat::kNone;
}

void write_pixel(GLenum format, uint32_t rgba, uint8_t* dst) {
  const uint8_t r = uint8_t(rgba), g = uint8_t(rgba >> 8), b = uint8_t(rgba >> 16),
                a = uint8_t(rgba >> 24);
  switch (format) {
    case OSMESA_RGBA: std::memcpy(dst, &rgba, 4); break;
    case OSMESA_BGRA: dst[0] = b, dst[1] = g, dst[2] = r, dst[3] = a; break;
    case OSMESA_ARGB: dst[0] = a, dst[1] = r, dst[2] = g, dst[3] = b; break;
    case OSMESA_RGB: dst[0] = r, dst[1] = g, dst[2] = b; break;
    default: {  // B5G6R5: red in the top bits of a native 16-bit word
      const uint16_t v = uint16_t(((r * 31 + 127) / 255) << 11 | ((g * 63 + 127) / 255) << 5 |
                                  ((b * 31 + 127) / 255));
      std::memcpy(dst, &v, 2);
    }
  }
}

// osmesa_read_buffer: the whole image of one colour buffer, flipped when y
// is up.
void copy_color_to_user(osmesa_context& c, const uint32_t* color) {
  const int bpp = bytes_per_pixel(c.format, c.type);
  // A row length shorter than the image would make the last row run past a
  // buffer sized for it; FixedGL then writes only row-length pixels a row.
  const int row_pixels = c.row_length > 0 ? c.row_length : c.fb->width;
  const int copy_pixels = std::min(row_pixels, c.fb->width);
  const size_t stride = size_t(bpp) * size_t(row_pixels);
  auto* base = static_cast<uint8_t*>(c.buffer);
  for (int row = 0; row < c.fb->height; ++row) {
    const int dst_row = c.y_up ? c.fb->height - 1 - row : row;
    uint8_t* dst = base + size_t(dst_row) * stride;
    const uint32_t* src = color + size_t(row) * size_t(c.fb->width);
    if (c.format == OSMESA_RGBA)  // the framebuffer's own layout
      std::memcpy(dst, src, size_t(copy_pixels) * 4);
    else
      for (int x = 0; x < copy_pixels; ++x) write_pixel(c.format, src[x], dst + size_t(x) * bpp);
  }
}

int depth_bytes(DepthFormat f) {
  switch (f) {
    case DepthFormat::kZ16: return 2;
    // Mesa's OSMesaGetDepthBuffer fails for the stencil-only S8 buffer (it
    // finds no depth/stencil texture), though drawing uses the stencil.
    case DepthFormat::kS8: return 0;
    case DepthFormat::kNone: return 0;
    default: return 4;
  }
}

// The depth/stencil copy is always flipped to y-up, whatever OSMESA_Y_UP says.
void copy_depth(osmesa_context& c) {
  const int bytes = depth_bytes(c.fb->depth_format);
  const size_t w = size_t(c.fb->width), h = size_t(c.fb->height);
  c.depth_copy.resize(w * h * size_t(bytes));
  for (size_t row = 0; row < h; ++row) {
    uint8_t* dst = &c.depth_copy[(h - 1 - row) * w * size_t(bytes)];
    const void* src = bytes == 2 ? static_cast<const void*>(&c.fb->depth16[row * w])
                                 : static_cast<const void*>(&c.fb->depth32[row * w]);
    std::memcpy(dst, src, w * size_t(bytes));
  }
}

// glFlush/glFinish. A double-buffered (GLX) framebuffer's front buffer is
// the window's: it is shown only when drawn to since it was last shown
// (st_manager_flush_frontbuffer); its back buffer waits for the swap.
// False when another context sharing the framebuffer resized it since `c`
// bound its buffer: nothing is copied into the buffer, which is too small.
bool buffer_fits(const osmesa_context& c) {
  return c.buffer && c.fb->width == c.buffer_width && c.fb->height == c.buffer_height;
}

void present(fgl::Context& gl) {
  auto& c = *static_cast<osmesa_context*>(gl.winsys);
  if (!buffer_fits(c)) return;
  if (c.fb->double_buffered) {
    if (!c.fb->front_drawn) return;
    c.fb->front_drawn = false;
  }
  copy_color_to_user(c, c.fb->pixels(fgl::kFrontLeftBuffer));
  if (!c.depth_copy.empty()) copy_depth(c);
  if (c.hooks.after_present) c.hooks.after_present();
}

void viewport_changed(fgl::Context& gl) {
  auto& c = *static_cast<osmesa_context*>(gl.winsys);
  if (c.hooks.viewport_changed) c.hooks.viewport_changed();
}

bool valid_format(GLenum format) {
  switch (format) {
    case OSMESA_COLOR_INDEX:
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
    case OSMESA_BGR:
    case OSMESA_RGB_565: return true;
    default: return false;
  }
}

}  // namespace

void fgl::winsys::set_osmesa_hooks(OSMesaContext c, const OSMesaHooks& hooks) {
  c->hooks = hooks;
  c->gl.viewport_changed = hooks.viewport_changed ? &viewport_changed : nullptr;
  const GLenum initial = hooks.double_buffered ? GL_BACK : GL_FRONT;
  c->gl.color_buffer.draw_buffer = initial;
  c->gl.pixel_mode.read_buffer = initial;
}

void fgl::winsys::copy_osmesa_context(OSMesaContext src, OSMesaContext dst, unsigned long mask) {
  // Attributes given since the last draw are still in the vertex store.
  if (fgl::current_context() == &src->gl && !src->gl.inside_begin_end)
    fgl::tnl::flush_vertices(src->gl);
  fgl::restore_attribs(dst->gl, fgl::save_attribs(src->gl, GLbitfield(mask)));
}

namespace {

fgl::winsys::SwappedBack swap_saying_what(fgl::Framebuffer& fb) {
  // Framebuffer::swap_buffers exchanges the two once the front is in use.
  const bool exchanged = fb.front_in_use;
  fb.swap_buffers();
  return exchanged ? fgl::winsys::SwappedBack::kOldFront : fgl::winsys::SwappedBack::kKept;
}

}  // namespace

fgl::winsys::SwappedBack fgl::winsys::swap_osmesa_buffers(OSMesaContext c) {
  if (!c || !buffer_fits(*c) || !c->fb->double_buffered) return SwappedBack::kNoSwap;
  copy_color_to_user(*c, c->fb->color.data());
  return swap_saying_what(*c->fb);
}

fgl::winsys::SwappedBack fgl::winsys::swap_framebuffer(Framebuffer& fb, void* image, int width,
                                                       int height) {
  if (!fb.double_buffered || fb.width != width || fb.height != height)
    return SwappedBack::kNoSwap;
  // The framebuffer's own layout: RGBA bytes, row 0 on top.
  std::memcpy(image, fb.color.data(), size_t(width) * size_t(height) * 4);
  return swap_saying_what(fb);
}

bool fgl::winsys::copy_framebuffer_rect(Framebuffer& fb, void* image, int width, int height,
                                        const FramebufferRect& rect) {
  if (!fb.double_buffered || fb.width != width || fb.height != height) return false;
  // In 64 bits: the program's rectangle may reach past INT_MAX.
  const auto cut = [](int64_t v, int64_t lo, int64_t hi) { return int(std::clamp(v, lo, hi)); };
  const int x0 = cut(rect.x, 0, width), x1 = cut(int64_t(rect.x) + rect.width, x0, width);
  const int y0 = cut(rect.y, 0, height), y1 = cut(int64_t(rect.y) + rect.height, y0, height);
  uint32_t* front = fb.pixels(kFrontLeftBuffer);
  auto* shown = static_cast<uint32_t*>(image);
  for (int y = y0; y < y1; ++y) {
    const size_t row = size_t(height - 1 - y) * size_t(width);  // GL y is up
    const size_t bytes = size_t(x1 - x0) * 4;
    std::memcpy(&front[row + size_t(x0)], &fb.color[row + size_t(x0)], bytes);
    std::memcpy(&shown[row + size_t(x0)], &fb.color[row + size_t(x0)], bytes);
  }
  return true;
}

FGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribs,
                                                               OSMesaContext sharelist) {
  GLenum format = GL_RGBA;
  int depth_bits = 0, stencil_bits = 0, accum_bits = 0;
  for (int i = 0; attribs && attribs[i]; i += 2) {
    const int value = attribs[i + 1];
    switch (attribs[i]) {
      case OSMESA_FORMAT:
        if (!valid_format(GLenum(value))) return nullptr;
        format = GLenum(value);
        break;
      case OSMESA_DEPTH_BITS:
        if (value < 0) return nullptr;
        depth_bits = value;
        break;
      case OSMESA_STENCIL_BITS:
        if (value < 0) return nullptr;
        stencil_bits = value;
        break;
      case OSMESA_ACCUM_BITS:
        if (value < 0) return nullptr;
        accum_bits = value;
        break;
      case OSMESA_PROFILE:
        if (value != OSMESA_CORE_PROFILE && value != OSMESA_COMPAT_PROFILE) return nullptr;
        // FixedGL is a compatibility-profile GL 1.x; a core context cannot be had.
        if (value == OSMESA_CORE_PROFILE) return nullptr;
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION:
        if (value < 1) return nullptr;
        break;
      case OSMESA_CONTEXT_MINOR_VERSION:
        if (value < 0) return nullptr;
        break;
      default:
        std::fprintf(stderr, "Bad attribute in OSMesaCreateContextAttribs()\n");
        return nullptr;
    }
  }
  auto* c = new (std::nothrow) osmesa_context;
  if (!c) return nullptr;
  c->format = format;
  c->depth_format = choose_depth_format(depth_bits, stencil_bits);
  c->accum = accum_bits > 0;
  c->gl.present = &present;
  c->gl.winsys = c;
  // Display lists and buffer objects are the share group's (Mesa's
  // st_api create_context with its shared context).
  if (sharelist) c->gl.shared = sharelist->gl.shared;
  return c;
}

FGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depth_bits,
                                                           GLint stencil_bits, GLint accum_bits,
                                                           OSMesaContext sharelist) {
  const int attribs[] = {OSMESA_FORMAT,       int(format),  OSMESA_DEPTH_BITS, depth_bits,
                         OSMESA_STENCIL_BITS, stencil_bits, OSMESA_ACCUM_BITS, accum_bits,
                         0};
  return OSMesaCreateContextAttribs(attribs, sharelist);
}

FGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

FGL_EXPORT void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c) {
  if (!c) return;
  if (fgl::current_context() == &c->gl) fgl::set_current_context(nullptr);
  delete c;
}

namespace {

// Whether `fb` must be remade for `c` at a size: a window system's
// framebuffer only when its size or buffers change, as other contexts
// share it (and their drawing in it is kept).
bool needs_resize(const osmesa_context& c, const fgl::Framebuffer& fb, int width, int height) {
  return fb.width != width || fb.height != height || fb.depth_format != c.depth_format ||
         fb.has_accum() != c.accum;
}

// The framebuffer `c` draws into from now on: `attached` when given, else
// the context's own (remade on a new type too, as Mesa's OSMesa finds
// another buffer for another format).
void bind_framebuffer(osmesa_context& c, std::shared_ptr<fgl::Framebuffer> attached, GLenum type,
                      int width, int height) {
  fgl::Framebuffer* fb = attached ? attached.get() : &c.own_fb;
  const bool remade = needs_resize(c, *fb, width, height) || (!attached && c.type != type);
  if (remade) fb->resize(width, height, c.depth_format, c.accum);
  if (remade || fb != c.fb || c.type != type) c.depth_copy.clear();
  fb->double_buffered = c.hooks.double_buffered;
  c.attached_fb = std::move(attached);
  c.fb = fb;
}

// A separate read framebuffer at the read drawable's size, with the
// context's buffers (GLX requires the read drawable to be compatible).
void bind_read_framebuffer(osmesa_context& c, std::shared_ptr<fgl::Framebuffer> read, int width,
                           int height) {
  if (read && read.get() != c.fb) {
    if (needs_resize(c, *read, width, height)) read->resize(width, height, c.depth_format, c.accum);
    read->double_buffered = c.hooks.double_buffered;
  } else {
    read.reset();
  }
  c.read_fb = std::move(read);
  c.gl.read_framebuffer = c.read_fb ? c.read_fb.get() : c.fb;
}

GLboolean make_current(OSMesaContext c, std::shared_ptr<fgl::Framebuffer> attached, void* buffer,
                       GLenum type, GLsizei width, GLsizei height,
                       const fgl::winsys::ReadFramebuffer& read = {}) {
  // Leaving a context flushes its buffered vertices (_mesa_make_current).
  if (fgl::Context* old = fgl::current_context(); old && !old->inside_begin_end)
    fgl::tnl::flush_vertices(*old);
  if (!c && !buffer) {
    fgl::set_current_context(nullptr);
    return GL_TRUE;
  }
  if (!c || !buffer || width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    return GL_FALSE;
  if (bytes_per_pixel(c->format, type) == 0) {
    std::fprintf(stderr, "OSMesaMakeCurrent(unsupported format/type)\n");
    return GL_FALSE;
  }
  bind_framebuffer(*c, std::move(attached), type, width, height);
  c->buffer = buffer;
  c->buffer_width = width;
  c->buffer_height = height;
  c->type = type;
  c->gl.draw_buffer = c->fb;
  bind_read_framebuffer(*c, read.fb, read.width, read.height);
  c->gl.dirty = true;
  if (!c->gl.viewport.initialized) {
    c->gl.viewport.width = width;
    c->gl.viewport.height = height;
    c->gl.viewport.initialized = true;
    c->gl.scissor.width = width;  // the scissor box starts as the first window
    c->gl.scissor.height = height;
  }
  fgl::set_current_context(&c->gl);
  return GL_TRUE;
}

}  // namespace

GLboolean fgl::winsys::make_osmesa_current(OSMesaContext c, std::shared_ptr<Framebuffer> fb,
                                           void* buffer, GLsizei width, GLsizei height,
                                           const ReadFramebuffer& read) {
  return make_current(c, std::move(fb), buffer, GL_UNSIGNED_BYTE, width, height, read);
}

FGL_EXPORT GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void* buffer, GLenum type,
                                                  GLsizei width, GLsizei height) {
  return make_current(c, nullptr, buffer, type, width, height);
}

FGL_EXPORT OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
  fgl::Context* gl = fgl::current_context();
  return gl && gl->present == &present ? static_cast<osmesa_context*>(gl->winsys) : nullptr;
}

FGL_EXPORT void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  osmesa_context* c = OSMesaGetCurrentContext();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value >= 0) c->row_length = value;
      break;
    case OSMESA_Y_UP: c->y_up = value != 0; break;
    default: std::fprintf(stderr, "Invalid pname in OSMesaPixelStore()\n");
  }
}

FGL_EXPORT void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  osmesa_context* c = OSMesaGetCurrentContext();
  if (!value) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c && c->buffer ? c->fb->width : 0; return;
    case OSMESA_HEIGHT: *value = c && c->buffer ? c->fb->height : 0; return;
    case OSMESA_FORMAT: *value = c ? GLint(c->format) : 0; return;
    case OSMESA_TYPE: *value = c ? GLint(c->type) : 0; return;
    case OSMESA_ROW_LENGTH: *value = c ? c->row_length : 0; return;
    case OSMESA_Y_UP: *value = c ? c->y_up : 0; return;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: *value = kMaxSize; return;
    default: std::fprintf(stderr, "Invalid pname in OSMesaGetIntegerv()\n");
  }
}

FGL_EXPORT GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width,
                                                     GLint* height, GLint* bytes_per_value,
                                                     void** buffer) {
  if (!c || !width || !height || !bytes_per_value || !buffer) return GL_FALSE;
  const int bytes = depth_bytes(c->fb->depth_format);
  if (!c->buffer || bytes == 0) {
    *width = *height = *bytes_per_value = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  *width = c->fb->width;
  *height = c->fb->height;
  *bytes_per_value = bytes;
  if (c->depth_copy.empty()) copy_depth(*c);
  *buffer = c->depth_copy.data();
  return GL_TRUE;
}

FGL_EXPORT GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width,
                                                     GLint* height, GLint* format,
                                                     void** buffer) {
  if (!c || !width || !height || !format || !buffer) return GL_FALSE;
  if (!c->buffer) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  *width = c->fb->width;
  *height = c->fb->height;
  *format = GLint(c->format);
  *buffer = c->buffer;
  return GL_TRUE;
}

FGL_EXPORT void GLAPIENTRY OSMesaColorClamp(GLboolean /*enable*/) {
  // Only 8-bit targets exist so far, where fragment colours always saturate.
}

FGL_EXPORT OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* name) {
  struct NamedProc {
    const char* name;
    OSMESAproc proc;
  };
  static const NamedProc kProcs[] = {
      {"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(&OSMesaCreateContext)},
      {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextExt)},
      {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextAttribs)},
      {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(&OSMesaDestroyContext)},
      {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent)},
      {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(&OSMesaGetCurrentContext)},
      {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(&OSMesaPixelStore)},
      {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(&OSMesaGetIntegerv)},
      {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetDepthBuffer)},
      {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetColorBuffer)},
      {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(&OSMesaGetProcAddress)},
      {"OSMesaColorClamp", reinterpret_cast<OSMESAproc>(&OSMesaColorClamp)},
  };
  if (!name) return nullptr;
  for (const NamedProc& p : kProcs)
    if (std::strcmp(p.name, name) == 0) return p.proc;
  return reinterpret_cast<OSMESAproc>(fgl::api::find_gl_proc(name));
}
