// glDrawPixels and glCopyPixels: every format and type, the unpack state,
// glPixelZoom (1, 2, 0.5, negative, fractional), raster positions at and
// past the edges, the fragment operations on drawn pixels, depth and stencil
// images, overlapping and zoomed copies, the pixel transfer scale and bias,
// display lists, and absurd zooms and positions.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using namespace scene;

constexpr GLenum kHalfFloat = 0x140B;

// A deterministic byte pattern: every byte different along rows and columns.
std::vector<GLubyte> pattern_bytes(size_t n, unsigned seed) {
  std::vector<GLubyte> v(n);
  uint32_t x = 0x9e3779b9u * (seed + 1);
  for (size_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    v[i] = GLubyte(x >> 24);
  }
  return v;
}

// A smooth RGBA gradient image, width x height, as unsigned bytes.
std::vector<GLubyte> gradient_rgba(int w, int h) {
  std::vector<GLubyte> v(size_t(w * h * 4));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      GLubyte* p = &v[size_t((j * w + i) * 4)];
      p[0] = GLubyte(i * 255 / std::max(w - 1, 1));
      p[1] = GLubyte(j * 255 / std::max(h - 1, 1));
      p[2] = GLubyte((i * 37 + j * 91) & 0xff);
      p[3] = GLubyte(255 - ((i + j) * 9 & 0xff));
    }
  return v;
}

void reset_pixel_state(const GLDispatch& gl) {
  gl.PixelZoom(1.0f, 1.0f);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_UNPACK_SWAP_BYTES, 0);
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, 0);
  const GLenum scales[] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE};
  const GLenum biases[] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS};
  for (GLenum s : scales) gl.PixelTransferf(s, 1.0f);
  for (GLenum b : biases) gl.PixelTransferf(b, 0.0f);
  gl.PixelTransferi(GL_INDEX_SHIFT, 0);
  gl.PixelTransferi(GL_INDEX_OFFSET, 0);
}

// Each colour format of unsigned bytes, in a grid of 13x9 images.
void pixels_formats(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.2f, 0.1f, 0.3f, 0.5f);
  const std::vector<GLubyte> bytes = pattern_bytes(13 * 9 * 4, 1);
  const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                            GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE, GL_COLOR_INDEX};
  int k = 0;
  for (GLenum f : formats) {
    gl.RasterPos2i(2 + (k % 4) * 16, 2 + (k / 4) * 12);
    gl.DrawPixels(13, 9, f, GL_UNSIGNED_BYTE, bytes.data());
    ++k;
  }
  (void)h;
}

// Each type with RGBA (and the packed types with their formats), from
// random bytes: signed types go negative, floats beyond [0, 1].
void pixels_types(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.3f, 0.0f, 1.0f);
  const int iw = 11, ih = 7;
  const std::vector<GLubyte> bytes = pattern_bytes(size_t(iw * ih * 16), 2);
  std::vector<float> floats(size_t(iw * ih * 4));
  for (size_t i = 0; i < floats.size(); ++i) floats[i] = float(bytes[i]) / 200.0f - 0.1f;
  std::vector<uint16_t> halves(floats.size());
  for (size_t i = 0; i < halves.size(); ++i) {
    const int e = bytes[i] >> 5;  // 0.0 .. ~1.9, exact in half precision
    halves[i] = uint16_t(((e + 12) << 10) | (bytes[i + 1] & 0x3ff));
  }
  struct Case {
    GLenum format, type;
    const void* data;
  };
  const Case cases[] = {
      {GL_RGBA, GL_BYTE, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_SHORT, bytes.data()},
      {GL_RGBA, GL_SHORT, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_INT, bytes.data()},
      {GL_RGBA, GL_INT, bytes.data()},
      {GL_RGBA, GL_FLOAT, floats.data()},
      {GL_LUMINANCE, GL_FLOAT, floats.data()},
      {GL_RGB, GL_UNSIGNED_SHORT, bytes.data()},
      {GL_RGBA, kHalfFloat, halves.data()},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, bytes.data()},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, bytes.data()},
      {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, bytes.data()},
      {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, bytes.data()},
      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, bytes.data()},
      {GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, bytes.data()},
      {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, bytes.data()},
      {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, bytes.data()},
      {GL_LUMINANCE_ALPHA, GL_SHORT, bytes.data()},
      {GL_ALPHA, GL_UNSIGNED_INT, bytes.data()},
      {GL_BGR, GL_BYTE, bytes.data()},
  };
  int k = 0;
  for (const Case& c : cases) {
    gl.RasterPos2i(1 + (k % 6) * 13, 1 + (k / 6) * 9);
    gl.DrawPixels(iw, ih, c.format, c.type, c.data);
    ++k;
  }
}

