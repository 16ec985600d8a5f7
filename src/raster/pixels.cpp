#include "raster/pixels.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "numerics/numerics.h"
#include "raster/bitmap.h"
#include "raster/clear.h"
#include "raster/draw_target.h"
#include "raster/image_layout.h"
#include "raster/setup.h"
#include "tnl/clip.h"
#include "tnl/feedback.h"
#include "tnl/pipeline.h"

namespace fgl::raster {

namespace {

// GL 3.0 and extension names FixedGL's gl.h does not carry.
constexpr GLenum kDepthStencil = 0x84F9, kUnsignedInt24_8 = 0x84FA;
constexpr GLenum kFloat32UnsignedInt24_8Rev = 0x8DAD, kHalfFloat = 0x140B;
constexpr GLenum kRG = 0x8227, kAbgrExt = GL_ABGR_EXT;
constexpr GLenum kUnsignedInt10f11f11fRev = 0x8C3B, kUnsignedInt5999Rev = 0x8C3E;

// st_DrawPixels clamps to llvmpipe's PIPE_CAP_MAX_TEXTURE_2D_SIZE, fgl::kMaxTextureSize.

enum class PixelKind { kColor, kDepth, kStencil, kDepthStencil };

// _mesa_is_enum_format_integer: glDrawPixels refuses them outright.
bool is_integer_format(GLenum format) {
  return (format >= 0x8D94 && format <= 0x8D9D) || format == 0x8228 /* GL_RG_INTEGER */;
}

bool is_base_type(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT:
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case kHalfFloat: return true;
    default: return false;
  }
}

PixelKind kind_of_format(GLenum format) {
  switch (format) {
    case GL_DEPTH_COMPONENT: return PixelKind::kDepth;
    case GL_STENCIL_INDEX: return PixelKind::kStencil;
    case kDepthStencil: return PixelKind::kDepthStencil;
    default: return PixelKind::kColor;
  }
}

// _mesa_dest_buffer_exists / _mesa_source_buffer_exists for depth and
// stencil images (colour ones need no buffer).
bool buffers_exist(const Framebuffer* fb, PixelKind kind) {
  const bool depth = fb && fb->has_depth(), stencil = fb && fb->has_stencil();
  switch (kind) {
    case PixelKind::kDepth: return depth;
    case PixelKind::kStencil: return stencil;
    case PixelKind::kDepthStencil: return depth && stencil;
    default: return true;
  }
}

}  // namespace

int base_type_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case kHalfFloat: return 2;
    default: return 4;
  }
}

namespace {

int components_of(GLenum format) {
  if (format == kRG || format == GL_LUMINANCE_ALPHA) return 2;
  if (const ColorLayout* l = find_layout(format)) return l->count;
  return 1;  // colour index, depth, stencil
}

// Bytes per pixel of a non-bitmap image.
size_t pixel_bytes(GLenum format, GLenum type) {
  if (const PackedType* p = find_packed(type)) return size_t(p->bytes);
  if (type == kUnsignedInt24_8 || type == kUnsignedInt10f11f11fRev || type == kUnsignedInt5999Rev)
    return 4;
  if (type == kFloat32UnsignedInt24_8Rev) return 8;
  return size_t(components_of(format) * base_type_bytes(type));
}

}  // namespace

// An unsigned element of `bytes` bytes, byte-swapped under GL_UNPACK_SWAP_BYTES.
uint32_t read_unsigned(const uint8_t* p, int bytes, bool swap) {
  uint8_t b[4] = {0, 0, 0, 0};
  std::memcpy(b, p, size_t(bytes));
  if (swap) std::reverse(b, b + bytes);
  uint32_t v = 0;
  if (bytes == 1) v = b[0];
  else if (bytes == 2) { uint16_t s; std::memcpy(&s, b, 2); v = s; }
  else std::memcpy(&v, b, 4);
  return v;
}

float half_to_float(uint16_t h) {
  const int exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  float v;
  if (exponent == 0) v = std::ldexp(float(mantissa), -24);
  else if (exponent == 31) v = mantissa ? NAN : INFINITY;
  else v = std::ldexp(float(mantissa | 0x400), exponent - 25);
  return (h & 0x8000) ? -v : v;
}

