// Enables and the rasterization / per-fragment state commands.
#include <algorithm>
#include <array>
#include <vector>

#include "api/api.h"
#include "raster/bitmap.h"
#include "state/attrib_stack.h"
#include "state/enables.h"
#include "tnl/lighting.h"

using namespace fgl;

namespace {

void set_enable(GLenum cap, bool value) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (ClientArray* array = find_client_array(ctx->arrays, cap))
    return api::set_state(*ctx, array->enabled, value);
  const EnableCap* entry = find_enable_cap(cap);
  if (!entry) {
    ctx->record_error(GL_INVALID_ENUM);
    return;
  }
  // Switching the scissor test draws the bitmap cache first (enable.c).
  if (cap == GL_SCISSOR_TEST && ctx->scissor.test != value) raster::flush_bitmap_cache(*ctx);
  api::set_state(*ctx, enable_flag(*ctx, *entry), value);
  if (entry->unit_flag) ctx->update_texcoord_units();
  // Enabling colour material copies the current colour in at once; either
  // way later vertices need a fresh material snapshot.
  if (cap == GL_COLOR_MATERIAL) {
    if (value) tnl::track_color_material(*ctx);
    ++ctx->lighting.material_serial;
  }
}

bool is_depth_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }
bool is_face(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }

// Sets a GLenum state field after validating the value; GL_INVALID_ENUM otherwise.
template <class Valid, class Field>
void set_enum_state(GLenum value, Valid&& valid, Field&& field) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (!valid(value)) {
    ctx->record_error(GL_INVALID_ENUM);
    return;
  }
  api::set_state(*ctx, field(*ctx), value);
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glEnable(GLenum cap) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glEnable(cap));
  set_enable(cap, true);
}
FGL_EXPORT void GLAPIENTRY glDisable(GLenum cap) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glDisable(cap));
  set_enable(cap, false);
}

FGL_EXPORT GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  if (const ClientArray* array = find_client_array(ctx->arrays, cap))
    return array->enabled ? GL_TRUE : GL_FALSE;
  const EnableCap* entry = find_enable_cap(cap);
  if (!entry) {
    ctx->record_error(GL_INVALID_ENUM);
    return GL_FALSE;
  }
  return enable_flag(*ctx, *entry) ? GL_TRUE : GL_FALSE;
}

FGL_EXPORT void GLAPIENTRY glShadeModel(GLenum mode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glShadeModel(mode));
  set_enum_state(mode, [](GLenum m) { return m == GL_FLAT || m == GL_SMOOTH; },
                 [](Context& c) -> GLenum& { return c.lighting.shade_model; });
}

FGL_EXPORT void GLAPIENTRY glCullFace(GLenum mode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glCullFace(mode));
  set_enum_state(mode, is_face, [](Context& c) -> GLenum& { return c.polygon.cull_face; });
}

// glPolygonMode (Mesa's polygon.c): the mode is checked before the face;
// an unchanged mode neither flushes nor errs.
FGL_EXPORT void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glPolygonMode(face, mode));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)
    return ctx->record_error(GL_INVALID_ENUM);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
    return ctx->record_error(GL_INVALID_ENUM);
  PolygonState& p = ctx->polygon;
  if (face != GL_BACK) api::set_state(*ctx, p.front_mode, mode);
  if (face != GL_FRONT) api::set_state(*ctx, p.back_mode, mode);
}

// glPolygonStipple (polygon.c): the 32x32 pattern read with the unpack
// state as a GL_BITMAP image (_mesa_unpack_polygon_stipple), at once when a
// list is compiled; a null pattern changes nothing.
namespace {

std::array<uint32_t, 32> stipple_rows(const PixelStoreState& unpack, const GLubyte* pattern) {
  const std::vector<uint8_t> bits = raster::unpack_bitmap(unpack, 32, 32, pattern);
  std::array<uint32_t, 32> rows{};
  for (size_t y = 0; y < 32; ++y)
    for (size_t x = 0; x < 32; ++x)
      if (bits[y * 32 + x]) rows[y] |= 0x80000000u >> x;
  return rows;
}

void set_polygon_stipple(Context* ctx, const std::array<uint32_t, 32>& rows) {
  if (!ctx) return;
  api::set_state(*ctx, ctx->polygon_stipple.rows, rows);
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
  Context* ctx = api::context();
  if (!ctx) return;
  if (lists::compiling(*ctx) && mask) {
    const std::array<uint32_t, 32> rows = stipple_rows(ctx->unpack, mask);
    if (lists::record(*ctx, [=] { set_polygon_stipple(api::context_outside_begin_end(), rows); }))
      return;
  }
  ctx = api::context_outside_begin_end();  // the glBegin/glEnd error comes first
  if (!ctx || !mask) return;
  set_polygon_stipple(ctx, stipple_rows(ctx->unpack, mask));
}

// glGetPolygonStipple: written back with the pack state, as a GL_BITMAP
// image (_mesa_pack_polygon_stipple).
FGL_EXPORT void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || !mask) return;
  std::vector<uint8_t> bits(32 * 32);
  for (size_t y = 0; y < 32; ++y)
    for (size_t x = 0; x < 32; ++x)
      bits[y * 32 + x] = (ctx->polygon_stipple.rows[y] >> (31 - x)) & 1u;
  raster::pack_bitmap(ctx->pack, 32, 32, bits.data(), mask);
}

