// glPixelMap and glGetPixelMap against Mesa: what each entry point stores
// and answers, its errors, display lists and the attribute stack, and where
// the maps act: colour-index and stencil glDrawPixels, stencil glReadPixels
// with the index shift, offset and GL_MAP_STENCIL.
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr GLenum kDepthStencil = 0x84F9;     // GL_DEPTH_STENCIL
constexpr GLenum kUnsignedInt24_8 = 0x84FA;  // GL_UNSIGNED_INT_24_8
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

constexpr GLenum kMaps[] = {
    GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G,
    GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G,
    GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A};
constexpr GLenum kSizes[] = {
    GL_PIXEL_MAP_I_TO_I_SIZE, GL_PIXEL_MAP_S_TO_S_SIZE, GL_PIXEL_MAP_I_TO_R_SIZE,
    GL_PIXEL_MAP_I_TO_G_SIZE, GL_PIXEL_MAP_I_TO_B_SIZE, GL_PIXEL_MAP_I_TO_A_SIZE,
    GL_PIXEL_MAP_R_TO_R_SIZE, GL_PIXEL_MAP_G_TO_G_SIZE, GL_PIXEL_MAP_B_TO_B_SIZE,
    GL_PIXEL_MAP_A_TO_A_SIZE};

template <class T>
std::string hex_values(const std::vector<T>& v) {
  std::string s;
  char buf[24];
  for (T x : v) {
    std::snprintf(buf, sizeof buf, "%llx ", static_cast<unsigned long long>(x));
    s += buf;
  }
  return s;
}

// Every map's size and entries, read back through all three entry points.
void all_maps(Trace& t, const std::string& label) {
  const GLDispatch& gl = t.gl;
  for (size_t m = 0; m < std::size(kMaps); ++m) {
    const std::string name = label + " map " + std::to_string(m);
    t.integers(kSizes[m], 1, name + " size");
    GLint size = 0;
    gl.GetIntegerv(kSizes[m], &size);
    if (size < 1 || size > 256) continue;
    std::vector<GLfloat> f(size_t(size) + 1, -7.0f);
    std::vector<GLuint> u(size_t(size) + 1, 0xdeadbeef);
    std::vector<GLushort> us(size_t(size) + 1, 0xbeef);
    gl.GetPixelMapfv(kMaps[m], f.data());
    gl.GetPixelMapuiv(kMaps[m], u.data());
    gl.GetPixelMapusv(kMaps[m], us.data());
    std::vector<uint32_t> fbits;
    for (float x : f) fbits.push_back(std::bit_cast<uint32_t>(x));
    t.note(name + " fv", hex_values(fbits));
    t.note(name + " uiv", hex_values(u));
    t.note(name + " usv", hex_values(us));
  }
  t.integers(GL_MAX_PIXEL_MAP_TABLE, 1, label + " GL_MAX_PIXEL_MAP_TABLE");
  t.error(label);
}

// Values of every kind: inside [0, 1], beyond it, negative, fractions that
// round either way, NaN and infinities.
std::vector<GLfloat> float_values(int n) {
  const float pool[] = {0.25f, 1.5f, -0.5f, 0.5f, 2.5f, 3.5f, -2.5f, 1e10f, kNaN, kInf, -kInf,
                        0.999f, 7.0f, 0.1f, 255.6f, -1e10f};
  std::vector<GLfloat> v;
  for (int i = 0; i < n; ++i) v.push_back(pool[size_t(i) % std::size(pool)] + float(i / 16));
  return v;
}

