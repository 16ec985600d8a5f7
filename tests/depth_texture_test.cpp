// GL 1.4 depth textures against Mesa: the errors of depth formats with
// colour data and of depth targets, the parameters and their gets, the level
// queries, uploads of every client type read back by glGetTexImage of every
// type, copies from the depth buffer, and hostile data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr GLenum kDepthTextureMode = 0x884B, kCompareMode = 0x884C, kCompareFunc = 0x884D;
constexpr GLenum kCompareRToTexture = 0x884E, kTextureDepthSize = 0x884A;
constexpr GLenum kTextureStencilSize = 0x88F1;
constexpr GLint kDepth16 = 0x81A5, kDepth24 = 0x81A6, kDepth32 = 0x81A7;
constexpr GLint kDepth32F = 0x8CAC, kDepth24Stencil8 = 0x88F0, kDepth32FStencil8 = 0x8CAD;
constexpr GLenum kDepthStencil = 0x84F9, kUnsignedInt24_8 = 0x84FA, kHalfFloat = 0x140B;

const GLint kDepthFormats[] = {GL_DEPTH_COMPONENT, kDepth16, kDepth24, kDepth32,
                               kDepth32F, kDepth24Stencil8, kDepth32FStencil8};
const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE,  GL_UNSIGNED_SHORT, GL_SHORT,
                         GL_UNSIGNED_INT,  GL_INT,   GL_FLOAT,          kHalfFloat};

std::string hex_of(const std::vector<GLubyte>& v) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (GLubyte b : v) s += std::string(1, digits[b >> 4]) + digits[b & 15];
  return s;
}

// 4x2 client depth data of `type`: bytes covering the type's range, with
// NaN and infinities among the floats.
std::vector<GLubyte> client_depth(GLenum type) {
  std::vector<GLubyte> v(64);
  for (size_t i = 0; i < v.size(); ++i) v[i] = GLubyte((i * 73 + 19) & 0xff);
  if (type == GL_FLOAT) {
    const float f[8] = {0.0f, 0.25f, 1.0f, 0.7f, -0.5f, 2.0f,
                        std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
    std::memcpy(v.data(), f, sizeof f);
  }
  return v;
}

void level_queries(Trace& t, GLenum target, const std::string& what) {
  for (GLenum p : std::initializer_list<GLenum>{GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT,
                   GL_TEXTURE_RED_SIZE, GL_TEXTURE_LUMINANCE_SIZE, kTextureDepthSize,
                   kTextureStencilSize}) {
    GLint v = -7;
    t.gl.GetTexLevelParameteriv(target, 0, p, &v);
    t.note(what + " param " + std::to_string(p), std::to_string(v));
  }
  t.error(what + " level queries");
}

TEST(DepthTextureVsMesa, TexImageErrors) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLubyte> d = client_depth(GL_FLOAT);
    for (GLint f : kDepthFormats) {
      const std::string n = "format " + std::to_string(f);
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
      t.error(n + " depth data");
      level_queries(t, GL_TEXTURE_2D, n);
      gl.TexImage1D(GL_TEXTURE_1D, 0, f, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, d.data());
      t.error(n + " 1D");
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, d.data());
      t.error(n + " colour data", GL_INVALID_OPERATION);
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, d.data());
      t.error(n + " index data", GL_INVALID_OPERATION);
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_STENCIL_INDEX, GL_INT, d.data());
      t.error(n + " stencil data", GL_INVALID_OPERATION);
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, kDepthStencil, kUnsignedInt24_8, d.data());
      t.error(n + " depth-stencil data");
      gl.TexImage3D(GL_TEXTURE_3D, 0, f, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
      t.error(n + " 3D", GL_INVALID_OPERATION);
      gl.TexImage3D(GL_PROXY_TEXTURE_3D, 0, f, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
      t.error(n + " 3D proxy", GL_INVALID_OPERATION);
      gl.TexImage2D(GL_PROXY_TEXTURE_2D, 0, f, 64, 64, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
      t.error(n + " 2D proxy");
      level_queries(t, GL_PROXY_TEXTURE_2D, n + " proxy");
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_DEPTH_COMPONENT, GL_BITMAP, d.data());
      t.error(n + " bitmap", GL_INVALID_ENUM);
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5,
                    d.data());
      t.error(n + " packed type");
    }
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    t.error("colour format, depth data", GL_INVALID_OPERATION);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 0, kDepthStencil, kUnsignedInt24_8, d.data());
    t.error("colour format, depth-stencil data", GL_INVALID_OPERATION);
    gl.TexImage2D(GL_TEXTURE_2D, 0, kDepth24, 16385, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    t.error("too wide", GL_INVALID_VALUE);
    gl.TexImage2D(GL_TEXTURE_2D, 0, kDepth32FStencil8, 16384, 16384, 0, GL_DEPTH_COMPONENT,
                  GL_FLOAT, nullptr);
    t.error("too large", GL_OUT_OF_MEMORY);
  });
}

