// The fragment kernels: per-pixel interpolation (lp_bld_interp.c) and the
// per-fragment operations in llvmpipe's order and precision: alpha test,
// stencil and depth (lp_bld_depth.c), blending or logic op
// (lp_bld_blend_aos.c), the colour write mask.
#include <algorithm>
#include <array>
#include <cmath>

#include "numerics/numerics.h"
#include "raster/setup.h"

namespace fgl::raster {

namespace {

using numerics::mul_add;

// The depth, stencil and alpha tests' comparison of a fragment value with
// the stored or reference one.
inline bool test_passes(GLenum func, uint32_t frag, uint32_t stored) {
  return compare_passes(func, frag, stored);
}


template <int kDepthBits>
inline uint32_t depth_value(float z) {
  if constexpr (kDepthBits == 16)
    return numerics::float_to_z16(z);
  else
    return numerics::float_to_z24(z);
}

// The fragment colour: the primary colour, plus the secondary colour's rgb
// with GL_SEPARATE_SPECULAR_COLOR (the colour sum of the fixed-function
// fragment program, before the output clamp).
template <bool kSpec>
inline uint32_t pack_fragment(const float (&color)[4], const float (&spec)[3]) {
  uint32_t rgba = 0;
  for (int c = 0; c < 4; ++c) {
    float v = color[c];
    if constexpr (kSpec) {
      if (c < 3) v = v + spec[c];
    }
    rgba |= uint32_t(numerics::float_to_unorm8(v)) << (8 * c);
  }
  return rgba;
}

// GL_FOG on the colour sum (emit_fog_instructions): the factor from the
// perspective-interpolated fog coordinate, saturated (NaN to 0), then
// fog_colour * (1 - f) + colour * f, all unfused; alpha keeps its value.
template <bool kFused>
FGL_ALWAYS_INLINE float fog_factor(const RasterKey& key, float z) {
  const std::array<float, 4>& p = key.fog_params;
  float f;
  if (key.fog_mode == kFogLinear) {
    f = z * p[0] + p[1];
  } else if (key.fog_mode == kFogExp) {
    f = numerics::exp2_llvmpipe<kFused>(-(z * p[2]));
  } else {
    const float t = z * p[3];
    f = numerics::exp2_llvmpipe<kFused>(-(t * t));
  }
  return numerics::clamp01(f);
}

// The secondary colour channel c at a pixel: the flat or constant value, or
// the interpolated one (w is the pixel's 1/(1/w)).
template <bool kFused, bool kFlat>
FGL_ALWAYS_INLINE float secondary_at(const PrimitiveSetup& s, int c, float fx, float fy, float w) {
  if (kFlat || s.spec_constant) return s.spec[c].a0;
  return eval<kFused>(s.spec[c], fx, fy) * w;
}

// The primary and secondary colours at a pixel, flat or interpolated (w is
// the pixel's 1/(1/w)).
template <bool kFused, bool kFlat, bool kSpec>
FGL_ALWAYS_INLINE void colors_at(const PrimitiveSetup& s, float fx, float fy, float w,
                                 float (&color)[4], float (&spec)[3]) {
  for (int c = 0; c < 4; ++c) color[c] = kFlat ? s.color[c].a0 : eval<kFused>(s.color[c], fx, fy) * w;
  if constexpr (kSpec) {
    for (int c = 0; c < 3; ++c) spec[c] = secondary_at<kFused, kFlat>(s, c, fx, fy, w);
  }
}

// The colour sum under fog, packed: fog_colour * (1 - f) + sum * f, all
// unfused; alpha keeps its value.
template <bool kFused, bool kSpec>
FGL_ALWAYS_INLINE uint32_t pack_fogged(const RasterKey& key, const PrimitiveSetup& s,
                                       const float (&color)[4], const float (&spec)[3], float fx,
                                       float fy, float w) {
  const float f = fog_factor<kFused>(key, eval<kFused>(s.fog, fx, fy) * w);
  uint32_t rgba = uint32_t(numerics::float_to_unorm8(color[3])) << 24;
  for (int c = 0; c < 3; ++c) {
    const float sum = kSpec ? color[c] + spec[c] : color[c];
    const float v = key.fog_color[size_t(c)] * (1.0f - f) + sum * f;
    rgba |= uint32_t(numerics::float_to_unorm8(v)) << (8 * c);
  }
  return rgba;
}

// The fragment colour with fog, for flat or interpolated colours.
template <bool kFused, bool kFlat, bool kSpec>
FGL_ALWAYS_INLINE uint32_t shade_fogged(const RasterKey& key, const PrimitiveSetup& s, float fx, float fy,
                      float& alpha) {
  const float w = s.affine ? 1.0f : 1.0f / eval<kFused>(s.w, fx, fy);
  float color[4], spec[3] = {0.0f, 0.0f, 0.0f};
  colors_at<kFused, kFlat, kSpec>(s, fx, fy, w, color, spec);
  alpha = color[3];
  return pack_fogged<kFused, kSpec>(key, s, color, spec, fx, fy, w);
}

// The projected texture coordinates at a pixel: the perspective-corrected
// varyings (plane * w, w the pixel's 1/(1/w)), then nir_lower_tex's
// projector, coord * rcp(q); r only for a 3D texture, which reads it.
// `w`: the pixel's, which its shading has computed already.
template <bool kFused>
FGL_ALWAYS_INLINE TexCoord texcoords_at(const TextureSampler& t, const Plane (&tex)[4], float fx,
                                        float fy, float w) {
  const float rq = 1.0f / (eval<kFused>(tex[2], fx, fy) * w);
  TexCoord c;
  c.s = (eval<kFused>(tex[0], fx, fy) * w) * rq;
  c.t = (eval<kFused>(tex[1], fx, fy) * w) * rq;
  c.r = t.reads_r() ? (eval<kFused>(tex[3], fx, fy) * w) * rq : 0.0f;
  return c;
}

template <bool kFused>
FGL_ALWAYS_INLINE TexCoord texcoords_at(const TextureSampler& t, const PrimitiveSetup& s,
                                        const Plane (&tex)[4], float fx, float fy) {
  return texcoords_at<kFused>(t, tex, fx, fy, s.affine ? 1.0f : 1.0f / eval<kFused>(s.w, fx, fy));
}

// The texel of the fragment at (px, py), as floats. The level of detail
// is the quad's: with AVX2, llvmpipe samples eight fragments (two quads) at
// once unless per-quad lods meet different minification and magnification
// filters, which it samples quad by quad (lp_build_sample_soa_code).
// Not followed: the SoA path's blend of both filters for that case
// (lp_build_sample_mipmap_both); each quad takes one.
template <bool kFused>
void texture_texel(const TextureSampler& t, const PrimitiveSetup& s, const Plane (&tex)[4], int px,
                   int py, const TexCoord& c, float (&out)[4]) {
  auto unpack = [&](uint32_t rgba8) {  // the 8-bit texel as the AoS path returns it
    for (int i = 0; i < 4; ++i) out[i] = float((rgba8 >> (8 * i)) & 0xffu) * (1.0f / 255.0f);
  };
  auto image = [&](const TextureLevel& l, GLenum filter) {
    if (t.soa) {
      const soa::Texel v = soa::sample_level<kFused>(t, l, filter, c);
      for (int i = 0; i < 4; ++i) out[i] = v.c[i];
    } else {
      unpack(texture_detail::sample_image(t, l, filter, c));
    }
  };
  if (!t.needs_lod()) return image(t.level[0], t.mag_filter);
  const float x = float(px & ~1), y = float(py & ~1);
  const TexCoord tl = texcoords_at<kFused>(t, s, tex, x, y);
  const TexCoord tr = texcoords_at<kFused>(t, s, tex, x + 1.0f, y);
  const TexCoord bl = texcoords_at<kFused>(t, s, tex, x, y + 1.0f);
  const LevelOfDetail lod = level_of_detail(t, quad_rho(t, tl, tr, bl));
  if (t.per_quad_filter() && !lod.minified) return image(t.level[0], t.mag_filter);
  if (!t.soa) return unpack(sample_minified(t, lod, c));
  // lp_build_sample_mipmap (SoA): the second level blended in with the
  // float weight.
  const TextureLevel& l0 = t.level[size_t(lod.level0)];
  const soa::Texel c0 = soa::sample_level<kFused>(t, l0, t.min_filter, c);
  soa::Texel v = c0;
  if (t.mip_filter == GL_LINEAR && lod.fraction > 0.0f)
    v = soa::lerp<kFused>(lod.fraction, c0,
                          soa::sample_level<kFused>(t, t.level[size_t(lod.level1)], t.min_filter, c));
  for (int i = 0; i < 4; ++i) out[i] = v.c[i];
}

// The fragment colour of a textured primitive: every enabled unit's texel,
// then the primary colour through the units' environments in order, then
// the colour sum and fog as untextured.
template <bool kFused, bool kFlat, bool kSpec>
FGL_ALWAYS_INLINE uint32_t shade_textured(const RasterKey& key, const PrimitiveSetup& s, int px,
                                          int py, float& alpha) {
  const float fx = float(px), fy = float(py);
  const float w = s.affine ? 1.0f : 1.0f / eval<kFused>(s.w, fx, fy);
  float color[4], spec[3] = {0.0f, 0.0f, 0.0f};
  colors_at<kFused, kFlat, kSpec>(s, fx, fy, w, color, spec);
  const TextureUnits& units = *key.texture;
  float texel[kMaxTextureUnits][4];
  for_each_unit(units.enabled, [&](size_t u) {
    const TextureSampler& t = units.unit[u];
    texture_texel<kFused>(t, s, s.tex[u], px, py, texcoords_at<kFused>(t, s.tex[u], fx, fy, w),
                          texel[u]);
  });
  if (units.enabled == 1u) {
    // Unit 0 alone: its GL_PREVIOUS is the primary colour itself (each
    // environment reads its sources before it writes the result).
    apply_texture_env(units.unit[0], 0, EnvInputs{texel, 1u, color}, color);
  } else {
    const float primary[4] = {color[0], color[1], color[2], color[3]};
    const EnvInputs in{texel, units.enabled, primary};
    for_each_unit(units.enabled, [&](size_t u) { apply_texture_env(units.unit[u], u, in, color); });
  }
  alpha = color[3];
  if (key.fog_mode == kFogNone) return pack_fragment<kSpec>(color, spec);
  return pack_fogged<kFused, kSpec>(key, s, color, spec, fx, fy, w);
}

// Blending as llvmpipe does it for 8-bit buffers (lp_bld_blend_aos.c,
// lp_bld_blend.c): in bytes, each product rounded as lp_build_mul_norm
// computes a*b/255, sums and differences saturating. GL_MIN and GL_MAX take
// no factors (Mesa's state tracker sets them to ONE).
inline uint32_t mul_norm8(uint32_t a, uint32_t b) {
  uint32_t ab = a * b;
  ab += ab >> 8;
  return (ab + 0x80u) >> 8;
}

inline uint32_t channel(uint32_t rgba, int c) { return (rgba >> (8 * c)) & 0xffu; }

uint32_t blend_factor(GLenum factor, int c, uint32_t src, uint32_t dst, const RasterKey& key) {
  switch (factor) {
    case GL_ZERO: return 0;
    case GL_SRC_COLOR: return channel(src, c);
    case GL_ONE_MINUS_SRC_COLOR: return 255 - channel(src, c);
    case GL_DST_COLOR: return channel(dst, c);
    case GL_ONE_MINUS_DST_COLOR: return 255 - channel(dst, c);
    case GL_SRC_ALPHA: return channel(src, 3);
    case GL_ONE_MINUS_SRC_ALPHA: return 255 - channel(src, 3);
    case GL_DST_ALPHA: return channel(dst, 3);
    case GL_ONE_MINUS_DST_ALPHA: return 255 - channel(dst, 3);
    case GL_CONSTANT_COLOR: return key.blend_constant[size_t(c)];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255u - key.blend_constant[size_t(c)];
    case GL_CONSTANT_ALPHA: return key.blend_constant[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255u - key.blend_constant[3];
    case GL_SRC_ALPHA_SATURATE:
      return c == 3 ? 255 : std::min(channel(src, 3), 255 - channel(dst, 3));
    default: return 255;  // GL_ONE
  }
}

uint32_t blend(uint32_t src, uint32_t dst, const RasterKey& key) {
  uint32_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const size_t i = size_t(c);
    const uint32_t s = channel(src, c), d = channel(dst, c);
    const GLenum eq = key.blend_equation[i];
    uint32_t v;
    if (eq == GL_MIN || eq == GL_MAX) {
      v = eq == GL_MIN ? std::min(s, d) : std::max(s, d);
    } else {
      const uint32_t st = mul_norm8(s, blend_factor(key.blend_src[i], c, src, dst, key));
      const uint32_t dt = mul_norm8(d, blend_factor(key.blend_dst[i], c, src, dst, key));
      if (eq == GL_FUNC_SUBTRACT)
        v = st > dt ? st - dt : 0;
      else if (eq == GL_FUNC_REVERSE_SUBTRACT)
        v = dt > st ? dt - st : 0;
      else
        v = std::min(st + dt, 255u);
    }
    out |= v << (8 * c);
  }
  return out;
}

// lp_bld_depth.c lp_build_stencil_op_single: the saturating ops clamp to
// the 8-bit range, the wrapping ones wrap.
inline uint32_t stencil_op(GLenum op, uint32_t s, uint32_t ref) {
  switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return ref;
    case GL_INCR: return s < 255 ? s + 1 : 255;
    case GL_DECR: return s > 0 ? s - 1 : 0;
    case GL_INCR_WRAP: return (s + 1) & 0xffu;
    case GL_DECR_WRAP: return (s - 1) & 0xffu;
    case GL_INVERT: return ~s & 0xffu;
    default: return s;  // GL_KEEP
  }
}

// The stencil test and, when kDepthBits, the depth test of one pixel of a
// Z24S8 (stencil in the top byte) or S8 (low byte) buffer, with their
// updates written back at once. True when the fragment survives both.
// The fragment's depth in buffer units: interpolated z plus the polygon
// offset, clamped as lp_build_clamp does (restrict_depth_values).
template <bool kFused, int kDepthBits>
FGL_ALWAYS_INLINE uint32_t fragment_depth(const PrimitiveSetup& s, float fx, float fy) {
  return depth_value<kDepthBits>(numerics::clamp01_nan_to_one(eval<kFused>(s.z, fx, fy) + s.z_offset));
}

template <bool kFused, int kDepthBits>
FGL_ALWAYS_INLINE bool stencil_depth_test(const RasterKey& key, const PrimitiveSetup& s, Framebuffer& fb,
                               size_t idx, float fx, float fy, int shift) {
  const RasterKey::Stencil& st = key.stencil[size_t(s.face)];
  const uint32_t word = fb.depth32[idx];
  const uint32_t stored = (word >> shift) & 0xffu;
  uint32_t out = word;
  GLenum op = st.fail;
  bool passed = false;
  if (test_passes(st.func, st.ref & st.value_mask, stored & st.value_mask)) {
    passed = true;
    if constexpr (kDepthBits != 0) {
      const uint32_t zv = fragment_depth<kFused, 24>(s, fx, fy);
      passed = test_passes(key.depth_func, zv, word & 0xffffffu);
      if (passed && key.depth_write) out = (out & 0xff000000u) | zv;
    }
    op = passed ? st.zpass : st.zfail;
  }
  const uint32_t updated = stencil_op(op, stored, st.ref);
  const uint32_t sv = (stored & ~st.write_mask) | (updated & st.write_mask);
  fb.depth32[idx] = (out & ~(0xffu << shift)) | (sv << shift);
  return passed;
}

// The depth and stencil stage of one pixel for a kernel whose depth test
// reads kDepthBits (0: off). True when the fragment goes on to the colour
// buffer. Stencil exists only in 32-bit words (OSMesa has no Z16 + stencil).
template <bool kFused, int kDepthBits>
FGL_ALWAYS_INLINE bool depth_stencil_passes(const RasterKey& key, const PrimitiveSetup& s, Framebuffer& fb,
                                 size_t idx, float fx, float fy) {
  if constexpr (kDepthBits == 16) {
    const uint32_t zv = fragment_depth<kFused, 16>(s, fx, fy);
    if (!test_passes(key.depth_func, zv, fb.depth16[idx])) return false;
    if (key.depth_write) fb.depth16[idx] = uint16_t(zv);
    return true;
  } else {
    if (key.stencil_test)
      return stencil_depth_test<kFused, kDepthBits>(key, s, fb, idx, fx, fy, fb.stencil_shift());
    if constexpr (kDepthBits == 24) {
      const uint32_t zv = fragment_depth<kFused, 24>(s, fx, fy);
      const uint32_t stored = fb.depth32[idx];
      if (!test_passes(key.depth_func, zv, stored & 0xffffffu)) return false;
      if (key.depth_write) fb.depth32[idx] = (stored & 0xff000000u) | zv;
    }
    return true;
  }
}

// glLogicOp on whole RGBA8 words, source s and destination d (GL 1.x 4.1.10).
uint32_t logic_op(GLenum op, uint32_t s, uint32_t d) {
  switch (op) {
    case GL_CLEAR: return 0;
    case GL_AND: return s & d;
    case GL_AND_REVERSE: return s & ~d;
    case GL_AND_INVERTED: return ~s & d;
    case GL_NOOP: return d;
    case GL_XOR: return s ^ d;
    case GL_OR: return s | d;
    case GL_NOR: return ~(s | d);
    case GL_EQUIV: return ~(s ^ d);
    case GL_INVERT: return ~d;
    case GL_OR_REVERSE: return s | ~d;
    case GL_COPY_INVERTED: return ~s;
    case GL_OR_INVERTED: return ~s | d;
    case GL_NAND: return ~(s & d);
    case GL_SET: return ~0u;
    default: return s;  // GL_COPY
  }
}

// The alpha byte the alpha test compares: the packed colour's, except that
// lp_build_clamp makes a NaN alpha 1 where the colour output makes it 0.
inline uint32_t alpha_test_byte(float alpha, uint32_t rgba) {
  return std::isnan(alpha) ? 255u : rgba >> 24;
}

// The wide fill kernel's shared parts (wide_fill.inc), outside its lanes.
// The edge functions of a small primitive in 32 bits, relative to its box,
// where llvmpipe's per-pixel test c - dcdx*256*px + dcdy*256*py > 0 can be
// evaluated lane by lane instead of solving each row for its span.
// std::array, not C arrays: a box (a point) has no edges, and a C array
// may not have zero length.
template <int kEdges>
struct SmallEdges {
  std::array<int32_t, kEdges> at_origin;  // the value at (x0, y0)
  std::array<int32_t, kEdges> step_x;     // change per pixel to the right
  std::array<int32_t, kEdges> step_y;     // change per row down

