#include "tnl/pipeline.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "numerics/numerics.h"
#include "raster/bin.h"
#include "raster/bitmap.h"
#include "raster/draw_target.h"
#include "raster/rasterizer.h"
#include "state/shared.h"
#include "tnl/assembly.h"
#include "tnl/clip.h"
#include "tnl/feedback.h"
#include "tnl/lighting.h"
#include "tnl/primitive.h"
#include "tnl/segments.h"
#include "tnl/vertex.h"

namespace fgl::tnl {

namespace {

using numerics::mul_add;

// generate_clipmask's user planes: a multiply, then fmuladd for y, z, w;
// unordered, so a NaN distance clips.
template <bool kFused>
FGL_ALWAYS_INLINE uint32_t user_clipmask(const DerivedState& d, const Vec4& c) {
  uint32_t mask = 0;
  for (uint32_t m = d.user_clip_mask; m; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const Vec4& p = d.user_clip_plane[size_t(i)];
    float sum = p[0] * c[0];
    sum = mul_add<kFused>(p[1], c[1], sum);
    sum = mul_add<kFused>(p[2], c[2], sum);
    sum = mul_add<kFused>(p[3], c[3], sum);
    if (!(sum >= 0.0f)) mask |= 1u << (kNumFrustumPlanes + i);
  }
  return mask;
}

// draw_llvm.c generate_viewport: w' = 1/w (a true division), then
// fmuladd(x*w', scale, translate).
template <bool kFused>
FGL_ALWAYS_INLINE void viewport_map(const Vec4& clip, const Viewport& vp, raster::RasterVertex& win) {
  const float oow = 1.0f / clip[3];
  win.x = mul_add<kFused>(clip[0] * oow, vp.scale[0], vp.translate[0]);
  win.y = mul_add<kFused>(clip[1] * oow, vp.scale[1], vp.translate[1]);
  win.z = mul_add<kFused>(clip[2] * oow, vp.scale[2], vp.translate[2]);
  win.oow = oow;
}

// The draw module's clamp_vertex_color (draw_llvm.c do_clamp_vertex_color):
// lp_build_clamp, min(x, 1) then max(x, 0) on SSE's minps/maxps, which
// return their second operand for a NaN: a NaN output becomes 1.
void clamp_vertex_color(const Vec4& in, std::array<float, 4>& out) {
  numerics::clamp01_nan_to_one4(in.data(), out.data());
}

// Mesa's CLAMP on the CPU (the constant colour of a draw without a colour
// array): a NaN becomes 0.
void clamp_color(const Vec4& in, std::array<float, 4>& out) {
  for (int c = 0; c < 4; ++c) out[size_t(c)] = numerics::clamp01(in[size_t(c)]);
}

// get_eye_position_z: the eye z the fog coordinate and the point size use.
// It reuses the eye position when lighting computed it (MUL/MAD chain);
// otherwise it is one DP4 with the modelview's third row.
struct EyeZ {
  bool eye_position_computed = false;
  const Mat4* modelview = nullptr;

