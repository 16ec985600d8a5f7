#include "tnl/lighting.h"

#include <array>
#include <cmath>
#include <utility>

#include "numerics/numerics.h"
#include "tnl/assembly.h"

namespace fgl::tnl {

using numerics::dot3_reversed;
using numerics::rsq;

Vec4 transform_point(const Mat4& m, const float* p) {
  const float* M = m.m.data();
  return {M[0] * p[0] + M[4] * p[1] + M[8] * p[2] + M[12] * p[3],
          M[1] * p[0] + M[5] * p[1] + M[9] * p[2] + M[13] * p[3],
          M[2] * p[0] + M[6] * p[1] + M[10] * p[2] + M[14] * p[3],
          M[3] * p[0] + M[7] * p[1] + M[11] * p[2] + M[15] * p[3]};
}

Vec3 transform_direction(const Mat4& m, const float* d) {
  const float* M = m.m.data();
  return {d[0] * M[0] + d[1] * M[4] + d[2] * M[8], d[0] * M[1] + d[1] * M[5] + d[2] * M[9],
          d[0] * M[2] + d[1] * M[6] + d[2] * M[10]};
}

void set_material(Context& ctx, uint32_t bits, const float* params) {
  Material& m = ctx.lighting.material;
  bool changed = false;
  for (int a = 0; a < kNumMaterialAttribs; ++a)
    if ((bits & (1u << a)) && m[size_t(a)] != Vec4{params[0], params[1], params[2], params[3]})
      changed = true;
  if (!changed) return;
  if (!ctx.inside_begin_end) flush_vertices(ctx);
  for (int a = 0; a < kNumMaterialAttribs; ++a)
    if (bits & (1u << a)) m[size_t(a)] = {params[0], params[1], params[2], params[3]};
  ++ctx.lighting.material_serial;
  if (ctx.inside_begin_end && (bits & ((1u << kMatFrontShininess) | (1u << kMatBackShininess))))
    ctx.batch.varying_shininess = true;
  ctx.dirty = true;
}

void track_color_material(Context& ctx) {
  // No new material snapshot: while tracking, lighting takes these
  // attributes from each vertex's colour (effective_material), and turning
  // tracking off bumps the serial (api/state.cpp).
  LightingState& lt = ctx.lighting;
  const Vec4 color = vertex_color(ctx);
  for (int a = 0; a < kNumMaterialAttribs; ++a)
    if (lt.color_material_bits & (1u << a)) lt.material[size_t(a)] = color;
}

namespace {

// NORMALIZE_3FV (macros.h): CPU-side, C order, 1/sqrtf.
void normalize3fv(float* v) {
  float len = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    v[0] *= len;
    v[1] *= len;
    v[2] *= len;
  }
}

// update_modelview_scale (light.c).
float normal_scale(const TrackedMatrix& mv, bool eye_space) {
  if (mv.is_length_preserving()) return 1.0f;
  const float* m = mv.inv.m.data();
  float f = m[2] * m[2] + m[6] * m[6] + m[10] * m[10];
  if (f < 1e-12f) f = 1.0f;
  return eye_space ? 1.0f / std::sqrt(f) : std::sqrt(f);
}

// light.c _mesa_update_lighting + _mesa_update_tnl_spaces.
bool need_eye_coords(const LightingState& lt, const TrackedMatrix& mv) {
  if (lt.local_viewer || lt.color_control == GL_SEPARATE_SPECULAR_COLOR) return true;
  for (const LightSource& l : lt.lights)
    if (l.enabled && (l.eye_position[3] != 0.0f || l.spot_cutoff != 180.0f)) return true;
  return !mv.is_length_preserving();
}

// compute_light_positions + the STATE_LIGHT_* constants for one light.
LightUnit make_unit(const LightSource& l, const LightingSetup& s, const Vec3& eye_z_dir) {
  LightUnit u{};
  u.directional = l.eye_position[3] == 0.0f;
  u.spot = l.spot_cutoff != 180.0f;
  u.attenuated = l.constant_attenuation != 1.0f || l.linear_attenuation != 0.0f ||
                 l.quadratic_attenuation != 0.0f;
  Vec4 pos = s.eye_space ? l.eye_position : transform_point(s.modelview_inverse, l.eye_position.data());
  if (u.directional) {
    // STATE_LIGHT_POSITION_NORMALIZED and STATE_LIGHT_HALF_VECTOR.
    u.position = pos;
    normalize3fv(u.position.data());
    Vec4 h = pos;
    normalize3fv(h.data());
    for (int k = 0; k < 3; ++k) h[size_t(k)] = h[size_t(k)] + eye_z_dir[size_t(k)];
    normalize3fv(h.data());
    h[3] = 1.0f;
    u.half_vector = h;
  } else {
    const float w_inv = 1.0f / pos[3];
    for (int k = 0; k < 3; ++k) pos[size_t(k)] *= w_inv;
    u.position = pos;
  }
  if (u.spot) {
    Vec3 d = l.spot_direction;
    normalize3fv(d.data());
    if (!s.eye_space) {
      const float* m = s.modelview.m.data();  // TRANSFORM_NORMAL by the modelview
      d = {d[0] * m[0] + d[1] * m[1] + d[2] * m[2], d[0] * m[4] + d[1] * m[5] + d[2] * m[6],
           d[0] * m[8] + d[1] * m[9] + d[2] * m[10]};
    }
    normalize3fv(d.data());
    u.spot_dir = {d[0], d[1], d[2], l.cos_cutoff};
  }
  u.attenuation = {l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation,
                   l.spot_exponent};
  u.ambient = l.ambient;
  u.diffuse = l.diffuse;
  u.specular = l.specular;
  return u;
}

}  // namespace

