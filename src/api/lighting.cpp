// Lighting state: glLight, glLightModel, glMaterial, glColorMaterial and
// their queries (GL 1.x spec 2.13.2-2.13.3, 6.1.3). The lighting arithmetic
// itself lives in tnl/lighting.cpp.
#include <array>
#include <cmath>
#include <cstring>

#include "api/api.h"
#include "numerics/numerics.h"
#include "tnl/lighting.h"

using namespace fgl;

namespace {

// glLightiv/glMaterialiv colours map integers to [-1, 1] (INT_TO_FLOAT);
// everything else converts as a value.
void ints_to_floats(const GLint* in, int n, bool color, GLfloat* out) {
  for (int i = 0; i < n; ++i) out[i] = color ? numerics::int_to_float(in[i]) : GLfloat(in[i]);
}

LightSource* light_for(Context& ctx, GLenum light) {
  // Unsigned: names below GL_LIGHT0 wrap past the end, and no name overflows.
  const GLuint i = light - GL_LIGHT0;
  if (i >= GLuint(kMaxLights)) {
    ctx.record_error(GL_INVALID_ENUM);
    return nullptr;
  }
  return &ctx.lighting.lights[size_t(i)];
}

bool is_light_color(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
}

// _mesa_Lightfv: validation, the eye-space transforms of position and spot
// direction, then the store (which flushes only on a change).
void set_light(GLenum light, GLenum pname, const GLfloat* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !params) return;
  LightSource* l = light_for(*ctx, light);
  if (!l) return;
  switch (pname) {
    case GL_AMBIENT: api::set_state(*ctx, l->ambient, Vec4{params[0], params[1], params[2], params[3]}); break;
    case GL_DIFFUSE: api::set_state(*ctx, l->diffuse, Vec4{params[0], params[1], params[2], params[3]}); break;
    case GL_SPECULAR: api::set_state(*ctx, l->specular, Vec4{params[0], params[1], params[2], params[3]}); break;
    case GL_POSITION:
      api::set_state(*ctx, l->eye_position, tnl::transform_point(ctx->modelview.top().m, params));
      break;
    case GL_SPOT_DIRECTION:
      // Mesa analyses the modelview first, though only its values are used.
      ctx->modelview.top().analyse();
      api::set_state(*ctx, l->spot_direction, tnl::transform_direction(ctx->modelview.top().m, params));
      break;
    case GL_SPOT_EXPONENT:
      if (params[0] < 0.0f || params[0] > 128.0f) return ctx->record_error(GL_INVALID_VALUE);
      api::set_state(*ctx, l->spot_exponent, params[0]);
      break;
    case GL_SPOT_CUTOFF:
      if ((params[0] < 0.0f || params[0] > 90.0f) && params[0] != 180.0f)
        return ctx->record_error(GL_INVALID_VALUE);
      if (l->spot_cutoff == params[0]) return;
      api::flush_vertices(*ctx);
      l->spot_cutoff = params[0];
      l->cos_cutoff = std::cos(float(double(params[0]) * M_PI / 180.0));
      if (l->cos_cutoff < 0.0f) l->cos_cutoff = 0.0f;
      ctx->dirty = true;
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (params[0] < 0.0f) return ctx->record_error(GL_INVALID_VALUE);
      float& field = pname == GL_CONSTANT_ATTENUATION ? l->constant_attenuation
                     : pname == GL_LINEAR_ATTENUATION ? l->linear_attenuation
                                                      : l->quadratic_attenuation;
      api::set_state(*ctx, field, params[0]);
      break;
    }
    default: ctx->record_error(GL_INVALID_ENUM);
  }
}

int light_param_count(GLenum pname) {
  if (is_light_color(pname) || pname == GL_POSITION) return 4;
  return pname == GL_SPOT_DIRECTION ? 3 : 1;
}

// Fills the (up to 4) values of a light parameter; false for an unknown name.
bool get_light(const LightSource& l, GLenum pname, GLfloat* out) {
  auto copy = [&](const float* v, int n) { std::memcpy(out, v, sizeof(float) * size_t(n)); };
  switch (pname) {
    case GL_AMBIENT: copy(l.ambient.data(), 4); return true;
    case GL_DIFFUSE: copy(l.diffuse.data(), 4); return true;
    case GL_SPECULAR: copy(l.specular.data(), 4); return true;
    case GL_POSITION: copy(l.eye_position.data(), 4); return true;
    case GL_SPOT_DIRECTION: copy(l.spot_direction.data(), 3); return true;
    case GL_SPOT_EXPONENT: out[0] = l.spot_exponent; return true;
    case GL_SPOT_CUTOFF: out[0] = l.spot_cutoff; return true;
    case GL_CONSTANT_ATTENUATION: out[0] = l.constant_attenuation; return true;
    case GL_LINEAR_ATTENUATION: out[0] = l.linear_attenuation; return true;
    case GL_QUADRATIC_ATTENUATION: out[0] = l.quadratic_attenuation; return true;
    default: return false;
  }
}