// Row length, skips, alignments 1, 2 and 8, swapped bytes.
void pixels_unpack(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  const std::vector<GLubyte> bytes = pattern_bytes(64 * 64 * 4, 3);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 23);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  gl.RasterPos2i(2, 2);
  gl.DrawPixels(9, 7, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  gl.RasterPos2i(14, 2);
  gl.DrawPixels(9, 7, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  const int aligns[] = {1, 2, 8};
  int k = 0;
  for (int a : aligns) {
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, a);
    gl.RasterPos2i(2 + k * 12, 14);
    gl.DrawPixels(7, 5, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
    gl.RasterPos2i(2 + k * 12, 22);
    gl.DrawPixels(5, 6, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes.data());
    ++k;
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_UNPACK_SWAP_BYTES, 1);
  gl.RasterPos2i(40, 2);
  gl.DrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_SHORT, bytes.data());
  gl.RasterPos2i(40, 10);
  gl.DrawPixels(8, 6, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, bytes.data());
  gl.RasterPos2i(40, 18);
  gl.DrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, bytes.data());
  gl.RasterPos2i(40, 26);
  gl.DrawPixels(8, 6, GL_RGBA, GL_FLOAT, bytes.data());  // swapped floats: tiny, huge, NaN
  reset_pixel_state(gl);
}

// One image under many zooms.
void pixels_zoom(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(10, 8);
  struct Z {
    float x, y;
    int px, py;
  };
  const Z zooms[] = {{1.0f, 1.0f, 2, 2},      {2.0f, 2.0f, 14, 2},    {0.5f, 0.5f, 36, 2},
                     {-1.0f, 1.0f, 52, 2},    {1.0f, -1.0f, 56, 28},  {-2.0f, -1.5f, 90, 40},
                     {1.5f, 0.75f, 2, 22},    {3.3f, 2.7f, 20, 30},   {0.3f, 0.7f, 70, 4},
                     {0.25f, 3.0f, 72, 20},   {1.25f, 1.25f, 96, 4},  {2.5f, -0.6f, 100, 56},
                     {0.999f, 1.001f, 2, 50}, {1.0f / 3.0f, 1.0f / 3.0f, 30, 58},
                     {7.0f, 1.0f, 40, 62},    {-0.5f, 2.0f, 126, 30}};
  for (const Z& z : zooms) {
    gl.PixelZoom(z.x, z.y);
    gl.RasterPos2i(z.px, z.py);
    gl.DrawPixels(10, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  }
  gl.PixelZoom(1.0f, 1.0f);
}

// Zooms whose sample points fall on texel boundaries (0.5, 0.25, 1/3,
// 2/3) at many positions: which texel wins a tie is the setup's rounding.
void pixels_zoom_ties(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(16, 16);
  const float zooms[] = {0.5f, 0.25f, 1.0f / 3.0f, 2.0f / 3.0f, 0.75f, -0.5f};
  int k = 0;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 10; ++i, ++k) {
      const float z = zooms[(i + j) % 6];
      gl.PixelZoom(z, zooms[(i + 2 * j) % 6]);
      gl.RasterPos2i(1 + i * 13 + (z < 0 ? 12 : 0), 1 + j * 13 + (zooms[(i + 2 * j) % 6] < 0 ? 12 : 0));
      gl.DrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    }
  gl.PixelZoom(1.0f, 1.0f);
}

