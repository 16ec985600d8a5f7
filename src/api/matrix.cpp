// Coordinate transformation: matrix modes, stacks and the matrix commands
// (GL 1.x spec 2.10.2). Arithmetic lives in state/matrix.cpp.
#include <algorithm>
#include <array>

#include "api/api.h"

namespace fgl::api {
namespace {

// Applies `op` to the current matrix, outside glBegin/glEnd only; Mesa
// flushes before every such change.
template <class Op>
void modify_current_matrix(Op&& op) {
  Context* ctx = context_outside_begin_end();
  if (!ctx) return;
  flush_vertices(*ctx);
  op(ctx->current_matrix_stack().top());
  ctx->dirty = true;
}

// glLoadMatrix: Mesa skips (and does not flush) when the values are equal.
void replace_current_matrix(const Mat4& m) {
  Context* ctx = context_outside_begin_end();
  if (!ctx) return;
  TrackedMatrix& top = ctx->current_matrix_stack().top();
  if (top.m == m) return;
  flush_vertices(*ctx);
  top.load(m);
  ctx->dirty = true;
}

template <class T>
Mat4 to_mat4(const T* m) {
  Mat4 r;
  for (int i = 0; i < 16; ++i) r.m[i] = float(m[i]);
  return r;
}

template <class T>
void load_matrix(const T* m, bool transpose) {
  if (!m) return;
  replace_current_matrix(transpose ? to_mat4(m).transposed() : to_mat4(m));
}

template <class T>
void mult_matrix(const T* m, bool transpose) {
  if (!m) return;
  const Mat4 r = transpose ? to_mat4(m).transposed() : to_mat4(m);
  // matrix_mult ignores an identity operand, bit for bit.
  if (r == Mat4::identity()) {
    context_outside_begin_end();  // still GL_INVALID_OPERATION inside glBegin/glEnd
    return;
  }
  modify_current_matrix([&](TrackedMatrix& top) { top.multiply(r); });
}

// glFrustum/glOrtho reject empty volumes, glFrustum also non-positive
// depths, after the arguments became floats; written as Mesa writes it, so
// NaN passes (matrix.c matrix_frustum, matrix_ortho).
bool valid_volume(float l, float r, float b, float t, float n, float f, bool perspective) {
  if (perspective && (n <= 0.0f || f <= 0.0f)) return false;
  return !(l == r || b == t || n == f);
}

template <class T>
void rotate_current(T angle, T x, T y, T z) {
  // matrix_rotate flushes, then skips a zero angle entirely.
  modify_current_matrix([&](TrackedMatrix& m) {
    if (float(angle) != 0.0f) m.rotate(float(angle), float(x), float(y), float(z));
  });
}
template <class T>
void translate_current(T x, T y, T z) {
  modify_current_matrix([&](TrackedMatrix& m) { m.translate(float(x), float(y), float(z)); });
}
template <class T>
void scale_current(T x, T y, T z) {
  modify_current_matrix([&](TrackedMatrix& m) { m.scale(float(x), float(y), float(z)); });
}

}  // namespace
}  // namespace fgl::api

using namespace fgl;

FGL_EXPORT void GLAPIENTRY glMatrixMode(GLenum mode) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glMatrixMode(mode));
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    ctx->record_error(GL_INVALID_ENUM);
    return;
  }
  if (ctx->transform.matrix_mode == mode && mode != GL_TEXTURE) return;
  api::flush_vertices(*ctx);
  ctx->transform.matrix_mode = mode;
}

FGL_EXPORT void GLAPIENTRY glLoadIdentity(void) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glLoadIdentity());
  api::modify_current_matrix([](TrackedMatrix& m) { m.set_identity(); });
}

namespace {

// Display lists keep matrices as the float values glLoadMatrixf and
// glMultMatrixf would receive (Mesa's save_LoadMatrix* convert and transpose).
template <class T>
bool compile_matrix(const T* m, bool transpose, bool load) {
  Context* ctx = api::context();
  if (!ctx || !m || !lists::compiling(*ctx)) return false;
  std::array<GLfloat, 16> v;
  for (int i = 0; i < 16; ++i) v[size_t(i)] = GLfloat(m[transpose ? (i % 4) * 4 + i / 4 : i]);
  return lists::record(*ctx, [v, load] { load ? glLoadMatrixf(v.data()) : glMultMatrixf(v.data()); });
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  if (!compile_matrix(m, false, true)) api::load_matrix(m, false);
}
FGL_EXPORT void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  if (!compile_matrix(m, false, true)) api::load_matrix(m, false);
}
FGL_EXPORT void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) {
  if (!compile_matrix(m, true, true)) api::load_matrix(m, true);
}
FGL_EXPORT void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) {
  if (!compile_matrix(m, true, true)) api::load_matrix(m, true);
}
FGL_EXPORT void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  if (!compile_matrix(m, false, false)) api::mult_matrix(m, false);
}
FGL_EXPORT void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  if (!compile_matrix(m, false, false)) api::mult_matrix(m, false);
}
FGL_EXPORT void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) {
  if (!compile_matrix(m, true, false)) api::mult_matrix(m, true);
}
FGL_EXPORT void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) {
  if (!compile_matrix(m, true, false)) api::mult_matrix(m, true);
}

FGL_EXPORT void GLAPIENTRY glPushMatrix(void) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glPushMatrix());
  MatrixStack& stack = ctx->current_matrix_stack();
  if (int(stack.entries.size()) >= stack.max_depth) {
    ctx->record_error(GL_STACK_OVERFLOW);
    return;
  }
  // _math_matrix_push_copy analyses first, so an unchanged pop compares equal.
  stack.top().analyse();
  stack.entries.push_back(stack.top());
}

