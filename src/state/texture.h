// GL 1.x texture state (GL 1.5 spec 3.8): texture objects with their images
// and sampler parameters, and each texture unit's enables, bindings and
// environment (GL_TEXTURE_BIT). Images are kept as llvmpipe samples them:
// every format FixedGL stores is 8-bit unorm per channel (st_choose_format
// picks R8G8B8A8/X8, L8, A8, I8 or L8A8 for the base and 8-bit sized
// formats), so texels are RGBA8 words already expanded by the base format's
// swizzle (L -> L,L,L,1; A -> 0,0,0,A; I -> I,I,I,I). Depth textures
// (GL_DEPTH_COMPONENT*, and the depth of GL_DEPTH*_STENCIL8) keep their
// depth values instead, one a word, in the bits of the pipe format llvmpipe
// picked (Z16, Z24X8 or Z24S8, Z32_UNORM; Z32_FLOAT's float bits).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace fgl {

// llvmpipe's PIPE_CAP_MAX_TEXTURE_2D_SIZE (16384) and its levels; 3D
// textures have LP_MAX_TEXTURE_3D_LEVELS (12: 2048 texels a side), and a
// texture of all its levels takes at most LP_MAX_TEXTURE_SIZE bytes
// (llvmpipe_can_create_resource).
constexpr int kMaxTextureSize = 16384;
constexpr int kMaxTextureLevels = 15;
constexpr int kMax3DTextureLevels = 12;
constexpr int kMax3DTextureSize = 1 << (kMax3DTextureLevels - 1);
constexpr uint64_t kMaxTextureBytes = uint64_t(2) << 30;

// 1, 2 or 3 for GL_TEXTURE_1D, _2D, _3D and their proxies, 0 for others.
int texture_dimensions(GLenum target);
// _mesa_max_texture_levels for those targets.
inline int max_texture_levels(GLenum target) {
  return texture_dimensions(target) == 3 ? kMax3DTextureLevels : kMaxTextureLevels;
}

// One internal format FixedGL accepts: what glTexImage's internalformat
// names, the base format it has, and the component sizes of the format
// llvmpipe stores it in (what glGetTexLevelParameter reports).
struct TextureFormat {
  GLint internal_format;
  GLenum base_format;
  uint8_t red, green, blue, alpha, luminance, intensity;
  uint8_t depth = 0;  // GL_TEXTURE_DEPTH_SIZE: 16, 24 or 32 for depth formats
  uint8_t stencil = 0;  // GL_TEXTURE_STENCIL_SIZE (not stored: depth is sampled)
  bool depth_float = false;  // Z32_FLOAT (or Z32_FLOAT_S8X24_UINT)
};

// GL_DEPTH_STENCIL, the base format of the packed depth-stencil formats.
constexpr GLenum kDepthStencilBase = 0x84F9;

// A base format whose texels are depth values.
inline bool is_depth_base(GLenum base_format) {
  return base_format == GL_DEPTH_COMPONENT || base_format == kDepthStencilBase;
}

// The table of internal formats; nullptr for one FixedGL does not take.
const TextureFormat* find_texture_format(GLint internal_format);

struct TextureImage;
// The format an image is stored in (see TextureImage::storage_format).
const TextureFormat* image_format(const TextureImage& img);

struct TextureImage {
  int width = 0, height = 0, depth = 1, border = 0;
  GLint internal_format = 1;  // as given (Mesa reports 1..4 as given)
  GLenum base_format = 0;     // 0: no image at this level
  // The table row of the format llvmpipe stores it in: the internal format,
  // or for an unsized depth one the sized format its data matched.
  GLint storage_format = 0;
  // RGBA8 (or the depth value of a depth texture), slice 0 and row 0
  // first, border excluded.
  std::vector<uint32_t> texels;
  bool defined() const { return base_format != 0 && width > 0 && height > 0 && depth > 0; }
  size_t index(int x, int y, int z) const {
    return (size_t(z) * size_t(height) + size_t(y)) * size_t(width) + size_t(x);
  }
};

