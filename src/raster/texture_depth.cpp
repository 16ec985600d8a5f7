#include "raster/texture_depth.h"

#include <immintrin.h>

#include <cmath>
#include <cstring>
#include <utility>

#include "numerics/numerics.h"
#include "raster/image_layout.h"
#include "raster/texture_sample.h"

namespace fgl::raster {

namespace {

constexpr GLenum kUnsignedInt24_8 = 0x84FA, kHalfFloat = 0x140B;
constexpr GLenum kFloat32UnsignedInt24_8Rev = 0x8DAD;

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// The bytes of one client pixel of depth (or depth-stencil) data.
size_t pixel_bytes(GLenum type) {
  if (type == kUnsignedInt24_8) return 4;
  if (type == kFloat32UnsignedInt24_8Rev) return 8;  // the float, then the stencil word
  return size_t(base_type_bytes(type));
}

// _mesa_unpack_depth_span's conversion of one element to a float, and
// whether the type needs the clamp (the signed and float ones).
float element_value(GLenum type, uint32_t u, bool& clamp) {
  clamp = type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
          type == kHalfFloat || type == kFloat32UnsignedInt24_8Rev;
  switch (type) {
    case GL_UNSIGNED_BYTE: return numerics::ubyte_to_float(uint8_t(u));
    case GL_BYTE: return u & 0xffu ? numerics::byte_to_float(int8_t(u)) : 0.0f;  // BYTE_TO_FLOATZ
    case GL_UNSIGNED_SHORT: return numerics::ushort_to_float(uint16_t(u));
    case GL_SHORT: return u & 0xffffu ? numerics::short_to_float(int16_t(u)) : 0.0f;
    case GL_UNSIGNED_INT: return numerics::uint_to_float(u);
    case GL_INT: return numerics::int_to_float(int32_t(u));
    case kUnsignedInt24_8: return float(u >> 8) * (1.0f / float(0xffffff));
    case kHalfFloat: return half_to_float(uint16_t(u));
    default: {
      float f;
      std::memcpy(&f, &u, 4);
      return f;
    }
  }
}

// lp_build_clamped_float_to_unsigned_norm for 32 bits: scaled by 2^31,
// truncated, then rescaled from 2^32 to 2^32 - 1 by subtracting the top bit.
uint32_t float_to_unorm32(float f) {
  const uint32_t r = uint32_t(_mm_cvttss_si64(_mm_set_ss(f * 2147483648.0f)));
  return (r << 1) - (r >> 31);
}

// One client element as the texture's depth value.
uint32_t unpack_depth(const PixelModeState& pm, const TextureFormat& f, GLenum type,
                      const uint8_t* p, bool swap) {
  const int bits = f.depth;
  const bool transfer = pm.depth_scale != 1.0f || pm.depth_bias != 0.0f;
  if (!transfer && !f.depth_float) {
    // _mesa_texstore_can_use_memcpy (the format's own type, unswapped),
    // then _mesa_unpack_depth_span's special cases, which never swap.
    if (bits == 16 && type == GL_UNSIGNED_SHORT && !swap) return read_unsigned(p, 2, false);
    if (bits == 32 && type == GL_UNSIGNED_INT && !swap) return read_unsigned(p, 4, false);
    if (bits == 16 && type == GL_UNSIGNED_INT) return read_unsigned(p, 4, false) >> 16;
    if (bits == 32 && type == GL_UNSIGNED_SHORT) {
      const uint32_t s = read_unsigned(p, 2, false);
      return s | (s << 16);
    }
    if (bits == 24 && type == kUnsignedInt24_8) return read_unsigned(p, 4, false) >> 8;
  }
  bool clamp = false;
  const int bytes = type == kFloat32UnsignedInt24_8Rev ? 4 : base_type_bytes(type);
  float d = element_value(type, read_unsigned(p, bytes, swap), clamp);
  if (transfer) {
    d = d * pm.depth_scale + pm.depth_bias;
    clamp = true;
  }
  if (clamp) d = numerics::clamp01(d);  // CLAMP (util/macros.h): NaN to 0
  if (f.depth_float) return float_bits(d);
  // (GLuint)/(GLushort) casts; NaN truncates to 0 as x86-64 does it.
  if (bits == 16) return numerics::truncate_to_uint(d * 65535.0f) & 0xffffu;
  if (bits == 24) return numerics::truncate_to_uint(d * 16777215.0f);
  const double z = double(d) * 4294967295.0;
  return z >= 4294967295.0 ? 0xffffffffu : numerics::truncate_to_uint(z);
}

// u_format_zs.c's *_unpack_z_float.
float depth_to_float(uint32_t z, const TextureFormat& f) {
  const int bits = f.depth;
  if (f.depth_float) {
    float v;
    std::memcpy(&v, &z, 4);
    return v;
  }
  if (bits == 16) return float(z) * float(1.0 / 0xffff);
  if (bits == 24) return float(double(z) * (1.0 / 0xffffff));
  return float(double(z) * (1.0 / 0xffffffff));
}

template <class T>
void put(uint8_t* dst, T v, bool swap) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  std::memcpy(dst, b, sizeof(T));
}

// get_tex_memcpy: the format's own type, unswapped, is copied as stored.
bool copies_as_stored(const TextureFormat& f, GLenum type, bool swap) {
  if (swap || f.stencil) return false;
  if (f.depth_float) return type == GL_FLOAT;
  return (f.depth == 16 && type == GL_UNSIGNED_SHORT) || (f.depth == 32 && type == GL_UNSIGNED_INT);
}

// _mesa_float_to_half: round to nearest even, infinities and NaN kept.
uint16_t float_to_half(float f) {
  const uint32_t x = float_bits(f);
  const uint16_t sign = uint16_t((x >> 16) & 0x8000u);
  const uint32_t a = x & 0x7fffffffu;
  if (a >= 0x7f800000u) return uint16_t(sign | 0x7c00u | (a > 0x7f800000u ? 0x200u : 0u));
  if (a >= 0x477ff000u) return uint16_t(sign | 0x7c00u);  // rounds past 65504
  if (a < 0x38800000u)  // below 2^-14: a subnormal half, in units of 2^-24
    return uint16_t(sign | uint16_t(std::nearbyint(std::fabs(f) * 16777216.0f)));
  uint32_t h = (a - 0x38000000u) >> 13;
  const uint32_t rest = a & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h;
  return uint16_t(sign | h);
}

// _mesa_pack_depth_span for one value (depth scale and bias applied first,
// unclamped, as _mesa_scale_and_bias_depth leaves them).
void pack_depth(const PixelModeState& pm, float d, GLenum type, bool swap, uint8_t* dst) {
  if (pm.depth_scale != 1.0f || pm.depth_bias != 0.0f)
    d = numerics::clamp01(d * pm.depth_scale + pm.depth_bias);
  switch (type) {
    case GL_UNSIGNED_BYTE: *dst = uint8_t(numerics::truncate_to_int(d * 255.0f)); break;
    case GL_BYTE: *dst = uint8_t((numerics::truncate_to_int(255.0f * d) - 1) / 2); break;
    case GL_UNSIGNED_SHORT:
      put(dst, uint16_t(numerics::round_even_to_int(d * 65535.0f)), swap);
      break;
    case GL_SHORT: put(dst, int16_t((numerics::truncate_to_int(65535.0f * d) - 1) / 2), swap); break;
    case GL_UNSIGNED_INT: put(dst, numerics::truncate_to_uint(double(d) * 4294967295.0), swap); break;
    case GL_INT: put(dst, int32_t(_mm_cvttsd_si32(_mm_set_sd(2147483647.0 * double(d)))), swap); break;
    case kUnsignedInt24_8:
      put(dst, numerics::truncate_to_uint(double(d) * double(0xffffff)) << 8, swap);
      break;
    case kHalfFloat: put(dst, float_to_half(d), swap); break;
    default: put(dst, d, swap); break;
  }
}

}  // namespace