// Raster positions at, across and past every edge (glWindowPos keeps them
// valid), fractional ones (lroundf), and an invalid one (nothing drawn).
void pixels_edges(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.2f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(12, 10);
  // First, under everything else: an image zoomed over every edge.
  gl.PixelZoom(7.5f, 6.25f);
  gl.WindowPos2i(-3, -2);
  gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelZoom(1.0f, 1.0f);
  const float pos[][2] = {{-5.0f, -3.0f},     {float(w) - 7.0f, -4.0f}, {-6.0f, float(h) - 5.0f},
                          {float(w) - 4.0f, float(h) - 6.0f},           {20.5f, 20.5f},
                          {35.49f, 20.5001f}, {-0.5f, 30.0f},           {50.0f, -0.5f},
                          {-12.0f, 40.0f},    {float(w), 10.0f}};
  for (const auto& p : pos) {
    gl.WindowPos2f(p[0], p[1]);
    gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  }
  gl.PixelZoom(2.0f, 1.5f);
  gl.WindowPos2i(-7, 25);
  gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelZoom(-1.5f, -2.0f);
  gl.WindowPos2i(5, 5);
  gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  // Zoomed copies (quads, not blits) across the right and top edges.
  gl.PixelZoom(1.5f, 1.25f);
  gl.WindowPos2i(w - 9, 20);
  gl.CopyPixels(10, 10, 12, 10, GL_COLOR);
  gl.PixelZoom(0.75f, 2.5f);
  gl.WindowPos2i(30, h - 11);
  gl.CopyPixels(0, 0, 16, 12, GL_COLOR);
  gl.PixelZoom(1.0f, 1.0f);
  gl.RasterPos3f(30.0f, 30.0f, 5.0f);  // outside the depth range: invalid
  gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
}

