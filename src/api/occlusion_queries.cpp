// Occlusion queries (GL 1.5 4.1.7, 6.1.12): glGenQueries names objects, a
// GL_SAMPLES_PASSED query counts the fragments the fragment kernels write
// between glBeginQuery and glEndQuery, and its result is ready at once
// (FixedGL draws synchronously). Errors follow Mesa's queryobj.c; only
// glBeginQuery and glEndQuery are compiled into display lists (dlist.c).
#include <algorithm>
#include <limits>

#include "api/api.h"
#include "raster/bitmap.h"

using namespace fgl;

namespace {

// GL 1.5 has one query target.
bool is_target(GLenum target) { return target == GL_SAMPLES_PASSED; }

// The first of n consecutive unused names (_mesa_HashFindFreeKeyBlock):
// above the highest name used while there is room, else the lowest gap
// that fits; 0 when none does.
GLuint free_name_block(const QueryState& q, GLsizei n) {
  const GLuint count = GLuint(n);
  if (std::numeric_limits<GLuint>::max() - count > q.max_name) return q.max_name + 1;
  GLuint start = 1;
  for (const auto& [name, object] : q.objects) {
    if (name - start >= count) return start;
    start = name + 1;
  }
  return start != 0 && std::numeric_limits<GLuint>::max() - start >= count ? start : 0;
}

// The active query stops counting; its result is what it counted. The
// bitmaps cached so far count first (Mesa's end_query).
void end_active_query(Context& ctx) {
  raster::flush_bitmap_cache(ctx);
  QueryState& q = ctx.queries;
  q.objects[q.active].result = q.samples_passed;
  q.active = 0;
}

void begin_query(GLenum target, GLuint id) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  QueryState& q = ctx->queries;
  if (!is_target(target)) return ctx->record_error(GL_INVALID_ENUM);
  api::flush_vertices(*ctx);
  // Another query of the target already counting, or the name 0.
  if (q.active != 0 || id == 0) return ctx->record_error(GL_INVALID_OPERATION);
  raster::flush_bitmap_cache(*ctx);  // cached bitmaps do not count
  // A compatibility context accepts names glGenQueries never returned.
  QueryObject& object = q.objects[id];
  q.max_name = std::max(q.max_name, id);
  object.ever_bound = true;
  object.result = 0;
  q.active = id;
  q.samples_passed = 0;
}

void end_query(GLenum target) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (!is_target(target)) return ctx->record_error(GL_INVALID_ENUM);
  api::flush_vertices(*ctx);
  if (ctx->queries.active == 0) return ctx->record_error(GL_INVALID_OPERATION);
  end_active_query(*ctx);
}

// get_query_object: the result or its availability of a query that has
// been used and is not counting; GLint results saturate at INT_MAX.
template <class T>
void get_query_object(GLuint id, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const QueryState& q = ctx->queries;
  const auto it = id ? q.objects.find(id) : q.objects.end();
  if (it == q.objects.end() || !it->second.ever_bound || id == q.active)
    return ctx->record_error(GL_INVALID_OPERATION);
  uint64_t value;
  switch (pname) {
    case GL_QUERY_RESULT: value = it->second.result; break;
    case GL_QUERY_RESULT_AVAILABLE: value = GL_TRUE; break;
    default: return ctx->record_error(GL_INVALID_ENUM);
  }
  if (params) *params = T(std::min<uint64_t>(value, uint64_t(std::numeric_limits<T>::max())));
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glGenQueries(GLsizei n, GLuint* ids) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  QueryState& q = ctx->queries;
  const GLuint first = n > 0 && ids ? free_name_block(q, n) : 0;
  if (first == 0) return;  // as Mesa: no names left is no error
  for (GLsizei i = 0; i < n; ++i) {
    ids[i] = first + GLuint(i);
    q.objects[ids[i]];  // named, not yet a query (glIsQuery is false)
    q.max_name = std::max(q.max_name, ids[i]);
  }
}

FGL_EXPORT void GLAPIENTRY glDeleteQueries(GLsizei n, const GLuint* ids) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  api::flush_vertices(*ctx);
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  for (GLsizei i = 0; ids && i < n; ++i) {
    if (ids[i] == 0 || !ctx->queries.objects.contains(ids[i])) continue;
    if (ids[i] == ctx->queries.active) end_active_query(*ctx);  // deleting ends it
    ctx->queries.objects.erase(ids[i]);
  }
}

FGL_EXPORT GLboolean GLAPIENTRY glIsQuery(GLuint id) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || id == 0) return GL_FALSE;
  const auto it = ctx->queries.objects.find(id);
  return it != ctx->queries.objects.end() && it->second.ever_bound ? GL_TRUE : GL_FALSE;
}

FGL_EXPORT void GLAPIENTRY glBeginQuery(GLenum target, GLuint id) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, begin_query(target, id));
  begin_query(target, id);
}

FGL_EXPORT void GLAPIENTRY glEndQuery(GLenum target) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, end_query(target));
  end_query(target);
}

FGL_EXPORT void GLAPIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!is_target(target)) return ctx->record_error(GL_INVALID_ENUM);
  GLint value;
  switch (pname) {
    case GL_QUERY_COUNTER_BITS: value = 64; break;  // llvmpipe's SamplesPassed bits
    case GL_CURRENT_QUERY: value = GLint(ctx->queries.active); break;
    default: return ctx->record_error(GL_INVALID_ENUM);
  }
  if (params) *params = value;
}

FGL_EXPORT void GLAPIENTRY glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  get_query_object(id, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  get_query_object(id, pname, params);
}
