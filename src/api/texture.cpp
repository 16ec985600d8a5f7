// Texture objects, images, parameters and the texture environment (GL 1.5
// spec 3.8), with Mesa's checks and errors (main/teximage.c, texobj.c,
// texparam.c, texenv.c).
#include <algorithm>
#include <array>
#include <cmath>
#include <new>

#include "api/api.h"
#include "numerics/numerics.h"
#include "raster/bitmap.h"
#include "raster/pixels.h"
#include "raster/texture_store.h"
#include "state/shared.h"

using namespace fgl;

namespace {

constexpr GLenum kMirroredRepeat = 0x8370, kClampToBorder = 0x812D, kClampToEdge = 0x812F;
constexpr GLenum kTextureMinLod = 0x813A, kTextureMaxLod = 0x813B;
constexpr GLenum kTextureBaseLevel = 0x813C, kTextureMaxLevel = 0x813D;
constexpr GLenum kGenerateMipmap = 0x8191, kTextureLodBias = 0x8501;
constexpr GLenum kTextureFilterControl = 0x8500, kRgbScale = 0x8573;

bool is_proxy(GLenum target) { return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D; }

// 1 for the 1D targets, 2 for the 2D ones, 0 for any other.
int dimensions_of(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: case GL_PROXY_TEXTURE_1D: return 1;
    case GL_TEXTURE_2D: case GL_PROXY_TEXTURE_2D: return 2;
    default: return 0;
  }
}

// The object bound to a (non-proxy) target of the unit: the share group's
// default texture until one is bound.
std::shared_ptr<TextureObject> bound_texture(Context& ctx, GLenum target) {
  TextureUnitState& u = ctx.texture.active();
  std::shared_ptr<TextureObject>& b = target == GL_TEXTURE_1D ? u.binding_1d : u.binding_2d;
  if (!b) b = ctx.shared->default_texture(target);
  return b;
}

// The object a target names for glTexImage and the queries: the bound one
// or the context's proxy.
TextureObject* target_object(Context& ctx, GLenum target) {
  if (target == GL_PROXY_TEXTURE_1D) return &ctx.proxy_texture[0];
  if (target == GL_PROXY_TEXTURE_2D) return &ctx.proxy_texture[1];
  return bound_texture(ctx, target).get();
}

void changed(Context& ctx, TextureObject& t) {
  ++t.serial;
  ctx.dirty = true;
}

// _mesa_legal_texture_dimensions for 1D and 2D: up to the maximum for the
// level, border included; non-power-of-two sizes are legal.
bool legal_dimensions(int level, int width, int height, int border, int dims) {
  const int max = (1 << (kMaxTextureLevels - 1)) >> level;
  if (width < 2 * border || width > 2 * border + max) return false;
  if (dims == 2 && (height < 2 * border || height > 2 * border + max)) return false;
  return true;
}

// texture_formats_agree: colour internal formats take colour data only.
bool formats_agree(GLenum format) {
  return format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && format != 0x84F9;
}

