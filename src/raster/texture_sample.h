// Texture sampling and the texture environment as llvmpipe runs Mesa's
// fixed-function fragment program (ff_fragment_shader.cpp) for each unit:
// the projected coordinates (nir_lower_tex's projector: coord * rcp(q)),
// llvmpipe's AoS sampler for 8-bit unorm textures with REPEAT and
// CLAMP_TO_EDGE (lp_bld_sample_aos.c: 8-bit fixed-point weights), the
// per-quad choice between minification and magnification filters
// (lp_bld_sample.c lp_build_rho, lp_build_lod_selector), and the legacy
// environment modes as texstate.c derives them into combiner terms,
// computed in float, unit after unit (TextureUnits).
#pragma once

#include <GL/gl.h>
#include <immintrin.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "numerics/numerics.h"
#include "state/texture.h"

namespace fgl::raster {

// `a FUNC b` for GL's comparison functions: the depth, stencil and alpha
// tests (unsigned values) and the shadow compare (floats: ordered, so false
// with a NaN, except GL_NOTEQUAL, as lp_build_sample_comparefunc does).
template <class T>
inline bool compare_passes(GLenum func, T a, T b) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return a < b;
    case GL_EQUAL: return a == b;
    case GL_LEQUAL: return a <= b;
    case GL_GREATER: return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL: return a >= b;
    default: return true;  // GL_ALWAYS
  }
}

// One mipmap level: RGBA8 texels, slice 0 and row 0 first.
struct TextureLevel {
  const uint32_t* texels = nullptr;
  int width = 1, height = 1, depth = 1;
};

// A texture coordinate after the projection; r is read by 3D textures only.
struct TexCoord {
  float s, t, r;
};

// What the kernels need of the bound texture, resolved per draw.
struct TextureSampler {
  // The levels the sampler view holds, level[0] the base level (the view's
  // first_level) up to level[last_level].
  std::array<TextureLevel, 15> level{};
  int last_level = 0;
  int dims = 2;  // 1D, 2D or 3D
  GLenum min_filter = GL_NEAREST, mag_filter = GL_NEAREST;  // image filters
  GLenum mip_filter = GL_NONE;  // GL_NONE, GL_NEAREST or GL_LINEAR
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  // lp_sampler_static_sampler_state's lod flags (lp_bld_sample.c): the
  // clamps apply when min_lod > 0 or max_lod < 15, both collapse to
  // min_lod when equal; a non-zero bias is added after the log2.
  float min_lod = 0.0f, max_lod = 1000.0f, lod_bias = 0.0f;
  bool apply_min_lod = false, apply_max_lod = false, min_max_lod_equal = false;
  // llvmpipe's AoS path takes 8-bit unorm textures whose wrap modes are all
  // REPEAT or CLAMP_TO_EDGE (lp_is_simple_wrap_mode); others go through the
  // float SoA path (lp_bld_sample_soa.c), with the border colour.
  bool soa = false;
  std::array<float, 4> border{};  // st_translate_color'd, clamped to [0, 1]
  // A depth texture (its stored bits; 0 for colour): sampled through the
  // SoA path as one float channel, compared when `shadow`
  // (GL_COMPARE_R_TO_TEXTURE), then swizzled by GL_DEPTH_TEXTURE_MODE.
  int depth_bits = 0;
  bool depth_float = false;  // Z32_FLOAT: the texel is the float
  bool shadow = false;
  GLenum compare_func = GL_LEQUAL, depth_mode = GL_LUMINANCE;
  GLenum env_mode = GL_MODULATE;
  GLenum base_format = GL_RGBA;  // a depth texture's is its depth mode
  std::array<float, 4> env_color{};
  // GL_COMBINE: modes, sources and operands of the three arguments, scales.
  struct Combine {
    GLenum mode_rgb, mode_alpha;
    std::array<GLenum, 3> source_rgb, source_alpha, operand_rgb, operand_alpha;
    float rgb_scale, alpha_scale;
  } combine{};
  // min_img_filter != mag_img_filter: each quad picks its filter.
  bool per_quad_filter() const { return min_filter != mag_filter; }
  // The level of detail is needed at all (lp_build_sample_soa_code).
  bool needs_lod() const { return min_filter != mag_filter || mip_filter != GL_NONE; }
  // The r coordinate is interpolated: 3D textures read it, 2D shadow
  // textures compare with it.
  bool reads_r() const { return dims == 3 || shadow; }
};