TEST(PixelMap, StoredAndQueriedAsMesaDoes) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    all_maps(t, "defaults");
    const std::vector<GLfloat> f = float_values(16);
    for (GLenum map : kMaps) gl.PixelMapfv(map, 16, f.data());
    all_maps(t, "fv");
    std::vector<GLuint> u;
    for (int i = 0; i < 8; ++i) u.push_back(GLuint(i) * 0x23456789u);
    for (GLenum map : kMaps) gl.PixelMapuiv(map, 8, u.data());
    all_maps(t, "uiv");
    std::vector<GLushort> us;
    for (int i = 0; i < 4; ++i) us.push_back(GLushort(i * 21845 + 3));
    for (GLenum map : kMaps) gl.PixelMapusv(map, 4, us.data());
    all_maps(t, "usv");
    const std::vector<GLfloat> full = float_values(256);
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_R, 256, full.data());
    gl.PixelMapfv(GL_PIXEL_MAP_R_TO_R, 255, full.data());  // colour maps need no power of two
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, full.data());   // nor, in Mesa, I_TO_I
    all_maps(t, "full tables");
  });
}

TEST(PixelMap, Errors) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLfloat> f = float_values(300);
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_G, 0, f.data());
    t.error("size 0", GL_INVALID_VALUE);
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_G, -4, f.data());
    t.error("size -4", GL_INVALID_VALUE);
    gl.PixelMapfv(GL_PIXEL_MAP_A_TO_A, 257, f.data());
    t.error("size 257", GL_INVALID_VALUE);
    gl.PixelMapfv(GL_PIXEL_MAP_S_TO_S, 6, f.data());
    t.error("S_TO_S size 6", GL_INVALID_VALUE);
    const GLuint u[3] = {1, 2, 3};
    gl.PixelMapuiv(GL_PIXEL_MAP_I_TO_A, 3, u);
    t.error("I_TO_A size 3", GL_INVALID_VALUE);
    gl.PixelMapfv(0x1234, 4, f.data());
    t.error("bad map", GL_INVALID_ENUM);
    gl.PixelMapfv(0x1234, 0, f.data());
    t.error("bad map and size: the size first", GL_INVALID_VALUE);
    GLfloat out[4];
    gl.GetPixelMapfv(GL_PIXEL_MAP_I_TO_I_SIZE, out);
    t.error("query of a size name", GL_INVALID_ENUM);
    gl.Begin(GL_POINTS);
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, f.data());
    gl.End();
    t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
    all_maps(t, "after the errors");
  });
}

TEST(PixelMap, ListsAndTheAttributeStack) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLfloat> f = float_values(8);
    const GLushort us[2] = {65535, 1000};
    gl.NewList(1, GL_COMPILE);
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_B, 8, f.data());
    gl.PixelMapusv(GL_PIXEL_MAP_G_TO_G, 2, us);
    gl.PixelMapfv(GL_PIXEL_MAP_S_TO_S, 5, f.data());  // the error comes when it runs
    gl.EndList();
    all_maps(t, "compiled");
    gl.CallList(1);
    t.error("the list's bad size", GL_INVALID_VALUE);
    all_maps(t, "called");
    gl.PushAttrib(GL_ALL_ATTRIB_BITS);
    gl.PixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, f.data() + 3);
    gl.PopAttrib();
    all_maps(t, "no attribute group holds the maps");
  });
}

// Mesa's st_DrawPixels caches the texture it made from an image and reuses
// it for the same pointer and bytes (search_drawpixels_cache), even after
// the pixel maps changed, which FixedGL does not copy (it applies the maps
// at each draw, as the spec says): every draw here gets a fresh copy.
template <class T, size_t N>
const void* fresh_copy(const T (&image)[N]) {
  static std::vector<std::vector<T>> copies;  // alive for the process: no address reused
  copies.emplace_back(image, image + N);
  return copies.back().data();
}

