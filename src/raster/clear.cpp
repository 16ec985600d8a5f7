#include "raster/clear.h"

#include <algorithm>

#include "numerics/numerics.h"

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

void clear_color(Context& ctx, Framebuffer& fb) {
  const auto& wm = ctx.color_buffer.write_mask;
  uint32_t mask = 0;
  for (int i = 0; i < 4; ++i)
    if (wm[i]) mask |= 0xffu << (8 * i);
  if (mask == 0) return;
  const uint32_t value = pack_clear_color(ctx.color_buffer.clear, mask != 0xffffffffu);
  if (mask == 0xffffffffu) {
    std::fill(fb.color.begin(), fb.color.end(), value);
    return;
  }
  for (uint32_t& px : fb.color) px = (px & ~mask) | (value & mask);
}

void clear_depth_stencil(Context& ctx, Framebuffer& fb, bool depth, bool stencil) {
  if (fb.depth_format == DepthFormat::kZ16) {
    if (depth)
      std::fill(fb.depth16.begin(), fb.depth16.end(),
                uint16_t(numerics::clear_depth_z16(ctx.depth.clear)));
    return;
  }
  uint32_t keep = 0xffffffffu, value = 0;
  if (depth && fb.has_depth()) {
    keep &= ~0x00ffffffu;
    value |= numerics::clear_depth_z24(ctx.depth.clear);
  }
  if (stencil && fb.depth_format == DepthFormat::kZ24S8) {
    keep &= ~0xff000000u;
    value |= uint32_t(ctx.stencil.clear & 0xff) << 24;
  }
  if (stencil && fb.depth_format == DepthFormat::kS8) {
    keep = 0;
    value = uint32_t(ctx.stencil.clear & 0xff);
  }
  if (keep == 0xffffffffu) return;
  for (uint32_t& d : fb.depth32) d = (d & keep) | value;
}

}  // namespace

void clear(Context& ctx, GLbitfield mask) {
  Framebuffer* fb = ctx.draw_buffer;
  if (!fb) return;
  if (mask & GL_COLOR_BUFFER_BIT) clear_color(ctx, *fb);
  const bool depth = (mask & GL_DEPTH_BUFFER_BIT) && ctx.depth.write_mask;
  const bool stencil = mask & GL_STENCIL_BUFFER_BIT;
  if (depth || stencil) clear_depth_stencil(ctx, *fb, depth, stencil);
}

}  // namespace fgl::raster