  // False when some value over the box, widened to whole chunks of `lanes`
  // pixels, needs more than 32 bits: a linear function is extreme at the
  // corners.
  bool init(const PrimitiveSetup& s, int chunks, int lanes) {
    const int64_t w = int64_t(chunks) * lanes - 1, h = s.y1 - s.y0;
#pragma GCC unroll 4
    for (int i = 0; i < kEdges; ++i) {
      const Edge& e = s.edge[i];
      const int64_t dx = -e.dcdx * numerics::kSubpixelOne, dy = e.dcdy * numerics::kSubpixelOne;
      const int64_t v = e.at(s.x0, s.y0);
      // A bound on |value| over the box (and on a chunk's step), one test.
      const int64_t adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
      if ((v < 0 ? -v : v) + adx * (w > lanes ? w : lanes) + ady * h > INT32_MAX) return false;
      at_origin[i] = int32_t(v);
      step_x[i] = int32_t(dx);
      step_y[i] = int32_t(dy);
    }
    return true;
  }
};

// Boxes up to this many pixels wide are scanned chunk by chunk with their
// edge functions; wider ones solve each row for its span (row_span), so a
// long thin primitive does not test the empty part of its box.
constexpr int kSmallWidth = 64;

// The lane sets wide_fill.inc is compiled for: eight lanes of AVX2, whose
// lane masks are vectors (and masked loads and stores take them), and
// sixteen of AVX-512, whose masks are mask registers.
struct Lanes8 {
  static constexpr int kCount = 8;
  using F = __m256;
  using I = __m256i;
  using Mask = __m256i;
#define FGL_LANES FGL_FMA_KERNEL FGL_ALWAYS_INLINE static
  FGL_LANES F splat(float x) { return _mm256_set1_ps(x); }
  FGL_LANES I splat_int(int x) { return _mm256_set1_epi32(x); }
  FGL_LANES I index() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
  FGL_LANES F fmadd(F a, F b, F c) { return _mm256_fmadd_ps(a, b, c); }
  FGL_LANES F add(F a, F b) { return _mm256_add_ps(a, b); }
  FGL_LANES F mul(F a, F b) { return _mm256_mul_ps(a, b); }
  FGL_LANES F div(F a, F b) { return _mm256_div_ps(a, b); }
  FGL_LANES F min(F a, F b) { return _mm256_min_ps(a, b); }
  FGL_LANES F max(F a, F b) { return _mm256_max_ps(a, b); }
  FGL_LANES I round(F a) { return _mm256_cvtps_epi32(a); }
  FGL_LANES F to_float(I a) { return _mm256_cvtepi32_ps(a); }
  FGL_LANES I add(I a, I b) { return _mm256_add_epi32(a, b); }
  FGL_LANES I mullo(I a, I b) { return _mm256_mullo_epi32(a, b); }
  FGL_LANES I and_(I a, I b) { return _mm256_and_si256(a, b); }
  FGL_LANES I or_(I a, I b) { return _mm256_or_si256(a, b); }
  FGL_LANES I xor_(I a, I b) { return _mm256_xor_si256(a, b); }
  template <int kBits>
  FGL_LANES I shl(I a) { return _mm256_slli_epi32(a, kBits); }
  FGL_LANES Mask all() { return _mm256_set1_epi32(-1); }
  FGL_LANES Mask positive(I a) { return _mm256_cmpgt_epi32(a, _mm256_setzero_si256()); }
  FGL_LANES Mask both(Mask a, Mask b) { return _mm256_and_si256(a, b); }
  FGL_LANES bool none(Mask m) { return _mm256_testz_si256(m, m); }
  FGL_LANES int count(Mask m) {
    return __builtin_popcount(unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(m))));
  }
  // Lanes whose pixel px + lane lies in [lo, hi].
  FGL_LANES Mask lanes_within(int px, int lo, int hi) {
    const I x = add(splat_int(px), index());
    return _mm256_andnot_si256(_mm256_cmpgt_epi32(splat_int(lo), x),
                               _mm256_cmpgt_epi32(splat_int(hi + 1), x));
  }
  FGL_LANES I load(const uint32_t* p, Mask m) {
    return _mm256_maskload_epi32(reinterpret_cast<const int*>(p), m);
  }
  FGL_LANES void store(uint32_t* p, Mask m, I v) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), m, v);
  }
  // test_passes for each fragment/stored pair (both below 2^24, so the
  // signed compares are exact).
  FGL_LANES Mask depth_passes(GLenum func, I frag, I stored) {
    const I ones = all();
    switch (func) {
      case GL_NEVER: return _mm256_setzero_si256();
      case GL_LESS: return _mm256_cmpgt_epi32(stored, frag);
      case GL_EQUAL: return _mm256_cmpeq_epi32(frag, stored);
      case GL_LEQUAL: return xor_(_mm256_cmpgt_epi32(frag, stored), ones);
      case GL_GREATER: return _mm256_cmpgt_epi32(frag, stored);
      case GL_NOTEQUAL: return xor_(_mm256_cmpeq_epi32(frag, stored), ones);
      case GL_GEQUAL: return xor_(_mm256_cmpgt_epi32(stored, frag), ones);
      default: return ones;  // GL_ALWAYS
    }
  }