void set_light_model(GLenum pname, const GLfloat* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !params) return;
  LightingState& lt = ctx->lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      api::set_state(*ctx, lt.model_ambient, Vec4{params[0], params[1], params[2], params[3]});
      break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: api::set_state(*ctx, lt.local_viewer, params[0] != 0.0f); break;
    case GL_LIGHT_MODEL_TWO_SIDE: api::set_state(*ctx, lt.two_side, params[0] != 0.0f); break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      // _mesa_LightModelfv compares the float with each enum as a float: a
      // fraction or NaN is no enum (converting them first was undefined).
      GLenum mode;
      if (params[0] == GLfloat(GL_SINGLE_COLOR))
        mode = GL_SINGLE_COLOR;
      else if (params[0] == GLfloat(GL_SEPARATE_SPECULAR_COLOR))
        mode = GL_SEPARATE_SPECULAR_COLOR;
      else
        return ctx->record_error(GL_INVALID_ENUM);
      api::set_state(*ctx, lt.color_control, mode);
      break;
    }
    default: ctx->record_error(GL_INVALID_ENUM);
  }
}

// _mesa_material_bitmask: which MAT_ATTRIB bits a (face, pname) names;
// 0 (with the error recorded) when either is invalid. glColorMaterial
// (`for_color_material`) cannot track shininess or colour indexes.
uint32_t material_bits(Context& ctx, GLenum face, GLenum pname, bool for_color_material) {
  auto both = [](int front) { return (1u << front) | (1u << (front + 1)); };
  uint32_t bits;
  switch (pname) {
    case GL_EMISSION: bits = both(kMatFrontEmission); break;
    case GL_AMBIENT: bits = both(kMatFrontAmbient); break;
    case GL_DIFFUSE: bits = both(kMatFrontDiffuse); break;
    case GL_SPECULAR: bits = both(kMatFrontSpecular); break;
    case GL_SHININESS:
      if (for_color_material) {
        ctx.record_error(GL_INVALID_ENUM);
        return 0;
      }
      bits = both(kMatFrontShininess);
      break;
    case GL_AMBIENT_AND_DIFFUSE: bits = both(kMatFrontAmbient) | both(kMatFrontDiffuse); break;
    case GL_COLOR_INDEXES:
      if (!for_color_material) {
        bits = both(kMatFrontIndexes);
        break;
      }
      [[fallthrough]];
    default: ctx.record_error(GL_INVALID_ENUM); return 0;
  }
  constexpr uint32_t kFront = 0x555, kBack = 0xaaa;  // even bits front, odd back
  if (face == GL_FRONT) return bits & kFront;
  if (face == GL_BACK) return bits & kBack;
  if (face != GL_FRONT_AND_BACK) {
    ctx.record_error(GL_INVALID_ENUM);
    return 0;
  }
  return bits;
}

// glMaterial is legal inside glBegin/glEnd: it sets per-vertex material.
void set_material(GLenum face, GLenum pname, const GLfloat* params) {
  Context* ctx = api::context();
  if (!ctx || !params) return;
  uint32_t bits = material_bits(*ctx, face, pname, false);
  if (!bits) return;
  if (pname == GL_SHININESS && (params[0] < 0.0f || params[0] > 128.0f))
    return ctx->record_error(GL_INVALID_VALUE);
  // Attributes tracking glColor ignore glMaterial (vbo_exec_api.c _mesa_Materialfv).
  if (ctx->lighting.color_material) bits &= ~ctx->lighting.color_material_bits;
  tnl::set_material(*ctx, bits, params);
}

void get_material(GLenum face, GLenum pname, GLfloat* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || !params) return;
  if (face != GL_FRONT && face != GL_BACK) return ctx->record_error(GL_INVALID_ENUM);
  const int side = face == GL_BACK ? 1 : 0;
  const Material& m = ctx->lighting.material;
  auto copy = [&](int attrib, int n) { std::memcpy(params, m[size_t(attrib + side)].data(), sizeof(float) * size_t(n)); };
  switch (pname) {
    case GL_AMBIENT: copy(kMatFrontAmbient, 4); break;
    case GL_DIFFUSE: copy(kMatFrontDiffuse, 4); break;
    case GL_SPECULAR: copy(kMatFrontSpecular, 4); break;
    case GL_EMISSION: copy(kMatFrontEmission, 4); break;
    case GL_SHININESS: copy(kMatFrontShininess, 1); break;
    case GL_COLOR_INDEXES: copy(kMatFrontIndexes, 3); break;
    default: ctx->record_error(GL_INVALID_ENUM);
  }
}

int material_param_count(GLenum pname) {
  if (pname == GL_SHININESS) return 1;
  return pname == GL_COLOR_INDEXES ? 3 : 4;
}

}  // namespace