// texture_error_check (after the target check): the error, or GL_NO_ERROR.
GLenum teximage_error(int level, GLint internal_format, GLenum format, GLenum type, int width,
                      int height, int border) {
  if (level < 0 || level >= kMaxTextureLevels) return GL_INVALID_VALUE;
  if (border < 0 || border > 1) return GL_INVALID_VALUE;
  if (width < 0 || height < 0) return GL_INVALID_VALUE;
  const GLenum err = raster::check_format_and_type(format, type);
  if (err != GL_NO_ERROR) return err;
  if (!find_texture_format(internal_format)) return GL_INVALID_VALUE;
  if (!formats_agree(format)) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

// A fresh image of the level (strip_texture_border: Mesa's state tracker
// drops the border texels, the image keeps its inner size). A 1D image's
// border is along x only: its height stays 1. A proxy (`texels` false)
// keeps the sizes as given, border included, as Mesa reports them.
bool allocate_image(TextureImage& img, const TextureFormat& f, GLint internal_format, int width,
                    int height, int border, int dims, bool texels = true) {
  img = TextureImage{};
  img.internal_format = internal_format;
  img.base_format = f.base_format;
  if (!texels) {
    img.width = width;
    img.height = height;
    img.border = border;
    return true;
  }
  img.width = width - 2 * border;
  img.height = dims == 2 ? height - 2 * border : height;
  try {
    img.texels.assign(size_t(img.width) * size_t(img.height), 0u);
  } catch (const std::bad_alloc&) {
    img = TextureImage{};
    return false;
  }
  return true;
}

// teximage/texsubimage: GL_GENERATE_MIPMAP remakes the levels below a
// changed base level (while it is below GL_TEXTURE_MAX_LEVEL).
void maybe_generate_mipmaps(Context& ctx, TextureObject& t, int level) {
  const TextureParams& p = t.params;
  if (!p.generate_mipmap || level != p.base_level || level >= p.max_level) return;
  if (!raster::generate_mipmaps(t)) ctx.record_error(GL_OUT_OF_MEMORY);
}

void tex_image(Context& ctx, GLenum target, int dims, GLint level, GLint internal_format,
               int width, int height, GLint border, raster::ClientImage image) {
  if (dimensions_of(target) != dims) return ctx.record_error(GL_INVALID_ENUM);
  const GLenum err = teximage_error(level, internal_format, image.format, image.type, width,
                                    height, border);
  if (err != GL_NO_ERROR) return ctx.record_error(err);
  api::flush_vertices(ctx);
  TextureObject& t = *target_object(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  const TextureFormat& f = *find_texture_format(internal_format);
  if (!legal_dimensions(level, width, height, border, dims)) {
    if (is_proxy(target)) return void(img = TextureImage{});
    return ctx.record_error(GL_INVALID_VALUE);
  }
  if (is_proxy(target)) return void(allocate_image(img, f, internal_format, width, height, border, dims, false));
  if (!allocate_image(img, f, internal_format, width, height, border, dims))
    return ctx.record_error(GL_OUT_OF_MEMORY);
  // The border texels are skipped as strip_texture_border skips them.
  image.unpack.skip_pixels += border;
  if (dims == 2) image.unpack.skip_rows += border;
  if (image.unpack.row_length == 0) image.unpack.row_length = width;
  image.width = img.width;
  image.height = img.height;
  raster::store_texture_image(ctx, f, image, 0, 0, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

void tex_sub_image(Context& ctx, GLenum target, int dims, GLint level, int x, int y, int width,
                   int height, raster::ClientImage image) {
  if (dimensions_of(target) != dims || is_proxy(target)) return ctx.record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx.record_error(GL_INVALID_VALUE);
  if (width < 0 || height < 0) return ctx.record_error(GL_INVALID_VALUE);
  const GLenum err = raster::check_format_and_type(image.format, image.type);
  if (err != GL_NO_ERROR) return ctx.record_error(err);
  TextureObject& t = *target_object(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  if (!img.defined()) return ctx.record_error(GL_INVALID_OPERATION);
  if (!formats_agree(image.format)) return ctx.record_error(GL_INVALID_OPERATION);
  if (x < 0 || int64_t(x) + width > img.width || y < 0 || int64_t(y) + height > img.height)
    return ctx.record_error(GL_INVALID_VALUE);
  if (width == 0 || height == 0) return;
  api::flush_vertices(ctx);
  image.width = width;
  image.height = height;
  raster::store_texture_image(ctx, *find_texture_format(img.internal_format), image, x, y, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

void copy_tex_image(Context& ctx, GLenum target, int dims, GLint level, GLenum internal_format,
                    int x, int y, int width, int height, GLint border) {
  // copytexture_error_check's order. The internal format may not be a
  // component count (GL 1.x 3.8.2), and an unknown one is GL_INVALID_ENUM
  // here, where glTexImage says GL_INVALID_VALUE.
  if (dimensions_of(target) != dims || is_proxy(target)) return ctx.record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx.record_error(GL_INVALID_VALUE);
  if (border < 0 || border > 1) return ctx.record_error(GL_INVALID_VALUE);
  const TextureFormat* f = find_texture_format(GLint(internal_format));
  if (!f || internal_format <= 4) return ctx.record_error(GL_INVALID_ENUM);
  if (ctx.pixel_mode.read_buffer == GL_NONE || !ctx.draw_buffer)
    return ctx.record_error(GL_INVALID_OPERATION);
  if (!legal_dimensions(level, width, height, border, dims)) return ctx.record_error(GL_INVALID_VALUE);
  api::flush_vertices(ctx);
  raster::flush_bitmap_cache(ctx);
  TextureObject& t = *bound_texture(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  if (!allocate_image(img, *f, GLint(internal_format), width, height, border, dims))
    return ctx.record_error(GL_OUT_OF_MEMORY);
  raster::copy_texture_image(ctx, *f, x + border, dims == 2 ? y + border : y, img.width,
                             img.height, 0, 0, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

void copy_tex_sub_image(Context& ctx, GLenum target, int dims, GLint level, int xoffset,
                        int yoffset, int x, int y, int width, int height) {
  if (dimensions_of(target) != dims || is_proxy(target)) return ctx.record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx.record_error(GL_INVALID_VALUE);
  if (width < 0 || height < 0) return ctx.record_error(GL_INVALID_VALUE);
  if (ctx.pixel_mode.read_buffer == GL_NONE || !ctx.draw_buffer)
    return ctx.record_error(GL_INVALID_OPERATION);
  TextureObject& t = *bound_texture(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  if (!img.defined()) return ctx.record_error(GL_INVALID_OPERATION);
  if (xoffset < 0 || int64_t(xoffset) + width > img.width || yoffset < 0 ||
      int64_t(yoffset) + height > img.height)
    return ctx.record_error(GL_INVALID_VALUE);
  if (width == 0 || height == 0) return;
  api::flush_vertices(ctx);
  raster::flush_bitmap_cache(ctx);
  raster::copy_texture_image(ctx, *find_texture_format(img.internal_format), x, y, width, height,
                             xoffset, yoffset, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

raster::ClientImage client_image(const Context& ctx, int width, int height, GLenum format,
                                 GLenum type, const void* pixels) {
  raster::ClientImage image;
  image.width = width;
  image.height = height;
  image.format = format;
  image.type = type;
  image.unpack = ctx.unpack;
  image.pixels = static_cast<const uint8_t*>(pixels);
  return image;
}

// What a list keeps of a glTexImage's pixels: a packed copy (save_TexImage2D).
raster::ClientImage list_copy(const raster::ClientImage& image) {
  return raster::copy_client_image(image);
}

// ---- parameters ----

bool valid_wrap(GLenum w) {
  return w == GL_CLAMP || w == GL_REPEAT || w == kClampToEdge || w == kClampToBorder ||
         w == kMirroredRepeat;
}

bool valid_min_filter(GLenum f) {
  switch (f) {
    case GL_NEAREST: case GL_LINEAR: case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST: case GL_NEAREST_MIPMAP_LINEAR: case GL_LINEAR_MIPMAP_LINEAR:
      return true;
    default: return false;
  }
}

template <class T>
void set_param(Context& ctx, TextureObject& t, T& field, const T& value) {
  if (field == value) return;
  api::flush_vertices(ctx);
  field = value;
  changed(ctx, t);
}

// set_tex_parameteri / set_tex_parameterf: params[0..3] as floats, `ints`
// when they came through the integer entry points (the border colour then
// normalizes them).
void tex_parameter(Context& ctx, GLenum target, GLenum pname, const float* p) {
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return ctx.record_error(GL_INVALID_ENUM);
  TextureObject& t = *bound_texture(ctx, target);
  TextureParams& tp = t.params;
  const GLenum e = GLenum(numerics::truncate_to_int(p[0]));
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!valid_min_filter(e)) return ctx.record_error(GL_INVALID_ENUM);
      return set_param(ctx, t, tp.min_filter, e);
    case GL_TEXTURE_MAG_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR) return ctx.record_error(GL_INVALID_ENUM);
      return set_param(ctx, t, tp.mag_filter, e);
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case 0x8072: {  // GL_TEXTURE_WRAP_R
      if (!valid_wrap(e)) return ctx.record_error(GL_INVALID_ENUM);
      GLenum& w = pname == GL_TEXTURE_WRAP_S ? tp.wrap_s : pname == GL_TEXTURE_WRAP_T ? tp.wrap_t : tp.wrap_r;
      return set_param(ctx, t, w, e);
    }
    case GL_TEXTURE_BORDER_COLOR:  // reported clamped, as Mesa's queries do
      return set_param(ctx, t, tp.border_color,
                       std::array<float, 4>{numerics::clamp01(p[0]), numerics::clamp01(p[1]),
                                            numerics::clamp01(p[2]), numerics::clamp01(p[3])});
    case GL_TEXTURE_PRIORITY: return set_param(ctx, t, tp.priority, numerics::clamp01(p[0]));
    case kTextureMinLod: return set_param(ctx, t, tp.min_lod, p[0]);
    case kTextureMaxLod: return set_param(ctx, t, tp.max_lod, p[0]);
    case kTextureBaseLevel: {
      const int v = numerics::truncate_to_int(p[0]);
      if (v < 0) return ctx.record_error(GL_INVALID_VALUE);
      return set_param(ctx, t, tp.base_level, v);
    }
    case kTextureMaxLevel: {
      const int v = numerics::truncate_to_int(p[0]);
      if (v < 0) return ctx.record_error(GL_INVALID_VALUE);
      return set_param(ctx, t, tp.max_level, v);
    }
    case kGenerateMipmap: return set_param(ctx, t, tp.generate_mipmap, p[0] != 0.0f);
    default: return ctx.record_error(GL_INVALID_ENUM);
  }
}

void tex_parameter_entry(GLenum target, GLenum pname, const float* p) {
  if (Context* ctx = api::context()) {
    const std::array<float, 4> v = {p[0], pname == GL_TEXTURE_BORDER_COLOR ? p[1] : 0.0f,
                                    pname == GL_TEXTURE_BORDER_COLOR ? p[2] : 0.0f,
                                    pname == GL_TEXTURE_BORDER_COLOR ? p[3] : 0.0f};
    FGL_COMPILE(ctx, tex_parameter_entry(target, pname, v.data()));
  }
  Context* ctx = api::context_outside_begin_end();
  if (ctx) tex_parameter(*ctx, target, pname, p);
}

// The integer forms of glTexParameter and glTexEnv: a colour's four values
// as normalized integers (INT_TO_FLOAT), any other parameter's one value as
// a number.
std::array<float, 4> int_params(const GLint* params, bool color) {
  std::array<float, 4> p{};
  if (color)
    for (size_t c = 0; c < 4; ++c) p[c] = numerics::int_to_float(params[c]);
  else
    p[0] = float(params[0]);
  return p;
}

void tex_parameter_ints(GLenum target, GLenum pname, const GLint* params) {
  tex_parameter_entry(target, pname, int_params(params, pname == GL_TEXTURE_BORDER_COLOR).data());
}

// _mesa_GetTexParameterfv; false for an unknown pname.
bool get_tex_parameter(const TextureObject& t, GLenum pname, float* out, int& count) {
  const TextureParams& p = t.params;
  count = 1;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out[0] = float(p.min_filter); return true;
    case GL_TEXTURE_MAG_FILTER: out[0] = float(p.mag_filter); return true;
    case GL_TEXTURE_WRAP_S: out[0] = float(p.wrap_s); return true;
    case GL_TEXTURE_WRAP_T: out[0] = float(p.wrap_t); return true;
    case 0x8072: out[0] = float(p.wrap_r); return true;
    case GL_TEXTURE_BORDER_COLOR:
      count = 4;
      for (int c = 0; c < 4; ++c) out[c] = p.border_color[size_t(c)];
      return true;
    case GL_TEXTURE_PRIORITY: out[0] = p.priority; return true;
    case GL_TEXTURE_RESIDENT: out[0] = 1.0f; return true;
    case kTextureMinLod: out[0] = p.min_lod; return true;
    case kTextureMaxLod: out[0] = p.max_lod; return true;
    case kTextureBaseLevel: out[0] = float(p.base_level); return true;
    case kTextureMaxLevel: out[0] = float(p.max_level); return true;
    case kGenerateMipmap: out[0] = p.generate_mipmap ? 1.0f : 0.0f; return true;
    default: return false;
  }
}

template <class T>
void get_tex_parameter_entry(GLenum target, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return ctx->record_error(GL_INVALID_ENUM);
  float v[4];
  int n = 0;
  if (!get_tex_parameter(*bound_texture(*ctx, target), pname, v, n))
    return ctx->record_error(GL_INVALID_ENUM);
  for (int i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, GLint>)
      params[i] = pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_PRIORITY
                      ? numerics::float_to_int_color(v[i])
                      : GLint(v[i]);
    else
      params[i] = v[i];
  }
}

// _mesa_GetTexLevelParameteriv for 1D and 2D images.
bool get_level_parameter(const TextureImage& img, GLenum pname, GLint& out) {
  const TextureFormat* f = img.defined() || img.base_format ? find_texture_format(img.internal_format) : nullptr;
  if (!f) {
    switch (pname) {
      case GL_TEXTURE_WIDTH: case GL_TEXTURE_HEIGHT: case GL_TEXTURE_BORDER:
      case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE:
      case GL_TEXTURE_ALPHA_SIZE: case GL_TEXTURE_LUMINANCE_SIZE: case GL_TEXTURE_INTENSITY_SIZE:
      case 0x8071: case 0x86A1:  // GL_TEXTURE_DEPTH, GL_TEXTURE_COMPRESSED
      case 0x884A: case 0x88F1:  // GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_STENCIL_SIZE
        out = 0;
        return true;
      case GL_TEXTURE_INTERNAL_FORMAT: out = GL_RGBA; return true;
      default: return false;
    }
  }
  switch (pname) {
    case GL_TEXTURE_WIDTH: out = img.width; return true;
    case GL_TEXTURE_HEIGHT: out = img.height; return true;
    case 0x8071: out = 1; return true;  // GL_TEXTURE_DEPTH
    case GL_TEXTURE_BORDER: out = img.border; return true;
    case GL_TEXTURE_INTERNAL_FORMAT: out = img.internal_format; return true;
    case GL_TEXTURE_RED_SIZE: out = f->red; return true;
    case GL_TEXTURE_GREEN_SIZE: out = f->green; return true;
    case GL_TEXTURE_BLUE_SIZE: out = f->blue; return true;
    case GL_TEXTURE_ALPHA_SIZE: out = f->alpha; return true;
    case GL_TEXTURE_LUMINANCE_SIZE: out = f->luminance; return true;
    case GL_TEXTURE_INTENSITY_SIZE: out = f->intensity; return true;
    case 0x86A1: out = 0; return true;  // GL_TEXTURE_COMPRESSED
    case 0x884A: case 0x88F1: out = 0; return true;  // no depth or stencil bits
    default: return false;
  }
}

template <class T>
void get_tex_level_parameter_entry(GLenum target, GLint level, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!dimensions_of(target)) return ctx->record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx->record_error(GL_INVALID_VALUE);
  GLint v = 0;
  if (!get_level_parameter(target_object(*ctx, target)->images[size_t(level)], pname, v))
    return ctx->record_error(GL_INVALID_ENUM);
  *params = T(v);
}

// ---- environment ----

constexpr GLenum kCombine = 0x8570, kCombineRgb = 0x8571, kCombineAlpha = 0x8572;
constexpr GLenum kAddSigned = 0x8574, kInterpolate = 0x8575, kConstant = 0x8576;
constexpr GLenum kPrimaryColor = 0x8577, kPrevious = 0x8578, kSubtract = 0x84E7;
constexpr GLenum kDot3Rgb = 0x86AE, kDot3Rgba = 0x86AF;
constexpr GLenum kSource0Rgb = 0x8580, kSource0Alpha = 0x8588;
constexpr GLenum kOperand0Rgb = 0x8590, kOperand0Alpha = 0x8598;

bool valid_env_mode(GLenum m) {
  return m == GL_MODULATE || m == GL_BLEND || m == GL_DECAL || m == GL_REPLACE || m == GL_ADD ||
         m == kCombine;
}

// set_combiner_mode: DOT3 only for RGB.
bool valid_combine_mode(GLenum m, bool alpha) {
  switch (m) {
    case GL_REPLACE: case GL_MODULATE: case GL_ADD: case kAddSigned: case kInterpolate:
    case kSubtract: return true;
    case kDot3Rgb: case kDot3Rgba: return !alpha;
    default: return false;
  }
}

// set_combiner_source: ARB_texture_env_crossbar (always on in Mesa) names
// any unit below MaxTextureUnits.
bool valid_combine_source(GLenum s) {
  return s == 0x1702 /* GL_TEXTURE */ || s == kConstant || s == kPrimaryColor || s == kPrevious ||
         s - GL_TEXTURE0 < GLenum(kMaxTextureUnits);
}

// set_combiner_operand: the alpha arguments take alpha operands only.
bool valid_combine_operand(GLenum o, bool alpha) {
  if (o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA) return true;
  return !alpha && (o == GL_SRC_COLOR || o == GL_ONE_MINUS_SRC_COLOR);
}

// The GL_COMBINE parameters of glTexEnv; false for a pname that is none.
bool combine_param(Context& ctx, GLenum pname, const float* p) {
  TextureUnitState& u = ctx.texture.active();
  const GLenum e = GLenum(numerics::truncate_to_int(p[0]));
  if (pname == kCombineRgb || pname == kCombineAlpha) {
    const bool alpha = pname == kCombineAlpha;
    if (!valid_combine_mode(e, alpha)) return ctx.record_error(GL_INVALID_ENUM), true;
    api::set_state(ctx, alpha ? u.combine_alpha : u.combine_rgb, e);
    return true;
  }
  for (size_t i = 0; i < 3; ++i) {
    if (pname == kSource0Rgb + i || pname == kSource0Alpha + i) {
      if (!valid_combine_source(e)) return ctx.record_error(GL_INVALID_ENUM), true;
      api::set_state(ctx, pname == kSource0Rgb + i ? u.source_rgb[i] : u.source_alpha[i], e);
      return true;
    }
    if (pname == kOperand0Rgb + i || pname == kOperand0Alpha + i) {
      const bool alpha = pname == kOperand0Alpha + i;
      if (!valid_combine_operand(e, alpha)) return ctx.record_error(GL_INVALID_ENUM), true;
      api::set_state(ctx, alpha ? u.operand_alpha[i] : u.operand_rgb[i], e);
      return true;
    }
  }
  return false;
}

// The GL_COMBINE state a glGetTexEnv pname names, or nullptr.
const GLenum* combine_state(const TextureUnitState& u, GLenum pname) {
  if (pname == kCombineRgb) return &u.combine_rgb;
  if (pname == kCombineAlpha) return &u.combine_alpha;
  for (size_t i = 0; i < 3; ++i) {
    if (pname == kSource0Rgb + i) return &u.source_rgb[i];
    if (pname == kSource0Alpha + i) return &u.source_alpha[i];
    if (pname == kOperand0Rgb + i) return &u.operand_rgb[i];
    if (pname == kOperand0Alpha + i) return &u.operand_alpha[i];
  }
  return nullptr;
}

void tex_env(Context& ctx, GLenum target, GLenum pname, const float* p) {
  TextureUnitState& u = ctx.texture.active();
  if (target == kTextureFilterControl) {
    if (pname != kTextureLodBias) return ctx.record_error(GL_INVALID_ENUM);
    return api::set_state(ctx, u.lod_bias, p[0]);
  }
  if (target != GL_TEXTURE_ENV) return ctx.record_error(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      const GLenum m = GLenum(numerics::truncate_to_int(p[0]));
      if (!valid_env_mode(m)) return ctx.record_error(GL_INVALID_ENUM);
      return api::set_state(ctx, u.env_mode, m);
    }
    case GL_TEXTURE_ENV_COLOR: {
      std::array<float, 4> c;
      for (size_t i = 0; i < 4; ++i) c[i] = numerics::clamp01(p[i]);
      return api::set_state(ctx, u.env_color, c);
    }
    case kRgbScale:
    case GL_ALPHA_SCALE: {
      // set_combiner_scale: 1, 2 or 4 (GL_COMBINE only: the legacy modes
      // never scale, calculate_derived_texenv).
      if (p[0] != 1.0f && p[0] != 2.0f && p[0] != 4.0f) return ctx.record_error(GL_INVALID_VALUE);
      return api::set_state(ctx, pname == kRgbScale ? u.rgb_scale : u.alpha_scale, p[0]);
    }
    default:
      if (!combine_param(ctx, pname, p)) ctx.record_error(GL_INVALID_ENUM);
      return;
  }
}

void tex_env_entry(GLenum target, GLenum pname, const float* p) {
  if (Context* ctx = api::context()) {
    const bool color = pname == GL_TEXTURE_ENV_COLOR;
    const std::array<float, 4> v = {p[0], color ? p[1] : 0.0f, color ? p[2] : 0.0f,
                                    color ? p[3] : 0.0f};
    FGL_COMPILE(ctx, tex_env_entry(target, pname, v.data()));
  }
  Context* ctx = api::context_outside_begin_end();
  if (ctx) tex_env(*ctx, target, pname, p);
}

template <class T>
void get_tex_env_entry(GLenum target, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const TextureUnitState& u = ctx->texture.active();
  if (target == kTextureFilterControl && pname == kTextureLodBias) {
    *params = T(u.lod_bias);
    return;
  }
  if (target != GL_TEXTURE_ENV) return ctx->record_error(GL_INVALID_ENUM);
  if (pname == GL_TEXTURE_ENV_MODE) {
    *params = T(u.env_mode);
  } else if (pname == kRgbScale || pname == GL_ALPHA_SCALE) {
    *params = T(pname == kRgbScale ? u.rgb_scale : u.alpha_scale);
  } else if (pname == GL_TEXTURE_ENV_COLOR) {
    for (size_t c = 0; c < 4; ++c) {
      if constexpr (std::is_same_v<T, GLint>)
        params[c] = numerics::float_to_int_color(u.env_color[c]);
      else
        params[c] = u.env_color[c];
    }
  } else if (const GLenum* v = combine_state(u, pname)) {
    *params = T(*v);
  } else {
    ctx->record_error(GL_INVALID_ENUM);
  }
}

// ---- objects ----

void bind_texture(Context& ctx, GLenum target, GLuint name) {
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return ctx.record_error(GL_INVALID_ENUM);
  std::shared_ptr<TextureObject> t =
      name == 0 ? ctx.shared->default_texture(target) : ctx.shared->bind_texture(name, target);
  if (!t) return ctx.record_error(GL_INVALID_OPERATION);  // made for another target
  std::shared_ptr<TextureObject>& b =
      target == GL_TEXTURE_1D ? ctx.texture.active().binding_1d : ctx.texture.active().binding_2d;
  if (b == t) return;
  api::flush_vertices(ctx);
  b = std::move(t);
  ctx.dirty = true;
}

}  // namespace

// unbind_texobj_from_texunits: every unit bound to it goes back to the
// default texture.
static void unbind_deleted(Context& ctx, const TextureObject* t) {
  for (TextureUnitState& u : ctx.texture.unit) {
    if (u.binding_1d.get() == t) u.binding_1d = ctx.shared->default_texture(GL_TEXTURE_1D);
    if (u.binding_2d.get() == t) u.binding_2d = ctx.shared->default_texture(GL_TEXTURE_2D);
  }
}

FGL_EXPORT void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!textures) return;
  ctx->shared->gen_textures(n, textures);
}

FGL_EXPORT void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!textures) return;
  api::flush_vertices(*ctx);
  for (GLsizei i = 0; i < n; ++i) {
    if (textures[i] == 0) continue;
    const std::shared_ptr<TextureObject> t = ctx->shared->delete_texture(textures[i]);
    if (!t) continue;
    unbind_deleted(*ctx, t.get());
    ctx->dirty = true;
  }
}

FGL_EXPORT void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glBindTexture(target, texture));
  Context* ctx = api::context_outside_begin_end();
  if (ctx) bind_texture(*ctx, target, texture);
}

