#include "tnl/pipeline.h"

#include <vector>

#include "numerics/numerics.h"
#include "raster/triangle.h"
#include "tnl/clip.h"
#include "tnl/primitive.h"
#include "tnl/segments.h"
#include "tnl/vertex.h"

namespace fgl::tnl {

namespace {

using numerics::mul_add;

// Clip position = ((x*c0 + y*c1) + z*c2) + w*c3 with the MVP's columns, the
// fixed-function program's MUL/MAD chain with MAD split (ffvertex_prog.c
// emit_transpose_matrix_transform_vec4, lower_ffma32). Verified.
Vec4 transform_position(const Mat4& m, const Vec4& p) {
  Vec4 c;
  for (int k = 0; k < 4; ++k)
    c[k] = p[0] * m.at(k, 0) + p[1] * m.at(k, 1) + p[2] * m.at(k, 2) + p[3] * m.at(k, 3);
  return c;
}

// llvm's unordered comparisons: a NaN coordinate is outside every plane.
uint32_t compute_clipmask(const Vec4& c) {
  uint32_t mask = 0;
  if (!(c[0] <= c[3])) mask |= kClipRight;
  if (!(0.0f <= c[0] + c[3])) mask |= kClipLeft;
  if (!(c[1] <= c[3])) mask |= kClipTop;
  if (!(0.0f <= c[1] + c[3])) mask |= kClipBottom;
  if (!(0.0f <= c[2] + c[3])) mask |= kClipNear;
  if (!(c[2] <= c[3])) mask |= kClipFar;
  return mask;
}

// draw_llvm.c generate_viewport: w' = 1/w (a true division), then
// fmuladd(x*w', scale, translate).
template <bool kFused>
void viewport_map(const Vec4& clip, const Viewport& vp, raster::RasterVertex& win) {
  const float oow = 1.0f / clip[3];
  win.x = mul_add<kFused>(clip[0] * oow, vp.scale[0], vp.translate[0]);
  win.y = mul_add<kFused>(clip[1] * oow, vp.scale[1], vp.translate[1]);
  win.z = mul_add<kFused>(clip[2] * oow, vp.scale[2], vp.translate[2]);
  win.oow = oow;
}

// The vertex stage without lighting. (The lighting milestone plugs in where
// the colour is taken.)
template <bool kFused>
void run_vertex_stage(const Context& ctx, size_t count, const Viewport& vp,
                          std::vector<ClipVertex>& out) {
  const VertexBatch& batch = ctx.batch;
  const Mat4& mvp = ctx.derived.mvp;
  out.resize(count);
  for (size_t i = 0; i < count; ++i) {
    ClipVertex& v = out[i];
    v.clip = transform_position(mvp, batch.position[i]);
    v.clipmask = compute_clipmask(v.clip);
    viewport_map<kFused>(v.clip, vp, v.win);
    // Vertex colours are clamped in the vertex stage (clamp_vertex_color).
    for (int c = 0; c < 4; ++c) v.win.color[c] = numerics::clamp01(batch.color[i][c]);
  }
}

raster::TriangleKey make_triangle_key(const Context& ctx) {
  raster::TriangleKey key;
  key.fused_mul_add = ctx.derived.fused_mul_add;
  key.flat = ctx.lighting.shade_model == GL_FLAT;
  key.depth_test = ctx.depth.test;
  key.depth_func = ctx.depth.func;
  key.depth_write = ctx.depth.write_mask;
  key.color_write_mask = 0;
  for (int c = 0; c < 4; ++c)
    if (ctx.color_buffer.write_mask[c]) key.color_write_mask |= 0xffu << (8 * c);
  // st_atom_rasterizer.c: front_ccw = (FrontFace == GL_CCW), flipped only
  // for y-bottom (FBO) surfaces; OSMesa's is a y-top window-system one, where
  // the y-flipped viewport already turns GL's winding into llvmpipe's.
  key.ccw_is_front = ctx.polygon.front_face == GL_CCW;
  if (ctx.polygon.cull) {
    key.draw_front = ctx.polygon.cull_face == GL_BACK;
    key.draw_back = ctx.polygon.cull_face == GL_FRONT;
  }
  return key;
}

// The draw module's own cull stage (draw_pipe_cull.c) runs on the clipped
// triangles whenever a primitive takes the pipeline path, i.e. when any of
// its vertices needed clipping. It decides on the float determinant, which
// can disagree with llvmpipe's fixed-point area on slivers.
bool draw_cull_rejects(const raster::TriangleKey& key, const raster::RasterVertex& v0,
                       const raster::RasterVertex& v1, const raster::RasterVertex& v2) {
  const float ex = v0.x - v2.x, ey = v0.y - v2.y;
  const float fx = v1.x - v2.x, fy = v1.y - v2.y;
  const float det = ex * fy - ey * fx;
  if (det == 0.0f) return !key.draw_back;  // zero area counts as back-facing
  const bool ccw = det < 0.0f;
  const bool front = ccw == key.ccw_is_front;
  return front ? !key.draw_front : !key.draw_back;
}

struct TriangleSink {
  const raster::TriangleKey& key;
  const raster::DrawTarget& target;
  bool run_cull_stage;
  void operator()(const raster::RasterVertex& a, const raster::RasterVertex& b,
                  const raster::RasterVertex& c) const {
    if (run_cull_stage && draw_cull_rejects(key, a, b, c)) return;
    raster::draw_triangle(key, target, a, b, c);
  }
};

// One segment (tnl/segments.h): it takes the draw pipeline when any of its
// vertices needs clipping, which changes how it is decomposed and culled.
void draw_triangle_segment(const Context& ctx, GLenum mode, const std::vector<ClipVertex>& verts,
                           const std::vector<int>& indices, const raster::TriangleKey& key,
                           const raster::DrawTarget& target, const Viewport& vp) {
  uint32_t any_clipped = 0;
  for (int i : indices) any_clipped |= verts[size_t(i)].clipmask;
  const bool pipeline = any_clipped != 0;
  const TriangleSink sink{key, target, pipeline && ctx.polygon.cull};
  const DrawPath path = pipeline ? DrawPath::kPipeline : DrawPath::kPassThrough;

  for_each_triangle(mode, int(indices.size()), path, key.flat, [&](int i0, int i1, int i2) {
    const ClipVertex& a = verts[size_t(indices[size_t(i0)])];
    const ClipVertex& b = verts[size_t(indices[size_t(i1)])];
    const ClipVertex& c = verts[size_t(indices[size_t(i2)])];
    const uint32_t mask_or = a.clipmask | b.clipmask | c.clipmask;
    if (mask_or == 0) {
      sink(a.win, b.win, c.win);
      return;
    }
    if (a.clipmask & b.clipmask & c.clipmask) return;  // wholly outside one plane
    raster::RasterVertex polygon[kMaxClippedVertices];
    const int n = clip_triangle(a, b, c, mask_or, vp, key.flat, polygon);
    for (int i = 2; i < n; ++i) sink(polygon[i - 1], polygon[i], polygon[0]);
  });
}

void draw_triangles(const Context& ctx, GLenum mode, const std::vector<ClipVertex>& verts,
                    const Viewport& vp) {
  const raster::TriangleKey key = make_triangle_key(ctx);
  if (!key.draw_front && !key.draw_back) return;
  Framebuffer* fb = ctx.draw_buffer;
  const raster::DrawTarget target{fb, 0, 0, fb->width, fb->height};
  for_each_segment(mode, int(verts.size()), [&](const std::vector<int>& indices) {
    draw_triangle_segment(ctx, mode, verts, indices, key, target, vp);
  });
}

}  // namespace

void draw_batch(Context& ctx, GLenum mode, size_t count) {
  if (!ctx.draw_buffer || count == 0) return;
  const DerivedState& d = ctx.validate();
  Viewport vp;
  for (int k = 0; k < 3; ++k) {
    vp.scale[k] = d.scale[k];
    vp.translate[k] = d.translate[k];
  }
  thread_local std::vector<ClipVertex> verts;
  if (d.fused_mul_add)
    run_vertex_stage<true>(ctx, count, vp, verts);
  else
    run_vertex_stage<false>(ctx, count, vp, verts);
  if (is_triangle_mode(mode)) draw_triangles(ctx, mode, verts, vp);
  // GL_POINTS and GL_LINE*: accepted, rasterized by the lines/points milestone.
}

}  // namespace fgl::tnl