namespace {

// Display lists keep the values themselves, as many as the name takes.
bool compile_light(GLenum light, GLenum pname, const GLfloat* params) {
  Context* ctx = api::context();
  if (!ctx || !params || !lists::compiling(*ctx)) return false;
  std::array<GLfloat, 4> v{};
  for (int i = 0; i < light_param_count(pname); ++i) v[size_t(i)] = params[i];
  return lists::record(*ctx, [=] { glLightfv(light, pname, v.data()); });
}

bool compile_light_model(GLenum pname, const GLfloat* params) {
  Context* ctx = api::context();
  if (!ctx || !params || !lists::compiling(*ctx)) return false;
  std::array<GLfloat, 4> v{};
  for (int i = 0; i < (pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1); ++i) v[size_t(i)] = params[i];
  return lists::record(*ctx, [=] { glLightModelfv(pname, v.data()); });
}

bool compile_material(GLenum face, GLenum pname, const GLfloat* params) {
  Context* ctx = api::context();
  if (!ctx || !params || !lists::compiling(*ctx)) return false;
  std::array<GLfloat, 4> v{};
  for (int i = 0; i < material_param_count(pname); ++i) v[size_t(i)] = params[i];
  return lists::record_material(*ctx, face, pname, v);
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  if (!compile_light(light, pname, params)) set_light(light, pname, params);
}
FGL_EXPORT void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  // As Mesa: the scalar is the first of four values, the rest 0.
  const GLfloat p[4] = {param, 0.0f, 0.0f, 0.0f};
  if (!compile_light(light, pname, p)) set_light(light, pname, p);
}
FGL_EXPORT void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) {
  if (!params) return;
  GLfloat p[4] = {0, 0, 0, 0};
  ints_to_floats(params, light_param_count(pname), is_light_color(pname), p);
  if (!compile_light(light, pname, p)) set_light(light, pname, p);
}
FGL_EXPORT void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
  const GLfloat p[4] = {GLfloat(param), 0.0f, 0.0f, 0.0f};
  if (!compile_light(light, pname, p)) set_light(light, pname, p);
}

FGL_EXPORT void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || !params) return;
  const LightSource* l = light_for(*ctx, light);
  if (l && !get_light(*l, pname, params)) ctx->record_error(GL_INVALID_ENUM);
}
FGL_EXPORT void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || !params) return;
  const LightSource* l = light_for(*ctx, light);
  GLfloat v[4];
  if (!l) return;
  if (!get_light(*l, pname, v)) return ctx->record_error(GL_INVALID_ENUM);
  for (int i = 0; i < light_param_count(pname); ++i)
    // _mesa_GetLightiv casts with (GLint): NaN and huge values give INT_MIN.
    params[i] = is_light_color(pname) ? numerics::float_to_int_color(v[i]) : numerics::truncate_to_int(v[i]);
}

FGL_EXPORT void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  if (!compile_light_model(pname, params)) set_light_model(pname, params);
}
FGL_EXPORT void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0.0f, 0.0f, 0.0f};
  if (!compile_light_model(pname, p)) set_light_model(pname, p);
}
FGL_EXPORT void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  if (!params) return;
  GLfloat p[4] = {0, 0, 0, 0};
  const bool color = pname == GL_LIGHT_MODEL_AMBIENT;
  ints_to_floats(params, color ? 4 : 1, color, p);
  if (!compile_light_model(pname, p)) set_light_model(pname, p);
}
FGL_EXPORT void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  const GLfloat p[4] = {GLfloat(param), 0.0f, 0.0f, 0.0f};
  if (!compile_light_model(pname, p)) set_light_model(pname, p);
}

FGL_EXPORT void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  if (!compile_material(face, pname, params)) set_material(face, pname, params);
}
FGL_EXPORT void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0.0f, 0.0f, 0.0f};
  if (!compile_material(face, pname, p)) set_material(face, pname, p);
}
FGL_EXPORT void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  if (!params) return;
  GLfloat p[4] = {0, 0, 0, 0};
  const int n = material_param_count(pname);
  ints_to_floats(params, n, n == 4, p);
  if (!compile_material(face, pname, p)) set_material(face, pname, p);
}
FGL_EXPORT void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  const GLfloat p[4] = {GLfloat(param), 0.0f, 0.0f, 0.0f};
  if (!compile_material(face, pname, p)) set_material(face, pname, p);
}

FGL_EXPORT void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  get_material(face, pname, params);
}
FGL_EXPORT void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  if (!params) return;
  GLfloat v[4];
  Context* ctx = api::context();
  const GLenum before = ctx ? ctx->error : GL_NO_ERROR;
  get_material(face, pname, v);
  if (!ctx || ctx->error != before) return;
  const int n = material_param_count(pname);
  // Colours map linearly; shininess and colour indexes round (lroundf).
  for (int i = 0; i < n; ++i)
    params[i] = n == 4 ? numerics::float_to_int_color(v[i]) : GLint(std::lround(v[i]));
}

FGL_EXPORT void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glColorMaterial(face, mode));
  const uint32_t bits = material_bits(*ctx, face, mode, true);
  if (!bits) return;
  LightingState& lt = ctx->lighting;
  if (lt.color_material_bits == bits && lt.color_material_face == face &&
      lt.color_material_mode == mode)
    return;
  api::flush_vertices(*ctx);
  lt.color_material_bits = bits;
  lt.color_material_face = face;
  lt.color_material_mode = mode;
  if (lt.color_material) tnl::track_color_material(*ctx);
  ++lt.material_serial;
  ctx->dirty = true;
}
