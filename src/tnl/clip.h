// Geometric clipping of triangles and lines against the view volume and the
// user clip planes, as Mesa's draw
// module does it (draw_pipe_clip.c): no guard band, new vertices
// out + t*(in - out) in clip space, the result fanned with the provoking
// vertex kept last.
#pragma once

#include "tnl/vertex.h"

namespace fgl::tnl {

// What clipping needs besides the vertices: the window mapping of new
// vertices, and the enabled user clip planes in clip space.
struct Viewport {
  float scale[3];
  float translate[3];
  const std::array<Vec4, kMaxUserClipPlanes>* user_planes = nullptr;
};

// A triangle grows by at most one vertex per plane.
constexpr int kMaxClippedVertices = 3 + kNumFrustumPlanes + kMaxUserClipPlanes + 1;

// Clips the triangle (v0, v1, v2; v2 provoking) whose vertices' outcodes OR
// to `clipmask`. Writes the clipped convex polygon to `polygon` and returns
// its vertex count (0 when nothing is left). polygon[0] is the vertex the
// fan (i-1, i, 0) ends every triangle on; under flat shading it carries the
// provoking vertex's colour (copy_flat).
int clip_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                  uint32_t clipmask, const Viewport& viewport, bool flat,
                  ClipVertex polygon[kMaxClippedVertices]);

// Clips the segment (v0, v1; v1 provoking) whose outcodes OR to `clipmask`
// as do_clip_line does: each plane moves the end it cuts by the largest
// parameter so far, both measured on the original segment. Returns false
// when nothing is left (or a distance is NaN/Inf); otherwise out[0], out[1]
// are the ends, new ones carrying v1's colours under flat shading.
bool clip_line(const ClipVertex& v0, const ClipVertex& v1, uint32_t clipmask,
               const Viewport& viewport, bool flat, ClipVertex out[2]);

}  // namespace fgl::tnl