namespace {
LightVertexFn pick_kernel(bool fused, const LightingSetup& s);  // below, with the kernels
}  // namespace

LightingSetup setup_lighting(Context& ctx) {
  LightingSetup s;
  const LightingState& lt = ctx.lighting;
  s.enabled = lt.lighting;
  if (!s.enabled) return s;
  TrackedMatrix& mv = ctx.modelview.top();
  mv.analyse();
  s.modelview = mv.m;
  s.modelview_inverse = mv.inv;
  s.eye_space = need_eye_coords(lt, mv);
  s.normal_scale = normal_scale(mv, s.eye_space);
  s.normalize = ctx.transform.normalize;
  s.rescale = ctx.transform.rescale_normal;
  s.local_viewer = lt.local_viewer;
  s.two_side = lt.two_side;
  s.separate_specular = lt.color_control == GL_SEPARATE_SPECULAR_COLOR;
  s.color_material_bits = lt.color_material ? lt.color_material_bits : 0;
  s.model_ambient = lt.model_ambient;
  // check_active_shininess: zero unless some face in use has a shininess.
  s.shininess_is_zero = lt.material[kMatFrontShininess][0] == 0.0f &&
                        !(s.two_side && lt.material[kMatBackShininess][0] != 0.0f) &&
                        !ctx.batch.varying_shininess;
  // _EyeZDir: (0, 0, 1), or TRANSFORM_NORMAL of it in object space.
  const float* m = mv.m.m.data();
  const Vec3 eye_z = s.eye_space ? Vec3{0.0f, 0.0f, 1.0f}
                                 : Vec3{0.0f * m[0] + 0.0f * m[1] + 1.0f * m[2],
                                        0.0f * m[4] + 0.0f * m[5] + 1.0f * m[6],
                                        0.0f * m[8] + 0.0f * m[9] + 1.0f * m[10]};
  for (int i = 0; i < kMaxLights; ++i) {
    if (!lt.lights[size_t(i)].enabled) continue;
    LightUnit& u = s.lights[s.num_lights++];
    u = make_unit(lt.lights[size_t(i)], s, eye_z);
    if (!u.directional) s.needs_eye_position = true;
  }
  if (s.local_viewer) s.needs_eye_position = true;
  s.light_vertex = pick_kernel(ctx.derived.fused_mul_add, s);
  return s;
}