// The depth test against the raster position's z, with the raster z from a
// perspective projection, and depth writes.
void pixels_depth_test(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  emit(gl, GL_TRIANGLES, {vtx(0, 0, 0.3f, palette(0)), vtx(float(w), 0, -0.3f, palette(1)),
                          vtx(float(w) * 0.5f, float(h), 0.0f, palette(2))});
  const std::vector<GLubyte> img = gradient_rgba(20, 16);
  const float zs[] = {-0.5f, -0.1f, 0.0f, 0.05f, 0.2f, 0.7f};
  for (int i = 0; i < 6; ++i) {
    gl.RasterPos3f(4.0f + 14.0f * float(i), 6.0f + 4.0f * float(i % 3), zs[i]);
    gl.DrawPixels(20, 16, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  }
  gl.DepthFunc(GL_GREATER);
  gl.DepthMask(GL_FALSE);
  gl.RasterPos3f(30.0f, 36.0f, 0.1f);
  gl.DrawPixels(20, 16, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.DepthMask(GL_TRUE);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

// Alpha test, blending, logic op, colour mask, scissor and stencil on
// drawn pixels.
void pixels_fragment_ops(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.3f, 0.4f, 0.5f, 0.6f);
  const std::vector<GLubyte> img = gradient_rgba(16, 12);
  gl.Enable(GL_ALPHA_TEST);
  gl.AlphaFunc(GL_GREATER, 0.6f);
  gl.RasterPos2i(2, 2);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.Disable(GL_ALPHA_TEST);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.RasterPos2i(20, 2);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.BlendFunc(GL_ONE, GL_ONE);
  gl.PixelZoom(1.37f, 1.37f);
  gl.RasterPos2i(38, 2);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelZoom(1.0f, 1.0f);
  gl.Disable(GL_BLEND);
  gl.Enable(GL_COLOR_LOGIC_OP);
  gl.LogicOp(GL_XOR);
  gl.RasterPos2i(64, 2);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.Disable(GL_COLOR_LOGIC_OP);
  gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  gl.RasterPos2i(2, 20);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(24, 22, 9, 7);
  gl.RasterPos2i(20, 20);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.Disable(GL_SCISSOR_TEST);
  // Stencil: a triangle marks the buffer, pixels drawn where it is not.
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 1, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  emit(gl, GL_TRIANGLES, {vtx(40, 18, 0, palette(0)), vtx(70, 20, 0, palette(0)),
                          vtx(50, 40, 0, palette(0))});
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.StencilFunc(GL_NOTEQUAL, 1, 0xff);
  gl.StencilOp(GL_KEEP, GL_INCR, GL_INCR);
  gl.PixelZoom(2.0f, 1.37f);  // no sample on a texel boundary (see pixels_zoom_ties)
  gl.RasterPos2i(40, 18);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelZoom(1.0f, 1.0f);
  gl.Disable(GL_STENCIL_TEST);
}

// Depth images of each type: the depth test against them shows in colour,
// and the runner compares the depth buffer itself.
void pixels_depth_images(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const int iw = 14, ih = 10;
  std::vector<float> f(size_t(iw * ih));
  std::vector<uint16_t> us(f.size());
  std::vector<uint32_t> ui(f.size());
  std::vector<GLubyte> ub(f.size());
  const std::vector<GLubyte> rnd = pattern_bytes(f.size() * 4, 5);
  for (size_t i = 0; i < f.size(); ++i) {
    f[i] = float(i) / float(f.size()) * 1.2f - 0.1f;
    us[i] = uint16_t(rnd[i] * 257 + rnd[i + 1]);
    std::memcpy(&ui[i], &rnd[i], 4);
    ub[i] = rnd[i];
  }
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_ALWAYS);
  gl.Color4f(0.9f, 0.5f, 0.2f, 1.0f);
  gl.RasterPos2i(2, 2);  // the raster colour is the fragments' colour
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_FLOAT, f.data());
  gl.RasterPos2i(20, 2);
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us.data());
  gl.RasterPos2i(38, 2);
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui.data());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 14 bytes
  gl.RasterPos2i(56, 2);
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, ub.data());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelZoom(2.0f, 1.5f);
  gl.RasterPos2i(2, 16);
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_FLOAT, f.data());
  gl.PixelZoom(1.0f, 1.0f);
  // Depth test against them: a sloped triangle shows which pass.
  gl.DepthFunc(GL_LESS);
  emit(gl, GL_TRIANGLES, {vtx(0, 0, 0.9f, palette(3)), vtx(float(w), 0, -0.9f, palette(4)),
                          vtx(float(w) * 0.5f, float(h), 0.0f, palette(5))});
  // A depth image that is tested itself.
  gl.Color4f(0.2f, 0.9f, 0.9f, 1.0f);
  gl.RasterPos2i(40, 20);
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_FLOAT, f.data());
  gl.Disable(GL_DEPTH_TEST);
  // Without the depth test only the colour lands.
  gl.Color4f(0.5f, 0.5f, 1.0f, 1.0f);
  gl.RasterPos2i(60, 30);
  gl.DrawPixels(iw, ih, GL_DEPTH_COMPONENT, GL_FLOAT, f.data());
  gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
}

// Stencil images (bytes, shorts, bitmaps; index shift and offset) made
// visible by a stencil-tested clear-coloured quad per value.
void pixels_stencil_images(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f, 1.0, 0);
  const std::vector<GLubyte> rnd = pattern_bytes(64 * 64, 6);
  std::vector<GLubyte> idx(rnd.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = GLubyte(rnd[i] & 3);
  gl.RasterPos2i(2, 2);
  gl.DrawPixels(20, 14, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx.data());
  gl.PixelTransferi(GL_INDEX_OFFSET, 1);
  gl.RasterPos2i(24, 2);
  gl.DrawPixels(20, 14, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx.data());
  gl.PixelTransferi(GL_INDEX_OFFSET, 0);
  gl.PixelTransferi(GL_INDEX_SHIFT, -6);
  gl.RasterPos2i(46, 2);
  gl.DrawPixels(20, 14, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, rnd.data());
  gl.PixelTransferi(GL_INDEX_SHIFT, 0);
  gl.StencilMask(0x02);
  gl.PixelZoom(1.5f, 2.0f);
  gl.RasterPos2i(2, 20);
  gl.DrawPixels(20, 14, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, rnd.data());
  gl.PixelZoom(1.0f, 1.0f);
  gl.StencilMask(0xff);
  // (GL_BITMAP stencil images are left out: Mesa 22.3.6 prints
  // "Unsupported format/type: GL_STENCIL_INDEX/GL_BITMAP" and hangs.)
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int v = 0; v < 4; ++v) {
    gl.StencilFunc(GL_EQUAL, v, 0x03);
    const Color c = palette(v);
    gl.Color4f(c.r, c.g, c.b, 1.0f);
    gl.Rectf(0, 0, float(w), float(h));
  }
  gl.Disable(GL_STENCIL_TEST);
  gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
}

