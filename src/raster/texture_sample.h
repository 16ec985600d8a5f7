// Texture sampling and the texture environment as llvmpipe runs Mesa's
// fixed-function fragment program (ff_fragment_shader.cpp) for one unit:
// the projected coordinates (nir_lower_tex's projector: coord * rcp(q)),
// llvmpipe's AoS sampler for 8-bit unorm textures with REPEAT and
// CLAMP_TO_EDGE (lp_bld_sample_aos.c: 8-bit fixed-point weights), the
// per-quad choice between minification and magnification filters
// (lp_bld_sample.c lp_build_rho, lp_build_lod_selector), and the legacy
// environment modes as texstate.c derives them into combiner terms,
// computed in float.
#pragma once

#include <GL/gl.h>
#include <immintrin.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace fgl::raster {

// What the kernels need of the bound texture, resolved per draw.
struct TextureSampler {
  const uint32_t* texels = nullptr;  // the base level, RGBA8, row 0 first
  int width = 1, height = 1;
  bool one_d = false;
  GLenum min_filter = GL_NEAREST, mag_filter = GL_NEAREST;  // image filters only
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
  GLenum env_mode = GL_MODULATE;
  GLenum base_format = GL_RGBA;
  std::array<float, 4> env_color{};
  // min_img_filter != mag_img_filter: each 4x2 block of fragments (one
  // shader invocation) picks one filter from its first quad's rho.
  bool per_block_filter() const { return min_filter != mag_filter; }
};

namespace texture_detail {

// cvtps2dq: round half to even; out of range and NaN give INT_MIN.
inline int32_t iround(float x) { return _mm_cvtss_si32(_mm_set_ss(x)); }
// lp_build_ifloor: floor, then cvttps2dq.
inline int32_t ifloor(float x) { return _mm_cvtt_ss2si(_mm_set_ss(std::floor(x))); }
inline int32_t itrunc(float x) { return _mm_cvtt_ss2si(_mm_set_ss(x)); }

inline bool is_pot(int n) { return (n & (n - 1)) == 0; }

// lp_build_fract_safe: x - floor(x), kept below 1.
inline float fract_safe(float x) {
  const float f = x - std::floor(x);
  return f < 0.99999994f ? f : 0.99999994f;  // NaN stays NaN
}

// lp_build_sample_wrap_nearest_int: the texel index along one axis.
inline int wrap_nearest(float coord, int size, GLenum wrap) {
  if (wrap == GL_REPEAT) {
    if (is_pot(size)) return ifloor(coord * float(size)) & (size - 1);
    const int i = itrunc(fract_safe(coord) * float(size));
    return i < 0 ? 0 : (i > size - 1 ? size - 1 : i);  // NaN: the gather stays inside
  }
  const int i = ifloor(coord * float(size));  // CLAMP_TO_EDGE
  return i < 0 ? 0 : (i > size - 1 ? size - 1 : i);
}

// lp_build_sample_image_linear / lp_build_sample_wrap_linear_int: the two
// texel indices along one axis and the 8-bit weight of the second.
struct LinearAxis {
  int i0, i1;
  uint32_t weight;
};

inline LinearAxis wrap_linear(float coord, int size, GLenum wrap) {
  LinearAxis a;
  if (wrap == GL_REPEAT && !is_pot(size)) {
    // lp_build_coord_repeat_npot_linear_int: fract first, then the 8.8 fixed
    // point of coord * size, less half a texel.
    const float f = coord - std::floor(coord);
    const uint32_t fixed = uint32_t(iround(f * float(size) * 256.0f)) - 128u;
    a.weight = fixed & 0xffu;
    int i0 = int32_t(fixed) >> 8;
    if (i0 < 0) i0 = size - 1;
    if (i0 > size - 1) i0 = size - 1;
    a.i0 = i0;
    a.i1 = i0 != size - 1 ? i0 + 1 : 0;
    return a;
  }
  // s * (size << 8) rounded, less 128 (half a texel in 8.8 fixed point).
  const uint32_t fixed = uint32_t(iround(coord * float(size << 8))) - 128u;
  a.weight = fixed & 0xffu;
  const int i0 = int32_t(fixed) >> 8;
  if (wrap == GL_REPEAT) {
    a.i0 = i0 & (size - 1);
    a.i1 = (i0 + 1) & (size - 1);
  } else {  // CLAMP_TO_EDGE
    a.i0 = i0 < 0 ? 0 : (i0 > size - 1 ? size - 1 : i0);
    a.i1 = i0 + 1 < 0 ? 0 : (i0 + 1 > size - 1 ? size - 1 : i0 + 1);
    if (i0 < 0 || i0 >= size - 1) a.i1 = a.i0;
  }
  return a;
}

// lp_build_lerp on unorm8 with prescaled weights, as AVX2's pmulhrsw does
// it on 16-bit lanes: v0 + ((w * (v1 - v0) * 128 + 0x4000) >> 15), in bytes.
inline uint32_t lerp8(uint32_t w, uint32_t v0, uint32_t v1) {
  uint32_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const int a = int((v0 >> (8 * c)) & 0xffu), b = int((v1 >> (8 * c)) & 0xffu);
    const int delta = b - a;
    const int res = ((int(w) * (delta * 128) + 0x4000) >> 15) & 0xff;
    out |= uint32_t((a + res) & 0xff) << (8 * c);
  }
  return out;
}

