// Per-fragment operations beyond the depth test: the scissor test on
// triangles and on clears (a scissored clear is drawn as a quad by Mesa's
// state tracker, with the fragment path's colour and depth rounding).
#include "scene.h"
#include "scene_util.h"

#include <cmath>

namespace {

using namespace scene;

void fan(const GLDispatch& gl) {
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.Vertex3f(0.0f, 0.0f, -0.5f);
  for (int i = 0; i <= 8; ++i) {
    const float a = float(i) * 0.785398f;
    gl.Color3f(0.5f + 0.5f * float(i % 2), float(i) / 8.0f, 1.0f - float(i) / 8.0f);
    gl.Vertex3f(0.95f * std::cos(a), 0.95f * std::sin(a), 0.3f);
  }
  gl.End();
}

void scissored(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.Disable(GL_SCISSOR_TEST);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Enable(GL_SCISSOR_TEST);
  // Scissored clears: colour values on rounding ties, a depth that differs
  // between the CPU packing and the quad's fragment conversion.
  gl.Scissor(5, 7, w / 2, h / 3);
  gl.ClearColor(0.5f, 0.25f, 1.0f / 3.0f, 0.7f);
  gl.ClearDepth(0.3);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Scissor(w / 3, -10, w, h / 2 + 10);  // partly outside the window
  gl.ClearColor(0.1f, 0.9f, 0.502f, 1.0f);
  gl.ClearDepth(0.9);  // the CPU packing and the quad give different Z24 here
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Scissor(0, 0, w, h);  // the whole window: a plain clear again
  gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.Clear(GL_STENCIL_BUFFER_BIT);
  // Triangles through two boxes, one empty.
  gl.Scissor(w / 4, h / 4, w / 2, h / 2);
  fan(gl);
  gl.Scissor(10, 10, 0, 5);
  fan(gl);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
  gl.DepthFunc(GL_LESS);
}

// The alpha test with each function: a smooth alpha ramp across a quad
// strip, depth tested, so failing fragments must not write depth either (a
// second, nearer ramp behind them shows through). A flat-shaded strip and an
// unlit constant-colour triangle test the kernels whose alpha is constant.
void alpha_test(const GLDispatch& gl, int w, int h, GLenum func, float ref) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.3f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_ALPHA_TEST);
  gl.AlphaFunc(func, ref);
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 6; ++i) {
    const float x = -0.95f + 1.9f * float(i) / 6.0f;
    gl.Color4f(1.0f, float(i) / 6.0f, 0.2f, 0.0f);
    gl.Vertex3f(x, -0.9f, -0.2f);
    gl.Color4f(0.3f, 1.0f, float(i) / 6.0f, 1.0f);
    gl.Vertex3f(x, 0.3f, -0.2f);
  }
  gl.End();
  gl.AlphaFunc(GL_ALWAYS, 0.0f);
  gl.Begin(GL_TRIANGLES);  // behind the ramp: visible only where it failed
  gl.Color4f(0.9f, 0.9f, 0.9f, 1.0f);
  gl.Vertex3f(-1.0f, -1.0f, 0.5f);
  gl.Vertex3f(1.0f, -1.0f, 0.5f);
  gl.Vertex3f(0.0f, 0.4f, 0.5f);
  gl.End();
  gl.AlphaFunc(func, ref);
  gl.ShadeModel(GL_FLAT);
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 8; ++i) {
    const float x = -0.95f + 1.9f * float(i) / 8.0f;
    gl.Color4f(0.8f, 0.4f, float(i) / 8.0f, float(i) / 8.0f);
    gl.Vertex3f(x, 0.4f, 0.0f);
    gl.Vertex3f(x, 0.65f, 0.0f);
  }
  gl.End();
  gl.ShadeModel(GL_SMOOTH);
  gl.Color4f(0.2f, 0.9f, 0.4f, 0.5f);  // constant colour: alpha 128 in bytes
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(-0.5f, 0.7f, 0.0f);
  gl.Vertex3f(0.5f, 0.7f, 0.0f);
  gl.Vertex3f(0.0f, 0.98f, 0.0f);
  gl.End();
  gl.Disable(GL_ALPHA_TEST);
  gl.AlphaFunc(GL_ALWAYS, 0.0f);
  gl.Disable(GL_DEPTH_TEST);
}

// Blending: an opaque smooth-shaded backdrop whose colour and alpha vary per
// pixel (so every factor sees many byte values), then smooth and flat
// translucent primitives blended over it and over each other.
struct BlendCase {
  const char* name;
  GLenum src_rgb, dst_rgb, src_alpha, dst_alpha;
  GLenum equation_rgb, equation_alpha;
};