// The units a draw textures with, as the fixed-function fragment program
// runs them (ff_fragment_shader.cpp emit_instructions): each enabled unit's
// texel is fetched first, then the units' environments apply in order, each
// taking the previous one's result as GL_PREVIOUS.
struct TextureUnits {
  std::array<TextureSampler, kMaxTextureUnits> unit;
  uint32_t enabled = 0;  // bit u: unit u has a complete texture enabled
};

// Calls f(unit) for each unit of `mask`, lowest first.
template <class F>
FGL_ALWAYS_INLINE void for_each_unit(uint32_t mask, F&& f) {
  for (; mask; mask &= mask - 1) f(size_t(__builtin_ctz(mask)));
}

namespace texture_detail {

// cvtps2dq: round half to even; out of range and NaN give INT_MIN.
inline int32_t iround(float x) { return _mm_cvtss_si32(_mm_set_ss(x)); }
// lp_build_ifloor: floor, then cvttps2dq.
inline int32_t ifloor(float x) { return _mm_cvtt_ss2si(_mm_set_ss(std::floor(x))); }
inline int32_t itrunc(float x) { return _mm_cvtt_ss2si(_mm_set_ss(x)); }

inline bool is_pot(int n) { return (n & (n - 1)) == 0; }

// lp_build_min/lp_build_max on floats (minps/maxps): the second operand
// when either is NaN.
inline float min_ps(float a, float b) { return a < b ? a : b; }
inline float max_ps(float a, float b) { return a > b ? a : b; }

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

inline uint32_t texel(const TextureLevel& l, int i, int j, int k = 0) {
  return l.texels[(size_t(k) * size_t(l.height) + size_t(j)) * size_t(l.width) + size_t(i)];
}

inline uint32_t sample_nearest(const TextureSampler& t, const TextureLevel& l, const TexCoord& c) {
  const int i = wrap_nearest(c.s, l.width, t.wrap_s);
  const int j = t.dims >= 2 ? wrap_nearest(c.t, l.height, t.wrap_t) : 0;
  const int k = t.dims == 3 ? wrap_nearest(c.r, l.depth, t.wrap_r) : 0;
  return texel(l, i, j, k);
}

// The bilinear texel of slice k (lp_build_lerp_2d: along x, then y).
inline uint32_t lerp_slice(const TextureLevel& l, const LinearAxis& x, const LinearAxis& y, int k) {
  const uint32_t r0 = lerp8(x.weight, texel(l, x.i0, y.i0, k), texel(l, x.i1, y.i0, k));
  const uint32_t r1 = lerp8(x.weight, texel(l, x.i0, y.i1, k), texel(l, x.i1, y.i1, k));
  return lerp8(y.weight, r0, r1);
}

// lp_build_sample_image_linear: 3D lerps two slices' bilinear texels
// (lp_build_lerp_3d), each axis wrapped as s is.
inline uint32_t sample_linear(const TextureSampler& t, const TextureLevel& l, const TexCoord& c) {
  const LinearAxis x = wrap_linear(c.s, l.width, t.wrap_s);
  if (t.dims == 1) return lerp8(x.weight, texel(l, x.i0, 0), texel(l, x.i1, 0));
  const LinearAxis y = wrap_linear(c.t, l.height, t.wrap_t);
  if (t.dims == 2) return lerp_slice(l, x, y, 0);
  const LinearAxis z = wrap_linear(c.r, l.depth, t.wrap_r);
  return lerp8(z.weight, lerp_slice(l, x, y, z.i0), lerp_slice(l, x, y, z.i1));
}

inline uint32_t sample_image(const TextureSampler& t, const TextureLevel& l, GLenum filter,
                             const TexCoord& c) {
  return filter == GL_LINEAR ? sample_linear(t, l, c) : sample_nearest(t, l, c);
}

inline int32_t float_bits(float x) {
  int32_t b;
  __builtin_memcpy(&b, &x, 4);
  return b;
}

// lp_build_extract_exponent: the biased exponent field less 127.
inline int exponent_of(float x) { return ((float_bits(x) >> 23) & 0xff) - 127; }

// lp_build_extract_mantissa: x scaled into [1, 2).
inline float mantissa_of(float x) {
  const int32_t b = (float_bits(x) & 0x7fffff) | 0x3f800000;
  float m;
  __builtin_memcpy(&m, &b, 4);
  return m;
}

}  // namespace texture_detail