inline uint32_t texel(const TextureSampler& t, int i, int j) {
  return t.texels[size_t(j) * size_t(t.width) + size_t(i)];
}

inline uint32_t sample_nearest(const TextureSampler& t, float s, float tc) {
  const int i = wrap_nearest(s, t.width, t.wrap_s);
  const int j = t.one_d ? 0 : wrap_nearest(tc, t.height, t.wrap_t);
  return texel(t, i, j);
}

inline uint32_t sample_linear(const TextureSampler& t, float s, float tc) {
  const LinearAxis x = wrap_linear(s, t.width, t.wrap_s);
  if (t.one_d) return lerp8(x.weight, texel(t, x.i0, 0), texel(t, x.i1, 0));
  const LinearAxis y = wrap_linear(tc, t.height, t.wrap_t);
  const uint32_t r0 = lerp8(x.weight, texel(t, x.i0, y.i0), texel(t, x.i1, y.i0));
  const uint32_t r1 = lerp8(x.weight, texel(t, x.i0, y.i1), texel(t, x.i1, y.i1));
  return lerp8(y.weight, r0, r1);
}

}  // namespace texture_detail

// lp_build_rho without derivatives (the packed ddx/ddy of the quad's top
// left, top right and bottom left fragments), rho approximation on:
// max(max(|dsdx|, |dsdy|) * width, max(|dtdx|, |dtdy|) * height);
// the minification filter applies when rho > 1.
inline bool minified(const TextureSampler& t, float s_tl, float t_tl, float s_tr, float t_tr,
                     float s_bl, float t_bl) {
  const float rho_s = std::fmax(std::fabs(s_tr - s_tl), std::fabs(s_bl - s_tl)) * float(t.width);
  if (t.one_d) return rho_s > 1.0f;
  const float rho_t = std::fmax(std::fabs(t_tr - t_tl), std::fabs(t_bl - t_tl)) * float(t.height);
  return std::fmax(rho_s, rho_t) > 1.0f;
}

// The texel at projected coordinates (s, t), filtered by `filter`.
inline uint32_t sample_texture(const TextureSampler& t, GLenum filter, float s, float tc) {
  return filter == GL_LINEAR ? texture_detail::sample_linear(t, s, tc)
                             : texture_detail::sample_nearest(t, s, tc);
}

// The texture environment for the texel (RGBA8) and fragment colour
// (calculate_derived_texenv's terms, emit_combine's float arithmetic:
// INTERPOLATE as src0*src2 + src1*(1 - src2); ADD saturated).
inline void apply_texture_env(const TextureSampler& t, uint32_t texel_rgba, float (&color)[4]) {
  float tex[4];
  for (int c = 0; c < 4; ++c) tex[c] = float((texel_rgba >> (8 * c)) & 0xffu) * (1.0f / 255.0f);
  const GLenum bf = t.base_format;
  const bool tex_rgb = bf != GL_ALPHA;                                // rgb from the texture
  const bool tex_alpha = bf != GL_LUMINANCE && bf != GL_RGB;          // alpha from it
  auto sat = [](float v) { return v > 0.0f ? (v > 1.0f ? 1.0f : v) : 0.0f; };
  auto interpolate = [](float a0, float a1, float a2) { return a0 * a2 + a1 * (1.0f - a2); };
  switch (t.env_mode) {
    case GL_REPLACE:
      if (tex_rgb) for (int c = 0; c < 3; ++c) color[c] = tex[c];
      if (tex_alpha) color[3] = tex[3];
      break;
    case GL_MODULATE:
      if (tex_rgb) for (int c = 0; c < 3; ++c) color[c] = tex[c] * color[c];
      if (tex_alpha) color[3] = tex[3] * color[3];
      break;
    case GL_DECAL:
      if (bf == GL_RGB) {
        for (int c = 0; c < 3; ++c) color[c] = tex[c];
      } else if (bf == GL_RGBA) {
        for (int c = 0; c < 3; ++c) color[c] = interpolate(tex[c], color[c], tex[3]);
      }
      break;
    case GL_BLEND:
      if (tex_rgb)
        for (int c = 0; c < 3; ++c) color[c] = interpolate(t.env_color[size_t(c)], color[c], tex[c]);
      if (bf == GL_INTENSITY)
        color[3] = interpolate(t.env_color[3], color[3], tex[3]);
      else if (tex_alpha)
        color[3] = tex[3] * color[3];
      break;
    case GL_ADD:
      if (tex_rgb) for (int c = 0; c < 3; ++c) color[c] = sat(tex[c] + color[c]);
      if (bf == GL_INTENSITY)
        color[3] = sat(tex[3] + color[3]);
      else if (tex_alpha)
        color[3] = tex[3] * color[3];
      break;
    default: break;
  }
}

}  // namespace fgl::raster