  float operator()(const Vec4& position) const {
    if (eye_position_computed) return transform_point(*modelview, position.data())[2];
    const float* m = modelview->m.data();
    // fdot4 summed from the last component (nir_lower_alu_width.c).
    return ((position[3] * m[14] + position[2] * m[10]) + position[1] * m[6]) + position[0] * m[2];
  }
};

EyeZ eye_z_setup(const Context& ctx, const LightingSetup& lighting) {
  return {lighting.enabled && lighting.needs_eye_position, &ctx.modelview.top().m};
}

// The fog coordinate the fixed-function vertex program writes (build_fog):
// |eye z| by default (GL_EYE_PLANE_ABSOLUTE_NV), the signed eye z
// (GL_EYE_PLANE), the eye distance (GL_EYE_RADIAL_NV), or the vertex's
// |glFogCoord| (GL_FOG_COORD; the current one when it is no attribute).
enum class FogDistance { kNone, kPlaneAbsolute, kPlane, kRadial, kFromAttribute };

struct FogCoordinate {
  FogDistance distance = FogDistance::kNone;
  EyeZ eye_z;
};

FogCoordinate fog_coordinate_setup(const Context& ctx, const LightingSetup& lighting) {
  FogCoordinate f;
  if (!ctx.fog.enabled) return f;
  f.eye_z = eye_z_setup(ctx, lighting);
  if (ctx.fog.coordinate_source != GL_FRAGMENT_DEPTH)
    f.distance = FogDistance::kFromAttribute;
  else if (ctx.fog.distance_mode == GL_EYE_RADIAL_NV)
    f.distance = FogDistance::kRadial;
  else if (ctx.fog.distance_mode == GL_EYE_PLANE)
    f.distance = FogDistance::kPlane;
  else
    f.distance = FogDistance::kPlaneAbsolute;
  return f;
}

float fog_coordinate(const FogCoordinate& f, const Vec4& position, float fog_coord) {
  switch (f.distance) {
    case FogDistance::kRadial: {
      // DP3, RSQ, RCP: frcp(frsq(x)) folds to fsqrt(|x|).
      const Vec4 eye = transform_point(*f.eye_z.modelview, position.data());
      return std::sqrt(std::fabs(numerics::dot3_reversed(eye.data(), eye.data())));
    }
    case FogDistance::kPlane: return f.eye_z(position);
    case FogDistance::kPlaneAbsolute: return std::fabs(f.eye_z(position));
    case FogDistance::kFromAttribute: return std::fabs(fog_coord);
    default: return 0.0f;
  }
}

// build_atten_pointsize: size / sqrt(p1 + d * (p2 + d * p3)) with d = |eye z|
// (MADs split, RSQ as 1/sqrt), then clamped to STATE_POINT_SIZE_CLAMPED's
// min and max (MAX, then MIN). Only with GL_POINT_DISTANCE_ATTENUATION.
struct PointAttenuation {
  bool enabled = false;
  EyeZ eye_z;
  Vec3 factors{};
  float size = 1.0f, min_size = 0.0f, max_size = 0.0f;
};

PointAttenuation point_attenuation_setup(const Context& ctx, const LightingSetup& lighting) {
  PointAttenuation a;
  const PointState& p = ctx.point;
  if (!p.attenuated()) return a;
  a.enabled = true;
  a.eye_z = eye_z_setup(ctx, lighting);
  a.factors = p.attenuation;
  a.size = p.size;
  // STATE_POINT_SIZE_CLAMPED: the limits within the implementation's.
  a.min_size = p.min_size >= kMinPointSize ? p.min_size : kMinPointSize;
  a.max_size = p.max_size <= kMaxPointSize ? p.max_size : kMaxPointSize;
  return a;
}

// TGSI MAX/MIN as gallivm builds them: a NaN operand gives the other one.
float max_nan_other(float a, float b) { return a != a ? b : (b != b ? a : (a > b ? a : b)); }
float min_nan_other(float a, float b) { return a != a ? b : (b != b ? a : (a < b ? a : b)); }

float attenuated_point_size(const PointAttenuation& a, const Vec4& position) {
  const float d = std::fabs(a.eye_z(position));
  float f = d * a.factors[2] + a.factors[1];
  f = d * f + a.factors[0];
  const float size = numerics::rsq(f) * a.size;
  return min_nan_other(max_nan_other(size, a.min_size), a.max_size);
}

// The lit colours of a vertex, clamped into its window vertex.
void store_lit(const LightingSetup& lighting, const LitColors& lit, ClipVertex& v) {
  clamp_vertex_color(lit.front0, v.win.color);
  clamp_vertex_color(lit.front1, v.win.spec);
  if (!lighting.two_side) return;  // back colours are read only then
  clamp_vertex_color(lit.back0, v.back_color);
  clamp_vertex_color(lit.back1, v.back_spec);
}

// Vertices first .. first + count - 1 of the batch.
struct VertexRange {
  size_t first, count;
};

// Lights the range's vertices: kLanes at a time where that many consecutive
// ones share a material (their colours may differ under GL_COLOR_MATERIAL),
// one at a time otherwise. The results are the same.
template <size_t kLanes>
void light_batch(const LightingSetup& lighting, const VertexBatch& batch, VertexRange r,
                 ClipVertex* out) {
  MaterialCache material;
  auto products = [&](size_t i) -> const MaterialProducts& {
    return material.get(lighting, batch.materials[batch.material_index[i]], batch.color[i]);
  };
  auto light_one = [&](size_t i) {
    LitColors lit;
    lighting.light_vertex(lighting, batch.position[i], batch.normal[i], products(i), lit);
    store_lit(lighting, lit, out[i - r.first]);
  };
  size_t i = r.first;
  const size_t end = r.first + r.count;
  if (lighting.light_vertices) {
    const bool tracking = lighting.color_material_bits != 0;
    for (; i + kLanes <= end; i += kLanes) {
      const uint32_t* index = &batch.material_index[i];
      if (!std::all_of(index + 1, index + kLanes, [&](uint32_t m) { return m == index[0]; })) {
        for (size_t j = i; j < i + kLanes; ++j) light_one(j);
        continue;
      }
      lighting.light_vertices(lighting, &batch.position[i], &batch.normal[i],
                              tracking ? nullptr : &products(i), batch.materials[index[0]],
                              &batch.color[i], &out[i - r.first]);
    }
  }
  for (; i < end; ++i) light_one(i);
}

// light_batch in the lane count of the setup's kernel (8 or 16).
void light_batch(const LightingSetup& lighting, const VertexBatch& batch, VertexRange r,
                 ClipVertex* out) {
  if (lighting.lanes == 16)
    light_batch<16>(lighting, batch, r, out);
  else
    light_batch<8>(lighting, batch, r, out);
}

// A minification filter as the state tracker splits it (st_atom_sampler.c
// gl_filter_to_img_filter, gl_filter_to_mip_filter).
GLenum image_filter(GLenum filter) {
  return filter == GL_LINEAR || filter == GL_LINEAR_MIPMAP_NEAREST ||
                 filter == GL_LINEAR_MIPMAP_LINEAR
             ? GL_LINEAR
             : GL_NEAREST;
}

GLenum mip_filter(GLenum filter) {
  switch (filter) {
    case GL_NEAREST_MIPMAP_NEAREST: case GL_LINEAR_MIPMAP_NEAREST: return GL_NEAREST;
    case GL_NEAREST_MIPMAP_LINEAR: case GL_LINEAR_MIPMAP_LINEAR: return GL_LINEAR;
    default: return GL_NONE;
  }
}

bool simple_wrap(GLenum wrap) { return wrap == GL_REPEAT || wrap == GL_CLAMP_TO_EDGE; }

// The border colour as the sampler gets it: st_translate_color for the
// base format when it is not all zero, then llvmpipe's clamp to [0, 1]
// for unorm formats (lp_build_clamp_border_color).
std::array<float, 4> border_color(const std::array<float, 4>& given, GLenum base_format) {
  std::array<float, 4> c = given;
  if (c != std::array<float, 4>{}) {
    switch (base_format) {
      case GL_RGB: c[3] = 1.0f; break;
      case GL_ALPHA: c[0] = c[1] = c[2] = 0.0f; break;
      case GL_LUMINANCE: c[1] = c[2] = c[0]; c[3] = 1.0f; break;
      case GL_LUMINANCE_ALPHA: c[1] = c[2] = c[0]; break;
      case GL_INTENSITY: c[1] = c[2] = c[3] = c[0]; break;
      default: break;
    }
  }
  numerics::clamp01_nan_to_one4(c.data(), c.data());  // lp_build_clamp: min, then max
  return c;
}

// One unit's sampler and environment for texture `t`.
// util_quantize_lod_bias: clamped to [-16, 16], rounded to 1/256.
float quantize_lod_bias(float lod) {
  lod = lod < -16.0f ? -16.0f : (lod > 16.0f ? 16.0f : lod);
  return std::round(lod * 256.0f) / 256.0f;
}

void make_sampler(const TextureObject* t, const TextureUnitState& u, raster::TextureSampler& s) {
  const int base = t->params.base_level;
  const TextureImage& img = t->images[size_t(base)];
  s.last_level = texture_last_level(*t) - base;
  for (int i = 0; i <= s.last_level; ++i) {
    const TextureImage& level = t->images[size_t(base + i)];
    s.level[size_t(i)] = {level.texels.data(), level.width, level.height, level.depth};
  }
  s.dims = texture_dimensions(t->target);
  s.min_filter = image_filter(t->params.min_filter);
  s.mip_filter = mip_filter(t->params.min_filter);
  s.mag_filter = t->params.mag_filter;
  s.wrap_s = t->params.wrap_s;
  s.wrap_t = t->params.wrap_t;
  s.wrap_r = t->params.wrap_r;
  // lp_build_sample_soa_code: every wrap mode the target reads must be simple.
  s.soa = !simple_wrap(s.wrap_s) || (s.dims >= 2 && !simple_wrap(s.wrap_t)) ||
          (s.dims == 3 && !simple_wrap(s.wrap_r));
  s.border = border_color(t->params.border_color, img.base_format);
  // A depth texture: the SoA path always (no 8-bit unorm format), and
  // the environment sees its depth mode as the base format (texstate.c).
  const TextureFormat* format = image_format(img);
  s.depth_bits = is_depth_base(img.base_format) && format ? format->depth : 0;
  s.depth_float = s.depth_bits && format->depth_float;
  s.shadow = s.depth_bits && t->params.compare_mode == GL_COMPARE_R_TO_TEXTURE;
  s.compare_func = t->params.compare_func;
  s.depth_mode = t->params.depth_mode;
  if (s.depth_bits) s.soa = true;
  s.env_mode = u.env_mode;
  // calculate_derived_texenv treats GL_RED as GL_RGB in every mode.
  const GLenum depth_base = s.depth_mode == GL_RED ? GL_RGB : s.depth_mode;
  s.base_format = s.depth_bits ? depth_base : img.base_format;
  s.env_color = u.env_color;
  // st_convert_sampler / lp_sampler_static_sampler_state: min_lod is kept
  // non-negative; the flags only matter when a level of detail is computed.
  s.min_lod = std::fmax(t->params.min_lod, 0.0f);
  s.max_lod = t->params.max_lod;
  // st_convert_sampler: the object's bias plus the unit's, each quantized
  // as Mesa stores them (util_quantize_lod_bias).
  s.lod_bias = quantize_lod_bias(t->params.lod_bias) + quantize_lod_bias(u.lod_bias);
  const bool lod = s.mip_filter != GL_NONE || s.min_filter != s.mag_filter;
  s.min_max_lod_equal = lod && s.min_lod == s.max_lod;
  s.apply_min_lod = lod && !s.min_max_lod_equal && s.min_lod > 0.0f;
  s.apply_max_lod = lod && !s.min_max_lod_equal && s.max_lod < 15.0f;
  s.combine = {u.combine_rgb,  u.combine_alpha, u.source_rgb, u.source_alpha,
               u.operand_rgb,  u.operand_alpha, u.rgb_scale,  u.alpha_scale};
}

}  // namespace

const raster::TextureUnits* texture_samplers(const Context& ctx) {
  raster::TextureUnits& units = ctx.texture_samplers;
  units.enabled = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(ctx.texcoord_units >> u & 1u)) continue;  // not enabled
    const TextureObject* t = current_texture(ctx, u);
    if (!t) continue;
    make_sampler(t, ctx.texture.unit[size_t(u)], units.unit[size_t(u)]);
    units.enabled |= 1u << u;
  }
  return units.enabled ? &units : nullptr;
}

