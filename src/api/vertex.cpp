// glBegin/glEnd and the per-vertex attribute commands (GL 1.x spec 2.6-2.7).
#include <cstring>
#include <type_traits>

#include "api/api.h"
#include "numerics/numerics.h"
#include "tnl/assembly.h"
#include "tnl/lighting.h"

namespace fgl::api {
namespace {

bool is_primitive_mode(GLenum mode) { return mode <= GL_POLYGON; }  // GL_POINTS = 0 .. GL_POLYGON = 9

// Whether a list is open for recording: tested inline, since nearly every
// vertex command comes with none.
bool list_open(const Context& ctx) { return ctx.lists->compiler != nullptr; }

// The current texture coordinates of the units whose vertices keep them.
void keep_texcoords(Context& ctx) {
  raster::for_each_unit(ctx.texcoord_units,
                        [&](size_t u) { ctx.batch.texcoord[u].push_back(ctx.current.texcoord[u]); });
}

void emit_vertex(int components, float x, float y, float z, float w) {
  Context* ctx = context();
  if (!ctx || (list_open(*ctx) && lists::record_vertex(*ctx, {x, y, z, w}))) return;
  // Outside glBegin/glEnd a vertex has no effect (the spec leaves it undefined).
  if (!ctx->inside_begin_end) return;
  tnl::fix_up_attribute(*ctx, tnl::VboAttrib::kPosition, components);
  VertexBatch& b = ctx->batch;
  const VboState& vbo = ctx->vbo;
  b.position.push_back({x, y, z, w});
  b.color.push_back(tnl::vertex_color(*ctx));
  b.normal.push_back(ctx->current.normal);
  // Only in the vertex format: the draw reads them from the current state
  // otherwise (see VertexBatch).
  if (vbo.secondary_color_size) b.secondary_color.push_back(ctx->current.secondary_color);
  if (vbo.fog_coord_size) b.fog_coord.push_back(ctx->current.fog_coord);
  if (ctx->texcoord_units) keep_texcoords(*ctx);
  if (vbo.edge_flag_size) b.edge.push_back(b.drawn_edge(ctx->current.edge_flag));
  if (b.material_serial != ctx->lighting.material_serial) {
    b.materials.push_back(ctx->lighting.material);
    b.material_serial = ctx->lighting.material_serial;
  }
  b.material_index.push_back(uint32_t(b.materials.size() - 1));
  if (ctx->vbo.stale) tnl::apply_stale_template(*ctx);  // after a display list only
  tnl::vertex_stored(*ctx);
}

// glColor with n components; see tnl::fix_up_attribute for why n matters.
void set_color(int n, float r, float g, float b, float a) {
  Context* ctx = context();
  if (!ctx || (list_open(*ctx) && lists::record_vertex_attrib(*ctx, lists::kListColor,
                                                             {r, g, b, n == 4 ? a : 1.0f}, n,
                                                             nullptr)))
    return;
  tnl::fix_up_attribute(*ctx, tnl::VboAttrib::kColor, n);
  Vec4& c = ctx->current.color;
  c[0] = r;
  c[1] = g;
  c[2] = b;
  if (n == 4) c[3] = a;
  if (ctx->lighting.color_material) tnl::track_color_material(*ctx);
}

void set_normal(float x, float y, float z) {
  Context* ctx = context();
  if (!ctx || (list_open(*ctx) &&
                lists::record_vertex_attrib(*ctx, lists::kListNormal, {x, y, z, 0.0f}, 3, nullptr)))
    return;
  tnl::fix_up_attribute(*ctx, tnl::VboAttrib::kNormal, 3);
  ctx->current.normal = {x, y, z};
}

// glTexCoord with n components (vbo_attrib_tmp.h sends exactly n, so the
// vertex format grows with n); the others take their defaults (0, 0, 1).
// In a list being compiled, texture coordinates, secondary colours, fog
// coordinates and edge flags are kept per vertex between glBegin and glEnd
// and recorded as commands outside (lists::kListAttribs).
// glMultiTexCoord names its unit, glTexCoord unit 0.
void set_texcoord(int unit, int n, float s, float t, float r, float q) {
  Context* ctx = context();
  if (!ctx) return;
  const Vec4 texcoord{s, n > 1 ? t : 0.0f, n > 2 ? r : 0.0f, n > 3 ? q : 1.0f};
  if (lists::record_vertex_attrib(*ctx, lists::texcoord_list_attrib(unit), texcoord, n,
                                  [=] { set_texcoord(unit, n, s, t, r, q); }))
    return;
  tnl::fix_up_attribute(*ctx, tnl::texcoord_attrib(unit), n);
  ctx->current.texcoord[size_t(unit)] = texcoord;
}

void set_texcoord(int n, float s, float t, float r, float q) { set_texcoord(0, n, s, t, r, q); }

// glMultiTexCoord's unit as Mesa takes it (vbo_attrib_tmp.h and dlist.c:
// `(target & 0x7) + VBO_ATTRIB_TEX0`): never an error, any enum names the
// unit of its low three bits.
int multitexcoord_unit(GLenum target) { return int(target & 0x7u); }

// glSecondaryColor3* (GL 1.4): always three components (ATTR3F).
void set_secondary_color(float r, float g, float b) {
  Context* ctx = context();
  if (!ctx) return;
  if (lists::record_vertex_attrib(*ctx, lists::kListSecondaryColor, {r, g, b, 1.0f}, 3,
                                  [=] { set_secondary_color(r, g, b); }))
    return;
  tnl::fix_up_attribute(*ctx, tnl::VboAttrib::kSecondaryColor, 3);
  ctx->current.secondary_color = {r, g, b, 1.0f};
}

// glFogCoord* (GL 1.4).
void set_fog_coord(float f) {
  Context* ctx = context();
  if (!ctx) return;
  if (lists::record_vertex_attrib(*ctx, lists::kListFogCoord, {f, 0.0f, 0.0f, 1.0f}, 1,
                                  [=] { set_fog_coord(f); }))
    return;
  tnl::fix_up_attribute(*ctx, tnl::VboAttrib::kFogCoord, 1);
  ctx->current.fog_coord = f;
}

void set_edge_flag(GLboolean flag) {
  Context* ctx = context();
  if (!ctx) return;
  if (lists::record_vertex_attrib(*ctx, lists::kListEdgeFlag, {float(flag), 0.0f, 0.0f, 1.0f}, 1,
                                  [=] { set_edge_flag(flag); }))
    return;
  tnl::fix_up_attribute(*ctx, tnl::VboAttrib::kEdgeFlag, 1);
  ctx->current.edge_flag = float(flag);
}

// Component conversions (Mesa's macros.h): colours and normals of integer
// types are normalized; vertex coordinates are converted as values.
float normalized(GLbyte v) { return numerics::byte_to_float(v); }
float normalized(GLubyte v) { return numerics::ubyte_to_float(v); }
float normalized(GLshort v) { return numerics::short_to_float(v); }
float normalized(GLushort v) { return numerics::ushort_to_float(v); }
float normalized(GLint v) { return numerics::int_to_float(v); }
float normalized(GLuint v) { return numerics::uint_to_float(v); }
float normalized(GLfloat v) { return v; }
float normalized(GLdouble v) { return float(v); }

}  // namespace
}  // namespace fgl::api