namespace {

// lp_build_unsigned_norm_to_float, as the texture fetch converts texels.
float unorm_to_float(uint32_t x, int bits) { return numerics::unorm_texel_to_float(x, bits); }

// An n-bit value widened to 8 bits by repeating its bits.
uint32_t replicate_to_byte(uint32_t x, int bits) {
  uint32_t v = 0;
  for (int filled = 0; filled < 8; filled += bits) v = (v << bits) | x;
  return (v >> (((8 + bits - 1) / bits) * bits - 8)) & 0xffu;
}

// An snorm texel as llvmpipe samples it: x / max, clamped to -1.
float snorm_to_float(int32_t x, int bits) {
  return std::max(float(x) * float(1.0 / double((1 << (bits - 1)) - 1)), -1.0f);
}

// One colour element as the texture the state tracker chose holds and
// samples it (internal_format, st_choose_matching_format): 8- and 16-bit
// unorm and snorm textures as given, 32-bit integers cut to 16 bits
// (_mesa_unorm_to_unorm), floats unchanged.
float color_element(GLenum type, const uint8_t* p, bool swap) {
  const int bytes = base_type_bytes(type);
  const uint32_t u = read_unsigned(p, bytes, swap);
  switch (type) {
    case GL_UNSIGNED_BYTE: return unorm_to_float(u, 8);
    case GL_BYTE: return snorm_to_float(int8_t(u), 8);
    case GL_UNSIGNED_SHORT: return unorm_to_float(u, 16);
    case GL_SHORT: return snorm_to_float(int16_t(u), 16);
    case GL_UNSIGNED_INT: return unorm_to_float(u >> 16, 16);
    case GL_INT: return snorm_to_float(int32_t(u) >> 16, 16);
    case kHalfFloat: return half_to_float(uint16_t(u));
    default: {
      float f;
      std::memcpy(&f, &u, 4);
      return f;
    }
  }
}

// What a texel gives the fragment: colour, depth or stencil reference.
struct Texel {
  std::array<float, 4> rgba{0.0f, 0.0f, 0.0f, 1.0f};
  float depth = 0.0f;
  uint32_t stencil = 0;
};

// Places the format's components into RGBA (missing ones 0, alpha 1).
void place_components(GLenum format, const float* v, Texel& t) {
  if (format == kRG) {
    t.rgba[0] = v[0];
    t.rgba[1] = v[1];
    return;
  }
  const ColorLayout* l = find_layout(format);
  if (!l) return;
  for (int c = 0; c < l->count; ++c) {
    if (l->channel[c] < 0)
      t.rgba[0] = t.rgba[1] = t.rgba[2] = v[c];
    else
      t.rgba[size_t(l->channel[c])] = v[c];
  }
}

// A colour index as the texture holds it (texstore.c: the index through
// the I_TO_R, I_TO_G, I_TO_B and I_TO_A maps, _mesa_map_ci_to_rgba, then
// CLAMPED_FLOAT_TO_UBYTE into the RGBA8 texture). st_DrawPixels clears the
// transfer state for the upload, so GL_INDEX_SHIFT, GL_INDEX_OFFSET and
// GL_MAP_COLOR do not apply.
std::array<float, 4> index_color(const PixelMaps& maps, uint32_t index) {
  std::array<float, 4> rgba;
  for (int c = 0; c < 4; ++c) {
    const float v = maps.lookup(GLenum(GL_PIXEL_MAP_I_TO_R + c), index);
    rgba[size_t(c)] = unorm_to_float(numerics::clear_float_to_ubyte(v), 8);
  }
  return rgba;
}

void decode_color(const ClientImage& im, const uint8_t* p, Texel& t) {
  float v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const bool swap = im.unpack.swap_bytes;
  if (const PackedType* pk = find_packed(im.type)) {
    const uint32_t word = read_unsigned(p, pk->bytes, swap);
    int shift = pk->reversed ? 0 : pk->bytes * 8;
    for (int c = 0; c < pk->count; ++c) {
      const int bits = pk->bits[c];
      if (!pk->reversed) shift -= bits;
      const uint32_t x = (word >> shift) & ((1u << bits) - 1);
      v[c] = pk->replicate ? unorm_to_float(replicate_to_byte(x, bits), 8) : unorm_to_float(x, bits);
      if (pk->reversed) shift += bits;
    }
  } else if (is_base_type(im.type)) {
    const int bytes = base_type_bytes(im.type);
    for (int c = 0; c < components_of(im.format); ++c)
      v[c] = color_element(im.type, p + c * bytes, swap);
  } else {
    return;  // the packed float formats are not drawn yet
  }
  place_components(im.format, v, t);
}

// A depth element as a value in [0, 1] (the *_TO_FLOAT macros), and the
// depth texture it is stored in: Z16 for unsigned shorts, Z32 for unsigned
// ints, Z32F for floats, Z24 otherwise.
struct DepthElement {
  float value;
  uint32_t raw;
  int bits;  // 16, 24 or 32; 0 for a float texture
};

DepthElement depth_element(GLenum type, const uint8_t* p, bool swap) {
  const uint32_t u = read_unsigned(p, base_type_bytes(type), swap);
  switch (type) {
    case GL_UNSIGNED_BYTE: return {numerics::ubyte_to_float(uint8_t(u)), u, 24};
    case GL_BYTE: return {numerics::byte_to_float(int8_t(u)), u, 24};
    case GL_UNSIGNED_SHORT: return {numerics::ushort_to_float(uint16_t(u)), u, 16};
    case GL_SHORT: return {numerics::short_to_float(int16_t(u)), u, 24};
    case GL_UNSIGNED_INT: return {numerics::uint_to_float(u), u, 32};
    case GL_INT: return {numerics::int_to_float(int32_t(u)), u, 24};
    case kHalfFloat: return {half_to_float(uint16_t(u)), u, 0};
    default: {
      float f;
      std::memcpy(&f, &u, 4);
      return {f, u, 0};
    }
  }
}

// The depth the texture returns: the stored value unchanged when no depth
// scale or bias applies and the texture holds the client's bits; otherwise
// _mesa_unpack_depth_span's float path (scale, bias, clamp, truncation to
// the texture's bits).
float sampled_depth(const PixelModeState& pm, const DepthElement& e) {
  const bool transfer = pm.depth_scale != 1.0f || pm.depth_bias != 0.0f;
  if (e.bits == 0) return transfer ? e.value * pm.depth_scale + pm.depth_bias : e.value;
  if (!transfer && e.bits != 24) return unorm_to_float(e.raw, e.bits);
  const float d = numerics::clamp01(e.value * pm.depth_scale + pm.depth_bias);
  const double max = e.bits == 32 ? 4294967295.0 : double((1u << e.bits) - 1);
  return unorm_to_float(uint32_t(double(d * float(max))), e.bits);
}

// A stencil index as the texture holds it: make_texture stores it with
// _ImageTransferState cleared, so GL_INDEX_SHIFT and GL_INDEX_OFFSET do not
// apply (measured). GL_MAP_STENCIL is no part of that state, so
// _mesa_unpack_stencil_span still maps through S_TO_S, but only where the
// upload converts: GL_UNSIGNED_BYTE stencil and the packed depth-stencil
// types are copied into their textures as they are (_mesa_texstore_can_use_
// memcpy), unmapped (measured). The 8-bit buffer keeps the low byte.
uint32_t stencil_index(const Context& ctx, GLenum type, uint32_t index) {
  const bool copied = type == GL_UNSIGNED_BYTE || type == kUnsignedInt24_8 ||
                      type == kFloat32UnsignedInt24_8Rev;
  if (ctx.pixel_mode.map_stencil && !copied)
    index = numerics::truncate_to_uint(ctx.pixel_maps.lookup(GL_PIXEL_MAP_S_TO_S, index));
  return index & 0xffu;
}

// A colour or stencil index element as extract_uint_indexes reads it.
uint32_t index_element(GLenum type, const uint8_t* p, bool swap) {
  const uint32_t u = read_unsigned(p, base_type_bytes(type), swap);
  switch (type) {
    case GL_BYTE: return uint32_t(int32_t(int8_t(u)));
    case GL_SHORT: return uint32_t(int32_t(int16_t(u)));
    case GL_FLOAT: {
      float f;
      std::memcpy(&f, &u, 4);
      return uint32_t(numerics::truncate_to_int(f));
    }
    default: return u;
  }
}

// Texel (i, j) of a client image, row j counted from the image's first row.
Texel client_texel(const Context& ctx, const ClientImage& im, int i, int j) {
  Texel t;
  const PixelModeState& pm = ctx.pixel_mode;
  const PixelKind kind = kind_of_format(im.format);
  if (im.type == GL_BITMAP) {
    const bool bit = bitmap_bit(im.unpack, im.width, im.pixels, i, j);
    if (kind == PixelKind::kColor)
      t.rgba = index_color(ctx.pixel_maps, bit);
    else
      t.stencil = stencil_index(ctx, im.type, bit);
    return t;
  }
  const ImageLayout l = image_layout(im.unpack, im.width, pixel_bytes(im.format, im.type));
  const uint8_t* p = im.pixels + l.offset(i, j);
  const bool swap = im.unpack.swap_bytes;
  if (im.format == GL_COLOR_INDEX) {
    t.rgba = index_color(ctx.pixel_maps, index_element(im.type, p, swap));
  } else if (kind == PixelKind::kColor) {
    decode_color(im, p, t);
  } else if (kind == PixelKind::kDepth) {
    t.depth = sampled_depth(pm, depth_element(im.type, p, swap));
  } else if (kind == PixelKind::kStencil) {
    t.stencil = stencil_index(ctx, im.type, index_element(im.type, p, swap));
  } else if (im.type == kUnsignedInt24_8) {  // Z24S8: depth in the high bits
    const uint32_t w = read_unsigned(p, 4, swap);
    t.depth = unorm_to_float(w >> 8, 24);
    t.stencil = stencil_index(ctx, im.type, w & 0xffu);
  } else {  // Z32F_S8X24: a float, then the stencil word
    t.depth = color_element(GL_FLOAT, p, swap);
    t.stencil = stencil_index(ctx, im.type, read_unsigned(p + 4, 4, swap) & 0xffu);
  }
  return t;
}

// One of the triangles llvmpipe rasterizes for the quad: its covered pixels
// and the texture coordinate planes they sample with.
struct QuadPiece {
  PrimitiveSetup cover;
  Plane s, t;
};

// The texture coordinates ride in a corner's first two colour slots, which
// the clipper interpolates as draw_pipe_clip's interp() does every attribute.
constexpr size_t kS = 0, kT = 1;

// A triangle through the triangle setup (no culling for the quad), its
// texture coordinate planes from its corners in the setup's order. (They
// are perspective-corrected, but every corner has 1/w = 1: the premultiply
// and the per-pixel divide change nothing.)
bool setup_piece(const DrawTarget& target, const RasterVertex& a, const RasterVertex& b,
                 const RasterVertex& c, std::vector<QuadPiece>& pieces) {
  QuadPiece piece;
  const RasterVertex* o[3];
  if (!setup_triangle(RasterKey{}, target, a, b, c, piece.cover, o)) return false;
  const PlaneBasis basis = plane_basis(*o[0], *o[1], *o[2]);
  piece.s = make_plane(basis, o[0]->color[kS], o[1]->color[kS], o[2]->color[kS]);
  piece.t = make_plane(basis, o[0]->color[kT], o[1]->color[kT], o[2]->color[kT]);
  pieces.push_back(piece);
  return true;
}

// One triangle of the fan as the draw module hands it on: whole when it
// is inside the view volume, else the fan (i-1, i, 0) of its clipped
// polygon (draw_pipe_clip.c, no guard band for llvmpipe without its linear
// rasterizer).
void add_fan_triangle(const DrawTarget& target, const tnl::Viewport& vp, const tnl::ClipVertex& a,
                      const tnl::ClipVertex& b, const tnl::ClipVertex& c,
                      std::vector<QuadPiece>& pieces) {
  const uint32_t mask = a.clipmask | b.clipmask | c.clipmask;
  if (!mask) {
    setup_piece(target, a.win, b.win, c.win, pieces);
    return;
  }
  tnl::ClipVertex polygon[tnl::kMaxClippedVertices];
  bool edges[tnl::kMaxClippedVertices];
  tnl::ClipTexCoords texcoords;  // unused: the quad's vertices carry none
  const int n =
      tnl::clip_triangle(a, b, c, mask, vp, false, tnl::kAllEdges, polygon, edges, texcoords);
  for (int i = 2; i < n; ++i) setup_piece(target, polygon[i - 1].win, polygon[i].win, polygon[0].win, pieces);
}

// draw_textured_quad: the quad from window (x, y) over width*zoom_x by
// height*zoom_y pixels, in clip space for a viewport the size of the
// framebuffer (y inverted), mapped as the draw module maps vertices.
// st_draw_quad's fan (lower left, lower right, upper right, upper left in
// clip space) reaches lp_setup_vbuf's rect(), whose rectangle path needs
// the linear rasterizer: OSMesa's contexts never get it, not even a BGRA
// one without depth (measured), so the quad is the fan's two triangles,
// each with planes of its own. `invert` puts texture row 0 at the top
// (glCopyPixels' texture).
std::vector<QuadPiece> quad(const Context& ctx, const DrawTarget& target, int x, int y, int width,
                            int height, bool invert) {
  const Framebuffer& fb = *target.fb;
  const float fw = float(fb.width), fh = float(fb.height);
  const float gx[2] = {float(x), float(x) + float(width) * ctx.pixel_mode.zoom_x};
  const float gy[2] = {float(y), float(y) + float(height) * ctx.pixel_mode.zoom_y};
  const float cz = ctx.current.raster_pos[2] * 2.0f - 1.0f;
  const tnl::Viewport vp{{fw * 0.5f, fh * -0.5f, 0.5f}, {0.5f * fw, 0.5f * fh, 0.5f}};
  const bool fused = ctx.derived.fused_mul_add;
  auto window = [&](float clip, int axis) {
    return fused ? numerics::mul_add<true>(clip, vp.scale[axis], vp.translate[axis])
                 : numerics::mul_add<false>(clip, vp.scale[axis], vp.translate[axis]);
  };
  auto corner = [&](int i, int j, float s, float t) {
    tnl::ClipVertex v;
    v.clip = {gx[i] / fw * 2.0f - 1.0f, gy[j] / fh * 2.0f - 1.0f, cz, 1.0f};
    v.clipmask = tnl::compute_clipmask(v.clip);
    v.win = {window(v.clip[0], 0), window(v.clip[1], 1), 0.0f, 1.0f, {}, {}, 0.0f};
    v.win.color[kS] = s;
    v.win.color[kT] = t;
    return v;
  };
  const float t_bottom = invert ? 0.0f : 1.0f, t_top = invert ? 1.0f : 0.0f;
  const tnl::ClipVertex q[4] = {corner(0, 1, 0.0f, t_bottom), corner(1, 1, 1.0f, t_bottom),
                                corner(1, 0, 1.0f, t_top), corner(0, 0, 0.0f, t_top)};
  std::vector<QuadPiece> pieces;
  add_fan_triangle(target, vp, q[0], q[1], q[2], pieces);
  add_fan_triangle(target, vp, q[0], q[2], q[3], pieces);
  return pieces;
}

// Nearest filtering with CLAMP_TO_EDGE: floor(coord * size), clamped.
int nearest(float coord, int size) {
  const float v = std::floor(coord * float(size));
  if (!(v >= 0.0f)) return 0;
  return v >= float(size - 1) ? size - 1 : int(v);
}

// The fragment state of the quad. Stencil images write through stencil
// export: the test always passes and replaces under the write mask, colour
// writes are off, and depth (with a depth-stencil image) always passes.
RasterKey pixel_key(const Context& ctx, PixelKind kind) {
  RasterKey key = tnl::fragment_key(ctx);
  key.flat = true;
  key.constant_color = false;
  key.separate_specular = false;
  key.polygon_stipple = false;
  key.polygon_offset = false;
  if (kind == PixelKind::kColor) {
    key.texture = ctx.texcoord_units ? tnl::texture_samplers(ctx) : nullptr;
    key.constant_texcoords = ctx.current.texcoord;
  }
  if (kind == PixelKind::kStencil || kind == PixelKind::kDepthStencil) {
    key.stencil_test = ctx.draw_buffer->has_stencil();
    const uint32_t write_mask = ctx.stencil.face[0].write_mask & 0xffu;
    for (auto& st : key.stencil) st = {GL_ALWAYS, GL_KEEP, GL_KEEP, GL_REPLACE, 0, 0xffu, write_mask};
    key.depth_test = kind == PixelKind::kDepthStencil;
    key.depth_func = GL_ALWAYS;
    key.color_write_mask = 0;
    key.blend = key.logic_op = key.alpha_test = false;
    key.fog_mode = kFogNone;
  }
  return key;
}

// What a texel makes of the fragment: colour through the pixel transfer
// scale and bias (the drawpixels lowering's MAD, fused as llvmpipe fuses
// it), depth and stencil from the texel for those images.
struct FragmentSource {
  PixelKind kind;
  std::array<float, 4> color;  // the quad's vertex colour (depth and stencil images)
  float window_z;              // the raster position's depth (colour images)
  bool scale_bias, fused;
  std::array<float, 4> scale, bias;
  const PixelMaps* color_maps;  // GL_MAP_COLOR on an RGBA image, else nullptr
};

// GL_MAP_COLOR as st_DrawPixels does it: the R_TO_R .. A_TO_A maps packed
// into a 256x256 RGBA8 texture (load_color_map_texture: R and B along s, G
// and A along t, entry k * size / 256 at texel k, util_pack_color), looked
// up nearest with clamp-to-edge at (r, g) and at (b, a) (nir_lower_drawpixels).
// Mesa's second lookup has no texture and samples the image itself, so its
// blue and alpha are that texel's red and green; FixedGL does not copy that
// and maps blue and alpha as red and green are mapped.
std::array<float, 4> map_color(const PixelMaps& maps, const std::array<float, 4>& c) {
  constexpr int kTexSize = 256;
  std::array<float, 4> mapped;
  for (int i = 0; i < 4; ++i) {
    const PixelMap& map = *maps.find(GLenum(GL_PIXEL_MAP_R_TO_R + i));
    const int texel = nearest(c[size_t(i)], kTexSize);
    const float v = map.values[size_t(texel * map.size / kTexSize)];
    mapped[size_t(i)] = unorm_to_float(numerics::clear_float_to_ubyte(v), 8);
  }
  return mapped;
}

std::array<float, 4> fragment_color(const FragmentSource& f, const Texel& t) {
  if (f.kind != PixelKind::kColor) return f.color;
  std::array<float, 4> c = t.rgba;
  if (f.scale_bias) {
    for (size_t i = 0; i < 4; ++i)
      c[i] = f.fused ? numerics::mul_add<true>(t.rgba[i], f.scale[i], f.bias[i])
                     : numerics::mul_add<false>(t.rgba[i], f.scale[i], f.bias[i]);
  }
  return f.color_maps ? map_color(*f.color_maps, c) : c;
}

// Draws the quad's pieces: each covered pixel samples its texel at the
// piece's texture coordinate planes; runs of pixels sharing a texel go to
// the kernels as one box of that colour, depth and stencil reference.
template <class TexelAt>
void draw_quad(const RasterKey& base, const DrawTarget& target, const std::vector<QuadPiece>& pieces,
               int tex_w, int tex_h, const FragmentSource& f, bool fused, TexelAt&& texel_at) {
  RasterKey key = base;
  const numerics::DenormalsAreZero daz;
  for (const QuadPiece& p : pieces) {
    for (int py = p.cover.y0; py <= p.cover.y1; ++py) {
      int xl, xr;
      if (!row_span(p.cover, py, xl, xr)) continue;
      int run_start = xl, run_i = -1, run_j = -1;
      Texel texel;
      auto flush = [&](int end) {
        if (run_i < 0) return;
        const float z = f.kind == PixelKind::kColor ? f.window_z : texel.depth;
        if (f.kind == PixelKind::kStencil || f.kind == PixelKind::kDepthStencil)
          for (auto& st : key.stencil) st.ref = texel.stencil;
        fill_run(key, target, py, run_start, end, z, fragment_color(f, texel));
      };
      for (int px = xl; px <= xr; ++px) {
        const float fx = float(px), fy = float(py);
        const float s = fused ? eval<true>(p.s, fx, fy) : eval<false>(p.s, fx, fy);
        const float t = fused ? eval<true>(p.t, fx, fy) : eval<false>(p.t, fx, fy);
        const int i = nearest(s, tex_w), j = nearest(t, tex_h);
        if (i == run_i && j == run_j) continue;
        flush(px - 1);
        run_start = px;
        run_i = i;
        run_j = j;
        texel = texel_at(i, j);
      }
      flush(xr);
    }
  }
}

// `format`: the image's, GL_RGBA for glCopyPixels. Colour-index images take
// neither scale and bias nor GL_MAP_COLOR (get_color_index_fp_variant).
FragmentSource fragment_source(const Context& ctx, PixelKind kind, GLenum format,
                               const Vec4& color) {
  FragmentSource f;
  f.kind = kind;
  for (size_t c = 0; c < 4; ++c) f.color[c] = color[c];
  f.window_z = meta_quad_window_z(ctx, ctx.current.raster_pos[2] * 2.0f - 1.0f);
  const bool index_image = format == GL_COLOR_INDEX;
  f.scale_bias = ctx.pixel_mode.scale_bias() && !index_image;
  f.fused = ctx.derived.fused_mul_add;
  f.scale = ctx.pixel_mode.scale;
  f.bias = ctx.pixel_mode.bias;
  f.color_maps = ctx.pixel_mode.map_color && !index_image ? &ctx.pixel_maps : nullptr;
  return f;
}

// One axis of _mesa_clip_drawpixels: [pos, pos + size) cut to [lo, hi),
// what is cut off the start added to `skip`. False when nothing is left.
// In 64 bits: a raster position near INT_MIN or INT_MAX overflows Mesa's
// int arithmetic, which wraps to the same answer (nothing left). A skip
// past INT_MAX would need an image row of 2^31 pixels; it saturates.
bool clip_axis(int lo, int hi, int& pos, int& size, int& skip) {
  int64_t p = pos, n = size;
  if (p < lo) {
    const int64_t cut = lo - p;
    n -= cut;
    skip = int(std::min<int64_t>(int64_t(skip) + cut, INT32_MAX));
    p = lo;
  }
  if (p + n > hi) n = hi - p;
  if (n <= 0) return false;
  pos = int(p);
  size = int(n);
  return true;
}

// _mesa_clip_drawpixels: with zoom 1 the image is cut to the target (the
// framebuffer and scissor box, in GL's y-up window coordinates) first,
// moving the skips. False when nothing is left.
bool clip_to_target(const DrawTarget& t, int& x, int& y, int& width, int& height,
                    PixelStoreState& unpack) {
  const int height_fb = t.fb->height;
  if (unpack.row_length == 0) unpack.row_length = width;
  return clip_axis(t.x0, t.x1, x, width, unpack.skip_pixels) &&
         clip_axis(height_fb - t.y1, height_fb - t.y0, y, height, unpack.skip_rows);
}

// The window position glDrawPixels and glCopyPixels draw at: the raster
// position rounded as lroundf rounds it.
void raster_window_pos(const Context& ctx, int& x, int& y) {
  x = numerics::lround_to_int(ctx.current.raster_pos[0]);
  y = numerics::lround_to_int(ctx.current.raster_pos[1]);
}

bool zoom_is_one(const Context& ctx) {
  return ctx.pixel_mode.zoom_x == 1.0f && ctx.pixel_mode.zoom_y == 1.0f;
}

// A Z24 depth value as st_CopyPixels' temporary texture holds it. The
// texture is filled by a blit of the depth bits only; from a depth-stencil
// buffer that is not the whole format, so llvmpipe cannot copy the memory
// and its blitter draws a quad that samples the depth and writes it back:
// one trip through float more than the copy's own quad (measured: values
// that the trip moves come out two steps off, not one).
uint32_t temporary_texture_z24(const Framebuffer& fb, PixelKind kind, uint32_t z) {
  if (kind != PixelKind::kDepth || fb.depth_format != DepthFormat::kZ24S8) return z;
  return numerics::float_to_z24(unorm_to_float(z, 24));
}

// Source pixels of glCopyPixels, read before anything is drawn (the copy
// into the temporary texture): texture row 0 is the region's top row;
// pixels outside the framebuffer read as zero (Mesa leaves them undefined).
struct SourceCopy {
  int x = 0, y = 0, width = 0, height = 0;  // the region, GL window coordinates
  int rx0 = 0, ry0 = 0, rx1 = 0, ry1 = 0;   // its part inside the framebuffer
  std::vector<uint32_t> color, depth;

