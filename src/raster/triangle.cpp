// Triangle setup (lp_setup_tri.c, lp_state_setup.c).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <emmintrin.h>

#include "numerics/numerics.h"
#include "raster/depth_bounds.h"
#include "raster/setup.h"

namespace fgl::raster {

namespace {

// Vertex positions snapped to 8 sub-pixel bits (calc_fixed_position).
struct FixedTriangle {
  int32_t x[3], y[3];
  int64_t area() const {
    const int64_t dx01 = int64_t(x[0]) - x[1], dy01 = int64_t(y[0]) - y[1];
    const int64_t dx20 = int64_t(x[2]) - x[0], dy20 = int64_t(y[2]) - y[0];
    return dx01 * dy20 - dx20 * dy01;
  }
};

FixedTriangle snap(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2) {
  FixedTriangle t;
  const RasterVertex* v[3] = {&v0, &v1, &v2};
  for (int i = 0; i < 3; ++i) {
    t.x[i] = numerics::snap_to_fixed(v[i]->x);
    t.y[i] = numerics::snap_to_fixed(v[i]->y);
  }
  return t;
}

// Bounding box in pixels (do_triangle_ccw): x inclusive/exclusive as
// written there; the bottom-edge rule shifts y by one sub-pixel step.
bool bounding_box(const FixedTriangle& t, const DrawTarget& target, PrimitiveSetup& s) {
  const int32_t min_x = std::min({t.x[0], t.x[1], t.x[2]});
  const int32_t max_x = std::max({t.x[0], t.x[1], t.x[2]});
  const int32_t min_y = std::min({t.y[0], t.y[1], t.y[2]});
  const int32_t max_y = std::max({t.y[0], t.y[1], t.y[2]});
  s.x0 = std::max(min_x >> numerics::kSubpixelBits, target.x0);
  s.x1 = std::min((max_x - 1) >> numerics::kSubpixelBits, target.x1 - 1);
  s.y0 = std::max((min_y + 1) >> numerics::kSubpixelBits, target.y0);
  s.y1 = std::min(max_y >> numerics::kSubpixelBits, target.y1 - 1);
  return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// lp_do_offset_tri: the depth slopes from the cross product of the edge
// vectors, max(|dz/dx|, |dz/dy|) * factor + units, all float, unfused; an
// unordered compare picks dz/dx when either slope is NaN.
float polygon_offset(const RasterKey& key, const PlaneBasis& b, const RasterVertex& v0,
                     const RasterVertex& v1, const RasterVertex& v2) {
  const float dz01 = v0.z - v1.z, dz20 = v2.z - v0.z;
  const float p0 = dz20 * b.dy01, p1 = b.dx20 * dz01, p2 = b.dy20 * dz01, p3 = dz20 * b.dx01;
  const float dzdx = std::fabs((p0 - p2) * b.ooa);
  const float dzdy = std::fabs((p1 - p3) * b.ooa);
  const float max_slope = !(dzdx <= dzdy) ? dzdx : dzdy;
  return key.offset_units + max_slope * key.offset_scale;
}

// The attribute planes, depth first: false, with the others not made, when
// `bounds` shows the depth test hides the triangle.
bool setup_planes(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                  const RasterVertex& v1, const RasterVertex& v2, PrimitiveSetup& s,
                  DepthBounds* bounds) {
  const PlaneBasis b = plane_basis(v0, v1, v2);
  s.z = make_plane(b, v0.z, v1.z, v2.z);
  if (key.polygon_offset) s.z_offset = polygon_offset(key, b, v0, v1, v2);
  if (bounds && bounds->hides(key, *target.fb, s)) return false;
  s.w = make_plane(b, v0.oow, v1.oow, v2.oow);
  // Perspective correction: premultiply by 1/w (apply_perspective_corr);
  // the fast mode's affine planes take the values as they are. Where every
  // vertex has 1/w = 1 (no projection, or glOrtho) the 1/w plane is exactly
  // 1 at every pixel and the premultiplied planes are the values, so the
  // exact kernels may skip the division too: the same bits.
  s.affine = key.affine || (s.w.dadx == 0.0f && s.w.dady == 0.0f && s.w.a0 == 1.0f);
  const float w0 = key.affine ? 1.0f : v0.oow, w1 = key.affine ? 1.0f : v1.oow,
              w2 = key.affine ? 1.0f : v2.oow;
  if (key.fog_mode != kFogNone) s.fog = make_plane(b, v0.fog * w0, v1.fog * w1, v2.fog * w2);
  if (key.texture) {
    constexpr size_t kComponent[4] = {0, 1, 3, 2};  // s, t, q, r
    for_each_unit(key.texture->enabled, [&](size_t u) {
      for (size_t i = 0; i < (key.texture->unit[u].reads_r() ? 4u : 3u); ++i) {
        const size_t k = kComponent[i];
        s.tex[u][i] = make_plane(b, v0.texcoord(u)[k] * w0, v1.texcoord(u)[k] * w1,
                                 v2.texcoord(u)[k] * w2);
      }
    });
  }
  setup_color_planes(key, v2, s, [&](std::array<float, 4> RasterVertex::*attr, int c) {
    return make_plane(b, (v0.*attr)[size_t(c)] * w0, (v1.*attr)[size_t(c)] * w1,
                      (v2.*attr)[size_t(c)] * w2);
  });
  return true;
}

}  // namespace

PlaneBasis plane_basis(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2) {
  const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y;
  const float dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  return {dx01,        dy01,        dx20,        dy20,        ooa,        dx01 * ooa,
          dy01 * ooa,  dx20 * ooa,  dy20 * ooa,  v0.x - 0.5f, v0.y - 0.5f};
}

Plane make_plane(const PlaneBasis& b, float a0, float a1, float a2) {
  const float da01 = a0 - a1;
  const float da20 = a2 - a0;
  Plane p;
  p.dadx = da01 * b.dy20_ooa - da20 * b.dy01_ooa;
  p.dady = da20 * b.dx01_ooa - da01 * b.dx20_ooa;
  p.a0 = a0 - (p.dadx * b.x0_center + p.dady * b.y0_center);
  return p;
}

bool setup_triangle(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                    const RasterVertex& v1, const RasterVertex& v2, PrimitiveSetup& s,
                    const RasterVertex* (&order)[3]) {
  if (!representable(v0) || !representable(v1) || !representable(v2)) return false;
  FixedTriangle t = snap(v0, v1, v2);
  const int64_t area = t.area();
  if (area == 0) return false;
  // llvmpipe's "ccw" is a positive fixed-point area in y-down space.
  const bool front = (area > 0) == key.ccw_is_front;
  if (front ? !key.draw_front : !key.draw_back) return false;

  // Clockwise triangles are drawn as (v1, v0, v2): v2 stays provoking.
  order[0] = &v0;
  order[1] = &v1;
  order[2] = &v2;
  if (area < 0) {
    std::swap(order[0], order[1]);
    std::swap(t.x[0], t.x[1]);
    std::swap(t.y[0], t.y[1]);
  }
  s.face = front ? 0 : 1;
  if (!bounding_box(t, target, s)) return false;
  setup_edges<3>(t.x, t.y, s);
  return true;
}

// The covered pixel centres of a tiny box (see PrimitiveSetup::tiny_cover),
// by the edge test of row_span, four pixels of a row at a time: each edge's
// value at the box's first pixel stepped across and down, in 32 bits when
// no value in the box needs more (always, for triangles this small), else
// pixel by pixel in 64.
uint32_t tiny_box_coverage(const PrimitiveSetup& s) {
  const int64_t w = s.x1 - s.x0, h = s.y1 - s.y0;  // the last pixel's offsets
  __m128i row[3], down[3];
  for (int i = 0; i < 3; ++i) {
    const Edge& e = s.edge[i];
    const int64_t v = e.at(s.x0, s.y0);
    const int64_t dx = -e.dcdx * numerics::kSubpixelOne, dy = e.dcdy * numerics::kSubpixelOne;
    if (std::abs(v) + std::abs(dx) * 3 + std::abs(dy) * h > INT32_MAX) {
      uint32_t mask = 0;
      for (int py = 0; py <= h; ++py)
        for (int px = 0; px <= w; ++px) {
          bool inside = true;
          for (int j = 0; j < 3 && inside; ++j) inside = s.edge[j].at(s.x0 + px, s.y0 + py) > 0;
          if (inside) mask |= 1u << (py * kTinyBoxSide + px);
        }
      return mask;
    }
    row[i] = _mm_setr_epi32(int32_t(v), int32_t(v + dx), int32_t(v + 2 * dx), int32_t(v + 3 * dx));
    down[i] = _mm_set1_epi32(int32_t(dy));
  }
  const int columns = (1 << (w + 1)) - 1;  // the box's lanes of a row
  const __m128i zero = _mm_setzero_si128();
  uint32_t mask = 0;
  for (int py = 0; py <= h; ++py) {
    const __m128i inside = _mm_and_si128(
        _mm_and_si128(_mm_cmpgt_epi32(row[0], zero), _mm_cmpgt_epi32(row[1], zero)),
        _mm_cmpgt_epi32(row[2], zero));
    mask |= uint32_t(_mm_movemask_ps(_mm_castsi128_ps(inside)) & columns) << (py * kTinyBoxSide);
    for (int i = 0; i < 3; ++i) row[i] = _mm_add_epi32(row[i], down[i]);
  }
  return mask;
}

bool prepare_triangle(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                      const RasterVertex& v1, const RasterVertex& v2, PrimitiveSetup& s,
                      DepthBounds* bounds) {
  const RasterVertex* order[3];
  if (!setup_triangle(key, target, v0, v1, v2, s, order)) return false;
  if (s.x1 - s.x0 < kTinyBoxSide && s.y1 - s.y0 < kTinyBoxSide) {
    s.tiny_cover = tiny_box_coverage(s);
    if (s.tiny_cover == 0) return false;
  }
  return setup_planes(key, target, *order[0], *order[1], *order[2], s, bounds);
}

void draw_triangle(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                   const RasterVertex& v1, const RasterVertex& v2) {
  PrimitiveSetup s;
  if (prepare_triangle(key, target, v0, v1, v2, s)) fill_primitive(key, target, s);
}

}  // namespace fgl::raster
