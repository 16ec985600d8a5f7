// The arithmetic that must match Mesa's OSMesa (llvmpipe) to the bit.
// Every function here cites the reference fact (docs/mesa-reference.md, or
// the Mesa 22.3.6 source file) it reproduces. Nothing else in FixedGL may
// round, convert or fuse on its own.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
// GCC 12's AVX-512 headers make their "undefined" vectors by
// self-initialisation, which -Wmaybe-uninitialized (or, where the value
// plainly flows into the result, -Wuninitialized) reports wherever they are
// inlined (GCC bug 105593, fixed in 13).
// Clang (the TSan build) has no such warning, and would warn about the name.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#else
#include <immintrin.h>
#endif

namespace fgl::numerics {

// llvmpipe fuses `llvm.fmuladd` into an FMA exactly when the CPU has FMA
// (u_cpu_detect.c: has_fma needs AVX too). Decided once per process.
bool cpu_has_fma();

// FIXEDGL_PRECISION, read once per process: `exact` (the default) is
// llvmpipe's arithmetic to the bit; `fast` interpolates colours and fog
// across triangles without perspective correction, which saves the
// per-pixel division by the interpolated 1/w (bench/ measures its error).
enum class Precision { kExact, kFast };
Precision precision();

// The fused kernels are compiled for FMA (and the AVX it comes with) so that
// mul_add<true> is one vfmadd instead of a call into libm's fmaf; they run
// only when cpu_has_fma(). The kernel bodies are FGL_ALWAYS_INLINE templates
// instantiated twice, inside an FGL_FMA_KERNEL wrapper and a plain one, so
// the unfused path keeps running on CPUs without AVX. -ffp-contract=off
// still keeps the compiler from fusing anything mul_add does not.
#define FGL_FMA_KERNEL __attribute__((target("avx2,fma")))
#define FGL_ALWAYS_INLINE __attribute__((always_inline)) inline

// Sixteen-lane fill kernels (AVX-512 F, BW, DQ and VL, which include AVX2 and
// FMA). Lane width changes no result: every lane does the eight-lane
// kernel's operations, so this is a speed choice only, made once per
// process: cpu_has_avx512() is false without the CPU's and the OS's support
// (XCR0 saving the opmask and ZMM state), or with FIXEDGL_AVX512=0, which
// the tests use to run the eight-lane kernels on the same machine.
#define FGL_AVX512_KERNEL __attribute__((target("avx2,fma,avx512f,avx512bw,avx512dq,avx512vl")))
bool cpu_has_avx512();

// a*b + c, fused when kFused (the reference's fmuladd on FMA CPUs), else two
// rounded operations. Templated so the hot kernels carry no run-time test.
template <bool kFused>
FGL_ALWAYS_INLINE float mul_add(float a, float b, float c) {
  if constexpr (kFused)
    return __builtin_fmaf(a, b, c);
  else
    return a * b + c;
}

// Round to nearest, ties to even, as SSE's cvtps2dq does; out-of-range and
// NaN give INT32_MIN exactly like the instruction (lp_setup_tri.c snapping,
// lp_bld_conv.c colour conversion).
inline int32_t round_even_to_int(float x) { return _mm_cvtss_si32(_mm_set_ss(x)); }

// C's (int) cast of a float as x86 compiles it (cvttss2si): truncation, and
// INT32_MIN for NaN and out-of-range values, where C++ leaves the cast
// undefined. Mesa's (GLint) casts of floats compile to this.
inline int32_t truncate_to_int(float x) { return _mm_cvtt_ss2si(_mm_set_ss(x)); }

// C's (unsigned) cast of a float or double as x86-64 compiles it: the
// 64-bit truncating conversion (INT64_MIN for NaN and out of range), then
// the low 32 bits, so -3.0f gives 0xfffffffd (Mesa's (GLuint) casts).
inline uint32_t truncate_to_uint(float x) { return uint32_t(uint64_t(_mm_cvttss_si64(_mm_set_ss(x)))); }
inline uint32_t truncate_to_uint(double x) { return uint32_t(uint64_t(_mm_cvttsd_si64(_mm_set_sd(x)))); }

// util_iround as Mesa builds it on x86-64: +-0.5 added in float, then the
// truncating conversion. Line and point setup round with it
// (lp_setup_line.c, lp_setup_point.c).
inline int32_t round_half_away_to_int(float x) {
  return truncate_to_int(x >= 0.0f ? x + 0.5f : x - 0.5f);
}

// Mesa's IROUND, as in _mesa_PixelStoref and glGetIntegerv of float state:
// (int) lroundf(x) with glibc on x86-64: half away from
// zero to a 64-bit long (LONG_MIN for NaN and beyond 2^63), then the low 32
// bits. So 5e9 arrives as 705032704, NaN and infinities as 0 (measured
// against libOSMesa). A plain cast would be undefined there.
inline int32_t lround_to_int(float x) {
  const bool in_range = std::fabs(x) < 9.2233720368547758e18f;  // false for NaN
  const int64_t l = in_range ? int64_t(std::round(x)) : INT64_MIN;
  return int32_t(uint32_t(uint64_t(l)));
}

// Denormals are zero (DAZ) and results flush to zero (FTZ) while a draw
// runs: draw_vbo (draw_pt.c) and llvmpipe's rasterizer threads (lp_rast.c)
// both call util_fpstate_set_denorms_to_zero. State validation before the
// draw (matrices, lighting constants) keeps the caller's mode.
class DenormalsAreZero {
 public:
  DenormalsAreZero() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
  ~DenormalsAreZero() { _mm_setcsr(saved_); }
  DenormalsAreZero(const DenormalsAreZero&) = delete;
  DenormalsAreZero& operator=(const DenormalsAreZero&) = delete;

