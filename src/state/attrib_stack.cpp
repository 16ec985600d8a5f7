#include "state/attrib_stack.h"

#include "lists/display_list.h"
#include "state/enables.h"

namespace fgl {

namespace {

// The groups FixedGL keeps, each with the bit that selects it. Capabilities
// that live inside a group (GL_DEPTH_TEST in the depth group, ...) travel
// with it, as the spec lists them under both bits.
template <class F>
void for_each_group(F&& f) {
  f(GLbitfield(GL_CURRENT_BIT), &AttribSnapshot::current, &Context::current);
  f(GLbitfield(GL_TRANSFORM_BIT), &AttribSnapshot::transform, &Context::transform);
  f(GLbitfield(GL_VIEWPORT_BIT), &AttribSnapshot::viewport, &Context::viewport);
  f(GLbitfield(GL_DEPTH_BUFFER_BIT), &AttribSnapshot::depth, &Context::depth);
  f(GLbitfield(GL_COLOR_BUFFER_BIT), &AttribSnapshot::color_buffer, &Context::color_buffer);
  f(GLbitfield(GL_STENCIL_BUFFER_BIT), &AttribSnapshot::stencil, &Context::stencil);
  f(GLbitfield(GL_ACCUM_BUFFER_BIT), &AttribSnapshot::accum, &Context::accum);
  f(GLbitfield(GL_SCISSOR_BIT), &AttribSnapshot::scissor, &Context::scissor);
  f(GLbitfield(GL_POLYGON_BIT), &AttribSnapshot::polygon, &Context::polygon);
  f(GLbitfield(GL_LIGHTING_BIT), &AttribSnapshot::lighting, &Context::lighting);
  f(GLbitfield(GL_HINT_BIT), &AttribSnapshot::hint, &Context::hint);
  f(GLbitfield(GL_LINE_BIT), &AttribSnapshot::line, &Context::line);
  f(GLbitfield(GL_POINT_BIT), &AttribSnapshot::point, &Context::point);
  f(GLbitfield(GL_PIXEL_MODE_BIT), &AttribSnapshot::pixel_mode, &Context::pixel_mode);
  f(GLbitfield(GL_FOG_BIT), &AttribSnapshot::fog, &Context::fog);
  f(GLbitfield(GL_POLYGON_STIPPLE_BIT), &AttribSnapshot::polygon_stipple,
    &Context::polygon_stipple);
  f(GLbitfield(GL_EVAL_BIT), &AttribSnapshot::eval, &Context::eval);
  // Every unit's enables, bindings and environment, and the active unit.
  // Not followed: Mesa's GL_TEXTURE_BIT also saves and restores the bound
  // objects' parameters.
  f(GLbitfield(GL_TEXTURE_BIT), &AttribSnapshot::texture, &Context::texture);
}

}  // namespace

AttribSnapshot save_attribs(Context& ctx, GLbitfield mask) {
  AttribSnapshot s;
  s.mask = mask;
  for_each_group([&](GLbitfield bit, auto snap_member, auto ctx_member) {
    if (mask & bit) s.*snap_member = ctx.*ctx_member;
  });
  if (mask & GL_LIST_BIT) s.list_base = ctx.lists->base;
  if (mask & GL_ENABLE_BIT)
    for (const EnableCap& cap : enable_caps()) {
      if (!cap.saved) continue;
      if (!cap.unit_flag) {
        s.enables.push_back(enable_flag(ctx, cap));
        continue;
      }
      for (TextureUnitState& u : ctx.texture.unit) s.enables.push_back(cap.unit_flag(u));
    }
  return s;
}

void restore_attribs(Context& ctx, const AttribSnapshot& s) {
  const bool color_sum = ctx.fog.color_sum;  // not part of GL_FOG_BIT in Mesa
  for_each_group([&](GLbitfield bit, auto snap_member, auto ctx_member) {
    if (s.mask & bit) ctx.*ctx_member = s.*snap_member;
  });
  ctx.fog.color_sum = color_sum;
  if (s.mask & GL_LIST_BIT) ctx.lists->base = s.list_base;
  if (s.mask & GL_ENABLE_BIT) {
    size_t i = 0;
    for (const EnableCap& cap : enable_caps()) {
      if (!cap.saved) continue;
      if (!cap.unit_flag) {
        enable_flag(ctx, cap) = s.enables[i++];
        continue;
      }
      for (TextureUnitState& u : ctx.texture.unit) cap.unit_flag(u) = s.enables[i++];
    }
  }
  ctx.update_texcoord_units();
  // Restored materials must reach vertices stored from now on.
  ++ctx.lighting.material_serial;
  ctx.dirty = true;
}

ClientAttribSnapshot save_client_attribs(const Context& ctx, GLbitfield mask) {
  ClientAttribSnapshot s;
  s.mask = mask;
  if (mask & GL_CLIENT_PIXEL_STORE_BIT) {
    s.pack = ctx.pack;
    s.unpack = ctx.unpack;
  }
  if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) s.arrays = ctx.arrays;
  return s;
}

void restore_client_attribs(Context& ctx, const ClientAttribSnapshot& s) {
  if (s.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    ctx.pack = s.pack;
    ctx.unpack = s.unpack;
  }
  if (s.mask & GL_CLIENT_VERTEX_ARRAY_BIT) ctx.arrays = s.arrays;
}

}  // namespace fgl
