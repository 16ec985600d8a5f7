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
#include "raster/image_layout.h"
#include "raster/pixels.h"
#include "raster/texture_depth.h"
#include "raster/texture_store.h"
#include "state/shared.h"

using namespace fgl;

namespace {

constexpr GLenum kMirroredRepeat = 0x8370, kClampToBorder = 0x812D, kClampToEdge = 0x812F;
constexpr GLenum kTextureMinLod = 0x813A, kTextureMaxLod = 0x813B;
constexpr GLenum kTextureBaseLevel = 0x813C, kTextureMaxLevel = 0x813D;
constexpr GLenum kGenerateMipmap = 0x8191, kTextureLodBias = 0x8501;
constexpr GLenum kTextureFilterControl = 0x8500, kRgbScale = 0x8573;

// The texture targets of a unit: one row each, with the proxy target that
// tests its images, the unit's binding and the context's proxy object.
struct TextureTarget {
  GLenum target, proxy;
  int dims;
  std::shared_ptr<TextureObject> TextureUnitState::*binding;
};
constexpr TextureTarget kTargets[] = {
    {GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D, 1, &TextureUnitState::binding_1d},
    {GL_TEXTURE_2D, GL_PROXY_TEXTURE_2D, 2, &TextureUnitState::binding_2d},
    {GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D, 3, &TextureUnitState::binding_3d},
};

// The row of a target or of its proxy; nullptr for any other enum.
const TextureTarget* find_target(GLenum target) {
  for (const TextureTarget& t : kTargets)
    if (t.target == target || t.proxy == target) return &t;
  return nullptr;
}

bool is_proxy(GLenum target) {
  const TextureTarget* t = find_target(target);
  return t && t->proxy == target;
}

// A target glBindTexture, glTexParameter and glGetTexImage take (no proxy).
bool is_bindable(GLenum target) { return texture_dimensions(target) && !is_proxy(target); }

// The object bound to a (non-proxy) target of the unit: the share group's
// default texture until one is bound.
std::shared_ptr<TextureObject> bound_texture(Context& ctx, GLenum target) {
  std::shared_ptr<TextureObject>& b = ctx.texture.active().*(find_target(target)->binding);
  if (!b) b = ctx.shared->default_texture(target);
  return b;
}

// The object a target names for glTexImage and the queries: the bound one
// or the context's proxy.
TextureObject* target_object(Context& ctx, GLenum target) {
  if (is_proxy(target)) return &ctx.proxy_texture[size_t(find_target(target) - kTargets)];
  return bound_texture(ctx, target).get();
}

void changed(Context& ctx, TextureObject& t) {
  ++t.serial;
  ctx.dirty = true;
}

// An image's sizes as glTexImage gives them (height and depth are 1 below
// the target's dimensions), and a texel's place in it.
struct Extent {
  int width, height, depth;
};
using Offset = raster::TexelOffset;

// _mesa_legal_texture_dimensions: up to the maximum for the target and
// level, border included; non-power-of-two sizes are legal.
bool legal_dimensions(int dims, int level, const Extent& e, int border) {
  const int max = (dims == 3 ? kMax3DTextureSize : kMaxTextureSize) >> level;
  auto legal = [&](int size) { return size >= 2 * border && size <= 2 * border + max; };
  return legal(e.width) && (dims < 2 || legal(e.height)) && (dims < 3 || legal(e.depth));
}

// The bytes of one texel of the format llvmpipe stores: the components'
// bits rounded up to a power of two (R8G8B8X8 for RGB, L8, B5G5R5X1, ...).
uint64_t texel_bytes(const TextureFormat& f) {
  const int bits =
      f.red + f.green + f.blue + f.alpha + f.luminance + f.intensity + f.depth + f.stencil;
  uint64_t bytes = 1;
  while (bytes * 8 < uint64_t(bits)) bytes *= 2;
  return bytes;
}

// st_TestProxyTexImage on llvmpipe: the texture as llvmpipe_texture_layout
// would lay it out (4x4-aligned blocks, 64-byte rows and levels) with a
// whole mipmap chain below this level (the proxy object's filter is never
// a non-mipmap one), fits in LP_MAX_TEXTURE_SIZE. Sizes include the border.
bool size_fits(int dims, const TextureFormat& f, Extent e) {
  if (e.width == 0 || e.height == 0 || e.depth == 0) return true;
  auto align = [](uint64_t v, uint64_t a) { return (v + a - 1) / a * a; };
  const int largest = std::max({e.width, e.height, e.depth});
  int last = 0;
  while ((largest >> (last + 1)) > 0) ++last;
  uint64_t total = 0;
  for (int level = 0; level <= last; ++level) {
    const uint64_t row = align(align(uint64_t(e.width), 4) * texel_bytes(f), 64);
    const uint64_t image = row * (dims == 1 ? uint64_t(e.height) : align(uint64_t(e.height), 4));
    total += align(image * uint64_t(dims == 3 ? e.depth : 1), 64);
    e = {std::max(e.width / 2, 1), std::max(e.height / 2, 1), std::max(e.depth / 2, 1)};
  }
  return total <= kMaxTextureBytes;
}

// texture_formats_agree: colour internal formats take colour (or index)
// data only, depth ones depth (or depth-stencil) data only.
bool formats_agree(GLenum base_format, GLenum format) {
  const bool depth_data = format == GL_DEPTH_COMPONENT || format == kDepthStencilBase;
  if (is_depth_base(base_format)) return depth_data;
  return !depth_data && format != GL_STENCIL_INDEX;
}

// _mesa_legal_texture_base_format_for_target: depth textures are 1D or 2D
// (Mesa's other depth targets are no part of FixedGL).
bool legal_base_format_for_target(GLenum base_format, int dims) {
  return !is_depth_base(base_format) || dims <= 2;
}

// _mesa_source_buffer_exists for the image a copy reads: the read colour
// buffer, or the depth buffer for a depth texture.
bool source_buffer_exists(const Context& ctx, GLenum base_format) {
  if (!ctx.draw_buffer) return false;
  if (is_depth_base(base_format))
    return ctx.read_framebuffer && ctx.read_framebuffer->has_depth();
  return ctx.pixel_mode.read_buffer != GL_NONE;
}

// texture_error_check (after the target check): the error, or GL_NO_ERROR.
GLenum teximage_error(GLenum target, int level, GLint internal_format, GLenum format, GLenum type,
                      const Extent& e, int border) {
  if (level < 0 || level >= max_texture_levels(target)) return GL_INVALID_VALUE;
  if (border < 0 || border > 1) return GL_INVALID_VALUE;
  if (e.width < 0 || e.height < 0 || e.depth < 0) return GL_INVALID_VALUE;
  const GLenum err = raster::check_format_and_type(format, type);
  if (err != GL_NO_ERROR) return err;
  const TextureFormat* f = find_texture_format(internal_format);
  if (!f) return GL_INVALID_VALUE;
  if (!formats_agree(f->base_format, format)) return GL_INVALID_OPERATION;
  if (!legal_base_format_for_target(f->base_format, texture_dimensions(target)))
    return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

// strip_texture_border: Mesa's state tracker drops the border texels, x
// always, y and z where the size is at least 3; the image keeps the inner
// size and no border. `unpack` then skips the border as Mesa's does.
Extent strip_border(int dims, Extent e, int border, PixelStoreState* unpack = nullptr) {
  if (border == 0) return e;
  if (unpack) {
    if (unpack->row_length == 0) unpack->row_length = e.width;
    if (unpack->image_height == 0) unpack->image_height = e.height;
    ++unpack->skip_pixels;
  }
  e.width -= 2;
  if (dims >= 2 && e.height >= 3) {
    e.height -= 2;
    if (unpack) ++unpack->skip_rows;
  }
  if (dims == 3 && e.depth >= 3) {
    e.depth -= 2;
    if (unpack) ++unpack->skip_images;
  }
  return e;
}

// A proxy's image: the sizes as given, border included, as Mesa reports
// them, and no texels.
void set_proxy_image(TextureImage& img, const TextureFormat& f, GLint internal_format,
                     const Extent& e, int border) {
  img = TextureImage{};
  img.internal_format = internal_format;
  img.base_format = f.base_format;
  img.storage_format = f.internal_format;
  img.width = e.width;
  img.height = e.height;
  img.depth = e.depth;
  img.border = border;
}

// A fresh image of the level with the inner (border-stripped) size, its
// texels zero. False when memory ran out.
bool allocate_image(TextureImage& img, const TextureFormat& f, GLint internal_format,
                    const Extent& inner) {
  set_proxy_image(img, f, internal_format, inner, 0);
  try {
    img.texels.assign(size_t(inner.width) * size_t(inner.height) * size_t(inner.depth), 0u);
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

// st_choose_format: an unsized depth format whose data a pipe format
// matches exactly (a memcpy upload) is stored in that format, Z16 for
// unsigned shorts and Z32_UNORM for unsigned ints.
GLint storage_format(GLint internal_format, const raster::ClientImage& image) {
  if (internal_format != GL_DEPTH_COMPONENT || image.format != GL_DEPTH_COMPONENT ||
      image.unpack.swap_bytes)
    return internal_format;
  if (image.type == GL_UNSIGNED_SHORT) return GL_DEPTH_COMPONENT16;
  if (image.type == GL_UNSIGNED_INT) return GL_DEPTH_COMPONENT32;
  return internal_format;
}

void tex_image(Context& ctx, GLenum target, int dims, GLint level, GLint internal_format,
               const Extent& e, GLint border, raster::ClientImage image) {
  if (texture_dimensions(target) != dims) return ctx.record_error(GL_INVALID_ENUM);
  const GLenum err =
      teximage_error(target, level, internal_format, image.format, image.type, e, border);
  if (err != GL_NO_ERROR) return ctx.record_error(err);
  api::flush_vertices(ctx);
  TextureObject& t = *target_object(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  const TextureFormat& f = *find_texture_format(storage_format(internal_format, image));
  const bool legal = legal_dimensions(dims, level, e, border);
  const bool fits = size_fits(dims, f, e);
  if (is_proxy(target)) {
    if (!legal || !fits) return void(img = TextureImage{});
    return set_proxy_image(img, f, internal_format, e, border);
  }
  if (!legal) return ctx.record_error(GL_INVALID_VALUE);
  if (!fits || !allocate_image(img, f, internal_format, strip_border(dims, e, border)))
    return ctx.record_error(GL_OUT_OF_MEMORY);
  if (image.unpack.row_length == 0) image.unpack.row_length = e.width;
  strip_border(dims, e, border, &image.unpack);
  image.width = img.width;
  image.height = img.height;
  image.depth = img.depth;
  raster::store_texture_image(ctx, f, image, {0, 0, 0}, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

// error_check_subtexture_dimensions: the region lies inside the image.
bool region_inside(const TextureImage& img, int dims, const Offset& o, const Extent& e) {
  if (o.x < 0 || int64_t(o.x) + e.width > img.width) return false;
  if (dims >= 2 && (o.y < 0 || int64_t(o.y) + e.height > img.height)) return false;
  return dims < 3 || (o.z >= 0 && int64_t(o.z) + e.depth <= img.depth);
}

void tex_sub_image(Context& ctx, GLenum target, int dims, GLint level, const Offset& o,
                   const Extent& e, raster::ClientImage image) {
  if (texture_dimensions(target) != dims || is_proxy(target)) return ctx.record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= max_texture_levels(target)) return ctx.record_error(GL_INVALID_VALUE);
  if (e.width < 0 || e.height < 0 || e.depth < 0) return ctx.record_error(GL_INVALID_VALUE);
  const GLenum err = raster::check_format_and_type(image.format, image.type);
  if (err != GL_NO_ERROR) return ctx.record_error(err);
  TextureObject& t = *target_object(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  if (!img.defined()) return ctx.record_error(GL_INVALID_OPERATION);
  if (!formats_agree(img.base_format, image.format)) return ctx.record_error(GL_INVALID_OPERATION);
  if (!region_inside(img, dims, o, e)) return ctx.record_error(GL_INVALID_VALUE);
  if (e.width == 0 || e.height == 0 || e.depth == 0) return;
  api::flush_vertices(ctx);
  image.width = e.width;
  image.height = e.height;
  image.depth = e.depth;
  raster::store_texture_image(ctx, *image_format(img), image, o, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

void copy_tex_image(Context& ctx, GLenum target, int dims, GLint level, GLenum internal_format,
                    int x, int y, int width, int height, GLint border) {
  // copytexture_error_check's order. The internal format may not be a
  // component count (GL 1.x 3.8.2), and an unknown one is GL_INVALID_ENUM
  // here, where glTexImage says GL_INVALID_VALUE.
  if (texture_dimensions(target) != dims || is_proxy(target)) return ctx.record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= max_texture_levels(target)) return ctx.record_error(GL_INVALID_VALUE);
  if (border < 0 || border > 1) return ctx.record_error(GL_INVALID_VALUE);
  const TextureFormat* f = find_texture_format(GLint(internal_format));
  if (!f || internal_format <= 4) return ctx.record_error(GL_INVALID_ENUM);
  if (!source_buffer_exists(ctx, f->base_format)) return ctx.record_error(GL_INVALID_OPERATION);
  const Extent e{width, height, 1};
  if (!legal_dimensions(dims, level, e, border)) return ctx.record_error(GL_INVALID_VALUE);
  api::flush_vertices(ctx);
  raster::flush_bitmap_cache(ctx);
  TextureObject& t = *bound_texture(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  // copy_texture_image strips the border along x, and y in 2D, whatever
  // the size.
  const int border_y = dims == 2 ? border : 0;
  if (!allocate_image(img, *f, GLint(internal_format),
                      {width - 2 * border, height - 2 * border_y, 1}))
    return ctx.record_error(GL_OUT_OF_MEMORY);
  raster::copy_texture_image(ctx, *f, x + border, y + border_y, img.width, img.height, {0, 0, 0},
                             img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

void copy_tex_sub_image(Context& ctx, GLenum target, int dims, GLint level, const Offset& o, int x,
                        int y, int width, int height) {
  if (texture_dimensions(target) != dims || is_proxy(target)) return ctx.record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= max_texture_levels(target)) return ctx.record_error(GL_INVALID_VALUE);
  if (width < 0 || height < 0) return ctx.record_error(GL_INVALID_VALUE);
  TextureObject& t = *bound_texture(ctx, target);
  TextureImage& img = t.images[size_t(level)];
  if (!source_buffer_exists(ctx, img.defined() ? img.base_format : GL_RGBA))
    return ctx.record_error(GL_INVALID_OPERATION);
  if (!img.defined()) return ctx.record_error(GL_INVALID_OPERATION);
  if (!region_inside(img, dims, o, {width, height, 1})) return ctx.record_error(GL_INVALID_VALUE);
  if (width == 0 || height == 0) return;
  api::flush_vertices(ctx);
  raster::flush_bitmap_cache(ctx);
  raster::copy_texture_image(ctx, *image_format(img), x, y, width, height,
                             o, img);
  maybe_generate_mipmaps(ctx, t, level);
  changed(ctx, t);
}

// The pixel store state a texture image of `dims` dimensions is read or
// written with: the image height and skipped images are for 3D images only
// (_mesa_image_address ignores them below three dimensions).
PixelStoreState image_store(PixelStoreState store, int dims) {
  if (dims < 3) store.image_height = store.skip_images = 0;
  return store;
}

raster::ClientImage client_image(const Context& ctx, int dims, const Extent& e, GLenum format,
                                 GLenum type, const void* pixels) {
  raster::ClientImage image;
  image.width = e.width;
  image.height = e.height;
  image.depth = e.depth;
  image.format = format;
  image.type = type;
  image.unpack = image_store(ctx.unpack, dims);
  image.pixels = static_cast<const uint8_t*>(pixels);
  return image;
}

// What a list keeps of a glTexImage's pixels: a packed copy
// (save_TexImage*D). A 3D image's skipped images are skipped rows first,
// so that a single slice skips them too.
raster::ClientImage list_copy(raster::ClientImage image, int dims) {
  if (dims == 3) image.unpack = raster::slice_store(image.unpack, image.height, 0);
  return raster::copy_client_image(image);
}

// glTexImage*D and glTexSubImage*D: compiled with a copy of the pixels
// (save_TexImage*D), executed with the client's. The proxy of the call's
// own dimensions is never compiled: save_TexImage*D executes it at once.
void tex_image_entry(GLenum target, int dims, GLint level, GLint internal_format, const Extent& e,
                     GLint border, GLenum format, GLenum type, const void* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  const raster::ClientImage image = client_image(*ctx, dims, e, format, type, pixels);
  const bool own_proxy = is_proxy(target) && texture_dimensions(target) == dims;
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx) && !own_proxy) {
    const raster::ClientImage copy = list_copy(image, dims);
    FGL_COMPILE(ctx, if (Context* c = api::context_outside_begin_end())
                         tex_image(*c, target, dims, level, internal_format, e, border, copy));
  }
  if ((ctx = api::context_outside_begin_end()))
    tex_image(*ctx, target, dims, level, internal_format, e, border, image);
}

void tex_sub_image_entry(GLenum target, int dims, GLint level, const Offset& o, const Extent& e,
                         GLenum format, GLenum type, const void* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  const raster::ClientImage image = client_image(*ctx, dims, e, format, type, pixels);
  if (lists::compiling(*ctx) && !lists::inside_compiled_begin_end(*ctx)) {
    const raster::ClientImage copy = list_copy(image, dims);
    FGL_COMPILE(ctx, if (Context* c = api::context_outside_begin_end())
                         tex_sub_image(*c, target, dims, level, o, e, copy));
  }
  if ((ctx = api::context_outside_begin_end())) tex_sub_image(*ctx, target, dims, level, o, e, image);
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
  if (!is_bindable(target)) return ctx.record_error(GL_INVALID_ENUM);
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
    case kTextureLodBias: return set_param(ctx, t, tp.lod_bias, p[0]);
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
    case GL_DEPTH_TEXTURE_MODE:
      if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA && e != GL_RED)
        return ctx.record_error(GL_INVALID_ENUM);
      return set_param(ctx, t, tp.depth_mode, e);
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE) return ctx.record_error(GL_INVALID_ENUM);
      return set_param(ctx, t, tp.compare_mode, e);
    case GL_TEXTURE_COMPARE_FUNC:
      if (e < GL_NEVER || e > GL_ALWAYS) return ctx.record_error(GL_INVALID_ENUM);  // the eight
      return set_param(ctx, t, tp.compare_func, e);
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
    case kTextureLodBias: out[0] = p.lod_bias; return true;
    case kTextureMaxLod: out[0] = p.max_lod; return true;
    case kTextureBaseLevel: out[0] = float(p.base_level); return true;
    case kTextureMaxLevel: out[0] = float(p.max_level); return true;
    case kGenerateMipmap: out[0] = p.generate_mipmap ? 1.0f : 0.0f; return true;
    case GL_DEPTH_TEXTURE_MODE: out[0] = float(p.depth_mode); return true;
    case GL_TEXTURE_COMPARE_MODE: out[0] = float(p.compare_mode); return true;
    case GL_TEXTURE_COMPARE_FUNC: out[0] = float(p.compare_func); return true;
    default: return false;
  }
}

template <class T>
void get_tex_parameter_entry(GLenum target, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!is_bindable(target)) return ctx->record_error(GL_INVALID_ENUM);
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

// _mesa_GetTexLevelParameteriv for 1D, 2D and 3D images.
bool get_level_parameter(const TextureImage& img, GLenum pname, GLint& out) {
  const TextureFormat* f = img.defined() || img.base_format ? image_format(img) : nullptr;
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
    case GL_TEXTURE_DEPTH: out = img.depth; return true;
    case GL_TEXTURE_BORDER: out = img.border; return true;
    case GL_TEXTURE_INTERNAL_FORMAT: out = img.internal_format; return true;
    case GL_TEXTURE_RED_SIZE: out = f->red; return true;
    case GL_TEXTURE_GREEN_SIZE: out = f->green; return true;
    case GL_TEXTURE_BLUE_SIZE: out = f->blue; return true;
    case GL_TEXTURE_ALPHA_SIZE: out = f->alpha; return true;
    case GL_TEXTURE_LUMINANCE_SIZE: out = f->luminance; return true;
    case GL_TEXTURE_INTENSITY_SIZE: out = f->intensity; return true;
    case 0x86A1: out = 0; return true;  // GL_TEXTURE_COMPRESSED
    case GL_TEXTURE_DEPTH_SIZE: out = f->depth; return true;
    case 0x88F1: out = f->stencil; return true;  // GL_TEXTURE_STENCIL_SIZE
    default: return false;
  }
}

template <class T>
void get_tex_level_parameter_entry(GLenum target, GLint level, GLenum pname, T* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!texture_dimensions(target)) return ctx->record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= max_texture_levels(target)) return ctx->record_error(GL_INVALID_VALUE);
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
  if (!is_bindable(target)) return ctx.record_error(GL_INVALID_ENUM);
  std::shared_ptr<TextureObject> t =
      name == 0 ? ctx.shared->default_texture(target) : ctx.shared->bind_texture(name, target);
  if (!t) return ctx.record_error(GL_INVALID_OPERATION);  // made for another target
  std::shared_ptr<TextureObject>& b = ctx.texture.active().*(find_target(target)->binding);
  if (b == t) return;
  api::flush_vertices(ctx);
  b = std::move(t);
  ctx.dirty = true;
}

// unbind_texobj_from_texunits: every unit bound to it goes back to the
// default texture.
void unbind_deleted(Context& ctx, const TextureObject* t) {
  for (TextureUnitState& u : ctx.texture.unit)
    for (const TextureTarget& target : kTargets) {
      std::shared_ptr<TextureObject>& b = u.*(target.binding);
      if (b.get() == t) b = ctx.shared->default_texture(target.target);
    }
}

}  // namespace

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
  tex_image_entry(target, 1, level, internalFormat, {width, 1, 1}, border, format, type, pixels);
}