namespace {

Vec4 scale4(const Vec4& v, float s) { return {v[0] * s, v[1] * s, v[2] * s, v[3] * s}; }

// emit_normalize_vec3: DP3, RSQ, MUL (all four components).
Vec4 normalize_vec3(const Vec4& v) { return scale4(v, rsq(dot3_reversed(v.data(), v.data()))); }

// a * b + c per component, unfused (MAD is split).
Vec4 mad(float a, const Vec4& b, const Vec4& c) {
  return {a * b[0] + c[0], a * b[1] + c[1], a * b[2] + c[2], a * b[3] + c[3]};
}
Vec4 add(const Vec4& a, const Vec4& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }

// The material of one vertex: tracked attributes follow its colour.
Material effective_material(const LightingSetup& s, const Material& m, const Vec4& color) {
  Material r = m;
  if (s.color_material_bits)
    for (int a = 0; a < kNumMaterialAttribs; ++a)
      if (s.color_material_bits & (1u << a)) r[size_t(a)] = color;
  return r;
}

// STATE_LIGHTPROD: light colour * material, alpha from the material.
Vec4 light_product(const Vec4& light, const Vec4& material) {
  return {light[0] * material[0], light[1] * material[1], light[2] * material[2], material[3]};
}

// STATE_LIGHTMODEL_SCENECOLOR: ambient * material ambient + emission,
// alpha from the diffuse material.
Vec4 scene_color(const Vec4& ambient, const Material& m, int face) {
  Vec4 c;
  for (int i = 0; i < 3; ++i)
    c[size_t(i)] = ambient[size_t(i)] * m[size_t(kMatFrontAmbient + face)][size_t(i)] +
                   m[size_t(kMatFrontEmission + face)][size_t(i)];
  c[3] = m[size_t(kMatFrontDiffuse + face)][3];
  return c;
}

void compute_products(const LightingSetup& s, const Material& m, MaterialProducts& out) {
  for (int face = 0; face < (s.two_side ? 2 : 1); ++face) {
    MaterialProducts::Face& f = out.face[face];
    f.scene = scene_color(s.model_ambient, m, face);
    f.shininess = m[size_t(kMatFrontShininess + face)][0];
    for (int li = 0; li < s.num_lights; ++li) {
      const LightUnit& u = s.lights[li];
      f.ambient[li] = light_product(u.ambient, m[size_t(kMatFrontAmbient + face)]);
      f.diffuse[li] = light_product(u.diffuse, m[size_t(kMatFrontDiffuse + face)]);
      f.specular[li] = light_product(u.specular, m[size_t(kMatFrontSpecular + face)]);
    }
  }
}

// prog_to_nir's LIT: (1, max(x,0), x <= 0 ? 0 : pow(max(y,0), clamp(w)), 1).
template <bool kFused>
FGL_ALWAYS_INLINE Vec4 lit(float x, float y, float w) {
  const float ly = x > 0.0f ? x : 0.0f;
  const float wc = std::fmax(std::fmin(w, 128.0f), -128.0f);
  const float lz = (0.0f >= x) ? 0.0f : numerics::pow_llvmpipe<kFused>(y > 0.0f ? y : 0.0f, wc);
  return {1.0f, ly, lz, 1.0f};
}

// emit_degenerate_lit: shininess 0 makes the specular factor a step.
Vec4 degenerate_lit(float d) {
  const float m = d > 0.0f ? d : 0.0f;
  return {m, m, (0.0f < d) ? 1.0f : 0.0f, d > 1.0f ? d : 1.0f};
}

// get_transformed_normal.
Vec4 transformed_normal(const LightingSetup& s, const Vec3& n) {
  if (!s.eye_space && !s.normalize && s.rescale) return {n[0], n[1], n[2], 0.0f};
  Vec4 t{n[0], n[1], n[2], 0.0f};
  if (s.eye_space) {
    const float* inv = s.modelview_inverse.m.data();  // STATE_MODELVIEW_MATRIX_INVTRANS rows
    for (int r = 0; r < 3; ++r) t[size_t(r)] = dot3_reversed(n.data(), inv + 4 * r);
  }
  if (s.normalize) return normalize_vec3(t);
  if (s.eye_space == s.rescale) return scale4(t, s.normal_scale);
  return t;
}

// The bits of the lighting key the per-vertex kernels are specialised on.
enum KernelFlag : unsigned {
  kTwoSide = 1u << 0,
  kSeparateSpecular = 1u << 1,
  kShininessZero = 1u << 2,
  kEyePosition = 1u << 3,
  kKernelFlagCount = 1u << 4,
};

// One face's contribution of one light (the MAD chain of build_lighting).
template <bool kFused, unsigned kFlags>
FGL_ALWAYS_INLINE void accumulate(bool has_att, float att, float dx, float dy, float shin, const Vec4& ambient,
                const Vec4& diffuse, const Vec4& specular, Vec4& col0, Vec4& col1) {
  Vec4 l;
  if (has_att) {
    l = scale4(lit<kFused>(dx, dy, shin), att);
    col0 = mad(l[0], ambient, col0);
  } else {
    if constexpr (kFlags & kShininessZero)
      l = degenerate_lit(dx);
    else
      l = lit<kFused>(dx, dy, shin);
    col0 = add(ambient, col0);
  }
  col0 = mad(l[1], diffuse, col0);
  if constexpr (kFlags & kSeparateSpecular)
    col1 = mad(l[2], specular, col1);
  else
    col0 = mad(l[2], specular, col0);  // _col1 is _col0
}

// The per-vertex kernel for one combination of the key's bits: what the
// scene does not use is compiled out, not tested per vertex.
template <bool kFused, unsigned kFlags>
FGL_ALWAYS_INLINE void light_vertex_body(const LightingSetup& s, const Vec4& position,
                                         const Vec3& normal, const MaterialProducts& m,
                                         LitColors& out) {
  constexpr bool two_side = kFlags & kTwoSide;
  constexpr bool shininess_zero = kFlags & kShininessZero;
  const MaterialProducts::Face& front = m.face[0];
  const MaterialProducts::Face& back = m.face[1];
  const Vec4 n = transformed_normal(s, normal);
  Vec4 eye{}, eye_hat{};
  if constexpr (kFlags & kEyePosition) {
    eye = transform_point(s.modelview, position.data());
    if (s.local_viewer) eye_hat = normalize_vec3(eye);
  }
  const float front_shin = front.shininess;
  const float back_shin = two_side ? back.shininess : 0.0f;
  Vec4 col0 = front.scene, col1{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 bcol0 = two_side ? back.scene : Vec4{}, bcol1{0.0f, 0.0f, 0.0f, 1.0f};
  const float front_alpha = col0[3], back_alpha = bcol0[3];

  for (int li = 0; li < s.num_lights; ++li) {
    const LightUnit& u = s.lights[li];
    Vec4 vp = u.position;
    float r = 0.0f, d2 = 0.0f;
    if (!u.directional) {
      for (int k = 0; k < 4; ++k) vp[size_t(k)] = u.position[size_t(k)] - eye[size_t(k)];
      d2 = dot3_reversed(vp.data(), vp.data());
      r = rsq(d2);
      vp = scale4(vp, r);
    }
    // calculate_light_attenuation
    bool has_att = false;
    float att = 0.0f;
    if (u.spot) {
      const Vec4 neg{-vp[0], -vp[1], -vp[2], -vp[3]};
      float spot = dot3_reversed(neg.data(), u.spot_dir.data());
      const float slt = u.spot_dir[3] < spot ? 1.0f : 0.0f;
      spot = numerics::pow_llvmpipe<kFused>(std::fabs(spot), u.attenuation[3]);
      att = slt * spot;
      has_att = true;
    }
    if (u.attenuated && !u.directional) {
      // RCP of the RSQ result: nir_opt_algebraic folds frcp(frsq(x)) into
      // fsqrt(x), so the distance is one correctly rounded square root.
      const float dy = std::sqrt(std::fabs(d2)), dx = r * dy, dz = dy * dy;
      const Vec4 dist{dx, dy, dz, r};
      const float d = dot3_reversed(u.attenuation.data(), dist.data());
      att = u.spot ? (1.0f / d) * att : 1.0f / d;
      has_att = true;
    }
    Vec4 half{};
    if constexpr (!shininess_zero) {
      if (s.local_viewer) {
        for (int k = 0; k < 4; ++k) half[size_t(k)] = vp[size_t(k)] - eye_hat[size_t(k)];
        half = normalize_vec3(half);
      } else if (u.directional) {
        half = u.half_vector;
      } else {
        half = normalize_vec3(add(vp, Vec4{0.0f, 0.0f, 1.0f, 0.0f}));
      }
    }
    const float dx = dot3_reversed(n.data(), vp.data());
    const float dy = shininess_zero ? dx : dot3_reversed(n.data(), half.data());
    accumulate<kFused, kFlags>(has_att, att, dx, dy, shininess_zero ? dx : front_shin,
                               front.ambient[li], front.diffuse[li], front.specular[li], col0,
                               col1);
    if constexpr (two_side)
      accumulate<kFused, kFlags>(has_att, att, -dx, -dy, shininess_zero ? -dx : back_shin,
                                 back.ambient[li], back.diffuse[li], back.specular[li], bcol0,
                                 bcol1);
  }
  out.front0 = {col0[0], col0[1], col0[2], front_alpha};
  out.front1 = col1;
  out.back0 = {bcol0[0], bcol0[1], bcol0[2], back_alpha};
  out.back1 = bcol1;
}

// The kernel entry points, the fused ones compiled for FMA (FGL_FMA_KERNEL).
template <unsigned kFlags>
FGL_FMA_KERNEL void light_vertex_fused(const LightingSetup& s, const Vec4& position,
                                       const Vec3& normal, const MaterialProducts& m,
                                       LitColors& out) {
  light_vertex_body<true, kFlags>(s, position, normal, m, out);
}

template <unsigned kFlags>
void light_vertex_unfused(const LightingSetup& s, const Vec4& position, const Vec3& normal,
                          const MaterialProducts& m, LitColors& out) {
  light_vertex_body<false, kFlags>(s, position, normal, m, out);
}

template <bool kFused, unsigned kFlags>
constexpr LightVertexFn light_vertex_kernel() {
  if constexpr (kFused)
    return &light_vertex_fused<kFlags>;
  else
    return &light_vertex_unfused<kFlags>;
}

template <bool kFused, unsigned... kFlags>
constexpr std::array<LightVertexFn, sizeof...(kFlags)> kernel_table(
    std::integer_sequence<unsigned, kFlags...>) {
  return {light_vertex_kernel<kFused, kFlags>()...};
}

LightVertexFn pick_kernel(bool fused, const LightingSetup& s) {
  static constexpr auto fused_table =
      kernel_table<true>(std::make_integer_sequence<unsigned, kKernelFlagCount>{});
  static constexpr auto plain_table =
      kernel_table<false>(std::make_integer_sequence<unsigned, kKernelFlagCount>{});
  unsigned flags = 0;
  if (s.two_side) flags |= kTwoSide;
  if (s.separate_specular) flags |= kSeparateSpecular;
  if (s.shininess_is_zero) flags |= kShininessZero;
  if (s.needs_eye_position) flags |= kEyePosition;
  return (fused ? fused_table : plain_table)[flags];
}

}  // namespace

const MaterialProducts& MaterialCache::get(const LightingSetup& s, const Material& material,
                                           const Vec4& color) {
  if (&material == material_ && (!s.color_material_bits || color == color_)) return products_;
  compute_products(s, effective_material(s, material, color), products_);
  material_ = &material;
  color_ = color;
  return products_;
}

}  // namespace fgl::tnl