// glCopyPixels of colour: overlapping up, down and sideways, a blit
// (no overlap, no operations, under a colour mask), zoomed, from partly
// outside the window, and through blending.
void pixels_copy(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  emit(gl, GL_TRIANGLES, {vtx(0, 0, 0, palette(0)), vtx(40, 4, 0, palette(1)),
                          vtx(12, 36, 0, palette(2))});
  const std::vector<GLubyte> img = gradient_rgba(16, 12);
  gl.RasterPos2i(44, 2);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.RasterPos2i(6, 5);
  gl.CopyPixels(2, 2, 30, 24, GL_COLOR);  // overlapping, up and right
  gl.RasterPos2i(40, 1);
  gl.CopyPixels(44, 4, 14, 10, GL_COLOR);  // overlapping, left and down
  gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  gl.RasterPos2i(64, 2);
  gl.CopyPixels(2, 2, 20, 20, GL_COLOR);  // a blit: the mask does not apply
  gl.RasterPos2i(90, 40);
  gl.CopyPixels(85, 35, 20, 20, GL_COLOR);  // overlapping: the quad, masked
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PixelZoom(2.0f, 1.5f);
  gl.RasterPos2i(2, 34);
  gl.CopyPixels(2, 2, 20, 14, GL_COLOR);
  gl.PixelZoom(-0.5f, 0.5f);
  gl.RasterPos2i(120, 2);
  gl.CopyPixels(0, 0, 40, 40, GL_COLOR);
  gl.PixelZoom(1.0f, 1.0f);
  gl.RasterPos2i(50, 40);
  gl.CopyPixels(-6, -4, 20, 16, GL_COLOR);  // partly outside: those read as nothing drawn
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ONE);
  gl.RasterPos2i(70, 30);
  gl.CopyPixels(44, 2, 16, 12, GL_COLOR);
  gl.Disable(GL_BLEND);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(100, 10, 10, 10);
  gl.RasterPos2i(96, 6);
  gl.CopyPixels(44, 2, 16, 12, GL_COLOR);  // a blit cut by the scissor box
  gl.Disable(GL_SCISSOR_TEST);
}

