// The wide fill kernel, written once over a lane set `L` (fragment.cpp's
// Lanes8 for AVX2, Lanes16 for AVX-512): the per-pixel arithmetic of the
// scalar loop, lane by lane (vfmadd for fmuladd, vdivps for 1/w, vcvtps2dq
// for the round-to-even conversions, max-then-min and min-then-max for the
// two clamps), so every lane width gives the scalar loop's bits. It covers
// the common case: no stencil, blending, logic op, fog, stipple or alpha
// test, depth off or 24-bit. Buffers are touched only through masked loads
// and stores, so a chunk may hang over the primitive's box and the
// framebuffer's edge. Included once per lane set with FGL_LANE_ATTR set to
// its target attribute (see numerics/lanes.h). No include guard.

using F = typename L::F;
using I = typename L::I;
using Mask = typename L::Mask;

FGL_LANE_ATTR FGL_ALWAYS_INLINE F eval(const Plane& p, F fx, F fy) {
  return L::fmadd(L::splat(p.dady), fy, L::fmadd(L::splat(p.dadx), fx, L::splat(p.a0)));
}

// round_even(clamp01(v) * 255): NaN becomes 0 (maxps returns its second operand).
FGL_LANE_ATTR FGL_ALWAYS_INLINE I unorm8(F v) {
  return L::round(L::mul(L::min(L::max(v, L::splat(0.0f)), L::splat(1.0f)), L::splat(255.0f)));
}

// px + lane as floats.
FGL_LANE_ATTR FGL_ALWAYS_INLINE F pixel_x(int px) {
  return L::to_float(L::add(L::splat_int(px), L::index()));
}

// One attribute at the chunk's fragments from its plane, times w unless affine.
template <bool kAffine>
FGL_LANE_ATTR FGL_ALWAYS_INLINE F perspective(const Plane& p, F fx, F fy, F w) {
  if constexpr (kAffine)
    return eval(p, fx, fy);
  else
    return L::mul(eval(p, fx, fy), w);
}

// The interpolated colour of the chunk's fragments: the planes, divided by
// the interpolated 1/w unless they are affine (then that 1/w is 1 or ignored).
template <bool kSpec, bool kAffine>
FGL_LANE_ATTR FGL_ALWAYS_INLINE I interpolate(const PrimitiveSetup& s, F fx, F fy) {
  F w = L::splat(1.0f);
  if constexpr (!kAffine) w = L::div(w, eval(s.w, fx, fy));
  I channel[4];
#pragma GCC unroll 4
  for (int c = 0; c < 4; ++c) {
    F v = perspective<kAffine>(s.color[c], fx, fy, w);
    if constexpr (kSpec) {
      if (c < 3)
        v = L::add(v, s.spec_constant ? L::splat(s.spec[c].a0)
                                      : perspective<kAffine>(s.spec[c], fx, fy, w));
    }
    channel[c] = unorm8(v);
  }
  // Combined as a tree, not a chain: the four conversions finish together.
  return L::or_(L::or_(channel[0], L::template shl<8>(channel[1])),
                L::or_(L::template shl<16>(channel[2]), L::template shl<24>(channel[3])));
}

// The colour of the chunk's fragments: the flat one, or the interpolated one.
template <bool kFlat, bool kSpec>
FGL_LANE_ATTR FGL_ALWAYS_INLINE I shade(const PrimitiveSetup& s, F fx, F fy, uint32_t flat_rgba) {
  if constexpr (kFlat)
    return L::splat_int(int(flat_rgba));
  else
    return s.affine ? interpolate<kSpec, true>(s, fx, fy) : interpolate<kSpec, false>(s, fx, fy);
}

// The per-draw constants of the kernel and its one step: the depth test,
// the colour and the write of the covered lanes of the chunk of pixels from
// framebuffer index idx (pixel px of row fy).
template <bool kFlat, bool kSpec, int kDepthBits>
struct WideSpan {
  const PrimitiveSetup& s;
  Framebuffer& fb;
  uint32_t* colors;  // the one colour buffer written
  uint32_t flat_rgba;
  // The key's per-fragment state, copied so that the compiler need not
  // reload it after every store into the buffers.
  GLenum depth_func;
  bool depth_write;
  uint32_t color_write_mask;
  bool counting;  // an occlusion query is active
  uint64_t passed = 0;

  WideSpan(const RasterKey& key, const PrimitiveSetup& setup, Framebuffer& framebuffer,
           uint32_t* color_buffer, uint32_t flat, bool count)
      : s(setup), fb(framebuffer), colors(color_buffer), flat_rgba(flat),
        depth_func(key.depth_func), depth_write(key.depth_write),
        color_write_mask(key.color_write_mask), counting(count) {}

