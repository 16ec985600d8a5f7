// What primitives produce under glRenderMode(GL_SELECT) and GL_FEEDBACK
// instead of fragments (GL 1.x 5.2, 5.3), as Mesa's feedback.c writes it:
// the pipeline hands each primitive that survives clipping and culling here.
#pragma once

#include "state/context.h"

namespace fgl::tnl {

// _mesa_update_hitflag: a vertex of a selected primitive at window depth z.
void select_hit(Context& ctx, float z);

// update_hit_record: the hit record of the names so far, if anything hit.
void write_hit_record(Context& ctx);

// One value of the feedback buffer (counted past its end, so glRenderMode
// can report the overflow).
void feedback_token(Context& ctx, float value);

// _mesa_feedback_vertex: the window position (x, y, then z and w as the
// buffer type asks), then the colour and the texture coordinate.
void feedback_vertex(Context& ctx, const Vec4& window, const Vec4& color, const Vec4& texcoord);

// glBitmap, glDrawPixels and glCopyPixels under GL_FEEDBACK: their token,
// then the raster position as a vertex.
void feedback_raster_position(Context& ctx, GLenum token);

}  // namespace fgl::tnl
