// glRenderMode, selection (glSelectBuffer and the name stack) and feedback
// (glFeedbackBuffer, glPassThrough), GL 1.x 5.2-5.3, with Mesa's errors and
// order of effects (main/feedback.c). What the primitives contribute is
// written by the pipeline through tnl/feedback.h.
#include "api/api.h"
#include "tnl/feedback.h"

using namespace fgl;

namespace {

bool is_feedback_type(GLenum type) {
  switch (type) {
    case GL_2D: case GL_3D: case GL_3D_COLOR: case GL_3D_COLOR_TEXTURE:
    case GL_4D_COLOR_TEXTURE: return true;
    default: return false;
  }
}

// No hit since the last record, the depth range empty.
void reset_hit(SelectionState& s) {
  s.hit = false;
  s.min_z = 1.0f;
  s.max_z = 0.0f;
}

void reset_name_stack(SelectionState& s) {
  s.depth = 0;
  reset_hit(s);
}

// The name-stack commands do nothing outside GL_SELECT; a change to the
// stack first writes the hit record of the names before it.
Context* selecting_context() {
  Context* ctx = api::context_outside_begin_end();
  return ctx && ctx->render_mode == GL_SELECT ? ctx : nullptr;
}

void init_names() {
  Context* ctx = selecting_context();
  if (!ctx) return;
  api::flush_vertices(*ctx);
  tnl::write_hit_record(*ctx);
  reset_name_stack(ctx->selection);
}

void load_name(GLuint name) {
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->selection;
  if (s.depth == 0) return ctx->record_error(GL_INVALID_OPERATION);
  api::flush_vertices(*ctx);
  tnl::write_hit_record(*ctx);
  s.names[size_t(s.depth - 1)] = name;
}

void push_name(GLuint name) {
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->selection;
  if (s.depth >= kMaxNameStackDepth) return ctx->record_error(GL_STACK_OVERFLOW);
  api::flush_vertices(*ctx);
  tnl::write_hit_record(*ctx);
  s.names[size_t(s.depth++)] = name;
}

void pop_name() {
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->selection;
  if (s.depth == 0) return ctx->record_error(GL_STACK_UNDERFLOW);
  api::flush_vertices(*ctx);
  tnl::write_hit_record(*ctx);
  --s.depth;
}

void pass_through(GLfloat token) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || ctx->render_mode != GL_FEEDBACK) return;
  api::flush_vertices(*ctx);
  tnl::feedback_token(*ctx, float(GL_PASS_THROUGH_TOKEN));
  tnl::feedback_token(*ctx, token);
}

// What leaving the current mode returns: the hit count or the number of
// feedback values, -1 when the buffer overflowed; the buffer starts over.
GLint leave_render_mode(Context& ctx) {
  GLint result = 0;
  if (ctx.render_mode == GL_SELECT) {
    SelectionState& s = ctx.selection;
    tnl::write_hit_record(ctx);
    result = s.count > size_t(s.size) ? -1 : s.hits;
    s.count = 0;
    s.hits = 0;
    reset_name_stack(s);
  } else if (ctx.render_mode == GL_FEEDBACK) {
    FeedbackState& f = ctx.feedback;
    result = f.count > size_t(f.size) ? -1 : GLint(f.count);
    f.count = 0;
  }
  return result;
}

}  // namespace

FGL_EXPORT GLint GLAPIENTRY glRenderMode(GLenum mode) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return 0;
  api::flush_vertices(*ctx);
  // As Mesa, the current mode is left (its results dropped) before the new
  // one is checked.
  const GLint result = leave_render_mode(*ctx);
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    ctx->record_error(GL_INVALID_ENUM);
    return 0;
  }
  // As Mesa: entering a mode without a buffer is GL_INVALID_OPERATION, and
  // the mode changes all the same.
  if ((mode == GL_SELECT && ctx->selection.size == 0) ||
      (mode == GL_FEEDBACK && ctx->feedback.size == 0))
    ctx->record_error(GL_INVALID_OPERATION);
  ctx->render_mode = mode;
  ctx->update_texcoord_units();
  ctx->dirty = true;
  return result;
}

FGL_EXPORT void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (size < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (ctx->render_mode == GL_SELECT) return ctx->record_error(GL_INVALID_OPERATION);
  api::flush_vertices(*ctx);
  SelectionState& s = ctx->selection;
  s.buffer = buffer;  // a null one is never written (Mesa would write through it)
  s.size = size;
  s.count = 0;
  reset_hit(s);
}

FGL_EXPORT void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  FeedbackState& f = ctx->feedback;
  if (ctx->render_mode == GL_FEEDBACK) return ctx->record_error(GL_INVALID_OPERATION);
  if (size < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!buffer && size > 0) {
    f.size = 0;
    return ctx->record_error(GL_INVALID_VALUE);
  }
  if (!is_feedback_type(type)) return ctx->record_error(GL_INVALID_ENUM);
  api::flush_vertices(*ctx);
  f.type = type;
  f.size = size;
  f.buffer = buffer;
  f.count = 0;
}

FGL_EXPORT void GLAPIENTRY glInitNames(void) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, init_names());
  init_names();
}

FGL_EXPORT void GLAPIENTRY glLoadName(GLuint name) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, load_name(name));
  load_name(name);
}

FGL_EXPORT void GLAPIENTRY glPushName(GLuint name) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, push_name(name));
  push_name(name);
}

FGL_EXPORT void GLAPIENTRY glPopName(void) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, pop_name());
  pop_name();
}

FGL_EXPORT void GLAPIENTRY glPassThrough(GLfloat token) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, pass_through(token));
  pass_through(token);
}