// A 4x4 image of colour indices 0..15 drawn at (1, 1), in several types.
// `map_color` is on during the draw only: glReadPixels would apply it too.
void index_images(Trace& t, bool map_color = false) {
  const GLDispatch& gl = t.gl;
  gl.ClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  const GLubyte ub[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 255};
  const GLshort s[16] = {-1, 1, 2, 300, 4, -5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  const GLfloat fl[16] = {0.0f, 1.9f, 2.5f, 3.0f, -1.0f, 5.0f, 6.0f, 7.0f,
                          8.0f, 9.0f, 1e9f, kNaN, 12.0f, 13.0f, 14.0f, 15.0f};
  // Eight bits a row: Mesa unpacks a colour-index image as one long row
  // (_mesa_unpack_color_index_to_rgba_float extracts width * height
  // indices from the first row's address), which differs from the spec's
  // padded rows whenever a row does not end on the unpack alignment; this
  // image's rows do.
  const GLubyte bits[4] = {0xa0, 0x5f, 0xf0, 0x3c};
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  struct Image {
    GLenum type;
    const void* data;
    const char* name;
  } images[] = {{GL_UNSIGNED_BYTE, fresh_copy(ub), "ubyte"},
                {GL_SHORT, fresh_copy(s), "short"},
                {GL_FLOAT, fresh_copy(fl), "float"},
                {GL_BITMAP, fresh_copy(bits), "bitmap"}};
  for (const Image& im : images) {
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.WindowPos2i(1, 1);
    gl.PixelTransferi(GL_MAP_COLOR, map_color);
    gl.DrawPixels(im.type == GL_BITMAP ? 8 : 4, 4, GL_COLOR_INDEX, im.type, im.data);
    gl.PixelTransferi(GL_MAP_COLOR, GL_FALSE);
    t.pixels(std::string("colour index ") + im.name, 10, 6);
  }
}

// I_TO_R/G/B/A maps of 16, 8, 16 and 4 entries (indices wrap at each size)
// with values inside and beyond [0, 1].
void index_to_rgba_maps(const GLDispatch& gl) {
  std::vector<GLfloat> r, g, b, a;
  for (int i = 0; i < 16; ++i) {
    r.push_back(float(i) / 15.0f);
    g.push_back(1.0f - float(i) / 20.0f);
    b.push_back(i % 3 == 0 ? 1.5f : 0.33f * float(i % 3));
    a.push_back(0.5f + float(i) / 64.0f);
  }
  gl.PixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, r.data());
  gl.PixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, g.data());
  gl.PixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, b.data());
  gl.PixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, a.data());
}

TEST(PixelMap, ColourIndexImages) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    index_images(t);  // the default one-entry maps: every index is black
    index_to_rgba_maps(gl);
    index_images(t);
    // Index shift and offset and GL_MAP_COLOR: st_DrawPixels uploads without them.
    gl.PixelTransferi(GL_INDEX_SHIFT, 1);
    gl.PixelTransferi(GL_INDEX_OFFSET, 3);
    index_images(t, true);
    t.error("after the images");
  });
}

