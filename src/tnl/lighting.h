// Fixed-function lighting, computed as Mesa's fixed-function vertex program
// computes it on llvmpipe (src/mesa/main/ffvertex_prog.c build_lighting,
// prog_to_nir, gallivm): the same registers, the same order of every sum,
// the CPU-side constants of prog_statevars.c and light.c, and object-space
// lighting exactly where Mesa chooses it (_NeedEyeCoords).
#pragma once

#include "numerics/numerics.h"  // <immintrin.h>, with GCC 12's AVX-512 warnings off
#include "state/context.h"
#include "tnl/vertex.h"

namespace fgl::tnl {

// TRANSFORM_POINT and TRANSFORM_DIRECTION (m_matrix.h), for glLight.
// Inline: the vertex stage transforms every vertex with it. Each component
// is ((M0*x + M4*y) + M8*z) + M12*w, unfused; SSE computes the four
// components side by side in exactly that order.
inline Vec4 transform_point(const Mat4& m, const float* p) {
  const float* M = m.m.data();
  __m128 r = _mm_mul_ps(_mm_loadu_ps(M), _mm_set1_ps(p[0]));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_loadu_ps(M + 4), _mm_set1_ps(p[1])));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_loadu_ps(M + 8), _mm_set1_ps(p[2])));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_loadu_ps(M + 12), _mm_set1_ps(p[3])));
  Vec4 out;
  _mm_storeu_ps(out.data(), r);
  return out;
}
Vec3 transform_direction(const Mat4& m, const float* d);

// glMaterial: stores the attributes named by `bits` (MAT_ATTRIB bits).
void set_material(Context& ctx, uint32_t bits, const float* params);
// GL_COLOR_MATERIAL: copies the current colour into the tracked attributes.
void track_color_material(Context& ctx);

// The lit colours of one vertex, unclamped: primary (col0) and, with
// GL_SEPARATE_SPECULAR_COLOR, secondary (col1); back colours when two-sided.
struct LitColors {
  Vec4 front0, front1, back0, back1;
};

struct LightUnit {
  bool directional, spot, attenuated;
  Vec4 position;       // STATE_LIGHT_POSITION(_NORMALIZED): object or eye space
  Vec4 half_vector;    // STATE_LIGHT_HALF_VECTOR (directional, infinite viewer)
  Vec4 spot_dir;       // STATE_LIGHT_SPOT_DIR_NORMALIZED, w = cos(cutoff)
  Vec4 attenuation;    // constant, linear, quadratic, spot exponent
  Vec4 ambient, diffuse, specular;
};

// The constants build_lighting reads per material: for each face the scene
// colour (STATE_LIGHTMODEL_SCENECOLOR), the shininess and, for each enabled
// light, STATE_LIGHTPROD of its ambient, diffuse and specular colour. They
// change only with the material, or per vertex with GL_COLOR_MATERIAL.
// Over a lane type (tnl/light_kernel.inc): float here, eight lanes when
// the colours of eight vertices make them differ.
template <class Lane>
struct ProductsT {
  using V4 = std::array<Lane, 4>;
  struct Face {
    V4 scene;
    Lane shininess;
    V4 ambient[kMaxLights], diffuse[kMaxLights], specular[kMaxLights];
  };
  Face face[2];  // front, back (two-sided lighting only)
};
using MaterialProducts = ProductsT<float>;

struct LightingSetup;

// The products of the material a vertex is lit with (its colour replacing
// the tracked attributes), recomputed only when the material or, while
// tracking, the colour differs from the last vertex's.
class MaterialCache {
 public:
  const MaterialProducts& get(const LightingSetup& s, const Material& material, const Vec4& color);

 private:
  MaterialProducts products_;
  const Material* material_ = nullptr;
  Vec4 color_{};
};

// Lights one vertex: object position, raw normal, its material's products.
using LightVertexFn = void (*)(const LightingSetup&, const Vec4& position, const Vec3& normal,
                               const MaterialProducts& material, LitColors& out);
// Lights LightingSetup::lanes vertices (8 or 16) of one material at once,
// with the same results: with the products `uniform` to all of them, or
// (nullptr) those of `material` with each vertex's colour in `colors`
// (GL_COLOR_MATERIAL). The colours go straight to out[0 .. lanes), clamped
// as the draw module's clamp_vertex_color does (win.color and win.spec, and
// with two-sided lighting back_color and back_spec).
using LightVerticesFn = void (*)(const LightingSetup&, const Vec4* positions,
                                 const Vec3* normals, const MaterialProducts* uniform,
                                 const Material& material, const Vec4* colors, ClipVertex* out);

// Everything per draw: the program key, its constants, and the per-vertex
// kernel specialised on the key (two-sided, separate specular, shininess 0,
// eye position needed) and the CPU's FMA policy.
struct LightingSetup {
  bool enabled = false;
  bool eye_space = false;  // _NeedEyeCoords
  bool needs_eye_position = false;
  bool normalize = false, rescale = false;
  bool local_viewer = false, two_side = false, separate_specular = false;
  bool shininess_is_zero = false;
  uint32_t color_material_bits = 0;
  float normal_scale = 1.0f;  // STATE_NORMAL_SCALE
  Mat4 modelview, modelview_inverse;
  Vec4 model_ambient;
  int num_lights = 0;
  LightUnit lights[kMaxLights];
  LightVertexFn light_vertex = nullptr;
  LightVerticesFn light_vertices = nullptr;  // nullptr without AVX2 and FMA
  int lanes = 8;  // light_vertices' vertices: 16 with AVX-512
};

LightingSetup setup_lighting(Context& ctx);

// STATE_NORMAL_SCALE (light.c update_modelview_scale).
float normal_scale(const TrackedMatrix& mv, bool eye_space);

}  // namespace fgl::tnl
