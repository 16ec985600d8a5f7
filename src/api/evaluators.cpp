// Evaluators (GL 1.x 5.1): glMap1/glMap2, glGetMap, glMapGrid, glEvalCoord,
// glEvalPoint and glEvalMesh, with Mesa's errors (main/eval.c) and its
// meshes (main/draw.c: the parameter stepped by repeated addition).
#include <algorithm>
#include <memory>
#include <vector>

#include "api/api.h"
#include "numerics/numerics.h"
#include "tnl/evaluators.h"

using namespace fgl;

EvalMaps::EvalMaps() {
  // _mesa_init_eval: order 1, domain [0, 1], each target's default value.
  static const float kInitial[kEvalTargets][4] = {
      {1, 1, 1, 1}, {1}, {0, 0, 1}, {0}, {0, 0}, {0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0}, {0, 0, 0, 1}};
  for (int t = 0; t < kEvalTargets; ++t) {
    const float* v = kInitial[t];
    map1[size_t(t)].points.assign(v, v + kEvalComponents[t]);
    map2[size_t(t)].points.assign(v, v + kEvalComponents[t]);
  }
}

namespace {

// The target's index and size: 1D targets from GL_MAP1_COLOR_4, 2D from
// GL_MAP2_COLOR_4; -1 for anything else.
int target_index(GLenum target, int dimensions) {
  const GLenum first = dimensions == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  return target >= first && target < first + kEvalTargets ? int(target - first) : -1;
}

EvalMap* find_map(Context& ctx, GLenum target) {
  if (const int i = target_index(target, 1); i >= 0) return &ctx.eval_maps.map1[size_t(i)];
  if (const int i = target_index(target, 2); i >= 0) return &ctx.eval_maps.map2[size_t(i)];
  return nullptr;
}

int components(GLenum target) {
  int i = target_index(target, 1);
  if (i < 0) i = target_index(target, 2);
  return i < 0 ? 0 : kEvalComponents[i];
}

// _mesa_copy_map_points: the control points packed (u major), from floats
// or doubles, `size` components each.
template <class T>
std::vector<float> copy_points(int size, int ustride, int uorder, int vstride, int vorder,
                               const T* points) {
  std::vector<float> out;
  out.reserve(size_t(uorder) * size_t(vorder) * size_t(size));
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int k = 0; k < size; ++k)
        out.push_back(float(points[ptrdiff_t(i) * ustride + ptrdiff_t(j) * vstride + k]));
  return out;
}

struct MapArgs {
  GLenum target;
  int dimensions;
  float u1, u2;
  int ustride, uorder;
  float v1, v2;
  int vstride, vorder;  // 0 and 1 for the curves
};

// map1/map2 of eval.c: the checks in its order, then the points, packed by
// `pack` only once they are known to be readable.
template <class Pack>
void set_map(const MapArgs& a, bool has_points, Pack&& pack) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const bool two_d = a.dimensions == 2;
  if (a.u1 == a.u2 || (two_d && a.v1 == a.v2)) return ctx->record_error(GL_INVALID_VALUE);
  if (a.uorder < 1 || a.uorder > kMaxEvalOrder || a.vorder < 1 || a.vorder > kMaxEvalOrder)
    return ctx->record_error(GL_INVALID_VALUE);
  if (!has_points) return ctx->record_error(GL_INVALID_VALUE);
  const int index = target_index(a.target, a.dimensions);
  if (index < 0) return ctx->record_error(GL_INVALID_ENUM);
  const int k = kEvalComponents[index];
  if (a.ustride < k || (two_d && a.vstride < k)) return ctx->record_error(GL_INVALID_VALUE);
  api::flush_vertices(*ctx);
  EvalMap& m = (two_d ? ctx->eval_maps.map2 : ctx->eval_maps.map1)[size_t(index)];
  m.uorder = a.uorder;
  m.u1 = a.u1;
  m.u2 = a.u2;
  m.du = 1.0f / (a.u2 - a.u1);
  if (two_d) {
    m.vorder = a.vorder;
    m.v1 = a.v1;
    m.v2 = a.v2;
    m.dv = 1.0f / (a.v2 - a.v1);
  }
  m.points = pack(k);
}

