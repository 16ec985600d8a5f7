// Line setup: llvmpipe's own aliased lines (lp_setup_line.c try_setup_line,
// the non-rectangular path GL takes without multisampling or GL_LINE_SMOOTH).
// A segment becomes a parallelogram, one pixel-width-multiple thick across
// its minor axis, whose two ends are moved by up to half a pixel so that the
// pixels they cover approximate GL's diamond-exit rule. Attributes vary only
// along the major axis. Every float step below is the reference's, unfused
// (Mesa's C is built without FMA), in its order.
#include <algorithm>
#include <cmath>

#include "numerics/numerics.h"
#include "raster/setup.h"

namespace fgl::raster {

namespace {

using numerics::subpixel_snap;
constexpr int kOne = numerics::kSubpixelOne;

// lp_setup_line.c's sign(): true for zero (of either sign) and positives.
bool sign(float x) { return x >= 0.0f; }

float fracf(float f) { return f - std::floor(f); }

// The parallelogram in 8-bit fixed point, corners in llvmpipe's order, and
// the direction the attribute gradients take: the segment's delta scaled by
// 1 + slope^2 along the major axis, zero across it ("the preferred
// wide-lines formula").
struct LineQuad {
  int32_t x[4], y[4];
  float plane_dx, plane_dy;
};

// Where a vertex sits inside its pixel, relative to the centre.
struct EndOffsets {
  float x1diff, y1diff, x2diff, y2diff;
};

EndOffsets end_offsets(const RasterVertex& v1, const RasterVertex& v2) {
  return {v1.x - std::floor(v1.x) - 0.5f, v1.y - std::floor(v1.y) - 0.5f,
          v2.x - std::floor(v2.x) - 0.5f, v2.y - std::floor(v2.y) - 0.5f};
}

// The segment as the quad is drawn: from `start` to `end` (the vertices,
// possibly swapped), each end moved along the line by its offsets.
struct MovedEnds {
  const RasterVertex* start;
  const RasterVertex* end;
  float start_x = 0, start_y = 0, end_x = 0, end_y = 0;
};

// The moved ends snapped, then pushed half the width either way across the
// minor axis.
LineQuad widen(const MovedEnds& e, bool x_major, int32_t half_width) {
  const int32_t xa = subpixel_snap(e.start->x + e.start_x - 0.5f);
  const int32_t xb = subpixel_snap(e.end->x + e.end_x - 0.5f);
  const int32_t ya = subpixel_snap(e.start->y + e.start_y - 0.5f);
  const int32_t yb = subpixel_snap(e.end->y + e.end_y - 0.5f);
  const int32_t wx = x_major ? 0 : half_width, wy = x_major ? half_width : 0;
  return {{xa - wx, xb - wx, xb + wx, xa + wx}, {ya - wy, yb - wy, yb + wy, ya + wy}, 0.0f, 0.0f};
}

// |dx| >= |dy|. The end tests are not the mirror image of the y-major ones
// (zero signs and one intersection bound differ), so each axis has its own.
LineQuad x_major_quad(const RasterVertex* v1, const RasterVertex* v2, float dx, float dy,
                      int32_t half_width) {
  const float dydx = dy / dx;
  EndOffsets d = end_offsets(*v1, *v2);
  if (d.y2diff == -0.5f && dy < 0) d.y2diff = 0.5f;

  bool draw_start;
  if (std::fabs(d.x1diff) + std::fabs(d.y1diff) < 0.5f)
    draw_start = true;
  else if (sign(d.x1diff) == sign(-dx))
    draw_start = false;
  else if (sign(-d.y1diff) != sign(dy))
    draw_start = true;
  else {
    const float yintersect = fracf(v1->y) + d.x1diff * dydx;
    draw_start = yintersect < 1.0f && yintersect > 0.0f;
  }
  bool draw_end;
  if (std::fabs(d.x2diff) + std::fabs(d.y2diff) < 0.5f)
    draw_end = false;
  else if (sign(d.x2diff) != sign(-dx))
    draw_end = false;
  else if (sign(-d.y2diff) == sign(dy))
    draw_end = true;
  else {
    const float yintersect = fracf(v2->y) + d.x2diff * dydx;
    draw_end = yintersect < 1.0f && yintersect > 0.0f;
  }
  // What the unmoved ends would draw; an end moves by half a pixel when that
  // disagrees with the diamond test.
  const bool will_draw_start = sign(-d.x1diff) != sign(dx);
  const bool will_draw_end = sign(d.x2diff) == sign(-dx) || d.x2diff == 0.0f;

  MovedEnds e{v1, v2};
  if (dx < 0) {  // v2 is right of v1: draw from v2
    std::swap(e.start, e.end);
    if (will_draw_start != draw_start) e.end_x = -d.x1diff - 0.5f;
    if (will_draw_end != draw_end) e.start_x = -d.x2diff - 0.5f;
  } else {
    if (will_draw_start != draw_start) e.start_x = -d.x1diff + 0.5f;
    if (will_draw_end != draw_end) e.end_x = -d.x2diff + 0.5f;
  }
  e.start_y = e.start_x * dydx;
  e.end_y = e.end_x * dydx;
  LineQuad q = widen(e, true, half_width);
  q.plane_dx = dx * (1.0f + dydx * dydx);
  q.plane_dy = 0.0f;
  return q;
}

LineQuad y_major_quad(const RasterVertex* v1, const RasterVertex* v2, float dx, float dy,
                      int32_t half_width) {
  const float dxdy = dx / dy;
  EndOffsets d = end_offsets(*v1, *v2);
  if (d.x2diff == -0.5f && dx < 0) d.x2diff = 0.5f;

  bool draw_start;
  if (std::fabs(d.x1diff) + std::fabs(d.y1diff) < 0.5f)
    draw_start = true;
  else if (sign(-d.y1diff) == sign(dy))
    draw_start = false;
  else if (sign(d.x1diff) != sign(-dx))
    draw_start = true;
  else {
    const float xintersect = fracf(v1->x) + d.y1diff * dxdy;
    draw_start = xintersect < 1.0f && xintersect > 0.0f;
  }
  bool draw_end;
  if (std::fabs(d.x2diff) + std::fabs(d.y2diff) < 0.5f)
    draw_end = false;
  else if (sign(-d.y2diff) != sign(dy))
    draw_end = false;
  else if (sign(d.x2diff) == sign(-dx))
    draw_end = true;
  else {
    const float xintersect = fracf(v2->x) + d.y2diff * dxdy;
    draw_end = xintersect < 1.0f && xintersect >= 0.0f;  // >= as the reference has it
  }
  const bool will_draw_start = sign(d.y1diff) == sign(dy);
  const bool will_draw_end = sign(-d.y2diff) == sign(dy) || d.y2diff == 0.0f;

  MovedEnds e{v1, v2};
  if (dy > 0) {  // v2 is above v1 (y down): draw from v2
    std::swap(e.start, e.end);
    if (will_draw_start != draw_start) e.end_y = -d.y1diff + 0.5f;
    if (will_draw_end != draw_end) e.start_y = -d.y2diff + 0.5f;
  } else {
    if (will_draw_start != draw_start) e.start_y = -d.y1diff - 0.5f;
    if (will_draw_end != draw_end) e.end_y = -d.y2diff - 0.5f;
  }
  e.start_x = e.start_y * dxdy;
  e.end_x = e.end_y * dxdy;
  LineQuad q = widen(e, false, half_width);
  q.plane_dx = 0.0f;
  q.plane_dy = dy * (1.0f + dxdy * dxdy);
  return q;
}

// The bounding box of the corners (try_setup_line, bottom-edge rule), cut to
// the target.
bool line_bounds(const LineQuad& q, const DrawTarget& target, PrimitiveSetup& s) {
  const int32_t min_x = std::min({q.x[0], q.x[1], q.x[2], q.x[3]});
  const int32_t max_x = std::max({q.x[0], q.x[1], q.x[2], q.x[3]});
  const int32_t min_y = std::min({q.y[0], q.y[1], q.y[2], q.y[3]});
  const int32_t max_y = std::max({q.y[0], q.y[1], q.y[2], q.y[3]});
  const int bits = numerics::kSubpixelBits;
  s.x0 = std::max((min_x + kOne - 1) >> bits, target.x0);
  s.x1 = std::min(((max_x + kOne - 1) >> bits) - 1, target.x1 - 1);
  s.y0 = std::max((min_y + kOne) >> bits, target.y0);
  s.y1 = std::min(((max_y + kOne) >> bits) - 1, target.y1 - 1);
  return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// Lines take the parallelogram's corners a little past the vertices (half a
// pixel and half the width); far inside the 32-bit sub-pixel range.
bool line_representable(const RasterVertex& v) {
  constexpr float kLimit = 4194304.0f;  // 2^22 pixels
  return std::fabs(v.x) < kLimit && std::fabs(v.y) < kLimit;
}

}  // namespace

void draw_line(const RasterKey& key, const DrawTarget& target, const RasterVertex& v1,
               const RasterVertex& v2, float width) {
  if (!line_representable(v1) || !line_representable(v2)) return;
  const float dx = v1.x - v2.x, dy = v1.y - v2.y;
  const float area = dx * dx + dy * dy;
  if (area == 0.0f) return;
  // MAX2(1.0, width), then "linewidth should be interpreted as integer".
  // The pipeline's clamp never passes NaN; were one to come, it would
  // survive MAX2 and round to garbage, so it draws nothing.
  const float w = 1.0f > width ? 1.0f : width;
  if (std::isnan(w)) return;
  const int32_t half_width = numerics::round_half_away_to_int(w) * kOne / 2;
  const LineQuad q = std::fabs(dx) >= std::fabs(dy) ? x_major_quad(&v1, &v2, dx, dy, half_width)
                                                    : y_major_quad(&v1, &v2, dx, dy, half_width);
  PrimitiveSetup s;
  if (!line_bounds(q, target, s)) return;
  setup_edges<4>(q.x, q.y, s);

  // linear_coef / perspective_coef: from the segment's own first vertex,
  // whichever end the quad was drawn from.
  const float ooa = 1.0f / area;
  auto linear = [&](float a1, float a2) -> Plane {
    const float da21 = a1 - a2;
    Plane p;
    p.dadx = da21 * q.plane_dx * ooa;
    p.dady = da21 * q.plane_dy * ooa;
    p.a0 = a1 - (p.dadx * (v1.x - 0.5f) + p.dady * (v1.y - 0.5f));
    return p;
  };
  s.z = linear(v1.z, v2.z);
  s.w = linear(v1.oow, v2.oow);
  if (key.fog_mode != kFogNone) s.fog = linear(v1.fog * v1.oow, v2.fog * v2.oow);
  if (key.texture) {
    constexpr size_t kComponent[4] = {0, 1, 3, 2};  // s, t, q, r
    for_each_unit(key.texture->enabled, [&](size_t u) {
      for (size_t i = 0; i < (key.texture->unit[u].reads_r() ? 4u : 3u); ++i)
        s.tex[u][i] = linear(v1.texcoord(u)[kComponent[i]] * v1.oow,
                             v2.texcoord(u)[kComponent[i]] * v2.oow);
    });
  }
  setup_color_planes(key, v2, s, [&](std::array<float, 4> RasterVertex::*attr, int c) {
    return linear((v1.*attr)[size_t(c)] * v1.oow, (v2.*attr)[size_t(c)] * v2.oow);
  });
  fill_primitive(key, target, s);
}

}  // namespace fgl::raster