namespace {

// build_texture_transform's texgen: each enabled coordinate the DP4 of the
// object or eye position with its plane, summed as llvmpipe's lowered
// fdot4 sums, x*x' + (y*y' + (z*z' + w*w')), nothing fused. The eye
// position is the modelview's MUL/MAD chain (get_eye_position).
float texgen_dot(const Vec4& v, const std::array<float, 4>& p) {
  return v[0] * p[0] + (v[1] * p[1] + (v[2] * p[2] + v[3] * p[3]));
}

// fdot3 summed from the last component, as the lighting's.
float dot3_reversed(const Vec4& a, const Vec4& b) {
  return (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0];
}

// build_sphere_texgen: u = normalize(eye), r = u - 2(n.u)n,
// m = rsq(r + (0,0,1))^2 / 2, s,t = r * m + 1/2, the normal transformed
// as get_transformed_normal does in eye space (STATE_MODELVIEW_MATRIX_INVTRANS
// rows, then GL_NORMALIZE or GL_RESCALE_NORMAL).
Vec4 sphere_map(const Context& ctx, const Vec4& eye, const Vec3& n) {
  const float* inv = ctx.modelview.top().inv.m.data();
  Vec4 nt{0.0f, 0.0f, 0.0f, 0.0f};
  for (int r = 0; r < 3; ++r)
    nt[size_t(r)] = (n[2] * inv[4 * r + 2] + n[1] * inv[4 * r + 1]) + n[0] * inv[4 * r];
  auto scale = [](Vec4 v, float k) {
    for (float& c : v) c = c * k;
    return v;
  };
  if (ctx.transform.normalize) {
    nt = scale(nt, numerics::rsq(dot3_reversed(nt, nt)));
  } else if (ctx.transform.rescale_normal) {
    nt = scale(nt, normal_scale(ctx.modelview.top(), true));
  }
  const Vec4 u = scale(eye, numerics::rsq(dot3_reversed(eye, eye)));
  float d = dot3_reversed(nt, u);
  d = d + d;
  Vec4 r;
  for (size_t c = 0; c < 4; ++c) r[c] = -d * nt[c] + u[c];
  const Vec4 r1{r[0], r[1], r[2] + 1.0f, r[3]};
  const float inv_m = numerics::rsq(dot3_reversed(r1, r1)) * 0.5f;
  return {r[0] * inv_m + 0.5f, r[1] * inv_m + 0.5f, 0.0f, 0.0f};
}

Vec4 generate_texcoord(const Context& ctx, const TextureUnitState& u, const Vec4& object,
                       const Vec3& normal, Vec4 t) {
  bool have_eye = false;
  Vec4 eye{};
  auto eye_position = [&]() -> const Vec4& {
    if (!have_eye) eye = transform_point(ctx.modelview.top().m, object.data());
    have_eye = true;
    return eye;
  };
  bool have_sphere = false;
  Vec4 sphere{};
  for (size_t j = 0; j < 4; ++j) {
    const TexGen& g = u.gen[j];
    if (!g.enabled) continue;
    if (g.mode == GL_OBJECT_LINEAR) {
      t[j] = texgen_dot(object, g.object_plane);
    } else if (g.mode == GL_EYE_LINEAR) {
      t[j] = texgen_dot(eye_position(), g.eye_plane);
    } else if (g.mode == GL_SPHERE_MAP && j < 2) {
      if (!have_sphere) sphere = sphere_map(ctx, eye_position(), normal);
      have_sphere = true;
      t[j] = sphere[j];
    }
  }
  return t;
}

// What the vertex stage does to each kept unit's texture coordinate
// (build_texture_transform), decided once per draw: texgen and the texture
// matrix of a unit that samples, as a MUL/MAD chain like the position.
struct TexCoordSetup {
  uint32_t per_vertex = 0;  // the batch kept the unit's coordinates (else the current one)
  uint32_t texgen = 0, texture_matrix = 0;
};

TexCoordSetup texcoord_setup(const Context& ctx) {
  TexCoordSetup t;
  const VertexBatch& batch = ctx.batch;
  raster::for_each_unit(ctx.texcoord_units, [&](size_t u) {
    if (batch.texcoord[u].size() == batch.size()) t.per_vertex |= 1u << u;
    if (!current_texture(ctx, int(u))) return;
    if (ctx.texture.unit[u].any_texgen()) t.texgen |= 1u << u;
    if (ctx.derived.texture_matrix >> u & 1u) t.texture_matrix |= 1u << u;
  });
  return t;
}

void transform_texcoords(const Context& ctx, const TexCoordSetup& setup, size_t i,
                         raster::TexCoordSet& out) {
  const VertexBatch& batch = ctx.batch;
  raster::for_each_unit(ctx.texcoord_units, [&](size_t u) {
    const uint32_t bit = 1u << u;
    const Vec4& t = setup.per_vertex & bit ? batch.texcoord[u][i] : ctx.current.texcoord[u];
    const Vec4 g = setup.texgen & bit ? generate_texcoord(ctx, ctx.texture.unit[u], batch.position[i],
                                                           batch.normal[i], t)
                                      : t;
    const Vec4 tt = setup.texture_matrix & bit ? transform_point(ctx.texture_matrix[u].top().m, g.data())
                                               : g;
    out[u] = {tt[0], tt[1], tt[2], tt[3]};
  });
}

// The vertex stage: position, clip test, viewport map, then the colour,
// lit or passed through. Colours are clamped here (clamp_vertex_color).
// The range's vertices go to out[0 .. r.count) (and their texture
// coordinates to tex_out[0 .. r.count)).
template <bool kFused>
FGL_ALWAYS_INLINE void run_vertex_stage(const Context& ctx, const LightingSetup& lighting,
                                        VertexRange r, const Viewport& vp, ClipVertex* out,
                                        raster::TexCoordSet* tex_out) {
  const VertexBatch& batch = ctx.batch;
  const Mat4& mvp = ctx.derived.mvp;
  const FogCoordinate fog = fog_coordinate_setup(ctx, lighting);
  const PointAttenuation point = point_attenuation_setup(ctx, lighting);
  const TexCoordSetup texcoords = texcoord_setup(ctx);
  for (size_t i = r.first; i < r.first + r.count; ++i) {
    ClipVertex& v = out[i - r.first];
    raster::TexCoordSet* tex = tex_out ? &tex_out[i - r.first] : nullptr;
    // ((x*c0 + y*c1) + z*c2) + w*c3 with the MVP's columns: the fixed-function
    // program's MUL/MAD chain with MAD split (ffvertex_prog.c, lower_ffma32).
    v.clip = transform_point(mvp, batch.position[i].data());
    v.clipmask = compute_clipmask(v.clip) | user_clipmask<kFused>(ctx.derived, v.clip);
    v.edge = !batch.edge_varying || batch.edge[i];
    v.win.fog = fog.distance == FogDistance::kNone
                    ? 0.0f
                    : fog_coordinate(fog, batch.position[i],
                                     batch.fog_coord_at(i, ctx.current.fog_coord));
    if (point.enabled) v.win.point_size = attenuated_point_size(point, batch.position[i]);
    v.win.texcoords = tex;
    if (tex) transform_texcoords(ctx, texcoords, i, *tex);
    viewport_map<kFused>(v.clip, vp, v.win);
    if (lighting.enabled) continue;  // light_batch, below
    clamp_vertex_color(batch.color[i], v.win.color);
    // GL_COLOR_SUM's secondary colour, passed through when it is an
    // attribute of the draw (otherwise the key holds it as a constant).
    if (batch.secondary_color_varying) clamp_vertex_color(batch.secondary_color[i], v.win.spec);
  }
  if (lighting.enabled) light_batch(lighting, batch, r, out);
}

// The vertex stage's entry points (FGL_FMA_KERNEL: the fused one is compiled
// for FMA).
FGL_FMA_KERNEL void run_vertex_stage_fused(const Context& ctx, const LightingSetup& lighting,
                                           VertexRange r, const Viewport& vp, ClipVertex* out,
                                           raster::TexCoordSet* tex_out) {
  run_vertex_stage<true>(ctx, lighting, r, vp, out, tex_out);
}

void run_vertex_stage_unfused(const Context& ctx, const LightingSetup& lighting, VertexRange r,
                              const Viewport& vp, ClipVertex* out, raster::TexCoordSet* tex_out) {
  run_vertex_stage<false>(ctx, lighting, r, vp, out, tex_out);
}

// The vertex stage of one draw, run on all of its vertices at once or, for
// a long linear draw of triangles, one segment at a time (draw_pt's middle
// end shades each segment on its own): a segment's vertices then stay in
// the cache from the vertex stage to setup. A vertex's results do not
// depend on which run computed them.
class VertexStage {
 public:
  // `slots`: the most vertices one pass holds.
  VertexStage(Context& ctx, const LightingSetup& lighting, const Viewport& vp, size_t slots)
      : ctx_(ctx), lighting_(lighting), vp_(vp), processed_(clip_vertices(ctx)) {
    if (processed_.size() < slots) processed_.resize(slots);
    // The kept texture coordinates, out of line (RasterVertex::texcoords).
    if (ctx.texcoord_units) {
      std::vector<raster::TexCoordSet>& kept = ctx.scratch.vertex_texcoords;
      if (kept.size() < slots) kept.resize(slots);
      texcoords_ = kept.data();
    }
  }

