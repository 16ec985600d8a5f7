// glFog (GL 1.x 3.10), with Mesa's checks and conversions (main/fog.c).
#include <array>

#include "api/api.h"
#include "numerics/numerics.h"

using namespace fgl;

namespace {

// Mesa's CLAMP(x, 0, 1): a NaN becomes 0.
float clamp_color(float x) { return x > 0.0f ? (x > 1.0f ? 1.0f : x) : 0.0f; }

// The enum a float parameter names: Mesa's (GLenum)(GLint) cast.
GLenum enum_param(float f) { return GLenum(numerics::truncate_to_int(f)); }

// _mesa_Fogfv: every parameter but the colour reads params[0]; an unchanged
// value returns before flushing.
void fog(GLenum pname, const float* params) {
  if (Context* ctx = api::context()) {
    const std::array<float, 4> p = {params[0], pname == GL_FOG_COLOR ? params[1] : 0.0f,
                                    pname == GL_FOG_COLOR ? params[2] : 0.0f,
                                    pname == GL_FOG_COLOR ? params[3] : 0.0f};
    FGL_COMPILE(ctx, fog(pname, p.data()));
  }
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FogState& f = ctx->fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = enum_param(params[0]);
      if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return ctx->record_error(GL_INVALID_ENUM);
      return api::set_state(*ctx, f.mode, m);
    }
    case GL_FOG_DENSITY:
      if (params[0] < 0.0f) return ctx->record_error(GL_INVALID_VALUE);
      return api::set_state(*ctx, f.density, params[0]);
    case GL_FOG_START: return api::set_state(*ctx, f.start, params[0]);
    case GL_FOG_END: return api::set_state(*ctx, f.end, params[0]);
    case GL_FOG_INDEX: return api::set_state(*ctx, f.index, params[0]);
    case GL_FOG_COLOR: {
      // Compared with the clamped colour, so an out-of-range one always sets.
      const Vec4 given = {params[0], params[1], params[2], params[3]};
      if (given == f.color) return;
      api::flush_vertices(*ctx);
      f.color_unclamped = given;
      for (size_t c = 0; c < 4; ++c) f.color[c] = clamp_color(given[c]);
      ctx->dirty = true;
      return;
    }
    case GL_FOG_COORD_SRC: {
      const GLenum s = enum_param(params[0]);
      if (s != GL_FOG_COORD && s != GL_FRAGMENT_DEPTH) return ctx->record_error(GL_INVALID_ENUM);
      return api::set_state(*ctx, f.coordinate_source, s);
    }
    case GL_FOG_DISTANCE_MODE_NV: {
      const GLenum d = enum_param(params[0]);
      if (d != GL_EYE_RADIAL_NV && d != GL_EYE_PLANE && d != GL_EYE_PLANE_ABSOLUTE_NV)
        return ctx->record_error(GL_INVALID_ENUM);
      return api::set_state(*ctx, f.distance_mode, d);
    }
    default: return ctx->record_error(GL_INVALID_ENUM);
  }
}

// _mesa_Fogiv: the colour normalized (INT_TO_FLOAT), the rest converted.
void fog_integers(GLenum pname, const GLint* params) {
  std::array<float, 4> p{};
  if (pname == GL_FOG_COLOR)
    for (size_t c = 0; c < 4; ++c) p[c] = numerics::int_to_float(params[c]);
  else
    p[0] = float(params[0]);
  fog(pname, p.data());
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.0f, 0.0f, 0.0f};
  fog(pname, p);
}
FGL_EXPORT void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  fog_integers(pname, p);
}
FGL_EXPORT void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) { fog(pname, params); }
FGL_EXPORT void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  fog_integers(pname, params);
}