// glMap1/glMap2. A list keeps the points packed at compile time and replays
// them with packed strides (save_Map1f/save_Map2f); points it cannot read
// safely are replayed as none (GL_INVALID_VALUE when the list runs).
template <class T>
void map(MapArgs a, const T* points) {
  Context* ctx = api::context();
  if (!ctx) return;
  if (lists::compiling(*ctx)) {
    const int k = components(a.target);
    const bool readable = points && k > 0 && a.uorder >= 1 && a.uorder <= kMaxEvalOrder &&
                          a.vorder >= 1 && a.vorder <= kMaxEvalOrder && a.ustride >= k &&
                          (a.dimensions == 1 || a.vstride >= k);
    auto packed = std::make_shared<const std::vector<float>>(
        readable ? copy_points(k, a.ustride, a.uorder, a.vstride, a.vorder, points)
                 : std::vector<float>());
    MapArgs replayed = a;
    replayed.ustride = a.dimensions == 1 ? k : k * a.vorder;
    replayed.vstride = a.dimensions == 1 ? 0 : k;
    auto replay = [replayed, packed, readable] {
      set_map(replayed, readable, [&](int) { return *packed; });
    };
    if (lists::record(*ctx, replay)) return;
  }
  set_map(a, points != nullptr, [&](int k) {
    return copy_points(k, a.ustride, a.uorder, a.vstride, a.vorder, points);
  });
}

// glGetMap: the coefficients, the order(s) or the domain, as T.
template <class T, class Convert>
void get_map(GLenum target, GLenum query, T* v, Convert&& convert) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const EvalMap* m = find_map(*ctx, target);
  if (!m) return ctx->record_error(GL_INVALID_ENUM);
  const bool two_d = target_index(target, 2) >= 0;
  switch (query) {
    case GL_COEFF:
      for (size_t i = 0; i < m->points.size(); ++i) v[i] = convert(m->points[i]);
      return;
    case GL_ORDER:
      v[0] = T(m->uorder);
      if (two_d) v[1] = T(m->vorder);
      return;
    case GL_DOMAIN:
      v[0] = convert(m->u1);
      v[1] = convert(m->u2);
      if (two_d) v[2] = convert(m->v1), v[3] = convert(m->v2);
      return;
    default: return ctx->record_error(GL_INVALID_ENUM);
  }
}

void map_grid(int dimensions, GLint un, float u1, float u2, GLint vn, float v1, float v2) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (un < 1 || (dimensions == 2 && vn < 1)) return ctx->record_error(GL_INVALID_VALUE);
  api::flush_vertices(*ctx);
  EvalState& e = ctx->eval;
  if (dimensions == 1) {
    e.grid1_un = un, e.grid1_u1 = u1, e.grid1_u2 = u2, e.grid1_du = (u2 - u1) / float(un);
    return;
  }
  e.grid2_un = un, e.grid2_u1 = u1, e.grid2_u2 = u2, e.grid2_du = (u2 - u1) / float(un);
  e.grid2_vn = vn, e.grid2_v1 = v1, e.grid2_v2 = v2, e.grid2_dv = (v2 - v1) / float(vn);
}

// glEvalCoord is legal between glBegin and glEnd; a list keeps it as a
// command of its own (save_EvalCoord*). Between a compiled glBegin and glEnd
// it is recorded as glCallList is: the primitive so far is replayed as
// begun, and what follows, up to its glEnd, as commands (Mesa draws the
// evaluated vertices into that primitive).
void eval_coord(int dimensions, float u, float v) {
  Context* ctx = api::context();
  if (!ctx) return;
  if (lists::record_call(*ctx, [=] { eval_coord(dimensions, u, v); })) return;
  if (dimensions == 1)
    tnl::eval_coord1(*ctx, u);
  else
    tnl::eval_coord2(*ctx, u, v);
}

// glEvalPoint: the grid point i*du + u1, du computed afresh as Mesa does.
void eval_point(int dimensions, GLint i, GLint j) {
  Context* ctx = api::context();
  if (!ctx) return;
  if (lists::record_call(*ctx, [=] { eval_point(dimensions, i, j); })) return;
  const EvalState& e = ctx->eval;
  if (dimensions == 1) {
    const float du = (e.grid1_u2 - e.grid1_u1) / float(e.grid1_un);
    return tnl::eval_coord1(*ctx, float(i) * du + e.grid1_u1);
  }
  const float du = (e.grid2_u2 - e.grid2_u1) / float(e.grid2_un);
  const float dv = (e.grid2_v2 - e.grid2_v1) / float(e.grid2_vn);
  tnl::eval_coord2(*ctx, float(i) * du + e.grid2_u1, float(j) * dv + e.grid2_v1);
}

// _mesa_EvalMesh1: a point set or a line strip over the grid.
void eval_mesh1(GLenum mode, GLint i1, GLint i2) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, eval_mesh1(mode, i1, i2));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mode != GL_POINT && mode != GL_LINE) return ctx->record_error(GL_INVALID_ENUM);
  if (!ctx->eval.map1[kEvalVertex4] && !ctx->eval.map1[kEvalVertex3]) return;
  const float du = ctx->eval.grid1_du;
  float u = ctx->eval.grid1_u1 + float(i1) * du;
  glBegin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  for (GLint i = i1; i <= i2; ++i, u += du) tnl::eval_coord1(*ctx, u);
  glEnd();
}

