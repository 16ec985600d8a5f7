#include "tnl/lighting.h"

#include <array>
#include <cmath>
#include <utility>

#include "numerics/lanes.h"
#include "numerics/numerics.h"
#include "tnl/assembly.h"
#include "tnl/pipeline.h"

namespace fgl::tnl {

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

}  // namespace

// update_modelview_scale (light.c).
float normal_scale(const TrackedMatrix& mv, bool eye_space) {
  if (mv.is_length_preserving()) return 1.0f;
  const float* m = mv.inv.m.data();
  float f = m[2] * m[2] + m[6] * m[6] + m[10] * m[10];
  if (f < 1e-12f) f = 1.0f;
  return eye_space ? 1.0f / std::sqrt(f) : std::sqrt(f);
}

namespace {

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
// Below, with the kernels.
LightVertexFn pick_kernel(bool fused, const LightingSetup& s);
LightVerticesFn pick_many_lane_kernel(bool fused, const LightingSetup& s);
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
  s.eye_space = need_eye_coords(lt, mv) || texgen_needs_eye_coords(ctx);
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
  // Sixteen lanes pay where there is lighting to share them: with one light
  // and one face the gathers and scatters dominate, and sixteen measured a
  // few percent slower than eight (tiny_triangles_150k), eight lights
  // two-sided 1.19x faster.
  const int light_faces = s.num_lights * (s.two_side ? 2 : 1);
  s.lanes = numerics::cpu_has_avx512() && light_faces >= 2 ? 16 : 8;
  s.light_vertices = pick_many_lane_kernel(ctx.derived.fused_mul_add, s);
  return s;
}