void blended(const GLDispatch& gl, int w, int h, const BlendCase& b) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.2f, 0.3f, 0.4f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Begin(GL_QUADS);  // backdrop, alpha from 0 to 1 across
  gl.Color4f(1.0f, 0.0f, 0.5f, 0.0f);
  gl.Vertex3f(-1.0f, -1.0f, 0.5f);
  gl.Color4f(0.0f, 1.0f, 0.2f, 1.0f);
  gl.Vertex3f(0.8f, -1.0f, 0.5f);
  gl.Color4f(0.3f, 0.6f, 1.0f, 0.7f);
  gl.Vertex3f(0.8f, 0.8f, 0.5f);
  gl.Color4f(0.9f, 0.9f, 0.0f, 0.2f);
  gl.Vertex3f(-1.0f, 0.8f, 0.5f);
  gl.End();
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha);
  gl.BlendEquationSeparate(b.equation_rgb, b.equation_alpha);
  gl.BlendColor(0.25f, 0.5f, 0.75f, 0.6f);
  fan(gl);  // smooth, alpha 1 at the centre (glColor3f)
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(0.9f, 0.1f, 0.1f, 0.1f);
  gl.Vertex3f(-0.9f, -0.9f, 0.0f);
  gl.Color4f(0.1f, 0.9f, 0.1f, 0.55f);
  gl.Vertex3f(0.9f, -0.6f, 0.0f);
  gl.Color4f(0.1f, 0.1f, 0.9f, 0.95f);
  gl.Vertex3f(-0.2f, 0.9f, 0.0f);
  gl.End();
  gl.ShadeModel(GL_FLAT);
  gl.Begin(GL_QUADS);
  gl.Color4f(0.7f, 0.3f, 0.9f, 0.35f);
  gl.Vertex3f(0.2f, 0.2f, -0.1f);
  gl.Vertex3f(0.95f, 0.2f, -0.1f);
  gl.Vertex3f(0.95f, 0.95f, -0.1f);
  gl.Vertex3f(0.2f, 0.95f, -0.1f);
  gl.End();
  gl.ShadeModel(GL_SMOOTH);
  gl.BlendFunc(GL_ONE, GL_ZERO);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.Disable(GL_BLEND);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

// Paints every pixel whose stencil value is k (under `value_mask`) with
// palette colour k, k = 0..levels-1, so the colour image shows the stencil
// buffer (which the runner also compares directly).
void show_stencil(const GLDispatch& gl, int levels, GLuint value_mask = 0xff) {
  gl.Disable(GL_DEPTH_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.MatrixMode(GL_MODELVIEW);
  gl.PushMatrix();
  gl.LoadIdentity();
  for (int k = 0; k < levels; ++k) {
    const Color c = palette(k);
    gl.StencilFunc(GL_EQUAL, k, value_mask);
    gl.Color3f(c.r, c.g, c.b);
    gl.Rectf(-1.0f, -1.0f, 1.0f, 1.0f);
  }
  gl.PopMatrix();
}

void reset_stencil(const GLDispatch& gl) {
  gl.Disable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 0, ~0u);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.StencilMask(~0u);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
}

// Overlapping fans counted with GL_INCR (and, past the first, the wrapping
// and inverting ops under value and write masks), then shown by level.
void stencil_counting(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  reset_stencil(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f, 1.0, 0);
  gl.Enable(GL_STENCIL_TEST);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  for (int i = 0; i < 5; ++i) {
    gl.PushMatrix();
    gl.Translatef(-0.5f + 0.25f * float(i), 0.1f * float(i % 2), 0.0f);
    gl.Scalef(0.6f, 0.6f, 1.0f);
    fan(gl);
    gl.PopMatrix();
  }
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_DECR);  // saturates at 0 outside
  gl.Rectf(-1.0f, 0.6f, 1.0f, 1.0f);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);  // 0 wraps to 255
  gl.Rectf(-1.0f, -1.0f, -0.6f, 1.0f);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);  // 255 wraps back to 0 on the overlap
  gl.Rectf(-0.8f, -1.0f, -0.7f, 0.0f);
  gl.StencilMask(0x06);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  gl.Rectf(0.5f, -1.0f, 1.0f, 0.2f);
  gl.StencilMask(0xff);
  gl.StencilFunc(GL_LESS, 2, 0x03);  // (2 & 3) < (s & 3)
  gl.StencilOp(GL_ZERO, GL_KEEP, GL_REPLACE);
  gl.Rectf(0.1f, -0.3f, 0.4f, 0.9f);
  show_stencil(gl, 8, 0x07);
  reset_stencil(gl);
}

