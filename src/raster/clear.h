// glClear on the framebuffer, with llvmpipe's value packing.
#pragma once

#include "raster/framebuffer.h"
#include "state/context.h"

namespace fgl::raster {

// The window z of a quad the state tracker draws itself (clear_with_quad,
// glBitmap): z_ndc through the meta viewport's fmuladd(z, 0.5, 0.5).
float meta_quad_window_z(const Context& ctx, float z_ndc);

// Clears the buffers in `mask` (GL_*_BUFFER_BIT) honouring the write masks.
void clear(Context& ctx, GLbitfield mask);

}  // namespace fgl::raster