// The float SoA sampler (lp_build_sample_image_nearest/linear of
// lp_bld_sample_soa.c): texels as floats, float weights, lerps as fmuladd.
namespace soa {

using texture_detail::ifloor;
using texture_detail::itrunc;

// lp_build_coord_mirror(posOnly): 2 * (x/2 - round(x/2)), made positive,
// NaN to 0.
inline float mirror(float x) {
  const float c = x * 0.5f;
  const float f = c - std::nearbyint(c);
  const float m = std::fabs(f + f);
  return m > 0.0f ? m : 0.0f;
}

inline bool uses_border(GLenum wrap, bool linear) {
  return wrap == 0x812D /* GL_CLAMP_TO_BORDER */ || (wrap == GL_CLAMP && linear);
}

inline int clamp_index(int i, int len) { return i < 0 ? 0 : (i > len - 1 ? len - 1 : i); }

// lp_build_sample_wrap_nearest.
inline int wrap_nearest(float s, int len, GLenum wrap) {
  const float lf = float(len);
  switch (wrap) {
    case GL_REPEAT:
      if (texture_detail::is_pot(len)) return ifloor(s * lf) & (len - 1);
      return clamp_index(itrunc(texture_detail::fract_safe(s) * lf), len);
    case GL_CLAMP:
    case 0x812F:  // GL_CLAMP_TO_EDGE
      return clamp_index(itrunc(s * lf), len);
    case 0x8370:  // GL_MIRRORED_REPEAT
      return clamp_index(itrunc(mirror(s) * lf), len);
    default:  // GL_CLAMP_TO_BORDER: out of range reads the border
      return ifloor(s * lf);
  }
}

struct Axis {
  int i0, i1;
  float w;
};

// ifloor_fract: floor, the difference, then FPToSI.
inline Axis floor_fract(float c) {
  const float f = std::floor(c);
  return {itrunc(f), itrunc(f) + 1, c - f};
}

// lp_build_sample_wrap_linear.
inline Axis wrap_linear(float s, int len, GLenum wrap) {
  const float lf = float(len);
  Axis a;
  switch (wrap) {
    case GL_REPEAT:
      if (texture_detail::is_pot(len)) {
        a = floor_fract(s * lf - 0.5f);
        a.i0 &= len - 1;
        a.i1 &= len - 1;
      } else {
        const float c = (s - std::floor(s)) * lf - 0.5f;
        a = floor_fract(c);
        if (!(c >= 0.0f)) a.i0 = len - 1;  // unordered: NaN too
        a.i1 = a.i0 != len - 1 ? a.i0 + 1 : 0;
      }
      return a;
    case GL_CLAMP: {
      // lp_build_clamp: min first, so a NaN becomes the length.
      const float c = texture_detail::max_ps(texture_detail::min_ps(s * lf, lf), 0.0f);
      return floor_fract(c - 0.5f);
    }
    case 0x812F: {  // GL_CLAMP_TO_EDGE
      float c = s * lf;
      c = c < lf ? c : lf;  // NaN: the length
      c = c - 0.5f;
      c = c > 0.0f ? c : 0.0f;
      a = floor_fract(c);
      a.i1 = a.i1 < len - 1 ? a.i1 : len - 1;
      return a;
    }
    case 0x8370:  // GL_MIRRORED_REPEAT
      a = floor_fract(mirror(s) * lf - 0.5f);
      a.i0 = a.i0 > 0 ? a.i0 : 0;
      a.i1 = a.i1 < len - 1 ? a.i1 : len - 1;
      return a;
    default:  // GL_CLAMP_TO_BORDER
      return floor_fract(s * lf - 0.5f);
  }
}

struct Texel {
  float c[4];
};

// lp_build_sample_texel_soa: the texel as floats (unorm8 * 1/255), or the
// border colour where a border-using axis falls outside the image.
inline Texel fetch(const TextureSampler& t, const TextureLevel& l, int i, int j, int k,
                   bool linear) {
  Texel out;
  const bool border =
      (uses_border(t.wrap_s, linear) && (i < 0 || i >= l.width)) ||
      (t.dims >= 2 && uses_border(t.wrap_t, linear) && (j < 0 || j >= l.height)) ||
      (t.dims == 3 && uses_border(t.wrap_r, linear) && (k < 0 || k >= l.depth));
  if (border) {
    for (int c = 0; c < 4; ++c) out.c[c] = t.border[size_t(c)];
    return out;
  }
  const uint32_t v = texture_detail::texel(l, clamp_index(i, l.width), clamp_index(j, l.height),
                                           clamp_index(k, l.depth));
  for (int c = 0; c < 4; ++c) out.c[c] = float((v >> (8 * c)) & 0xffu) * (1.0f / 255.0f);
  return out;
}

// lp_build_lerp on floats: lp_build_mad(w, v1 - v0, v0).
template <bool kFused>
inline Texel lerp(float w, const Texel& a, const Texel& b) {
  Texel r;
  for (int c = 0; c < 4; ++c) r.c[c] = numerics::mul_add<kFused>(w, b.c[c] - a.c[c], a.c[c]);
  return r;
}

// The bilinear texel of slice k.
template <bool kFused>
inline Texel lerp_slice(const TextureSampler& t, const TextureLevel& l, const Axis& x,
                        const Axis& y, int k) {
  const Texel r0 =
      lerp<kFused>(x.w, fetch(t, l, x.i0, y.i0, k, true), fetch(t, l, x.i1, y.i0, k, true));
  const Texel r1 =
      lerp<kFused>(x.w, fetch(t, l, x.i0, y.i1, k, true), fetch(t, l, x.i1, y.i1, k, true));
  return lerp<kFused>(y.w, r0, r1);
}

// lp_build_sample_image_nearest/linear; 3D lerps the bilinear texels of
// two slices along r.
template <bool kFused>
inline Texel sample_image(const TextureSampler& t, const TextureLevel& l, GLenum filter,
                          const TexCoord& c) {
  if (filter != GL_LINEAR) {
    const int i = wrap_nearest(c.s, l.width, t.wrap_s);
    const int j = t.dims >= 2 ? wrap_nearest(c.t, l.height, t.wrap_t) : 0;
    const int k = t.dims == 3 ? wrap_nearest(c.r, l.depth, t.wrap_r) : 0;
    return fetch(t, l, i, j, k, false);
  }
  const Axis x = wrap_linear(c.s, l.width, t.wrap_s);
  if (t.dims == 1)
    return lerp<kFused>(x.w, fetch(t, l, x.i0, 0, 0, true), fetch(t, l, x.i1, 0, 0, true));
  const Axis y = wrap_linear(c.t, l.height, t.wrap_t);
  if (t.dims == 2) return lerp_slice<kFused>(t, l, x, y, 0);
  const Axis z = wrap_linear(c.r, l.depth, t.wrap_r);
  return lerp<kFused>(z.w, lerp_slice<kFused>(t, l, x, y, z.i0), lerp_slice<kFused>(t, l, x, y, z.i1));
}

// Depth textures (lp_bld_sample_soa.c with a Z format): the texel is the
// depth as a float (the border colour's red outside the image), compared
// when the sampler is a shadow one.
namespace depth {

// A stored depth value as llvmpipe's SoA fetch converts it
// (lp_build_unsigned_norm_to_float).
inline float texel_to_float(uint32_t z, int bits) { return numerics::unorm_texel_to_float(z, bits); }


inline float fetch(const TextureSampler& t, const TextureLevel& l, int i, int j, bool linear) {
  const bool border = (uses_border(t.wrap_s, linear) && (i < 0 || i >= l.width)) ||
                      (t.dims >= 2 && uses_border(t.wrap_t, linear) && (j < 0 || j >= l.height));
  if (border) return t.border[0];
  const uint32_t z = texture_detail::texel(l, clamp_index(i, l.width), clamp_index(j, l.height));
  if (t.depth_float) {
    float f;
    __builtin_memcpy(&f, &z, 4);
    return f;
  }
  return texel_to_float(z, t.depth_bits);
}

// lp_build_masklerp: the weights of the texels that passed, added.
inline float mask_lerp(float w, bool pass0, bool pass1) {
  return (pass1 ? w : 0.0f) + (pass0 ? 1.0f - w : 0.0f);
}

// One level, nearest or linear; `ref` is the comparator, already clamped.
template <bool kFused>
inline float sample_image(const TextureSampler& t, const TextureLevel& l, GLenum filter,
                          const TexCoord& c, float ref) {
  // lp_build_sample_comparefunc: `ref FUNC texel`.
  auto cmp = [&](float texel) { return compare_passes(t.compare_func, ref, texel); };
  if (filter != GL_LINEAR) {
    const int i = wrap_nearest(c.s, l.width, t.wrap_s);
    const int j = t.dims >= 2 ? wrap_nearest(c.t, l.height, t.wrap_t) : 0;
    const float z = fetch(t, l, i, j, false);
    return t.shadow ? (cmp(z) ? 1.0f : 0.0f) : z;
  }
  const Axis x = wrap_linear(c.s, l.width, t.wrap_s);
  if (t.dims == 1) {
    const float z0 = fetch(t, l, x.i0, 0, true), z1 = fetch(t, l, x.i1, 0, true);
    if (t.shadow) return mask_lerp(x.w, cmp(z0), cmp(z1));
    return numerics::mul_add<kFused>(x.w, z1 - z0, z0);
  }
  const Axis y = wrap_linear(c.t, l.height, t.wrap_t);
  const float z00 = fetch(t, l, x.i0, y.i0, true), z01 = fetch(t, l, x.i1, y.i0, true);
  const float z10 = fetch(t, l, x.i0, y.i1, true), z11 = fetch(t, l, x.i1, y.i1, true);
  float v0, v1;
  if (t.shadow) {  // lp_build_masklerp2d
    v0 = mask_lerp(x.w, cmp(z00), cmp(z01));
    v1 = mask_lerp(x.w, cmp(z10), cmp(z11));
  } else {
    v0 = numerics::mul_add<kFused>(x.w, z01 - z00, z00);
    v1 = numerics::mul_add<kFused>(x.w, z11 - z10, z10);
  }
  return numerics::mul_add<kFused>(y.w, v1 - v0, v0);
}

// The value as GL_DEPTH_TEXTURE_MODE presents it (st_sampler_view's
// swizzle: LUMINANCE xxx1, INTENSITY xxxx, ALPHA 000x, RED x001).
inline Texel swizzle(GLenum mode, float v) {
  switch (mode) {
    case GL_INTENSITY: return {{v, v, v, v}};
    case GL_ALPHA: return {{0.0f, 0.0f, 0.0f, v}};
    case GL_RED: return {{v, 0.0f, 0.0f, 1.0f}};
    default: return {{v, v, v, 1.0f}};
  }
}

// The comparator: r (t for 1D textures, ff_fragment_shader's coordinate
// after the used ones), clamped to [0, 1] for unorm formats (lp_build_clamp:
// a NaN becomes 1).
inline float reference(const TextureSampler& t, const TexCoord& c) {
  const float r = t.dims == 1 ? c.t : c.r;
  if (t.depth_float) return r;
  return texture_detail::max_ps(texture_detail::min_ps(r, 1.0f), 0.0f);
}

}  // namespace depth

// The SoA sampler for one level: colour or depth.
template <bool kFused>
inline Texel sample_level(const TextureSampler& t, const TextureLevel& l, GLenum filter,
                          const TexCoord& c) {
  if (t.depth_bits == 0) return sample_image<kFused>(t, l, filter, c);
  return depth::swizzle(t.depth_mode,
                        depth::sample_image<kFused>(t, l, filter, c, depth::reference(t, c)));
}

}  // namespace soa