FGL_EXPORT void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat,
                                        GLsizei width, GLsizei height, GLint border, GLenum format,
                                        GLenum type, const GLvoid* pixels) {
  tex_image_entry(target, 2, level, internalFormat, {width, height, 1}, border, format, type,
                  pixels);
}

FGL_EXPORT void GLAPIENTRY glTexImage3D(GLenum target, GLint level, GLint internalFormat,
                                        GLsizei width, GLsizei height, GLsizei depth, GLint border,
                                        GLenum format, GLenum type, const GLvoid* pixels) {
  tex_image_entry(target, 3, level, internalFormat, {width, height, depth}, border, format, type,
                  pixels);
}

FGL_EXPORT void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                           GLenum format, GLenum type, const GLvoid* pixels) {
  tex_sub_image_entry(target, 1, level, {xoffset, 0, 0}, {width, 1, 1}, format, type, pixels);
}

FGL_EXPORT void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset,
                                           GLint yoffset, GLsizei width, GLsizei height,
                                           GLenum format, GLenum type, const GLvoid* pixels) {
  tex_sub_image_entry(target, 2, level, {xoffset, yoffset, 0}, {width, height, 1}, format, type,
                      pixels);
}

FGL_EXPORT void GLAPIENTRY glTexSubImage3D(GLenum target, GLint level, GLint xoffset,
                                           GLint yoffset, GLint zoffset, GLsizei width,
                                           GLsizei height, GLsizei depth, GLenum format,
                                           GLenum type, const GLvoid* pixels) {
  tex_sub_image_entry(target, 3, level, {xoffset, yoffset, zoffset}, {width, height, depth},
                      format, type, pixels);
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
    copy_tex_sub_image(*ctx, target, 1, level, {xoffset, 0, 0}, x, y, width, 1);
}