// Colour-index texture images (texstore.c through
// _mesa_unpack_color_index_to_rgba_ubyte): unlike glDrawPixels, the index
// shift and offset apply; read back with glGetTexImage, for byte, short,
// float and GL_BITMAP indices, glTexSubImage and a display list.
TEST(PixelMap, ColourIndexTextures) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    index_to_rgba_maps(gl);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    const GLubyte bytes[8] = {0, 1, 5, 9, 14, 15, 200, 77};
    const GLshort shorts[8] = {-3, 2, 31, 7, 1000, -1, 6, 12};
    const GLfloat floats[8] = {1.9f, -2.5f, 3.0f, 15.5f, 1e9f, 4.2f, 8.0f, 0.5f};
    const GLubyte bits[2] = {0xa5, 0x3c};
    auto readback = [&](const std::string& label) {
      GLubyte out[32] = {};
      gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
      std::string v;
      for (GLubyte x : out) v += std::to_string(x) + " ";
      t.note(label, v);
      t.error(label);
    };
    for (int shift : {0, 1, -1}) {
      gl.PixelTransferi(GL_INDEX_SHIFT, shift);
      gl.PixelTransferi(GL_INDEX_OFFSET, shift == 0 ? 0 : 3);
      gl.PixelTransferf(GL_RED_SCALE, shift == 0 ? 1.0f : 0.5f);  // not applied to indices
      const std::string s = " shift " + std::to_string(shift);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, bytes);
      readback("ubyte" + s);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB5_A1, 4, 2, 0, GL_COLOR_INDEX, GL_SHORT, shorts);
      readback("short rgb5_a1" + s);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 4, 2, 0, GL_COLOR_INDEX, GL_FLOAT, floats);
      readback("float luminance alpha" + s);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
      readback("bitmap" + s);
      gl.PixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
      gl.TexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 3, 2, GL_COLOR_INDEX, GL_BITMAP, bits);
      gl.PixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
      readback("bitmap sub lsb first" + s);
    }
    // Mesa reads the indices as one run, across the row padding: 3-wide
    // rows, 4-byte alignment, both bit orders. (No skipped pixels: Mesa
    // applies the skips again to its RGBA copy of the indices and reads
    // past that copy's end.)
    const GLubyte padded[16] = {1, 2, 3, 99, 4, 5, 6, 98, 7, 8, 9, 97, 10, 11, 12, 96};
    const GLubyte bit_rows[8] = {0xe1, 0x5a, 0x0f, 0x33, 0x96, 0xc3, 0x18, 0x7e};
    auto uploads = [&](const std::string& label, bool listed) {
      // Each upload direct, or compiled into a list (which copies the
      // pixels as save_TexImage2D does) and called.
      auto upload = [&](GLsizei w, GLenum type, const GLubyte* pixels) {
        if (listed) gl.NewList(2, GL_COMPILE);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, 2, 0, GL_COLOR_INDEX, type, pixels);
        if (listed) gl.EndList(), gl.CallList(2);
      };
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
      upload(3, GL_UNSIGNED_BYTE, padded);
      readback(label + " padded bytes");
      for (GLboolean lsb : {GL_FALSE, GL_TRUE}) {
        gl.PixelStorei(GL_UNPACK_LSB_FIRST, lsb);
        upload(3, GL_BITMAP, bit_rows);
        readback(label + " bitmap rows lsb " + std::to_string(lsb));
      }
      gl.PixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    };
    uploads("immediate", false);
    gl.NewList(1, GL_COMPILE);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, bytes);
    gl.EndList();
    gl.PixelTransferi(GL_INDEX_OFFSET, 5);  // at execution, not compilation
    gl.CallList(1);
    readback("from a list");
    uploads("list", true);
  });
}

// glReadPixels through the transfer operations (read_rgba_pixels' float
// path): scale and bias, GL_MAP_COLOR, both, for every colour format and
// type and a packed one, on a drawn gradient.
TEST(PixelMap, ReadPixelsTransfer) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    corner_gradient_quad(gl, {{0.0f, 0.2f, 1.0f, 0.3f}, {1.0f, 0.5f, 0.0f, 1.0f},
                              {0.7f, 0.0f, 0.4f, 0.0f}, {0.1f, 0.9f, 0.6f, 0.8f}});
    std::vector<GLfloat> ramp;
    for (int i = 0; i < 8; ++i) ramp.push_back(1.0f - float(i) / 9.0f + (i == 3 ? 2.0f : 0.0f));
    gl.PixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, ramp.data());
    gl.PixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, ramp.data() + 5);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    const GLenum formats[] = {GL_RGBA, GL_RGB, GL_RED, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGRA};
    const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                            GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    auto read_all = [&](const std::string& label) {
      for (GLenum f : formats)
        for (GLenum ty : types) {
          std::vector<GLubyte> out(4 * 4 * 4 * 4, 0xcd);
          gl.ReadPixels(3, 5, 4, 4, f, ty, out.data());
          t.note(label + " " + std::to_string(f) + "/" + std::to_string(ty), hex_values(out));
        }
      std::vector<GLubyte> packed(4 * 4 * 4, 0xcd);
      gl.ReadPixels(3, 5, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, packed.data());
      t.note(label + " 565", hex_values(packed));
      gl.ReadPixels(3, 5, 4, 4, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, packed.data());
      t.note(label + " 10_10_10_2", hex_values(packed));
      t.error(label);
    };
    read_all("plain");
    gl.PixelTransferf(GL_RED_SCALE, 1.7f);
    gl.PixelTransferf(GL_GREEN_BIAS, -0.3f);
    gl.PixelTransferf(GL_ALPHA_SCALE, 0.5f);
    gl.PixelTransferf(GL_BLUE_BIAS, 0.25f);
    read_all("scale and bias");
    gl.PixelTransferi(GL_MAP_COLOR, GL_TRUE);
    read_all("scale, bias and maps");
    gl.PixelTransferf(GL_RED_SCALE, 1.0f);
    gl.PixelTransferf(GL_GREEN_BIAS, 0.0f);
    gl.PixelTransferf(GL_ALPHA_SCALE, 1.0f);
    gl.PixelTransferf(GL_BLUE_BIAS, 0.0f);
    read_all("maps");
  });
}