FGL_EXPORT GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || texture == 0) return GL_FALSE;
  return ctx->shared->is_texture(texture) ? GL_TRUE : GL_FALSE;
}

// _mesa_AreTexturesResident: every texture is resident; an unknown name is
// GL_INVALID_VALUE.
FGL_EXPORT GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures,
                                                     GLboolean* residences) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  if (n < 0) {
    ctx->record_error(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (!textures || !residences) return GL_FALSE;
  for (GLsizei i = 0; i < n; ++i)
    if (textures[i] == 0 || !ctx->shared->is_texture(textures[i])) {
      ctx->record_error(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  return GL_TRUE;
}

FGL_EXPORT void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures,
                                                const GLclampf* priorities) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!textures || !priorities) return;
  for (GLsizei i = 0; i < n; ++i) {
    if (textures[i] == 0) continue;
    if (const std::shared_ptr<TextureObject> t = ctx->shared->texture(textures[i]))
      t->params.priority = numerics::clamp01(priorities[i]);
  }
}

FGL_EXPORT void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalFormat,
                                        GLsizei width, GLint border, GLenum format, GLenum type,
                                        const GLvoid* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  const raster::ClientImage image = client_image(*ctx, width, 1, format, type, pixels);
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx)) {
    const raster::ClientImage copy = list_copy(image);
    FGL_COMPILE(ctx, if (Context* c = api::context_outside_begin_end())
                         tex_image(*c, target, 1, level, internalFormat, width, 1, border, copy));
  }
  if ((ctx = api::context_outside_begin_end())) tex_image(*ctx, target, 1, level, internalFormat, width, 1, border, image);
}

