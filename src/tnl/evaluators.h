// Evaluators (GL 1.x 5.1) as Mesa evaluates them: Bezier curves and
// surfaces by the Horner scheme of math/m_eval.c, surface normals
// (GL_AUTO_NORMAL) from de Casteljau's partial derivatives, and the
// evaluated attributes given to one vertex only (vbo_exec_eval.c).
#pragma once

#include "state/context.h"

namespace fgl::tnl {

// glEvalCoord1f / glEvalCoord2f: the enabled maps' values for the vertex
// (colour, texture coordinate, normal), then the vertex itself when a
// vertex map is enabled; the current attributes are left as they were.
void eval_coord1(Context& ctx, float u);
void eval_coord2(Context& ctx, float u, float v);

// The Horner evaluations (exposed for the map queries' tests).
void horner_curve(const float* cp, float* out, float t, int dim, int order);
void horner_surface(const float* cn, float* out, float u, float v, int dim, int uorder,
                    int vorder);

}  // namespace fgl::tnl