  Texel texel(const Framebuffer& fb, PixelKind kind, int i, int j) const {
    Texel t;
    const int wx = x + i, wy = y + height - 1 - j;
    if (wx < rx0 || wx >= rx1 || wy < ry0 || wy >= ry1) {
      t.rgba = {0.0f, 0.0f, 0.0f, 0.0f};
      return t;
    }
    const size_t k = size_t(wy - ry0) * size_t(rx1 - rx0) + size_t(wx - rx0);
    if (kind == PixelKind::kColor) {
      for (int c = 0; c < 4; ++c) t.rgba[size_t(c)] = unorm_to_float((color[k] >> (8 * c)) & 0xffu, 8);
    } else if (fb.depth_format == DepthFormat::kZ16) {
      t.depth = unorm_to_float(depth[k], 16);
    } else {
      t.depth = unorm_to_float(temporary_texture_z24(fb, kind, depth[k] & 0xffffffu), 24);
      t.stencil = (depth[k] >> fb.stencil_shift()) & 0xffu;
    }
    return t;
  }
};

// `color`: the read buffer's pixels, nullptr for a depth or stencil copy.
SourceCopy read_source(const Framebuffer& fb, const uint32_t* color, int x, int y, int width,
                       int height) {
  SourceCopy s;
  s.x = x;
  s.y = y;
  s.width = width;
  s.height = height;
  s.rx0 = std::clamp(x, 0, fb.width);
  s.rx1 = int(std::clamp(int64_t(x) + width, int64_t(0), int64_t(fb.width)));
  s.ry0 = std::clamp(y, 0, fb.height);
  s.ry1 = int(std::clamp(int64_t(y) + height, int64_t(0), int64_t(fb.height)));
  for (int wy = s.ry0; wy < s.ry1; ++wy) {
    const size_t row = size_t(fb.height - 1 - wy) * size_t(fb.width);
    for (int wx = s.rx0; wx < s.rx1; ++wx) {
      const size_t idx = row + size_t(wx);
      if (color) s.color.push_back(color[idx]);
      if (fb.depth_format == DepthFormat::kZ16)
        s.depth.push_back(fb.depth16[idx]);
      else if (fb.depth_format != DepthFormat::kNone)
        s.depth.push_back(fb.depth32[idx]);
    }
  }
  return s;
}

// blit_copy_pixels: with zoom 1 and no fragment operation that changes a
// colour copy, a copy between regions that do not overlap is a blit: the
// pixels land as they are, clipped to the framebuffer and the scissor box,
// whatever the colour write mask says. (Depth and stencil copies would
// blit too, but llvmpipe cannot render to its depth formats as colour, so
// they always take the quad; measured.)
bool copy_is_blit(const Context& ctx, PixelKind kind, int sx, int sy, int dx, int dy, int w,
                  int h) {
  const ColorBufferState& cb = ctx.color_buffer;
  const bool stencil_keeps = ctx.stencil.face[0].fail == GL_KEEP &&
                             ctx.stencil.face[0].zfail == GL_KEEP &&
                             ctx.stencil.face[0].zpass == GL_KEEP;
  const bool no_ops =
      !ctx.pixel_mode.scale_bias() && !ctx.pixel_mode.map_color && !cb.blend && !cb.alpha_test &&
      (!cb.logic_op || cb.logic_op_mode == GL_COPY) &&
      (!ctx.depth.test || (ctx.depth.func == GL_ALWAYS && !ctx.depth.write_mask)) &&
      !ctx.fog.enabled && (!ctx.stencil.test || stencil_keeps) && cb.draw_buffer != GL_NONE;
  // One colour buffer drawn (_NumColorDrawBuffers == 1: not GL_FRONT_AND_BACK).
  const uint8_t drawn = draw_buffers(ctx);
  if (kind != PixelKind::kColor || !zoom_is_one(ctx) || !no_ops || !std::has_single_bit(drawn))
    return false;
  // Another buffer, or another drawable's (st_CopyPixels: rbRead != rbDraw):
  // no overlap possible.
  if (drawn != read_buffer(ctx) || ctx.read_framebuffer != ctx.draw_buffer) return true;
  // _mesa_regions_overlap on the clipped regions: touching is no overlap.
  const bool overlap = int64_t(sx) < int64_t(dx) + w && int64_t(dx) < int64_t(sx) + w &&
                       int64_t(sy) < int64_t(dy) + h && int64_t(dy) < int64_t(sy) + h;
  return !overlap;
}

// The blit itself: the colour word, or the depth bits or stencil byte of
// the depth/stencil word (PIPE_MASK_Z, PIPE_MASK_S). llvmpipe blits by
// drawing a quad with the blitter's shaders, so an active occlusion query
// counts every pixel written (measured).
void blit(Context& ctx, PixelKind kind, const SourceCopy& src, int dx, int dy) {
  Framebuffer& fb = *ctx.draw_buffer;
  const DrawTarget t = draw_target(ctx);
  const bool z16 = fb.depth_format == DepthFormat::kZ16;
  const DrawColors colors = draw_colors(t);
  uint32_t keep = 0;  // the depth word bits the blit leaves
  if (kind == PixelKind::kDepth) keep = fb.has_stencil() ? 0xffu << fb.stencil_shift() : 0;
  if (kind == PixelKind::kStencil) keep = ~(0xffu << fb.stencil_shift());
  uint64_t written = 0;
  for (int wy = src.ry0; wy < src.ry1; ++wy) {
    const int64_t ty = int64_t(dy) + (wy - src.y);
    const int64_t row = int64_t(fb.height) - 1 - ty;
    if (row < t.y0 || row >= t.y1) continue;
    for (int wx = src.rx0; wx < src.rx1; ++wx) {
      const int64_t tx = int64_t(dx) + (wx - src.x);
      if (tx < t.x0 || tx >= t.x1) continue;
      const size_t k = size_t(wy - src.ry0) * size_t(src.rx1 - src.rx0) + size_t(wx - src.rx0);
      const size_t idx = size_t(row) * size_t(fb.width) + size_t(tx);
      ++written;
      if (kind == PixelKind::kColor) {
        colors.first[idx] = src.color[k];
        if (colors.second) colors.second[idx] = src.color[k];
      }
      else if (z16)
        fb.depth16[idx] = uint16_t(src.depth[k]);
      else
        fb.depth32[idx] = (fb.depth32[idx] & keep) | (src.depth[k] & ~keep);
    }
  }
  if (t.samples_passed) *t.samples_passed += written;
}

}  // namespace