#undef FGL_LANES
};

struct Lanes16 {
  static constexpr int kCount = 16;
  using F = __m512;
  using I = __m512i;
  using Mask = __mmask16;
#define FGL_LANES FGL_AVX512_KERNEL FGL_ALWAYS_INLINE static
  FGL_LANES F splat(float x) { return _mm512_set1_ps(x); }
  FGL_LANES I splat_int(int x) { return _mm512_set1_epi32(x); }
  FGL_LANES I index() {
    return _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  }
  FGL_LANES F fmadd(F a, F b, F c) { return _mm512_fmadd_ps(a, b, c); }
  FGL_LANES F add(F a, F b) { return _mm512_add_ps(a, b); }
  FGL_LANES F mul(F a, F b) { return _mm512_mul_ps(a, b); }
  FGL_LANES F div(F a, F b) { return _mm512_div_ps(a, b); }
  FGL_LANES F min(F a, F b) { return _mm512_min_ps(a, b); }
  FGL_LANES F max(F a, F b) { return _mm512_max_ps(a, b); }
  FGL_LANES I round(F a) { return _mm512_cvtps_epi32(a); }
  FGL_LANES F to_float(I a) { return _mm512_cvtepi32_ps(a); }
  FGL_LANES I add(I a, I b) { return _mm512_add_epi32(a, b); }
  FGL_LANES I mullo(I a, I b) { return _mm512_mullo_epi32(a, b); }
  FGL_LANES I and_(I a, I b) { return _mm512_and_si512(a, b); }
  FGL_LANES I or_(I a, I b) { return _mm512_or_si512(a, b); }
  FGL_LANES I xor_(I a, I b) { return _mm512_xor_si512(a, b); }
  template <int kBits>
  FGL_LANES I shl(I a) { return _mm512_slli_epi32(a, kBits); }
  FGL_LANES Mask all() { return 0xffff; }
  FGL_LANES Mask positive(I a) { return _mm512_cmpgt_epi32_mask(a, _mm512_setzero_si512()); }
  FGL_LANES Mask both(Mask a, Mask b) { return Mask(a & b); }
  FGL_LANES bool none(Mask m) { return m == 0; }
  FGL_LANES int count(Mask m) { return __builtin_popcount(unsigned(m)); }
  FGL_LANES Mask lanes_within(int px, int lo, int hi) {
    const I x = add(splat_int(px), index());
    return Mask(_mm512_cmpge_epi32_mask(x, splat_int(lo)) & _mm512_cmple_epi32_mask(x, splat_int(hi)));
  }
  FGL_LANES I load(const uint32_t* p, Mask m) { return _mm512_maskz_loadu_epi32(m, p); }
  FGL_LANES void store(uint32_t* p, Mask m, I v) { _mm512_mask_storeu_epi32(p, m, v); }
  FGL_LANES Mask depth_passes(GLenum func, I frag, I stored) {
    switch (func) {
      case GL_NEVER: return 0;
      case GL_LESS: return _mm512_cmplt_epi32_mask(frag, stored);
      case GL_EQUAL: return _mm512_cmpeq_epi32_mask(frag, stored);
      case GL_LEQUAL: return _mm512_cmple_epi32_mask(frag, stored);
      case GL_GREATER: return _mm512_cmpgt_epi32_mask(frag, stored);
      case GL_NOTEQUAL: return _mm512_cmpneq_epi32_mask(frag, stored);
      case GL_GEQUAL: return _mm512_cmpge_epi32_mask(frag, stored);
      default: return 0xffff;  // GL_ALWAYS
    }
  }
#undef FGL_LANES
};

