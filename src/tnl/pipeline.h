// The vertex pipeline: from the vertices of one glBegin/glEnd (or one array
// draw) to rasterized primitives.
#pragma once

#include <GL/gl.h>

#include "state/context.h"

namespace fgl::tnl {

// Transforms, clips and rasterizes ctx.batch as primitives of `mode`.
void draw_batch(Context& ctx, GLenum mode);

}  // namespace fgl::tnl
