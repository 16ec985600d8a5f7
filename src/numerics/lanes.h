// Lane types for kernels written once over their float type F: `float`
// (one vertex) or F8 (eight vertices, AVX2). Each F8 operation is the float
// operation on every lane with the same IEEE rounding, so an eight-wide
// kernel gives the bits the scalar one gives (llvmpipe itself runs the
// vertex program eight vertices at a time).
//
// Comparisons give a mask M (bool, or M8) with C's NaN rules: <, >, <=, >=,
// == are false for NaN and != is true. select(m, a, b) is m ? a : b.
//
// The float helpers are in numerics.h. Kernels over F are written in .inc
// files included once per lane type with FGL_LANE_ATTR set to the target
// attribute their operations need (nothing for float, FGL_FMA_KERNEL for
// F8), the way Highway compiles one source per target: GCC will not inline
// AVX2 operations into a function without the attribute, and the float
// instantiations must run on any x86-64.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <immintrin.h>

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

}  // namespace fgl::numerics