namespace {

// The bits of the lighting key the per-vertex kernels are specialised on.
enum KernelFlag : unsigned {
  kTwoSide = 1u << 0,
  kSeparateSpecular = 1u << 1,
  kShininessZero = 1u << 2,
  kEyePosition = 1u << 3,
  kKernelFlagCount = 1u << 4,
};

// The lighting program over one vertex (float), eight (F8) and sixteen (F16).
namespace one_lane {
using namespace numerics;
using Lane = float;
#define FGL_LANE_ATTR
#include "tnl/light_kernel.inc"
#undef FGL_LANE_ATTR
}  // namespace one_lane

namespace eight_lanes {
using namespace numerics;
using Lane = F8;
constexpr size_t kLaneCount = 8;
#define FGL_LANE_ATTR FGL_FMA_KERNEL
template <class... T>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane set_lanes(T... x) { return Lane(_mm256_setr_ps(x...)); }
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane clamp01_nan_to_one(Lane x) {
  return Lane(_mm256_max_ps(_mm256_min_ps(x.v, _mm256_set1_ps(1.0f)), _mm256_setzero_ps()));
}
// Lane j of the four vectors to the four floats at rows[j], two 4x4
// transposes: one vector store per vertex.
FGL_LANE_ATTR FGL_ALWAYS_INLINE void store_rows(const std::array<Lane, 4>& v,
                                                float* const (&rows)[kLaneCount]) {
  __m128 lo[4], hi[4];
  for (int k = 0; k < 4; ++k) {
    lo[k] = _mm256_castps256_ps128(v[size_t(k)].v);
    hi[k] = _mm256_extractf128_ps(v[size_t(k)].v, 1);
  }
  _MM_TRANSPOSE4_PS(lo[0], lo[1], lo[2], lo[3]);
  _MM_TRANSPOSE4_PS(hi[0], hi[1], hi[2], hi[3]);
  for (int j = 0; j < 4; ++j) {
    _mm_storeu_ps(rows[j], lo[j]);
    _mm_storeu_ps(rows[4 + j], hi[j]);
  }
}
#include "numerics/lane_math.inc"
#include "tnl/light_kernel.inc"
#include "tnl/light_lanes.inc"
#undef FGL_LANE_ATTR
}  // namespace eight_lanes

namespace sixteen_lanes {
using namespace numerics;
using Lane = F16;
constexpr size_t kLaneCount = 16;
#define FGL_LANE_ATTR FGL_AVX512_KERNEL
template <class... T>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane set_lanes(T... x) {
  const float v[kLaneCount] = {x...};  // two halves: GCC's _mm512_setr_ps is a macro
  const __m256 low = _mm256_setr_ps(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
  const __m256 high = _mm256_setr_ps(v[8], v[9], v[10], v[11], v[12], v[13], v[14], v[15]);
  return Lane(_mm512_insertf32x8(_mm512_castps256_ps512(low), high, 1));
}
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane clamp01_nan_to_one(Lane x) {
  return Lane(_mm512_max_ps(_mm512_min_ps(x.v, _mm512_set1_ps(1.0f)), _mm512_setzero_ps()));
}
// As eight_lanes::store_rows, a 4x4 transpose per quarter.
FGL_LANE_ATTR FGL_ALWAYS_INLINE void store_rows(const std::array<Lane, 4>& v,
                                                float* const (&rows)[kLaneCount]) {
  __m128 q[4][4];
  for (int k = 0; k < 4; ++k) {
    q[0][k] = _mm512_extractf32x4_ps(v[size_t(k)].v, 0);
    q[1][k] = _mm512_extractf32x4_ps(v[size_t(k)].v, 1);
    q[2][k] = _mm512_extractf32x4_ps(v[size_t(k)].v, 2);
    q[3][k] = _mm512_extractf32x4_ps(v[size_t(k)].v, 3);
  }
  for (int quarter = 0; quarter < 4; ++quarter) {
    __m128(&r)[4] = q[quarter];
    _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
    for (int j = 0; j < 4; ++j) _mm_storeu_ps(rows[4 * quarter + j], r[j]);
  }
}
#include "numerics/lane_math.inc"
#include "tnl/light_kernel.inc"
#include "tnl/light_lanes.inc"
#undef FGL_LANE_ATTR
}  // namespace sixteen_lanes

// The kernel entry points, the fused ones compiled for FMA (FGL_FMA_KERNEL).
template <unsigned kFlags>
FGL_FMA_KERNEL void light_vertex_fused(const LightingSetup& s, const Vec4& position,
                                       const Vec3& normal, const MaterialProducts& m,
                                       LitColors& out) {
  one_lane::light_lanes<true, kFlags>(s, position, normal, m, out.front0, out.front1, out.back0,
                                      out.back1);
}

template <unsigned kFlags>
void light_vertex_unfused(const LightingSetup& s, const Vec4& position, const Vec3& normal,
                          const MaterialProducts& m, LitColors& out) {
  one_lane::light_lanes<false, kFlags>(s, position, normal, m, out.front0, out.front1, out.back0,
                                       out.back1);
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

template <int kLanes, unsigned... kFlags>
constexpr std::array<LightVerticesFn, sizeof...(kFlags)> many_lane_table(
    std::integer_sequence<unsigned, kFlags...>) {
  if constexpr (kLanes == 16)
    return {&sixteen_lanes::light_vertices<kFlags>...};
  else
    return {&eight_lanes::light_vertices<kFlags>...};
}

unsigned kernel_flags(const LightingSetup& s) {
  unsigned flags = 0;
  if (s.two_side) flags |= kTwoSide;
  if (s.separate_specular) flags |= kSeparateSpecular;
  if (s.shininess_is_zero) flags |= kShininessZero;
  if (s.needs_eye_position) flags |= kEyePosition;
  return flags;
}

LightVertexFn pick_kernel(bool fused, const LightingSetup& s) {
  static constexpr auto fused_table =
      kernel_table<true>(std::make_integer_sequence<unsigned, kKernelFlagCount>{});
  static constexpr auto plain_table =
      kernel_table<false>(std::make_integer_sequence<unsigned, kKernelFlagCount>{});
  return (fused ? fused_table : plain_table)[kernel_flags(s)];
}

// Eight lanes need AVX2 and FMA, sixteen AVX-512 (s.lanes); either implies
// the fused path.
LightVerticesFn pick_many_lane_kernel(bool fused, const LightingSetup& s) {
  static constexpr auto eight =
      many_lane_table<8>(std::make_integer_sequence<unsigned, kKernelFlagCount>{});
  static constexpr auto sixteen =
      many_lane_table<16>(std::make_integer_sequence<unsigned, kKernelFlagCount>{});
  if (!fused) return nullptr;
  return (s.lanes == 16 ? sixteen : eight)[kernel_flags(s)];
}

}  // namespace

const MaterialProducts& MaterialCache::get(const LightingSetup& s, const Material& material,
                                           const Vec4& color) {
  if (&material == material_ && (!s.color_material_bits || color == color_)) return products_;
  one_lane::compute_products(s, material, color, products_);
  material_ = &material;
  color_ = color;
  return products_;
}

}  // namespace fgl::tnl