  // Shades the vertices first .. first + count - 1 into processed()[at ..].
  void run(size_t first, size_t count, size_t at) {
    raster::TexCoordSet* tex = texcoords_ ? texcoords_ + at : nullptr;
    if (ctx_.derived.fused_mul_add)
      run_vertex_stage_fused(ctx_, lighting_, {first, count}, vp_, processed_.data() + at, tex);
    else
      run_vertex_stage_unfused(ctx_, lighting_, {first, count}, vp_, processed_.data() + at, tex);
  }
  const std::vector<ClipVertex>& processed() const { return processed_; }

 private:
  static std::vector<ClipVertex>& clip_vertices(Context& ctx) {
    std::shared_ptr<void>& kept = ctx.scratch.clip_vertices;
    if (!kept) kept = std::make_shared<std::vector<ClipVertex>>();
    return *static_cast<std::vector<ClipVertex>*>(kept.get());
  }

  Context& ctx_;
  const LightingSetup& lighting_;
  const Viewport& vp_;
  std::vector<ClipVertex>& processed_;
  raster::TexCoordSet* texcoords_ = nullptr;
};

// glPolygonOffset's units in window z: units * mrd * 2 in double
// (util_get_depth_format_mrd: 1 / (2^bits - 1), 24 bits without a depth
// buffer), as llvmpipe's setup and the draw module's offset stage take it.
float offset_units_in_depth(const Context& ctx, float units) {
  const int bits = ctx.draw_buffer && ctx.draw_buffer->depth_bits() == 16 ? 16 : 24;
  const double mrd = 1.0 / double((1u << bits) - 1);
  return float(double(units) * mrd * 2.0);
}

raster::RasterKey make_raster_key(const Context& ctx, const LightingSetup& lighting,
                                  bool color_varying) {
  raster::RasterKey key = fragment_key(ctx);
  key.affine = numerics::precision() == numerics::Precision::kFast;
  key.flat = ctx.lighting.shade_model == GL_FLAT;
  if (!lighting.enabled && !color_varying) {
    key.constant_color = true;
    key.flat = true;
    clamp_color(vertex_color(ctx), key.constant_rgba);  // STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED
  }
  // texenv_doing_secondary_color: the lit secondary colour, or GL_COLOR_SUM's.
  key.separate_specular = (lighting.enabled && lighting.separate_specular) || ctx.fog.color_sum;
  if (!lighting.enabled && !ctx.batch.secondary_color_varying) use_constant_secondary_color(ctx, key);
  const PolygonState& poly = ctx.polygon;
  key.polygon_offset = (poly.offset_fill || poly.offset_line || poly.offset_point) &&
                       (poly.offset_factor != 0.0f || poly.offset_units != 0.0f);
  if (key.polygon_offset) {
    key.offset_units = offset_units_in_depth(ctx, poly.offset_units);
    key.offset_scale = poly.offset_factor;
  }
  // st_atom_rasterizer.c: front_ccw = (FrontFace == GL_CCW), flipped only
  // for y-bottom (FBO) surfaces; OSMesa's is a y-top window-system one, where
  // the y-flipped viewport already turns GL's winding into llvmpipe's.
  key.ccw_is_front = ctx.polygon.front_face == GL_CCW;
  if (ctx.render_mode == GL_RENDER && ctx.texcoord_units) key.texture = texture_samplers(ctx);
  if (ctx.polygon.cull) {
    key.draw_front = ctx.polygon.cull_face == GL_BACK;
    key.draw_back = ctx.polygon.cull_face == GL_FRONT;
  }
  return key;
}

// The vertices of one draw in primitive order: the vertex stage's output,
// through the element list of an indexed draw, whose repeated indices were
// transformed and lit once (as the draw module's vertex cache does; a
// vertex's results do not depend on how often it is used).
struct DrawVertices {
  const std::vector<ClipVertex>& processed;
  const uint32_t* elements;  // nullptr: the i-th processed vertex is the i-th
  size_t count;
  const ClipVertex& operator[](size_t i) const { return processed[elements ? elements[i] : i]; }
  size_t size() const { return count; }
};

// The float determinant of the draw module's cull stage (draw_pipe_cull.c),
// on window positions: e = v0 - v2, f = v1 - v2, det = ex*fy - ey*fx.
float draw_determinant(const raster::RasterVertex& v0, const raster::RasterVertex& v1,
                       const raster::RasterVertex& v2) {
  const float ex = v0.x - v2.x, ey = v0.y - v2.y;
  const float fx = v1.x - v2.x, fy = v1.y - v2.y;
  return ex * fy - ey * fx;
}

// The cull stage runs on the clipped triangles whenever a primitive takes
// the pipeline path; it can disagree with llvmpipe's fixed-point area on
// slivers.
bool draw_cull_rejects(const raster::RasterKey& key, float det) {
  if (det == 0.0f) return !key.draw_back;  // zero area counts as back-facing
  const bool ccw = det < 0.0f;
  const bool front = ccw == key.ccw_is_front;
  return front ? !key.draw_front : !key.draw_back;
}

// Mesa's CLAMP (util/macros.h), as st_atom_rasterizer.c applies it to the
// line width and point size: a NaN becomes the minimum.
float clamp_size(float size, float lo, float hi) { return size > lo ? (size > hi ? hi : size) : lo; }

// The size of points without attenuation (the rasterizer state's).
float point_size(const PointState& p) { return clamp_size(p.size, p.min_size, p.max_size); }

// The draw module's wide point threshold: points whose rasterizer size is
// above it take its wide point stage. llvmpipe sets 10000 (lp_context.c);
// st_get_draw_context sets 1000 for selection and feedback.
constexpr float kWidePointThreshold = 10000.0f;
constexpr float kFeedbackWidePointThreshold = 1000.0f;

// Whether the points of a draw are wide. The threshold is tested on the
// rasterizer's size, which st_atom_rasterizer.c clamps to [min, max] only
// when the vertex program writes no size: with attenuation it is the plain
// glPointSize, however small the vertices' own sizes are.
bool wide_points(const PointState& p, GLenum render_mode) {
  const float rasterizer_size = p.attenuated() ? p.size : point_size(p);
  return rasterizer_size >
         (render_mode == GL_RENDER ? kWidePointThreshold : kFeedbackWidePointThreshold);
}

// Where the primitives at the end of the pipeline go: the rasterizer, or,
// under glRenderMode(GL_SELECT) and GL_FEEDBACK, Mesa's selection and
// feedback stages (st_cb_feedback.c), which replace the rasterize stage of
// the same pipeline.
class PrimitiveOutput {
 public:
  PrimitiveOutput(Context& ctx, const raster::DrawTarget& target)
      : ctx_(ctx), target_(target), mode_(ctx.render_mode),
        wide_points_(wide_points(ctx.point, ctx.render_mode)), bin_(bin_storage(ctx), target) {}

