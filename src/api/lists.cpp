// Display-list commands (GL 1.x spec 5.4): names, compilation, execution.
#include "api/api.h"
#include "numerics/numerics.h"
#include "state/shared.h"

using namespace fgl;

FGL_EXPORT GLuint GLAPIENTRY glGenLists(GLsizei range) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return 0;
  if (range < 0) {
    ctx->record_error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  return ctx->shared->gen_lists(range);
}

FGL_EXPORT void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (range < 0) return ctx->record_error(GL_INVALID_VALUE);
  ctx->shared->delete_lists(list, range);
}

FGL_EXPORT GLboolean GLAPIENTRY glIsList(GLuint list) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  return ctx->shared->is_list(list) ? GL_TRUE : GL_FALSE;
}

FGL_EXPORT void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  if (Context* ctx = api::context()) tnl::flush_current(*ctx);  // before any check, as Mesa
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (list == 0) return ctx->record_error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return ctx->record_error(GL_INVALID_ENUM);
  if (ctx->lists->compiler) return ctx->record_error(GL_INVALID_OPERATION);
  api::flush_vertices(*ctx);
  auto c = std::make_unique<lists::Compiler>();
  c->name = list;
  c->mode = mode;
  c->list = std::make_unique<lists::DisplayList>();
  ctx->lists->compiler = std::move(c);
}

FGL_EXPORT void GLAPIENTRY glEndList(void) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!ctx->lists->compiler) return ctx->record_error(GL_INVALID_OPERATION);
  lists::finish_compile(*ctx);
}

namespace {

// _mesa_CallList(s) starts with FLUSH_CURRENT; a list calling a list does
// not (execute_list runs it directly).
void flush_current_for_call(Context& ctx) {
  if (ctx.lists->call_depth == 0) tnl::flush_current(ctx);
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glCallList(GLuint list) {
  Context* ctx = api::context();
  if (!ctx) return;
  FGL_COMPILE_CALL(ctx, glCallList(list));
  flush_current_for_call(*ctx);
  lists::execute(*ctx, list);
}

namespace {

// The i-th name of a glCallLists array, per its type (GL 1.x table 5.7).
bool list_name(GLenum type, const void* lists, GLsizei i, GLuint& name) {
  const auto* b = static_cast<const GLubyte*>(lists);
  switch (type) {
    case GL_BYTE: name = GLuint(GLint(reinterpret_cast<const GLbyte*>(b)[i])); return true;
    case GL_UNSIGNED_BYTE: name = b[i]; return true;
    case GL_SHORT: name = GLuint(GLint(reinterpret_cast<const GLshort*>(b)[i])); return true;
    case GL_UNSIGNED_SHORT: name = reinterpret_cast<const GLushort*>(b)[i]; return true;
    case GL_INT: name = GLuint(reinterpret_cast<const GLint*>(b)[i]); return true;
    case GL_UNSIGNED_INT: name = reinterpret_cast<const GLuint*>(b)[i]; return true;
    // dlist.c translate_id: (GLint) of the float, so NaN and huge are 0x80000000.
    case GL_FLOAT: name = GLuint(numerics::truncate_to_int(reinterpret_cast<const GLfloat*>(b)[i])); return true;
    case GL_2_BYTES: name = GLuint(b[2 * i]) * 256u + b[2 * i + 1]; return true;
    case GL_3_BYTES: name = (GLuint(b[3 * i]) * 256u + b[3 * i + 1]) * 256u + b[3 * i + 2]; return true;
    case GL_4_BYTES:
      name = ((GLuint(b[4 * i]) * 256u + b[4 * i + 1]) * 256u + b[4 * i + 2]) * 256u + b[4 * i + 3];
      return true;
    default: return false;
  }
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  Context* ctx = api::context();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  std::vector<GLuint> names(static_cast<size_t>(n));
  for (GLsizei i = 0; i < n; ++i)
    if (!lists || !list_name(type, lists, i, names[size_t(i)])) return ctx->record_error(GL_INVALID_ENUM);
  // Compiled as the names themselves; the base applies when the list runs.
  FGL_COMPILE_CALL(ctx, glCallLists(GLsizei(names.size()), GL_UNSIGNED_INT, names.data()));
  flush_current_for_call(*ctx);
  for (GLuint name : names) lists::execute(*ctx, ctx->lists->base + name);
}

FGL_EXPORT void GLAPIENTRY glListBase(GLuint base) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glListBase(base));
  ctx->lists->base = base;
}
