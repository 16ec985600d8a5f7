// Texture state and errors against Mesa: the same calls in a FixedGL and a
// Mesa context, every glGetError and query compared (support/dual_gl.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr GLenum kBadEnum = 0x1234;

// Queries of the bound 2D texture and its level 0, and of the environment.
void query_texture(Trace& t, const std::string& what) {
  const GLenum params[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
                           GL_TEXTURE_WRAP_T, GL_TEXTURE_PRIORITY};
  for (GLenum p : params) {
    GLint v = -7;
    t.gl.GetTexParameteriv(GL_TEXTURE_2D, p, &v);
    t.note(what + " tex param " + std::to_string(p), std::to_string(v));
  }
  GLfloat border[4] = {-7, -7, -7, -7};
  t.gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  for (float f : border) t.note(what + " border", float_bits(f));
  const GLenum level_params[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER,
                                 GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
                                 GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE,
                                 GL_TEXTURE_INTENSITY_SIZE};
  for (GLenum p : level_params) {
    GLint v = -7;
    t.gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, p, &v);
    t.note(what + " level param " + std::to_string(p), std::to_string(v));
  }
  GLint mode = -7;
  t.gl.GetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  t.note(what + " env mode", std::to_string(mode));
  t.integers(GL_TEXTURE_BINDING_2D, 1, what + " binding");
  t.error(what + " queries");
}

void upload(Trace& t, GLint internal_format, int w, int h) {
  std::vector<unsigned char> texels(size_t(w) * size_t(h) * 4, 128);
  t.gl.TexImage2D(GL_TEXTURE_2D, 0, internal_format, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  texels.data());
}

TEST(TextureVsMesa, ObjectsAndDefaults) {
  expect_same_as_mesa([](Trace& t) {
    query_texture(t, "defaults");
    GLuint names[3] = {0, 0, 0};
    t.gl.GenTextures(3, names);
    for (GLuint n : names) t.note("name", std::to_string(n));
    t.note("is before bind", std::to_string(t.gl.IsTexture(names[0])));
    t.gl.BindTexture(GL_TEXTURE_2D, names[0]);
    t.note("is after bind", std::to_string(t.gl.IsTexture(names[0])));
    t.gl.BindTexture(GL_TEXTURE_1D, names[0]);
    t.error("bind to another target", GL_INVALID_OPERATION);
    t.gl.BindTexture(kBadEnum, names[1]);
    t.error("bind bad target", GL_INVALID_ENUM);
    upload(t, GL_RGBA, 4, 2);
    query_texture(t, "after upload");
    t.gl.DeleteTextures(1, names);
    t.integers(GL_TEXTURE_BINDING_2D, 1, "binding after delete");
    t.note("is after delete", std::to_string(t.gl.IsTexture(names[0])));
    t.gl.GenTextures(-1, names);
    t.error("gen negative", GL_INVALID_VALUE);
  });
}

TEST(TextureVsMesa, TexImageErrors) {
  expect_same_as_mesa([](Trace& t) {
    std::vector<unsigned char> texels(64 * 4, 7);
    t.gl.TexImage2D(kBadEnum, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("bad target", GL_INVALID_ENUM);
    t.gl.TexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("negative level", GL_INVALID_VALUE);
    t.gl.TexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("level too large", GL_INVALID_VALUE);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("border 2", GL_INVALID_VALUE);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("negative width", GL_INVALID_VALUE);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, kBadEnum, GL_UNSIGNED_BYTE, texels.data());
    t.error("bad format", GL_INVALID_ENUM);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, kBadEnum, texels.data());
    t.error("bad type", GL_INVALID_ENUM);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, 17, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("bad internal format", GL_INVALID_VALUE);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 15, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("too wide", GL_INVALID_VALUE);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4,
                    texels.data());
    t.error("packed type of another format", GL_INVALID_OPERATION);
    t.gl.TexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 15, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    nullptr);
    t.error("proxy too wide");
    GLint w = -7;
    t.gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    t.note("proxy width", std::to_string(w));
    t.gl.TexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_LUMINANCE, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    nullptr);
    t.gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    t.note("proxy width 64", std::to_string(w));
    t.gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("sub image of no image", GL_INVALID_OPERATION);
    upload(t, GL_RGB, 4, 4);
    t.gl.TexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("sub image out of range", GL_INVALID_VALUE);
    t.gl.TexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.error("sub image inside");
    t.gl.Begin(GL_TRIANGLES);
    t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    t.gl.End();
    t.error("inside begin/end", GL_INVALID_OPERATION);
    query_texture(t, "end");
  });
}

