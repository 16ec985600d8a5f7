// 3D texture state, errors, proxies and images against Mesa: the same calls
// in a FixedGL and a Mesa context, every glGetError and query compared
// (support/dual_gl.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr GLenum kWrapR = 0x8072, kGenerateMipmap = 0x8191, kMirroredRepeat = 0x8370;

// Every size query of a level of a 3D target.
void level_sizes(Trace& t, GLenum target, GLint level, const std::string& what) {
  for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH, GL_TEXTURE_BORDER,
                   GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE, GL_TEXTURE_INTENSITY_SIZE}) {
    GLint v = -7;
    t.gl.GetTexLevelParameteriv(target, level, p, &v);
    t.note(what + " level " + std::to_string(level) + " param " + std::to_string(p),
           std::to_string(v));
  }
  t.error(what + " level queries");
}

std::string bytes_of(const std::vector<GLubyte>& v) {
  std::string s;
  for (GLubyte b : v) s += std::to_string(b) + " ";
  return s;
}

// A w x h x d RGBA8 volume whose every byte differs.
std::vector<GLubyte> volume(int w, int h, int d) {
  std::vector<GLubyte> v(size_t(w) * size_t(h) * size_t(d) * 4);
  for (size_t i = 0; i < v.size(); ++i) v[i] = GLubyte((i * 37 + i / 7) & 0xff);
  return v;
}

TEST(Texture3DVsMesa, TexImageErrorsAndProxies) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLubyte> v = volume(4, 4, 4);
    t.integers(GL_MAX_3D_TEXTURE_SIZE, 1, "max 3D size");
    gl.TexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("2D target", GL_INVALID_ENUM);
    gl.TexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("glTexImage2D of 3D", GL_INVALID_ENUM);
    gl.TexImage3D(GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("level 12", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 11, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("level 11");
    gl.TexImage3D(GL_TEXTURE_3D, 11, GL_RGBA, 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("level 11 too wide", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("negative depth", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("border 2", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2049, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("wider than 2048", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 2051, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("deeper than 2048 + border", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1024, 1024, 1024, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  nullptr);
    t.error("4 GB", GL_OUT_OF_MEMORY);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    t.error("depth data for colour", GL_INVALID_OPERATION);
    gl.TexImage3D(GL_TEXTURE_3D, 0, 17, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("bad internal format", GL_INVALID_VALUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("zero width");
    level_sizes(t, GL_TEXTURE_3D, 0, "zero width");
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("zero depth");
    level_sizes(t, GL_TEXTURE_3D, 0, "zero depth");
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("depth 1 with a border", GL_INVALID_VALUE);
    // Proxies: legal sizes are reported as given, illegal and too large
    // ones as zeros, without errors.
    const int proxies[][4] = {{16, 8, 4, 0}, {18, 10, 6, 1}, {2048, 1, 1, 0}, {2049, 1, 1, 0},
                              {1024, 1024, 1024, 0}, {512, 512, 512, 0}, {1024, 1024, 256, 0},
                              {3, 3, 2, 1}, {0, 0, 0, 0}};
    for (const auto& p : proxies) {
      gl.TexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, p[0], p[1], p[2], p[3], GL_RGBA,
                    GL_UNSIGNED_BYTE, nullptr);
      level_sizes(t, GL_PROXY_TEXTURE_3D, 0,
                  "proxy " + std::to_string(p[0]) + "x" + std::to_string(p[1]) + "x" +
                      std::to_string(p[2]) + " border " + std::to_string(p[3]));
    }
    gl.TexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_INTENSITY8, 1024, 1024, 1024, 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, nullptr);
    level_sizes(t, GL_PROXY_TEXTURE_3D, 0, "intensity proxy 1 GB");
    gl.TexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_INTENSITY8, 1024, 1024, 2048, 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, nullptr);
    level_sizes(t, GL_PROXY_TEXTURE_3D, 0, "intensity proxy 2 GB");
    // A proxy of the call's own target is executed at once, not compiled;
    // another one is compiled (and fails when played).
    gl.NewList(1, GL_COMPILE);
    gl.TexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.TexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.TexImage3D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.EndList();
    t.error("proxies in a list");
    level_sizes(t, GL_PROXY_TEXTURE_3D, 0, "proxy while compiling");
    level_sizes(t, GL_PROXY_TEXTURE_2D, 0, "2D proxy while compiling");
    gl.CallList(1);
    t.error("proxies played", GL_INVALID_ENUM);
    gl.DeleteLists(1, 1);
    gl.TexImage3D(GL_PROXY_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  nullptr);
    t.error("proxy level 12", GL_INVALID_VALUE);
    GLint w = -7;
    gl.GetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, &w);
    t.error("query level 12", GL_INVALID_VALUE);
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 12, GL_TEXTURE_DEPTH, &w);
    t.note("2D depth at level 12", std::to_string(w));
    t.error("2D depth query");
  });
}

TEST(Texture3DVsMesa, SubImageAndCopyErrors) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLubyte> v = volume(4, 4, 4);
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("sub image of no image", GL_INVALID_OPERATION);
    gl.CopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1);
    t.error("copy into no image", GL_INVALID_OPERATION);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    gl.TexSubImage3D(GL_PROXY_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                     v.data());
    t.error("sub image of the proxy", GL_INVALID_ENUM);
    gl.TexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("sub image 3D of 2D", GL_INVALID_ENUM);
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("sub image past the last slice", GL_INVALID_VALUE);
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, -1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("negative zoffset", GL_INVALID_VALUE);
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("negative depth", GL_INVALID_VALUE);
    gl.TexSubImage3D(GL_TEXTURE_3D, 12, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("level 12", GL_INVALID_VALUE);
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("empty sub image");
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    t.error("sub image inside");
    gl.CopyTexSubImage3D(GL_PROXY_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1);
    t.error("copy into the proxy", GL_INVALID_ENUM);
    gl.CopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 0, 0, 1, 1);
    t.error("copy past the last slice", GL_INVALID_VALUE);
    gl.CopyTexSubImage3D(GL_TEXTURE_3D, 0, 3, 0, 0, 0, 0, 2, 1);
    t.error("copy past the width", GL_INVALID_VALUE);
    gl.CopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 0, 0, 4, 4);
    t.error("copy into the last slice");
    gl.GetTexImage(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("get image of the proxy", GL_INVALID_ENUM);
    gl.GetTexImage(GL_TEXTURE_3D, 12, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.error("get image of level 12", GL_INVALID_VALUE);
    gl.Begin(GL_TRIANGLES);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    gl.End();
    t.error("inside begin/end", GL_INVALID_OPERATION);
  });
}

