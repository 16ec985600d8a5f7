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
    // Depth formats: Z16_UNORM, Z24X8_UNORM (the unsized one too, the first
    // of DEFAULT_DEPTH_FORMATS) and Z32_UNORM.
    {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 24},
    {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 16},
    {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 24},
    {GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 32},
    // ARB_depth_buffer_float's and EXT_packed_depth_stencil's, which Mesa
    // takes in any GL: Z32_FLOAT, Z24_UNORM_S8_UINT, Z32_FLOAT_S8X24_UINT.
    {0x8CAC, GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 32, 0, true},  // GL_DEPTH_COMPONENT32F
    {0x88F0, kDepthStencilBase, 0, 0, 0, 0, 0, 0, 24, 8},         // GL_DEPTH24_STENCIL8
    {0x8CAD, kDepthStencilBase, 0, 0, 0, 0, 0, 0, 32, 8, true},   // GL_DEPTH32F_STENCIL8
    {kDepthStencilBase, kDepthStencilBase, 0, 0, 0, 0, 0, 0, 24, 8},  // GL_DEPTH_STENCIL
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

const TextureFormat* image_format(const TextureImage& img) {
  return find_texture_format(img.storage_format ? img.storage_format : img.internal_format);
}

int texture_dimensions(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: case GL_PROXY_TEXTURE_1D: return 1;
    case GL_TEXTURE_2D: case GL_PROXY_TEXTURE_2D: return 2;
    case GL_TEXTURE_3D: case GL_PROXY_TEXTURE_3D: return 3;
    default: return 0;
  }
}

// The size of a level `n` below the base along one axis.
static int minify(int size, int n) { return std::max(size >> n, 1); }

int texture_last_level(const TextureObject& t) {
  const TextureParams& p = t.params;
  const int base = p.base_level;
  const int max_levels = max_texture_levels(t.target);
  if (!uses_mipmaps(p.min_filter) || base >= max_levels) return base;
  const TextureImage& b = t.images[size_t(base)];
  const int dims = texture_dimensions(t.target);
  const int size = std::max({b.width, dims >= 2 ? b.height : 1, dims == 3 ? b.depth : 1});
  const int last = std::min({base + levels_for(size) - 1, p.max_level, max_levels - 1});
  return std::max(last, base);
}

bool texture_complete(const TextureObject& t) {
  const TextureParams& p = t.params;
  if (p.base_level < 0 || p.base_level >= max_texture_levels(t.target) || p.max_level < p.base_level)
    return false;
  const TextureImage& base = t.images[size_t(p.base_level)];
  if (!base.defined()) return false;
  if (!uses_mipmaps(p.min_filter)) return true;
  const int dims = texture_dimensions(t.target);
  for (int level = p.base_level + 1; level <= texture_last_level(t); ++level) {
    const int n = level - p.base_level;
    const int w = minify(base.width, n), h = dims >= 2 ? minify(base.height, n) : 1;
    const int d = dims == 3 ? minify(base.depth, n) : 1;
    const TextureImage& img = t.images[size_t(level)];
    if (!img.defined() || img.width != w || img.height != h || img.depth != d ||
        img.internal_format != base.internal_format || img.border != base.border ||
        img.storage_format != base.storage_format)
      return false;
  }
  return true;
}

}  // namespace fgl
