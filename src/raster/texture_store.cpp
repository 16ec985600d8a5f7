#include "raster/texture_store.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "numerics/numerics.h"
#include "raster/draw_target.h"
#include "raster/image_layout.h"
#include "raster/readback.h"
#include "raster/texture_depth.h"

namespace fgl::raster {

namespace {

// One channel at `bits` bits (format_utils.h): _mesa_float_to_unorm
// (round half to even of the clamped value times the maximum) from a float
// source, _mesa_unorm_to_unorm from a byte one (Mesa's format conversion
// goes through bytes when neither side has more than 8 bits). Widened back
// to a byte by repeating the bits, as llvmpipe's AoS fetch widens the 4-
// and 5-bit formats (measured on glDrawPixels' 5-6-5 textures).
uint32_t quantize(float v, int bits, bool byte_source) {
  if (bits >= 8 || bits <= 0) return numerics::float_to_unorm8(v);
  const uint32_t max = (1u << bits) - 1;
  uint32_t q;
  if (byte_source) {
    q = (uint32_t(numerics::float_to_unorm8(v)) * max + 127) / 255;
  } else {
    const float c = v > 0.0f ? (v > 1.0f ? 1.0f : v) : 0.0f;  // NaN to 0
    q = uint32_t(std::nearbyint(c * float(max)));
  }
  uint32_t wide = 0;
  for (int filled = 0; filled < 8 + bits; filled += bits) wide = (wide << bits) | q;
  return (wide >> (((8 + bits - 1) / bits) * bits - 8)) & 0xffu;
}

// RGBA as the base format keeps it (Mesa's rebase in _mesa_texstore:
// luminance and intensity take red), packed; `q(c, bits)` gives channel c
// of the source stored in `bits` bits.
template <class Quantize>
uint32_t rebase(const TextureFormat& f, Quantize q) {
  uint32_t r = 0, g = 0, b = 0, a = 255;
  switch (f.base_format) {
    case GL_ALPHA: a = q(3, f.alpha); break;
    case GL_LUMINANCE: r = g = b = q(0, f.luminance); break;
    case GL_LUMINANCE_ALPHA:
      r = g = b = q(0, f.luminance);
      a = q(3, f.alpha);
      break;
    case GL_INTENSITY: r = g = b = a = q(0, f.intensity); break;
    case GL_RGB:
      r = q(0, f.red);
      g = q(1, f.green);
      b = q(2, f.blue);
      break;
    default:
      r = q(0, f.red);
      g = q(1, f.green);
      b = q(2, f.blue);
      a = q(3, f.alpha);
      break;
  }
  return r | (g << 8) | (b << 16) | (a << 24);
}

uint32_t texel_of(const TextureFormat& f, const std::array<float, 4>& c, bool byte_source) {
  return rebase(f, [&](int i, int bits) { return quantize(c[size_t(i)], bits, byte_source); });
}

// Every component of the format is stored in 8 bits (bytes go through
// _mesa_unorm_to_unorm unchanged).
bool all_8_bit(const TextureFormat& f) {
  for (int bits : {f.red, f.green, f.blue, f.alpha, f.luminance, f.intensity})
    if (bits != 0 && bits != 8) return false;
  return true;
}

// _mesa_scale_and_bias_rgba, then the clamp of the float unpack path.
std::array<float, 4> transfer(const PixelModeState& pm, std::array<float, 4> c) {
  if (!pm.scale_bias()) return c;
  for (size_t i = 0; i < 4; ++i) c[i] = numerics::clamp01(c[i] * pm.scale[i] + pm.bias[i]);
  return c;
}

bool is_byte_source(GLenum type) { return type == GL_UNSIGNED_BYTE; }

// The common upload, GL_RGBA or GL_RGB bytes into a texture of 8-bit
// components without transfer operations: the bytes rebased as they are.
bool store_bytes(const ClientImage& image, const TextureFormat& f, const TexelOffset& at,
                 TextureImage& img) {
  const int n = image.format == GL_RGBA ? 4 : image.format == GL_RGB ? 3 : 0;
  if (n == 0 || image.type != GL_UNSIGNED_BYTE || !all_8_bit(f) || image.unpack.swap_bytes)
    return false;
  const ImageLayout l = image_layout(image.unpack, image.width, size_t(n));
  const bool rgba = f.base_format == GL_RGBA;
  for (int j = 0; j < image.height; ++j) {
    const uint8_t* src = image.pixels + l.offset(0, j);
    uint32_t* dst = &img.texels[img.index(at.x, at.y + j, at.z)];
    for (int i = 0; i < image.width; ++i, src += n) {
      if (rgba && n == 4) {  // the most common case, without the rebase
        dst[i] = uint32_t(src[0]) | (uint32_t(src[1]) << 8) | (uint32_t(src[2]) << 16) |
                 (uint32_t(src[3]) << 24);
        continue;
      }
      dst[i] = rebase(f, [&](int c, int) { return c < n ? uint32_t(src[c]) : 255u; });
    }
  }
  return true;
}

// One slice: a 2D client image into slice at.z.
void store_slice(const Context& ctx, const TextureFormat& format, const ClientImage& image,
                 const TexelOffset& at, TextureImage& img) {
  if (image.pixels && !ctx.pixel_mode.scale_bias() && store_bytes(image, format, at, img)) return;
  const bool byte_source = is_byte_source(image.type) && !ctx.pixel_mode.scale_bias();
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      uint32_t texel = 0;
      if (image.pixels && image.format == GL_COLOR_INDEX)
        texel = texel_of(format, client_index_color(ctx, image, i, j), true);
      else if (image.pixels)
        texel = texel_of(format, transfer(ctx.pixel_mode, client_color(image, i, j)), byte_source);
      img.texels[img.index(at.x + i, at.y + j, at.z)] = texel;
    }
}

}  // namespace

