// GL 1.3 multitexture: two to eight units with different environments
// (GL_COMBINE and ARB_texture_env_crossbar's GL_TEXTUREn included), texgen
// and a texture matrix per unit, coordinates from glMultiTexCoord of every
// type, from arrays per client active unit and from display lists, lines,
// points, clipping, lighting and fog over several units, and the texture
// state of the units through glPushAttrib.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace scene;

constexpr GLenum kCombine = 0x8570, kCombineRgb = 0x8571, kCombineAlpha = 0x8572,
                 kRgbScale = 0x8573, kInterpolate = 0x8575, kAddSigned = 0x8574,
                 kSubtract = 0x84E7, kDot3Rgb = 0x86AE;
constexpr GLenum kSource0Rgb = 0x8580, kSource0Alpha = 0x8588, kOperand0Rgb = 0x8590,
                 kOperand0Alpha = 0x8598;
constexpr GLenum kConst = 0x8576, kPrim = 0x8577, kPrev = 0x8578;

// A w x h image of `kind` (0 checker, 1 gradient, 2 stripes) in `format`'s
// components (1 for GL_LUMINANCE/GL_ALPHA/GL_INTENSITY, 4 for GL_RGBA).
std::vector<uint8_t> image(int w, int h, int kind, int seed) {
  std::vector<uint8_t> p(size_t(w) * size_t(h) * 4);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      uint8_t* t = &p[(size_t(j) * size_t(w) + size_t(i)) * 4];
      const int on = kind == 0 ? ((i / 2 + j / 2) % 2) : kind == 2 ? (i % 3 == 0) : 0;
      t[0] = uint8_t(kind == 1 ? (i * 255) / (w - 1) : on ? 230 - seed * 20 : 30 + seed * 15);
      t[1] = uint8_t(kind == 1 ? (j * 255) / (h - 1) : on ? 60 + seed * 30 : 200 - seed * 10);
      t[2] = uint8_t((i * 37 + j * 91 + seed * 53) % 256);
      t[3] = uint8_t(100 + (i * 13 + j * 7 + seed * 29) % 156);
    }
  return p;
}

// Binds texture object `name` to unit `unit` with an image and filters,
// and enables GL_TEXTURE_2D there.
void texture_unit(const GLDispatch& gl, int unit, GLuint name, GLint internal_format, int w, int h,
                  int kind, GLenum filter, GLenum env) {
  gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
  gl.BindTexture(GL_TEXTURE_2D, name);
  const std::vector<uint8_t> img = image(w, h, kind, unit);
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal_format, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(env));
  const float env_color[4] = {0.2f + 0.1f * float(unit), 0.7f, 0.4f - 0.05f * float(unit), 0.6f};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  gl.Enable(GL_TEXTURE_2D);
}

// Every unit back to its defaults: disabled, unbound, GL_MODULATE, no
// texgen, identity texture matrix; unit 0 active again.
void reset_units(const GLDispatch& gl) {
  for (int u = 7; u >= 0; --u) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + u));
    gl.Disable(GL_TEXTURE_2D);
    gl.Disable(GL_TEXTURE_1D);
    gl.Disable(GL_TEXTURE_GEN_S);
    gl.Disable(GL_TEXTURE_GEN_T);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindTexture(GL_TEXTURE_1D, 0);
    gl.MatrixMode(GL_TEXTURE);
    gl.LoadIdentity();
  }
  gl.MatrixMode(GL_MODELVIEW);
  for (int u = 7; u >= 0; --u) {
    gl.ClientActiveTexture(GLenum(GL_TEXTURE0 + u));
    gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
}

