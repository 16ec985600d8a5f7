// Lane types for kernels written once over their float type F: `float`
// (one vertex), F8 (eight vertices, AVX2) or F16 (sixteen, AVX-512). Each
// F8 or F16 operation is the float operation on every lane with the same
// IEEE rounding, so a wide kernel gives the bits the scalar one gives
// (llvmpipe itself runs the vertex program eight vertices at a time).
//
// Comparisons give a mask M (bool, M8 or M16) with C's NaN rules: <, >, <=,
// >=, == are false for NaN and != is true. select(m, a, b) is m ? a : b.
//
// The float helpers are in numerics.h. Kernels over F are written in .inc
// files included once per lane type with FGL_LANE_ATTR set to the target
// attribute their operations need (nothing for float, FGL_FMA_KERNEL for
// F8, FGL_AVX512_KERNEL for F16), the way Highway compiles one source per
// target: GCC will not inline AVX2 operations into a function without the
// attribute, and the float instantiations must run on any x86-64.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "numerics/numerics.h"

namespace fgl::numerics {

// ---- eight lanes ----------------------------------------------------------

struct M8 {
  __m256 v;
};

struct F8 {
  __m256 v;
  F8() = default;  // trivial, so std::array of F8 needs no AVX code; {} zeroes it
  FGL_FMA_KERNEL FGL_ALWAYS_INLINE explicit F8(__m256 x) : v(x) {}
  // A uniform value in every lane.
  FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8(float x) : v(_mm256_set1_ps(x)) {}  // NOLINT: implicit
};

#define FGL_F8_BINARY(op, intrinsic)                                   \
  FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 operator op(F8 a, F8 b) {        \
    return F8(intrinsic(a.v, b.v));                                     \
  }
FGL_F8_BINARY(+, _mm256_add_ps)
FGL_F8_BINARY(-, _mm256_sub_ps)
FGL_F8_BINARY(*, _mm256_mul_ps)
FGL_F8_BINARY(/, _mm256_div_ps)
#undef FGL_F8_BINARY

FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 operator-(F8 a) {
  return F8(_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f)));
}

#define FGL_F8_COMPARE(op, predicate)                                  \
  FGL_FMA_KERNEL FGL_ALWAYS_INLINE M8 operator op(F8 a, F8 b) {        \
    return M8{_mm256_cmp_ps(a.v, b.v, predicate)};                      \
  }
FGL_F8_COMPARE(<, _CMP_LT_OQ)
FGL_F8_COMPARE(>, _CMP_GT_OQ)
FGL_F8_COMPARE(<=, _CMP_LE_OQ)
FGL_F8_COMPARE(>=, _CMP_GE_OQ)
FGL_F8_COMPARE(==, _CMP_EQ_OQ)
FGL_F8_COMPARE(!=, _CMP_NEQ_UQ)
#undef FGL_F8_COMPARE

FGL_FMA_KERNEL FGL_ALWAYS_INLINE M8 operator|(M8 a, M8 b) { return M8{_mm256_or_ps(a.v, b.v)}; }

FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 select(M8 m, F8 a, F8 b) {
  return F8(_mm256_blendv_ps(b.v, a.v, m.v));
}

template <bool kFused>
FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 mul_add(F8 a, F8 b, F8 c) {
  if constexpr (kFused)
    return F8(_mm256_fmadd_ps(a.v, b.v, c.v));
  else
    return a * b + c;
}

FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 lane_sqrt(F8 x) { return F8(_mm256_sqrt_ps(x.v)); }
FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 lane_abs(F8 x) {
  return F8(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), x.v));
}
FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 lane_floor(F8 x) { return F8(_mm256_floor_ps(x.v)); }

FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 exponent_field(F8 x) {
  const __m256i bits = _mm256_castps_si256(x.v);
  const __m256i e = _mm256_srli_epi32(_mm256_and_si256(bits, _mm256_set1_epi32(0x7f800000)), 23);
  return F8(_mm256_cvtepi32_ps(_mm256_sub_epi32(e, _mm256_set1_epi32(127))));
}

FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 mantissa_1_2(F8 x) {
  const __m256i bits = _mm256_castps_si256(x.v);
  const __m256i m = _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)),
                                    _mm256_set1_epi32(0x3f800000));
  return F8(_mm256_castsi256_ps(m));
}