// lp_build_rho without derivatives, from the packed ddx/ddy of a quad's top
// left, top right and bottom left fragments, with the base level's size.
// Mesa 22.3 turns the rho approximation off by default (GALLIVM_PERF
// rho_approx is opt-in): for 2D and 3D textures rho is returned squared,
// max(dsdx^2 + dtdx^2 (+ drdx^2), dsdy^2 + dtdy^2 (+ drdy^2)) with the
// derivatives scaled by the size first (r's added last, as its own packed
// ddx/ddy vector); 1D textures keep the approximation max(|dsdx|, |dsdy|) * w.
inline float quad_rho(const TextureSampler& t, const TexCoord& tl, const TexCoord& tr,
                      const TexCoord& bl) {
  using texture_detail::max_ps;
  const TextureLevel& base = t.level[0];
  const float w = float(base.width), h = float(base.height);
  if (t.dims == 1) return max_ps(std::fabs(tr.s - tl.s), std::fabs(bl.s - tl.s)) * w;
  const float dsdx = (tr.s - tl.s) * w, dsdy = (bl.s - tl.s) * w;
  const float dtdx = (tr.t - tl.t) * h, dtdy = (bl.t - tl.t) * h;
  float rho_x = dsdx * dsdx + dtdx * dtdx, rho_y = dsdy * dsdy + dtdy * dtdy;
  if (t.dims == 3) {
    const float d = float(base.depth);
    const float drdx = (tr.r - tl.r) * d, drdy = (tl.r - bl.r) * d;
    rho_x = rho_x + drdx * drdx;
    rho_y = rho_y + drdy * drdy;
  }
  return max_ps(rho_x, rho_y);
}