// A quad whose units take coordinates of their own: unit u's run over
// [-0.2, 1 + 0.6u], rotated a little per unit.
void quad(const GLDispatch& gl, int units, float x0, float y0, float x1, float y1, float z_far) {
  const float corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float colors[4][4] = {{1.0f, 0.9f, 0.8f, 1.0f}, {0.6f, 1.0f, 0.7f, 0.8f},
                              {0.7f, 0.8f, 1.0f, 0.9f}, {1.0f, 1.0f, 0.5f, 0.7f}};
  gl.Begin(GL_QUADS);
  for (int v = 0; v < 4; ++v) {
    gl.Color4fv(colors[v]);
    for (int u = 0; u < units; ++u) {
      const float r = 1.0f + 0.6f * float(u);
      const float s = -0.2f + corner[v][0] * r + 0.1f * float(u) * corner[v][1];
      const float t = -0.2f + corner[v][1] * r - 0.05f * float(u) * corner[v][0];
      gl.MultiTexCoord2f(GLenum(GL_TEXTURE0 + u), s, t);
    }
    const float x = corner[v][0] ? x1 : x0, y = corner[v][1] ? y1 : y0;
    gl.Vertex3f(x, y, corner[v][1] ? z_far : -1.0f);
  }
  gl.End();
}

void combine(const GLDispatch& gl, GLenum rgb, GLenum alpha, const GLenum (&src_rgb)[3],
             const GLenum (&src_alpha)[3], const GLenum (&op_rgb)[3], float rgb_scale) {
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(kCombine));
  gl.TexEnvi(GL_TEXTURE_ENV, kCombineRgb, GLint(rgb));
  gl.TexEnvi(GL_TEXTURE_ENV, kCombineAlpha, GLint(alpha));
  for (int i = 0; i < 3; ++i) {
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(kSource0Rgb + i), GLint(src_rgb[i]));
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(kSource0Alpha + i), GLint(src_alpha[i]));
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(kOperand0Rgb + i), GLint(op_rgb[i]));
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(kOperand0Alpha + i), GL_SRC_ALPHA);
  }
  gl.TexEnvf(GL_TEXTURE_ENV, kRgbScale, rgb_scale);
}

// Two units: a modulated checker, then a gradient added.
void draw_two_units(const GLDispatch& gl, int w, int h, GLenum env1) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.2f, 0.1f, 0.3f, 1.0f);
  gl.Translatef(0.0f, 0.0f, -0.5f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 16, 8, 1, GL_LINEAR, env1);
  gl.Rotatef(17.0f, 0.0f, 0.0f, 1.0f);
  quad(gl, 2, -0.8f, -0.8f, 0.8f, 0.8f, -5.0f);
  reset_units(gl);
}

// Four units with the legacy modes on different base formats.
void draw_four_units(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.3f, 0.2f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGB, 8, 8, 0, GL_NEAREST, GL_REPLACE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_DECAL);
  texture_unit(gl, 2, 23, GL_LUMINANCE, 4, 4, 2, GL_NEAREST, GL_BLEND);
  texture_unit(gl, 3, 24, GL_ALPHA, 8, 4, 1, GL_LINEAR, GL_MODULATE);
  quad(gl, 4, -0.9f, -0.9f, 0.9f, 0.9f, -1.0f);
  // The same with the last two units' modes swapped for GL_ADD and GL_REPLACE.
  gl.ActiveTexture(GL_TEXTURE2);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  gl.ActiveTexture(GL_TEXTURE3);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  quad(gl, 4, -0.5f, -0.3f, 0.4f, 0.6f, -1.0f);
  reset_units(gl);
}

// GL_COMBINE on three units, each reading the others' texels
// (ARB_texture_env_crossbar), the primary colour, GL_PREVIOUS and a unit
// that is not enabled (its texel reads as zero).
void draw_combine_crossbar(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.2f, 0.2f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_REPLACE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  combine(gl, kInterpolate, GL_ADD, {GL_TEXTURE0, kPrev, GL_TEXTURE1}, {GL_TEXTURE1, kPrim, kConst},
          {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA}, 1.0f);
  texture_unit(gl, 2, 23, GL_RGBA, 4, 4, 2, GL_NEAREST, GL_MODULATE);
  combine(gl, GL_MODULATE, kSubtract, {kPrev, GL_TEXTURE0, kConst}, {kPrev, GL_TEXTURE3, kConst},
          {GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA}, 2.0f);
  quad(gl, 3, -0.9f, -0.9f, 0.0f, 0.9f, -1.0f);
  // Unit 2 reads the disabled unit 3 and the primary colour, DOT3 and ADD_SIGNED.
  combine(gl, kDot3Rgb, kAddSigned, {GL_TEXTURE3, kPrim, kConst}, {GL_TEXTURE2, kPrev, kConst},
          {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA}, 1.0f);
  quad(gl, 3, 0.05f, -0.9f, 0.9f, 0.0f, -1.0f);
  combine(gl, kAddSigned, GL_REPLACE, {GL_TEXTURE2, GL_TEXTURE1, kConst}, {GL_TEXTURE0, kPrev, kConst},
          {GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA}, 4.0f);
  quad(gl, 3, 0.05f, 0.05f, 0.9f, 0.9f, -1.0f);
  reset_units(gl);
}