// Eight pixels at a time for the fused kernels (compiled for AVX2 + FMA).
namespace simd {
using L = Lanes8;
#define FGL_LANE_ATTR FGL_FMA_KERNEL
#include "raster/wide_fill.inc"
#undef FGL_LANE_ATTR
}  // namespace simd

// Sixteen at a time where the CPU has AVX-512 (numerics::cpu_has_avx512),
// for the primitives wider than eight pixels: on narrower ones half of every
// chunk would be empty.
namespace simd16 {
using L = Lanes16;
#define FGL_LANE_ATTR FGL_AVX512_KERNEL
#include "raster/wide_fill.inc"
#undef FGL_LANE_ATTR
}  // namespace simd16

// The colour stage for one buffer: logic op or blend against what that
// buffer holds, then the write mask.
FGL_ALWAYS_INLINE void write_color(const RasterKey& key, uint32_t keep, uint32_t rgba,
                                   uint32_t& dst) {
  if (key.logic_op)
    rgba = logic_op(key.logic_op_mode, rgba, dst);
  else if (key.blend)
    rgba = blend(rgba, dst, key);
  dst = (dst & keep) | (rgba & key.color_write_mask);
}

template <bool kFused, bool kFlat, bool kSpec, int kDepthBits, bool kAlphaTest, bool kTex>
FGL_ALWAYS_INLINE void fill(const RasterKey& key, const DrawTarget& target,
                            const PrimitiveSetup& s) {
  Framebuffer& fb = *target.fb;
  const DrawColors colors = draw_colors(target);
  const uint32_t keep = ~key.color_write_mask;
  uint32_t flat_rgba = 0;
  if constexpr (kFlat && !kTex) {
    const float color[4] = {s.color[0].a0, s.color[1].a0, s.color[2].a0, s.color[3].a0};
    const float spec[3] = {s.spec[0].a0, s.spec[1].a0, s.spec[2].a0};
    flat_rgba = pack_fragment<kSpec>(color, spec);
    if constexpr (kAlphaTest) {
      if (!test_passes(key.alpha_func, alpha_test_byte(color[3], flat_rgba), key.alpha_ref)) return;
    }
  }
  uint64_t passed = 0;  // fragments written, for an occlusion query
  const bool fogged = key.fog_mode != kFogNone;
  const bool stippled = key.polygon_stipple;
  // The eight-wide kernel needs none of the per-pixel read-modify-write
  // stages, and no fog. It writes one colour buffer only: GL_FRONT_AND_BACK
  // takes the scalar loop.
  constexpr bool kWideKernel = kFused && !kAlphaTest && kDepthBits != 16 && !kTex;
  const bool wide = kWideKernel && !key.stencil_test && !key.blend && !key.logic_op && !fogged &&
                    !stippled && !colors.second;
  // One fragment at pixel (px, py): the stipple, alpha, stencil and depth
  // tests, then the colour stage of each draw buffer.
  auto fragment = [&](int px, int py) __attribute__((always_inline)) {
    if (stippled) {
      // The stipple row of this framebuffer row, in GL's y-up order.
      const uint32_t stipple_row = key.stipple_rows[size_t(fb.height - 1 - py) & 31u];
      if (!((stipple_row >> (31 - (px & 31))) & 1u)) return;
    }
    const float fx = float(px), fy = float(py);
    const size_t idx = size_t(py) * size_t(fb.width) + size_t(px);
    float alpha = 0.0f;  // the unclamped fragment alpha
    auto shade = [&]() -> uint32_t {
      if constexpr (kTex) return shade_textured<kFused, kFlat, kSpec>(key, s, px, py, alpha);
      if (fogged) return shade_fogged<kFused, kFlat, kSpec>(key, s, fx, fy, alpha);
      if constexpr (kFlat) {
        return flat_rgba;
      } else {
        const float w = s.affine ? 1.0f : 1.0f / eval<kFused>(s.w, fx, fy);
        float color[4], spec[3] = {0.0f, 0.0f, 0.0f};
        colors_at<kFused, false, kSpec>(s, fx, fy, w, color, spec);
        alpha = color[3];
        return pack_fragment<kSpec>(color, spec);
      }
    };
    // Without the alpha test the colour is only computed for pixels that
    // pass the depth test (llvmpipe's early depth test).
    uint32_t rgba = 0;
    if constexpr (kAlphaTest && (!kFlat || kTex)) {
      rgba = shade();
      if (!test_passes(key.alpha_func, alpha_test_byte(alpha, rgba), key.alpha_ref)) return;
    }
    if (!depth_stencil_passes<kFused, kDepthBits>(key, s, fb, idx, fx, fy)) return;
    ++passed;
    if constexpr (!kAlphaTest || (kFlat && !kTex)) rgba = shade();
    write_color(key, keep, rgba, colors.first[idx]);
    if (colors.second) write_color(key, keep, rgba, colors.second[idx]);
  };
  if (s.tiny_cover) {
    // A tiny triangle: its few covered pixels one by one, without the
    // eight-wide kernel's set-up (the same arithmetic per pixel).
    for (uint32_t cover = s.tiny_cover; cover; cover &= cover - 1) {
      const int i = __builtin_ctz(cover);
      fragment(s.x0 + i % kTinyBoxSide, s.y0 + i / kTinyBoxSide);
    }
  } else if (wide) {
    if constexpr (kWideKernel) {
      const bool counting = target.samples_passed != nullptr;
      if (numerics::cpu_has_avx512() && s.x1 - s.x0 >= 8)
        passed = simd16::fill<kFlat, kSpec, kDepthBits>(key, s, fb, colors.first, flat_rgba, counting);
      else
        passed = simd::fill<kFlat, kSpec, kDepthBits>(key, s, fb, colors.first, flat_rgba, counting);
    }
  } else {
    for (int py = s.y0; py <= s.y1; ++py) {
      int xl, xr;
      if (!row_span(s, py, xl, xr)) continue;
      for (int px = xl; px <= xr; ++px) fragment(px, py);
    }
  }
  if (target.samples_passed) *target.samples_passed += passed;
}

