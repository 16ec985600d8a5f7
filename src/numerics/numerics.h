// The arithmetic that must match Mesa's OSMesa (llvmpipe) to the bit.
// Every function here cites the reference fact (docs/mesa-reference.md, or
// the Mesa 22.3.6 source file) it reproduces. Nothing else in FixedGL may
// round, convert or fuse on its own.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <immintrin.h>

namespace fgl::numerics {

// llvmpipe fuses `llvm.fmuladd` into an FMA exactly when the CPU has FMA
// (u_cpu_detect.c: has_fma needs AVX too). Decided once per process.
bool cpu_has_fma();

// a*b + c, fused when kFused (the reference's fmuladd on FMA CPUs), else two
// rounded operations. Templated so the hot kernels carry no run-time test.
template <bool kFused>
inline float mul_add(float a, float b, float c) {
  if constexpr (kFused)
    return __builtin_fmaf(a, b, c);
  else
    return a * b + c;
}

// Round to nearest, ties to even, as SSE's cvtps2dq does; out-of-range and
// NaN give INT32_MIN exactly like the instruction (lp_setup_tri.c snapping,
// lp_bld_conv.c colour conversion).
inline int32_t round_even_to_int(float x) { return _mm_cvtss_si32(_mm_set_ss(x)); }

// 8 sub-pixel bits: X = round_even((x - 0.5) * 256) (calc_fixed_position,
// pixel_offset 0.5 for GL's half-pixel centres).
constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;
inline int32_t snap_to_fixed(float window_coord) {
  return round_even_to_int((window_coord - 0.5f) * float(kSubpixelOne));
}

inline float clamp01(float x) {
  // max then min, in this order, so NaN becomes 0 (maxss returns its second
  // operand when the first is NaN): matches lp_build_clamp on x86.
  float lo = x > 0.0f ? x : 0.0f;
  return lo < 1.0f ? lo : 1.0f;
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
inline float short_to_float(int16_t s) { return (2.0f * float(s) + 1.0f) * (1.0f / 65535.0f); }
inline float uint_to_float(uint32_t u) { return float(double(u) * (1.0f / 4294967295.0)); }
inline float int_to_float(int32_t i) {
  return float(double(2.0f * float(i) + 1.0f) * (1.0f / 4294967294.0));
}

}  // namespace fgl::numerics