FGL_FMA_KERNEL FGL_ALWAYS_INLINE F8 pow2_of_int(F8 i) {
  const __m256i e = _mm256_add_epi32(_mm256_cvttps_epi32(i.v), _mm256_set1_epi32(127));
  return F8(_mm256_castsi256_ps(_mm256_slli_epi32(e, 23)));
}

// ---- sixteen lanes (AVX-512 F and DQ; only where cpu_has_avx512) ---------

struct M16 {
  __mmask16 v;
};

struct F16 {
  __m512 v;
  F16() = default;
  FGL_AVX512_KERNEL FGL_ALWAYS_INLINE explicit F16(__m512 x) : v(x) {}
  FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16(float x) : v(_mm512_set1_ps(x)) {}  // NOLINT: implicit
};

#define FGL_F16_BINARY(op, intrinsic)                                  \
  FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 operator op(F16 a, F16 b) {  \
    return F16(intrinsic(a.v, b.v));                                    \
  }
FGL_F16_BINARY(+, _mm512_add_ps)
FGL_F16_BINARY(-, _mm512_sub_ps)
FGL_F16_BINARY(*, _mm512_mul_ps)
FGL_F16_BINARY(/, _mm512_div_ps)
#undef FGL_F16_BINARY

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 operator-(F16 a) {
  return F16(_mm512_xor_ps(a.v, _mm512_set1_ps(-0.0f)));
}

#define FGL_F16_COMPARE(op, predicate)                                 \
  FGL_AVX512_KERNEL FGL_ALWAYS_INLINE M16 operator op(F16 a, F16 b) {  \
    return M16{_mm512_cmp_ps_mask(a.v, b.v, predicate)};                \
  }
FGL_F16_COMPARE(<, _CMP_LT_OQ)
FGL_F16_COMPARE(>, _CMP_GT_OQ)
FGL_F16_COMPARE(<=, _CMP_LE_OQ)
FGL_F16_COMPARE(>=, _CMP_GE_OQ)
FGL_F16_COMPARE(==, _CMP_EQ_OQ)
FGL_F16_COMPARE(!=, _CMP_NEQ_UQ)
#undef FGL_F16_COMPARE

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE M16 operator|(M16 a, M16 b) {
  return M16{__mmask16(a.v | b.v)};
}

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 select(M16 m, F16 a, F16 b) {
  return F16(_mm512_mask_blend_ps(m.v, b.v, a.v));
}

template <bool kFused>
FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 mul_add(F16 a, F16 b, F16 c) {
  if constexpr (kFused)
    return F16(_mm512_fmadd_ps(a.v, b.v, c.v));
  else
    return a * b + c;
}

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 lane_sqrt(F16 x) { return F16(_mm512_sqrt_ps(x.v)); }
FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 lane_abs(F16 x) {
  return F16(_mm512_andnot_ps(_mm512_set1_ps(-0.0f), x.v));
}
FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 lane_floor(F16 x) { return F16(_mm512_floor_ps(x.v)); }

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 exponent_field(F16 x) {
  const __m512i bits = _mm512_castps_si512(x.v);
  const __m512i e = _mm512_srli_epi32(_mm512_and_si512(bits, _mm512_set1_epi32(0x7f800000)), 23);
  return F16(_mm512_cvtepi32_ps(_mm512_sub_epi32(e, _mm512_set1_epi32(127))));
}

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 mantissa_1_2(F16 x) {
  const __m512i bits = _mm512_castps_si512(x.v);
  const __m512i m = _mm512_or_si512(_mm512_and_si512(bits, _mm512_set1_epi32(0x007fffff)),
                                    _mm512_set1_epi32(0x3f800000));
  return F16(_mm512_castsi512_ps(m));
}

FGL_AVX512_KERNEL FGL_ALWAYS_INLINE F16 pow2_of_int(F16 i) {
  const __m512i e = _mm512_add_epi32(_mm512_cvttps_epi32(i.v), _mm512_set1_epi32(127));
  return F16(_mm512_castsi512_ps(_mm512_slli_epi32(e, 23)));
}

}  // namespace fgl::numerics
