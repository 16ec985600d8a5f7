// glReadPixels: framebuffer contents to client memory under the pack state.
#pragma once

#include "state/context.h"

namespace fgl::raster {

// Validates format/type against the framebuffer; returns the GL error to
// record (GL_NO_ERROR on success, when the pixels have been written).
GLenum read_pixels(const Context& ctx, int x, int y, int width, int height, GLenum format,
                   GLenum type, void* pixels);

// One RGBA8 colour packed as glReadPixels packs it (luminance as the
// clamped sum of R, G and B), for glGetTexImage; pack_color does nothing
// for a format that is not a colour one.
void pack_color(uint32_t rgba, GLenum format, GLenum type, uint8_t* dst);
size_t packed_color_bytes(GLenum format, GLenum type);

}  // namespace fgl::raster