using fgl::api::emit_vertex;
using fgl::api::normalized;
using fgl::api::set_color;
using fgl::api::set_normal;
using fgl::api::set_secondary_color;
using fgl::api::multitexcoord_unit;
using fgl::api::set_texcoord;

FGL_EXPORT void GLAPIENTRY glBegin(GLenum mode) {
  // Not context_outside_begin_end(): glBegin does not flush Mesa's vertex format.
  fgl::Context* ctx = fgl::api::context();
  if (!ctx || fgl::lists::record_begin(*ctx, mode)) return;
  if (ctx->inside_begin_end) {
    ctx->record_error(GL_INVALID_OPERATION);
    return;
  }
  if (!fgl::api::is_primitive_mode(mode)) {
    ctx->record_error(GL_INVALID_ENUM);
    return;
  }
  fgl::tnl::begin_primitive(*ctx, mode);
}

FGL_EXPORT void GLAPIENTRY glEnd(void) {
  fgl::Context* ctx = fgl::api::context();
  if (!ctx || fgl::lists::record_end(*ctx)) return;
  if (!ctx->inside_begin_end) {
    ctx->record_error(GL_INVALID_OPERATION);
    return;
  }
  fgl::tnl::end_primitive(*ctx);
}

// glRect: Mesa issues it as glBegin(GL_QUADS), four glVertex2f and glEnd, so
// consecutive rectangles merge into one batch like any glBegin/glEnd pairs.
// Coordinates of every type are converted to float first, as Mesa does.
FGL_EXPORT void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  if (!fgl::api::context_outside_begin_end()) return;
  glBegin(GL_QUADS);
  glVertex2f(x1, y1);
  glVertex2f(x2, y1);
  glVertex2f(x2, y2);
  glVertex2f(x1, y2);
  glEnd();
}

