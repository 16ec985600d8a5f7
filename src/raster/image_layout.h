// Where a client image's pixels are under the glPixelStore state
// (_mesa_image_row_stride, _mesa_image_address): shared by every path that
// packs (glReadPixels) or unpacks (glDrawPixels) pixel rectangles.
#pragma once

#include <cstddef>
#include <cstdint>

#include <GL/gl.h>

#include "state/context.h"

namespace fgl::raster {

// Components of each colour format, as indices into RGBA; -1 is luminance
// (R+G+B, clamped, when packing; R, G and B when unpacking), per the GL 1.x
// pixel transfer rules.
struct ColorLayout {
  GLenum format;
  int count;
  int channel[4];  // -1: luminance (R + G + B), always the first
  bool has_luminance() const { return channel[0] < 0; }
};
inline constexpr ColorLayout kColorLayouts[] = {
    {GL_RGBA, 4, {0, 1, 2, 3}}, {GL_BGRA, 4, {2, 1, 0, 3}}, {GL_RGB, 3, {0, 1, 2}},
    {GL_BGR, 3, {2, 1, 0}},     {GL_RED, 1, {0}},           {GL_GREEN, 1, {1}},
    {GL_BLUE, 1, {2}},          {GL_ALPHA, 1, {3}},         {GL_LUMINANCE, 1, {-1}},
    {GL_LUMINANCE_ALPHA, 2, {-1, 3}}, {GL_ABGR_EXT, 4, {3, 2, 1, 0}},
};

inline const ColorLayout* find_layout(GLenum format) {
  for (const ColorLayout& l : kColorLayouts)
    if (l.format == format) return &l;
  return nullptr;
}

// GL 1.2's packed pixel types, for packing (glReadPixels) and unpacking
// (glDrawPixels): the size and the bits of each component in the format's
// order, the first in the high bits unless `reversed`. Unpacking, llvmpipe
// widens the 5-6-5 and 5-5-5-1 textures to bytes by bit replication before
// the float conversion (measured: 5-bit 3 samples as 24/255, 24 as 198/255);
// the others convert from their own width.
struct PackedType {
  GLenum type;
  int bytes;
  int count;
  int bits[4];
  bool reversed;
  bool replicate = false;
};
inline constexpr PackedType kPackedTypes[] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3, {3, 3, 2}, false},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {3, 3, 2}, true},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3, {5, 6, 5}, false, true},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {5, 6, 5}, true, true},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {4, 4, 4, 4}, false},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {4, 4, 4, 4}, true},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {5, 5, 5, 1}, false, true},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {5, 5, 5, 1}, true, true},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4, {8, 8, 8, 8}, false},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {8, 8, 8, 8}, true},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4, {10, 10, 10, 2}, false},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {10, 10, 10, 2}, true},
};

inline const PackedType* find_packed(GLenum type) {
  for (const PackedType& p : kPackedTypes)
    if (p.type == type) return &p;
  return nullptr;
}

struct ImageLayout {
  size_t pixel_bytes = 0, row_stride = 0;
  size_t first = 0;  // byte offset of pixel (0, 0) after the skips
  size_t offset(int x, int y) const {
    return first + size_t(y) * row_stride + size_t(x) * pixel_bytes;
  }
};

// Rows of `row_length` pixels (or `width`) padded to the alignment.
inline ImageLayout image_layout(const PixelStoreState& store, int width, size_t pixel_bytes) {
  ImageLayout l;
  l.pixel_bytes = pixel_bytes;
  const size_t row_pixels = size_t(store.row_length > 0 ? store.row_length : width);
  const size_t a = size_t(store.alignment);
  l.row_stride = (pixel_bytes * row_pixels + a - 1) / a * a;
  l.first = size_t(store.skip_rows) * l.row_stride + size_t(store.skip_pixels) * pixel_bytes;
  return l;
}

}  // namespace fgl::raster