TEST(DepthTextureVsMesa, SubImageAndGetTexImageErrors) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLubyte> d = client_depth(GL_FLOAT);
    std::vector<GLubyte> out(256);
    gl.TexImage2D(GL_TEXTURE_2D, 0, kDepth24, 4, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, d.data());
    t.error("colour sub-image", GL_INVALID_OPERATION);
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 2, GL_DEPTH_COMPONENT, GL_INT, d.data());
    t.error("depth sub-image");
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 2, GL_DEPTH_COMPONENT, GL_INT, d.data());
    t.error("outside", GL_INVALID_VALUE);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    t.error("colour of depth", GL_INVALID_OPERATION);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, out.data());
    t.error("luminance of depth", GL_INVALID_OPERATION);
    gl.GetTexImage(GL_TEXTURE_2D, 0, kDepthStencil, kUnsignedInt24_8, out.data());
    t.error("depth-stencil of depth", GL_INVALID_OPERATION);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, out.data());
    t.error("packed type", GL_INVALID_OPERATION);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
    t.error("depth of depth");
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, d.data());
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
    t.error("depth of colour", GL_INVALID_OPERATION);
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    t.error("depth sub-image of colour", GL_INVALID_OPERATION);
  });
}

TEST(DepthTextureVsMesa, ParametersAndGets) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    auto gets = [&](const std::string& what) {
      for (GLenum p : std::initializer_list<GLenum>{kDepthTextureMode, kCompareMode, kCompareFunc}) {
        GLint i = -1;
        GLfloat f = -1.0f;
        gl.GetTexParameteriv(GL_TEXTURE_2D, p, &i);
        gl.GetTexParameterfv(GL_TEXTURE_2D, p, &f);
        t.note(what + " " + std::to_string(p), std::to_string(i) + " " + std::to_string(f));
      }
      t.error(what + " gets");
    };
    gets("defaults");
    for (GLenum m : std::initializer_list<GLenum>{GL_INTENSITY, GL_ALPHA, GL_RED, GL_LUMINANCE, GL_RGBA, GL_DEPTH_COMPONENT,
                     GL_GREEN, GLenum(0)}) {
      gl.TexParameteri(GL_TEXTURE_2D, kDepthTextureMode, GLint(m));
      t.error("depth mode " + std::to_string(m));
      gets("depth mode " + std::to_string(m));
    }
    for (GLenum m : {kCompareRToTexture, GLenum(GL_NONE), GLenum(GL_LEQUAL), kCompareRToTexture}) {
      gl.TexParameterf(GL_TEXTURE_2D, kCompareMode, GLfloat(m));
      t.error("compare mode " + std::to_string(m));
    }
    for (GLenum f = GL_NEVER - 1; f <= GL_ALWAYS + 1; ++f) {
      gl.TexParameteri(GL_TEXTURE_2D, kCompareFunc, GLint(f));
      t.error("compare func " + std::to_string(f));
      gets("compare func " + std::to_string(f));
    }
    const GLint v[4] = {GL_GREATER, 0, 0, 0};
    gl.TexParameteriv(GL_TEXTURE_1D, kCompareFunc, v);
    t.error("1D compare func");
    gl.BindTexture(GL_TEXTURE_2D, 5);
    gets("new object");
    gl.NewList(1, GL_COMPILE);
    gl.TexParameteri(GL_TEXTURE_2D, kDepthTextureMode, GL_ALPHA);
    gl.EndList();
    gets("compiled");
    gl.CallList(1);
    gets("called");
  });
}