FGL_EXPORT void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat,
                                        GLsizei width, GLsizei height, GLint border, GLenum format,
                                        GLenum type, const GLvoid* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  const raster::ClientImage image = client_image(*ctx, width, height, format, type, pixels);
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx)) {
    const raster::ClientImage copy = list_copy(image);
    FGL_COMPILE(ctx, if (Context* c = api::context_outside_begin_end())
                         tex_image(*c, target, 2, level, internalFormat, width, height, border, copy));
  }
  if ((ctx = api::context_outside_begin_end()))
    tex_image(*ctx, target, 2, level, internalFormat, width, height, border, image);
}

FGL_EXPORT void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                           GLenum format, GLenum type, const GLvoid* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  const raster::ClientImage image = client_image(*ctx, width, 1, format, type, pixels);
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx)) {
    const raster::ClientImage copy = list_copy(image);
    FGL_COMPILE(ctx, if (Context* c = api::context_outside_begin_end())
                         tex_sub_image(*c, target, 1, level, xoffset, 0, width, 1, copy));
  }
  if ((ctx = api::context_outside_begin_end()))
    tex_sub_image(*ctx, target, 1, level, xoffset, 0, width, 1, image);
}

FGL_EXPORT void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset,
                                           GLint yoffset, GLsizei width, GLsizei height,
                                           GLenum format, GLenum type, const GLvoid* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  const raster::ClientImage image = client_image(*ctx, width, height, format, type, pixels);
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx)) {
    const raster::ClientImage copy = list_copy(image);
    FGL_COMPILE(ctx, if (Context* c = api::context_outside_begin_end()) tex_sub_image(
                         *c, target, 2, level, xoffset, yoffset, width, height, copy));
  }
  if ((ctx = api::context_outside_begin_end()))
    tex_sub_image(*ctx, target, 2, level, xoffset, yoffset, width, height, image);
}