// Depth and stencil together: fail / depth-fail / depth-pass ops differ, as in
// a z-fail shadow volume, with depth writes on for the occluders only.
void stencil_depth(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  reset_stencil(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f, 1.0, 3);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.Color3f(0.5f, 0.5f, 0.5f);
  gl.Begin(GL_TRIANGLES);  // an occluder with sloped depth
  gl.Vertex3f(-0.9f, -0.9f, -0.5f);
  gl.Vertex3f(0.9f, -0.7f, 0.6f);
  gl.Vertex3f(0.0f, 0.9f, 0.0f);
  gl.End();
  gl.DepthMask(GL_FALSE);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.StencilFunc(GL_NOTEQUAL, 5, 0xff);
  gl.StencilOp(GL_REPLACE, GL_INCR, GL_DECR);
  gl.PushMatrix();
  gl.Scalef(0.8f, 0.8f, 1.0f);
  fan(gl);  // depth from -0.5 at the centre to 0.3 at the rim
  gl.PopMatrix();
  gl.StencilFunc(GL_GEQUAL, 3, 0xff);  // 3 >= s
  gl.StencilOp(GL_INVERT, GL_REPLACE, GL_INCR);
  gl.Begin(GL_QUADS);
  gl.Vertex3f(-0.4f, -1.0f, 0.2f);
  gl.Vertex3f(0.4f, -1.0f, 0.2f);
  gl.Vertex3f(0.4f, 1.0f, -0.2f);
  gl.Vertex3f(-0.4f, 1.0f, -0.2f);
  gl.End();
  gl.DepthMask(GL_TRUE);
  show_stencil(gl, 8);
  reset_stencil(gl);
}

// Separate front and back state: a closed box drawn without culling counts
// front faces down and back faces up, each with its own function and mask.
void stencil_two_sided(const GLDispatch& gl, int w, int h) {
  reset_stencil(gl);
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f, 1.0, 4);
  gl.Enable(GL_STENCIL_TEST);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.StencilFuncSeparate(GL_FRONT, GL_ALWAYS, 0, 0xff);
  gl.StencilFuncSeparate(GL_BACK, GL_LEQUAL, 2, 0xff);  // 2 <= s
  gl.StencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  gl.StencilOpSeparate(GL_BACK, GL_ZERO, GL_KEEP, GL_INCR_WRAP);
  gl.StencilMaskSeparate(GL_BACK, 0x0f);
  gl.Translatef(0.0f, 0.0f, -3.0f);
  gl.Rotatef(30.0f, 1.0f, 1.0f, 0.0f);
  const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  gl.Begin(GL_QUADS);
  for (const auto& f : faces)
    for (int i : f) gl.Vertex3f(0.7f * v[i][0], 0.7f * v[i][1], 0.7f * v[i][2]);
  gl.End();
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.StencilMask(0xff);
  show_stencil(gl, 8);
  reset_stencil(gl);
}

// Stencil clears under a partial write mask go through the clear quad, and
// take the depth clear with them; a zero mask skips the stencil clear.
void stencil_masked_clear(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  reset_stencil(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f, 1.0, 0x35);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 0x5a, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  fan(gl);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.StencilMask(0x0f);
  gl.ClearStencil(0xc3);
  gl.ClearDepth(0.3);
  gl.Clear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.StencilMask(0x00);
  gl.ClearStencil(0);
  gl.Clear(GL_STENCIL_BUFFER_BIT);  // no effect
  gl.StencilMask(0xff);
  gl.ClearDepth(1.0);
  // 0x35 -> 0x33 outside the fan, 0x5a -> 0x53 inside.
  gl.StencilFunc(GL_EQUAL, 0x33, 0xff);
  gl.Color3f(0.2f, 0.8f, 0.3f);
  gl.Rectf(-1.0f, -1.0f, 1.0f, 1.0f);
  gl.StencilFunc(GL_EQUAL, 0x53, 0xff);
  gl.Color3f(0.9f, 0.3f, 0.6f);
  gl.Rectf(-1.0f, -1.0f, 1.0f, 1.0f);
  reset_stencil(gl);
}