TEST(Texture3DVsMesa, ObjectsParametersAndState) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    t.integers(GL_TEXTURE_BINDING_3D, 1, "default binding");
    GLint wrap = -7;
    gl.GetTexParameteriv(GL_TEXTURE_3D, kWrapR, &wrap);
    t.note("default wrap r", std::to_string(wrap));
    GLuint names[2] = {0, 0};
    gl.GenTextures(2, names);
    gl.BindTexture(GL_TEXTURE_3D, names[0]);
    t.integers(GL_TEXTURE_BINDING_3D, 1, "binding");
    gl.BindTexture(GL_TEXTURE_2D, names[0]);
    t.error("3D object bound to 2D", GL_INVALID_OPERATION);
    gl.TexParameteri(GL_TEXTURE_3D, kWrapR, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_3D, kWrapR, GL_LINEAR);
    t.error("bad wrap r", GL_INVALID_ENUM);
    gl.GetTexParameteriv(GL_TEXTURE_3D, kWrapR, &wrap);
    t.note("wrap r", std::to_string(wrap));
    gl.GetTexParameteriv(GL_PROXY_TEXTURE_3D, kWrapR, &wrap);
    t.error("proxy parameter", GL_INVALID_ENUM);
    gl.Enable(GL_TEXTURE_3D);
    t.is_enabled(GL_TEXTURE_3D, "GL_TEXTURE_3D");
    gl.PushAttrib(GL_TEXTURE_BIT);
    gl.Disable(GL_TEXTURE_3D);
    gl.BindTexture(GL_TEXTURE_3D, names[1]);
    gl.PopAttrib();
    t.is_enabled(GL_TEXTURE_3D, "after popping the texture bit");
    t.integers(GL_TEXTURE_BINDING_3D, 1, "binding after pop");
    gl.PushAttrib(GL_ENABLE_BIT);
    gl.Disable(GL_TEXTURE_3D);
    gl.PopAttrib();
    t.is_enabled(GL_TEXTURE_3D, "after popping the enable bit");
    gl.DeleteTextures(1, names);
    t.integers(GL_TEXTURE_BINDING_3D, 1, "binding after delete");
    // Lists record the binding and the parameter.
    gl.NewList(1, GL_COMPILE);
    gl.BindTexture(GL_TEXTURE_3D, names[1]);
    gl.TexParameteri(GL_TEXTURE_3D, kWrapR, kMirroredRepeat);
    gl.EndList();
    t.integers(GL_TEXTURE_BINDING_3D, 1, "binding after compiling");
    gl.CallList(1);
    t.integers(GL_TEXTURE_BINDING_3D, 1, "binding after the list");
    gl.GetTexParameteriv(GL_TEXTURE_3D, kWrapR, &wrap);
    t.note("wrap r from the list", std::to_string(wrap));
    t.error("end");
  });
}

