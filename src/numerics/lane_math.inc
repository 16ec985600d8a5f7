// llvmpipe's polynomial, log2, exp2 and pow (lp_bld_arit.c), written once
// over the lane type `Lane` (float or F8, numerics/lanes.h) and included
// once per lane type with FGL_LANE_ATTR set (see lanes.h). Branches of the
// scalar code are selects here, with the same result in every lane.
// No include guard: meant to be included more than once.

// lp_build_polynomial: even and odd coefficients by Horner steps in x^2,
// then mad(odd, x, even); every mad is llvm.fmuladd.
template <bool kFused, size_t N>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane polynomial(Lane x, const float (&c)[N]) {
  const Lane x2 = x * x;
  Lane even = 0.0f, odd = 0.0f;
  bool have_even = false, have_odd = false;
  for (size_t i = N; i-- > 0;) {
    if (i % 2 == 0) {
      even = have_even ? mul_add<kFused>(x2, even, Lane(c[i])) : Lane(c[i]);
      have_even = true;
    } else {
      odd = have_odd ? mul_add<kFused>(x2, odd, Lane(c[i])) : Lane(c[i]);
      have_odd = true;
    }
  }
  return have_odd ? mul_add<kFused>(odd, x, even) : even;
}

// lp_build_log2_approx with edge cases (lp_build_log2_safe). Its edge masks
// are lp_build_cmp's unordered comparisons, selected inf, then -inf, then
// NaN: a NaN x matches all three and stays NaN.
template <bool kFused>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane log2_llvmpipe(Lane x) {
  static constexpr float kLog2Poly[] = {
      2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
      0.403343858251329912514f, 0.406718052498846252698f};
  const Lane logexp = exponent_field(x);
  const Lane mant = mantissa_1_2(x);
  const Lane y = (mant - Lane(1.0f)) / (mant + Lane(1.0f));
  const Lane z = y * y;
  Lane res = mul_add<kFused>(y, polynomial<kFused>(z, kLog2Poly), logexp);
  res = select(x >= Lane(INFINITY), Lane(INFINITY), res);
  res = select(x == Lane(0.0f), Lane(-INFINITY), res);
  return select((x < Lane(0.0f)) | (x != x), Lane(NAN), res);
}

// lp_build_exp2: clamp, split at floor, 2^i from the exponent bits times a
// polynomial in the fraction. A NaN stays NaN.
template <bool kFused>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane exp2_llvmpipe(Lane x) {
  static constexpr float kExp2Poly[] = {
      1.000000000000000000000f, 0.693153073200168932794f,  0.240153617044375388211f,
      0.0558263180532956664775f, 0.00898934009049466391101f, 0.00187757667519147912699f};
  Lane c = select(x < Lane(128.0f), x, Lane(128.0f));
  c = select(c > Lane(-126.99999f), c, Lane(-126.99999f));
  const Lane ipart = lane_floor(c);
  const Lane fpart = c - ipart;
  return select(x != x, x, pow2_of_int(ipart) * polynomial<kFused>(fpart, kExp2Poly));
}

// lp_build_pow: x == 0 ? 0 : exp2(log2(x) * y). Verified (mesa-reference.md).
// The x == 0 test is lp_build_cmp's unordered one: a NaN x gives 0 too (a
// NaN spot direction makes the spot factor 0, not NaN).
template <bool kFused>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane pow_llvmpipe(Lane x, Lane y) {
  const Lane p = exp2_llvmpipe<kFused>(log2_llvmpipe<kFused>(x) * y);
  return select((x == Lane(0.0f)) | (x != x), Lane(0.0f), p);
}