// GL_MAP_COLOR on RGBA glDrawPixels and glCopyPixels, alone and after the
// colour scale and bias, with maps of several sizes (on for the draw only).
// Red and green only: Mesa's lowering (nir_lower_drawpixels) gives its
// second lookup, for blue and alpha, no texture, so it samples the image
// itself at (b, a) and keeps that texel's red and green (measured);
// FixedGL looks blue and alpha up in their own maps, the way red and green
// are, and the colour mask keeps them out of the comparison.
TEST(PixelMap, ColourMapsOnRgbaImages) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    std::vector<GLfloat> r, g, b, a;
    for (int i = 0; i < 256; ++i) {
      r.push_back(1.0f - float(i) / 255.0f);
      g.push_back(float((i * 37) % 256) / 255.0f);
      b.push_back(i % 2 ? 0.25f : 0.75f);
      a.push_back(float(i) / 300.0f);
    }
    gl.PixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, r.data());
    gl.PixelMapfv(GL_PIXEL_MAP_G_TO_G, 7, g.data());
    gl.PixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, b.data());
    gl.PixelMapfv(GL_PIXEL_MAP_A_TO_A, 100, a.data());
    GLubyte image[8 * 4 * 4];
    for (int i = 0; i < 8 * 4 * 4; ++i) image[i] = GLubyte(i * 29 + 3);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.ClearColor(0.1f, 0.3f, 0.5f, 0.7f);
    // The transfer state is on for the draws only: glReadPixels applies it too.
    auto transfer = [&](bool scale_bias, bool map) {
      gl.PixelTransferf(GL_RED_SCALE, scale_bias ? 1.7f : 1.0f);
      gl.PixelTransferf(GL_GREEN_BIAS, scale_bias ? -0.3f : 0.0f);
      gl.PixelTransferf(GL_ALPHA_SCALE, scale_bias ? -1.0f : 1.0f);
      gl.PixelTransferi(GL_MAP_COLOR, map);
    };
    for (bool scale_bias : {false, true}) {
      gl.Clear(GL_COLOR_BUFFER_BIT);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE);
      gl.WindowPos2i(1, 1);
      transfer(scale_bias, true);
      gl.DrawPixels(8, 4, GL_RGBA, GL_UNSIGNED_BYTE, fresh_copy(image));
      transfer(false, false);
      t.pixels(scale_bias ? "drawn after scale and bias" : "drawn", 10, 6);
      gl.WindowPos2i(1, 6);
      transfer(scale_bias, true);
      gl.CopyPixels(1, 1, 8, 4, GL_COLOR);
      transfer(false, false);
      t.pixels(scale_bias ? "copied after scale and bias" : "copied", 10, 11);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    t.error("after the images");
  });
}

// The stencil buffer's bottom-left 4x4 values read as `type`, in hex.
void read_stencil(Trace& t, GLenum type, const std::string& label) {
  std::vector<uint8_t> bytes(16 * 4, 0xcd);
  t.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  t.gl.ReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, type, bytes.data());
  t.note(label, hex_values(bytes));
}

