// glClear on the framebuffer, with llvmpipe's value packing.
#pragma once

#include "raster/framebuffer.h"
#include "state/context.h"

namespace fgl::raster {

// Clears the buffers in `mask` (GL_*_BUFFER_BIT) honouring the write masks.
void clear(Context& ctx, GLbitfield mask);

}  // namespace fgl::raster
