#include "raster/clear.h"

#include <algorithm>

#include "numerics/numerics.h"
#include "raster/accum.h"
#include "raster/bitmap.h"
#include "raster/draw_target.h"

namespace fgl::raster {

namespace {

// A fully enabled colour mask clears through pipe->clear, which packs the
// colour on the CPU (util_pack_color: float_to_ubyte). A partial mask makes
// the state tracker draw a quad instead (st_cb_clear.c clear_with_quad), so
// those channels take the fragment path's rounding.
uint32_t pack_clear_color(const Vec4& c, bool through_quad) {
  uint32_t rgba = 0;
  for (int i = 0; i < 4; ++i) {
    const uint8_t v = through_quad ? numerics::float_to_unorm8(c[i])
                                   : numerics::clear_float_to_ubyte(c[i]);
    rgba |= uint32_t(v) << (8 * i);
  }
  return rgba;
}

// A scissor box that leaves part of the buffer out, or a partial colour
// mask, makes the state tracker clear by drawing a quad.
void clear_color(Context& ctx, Framebuffer& fb, const DrawTarget& t, bool scissored) {
  const uint32_t mask = ctx.color_buffer.color_write_bits();
  if (mask == 0) return;
  const uint32_t value =
      pack_clear_color(ctx.color_buffer.clear, scissored || mask != 0xffffffffu);
  const DrawColors colors = draw_colors(t);
  for (uint32_t* color : {colors.first, colors.second}) {
    if (!color) continue;
    if (mask == 0xffffffffu && !scissored)
      std::fill(color, color + fb.color.size(), value);
    else
      for_each_pixel(fb, t, [&](size_t i) { color[i] = (color[i] & ~mask) | (value & mask); });
  }
}

// The clear quad's depth (clear_with_quad): z_ndc = clear*2-1 in float,
// mapped by the clear viewport's fmuladd(z, 0.5, 0.5), then the fragment
// path's clamp and conversion.
uint32_t quad_depth_value(const Context& ctx, DepthFormat format) {
  const float z_ndc = float(ctx.depth.clear * 2.0f - 1.0f);
  const float z = numerics::clamp01_nan_to_one(meta_quad_window_z(ctx, z_ndc));
  return format == DepthFormat::kZ16 ? numerics::float_to_z16(z) : numerics::float_to_z24(z);
}

// st_Clear: a stencil write mask of zero skips the stencil clear; a partial
// one clears stencil through the quad (REPLACE under the mask), and then
// depth goes through the quad too, as depth and stencil always clear together.
void clear_depth_stencil(Context& ctx, Framebuffer& fb, const DrawTarget& t, bool scissored,
                         bool depth, bool stencil) {
  const uint32_t stencil_mask = ctx.stencil.face[0].write_mask & 0xffu;
  if (!fb.has_stencil() || stencil_mask == 0) stencil = false;
  if (stencil && stencil_mask != 0xffu && !scissored) {
    scissored = true;
    ctx.validate();  // the quad path needs the FMA policy
  }
  if (fb.depth_format == DepthFormat::kZ16) {
    if (!depth) return;
    const uint16_t z = uint16_t(scissored ? quad_depth_value(ctx, fb.depth_format)
                                          : numerics::clear_depth_z16(ctx.depth.clear));
    for_each_pixel(fb, t, [&](size_t i) { fb.depth16[i] = z; });
    return;
  }
  uint32_t keep = 0xffffffffu, value = 0;
  if (depth && fb.has_depth()) {
    keep &= ~0x00ffffffu;
    value |= scissored ? quad_depth_value(ctx, fb.depth_format)
                       : numerics::clear_depth_z24(ctx.depth.clear);
  }
  if (stencil) {
    const int shift = fb.stencil_shift();
    keep &= ~(stencil_mask << shift);
    value |= (uint32_t(ctx.stencil.clear) & stencil_mask) << shift;
  }
  if (keep == 0xffffffffu) return;
  if (keep == 0 && !scissored) {
    std::fill(fb.depth32.begin(), fb.depth32.end(), value);
    return;
  }
  for_each_pixel(fb, t, [&](size_t i) { fb.depth32[i] = (fb.depth32[i] & keep) | value; });
}

}  // namespace

float meta_quad_window_z(const Context& ctx, float z_ndc) {
  return ctx.derived.fused_mul_add ? numerics::mul_add<true>(z_ndc, 0.5f, 0.5f)
                                   : numerics::mul_add<false>(z_ndc, 0.5f, 0.5f);
}

void clear(Context& ctx, GLbitfield mask) {
  Framebuffer* fb = ctx.draw_buffer;
  if (!fb) return;
  flush_bitmap_cache(ctx);  // st_Clear
  const DrawTarget t = draw_target(ctx);
  const bool scissored = scissor_cuts(ctx);
  if (scissored) ctx.validate();  // the quad path needs the FMA policy
  if (mask & GL_COLOR_BUFFER_BIT) clear_color(ctx, *fb, t, scissored);
  const bool depth = (mask & GL_DEPTH_BUFFER_BIT) && ctx.depth.write_mask;
  const bool stencil = mask & GL_STENCIL_BUFFER_BIT;
  if (depth || stencil) clear_depth_stencil(ctx, *fb, t, scissored, depth, stencil);
  if (mask & GL_ACCUM_BUFFER_BIT) clear_accum(ctx);  // last, as in st_Clear
}

}  // namespace fgl::raster
