// glDrawPixels, glCopyPixels, glPixelZoom and glPixelTransfer (GL 1.x
// 3.6.3-3.6.4, 4.3.3; Mesa's drawpix.c and pixel.c).
#include <algorithm>

#include "api/api.h"
#include "numerics/numerics.h"
#include "raster/pixels.h"

using namespace fgl;

namespace {

void draw_pixels_now(Context& ctx, const raster::ClientImage& image) {
  api::flush_vertices(ctx);
  if (image.width < 0 || image.height < 0) return ctx.record_error(GL_INVALID_VALUE);
  GLenum err = raster::check_draw_pixels(ctx, image.format, image.type);
  if (err == GL_NO_ERROR) err = raster::draw_pixels(ctx, image);
  if (err != GL_NO_ERROR) ctx.record_error(err);
}

// _mesa_PixelTransferf: every value goes through the float entry point;
// the flags are "param != 0" (NaN sets them), the indices truncate.
void pixel_transfer(Context& ctx, GLenum pname, float param) {
  PixelModeState& pm = ctx.pixel_mode;
  switch (pname) {
    case GL_MAP_COLOR: return api::set_state(ctx, pm.map_color, param != 0.0f);
    case GL_MAP_STENCIL: return api::set_state(ctx, pm.map_stencil, param != 0.0f);
    case GL_INDEX_SHIFT: return api::set_state(ctx, pm.index_shift, numerics::truncate_to_int(param));
    case GL_INDEX_OFFSET: return api::set_state(ctx, pm.index_offset, numerics::truncate_to_int(param));
    case GL_RED_SCALE: return api::set_state(ctx, pm.scale[0], param);
    case GL_GREEN_SCALE: return api::set_state(ctx, pm.scale[1], param);
    case GL_BLUE_SCALE: return api::set_state(ctx, pm.scale[2], param);
    case GL_ALPHA_SCALE: return api::set_state(ctx, pm.scale[3], param);
    case GL_RED_BIAS: return api::set_state(ctx, pm.bias[0], param);
    case GL_GREEN_BIAS: return api::set_state(ctx, pm.bias[1], param);
    case GL_BLUE_BIAS: return api::set_state(ctx, pm.bias[2], param);
    case GL_ALPHA_BIAS: return api::set_state(ctx, pm.bias[3], param);
    case GL_DEPTH_SCALE: return api::set_state(ctx, pm.depth_scale, param);
    case GL_DEPTH_BIAS: return api::set_state(ctx, pm.depth_bias, param);
    default: return ctx.record_error(GL_INVALID_ENUM);
  }
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                        const GLvoid* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  raster::ClientImage image;
  image.width = width;
  image.height = height;
  image.format = format;
  image.type = type;
  image.unpack = ctx->unpack;
  image.pixels = static_cast<const uint8_t*>(pixels);
  // A list keeps a copy of the pixels the unpack state selects now (between
  // a compiled glBegin and glEnd the list gets the error instead, below).
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx)) {
    const raster::ClientImage copy = raster::copy_client_image(image);
    auto replay = [copy] {
      if (Context* c = api::context_outside_begin_end()) draw_pixels_now(*c, copy);
    };
    if (lists::record(*ctx, replay)) return;
  }
  ctx = api::context_outside_begin_end();
  if (ctx) draw_pixels_now(*ctx, image);
}

FGL_EXPORT void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height,
                                        GLenum type) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glCopyPixels(x, y, width, height, type));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  api::flush_vertices(*ctx);
  if (width < 0 || height < 0) return ctx->record_error(GL_INVALID_VALUE);
  const GLenum err = raster::copy_pixels(*ctx, x, y, width, height, type);
  if (err != GL_NO_ERROR) ctx->record_error(err);
}

FGL_EXPORT void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glPixelZoom(xfactor, yfactor));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  api::set_state(*ctx, ctx->pixel_mode.zoom_x, xfactor);
  api::set_state(*ctx, ctx->pixel_mode.zoom_y, yfactor);
}

FGL_EXPORT void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glPixelTransferf(pname, param));
  if (Context* ctx = api::context_outside_begin_end()) pixel_transfer(*ctx, pname, param);
}

FGL_EXPORT void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glPixelTransferi(pname, param));
  if (Context* ctx = api::context_outside_begin_end()) pixel_transfer(*ctx, pname, float(param));
}