// _mesa_EvalMesh2: points, lines along u then along v, or one triangle
// strip per row.
void eval_mesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, eval_mesh2(mode, i1, i2, j1, j2));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return ctx->record_error(GL_INVALID_ENUM);
  if (!ctx->eval.map2[kEvalVertex4] && !ctx->eval.map2[kEvalVertex3]) return;
  const float du = ctx->eval.grid2_du, dv = ctx->eval.grid2_dv;
  const float u1 = ctx->eval.grid2_u1 + float(i1) * du, v1 = ctx->eval.grid2_v1 + float(j1) * dv;
  float u, v;
  GLint i, j;
  switch (mode) {
    case GL_POINT:
      glBegin(GL_POINTS);
      for (v = v1, j = j1; j <= j2; ++j, v += dv)
        for (u = u1, i = i1; i <= i2; ++i, u += du) tnl::eval_coord2(*ctx, u, v);
      glEnd();
      break;
    case GL_LINE:
      for (v = v1, j = j1; j <= j2; ++j, v += dv) {
        glBegin(GL_LINE_STRIP);
        for (u = u1, i = i1; i <= i2; ++i, u += du) tnl::eval_coord2(*ctx, u, v);
        glEnd();
      }
      for (u = u1, i = i1; i <= i2; ++i, u += du) {
        glBegin(GL_LINE_STRIP);
        for (v = v1, j = j1; j <= j2; ++j, v += dv) tnl::eval_coord2(*ctx, u, v);
        glEnd();
      }
      break;
    default:
      for (v = v1, j = j1; j < j2; ++j, v += dv) {
        glBegin(GL_TRIANGLE_STRIP);
        for (u = u1, i = i1; i <= i2; ++i, u += du) {
          tnl::eval_coord2(*ctx, u, v);
          tnl::eval_coord2(*ctx, u, v + dv);
        }
        glEnd();
      }
  }
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride,
                                   GLint order, const GLfloat* points) {
  map(MapArgs{target, 1, u1, u2, stride, order, 0.0f, 0.0f, 0, 1}, points);
}
FGL_EXPORT void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride,
                                   GLint order, const GLdouble* points) {
  map(MapArgs{target, 1, float(u1), float(u2), stride, order, 0.0f, 0.0f, 0, 1}, points);
}
FGL_EXPORT void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride,
                                   GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
                                   GLint vorder, const GLfloat* points) {
  map(MapArgs{target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder}, points);
}
FGL_EXPORT void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride,
                                   GLint uorder, GLdouble v1, GLdouble v2, GLint vstride,
                                   GLint vorder, const GLdouble* points) {
  map(MapArgs{target, 2, float(u1), float(u2), ustride, uorder, float(v1), float(v2), vstride,
              vorder},
      points);
}

FGL_EXPORT void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  get_map(target, query, v, [](float f) { return f; });
}
FGL_EXPORT void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  get_map(target, query, v, [](float f) { return double(f); });
}
FGL_EXPORT void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) {
  get_map(target, query, v, [](float f) { return numerics::lround_to_int(f); });  // lroundf
}

FGL_EXPORT void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, map_grid(1, un, u1, u2, 0, 0.0f, 0.0f));
  map_grid(1, un, u1, u2, 0, 0.0f, 0.0f);
}
FGL_EXPORT void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  glMapGrid1f(un, float(u1), float(u2));
}
FGL_EXPORT void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1,
                                       GLfloat v2) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, map_grid(2, un, u1, u2, vn, v1, v2));
  map_grid(2, un, u1, u2, vn, v1, v2);
}
FGL_EXPORT void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1,
                                       GLdouble v2) {
  glMapGrid2f(un, float(u1), float(u2), vn, float(v1), float(v2));
}

FGL_EXPORT void GLAPIENTRY glEvalCoord1f(GLfloat u) { eval_coord(1, u, 0.0f); }
FGL_EXPORT void GLAPIENTRY glEvalCoord1d(GLdouble u) { eval_coord(1, float(u), 0.0f); }
FGL_EXPORT void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) { eval_coord(1, u[0], 0.0f); }
FGL_EXPORT void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) { eval_coord(1, float(u[0]), 0.0f); }
FGL_EXPORT void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { eval_coord(2, u, v); }
FGL_EXPORT void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { eval_coord(2, float(u), float(v)); }
FGL_EXPORT void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) { eval_coord(2, u[0], u[1]); }
FGL_EXPORT void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) {
  eval_coord(2, float(u[0]), float(u[1]));
}
FGL_EXPORT void GLAPIENTRY glEvalPoint1(GLint i) { eval_point(1, i, 0); }
FGL_EXPORT void GLAPIENTRY glEvalPoint2(GLint i, GLint j) { eval_point(2, i, j); }
FGL_EXPORT void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) { eval_mesh1(mode, i1, i2); }
FGL_EXPORT void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  eval_mesh2(mode, i1, i2, j1, j2);
}
