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

// A triangle's edges as the draw pipeline names them: 0 is v0 to v1, 1 is v1
// to v2, 2 is v2 to v0 (DRAW_PIPE_EDGE_FLAG_*).
constexpr uint32_t kEdge0 = 1, kEdge1 = 2, kEdge2 = 4, kAllEdges = 7;
// DRAW_PIPE_RESET_STIPPLE: the triangle starts a primitive's outline, where
// the line stipple pattern starts over.
constexpr uint32_t kResetStipple = 8;

// The view volume's outcode bits of a clip-space position, with llvm's
// unordered comparisons: a NaN coordinate is outside every plane.
inline uint32_t compute_clipmask(const Vec4& c) {
  uint32_t mask = 0;
  if (!(c[0] <= c[3])) mask |= kClipRight;
  if (!(0.0f <= c[0] + c[3])) mask |= kClipLeft;
  if (!(c[1] <= c[3])) mask |= kClipTop;
  if (!(0.0f <= c[1] + c[3])) mask |= kClipBottom;
  if (!(0.0f <= c[2] + c[3])) mask |= kClipNear;
  if (!(c[2] <= c[3])) mask |= kClipFar;
  return mask;
}

// A triangle grows by at most one vertex per plane.
constexpr int kMaxClippedVertices = 3 + kNumFrustumPlanes + kMaxUserClipPlanes + 1;

// Where the vertices the clipper makes keep their texture coordinates: they
// point into it, so it must outlive them (one per clip_triangle or
// clip_line call, left uninitialised: only vertices with coordinates use it).
using ClipTexCoords = std::array<raster::TexCoordSet, 2 * kMaxClippedVertices>;

// Clips the triangle (v0, v1, v2; v2 provoking) whose vertices' outcodes OR
// to `clipmask`. Writes the clipped convex polygon to `polygon` and returns
// its vertex count (0 when nothing is left). polygon[0] is the vertex the
// fan (i-1, i, 0) ends every triangle on; under flat shading it carries the
// provoking vertex's colour (copy_flat).
// `edge_flags` (kEdge0..2) are the triangle's edges a polygon-mode outline
// may draw (draw_decompose_tmp.h); edges[i] says the same of the clipped
// polygon's edge from vertex i to i+1, with do_clip_tri's rules for the
// edges clipping creates.
int clip_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                  uint32_t clipmask, const Viewport& viewport, bool flat, uint32_t edge_flags,
                  ClipVertex polygon[kMaxClippedVertices], bool edges[kMaxClippedVertices],
                  ClipTexCoords& texcoords);

// The edge flags of the clipped polygon's triangle (i-1, i, 0), 2 <= i < n.
uint32_t clipped_triangle_edges(const bool* edges, int n, int i);

// Clips the segment (v0, v1; v1 provoking) whose outcodes OR to `clipmask`
// as do_clip_line does: each plane moves the end it cuts by the largest
// parameter so far, both measured on the original segment. Returns false
// when nothing is left (or a distance is NaN/Inf); otherwise out[0], out[1]
// are the ends, new ones carrying v1's colours under flat shading.
bool clip_line(const ClipVertex& v0, const ClipVertex& v1, uint32_t clipmask,
               const Viewport& viewport, bool flat, ClipVertex out[2], ClipTexCoords& texcoords);

}  // namespace fgl::tnl
