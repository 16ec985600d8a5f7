#include "raster/readback.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "numerics/numerics.h"
#include "raster/image_layout.h"
#include "raster/draw_target.h"
#include "raster/pixels.h"

namespace fgl::raster {

namespace {

int type_size(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT: return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return 4;
    default: return 0;
  }
}

// Stores a normalized value in [0,1] as `type` (GL 1.x table 2.9 inverted;
// Mesa's FLOAT_TO_* macros for the signed types).
void store(GLenum type, double f, uint8_t* dst) {
  switch (type) {
    case GL_UNSIGNED_BYTE: *dst = uint8_t(f * 255.0 + 0.5); break;
    case GL_BYTE: *reinterpret_cast<int8_t*>(dst) = int8_t((int(255.0 * f) - 1) / 2); break;
    case GL_UNSIGNED_SHORT: {
      const uint16_t v = uint16_t(f * 65535.0 + 0.5);
      std::memcpy(dst, &v, 2);
      break;
    }
    case GL_SHORT: {
      const int16_t v = int16_t((int(65535.0 * f) - 1) / 2);
      std::memcpy(dst, &v, 2);
      break;
    }
    case GL_UNSIGNED_INT: {
      const uint32_t v = uint32_t(f * 4294967295.0 + 0.5);
      std::memcpy(dst, &v, 4);
      break;
    }
    case GL_INT: {
      const int32_t v = int32_t((int64_t(4294967295.0 * f) - 1) / 2);
      std::memcpy(dst, &v, 4);
      break;
    }
    default: {
      const float v = float(f);
      std::memcpy(dst, &v, 4);
      break;
    }
  }
}

// Unpacked depth as a value in [0,1] (u_format_zs.c conversions).
double depth_unorm(const Framebuffer& fb, size_t idx) {
  if (fb.depth_format == DepthFormat::kZ16) return float(fb.depth16[idx] * float(1.0 / 0xffff));
  return float((fb.depth32[idx] & 0xffffff) * (1.0 / 0xffffff));
}

// Writes one depth value, exactly where the integer types allow it.
void store_depth(const Framebuffer& fb, size_t idx, GLenum type, uint8_t* dst) {
  const bool z16 = fb.depth_format == DepthFormat::kZ16;
  const uint32_t raw = z16 ? fb.depth16[idx] : (fb.depth32[idx] & 0xffffff);
  if (type == GL_UNSIGNED_INT) {
    const uint32_t v = z16 ? (raw << 16) | raw : (raw << 8) | (raw >> 16);
    std::memcpy(dst, &v, 4);
  } else if (type == GL_UNSIGNED_SHORT) {
    const uint16_t v = z16 ? uint16_t(raw) : uint16_t(raw >> 8);
    std::memcpy(dst, &v, 2);
  } else {
    store(type, depth_unorm(fb, idx), dst);
  }
}

uint8_t stencil_value(const Framebuffer& fb, size_t idx) {
  return uint8_t(fb.depth32[idx] >> fb.stencil_shift());
}

// _mesa_pack_stencil_span's transfer (_mesa_apply_stencil_transfer_ops):
// index shift and offset in the byte it reads (so they wrap), then
// GL_MAP_STENCIL's S_TO_S table, its float entry cast to the byte.
uint8_t transferred_stencil(const Context& ctx, uint8_t s) {
  const PixelModeState& pm = ctx.pixel_mode;
  s = uint8_t(shifted_index(pm, s));
  if (pm.map_stencil)
    s = uint8_t(numerics::truncate_to_int(ctx.pixel_maps.lookup(GL_PIXEL_MAP_S_TO_S, s)));
  return s;
}

// Stencil indices are integers, stored as values rather than normalized.
void store_index(GLenum type, uint32_t value, uint8_t* dst) {
  switch (type_size(type)) {
    case 1: *dst = uint8_t(value); break;
    case 2: {
      const uint16_t v = uint16_t(value);
      std::memcpy(dst, &v, 2);
      break;
    }
    default:
      if (type == GL_FLOAT) {
        const float v = float(value);
        std::memcpy(dst, &v, 4);
      } else {
        std::memcpy(dst, &value, 4);
      }
  }
}

uint8_t channel(uint32_t rgba, int ch) { return uint8_t(rgba >> (8 * ch)); }

// An 8-bit channel at `bits` bits as _mesa_unorm_to_unorm rescales it:
// narrower with rounding, wider by EXTEND_NORMALIZED_INT (multiply by
// max / 255 in integers, then repeat the top bits).
uint32_t rescale_unorm8(uint32_t x, int bits) {
  const uint32_t max = (1u << bits) - 1;
  if (bits < 8) return (x * max + 127) / 255;
  if (bits == 8) return x;
  return x * (max / 255) + (bits % 8 ? x >> (8 - bits % 8) : 0);
}

// One pixel in a packed type; `quantize(channel, bits)` gives a channel's
// value at its bits.
template <class Quantize>
void store_packed(const ColorLayout& layout, const PackedType& p, uint8_t* dst, Quantize&& quantize) {
  uint32_t value = 0;
  int shift = p.reversed ? 0 : 8 * p.bytes;
  for (int c = 0; c < layout.count; ++c) {
    const uint32_t v = quantize(layout.channel[c], p.bits[c]);
    if (!p.reversed) shift -= p.bits[c];
    value |= v << shift;
    if (p.reversed) shift += p.bits[c];
  }
  if (p.bytes == 1) *dst = uint8_t(value);
  if (p.bytes == 2) {
    const uint16_t v16 = uint16_t(value);
    std::memcpy(dst, &v16, 2);
  }
  if (p.bytes == 4) std::memcpy(dst, &value, 4);
}

void store_packed(uint32_t rgba, const ColorLayout& layout, const PackedType& p, uint8_t* dst) {
  store_packed(layout, p, dst, [&](int ch, int bits) { return rescale_unorm8(channel(rgba, ch), bits); });
}

// An 8-bit channel as `type`, as _mesa_format_convert converts unorm
// integers (_mesa_unorm_to_unorm, _mesa_unorm_to_snorm into one bit less,
// EXTEND_NORMALIZED_INT when widening; _mesa_unorm_to_float).
void store_unorm8(GLenum type, uint32_t c, uint8_t* out) {
  switch (type) {
    case GL_UNSIGNED_BYTE: *out = uint8_t(c); break;
    case GL_BYTE: *out = uint8_t((c * 127 + 127) / 255); break;
    case GL_UNSIGNED_SHORT: {
      const uint16_t v = uint16_t(c * 257);
      std::memcpy(out, &v, 2);
      break;
    }
    case GL_SHORT: {
      const uint16_t v = uint16_t(c * 128 + (c >> 1));
      std::memcpy(out, &v, 2);
      break;
    }
    case GL_UNSIGNED_INT: {
      const uint32_t v = c * 16843009u;  // 0xffffffff / 255
      std::memcpy(out, &v, 4);
      break;
    }
    case GL_INT: {
      const uint32_t v = c * 8421504u + (c >> 1);  // 0x7fffffff / 255
      std::memcpy(out, &v, 4);
      break;
    }
    default: {  // GL_FLOAT: times the float reciprocal (not a division)
      const float v = float(c) * (1.0f / 255.0f);
      std::memcpy(out, &v, 4);
    }
  }
}

// A pixel converted channel by channel from its bytes (glReadPixels
// without luminance or transfer operations).
void store_color(uint32_t rgba, const ColorLayout& layout, GLenum type, uint8_t* dst) {
  const size_t size = size_t(type_size(type));
  for (int c = 0; c < layout.count; ++c) {
    const int ch = layout.channel[c];
    store_unorm8(type, channel(rgba, ch < 0 ? 0 : ch), dst + size_t(c) * size);
  }
}

// _mesa_unorm_to_float of each byte: times the float reciprocal.
std::array<float, 4> unorm8_floats(uint32_t rgba) {
  std::array<float, 4> c;
  for (int i = 0; i < 4; ++i) c[size_t(i)] = float(channel(rgba, i)) * (1.0f / 255.0f);
  return c;
}

// _mesa_float_to_unorm and _mesa_float_to_snorm: the clamped value times
// the maximum, rounded half to even (the product in float).
uint32_t float_to_unorm(float x, int bits) {
  const uint64_t max = bits >= 32 ? 0xffffffffull : (1ull << bits) - 1;
  if (!(x >= 0.0f)) return 0;  // NaN too
  if (x > 1.0f) return uint32_t(max);
  return uint32_t(int64_t(std::nearbyint(x * float(max))));
}

int32_t float_to_snorm(float x, int bits) {
  const int64_t max = (int64_t(1) << (bits - 1)) - 1;
  if (x < -1.0f) return int32_t(-max);
  if (x > 1.0f) return int32_t(max);
  return int32_t(int64_t(std::nearbyint(x * float(max))));
}

// A pixel after the transfer operations (read_rgba_pixels' RGBA float
// path, _mesa_format_convert from RGBA32_FLOAT): luminance is R + G + B
// clamped (_mesa_pack_luminance_from_rgba_float).
void store_color_float(const std::array<float, 4>& c, const ColorLayout& layout, GLenum type,
                       uint8_t* dst) {
  const int size = type_size(type);
  for (int k = 0; k < layout.count; ++k) {
    const int ch = layout.channel[k];
    const float v = ch < 0 ? numerics::clamp01(c[0] + c[1] + c[2]) : c[size_t(ch)];
    uint8_t* out = dst + size_t(k) * size_t(size);
    switch (type) {
      case GL_UNSIGNED_BYTE: *out = uint8_t(float_to_unorm(v, 8)); break;
      case GL_BYTE: *out = uint8_t(int8_t(float_to_snorm(v, 8))); break;
      case GL_UNSIGNED_SHORT: {
        const uint16_t u = uint16_t(float_to_unorm(v, 16));
        std::memcpy(out, &u, 2);
        break;
      }
      case GL_SHORT: {
        const int16_t i = int16_t(float_to_snorm(v, 16));
        std::memcpy(out, &i, 2);
        break;
      }
      case GL_UNSIGNED_INT: {
        const uint32_t u = float_to_unorm(v, 32);
        std::memcpy(out, &u, 4);
        break;
      }
      case GL_INT: {
        const int32_t i = float_to_snorm(v, 32);
        std::memcpy(out, &i, 4);
        break;
      }
      default: std::memcpy(out, &v, 4); break;  // GL_FLOAT
    }
  }
}

// _mesa_apply_rgba_transfer_ops on a framebuffer pixel: scale and bias (a
// product and a sum, not fused), GL_MAP_COLOR (_mesa_map_rgba: the clamped
// value times size - 1, rounded half to even, indexes the map). Mesa then
// clamps only for luminance: _mesa_get_readpixels_transfer_ops drops the
// clamp for unsigned normalized buffers otherwise, so GL_FLOAT and the
// signed types can read values beyond [0, 1].
std::array<float, 4> transferred_color(const Context& ctx, uint32_t rgba, bool clamp) {
  const PixelModeState& pm = ctx.pixel_mode;
  std::array<float, 4> c = unorm8_floats(rgba);
  if (pm.scale_bias())
    for (size_t i = 0; i < 4; ++i) c[i] = numerics::mul_add<false>(c[i], pm.scale[i], pm.bias[i]);
  if (pm.map_color) {
    for (int i = 0; i < 4; ++i) {
      const PixelMap& map = *ctx.pixel_maps.find(GLenum(GL_PIXEL_MAP_R_TO_R + i));
      const float v = numerics::clamp01(c[size_t(i)]);
      c[size_t(i)] = map.values[size_t(std::nearbyint(v * float(map.size - 1)))];
    }
  }
  if (clamp)
    for (float& v : c) v = numerics::clamp01(v);
  return c;
}

// A colour pixel without transfer operations, as _mesa_format_convert
// converts it: channel by channel in integers, or with `float_luminance`
// and a luminance format, in floats (R + G + B, clamped).
void store_plain(uint32_t rgba, const ColorLayout& layout, const PackedType* packed, GLenum type,
                 bool float_luminance, uint8_t* dst) {
  if (packed)
    store_packed(rgba, layout, *packed, dst);
  else if (float_luminance && layout.has_luminance())
    store_color_float(unorm8_floats(rgba), layout, type, dst);
  else
    store_color(rgba, layout, type, dst);
}

// One colour pixel of glReadPixels in the client's format and type.
void store_color_pixel(const Context& ctx, uint32_t rgba, const ColorLayout& layout,
                       const PackedType* packed, GLenum type, bool transfer, uint8_t* dst) {
  // Luminance always goes through floats (convert_rgb_to_lum).
  if (!transfer) return store_plain(rgba, layout, packed, type, true, dst);
  const std::array<float, 4> c = transferred_color(ctx, rgba, layout.has_luminance());
  if (packed)
    store_packed(layout, *packed, dst, [&](int ch, int bits) { return float_to_unorm(c[size_t(ch)], bits); });
  else
    store_color_float(c, layout, type, dst);
}

}  // namespace

