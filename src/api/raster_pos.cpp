// The raster position and glBitmap (GL 1.x 2.13, 3.6.5; glWindowPos from
// GL 1.4).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "api/api.h"
#include "raster/bitmap.h"
#include "tnl/feedback.h"
#include "tnl/raster_pos.h"

using namespace fgl;

namespace {

void raster_pos(float x, float y, float z, float w) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, raster_pos(x, y, z, w));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  api::flush_vertices(*ctx);
  tnl::set_raster_pos(*ctx, {x, y, z, w});
}

void window_pos(float x, float y, float z) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, window_pos(x, y, z));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  api::flush_vertices(*ctx);
  tnl::set_window_pos(*ctx, x, y, z);
}

// _mesa_bitmap: "truncate, to satisfy conformance tests": the lower left
// pixel is floor(raster position + 0.0001 - origin); the raster position
// then moves whether or not anything was drawn.
void bitmap_at_raster_pos(Context& ctx, int width, int height, float xorig, float yorig,
                          float xmove, float ymove, const uint8_t* mask, bool from_list) {
  api::flush_vertices(ctx);
  if (width < 0 || height < 0) return ctx.record_error(GL_INVALID_VALUE);
  if (!ctx.current.raster_pos_valid) return;
  if (ctx.render_mode == GL_FEEDBACK) {
    tnl::feedback_raster_position(ctx, GL_BITMAP_TOKEN);
  } else if (ctx.render_mode == GL_SELECT) {
    // Nothing: GL 1.x appendix B, corollary 6.
  } else if (width > 0 && height > 0) {
    const float epsilon = 0.0001f;
    const float fx = std::floor(ctx.current.raster_pos[0] + epsilon - xorig);
    const float fy = std::floor(ctx.current.raster_pos[1] + epsilon - yorig);
    // A position beyond any framebuffer draws nothing (and must not overflow).
    if (std::fabs(fx) < 1e9f && std::fabs(fy) < 1e9f)
      raster::draw_bitmap(ctx, int(fx), int(fy), width, height, mask, from_list);
  }
  ctx.current.raster_pos[0] += xmove;
  ctx.current.raster_pos[1] += ymove;
}

}  // namespace

#define FGL_RASTER_POS_VARIANTS(sfx, T)                                                      \
  FGL_EXPORT void GLAPIENTRY glRasterPos2##sfx(T x, T y) { raster_pos(float(x), float(y), 0, 1); } \
  FGL_EXPORT void GLAPIENTRY glRasterPos3##sfx(T x, T y, T z) {                              \
    raster_pos(float(x), float(y), float(z), 1);                                             \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glRasterPos4##sfx(T x, T y, T z, T w) {                         \
    raster_pos(float(x), float(y), float(z), float(w));                                      \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glRasterPos2##sfx##v(const T* v) { glRasterPos2##sfx(v[0], v[1]); } \
  FGL_EXPORT void GLAPIENTRY glRasterPos3##sfx##v(const T* v) {                              \
    glRasterPos3##sfx(v[0], v[1], v[2]);                                                     \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glRasterPos4##sfx##v(const T* v) {                              \
    glRasterPos4##sfx(v[0], v[1], v[2], v[3]);                                               \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glWindowPos2##sfx(T x, T y) { window_pos(float(x), float(y), 0); } \
  FGL_EXPORT void GLAPIENTRY glWindowPos3##sfx(T x, T y, T z) {                              \
    window_pos(float(x), float(y), float(z));                                                \
  }                                                                                          \
  FGL_EXPORT void GLAPIENTRY glWindowPos2##sfx##v(const T* v) { glWindowPos2##sfx(v[0], v[1]); } \
  FGL_EXPORT void GLAPIENTRY glWindowPos3##sfx##v(const T* v) {                              \
    glWindowPos3##sfx(v[0], v[1], v[2]);                                                     \
  }
FGL_RASTER_POS_VARIANTS(s, GLshort)
FGL_RASTER_POS_VARIANTS(i, GLint)
FGL_RASTER_POS_VARIANTS(f, GLfloat)
FGL_RASTER_POS_VARIANTS(d, GLdouble)
#undef FGL_RASTER_POS_VARIANTS

FGL_EXPORT void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
                                    GLfloat xmove, GLfloat ymove, const GLubyte* bitmap) {
  Context* ctx = api::context();
  if (!ctx) return;
  // A list keeps the bits unpacked with the unpack state of compile time.
  if (lists::compiling(*ctx)) {
    auto mask = std::make_shared<const std::vector<uint8_t>>(
        raster::unpack_bitmap(ctx->unpack, std::max(width, 0), std::max(height, 0), bitmap));
    auto replay = [=] {
      if (Context* c = api::context_outside_begin_end())
        bitmap_at_raster_pos(*c, width, height, xorig, yorig, xmove, ymove, mask->data(), true);
    };
    if (lists::record(*ctx, replay)) return;
  }
  ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const std::vector<uint8_t> mask =
      raster::unpack_bitmap(ctx->unpack, std::max(width, 0), std::max(height, 0), bitmap);
  bitmap_at_raster_pos(*ctx, width, height, xorig, yorig, xmove, ymove, mask.data(), false);
}
