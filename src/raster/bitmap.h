// glBitmap (GL 1.x 3.6.5), as Mesa's state tracker draws it (st_cb_bitmap.c):
// a quad over the bitmap's pixels whose fragment program kills the unset
// ones, with the raster colour and depth, through the fragment operations.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "state/context.h"

namespace fgl::raster {

// _mesa_image_row_stride for GL_BITMAP: whole bytes, padded to the alignment.
size_t bitmap_row_stride(const PixelStoreState& unpack, int width);

// Bit (i, j) of a GL_BITMAP image (row j counted from the first) under the
// unpack state: the one place bitmaps are addressed.
bool bitmap_bit(const PixelStoreState& unpack, int width, const GLubyte* bitmap, int i, int j);

// A GL_BITMAP image read with the unpack state (_mesa_expand_bitmap):
// width*height bytes, 1 where the bit is set, bottom row first.
std::vector<uint8_t> unpack_bitmap(const PixelStoreState& unpack, int width, int height,
                                   const GLubyte* bitmap);

// The inverse: writes the mask as a GL_BITMAP image with the pack state,
// changing only the image's bits.
void pack_bitmap(const PixelStoreState& pack, int width, int height, const uint8_t* mask,
                 GLubyte* bitmap);

// Draws a `width` x `height` mask with its lower left pixel at window (x, y),
// in the current raster colour and depth. Bitmaps that fit join the cache
// (BitmapCache); `from_list` bitmaps (Mesa keeps them as textures) never do.
void draw_bitmap(Context& ctx, int x, int y, int width, int height, const uint8_t* mask,
                 bool from_list);

// Draws what the bitmap cache holds, if anything. Called where Mesa calls
// st_flush_bitmap_cache: before draws, clears, reads and presents, and when
// the scissor test is switched.
void flush_bitmap_cache(Context& ctx);

}  // namespace fgl::raster
