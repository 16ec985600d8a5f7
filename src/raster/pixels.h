// glDrawPixels and glCopyPixels (GL 1.x 3.6.4, 4.3.3) as Mesa's state
// tracker draws them (st_cb_drawpixels.c): the image becomes a temporary
// texture, drawn as a window-aligned quad from the raster position, sized by
// glPixelZoom, through llvmpipe's rectangle setup (lp_setup_rect.c) and the
// per-fragment operations; each pixel samples its texel with nearest
// filtering. Colour images pass through the pixel transfer scale and bias
// (in the fragment program); depth and stencil images replace the
// fragment's depth or stencil reference.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "state/context.h"

namespace fgl::raster {

// A client image: where its bytes are, read with the unpack state, or a
// packed copy of them owned by a display list.
struct ClientImage {
  int width = 0, height = 0, depth = 1;  // depth: the slices of a 3D image
  GLenum format = 0, type = 0;
  PixelStoreState unpack;
  const uint8_t* pixels = nullptr;
  std::shared_ptr<const std::vector<uint8_t>> owned;  // a list's copy
};

// glDrawPixels' checks that need no drawing (drawpix.c): the GL error for
// this format and type with the current buffers, or GL_NO_ERROR.
// _mesa_error_check_format_and_type: the error of a format/type pair for
// pixel rectangles (glDrawPixels, glReadPixels), or GL_NO_ERROR.
GLenum check_format_and_type(GLenum format, GLenum type);
GLenum check_draw_pixels(const Context& ctx, GLenum format, GLenum type);

// A copy of what a glDrawPixels of this image would read, packed, for a
// display list (save_DrawPixels copies the client data at compile time).
// An image whose format or type is invalid, or without pixels, copies none.
ClientImage copy_client_image(const ClientImage& image);

// Pixel (i, j) of a colour image (format and type already checked, not
// GL_BITMAP) as the unpack path reads it: RGBA floats, missing components
// 0 and alpha 1, luminance in R, G and B (glTexImage's source).
std::array<float, 4> client_color(const ClientImage& image, int i, int j);
// _mesa_shift_and_offset_ci: GL_INDEX_SHIFT and GL_INDEX_OFFSET on an
// unsigned index, so it wraps; the shift count is taken mod 32, as x86
// shifts an int.
uint32_t shifted_index(const PixelModeState& pm, uint32_t index);
// Pixel (i, j) of a GL_COLOR_INDEX image (GL_BITMAP included) as glTexImage
// stores it (_mesa_unpack_color_index_to_rgba_ubyte): the index shifted and
// offset, through the I_TO_* maps, clamped to bytes; no scale, bias or
// GL_MAP_COLOR.
std::array<float, 4> client_index_color(const Context& ctx, const ClientImage& image, int i, int j);
// Elements of client images: the bytes of one element of a base type (2
// for GL_HALF_FLOAT), an unsigned element of `bytes` bytes swapped under
// GL_UNPACK_SWAP_BYTES, and a half float's value.
int base_type_bytes(GLenum type);
uint32_t read_unsigned(const uint8_t* p, int bytes, bool swap);
float half_to_float(uint16_t h);
// The bytes an image spans from its first pixel under its unpack state.
size_t client_image_bytes(const ClientImage& image);

// Draws the checked image at the current raster position; returns the GL
// error to record (GL_OUT_OF_MEMORY for a null image, as make_texture).
GLenum draw_pixels(Context& ctx, const ClientImage& image);

// glCopyPixels: the error for this type with the current buffers, or
// GL_NO_ERROR once the copy is drawn.
GLenum copy_pixels(Context& ctx, int x, int y, int width, int height, GLenum type);

}  // namespace fgl::raster