void pack_color(uint32_t rgba, GLenum format, GLenum type, uint8_t* dst) {
  // get_tex_rgba: luminance read as an unsigned type is clamped, which
  // sends it through floats; otherwise the conversion is direct, luminance
  // being red (the caller rebases).
  const bool unsigned_type = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT ||
                             type == GL_UNSIGNED_INT;
  if (const ColorLayout* layout = find_layout(format))
    store_plain(rgba, *layout, find_packed(type), type, unsigned_type, dst);
}

size_t packed_color_bytes(GLenum format, GLenum type) {
  const ColorLayout* layout = find_layout(format);
  if (!layout) return 0;
  if (const PackedType* packed = find_packed(type)) return size_t(packed->bytes);
  return size_t(layout->count) * size_t(type_size(type));
}

GLenum read_pixels(const Context& ctx, int x, int y, int width, int height, GLenum format,
                   GLenum type, void* pixels) {
  if (width < 0 || height < 0) return GL_INVALID_VALUE;
  const ColorLayout* layout = find_layout(format);
  const bool is_depth = format == GL_DEPTH_COMPONENT;
  const bool is_stencil = format == GL_STENCIL_INDEX;
  if (!layout && !is_depth && !is_stencil) return GL_INVALID_ENUM;
  const PackedType* packed = find_packed(type);
  if (!packed && type_size(type) == 0) return GL_INVALID_ENUM;
  if (packed) {
    const GLenum err = check_format_and_type(format, type);  // the packed types' formats
    if (err != GL_NO_ERROR) return err;
  }
  Framebuffer* fb = ctx.read_framebuffer;
  if (!fb) return GL_INVALID_OPERATION;
  if (layout && ctx.pixel_mode.read_buffer == GL_NONE) return GL_INVALID_OPERATION;  // no colour read buffer
  if ((is_depth && !fb->has_depth()) || (is_stencil && !fb->has_stencil()))
    return GL_INVALID_OPERATION;
  if (!pixels || width == 0 || height == 0) return GL_NO_ERROR;

  const int components = layout ? layout->count : 1;
  const size_t pixel_bytes =
      packed ? size_t(packed->bytes) : size_t(components) * size_t(type_size(type));
  const ImageLayout pl = image_layout(ctx.pack, width, pixel_bytes);
  uint8_t* const origin = static_cast<uint8_t*>(pixels);
  // Pixels outside the framebuffer are left untouched.
  const uint32_t* const color = layout ? fb->pixels(read_buffer(ctx)) : nullptr;
  // Scale, bias or colour maps send a colour read through floats.
  const bool transfer = ctx.pixel_mode.scale_bias() || ctx.pixel_mode.map_color;
  const int x0 = std::max(x, 0), x1 = std::min(x + width, fb->width);
  const int y0 = std::max(y, 0), y1 = std::min(y + height, fb->height);
  for (int wy = y0; wy < y1; ++wy) {
    uint8_t* row = origin + pl.offset(0, wy - y);
    const size_t fb_row = size_t(fb->height - 1 - wy) * size_t(fb->width);  // GL y is up
    for (int wx = x0; wx < x1; ++wx) {
      uint8_t* dst = row + size_t(wx - x) * pl.pixel_bytes;
      const size_t idx = fb_row + size_t(wx);
      if (layout)
        store_color_pixel(ctx, color[idx], *layout, packed, type, transfer, dst);
      else if (is_depth)
        store_depth(*fb, idx, type, dst);
      else
        store_index(type, transferred_stencil(ctx, stencil_value(*fb, idx)) & (type == GL_BYTE ? 0x7fu : 0xffu), dst);
    }
  }
  return GL_NO_ERROR;
}

}  // namespace fgl::raster
