#include "state/enables.h"

#include <array>
#include <cstdio>
#include <cstdlib>

namespace fgl {

namespace {

#define FGL_CAP(e, member) \
  EnableCap { e, #e, [](Context& c) -> bool& { return c.member; } }
// A capability of each texture unit: glEnable sets the active unit's.
#define FGL_UNIT_CAP(e, member)                                                  \
  EnableCap {                                                                   \
    e, #e, [](Context& c) -> bool& { return c.texture.active().member; }, true, \
        [](TextureUnitState& u) -> bool& { return u.member; }                   \
  }
#define FGL_PENDING_CAP(e) \
  EnableCap { e, #e, nullptr }

const std::array kEnableCaps = {
    FGL_CAP(GL_DEPTH_TEST, depth.test),
    FGL_CAP(GL_CULL_FACE, polygon.cull),
    FGL_CAP(GL_SCISSOR_TEST, scissor.test),
    FGL_CAP(GL_DITHER, color_buffer.dither),
    FGL_CAP(GL_LIGHTING, lighting.lighting),
    FGL_CAP(GL_NORMALIZE, transform.normalize),
    FGL_CAP(GL_RESCALE_NORMAL, transform.rescale_normal),
    FGL_CAP(GL_ALPHA_TEST, color_buffer.alpha_test),
    FGL_CAP(GL_BLEND, color_buffer.blend),
    FGL_CAP(GL_STENCIL_TEST, stencil.test),
    FGL_CAP(GL_FOG, fog.enabled),
    EnableCap{GL_COLOR_SUM, "GL_COLOR_SUM", [](Context& c) -> bool& { return c.fog.color_sum; }, false},
    FGL_CAP(GL_COLOR_MATERIAL, lighting.color_material),
    FGL_CAP(GL_LIGHT0, lighting.lights[0].enabled),
    FGL_CAP(GL_LIGHT1, lighting.lights[1].enabled),
    FGL_CAP(GL_LIGHT2, lighting.lights[2].enabled),
    FGL_CAP(GL_LIGHT3, lighting.lights[3].enabled),
    FGL_CAP(GL_LIGHT4, lighting.lights[4].enabled),
    FGL_CAP(GL_LIGHT5, lighting.lights[5].enabled),
    FGL_CAP(GL_LIGHT6, lighting.lights[6].enabled),
    FGL_CAP(GL_LIGHT7, lighting.lights[7].enabled),
    FGL_CAP(GL_CLIP_PLANE0, transform.clip_plane_enabled[0]),
    FGL_CAP(GL_CLIP_PLANE1, transform.clip_plane_enabled[1]),
    FGL_CAP(GL_CLIP_PLANE2, transform.clip_plane_enabled[2]),
    FGL_CAP(GL_CLIP_PLANE3, transform.clip_plane_enabled[3]),
    FGL_CAP(GL_CLIP_PLANE4, transform.clip_plane_enabled[4]),
    FGL_CAP(GL_CLIP_PLANE5, transform.clip_plane_enabled[5]),
    FGL_CAP(GL_CLIP_PLANE0 + 6, transform.clip_plane_enabled[6]),
    FGL_CAP(GL_CLIP_PLANE0 + 7, transform.clip_plane_enabled[7]),
    FGL_PENDING_CAP(GL_LINE_SMOOTH),
    FGL_CAP(GL_LINE_STIPPLE, line.stipple),
    FGL_PENDING_CAP(GL_POINT_SMOOTH),
    FGL_PENDING_CAP(GL_POLYGON_SMOOTH),
    FGL_CAP(GL_POLYGON_STIPPLE, polygon.stipple),
    FGL_CAP(GL_POLYGON_OFFSET_FILL, polygon.offset_fill),
    FGL_CAP(GL_POLYGON_OFFSET_LINE, polygon.offset_line),
    FGL_CAP(GL_POLYGON_OFFSET_POINT, polygon.offset_point),
    FGL_CAP(GL_COLOR_LOGIC_OP, color_buffer.logic_op),
    FGL_UNIT_CAP(GL_TEXTURE_1D, enabled_1d),
    FGL_UNIT_CAP(GL_TEXTURE_2D, enabled_2d),
    FGL_UNIT_CAP(GL_TEXTURE_3D, enabled_3d),
    FGL_UNIT_CAP(GL_TEXTURE_GEN_S, gen[0].enabled),
    FGL_UNIT_CAP(GL_TEXTURE_GEN_T, gen[1].enabled),
    FGL_UNIT_CAP(GL_TEXTURE_GEN_R, gen[2].enabled),
    FGL_UNIT_CAP(GL_TEXTURE_GEN_Q, gen[3].enabled),
    // The evaluator maps, in EvalTarget order.
    FGL_CAP(GL_MAP1_COLOR_4 + 0, eval.map1[0]),
    FGL_CAP(GL_MAP1_COLOR_4 + 1, eval.map1[1]),
    FGL_CAP(GL_MAP1_COLOR_4 + 2, eval.map1[2]),
    FGL_CAP(GL_MAP1_COLOR_4 + 3, eval.map1[3]),
    FGL_CAP(GL_MAP1_COLOR_4 + 4, eval.map1[4]),
    FGL_CAP(GL_MAP1_COLOR_4 + 5, eval.map1[5]),
    FGL_CAP(GL_MAP1_COLOR_4 + 6, eval.map1[6]),
    FGL_CAP(GL_MAP1_COLOR_4 + 7, eval.map1[7]),
    FGL_CAP(GL_MAP1_COLOR_4 + 8, eval.map1[8]),
    FGL_CAP(GL_MAP2_COLOR_4 + 0, eval.map2[0]),
    FGL_CAP(GL_MAP2_COLOR_4 + 1, eval.map2[1]),
    FGL_CAP(GL_MAP2_COLOR_4 + 2, eval.map2[2]),
    FGL_CAP(GL_MAP2_COLOR_4 + 3, eval.map2[3]),
    FGL_CAP(GL_MAP2_COLOR_4 + 4, eval.map2[4]),
    FGL_CAP(GL_MAP2_COLOR_4 + 5, eval.map2[5]),
    FGL_CAP(GL_MAP2_COLOR_4 + 6, eval.map2[6]),
    FGL_CAP(GL_MAP2_COLOR_4 + 7, eval.map2[7]),
    FGL_CAP(GL_MAP2_COLOR_4 + 8, eval.map2[8]),
    FGL_CAP(GL_AUTO_NORMAL, eval.auto_normal),
};

#undef FGL_CAP
#undef FGL_UNIT_CAP
#undef FGL_PENDING_CAP

}  // namespace

std::span<const EnableCap> enable_caps() { return kEnableCaps; }

const EnableCap* find_enable_cap(GLenum cap) {
  for (const EnableCap& c : kEnableCaps)
    if (c.cap == cap) return &c;
  return nullptr;
}

ClientArray* find_client_array(ClientArrayState& a, GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return &a.vertex;
    case GL_NORMAL_ARRAY: return &a.normal;
    case GL_COLOR_ARRAY: return &a.color;
    case GL_TEXTURE_COORD_ARRAY: return &a.texcoord[size_t(a.client_active_texture)];
    case GL_EDGE_FLAG_ARRAY: return &a.edge_flag;
    case GL_INDEX_ARRAY: return &a.index;
    case GL_SECONDARY_COLOR_ARRAY: return &a.secondary_color;
    case GL_FOG_COORD_ARRAY: return &a.fog_coord;
    default: return nullptr;
  }
}

bool& enable_flag(Context& ctx, const EnableCap& cap) {
  if (cap.flag) return cap.flag(ctx);
  static const bool debug = std::getenv("FIXEDGL_DEBUG") != nullptr;
  bool& flag = ctx.pending_caps[cap.cap];
  if (debug && !ctx.warned_caps.contains(cap.cap)) {
    ctx.warned_caps.insert(cap.cap);
    std::fprintf(stderr, "FixedGL: %s is accepted but not implemented yet\n", cap.name);
  }
  return flag;
}

}  // namespace fgl
