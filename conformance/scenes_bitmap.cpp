// The raster position and glBitmap: text as GLUT draws it, fractional and
// off-window positions, the unpack state, bitmaps wider or taller than
// Mesa's bitmap cache, fragment operations on bitmap fragments, the state a
// cached bitmap is drawn with, display lists, invalid raster positions.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace scene;

// An 8x10 glyph per letter of "FIXEDGL" plus a box, MSB first, bottom row
// first, as GLUT's bitmap fonts are laid out.
const GLubyte kGlyphs[8][10] = {
    {0x60, 0x60, 0x60, 0x60, 0x7c, 0x7c, 0x60, 0x60, 0x7e, 0x7e},  // F
    {0x3c, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x3c},  // I
    {0xc3, 0x66, 0x3c, 0x18, 0x18, 0x18, 0x3c, 0x66, 0xc3, 0x81},  // X
    {0x7e, 0x7e, 0x60, 0x60, 0x7c, 0x7c, 0x60, 0x60, 0x7e, 0x7e},  // E
    {0x78, 0x6c, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x6c, 0x78},  // D
    {0x3c, 0x66, 0x66, 0x6e, 0x60, 0x60, 0x60, 0x66, 0x66, 0x3c},  // G
    {0x7e, 0x7e, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60},  // L
    {0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff},  // box
};

void text(const GLDispatch& gl, const char* s, float advance = 9.0f) {
  for (; *s; ++s) {
    int g = 7;
    switch (*s) {
      case 'F': g = 0; break;
      case 'I': g = 1; break;
      case 'X': g = 2; break;
      case 'E': g = 3; break;
      case 'D': g = 4; break;
      case 'G': g = 5; break;
      case 'L': g = 6; break;
      default: break;
    }
    gl.Bitmap(8, 10, 0.0f, 2.0f, advance, 0.0f, kGlyphs[g]);
  }
}

// A GLUT-style overlay: orthographic window coordinates, lighting and
// depth off, strings in several colours at integer and fractional
// positions, then a string with a moved origin.
void bitmap_text(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // as GLUT does around its glBitmap calls
  clear_all(gl, 0.1f, 0.15f, 0.2f, 1.0f);
  for (int line = 0; line < 8; ++line) {
    const Color c = palette(line);
    gl.Color3f(c.r, c.g, c.b);
    gl.RasterPos2f(2.0f + 0.37f * float(line), float(h) - 14.0f - 13.0f * float(line) + 0.25f * float(line));
    text(gl, line % 2 ? "FIXEDGL FIXEDGL" : "GLIDE FIX DEG", 9.0f + 0.5f * float(line % 3));
  }
  gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
  gl.RasterPos2i(w - 20, 3);
  text(gl, "FIXEDGL", -9.0f);  // runs left, off the window
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// Positions on the 0.0001 truncation edge, negative origins, bitmaps that
// start left of or below the window, and bitmaps too wide (600 pixels) or
// too tall (40 rows) for the 512x32 cache.
void bitmap_positions(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float fractions[] = {0.0f, 0.99985f, 0.9999f, 0.5f, 0.99995f, 0.0001f};
  for (int i = 0; i < 6; ++i) {
    gl.Color3f(1.0f, float(i) / 5.0f, 0.0f);
    gl.RasterPos2f(4.0f + 12.0f * float(i) + fractions[i], 4.0f + fractions[5 - i]);
    gl.Bitmap(8, 10, 0.0f, 0.0f, 0.0f, 0.0f, kGlyphs[i]);
    gl.RasterPos2f(4.0f + 12.0f * float(i), 20.0f);
    gl.Bitmap(8, 10, -0.5f + 0.3f * float(i), 1.7f - 0.6f * float(i), 0, 0, kGlyphs[7]);
  }
  // Partly outside: the window clips, the raster position stays valid.
  gl.Color3f(0.3f, 0.6f, 1.0f);
  gl.RasterPos2f(2.0f, 2.0f);
  gl.Bitmap(8, 10, 6.0f, 5.0f, 0, 0, kGlyphs[2]);
  gl.RasterPos2f(float(w) - 3.0f, float(h) - 3.0f);
  gl.Bitmap(8, 10, 0.0f, 0.0f, 0, 0, kGlyphs[2]);
  // Uncached sizes: a 600x3 bar and a 8x40 column of bits.
  std::vector<GLubyte> wide(75 * 3);
  for (size_t i = 0; i < wide.size(); ++i) wide[i] = GLubyte(0x5a ^ (i * 37));
  gl.Color3f(0.0f, 1.0f, 0.5f);
  gl.RasterPos2f(1.0f, 40.0f);
  gl.Bitmap(600, 3, 0, 0, 0, 0, wide.data());
  std::vector<GLubyte> tall(40);
  for (size_t i = 0; i < tall.size(); ++i) tall[i] = GLubyte(0xf0 >> (i % 5));
  gl.RasterPos2f(float(w) - 12.0f, 46.0f);
  gl.Bitmap(8, 40, 0, 0, 0, 0, tall.data());
  // A zero-size bitmap only moves the raster position.
  gl.RasterPos2f(30.0f, 50.0f);
  gl.Bitmap(0, 0, 0, 0, 20.0f, 3.0f, nullptr);
  gl.Bitmap(8, 10, 0, 0, 0, 0, kGlyphs[4]);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// The unpack state: LSB-first bits, every alignment, row length and skips.
void bitmap_unpack(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  std::vector<GLubyte> bits(64 * 4);
  for (size_t i = 0; i < bits.size(); ++i) bits[i] = GLubyte((i * 73) ^ (i >> 2));
  const int alignments[] = {1, 2, 4, 8};
  for (int a = 0; a < 4; ++a) {
    for (int variant = 0; variant < 4; ++variant) {
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, alignments[a]);
      gl.PixelStorei(GL_UNPACK_LSB_FIRST, variant & 1);
      gl.PixelStorei(GL_UNPACK_ROW_LENGTH, variant & 2 ? 21 : 0);
      gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, variant == 3 ? 5 : 0);
      gl.PixelStorei(GL_UNPACK_SKIP_ROWS, variant == 3 ? 2 : 0);
      const Color c = palette(a * 4 + variant);
      gl.Color3f(c.r, c.g, c.b);
      gl.RasterPos2i(2 + 24 * variant, 2 + 16 * a);
      gl.Bitmap(19, 13, 0, 0, 0, 0, bits.data());
    }
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, 0);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
}