// The kernel for a key: one instantiation per combination of the bits that
// change the per-pixel work, chosen once per triangle batch.
// The kernel entry points: fill inlined into an FMA-compiled wrapper for
// the fused path, a plain one otherwise (see FGL_FMA_KERNEL).
template <bool kFlat, bool kSpec, int kDepthBits, bool kAlphaTest, bool kTex>
FGL_FMA_KERNEL void fill_fused(const RasterKey& key, const DrawTarget& target,
                               const PrimitiveSetup& s) {
  fill<true, kFlat, kSpec, kDepthBits, kAlphaTest, kTex>(key, target, s);
}

template <bool kFlat, bool kSpec, int kDepthBits, bool kAlphaTest, bool kTex>
void fill_unfused(const RasterKey& key, const DrawTarget& target, const PrimitiveSetup& s) {
  fill<false, kFlat, kSpec, kDepthBits, kAlphaTest, kTex>(key, target, s);
}

// Textured primitives get kernels of their own (kTex), so the untextured
// ones are exactly what they were.
template <bool kFused, bool kFlat, bool kSpec, int kDepthBits, bool kAlphaTest>
FillFn kernel(bool textured) {
  if constexpr (kFused)
    return textured ? &fill_fused<kFlat, kSpec, kDepthBits, kAlphaTest, true>
                    : &fill_fused<kFlat, kSpec, kDepthBits, kAlphaTest, false>;
  else
    return textured ? &fill_unfused<kFlat, kSpec, kDepthBits, kAlphaTest, true>
                    : &fill_unfused<kFlat, kSpec, kDepthBits, kAlphaTest, false>;
}

