// The accumulation buffer (GL 1.x 4.2.4), with Mesa's arithmetic: OSMesa's
// accumulation buffer is a GL_RGBA16_SNORM renderbuffer in system memory
// that main/accum.c reads and writes on the CPU, one signed 16-bit value
// per channel standing for value / 32767.
#pragma once

#include <GL/gl.h>

#include "state/context.h"

namespace fgl::raster {

// glClear's GL_ACCUM_BUFFER_BIT: the clear value over the scissored area
// (_mesa_clear_accum_buffer). Nothing without an accumulation buffer.
void clear_accum(Context& ctx);

// glAccum(op, value) for a valid op on a framebuffer with an accumulation
// buffer, over the scissored area.
void accumulate(Context& ctx, GLenum op, float value);

}  // namespace fgl::raster