TEST(DepthTextureVsMesa, UploadsReadBackInEveryType) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    for (GLint f : kDepthFormats)
      for (GLenum in : kTypes) {
        const std::vector<GLubyte> d = client_depth(in);
        gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_DEPTH_COMPONENT, in, d.data());
        const std::string n = "format " + std::to_string(f) + " from " + std::to_string(in);
        t.error(n);
        for (GLenum out_type : kTypes) {
          std::vector<GLubyte> out(64, 0xcd);
          gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, out_type, out.data());
          t.note(n + " as " + std::to_string(out_type), hex_of(out));
        }
        t.error(n + " read back");
      }
    // Swapped bytes, depth scale and bias, both ways.
    const std::vector<GLubyte> d = client_depth(GL_UNSIGNED_SHORT);
    gl.PixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    for (GLint f : {kDepth16, kDepth24, kDepth32}) {
      for (GLenum in : {GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT}) {
        gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_DEPTH_COMPONENT, in, d.data());
        std::vector<GLubyte> out(64, 0xcd);
        gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.data());
        t.note("swapped " + std::to_string(f) + " " + std::to_string(in), hex_of(out));
      }
    }
    gl.PixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    gl.PixelTransferf(GL_DEPTH_SCALE, 0.5f);
    gl.PixelTransferf(GL_DEPTH_BIAS, 0.3f);
    for (GLint f : {kDepth16, kDepth24, kDepth32, kDepth32F}) {
      gl.TexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, d.data());
      for (GLenum out_type : {GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_FLOAT}) {
        std::vector<GLubyte> out(64, 0xcd);
        gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, out_type, out.data());
        t.note("scaled " + std::to_string(f) + " as " + std::to_string(out_type), hex_of(out));
      }
    }
    t.error("transfer");
  });
}

TEST(DepthTextureVsMesa, CopiesFromTheDepthBuffer) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    gl.ClearDepth(0.3);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_ALWAYS);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex3f(-1.0f, -1.0f, -0.9f);
    gl.Vertex3f(1.0f, -1.0f, 0.2f);
    gl.Vertex3f(0.0f, 1.0f, 0.8f);
    gl.End();
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    for (GLint f : kDepthFormats) {
      gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GLenum(f), 3, 5, 8, 4, 0);
      const std::string n = "copy " + std::to_string(f);
      t.error(n);
      level_queries(t, GL_TEXTURE_2D, n);
      gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 20, 30, 4, 2);
      t.error(n + " sub");
      std::vector<GLubyte> out(8 * 4 * 4, 0xcd);
      gl.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.data());
      t.note(n + " texels", hex_of(out));
      gl.CopyTexImage1D(GL_TEXTURE_1D, 0, GLenum(f), -2, 7, 6, 0);
      t.error(n + " 1D");
    }
    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 1);
    t.error("bordered");
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    t.error("colour texture still copies colour");
  });
}

TEST(DepthTextureVsMesa, CopyWithoutADepthBuffer) {
  ContextSpec spec;
  spec.depth_bits = 0;
  spec.stencil_bits = 0;
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0);
    t.error("no depth buffer", GL_INVALID_OPERATION);
    gl.TexImage2D(GL_TEXTURE_2D, 0, kDepth16, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    t.error("sub, no depth buffer", GL_INVALID_OPERATION);
  }, spec);
}

}  // namespace
}  // namespace fgltest