// _mesa_error_check_format_and_type, desktop GL with llvmpipe's extensions:
// first the packed types' formats, then each format's types.
GLenum check_format_and_type(GLenum format, GLenum type) {
  if (format == kDepthStencil && type != kUnsignedInt24_8 && type != kFloat32UnsignedInt24_8Rev)
    return GL_INVALID_ENUM;
  switch (type) {
    case GL_BITMAP:
      if (format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) return GL_INVALID_ENUM;
      break;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
      return format == GL_RGB ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
      return format == GL_RGBA || format == GL_BGRA || format == kAbgrExt ? GL_NO_ERROR
                                                                          : GL_INVALID_OPERATION;
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return format == GL_RGBA || format == GL_BGRA ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case kUnsignedInt24_8:
    case kFloat32UnsignedInt24_8Rev:
      return format == kDepthStencil ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case kUnsignedInt10f11f11fRev:
      return format == GL_RGB ? GL_NO_ERROR : GL_INVALID_OPERATION;
    default: break;
  }
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
      return is_base_type(type) || type == GL_BITMAP ? GL_NO_ERROR : GL_INVALID_ENUM;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA: case GL_DEPTH_COMPONENT: case kRG: case GL_BGR:
      return is_base_type(type) ? GL_NO_ERROR : GL_INVALID_ENUM;
    case GL_RGB:
      return is_base_type(type) || type == kUnsignedInt5999Rev ? GL_NO_ERROR : GL_INVALID_ENUM;
    case GL_RGBA: case GL_BGRA: case kAbgrExt:
      return is_base_type(type) ? GL_NO_ERROR : GL_INVALID_ENUM;
    default: return GL_INVALID_ENUM;
  }
}