template <bool kFused, bool kFlat, bool kSpec, int kDepthBits>
FillFn pick_alpha(bool alpha_test, bool textured) {
  return alpha_test ? kernel<kFused, kFlat, kSpec, kDepthBits, true>(textured)
                    : kernel<kFused, kFlat, kSpec, kDepthBits, false>(textured);
}

template <bool kFused, bool kFlat, bool kSpec>
FillFn pick_depth(int depth_bits, bool alpha_test, bool textured) {
  switch (depth_bits) {
    case 16: return pick_alpha<kFused, kFlat, kSpec, 16>(alpha_test, textured);
    case 24: return pick_alpha<kFused, kFlat, kSpec, 24>(alpha_test, textured);
    default: return pick_alpha<kFused, kFlat, kSpec, 0>(alpha_test, textured);
  }
}

template <bool kFused, bool kFlat>
FillFn pick_spec(const RasterKey& key, int depth_bits) {
  const bool textured = key.texture != nullptr;
  return key.separate_specular
             ? pick_depth<kFused, kFlat, true>(depth_bits, key.alpha_test, textured)
             : pick_depth<kFused, kFlat, false>(depth_bits, key.alpha_test, textured);
}

FillFn pick_fill(const RasterKey& key, int depth_bits) {
  if (key.fused_mul_add)
    return key.flat ? pick_spec<true, true>(key, depth_bits) : pick_spec<true, false>(key, depth_bits);
  return key.flat ? pick_spec<false, true>(key, depth_bits) : pick_spec<false, false>(key, depth_bits);
}

}  // namespace

