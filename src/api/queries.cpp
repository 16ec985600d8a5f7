// State queries: glGetError, glGetString and glGet{Boolean,Integer,Float,Double}v.
#include <cmath>

#include "api/api.h"
#include "numerics/numerics.h"
#include "state/get_table.h"

using namespace fgl;

namespace {

// What glGetString answers. The version is GL 1.5's API less texturing,
// the imaging paths and the rest README lists as not yet implemented;
// programs look for the functions the version promises.
constexpr const char* kVendor = "FixedGL";
constexpr const char* kRenderer = "FixedGL software rasterizer";
constexpr const char* kVersion = "1.5 FixedGL 0.1.0";

// GL's conversions when the query type differs from the state's type.
GLint to_integer(GetKind kind, double v) {
  switch (kind) {
    case GetKind::kNormalized: {
      // Mesa's FLOAT_TO_INT; out of range, x86's conversion gives INT_MIN.
      const double d = 2147483647.0 * v;
      return (d >= -2147483648.0 && d < 2147483648.0) ? GLint(d) : GLint(-2147483647 - 1);
    }
    // IROUND of the float state: Mesa's lroundf (0.49999997 gives 0, 5e9
    // wraps, NaN gives 0); v holds the float exactly.
    case GetKind::kFloat: return numerics::lround_to_int(float(v));
    default: return GLint(v);
  }
}

// Runs the query and hands each value to `store`; errors as the spec says.
template <class Store>
void get(GLenum pname, Store&& store) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (reads_current_attrib(pname)) tnl::flush_current(*ctx);
  GetKind kind;
  GetValues values;
  if (!get_state(*ctx, pname, kind, values)) {
    ctx->record_error(GL_INVALID_ENUM);
    return;
  }
  for (int i = 0; i < values.count; ++i) store(i, kind, values.v[i]);
}

}  // namespace

FGL_EXPORT GLenum GLAPIENTRY glGetError(void) {
  // Inside glBegin/glEnd: returns 0 and records GL_INVALID_OPERATION.
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return GL_NO_ERROR;
  const GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

FGL_EXPORT const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return nullptr;
  const char* s = nullptr;
  switch (name) {
    case GL_VENDOR: s = kVendor; break;
    case GL_RENDERER: s = kRenderer; break;
    case GL_VERSION: s = kVersion; break;
    case GL_EXTENSIONS: s = api::extension_string(); break;
    default: ctx->record_error(GL_INVALID_ENUM); return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

FGL_EXPORT void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  if (!params) return;
  get(pname, [&](int i, GetKind, double v) { params[i] = v != 0.0 ? GL_TRUE : GL_FALSE; });
}

FGL_EXPORT void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  if (!params) return;
  get(pname, [&](int i, GetKind kind, double v) { params[i] = to_integer(kind, v); });
}

FGL_EXPORT void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  if (!params) return;
  get(pname, [&](int i, GetKind, double v) { params[i] = GLfloat(v); });
}

FGL_EXPORT void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  if (!params) return;
  get(pname, [&](int i, GetKind, double v) { params[i] = v; });
}