FGL_EXPORT void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat,
                                            GLint x, GLint y, GLsizei width, GLint border) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glCopyTexImage1D(target, level, internalformat, x, y, width, border));
  if (Context* ctx = api::context_outside_begin_end())
    copy_tex_image(*ctx, target, 1, level, internalformat, x, y, width, 1, border);
}

FGL_EXPORT void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat,
                                            GLint x, GLint y, GLsizei width, GLsizei height,
                                            GLint border) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glCopyTexImage2D(target, level, internalformat, x, y, width, height, border));
  if (Context* ctx = api::context_outside_begin_end())
    copy_tex_image(*ctx, target, 2, level, internalformat, x, y, width, height, border);
}

FGL_EXPORT void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x,
                                               GLint y, GLsizei width) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glCopyTexSubImage1D(target, level, xoffset, x, y, width));
  if (Context* ctx = api::context_outside_begin_end())
    copy_tex_sub_image(*ctx, target, 1, level, xoffset, 0, x, y, width, 1);
}

FGL_EXPORT void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset,
                                               GLint yoffset, GLint x, GLint y, GLsizei width,
                                               GLsizei height) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height));
  if (Context* ctx = api::context_outside_begin_end())
    copy_tex_sub_image(*ctx, target, 2, level, xoffset, yoffset, x, y, width, height);
}

