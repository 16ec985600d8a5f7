#include "tnl/pipeline.h"

#include <vector>

#include "numerics/numerics.h"
#include "raster/bitmap.h"
#include "raster/draw_target.h"
#include "raster/rasterizer.h"
#include "tnl/assembly.h"
#include "tnl/clip.h"
#include "tnl/lighting.h"
#include "tnl/primitive.h"
#include "tnl/segments.h"
#include "tnl/vertex.h"

namespace fgl::tnl {

namespace {

using numerics::mul_add;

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

// generate_clipmask's user planes: a multiply, then fmuladd for y, z, w;
// unordered, so a NaN distance clips.
template <bool kFused>
FGL_ALWAYS_INLINE uint32_t user_clipmask(const DerivedState& d, const Vec4& c) {
  uint32_t mask = 0;
  for (uint32_t m = d.user_clip_mask; m; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const Vec4& p = d.user_clip_plane[size_t(i)];
    float sum = p[0] * c[0];
    sum = mul_add<kFused>(p[1], c[1], sum);
    sum = mul_add<kFused>(p[2], c[2], sum);
    sum = mul_add<kFused>(p[3], c[3], sum);
    if (!(sum >= 0.0f)) mask |= 1u << (kNumFrustumPlanes + i);
  }
  return mask;
}

// draw_llvm.c generate_viewport: w' = 1/w (a true division), then
// fmuladd(x*w', scale, translate).
template <bool kFused>
FGL_ALWAYS_INLINE void viewport_map(const Vec4& clip, const Viewport& vp, raster::RasterVertex& win) {
  const float oow = 1.0f / clip[3];
  win.x = mul_add<kFused>(clip[0] * oow, vp.scale[0], vp.translate[0]);
  win.y = mul_add<kFused>(clip[1] * oow, vp.scale[1], vp.translate[1]);
  win.z = mul_add<kFused>(clip[2] * oow, vp.scale[2], vp.translate[2]);
  win.oow = oow;
}

void clamp_color(const Vec4& in, std::array<float, 4>& out) {
  for (int c = 0; c < 4; ++c) out[size_t(c)] = numerics::clamp01(in[size_t(c)]);
}

// The vertex stage: position, clip test, viewport map, then the colour,
// lit or passed through. Colours are clamped here (clamp_vertex_color).
template <bool kFused>
FGL_ALWAYS_INLINE void run_vertex_stage(const Context& ctx, const LightingSetup& lighting,
                                        size_t count, const Viewport& vp,
                                        std::vector<ClipVertex>& out) {
  const VertexBatch& batch = ctx.batch;
  const Mat4& mvp = ctx.derived.mvp;
  out.resize(count);
  for (size_t i = 0; i < count; ++i) {
    ClipVertex& v = out[i];
    // ((x*c0 + y*c1) + z*c2) + w*c3 with the MVP's columns: the fixed-function
    // program's MUL/MAD chain with MAD split (ffvertex_prog.c, lower_ffma32).
    v.clip = transform_point(mvp, batch.position[i].data());
    v.clipmask = compute_clipmask(v.clip) | user_clipmask<kFused>(ctx.derived, v.clip);
    viewport_map<kFused>(v.clip, vp, v.win);
    if (!lighting.enabled) {
      clamp_color(batch.color[i], v.win.color);
      continue;
    }
    LitColors lit;
    lighting.light_vertex(lighting, batch.position[i], batch.normal[i],
                          batch.materials[batch.material_index[i]], batch.color[i], lit);
    clamp_color(lit.front0, v.win.color);
    clamp_color(lit.front1, v.win.spec);
    if (!lighting.two_side) continue;  // back colours are read only then
    clamp_color(lit.back0, v.back_color);
    clamp_color(lit.back1, v.back_spec);
  }
}

// The vertex stage's entry points (FGL_FMA_KERNEL: the fused one is compiled
// for FMA).
FGL_FMA_KERNEL void run_vertex_stage_fused(const Context& ctx, const LightingSetup& lighting,
                                           size_t count, const Viewport& vp,
                                           std::vector<ClipVertex>& out) {
  run_vertex_stage<true>(ctx, lighting, count, vp, out);
}

void run_vertex_stage_unfused(const Context& ctx, const LightingSetup& lighting, size_t count,
                              const Viewport& vp, std::vector<ClipVertex>& out) {
  run_vertex_stage<false>(ctx, lighting, count, vp, out);
}

raster::RasterKey make_raster_key(const Context& ctx, const LightingSetup& lighting,
                                  bool color_varying) {
  raster::RasterKey key = fragment_key(ctx);
  key.flat = ctx.lighting.shade_model == GL_FLAT;
  if (!lighting.enabled && !color_varying) {
    key.constant_color = true;
    key.flat = true;
    clamp_color(vertex_color(ctx), key.constant_rgba);  // STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED
  }
  key.separate_specular = lighting.enabled && lighting.separate_specular;
  const PolygonState& poly = ctx.polygon;
  key.polygon_offset = (poly.offset_fill || poly.offset_line || poly.offset_point) &&
                       (poly.offset_factor != 0.0f || poly.offset_units != 0.0f);
  if (key.polygon_offset) {
    // util_get_depth_format_mrd: 1 / (2^bits - 1), 24 bits without a depth buffer.
    const int bits = ctx.draw_buffer && ctx.draw_buffer->depth_bits() == 16 ? 16 : 24;
    const double mrd = 1.0 / double((1u << bits) - 1);
    key.offset_units = float(double(poly.offset_units) * mrd * 2.0);
    key.offset_scale = poly.offset_factor;
  }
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

// The vertices of one draw in primitive order: the vertex stage's output,
// through the element list of an indexed draw, whose repeated indices were
// transformed and lit once (as the draw module's vertex cache does; a
// vertex's results do not depend on how often it is used).
struct DrawVertices {
  const std::vector<ClipVertex>& processed;
  const uint32_t* elements;  // nullptr: the i-th processed vertex is the i-th
  size_t count;
  const ClipVertex& operator[](size_t i) const { return processed[elements ? elements[i] : i]; }
  size_t size() const { return count; }
};

// The float determinant of the draw module's cull stage (draw_pipe_cull.c),
// on window positions: e = v0 - v2, f = v1 - v2, det = ex*fy - ey*fx.
float draw_determinant(const raster::RasterVertex& v0, const raster::RasterVertex& v1,
                       const raster::RasterVertex& v2) {
  const float ex = v0.x - v2.x, ey = v0.y - v2.y;
  const float fx = v1.x - v2.x, fy = v1.y - v2.y;
  return ex * fy - ey * fx;
}

// The cull stage runs on the clipped triangles whenever a primitive takes
// the pipeline path; it can disagree with llvmpipe's fixed-point area on
// slivers.
bool draw_cull_rejects(const raster::RasterKey& key, float det) {
  if (det == 0.0f) return !key.draw_back;  // zero area counts as back-facing
  const bool ccw = det < 0.0f;
  const bool front = ccw == key.ccw_is_front;
  return front ? !key.draw_front : !key.draw_back;
}

// What the draw pipeline does with a triangle before llvmpipe's setup: the
// cull stage, then two-sided lighting's colour swap (draw_pipe_twoside.c:
// back-facing when det * (front_ccw ? -1 : 1) < 0).
struct TriangleSink {
  const raster::RasterKey& key;
  const raster::DrawTarget& target;
  bool run_cull_stage;
  bool two_side;
  void operator()(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) const {
    if (!run_cull_stage && !two_side) {
      raster::draw_triangle(key, target, a.win, b.win, c.win);
      return;
    }
    const float det = draw_determinant(a.win, b.win, c.win);
    if (run_cull_stage && draw_cull_rejects(key, det)) return;
    if (two_side && det * (key.ccw_is_front ? -1.0f : 1.0f) < 0.0f) {
      raster::RasterVertex v[3] = {a.win, b.win, c.win};
      const ClipVertex* src[3] = {&a, &b, &c};
      for (int i = 0; i < 3; ++i) {
        v[i].color = src[i]->back_color;
        v[i].spec = src[i]->back_spec;
      }
      raster::draw_triangle(key, target, v[0], v[1], v[2]);
      return;
    }
    raster::draw_triangle(key, target, a.win, b.win, c.win);
  }
};

// One segment (tnl/segments.h): it takes the draw pipeline when any of its
// vertices needs clipping, which changes how it is decomposed and culled.
void draw_triangle_segment(const Context& ctx, GLenum mode, const DrawVertices& verts,
                           const std::vector<int>& indices, const raster::RasterKey& key,
                           const raster::DrawTarget& target, const Viewport& vp, bool two_side,
                           DrawKind kind) {
  // llvmpipe's uses_constant_interp: a flat-shaded colour the fragment
  // program actually reads; it decides the quad split and copy_flat.
  const bool constant_interp = key.flat && !key.constant_color;
  uint32_t any_clipped = 0;
  for (int i : indices) any_clipped |= verts[size_t(i)].clipmask;
  // Two-sided lighting always needs the pipeline (draw_need_pipeline).
  const bool pipeline = any_clipped != 0 || two_side;
  const TriangleSink sink{key, target, pipeline && ctx.polygon.cull, two_side};
  const DrawPath path = pipeline                   ? DrawPath::kPipeline
                        : kind == DrawKind::kIndexed ? DrawPath::kPassThroughIndexed
                                                     : DrawPath::kPassThrough;

  for_each_triangle(mode, int(indices.size()), path, constant_interp, [&](int i0, int i1, int i2) {
    const ClipVertex& a = verts[size_t(indices[size_t(i0)])];
    const ClipVertex& b = verts[size_t(indices[size_t(i1)])];
    const ClipVertex& c = verts[size_t(indices[size_t(i2)])];
    const uint32_t mask_or = a.clipmask | b.clipmask | c.clipmask;
    if (mask_or == 0) {
      sink(a, b, c);
      return;
    }
    if (a.clipmask & b.clipmask & c.clipmask) return;  // wholly outside one plane
    ClipVertex polygon[kMaxClippedVertices];
    const int n = clip_triangle(a, b, c, mask_or, vp, constant_interp, polygon);
    for (int i = 2; i < n; ++i) sink(polygon[i - 1], polygon[i], polygon[0]);
  });
}

void draw_triangles(const Context& ctx, const LightingSetup& lighting, GLenum mode,
                    const DrawVertices& verts, const Viewport& vp, DrawKind kind,
                    bool color_varying) {
  const raster::RasterKey key = make_raster_key(ctx, lighting, color_varying);
  if (!key.draw_front && !key.draw_back) return;
  const raster::DrawTarget target = raster::draw_target(ctx);
  if (target.x0 >= target.x1 || target.y0 >= target.y1) return;
  const bool two_side = lighting.enabled && lighting.two_side;
  const int max_segment = kind == DrawKind::kIndexed ? kMaxIndexedSegmentVertices : 0;
  for_each_segment(mode, int(verts.size()), max_segment, [&](const std::vector<int>& indices) {
    draw_triangle_segment(ctx, mode, verts, indices, key, target, vp, two_side, kind);
  });
}

// Mesa's CLAMP (util/macros.h), as st_atom_rasterizer.c applies it to the
// line width and point size: a NaN becomes the minimum.
float clamp_size(float size, float lo, float hi) { return size > lo ? (size > hi ? hi : size) : lo; }

void draw_lines(const Context& ctx, const LightingSetup& lighting, GLenum mode,
                const DrawVertices& verts, const Viewport& vp, bool color_varying) {
  const raster::RasterKey key = make_raster_key(ctx, lighting, color_varying);
  const raster::DrawTarget target = raster::draw_target(ctx);
  if (target.x0 >= target.x1 || target.y0 >= target.y1) return;
  const float width = clamp_size(ctx.line.width, kMinLineWidth, kMaxLineWidth);
  const bool constant_interp = key.flat && !key.constant_color;
  for_each_line(mode, int(verts.size()), [&](int i0, int i1) {
    const ClipVertex& a = verts[size_t(i0)];
    const ClipVertex& b = verts[size_t(i1)];
    if ((a.clipmask | b.clipmask) == 0) return raster::draw_line(key, target, a.win, b.win, width);
    if (a.clipmask & b.clipmask) return;  // wholly outside one plane
    ClipVertex ends[2];
    if (clip_line(a, b, a.clipmask | b.clipmask, vp, constant_interp, ends))
      raster::draw_line(key, target, ends[0].win, ends[1].win, width);
  });
}

// clip_point: a point whose centre is outside any plane is dropped whole
// (no guard band with a depth buffer, as OSMesa's contexts have).
void draw_points(const Context& ctx, const LightingSetup& lighting,
                 const DrawVertices& verts, bool color_varying) {
  const raster::RasterKey key = make_raster_key(ctx, lighting, color_varying);
  const raster::DrawTarget target = raster::draw_target(ctx);
  if (target.x0 >= target.x1 || target.y0 >= target.y1) return;
  const float size = clamp_size(ctx.point.size, kMinPointSize, kMaxPointSize);
  for (size_t i = 0; i < verts.size(); ++i)
    if (verts[i].clipmask == 0) raster::draw_point(key, target, verts[i].win, size);
}

}  // namespace

raster::RasterKey fragment_key(const Context& ctx) {
  raster::RasterKey key;
  key.fused_mul_add = ctx.derived.fused_mul_add;
  key.depth_test = ctx.depth.test;
  key.depth_func = ctx.depth.func;
  key.depth_write = ctx.depth.write_mask;
  key.alpha_test = ctx.color_buffer.alpha_test && ctx.color_buffer.alpha_func != GL_ALWAYS;
  key.alpha_func = ctx.color_buffer.alpha_func;
  key.alpha_ref =
      numerics::float_to_unorm8(numerics::clamp01_nan_to_one(ctx.color_buffer.alpha_ref));
  key.stencil_test = ctx.stencil.test && ctx.draw_buffer && ctx.draw_buffer->has_stencil();
  for (size_t i = 0; i < 2; ++i) {
    const StencilFace& f = ctx.stencil.face[i];
    key.stencil[i] = {f.func,  f.fail, f.zfail, f.zpass, uint32_t(std::clamp(f.ref, 0, 255)),
                      f.value_mask & 0xffu, f.write_mask & 0xffu};
  }
  const ColorBufferState& cb = ctx.color_buffer;
  key.logic_op = cb.logic_op;
  key.logic_op_mode = cb.logic_op_mode;
  key.blend = cb.blend;
  for (int c = 0; c < 4; ++c) {
    key.blend_src[size_t(c)] = c < 3 ? cb.blend_src_rgb : cb.blend_src_alpha;
    key.blend_dst[size_t(c)] = c < 3 ? cb.blend_dst_rgb : cb.blend_dst_alpha;
    key.blend_equation[size_t(c)] = c < 3 ? cb.blend_equation_rgb : cb.blend_equation_alpha;
    key.blend_constant[size_t(c)] = numerics::float_to_unorm8(cb.blend_color[size_t(c)]);
  }
  key.color_write_mask = cb.color_write_bits();
  return key;
}

void draw_batch(Context& ctx, GLenum mode, size_t count, DrawKind kind, bool color_varying) {
  if (!ctx.draw_buffer || count == 0) return;
  raster::flush_bitmap_cache(ctx);  // prepare_draw: the bitmaps before this draw
  const DerivedState& d = ctx.validate();
  Viewport vp;
  vp.user_planes = &d.user_clip_plane;
  for (int k = 0; k < 3; ++k) {
    vp.scale[k] = d.scale[k];
    vp.translate[k] = d.translate[k];
  }
  thread_local std::vector<ClipVertex> processed;
  const VertexBatch& batch = ctx.batch;
  const bool indexed = !batch.elements.empty();
  const size_t unique = indexed ? batch.size() : count;
  const LightingSetup lighting = setup_lighting(ctx);
  const numerics::DenormalsAreZero daz;  // from here on, as inside draw_vbo
  if (d.fused_mul_add)
    run_vertex_stage_fused(ctx, lighting, unique, vp, processed);
  else
    run_vertex_stage_unfused(ctx, lighting, unique, vp, processed);
  const DrawVertices verts{processed, indexed ? batch.elements.data() : nullptr, count};
  if (mode == GL_POINTS)
    draw_points(ctx, lighting, verts, color_varying);
  else if (is_line_mode(mode))
    draw_lines(ctx, lighting, mode, verts, vp, color_varying);
  else
    draw_triangles(ctx, lighting, mode, verts, vp, kind, color_varying);
}

}  // namespace fgl::tnl