// Texgen on unit 1 (object linear S, eye linear T) beside unit 0's given
// coordinates, with a texture matrix of each unit's own.
void draw_texgen_matrices(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.Translatef(0.1f, 0.0f, -0.6f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  gl.MatrixMode(GL_TEXTURE);
  gl.Scalef(1.5f, 0.75f, 1.0f);
  gl.Translatef(0.1f, 0.2f, 0.0f);
  texture_unit(gl, 1, 22, GL_RGBA, 16, 16, 1, GL_LINEAR, GL_ADD);
  gl.MatrixMode(GL_TEXTURE);  // now unit 1's stack
  gl.Rotatef(30.0f, 0.0f, 0.0f, 1.0f);
  gl.MatrixMode(GL_MODELVIEW);
  const float s_plane[4] = {1.2f, 0.3f, 0.0f, 0.5f}, t_plane[4] = {-0.2f, 0.9f, 0.1f, 0.4f};
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.TexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.TexGenfv(GL_T, GL_EYE_PLANE, t_plane);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  gl.Rotatef(20.0f, 0.3f, 1.0f, 0.0f);
  quad(gl, 1, -0.8f, -0.8f, 0.8f, 0.8f, -4.0f);
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  reset_units(gl);
}

// GL_SPHERE_MAP on unit 1 of a lit sphere (a texgen of any unit that
// samples moves Mesa's lighting to eye space), unit 0 modulating.
void draw_sphere_map_unit1(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.1f, 0.1f, 0.2f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 16, 16, 1, GL_LINEAR, GL_ADD);
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  gl.Translatef(0.1f, -0.1f, -4.0f);
  gl.Rotatef(25.0f, 1.0f, 0.4f, 0.0f);
  for (int j = 0; j < 8; ++j) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; ++i)
      for (int e = 0; e < 2; ++e) {
        const float th = 3.14159f * float(j + e) / 8.0f, ph = 6.28318f * float(i) / 16.0f;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th), z = std::sin(th) * std::sin(ph);
        gl.Normal3f(x, y, z);
        gl.MultiTexCoord2f(GL_TEXTURE0, float(i) / 8.0f, float(j + e) / 4.0f);
        gl.Vertex3f(x * 1.2f, y * 1.2f, z * 1.2f);
      }
    gl.End();
  }
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_DEPTH_TEST);
  reset_units(gl);
}