std::array<float, 4> client_color(const ClientImage& image, int i, int j) {
  Texel t;
  const ImageLayout l = image_layout(image.unpack, image.width, pixel_bytes(image.format, image.type));
  decode_color(image, image.pixels + l.offset(i, j), t);
  return t.rgba;
}

uint32_t shifted_index(const PixelModeState& pm, uint32_t index) {
  if (pm.index_shift > 0) return (index << (pm.index_shift & 31)) + uint32_t(pm.index_offset);
  if (pm.index_shift < 0) return (index >> (-pm.index_shift & 31)) + uint32_t(pm.index_offset);
  return index + uint32_t(pm.index_offset);
}

std::array<float, 4> client_index_color(const Context& ctx, const ClientImage& image, int i, int j) {
  // Mesa reads the image's width * height indices as one run from its
  // first pixel (extract_uint_indexes over the whole image), so the row
  // padding and GL_UNPACK_ROW_LENGTH are not skipped. Rows shorter than the
  // image's width would take that run past the client's rows: those are
  // read row by row instead.
  const int row_length = image.unpack.row_length > 0 ? image.unpack.row_length : image.width;
  if (row_length >= image.width) {
    i += j * image.width;
    j = 0;
  }
  uint32_t index;
  if (image.type == GL_BITMAP) {
    index = bitmap_bit(image.unpack, image.width, image.pixels, i, j);
  } else {
    const ImageLayout l = image_layout(image.unpack, image.width, pixel_bytes(image.format, image.type));
    index = index_element(image.type, image.pixels + l.offset(i, j), image.unpack.swap_bytes);
  }
  return index_color(ctx.pixel_maps, shifted_index(ctx.pixel_mode, index));
}