#define FGL_RECT_VARIANTS(sfx, T)                                                       \
  FGL_EXPORT void GLAPIENTRY glRect##sfx##v(const T* v1, const T* v2) {                 \
    glRectf(GLfloat(v1[0]), GLfloat(v1[1]), GLfloat(v2[0]), GLfloat(v2[1]));            \
  }
FGL_RECT_VARIANTS(s, GLshort)
FGL_RECT_VARIANTS(i, GLint)
FGL_RECT_VARIANTS(f, GLfloat)
FGL_RECT_VARIANTS(d, GLdouble)
#undef FGL_RECT_VARIANTS

FGL_EXPORT void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  glRectf(x1, y1, x2, y2);
}
FGL_EXPORT void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  glRectf(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2));
}
FGL_EXPORT void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  glRectf(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2));
}

// glVertex{2,3,4}{s,i,f,d}[v]: missing z is 0, missing w is 1.
#define FGL_VERTEX_VARIANTS(sfx, T)                                                          \
  FGL_EXPORT void GLAPIENTRY glVertex2##sfx(T x, T y) { emit_vertex(2, float(x), float(y), 0.0f, 1.0f); } \
  FGL_EXPORT void GLAPIENTRY glVertex3##sfx(T x, T y, T z) {                                 \
    emit_vertex(3, float(x), float(y), float(z), 1.0f);                                      \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glVertex4##sfx(T x, T y, T z, T w) {                            \
    emit_vertex(4, float(x), float(y), float(z), float(w));                                  \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glVertex2##sfx##v(const T* v) { glVertex2##sfx(v[0], v[1]); }   \
  FGL_EXPORT void GLAPIENTRY glVertex3##sfx##v(const T* v) { glVertex3##sfx(v[0], v[1], v[2]); } \
  FGL_EXPORT void GLAPIENTRY glVertex4##sfx##v(const T* v) {                                 \
    glVertex4##sfx(v[0], v[1], v[2], v[3]);                                                  \
  }
FGL_VERTEX_VARIANTS(s, GLshort)
FGL_VERTEX_VARIANTS(i, GLint)
FGL_VERTEX_VARIANTS(f, GLfloat)
FGL_VERTEX_VARIANTS(d, GLdouble)
#undef FGL_VERTEX_VARIANTS

// glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]: missing alpha is 1. Mesa sends every
// glColor3 variant as four components with alpha 1 except glColor3f[v],
// which sends three (vbo_attrib_tmp.h); set_color shows why that matters.
#define FGL_COLOR_VARIANTS(sfx, T, color3_components)                                        \
  FGL_EXPORT void GLAPIENTRY glColor3##sfx(T r, T g, T b) {                                  \
    set_color(color3_components, normalized(r), normalized(g), normalized(b), 1.0f);         \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glColor4##sfx(T r, T g, T b, T a) {                             \
    set_color(4, normalized(r), normalized(g), normalized(b), normalized(a));                   \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glColor3##sfx##v(const T* v) { glColor3##sfx(v[0], v[1], v[2]); } \
  FGL_EXPORT void GLAPIENTRY glColor4##sfx##v(const T* v) {                                  \
    glColor4##sfx(v[0], v[1], v[2], v[3]);                                                   \
  }
