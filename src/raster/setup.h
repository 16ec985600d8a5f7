// What primitive setup hands the fragment kernels: up to four edge
// functions that decide coverage and the attribute planes the kernels
// interpolate. Triangles (three edges), lines (four: llvmpipe draws them as
// parallelograms) and points (none: a box) all end in fill_primitive, so
// every primitive gets the same per-pixel arithmetic, as in llvmpipe, where
// all three are binned as lp_rast_triangle or lp_rast_rectangle.
#pragma once

#include <cmath>
#include <cstdint>

#include "numerics/numerics.h"
#include "raster/rasterizer.h"

namespace fgl::raster {

// One half-plane: a pixel centre (px, py) is inside when
// c - dcdx*256*px + dcdy*256*py > 0 (lp_setup_tri.c do_triangle_ccw with
// bottom_edge_rule; mesa-reference.md "Edge test", verified).
struct Edge {
  int64_t c, dcdx, dcdy;
  // That function at pixel (px, py): row_span solves it per row, the
  // eight-wide kernels step it lane by lane from one value.
  int64_t at(int64_t px, int64_t py) const {
    return c - dcdx * numerics::kSubpixelOne * px + dcdy * numerics::kSubpixelOne * py;
  }
};

// a(px, py) = a0 + dadx*px + dady*py, evaluated per pixel.
struct Plane {
  float a0, dadx, dady;
};

struct PrimitiveSetup {
  Edge edge[4];
  int num_edges = 0;
  int x0, y0, x1, y1;  // inclusive pixel bounds, already clipped to the target
  Plane z, w;          // w is the 1/w_clip plane
  float z_offset = 0;  // glPolygonOffset, added to the interpolated z
  Plane color[4];      // colour * (1/w) planes, or the flat colour in a0
  Plane spec[3];       // secondary colour, the same way
  bool spec_constant = false;  // spec[c].a0 is the secondary colour at every pixel
  Plane fog{0.0f, 0.0f, 0.0f};  // fog coordinate * (1/w)
  bool affine = false;  // the colour and fog planes hold the values, not value * (1/w)
  int face = 0;        // 0 front, 1 back: which stencil state applies
  // A triangle whose box is at most kTinyBoxSide pixels each way: bit
  // dy * kTinyBoxSide + dx set when pixel (x0 + dx, y0 + dy) is covered.
  // 0: not computed, the kernels scan the box with the edges.
  uint32_t tiny_cover = 0;
  // Each textured unit's s, t, q and (3D textures only) r * (1/w), with
  // key.texture only. Last, after the fields every primitive uses.
  Plane tex[kMaxTextureUnits][4];
};

constexpr int kTinyBoxSide = 4;

// The edges of the convex polygon (x[i], y[i]) in 8-bit fixed point, in
// llvmpipe's winding, with its fill convention: left edges, and bottom edges
// in GL's y-up sense, own the pixel centres they pass through.
template <int kVertices>
FGL_ALWAYS_INLINE void setup_edges(const int32_t* x, const int32_t* y, PrimitiveSetup& s) {
  s.num_edges = kVertices;
  for (int i = 0; i < kVertices; ++i) {
    const int j = i + 1 < kVertices ? i + 1 : 0;
    Edge& e = s.edge[i];
    e.dcdx = int64_t(y[i]) - y[j];
    e.dcdy = int64_t(x[i]) - x[j];
    e.c = e.dcdx * x[i] - e.dcdy * y[i];
    if (e.dcdx < 0 || (e.dcdx == 0 && e.dcdy < 0)) e.c++;
  }
}

// Window coordinates the 8-bit sub-pixel grid holds without overflow in the
// 64-bit edge arithmetic (2^23 pixels). Clipping keeps real geometry far
// inside; only NaN/Inf or absurd viewports reach past it.
inline bool representable(const RasterVertex& v) {
  constexpr float kLimit = 8388608.0f;
  return std::fabs(v.x) < kLimit && std::fabs(v.y) < kLimit;  // false for NaN too
}

// The colour planes every primitive shares: the key's constant colour (an
// unlit draw without a colour attribute), the provoking vertex's colour
// under flat shading (LP_INTERP_CONSTANT), otherwise the primitive's own
// interpolation, plane_of(&RasterVertex::color or ::spec, channel). The
// secondary colour only exists with GL_SEPARATE_SPECULAR_COLOR or
// GL_COLOR_SUM, where it may be the key's constant.
template <class PlaneOf>
void setup_color_planes(const RasterKey& key, const RasterVertex& provoking, PrimitiveSetup& s,
                        PlaneOf&& plane_of) {
  auto plane = [&](std::array<float, 4> RasterVertex::*attr, int c) -> Plane {
    if (key.flat) return {(provoking.*attr)[size_t(c)], 0.0f, 0.0f};
    return plane_of(attr, c);
  };
  for (int c = 0; c < 4; ++c)
    s.color[c] = key.constant_color ? Plane{key.constant_rgba[size_t(c)], 0.0f, 0.0f}
                                    : plane(&RasterVertex::color, c);
  if (key.separate_specular)
    for (int c = 0; c < 3; ++c)
      s.spec[c] = key.constant_spec ? Plane{key.constant_spec_rgb[size_t(c)], 0.0f, 0.0f}
                                    : plane(&RasterVertex::spec, c);
  s.spec_constant = key.constant_spec;
}

// Per-pixel evaluation, lp_bld_interp.c: a = fmuladd(dady, y, fmuladd(dadx, x, a0)).
template <bool kFused>
FGL_ALWAYS_INLINE float eval(const Plane& p, float px, float py) {
  return numerics::mul_add<kFused>(p.dady, py, numerics::mul_add<kFused>(p.dadx, px, p.a0));
}

// Attribute planes from the unsnapped positions of v0 (lp_state_setup.c
// init_args and calc_coef4), all float, nothing fused.
struct PlaneBasis {
  float dx01, dy01, dx20, dy20, ooa;  // edge vectors and 1 / (twice the area)
  float dx01_ooa, dy01_ooa, dx20_ooa, dy20_ooa, x0_center, y0_center;
};
PlaneBasis plane_basis(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2);
Plane make_plane(const PlaneBasis& b, float a0, float a1, float a2);

// The covered pixels [xl, xr] of row py of `s` (its box cut by its edges);
// false when the row has none.
bool row_span(const PrimitiveSetup& s, int py, int& xl, int& xr);

// Cuts the box of `s` to [x0, x1] x [y0, y1] (which must overlap it) and
// drops the edges that every pixel centre of the new box is inside, as
// llvmpipe's binner drops the edges that trivially accept a tile: a tile
// inside a large triangle is then filled as a plain box. A linear function
// is extreme at the corners, so the box's two extreme corners decide. False
// when some edge excludes the whole box.
bool cut_to_box(PrimitiveSetup& s, int x0, int y0, int x1, int y1);

// A triangle as lp_setup_tri.c sets it up: snapped edges, bounding box and
// facing in `s`, culled by the key, and its vertices in the order its
// attribute planes are made from (a clockwise triangle as v1, v0, v2; v2
// stays provoking). False when it covers nothing or is culled.
bool setup_triangle(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                    const RasterVertex& v1, const RasterVertex& v2, PrimitiveSetup& s,
                    const RasterVertex* (&order)[3]);

// setup_triangle and the attribute planes: everything fill_primitive needs.
// False also when `bounds` (if given: DepthBounds::usable for the key)
// shows the depth test hides the whole triangle.
class DepthBounds;
bool prepare_triangle(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                      const RasterVertex& v1, const RasterVertex& v2, PrimitiveSetup& s,
                      DepthBounds* bounds = nullptr);

// One run of pixels [x0, x1] on framebuffer row `row` (cut to the target)
// as a box primitive of one colour and depth: how glBitmap and glDrawPixels
// hand their fragments to the kernels. Needs a key with `flat` set.
void fill_run(const RasterKey& key, const DrawTarget& target, int row, int x0, int x1,
              float window_z, const std::array<float, 4>& rgba);

// Shades the covered pixels of `s` with the kernel the key selects and runs
// the per-fragment operations on them.
void fill_primitive(const RasterKey& key, const DrawTarget& target, const PrimitiveSetup& s);

// The kernel fill_primitive uses for a key and target, for callers that
// fill many primitives of one key.
using FillFn = void (*)(const RasterKey&, const DrawTarget&, const PrimitiveSetup&);
FillFn fill_kernel(const RasterKey& key, const DrawTarget& target);

}  // namespace fgl::raster