// glCopyPixels of depth and stencil, overlapping and zoomed; the colour of
// the depth copy is the current colour.
void pixels_copy_depth_stencil(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f, 1.0, 0);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 3, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  emit(gl, GL_TRIANGLES, {vtx(0, 0, 0.8f, palette(0)), vtx(40, 4, -0.6f, palette(1)),
                          vtx(12, 36, 0.1f, palette(2))});
  gl.StencilFunc(GL_ALWAYS, 1, 0xff);
  emit(gl, GL_TRIANGLES, {vtx(5, 30, 0.2f, palette(3)), vtx(38, 20, -0.2f, palette(4)),
                          vtx(30, 40, 0.5f, palette(5))});
  gl.Disable(GL_STENCIL_TEST);
  gl.DepthFunc(GL_ALWAYS);
  gl.Color4f(0.2f, 0.6f, 0.9f, 1.0f);
  gl.RasterPos2i(44, 2);
  gl.CopyPixels(0, 0, 40, 40, GL_DEPTH);
  gl.RasterPos2i(6, 4);
  gl.CopyPixels(0, 0, 30, 30, GL_DEPTH);  // overlapping
  gl.PixelZoom(1.5f, 0.5f);
  gl.RasterPos2i(86, 2);
  gl.CopyPixels(0, 0, 30, 40, GL_DEPTH);
  gl.PixelZoom(1.0f, 1.0f);
  gl.DepthFunc(GL_LESS);
  gl.Color4f(0.9f, 0.9f, 0.2f, 1.0f);
  gl.RasterPos2i(50, 10);
  gl.CopyPixels(0, 0, 30, 30, GL_DEPTH);  // tested against what is there
  gl.RasterPos2i(44, 44);
  gl.CopyPixels(0, 0, 40, 18, GL_STENCIL);
  gl.PixelZoom(2.0f, 1.0f);
  gl.RasterPos2i(88, 44);
  gl.CopyPixels(0, 0, 20, 18, GL_STENCIL);
  gl.PixelZoom(1.0f, 1.0f);
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.StencilFunc(GL_EQUAL, 1, 0xff);
  gl.Color4f(1.0f, 0.0f, 1.0f, 1.0f);
  gl.Rectf(0, 0, float(w), float(h));
  gl.Disable(GL_STENCIL_TEST);
  gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
}

// The pixel transfer scale and bias on drawn and copied colour, and the
// depth scale and bias on depth images.
void pixels_transfer(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.1f, 0.2f, 0.3f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(16, 12);
  gl.PixelTransferf(GL_RED_SCALE, 0.5f);
  gl.PixelTransferf(GL_GREEN_BIAS, 0.25f);
  gl.PixelTransferf(GL_BLUE_SCALE, -1.0f);
  gl.PixelTransferf(GL_BLUE_BIAS, 1.0f);
  gl.PixelTransferf(GL_ALPHA_SCALE, 0.7f);
  gl.RasterPos2i(2, 2);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelTransferi(GL_RED_SCALE, 3);
  gl.PixelTransferf(GL_GREEN_SCALE, 1.0f / 3.0f);
  gl.RasterPos2i(20, 2);
  gl.DrawPixels(16, 12, GL_RGB, GL_UNSIGNED_BYTE, img.data());
  gl.RasterPos2i(40, 2);
  gl.CopyPixels(2, 2, 16, 12, GL_COLOR);
  reset_pixel_state(gl);
  std::vector<float> f(16 * 12);
  for (size_t i = 0; i < f.size(); ++i) f[i] = float(i) / float(f.size());
  gl.PixelTransferf(GL_DEPTH_SCALE, 0.5f);
  gl.PixelTransferf(GL_DEPTH_BIAS, 0.3f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_ALWAYS);
  gl.RasterPos2i(2, 20);
  gl.DrawPixels(16, 12, GL_DEPTH_COMPONENT, GL_FLOAT, f.data());
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
  reset_pixel_state(gl);
}

// Display lists: the image copied at compile time with the unpack state of
// then, zoom and transfer state recorded, glCopyPixels replayed.
void pixels_lists(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  std::vector<GLubyte> img = gradient_rgba(24, 20);
  const GLuint list = gl.GenLists(1);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 24);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  gl.NewList(list, GL_COMPILE);
  gl.RasterPos2i(2, 2);
  gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelZoom(1.43f, 2.0f);
  gl.PixelTransferf(GL_RED_SCALE, 0.5f);
  gl.RasterPos2i(18, 2);
  gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.PixelTransferf(GL_RED_SCALE, 1.0f);
  gl.PixelZoom(1.0f, 1.0f);
  gl.RasterPos2i(40, 4);
  gl.CopyPixels(2, 2, 20, 20, GL_COLOR);
  gl.EndList();
  reset_pixel_state(gl);
  std::fill(img.begin(), img.end(), GLubyte(0));  // the list keeps its copy
  gl.CallList(list);
  gl.PixelZoom(0.47f, 0.53f);  // the list's glPixelZoom(1, 1) comes after this
  gl.Translatef(30.0f, 24.0f, 0.0f);
  gl.CallList(list);
  gl.LoadIdentity();
  gl.DeleteLists(list, 1);
  reset_pixel_state(gl);
}

