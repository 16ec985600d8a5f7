#include "tnl/raster_pos.h"

#include <cmath>

#include "numerics/numerics.h"
#include "tnl/assembly.h"
#include "tnl/feedback.h"
#include "tnl/lighting.h"

namespace fgl::tnl {

namespace {

// viewclip_point_near_z / far_z / xy: ordered comparisons, so a NaN
// coordinate passes, as in Mesa.
bool inside_view_volume(const Vec4& c) {
  if (c[2] < -c[3] || c[2] > c[3]) return false;
  return !(c[0] > c[3] || c[0] < -c[3] || c[1] > c[3] || c[1] < -c[3]);
}

// userclip_point: a C dot product with each enabled clip-space plane; only
// a negative one (not NaN) fails.
bool inside_user_planes(const DerivedState& d, const Vec4& c) {
  for (uint32_t m = d.user_clip_mask; m; m &= m - 1) {
    const Vec4& p = d.user_clip_plane[size_t(__builtin_ctz(m))];
    if (c[0] * p[0] + c[1] * p[1] + c[2] * p[2] + c[3] * p[3] < 0.0f) return false;
  }
  return true;
}

// Mesa's CLAMP(x, 0, 1): a NaN becomes 0.
float clamp01(float x) { return x > 0.0f ? (x > 1.0f ? 1.0f : x) : 0.0f; }

// The raster colour with lighting. Mesa computes it with shade_rastpos,
// a C version of the lighting equations; FixedGL evaluates the vertex
// program's arithmetic instead, which can differ in the last bits.
void light_raster_color(Context& ctx, const Vec4& object) {
  const LightingSetup lighting = setup_lighting(ctx);
  LitColors lit;
  MaterialCache material;
  lighting.light_vertex(lighting, object, ctx.current.normal,
                        material.get(lighting, ctx.lighting.material, vertex_color(ctx)), lit);
  for (size_t c = 0; c < 4; ++c) {
    ctx.current.raster_color[c] = clamp01(lit.front0[c]);
    ctx.current.raster_secondary_color[c] = clamp01(lit.front1[c]);
  }
}

}  // namespace

void set_raster_pos(Context& ctx, const Vec4& object) {
  const Vec4 eye = transform_point(ctx.modelview.top().m, object.data());
  const Vec4 clip = transform_point(ctx.projection.top().m, eye.data());
  CurrentState& cur = ctx.current;
  cur.raster_pos_valid = inside_view_volume(clip) && inside_user_planes(ctx.validate(), clip);
  if (!cur.raster_pos_valid) return;
  // _mesa_get_viewport_xform in GL's y-up window space.
  const ViewportState& vp = ctx.viewport;
  const float half_w = 0.5f * float(vp.width), half_h = 0.5f * float(vp.height);
  const float scale[3] = {half_w, half_h, float(0.5 * (double(vp.far_val) - vp.near_val))};
  const float translate[3] = {half_w + float(vp.x), half_h + float(vp.y),
                              float(0.5 * (double(vp.near_val) + vp.far_val))};
  const float d = clip[3] == 0.0f ? 1.0f : 1.0f / clip[3];
  for (size_t k = 0; k < 3; ++k) cur.raster_pos[k] = clip[k] * d * scale[k] + translate[k];
  cur.raster_pos[3] = clip[3];
  cur.raster_distance = ctx.fog.coordinate_source == GL_FOG_COORD
                            ? cur.fog_coord
                            : std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
  if (ctx.lighting.lighting) {
    light_raster_color(ctx, object);
  } else {
    cur.raster_color = vertex_color(ctx);  // unclamped, as Mesa copies them
    cur.raster_secondary_color = cur.secondary_color;
  }
  // Every unit's coordinate through its texture matrix (Mesa's
  // _mesa_RasterPos: all MaxTextureCoordUnits, without texgen).
  for (size_t u = 0; u < size_t(kMaxTextureUnits); ++u)
    cur.raster_texcoord[u] = transform_point(ctx.texture_matrix[u].top().m, cur.texcoord[u].data());
  if (ctx.render_mode == GL_SELECT) select_hit(ctx, cur.raster_pos[2]);
}

void set_window_pos(Context& ctx, float x, float y, float z) {
  CurrentState& cur = ctx.current;
  const ViewportState& vp = ctx.viewport;
  cur.raster_pos = {x, y, clamp01(z) * (vp.far_val - vp.near_val) + vp.near_val, 1.0f};
  cur.raster_pos_valid = true;
  cur.raster_distance = ctx.fog.coordinate_source == GL_FOG_COORD ? cur.fog_coord : 0.0f;
  const Vec4 color = vertex_color(ctx);
  for (size_t c = 0; c < 4; ++c) {
    cur.raster_color[c] = clamp01(color[c]);
    cur.raster_secondary_color[c] = clamp01(cur.secondary_color[c]);
  }
  cur.raster_texcoord = cur.texcoord;
  if (ctx.render_mode == GL_SELECT) select_hit(ctx, cur.raster_pos[2]);
}

}  // namespace fgl::tnl