FGL_EXPORT void GLAPIENTRY glPopMatrix(void) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glPopMatrix());
  MatrixStack& stack = ctx->current_matrix_stack();
  if (stack.entries.size() <= 1) {
    ctx->record_error(GL_STACK_UNDERFLOW);
    return;
  }
  if (!(stack.entries[stack.entries.size() - 2] == stack.top())) api::flush_vertices(*ctx);
  stack.entries.pop_back();
  ctx->dirty = true;
}

FGL_EXPORT void GLAPIENTRY glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glRotatef(a, x, y, z));
  api::rotate_current(a, x, y, z);
}
FGL_EXPORT void GLAPIENTRY glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glRotatef(GLfloat(a), GLfloat(x), GLfloat(y), GLfloat(z)));
  api::rotate_current(a, x, y, z);
}
FGL_EXPORT void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glTranslatef(x, y, z));
  api::translate_current(x, y, z);
}
FGL_EXPORT void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glTranslatef(GLfloat(x), GLfloat(y), GLfloat(z)));
  api::translate_current(x, y, z);
}
FGL_EXPORT void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glScalef(x, y, z));
  api::scale_current(x, y, z);
}
FGL_EXPORT void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glScalef(GLfloat(x), GLfloat(y), GLfloat(z)));
  api::scale_current(x, y, z);
}

FGL_EXPORT void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n,
                                     GLdouble f) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glFrustum(l, r, b, t, n, f));
  if (!api::valid_volume(float(l), float(r), float(b), float(t), float(n), float(f), true)) {
    ctx->record_error(GL_INVALID_VALUE);
    return;
  }
  api::flush_vertices(*ctx);
  ctx->current_matrix_stack().top().frustum(float(l), float(r), float(b), float(t), float(n),
                                            float(f));
  ctx->dirty = true;
}

FGL_EXPORT void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n,
                                   GLdouble f) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glOrtho(l, r, b, t, n, f));
  if (!api::valid_volume(float(l), float(r), float(b), float(t), float(n), float(f), false)) {
    ctx->record_error(GL_INVALID_VALUE);
    return;
  }
  api::flush_vertices(*ctx);
  ctx->current_matrix_stack().top().ortho(float(l), float(r), float(b), float(t), float(n),
                                          float(f));
  ctx->dirty = true;
}

FGL_EXPORT void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glViewport(x, y, width, height));
  if (width < 0 || height < 0) {
    ctx->record_error(GL_INVALID_VALUE);
    return;
  }
  if (ctx->viewport_changed) ctx->viewport_changed(*ctx);
  ViewportState& vp = ctx->viewport;
  width = std::min(width, kMaxViewportDim);
  height = std::min(height, kMaxViewportDim);
  vp.initialized = true;
  if (vp.x == x && vp.y == y && vp.width == width && vp.height == height) return;
  api::flush_vertices(*ctx);
  vp.x = x;
  vp.y = y;
  vp.width = width;
  vp.height = height;
  ctx->dirty = true;
}

FGL_EXPORT void GLAPIENTRY glDepthRange(GLclampd n, GLclampd f) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glDepthRange(n, f));
  // Mesa's SATURATE, x > 0 ? (x > 1 ? 1 : x) : 0, so a NaN becomes 0
  // (std::clamp would keep it).
  auto saturate = [](double x) { return x > 0.0 ? (x > 1.0 ? 1.0 : x) : 0.0; };
  const float near_val = float(saturate(n));
  const float far_val = float(saturate(f));
  if (ctx->viewport.near_val == near_val && ctx->viewport.far_val == far_val) return;
  api::flush_vertices(*ctx);
  ctx->viewport.near_val = near_val;
  ctx->viewport.far_val = far_val;
  ctx->dirty = true;
}

// glClipPlane (GL 1.x 2.11): the plane is taken to eye space by the inverse
// modelview at the time of the call (_mesa_ClipPlane); the clip-space form
// follows the projection (DerivedState::user_clip_plane).
FGL_EXPORT void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  using namespace fgl;
  Context* ctx = api::context();
  if (!ctx) return;
  if (lists::compiling(*ctx)) {
    const std::array<GLdouble, 4> eq = {equation[0], equation[1], equation[2], equation[3]};
    if (lists::record(*ctx, [=] { glClipPlane(plane, eq.data()); })) return;
  }
  ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const GLuint p = plane - GL_CLIP_PLANE0;  // unsigned: any enum, no overflow
  if (p >= GLuint(kMaxClipPlanes)) return ctx->record_error(GL_INVALID_ENUM);
  TrackedMatrix& modelview = ctx->modelview.top();
  modelview.analyse();
  const Vec4 eq = {float(equation[0]), float(equation[1]), float(equation[2]), float(equation[3])};
  const Vec4 eye = transform_vector(eq, modelview.inv);
  if (eye == ctx->transform.clip_plane[size_t(p)]) return;
  api::flush_vertices(*ctx);
  ctx->transform.clip_plane[size_t(p)] = eye;
  ctx->dirty = true;
}

FGL_EXPORT void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  using namespace fgl;
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const GLuint p = plane - GL_CLIP_PLANE0;  // unsigned: any enum, no overflow
  if (p >= GLuint(kMaxClipPlanes)) return ctx->record_error(GL_INVALID_ENUM);
  for (size_t i = 0; i < 4; ++i) equation[i] = GLdouble(ctx->transform.clip_plane[size_t(p)][i]);
}