FGL_EXPORT void GLAPIENTRY glFrontFace(GLenum mode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glFrontFace(mode));
  set_enum_state(mode, [](GLenum m) { return m == GL_CW || m == GL_CCW; },
                 [](Context& c) -> GLenum& { return c.polygon.front_face; });
}

FGL_EXPORT void GLAPIENTRY glDepthFunc(GLenum func) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glDepthFunc(func));
  set_enum_state(func, is_depth_func, [](Context& c) -> GLenum& { return c.depth.func; });
}

FGL_EXPORT void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glAlphaFunc(func, ref));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (!is_depth_func(func)) return ctx->record_error(GL_INVALID_ENUM);
  api::set_state(*ctx, ctx->color_buffer.alpha_func, func);
  api::set_state(*ctx, ctx->color_buffer.alpha_ref, ref);
}

namespace {

// Mesa's legal_src_factor / legal_dst_factor for desktop GL with
// ARB_blend_func_extended (so GL_SRC_ALPHA_SATURATE is a legal destination
// factor too); the dual-source factors are not offered.
bool is_blend_factor(GLenum f) {
  switch (f) {
    case GL_ZERO: case GL_ONE:
    case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA: case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA:
    case GL_SRC_ALPHA_SATURATE:
      return true;
    default:
      return false;
  }
}

bool is_blend_equation(GLenum e) {
  return e == GL_FUNC_ADD || e == GL_FUNC_SUBTRACT || e == GL_FUNC_REVERSE_SUBTRACT ||
         e == GL_MIN || e == GL_MAX;
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glBlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha,
                                               GLenum dst_alpha) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  for (GLenum f : {src_rgb, dst_rgb, src_alpha, dst_alpha})
    if (!is_blend_factor(f)) return ctx->record_error(GL_INVALID_ENUM);
  ColorBufferState& c = ctx->color_buffer;
  api::set_state(*ctx, c.blend_src_rgb, src_rgb);
  api::set_state(*ctx, c.blend_dst_rgb, dst_rgb);
  api::set_state(*ctx, c.blend_src_alpha, src_alpha);
  api::set_state(*ctx, c.blend_dst_alpha, dst_alpha);
}

// The one-face / one-equation forms are their Separate forms, which also
// record them into a display list (recording here too would store the
// command twice under GL_COMPILE_AND_EXECUTE).
FGL_EXPORT void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}

FGL_EXPORT void GLAPIENTRY glBlendEquationSeparate(GLenum mode_rgb, GLenum mode_alpha) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glBlendEquationSeparate(mode_rgb, mode_alpha));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (!is_blend_equation(mode_rgb) || !is_blend_equation(mode_alpha))
    return ctx->record_error(GL_INVALID_ENUM);
  api::set_state(*ctx, ctx->color_buffer.blend_equation_rgb, mode_rgb);
  api::set_state(*ctx, ctx->color_buffer.blend_equation_alpha, mode_alpha);
}

FGL_EXPORT void GLAPIENTRY glBlendEquation(GLenum mode) {
  glBlendEquationSeparate(mode, mode);
}

FGL_EXPORT void GLAPIENTRY glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glBlendColor(r, g, b, a));
  if (Context* ctx = api::context_outside_begin_end())
    api::set_state(*ctx, ctx->color_buffer.blend_color,
                   Vec4{std::clamp(r, 0.0f, 1.0f), std::clamp(g, 0.0f, 1.0f),
                        std::clamp(b, 0.0f, 1.0f), std::clamp(a, 0.0f, 1.0f)});
}

namespace {

bool is_stencil_op(GLenum op) {
  switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
    case GL_INCR_WRAP: case GL_DECR_WRAP:
      return true;
    default:
      return false;
  }
}