// Vertex arrays per client active unit: different sizes and types, one
// unit without an array (its current coordinate), through glDrawArrays,
// glDrawElements and glArrayElement.
void draw_arrays(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.3f, 0.1f, 0.1f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_ADD);
  texture_unit(gl, 2, 23, GL_LUMINANCE, 4, 4, 2, GL_NEAREST, GL_MODULATE);
  gl.MultiTexCoord2f(GL_TEXTURE2, 0.3f, 0.7f);  // no array on unit 2
  const float pos[] = {-0.9f, -0.9f, 0.1f, -0.9f, 0.1f, 0.1f, -0.9f, 0.1f,
                       0.0f,  0.0f,  0.9f, 0.1f,  0.8f, 0.9f, -0.1f, 0.7f};
  const float col[] = {1, 0.8f, 0.6f, 1, 0.5f, 1, 0.7f, 0.9f, 0.7f, 0.6f, 1, 0.8f, 1, 1, 0.4f, 1,
                       1, 0.5f, 0.6f, 1, 0.5f, 0.7f, 0.7f, 0.9f, 0.7f, 0.9f, 1, 0.8f, 0.6f, 1, 0.4f, 1};
  const float tc0[] = {0, 0, 2, 0, 2, 2, 0, 2, -0.5f, 0, 1.5f, 0.2f, 1.3f, 1.8f, -0.2f, 1.5f};
  const GLshort tc1[] = {0, 0, 1, 3, 0, 1, 3, 1, 1, 3, 3, 1, 0, 3, 1, 1,
                         1, 0, 1, 2, 2, 0, 1, 1, 2, 2, 1, 2, 0, 2, 1, 1};  // 4 components, q = 1 or 2
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(2, GL_FLOAT, 0, pos);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.ColorPointer(4, GL_FLOAT, 0, col);
  gl.ClientActiveTexture(GL_TEXTURE0);
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.TexCoordPointer(2, GL_FLOAT, 0, tc0);
  gl.ClientActiveTexture(GL_TEXTURE1);
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.TexCoordPointer(4, GL_SHORT, 0, tc1);
  gl.DrawArrays(GL_QUADS, 0, 4);
  const GLubyte idx[] = {4, 5, 6, 4, 6, 7};
  gl.DrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
  // Unit 1's array off again: its current coordinate from here on.
  gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.MultiTexCoord4f(GL_TEXTURE1, 0.6f, 0.2f, 0.0f, 2.0f);
  gl.Translatef(0.05f, 0.5f, 0.0f);
  gl.Begin(GL_TRIANGLES);
  gl.ArrayElement(0);
  gl.ArrayElement(1);
  gl.ArrayElement(2);
  gl.End();
  gl.DisableClientState(GL_COLOR_ARRAY);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  reset_units(gl);
}

// glMultiTexCoord of every arity and type, vector and not, on units 0-3,
// one of them a 1D texture.
void draw_immediate_types(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.3f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_ADD);
  texture_unit(gl, 2, 23, GL_RGBA, 4, 4, 2, GL_NEAREST, GL_DECAL);
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_1D, 25);
  const std::vector<uint8_t> line = image(8, 2, 1, 5);
  gl.TexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, line.data());
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_1D);
  texture_unit(gl, 3, 24, GL_INTENSITY, 4, 4, 0, GL_NEAREST, GL_BLEND);
  const GLenum t0 = GL_TEXTURE0, t1 = GL_TEXTURE1, t2 = GL_TEXTURE2, t3 = GL_TEXTURE3;
  const GLshort sv[4] = {1, 2, 0, 1};
  const GLint iv[4] = {2, 1, 0, 2};
  const GLfloat fv[4] = {0.25f, 0.75f, 0.5f, 1.0f};
  const GLdouble dv[4] = {0.125, 0.625, 0.0, 0.5};
  gl.Begin(GL_TRIANGLE_STRIP);
  gl.MultiTexCoord1f(t2, 0.2f);
  gl.MultiTexCoord2s(t0, 0, 0);
  gl.MultiTexCoord3i(t1, 0, 1, 0);
  gl.MultiTexCoord4d(t3, 0.0, 0.0, 0.0, 1.0);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.MultiTexCoord1sv(t2, sv);
  gl.MultiTexCoord2iv(t0, iv);
  gl.MultiTexCoord3fv(t1, fv);
  gl.MultiTexCoord4dv(t3, dv);
  gl.Vertex2f(0.9f, -0.8f);
  gl.MultiTexCoord1d(t2, 0.7);
  gl.MultiTexCoord2f(t0, 0.5f, 2.0f);
  gl.MultiTexCoord3s(t1, 2, 0, 1);
  gl.MultiTexCoord4i(t3, 1, 1, 0, 2);
  gl.Vertex2f(-0.8f, 0.9f);
  gl.MultiTexCoord1iv(t2, iv);
  gl.MultiTexCoord2dv(t0, dv);
  gl.MultiTexCoord3dv(t1, dv);
  gl.MultiTexCoord4sv(t3, sv);
  gl.Vertex2f(0.8f, 0.8f);
  gl.MultiTexCoord1fv(t2, fv);
  gl.MultiTexCoord2fv(t0, fv);
  gl.MultiTexCoord3iv(t1, iv);
  gl.MultiTexCoord4fv(t3, fv);
  gl.Vertex2f(0.0f, 0.95f);
  gl.End();
  // glTexCoord is unit 0's; glMultiTexCoord's target keeps its low three bits
  // (GL_TEXTURE0 + 9 is unit 1), as Mesa takes it.
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord2f(0.3f, 0.1f);
  gl.MultiTexCoord2f(GLenum(GL_TEXTURE0 + 9), 0.9f, 0.4f);
  gl.Vertex2f(-0.9f, 0.2f);
  gl.TexCoord2f(0.8f, 0.6f);
  gl.Vertex2f(-0.3f, 0.2f);
  gl.MultiTexCoord2f(t1, 0.1f, 0.9f);
  gl.Vertex2f(-0.6f, 0.7f);
  gl.End();
  reset_units(gl);
}

