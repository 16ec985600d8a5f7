// glTexGen (GL 1.5 spec 2.11.4), with Mesa's checks (main/texgen.c).
#include <array>

#include "api/api.h"
#include "numerics/numerics.h"
#include "tnl/lighting.h"

using namespace fgl;

namespace {

TexGen* texgen_of(Context& ctx, GLenum coord) {
  const GLuint i = coord - GL_S;  // GL_S .. GL_Q are consecutive
  return i < 4 ? &ctx.texture.active().gen[i] : nullptr;
}

bool valid_mode(GLenum coord, GLenum mode) {
  switch (mode) {
    case GL_OBJECT_LINEAR: case GL_EYE_LINEAR: return true;
    case GL_SPHERE_MAP: return coord == GL_S || coord == GL_T;
    default: return false;
  }
}

// texgenfv: params[0] for the mode, all four for the planes.
void tex_gen(Context& ctx, GLenum coord, GLenum pname, const float* p) {
  TexGen* g = texgen_of(ctx, coord);
  if (!g) return ctx.record_error(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum mode = GLenum(numerics::truncate_to_int(p[0]));
      if (!valid_mode(coord, mode)) return ctx.record_error(GL_INVALID_ENUM);
      return api::set_state(ctx, g->mode, mode);
    }
    case GL_OBJECT_PLANE:
      return api::set_state(ctx, g->object_plane, std::array<float, 4>{p[0], p[1], p[2], p[3]});
    case GL_EYE_PLANE: {
      TrackedMatrix& modelview = ctx.modelview.top();
      modelview.analyse();
      const Vec4 eye = transform_vector({p[0], p[1], p[2], p[3]}, modelview.inv);
      return api::set_state(ctx, g->eye_plane, eye);
    }
    default: return ctx.record_error(GL_INVALID_ENUM);
  }
}

void tex_gen_entry(GLenum coord, GLenum pname, const float* p) {
  if (Context* ctx = api::context()) {
    const bool plane = pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE;
    const std::array<float, 4> v = {p[0], plane ? p[1] : 0.0f, plane ? p[2] : 0.0f,
                                    plane ? p[3] : 0.0f};
    FGL_COMPILE(ctx, tex_gen_entry(coord, pname, v.data()));
  }
  if (Context* ctx = api::context_outside_begin_end()) tex_gen(*ctx, coord, pname, p);
}

template <class T>
void get_tex_gen(GLenum coord, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const TexGen* g = texgen_of(*ctx, coord);
  if (!g) return ctx->record_error(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: params[0] = T(g->mode); return;
    case GL_OBJECT_PLANE:
      for (size_t i = 0; i < 4; ++i) params[i] = T(g->object_plane[i]);
      return;
    case GL_EYE_PLANE:
      for (size_t i = 0; i < 4; ++i) params[i] = T(g->eye_plane[i]);
      return;
    default: return ctx->record_error(GL_INVALID_ENUM);
  }
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.0f, 0.0f, 0.0f};
  tex_gen_entry(coord, pname, p);
}

FGL_EXPORT void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) {
  glTexGenf(coord, pname, float(param));
}

FGL_EXPORT void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  glTexGenf(coord, pname, float(param));
}

FGL_EXPORT void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  if (!params) return;
  const bool plane = pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE;
  const float p[4] = {params[0], plane ? params[1] : 0.0f, plane ? params[2] : 0.0f,
                      plane ? params[3] : 0.0f};
  tex_gen_entry(coord, pname, p);
}

FGL_EXPORT void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  if (!params) return;
  const bool plane = pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE;
  const float p[4] = {float(params[0]), plane ? float(params[1]) : 0.0f,
                      plane ? float(params[2]) : 0.0f, plane ? float(params[3]) : 0.0f};
  tex_gen_entry(coord, pname, p);
}

FGL_EXPORT void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  if (!params) return;
  const bool plane = pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE;
  const float p[4] = {float(params[0]), plane ? float(params[1]) : 0.0f,
                      plane ? float(params[2]) : 0.0f, plane ? float(params[3]) : 0.0f};
  tex_gen_entry(coord, pname, p);
}

FGL_EXPORT void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  get_tex_gen(coord, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  get_tex_gen(coord, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  get_tex_gen(coord, pname, params);
}
