// Vertices between the vertex stage and the rasterizer.
#pragma once

#include <cstdint>

#include "raster/rasterizer.h"
#include "state/context.h"

namespace fgl::tnl {

// Clip-volume outcodes, one bit per plane in the order the clipper visits
// them (draw_llvm.c generate_clipmask; draw_context.c plane[0..5]).
enum ClipBit : uint32_t {
  kClipRight = 1u << 0,   // x > w
  kClipLeft = 1u << 1,    // x + w < 0
  kClipTop = 1u << 2,     // y > w
  kClipBottom = 1u << 3,  // y + w < 0
  kClipNear = 1u << 4,    // z + w < 0
  kClipFar = 1u << 5,     // z > w
};
constexpr int kNumFrustumPlanes = 6;
// User clip plane i (glClipPlane) is bit kNumFrustumPlanes + i, after the
// frustum's, as in the draw module.
constexpr int kMaxUserClipPlanes = kMaxClipPlanes;

struct ClipVertex {
  Vec4 clip;                 // clip coordinates
  // Two-sided lighting's back colours; the draw pipeline's twoside stage
  // swaps them in for back-facing triangles.
  Vec4 back_color, back_spec;
  uint32_t clipmask;
  bool edge = true;  // the vertex's edge flag (glPolygonMode's lines and points)
  raster::RasterVertex win;  // window position (valid when clipmask == 0) + colours
};

}  // namespace fgl::tnl
