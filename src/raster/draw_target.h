// The pixels a draw or clear may touch: the framebuffer, cut by the scissor
// box when GL_SCISSOR_TEST is on (y flipped to framebuffer rows, as
// llvmpipe's draw regions are).
#pragma once

#include <algorithm>

#include "raster/rasterizer.h"
#include "state/context.h"

namespace fgl::raster {

// The buffers glDrawBuffer selects. GL_NONE keeps the back (or only)
// buffer, which the colour write mask then leaves untouched
// (ColorBufferState::color_write_bits), and so makes no front buffer.
inline uint8_t draw_buffers(const Context& ctx) {
  const Framebuffer& fb = *ctx.draw_buffer;
  const GLenum name = ctx.color_buffer.draw_buffer;
  const uint8_t bits = name == GL_NONE ? 0 : color_buffer_bits(fb, name, false);
  const uint8_t existing = bits & fb.existing_buffers();
  if (existing) return existing;
  return fb.double_buffered ? kBackLeftBuffer : kFrontLeftBuffer;
}

// The buffer glReadBuffer selects (GL_NONE was refused by the caller).
// It is one of the read framebuffer's.
inline uint8_t read_buffer(const Context& ctx) {
  const Framebuffer& fb = *ctx.read_framebuffer;
  const uint8_t bit = color_buffer_bits(fb, ctx.pixel_mode.read_buffer, true);
  return bit == kBackLeftBuffer && fb.double_buffered ? kBackLeftBuffer : kFrontLeftBuffer;
}

// Also notes a draw into a double-buffered framebuffer's front buffer, which
// glFlush then shows.
inline DrawTarget draw_target(const Context& ctx) {
  Framebuffer* fb = ctx.draw_buffer;
  DrawTarget t{fb, 0, 0, fb->width, fb->height, ctx.queries.samples_passed_counter(),
               draw_buffers(ctx)};
  if (fb->double_buffered && ctx.color_buffer.draw_buffer != GL_NONE &&
      (t.color_buffers & kFrontLeftBuffer))
    fb->front_drawn = true;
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