// Exact horizontal extent of the covered pixels of row py: each edge is a
// linear function of px, so its sign change is found by integer division.
bool row_span(const PrimitiveSetup& s, int py, int& xl, int& xr) {
  int64_t lo = s.x0, hi = s.x1;  // inclusive
  for (int i = 0; i < s.num_edges; ++i) {
    const Edge& e = s.edge[i];
    const int64_t r = e.at(0, py);
    const int64_t d = e.dcdx * numerics::kSubpixelOne;  // decrease per pixel
    if (d == 0) {
      if (r <= 0) return false;
    } else if (d > 0) {
      // r - d*px > 0  <=>  px < r/d  <=>  px <= ceil(r/d) - 1
      const int64_t q = r / d - ((r % d != 0 && r < 0) ? 1 : 0);  // floor(r/d)
      const int64_t last = (r % d == 0) ? q - 1 : q;
      hi = std::min(hi, last);
    } else {
      // r + |d|*px > 0  <=>  px > -r/|d|  <=>  px >= floor(-r/|d|) + 1
      const int64_t nd = -d, nr = -r;
      const int64_t q = nr / nd - ((nr % nd != 0 && nr < 0) ? 1 : 0);
      lo = std::max(lo, q + 1);
    }
  }
  if (lo > hi) return false;
  xl = int(lo);
  xr = int(hi);
  return true;
}

