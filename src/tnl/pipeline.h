// The vertex pipeline: from the vertices of one glBegin/glEnd (or one array
// draw) to rasterized primitives.
#pragma once

#include <GL/gl.h>

#include "state/context.h"

namespace fgl::tnl {

// Transforms, clips and rasterizes the first `count` vertices of ctx.batch
// as one primitive of `mode`.
void draw_batch(Context& ctx, GLenum mode, size_t count);

}  // namespace fgl::tnl