void store_texture_image(const Context& ctx, const TextureFormat& format, const ClientImage& image,
                         const TexelOffset& at, TextureImage& img) {
  if (is_depth_base(format.base_format))
    return store_depth_texture_image(ctx, format, image, at, img);
  if (image.width <= 0 || image.height <= 0) return;  // no texels (a bordered 2-wide image)
  for (int k = 0; k < image.depth; ++k) {
    ClientImage slice = image;
    slice.depth = 1;
    slice.unpack = slice_store(image.unpack, image.height, k);
    store_slice(ctx, format, slice, {at.x, at.y, at.z + k}, img);
  }
}

void copy_texture_image(const Context& ctx, const TextureFormat& format, int src_x, int src_y,
                        int width, int height, const TexelOffset& at, TextureImage& img) {
  if (is_depth_base(format.base_format))
    return copy_depth_texture_image(ctx, format, src_x, src_y, width, height, at, img);
  Framebuffer* fb = ctx.draw_buffer;
  const uint32_t* color = fb ? fb->pixels(read_buffer(ctx)) : nullptr;
  if (!color) return;
  // _mesa_clip_copytexsubimage: the texels whose source lies outside the
  // framebuffer are left as they are.
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const int64_t wx = int64_t(src_x) + i, wy = int64_t(src_y) + j;
      if (wx < 0 || wy < 0 || wx >= fb->width || wy >= fb->height) continue;
      const uint32_t p = color[size_t(fb->height - 1 - wy) * size_t(fb->width) + size_t(wx)];
      std::array<float, 4> c;
      for (int k = 0; k < 4; ++k) c[size_t(k)] = numerics::ubyte_to_float(uint8_t(p >> (8 * k)));
      img.texels[img.index(at.x + i, at.y + j, at.z)] =
          texel_of(format, transfer(ctx.pixel_mode, c), !ctx.pixel_mode.scale_bias());
    }
}