// Display lists holding glActiveTexture, per-unit environments and
// glMultiTexCoord inside and outside glBegin/glEnd, called under two
// different unit setups.
void draw_lists(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.2f, 0.1f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_MODULATE);
  gl.NewList(1, GL_COMPILE);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  gl.MultiTexCoord2f(GL_TEXTURE1, 0.5f, 0.5f);  // a command outside glBegin
  gl.Begin(GL_TRIANGLES);
  gl.MultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.MultiTexCoord2f(GL_TEXTURE0, 2.0f, 0.0f);
  gl.MultiTexCoord3f(GL_TEXTURE1, 1.0f, 0.2f, 0.0f);
  gl.Vertex2f(0.9f, -0.9f);
  gl.MultiTexCoord2f(GL_TEXTURE0, 1.0f, 2.0f);
  gl.Vertex2f(0.0f, 0.9f);
  gl.End();
  gl.ActiveTexture(GL_TEXTURE0);
  gl.EndList();
  gl.CallList(1);
  // Now unit 1 replaces and unit 0 is off; the list's glActiveTexture and
  // glTexEnv run again.
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Disable(GL_TEXTURE_2D);
  gl.Translatef(0.3f, 0.2f, 0.0f);
  gl.Scalef(0.5f, 0.5f, 1.0f);
  gl.CallList(1);
  // After the list unit 1's current coordinate is its last one.
  gl.Begin(GL_QUADS);
  gl.Vertex2f(-1.5f, -1.5f);
  gl.Vertex2f(-0.5f, -1.5f);
  gl.Vertex2f(-0.5f, -0.5f);
  gl.Vertex2f(-1.5f, -0.5f);
  gl.End();
  gl.DeleteLists(1, 1);
  reset_units(gl);
}

// A gap: unit 0 off, unit 1 enabled with an incomplete texture (no
// texturing there), unit 2 enabled, whose GL_PREVIOUS is the primary colour.
void draw_gap(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.2f, 0.3f, 1.0f);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_2D, 26);  // mipmapped filter, one level: incomplete
  const std::vector<uint8_t> img = image(8, 8, 0, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.Enable(GL_TEXTURE_2D);
  texture_unit(gl, 2, 23, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_DECAL);
  quad(gl, 3, -0.8f, -0.8f, 0.8f, 0.8f, -1.0f);
  reset_units(gl);
}

// Lines and points over two units, wide and thin.
void draw_lines_points(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_REPLACE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_MODULATE);
  gl.LineWidth(3.0f);
  gl.Begin(GL_LINES);
  for (int i = 0; i < 6; ++i) {
    const float y = -0.9f + 0.15f * float(i);
    gl.MultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.1f * float(i));
    gl.MultiTexCoord2f(GL_TEXTURE1, 0.2f * float(i), 0.0f);
    gl.Vertex2f(-0.9f, y);
    gl.MultiTexCoord2f(GL_TEXTURE0, 1.5f, 0.3f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f);
    gl.Vertex2f(0.9f, y + 0.3f);
  }
  gl.End();
  gl.LineWidth(1.0f);
  gl.PointSize(4.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 16; ++i) {
    gl.MultiTexCoord2f(GL_TEXTURE0, 0.07f * float(i), 0.5f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 0.5f, 0.06f * float(i));
    gl.Vertex2f(-0.8f + 0.1f * float(i), 0.5f + 0.02f * float(i % 3));
  }
  gl.End();
  gl.PointSize(1.0f);
  reset_units(gl);
}