  bool rendering() const { return mode_ == GL_RENDER; }

  // A filled triangle of a key that lives until flush(): binned for the
  // tile-by-tile fill when large (raster/bin.h).
  void binned_triangle(const raster::RasterKey& key, const raster::RasterVertex& a,
                       const raster::RasterVertex& b, const raster::RasterVertex& c) {
    if (rendering()) return bin_.triangle(key, a, b, c);
    triangle(key, a, b, c);
  }

  // Draws the binned triangles; every other primitive does it first.
  void flush() { bin_.flush(); }

  void triangle(const raster::RasterKey& key, const raster::RasterVertex& a,
                const raster::RasterVertex& b, const raster::RasterVertex& c) {
    flush();
    if (rendering()) return raster::draw_triangle(key, target_, a, b, c);
    if (mode_ == GL_SELECT) return select(a), select(b), select(c);
    feedback_token(ctx_, float(GL_POLYGON_TOKEN));
    feedback_token(ctx_, 3.0f);
    feedback(a), feedback(b), feedback(c);
  }

  void line(const raster::RasterKey& key, const raster::RasterVertex& p,
            const raster::RasterVertex& q, float width) {
    flush();
    if (rendering()) return raster::draw_line(key, target_, p, q, width);
    if (mode_ == GL_SELECT) return select(p), select(q);
    FeedbackState& f = ctx_.feedback;
    feedback_token(ctx_, float(f.line_reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    f.line_reset = false;
    feedback(p), feedback(q);
  }

  // A point of the rasterizer's size or its own (attenuation).
  void point(const raster::RasterKey& key, const raster::RasterVertex& v, float size) {
    flush();
    if (wide_points_) return wide_point(key, v, size);
    if (rendering()) return raster::draw_point(key, target_, v, size);
    if (mode_ == GL_SELECT) return select(v);
    feedback_token(ctx_, float(GL_POINT_TOKEN));
    feedback(v);
  }

  // reset_stipple_counter, which only the unfilled stage calls in Mesa's
  // feedback pipeline: a polygon outline starts (GL_LINE_RESET_TOKEN next).
  void start_line_primitive() {
    if (mode_ == GL_FEEDBACK) ctx_.feedback.line_reset = true;
  }

 private:
  void select(const raster::RasterVertex& v) { select_hit(ctx_, v.z); }

  // widepoint_point: the point as the quad v0 v2 v3, v0 v3 v1 of its size
  // round the centre, biased for half-pixel centres (x + 1/8, y - 1/8), with
  // draw_get_rasterizer_no_cull's state: no face culled, CCW front, no
  // offset. llvmpipe's LP_MAX_POINT_WIDTH does not apply to these triangles.
  void wide_point(raster::RasterKey key, const raster::RasterVertex& v, float size) {
    key.draw_front = key.draw_back = true;
    key.ccw_is_front = true;
    key.polygon_offset = false;
    const float half = size * 0.5f;
    const float left = -half + 0.125f, right = half + 0.125f;
    const float top = -half + -0.125f, bottom = half + -0.125f;
    auto corner = [&v](float dx, float dy) {
      raster::RasterVertex c = v;
      c.x += dx;
      c.y += dy;
      return c;
    };
    const raster::RasterVertex v0 = corner(left, top), v1 = corner(left, bottom);
    const raster::RasterVertex v2 = corner(right, top), v3 = corner(right, bottom);
    triangle(key, v0, v2, v3);
    triangle(key, v0, v3, v1);
  }

  // feedback_vertex: y back to GL's bottom-up window rows, w from 1/w.
  void feedback(const raster::RasterVertex& v) {
    const float height = float(ctx_.draw_buffer->height);
    feedback_vertex(ctx_, {v.x, height - v.y, v.z, 1.0f / v.oow},
                    {v.color[0], v.color[1], v.color[2], v.color[3]},
                    v.texcoords ? Vec4{v.texcoord(0)[0], v.texcoord(0)[1], v.texcoord(0)[2], v.texcoord(0)[3]}
                                : Vec4{0.0f, 0.0f, 0.0f, 1.0f});
  }

  static raster::BinStorage& bin_storage(Context& ctx) {
    std::shared_ptr<void>& storage = ctx.scratch.triangle_bin;
    if (!storage) storage = std::make_shared<raster::BinStorage>();
    return *static_cast<raster::BinStorage*>(storage.get());
  }

  Context& ctx_;
  const raster::DrawTarget& target_;
  const GLenum mode_;
  const bool wide_points_;
  raster::TriangleBin bin_;
};

// draw_pipe_stipple.c: a stippled line becomes its "on" runs, one segment
// per run of set pattern bits along the major axis, the ends interpolated
// in window space. The pattern position carries over from line to line
// until a primitive starts it over.
class LineStipple {
 public:
  explicit LineStipple(const LineState& line)
      : enabled_(line.stippled()), pattern_(line.stipple_pattern),
        factor_(unsigned(line.stipple_factor)) {}

  void reset() { counter_ = 0; }

  template <class Draw>
  void operator()(const raster::RasterVertex& v0, const raster::RasterVertex& v1, Draw&& draw) {
    if (!enabled_) return draw(v0, v1);
    const float dx = v0.x > v1.x ? v0.x - v1.x : v1.x - v0.x;
    const float dy = v0.y > v1.y ? v0.y - v1.y : v1.y - v0.y;
    const float length = dx > dy ? dx : dy;  // MAX2: not rectangular lines
    const int pixels = std::isfinite(length) ? numerics::truncate_to_int(std::ceil(length)) : 0;
    float start = 0.0f;
    bool on = false;
    for (int i = 0; i < pixels; ++i) {
      const bool bit = (pattern_ >> (((counter_ + unsigned(i)) / factor_) & 0xfu)) & 1u;
      if (bit == on) continue;
      if (on)
        segment(v0, v1, start / length, float(i) / length, draw);
      else
        start = float(i);
      on = bit;
    }
    if (on && start < length) segment(v0, v1, start / length, 1.0f, draw);
    counter_ += unsigned(pixels);
  }

 private:
  // screen_interp: every attribute linearly, a + t * (b - a); the texture
  // coordinates, when the ends have some, into `tex`.
  static raster::RasterVertex lerp(const raster::RasterVertex& a, const raster::RasterVertex& b,
                                   float t, raster::TexCoordSet& tex) {
    auto mix = [t](float p, float q) { return p + t * (q - p); };
    raster::RasterVertex v;
    v.x = mix(a.x, b.x), v.y = mix(a.y, b.y), v.z = mix(a.z, b.z), v.oow = mix(a.oow, b.oow);
    v.fog = mix(a.fog, b.fog);
    for (size_t c = 0; c < 4; ++c) {
      v.color[c] = mix(a.color[c], b.color[c]);
      v.spec[c] = mix(a.spec[c], b.spec[c]);
    }
    if (a.texcoords && b.texcoords) {
      for (size_t u = 0; u < size_t(kMaxTextureUnits); ++u)
        for (size_t k = 0; k < 4; ++k) tex[u][k] = mix(a.texcoord(u)[k], b.texcoord(u)[k]);
      v.texcoords = &tex;
    }
    return v;
  }

  template <class Draw>
  static void segment(const raster::RasterVertex& v0, const raster::RasterVertex& v1, float t0,
                      float t1, Draw&& draw) {
    raster::TexCoordSet tex[2];
    draw(t0 > 0.0f ? lerp(v0, v1, t0, tex[0]) : v0, t1 < 1.0f ? lerp(v0, v1, t1, tex[1]) : v1);
  }

  bool enabled_;
  uint16_t pattern_;
  unsigned factor_;
  unsigned counter_ = 0;
};

// SATURATE: CLAMP(x, 0, 1), a NaN becomes 0.
float saturate(float x) { return x > 0.0f ? (x > 1.0f ? 1.0f : x) : 0.0f; }

// The draw pipeline's stages for the triangles of one draw, in
// draw_pipe_validate.c's order: cull (which computes the determinant), two-
// sided colour, polygon offset, flat shading and the unfilled stage, then
// llvmpipe's setup. Without glPolygonMode only cull and two-sided colour can
// be present, and only on the pipeline path. llvmpipe flushes the draw
// module after every draw, so the offset stage's first-triangle decision
// (offset_first_tri) holds for the rest of that draw (ctx state, since one
// Mesa draw can be several draw_batch calls: the prims of one vbo flush).
class TriangleStages {
 public:
  TriangleStages(Context& ctx, const raster::RasterKey& key, PrimitiveOutput& out,
                 bool two_side, bool constant_interp)
      : key_(key), out_(out), offset_decision_(ctx.draw_offset_decision),
        stipple_bound_(ctx.draw_stipple_bound),
        two_side_(two_side), constant_interp_(constant_interp),
        cull_(ctx.polygon.cull),
        line_width_(clamp_size(ctx.line.width, kMinLineWidth, kMaxLineWidth)),
        point_size_(point_size(ctx.point)), per_vertex_size_(ctx.point.attenuated()),
        stipple_(ctx.line) {
    const PolygonState& poly = ctx.polygon;
    stippling_ = poly.stipple;
    if (stippling_) {
      key_.polygon_stipple = true;
      key_.stipple_rows = ctx.polygon_stipple.rows;
    }
    // st_atom_rasterizer.c: a culled face takes the other face's mode.
    GLenum front = poly.front_mode, back = poly.back_mode;
    if (poly.cull && poly.cull_face != GL_BACK) front = back;
    if (poly.cull && poly.cull_face != GL_FRONT) back = front;
    unfilled_ = front != GL_FILL || back != GL_FILL;
    // Selection and feedback take every triangle through the offset stage
    // (there is no rasterizer setup to offset them).
    if (!unfilled_ && out.rendering()) return;
    // st_update_edgeflags: without per-vertex edge flags, a current edge
    // flag of 0 hides every edge, so the unfilled faces are culled.
    if (unfilled_ && !ctx.batch.edge_varying && ctx.current.edge_flag == 0.0f) {
      if (front != GL_FILL) key_.draw_front = false;
      if (back != GL_FILL) key_.draw_back = false;
      cull_ = true;
    }
    // The pipeline does the offsetting (lp_state_rasterizer.c clear_flags):
    // llvmpipe's setup gets none, the offset stage runs when any enable is on.
    key_.polygon_offset = false;
    offset_stage_ = poly.offset_fill || poly.offset_line || poly.offset_point;
    offset_enable_[0] = poly.offset_fill;  // by mode: fill, line, point
    offset_enable_[1] = poly.offset_line;
    offset_enable_[2] = poly.offset_point;
    offset_scale_ = poly.offset_factor;
    // st's own draw context never learns the depth format: its minimum
    // resolvable depth is 0, so feedback and selection offset by the slope only.
    offset_units_ = out.rendering() ? offset_units_in_depth(ctx, poly.offset_units) : 0.0f;
    // ... and gets no per-vertex edge flags: with edge flags in the draw,
    // every outline edge and vertex is hidden there.
    hide_edges_ = !out.rendering() && ctx.batch.edge_varying;
    // unfilled_first_tri: [0] for det < 0 (ccw), [1] for det >= 0.
    mode_[0] = key.ccw_is_front ? front : back;
    mode_[1] = key.ccw_is_front ? back : front;
  }

  // The binned triangles refer to key_.
  ~TriangleStages() { out_.flush(); }
  TriangleStages(const TriangleStages&) = delete;
  TriangleStages& operator=(const TriangleStages&) = delete;

  // Polygon modes and polygon stipple take the draw pipeline (llvmpipe's
  // need_pipeline).
  bool needs_pipeline() const { return unfilled_ || stippling_; }
  bool rendering() const { return out_.rendering(); }

  // One triangle; `pipeline`: its segment takes the draw pipeline.
  void operator()(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, uint32_t edges,
                  bool pipeline) {
    if (!pipeline || (!cull_ && !two_side_ && !unfilled_ && !offset_stage_)) {
      stipple_bound_ = stipple_bound_ || stippling_;
      out_.binned_triangle(key_, a.win, b.win, c.win);
      return;
    }
    const float det = draw_determinant(a.win, b.win, c.win);
    if (cull_ && draw_cull_rejects(key_, det)) return;
    // draw_pipe_twoside.c: back-facing when det * (front_ccw ? -1 : 1) < 0.
    const bool back_colors = two_side_ && det * (key_.ccw_is_front ? -1.0f : 1.0f) < 0.0f;
    if (!back_colors && !unfilled_ && !offset_stage_) {
      out_.binned_triangle(key_, a.win, b.win, c.win);  // as they are: no copies
      return;
    }
    const ClipVertex* src[3] = {&a, &b, &c};
    raster::RasterVertex v[3] = {a.win, b.win, c.win};
    if (back_colors) {
      for (int i = 0; i < 3; ++i) {
        v[i].color = src[i]->back_color;
        v[i].spec = src[i]->back_spec;
      }
    }
    if (!unfilled_) {
      if (offset_stage_) apply_offset(v, det, GL_FILL);
      out_.binned_triangle(key_, v[0], v[1], v[2]);
      return;
    }
    const GLenum mode = mode_[det >= 0.0f ? 1 : 0];
    if (offset_stage_) apply_offset(v, det, mode);
    if (constant_interp_) {  // draw_pipe_flatshade.c: the provoking colour everywhere
      for (int i = 0; i < 2; ++i) {
        v[i].color = v[2].color;
        v[i].spec = v[2].spec;
      }
    }
    unfilled(v, src, edges, mode);
  }

 private:
  // do_offset_tri on the window z of the three vertices; whether it offsets
  // at all was decided by the draw's first triangle and its facing.
  void apply_offset(raster::RasterVertex (&v)[3], float det, GLenum mode) {
    if (offset_decision_ < 0) {
      const int index = mode == GL_FILL ? 0 : mode == GL_LINE ? 1 : 2;
      offset_decision_ = offset_enable_[index] ? 1 : 0;
    }
    const float scale = offset_decision_ ? offset_scale_ : 0.0f;
    const float units = offset_decision_ ? offset_units_ : 0.0f;
    const float inv_det = 1.0f / det;
    const float ex = v[0].x - v[2].x, ey = v[0].y - v[2].y, ez = v[0].z - v[2].z;
    const float fx = v[1].x - v[2].x, fy = v[1].y - v[2].y, fz = v[1].z - v[2].z;
    const float a = ey * fz - ez * fy, b = ez * fx - ex * fz;
    const float dzdx = std::fabs(a * inv_det), dzdy = std::fabs(b * inv_det);
    const float zoffset = units + (dzdx > dzdy ? dzdx : dzdy) * scale;  // MAX2
    for (raster::RasterVertex& w : v) w.z = saturate(w.z + zoffset);
  }

  bool shown(const ClipVertex& v) const { return v.edge && !hide_edges_; }

  // draw_pipe_unfilled.c: the outline edges (and their start vertex's edge
  // flag) as lines v2-v0, v0-v1, v1-v2, or the flagged vertices as points.
  void unfilled(const raster::RasterVertex (&v)[3], const ClipVertex* const (&src)[3],
                uint32_t edges, GLenum mode) {
    if (mode == GL_FILL) {
      out_.binned_triangle(key_, v[0], v[1], v[2]);
      stipple_bound_ = stipple_bound_ || stippling_;
      return;
    }
    raster::RasterKey outline_key = key_;
    outline_key.polygon_stipple = stipple_bound_;
    if (mode == GL_LINE) {
      if (edges & kResetStipple) {
        stipple_.reset();
        out_.start_line_primitive();
      }
      auto line = [&](const raster::RasterVertex& p, const raster::RasterVertex& q) {
        out_.line(outline_key, p, q, line_width_);
      };
      if ((edges & kEdge2) && shown(*src[2])) stipple_(v[2], v[0], line);
      if ((edges & kEdge0) && shown(*src[0])) stipple_(v[0], v[1], line);
      if ((edges & kEdge1) && shown(*src[1])) stipple_(v[1], v[2], line);
    } else {
      for (int i = 0; i < 3; ++i)
        if ((edges & (1u << i)) && shown(*src[i]))
          out_.point(outline_key, v[i], per_vertex_size_ ? v[i].point_size : point_size_);
    }
  }

  raster::RasterKey key_;
  PrimitiveOutput& out_;
  int& offset_decision_;  // -1: not decided yet this draw
  bool& stipple_bound_;   // a stippled filled triangle was drawn this draw
  bool two_side_, constant_interp_, cull_, unfilled_ = false, stippling_ = false;
  bool hide_edges_ = false;
  float line_width_, point_size_;
  bool per_vertex_size_;  // GL_POINT_DISTANCE_ATTENUATION: each vertex's own
  LineStipple stipple_;
  bool offset_stage_ = false;
  bool offset_enable_[3] = {false, false, false};
  float offset_scale_ = 0.0f, offset_units_ = 0.0f;
  GLenum mode_[2] = {GL_FILL, GL_FILL};
};

// One segment (tnl/segments.h): it takes the draw pipeline when any of its
// vertices needs clipping, which changes how it is decomposed and culled.
void draw_triangle_segment(GLenum mode, const DrawVertices& verts, const std::vector<int>& indices,
                           TriangleStages& stages, const Viewport& vp, bool two_side,
                           bool constant_interp, DrawKind kind, bool split_before,
                           bool split_after) {
  uint32_t any_clipped = 0;
  for (int i : indices) any_clipped |= verts[size_t(i)].clipmask;
  // Two-sided lighting and polygon modes always need the pipeline
  // (draw_need_pipeline, llvmpipe's need_pipeline).
  // Selection and feedback draw through st's own draw context, which has no
  // render backend: always the pipeline (draw_pt.c).
  const bool pipeline =
      any_clipped != 0 || two_side || stages.needs_pipeline() || !stages.rendering();
  const DrawPath path = pipeline                   ? DrawPath::kPipeline
                        : kind == DrawKind::kIndexed ? DrawPath::kPassThroughIndexed
                                                     : DrawPath::kPassThrough;
  auto triangle = [&](int i0, int i1, int i2, uint32_t edges) {
    const ClipVertex& a = verts[size_t(indices[size_t(i0)])];
    const ClipVertex& b = verts[size_t(indices[size_t(i1)])];
    const ClipVertex& c = verts[size_t(indices[size_t(i2)])];
    const uint32_t mask_or = a.clipmask | b.clipmask | c.clipmask;
    if (mask_or == 0) return stages(a, b, c, edges, pipeline);
    if (a.clipmask & b.clipmask & c.clipmask) return;  // wholly outside one plane
    ClipVertex polygon[kMaxClippedVertices];
    bool polygon_edges[kMaxClippedVertices];
    ClipTexCoords texcoords;
    const int n = clip_triangle(a, b, c, mask_or, vp, constant_interp, edges, polygon,
                                polygon_edges, texcoords);
    for (int i = 2; i < n; ++i)
      stages(polygon[i - 1], polygon[i], polygon[0], clipped_triangle_edges(polygon_edges, n, i),
             true);
  };
  for_each_triangle(mode, int(indices.size()), path, constant_interp, triangle, split_before,
                    split_after);
}

// With `per_segment`, each segment's vertices are shaded just before its
// triangles are drawn (verts is then that stage's output, slot by slot).
void draw_triangles(Context& ctx, const LightingSetup& lighting, GLenum mode,
                    const DrawVertices& verts, const Viewport& vp, DrawKind kind,
                    bool color_varying, VertexStage* per_segment = nullptr) {
  const raster::RasterKey key = make_raster_key(ctx, lighting, color_varying);
  if (!key.draw_front && !key.draw_back) return;
  const raster::DrawTarget target = raster::draw_target(ctx);
  PrimitiveOutput out(ctx, target);
  if (out.rendering() && (target.x0 >= target.x1 || target.y0 >= target.y1)) return;
  const bool two_side = lighting.enabled && lighting.two_side;
  // llvmpipe's uses_constant_interp: a flat-shaded colour the fragment
  // program actually reads; it decides the quad split and copy_flat.
  const bool constant_interp = key.flat && !key.constant_color;
  TriangleStages stages(ctx, key, out, two_side, constant_interp);
  const int max_segment = kind == DrawKind::kIndexed ? kMaxIndexedSegmentVertices : 0;
  std::vector<int> slots;  // per_segment: the segment's vertices in their slots
  for_each_segment(mode, int(verts.size()), max_segment, ctx.scratch.segment_indices,
                   [&](const std::vector<int>& indices, bool split_before, bool split_after) {
                     if (!per_segment)
                       return draw_triangle_segment(mode, verts, indices, stages, vp, two_side,
                                                    constant_interp, kind, split_before,
                                                    split_after);
                     // Consecutive vertices, after a fan's hub (vertex 0) when it restarts.
                     const size_t n = indices.size();
                     const size_t hub = n > 1 && indices[1] != indices[0] + 1 ? 1 : 0;
                     if (hub) per_segment->run(0, 1, 0);
                     per_segment->run(size_t(indices[hub]), n - hub, hub);
                     slots.resize(n);
                     std::iota(slots.begin(), slots.end(), 0);
                     const DrawVertices shaded{per_segment->processed(), nullptr, n};
                     draw_triangle_segment(mode, shaded, slots, stages, vp, two_side,
                                           constant_interp, kind, split_before, split_after);
                   });
}


void draw_lines(Context& ctx, const LightingSetup& lighting, GLenum mode,
                const DrawVertices& verts, const Viewport& vp, bool color_varying) {
  const raster::RasterKey key = make_raster_key(ctx, lighting, color_varying);
  const raster::DrawTarget target = raster::draw_target(ctx);
  PrimitiveOutput out(ctx, target);
  if (out.rendering() && (target.x0 >= target.x1 || target.y0 >= target.y1)) return;
  const float width = clamp_size(ctx.line.width, kMinLineWidth, kMaxLineWidth);
  const bool constant_interp = key.flat && !key.constant_color;
  LineStipple stipple(ctx.line);
  // The draw pipeline's flatshade stage precedes the stipple stage: a flat
  // line's first vertex takes the provoking (second) vertex's colour, so the
  // stipple segments interpolate nothing.
  const bool flatshade_stage = constant_interp && ctx.line.stippled();
  auto line = [&](const raster::RasterVertex& p, const raster::RasterVertex& q) {
    out.line(key, p, q, width);
  };
  auto stippled = [&](raster::RasterVertex p, const raster::RasterVertex& q) {
    if (flatshade_stage) {
      p.color = q.color;
      p.spec = q.spec;
    }
    stipple(p, q, line);
  };
  for_each_line(mode, int(verts.size()), [&](int i0, int i1) {
    // DRAW_PIPE_RESET_STIPPLE: every GL_LINES segment, a strip's first.
    if (mode == GL_LINES || (i0 == 0 && i1 == 1)) stipple.reset();
    const ClipVertex& a = verts[size_t(i0)];
    const ClipVertex& b = verts[size_t(i1)];
    if ((a.clipmask | b.clipmask) == 0) return stippled(a.win, b.win);
    if (a.clipmask & b.clipmask) return;  // wholly outside one plane
    ClipVertex ends[2];
    ClipTexCoords texcoords;
    if (clip_line(a, b, a.clipmask | b.clipmask, vp, constant_interp, ends, texcoords))
      stippled(ends[0].win, ends[1].win);
  });
}

// clip_point: a point whose centre is outside any plane is dropped whole
// (no guard band with a depth buffer, as OSMesa's contexts have).
void draw_points(Context& ctx, const LightingSetup& lighting,
                 const DrawVertices& verts, bool color_varying) {
  const raster::RasterKey key = make_raster_key(ctx, lighting, color_varying);
  const raster::DrawTarget target = raster::draw_target(ctx);
  PrimitiveOutput out(ctx, target);
  if (out.rendering() && (target.x0 >= target.x1 || target.y0 >= target.y1)) return;
  const float size = point_size(ctx.point);
  const bool per_vertex = ctx.point.attenuated();
  for (size_t i = 0; i < verts.size(); ++i)
    if (verts[i].clipmask == 0)
      out.point(key, verts[i].win, per_vertex ? verts[i].win.point_size : size);
}

}  // namespace

void use_constant_secondary_color(const Context& ctx, raster::RasterKey& key) {
  if (!ctx.fog.color_sum) return;
  key.separate_specular = key.constant_spec = true;
  clamp_color(ctx.current.secondary_color, key.constant_spec_rgb);
}

const TextureObject* current_texture(const Context& ctx, int unit) {
  const TextureUnitState& u = ctx.texture.unit[size_t(unit)];
  auto complete = [&](bool enabled, const std::shared_ptr<TextureObject>& bound,
                      GLenum target) -> const TextureObject* {
    if (!enabled) return nullptr;
    const TextureObject* t = bound ? bound.get() : ctx.shared->default_texture(target).get();
    return texture_complete(*t) ? t : nullptr;
  };
  // update_ff_texture_state: the first complete one of the enabled
  // targets in gl_texture_index order (3D, 2D, 1D).
  if (const TextureObject* t = complete(u.enabled_3d, u.binding_3d, GL_TEXTURE_3D)) return t;
  if (const TextureObject* t = complete(u.enabled_2d, u.binding_2d, GL_TEXTURE_2D)) return t;
  return complete(u.enabled_1d, u.binding_1d, GL_TEXTURE_1D);
}

bool texgen_needs_eye_coords(const Context& ctx) {
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(ctx.texcoord_units >> u & 1u) || !current_texture(ctx, u)) continue;
    for (const TexGen& g : ctx.texture.unit[size_t(u)].gen)
      if (g.enabled && (g.mode == GL_EYE_LINEAR || g.mode == GL_SPHERE_MAP)) return true;
  }
  return false;
}