// Sampler parameters (glTexParameter), Mesa's defaults.
struct TextureParams {
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  std::array<float, 4> border_color{0.0f, 0.0f, 0.0f, 0.0f};
  float min_lod = -1000.0f, max_lod = 1000.0f;
  float lod_bias = 0.0f;  // GL 1.4's per-object bias, as given
  int base_level = 0, max_level = 1000;
  float priority = 1.0f;
  bool generate_mipmap = false;
  // GL 1.4 depth textures (ARB_depth_texture, ARB_shadow).
  GLenum depth_mode = GL_LUMINANCE;
  GLenum compare_mode = GL_NONE;  // or GL_COMPARE_R_TO_TEXTURE
  GLenum compare_func = GL_LEQUAL;
};

struct TextureObject {
  GLuint name = 0;
  GLenum target = 0;  // 0 until first bound
  TextureParams params;
  std::array<TextureImage, kMaxTextureLevels> images;
  // Bumped on every change of images or parameters.
  uint64_t serial = 0;
};

// glTexGen for one coordinate (Mesa's gl_texgen): eye planes are kept in
// eye space, transformed by the inverse modelview of the call.
struct TexGen {
  bool enabled = false;  // GL_TEXTURE_GEN_S .. Q
  GLenum mode = GL_EYE_LINEAR;
  std::array<float, 4> object_plane{}, eye_plane{};
};

// llvmpipe's fixed-function texture units: Mesa's MaxTextureUnits is
// MIN2(MaxTextureImageUnits, MaxTextureCoordUnits) = MAX_TEXTURE_COORD_UNITS.
constexpr int kMaxTextureUnits = 8;

// One texture unit (GL_TEXTURE_BIT; the enables also travel with
// GL_ENABLE_BIT).
struct TextureUnitState {
  // S, T, R, Q; S and T planes start as (1,0,0,0) and (0,1,0,0).
  std::array<TexGen, 4> gen = [] {
    std::array<TexGen, 4> g{};
    g[0].object_plane = g[0].eye_plane = {1.0f, 0.0f, 0.0f, 0.0f};
    g[1].object_plane = g[1].eye_plane = {0.0f, 1.0f, 0.0f, 0.0f};
    return g;
  }();
  bool any_texgen() const {
    return gen[0].enabled || gen[1].enabled || gen[2].enabled || gen[3].enabled;
  }
  bool enabled_1d = false, enabled_2d = false, enabled_3d = false;
  // Never null once made current.
  std::shared_ptr<TextureObject> binding_1d, binding_2d, binding_3d;
  GLenum env_mode = GL_MODULATE;
  std::array<float, 4> env_color{0.0f, 0.0f, 0.0f, 0.0f};  // clamped, as Mesa stores it
  float lod_bias = 0.0f;
  // GL_COMBINE (GL 1.3): modes, sources and operands of the three
  // arguments, and the scales; Mesa's defaults.
  GLenum combine_rgb = GL_MODULATE, combine_alpha = GL_MODULATE;
  std::array<GLenum, 3> source_rgb{0x1702, 0x8578, 0x8576};    // TEXTURE, PREVIOUS, CONSTANT
  std::array<GLenum, 3> source_alpha{0x1702, 0x8578, 0x8576};
  std::array<GLenum, 3> operand_rgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operand_alpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgb_scale = 1.0f, alpha_scale = 1.0f;
  bool enabled() const { return enabled_1d || enabled_2d || enabled_3d; }
};

// GL_TEXTURE_BIT: every unit's state and glActiveTexture's unit, which
// glTexEnv, glTexGen, glBindTexture, the texture enables and
// glMatrixMode(GL_TEXTURE) address.
struct TextureState {
  std::array<TextureUnitState, kMaxTextureUnits> unit;
  int active_unit = 0;
  TextureUnitState& active() { return unit[size_t(active_unit)]; }
  const TextureUnitState& active() const { return unit[size_t(active_unit)]; }
};

// Mesa's texture completeness (texobj.c _mesa_test_texobj_completeness) for
// a 1D, 2D or 3D texture: the levels the sampler may read exist, with halving
// sizes and the base level's format. Only the base level is needed when the
// minification filter uses no mipmaps.
bool texture_complete(const TextureObject& t);

// The levels a complete texture's sampler reads: [base, last].
int texture_last_level(const TextureObject& t);

}  // namespace fgl