// Applies `set` to the faces `face` names (glStencil*Separate); false for a
// bad face enum.
template <class Set>
bool for_stencil_faces(Context& ctx, GLenum face, Set&& set) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return false;
  for (int i = 0; i < 2; ++i) {
    if ((i == 0 && face == GL_BACK) || (i == 1 && face == GL_FRONT)) continue;
    StencilFace f = ctx.stencil.face[size_t(i)];
    set(f);
    api::set_state(ctx, ctx.stencil.face[size_t(i)], f);
  }
  return true;
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glStencilFuncSeparate(face, func, ref, mask));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  // A bad face and a bad function give the same error, whichever Mesa checks first.
  if (!is_depth_func(func)) return ctx->record_error(GL_INVALID_ENUM);
  if (!for_stencil_faces(*ctx, face, [&](StencilFace& f) {
        f.func = func;
        f.ref = ref;
        f.value_mask = mask;
      }))
    ctx->record_error(GL_INVALID_ENUM);
}

FGL_EXPORT void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  glStencilFuncSeparate(GL_FRONT_AND_BACK, func, ref, mask);
}

FGL_EXPORT void GLAPIENTRY glStencilOpSeparate(GLenum face, GLenum fail, GLenum zfail,
                                               GLenum zpass) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glStencilOpSeparate(face, fail, zfail, zpass));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (!is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass))
    return ctx->record_error(GL_INVALID_ENUM);
  if (!for_stencil_faces(*ctx, face, [&](StencilFace& f) {
        f.fail = fail;
        f.zfail = zfail;
        f.zpass = zpass;
      }))
    ctx->record_error(GL_INVALID_ENUM);
}

FGL_EXPORT void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  glStencilOpSeparate(GL_FRONT_AND_BACK, fail, zfail, zpass);
}

FGL_EXPORT void GLAPIENTRY glStencilMaskSeparate(GLenum face, GLuint mask) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glStencilMaskSeparate(face, mask));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (!for_stencil_faces(*ctx, face, [&](StencilFace& f) { f.write_mask = mask; }))
    ctx->record_error(GL_INVALID_ENUM);
}

FGL_EXPORT void GLAPIENTRY glStencilMask(GLuint mask) {
  glStencilMaskSeparate(GL_FRONT_AND_BACK, mask);
}

FGL_EXPORT void GLAPIENTRY glLogicOp(GLenum opcode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glLogicOp(opcode));
  set_enum_state(opcode, [](GLenum op) { return op >= GL_CLEAR && op <= GL_SET; },
                 [](Context& c) -> GLenum& { return c.color_buffer.logic_op_mode; });
}

namespace {

// glLineWidth / glPointSize (lines.c, points.c): an unchanged value returns
// before the check, so it can never be an error; otherwise the size must be
// positive (NaN passes, as in Mesa).
void set_size(Context& ctx, float& field, float value) {
  if (field == value) return;
  if (value <= 0.0f) return ctx.record_error(GL_INVALID_VALUE);
  api::set_state(ctx, field, value);
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glLineWidth(GLfloat width) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glLineWidth(width));
  if (Context* ctx = api::context_outside_begin_end())
    set_size(*ctx, ctx->line.width, width);
}

// glLineStipple (lines.c): the factor clamped to [1, 256] before the
// no-change test.
FGL_EXPORT void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glLineStipple(factor, pattern));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  api::set_state(*ctx, ctx->line.stipple_factor, std::clamp(factor, 1, 256));
  api::set_state(*ctx, ctx->line.stipple_pattern, pattern);
}

FGL_EXPORT void GLAPIENTRY glPointSize(GLfloat size) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glPointSize(size));
  if (Context* ctx = api::context_outside_begin_end())
    set_size(*ctx, ctx->point.size, size);
}

namespace {

// glPointParameter (points.c): one value, or three for the attenuation.
void point_parameter(GLenum pname, const GLfloat* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !params) return;
  PointState& p = ctx->point;
  float* field = nullptr;
  switch (pname) {
    case GL_POINT_DISTANCE_ATTENUATION:
      return api::set_state(*ctx, p.attenuation, Vec3{params[0], params[1], params[2]});
    case GL_POINT_SIZE_MIN: field = &p.min_size; break;
    case GL_POINT_SIZE_MAX: field = &p.max_size; break;
    case GL_POINT_FADE_THRESHOLD_SIZE: field = &p.fade_threshold; break;
    default: return ctx->record_error(GL_INVALID_ENUM);
  }
  if (params[0] < 0.0f) return ctx->record_error(GL_INVALID_VALUE);
  api::set_state(*ctx, *field, params[0]);
}

