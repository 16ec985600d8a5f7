// The pixels a draw or clear may touch: the framebuffer, cut by the scissor
// box when GL_SCISSOR_TEST is on (y flipped to framebuffer rows, as
// llvmpipe's draw regions are).
#pragma once

#include <algorithm>

#include "raster/rasterizer.h"
#include "state/context.h"

namespace fgl::raster {

inline DrawTarget draw_target(const Context& ctx) {
  Framebuffer* fb = ctx.draw_buffer;
  DrawTarget t{fb, 0, 0, fb->width, fb->height, ctx.queries.samples_passed_counter()};
  if (!ctx.scissor.test) return t;
  const ScissorState& s = ctx.scissor;
  t.x0 = std::clamp(s.x, 0, fb->width);
  t.x1 = std::clamp(s.x + s.width, 0, fb->width);
  t.y0 = std::clamp(fb->height - (s.y + s.height), 0, fb->height);
  t.y1 = std::clamp(fb->height - s.y, 0, fb->height);
  return t;
}

// is_scissor_enabled (st_cb_clear.c): the box leaves part of the buffer out.
inline bool scissor_cuts(const Context& ctx) {
  const ScissorState& s = ctx.scissor;
  const Framebuffer* fb = ctx.draw_buffer;
  return s.test && (s.x > 0 || s.y > 0 || s.x + s.width < fb->width || s.y + s.height < fb->height);
}

// Applies f(index) to every pixel of the target rectangle (an index into
// the framebuffer's colour and depth arrays).
template <class F>
void for_each_pixel(const Framebuffer& fb, const DrawTarget& t, F&& f) {
  for (int y = t.y0; y < t.y1; ++y)
    for (int x = t.x0; x < t.x1; ++x) f(size_t(y) * size_t(fb.width) + size_t(x));
}

}  // namespace fgl::raster