// What lp_build_lod_selector and the mip level helpers make of a quad's rho
// (no lod bias, no min/max lod): whether the minification filter applies,
// the levels (relative to the base level, clamped to the view as
// lp_build_nearest_mip_level and lp_build_linear_mip_levels clamp them)
// and the 8-bit weight of the second level.
struct LevelOfDetail {
  bool minified = false;
  int level0 = 0, level1 = 0;
  int weight = 0;         // the AoS path's 8-bit level weight
  float fraction = 0.0f;  // the SoA path's
};

inline LevelOfDetail split_lod(const TextureSampler& t, float value, LevelOfDetail& lod);

inline LevelOfDetail level_of_detail(const TextureSampler& t, float rho) {
  using namespace texture_detail;
  LevelOfDetail lod;
  const bool squared = t.dims >= 2;
  const bool adjusted = t.apply_min_lod || t.apply_max_lod || t.lod_bias != 0.0f;
  if (t.min_max_lod_equal || adjusted) {
    // The general path: lod = 0.5 * fast_log2(rho^2) + bias, clamped;
    // nearest mipmaps round it (lp_build_iround), linear ones split it.
    float value = t.min_lod;
    if (!t.min_max_lod_equal) {
      const float rho2 = squared ? rho : rho * rho;
      value = (float(((float_bits(rho2) >> 23) & 0xff) - 128) + mantissa_of(rho2)) * 0.5f;
      if (t.lod_bias != 0.0f) value = value + t.lod_bias;
      if (t.apply_max_lod) value = min_ps(value, t.max_lod);
      if (t.apply_min_lod) value = max_ps(value, t.min_lod);
    }
    lod.minified = value > 0.0f;
    if (t.mip_filter != GL_LINEAR) {
      int level = iround(value);
      level = level < 0 ? 0 : (level > t.last_level ? t.last_level : level);
      lod.level0 = lod.level1 = t.mip_filter == GL_NEAREST ? level : 0;
      return lod;
    }
    return split_lod(t, value, lod);
  }
  if (t.mip_filter != GL_LINEAR) {
    // The special case without post-log2 adjustments: lp_build_ilog2_sqrt
    // (2D) or lp_build_ilog2 (1D), and rho > 1.
    lod.minified = rho > 1.0f;
    int level = squared ? (((float_bits(rho) >> 23) & 0xff) - 126) >> 1
                        : exponent_of(rho * float(M_SQRT2));
    level = level < 0 ? 0 : (level > t.last_level ? t.last_level : level);
    lod.level0 = lod.level1 = t.mip_filter == GL_NEAREST ? level : 0;
    return lod;
  }
  // No brilinear filtering by default either: lod = 0.5 * fast_log2(rho^2),
  // split by lp_build_ifloor_fract.
  const float rho2 = squared ? rho : rho * rho;
  const float log2 = float(((float_bits(rho2) >> 23) & 0xff) - 128) + mantissa_of(rho2);
  const float value = log2 * 0.5f;
  lod.minified = value > 0.0f;
  return split_lod(t, value, lod);
}