// Fog on drawn pixels (the quad has no fog coordinate of its own).
void pixels_fog(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(16, 12);
  gl.Enable(GL_FOG);
  const float color[] = {0.8f, 0.2f, 0.4f, 1.0f};
  gl.Fogfv(GL_FOG_COLOR, color);
  gl.Fogi(GL_FOG_MODE, GL_LINEAR);
  gl.Fogf(GL_FOG_START, -1.0f);
  gl.Fogf(GL_FOG_END, 2.0f);
  gl.RasterPos3f(2, 2, 0.5f);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.Fogi(GL_FOG_MODE, GL_EXP);
  gl.Fogf(GL_FOG_DENSITY, 0.7f);
  gl.RasterPos3f(20, 2, -0.5f);
  gl.DrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.Fogf(GL_FOG_START, 0.0f);
  gl.Fogf(GL_FOG_END, 1.0f);
  gl.Fogf(GL_FOG_DENSITY, 1.0f);
  gl.Disable(GL_FOG);
}

// GL 1.4's colour sum and fog coordinate on pixel rectangles: glDrawPixels,
// glCopyPixels and glBitmap with GL_COLOR_SUM and a current secondary colour
// (unlit, lit with GL_SEPARATE_SPECULAR_COLOR), and fog from the raster
// position's fog coordinate (GL_FOG_COORD_SRC = GL_FOG_COORD). The
// secondary colour is set before the raster position: Mesa's glBitmap
// reads ctx->Current, which a later glSecondaryColor reaches only at the
// next FLUSH_CURRENT (glRasterPos, glGet); FixedGL takes the newest value.
void pixels_gl14(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.1f, 0.1f, 0.2f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(12, 10);
  const GLubyte mask[10 * 2] = {0xff, 0xc0, 0x81, 0x40, 0x5a, 0x80, 0xff, 0xc0, 0x24, 0x00,
                                0x99, 0x40, 0xe7, 0x80, 0x18, 0x40, 0xff, 0xc0, 0x3c, 0x00};
  auto draw_all = [&](int row) {
    gl.RasterPos2i(2, 2 + 12 * row);
    gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    gl.RasterPos2i(16, 2 + 12 * row);
    gl.CopyPixels(2, 2, 12, 10, GL_COLOR);
    gl.RasterPos2i(30, 2 + 12 * row);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // the mask's rows are 2 bytes
    gl.Bitmap(10, 10, 0.0f, 0.0f, 0.0f, 0.0f, mask);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  };
  gl.Color4f(0.3f, 0.4f, 0.2f, 1.0f);
  gl.SecondaryColor3f(0.5f, 1.5f, -0.25f);
  gl.Enable(GL_COLOR_SUM);
  draw_all(0);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  const float spec[4] = {0.6f, 0.2f, 0.1f, 1.0f};
  gl.Materialfv(GL_FRONT, GL_SPECULAR, spec);
  gl.Normal3f(0.0f, 0.0f, 1.0f);
  draw_all(1);
  gl.Disable(GL_COLOR_SUM);
  draw_all(2);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  gl.Disable(GL_LIGHTING);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_MODE, GL_LINEAR);
  gl.Fogf(GL_FOG_START, 0.0f);
  gl.Fogf(GL_FOG_END, 4.0f);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  gl.FogCoordf(1.5f);
  draw_all(3);
  gl.FogCoordf(-2.0f);
  draw_all(4);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  gl.Disable(GL_FOG);
  (void)h;
}