FGL_EXPORT void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset,
                                               GLint yoffset, GLint x, GLint y, GLsizei width,
                                               GLsizei height) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height));
  if (Context* ctx = api::context_outside_begin_end())
    copy_tex_sub_image(*ctx, target, 2, level, {xoffset, yoffset, 0}, x, y, width, height);
}

FGL_EXPORT void GLAPIENTRY glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset,
                                               GLint yoffset, GLint zoffset, GLint x, GLint y,
                                               GLsizei width, GLsizei height) {
  if (Context* ctx = api::context())
    FGL_COMPILE(ctx, glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width,
                                         height));
  if (Context* ctx = api::context_outside_begin_end())
    copy_tex_sub_image(*ctx, target, 3, level, {xoffset, yoffset, zoffset}, x, y, width, height);
}

FGL_EXPORT void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                                         GLvoid* pixels) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!is_bindable(target)) return ctx->record_error(GL_INVALID_ENUM);
  if (level < 0 || level >= max_texture_levels(target)) return ctx->record_error(GL_INVALID_VALUE);
  const GLenum err = raster::check_format_and_type(format, type);
  if (err != GL_NO_ERROR) return ctx->record_error(err);
  const TextureImage& img = bound_texture(*ctx, target)->images[size_t(level)];
  // getteximage_error_check: the data's kind must be the texture's (depth
  // data of a depth texture, not depth-stencil); no colour indices.
  const GLenum base = img.defined() ? img.base_format : GL_RGBA;
  if (!formats_agree(base, format) || format == GL_COLOR_INDEX || format == kDepthStencilBase)
    return ctx->record_error(GL_INVALID_OPERATION);
  if (!img.defined()) return;
  const PixelStoreState pack = image_store(ctx->pack, texture_dimensions(target));
  if (format == GL_DEPTH_COMPONENT) return raster::get_depth_texture_image(*ctx, img, pack, type, pixels);
  raster::get_texture_image(img, pack, format, type, pixels);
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