// Stippled lines (the stipple stage splits them, interpolating every
// unit's coordinates), lines and a polygon outline through the near plane
// and the frustum's sides (the clipper does), over three units.
void draw_stippled_clipped_lines(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.0f, 0.0f, 0.1f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_REPLACE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_ADD);
  texture_unit(gl, 2, 23, GL_LUMINANCE, 4, 4, 2, GL_NEAREST, GL_MODULATE);
  gl.Enable(GL_LINE_STIPPLE);
  gl.LineStipple(2, 0x33f5);
  gl.LineWidth(2.0f);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i < 6; ++i) {
    const float f = float(i) / 5.0f;
    gl.MultiTexCoord2f(GL_TEXTURE0, f * 3.0f, 0.2f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 0.5f, f * 2.0f);
    gl.MultiTexCoord4f(GL_TEXTURE2, f, 1.0f - f, 0.0f, 1.0f + f);
    gl.Vertex3f(-0.9f + 1.6f * f, -0.6f + 0.5f * float(i % 2), -2.0f);
  }
  gl.End();
  gl.Disable(GL_LINE_STIPPLE);
  gl.LineWidth(1.0f);
  gl.Begin(GL_LINES);  // through the near plane and out of the sides
  gl.MultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f);
  gl.MultiTexCoord2f(GL_TEXTURE2, 0.0f, 1.0f);
  gl.Vertex3f(-0.3f, 0.2f, 0.5f);
  gl.MultiTexCoord2f(GL_TEXTURE0, 2.0f, 1.0f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 0.0f, 2.0f);
  gl.MultiTexCoord2f(GL_TEXTURE2, 1.0f, 0.0f);
  gl.Vertex3f(0.4f, 0.5f, -3.0f);
  gl.Vertex3f(-3.0f, -0.5f, -2.0f);
  gl.MultiTexCoord2f(GL_TEXTURE0, 0.3f, 3.0f);
  gl.Vertex3f(3.0f, 0.1f, -2.5f);
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.Begin(GL_TRIANGLES);
  gl.MultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
  gl.Vertex3f(-0.8f, 0.6f, -1.5f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 2.0f, 0.5f);
  gl.Vertex3f(0.9f, 0.7f, -1.5f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 0.5f, 2.0f);
  gl.Vertex3f(0.0f, 0.9f, 1.0f);
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  reset_units(gl);
}

// glDrawPixels textured by unit 0 (the drawpixels lowering's constant
// coordinate) after other units were used. With a second unit enabled
// (`unit1`) Mesa differs: its fragments get what looks like the quad's
// position as that unit's coordinate (README, not followed), so no scene
// draws that.
void draw_pixels_units(const GLDispatch& gl, int w, int h, bool unit1) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.2f, 0.1f, 1.0f);
  texture_unit(gl, 2, 23, GL_RGBA, 4, 4, 2, GL_NEAREST, GL_ADD);
  quad(gl, 3, -0.9f, -0.9f, 0.9f, 0.9f, -1.0f);
  gl.Disable(GL_TEXTURE_2D);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  gl.MultiTexCoord2f(GL_TEXTURE0, 0.3f, 0.6f);
  if (unit1) {
    texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_NEAREST, GL_ADD);
    gl.MultiTexCoord4f(GL_TEXTURE1, 0.7f, 0.2f, 0.0f, 1.0f);
  }
  const std::vector<uint8_t> img = image(16, 12, 1, 4);
  gl.RasterPos2f(-0.5f, -0.5f);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  reset_units(gl);
}

// glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT) saves every unit: changes
// to units 1 and 2 and to the active unit are undone by the pop.
void draw_push_pop(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.1f, 0.2f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_LINEAR, GL_ADD);
  gl.PushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  texture_unit(gl, 2, 23, GL_RGBA, 4, 4, 2, GL_NEAREST, GL_ADD);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Disable(GL_TEXTURE_2D);
  quad(gl, 3, -0.9f, -0.9f, 0.0f, 0.0f, -1.0f);
  gl.PopAttrib();
  // Unit 1 is active again (glTexEnv below is its) and adds; unit 2 is off.
  quad(gl, 3, 0.0f, 0.0f, 0.9f, 0.9f, -1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  quad(gl, 3, -0.9f, 0.1f, -0.1f, 0.9f, -1.0f);
  reset_units(gl);
}