FGL_EXPORT void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                                         GLvoid* pixels) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return ctx->record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx->record_error(GL_INVALID_VALUE);
  const GLenum err = raster::check_format_and_type(format, type);
  if (err != GL_NO_ERROR) return ctx->record_error(err);
  if (!formats_agree(format) || format == GL_COLOR_INDEX) return ctx->record_error(GL_INVALID_OPERATION);
  const TextureImage& img = bound_texture(*ctx, target)->images[size_t(level)];
  if (!img.defined()) return;
  raster::get_texture_image(*ctx, img, format, type, pixels);
}

// _mesa_TexParameterf: a vector parameter takes (param, 0, 0, 0).
FGL_EXPORT void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.0f, 0.0f, 0.0f};
  tex_parameter_entry(target, pname, p);
}

FGL_EXPORT void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  glTexParameterf(target, pname, float(param));
}

FGL_EXPORT void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (params) tex_parameter_entry(target, pname, params);
}

FGL_EXPORT void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (params) tex_parameter_ints(target, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  get_tex_parameter_entry(target, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  get_tex_parameter_entry(target, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                                    GLfloat* params) {
  get_tex_level_parameter_entry(target, level, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname,
                                                    GLint* params) {
  get_tex_level_parameter_entry(target, level, pname, params);
}

// _mesa_TexEnvf: (param, 0, 0, 0) for every pname.
FGL_EXPORT void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.0f, 0.0f, 0.0f};
  tex_env_entry(target, pname, p);
}

FGL_EXPORT void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  glTexEnvf(target, pname, float(param));
}