// Bitmap fragments through depth (the raster z), alpha test, blending and
// stencil; overlapping bitmaps in one cache batch cover a pixel once; a
// cached bitmap keeps the fragment state of its glBitmap, not of the draw
// that flushes it.
void bitmap_fragment_ops(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.Begin(GL_TRIANGLES);  // a depth ramp to test bitmap depth against
  gl.Color3f(0.2f, 0.2f, 0.6f);
  gl.Vertex3f(-1.0f, -1.0f, -0.8f);
  gl.Vertex3f(1.0f, -1.0f, 0.8f);
  gl.Vertex3f(1.0f, 1.0f, 0.8f);
  gl.End();
  for (int i = 0; i < 6; ++i) {
    gl.Color4f(1.0f, 0.5f, float(i) / 5.0f, 0.3f + 0.1f * float(i));
    gl.RasterPos3f(-0.9f + 0.3f * float(i), -0.6f, -0.9f + 0.36f * float(i));
    text(gl, "EX");
  }
  gl.Disable(GL_DEPTH_TEST);
  // Overlaps within one batch, blended.
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE);
  gl.Color4f(0.5f, 0.5f, 0.5f, 0.5f);
  gl.RasterPos2f(-0.9f, 0.0f);
  text(gl, "XXXXXXXX", 3.0f);
  gl.Disable(GL_BLEND);
  // Cached under no blending, flushed by a draw after blending is enabled.
  gl.Color4f(0.0f, 1.0f, 0.0f, 0.25f);
  gl.RasterPos2f(-0.9f, 0.4f);
  text(gl, "FIX");
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1.0f, 0.0f, 0.0f, 0.5f);
  gl.Vertex2f(0.2f, 0.2f);
  gl.Vertex2f(0.9f, 0.2f);
  gl.Vertex2f(0.9f, 0.9f);
  gl.End();
  gl.Disable(GL_BLEND);
  // Alpha test and stencil on bitmap fragments.
  gl.Enable(GL_ALPHA_TEST);
  gl.AlphaFunc(GL_GREATER, 0.5f);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 1, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  for (int i = 0; i < 4; ++i) {
    gl.Color4f(1.0f, 1.0f, 1.0f, 0.3f + 0.2f * float(i));
    gl.RasterPos2f(-0.9f + 0.45f * float(i), -0.9f);
    text(gl, "GL");
  }
  gl.Disable(GL_ALPHA_TEST);
  gl.StencilFunc(GL_EQUAL, 1, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.Begin(GL_QUADS);
  gl.Color3f(0.0f, 1.0f, 1.0f);
  gl.Vertex2f(-1.0f, -1.0f);
  gl.Vertex2f(1.0f, -1.0f);
  gl.Vertex2f(1.0f, -0.7f);
  gl.Vertex2f(-1.0f, -0.7f);
  gl.End();
  gl.Disable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// Raster positions through transforms and perspective; positions outside
// the view volume are invalid (nothing drawn, glBitmap does not move
// them) until glWindowPos sets a valid one; scissor switches flush the
// cache; bitmaps compiled into a list draw uncached with the unpack state
// of compile time.
void bitmap_transforms_lists(const GLDispatch& gl, int w, int h) {
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 10.0);
  clear_all(gl, 0.05f, 0.05f, 0.05f, 1.0f);
  for (int i = 0; i < 7; ++i) {
    gl.PushMatrix();
    gl.Translatef(-0.8f + 0.25f * float(i), 0.5f - 0.1f * float(i), -2.0f - 0.5f * float(i));
    gl.Rotatef(20.0f * float(i), 0.0f, 0.0f, 1.0f);
    gl.Color3f(1.0f, 1.0f - 0.1f * float(i), 0.1f * float(i));
    gl.RasterPos3f(0.1f, 0.0f, 0.0f);
    text(gl, "DIG");
    gl.PopMatrix();
  }
  gl.RasterPos3f(0.0f, 0.0f, 2.0f);  // behind the eye: invalid
  text(gl, "XXXX");
  gl.RasterPos3f(50.0f, 0.0f, -2.0f);  // beside the frustum: invalid
  text(gl, "XXXX");
  gl.Color3f(0.5f, 1.0f, 0.5f);
  gl.WindowPos2i(4, 4);
  text(gl, "FIXED");
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w / 2, h);
  text(gl, "GGGGGGGG");  // drawn when the scissor test is switched off
  gl.Disable(GL_SCISSOR_TEST);
  const GLuint list = gl.GenLists(1);
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, 1);
  gl.NewList(list, GL_COMPILE);
  gl.Color3f(1.0f, 0.3f, 0.3f);
  gl.WindowPos2f(6.5f, float(h) - 20.0f);
  text(gl, "LIDE");
  gl.EndList();
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, 0);
  gl.CallList(list);
  gl.CallList(list);  // the same place again: drawn twice
  gl.DeleteLists(list, 1);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// Lit raster colours: one directional and one positional spot light,
