#include "raster/framebuffer.h"

#include <cstddef>
#include <utility>

namespace fgl {

void Framebuffer::resize(int w, int h, DepthFormat format, bool with_accum) {
  width = w;
  height = h;
  depth_format = format;
  const size_t n = size_t(w) * size_t(h);
  color.assign(n, 0);
  front.clear();
  front_in_use = false;
  front_drawn = false;
  depth16.clear();
  depth32.clear();
  accum.assign(with_accum ? 4 * n : 0, 0);
  if (format == DepthFormat::kZ16)
    depth16.assign(n, 0);
  else if (format != DepthFormat::kNone)
    depth32.assign(n, 0);
}

int Framebuffer::depth_bits() const {
  switch (depth_format) {
    case DepthFormat::kZ16: return 16;
    case DepthFormat::kZ24X8:
    case DepthFormat::kZ24S8: return 24;
    default: return 0;
  }
}

uint32_t* Framebuffer::pixels(uint8_t buffer) {
  if (!double_buffered || buffer != kFrontLeftBuffer) return color.data();
  if (front.size() != color.size()) front = color;  // no swap yet: as Mesa
  // Written once: a bin's tiles look the pixels up from several threads
  // after the calling thread has (raster/bin.cpp).
  if (!front_in_use) front_in_use = true;
  return front.data();
}

void Framebuffer::swap_buffers() {
  if (front_in_use)
    std::swap(front, color);
  else
    front = color;
}

namespace {

struct ColorBufferName {
  GLenum name;
  uint8_t draw;  // the buffers glDrawBuffer writes
  uint8_t read;  // the one glReadBuffer reads
};

constexpr uint8_t kFrontBuffers = kFrontLeftBuffer | kFrontRightBuffer;
constexpr uint8_t kBackBuffers = kBackLeftBuffer | kBackRightBuffer;

constexpr ColorBufferName kColorBufferNames[] = {
    {GL_FRONT, kFrontBuffers, kFrontLeftBuffer},
    {GL_BACK, kBackBuffers, kBackLeftBuffer},
    {GL_RIGHT, kFrontRightBuffer | kBackRightBuffer, kFrontRightBuffer},
    {GL_FRONT_RIGHT, kFrontRightBuffer, kFrontRightBuffer},
    {GL_BACK_RIGHT, kBackRightBuffer, kBackRightBuffer},
    {GL_BACK_LEFT, kBackLeftBuffer, kBackLeftBuffer},
    {GL_FRONT_AND_BACK, kFrontBuffers | kBackBuffers, kFrontLeftBuffer},
    {GL_LEFT, kFrontLeftBuffer | kBackLeftBuffer, kFrontLeftBuffer},
    {GL_FRONT_LEFT, kFrontLeftBuffer, kFrontLeftBuffer},
    {GL_AUX0, kAbsentBuffer, kAbsentBuffer}, {GL_AUX1, kAbsentBuffer, kAbsentBuffer},
    {GL_AUX2, kAbsentBuffer, kAbsentBuffer}, {GL_AUX3, kAbsentBuffer, kAbsentBuffer},
};

constexpr GLenum kColorAttachment0 = 0x8CE0, kColorAttachment31 = 0x8CFF;

// _mesa_back_to_front_if_single_buffered: without a back buffer the names
// of back buffers select the front ones.
GLenum back_to_front(const Framebuffer& fb, GLenum name) {
  if (fb.double_buffered) return name;
  switch (name) {
    case GL_BACK: return GL_FRONT;
    case GL_BACK_RIGHT: return GL_FRONT_RIGHT;
    case GL_BACK_LEFT: return GL_FRONT_LEFT;
    default: return name;
  }
}

}  // namespace

uint8_t color_buffer_bits(const Framebuffer& fb, GLenum name, bool read) {
  name = back_to_front(fb, name);
  for (const ColorBufferName& n : kColorBufferNames)
    if (n.name == name) return read ? n.read : n.draw;
  return name >= kColorAttachment0 && name <= kColorAttachment31 ? kAbsentBuffer : 0;
}

}  // namespace fgl