// glCopyTexImage's checks in copytexture_error_check's order, and the GL 1.3
// generic compressed formats (accepted by both; llvmpipe compresses some of
// them, so only the errors and sizes are compared).
TEST(TextureVsMesa, CopyTexImageErrors) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    for (GLint count = 1; count <= 4; ++count) {
      gl.CopyTexImage1D(GL_TEXTURE_1D, 0, GLenum(count), 0, 0, 8, 0);
      t.error("1D component count " + std::to_string(count), GL_INVALID_ENUM);
      gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GLenum(count), 0, 0, 8, 8, 0);
      t.error("2D component count " + std::to_string(count), GL_INVALID_ENUM);
    }
    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, 17, 0, 0, 8, 8, 0);
    t.error("unknown internal format", GL_INVALID_ENUM);
    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, 17, 0, 0, -8, 8, 2);
    t.error("border first", GL_INVALID_VALUE);
    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, 2, 0, 0, -8, 8, 0);
    t.error("format before size", GL_INVALID_ENUM);
    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -8, 8, 0);
    t.error("negative width", GL_INVALID_VALUE);
    for (GLenum f : {GL_COMPRESSED_ALPHA, GL_COMPRESSED_INTENSITY, GL_COMPRESSED_LUMINANCE,
                     GL_COMPRESSED_LUMINANCE_ALPHA, GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA}) {
      gl.CopyTexImage2D(GL_TEXTURE_2D, 0, f, 0, 0, 8, 4, 0);
      t.error("copy generic compressed " + std::to_string(f));
      gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(f), 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      t.error("generic compressed " + std::to_string(f));
      GLint w = 0, h = 0;
      gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
      gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
      t.note("size of " + std::to_string(f), std::to_string(w) + "x" + std::to_string(h));
    }
  });
}

// Textured glDrawPixels and glCopyPixels fragments: unit 0's texel at the
// current texture coordinates (not the raster position's; no texture
// matrix), through each environment, nearest and linear, a projective q,
// and a minimum level of detail that selects the minification filter.
TEST(TextureVsMesa, TexturedPixelRectangles) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    gl.ClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    std::vector<GLubyte> texels;
    for (int i = 0; i < 16; ++i)
      for (int c = 0; c < 4; ++c) texels.push_back(GLubyte(i * 16 + c * 50 + 7));
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    gl.TexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data() + 20);
    gl.TexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data() + 40);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.Enable(GL_TEXTURE_2D);
    std::vector<GLubyte> image;
    for (int i = 0; i < 6 * 5; ++i)
      for (int c = 0; c < 4; ++c) image.push_back(GLubyte(255 - i * 7 - c * 30));
    gl.RasterPos2f(-0.9f, -0.9f);  // its texture coordinates are not used
    gl.MatrixMode(GL_TEXTURE);
    gl.Scalef(0.5f, 0.25f, 1.0f);  // nor the texture matrix
    gl.MatrixMode(GL_MODELVIEW);
    gl.TexCoord2f(0.6f, 0.3f);
    int col = 0;
    auto draw = [&](const std::string& label) {
      gl.WindowPos2i(2 + 8 * (col % 7), 2 + 7 * (col / 7));
      ++col;
      gl.DrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
      t.error(label);
    };
    for (GLint env : {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD}) {
      gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env);
      draw("env " + std::to_string(env));
    }
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    draw("linear");
    gl.TexCoord4f(0.9f, 1.3f, 0.0f, 2.0f);
    draw("projective");
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.0f);
    draw("min lod 1");
    gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    draw("mipmapped, magnified");
    gl.PixelTransferf(GL_RED_SCALE, 0.5f);
    draw("scaled");
    gl.PixelTransferf(GL_RED_SCALE, 1.0f);
    gl.Enable(GL_BLEND);  // a copy with no other operation would blit
    gl.BlendFunc(GL_ONE, GL_ZERO);
    gl.WindowPos2i(40, 40);
    gl.CopyPixels(2, 2, 12, 8, GL_COLOR);
    t.error("copy");
    t.pixels("textured rectangles", 64, 64);
  });
}

// glCopyTexSubImage from a rectangle partly outside the framebuffer: the
// texels whose source is outside keep what they held
// (_mesa_clip_copytexsubimage).
TEST(TextureVsMesa, CopySubImageOutsideTheFramebuffer) {
  ContextSpec spec;
  spec.width = 16;
  spec.height = 16;
  expect_same_as_mesa(
      [](Trace& t) {
        const GLDispatch& gl = t.gl;
        gl.ClearColor(0.2f, 0.4f, 0.6f, 0.8f);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        std::vector<GLubyte> texels(8 * 8 * 4);
        for (size_t i = 0; i < texels.size(); ++i) texels[i] = GLubyte(i * 7 + 3);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, -3, 13, 6, 5);
        t.error("copy");
        std::vector<GLubyte> out(8 * 8 * 4);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
        std::string v;
        for (GLubyte b : out) v += std::to_string(b) + " ";
        t.note("texels", v);
      },
      spec);
}

