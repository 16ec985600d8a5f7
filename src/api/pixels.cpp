// glDrawPixels, glCopyPixels, glPixelZoom and glPixelTransfer (GL 1.x
// 3.6.3-3.6.4, 4.3.3; Mesa's drawpix.c and pixel.c).
#include <algorithm>
#include <bit>
#include <cmath>
#include <type_traits>
#include <vector>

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

// _mesa_PixelMapfv's checks, in its order: the size (1 to 256, and a power
// of two for S_TO_S and the I_TO_{R,G,B,A} maps: Mesa leaves I_TO_I out of
// that test), then the map name (store_pixelmap). The values are floats
// already converted as the uiv/usv entry points convert them.
void pixel_map(Context& ctx, GLenum map, GLsizei mapsize, const float* values) {
  if (mapsize < 1 || mapsize > kMaxPixelMapTable) return ctx.record_error(GL_INVALID_VALUE);
  if (map >= GL_PIXEL_MAP_S_TO_S && map <= GL_PIXEL_MAP_I_TO_A && !std::has_single_bit(unsigned(mapsize)))
    return ctx.record_error(GL_INVALID_VALUE);
  api::flush_vertices(ctx);
  PixelMap* m = ctx.pixel_maps.find(map);
  if (!m) return ctx.record_error(GL_INVALID_ENUM);
  m->size = mapsize;
  for (int i = 0; i < mapsize; ++i) {
    const float v = values[i];
    if (map == GL_PIXEL_MAP_S_TO_S)
      m->values[size_t(i)] = std::round(v);
    else if (map == GL_PIXEL_MAP_I_TO_I)
      m->values[size_t(i)] = v;
    else
      m->values[size_t(i)] = v > 0.0f ? (v > 1.0f ? 1.0f : v) : 0.0f;  // CLAMP: NaN is 0
  }
}

// The glPixelMap entry points: values converted to float (the index maps
// as numbers, the colour maps as normalized integers, UINT_TO_FLOAT and
// USHORT_TO_FLOAT), recorded in a list as those floats (save_PixelMapuiv).
template <class T>
void pixel_map_command(GLenum map, GLsizei mapsize, const T* values) {
  Context* ctx = api::context();
  if (!ctx) return;
  std::vector<float> floats(size_t(std::clamp(mapsize, 0, kMaxPixelMapTable)));
  const bool index_map = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
  for (size_t i = 0; i < floats.size() && values; ++i) {
    if constexpr (std::is_same_v<T, GLuint>)
      floats[i] = index_map ? float(values[i]) : float(double(values[i]) * (1.0 / 4294967295.0));
    else if constexpr (std::is_same_v<T, GLushort>)
      floats[i] = index_map ? float(values[i]) : float(values[i]) * (1.0f / 65535.0f);
    else
      floats[i] = values[i];
  }
  if (lists::record(*ctx, [=] {
        if (Context* c = api::context_outside_begin_end()) pixel_map(*c, map, mapsize, floats.data());
      }))
    return;
  if ((ctx = api::context_outside_begin_end())) pixel_map(*ctx, map, mapsize, floats.data());
}

// glGetPixelMap: each entry converted as _mesa_GetnPixelMap*vARB does, with
// its quirks: uiv copies the S_TO_S map's float bits, and converts I_TO_I
// as a colour (FLOAT_TO_UINT); usv clamps both index maps to [0, 65535].
template <class T>
void get_pixel_map(GLenum map, T* values) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const PixelMap* m = ctx->pixel_maps.find(map);
  if (!m) return ctx->record_error(GL_INVALID_ENUM);
  if (!values) return;
  for (int i = 0; i < m->size; ++i) {
    const float v = m->values[size_t(i)];
    if constexpr (std::is_same_v<T, GLfloat>) {
      values[i] = v;
    } else if constexpr (std::is_same_v<T, GLuint>) {
      values[i] = map == GL_PIXEL_MAP_S_TO_S ? std::bit_cast<GLuint>(v)
                                             : numerics::truncate_to_uint(double(v) * 4294967295.0);
    } else if (map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S) {
      values[i] = GLushort(numerics::truncate_to_int(v > 0.0f ? (v > 65535.0f ? 65535.0f : v) : 0.0f));
    } else {
      values[i] = GLushort(numerics::round_even_to_int(v * 65535.0f));  // CLAMPED_FLOAT_TO_USHORT
    }
  }
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  pixel_map_command(map, mapsize, values);
}
FGL_EXPORT void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  pixel_map_command(map, mapsize, values);
}
FGL_EXPORT void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  pixel_map_command(map, mapsize, values);
}
FGL_EXPORT void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) { get_pixel_map(map, values); }
FGL_EXPORT void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) { get_pixel_map(map, values); }
FGL_EXPORT void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort* values) { get_pixel_map(map, values); }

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
