#include "state/get_table.h"

#include <algorithm>

#include "lists/display_list.h"
#include "numerics/numerics.h"
#include "state/attrib_stack.h"
#include "state/enables.h"
#include "tnl/assembly.h"

namespace fgl {

namespace {

void push_matrix(const Mat4& m, GetValues& out) {
  for (float f : m.m) out.push(f);
}

void push_vec4(const Vec4& v, GetValues& out) {
  for (float f : v) out.push(f);
}

const Framebuffer* fb(const Context& c) { return c.draw_buffer; }
int color_bits(const Context& c) { return fb(c) ? 8 : 0; }
int accum_bits(const Context& c) { return fb(c) && fb(c)->has_accum() ? Framebuffer::kAccumBits : 0; }

// _mesa_get_stencil_ref: the reference clamped to the draw buffer's range.
GLint stencil_ref(const Context& c, int face) {
  const int max = fb(c) ? (1 << fb(c)->stencil_bits()) - 1 : 0;
  return std::clamp(c.stencil.face[size_t(face)].ref, 0, max);
}

// Stack depths count the top entry, as glGet reports them.
#define FGL_GET(pname, kind, expr) \
  GetParam { pname, GetKind::kind, [](const Context& c, GetValues& out) { (void)c; expr; } }

// Matrices convert to integers like colours, as Mesa does (get.c TYPE_MATRIX).
const GetParam kGetParams[] = {
    FGL_GET(GL_MATRIX_MODE, kInteger, out.push(c.transform.matrix_mode)),
    FGL_GET(GL_MODELVIEW_MATRIX, kNormalized, push_matrix(c.modelview.top().m, out)),
    FGL_GET(GL_PROJECTION_MATRIX, kNormalized, push_matrix(c.projection.top().m, out)),
    FGL_GET(GL_TEXTURE_MATRIX, kNormalized, push_matrix(c.texture_matrix[size_t(c.texture.active_unit)].top().m, out)),
    FGL_GET(GL_TRANSPOSE_MODELVIEW_MATRIX, kNormalized, push_matrix(c.modelview.top().m.transposed(), out)),
    FGL_GET(GL_TRANSPOSE_PROJECTION_MATRIX, kNormalized, push_matrix(c.projection.top().m.transposed(), out)),
    FGL_GET(GL_TRANSPOSE_TEXTURE_MATRIX, kNormalized, push_matrix(c.texture_matrix[size_t(c.texture.active_unit)].top().m.transposed(), out)),
    FGL_GET(GL_MODELVIEW_STACK_DEPTH, kInteger, out.push(double(c.modelview.entries.size()))),
    FGL_GET(GL_PROJECTION_STACK_DEPTH, kInteger, out.push(double(c.projection.entries.size()))),
    FGL_GET(GL_TEXTURE_STACK_DEPTH, kInteger, out.push(double(c.texture_matrix[size_t(c.texture.active_unit)].entries.size()))),
    FGL_GET(GL_MAX_MODELVIEW_STACK_DEPTH, kInteger, out.push(kMaxModelviewStackDepth)),
    FGL_GET(GL_MAX_PROJECTION_STACK_DEPTH, kInteger, out.push(kMaxProjectionStackDepth)),
    FGL_GET(GL_MAX_TEXTURE_STACK_DEPTH, kInteger, out.push(kMaxTextureStackDepth)),
    FGL_GET(GL_MAX_TEXTURE_SIZE, kInteger, out.push(kMaxTextureSize)),
    FGL_GET(GL_MAX_TEXTURE_UNITS, kInteger, out.push(kMaxTextureUnits)),
    FGL_GET(GL_ACTIVE_TEXTURE, kInteger, out.push(double(GL_TEXTURE0 + c.texture.active_unit))),
    FGL_GET(GL_CLIENT_ACTIVE_TEXTURE, kInteger,
            out.push(double(GL_TEXTURE0 + c.arrays.client_active_texture))),
    FGL_GET(GL_TEXTURE_BINDING_1D, kInteger,
            out.push(c.texture.active().binding_1d ? c.texture.active().binding_1d->name : 0)),
    FGL_GET(GL_TEXTURE_BINDING_2D, kInteger,
            out.push(c.texture.active().binding_2d ? c.texture.active().binding_2d->name : 0)),
    FGL_GET(GL_TEXTURE_BINDING_3D, kInteger,
            out.push(c.texture.active().binding_3d ? c.texture.active().binding_3d->name : 0)),
    FGL_GET(GL_MAX_3D_TEXTURE_SIZE, kInteger, out.push(kMax3DTextureSize)),
    FGL_GET(GL_VIEWPORT, kInteger,
            (out.push(c.viewport.x), out.push(c.viewport.y), out.push(c.viewport.width),
             out.push(c.viewport.height))),
    FGL_GET(GL_SCISSOR_BOX, kInteger,
            (out.push(c.scissor.x), out.push(c.scissor.y), out.push(c.scissor.width),
             out.push(c.scissor.height))),
    FGL_GET(GL_MAX_CLIP_PLANES, kInteger, out.push(kMaxClipPlanes)),
    FGL_GET(GL_MAX_VIEWPORT_DIMS, kInteger, (out.push(kMaxViewportDim), out.push(kMaxViewportDim))),
    FGL_GET(GL_DEPTH_RANGE, kNormalized, (out.push(c.viewport.near_val), out.push(c.viewport.far_val))),
    // Stored unclamped, reported clamped (fixed-point buffers clamp colours).
    FGL_GET(GL_COLOR_CLEAR_VALUE, kNormalized,
            for (float f : c.color_buffer.clear) out.push(f < 0.0f ? 0.0f : (f > 1.0f ? 1.0f : f))),
    FGL_GET(GL_COLOR_WRITEMASK, kBoolean,
            for (bool b : c.color_buffer.write_mask) out.push(b ? 1 : 0)),
    FGL_GET(GL_DEPTH_CLEAR_VALUE, kNormalized, out.push(c.depth.clear)),
    FGL_GET(GL_DEPTH_FUNC, kInteger, out.push(c.depth.func)),
    FGL_GET(GL_LINE_WIDTH, kFloat, out.push(c.line.width)),
    FGL_GET(GL_FOG_MODE, kInteger, out.push(c.fog.mode)),
    FGL_GET(GL_FOG_DENSITY, kFloat, out.push(c.fog.density)),
    FGL_GET(GL_FOG_START, kFloat, out.push(c.fog.start)),
    FGL_GET(GL_FOG_END, kFloat, out.push(c.fog.end)),
    FGL_GET(GL_FOG_INDEX, kFloat, out.push(c.fog.index)),
    FGL_GET(GL_FOG_COLOR, kNormalized, push_vec4(c.fog.color, out)),
    FGL_GET(GL_FOG_COORD_SRC, kInteger, out.push(c.fog.coordinate_source)),
    FGL_GET(GL_FOG_DISTANCE_MODE_NV, kInteger, out.push(c.fog.distance_mode)),
    FGL_GET(GL_LINE_STIPPLE_PATTERN, kInteger, out.push(c.line.stipple_pattern)),
    FGL_GET(GL_LINE_STIPPLE_REPEAT, kInteger, out.push(c.line.stipple_factor)),
    FGL_GET(GL_POINT_SIZE, kFloat, out.push(c.point.size)),
    // The sizes the rasterizer takes; smooth and aliased ranges are equal.
    FGL_GET(GL_LINE_WIDTH_RANGE, kFloat, (out.push(kMinLineWidth), out.push(kMaxLineWidth))),
    FGL_GET(GL_ALIASED_LINE_WIDTH_RANGE, kFloat,
            (out.push(kMinLineWidth), out.push(kMaxLineWidth))),
    FGL_GET(GL_LINE_WIDTH_GRANULARITY, kFloat, out.push(kSizeGranularity)),
    FGL_GET(GL_POINT_SIZE_MIN, kFloat, out.push(c.point.min_size)),
    FGL_GET(GL_POINT_SIZE_MAX, kFloat, out.push(c.point.max_size)),
    FGL_GET(GL_POINT_FADE_THRESHOLD_SIZE, kFloat, out.push(c.point.fade_threshold)),
    FGL_GET(GL_POINT_DISTANCE_ATTENUATION, kFloat,
            (out.push(c.point.attenuation[0]), out.push(c.point.attenuation[1]),
             out.push(c.point.attenuation[2]))),
    FGL_GET(GL_POINT_SIZE_RANGE, kFloat, (out.push(kMinPointSize), out.push(kMaxPointSize))),
    FGL_GET(GL_ALIASED_POINT_SIZE_RANGE, kFloat,
            (out.push(kMinPointSize), out.push(kMaxPointSize))),
    FGL_GET(GL_POINT_SIZE_GRANULARITY, kFloat, out.push(kSizeGranularity)),
    FGL_GET(GL_POLYGON_OFFSET_FACTOR, kFloat, out.push(c.polygon.offset_factor)),
    FGL_GET(GL_POLYGON_OFFSET_UNITS, kFloat, out.push(c.polygon.offset_units)),
    FGL_GET(GL_ALPHA_TEST_FUNC, kInteger, out.push(c.color_buffer.alpha_func)),
    // Mesa's CLAMP (util/macros.h) turns NaN into 0, as clamp01 does.
    FGL_GET(GL_ALPHA_TEST_REF, kNormalized, out.push(numerics::clamp01(c.color_buffer.alpha_ref))),
    FGL_GET(GL_LOGIC_OP_MODE, kInteger, out.push(c.color_buffer.logic_op_mode)),
    FGL_GET(GL_BLEND_SRC, kInteger, out.push(c.color_buffer.blend_src_rgb)),
    FGL_GET(GL_BLEND_DST, kInteger, out.push(c.color_buffer.blend_dst_rgb)),
    FGL_GET(GL_BLEND_SRC_RGB, kInteger, out.push(c.color_buffer.blend_src_rgb)),
    FGL_GET(GL_BLEND_DST_RGB, kInteger, out.push(c.color_buffer.blend_dst_rgb)),
    FGL_GET(GL_BLEND_SRC_ALPHA, kInteger, out.push(c.color_buffer.blend_src_alpha)),
    FGL_GET(GL_BLEND_DST_ALPHA, kInteger, out.push(c.color_buffer.blend_dst_alpha)),
    FGL_GET(GL_BLEND_EQUATION, kInteger, out.push(c.color_buffer.blend_equation_rgb)),
    FGL_GET(GL_BLEND_EQUATION_ALPHA, kInteger, out.push(c.color_buffer.blend_equation_alpha)),
    FGL_GET(GL_BLEND_COLOR, kNormalized, push_vec4(c.color_buffer.blend_color, out)),
    FGL_GET(GL_DEPTH_WRITEMASK, kBoolean, out.push(c.depth.write_mask ? 1 : 0)),
    FGL_GET(GL_STENCIL_CLEAR_VALUE, kInteger, out.push(c.stencil.clear)),
    FGL_GET(GL_STENCIL_FUNC, kInteger, out.push(c.stencil.face[0].func)),
    FGL_GET(GL_STENCIL_REF, kInteger, out.push(stencil_ref(c, 0))),
    FGL_GET(GL_STENCIL_VALUE_MASK, kInteger, out.push(GLint(c.stencil.face[0].value_mask))),
    FGL_GET(GL_STENCIL_WRITEMASK, kInteger, out.push(GLint(c.stencil.face[0].write_mask))),
    FGL_GET(GL_STENCIL_FAIL, kInteger, out.push(c.stencil.face[0].fail)),
    FGL_GET(GL_STENCIL_PASS_DEPTH_FAIL, kInteger, out.push(c.stencil.face[0].zfail)),
    FGL_GET(GL_STENCIL_PASS_DEPTH_PASS, kInteger, out.push(c.stencil.face[0].zpass)),
    FGL_GET(GL_STENCIL_BACK_FUNC, kInteger, out.push(c.stencil.face[1].func)),
    FGL_GET(GL_STENCIL_BACK_REF, kInteger, out.push(stencil_ref(c, 1))),
    FGL_GET(GL_STENCIL_BACK_VALUE_MASK, kInteger, out.push(GLint(c.stencil.face[1].value_mask))),
    FGL_GET(GL_STENCIL_BACK_WRITEMASK, kInteger, out.push(GLint(c.stencil.face[1].write_mask))),
    FGL_GET(GL_STENCIL_BACK_FAIL, kInteger, out.push(c.stencil.face[1].fail)),
    FGL_GET(GL_STENCIL_BACK_PASS_DEPTH_FAIL, kInteger, out.push(c.stencil.face[1].zfail)),
    FGL_GET(GL_STENCIL_BACK_PASS_DEPTH_PASS, kInteger, out.push(c.stencil.face[1].zpass)),
    FGL_GET(GL_SHADE_MODEL, kInteger, out.push(c.lighting.shade_model)),
    FGL_GET(GL_CULL_FACE_MODE, kInteger, out.push(c.polygon.cull_face)),
    FGL_GET(GL_FRONT_FACE, kInteger, out.push(c.polygon.front_face)),
    FGL_GET(GL_POLYGON_MODE, kInteger,
            (out.push(c.polygon.front_mode), out.push(c.polygon.back_mode))),
    FGL_GET(GL_CURRENT_COLOR, kNormalized, push_vec4(tnl::vertex_color(c), out)),
    FGL_GET(GL_CURRENT_TEXTURE_COORDS, kFloat, push_vec4(c.current.texcoord[size_t(c.texture.active_unit)], out)),
    FGL_GET(GL_CURRENT_SECONDARY_COLOR, kNormalized, push_vec4(c.current.secondary_color, out)),
    FGL_GET(GL_CURRENT_FOG_COORD, kFloat, out.push(c.current.fog_coord)),
    FGL_GET(GL_CURRENT_RASTER_POSITION, kFloat, push_vec4(c.current.raster_pos, out)),
    FGL_GET(GL_CURRENT_RASTER_POSITION_VALID, kBoolean, out.push(c.current.raster_pos_valid)),
    FGL_GET(GL_CURRENT_RASTER_COLOR, kNormalized, push_vec4(c.current.raster_color, out)),
    FGL_GET(GL_CURRENT_RASTER_DISTANCE, kFloat, out.push(c.current.raster_distance)),
    FGL_GET(GL_CURRENT_RASTER_TEXTURE_COORDS, kFloat, push_vec4(c.current.raster_texcoord[size_t(c.texture.active_unit)], out)),
    FGL_GET(GL_EDGE_FLAG, kBoolean, out.push(c.current.edge_flag == 1.0f ? 1 : 0)),
    FGL_GET(GL_CURRENT_NORMAL, kNormalized,
            (out.push(c.current.normal[0]), out.push(c.current.normal[1]),
             out.push(c.current.normal[2]))),
    FGL_GET(GL_PERSPECTIVE_CORRECTION_HINT, kInteger, out.push(c.hint.perspective_correction)),
    FGL_GET(GL_POINT_SMOOTH_HINT, kInteger, out.push(c.hint.point_smooth)),
    FGL_GET(GL_LINE_SMOOTH_HINT, kInteger, out.push(c.hint.line_smooth)),
    FGL_GET(GL_POLYGON_SMOOTH_HINT, kInteger, out.push(c.hint.polygon_smooth)),
    FGL_GET(GL_FOG_HINT, kInteger, out.push(c.hint.fog)),
    FGL_GET(GL_RED_BITS, kInteger, out.push(color_bits(c))),
    FGL_GET(GL_GREEN_BITS, kInteger, out.push(color_bits(c))),
    FGL_GET(GL_BLUE_BITS, kInteger, out.push(color_bits(c))),
    FGL_GET(GL_ALPHA_BITS, kInteger, out.push(color_bits(c))),
    FGL_GET(GL_DEPTH_BITS, kInteger, out.push(fb(c) ? fb(c)->depth_bits() : 0)),
    FGL_GET(GL_STENCIL_BITS, kInteger, out.push(fb(c) ? fb(c)->stencil_bits() : 0)),
    FGL_GET(GL_ACCUM_RED_BITS, kInteger, out.push(accum_bits(c))),
    FGL_GET(GL_ACCUM_GREEN_BITS, kInteger, out.push(accum_bits(c))),
    FGL_GET(GL_ACCUM_BLUE_BITS, kInteger, out.push(accum_bits(c))),
    FGL_GET(GL_ACCUM_ALPHA_BITS, kInteger, out.push(accum_bits(c))),
    FGL_GET(GL_ACCUM_CLEAR_VALUE, kNormalized, push_vec4(c.accum.clear, out)),
    FGL_GET(GL_RGBA_MODE, kBoolean, out.push(1)),
    FGL_GET(GL_INDEX_MODE, kBoolean, out.push(0)),
    FGL_GET(GL_DOUBLEBUFFER, kBoolean, out.push(c.draw_buffer && c.draw_buffer->double_buffered)),
    FGL_GET(GL_DRAW_BUFFER, kInteger, out.push(c.color_buffer.draw_buffer)),
    FGL_GET(GL_READ_BUFFER, kInteger, out.push(c.pixel_mode.read_buffer)),
    FGL_GET(GL_ZOOM_X, kFloat, out.push(c.pixel_mode.zoom_x)),
    FGL_GET(GL_ZOOM_Y, kFloat, out.push(c.pixel_mode.zoom_y)),
    FGL_GET(GL_RED_SCALE, kFloat, out.push(c.pixel_mode.scale[0])),
    FGL_GET(GL_GREEN_SCALE, kFloat, out.push(c.pixel_mode.scale[1])),
    FGL_GET(GL_BLUE_SCALE, kFloat, out.push(c.pixel_mode.scale[2])),
    FGL_GET(GL_ALPHA_SCALE, kFloat, out.push(c.pixel_mode.scale[3])),
    FGL_GET(GL_RED_BIAS, kFloat, out.push(c.pixel_mode.bias[0])),
    FGL_GET(GL_GREEN_BIAS, kFloat, out.push(c.pixel_mode.bias[1])),
    FGL_GET(GL_BLUE_BIAS, kFloat, out.push(c.pixel_mode.bias[2])),
    FGL_GET(GL_ALPHA_BIAS, kFloat, out.push(c.pixel_mode.bias[3])),
    FGL_GET(GL_DEPTH_SCALE, kFloat, out.push(c.pixel_mode.depth_scale)),
    FGL_GET(GL_DEPTH_BIAS, kFloat, out.push(c.pixel_mode.depth_bias)),
    FGL_GET(GL_MAP_COLOR, kBoolean, out.push(c.pixel_mode.map_color)),
    FGL_GET(GL_MAP_STENCIL, kBoolean, out.push(c.pixel_mode.map_stencil)),
    FGL_GET(GL_INDEX_SHIFT, kInteger, out.push(c.pixel_mode.index_shift)),
    FGL_GET(GL_INDEX_OFFSET, kInteger, out.push(c.pixel_mode.index_offset)),
    FGL_GET(GL_MAX_PIXEL_MAP_TABLE, kInteger, out.push(kMaxPixelMapTable)),
    FGL_GET(GL_PIXEL_MAP_I_TO_I_SIZE, kInteger, out.push(c.pixel_maps.map[0].size)),
    FGL_GET(GL_PIXEL_MAP_S_TO_S_SIZE, kInteger, out.push(c.pixel_maps.map[1].size)),
    FGL_GET(GL_PIXEL_MAP_I_TO_R_SIZE, kInteger, out.push(c.pixel_maps.map[2].size)),
    FGL_GET(GL_PIXEL_MAP_I_TO_G_SIZE, kInteger, out.push(c.pixel_maps.map[3].size)),
    FGL_GET(GL_PIXEL_MAP_I_TO_B_SIZE, kInteger, out.push(c.pixel_maps.map[4].size)),
    FGL_GET(GL_PIXEL_MAP_I_TO_A_SIZE, kInteger, out.push(c.pixel_maps.map[5].size)),
    FGL_GET(GL_PIXEL_MAP_R_TO_R_SIZE, kInteger, out.push(c.pixel_maps.map[6].size)),
    FGL_GET(GL_PIXEL_MAP_G_TO_G_SIZE, kInteger, out.push(c.pixel_maps.map[7].size)),
    FGL_GET(GL_PIXEL_MAP_B_TO_B_SIZE, kInteger, out.push(c.pixel_maps.map[8].size)),
    FGL_GET(GL_PIXEL_MAP_A_TO_A_SIZE, kInteger, out.push(c.pixel_maps.map[9].size)),
    FGL_GET(GL_AUX_BUFFERS, kInteger, out.push(0)),
    FGL_GET(GL_STEREO, kBoolean, out.push(0)),
    FGL_GET(GL_SUBPIXEL_BITS, kInteger, out.push(8)),
    FGL_GET(GL_MAX_LIGHTS, kInteger, out.push(kMaxLights)),
    FGL_GET(GL_MAX_LIST_NESTING, kInteger, out.push(lists::kMaxListNesting)),
    FGL_GET(GL_MAX_NAME_STACK_DEPTH, kInteger, out.push(kMaxNameStackDepth)),
    FGL_GET(GL_MAX_EVAL_ORDER, kInteger, out.push(kMaxEvalOrder)),
    FGL_GET(GL_MAP1_GRID_DOMAIN, kFloat, (out.push(c.eval.grid1_u1), out.push(c.eval.grid1_u2))),
    FGL_GET(GL_MAP1_GRID_SEGMENTS, kInteger, out.push(c.eval.grid1_un)),
    FGL_GET(GL_MAP2_GRID_DOMAIN, kFloat,
            (out.push(c.eval.grid2_u1), out.push(c.eval.grid2_u2), out.push(c.eval.grid2_v1),
             out.push(c.eval.grid2_v2))),
    FGL_GET(GL_MAP2_GRID_SEGMENTS, kInteger, (out.push(c.eval.grid2_un), out.push(c.eval.grid2_vn))),
    FGL_GET(GL_NAME_STACK_DEPTH, kInteger, out.push(c.selection.depth)),
    FGL_GET(GL_RENDER_MODE, kInteger, out.push(c.render_mode)),
    FGL_GET(GL_SELECTION_BUFFER_SIZE, kInteger, out.push(c.selection.size)),
    FGL_GET(GL_FEEDBACK_BUFFER_SIZE, kInteger, out.push(c.feedback.size)),
    FGL_GET(GL_FEEDBACK_BUFFER_TYPE, kInteger, out.push(c.feedback.type)),
    FGL_GET(GL_ATTRIB_STACK_DEPTH, kInteger, out.push(double(c.attrib_stack.size()))),
    FGL_GET(GL_MAX_ATTRIB_STACK_DEPTH, kInteger, out.push(kMaxAttribStackDepth)),
    FGL_GET(GL_CLIENT_ATTRIB_STACK_DEPTH, kInteger, out.push(double(c.client_attrib_stack.size()))),
    FGL_GET(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, kInteger, out.push(kMaxClientAttribStackDepth)),
    // Vertex-array state (GL 1.1 table 6.6); the pointers are glGetPointerv's.
    FGL_GET(GL_VERTEX_ARRAY_SIZE, kInteger, out.push(c.arrays.vertex.size)),
    FGL_GET(GL_VERTEX_ARRAY_TYPE, kInteger, out.push(c.arrays.vertex.type)),
    FGL_GET(GL_VERTEX_ARRAY_STRIDE, kInteger, out.push(c.arrays.vertex.stride)),
    FGL_GET(GL_NORMAL_ARRAY_TYPE, kInteger, out.push(c.arrays.normal.type)),
    FGL_GET(GL_NORMAL_ARRAY_STRIDE, kInteger, out.push(c.arrays.normal.stride)),
    FGL_GET(GL_COLOR_ARRAY_SIZE, kInteger, out.push(c.arrays.color.size)),
    FGL_GET(GL_COLOR_ARRAY_TYPE, kInteger, out.push(c.arrays.color.type)),
    FGL_GET(GL_COLOR_ARRAY_STRIDE, kInteger, out.push(c.arrays.color.stride)),
    FGL_GET(GL_TEXTURE_COORD_ARRAY_SIZE, kInteger, out.push(c.arrays.texcoord[size_t(c.arrays.client_active_texture)].size)),
    FGL_GET(GL_TEXTURE_COORD_ARRAY_TYPE, kInteger, out.push(c.arrays.texcoord[size_t(c.arrays.client_active_texture)].type)),
    FGL_GET(GL_TEXTURE_COORD_ARRAY_STRIDE, kInteger, out.push(c.arrays.texcoord[size_t(c.arrays.client_active_texture)].stride)),
    FGL_GET(GL_EDGE_FLAG_ARRAY_STRIDE, kInteger, out.push(c.arrays.edge_flag.stride)),
    FGL_GET(GL_SECONDARY_COLOR_ARRAY_SIZE, kInteger, out.push(c.arrays.secondary_color.size)),
    FGL_GET(GL_SECONDARY_COLOR_ARRAY_TYPE, kInteger, out.push(c.arrays.secondary_color.type)),
    FGL_GET(GL_SECONDARY_COLOR_ARRAY_STRIDE, kInteger, out.push(c.arrays.secondary_color.stride)),
    FGL_GET(GL_FOG_COORD_ARRAY_TYPE, kInteger, out.push(c.arrays.fog_coord.type)),
    FGL_GET(GL_FOG_COORD_ARRAY_STRIDE, kInteger, out.push(c.arrays.fog_coord.stride)),
    FGL_GET(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, kInteger,
            out.push(c.arrays.secondary_color.buffer_name)),
    FGL_GET(GL_FOG_COORD_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.fog_coord.buffer_name)),
    FGL_GET(GL_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.array_buffer)),
    FGL_GET(GL_ELEMENT_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.element_array_buffer)),
    FGL_GET(GL_VERTEX_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.vertex.buffer_name)),
    FGL_GET(GL_NORMAL_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.normal.buffer_name)),
    FGL_GET(GL_COLOR_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.color.buffer_name)),
    FGL_GET(GL_INDEX_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.index.buffer_name)),
    FGL_GET(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, kInteger,
            out.push(c.arrays.texcoord[size_t(c.arrays.client_active_texture)].buffer_name)),
    FGL_GET(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, kInteger, out.push(c.arrays.edge_flag.buffer_name)),
    FGL_GET(GL_INDEX_ARRAY_TYPE, kInteger, out.push(c.arrays.index.type)),
    FGL_GET(GL_INDEX_ARRAY_STRIDE, kInteger, out.push(c.arrays.index.stride)),
    // Mesa keeps these names in GLint fields (get_hash_params.py CONTEXT_INT):
    // names past INT_MAX come back negative, from every glGet*v.
    FGL_GET(GL_LIST_BASE, kInteger, out.push(GLint(c.lists->base))),
    FGL_GET(GL_LIST_INDEX, kInteger, out.push(GLint(c.lists->compiler ? c.lists->compiler->name : 0))),
    FGL_GET(GL_LIST_MODE, kInteger, out.push(c.lists->compiler ? c.lists->compiler->mode : 0)),
    FGL_GET(GL_LIGHT_MODEL_AMBIENT, kNormalized, push_vec4(c.lighting.model_ambient, out)),
    FGL_GET(GL_LIGHT_MODEL_LOCAL_VIEWER, kBoolean, out.push(c.lighting.local_viewer ? 1 : 0)),
    FGL_GET(GL_LIGHT_MODEL_TWO_SIDE, kBoolean, out.push(c.lighting.two_side ? 1 : 0)),
    FGL_GET(GL_LIGHT_MODEL_COLOR_CONTROL, kInteger, out.push(c.lighting.color_control)),
    FGL_GET(GL_COLOR_MATERIAL_FACE, kInteger, out.push(c.lighting.color_material_face)),
    FGL_GET(GL_COLOR_MATERIAL_PARAMETER, kInteger, out.push(c.lighting.color_material_mode)),
};