void get_texture_image(const TextureImage& img, const PixelStoreState& pack, GLenum format,
                       GLenum type, void* pixels) {
  const size_t bytes = packed_color_bytes(format, type);
  if (!pixels || bytes == 0) return;
  // _mesa_GetTexImage's rebase: a luminance or intensity texture reads as
  // (L, 0, 0, A), and luminance is taken from red alone (never the sum
  // glReadPixels makes), so green and blue are zeroed for both.
  const bool single = img.base_format == GL_LUMINANCE || img.base_format == GL_LUMINANCE_ALPHA ||
                      img.base_format == GL_INTENSITY;
  const bool as_luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
  // An intensity texture reads with alpha one.
  const uint32_t alpha_one = img.base_format == GL_INTENSITY ? 0xff000000u : 0u;
  // Read as luminance, channels stored in fewer than 8 bits go through
  // _mesa_unorm_to_unorm (x * 255 / max); read as RGB(A) they keep the
  // bit replication sampling sees (measured against Mesa).
  int bits[4] = {8, 8, 8, 8};
  if (const TextureFormat* f = find_texture_format(img.internal_format)) {
    const int l8 = f->luminance ? f->luminance : f->intensity;
    bits[0] = f->red ? f->red : l8;
    bits[1] = f->green ? f->green : l8;
    bits[2] = f->blue ? f->blue : l8;
    bits[3] = f->alpha ? f->alpha : 8;
  }
  auto widen = [&](uint32_t t) {
    for (int c = 0; c < 4; ++c) {
      const int b = bits[c];
      if (b <= 0 || b >= 8) continue;
      const uint32_t q = ((t >> (8 * c)) & 0xffu) >> (8 - b);
      const uint32_t v = q * 255u / ((1u << b) - 1u);
      t = (t & ~(0xffu << (8 * c))) | (v << (8 * c));
    }
    return t;
  };
  uint8_t* out = static_cast<uint8_t*>(pixels);
  for (int k = 0; k < img.depth; ++k) {
    const ImageLayout l = image_layout(slice_store(pack, img.height, k), img.width, bytes);
    for (int j = 0; j < img.height; ++j)
      for (int i = 0; i < img.width; ++i) {
        uint32_t t = img.texels[img.index(i, j, k)];
        if (as_luminance) t = widen(t);
        if (single || as_luminance) t &= 0xff0000ffu;
        if (alpha_one) t |= alpha_one;
        pack_color(t, format, type, out + l.offset(i, j));
      }
  }
}

bool generate_mipmaps(TextureObject& t) {
  const int base = t.params.base_level;
  const int max_levels = max_texture_levels(t.target);
  if (base < 0 || base >= max_levels || !t.images[size_t(base)].defined()) return true;
  // Not followed: util_gen_mipmap's depth blit; depth levels are left as
  // they are.
  if (is_depth_base(t.images[size_t(base)].base_format)) return true;
  const int dims = texture_dimensions(t.target);
  const TextureImage& b = t.images[size_t(base)];
  int size = std::max({b.width, dims >= 2 ? b.height : 1, dims == 3 ? b.depth : 1}), levels = 0;
  while (size > 1) size /= 2, ++levels;
  const int last = std::min({base + levels, t.params.max_level, max_levels - 1});
  // The blit samples the level above with the linear filter at each
  // destination texel's centre, CLAMP_TO_EDGE, through llvmpipe's AoS path.
  TextureSampler blit;
  blit.dims = dims;
  blit.wrap_s = blit.wrap_t = blit.wrap_r = GL_CLAMP_TO_EDGE;
  for (int level = base + 1; level <= last; ++level) {
    const TextureImage& src = t.images[size_t(level - 1)];
    TextureImage& dst = t.images[size_t(level)];
    const int w = std::max(src.width / 2, 1), h = dims >= 2 ? std::max(src.height / 2, 1) : 1;
    const int d = dims == 3 ? std::max(src.depth / 2, 1) : 1;
    dst = TextureImage{};
    dst.width = w;
    dst.height = h;
    dst.depth = d;
    dst.internal_format = src.internal_format;
    dst.base_format = src.base_format;
    dst.storage_format = src.storage_format;
    try {
      dst.texels.assign(size_t(w) * size_t(h) * size_t(d), 0u);
    } catch (const std::bad_alloc&) {
      dst = TextureImage{};
      return false;
    }
    const TextureLevel from{src.texels.data(), src.width, src.height, src.depth};
    for (int k = 0; k < d; ++k) {
      // util_blitter_blit_generic: slice k samples the source at the centre
      // of the slices it covers, (k * step + offset) / source depth, in
      // float (the offset computed in double).
      const float step = float(src.depth) / float(d);
      const float offset = float(0.5 / d * src.depth);
      const float r = (float(k) * step + offset) / float(src.depth);
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          const TexCoord c{(float(i) + 0.5f) / float(w), (float(j) + 0.5f) / float(h), r};
          dst.texels[dst.index(i, j, k)] = texture_detail::sample_linear(blit, from, c);
        }
    }
  }
  ++t.serial;
  return true;
}

}  // namespace fgl::raster
