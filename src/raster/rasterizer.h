// The rasterizer's interface: triangles, lines and points in window space,
// set up by llvmpipe's rules to the bit (lp_setup_tri.c, lp_setup_line.c,
// lp_setup_point.c, lp_state_setup.c) and shaded by one set of fragment
// kernels (lp_bld_interp.c and the per-fragment operations).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>

#include "raster/framebuffer.h"
#include "raster/texture_sample.h"

namespace fgl::raster {

// A vertex after the viewport transform, in the framebuffer's y-down window
// space; `oow` is 1/w_clip. Colours are already clamped by the vertex stage;
// `spec` is the secondary colour (GL_SEPARATE_SPECULAR_COLOR only).
// Each unit's texture coordinate of one vertex.
using TexCoordSet = std::array<std::array<float, 4>, kMaxTextureUnits>;

struct RasterVertex {
  float x, y, z, oow;
  std::array<float, 4> color;
  std::array<float, 4> spec;
  float fog = 0.0f;  // the fog coordinate (GL_FOG only)
  float point_size = 0.0f;  // with GL_POINT_DISTANCE_ATTENUATION only
  // The texture coordinates, for the units of Context::texcoord_units only
  // (the others are undefined: no one reads them); nullptr when no unit's
  // are kept. Out of line, so that an untextured vertex stays as small as
  // it was before multitexture (the vertex stage's stores are its cost).
  const TexCoordSet* texcoords = nullptr;
  const std::array<float, 4>& texcoord(size_t unit) const { return (*texcoords)[unit]; }
};

// The per-draw pipeline key: everything setup and the kernels branch on is
// resolved here once, never per pixel. Lines and points read the fragment
// state and ignore facing, culling and polygon offset.
struct RasterKey {
  bool fused_mul_add = false;  // the CPU's llvm.fmuladd semantics
  // FIXEDGL_PRECISION=fast: triangles interpolate colours and fog affinely.
  bool affine = false;
  bool flat = false;           // GL_FLAT: the provoking vertex's colour
  // The fragment colour is a constant (unlit, colour not a vertex attribute:
  // the fixed-function fragment program reads the current colour uniform,
  // texenvprogram.c filter_fp_input_mask). Implies the flat kernel.
  bool constant_color = false;
  std::array<float, 4> constant_rgba{};
  bool separate_specular = false;  // add the secondary colour's rgb per pixel
  // The secondary colour is the constant below (GL_COLOR_SUM without a
  // secondary colour attribute: llvmpipe reads a constant, not a varying).
  bool constant_spec = false;
  std::array<float, 4> constant_spec_rgb{};
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool depth_write = false;
  uint32_t color_write_mask = 0xffffffffu;  // per-byte mask over RGBA8
  // GL_ALPHA_TEST: llvmpipe tests in the colour buffer's precision, the
  // fragment's alpha byte against the reference converted the same way
  // (lp_bld_alpha.c), before the depth test may write. Both operands are
  // clamped by lp_build_clamp, which turns NaN into 1.
  bool alpha_test = false;
  GLenum alpha_func = GL_ALWAYS;
  uint8_t alpha_ref = 0;
  // glPolygonOffset as llvmpipe's setup computes it (lp_state_setup.c
  // lp_do_offset_tri). llvmpipe ignores which of the three offset enables
  // is on: any of them, with a nonzero factor or units, offsets triangles.
  bool polygon_offset = false;
  float offset_units = 0.0f;  // units * 2 * mrd (minimum resolvable depth)
  float offset_scale = 0.0f;  // the factor
  // GL_STENCIL_TEST on a buffer with stencil bits; [0] front, [1] back.
  // Masks and reference are already cut to the buffer's 8 bits.
  struct Stencil {
    GLenum func, fail, zfail, zpass;
    uint32_t ref, value_mask, write_mask;
  };
  bool stencil_test = false;
  std::array<Stencil, 2> stencil{};
  // GL_COLOR_LOGIC_OP, which replaces blending (lp_build_logicop on bytes).
  bool logic_op = false;
  GLenum logic_op_mode = GL_COPY;
  // GL_BLEND, per channel R, G, B, A: the RGB state for the first three,
  // the alpha state for the last; the constant colour in bytes.
  bool blend = false;
  std::array<GLenum, 4> blend_src{}, blend_dst{}, blend_equation{};
  std::array<uint8_t, 4> blend_constant{};
  // GL_FOG as the fixed-function fragment program applies it
  // (ff_fragment_shader.cpp emit_fog_instructions) to the colour sum:
  // kFogNone or the mode; fog_params are STATE_FOG_PARAMS_OPTIMIZED
  // (-1/(end-start), end/(end-start), density/ln 2, density/sqrt(ln 2)).
  int fog_mode = 0;
  // GL_POLYGON_STIPPLE (triangles only): the draw module's pstipple stage
  // kills fragments whose pattern bit is clear, before every other test.
  bool polygon_stipple = false;
  std::array<uint32_t, 32> stipple_rows{};
  std::array<float, 4> fog_params{};
  std::array<float, 3> fog_color{};
  // GL_TEXTURE_1D/2D with a complete texture: the fragment colour goes
  // through the texture environment (nullptr: the untextured kernels).
  // Points at the context's per-draw sampler, valid for the draw.
  const TextureUnits* texture = nullptr;
  // The texture coordinates of textured boxes (fill_run), per unit:
  // glDrawPixels' fragments sample at unit 0's current texture coordinates,
  // which the drawpixels lowering reads as a constant in place of the
  // varying (nir_lower_drawpixels lower_texcoord, STATE_CURRENT_ATTRIB TEX0),
  // with neither the texture matrix nor texgen; the other units' current
  // ones likewise (not measured against Mesa).
  TexCoordSet constant_texcoords{};
  // Facing: llvmpipe's ccw_is_frontface and which faces survive culling.
  bool ccw_is_front = false;
  bool draw_front = true;
  bool draw_back = true;
};

enum FogMode { kFogNone = 0, kFogLinear = 1, kFogExp = 2, kFogExp2 = 3 };

struct DrawTarget {
  Framebuffer* fb = nullptr;
  // Pixels outside [x0,x1) x [y0,y1) are never touched (framebuffer bounds,
  // later the scissor), in framebuffer rows.
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  // The active GL_SAMPLES_PASSED query's count, or nullptr: each fragment
  // that survives every test up to the colour write adds one.
  uint64_t* samples_passed = nullptr;
  // The colour buffers written (ColorBufferBits, existing ones only):
  // glDrawBuffer(GL_FRONT_AND_BACK) writes two, as llvmpipe blends and
  // masks each of its colour buffers on its own.
  uint8_t color_buffers = kFrontLeftBuffer;
};

// The pixels of the colour buffers a draw writes: one, or with
// GL_FRONT_AND_BACK the back and then the front.
struct DrawColors {
  uint32_t* first;
  uint32_t* second;
};

inline DrawColors draw_colors(const DrawTarget& target) {
  Framebuffer& fb = *target.fb;
  if (target.color_buffers == (kFrontLeftBuffer | kBackLeftBuffer))
    return {fb.pixels(kBackLeftBuffer), fb.pixels(kFrontLeftBuffer)};
  return {fb.pixels(target.color_buffers), nullptr};
}

// Rasterizes one triangle; v2 is the provoking vertex (GL's last-vertex
// convention), whose colour flat shading uses.
void draw_triangle(const RasterKey& key, const DrawTarget& target, const RasterVertex& v0,
                   const RasterVertex& v1, const RasterVertex& v2);

// Rasterizes one line segment from v1 to v2 (v2 provoking) of the given
// width (already clamped to [1, 255]), llvmpipe's non-rectangular lines:
// a parallelogram whose ends follow the diamond-exit rule.
void draw_line(const RasterKey& key, const DrawTarget& target, const RasterVertex& v1,
               const RasterVertex& v2, float width);

// Rasterizes one point of the given size (already clamped to [1, 255]) by
// GL's legacy square-point rule (GL 2.1 3.3.1, lp_setup_point.c).
void draw_point(const RasterKey& key, const DrawTarget& target, const RasterVertex& v,
                float size);

}  // namespace fgl::raster