  // fx: the chunk's pixels' x as floats (px + lane).
  FGL_LANE_ATTR FGL_ALWAYS_INLINE void chunk(size_t idx, F fx, F fy, Mask cover) {
    Mask pass = cover;
    if constexpr (kDepthBits == 24) {
      // clamp01_nan_to_one
      const F z = L::max(L::min(L::add(eval(s.z, fx, fy), L::splat(s.z_offset)), L::splat(1.0f)),
                         L::splat(0.0f));
      const I frag = L::round(L::mul(z, L::splat(16777215.0f)));
      uint32_t* depth = &fb.depth32[idx];
      const I stored = L::load(depth, cover);
      const I stored_z = L::and_(stored, L::splat_int(0xffffff));
      pass = L::both(cover, L::depth_passes(depth_func, frag, stored_z));
      if (L::none(pass)) return;
      if (depth_write)
        L::store(depth, pass, L::or_(L::and_(stored, L::splat_int(int(0xff000000u))), frag));
    }
    if (counting) passed += uint64_t(L::count(pass));
    I rgba = shade<kFlat, kSpec>(s, fx, fy, flat_rgba);
    uint32_t* color = &colors[idx];
    if (color_write_mask != 0xffffffffu) {
      // The written bits from rgba, the others from what is there.
      const I dst = L::load(color, pass);
      rgba = L::xor_(dst, L::and_(L::xor_(dst, rgba), L::splat_int(int(color_write_mask))));
    }
    L::store(color, pass, rgba);
  }
};

// A small primitive, chunk by chunk of its box with its edge functions.
template <int kEdges, class Span>
FGL_LANE_ATTR FGL_ALWAYS_INLINE bool fill_small(const PrimitiveSetup& s, size_t width,
                                                Span& span) {
  const int chunks = (s.x1 - s.x0) / L::kCount + 1;
  SmallEdges<kEdges> edges;
  if (s.x1 - s.x0 >= kSmallWidth || !edges.init(s, chunks, L::kCount)) return false;
  constexpr int kSlots = kEdges > 0 ? kEdges : 1;  // no zero-length arrays
  I row_value[kSlots], chunk_step[kSlots];
#pragma GCC unroll 4
  for (int i = 0; i < kEdges; ++i) {
    const I across = L::mullo(L::splat_int(edges.step_x[i]), L::index());
    row_value[i] = L::add(L::splat_int(edges.at_origin[i]), across);
    chunk_step[i] = L::splat_int(edges.step_x[i] * L::kCount);
  }
  const F first_fx = pixel_x(s.x0);
  // Only the last chunk of a row can reach past the box.
  const Mask last = L::lanes_within(s.x0 + (chunks - 1) * L::kCount, s.x0, s.x1);
  for (int py = s.y0; py <= s.y1; ++py) {
    const F fy = L::splat(float(py));
    const size_t row = size_t(py) * width;
    I value[kSlots];
#pragma GCC unroll 4
    for (int i = 0; i < kEdges; ++i) value[i] = row_value[i];
    F fx = first_fx;
    for (int k = 0, px = s.x0; k < chunks; ++k, px += L::kCount) {
      Mask cover = k + 1 < chunks ? L::all() : last;
#pragma GCC unroll 4
      for (int i = 0; i < kEdges; ++i) {
        cover = L::both(cover, L::positive(value[i]));
        value[i] = L::add(value[i], chunk_step[i]);
      }
      if (!L::none(cover)) span.chunk(row + size_t(px), fx, fy, cover);
      fx = L::add(fx, L::splat(float(L::kCount)));  // exact: pixel x stays below 2^24
    }
#pragma GCC unroll 4
    for (int i = 0; i < kEdges; ++i) row_value[i] = L::add(row_value[i], L::splat_int(edges.step_y[i]));
  }
  return true;
}

// The primitive's fragments; returns how many passed the depth test.
template <bool kFlat, bool kSpec, int kDepthBits>
FGL_LANE_ATTR uint64_t fill(const RasterKey& key, const PrimitiveSetup& s, Framebuffer& fb,
                            uint32_t* colors, uint32_t flat_rgba, bool counting) {
  WideSpan<kFlat, kSpec, kDepthBits> span(key, s, fb, colors, flat_rgba, counting);
  const size_t width = size_t(fb.width);
  const bool small = s.num_edges == 3   ? fill_small<3>(s, width, span)
                     : s.num_edges == 4 ? fill_small<4>(s, width, span)
                     : s.num_edges == 0 ? fill_small<0>(s, width, span)
                                        : false;
  if (small) return span.passed;
  for (int py = s.y0; py <= s.y1; ++py) {
    int xl, xr;
    if (!row_span(s, py, xl, xr)) continue;
    const F fy = L::splat(float(py));
    const size_t row = size_t(py) * width;
    F fx = pixel_x(xl);
    int px = xl;
    for (; px + L::kCount - 1 <= xr; px += L::kCount) {
      span.chunk(row + size_t(px), fx, fy, L::all());
      fx = L::add(fx, L::splat(float(L::kCount)));
    }
    if (px <= xr) span.chunk(row + size_t(px), fx, fy, L::lanes_within(px, xl, xr));
  }
  return span.passed;
}