// All eight units at once, each adding or modulating a small texture.
void draw_eight_units(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.05f, 0.05f, 0.05f, 1.0f);
  gl.Translatef(0.0f, 0.0f, -0.4f);
  for (int u = 0; u < 8; ++u)
    texture_unit(gl, u, GLuint(21 + u), u % 3 == 2 ? GL_LUMINANCE : GL_RGBA, 4 << (u % 2), 4,
                 u % 3, u % 2 ? GL_LINEAR : GL_NEAREST, u == 0 ? GL_MODULATE : u % 2 ? GL_MODULATE : GL_ADD);
  gl.Rotatef(-12.0f, 0.0f, 0.0f, 1.0f);
  quad(gl, 8, -0.8f, -0.8f, 0.8f, 0.8f, -3.0f);
  reset_units(gl);
}

// Lighting and fog over two units, and a triangle through the near plane
// (the clipper interpolates every unit's coordinates).
void draw_lit_fog_clipped(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_MODE, GL_LINEAR);
  gl.Fogf(GL_FOG_START, 1.0f);
  gl.Fogf(GL_FOG_END, 8.0f);
  const float fog_color[4] = {0.5f, 0.4f, 0.3f, 1.0f};
  gl.Fogfv(GL_FOG_COLOR, fog_color);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_LINEAR, GL_MODULATE);
  texture_unit(gl, 1, 22, GL_RGBA, 8, 8, 1, GL_NEAREST, GL_ADD);
  gl.Normal3f(0.0f, 0.3f, 1.0f);
  gl.Begin(GL_TRIANGLES);
  gl.MultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f);
  gl.Vertex3f(-0.6f, -0.5f, -1.5f);
  gl.MultiTexCoord2f(GL_TEXTURE0, 3.0f, 0.0f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 0.0f, 2.0f);
  gl.Vertex3f(0.8f, -0.4f, -7.0f);
  gl.MultiTexCoord2f(GL_TEXTURE0, 1.0f, 3.0f);
  gl.MultiTexCoord2f(GL_TEXTURE1, 2.0f, 1.0f);
  gl.Vertex3f(0.0f, 0.7f, 0.5f);  // behind the near plane
  gl.End();
  gl.Disable(GL_FOG);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_LIGHTING);
  reset_units(gl);
}

// Mipmaps on unit 1 only, with a level-of-detail bias per unit and one of
// the texture object's.
void draw_mipmap_unit1(const GLDispatch& gl, int w, int h, float bias) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 50.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_2D, 27);
  gl.TexParameteri(GL_TEXTURE_2D, 0x8191, GL_TRUE);  // GL_GENERATE_MIPMAP
  const std::vector<uint8_t> img = image(32, 32, 0, 3);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  gl.TexEnvf(0x8500, 0x8501, 0.75f);  // GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS
  // The object's own bias (GL 1.4), added to the unit's; neither 0.3 nor
  // -0.1234 is a multiple of 1/256, which Mesa rounds them to.
  gl.TexParameterf(GL_TEXTURE_2D, 0x8501, bias);
  gl.Enable(GL_TEXTURE_2D);
  gl.Begin(GL_QUADS);
  const float xs[4] = {-1, 1, 1, -1}, zs[4] = {-1.5f, -1.5f, -30, -30};
  for (int v = 0; v < 4; ++v) {
    gl.MultiTexCoord2f(GL_TEXTURE0, xs[v] > 0 ? 2.0f : 0.0f, zs[v] < -2 ? 4.0f : 0.0f);
    gl.MultiTexCoord2f(GL_TEXTURE1, xs[v] > 0 ? 8.0f : 0.0f, zs[v] < -2 ? 16.0f : 0.0f);
    gl.Vertex3f(xs[v], -0.5f, zs[v]);
  }
  gl.End();
  gl.TexEnvf(0x8500, 0x8501, 0.0f);
  gl.TexParameterf(GL_TEXTURE_2D, 0x8501, 0.0f);
  gl.TexParameteri(GL_TEXTURE_2D, 0x8191, GL_FALSE);
  reset_units(gl);
}

}  // namespace