// glTexImage3D and glGetTexImage under GL_UNPACK/PACK_IMAGE_HEIGHT and
// SKIP_IMAGES (with row lengths, skips and alignment), a bordered volume,
// a volume compiled into a list, and generated mipmaps read back.
TEST(Texture3DVsMesa, ImagesPackUnpackBordersAndMipmaps) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const std::vector<GLubyte> src = volume(7, 9, 6);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 2);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 9);
    gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 2);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 5, 4, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, src.data());
    gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 1, 2, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
    t.error("unpacked");
    auto read = [&](GLenum format, int image_height, int skip_images, const std::string& what) {
      std::vector<GLubyte> out(4096, 0xcd);
      gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
      gl.PixelStorei(GL_PACK_ROW_LENGTH, 6);
      gl.PixelStorei(GL_PACK_IMAGE_HEIGHT, image_height);
      gl.PixelStorei(GL_PACK_SKIP_IMAGES, skip_images);
      gl.PixelStorei(GL_PACK_SKIP_ROWS, 1);
      gl.GetTexImage(GL_TEXTURE_3D, 0, format, GL_UNSIGNED_BYTE, out.data());
      t.note(what, bytes_of(out));
      t.error(what);
    };
    read(GL_RGBA, 0, 0, "packed rgba");
    read(GL_RGB, 7, 1, "packed rgb, image height 7, one skipped");
    read(GL_LUMINANCE_ALPHA, 5, 2, "packed luminance alpha");
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
    gl.PixelStorei(GL_PACK_SKIP_IMAGES, 0);
    gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Borders: x always stripped, y and z only from a size of 3.
    const int bordered[][3] = {{6, 5, 4}, {4, 2, 3}, {3, 3, 2}, {2, 2, 2}};
    for (const auto& b : bordered) {
      const std::string what = "border " + std::to_string(b[0]) + "x" + std::to_string(b[1]) +
                               "x" + std::to_string(b[2]);
      gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, b[0], b[1], b[2], 1, GL_RGBA, GL_UNSIGNED_BYTE,
                    src.data());
      level_sizes(t, GL_TEXTURE_3D, 0, what);
      read(GL_RGBA, 0, 0, what + " texels");
    }
    // A list keeps its copy of the pixels, unpacked at compile time.
    gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 5);
    gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    gl.NewList(2, GL_COMPILE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 3, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
    gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 1, 1, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
    gl.EndList();
    gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    gl.CallList(2);
    read(GL_RGBA, 0, 0, "from a list");
    // 2D images ignore the image height and skipped images, in lists too.
    gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
    gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 2);
    gl.PixelStorei(GL_PACK_SKIP_IMAGES, 1);
    gl.NewList(3, GL_COMPILE_AND_EXECUTE);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
    gl.EndList();
    std::vector<GLubyte> flat(64, 0xcd);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, flat.data());
    t.note("2D under 3D pixel store state", bytes_of(flat));
    gl.CallList(3);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, flat.data());
    t.note("2D from a list under 3D pixel store state", bytes_of(flat));
    gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    gl.PixelStorei(GL_PACK_SKIP_IMAGES, 0);
    // Generated mipmaps of an odd volume.
    gl.TexParameteri(GL_TEXTURE_3D, kGenerateMipmap, GL_TRUE);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 7, 5, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
    for (int level = 1; level <= 3; ++level) {
      level_sizes(t, GL_TEXTURE_3D, level, "generated");
      std::vector<GLubyte> out(1024, 0xcd);
      gl.GetTexImage(GL_TEXTURE_3D, level, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
      t.note("generated level " + std::to_string(level), bytes_of(out));
    }
    t.error("end");
  });
}

}  // namespace
}  // namespace fgltest
