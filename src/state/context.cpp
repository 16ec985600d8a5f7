#include "state/context.h"

#include "lists/display_list.h"
#include "numerics/numerics.h"
#include "state/shared.h"

namespace fgl {

__thread Context* t_current_context __attribute__((tls_model("initial-exec"))) = nullptr;

const uint8_t kZeroElement[64] = {};

void set_current_context(Context* ctx) { t_current_context = ctx; }

Material default_material() {
  Material m;
  for (int face = 0; face < 2; ++face) {
    m[kMatFrontAmbient + face] = {0.2f, 0.2f, 0.2f, 1.0f};
    m[kMatFrontDiffuse + face] = {0.8f, 0.8f, 0.8f, 1.0f};
    m[kMatFrontSpecular + face] = {0.0f, 0.0f, 0.0f, 1.0f};
    m[kMatFrontEmission + face] = {0.0f, 0.0f, 0.0f, 1.0f};
    m[kMatFrontShininess + face] = {0.0f, 0.0f, 0.0f, 0.0f};
    m[kMatFrontIndexes + face] = {0.0f, 1.0f, 1.0f, 0.0f};
  }
  return m;
}

// GL_LIGHT0 alone is white (light.c init_light).
LightingState::LightingState() {
  lights[0].diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
  lights[0].specular = {1.0f, 1.0f, 1.0f, 1.0f};
}

Context::Context()
    : lists(std::make_unique<lists::ListState>()), shared(std::make_shared<SharedState>()) {
  derived.fused_mul_add = numerics::cpu_has_fma();
}

Context::~Context() = default;

MatrixStack& Context::current_matrix_stack() {
  switch (transform.matrix_mode) {
    case GL_PROJECTION: return projection;
    case GL_TEXTURE: return texture_matrix[size_t(texture.active_unit)];
    default: return modelview;
  }
}

const DerivedState& Context::validate() {
  if (!dirty) return derived;
  // MVP = P x MV on the CPU, after both are analysed (main/state.c
  // _mesa_update_modelview_project).
  modelview.top().analyse();
  projection.top().analyse();
  derived.mvp = multiply(projection.top(), modelview.top()).m;
  derived.texture_matrix = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    TrackedMatrix& m = texture_matrix[size_t(u)].top();
    m.analyse();
    if (m.type != MatrixType::kIdentity) derived.texture_matrix |= 1u << u;
  }
  derived.user_clip_mask = 0;
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (!transform.clip_plane_enabled[size_t(i)]) continue;
    derived.user_clip_mask |= 1u << i;
    derived.user_clip_plane[size_t(i)] =
        transform_vector(transform.clip_plane[size_t(i)], projection.top().inv);
  }

  // _mesa_get_viewport_xform: half extents in float, depth terms in double;
  // then the y flip of st_atom_viewport.c for a y-top framebuffer.
  const float half_w = 0.5f * float(viewport.width);
  const float half_h = 0.5f * float(viewport.height);
  const int fb_height = draw_buffer ? draw_buffer->height : 0;
  derived.scale[0] = half_w;
  derived.translate[0] = half_w + float(viewport.x);
  derived.scale[1] = -half_h;
  derived.translate[1] = float(fb_height) - (half_h + float(viewport.y));
  const double n = viewport.near_val, f = viewport.far_val;
  derived.scale[2] = float(0.5 * (f - n));
  derived.translate[2] = float(0.5 * (n + f));
  dirty = false;
  return derived;
}

}  // namespace fgl