size_t client_image_bytes(const ClientImage& image) {
  const ImageLayout l = image_layout(image.unpack, image.width, pixel_bytes(image.format, image.type));
  if (image.width <= 0 || image.height <= 0) return 0;
  return l.offset(image.width, image.height - 1);
}

GLenum check_draw_pixels(const Context& ctx, GLenum format, GLenum type) {
  if (is_integer_format(format)) return GL_INVALID_OPERATION;
  const GLenum err = check_format_and_type(format, type);
  if (err != GL_NO_ERROR) return err;
  if (!buffers_exist(ctx.draw_buffer, kind_of_format(format))) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

namespace {

// The list's copy of a bitmap as _mesa_unpack_image makes it: rows of whole
// bytes, most significant bit first, the skipped bits dropped and the
// padding zero. (Colour-index texture uploads read the copy as one run of
// bits, padding included, so its layout is Mesa's own.)
ClientImage copy_bitmap(const ClientImage& image) {
  ClientImage copy = image;
  const size_t row_bytes = (size_t(image.width) + 7) / 8;
  auto data = std::make_shared<std::vector<uint8_t>>(row_bytes * size_t(image.height), 0);
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i)
      if (bitmap_bit(image.unpack, image.width, image.pixels, i, j))
        (*data)[size_t(j) * row_bytes + size_t(i / 8)] |= uint8_t(0x80u >> (i & 7));
  copy.unpack = PixelStoreState{};
  copy.unpack.alignment = 1;
  copy.owned = data;
  copy.pixels = data->data();
  return copy;
}

}  // namespace