// glPolygonOffset: a sloped, perspective-projected strip drawn, then drawn
// again in another colour with GL_LESS and an offset, so each pixel shows
// whether the offset moved the second pass in front; a coplanar fan the
// same way with a negative offset (pushed behind: never shows).
void polygon_offset(const GLDispatch& gl, int w, int h, GLenum enable, float factor, float units) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.5, 0.5, -0.35, 0.35, 1.0, 20.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0.0f, 0.0f, -3.0f);
  gl.Rotatef(60.0f, 1.0f, 0.2f, 0.0f);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  auto strip = [&](float r, float g, float b) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 10; ++i) {
      const float x = -1.5f + 0.3f * float(i);
      gl.Color3f(r, g * float(i) / 10.0f, b);
      gl.Vertex3f(x, -1.0f, 0.4f * std::sin(float(i)));
      gl.Vertex3f(x, 1.0f, 0.4f * std::cos(float(i)));
    }
    gl.End();
  };
  strip(0.9f, 0.5f, 0.1f);
  gl.Enable(enable);
  gl.PolygonOffset(factor, units);
  strip(0.1f, 1.0f, 0.8f);
  gl.PolygonOffset(-factor, -units);
  gl.PushMatrix();
  gl.Scalef(0.5f, 0.5f, 0.5f);
  strip(1.0f, 0.0f, 1.0f);
  gl.PopMatrix();
  gl.Disable(enable);
  gl.PolygonOffset(0.0f, 0.0f);
  gl.Disable(GL_DEPTH_TEST);
}

// glLogicOp: all sixteen operations side by side, each a smooth strip over
// the smooth backdrop, with blending enabled too (the logic op replaces it),
// and one column under a partial colour mask.
void logic_ops(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.3f, 0.6f, 0.9f, 0.5f);
  gl.Begin(GL_TRIANGLES);  // backdrop
  gl.Color4f(1.0f, 0.0f, 0.5f, 0.0f);
  gl.Vertex2f(-1.0f, -1.0f);
  gl.Color4f(0.0f, 1.0f, 0.2f, 1.0f);
  gl.Vertex2f(1.0f, -1.0f);
  gl.Color4f(0.3f, 0.6f, 1.0f, 0.7f);
  gl.Vertex2f(0.0f, 1.0f);
  gl.End();
  gl.Enable(GL_COLOR_LOGIC_OP);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE);
  for (int i = 0; i < 16; ++i) {
    gl.LogicOp(GLenum(GL_CLEAR + i));
    if (i == 15) gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    const float x = -1.0f + 0.125f * float(i);
    gl.Begin(GL_QUADS);
    gl.Color4f(0.9f, 0.2f, 0.6f, 0.3f);
    gl.Vertex2f(x, -0.9f);
    gl.Color4f(0.1f, 0.8f, 0.4f, 0.9f);
    gl.Vertex2f(x + 0.1f, -0.9f);
    gl.Color4f(0.5f, 0.5f, 0.0f, 0.1f);
    gl.Vertex2f(x + 0.1f, 0.9f);
    gl.Color4f(0.7f, 0.0f, 1.0f, 0.6f);
    gl.Vertex2f(x, 0.9f);
    gl.End();
  }
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.LogicOp(GL_COPY);
  gl.Disable(GL_COLOR_LOGIC_OP);
  gl.BlendFunc(GL_ONE, GL_ZERO);
  gl.Disable(GL_BLEND);
}

}  // namespace

