#include "tnl/assembly.h"

#include <algorithm>

#include "tnl/lighting.h"
#include "tnl/pipeline.h"

namespace fgl::tnl {

namespace {

// PIPE_CAP_GL_BEGIN_END_BUFFER_SIZE (u_screen.c) and VBO_MAX_PRIM (vbo.h).
constexpr size_t kBufferBytes = 512 * 1024;
constexpr int kMaxPrims = 64;

// 3-vertex strips and fans become triangles, so they can merge.
GLenum converted_mode(GLenum mode, size_t count) {
  if ((mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN) && count == 3) return GL_TRIANGLES;
  if (mode == GL_LINE_STRIP && count == 2) return GL_LINES;
  return mode;
}

// Independent primitives merge when the earlier one holds whole primitives.
bool can_merge(GLenum pending_mode, size_t pending_count, GLenum mode) {
  if (pending_mode != mode) return false;
  switch (mode) {
    case GL_POINTS: return true;
    case GL_LINES: return pending_count % 2 == 0;
    case GL_TRIANGLES: return pending_count % 3 == 0;
    case GL_QUADS: return pending_count % 4 == 0;
    default: return false;
  }
}

// vbo_compute_max_verts: one vertex is always kept free (for line loops).
size_t compute_max_vert(const VboState& vbo) {
  if (vbo.vertex_size() == 0) return 0;
  const size_t n = (kBufferBytes - vbo.buffer_used) / (size_t(vbo.vertex_size()) * sizeof(float));
  return n == 0 ? 0 : n - 1;
}

// The attributes that are per vertex in a draw of the stored vertices: the
// ones in the vertex format.
void mark_varying_attributes(Context& ctx) {
  ctx.batch.edge_varying = ctx.vbo.edge_flag_size != 0;
  ctx.batch.secondary_color_varying = ctx.vbo.secondary_color_size != 0;
}

void draw_pending(Context& ctx) {
  if (ctx.pending_count == 0) return;
  mark_varying_attributes(ctx);
  draw_batch(ctx, ctx.pending_mode, ctx.pending_count, DrawKind::kLinear, ctx.vbo.color_size != 0);
  ctx.batch.keep_vertices(false, ctx.pending_count);  // the drawn ones go
  ctx.pending_count = 0;
}

// vbo_exec_vtx_flush with a persistent mapping: the stored vertices are
// consumed; a new buffer is started once less than 1 KiB is left.
void account_flush(Context& ctx) {
  VboState& vbo = ctx.vbo;
  flush_draw_module(ctx);  // every prim of the flushed buffer was one draw
  vbo.buffer_used += vbo.vert_count * size_t(vbo.vertex_size()) * sizeof(float);
  if (!(kBufferBytes > vbo.buffer_used + 1024)) vbo.buffer_used = 0;
  vbo.max_vert = compute_max_vert(vbo);
  vbo.vert_count = 0;
  vbo.prim_count = 0;
}

// vbo_copy_vertices: how many trailing vertices of a primitive cut short must
// start its continuation, and how many of the stored ones are drawn now.
struct WrapCut {
  size_t drawn;
  size_t copied_from;  // copy [copied_from, count) (fans: vertex 0 too)
  bool copy_first;
};

WrapCut wrap_cut(GLenum mode, size_t count) {
  switch (mode) {
    case GL_POINTS: return {count, count, false};
    case GL_LINES: return {count, count - count % 2, false};
    case GL_TRIANGLES: return {count, count - count % 3, false};
    case GL_QUADS: return {count, count - count % 4, false};
    case GL_LINE_STRIP: return {count, count - std::min<size_t>(1, count), false};
    case GL_TRIANGLE_FAN:
    case GL_POLYGON:
    case GL_LINE_LOOP:
      if (count <= 1) return {count, 0, false};
      return {count, count - 1, true};
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP: {
      // An even number of strip triangles keeps the facing of the rest.
      const size_t drawn = mode == GL_TRIANGLE_STRIP ? count - count % 2 : count;
      const size_t copy = count <= 1 ? count : 2 + count % 2;
      return {drawn, count - copy, false};
    }
    default: return {count, count, false};
  }
}

}  // namespace

// vbo_exec_wrap_buffers: draws everything stored, including the primitive in
// progress cut at its current length, and restarts that primitive from the
// vertices it still needs.
void wrap_buffers(Context& ctx) {
  VboState& vbo = ctx.vbo;
  draw_pending(ctx);
  if (!ctx.inside_begin_end) {
    account_flush(ctx);
    return;
  }
  const size_t count = ctx.batch.size();
  const WrapCut cut = wrap_cut(ctx.begin_mode, count);
  mark_varying_attributes(ctx);
  draw_batch(ctx, ctx.begin_mode, cut.drawn, DrawKind::kLinear, vbo.color_size != 0);
  VertexBatch& b = ctx.batch;
  b.keep_vertices(cut.copy_first, cut.copied_from);
  b.elements.clear();
  b.edge_varying = b.secondary_color_varying = false;
  account_flush(ctx);
  vbo.prim_count = 1;
  vbo.vert_count = ctx.batch.size();
}

namespace {

// vbo_exec_copy_to_current for the values only the template holds.
void copy_template_to_current(Context& ctx) {
  VboState& vbo = ctx.vbo;
  for (int a = 0; vbo.stale != 0; ++a) {
    if (!(vbo.stale & attrib_bit(VboAttrib(a)))) continue;
    vbo.stale &= ~attrib_bit(VboAttrib(a));
    set_current_attrib(ctx, VboAttrib(a), vbo.template_value[size_t(a)]);
  }
}

// vbo_exec_copy_to_current + vbo_reset_all_attr.
void reset_format(Context& ctx) {
  VboState& vbo = ctx.vbo;
  copy_template_to_current(ctx);
  if (vbo.color_size == 3) ctx.current.color[3] = 1.0f;
  vbo.position_size = vbo.color_size = vbo.color_active_size = vbo.normal_size = 0;
  vbo.edge_flag_size = vbo.secondary_color_size = vbo.fog_coord_size = 0;
  vbo.texcoord_size.fill(0);
}

}  // namespace

// vbo_exec_wrap_upgrade_vertex: the format grows, which flushes first.
void upgrade_attribute(Context& ctx, VboAttrib attrib, int components) {
  VboState& vbo = ctx.vbo;
  const size_t last_count = vbo.vert_count;
  const int old_size = format_size(vbo, attrib);
  wrap_buffers(ctx);
  copy_template_to_current(ctx);
  // Attributes given outside glBegin/glEnd are isolated from big batches.
  if (!ctx.inside_begin_end && old_size == 0 && last_count > 8 && vbo.vertex_size() != 0)
    reset_format(ctx);
  format_size(vbo, attrib) = components;
  if (attrib == VboAttrib::kColor) vbo.color_active_size = components;
  vbo.max_vert = compute_max_vert(vbo);
  // vbo_exec_wrap_upgrade_vertex fills a new attribute of the vertices it
  // kept from the current value, cut to the new size (the rest defaults).
  VertexBatch& b = ctx.batch;
  const CurrentState& current = ctx.current;
  if (attrib == VboAttrib::kSecondaryColor)
    b.secondary_color.resize(b.size(), current.secondary_color);
  if (attrib == VboAttrib::kFogCoord) b.fog_coord.resize(b.size(), current.fog_coord);
  if (attrib == VboAttrib::kEdgeFlag) b.edge.resize(b.size(), b.drawn_edge(current.edge_flag));
  if (const int unit = texcoord_unit(attrib); unit >= 0 && old_size == 0)
    for (Vec4& t : ctx.batch.texcoord[size_t(unit)])
      for (int k = components; k < 4; ++k) t[size_t(k)] = k == 3 ? 1.0f : 0.0f;
}

void begin_primitive(Context& ctx, GLenum mode) {
  VboState& vbo = ctx.vbo;
  if (vbo.vertex_size() != 0 && vbo.position_size == 0) {
    draw_pending(ctx);
    if (vbo.vert_count) account_flush(ctx);
    reset_format(ctx);
    vbo.stored = false;
  }
  ++vbo.prim_count;
  ctx.inside_begin_end = true;
  ctx.begin_mode = mode;
}

void end_primitive(Context& ctx) {
  ctx.inside_begin_end = false;
  VboState& vbo = ctx.vbo;
  const size_t count = ctx.batch.size() - ctx.pending_count;
  if (count) vbo.stored = true;
  const GLenum mode = converted_mode(ctx.begin_mode, count);
  if (ctx.pending_count > 0 && can_merge(ctx.pending_mode, ctx.pending_count, mode)) {
    ctx.pending_count += count;
    --vbo.prim_count;
  } else {
    draw_pending(ctx);
    ctx.pending_mode = mode;
    ctx.pending_count = count;
  }
  if (vbo.prim_count == kMaxPrims) {
    draw_pending(ctx);
    account_flush(ctx);
  }
}

void flush_vertices(Context& ctx) {
  if (!ctx.vbo.stored) return;
  draw_pending(ctx);
  ctx.batch.clear();
  // vbo_exec_vtx_flush runs only with vertices (a flush marked stored by
  // FLUSH_CURRENT draws nothing).
  if (ctx.vbo.vert_count) account_flush(ctx);
  reset_format(ctx);
  ctx.vbo.stored = ctx.vbo.update_current = false;
}

void flush_current(Context& ctx) {
  VboState& vbo = ctx.vbo;
  // vbo_exec_FlushVertices does nothing between glBegin and glEnd.
  if (!vbo.update_current || ctx.inside_begin_end) return;
  vbo.update_current = false;
  vbo.stored = true;
  copy_template_to_current(ctx);
}

void flush_for_draw(Context& ctx) {
  if (ctx.vbo.stored)
    flush_vertices(ctx);
  else
    flush_current(ctx);
}

Vec4 current_attrib(const Context& ctx, VboAttrib attrib) {
  const CurrentState& c = ctx.current;
  switch (attrib) {
    case VboAttrib::kColor: return c.color;
    case VboAttrib::kNormal: return {c.normal[0], c.normal[1], c.normal[2], 1.0f};
    case VboAttrib::kEdgeFlag: return {c.edge_flag, 0.0f, 0.0f, 1.0f};
    case VboAttrib::kSecondaryColor: return c.secondary_color;
    case VboAttrib::kFogCoord: return {c.fog_coord, 0.0f, 0.0f, 1.0f};
    case VboAttrib::kPosition: return {};
    default: return c.texcoord[size_t(texcoord_unit(attrib))];
  }
}

void set_current_attrib(Context& ctx, VboAttrib attrib, const Vec4& v) {
  CurrentState& c = ctx.current;
  switch (attrib) {
    case VboAttrib::kColor:
      c.color = v;
      if (ctx.lighting.color_material) track_color_material(ctx);
      break;
    case VboAttrib::kNormal: c.normal = {v[0], v[1], v[2]}; break;
    case VboAttrib::kEdgeFlag: c.edge_flag = v[0]; break;
    case VboAttrib::kSecondaryColor: c.secondary_color = {v[0], v[1], v[2], 1.0f}; break;
    case VboAttrib::kFogCoord: c.fog_coord = v[0]; break;
    case VboAttrib::kPosition: break;
    default: c.texcoord[size_t(texcoord_unit(attrib))] = v; break;
  }
}

void copy_list_value_to_current(Context& ctx, VboAttrib attrib, const Vec4& value) {
  VboState& vbo = ctx.vbo;
  if (format_size(vbo, attrib) != 0 && !(vbo.stale & attrib_bit(attrib))) {
    vbo.template_value[size_t(attrib)] = current_attrib(ctx, attrib);
    vbo.stale |= attrib_bit(attrib);
  }
  set_current_attrib(ctx, attrib, value);
}

void apply_stale_template(Context& ctx) {
  const VboState& vbo = ctx.vbo;
  VertexBatch& b = ctx.batch;
  const auto stale = [&](VboAttrib a) -> const Vec4* {
    return vbo.stale & attrib_bit(a) ? &vbo.template_value[size_t(a)] : nullptr;
  };
  if (const Vec4* v = stale(VboAttrib::kColor)) {
    b.color.back() = *v;
    if (vbo.color_size == 3) b.color.back()[3] = 1.0f;
  }
  if (const Vec4* v = stale(VboAttrib::kNormal)) b.normal.back() = {(*v)[0], (*v)[1], (*v)[2]};
  // The three kept only while in the format, so only if this vertex has one.
  const auto has = [&](size_t n) { return n == b.size(); };
  if (const Vec4* v = stale(VboAttrib::kSecondaryColor); v && has(b.secondary_color.size()))
    b.secondary_color.back() = *v;
  if (const Vec4* v = stale(VboAttrib::kFogCoord); v && has(b.fog_coord.size()))
    b.fog_coord.back() = (*v)[0];
  if (const Vec4* v = stale(VboAttrib::kEdgeFlag); v && has(b.edge.size()))
    b.edge.back() = b.drawn_edge((*v)[0]);
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (const Vec4* v = stale(texcoord_attrib(u)); v && !b.texcoord[size_t(u)].empty())
      b.texcoord[size_t(u)].back() = *v;
}

}  // namespace fgl::tnl
