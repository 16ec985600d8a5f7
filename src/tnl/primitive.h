// Primitive decomposition into triangles, in llvmpipe's vertex orders with
// GL's last-vertex convention: each triangle's third vertex is its provoking
// vertex, and v0 is the origin of the attribute planes, so the order is part
// of the arithmetic.
//
// Two paths exist in the reference. Primitives that need the draw pipeline
// (some vertex clipped) are decomposed by draw_decompose_tmp.h; the others
// reach lp_setup_draw_arrays (lp_setup_vbuf.c) whole. The two agree except
// that the pass-through path splits smooth-shaded GL_QUADS along the 0-2
// diagonal (its rect() pairs) instead of 1-3, and emits the two triangles of
// each GL_QUAD_STRIP quad in the other order (visible where a self-crossing
// quad overlaps itself).
#pragma once

#include <GL/gl.h>

#include <cstdint>

namespace fgl::tnl {

inline bool is_line_mode(GLenum mode) {
  return mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP;
}

inline bool is_triangle_mode(GLenum mode) {
  return mode == GL_TRIANGLES || mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN ||
         mode == GL_QUADS || mode == GL_QUAD_STRIP || mode == GL_POLYGON;
}

// kPassThroughIndexed is lp_setup_draw_elements: like the pipeline for quads
// (no rect() pairs), like pass-through for quad strips.
enum class DrawPath { kPipeline, kPassThrough, kPassThroughIndexed };

// emit(i0, i1, i2, edges): `edges` (clip.h kEdge0..2, kResetStipple) are the triangle's
// edges that belong to the primitive's outline, as the pipeline's
// decomposition flags them for glPolygonMode (draw_decompose_tmp.h): a quad's
// diagonal and a polygon's inner fan edges are not. A GL_POLYGON cut into
// segments has no closing edge before a cut (`split_after`) and no first
// edge after one (`split_before`). Pass-through paths never need them.
template <class Emit>
void for_each_triangle(GLenum mode, int n, DrawPath path, bool flat, Emit&& emit,
                       bool split_before = false, bool split_after = false) {
  const bool pass_through = path != DrawPath::kPipeline;
  const bool rect_pairs = path == DrawPath::kPassThrough && !flat;
  // Edge bits and the stipple reset bit as in clip.h (kEdge0..2, kResetStipple).
  constexpr uint32_t kE0 = 1, kE1 = 2, kE2 = 4, kReset = 8, kAll = kE0 | kE1 | kE2 | kReset;
  switch (mode) {
    case GL_TRIANGLES:
      for (int i = 2; i < n; i += 3) emit(i - 2, i - 1, i, kAll);
      break;
    case GL_TRIANGLE_STRIP:
      // Odd triangles swap their first two vertices to keep the winding.
      for (int i = 2; i < n; ++i) emit(i + (i & 1) - 2, i - (i & 1) - 1, i, kAll);
      break;
    case GL_TRIANGLE_FAN:
      for (int i = 2; i < n; ++i) emit(0, i - 1, i, kAll);
      break;
    case GL_QUADS:
      for (int i = 3; i < n; i += 4) {
        if (rect_pairs) {
          emit(i - 3, i - 2, i - 1, kAll);
          emit(i - 3, i - 1, i, kAll);
        } else {
          emit(i - 3, i - 2, i, kReset | kE0 | kE2);
          emit(i - 2, i - 1, i, kE0 | kE1);
        }
      }
      break;
    case GL_QUAD_STRIP:
      for (int i = 3; i < n; i += 2) {
        if (pass_through) {
          emit(i - 3, i - 2, i, kAll);
          emit(i - 1, i - 3, i, kAll);
        } else {
          emit(i - 1, i - 3, i, kReset | kE0 | kE2);
          emit(i - 3, i - 2, i, kE0 | kE1);
        }
      }
      break;
    case GL_POLYGON:
      // GL_POLYGON's flat colour comes from its first vertex: it ends each.
      for (int i = 2; i < n; ++i) {
        uint32_t edges = kE0;
        if (i == 2) edges |= kReset;
        if (i == 2 && !split_before) edges |= kE2;
        if (i == n - 1 && !split_after) edges |= kE1;
        emit(i - 1, i, 0, edges);
      }
      break;
    default:
      break;
  }
}

// The segments of a line primitive as (first, second) vertex pairs; the
// second is provoking. Both of the reference's paths emit them in this
// order (lp_setup_vbuf.c, draw_decompose_tmp.h), and a loop that the draw
// module splits still closes with (last, first), so no segment boundary
// shows. An odd GL_LINES vertex is dropped (draw_pt_trim_count).
template <class Emit>
void for_each_line(GLenum mode, int n, Emit&& emit) {
  if (n < 2) return;
  if (mode == GL_LINES) {
    for (int i = 1; i < n; i += 2) emit(i - 1, i);
    return;
  }
  for (int i = 1; i < n; ++i) emit(i - 1, i);
  if (mode == GL_LINE_LOOP) emit(n - 1, 0);
}

}  // namespace fgl::tnl
