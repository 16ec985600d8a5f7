// The draw module's vertex splitting (draw_pt_vsplit.c, draw_split_tmp.h):
// a draw longer than the middle end takes is cut into segments, each of
// which runs the vertex shader, the clip test and then either the pipeline
// or the pass-through emit on its own. FixedGL cuts where the reference cuts
// so that the per-segment "needs clipping" decision is the same.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <vector>

namespace fgl::tnl {

// Linear draws take up to 4096 vertices at a time (fetch_shade_pipeline
// prepare: MAX2(emit's, 4096)); fans and polygons go through the 1024-entry
// element segments (SEGMENT_SIZE).
constexpr int kMaxSegmentVertices = 4096;
constexpr int kMaxFanSegmentVertices = 1024;
constexpr int kMaxIndexedSegmentVertices = 1024;  // indexed draws: segment_size

struct SplitRule {
  int first, incr;  // draw_pt_split_prim
};

inline SplitRule split_rule(GLenum mode) {
  switch (mode) {
    case GL_TRIANGLES: return {3, 3};
    case GL_QUADS: return {4, 4};
    case GL_QUAD_STRIP: return {4, 2};
    default: return {3, 1};  // strips, fans, polygons
  }
}

// draw_pt_trim_count: whole primitives only.
inline int trim_count(int count, SplitRule r) {
  if (count < r.first) return 0;
  return count - (count - r.first) % r.incr;
}

// Calls segment(indices, split_before, split_after) for each segment of a
// `count`-vertex draw of `mode` (DRAW_SPLIT_BEFORE/AFTER: a segment follows
// or precedes a cut); indices are into the draw's vertices. `max_override`
// (when non-zero) is the segment limit of indexed draws; `indices` is the
// caller's scratch buffer for them.
template <class Segment>
void for_each_segment(GLenum mode, int count, int max_override, std::vector<int>& indices,
                      Segment&& segment) {
  const SplitRule rule = split_rule(mode);
  count = trim_count(count, rule);
  if (count == 0) return;
  const bool fan = mode == GL_TRIANGLE_FAN || mode == GL_POLYGON;
  const int max = max_override ? max_override : fan ? kMaxFanSegmentVertices : kMaxSegmentVertices;
  auto emit = [&](int start, int n) {
    indices.resize(size_t(n));
    for (int i = 0; i < n; ++i) indices[size_t(i)] = start + i;
    if (fan && start > 0) indices[0] = 0;  // fan segments after the first restart from the hub
    segment(indices, start > 0, start + n < count);
  };
  if (count <= max) {
    emit(0, count);
    return;
  }
  const int rollback = rule.first - rule.incr;
  int seg_max = trim_count(std::min(max, count), rule);
  // Strip segments hold an even number of triangles to keep the facing.
  if (mode == GL_TRIANGLE_STRIP && seg_max < count && !(((seg_max - rule.first) / rule.incr) & 1))
    seg_max -= rule.incr;
  int start = 0;
  while (start < count) {
    const int remaining = count - start;
    if (remaining > seg_max) {
      emit(start, seg_max);
      start += seg_max - rollback;
    } else {
      emit(start, remaining);
      start += remaining;
    }
  }
}

}  // namespace fgl::tnl
