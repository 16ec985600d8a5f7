// Immediate-mode primitive assembly with Mesa's vbo semantics.
//
// llvmpipe's output depends on how Mesa cuts the glBegin/glEnd stream into
// draws: consecutive independent primitives of one mode merge into a single
// draw; a growing vertex format or a full vertex buffer flushes mid-stream
// (splitting a primitive, with vertices copied into the continuation); and
// state changes flush what is stored. Each draw then decides on its own
// whether it needs the draw pipeline (any vertex clipped). FixedGL reproduces
// those cut points, keeping the values exactly as the caller gave them.
#pragma once

#include "state/context.h"

namespace fgl::tnl {

// The vertex attributes whose size is part of the vertex format; the
// texture coordinates of unit u are kTexCoord + u (texcoord_attrib).
enum class VboAttrib { kPosition, kColor, kNormal, kEdgeFlag, kSecondaryColor, kFogCoord, kTexCoord };
constexpr int kVboAttribCount = int(VboAttrib::kTexCoord) + kMaxTextureUnits;
static_assert(kVboAttribCount == int(std::tuple_size_v<decltype(VboState::template_value)>));

constexpr VboAttrib texcoord_attrib(int unit) { return VboAttrib(int(VboAttrib::kTexCoord) + unit); }
// The unit of a texture coordinate attribute, -1 for the others.
constexpr int texcoord_unit(VboAttrib a) {
  return a >= VboAttrib::kTexCoord ? int(a) - int(VboAttrib::kTexCoord) : -1;
}

// The attribute's bit in VboState's masks (stale).
constexpr uint32_t attrib_bit(VboAttrib a) { return 1u << int(a); }

// The attribute's size in the vertex format (0: absent).
inline int& format_size(VboState& vbo, VboAttrib a) {
  switch (a) {
    case VboAttrib::kPosition: return vbo.position_size;
    case VboAttrib::kColor: return vbo.color_size;
    case VboAttrib::kEdgeFlag: return vbo.edge_flag_size;
    case VboAttrib::kSecondaryColor: return vbo.secondary_color_size;
    case VboAttrib::kFogCoord: return vbo.fog_coord_size;
    case VboAttrib::kNormal: return vbo.normal_size;
    default: return vbo.texcoord_size[size_t(texcoord_unit(a))];
  }
}

// fix_up_attribute's rare case: the format grows to `components`.
void upgrade_attribute(Context& ctx, VboAttrib attrib, int components);

// Called by glVertex/glColor/glNormal/glTexCoord/glEdgeFlag with the number
// of components they send, before the value is stored
// (vbo_exec_fixup_vertex and vbo_exec_wrap_upgrade_vertex). Inline: every
// attribute command of every vertex comes through here.
inline void fix_up_attribute(Context& ctx, VboAttrib attrib, int components) {
  VboState& vbo = ctx.vbo;
  if (attrib != VboAttrib::kPosition) vbo.update_current = true;  // not for glVertex
  vbo.stale &= ~attrib_bit(attrib);  // the command writes the template, then the current value
  if (components > format_size(vbo, attrib)) return upgrade_attribute(ctx, attrib, components);
  // Only colours vary in size below the format size (glColor3f vs glColor4f).
  if (attrib == VboAttrib::kColor && components < vbo.color_active_size) {
    ctx.current.color[3] = 1.0f;  // the dropped component takes its default
    vbo.color_active_size = components;
  }
}

// glBegin: Mesa first flushes attributes stored without a position.
void begin_primitive(Context& ctx, GLenum mode);

void wrap_buffers(Context& ctx);

// A vertex has been appended to ctx.batch: wraps the buffer when full.
inline void vertex_stored(Context& ctx) {
  VboState& vbo = ctx.vbo;
  if (++vbo.vert_count >= vbo.max_vert) wrap_buffers(ctx);
}

// glEnd: closes the primitive in progress, merging it into the pending one
// when Mesa would (vbo_exec.c vbo_try_prim_conversion, vbo_merge_draws).
void end_primitive(Context& ctx);

// FLUSH_VERTICES of a state-changing command: when vertices are stored,
// draws them and resets the vertex format (vbo_exec_FlushVertices).
void flush_vertices(Context& ctx);

// FLUSH_CURRENT (glNewList, glCallList): after an attribute command, Mesa
// copies its vertex template to the current values but keeps the vertex
// format, and marks stored vertices as if there were some, so the next
// FLUSH_VERTICES resets the format even when none were stored.
void flush_current(Context& ctx);

// FLUSH_FOR_DRAW before a display list's vertices are drawn: all of
// FLUSH_VERTICES when vertices are marked stored, else FLUSH_CURRENT.
void flush_for_draw(Context& ctx);

// An attribute's current value as four floats, and setting it (with
// GL_COLOR_MATERIAL's tracking for the colour).
Vec4 current_attrib(const Context& ctx, VboAttrib attrib);
void set_current_attrib(Context& ctx, VboAttrib attrib, const Vec4& value);

// playback_copy_to_current: a display list's last value of an attribute
// becomes current; while the immediate-mode format holds the attribute,
// Mesa's vertex template keeps the value it had (VboState::stale).
void copy_list_value_to_current(Context& ctx, VboAttrib attrib, const Vec4& value);

// The vertex just appended to ctx.batch takes the template's values where
// they differ from the current ones (only while VboState::stale is set).
void apply_stale_template(Context& ctx);

// The colour a stored vertex carries: a 3-component colour attribute is
// fetched with alpha 1.
inline Vec4 vertex_color(const Context& ctx) {
  Vec4 c = ctx.current.color;
  if (ctx.vbo.color_size == 3) c[3] = 1.0f;
  return c;
}

}  // namespace fgl::tnl