// A 3D image's slices lie an image's rows apart: copied as one tall image
// of the rows they span, which the copy reads back slice by slice with that
// image height.
static ClientImage copy_slices(const ClientImage& image) {
  const int64_t rows = rows_per_image(image.unpack, image.height);
  const int64_t tall_rows = rows * (image.depth - 1) + image.height;
  const int64_t skip = int64_t(image.unpack.skip_rows) + int64_t(image.unpack.skip_images) * rows;
  ClientImage copy = image;
  copy.pixels = nullptr;
  copy.owned.reset();
  if (tall_rows > INT32_MAX || skip > INT32_MAX) return copy;  // as a failed malloc
  ClientImage tall = image;
  tall.height = int(tall_rows);
  tall.depth = 1;
  tall.unpack.skip_rows = int(skip);
  tall.unpack.skip_images = 0;
  copy = copy_client_image(tall);
  copy.height = image.height;
  copy.depth = image.depth;
  copy.unpack.image_height = int(rows);
  return copy;
}

ClientImage copy_client_image(const ClientImage& image) {
  if (image.depth > 1 && image.height > 0 && image.width > 0) return copy_slices(image);
  ClientImage copy = image;
  copy.pixels = nullptr;
  copy.owned.reset();
  if (!image.pixels || image.width <= 0 || image.height <= 0 ||
      is_integer_format(image.format) ||
      check_format_and_type(image.format, image.type) != GL_NO_ERROR)
    return copy;
  const size_t bytes = pixel_bytes(image.format, image.type);
  const size_t row_bytes = image.type == GL_BITMAP ? (size_t(image.width) + 7) / 8
                                                   : size_t(image.width) * bytes;
  if (row_bytes * size_t(image.height) > (size_t(1) << 30)) return copy;  // as a failed malloc
  if (image.type == GL_BITMAP) return copy_bitmap(image);
  // Each row's bytes, packed one after the other; the byte order stays as
  // given.
  const ImageLayout l = image_layout(image.unpack, image.width, bytes);
  auto data = std::make_shared<std::vector<uint8_t>>(row_bytes * size_t(image.height));
  for (int j = 0; j < image.height; ++j)
    std::memcpy(data->data() + size_t(j) * row_bytes, image.pixels + l.offset(0, j), row_bytes);
  copy.unpack = PixelStoreState{};
  copy.unpack.alignment = 1;
  copy.unpack.swap_bytes = image.unpack.swap_bytes;
  copy.owned = data;
  copy.pixels = data->data();
  return copy;
}