FGL_EXPORT void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (params) tex_env_entry(target, pname, params);
}

FGL_EXPORT void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (params) tex_env_entry(target, pname, int_params(params, pname == GL_TEXTURE_ENV_COLOR).data());
}

FGL_EXPORT void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  get_tex_env_entry(target, pname, params);
}

FGL_EXPORT void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  get_tex_env_entry(target, pname, params);
}

// ---- units (GL 1.3 multitexture) ----

// glActiveTexture: the unit later texture state commands address. Checked
// against the units FixedGL has (Mesa checks against
// MAX2(MaxCombinedTextureImageUnits, MaxTextureCoordUnits), which only its
// shader units exceed); GL_TEXTURE_BIT saves it.
FGL_EXPORT void GLAPIENTRY glActiveTexture(GLenum texture) {
  if (Context* ctx = api::context()) FGL_COMPILE(ctx, glActiveTexture(texture));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const GLenum unit = texture - GL_TEXTURE0;
  if (int(unit) == ctx->texture.active_unit) return;
  if (unit >= GLenum(kMaxTextureUnits)) return ctx->record_error(GL_INVALID_ENUM);
  api::flush_vertices(*ctx);  // as Mesa's FLUSH_VERTICES(ctx, _NEW_TEXTURE_STATE)
  ctx->texture.active_unit = int(unit);
}

// glClientActiveTexture: the unit of glTexCoordPointer and
// GL_TEXTURE_COORD_ARRAY; client state, so never compiled and never
// flushing (Mesa: "Don't flush vertices").
FGL_EXPORT void GLAPIENTRY glClientActiveTexture(GLenum texture) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const GLenum unit = texture - GL_TEXTURE0;
  if (unit >= GLenum(kMaxTextureUnits)) return ctx->record_error(GL_INVALID_ENUM);
  ctx->arrays.client_active_texture = int(unit);
}
