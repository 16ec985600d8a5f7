// Whole-framebuffer commands: clears, pixel store, readback, flush.
#include "api/api.h"
#include "numerics/numerics.h"
#include "raster/accum.h"
#include "raster/bitmap.h"
#include "raster/clear.h"
#include "raster/readback.h"

using namespace fgl;

FGL_EXPORT void GLAPIENTRY glClear(GLbitfield mask) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glClear(mask));
  constexpr GLbitfield kLegal =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~kLegal) {
    ctx->record_error(GL_INVALID_VALUE);
    return;
  }
  api::flush_vertices(*ctx);
  // Selection and feedback clear nothing (Mesa's clear.c).
  if (ctx->render_mode == GL_RENDER) raster::clear(*ctx, mask);
}

FGL_EXPORT void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glClearColor(r, g, b, a));
  // Stored unclamped as Mesa does; the packing saturates.
  if (Context* ctx = api::context_outside_begin_end()) ctx->color_buffer.clear = {r, g, b, a};
}

FGL_EXPORT void GLAPIENTRY glClearDepth(GLclampd depth) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glClearDepth(depth));
  if (Context* ctx = api::context_outside_begin_end())
    ctx->depth.clear = depth < 0.0 ? 0.0 : (depth > 1.0 ? 1.0 : depth);
}

FGL_EXPORT void GLAPIENTRY glClearStencil(GLint s) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glClearStencil(s));
  if (Context* ctx = api::context_outside_begin_end()) ctx->stencil.clear = s;
}

// Stored clamped to [-1, 1] with Mesa's CLAMP, so NaN becomes -1 (accum.c).
FGL_EXPORT void GLAPIENTRY glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glClearAccum(r, g, b, a));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const auto clamp = [](float x) { return x > -1.0f ? (x > 1.0f ? 1.0f : x) : -1.0f; };
  ctx->accum.clear = {clamp(r), clamp(g), clamp(b), clamp(a)};
}

// _mesa_Accum: the stored vertices are drawn before anything is checked;
// then the op, then the buffer. Selection and feedback accumulate nothing.
FGL_EXPORT void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FGL_COMPILE(ctx, glAccum(op, value));
  api::flush_vertices(*ctx);
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    return ctx->record_error(GL_INVALID_ENUM);
  if (!ctx->draw_buffer || !ctx->draw_buffer->has_accum())
    return ctx->record_error(GL_INVALID_OPERATION);
  if (ctx->render_mode == GL_RENDER) raster::accumulate(*ctx, op, value);
}

namespace {

void pixel_store(GLenum pname, GLint value) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  for (const PixelStoreParam& p : kPixelStoreParams) {
    if (p.pname != pname) continue;
    const bool alignment = p.field == &PixelStoreState::alignment;
    if (alignment ? (value != 1 && value != 2 && value != 4 && value != 8)
                  : (!p.is_boolean && value < 0)) {
      ctx->record_error(GL_INVALID_VALUE);
      return;
    }
    PixelStoreState& ps = p.pack ? ctx->pack : ctx->unpack;
    ps.*p.field = p.is_boolean ? (value != 0) : value;
    return;
  }
  ctx->record_error(GL_INVALID_ENUM);
}

// glDrawBuffer and glReadBuffer: GL_NONE always; otherwise the name must be
// known and select a buffer the drawable has (front left, plus back left
// when double-buffered; no stereo, no aux).
void select_color_buffer(Context* ctx, GLenum name, bool read) {
  if (!ctx) return;
  api::flush_vertices(*ctx);
  Framebuffer* const selected = read ? ctx->read_framebuffer : ctx->draw_buffer;
  if (name != GL_NONE && selected) {
    const Framebuffer& fb = *selected;
    const uint8_t bits = color_buffer_bits(fb, name, read);
    if (bits == 0) return ctx->record_error(GL_INVALID_ENUM);
    if (!(bits & fb.existing_buffers())) return ctx->record_error(GL_INVALID_OPERATION);
  }
  (read ? ctx->pixel_mode.read_buffer : ctx->color_buffer.draw_buffer) = name;
}

void present(Context& ctx) {
  api::flush_vertices(ctx);
  raster::flush_bitmap_cache(ctx);  // st_glFlush
  if (ctx.present) ctx.present(ctx);
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glDrawBuffer(GLenum mode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glDrawBuffer(mode));
  select_color_buffer(api::context_outside_begin_end(), mode, false);
}

FGL_EXPORT void GLAPIENTRY glReadBuffer(GLenum mode) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glReadBuffer(mode));
  select_color_buffer(api::context_outside_begin_end(), mode, true);
}

FGL_EXPORT void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) { pixel_store(pname, param); }
FGL_EXPORT void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) {
  pixel_store(pname, numerics::lround_to_int(param));
}

FGL_EXPORT void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height,
                                        GLenum format, GLenum type, GLvoid* pixels) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  api::flush_vertices(*ctx);
  raster::flush_bitmap_cache(*ctx);  // st_ReadPixels
  const GLenum err = raster::read_pixels(*ctx, x, y, width, height, format, type, pixels);
  if (err != GL_NO_ERROR) ctx->record_error(err);
}

FGL_EXPORT void GLAPIENTRY glFlush(void) {
  if (Context* ctx = api::immediate_context_outside_begin_end()) present(*ctx);
}

FGL_EXPORT void GLAPIENTRY glFinish(void) {
  if (Context* ctx = api::immediate_context_outside_begin_end()) present(*ctx);
}