// The caller's values as floats: three for the attenuation, one otherwise
// (a list keeps as many as the name takes, save_PointParameterfv).
template <class T>
std::array<GLfloat, 3> point_parameter_values(GLenum pname, const T* params) {
  const bool three = pname == GL_POINT_DISTANCE_ATTENUATION;
  return {GLfloat(params[0]), three ? GLfloat(params[1]) : 0.0f, three ? GLfloat(params[2]) : 0.0f};
}

void compiled_point_parameter(GLenum pname, const std::array<GLfloat, 3>& v) {
  Context* ctx = api::context();
  if (!ctx) return;
  if (lists::record(*ctx, [=] { point_parameter(pname, v.data()); })) return;
  point_parameter(pname, v.data());
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  if (params) compiled_point_parameter(pname, point_parameter_values(pname, params));
}
FGL_EXPORT void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) {
  compiled_point_parameter(pname, {param, 0.0f, 0.0f});
}
FGL_EXPORT void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint* params) {
  if (params) compiled_point_parameter(pname, point_parameter_values(pname, params));
}
FGL_EXPORT void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) {
  compiled_point_parameter(pname, {GLfloat(param), 0.0f, 0.0f});
}

FGL_EXPORT void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glPolygonOffset(factor, units));
  if (Context* ctx = api::context_outside_begin_end()) {
    api::set_state(*ctx, ctx->polygon.offset_factor, factor);
    api::set_state(*ctx, ctx->polygon.offset_units, units);
  }
}

FGL_EXPORT void GLAPIENTRY glDepthMask(GLboolean flag) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glDepthMask(flag));
  if (Context* ctx = api::context_outside_begin_end())
    api::set_state(*ctx, ctx->depth.write_mask, flag != GL_FALSE);
}

FGL_EXPORT void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glColorMask(r, g, b, a));
  if (Context* ctx = api::context_outside_begin_end())
    api::set_state(*ctx, ctx->color_buffer.write_mask,
                   std::array<bool, 4>{r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE});
}

FGL_EXPORT void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glHint(target, mode));
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) {
    ctx->record_error(GL_INVALID_ENUM);
    return;
  }
  GLenum* slot = nullptr;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: slot = &ctx->hint.perspective_correction; break;
    case GL_POINT_SMOOTH_HINT: slot = &ctx->hint.point_smooth; break;
    case GL_LINE_SMOOTH_HINT: slot = &ctx->hint.line_smooth; break;
    case GL_POLYGON_SMOOTH_HINT: slot = &ctx->hint.polygon_smooth; break;
    case GL_FOG_HINT: slot = &ctx->hint.fog; break;
    default: ctx->record_error(GL_INVALID_ENUM); return;
  }
  api::set_state(*ctx, *slot, mode);
}

FGL_EXPORT void GLAPIENTRY glPushAttrib(GLbitfield mask) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glPushAttrib(mask));
  if (ctx->attrib_stack.size() >= size_t(kMaxAttribStackDepth))
    return ctx->record_error(GL_STACK_OVERFLOW);
  ctx->attrib_stack.push_back(std::make_shared<const AttribSnapshot>(save_attribs(*ctx, mask)));
}

FGL_EXPORT void GLAPIENTRY glPopAttrib(void) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glPopAttrib());
  if (ctx->attrib_stack.empty()) return ctx->record_error(GL_STACK_UNDERFLOW);
  api::flush_vertices(*ctx);
  restore_attribs(*ctx, *ctx->attrib_stack.back());
  ctx->attrib_stack.pop_back();
}

// Client state is not compiled into display lists.
FGL_EXPORT void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (ctx->client_attrib_stack.size() >= size_t(kMaxClientAttribStackDepth))
    return ctx->record_error(GL_STACK_OVERFLOW);
  ctx->client_attrib_stack.push_back(
      std::make_shared<const ClientAttribSnapshot>(save_client_attribs(*ctx, mask)));
}

FGL_EXPORT void GLAPIENTRY glPopClientAttrib(void) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (ctx->client_attrib_stack.empty()) return ctx->record_error(GL_STACK_UNDERFLOW);
  restore_client_attribs(*ctx, *ctx->client_attrib_stack.back());
  ctx->client_attrib_stack.pop_back();
}

FGL_EXPORT void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glScissor(x, y, width, height));
  if (width < 0 || height < 0) return ctx->record_error(GL_INVALID_VALUE);
  ScissorState& s = ctx->scissor;
  if (s.x == x && s.y == y && s.width == width && s.height == height) return;
  api::flush_vertices(*ctx);
  s.x = x;
  s.y = y;
  s.width = width;
  s.height = height;
}