raster::RasterKey fragment_key(const Context& ctx) {
  raster::RasterKey key;
  key.fused_mul_add = ctx.derived.fused_mul_add;
  key.depth_test = ctx.depth.test;
  key.depth_func = ctx.depth.func;
  key.depth_write = ctx.depth.write_mask;
  key.alpha_test = ctx.color_buffer.alpha_test && ctx.color_buffer.alpha_func != GL_ALWAYS;
  key.alpha_func = ctx.color_buffer.alpha_func;
  key.alpha_ref =
      numerics::float_to_unorm8(numerics::clamp01_nan_to_one(ctx.color_buffer.alpha_ref));
  key.stencil_test = ctx.stencil.test && ctx.draw_buffer && ctx.draw_buffer->has_stencil();
  for (size_t i = 0; i < 2; ++i) {
    const StencilFace& f = ctx.stencil.face[i];
    key.stencil[i] = {f.func,  f.fail, f.zfail, f.zpass, uint32_t(std::clamp(f.ref, 0, 255)),
                      f.value_mask & 0xffu, f.write_mask & 0xffu};
  }
  const ColorBufferState& cb = ctx.color_buffer;
  key.logic_op = cb.logic_op;
  key.logic_op_mode = cb.logic_op_mode;
  key.blend = cb.blend;
  for (int c = 0; c < 4; ++c) {
    key.blend_src[size_t(c)] = c < 3 ? cb.blend_src_rgb : cb.blend_src_alpha;
    key.blend_dst[size_t(c)] = c < 3 ? cb.blend_dst_rgb : cb.blend_dst_alpha;
    key.blend_equation[size_t(c)] = c < 3 ? cb.blend_equation_rgb : cb.blend_equation_alpha;
    key.blend_constant[size_t(c)] = numerics::float_to_unorm8(cb.blend_color[size_t(c)]);
  }
  key.color_write_mask = cb.color_write_bits();
  if (ctx.fog.enabled) {
    const FogState& f = ctx.fog;
    key.fog_mode = f.mode == GL_LINEAR ? raster::kFogLinear
                   : f.mode == GL_EXP2 ? raster::kFogExp2
                                       : raster::kFogExp;
    // STATE_FOG_PARAMS_OPTIMIZED (prog_statevars.c), float and double as there.
    const float scale = f.end == f.start ? 1.0f : float(-1.0f / (f.end - f.start));
    key.fog_params = {scale, f.end * -scale, float(double(f.density) * 1.4426950408889634),
                      float(double(f.density) * 1.2011224087864498)};
    for (size_t c = 0; c < 3; ++c) key.fog_color[c] = f.color[c];
  }
  return key;
}