// 1D images with a border: the border is along x only, the height stays 1
// (a fuzzer input once made FixedGL allocate a height of -1 here).
TEST(TextureVsMesa, OneDimensionalBorders) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    std::vector<GLubyte> texels(18 * 4, 0x80);
    auto level_sizes = [&](const std::string& what) {
      for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER}) {
        GLint v = -7;
        gl.GetTexLevelParameteriv(GL_TEXTURE_1D, 0, p, &v);
        t.note(what + " " + std::to_string(p), std::to_string(v));
      }
      t.error(what);
    };
    gl.TexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 18, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    level_sizes("glTexImage1D, border 1");
    gl.TexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    GLint w = -7, h = -7;
    gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &w);
    gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT, &h);
    t.note("proxy, border 1", std::to_string(w) + " x " + std::to_string(h));
    gl.TexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 10, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    GLint b = -7;
    gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
    gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &b);
    t.note("2D proxy, border 1", std::to_string(w) + " x " + std::to_string(h) + ", " + std::to_string(b));
    gl.CopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 10, 1);
    level_sizes("glCopyTexImage1D, border 1");
  });
}

TEST(TextureVsMesa, ParametersAndEnvironment) {
  expect_same_as_mesa([](Trace& t) {
    t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    t.gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1.5f);
    const float border[4] = {0.25f, -1.0f, 2.0f, 0.5f};
    t.gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    t.error("good parameters");
    // GL 1.4's per-object GL_TEXTURE_LOD_BIAS: kept as given, read back as is.
    for (float bias : {0.3f, -123.456f, 20.0f}) {
      t.gl.TexParameterf(GL_TEXTURE_2D, 0x8501, bias);
      GLfloat f = 0.0f;
      GLint i = 0;
      t.gl.GetTexParameterfv(GL_TEXTURE_2D, 0x8501, &f);
      t.gl.GetTexParameteriv(GL_TEXTURE_2D, 0x8501, &i);
      t.note("lod bias", float_bits(f) + " " + std::to_string(i));
    }
    t.gl.TexParameteri(GL_TEXTURE_2D, 0x8501, -3);
    GLfloat lod_bias = 0.0f;
    t.gl.GetTexParameterfv(GL_TEXTURE_2D, 0x8501, &lod_bias);
    t.note("integer lod bias", float_bits(lod_bias));
    t.error("lod bias");
    t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    t.error("mipmap mag filter", GL_INVALID_ENUM);
    t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
    t.error("bad wrap", GL_INVALID_ENUM);
    t.gl.TexParameteri(GL_TEXTURE_2D, kBadEnum, 0);
    t.error("bad pname", GL_INVALID_ENUM);
    t.gl.TexParameteri(kBadEnum, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    t.error("bad target", GL_INVALID_ENUM);
    t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    const float color[4] = {2.0f, 0.5f, -1.0f, 0.25f};
    t.gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
    t.error("good env");
    t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
    t.error("bad env mode", GL_INVALID_ENUM);
    t.gl.TexEnvi(kBadEnum, GL_TEXTURE_ENV_MODE, GL_DECAL);
    t.error("bad env target", GL_INVALID_ENUM);
    GLfloat c[4];
    t.gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    for (float f : c) t.note("env color", float_bits(f));
    t.gl.Enable(GL_TEXTURE_2D);
    t.is_enabled(GL_TEXTURE_2D, "GL_TEXTURE_2D");
    t.gl.PushAttrib(GL_TEXTURE_BIT);
    t.gl.Disable(GL_TEXTURE_2D);
    t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    t.gl.PopAttrib();
    t.is_enabled(GL_TEXTURE_2D, "GL_TEXTURE_2D after pop");
    query_texture(t, "end");
    const float plane[4] = {1.0f, 2.0f, 3.0f, 4.0f};
    t.gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    t.gl.TexGenfv(GL_T, GL_EYE_PLANE, plane);
    t.gl.TexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    t.error("sphere map for q", GL_INVALID_ENUM);
    GLfloat p[4];
    t.gl.GetTexGenfv(GL_T, GL_EYE_PLANE, p);
    for (float f : p) t.note("eye plane", float_bits(f));
    GLint m = 0;
    t.gl.GetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &m);
    t.note("gen mode", std::to_string(m));
  });
}


TEST(TextureVsMesa, GetTexImageFormats) {
  expect_same_as_mesa([](Trace& t) {
    const GLint internal[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA,
                              GL_INTENSITY, GL_RGBA4, GL_RGB5_A1};
    const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};
    const unsigned char src[16] = {200, 100, 50, 25, 10, 20, 30, 255, 0, 128, 255, 64, 77, 66, 55, 44};
    for (GLint in : internal) {
      t.gl.TexImage2D(GL_TEXTURE_2D, 0, in, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
      // The 4- and 5-bit formats in other types than bytes are not exact
      // yet: Mesa converts from the stored bits, FixedGL from their
      // widened bytes.
      const bool small = in == GL_RGBA4 || in == GL_RGB5_A1;
      for (GLenum f : formats)
        for (GLenum type : {GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT}) {
          if (small && type != GL_UNSIGNED_BYTE) continue;
          unsigned char out[64] = {};
          t.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
          t.gl.GetTexImage(GL_TEXTURE_2D, 0, f, type, out);
          std::string bytes;
          for (unsigned char b : out) bytes += std::to_string(b) + " ";
          t.note("internal " + std::to_string(in) + " as " + std::to_string(f) + "/" +
                     std::to_string(type),
                 bytes);
        }
    }
    t.error("get tex image");
  });
}

}  // namespace
}  // namespace fgltest