FGL_COLOR_VARIANTS(b, GLbyte, 4)
FGL_COLOR_VARIANTS(s, GLshort, 4)
FGL_COLOR_VARIANTS(i, GLint, 4)
FGL_COLOR_VARIANTS(f, GLfloat, 3)
FGL_COLOR_VARIANTS(d, GLdouble, 4)
FGL_COLOR_VARIANTS(ub, GLubyte, 4)
FGL_COLOR_VARIANTS(us, GLushort, 4)
FGL_COLOR_VARIANTS(ui, GLuint, 4)
#undef FGL_COLOR_VARIANTS

// glSecondaryColor3{b,s,i,f,d,ub,us,ui}[v], normalized as glColor.
#define FGL_SECONDARY_COLOR_VARIANTS(sfx, T)                                       \
  FGL_EXPORT void GLAPIENTRY glSecondaryColor3##sfx(T r, T g, T b) {               \
    fgl::api::set_secondary_color(normalized(r), normalized(g), normalized(b));    \
  }                                                                                \
  FGL_EXPORT void GLAPIENTRY glSecondaryColor3##sfx##v(const T* v) {               \
    glSecondaryColor3##sfx(v[0], v[1], v[2]);                                      \
  }
FGL_SECONDARY_COLOR_VARIANTS(b, GLbyte)
FGL_SECONDARY_COLOR_VARIANTS(s, GLshort)
FGL_SECONDARY_COLOR_VARIANTS(i, GLint)
FGL_SECONDARY_COLOR_VARIANTS(f, GLfloat)
FGL_SECONDARY_COLOR_VARIANTS(d, GLdouble)
FGL_SECONDARY_COLOR_VARIANTS(ub, GLubyte)
FGL_SECONDARY_COLOR_VARIANTS(us, GLushort)
FGL_SECONDARY_COLOR_VARIANTS(ui, GLuint)
#undef FGL_SECONDARY_COLOR_VARIANTS

FGL_EXPORT void GLAPIENTRY glFogCoordf(GLfloat coord) { fgl::api::set_fog_coord(coord); }
FGL_EXPORT void GLAPIENTRY glFogCoordfv(const GLfloat* coord) { fgl::api::set_fog_coord(*coord); }
FGL_EXPORT void GLAPIENTRY glFogCoordd(GLdouble coord) { fgl::api::set_fog_coord(float(coord)); }
FGL_EXPORT void GLAPIENTRY glFogCoorddv(const GLdouble* coord) {
  fgl::api::set_fog_coord(float(*coord));
}

// glNormal3{b,s,i,f,d}[v]
#define FGL_NORMAL_VARIANTS(sfx, T)                                                          \
  FGL_EXPORT void GLAPIENTRY glNormal3##sfx(T x, T y, T z) {                                 \
    set_normal(normalized(x), normalized(y), normalized(z));                                 \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glNormal3##sfx##v(const T* v) { glNormal3##sfx(v[0], v[1], v[2]); }
FGL_NORMAL_VARIANTS(b, GLbyte)
FGL_NORMAL_VARIANTS(s, GLshort)
FGL_NORMAL_VARIANTS(i, GLint)
FGL_NORMAL_VARIANTS(f, GLfloat)
FGL_NORMAL_VARIANTS(d, GLdouble)
#undef FGL_NORMAL_VARIANTS