// lp_build_ifloor_fract and lp_build_linear_mip_levels: the two levels of
// a linear mipmap filter and the weight of the second.
inline LevelOfDetail split_lod(const TextureSampler& t, float value, LevelOfDetail& lod) {
  using namespace texture_detail;
  const float floor_value = std::floor(value);
  int level0 = itrunc(floor_value), level1 = level0 + 1;
  float fpart = value - floor_value;
  if (level0 < 0) {
    level0 = level1 = 0;
    fpart = 0.0f;
  }
  if (level0 >= t.last_level) {
    level0 = level1 = t.last_level;
    fpart = 0.0f;
  }
  lod.level0 = level0;
  lod.level1 = level1;
  lod.weight = itrunc(fpart * 256.0f);  // FPToSI
  lod.fraction = fpart;
  return lod;
}

// The texel of the minification path (lp_build_sample_mipmap: the second
// level blended in with the 8-bit weight when it is positive).
inline uint32_t sample_minified(const TextureSampler& t, const LevelOfDetail& lod,
                                const TexCoord& c) {
  using namespace texture_detail;
  const uint32_t c0 = sample_image(t, t.level[size_t(lod.level0)], t.min_filter, c);
  if (t.mip_filter != GL_LINEAR || lod.weight <= 0) return c0;
  const uint32_t c1 = sample_image(t, t.level[size_t(lod.level1)], t.min_filter, c);
  return lerp8(uint32_t(lod.weight) & 0xffu, c0, c1);
}

