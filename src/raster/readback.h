// glReadPixels: framebuffer contents to client memory under the pack state.
#pragma once

#include "state/context.h"

namespace fgl::raster {

// Validates format/type against the framebuffer; returns the GL error to
// record (GL_NO_ERROR on success, when the pixels have been written).
GLenum read_pixels(const Context& ctx, int x, int y, int width, int height, GLenum format,
                   GLenum type, void* pixels);

}  // namespace fgl::raster