// specular, the raster position at several places and normals.
void bitmap_lit(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  const float dir[] = {0.3f, 0.6f, 1.0f, 0.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  const float pos[] = {0.5f, -0.5f, 1.5f, 1.0f};
  const float red[] = {1.0f, 0.3f, 0.2f, 1.0f};
  gl.Lightfv(GL_LIGHT1, GL_POSITION, pos);
  gl.Lightfv(GL_LIGHT1, GL_DIFFUSE, red);
  gl.Lightfv(GL_LIGHT1, GL_SPECULAR, red);
  gl.Lightf(GL_LIGHT1, GL_SPOT_CUTOFF, 60.0f);
  gl.Lightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.4f);
  const float spec[] = {0.8f, 0.8f, 0.8f, 1.0f};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 17.0f);
  for (int i = 0; i < 24; ++i) {
    const float a = float(i) * 0.26f;
    gl.Normal3f(std::cos(a), std::sin(a) * 0.5f, 0.8f);
    gl.RasterPos2f(-0.95f + 0.16f * float(i % 12), -0.8f + 0.9f * float(i / 12));
    gl.Bitmap(8, 10, 0, 0, 0, 0, kGlyphs[7]);
  }
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_LIGHT1);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

}  // namespace

void add_bitmap_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("bitmap_text", 160, 120, bitmap_text));
  scenes.push_back(make("bitmap_positions", 96, 96, bitmap_positions));
  scenes.push_back(make("bitmap_unpack", 100, 66, bitmap_unpack));
  scenes.push_back(make("bitmap_fragment_ops", 128, 96, bitmap_fragment_ops));
  scenes.push_back(make("bitmap_transforms_lists", 128, 96, bitmap_transforms_lists));
  scenes.push_back(make("bitmap_lit", 128, 64, bitmap_lit));
}