// A 4x4 stencil image of 0, 17, .., 255 at the origin, in `type`, with or
// without GL_MAP_STENCIL (on for the draw only: glReadPixels applies it too).
void draw_stencil(const GLDispatch& gl, GLenum type, bool map) {
  GLubyte ub[16];
  GLushort us[16];
  GLfloat fl[16];
  GLuint ds[16];  // GL_UNSIGNED_INT_24_8: depth above, stencil in the low byte
  for (int i = 0; i < 16; ++i) {
    ub[i] = GLubyte(i * 17);
    us[i] = GLushort(i * 17);
    fl[i] = float(i * 17);
    ds[i] = (GLuint(i) * 0x111111u << 8) | GLuint(i * 17);
  }
  const bool depth_stencil = type == kUnsignedInt24_8;
  const void* pixels = type == GL_UNSIGNED_BYTE    ? fresh_copy(ub)
                       : type == GL_UNSIGNED_SHORT ? fresh_copy(us)
                       : type == GL_FLOAT          ? fresh_copy(fl)
                                                   : fresh_copy(ds);
  gl.Clear(GL_STENCIL_BUFFER_BIT);
  gl.WindowPos2i(0, 0);
  gl.PixelTransferi(GL_MAP_STENCIL, map);
  gl.DrawPixels(4, 4, depth_stencil ? kDepthStencil : GL_STENCIL_INDEX, type, pixels);
  gl.PixelTransferi(GL_MAP_STENCIL, GL_FALSE);
}

TEST(PixelMap, StencilImagesAndReadback) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    std::vector<GLfloat> s_to_s;
    for (int i = 0; i < 16; ++i) s_to_s.push_back(float(250 - 13 * i) + 0.4f);
    s_to_s[3] = -3.0f;
    s_to_s[5] = 1e10f;
    gl.PixelMapfv(GL_PIXEL_MAP_S_TO_S, 16, s_to_s.data());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // GL_BITMAP stencil images are left out: Mesa prints "Unsupported
    // format/type" for every pixel of them.
    for (GLenum type : {GLenum(GL_UNSIGNED_BYTE), GLenum(GL_UNSIGNED_SHORT), GLenum(GL_FLOAT),
                        kUnsignedInt24_8}) {
      for (bool map : {false, true}) {
        draw_stencil(gl, type, map);
        read_stencil(t, GL_UNSIGNED_BYTE,
                     "drawn as " + std::to_string(type) + (map ? " through S_TO_S" : ""));
      }
    }
    // The read side: shift, offset and GL_MAP_STENCIL, in a few types.
    draw_stencil(gl, GL_UNSIGNED_BYTE, false);
    read_stencil(t, GL_BYTE, "read as bytes");
    gl.PixelTransferi(GL_INDEX_SHIFT, 2);
    gl.PixelTransferi(GL_INDEX_OFFSET, 7);
    read_stencil(t, GL_UNSIGNED_BYTE, "read shifted 2, offset 7");
    gl.PixelTransferi(GL_INDEX_SHIFT, -3);
    read_stencil(t, GL_UNSIGNED_SHORT, "read shifted -3, offset 7");
    gl.PixelTransferi(GL_INDEX_SHIFT, 40);
    read_stencil(t, GL_UNSIGNED_BYTE, "read shifted 40, offset 7");
    gl.PixelTransferi(GL_INDEX_SHIFT, 0);
    gl.PixelTransferi(GL_INDEX_OFFSET, -300);
    read_stencil(t, GL_INT, "read offset -300");
    gl.PixelTransferi(GL_INDEX_OFFSET, 0);
    gl.PixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    read_stencil(t, GL_FLOAT, "read through S_TO_S");
    gl.PixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    t.error("after the stencil images");
  });
}

}  // namespace
}  // namespace fgltest