// What one unit's environment reads besides the previous unit's result:
// every unit's texel (fetched before any environment applies) and the
// primary colour.
struct EnvInputs {
  const float (*texel)[4];  // indexed by unit; only enabled units' are set
  uint32_t enabled;         // TextureUnits::enabled
  const float* primary;
};

namespace combine_detail {

// get_source: the unit's own texel (GL_TEXTURE), another unit's
// (ARB_texture_env_crossbar's GL_TEXTUREn, zero when that unit is not
// enabled: load_texture's dummy_tex), the constant, the primary colour, or
// the previous unit's result (the primary colour for the first).
inline const float* source(GLenum src, size_t unit, const EnvInputs& in, const float (&previous)[4],
                           const std::array<float, 4>& constant) {
  static constexpr float kZero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  if (src == 0x1702) return in.texel[unit];  // GL_TEXTURE
  const unsigned n = src - GL_TEXTURE0;
  if (n < unsigned(kMaxTextureUnits)) return (in.enabled >> n) & 1u ? in.texel[n] : kZero;
  if (src == 0x8576) return constant.data();  // GL_CONSTANT
  if (src == 0x8577) return in.primary;       // GL_PRIMARY_COLOR
  return previous;                            // GL_PREVIOUS
}

// emit_combine_source: the operand applied to channel c of the source.
inline float operand(GLenum op, const float* src, int c) {
  switch (op) {
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - src[c];
    case GL_SRC_ALPHA: return src[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - src[3];
    default: return src[c];
  }
}

// emit_combine for one channel with its three arguments.
inline float combine(GLenum mode, const float (&a)[3]) {
  switch (mode) {
    case GL_REPLACE: return a[0];
    case GL_MODULATE: return a[0] * a[1];
    case GL_ADD: return a[0] + a[1];
    case 0x8574: return (a[0] + a[1]) + -0.5f;  // GL_ADD_SIGNED
    case 0x8575: return a[0] * a[2] + a[1] * (1.0f - a[2]);  // GL_INTERPOLATE
    case 0x84E7: return a[0] - a[1];  // GL_SUBTRACT
    default: return a[0];
  }
}

inline bool saturates(GLenum mode) {
  return mode != GL_REPLACE && mode != GL_MODULATE && mode != 0x8575;
}

inline float sat(float v) { return v > 0.0f ? (v > 1.0f ? 1.0f : v) : 0.0f; }

}  // namespace combine_detail

// GL_COMBINE as emit_texenv builds it: the RGB and alpha combiners (DOT3
// as 4 * dot3 of the biased arguments, lowered fdot3's order, smeared),
// saturated unless a scale follows, then the scale and a saturation of all
// four channels when either scale is not 1.
inline void apply_combine(const TextureSampler& t, size_t unit, const EnvInputs& in,
                          float (&color)[4]) {
  using namespace combine_detail;
  const TextureSampler::Combine& k = t.combine;
  auto src = [&](GLenum s) { return source(s, unit, in, color, t.env_color); };
  const int nargs_rgb = k.mode_rgb == GL_REPLACE ? 1 : k.mode_rgb == 0x8575 ? 3 : 2;
  const int nargs_alpha = k.mode_alpha == GL_REPLACE ? 1 : k.mode_alpha == 0x8575 ? 3 : 2;
  float out[4];
  const bool dot3 = k.mode_rgb == 0x86AE || k.mode_rgb == 0x86AF;
  if (dot3) {
    float d[2][3];
    for (int i = 0; i < 2; ++i)
      for (int c = 0; c < 3; ++c)
        d[i][c] = operand(k.operand_rgb[size_t(i)], src(k.source_rgb[size_t(i)]), c) * 2.0f + -1.0f;
    const float v = d[0][0] * d[1][0] + (d[0][1] * d[1][1] + d[0][2] * d[1][2]);
    for (int c = 0; c < 3; ++c) out[c] = v;
    if (k.mode_rgb == 0x86AF) out[3] = v;
  } else {
    for (int c = 0; c < 3; ++c) {
      float a[3] = {0.0f, 0.0f, 0.0f};
      for (int i = 0; i < nargs_rgb; ++i)
        a[i] = operand(k.operand_rgb[size_t(i)], src(k.source_rgb[size_t(i)]), c);
      out[c] = combine(k.mode_rgb, a);
    }
  }
  const bool rgb_shift = k.rgb_scale != 1.0f, alpha_shift = k.alpha_scale != 1.0f;
  const bool rgb_saturate = !rgb_shift && (dot3 || saturates(k.mode_rgb));
  if (rgb_saturate)
    for (int c = 0; c < 3; ++c) out[c] = sat(out[c]);
  if (k.mode_rgb != 0x86AF) {
    float a[3] = {0.0f, 0.0f, 0.0f};
    for (int i = 0; i < nargs_alpha; ++i)
      a[i] = operand(k.operand_alpha[size_t(i)], src(k.source_alpha[size_t(i)]), 3);
    out[3] = combine(k.mode_alpha, a);
    if (!alpha_shift && saturates(k.mode_alpha)) out[3] = sat(out[3]);
  } else if (rgb_saturate) {
    out[3] = sat(out[3]);  // DOT3_RGBA's alpha is the smeared dot
  }
  if (rgb_shift || alpha_shift) {
    const float rs = rgb_shift ? k.rgb_scale : 1.0f, as = alpha_shift ? k.alpha_scale : 1.0f;
    for (int c = 0; c < 3; ++c) out[c] = sat(out[c] * rs);
    out[3] = sat(out[3] * as);
  }
  for (int c = 0; c < 4; ++c) color[c] = out[c];
}

// One unit's texture environment over the previous unit's result `color`
// (calculate_derived_texenv's terms, emit_combine's float arithmetic:
// INTERPOLATE as src0*src2 + src1*(1 - src2); ADD saturated).
inline void apply_texture_env(const TextureSampler& t, size_t unit, const EnvInputs& in,
                              float (&color)[4]) {
  if (t.env_mode == 0x8570) return apply_combine(t, unit, in, color);  // GL_COMBINE
  const float* tex = in.texel[unit];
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
