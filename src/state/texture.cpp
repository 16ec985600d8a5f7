#include "state/texture.h"

#include <algorithm>

namespace fgl {

namespace {

// st_format.c format_map, desktop GL: the pipe format each internal format
// gets on llvmpipe, as component sizes. The 8-bit ones are stored exactly;
// the smaller ones (B4G4R4A4, B5G5R5A1, B4G4R4X4, B5G5R5X1, B2G3R3, L4A4)
// are quantized to their bits and widened back by bit replication, as
// llvmpipe's AoS fetch widens them.
constexpr TextureFormat kTextureFormats[] = {
    {1, GL_LUMINANCE, 0, 0, 0, 0, 8, 0},
    {2, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0},
    {3, GL_RGB, 8, 8, 8, 0, 0, 0},
    {4, GL_RGBA, 8, 8, 8, 8, 0, 0},
    {GL_ALPHA, GL_ALPHA, 0, 0, 0, 8, 0, 0},
    {GL_ALPHA4, GL_ALPHA, 0, 0, 0, 8, 0, 0},
    {GL_ALPHA8, GL_ALPHA, 0, 0, 0, 8, 0, 0},
    {GL_LUMINANCE, GL_LUMINANCE, 0, 0, 0, 0, 8, 0},
    {GL_LUMINANCE4, GL_LUMINANCE, 0, 0, 0, 0, 8, 0},
    {GL_LUMINANCE8, GL_LUMINANCE, 0, 0, 0, 0, 8, 0},
    {GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0},
    {GL_LUMINANCE4_ALPHA4, GL_LUMINANCE_ALPHA, 0, 0, 0, 4, 4, 0},
    {GL_LUMINANCE6_ALPHA2, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0},
    {GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0},
    {GL_INTENSITY, GL_INTENSITY, 0, 0, 0, 0, 0, 8},
    {GL_INTENSITY4, GL_INTENSITY, 0, 0, 0, 0, 0, 8},
    {GL_INTENSITY8, GL_INTENSITY, 0, 0, 0, 0, 0, 8},
    {GL_RGB, GL_RGB, 8, 8, 8, 0, 0, 0},
    {GL_R3_G3_B2, GL_RGB, 3, 3, 2, 0, 0, 0},
    {GL_RGB4, GL_RGB, 4, 4, 4, 0, 0, 0},
    {GL_RGB5, GL_RGB, 5, 5, 5, 0, 0, 0},
    {GL_RGB8, GL_RGB, 8, 8, 8, 0, 0, 0},
    {GL_RGBA, GL_RGBA, 8, 8, 8, 8, 0, 0},
    {GL_RGBA2, GL_RGBA, 4, 4, 4, 4, 0, 0},
    {GL_RGBA4, GL_RGBA, 4, 4, 4, 4, 0, 0},
    {GL_RGB5_A1, GL_RGBA, 5, 5, 5, 1, 0, 0},
    {GL_RGBA8, GL_RGBA, 8, 8, 8, 8, 0, 0},
    // Formats llvmpipe keeps in 10 or 16 bits a channel (and samples in
    // float): stored here in 8 bits, an approximation, with the sizes
    // Mesa reports for its formats.
    {GL_RGB10, GL_RGB, 10, 10, 10, 0, 0, 0},
    {GL_RGB12, GL_RGB, 16, 16, 16, 0, 0, 0},
    {GL_RGB16, GL_RGB, 16, 16, 16, 0, 0, 0},
    {GL_RGB10_A2, GL_RGBA, 10, 10, 10, 2, 0, 0},
    {GL_RGBA12, GL_RGBA, 16, 16, 16, 16, 0, 0},
    {GL_RGBA16, GL_RGBA, 16, 16, 16, 16, 0, 0},
    {GL_ALPHA12, GL_ALPHA, 0, 0, 0, 16, 0, 0},
    {GL_ALPHA16, GL_ALPHA, 0, 0, 0, 16, 0, 0},
    {GL_LUMINANCE12, GL_LUMINANCE, 0, 0, 0, 0, 16, 0},
    {GL_LUMINANCE16, GL_LUMINANCE, 0, 0, 0, 0, 16, 0},
    {GL_LUMINANCE12_ALPHA4, GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16, 0},
    {GL_LUMINANCE12_ALPHA12, GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16, 0},
    {GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16, 0},
    {GL_INTENSITY12, GL_INTENSITY, 0, 0, 0, 0, 0, 16},
    {GL_INTENSITY16, GL_INTENSITY, 0, 0, 0, 0, 0, 16},
    // GL 1.3's generic compressed formats, which an implementation may keep
    // uncompressed. llvmpipe does for alpha and intensity (A8, I8: exact);
    // it compresses luminance (LATC1), luminance-alpha (LATC2), RGB (DXT1)
    // and RGBA (DXT5), which FixedGL stores uncompressed: an approximation.
    {GL_COMPRESSED_ALPHA, GL_ALPHA, 0, 0, 0, 8, 0, 0},
    {GL_COMPRESSED_INTENSITY, GL_INTENSITY, 0, 0, 0, 0, 0, 8},
    {GL_COMPRESSED_LUMINANCE, GL_LUMINANCE, 0, 0, 0, 0, 8, 0},
    {GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0},
    {GL_COMPRESSED_RGB, GL_RGB, 8, 8, 8, 0, 0, 0},
    {GL_COMPRESSED_RGBA, GL_RGBA, 8, 8, 8, 8, 0, 0},
};

int levels_for(int size) {
  int levels = 1;
  while (size > 1) {
    size /= 2;
    ++levels;
  }
  return levels;
}

bool uses_mipmaps(GLenum min_filter) {
  return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}

}  // namespace

const TextureFormat* find_texture_format(GLint internal_format) {
  for (const TextureFormat& f : kTextureFormats)
    if (f.internal_format == internal_format) return &f;
  return nullptr;
}

int texture_last_level(const TextureObject& t) {
  const TextureParams& p = t.params;
  const int base = p.base_level;
  if (!uses_mipmaps(p.min_filter) || base >= kMaxTextureLevels) return base;
  const TextureImage& b = t.images[size_t(base)];
  const int size = std::max(b.width, t.target == GL_TEXTURE_1D ? 1 : b.height);
  const int last = std::min({base + levels_for(size) - 1, p.max_level, kMaxTextureLevels - 1});
  return std::max(last, base);
}

bool texture_complete(const TextureObject& t) {
  const TextureParams& p = t.params;
  if (p.base_level < 0 || p.base_level >= kMaxTextureLevels || p.max_level < p.base_level)
    return false;
  const TextureImage& base = t.images[size_t(p.base_level)];
  if (!base.defined()) return false;
  if (!uses_mipmaps(p.min_filter)) return true;
  int w = base.width, h = base.height;
  const bool is_1d = t.target == GL_TEXTURE_1D;
  for (int level = p.base_level + 1; level <= texture_last_level(t); ++level) {
    w = std::max(w / 2, 1);
    h = is_1d ? 1 : std::max(h / 2, 1);
    const TextureImage& img = t.images[size_t(level)];
    if (!img.defined() || img.width != w || img.height != h ||
        img.internal_format != base.internal_format || img.border != base.border)
      return false;
  }
  return true;
}

}  // namespace fgl