// glDrawBuffer(GL_NONE): colour writes and colour clears stop, depth and
// stencil still update (a later draw with GL_LEQUAL shows the depth).
void draw_buffer_none(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.DrawBuffer(GL_FRONT);
  clear_all(gl, 0.2f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DrawBuffer(GL_NONE);
  gl.ClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  fan(gl);
  gl.DrawBuffer(GL_BACK);  // single-buffered: the front buffer again
  gl.DepthFunc(GL_LEQUAL);
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(0.0f, 0.0f, 1.0f);
  gl.Vertex3f(-1.0f, -1.0f, 0.0f);
  gl.Vertex3f(1.0f, -1.0f, 0.0f);
  gl.Vertex3f(0.0f, 1.0f, 0.0f);
  gl.End();
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
  gl.DrawBuffer(GL_FRONT);
}

void add_fragment_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("scissor_clears_and_draws", 97, 61, scissored));
  scenes.push_back(make("scissor_clears_and_draws_128", 128, 128, scissored));
  // References on and between byte values: 0.5 is byte 128 (0.5 * 255 =
  // 127.5 rounds up), 0.502 also 128, 0.499 is 127; out of range clamps.
  const struct {
    const char* name;
    GLenum func;
    float ref;
  } alpha_cases[] = {
      {"alpha_test_never", GL_NEVER, 0.5f},     {"alpha_test_less", GL_LESS, 0.5f},
      {"alpha_test_equal", GL_EQUAL, 0.5f},     {"alpha_test_lequal", GL_LEQUAL, 0.499f},
      {"alpha_test_greater", GL_GREATER, 0.502f}, {"alpha_test_notequal", GL_NOTEQUAL, 0.5f},
      {"alpha_test_gequal", GL_GEQUAL, 0.3333f}, {"alpha_test_always", GL_ALWAYS, 0.7f},
      {"alpha_test_gequal_clamped", GL_GEQUAL, 1.5f}, {"alpha_test_less_negative", GL_LESS, -2.0f},
  };
  const BlendCase blend_cases[] = {
      {"blend_src_alpha", GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA,
       GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_additive", GL_ONE, GL_ONE, GL_ONE, GL_ONE, GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_additive_alpha", GL_SRC_ALPHA, GL_ONE, GL_SRC_ALPHA, GL_ONE, GL_FUNC_ADD,
       GL_FUNC_ADD},
      {"blend_modulate", GL_DST_COLOR, GL_ZERO, GL_DST_COLOR, GL_ZERO, GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_colors", GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_ONE_MINUS_DST_COLOR, GL_DST_COLOR,
       GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_dst_alpha", GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
       GL_DST_ALPHA, GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_saturate", GL_SRC_ALPHA_SATURATE, GL_ONE, GL_SRC_ALPHA_SATURATE,
       GL_SRC_ALPHA_SATURATE, GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_constant", GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA,
       GL_ONE_MINUS_CONSTANT_COLOR, GL_FUNC_ADD, GL_FUNC_ADD},
      {"blend_subtract", GL_ONE, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE, GL_FUNC_SUBTRACT,
       GL_FUNC_REVERSE_SUBTRACT},
      {"blend_reverse_subtract", GL_SRC_ALPHA, GL_ONE, GL_ONE, GL_ONE, GL_FUNC_REVERSE_SUBTRACT,
       GL_FUNC_SUBTRACT},
      {"blend_min_max", GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_ONE, GL_MIN, GL_MAX},
      {"blend_max_min", GL_ZERO, GL_ZERO, GL_ONE, GL_ONE, GL_MAX, GL_MIN},
  };
  for (const BlendCase& b : blend_cases)
    scenes.push_back(make(b.name, 97, 61, [b](const GLDispatch& gl, int w, int h) {
      blended(gl, w, h, b);
    }));
  const struct {
    const char* name;
    GLenum enable;
    float factor, units;
    int depth_bits;
  } offset_cases[] = {
      {"polygon_offset_fill", GL_POLYGON_OFFSET_FILL, -1.0f, -1.0f, 24},
      {"polygon_offset_units_only", GL_POLYGON_OFFSET_FILL, 0.0f, -4.0f, 24},
      {"polygon_offset_factor_only", GL_POLYGON_OFFSET_FILL, -0.5f, 0.0f, 24},
      {"polygon_offset_z16", GL_POLYGON_OFFSET_FILL, -1.0f, -1.0f, 16},
      {"polygon_offset_large", GL_POLYGON_OFFSET_FILL, -20.0f, -1000.0f, 24},
      // llvmpipe offsets triangles whichever offset enable is on.
      {"polygon_offset_line_enable_only", GL_POLYGON_OFFSET_LINE, -1.0f, -2.0f, 24},
  };
  for (const auto& c : offset_cases) {
    const GLenum enable = c.enable;
    const float factor = c.factor, units = c.units;
    Scene scene = make(c.name, 97, 61, [=](const GLDispatch& gl, int w, int h) {
      polygon_offset(gl, w, h, enable, factor, units);
    });
    scene.depth_bits = c.depth_bits;
    if (c.depth_bits == 16) scene.stencil_bits = 0;
    scenes.push_back(scene);
  }
  scenes.push_back(make("logic_ops", 128, 64, logic_ops));
  scenes.push_back(make("draw_buffer_none", 64, 64, draw_buffer_none));
  scenes.push_back(make("stencil_counting", 97, 61, stencil_counting));
  Scene s8 = make("stencil_counting_s8_only", 97, 61, stencil_counting);
  s8.depth_bits = 0;  // OSMesa gives a stencil-only S8 buffer
  scenes.push_back(s8);
  scenes.push_back(make("stencil_depth_ops", 97, 61, stencil_depth));
  scenes.push_back(make("stencil_two_sided", 97, 61, stencil_two_sided));
  scenes.push_back(make("stencil_masked_clear", 97, 61, stencil_masked_clear));
  for (const auto& c : alpha_cases) {
    const GLenum func = c.func;
    const float ref = c.ref;
    scenes.push_back(make(c.name, 97, 61, [func, ref](const GLDispatch& gl, int w, int h) {
      alpha_test(gl, w, h, func, ref);
    }));
  }
}