GLenum draw_pixels(Context& ctx, const ClientImage& image) {
  if (!ctx.current.raster_pos_valid) return GL_NO_ERROR;
  // Selection draws nothing (GL 1.x appendix B, corollary 6); feedback gives
  // the raster position, whatever the size.
  if (ctx.render_mode != GL_RENDER) {
    if (ctx.render_mode == GL_FEEDBACK) tnl::feedback_raster_position(ctx, GL_DRAW_PIXEL_TOKEN);
    return GL_NO_ERROR;
  }
  if (image.width == 0 || image.height == 0 || !ctx.draw_buffer) return GL_NO_ERROR;
  flush_bitmap_cache(ctx);  // st_DrawPixels
  ctx.validate();
  const DrawTarget target = draw_target(ctx);
  ClientImage im = image;
  int x, y;
  raster_window_pos(ctx, x, y);
  if (zoom_is_one(ctx) && !clip_to_target(target, x, y, im.width, im.height, im.unpack))
    return GL_NO_ERROR;
  // clamp_size: a wider image keeps its row length.
  if (im.width > kMaxTextureSize) {
    if (im.unpack.row_length == 0) im.unpack.row_length = im.width;
    im.width = kMaxTextureSize;
  }
  im.height = std::min(im.height, kMaxTextureSize);
  if (!im.pixels) return GL_OUT_OF_MEMORY;  // make_texture finds no image
  const PixelKind kind = kind_of_format(im.format);
  const std::vector<QuadPiece> pieces = quad(ctx, target, x, y, im.width, im.height, false);
  const FragmentSource f = fragment_source(ctx, kind, im.format, ctx.current.raster_color);
  draw_quad(pixel_key(ctx, kind), target, pieces, im.width, im.height, f, ctx.derived.fused_mul_add,
            [&](int i, int j) { return client_texel(ctx, im, i, j); });
  return GL_NO_ERROR;
}

GLenum copy_pixels(Context& ctx, int x, int y, int width, int height, GLenum type) {
  PixelKind kind;
  switch (type) {
    case GL_COLOR: kind = PixelKind::kColor; break;
    case GL_DEPTH: kind = PixelKind::kDepth; break;
    case GL_STENCIL: kind = PixelKind::kStencil; break;
    case kDepthStencil: kind = PixelKind::kDepthStencil; break;
    default: return GL_INVALID_ENUM;
  }
  Framebuffer* fb = ctx.read_framebuffer;  // the source; draw_target is the destination
  if (!fb) return GL_INVALID_OPERATION;
  if (kind == PixelKind::kColor ? ctx.pixel_mode.read_buffer == GL_NONE
                                : !buffers_exist(fb, kind))
    return GL_INVALID_OPERATION;
  if (!ctx.current.raster_pos_valid || width == 0 || height == 0) return GL_NO_ERROR;
  if (ctx.render_mode != GL_RENDER) {
    if (ctx.render_mode == GL_FEEDBACK) tnl::feedback_raster_position(ctx, GL_COPY_PIXEL_TOKEN);
    return GL_NO_ERROR;
  }
  flush_bitmap_cache(ctx);  // st_CopyPixels
  ctx.validate();
  int dx, dy;
  raster_window_pos(ctx, dx, dy);
  const uint32_t* color = kind == PixelKind::kColor ? fb->pixels(read_buffer(ctx)) : nullptr;
  const SourceCopy src = read_source(*fb, color, x, y, width, height);
  if (src.rx0 >= src.rx1 || src.ry0 >= src.ry1) return GL_NO_ERROR;  // all outside
  if (kind != PixelKind::kDepthStencil &&
      copy_is_blit(ctx, kind, src.rx0, src.ry0, dx + (src.rx0 - x), dy + (src.ry0 - y),
                   src.rx1 - src.rx0, src.ry1 - src.ry0)) {
    blit(ctx, kind, src, dx, dy);
    return GL_NO_ERROR;
  }
  // The temporary texture cannot be that large: nothing is drawn.
  if (width > kMaxTextureSize || height > kMaxTextureSize) return GL_NO_ERROR;
  const DrawTarget target = draw_target(ctx);
  const std::vector<QuadPiece> pieces = quad(ctx, target, dx, dy, width, height, true);
  const FragmentSource f = fragment_source(ctx, kind, GL_RGBA, ctx.current.color);
  draw_quad(pixel_key(ctx, kind), target, pieces, width, height, f, ctx.derived.fused_mul_add,
            [&](int i, int j) { return src.texel(*fb, kind, i, j); });
  return GL_NO_ERROR;
}

}  // namespace fgl::raster
