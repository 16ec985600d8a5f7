// The drawing surface: colour and depth/stencil in llvmpipe's orientation
// (row 0 is the top row; OSMesa flips on the way out, osmesa.c
// osmesa_read_buffer), so window y maps to rows exactly as in the reference.
#pragma once

#include <cstdint>
#include <vector>

namespace fgl {

// The depth/stencil formats OSMesa chooses (osmesa.c
// OSMesaCreateContextAttribs): Z24_S8 keeps stencil in the top byte.
enum class DepthFormat { kNone, kZ16, kZ24X8, kZ24S8, kS8 };

struct Framebuffer {
  int width = 0;
  int height = 0;
  // RGBA8, byte order R, G, B, A in memory.
  std::vector<uint32_t> color;
  DepthFormat depth_format = DepthFormat::kNone;
  // A back buffer exists beside the front one (GLX double-buffered
  // visuals); OSMesa's buffers are single.
  bool double_buffered = false;
  std::vector<uint16_t> depth16;  // kZ16
  std::vector<uint32_t> depth32;  // kZ24X8 / kZ24S8 (depth in the low 24 bits) / kS8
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
};

}  // namespace fgl