// A 2D texture on unit 0 and a 3D one on unit 2 (unit 1 off): unit 2's r
// from texgen (eye linear) and its own texture matrix, s and t from
// glMultiTexCoord3f, linear filtering with GL_REPEAT on r; then the 3D
// unit alone, and with unit 0's GL_TEXTURE_3D enabled over its 2D one (the
// 3D target wins).
void draw_with_3d_unit(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.2f, 0.1f, 0.3f, 1.0f);
  gl.Translatef(0.0f, 0.0f, -0.5f);
  texture_unit(gl, 0, 21, GL_RGBA, 8, 8, 0, GL_NEAREST, GL_MODULATE);
  gl.ActiveTexture(GL_TEXTURE2);
  gl.BindTexture(GL_TEXTURE_3D, 31);
  std::vector<uint8_t> vol(size_t(8 * 4 * 4) * 4);
  for (size_t i = 0; i < vol.size(); ++i) vol[i] = uint8_t((i * 53 + (i / 4) * 17) % 256);
  gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol.data());
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  const float plane[4] = {0.3f, 0.7f, 0.2f, 0.1f};
  gl.TexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.TexGenfv(GL_R, GL_EYE_PLANE, plane);
  gl.Enable(GL_TEXTURE_GEN_R);
  gl.MatrixMode(GL_TEXTURE);
  gl.Translatef(0.1f, 0.0f, 0.25f);
  gl.Scalef(1.0f, 1.5f, 2.0f);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Enable(GL_TEXTURE_3D);
  quad(gl, 3, -0.9f, -0.9f, 0.0f, 0.0f, -3.0f);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Disable(GL_TEXTURE_2D);
  quad(gl, 3, 0.0f, -0.9f, 0.9f, 0.0f, -3.0f);
  gl.Enable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_3D, 31);
  gl.Enable(GL_TEXTURE_3D);
  quad(gl, 3, -0.9f, 0.0f, 0.9f, 0.9f, -3.0f);
  gl.Disable(GL_TEXTURE_3D);
  gl.ActiveTexture(GL_TEXTURE2);
  gl.Disable(GL_TEXTURE_3D);
  gl.Disable(GL_TEXTURE_GEN_R);
  reset_units(gl);
}

void add_multitexture_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("multitex_two_units_add", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_two_units(gl, w, h, GL_ADD);
  }));
  scenes.push_back(make("multitex_two_units_blend", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_two_units(gl, w, h, GL_BLEND);
  }));
  scenes.push_back(make("multitex_four_units_legacy", 64, 64, draw_four_units));
  scenes.push_back(make("multitex_combine_crossbar", 64, 64, draw_combine_crossbar));
  scenes.push_back(make("multitex_texgen_matrix_per_unit", 64, 64, draw_texgen_matrices));
  scenes.push_back(make("multitex_sphere_map_unit1_lit", 64, 64, draw_sphere_map_unit1));
  scenes.push_back(make("multitex_arrays_client_active", 64, 64, draw_arrays));
  scenes.push_back(make("multitex_immediate_types", 64, 64, draw_immediate_types));
  scenes.push_back(make("multitex_display_lists", 64, 64, draw_lists));
  scenes.push_back(make("multitex_disabled_gap", 64, 64, draw_gap));
  scenes.push_back(make("multitex_lines_points", 64, 64, draw_lines_points));
  scenes.push_back(make("multitex_push_pop", 64, 64, draw_push_pop));
  scenes.push_back(make("multitex_draw_pixels_unit0", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_pixels_units(gl, w, h, false);
  }));
  scenes.push_back(make("multitex_stippled_clipped_lines", 64, 64, draw_stippled_clipped_lines));
  scenes.push_back(make("multitex_eight_units", 64, 64, draw_eight_units));
  scenes.push_back(make("multitex_lit_fog_clipped", 64, 64, draw_lit_fog_clipped));
  for (float bias : {0.0f, 0.3f, -0.1234f, 40.0f})
    scenes.push_back(make("multitex_mipmap_lod_bias_unit1_object_" + std::to_string(int(bias * 10000)), 64, 64,
                          [bias](const GLDispatch& gl, int w, int h) { draw_mipmap_unit1(gl, w, h, bias); }));
  scenes.push_back(make("multitex_with_3d_unit", 64, 64, draw_with_3d_unit));
}
