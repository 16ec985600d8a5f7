#include "raster/accum.h"

#include <array>

#include "numerics/numerics.h"
#include "raster/draw_target.h"

namespace fgl::raster {

namespace {

constexpr float kAccumOne = 32767.0f;  // the SNORM16 value standing for 1.0

// Applies f(accumulator channels, pixel index) to every pixel glAccum
// reaches: the framebuffer cut by the scissor box (_Xmin.._Ymax), which is
// also what glClear's accumulation part reaches.
template <class F>
void for_each_accum_pixel(Context& ctx, F&& f) {
  Framebuffer& fb = *ctx.draw_buffer;
  for_each_pixel(fb, draw_target(ctx), [&](size_t i) { f(&fb.accum[4 * i], i); });
}

uint8_t channel_byte(uint32_t rgba, int c) { return uint8_t(rgba >> (8 * c)); }

// accum_scale_or_bias: GL_ADD adds one truncated increment to every
// channel, GL_MULT scales each channel and truncates the product.
void add(Context& ctx, float value) {
  const int16_t incr = numerics::truncate_to_short(value * kAccumOne);
  for_each_accum_pixel(ctx, [&](int16_t* acc, size_t) {
    for (int c = 0; c < 4; ++c) acc[c] = numerics::wrap_to_short(acc[c] + incr);
  });
}

void mult(Context& ctx, float value) {
  for_each_accum_pixel(ctx, [&](int16_t* acc, size_t) {
    for (int c = 0; c < 4; ++c) acc[c] = numerics::truncate_to_short(float(acc[c]) * value);
  });
}

// accum_or_load: the colour read back as Mesa unpacks it, times
// value * 32767 in float, truncated; GL_ACCUM adds that to the buffer
// (wrapping in 16 bits), GL_LOAD replaces it. The colour comes from the
// read buffer; without one (glReadBuffer(GL_NONE)) nothing happens.
// The read framebuffer's index of the draw framebuffer's pixel `i`: the
// same window coordinates (both with row 0 on top), as accum.c maps both
// renderbuffers at the draw buffer's rectangle. GLX lets a separate read
// drawable differ in size; kNoPixel where it has no such pixel (Mesa would
// read past its buffer).
constexpr size_t kNoPixel = ~size_t(0);

size_t read_index(const Framebuffer& draw, const Framebuffer& read, size_t i) {
  if (&draw == &read) return i;
  const int x = int(i % size_t(draw.width));
  const int y = draw.height - 1 - int(i / size_t(draw.width));  // GL window y
  if (x >= read.width || y >= read.height) return kNoPixel;
  return size_t(read.height - 1 - y) * size_t(read.width) + size_t(x);
}

void accum_or_load(Context& ctx, float value, bool load) {
  if (ctx.pixel_mode.read_buffer == GL_NONE) return;
  const float scale = value * kAccumOne;
  const Framebuffer& read = *ctx.read_framebuffer;
  const uint32_t* colors = ctx.read_framebuffer->pixels(read_buffer(ctx));
  for_each_accum_pixel(ctx, [&](int16_t* acc, size_t i) {
    const size_t j = read_index(*ctx.draw_buffer, read, i);
    if (j == kNoPixel) return;
    const uint32_t rgba = colors[j];
    for (int c = 0; c < 4; ++c) {
      const int16_t term =
          numerics::truncate_to_short(numerics::unorm8_to_float(channel_byte(rgba, c)) * scale);
      acc[c] = load ? term : numerics::wrap_to_short(acc[c] + term);
    }
  });
}

// accum_return: each channel times value / 32767 (a true division),
// packed as _mesa_float_to_unorm packs (which rounds like the fragment
// path's conversion, NaN to 0); channels the colour mask protects keep
// the buffer's byte. Each draw buffer is written (accum_return's loop over
// _ColorDrawBuffers); glDrawBuffer(GL_NONE) leaves none to write.
void accum_return(Context& ctx, float value) {
  const uint32_t write = ctx.color_buffer.color_write_bits();
  if (write == 0) return;
  const float scale = value / kAccumOne;
  const DrawColors colors = draw_colors(draw_target(ctx));
  for_each_accum_pixel(ctx, [&](int16_t* acc, size_t i) {
    uint32_t packed = 0;
    for (int c = 0; c < 4; ++c)
      packed |= uint32_t(numerics::float_to_unorm8(float(acc[c]) * scale)) << (8 * c);
    for (uint32_t* buffer : {colors.first, colors.second})
      if (buffer) buffer[i] = (buffer[i] & ~write) | (packed & write);
  });
}

}  // namespace

void clear_accum(Context& ctx) {
  if (!ctx.draw_buffer || !ctx.draw_buffer->has_accum()) return;
  std::array<int16_t, 4> value;
  for (int c = 0; c < 4; ++c)
    value[size_t(c)] = numerics::clear_accum_to_short(ctx.accum.clear[size_t(c)]);
  for_each_accum_pixel(ctx, [&](int16_t* acc, size_t) {
    for (int c = 0; c < 4; ++c) acc[c] = value[size_t(c)];
  });
}

void accumulate(Context& ctx, GLenum op, float value) {
  // accum.c skips the operations that change nothing (adding or
  // accumulating 0, multiplying by 1); the results would be the same.
  switch (op) {
    case GL_ADD:
      if (value != 0.0f) add(ctx, value);
      break;
    case GL_MULT:
      if (value != 1.0f) mult(ctx, value);
      break;
    case GL_ACCUM:
      if (value != 0.0f) accum_or_load(ctx, value, false);
      break;
    case GL_LOAD: accum_or_load(ctx, value, true); break;
    case GL_RETURN: accum_return(ctx, value); break;
    default: break;
  }
}

}  // namespace fgl::raster