void draw_batch(Context& ctx, GLenum mode, size_t count, DrawKind kind, bool color_varying) {
  if (!ctx.draw_buffer || count == 0) return;
  raster::flush_bitmap_cache(ctx);  // prepare_draw: the bitmaps before this draw
  const DerivedState& d = ctx.validate();
  Viewport vp;
  vp.user_planes = &d.user_clip_plane;
  for (int k = 0; k < 3; ++k) {
    vp.scale[k] = d.scale[k];
    vp.translate[k] = d.translate[k];
  }
  const VertexBatch& batch = ctx.batch;
  const bool indexed = !batch.elements.empty();
  const size_t unique = indexed ? batch.size() : count;
  const LightingSetup lighting = setup_lighting(ctx);
  const numerics::DenormalsAreZero daz;  // from here on, as inside draw_vbo
  const bool triangles = mode != GL_POINTS && !is_line_mode(mode);
  if (triangles && kind == DrawKind::kLinear && !indexed && count > size_t(kMaxSegmentVertices)) {
    VertexStage per_segment(ctx, lighting, vp, size_t(kMaxSegmentVertices));
    const DrawVertices verts{per_segment.processed(), nullptr, count};
    draw_triangles(ctx, lighting, mode, verts, vp, kind, color_varying, &per_segment);
    return;
  }
  VertexStage stage(ctx, lighting, vp, unique);
  stage.run(0, unique, 0);
  const std::vector<ClipVertex>& processed = stage.processed();
  const DrawVertices verts{processed, indexed ? batch.elements.data() : nullptr, count};
  if (mode == GL_POINTS)
    draw_points(ctx, lighting, verts, color_varying);
  else if (is_line_mode(mode))
    draw_lines(ctx, lighting, mode, verts, vp, color_varying);
  else
    draw_triangles(ctx, lighting, mode, verts, vp, kind, color_varying);
}

}  // namespace fgl::tnl
