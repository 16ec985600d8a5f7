// Point setup: GL's legacy square points (GL 2.1 3.3.1 "Basic Point
// Rasterization"), as llvmpipe's try_setup_point builds them when neither
// point sprites nor multisampling are on: the size rounds to a whole number
// of pixels, and the box of that many pixels goes where the rule puts it.
// Every attribute is constant over the box.
#include <algorithm>
#include <cmath>

#include "numerics/numerics.h"
#include "raster/setup.h"

namespace fgl::raster {

namespace {

using numerics::subpixel_snap;
constexpr int kOne = numerics::kSubpixelOne;
constexpr int kBits = numerics::kSubpixelBits;
constexpr float kMaxPointWidth = 255.0f;  // LP_MAX_POINT_WIDTH

// The first pixel of an n-pixel run centred on the fixed-point coordinate:
// odd sizes centre on the pixel holding it, even ones on the nearest corner.
int box_start(int32_t fixed, int size) {
  if (size & 1) return (fixed >> kBits) - (size - 1) / 2;
  return ((fixed + kOne / 2) >> kBits) - size / 2;
}

}  // namespace

void draw_point(const RasterKey& key, const DrawTarget& target, const RasterVertex& v,
                float size) {
  if (!representable(v)) return;
  if (size > kMaxPointWidth) size = kMaxPointWidth;
  // Rounded to whole pixels with ties down; at least one pixel (a NaN size
  // gives one too).
  const int32_t fixed_width = std::max(kOne, (subpixel_snap(size) + kOne / 2 - 1) & ~(kOne - 1));
  const int pixels = fixed_width >> kBits;
  const int x0 = box_start(subpixel_snap(v.x), pixels);
  const int y0 = box_start(subpixel_snap(v.y) - 1, pixels);  // the bottom-edge rule's adjustment

  PrimitiveSetup s;
  s.num_edges = 0;  // the box is the coverage
  s.x0 = std::max(x0, target.x0);
  s.x1 = std::min(x0 + pixels - 1, target.x1 - 1);
  s.y0 = std::max(y0, target.y0);
  s.y1 = std::min(y0 + pixels - 1, target.y1 - 1);
  if (s.x0 > s.x1 || s.y0 > s.y1) return;

  // constant_coef for position; point_persp_coeff premultiplies the colours
  // by 1/w, which the fragment stage divides out again per pixel.
  s.z = {v.z, 0.0f, 0.0f};
  s.w = {v.oow, 0.0f, 0.0f};
  s.fog = {v.fog * v.oow, 0.0f, 0.0f};
  if (key.texture)
    for_each_unit(key.texture->enabled, [&](size_t u) {
      s.tex[u][0] = {v.texcoord(u)[0] * v.oow, 0.0f, 0.0f};
      s.tex[u][1] = {v.texcoord(u)[1] * v.oow, 0.0f, 0.0f};
      s.tex[u][2] = {v.texcoord(u)[3] * v.oow, 0.0f, 0.0f};
      s.tex[u][3] = {v.texcoord(u)[2] * v.oow, 0.0f, 0.0f};
    });
  setup_color_planes(key, v, s, [&](std::array<float, 4> RasterVertex::*attr, int c) {
    return Plane{(v.*attr)[size_t(c)] * v.oow, 0.0f, 0.0f};
  });
  fill_primitive(key, target, s);
}

}  // namespace fgl::raster