// NaN, infinite and huge zooms and positions: nothing may crash or write
// outside the window.
void pixels_stress(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  reset_pixel_state(gl);
  clear_all(gl, 0.0f, 0.2f, 0.0f, 1.0f);
  const std::vector<GLubyte> img = gradient_rgba(8, 8);
  const float nan = std::nanf("");
  const float zooms[][2] = {{nan, 1.0f}, {1.0f, INFINITY}, {1e30f, 1e30f}, {-1e30f, 2.0f},
                            {1e-30f, 1e-30f}, {0.0f, 0.0f}, {1e6f, 1.0f}};
  int k = 0;
  for (const auto& z : zooms) {
    gl.PixelZoom(z[0], z[1]);
    gl.WindowPos2i(4 + 8 * k, 4 + 4 * k);
    gl.DrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    gl.CopyPixels(0, 0, 8, 8, GL_COLOR);
    ++k;
  }
  gl.PixelZoom(1.0f, 1.0f);
  gl.WindowPos2f(1e9f, -1e9f);
  gl.DrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.CopyPixels(0, 0, 8, 8, GL_COLOR);
  gl.WindowPos2f(3e9f, 20.0f);
  gl.DrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.CopyPixels(0, 0, 8, 8, GL_COLOR);
  gl.WindowPos2i(20, 20);
  gl.CopyPixels(-2000000000, 0, 8, 8, GL_COLOR);
  gl.CopyPixels(0, 0, 2000000000, 2000000000, GL_COLOR);
}

}  // namespace

void add_pixel_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("pixels_formats", 66, 40, pixels_formats));
  scenes.push_back(make("pixels_types", 80, 38, pixels_types));
  scenes.push_back(make("pixels_unpack", 64, 40, pixels_unpack));
  scenes.push_back(make("pixels_zoom", 128, 96, pixels_zoom));
  // Where a sample point falls exactly on a texel boundary, each of the
  // quad's two triangles rounds its own texture coordinate planes.
  scenes.push_back(make("pixels_zoom_ties", 132, 80, pixels_zoom_ties));
  // A BGRA buffer without depth or stencil is what llvmpipe's linear
  // rasterizer (and its rectangle path) asks for; OSMesa's quad is two
  // triangles there too.
  Scene ties_linear = make("pixels_zoom_ties_bgra_linear", 132, 80, pixels_zoom_ties);
  ties_linear.format = OSMESA_BGRA;
  ties_linear.depth_bits = ties_linear.stencil_bits = 0;
  scenes.push_back(ties_linear);
  // A quad past an edge is clipped by the draw module: its planes are the
  // clipped triangles'.
  scenes.push_back(make("pixels_edges", 80, 60, pixels_edges));
  scenes.push_back(make("pixels_depth_test", 100, 60, pixels_depth_test));
  scenes.push_back(make("pixels_fragment_ops", 96, 48, pixels_fragment_ops));
  scenes.push_back(make("pixels_depth_images", 80, 50, pixels_depth_images));
  Scene z16 = make("pixels_depth_images_z16", 80, 50, pixels_depth_images);
  z16.depth_bits = 16;
  z16.stencil_bits = 0;
  scenes.push_back(z16);
  scenes.push_back(make("pixels_stencil_images", 72, 50, pixels_stencil_images));
  scenes.push_back(make("pixels_copy", 128, 64, pixels_copy));
  scenes.push_back(make("pixels_copy_depth_stencil", 132, 64, pixels_copy_depth_stencil));
  // Without a stencil buffer the depth blit into the temporary texture is a
  // plain copy (Z24X8), and Z16 (below) always is.
  Scene copy_z24x8 = make("pixels_copy_depth_z24x8", 132, 64, pixels_copy_depth_stencil);
  copy_z24x8.stencil_bits = 0;
  scenes.push_back(copy_z24x8);
  Scene copy_z16 = make("pixels_copy_depth_z16", 132, 64, pixels_copy_depth_stencil);
  copy_z16.depth_bits = 16;
  copy_z16.stencil_bits = 0;
  scenes.push_back(copy_z16);
  scenes.push_back(make("pixels_transfer", 64, 40, pixels_transfer));
  scenes.push_back(make("pixels_lists", 80, 60, pixels_lists));
  scenes.push_back(make("pixels_fog", 40, 20, pixels_fog));
  scenes.push_back(make("pixels_stress", 72, 48, pixels_stress));
  scenes.push_back(make("pixels_gl14", 44, 62, pixels_gl14));
}