 private:
  unsigned saved_;
};

// 8 sub-pixel bits: X = round_even((x - 0.5) * 256) (calc_fixed_position,
// pixel_offset 0.5 for GL's half-pixel centres).
constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;
inline int32_t snap_to_fixed(float window_coord) {
  return round_even_to_int((window_coord - 0.5f) * float(kSubpixelOne));
}
// Lines' and points' subpixel_snap: no centre offset, ties away from zero.
inline int32_t subpixel_snap(float a) { return round_half_away_to_int(float(kSubpixelOne) * a); }

// The clamps are written with maxss/minss, whose result is the second
// operand when the first is NaN (or both are zeros): x > 0 ? x : 0 and
// x < 1 ? x : 1 exactly, without the branches a compiler may emit for them.
inline float clamp01(float x) {
  // max then min, in this order, so NaN becomes 0: the colour outputs' clamp
  // (lp_build_clamp_zero_one_nanzero).
  const __m128 lo = _mm_max_ss(_mm_set_ss(x), _mm_setzero_ps());
  return _mm_cvtss_f32(_mm_min_ss(lo, _mm_set_ss(1.0f)));
}

// lp_build_clamp(x, 0, 1) itself: min first, then max, so NaN becomes 1.
// llvmpipe clamps fragment depth (restrict_depth_values), the alpha test's
// operands and the vertex colours this way.
inline float clamp01_nan_to_one(float x) {
  const __m128 hi = _mm_min_ss(_mm_set_ss(x), _mm_set_ss(1.0f));
  return _mm_cvtss_f32(_mm_max_ss(hi, _mm_setzero_ps()));
}

// clamp01_nan_to_one of four floats.
inline void clamp01_nan_to_one4(const float* in, float* out) {
  const __m128 hi = _mm_min_ps(_mm_loadu_ps(in), _mm_set1_ps(1.0f));
  _mm_storeu_ps(out, _mm_max_ps(hi, _mm_setzero_ps()));
}

// Fragment colour to UNORM8: round_even(clamp(c) * 255) (lp_bld_conv.c,
// verified in mesa-reference.md).
inline uint8_t float_to_unorm8(float c) {
  return uint8_t(round_even_to_int(clamp01(c) * 255.0f));
}

// Clear colours are packed on the CPU by util_pack_color -> float_to_ubyte
// (u_math.h): the "add 32768" trick, which differs from float_to_unorm8 in
// rare ties.
inline uint8_t clear_float_to_ubyte(float f) {
  if (!(f > 0.0f)) return 0;
  if (f >= 1.0f) return 255;
  float t = f * (255.0f / 256.0f) + 32768.0f;
  uint32_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  return uint8_t(bits);
}

// Window z to depth-buffer values (lp_bld_depth.c; verified Z16 and Z24).
inline uint32_t float_to_z24(float z) {
  return uint32_t(round_even_to_int(z * 16777215.0f));
}
inline uint32_t float_to_z16(float z) {
  float t = z * (65535.0f / 65536.0f) + 128.0f;
  uint32_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  return bits & 0xffffu;
}

// Clear depth values are packed on the CPU in double (u_pack_color.h
// util_pack_z).
inline uint32_t clear_depth_z24(double z) {
  if (z <= 0.0) return 0;
  if (z >= 1.0) return 0xffffff;
  return uint32_t(std::lrint(z * 0xffffff));
}
inline uint32_t clear_depth_z16(double z) {
  if (z <= 0.0) return 0;
  if (z >= 1.0) return 0xffff;
  return uint32_t(std::lrint(z * 0xffff));
}

// GL integer colour/normal components to float, as Mesa's macros.h does it
// (GL 1.x signed conversion (2c+1)/(2^b-1)).
inline float ubyte_to_float(uint8_t u) { return float(u) / 255.0f; }  // color table i/255.0F
inline float byte_to_float(int8_t b) { return (2.0f * float(b) + 1.0f) * (1.0f / 255.0f); }
inline float ushort_to_float(uint16_t s) { return float(s) * (1.0f / 65535.0f); }
// lp_build_unsigned_norm_to_float for an n-bit unorm texel: one multiply by
// the float reciprocal up to 24 bits; 32-bit texels keep their top 23 bits
// (the mantissa trick). Texture fetches only: vertex arrays convert 32-bit
// channels in double.
inline float unorm_texel_to_float(uint32_t x, int bits) {
  if (bits <= 24) return float(x) * float(1.0 / double((1u << bits) - 1));
  const uint32_t u = (x >> 9) | 0x3f800000u;
  float f;
  std::memcpy(&f, &u, 4);
  return (f - 1.0f) * float(double(1u << 23) / double((1u << 23) - 1));
}
inline float short_to_float(int16_t s) { return (2.0f * float(s) + 1.0f) * (1.0f / 65535.0f); }
inline float uint_to_float(uint32_t u) { return float(double(u) * (1.0f / 4294967295.0)); }
inline float int_to_float(int32_t i) {
  return float(double(2.0f * float(i) + 1.0f) * (1.0f / 4294967294.0));
}

// A colour buffer's byte as Mesa's format unpacking reads it
// (_mesa_unorm_to_float): times the float reciprocal, not a division.
inline float unorm8_to_float(uint8_t u) { return float(u) * (1.0f / 255.0f); }

// ---- The accumulation buffer (main/accum.c on a GL_RGBA16_SNORM buffer
// the CPU reads and writes).

// accum.c's (GLshort) casts of floats, as x86-64 compiles them: the
// truncating 32-bit conversion (INT32_MIN for NaN and values beyond 2^31),
// then the low 16 bits, so out-of-range values wrap instead of saturating.
inline int16_t truncate_to_short(float x) { return int16_t(uint16_t(truncate_to_int(x))); }

// The sums accum.c stores into GLshort (acc += incr): int arithmetic, the
// low 16 bits kept.
inline int16_t wrap_to_short(int32_t x) { return int16_t(uint16_t(uint32_t(x))); }

// FLOAT_TO_SHORT (macros.h), which packs glClearAccum's value (already
// clamped to [-1, 1]): ((int)(65535 * x) - 1) / 2, C's division truncating.
inline int16_t clear_accum_to_short(float x) {
  return int16_t((truncate_to_int(65535.0f * x) - 1) / 2);
}

}  // namespace fgl::numerics