#undef FGL_GET

}  // namespace

bool reads_current_attrib(GLenum pname) {
  switch (pname) {
    case GL_CURRENT_COLOR:
    case GL_CURRENT_NORMAL:
    case GL_CURRENT_TEXTURE_COORDS:
    case GL_CURRENT_INDEX:
    case GL_EDGE_FLAG:
    case GL_CURRENT_SECONDARY_COLOR:
    case GL_CURRENT_FOG_COORD: return true;
    default: return false;
  }
}

bool get_state(Context& ctx, GLenum pname, GetKind& kind, GetValues& out) {
  out.count = 0;
  for (const GetParam& p : kGetParams) {
    if (p.pname != pname) continue;
    kind = p.kind;
    p.read(ctx, out);
    return true;
  }
  for (const PixelStoreParam& p : kPixelStoreParams) {
    if (p.pname != pname) continue;
    kind = p.is_boolean ? GetKind::kBoolean : GetKind::kInteger;
    out.push((p.pack ? ctx.pack : ctx.unpack).*p.field);
    return true;
  }
  if (const EnableCap* cap = find_enable_cap(pname)) {
    kind = GetKind::kBoolean;
    out.push(enable_flag(ctx, *cap) ? 1 : 0);
    return true;
  }
  if (const ClientArray* array = find_client_array(ctx.arrays, pname)) {
    kind = GetKind::kBoolean;
    out.push(array->enabled ? 1 : 0);
    return true;
  }
  return false;
}

}  // namespace fgl