// glTexCoord{1,2,3,4}{s,i,f,d}[v]: values converted, not normalized.
#define FGL_TEXCOORD_VARIANTS(sfx, T)                                                         \
  FGL_EXPORT void GLAPIENTRY glTexCoord1##sfx(T s) { set_texcoord(1, float(s), 0, 0, 1); }    \
  FGL_EXPORT void GLAPIENTRY glTexCoord2##sfx(T s, T t) {                                     \
    set_texcoord(2, float(s), float(t), 0, 1);                                                \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glTexCoord3##sfx(T s, T t, T r) {                                \
    set_texcoord(3, float(s), float(t), float(r), 1);                                         \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glTexCoord4##sfx(T s, T t, T r, T q) {                           \
    set_texcoord(4, float(s), float(t), float(r), float(q));                                  \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glTexCoord1##sfx##v(const T* v) { glTexCoord1##sfx(v[0]); }      \
  FGL_EXPORT void GLAPIENTRY glTexCoord2##sfx##v(const T* v) { glTexCoord2##sfx(v[0], v[1]); } \
  FGL_EXPORT void GLAPIENTRY glTexCoord3##sfx##v(const T* v) {                                \
    glTexCoord3##sfx(v[0], v[1], v[2]);                                                       \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glTexCoord4##sfx##v(const T* v) {                                \
    glTexCoord4##sfx(v[0], v[1], v[2], v[3]);                                                 \
  }
FGL_TEXCOORD_VARIANTS(s, GLshort)
FGL_TEXCOORD_VARIANTS(i, GLint)
FGL_TEXCOORD_VARIANTS(f, GLfloat)
FGL_TEXCOORD_VARIANTS(d, GLdouble)
#undef FGL_TEXCOORD_VARIANTS

// glMultiTexCoord{1,2,3,4}{s,i,f,d}[v] (GL 1.3): glTexCoord for the unit
// of `target`.
#define FGL_MULTITEXCOORD_VARIANTS(sfx, T)                                                    \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord1##sfx(GLenum target, T s) {                      \
    set_texcoord(multitexcoord_unit(target), 1, float(s), 0, 0, 1);                           \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord2##sfx(GLenum target, T s, T t) {                 \
    set_texcoord(multitexcoord_unit(target), 2, float(s), float(t), 0, 1);                    \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord3##sfx(GLenum target, T s, T t, T r) {            \
    set_texcoord(multitexcoord_unit(target), 3, float(s), float(t), float(r), 1);             \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord4##sfx(GLenum target, T s, T t, T r, T q) {       \
    set_texcoord(multitexcoord_unit(target), 4, float(s), float(t), float(r), float(q));      \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord1##sfx##v(GLenum target, const T* v) {            \
    glMultiTexCoord1##sfx(target, v[0]);                                                      \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord2##sfx##v(GLenum target, const T* v) {            \
    glMultiTexCoord2##sfx(target, v[0], v[1]);                                                \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord3##sfx##v(GLenum target, const T* v) {            \
    glMultiTexCoord3##sfx(target, v[0], v[1], v[2]);                                          \
  }                                                                                           \
  FGL_EXPORT void GLAPIENTRY glMultiTexCoord4##sfx##v(GLenum target, const T* v) {            \
    glMultiTexCoord4##sfx(target, v[0], v[1], v[2], v[3]);                                    \
  }
FGL_MULTITEXCOORD_VARIANTS(s, GLshort)
FGL_MULTITEXCOORD_VARIANTS(i, GLint)
FGL_MULTITEXCOORD_VARIANTS(f, GLfloat)
FGL_MULTITEXCOORD_VARIANTS(d, GLdouble)
#undef FGL_MULTITEXCOORD_VARIANTS

FGL_EXPORT void GLAPIENTRY glEdgeFlag(GLboolean flag) { fgl::api::set_edge_flag(flag); }
FGL_EXPORT void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) { fgl::api::set_edge_flag(*flag); }

