// The raster position (GL 1.x 2.13): glRasterPos runs one point through
// transformation, the clip test and lighting; glWindowPos sets it directly.
#pragma once

#include "state/context.h"

namespace fgl::tnl {

// Mesa's fixed-function _mesa_RasterPos (main/rastpos.c), which the state
// tracker uses whenever no vertex program is bound: C float arithmetic,
// modelview and projection applied one after the other, a point outside
// the view volume makes the position invalid.
void set_raster_pos(Context& ctx, const Vec4& object);

// window_pos3f: x and y as given, z from [0, 1] to the depth range, the
// current colour clamped, no lighting.
void set_window_pos(Context& ctx, float x, float y, float z);

}  // namespace fgl::tnl