bool cut_to_box(PrimitiveSetup& s, int x0, int y0, int x1, int y1) {
  s.tiny_cover = 0;  // its bits name pixels of the old box
  s.x0 = std::max(s.x0, x0);
  s.x1 = std::min(s.x1, x1);
  s.y0 = std::max(s.y0, y0);
  s.y1 = std::min(s.y1, y1);
  int kept = 0;
  for (int i = 0; i < s.num_edges; ++i) {
    const Edge& e = s.edge[i];
    // The value falls with px when dcdx > 0 and rises with py when dcdy > 0.
    const int64_t lowest = e.at(e.dcdx > 0 ? s.x1 : s.x0, e.dcdy > 0 ? s.y0 : s.y1);
    const int64_t highest = e.at(e.dcdx > 0 ? s.x0 : s.x1, e.dcdy > 0 ? s.y1 : s.y0);
    if (highest <= 0) return false;
    if (lowest <= 0) s.edge[kept++] = e;
  }
  s.num_edges = kept;
  return true;
}

void fill_run(const RasterKey& key, const DrawTarget& target, int row, int x0, int x1,
              float window_z, const std::array<float, 4>& rgba) {
  PrimitiveSetup s;
  s.num_edges = 0;
  s.x0 = std::max(x0, target.x0);
  s.x1 = std::min(x1, target.x1 - 1);
  s.y0 = s.y1 = row;
  if (s.x0 > s.x1 || row < target.y0 || row >= target.y1) return;
  s.z = {window_z, 0.0f, 0.0f};
  s.w = {1.0f, 0.0f, 0.0f};
  for (size_t c = 0; c < 4; ++c) s.color[c] = {rgba[c], 0.0f, 0.0f};
  // A box has no secondary colour of its own: with GL_COLOR_SUM unlit, the
  // sum adds the key's constant (the current secondary colour); otherwise
  // the quad's unwritten varying, zero.
  for (size_t c = 0; c < 3; ++c)
    s.spec[c] = {key.constant_spec ? key.constant_spec_rgb[c] : 0.0f, 0.0f, 0.0f};
  s.spec_constant = true;
  // Constant coordinates: no derivatives, so the level of detail is the
  // one llvmpipe computes for a constant (rho 0).
  if (key.texture)
    for_each_unit(key.texture->enabled, [&](size_t u) {
      const std::array<float, 4>& tc = key.constant_texcoords[u];
      s.tex[u][0] = {tc[0], 0.0f, 0.0f};
      s.tex[u][1] = {tc[1], 0.0f, 0.0f};
      s.tex[u][2] = {tc[3], 0.0f, 0.0f};
      s.tex[u][3] = {tc[2], 0.0f, 0.0f};  // r, read by 3D textures
    });
  fill_primitive(key, target, s);
}

FillFn fill_kernel(const RasterKey& key, const DrawTarget& target) {
  return pick_fill(key, key.depth_test ? target.fb->depth_bits() : 0);
}

void fill_primitive(const RasterKey& key, const DrawTarget& target, const PrimitiveSetup& s) {
  fill_kernel(key, target)(key, target, s);
}

}  // namespace fgl::raster