namespace fgl::numerics {

// ---- Shader arithmetic of the fixed-function vertex program (NIR on
// llvmpipe). Plain float operations, never fused (lower_ffma32), except
// inside llvmpipe's own pow polynomial.

// fdot3 as llvmpipe lowers it: summed from the last component
// (nir_lower_alu_width.c), (a.z*b.z + a.y*b.y) + a.x*b.x. Verified.
inline float dot3_reversed(const float* a, const float* b) {
  return (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0];
}

// RSQ: frsq(|x|), lowered by lp_build_rsqrt to 1/sqrt(x) (two roundings).
inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }

// The scalar lane helpers lane_math.inc calls (numerics/lanes.h has the
// eight-lane ones).
inline float select(bool m, float a, float b) { return m ? a : b; }
inline float lane_sqrt(float x) { return std::sqrt(x); }
inline float lane_abs(float x) { return std::fabs(x); }
inline float lane_floor(float x) { return std::floor(x); }

// The exponent field of x minus the bias, as a float (lp_build_extract_exponent).
inline float exponent_field(float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  return float(int32_t((bits & 0x7f800000u) >> 23) - 127);
}

// x's mantissa with the exponent of 1: a value in [1, 2) (lp_build_extract_mantissa).
inline float mantissa_1_2(float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  bits = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &bits, 4);
  return m;
}

// 2^i for an integral i in [-127, 128], built from the exponent bits.
inline float pow2_of_int(float i) {
  const uint32_t bits = uint32_t(int32_t(i) + 127) << 23;
  float p;
  std::memcpy(&p, &bits, 4);
  return p;
}

// polynomial, log2_llvmpipe, exp2_llvmpipe and pow_llvmpipe for float.
using Lane = float;
#define FGL_LANE_ATTR
#include "numerics/lane_math.inc"
#undef FGL_LANE_ATTR

}  // namespace fgl::numerics

namespace fgl::numerics {

// FLOAT_TO_INT for colour queries: (GLint)(2147483647.0 * f); out of range,
// x86's conversion gives INT_MIN.
inline int32_t float_to_int_color(float f) {
  const double d = 2147483647.0 * double(f);
  return (d >= -2147483648.0 && d < 2147483648.0) ? int32_t(d) : INT32_MIN;
}

}  // namespace fgl::numerics