void store_depth_texture_image(const Context& ctx, const TextureFormat& format,
                               const ClientImage& image, const TexelOffset& at, TextureImage& img) {
  if (image.width <= 0 || image.height <= 0) return;
  const size_t bytes = pixel_bytes(image.type);
  for (int k = 0; k < image.depth; ++k) {
    const ImageLayout l = image_layout(slice_store(image.unpack, image.height, k), image.width, bytes);
    for (int j = 0; j < image.height; ++j)
      for (int i = 0; i < image.width; ++i) {
        const uint32_t z = image.pixels ? unpack_depth(ctx.pixel_mode, format, image.type,
                                                       image.pixels + l.offset(i, j),
                                                       image.unpack.swap_bytes)
                                        : 0u;
        img.texels[img.index(at.x + i, at.y + j, at.z + k)] = z;
      }
  }
}

void copy_depth_texture_image(const Context& ctx, const TextureFormat& format, int src_x,
                              int src_y, int width, int height, const TexelOffset& at,
                              TextureImage& img) {
  const Framebuffer* fb = ctx.read_framebuffer;
  const bool z16 = fb && fb->depth_format == DepthFormat::kZ16;
  const int src_bits = z16 ? 16 : 24;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const int64_t wx = int64_t(src_x) + i, wy = int64_t(src_y) + j;
      // _mesa_clip_copytexsubimage: texels whose source lies outside the
      // buffer are not written.
      if (!fb || !fb->has_depth() || wx < 0 || wy < 0 || wx >= fb->width || wy >= fb->height)
        continue;
      const size_t idx = size_t(fb->height - 1 - wy) * size_t(fb->width) + size_t(wx);
      uint32_t z = z16 ? fb->depth16[idx] : fb->depth32[idx] & 0xffffffu;
      // The same bits are copied (util_try_blit_via_copy_region); other
      // formats go through the blitter's depth-writing shader: the texel as
      // a float, stored as fragment depth is.
      if (format.depth != src_bits || format.depth_float) {
        const float f = soa::depth::texel_to_float(z, src_bits);
        z = format.depth_float   ? float_bits(f)
            : format.depth == 16 ? numerics::float_to_z16(f)
            : format.depth == 24 ? numerics::float_to_z24(f)
                                 : float_to_unorm32(f);
      }
      img.texels[img.index(at.x + i, at.y + j, at.z)] = z;
    }
}

void get_depth_texture_image(const Context& ctx, const TextureImage& img,
                             const PixelStoreState& pack, GLenum type, void* pixels) {
  const TextureFormat* f = image_format(img);
  if (!pixels || !f) return;
  const size_t bytes = pixel_bytes(type);
  uint8_t* out = static_cast<uint8_t*>(pixels);
  const bool copy = copies_as_stored(*f, type, pack.swap_bytes);
  for (int k = 0; k < img.depth; ++k) {
    const ImageLayout l = image_layout(slice_store(pack, img.height, k), img.width, bytes);
    for (int j = 0; j < img.height; ++j)
      for (int i = 0; i < img.width; ++i)
        if (copy)
          std::memcpy(out + l.offset(i, j), &img.texels[img.index(i, j, k)], bytes);
        else
          pack_depth(ctx.pixel_mode, depth_to_float(img.texels[img.index(i, j, k)], *f), type,
                   pack.swap_bytes, out + l.offset(i, j));
  }
}

}  // namespace fgl::raster