namespace {

// glArrayElement replays an element through the immediate-mode commands
// (api_arrayelt.c), so it takes their conversions, not the array fetch's.
template <class T>
void replay_color(int size, const void* p) {
  T v[4];
  std::memcpy(v, p, sizeof(T) * size_t(size));
  const float r = normalized(v[0]), g = normalized(v[1]), b = normalized(v[2]);
  // Only glColor3f[v] sends three components (see set_color).
  if (size == 4)
    set_color(4, r, g, b, normalized(v[3]));
  else
    set_color(std::is_same_v<T, GLfloat> ? 3 : 4, r, g, b, 1.0f);
}

template <class T>
void replay_secondary_color(const void* p) {
  T v[3];
  std::memcpy(v, p, sizeof v);
  set_secondary_color(normalized(v[0]), normalized(v[1]), normalized(v[2]));
}

template <class T>
void replay_normal(const void* p) {
  T v[3];
  std::memcpy(v, p, sizeof v);
  set_normal(normalized(v[0]), normalized(v[1]), normalized(v[2]));
}

template <class T>
void replay_vertex(int size, const void* p) {
  T v[4] = {T(0), T(0), T(0), T(1)};
  std::memcpy(v, p, sizeof(T) * size_t(size));
  emit_vertex(size, float(v[0]), float(v[1]), float(v[2]), float(v[3]));
}

template <class T>
void replay_texcoord(int unit, int size, const void* p) {
  T v[4] = {T(0), T(0), T(0), T(1)};
  std::memcpy(v, p, sizeof(T) * size_t(size));
  set_texcoord(unit, size, float(v[0]), float(v[1]), float(v[2]), float(v[3]));
}

template <class Fn>
void by_type(GLenum type, Fn&& fn) {
  switch (type) {
    case GL_BYTE: fn(GLbyte{}); break;
    case GL_UNSIGNED_BYTE: fn(GLubyte{}); break;
    case GL_SHORT: fn(GLshort{}); break;
    case GL_UNSIGNED_SHORT: fn(GLushort{}); break;
    case GL_INT: fn(GLint{}); break;
    case GL_UNSIGNED_INT: fn(GLuint{}); break;
    case GL_DOUBLE: fn(GLdouble{}); break;
    default: fn(GLfloat{}); break;
  }
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glArrayElement(GLint i) {
  fgl::Context* ctx = fgl::api::context();
  if (!ctx) return;
  if (i < 0) return ctx->record_error(GL_INVALID_VALUE);
  const fgl::ClientArrayState& a = ctx->arrays;
  if (a.normal.active())
    by_type(a.normal.type, [&](auto t) {
      replay_normal<decltype(t)>(a.normal.element_ptr(size_t(i), sizeof t));
    });
  if (a.color.active())
    by_type(a.color.type, [&](auto t) {
      replay_color<decltype(t)>(a.color.size, a.color.element_ptr(size_t(i), sizeof t));
    });
  if (a.secondary_color.active())
    by_type(a.secondary_color.type, [&](auto t) {
      replay_secondary_color<decltype(t)>(a.secondary_color.element_ptr(size_t(i), sizeof t));
    });
  if (a.fog_coord.active())
    by_type(a.fog_coord.type, [&](auto t) {
      decltype(t) f;
      std::memcpy(&f, a.fog_coord.element_ptr(size_t(i), sizeof t), sizeof f);
      fgl::api::set_fog_coord(float(f));
    });
  for (int u = 0; u < fgl::kMaxTextureUnits; ++u) {
    const fgl::ClientArray& tc = a.texcoord[size_t(u)];
    if (tc.active())
      by_type(tc.type, [&](auto t) {
        replay_texcoord<decltype(t)>(u, tc.size, tc.element_ptr(size_t(i), sizeof t));
      });
  }
  if (a.edge_flag.active())
    fgl::api::set_edge_flag(*static_cast<const GLboolean*>(a.edge_flag.element_ptr(size_t(i), 1)));
  if (a.vertex.active())
    by_type(a.vertex.type, [&](auto t) {
      replay_vertex<decltype(t)>(a.vertex.size, a.vertex.element_ptr(size_t(i), sizeof t));
    });
}
