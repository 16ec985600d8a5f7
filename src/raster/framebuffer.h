// The drawing surface: colour and depth/stencil in llvmpipe's orientation
// (row 0 is the top row; OSMesa flips on the way out, osmesa.c
// osmesa_read_buffer), so window y maps to rows exactly as in the reference.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace fgl {

// Buffers start on a cache line (malloc's large blocks are 16 bytes past
// one): a 64-pixel tile row is then whole cache lines, so tiles shaded on
// different threads share none, and eight-pixel chunks split fewer lines.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}  // NOLINT: rebinding
  T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, size_t) { ::operator delete(p, kAlignment); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};
template <class T>
using PixelVector = std::vector<T, CacheLineAllocator<T>>;

// The depth/stencil formats OSMesa chooses (osmesa.c
// OSMesaCreateContextAttribs): Z24_S8 keeps stencil in the top byte.
enum class DepthFormat { kNone, kZ16, kZ24X8, kZ24S8, kS8 };

// The colour buffers of a window-system framebuffer as Mesa's buffers.c
// names them: front-left, front-right, back-left, back-right; kAbsentBuffer
// for names that are valid but never exist here (aux buffers, FBO
// attachments). Only the left buffers ever exist (no stereo visuals).
enum ColorBufferBits : uint8_t {
  kFrontLeftBuffer = 1,
  kFrontRightBuffer = 2,
  kBackLeftBuffer = 4,
  kBackRightBuffer = 8,
  kAbsentBuffer = 16,
};

struct Framebuffer {
  int width = 0;
  int height = 0;
  // RGBA8, byte order R, G, B, A in memory. The back buffer of a
  // double-buffered (GLX) framebuffer, else the one front buffer (OSMesa's
  // buffers and single-buffered visuals).
  PixelVector<uint32_t> color;
  // The front buffer beside `color` when double-buffered: the image the
  // last glXSwapBuffers showed, or what was drawn into it since. Like Mesa's
  // xlib driver (xm_st.c xmesa_st_framebuffer_validate) it is in use only
  // from the first draw or read of the front on, until then a copy of the
  // back made at each swap (at the first use, if no swap came before).
  PixelVector<uint32_t> front;
  bool front_in_use = false;
  DepthFormat depth_format = DepthFormat::kNone;
  // A back buffer exists beside the front one (GLX double-buffered
  // visuals); OSMesa's buffers are single.
  bool double_buffered = false;
  // The separate front buffer was drawn to since the window system last
  // showed it (Mesa's st_renderbuffer::defined, st_manager_flush_frontbuffer).
  bool front_drawn = false;
  PixelVector<uint16_t> depth16;  // kZ16
  PixelVector<uint32_t> depth32;  // kZ24X8 / kZ24S8 (depth in the low 24 bits) / kS8
  // The accumulation buffer, R, G, B, A per pixel in the rows of `color`:
  // OSMesa's GL_RGBA16_SNORM renderbuffer, which main/accum.c reads and
  // writes on the CPU. Empty when the context was made without one.
  std::vector<int16_t> accum;
  static constexpr int kAccumBits = 16;

  // Mesa allocates the accumulation buffer with malloc (renderbuffer.c),
  // so its contents before the first clear are undefined; FixedGL's start
  // as zeros.
  void resize(int w, int h, DepthFormat format, bool with_accum = false);
  bool has_accum() const { return !accum.empty(); }
  bool has_depth() const {
    return depth_format == DepthFormat::kZ16 || depth_format == DepthFormat::kZ24X8 ||
           depth_format == DepthFormat::kZ24S8;
  }
  bool has_stencil() const {
    return depth_format == DepthFormat::kZ24S8 || depth_format == DepthFormat::kS8;
  }
  int depth_bits() const;
  int stencil_bits() const { return has_stencil() ? 8 : 0; }
  // Where the stencil byte sits in a depth32 word: Z24S8's top byte, S8's low.
  int stencil_shift() const { return depth_format == DepthFormat::kZ24S8 ? 24 : 0; }

  // The buffers that exist: front left, and back left when double-buffered.
  uint8_t existing_buffers() const {
    return kFrontLeftBuffer | (double_buffered ? kBackLeftBuffer : 0);
  }
  // The pixels of one existing buffer (kFrontLeftBuffer or kBackLeftBuffer),
  // making the separate front buffer if this is its first use.
  uint32_t* pixels(uint8_t buffer);
  // glXSwapBuffers: the front buffer takes the back's image. As Mesa's
  // xlib driver (xmesa_swap_st_framebuffer) the two are exchanged once the
  // front is in use, so the back then holds the old front (GLX leaves it
  // undefined); before that the back keeps its image and the front is a
  // copy of it. (Mesa has no front at all then, and makes it from the back
  // when first used, which can give a front read newer back drawing.)
  void swap_buffers();
};

// The buffers a glDrawBuffer (read = false) or glReadBuffer (read = true)
// name selects in `fb` (Mesa's draw_buffer_enum_to_bitmask and
// read_buffer_enum_to_index, after _mesa_back_to_front_if_single_buffered):
// 0 for a name that is no colour buffer name (GL_INVALID_ENUM).
uint8_t color_buffer_bits(const Framebuffer& fb, GLenum name, bool read);

}  // namespace fgl
