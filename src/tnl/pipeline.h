// The vertex pipeline: from the vertices of one glBegin/glEnd (or one array
// draw) to rasterized primitives.
#pragma once

#include <GL/gl.h>

#include "state/context.h"

namespace fgl::tnl {

// How a draw reaches llvmpipe: immediate mode and glDrawArrays are linear
// (lp_setup_draw_arrays), glDrawElements indexed (lp_setup_draw_elements,
// 1024-index segments), which decompose quads differently.
enum class DrawKind { kLinear, kIndexed };

// The per-fragment part of the rasterizer key (depth, stencil, alpha test,
// blending, logic op, write masks) from the current state; primitives add
// shading, offset and facing. Call after ctx.validate().
raster::RasterKey fragment_key(const Context& ctx);

// The texture a unit samples (update_texture_state for fixed function:
// the enabled targets from 2D down to 1D, the first complete one; an
// incomplete texture leaves the unit disabled). nullptr: the unit does not
// texture.
const TextureObject* current_texture(const Context& ctx, int unit);
// What the kernels need of the units that texture this draw (the
// context's samplers, refilled), or nullptr: no texturing.
const raster::TextureUnits* texture_samplers(const Context& ctx);

// Texture coordinate generation that needs eye coordinates
// (TEXGEN_NEED_EYE_COORD: eye-linear or sphere-map coordinates of a unit
// that samples), which makes Mesa light in eye space too.
bool texgen_needs_eye_coords(const Context& ctx);

// GL_COLOR_SUM in an unlit draw without a secondary colour attribute: the
// fixed-function fragment program reads the current secondary colour as a
// constant (STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED of COLOR1), which the key
// then carries. Nothing without GL_COLOR_SUM.
void use_constant_secondary_color(const Context& ctx, raster::RasterKey& key);

// llvmpipe's draw_flush at the end of one of Mesa's draws (a vbo flush, an
// array draw, a list's vertex node): the draw module's stages start over.
inline void flush_draw_module(Context& ctx) {
  ctx.draw_offset_decision = -1;
  ctx.draw_stipple_bound = false;
}

// Transforms, clips and rasterizes the first `count` vertices of ctx.batch
// as one primitive of `mode`. `color_varying`: the colour is a per-vertex
// attribute of this draw (in the vbo format, or an enabled colour array);
// otherwise an unlit draw uses the current colour as a constant.
void draw_batch(Context& ctx, GLenum mode, size_t count, DrawKind kind, bool color_varying);

}  // namespace fgl::tnl
