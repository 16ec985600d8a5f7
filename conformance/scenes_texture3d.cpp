// GL 1.2 3D textures: volumes of several sizes sampled nearest, linear and
// mipmapped, every wrap mode on r (the AoS path for REPEAT and
// CLAMP_TO_EDGE, the float SoA path for the others), r from texgen and
// through the texture matrix, projected by q, sub-images with the image
// height and skipped images, copies into a slice, generated mipmaps, bordered
// volumes, display lists and hostile coordinates.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace scene;

constexpr GLenum N = GL_NEAREST, L = GL_LINEAR, R = GL_REPEAT, E = GL_CLAMP_TO_EDGE;
constexpr GLenum C = GL_CLAMP, B = 0x812D /* GL_CLAMP_TO_BORDER */, M = 0x8370 /* GL_MIRRORED_REPEAT */;
constexpr GLenum kWrapR = 0x8072, kGenerateMipmap = 0x8191;

// A w x h x d RGBA8 volume: each slice a checkerboard of `cell` texels of
// its own hue, every texel differing from its neighbours along all three
// axes so that filtering errors show.
std::vector<uint8_t> volume(int w, int h, int d, int cell, int seed = 0) {
  std::vector<uint8_t> p(size_t(w) * size_t(h) * size_t(d) * 4);
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        uint8_t* t = &p[((size_t(k) * size_t(h) + size_t(j)) * size_t(w) + size_t(i)) * 4];
        const bool on = ((i / cell) + (j / cell) + k) % 2 == 0;
        t[0] = uint8_t((on ? 220 : 30) + (k * 53 + i * 7 + seed) % 35);
        t[1] = uint8_t((k * 255) / (d > 1 ? d - 1 : 1) * 3 / 4 + (j * 11) % 60);
        t[2] = uint8_t((on ? 40 : 190) + (i * 29 + j * 13 + k * 71 + seed) % 60);
        t[3] = uint8_t(255 - ((i + j + k) * 37) % 128);
      }
  return p;
}

void upload(const GLDispatch& gl, int w, int h, int d, GLint internal_format, int level = 0,
            int seed = 0) {
  const std::vector<uint8_t> v = volume(w, h, d, w >= 4 ? 2 : 1, seed);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage3D(GL_TEXTURE_3D, level, internal_format, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                v.data());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void set_sampler(const GLDispatch& gl, GLenum min_filter, GLenum mag_filter, GLenum wrap_st,
                 GLenum wrap_r) {
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GLint(min_filter));
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GLint(mag_filter));
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GLint(wrap_st));
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GLint(wrap_st));
  gl.TexParameteri(GL_TEXTURE_3D, kWrapR, GLint(wrap_r));
  const float border[4] = {0.9f, 0.2f, 0.5f, 0.7f};
  gl.TexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
}

// A quad cutting through the volume diagonally: s and t across it, r from
// r0 at the bottom to r1 at the top (past [0, 1] so that r's wrap shows).
void slanted_quad(const GLDispatch& gl, float repeat, float r0, float r1, float z_far) {
  const float lo = -0.25f * repeat;
  gl.Begin(GL_QUADS);
  gl.Color4f(1.0f, 0.9f, 0.8f, 1.0f);
  gl.TexCoord3f(lo, lo, r0);
  gl.Vertex3f(-0.8f, -0.8f, -1.0f);
  gl.Color4f(0.6f, 1.0f, 0.7f, 0.8f);
  gl.TexCoord3f(repeat, lo, r0 * 0.5f + r1 * 0.5f);
  gl.Vertex3f(0.8f, -0.8f, -1.0f);
  gl.Color4f(0.7f, 0.8f, 1.0f, 0.9f);
  gl.TexCoord3f(repeat, repeat, r1);
  gl.Vertex3f(0.8f, 0.8f, z_far);
  gl.Color4f(1.0f, 1.0f, 0.5f, 0.7f);
  gl.TexCoord3f(lo, repeat, r1 * 0.8f);
  gl.Vertex3f(-0.8f, 0.8f, z_far);
  gl.End();
}

struct Case3D {
  const char* name;
  int w, h, d;
  GLint internal_format;
  GLenum min_filter, mag_filter, wrap_st, wrap_r;
  GLenum env;
  float repeat, r0, r1;
  float angle;
  bool perspective;
};

const Case3D kCases[] = {
    {"tex3d_nearest", 8, 8, 4, GL_RGBA, N, N, R, R, GL_REPLACE, 1.0f, 0.0f, 1.0f, 0.0f, false},
    {"tex3d_linear", 8, 8, 4, GL_RGBA, L, L, R, R, GL_REPLACE, 1.0f, -0.3f, 1.4f, 0.0f, false},
    {"tex3d_linear_rotated", 16, 8, 8, GL_RGBA, L, L, R, R, GL_MODULATE, 2.0f, -0.5f, 2.0f, 23.0f, false},
    {"tex3d_nearest_npot", 7, 5, 3, GL_RGBA, N, N, R, R, GL_REPLACE, 2.0f, -0.7f, 1.9f, 11.0f, false},
    {"tex3d_linear_npot", 6, 5, 5, GL_RGB, L, L, R, R, GL_MODULATE, 2.5f, -1.2f, 2.2f, 7.0f, false},
    {"tex3d_linear_edge", 8, 8, 4, GL_RGBA, L, L, E, E, GL_REPLACE, 1.5f, -0.6f, 1.6f, 5.0f, false},
    {"tex3d_linear_edge_r_repeat", 8, 4, 4, GL_RGBA, L, L, E, R, GL_REPLACE, 1.5f, -0.6f, 1.6f, 5.0f, false},
    {"tex3d_nearest_wrap_r_clamp", 8, 8, 4, GL_RGBA, N, N, R, C, GL_REPLACE, 1.0f, -0.6f, 1.6f, 0.0f, false},
    {"tex3d_linear_wrap_r_clamp", 8, 8, 4, GL_RGBA, L, L, R, C, GL_REPLACE, 1.0f, -0.6f, 1.6f, 0.0f, false},
    {"tex3d_linear_wrap_r_border", 8, 8, 4, GL_RGBA, L, L, R, B, GL_REPLACE, 1.0f, -0.6f, 1.6f, 0.0f, false},
    {"tex3d_nearest_wrap_r_border", 8, 8, 4, GL_RGBA, N, N, E, B, GL_REPLACE, 1.0f, -0.6f, 1.6f, 0.0f, false},
    {"tex3d_linear_wrap_r_mirror", 8, 8, 4, GL_RGBA, L, L, R, M, GL_REPLACE, 1.0f, -1.6f, 2.6f, 9.0f, false},
    {"tex3d_nearest_wrap_r_mirror", 5, 8, 3, GL_RGBA, N, N, E, M, GL_REPLACE, 1.0f, -1.6f, 2.6f, 9.0f, false},
    {"tex3d_linear_wrap_all_border", 8, 8, 4, GL_RGBA, L, L, B, B, GL_MODULATE, 1.5f, -0.4f, 1.4f, 17.0f, false},
    {"tex3d_linear_wrap_all_clamp_npot", 6, 7, 3, GL_RGBA, L, L, C, C, GL_MODULATE, 1.5f, -0.4f, 1.4f, 17.0f, false},
    {"tex3d_linear_perspective", 16, 16, 8, GL_RGBA, L, L, R, R, GL_MODULATE, 4.0f, 0.0f, 3.0f, 0.0f, true},
    {"tex3d_nearest_perspective", 16, 16, 8, GL_RGB, N, N, R, R, GL_REPLACE, 4.0f, 0.0f, 3.0f, 15.0f, true},
    {"tex3d_linear_minified", 64, 32, 16, GL_RGBA, L, L, R, R, GL_REPLACE, 3.0f, 0.0f, 2.0f, 9.0f, false},
    {"tex3d_min_nearest_mag_linear", 16, 16, 8, GL_RGBA, N, L, R, R, GL_REPLACE, 6.0f, 0.0f, 4.0f, 0.0f, true},
    {"tex3d_min_linear_mag_nearest", 16, 16, 8, GL_RGBA, L, N, R, R, GL_REPLACE, 6.0f, 0.0f, 4.0f, 0.0f, true},
    {"tex3d_luminance_alpha", 8, 8, 4, GL_LUMINANCE_ALPHA, L, L, R, R, GL_MODULATE, 1.0f, -0.3f, 1.4f, 0.0f, false},
    {"tex3d_intensity_blend", 8, 8, 4, GL_INTENSITY, L, L, R, R, GL_BLEND, 1.0f, -0.3f, 1.4f, 0.0f, false},
    {"tex3d_rgba4", 8, 8, 4, GL_RGBA4, L, L, R, R, GL_REPLACE, 1.0f, -0.3f, 1.4f, 0.0f, false},
    {"tex3d_depth1", 8, 8, 1, GL_RGBA, L, L, R, R, GL_REPLACE, 1.0f, -0.3f, 1.4f, 0.0f, false},
};

void begin_scene(const GLDispatch& gl, int w, int h, bool perspective) {
  if (perspective)
    setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  else
    setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.1f, 0.3f, 1.0f);
}

void end_scene(const GLDispatch& gl) {
  gl.Disable(GL_TEXTURE_3D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_3D, 0);
}

void draw_case(const GLDispatch& gl, int w, int h, const Case3D& c) {
  begin_scene(gl, w, h, c.perspective);
  gl.BindTexture(GL_TEXTURE_3D, 1);
  upload(gl, c.w, c.h, c.d, c.internal_format);
  set_sampler(gl, c.min_filter, c.mag_filter, c.wrap_st, c.wrap_r);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(c.env));
  const float env_color[4] = {0.2f, 0.7f, 0.4f, 0.6f};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  gl.Enable(GL_TEXTURE_3D);
  if (c.perspective) gl.Translatef(0.0f, 0.0f, -0.5f);
  gl.Rotatef(c.angle, 0.0f, 0.0f, 1.0f);
  slanted_quad(gl, c.repeat, c.r0, c.r1, c.perspective ? -6.0f : -1.0f);
  end_scene(gl);
}

// A full mipmap chain of a w x h x d volume, each level of its own hue.
void upload_mipmaps(const GLDispatch& gl, int w, int h, int d) {
  for (int level = 0;; ++level) {
    upload(gl, w, h, d, GL_RGBA, level, level * 67);
    if (w == 1 && h == 1 && d == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
    d = d > 1 ? d / 2 : 1;
  }
}

// A floor receding from the eye, r climbing with the depth.
void receding_floor(const GLDispatch& gl, float repeat, float r_far) {
  gl.Begin(GL_QUADS);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.TexCoord3f(0.0f, 0.0f, 0.1f);
  gl.Vertex3f(-2.0f, -1.0f, -1.2f);
  gl.TexCoord3f(repeat * 0.25f, 0.0f, 0.1f);
  gl.Vertex3f(2.0f, -1.0f, -1.2f);
  gl.TexCoord3f(repeat * 0.25f, repeat, r_far);
  gl.Vertex3f(2.0f, -1.0f, -40.0f);
  gl.TexCoord3f(0.0f, repeat, r_far);
  gl.Vertex3f(-2.0f, -1.0f, -40.0f);
  gl.End();
}

struct MipCase3D {
  const char* name;
  int w, h, d;
  GLenum min_filter, mag_filter, wrap_r;
  float r_far;
  bool generate;
  int base_level = 0, max_level = 1000;
};

const MipCase3D kMipCases[] = {
    {"tex3d_mip_nearest_nearest", 32, 32, 16, GL_NEAREST_MIPMAP_NEAREST, N, R, 6.0f, false},
    {"tex3d_mip_linear_nearest", 32, 32, 16, GL_LINEAR_MIPMAP_NEAREST, L, R, 6.0f, false},
    {"tex3d_mip_nearest_linear", 32, 32, 16, GL_NEAREST_MIPMAP_LINEAR, L, R, 6.0f, false},
    {"tex3d_mip_linear_linear", 32, 32, 16, GL_LINEAR_MIPMAP_LINEAR, L, R, 6.0f, false},
    {"tex3d_mip_linear_linear_deep", 16, 16, 64, GL_LINEAR_MIPMAP_LINEAR, L, R, 40.0f, false},
    {"tex3d_mip_linear_linear_border", 32, 16, 16, GL_LINEAR_MIPMAP_LINEAR, L, B, 3.0f, false},
    {"tex3d_mip_base_max_level", 32, 32, 16, GL_LINEAR_MIPMAP_LINEAR, L, R, 6.0f, false, 1, 3},
    {"tex3d_generate_mipmap", 32, 32, 8, GL_LINEAR_MIPMAP_LINEAR, L, R, 6.0f, true},
    {"tex3d_generate_mipmap_npot", 24, 10, 7, GL_LINEAR_MIPMAP_LINEAR, L, R, 6.0f, true},
    {"tex3d_generate_mipmap_deep", 8, 8, 32, GL_LINEAR_MIPMAP_NEAREST, L, E, 3.0f, true},
};

void draw_mip(const GLDispatch& gl, int w, int h, const MipCase3D& c) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 50.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.BindTexture(GL_TEXTURE_3D, 2);
  if (c.generate) {
    gl.TexParameteri(GL_TEXTURE_3D, kGenerateMipmap, GL_TRUE);
    upload(gl, c.w, c.h, c.d, GL_RGBA);
  } else {
    upload_mipmaps(gl, c.w, c.h, c.d);
  }
  set_sampler(gl, c.min_filter, c.mag_filter, GL_REPEAT, c.wrap_r);
  gl.TexParameteri(GL_TEXTURE_3D, 0x813C, c.base_level);  // GL_TEXTURE_BASE_LEVEL
  gl.TexParameteri(GL_TEXTURE_3D, 0x813D, c.max_level);   // GL_TEXTURE_MAX_LEVEL
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_3D);
  gl.Rotatef(10.0f, 0.0f, 0.0f, 1.0f);
  receding_floor(gl, 16.0f, c.r_far);
  gl.TexParameteri(GL_TEXTURE_3D, kGenerateMipmap, GL_FALSE);
  end_scene(gl);
}

// glTexGen on R (object-linear, then eye-linear) with S and T generated
// too, and the texture matrix mixing r into s and t, on a lit strip.
void draw_texgen_r(const GLDispatch& gl, int w, int h, GLenum r_mode, bool texmat) {
  begin_scene(gl, w, h, true);
  gl.BindTexture(GL_TEXTURE_3D, 3);
  upload(gl, 8, 8, 8, GL_RGBA);
  set_sampler(gl, L, L, R, R);
  gl.Enable(GL_TEXTURE_3D);
  const float splane[4] = {0.5f, 0.1f, 0.2f, 0.3f}, tplane[4] = {0.05f, 0.4f, -0.3f, 0.1f};
  const float rplane[4] = {0.3f, -0.2f, 0.6f, 0.25f};
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.TexGenfv(GL_S, GL_OBJECT_PLANE, splane);
  gl.Translatef(0.0f, 0.0f, -3.0f);  // the eye planes go through this modelview
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.TexGenfv(GL_T, GL_EYE_PLANE, tplane);
  gl.TexGeni(GL_R, GL_TEXTURE_GEN_MODE, GLint(r_mode));
  gl.TexGenfv(GL_R, r_mode == GL_OBJECT_LINEAR ? GL_OBJECT_PLANE : GL_EYE_PLANE, rplane);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  gl.Enable(GL_TEXTURE_GEN_R);
  if (texmat) {
    gl.MatrixMode(GL_TEXTURE);
    gl.Rotatef(30.0f, 0.3f, 1.0f, 0.2f);
    gl.Scalef(1.5f, 1.0f, 2.0f);
    gl.MatrixMode(GL_MODELVIEW);
  }
  gl.Rotatef(35.0f, 0.3f, 1.0f, 0.1f);
  wavy_quad_strip(gl);
  if (texmat) {
    gl.MatrixMode(GL_TEXTURE);
    gl.LoadIdentity();
    gl.MatrixMode(GL_MODELVIEW);
  }
  gl.Disable(GL_TEXTURE_GEN_S);
  gl.Disable(GL_TEXTURE_GEN_T);
  gl.Disable(GL_TEXTURE_GEN_R);
  end_scene(gl);
}

// The texture matrix moving r: a rotation about s that turns t into r and
// a projective q, applied to glTexCoord4f coordinates.
void draw_texture_matrix_r(const GLDispatch& gl, int w, int h) {
  begin_scene(gl, w, h, false);
  gl.BindTexture(GL_TEXTURE_3D, 4);
  upload(gl, 8, 8, 8, GL_RGBA);
  set_sampler(gl, L, L, R, E);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_3D);
  gl.MatrixMode(GL_TEXTURE);
  gl.Rotatef(40.0f, 1.0f, 0.0f, 0.0f);
  gl.Translatef(0.1f, 0.2f, 0.3f);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord4f(0.0f, 0.0f, 0.2f, 1.0f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.TexCoord4f(2.0f, 0.0f, 0.4f, 2.0f);
  gl.Vertex2f(0.9f, -0.7f);
  gl.TexCoord4f(0.5f, 1.5f, 1.8f, 0.7f);
  gl.Vertex2f(0.0f, 0.9f);
  gl.End();
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  end_scene(gl);
}

// glTexSubImage3D with GL_UNPACK_IMAGE_HEIGHT, SKIP_IMAGES, SKIP_ROWS and
// ROW_LENGTH, then glCopyTexSubImage3D of the framebuffer into a slice.
void draw_sub_and_copy(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(1.0f, 0.0f, 0.0f);
  gl.Vertex2f(-1.0f, -1.0f);
  gl.Color3f(0.0f, 1.0f, 0.0f);
  gl.Vertex2f(-0.5f, -1.0f);
  gl.Color3f(0.0f, 0.0f, 1.0f);
  gl.Vertex2f(-1.0f, -0.5f);
  gl.End();
  gl.BindTexture(GL_TEXTURE_3D, 5);
  upload(gl, 8, 8, 4, GL_RGBA);
  // A 6 x 5 x 4 client volume of which a 3 x 2 x 2 box is stored.
  const std::vector<uint8_t> src = volume(6, 5, 4, 1, 99);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 6);
  gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 5);
  gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  gl.TexSubImage3D(GL_TEXTURE_3D, 0, 4, 1, 1, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, src.data());
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.CopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 2, 2, 0, 0, 8, 6);
  set_sampler(gl, N, N, R, R);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_3D);
  for (int k = 0; k < 4; ++k) {  // one quad per slice
    const float x = -0.45f + 0.72f * float(k % 2), y = -0.45f + 0.72f * float(k / 2);
    const float r = (float(k) + 0.5f) / 4.0f;
    gl.Begin(GL_QUADS);
    gl.TexCoord3f(0.0f, 0.0f, r);
    gl.Vertex2f(x, y);
    gl.TexCoord3f(1.0f, 0.0f, r);
    gl.Vertex2f(x + 0.7f, y);
    gl.TexCoord3f(1.0f, 1.0f, r);
    gl.Vertex2f(x + 0.7f, y + 0.7f);
    gl.TexCoord3f(0.0f, 1.0f, r);
    gl.Vertex2f(x, y + 0.7f);
    gl.End();
  }
  end_scene(gl);
}

// Display lists: glTexImage3D (with unpack state that the list must have
// applied at compile time), glTexSubImage3D, glCopyTexSubImage3D,
// glBindTexture and glTexParameter of GL_TEXTURE_WRAP_R recorded and
// played; glPushAttrib keeps the 3D enable and binding.
void draw_lists(const GLDispatch& gl, int w, int h) {
  begin_scene(gl, w, h, false);
  const std::vector<uint8_t> v = volume(4, 4, 6, 1, 5);
  gl.BindTexture(GL_TEXTURE_3D, 6);
  upload(gl, 8, 8, 4, GL_RGBA);
  gl.BindTexture(GL_TEXTURE_3D, 0);
  gl.NewList(1, GL_COMPILE);
  gl.BindTexture(GL_TEXTURE_3D, 7);
  gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  gl.TexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_3D, kWrapR, GL_CLAMP_TO_EDGE);
  gl.Enable(GL_TEXTURE_3D);
  gl.EndList();
  gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 1);  // after compiling: must not change the list
  gl.PushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
  gl.CallList(1);
  slanted_quad(gl, 1.0f, -0.2f, 1.2f, -1.0f);
  gl.PopAttrib();
  gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  // Popped: texture 3D off and the binding back to 0; texture 6 bound
  // outside the list, then 2D (incomplete 3D falls back to 2D).
  slanted_quad(gl, 0.5f, 0.0f, 1.0f, -1.0f);
  gl.BindTexture(GL_TEXTURE_3D, 6);
  set_sampler(gl, N, N, R, R);
  gl.Enable(GL_TEXTURE_3D);
  gl.Translatef(0.3f, 0.3f, 0.0f);
  gl.Scalef(0.5f, 0.5f, 1.0f);
  slanted_quad(gl, 1.0f, 0.0f, 1.0f, -1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 8);
  const std::vector<uint8_t> flat = volume(4, 4, 1, 1, 9);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, flat.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.Enable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_3D, 9);  // no image: incomplete, so 2D is sampled
  gl.Translatef(-1.2f, -1.2f, 0.0f);
  slanted_quad(gl, 1.0f, 0.0f, 1.0f, -1.0f);
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.DeleteLists(1, 1);
  end_scene(gl);
}

// A bordered volume (border 1, the border texels stripped as Mesa's state
// tracker strips them) under GL_CLAMP and GL_CLAMP_TO_BORDER.
void draw_border(const GLDispatch& gl, int w, int h, GLenum wrap) {
  begin_scene(gl, w, h, false);
  gl.BindTexture(GL_TEXTURE_3D, 10);
  const std::vector<uint8_t> v = volume(10, 6, 6, 1, 17);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 10, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  set_sampler(gl, L, L, wrap, wrap);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_3D);
  slanted_quad(gl, 1.3f, -0.4f, 1.4f, -1.0f);
  end_scene(gl);
}

// Hostile texture coordinates in 3D: NaN, Inf, 1e30 and q = 0 in r as in
// s and t, through every wrap mode of r and both filters, and mipmaps under
// huge derivatives.
void draw_hostile(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float nan = std::nanf(""), inf = INFINITY;
  gl.BindTexture(GL_TEXTURE_3D, 11);
  upload(gl, 8, 4, 3, GL_RGBA);
  gl.Enable(GL_TEXTURE_3D);
  const GLenum wraps[] = {R, E, C, B, M};
  const GLenum filters[] = {N, L};
  const float bad[][4] = {{0.5f, 0.5f, nan, 1.0f}, {0.2f, 0.3f, inf, 1.0f}, {1e30f, 0.5f, -1e30f, 1.0f},
                          {0.5f, 1e-40f, -inf, 0.0f}, {0.5f, 0.5f, 0.5f, -1.0f}, {nan, 0.3f, 0.7f, nan}};
  int k = 0;
  for (GLenum wrap : wraps)
    for (GLenum filter : filters) {
      set_sampler(gl, filter, filter, k % 2 ? R : E, wrap);
      const float x = -1.0f + 0.2f * float(k % 10), y = -1.0f + 0.4f * float(k / 10);
      gl.Begin(GL_TRIANGLES);
      for (int v = 0; v < 3; ++v) {
        const float* t = bad[(k + v) % 6];
        gl.TexCoord4f(t[0], t[1], t[2], t[3]);
        gl.Vertex2f(x + (v == 1 ? 0.2f : 0.0f), y + (v == 2 ? 0.4f : 0.0f));
      }
      gl.End();
      ++k;
    }
  upload_mipmaps(gl, 8, 4, 4);
  set_sampler(gl, GL_LINEAR_MIPMAP_LINEAR, L, R, R);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord3f(0.0f, 0.0f, 0.0f);
  gl.Vertex2f(-1.0f, 0.0f);
  gl.TexCoord3f(1.0f, 0.0f, 1e20f);
  gl.Vertex2f(0.0f, 0.0f);
  gl.TexCoord3f(0.0f, 1.0f, nan);
  gl.Vertex2f(-1.0f, 1.0f);
  gl.End();
  end_scene(gl);
}

// Lines and points with a 3D texture (their r planes).
void draw_lines_points(const GLDispatch& gl, int w, int h) {
  begin_scene(gl, w, h, false);
  gl.BindTexture(GL_TEXTURE_3D, 12);
  upload(gl, 8, 8, 8, GL_RGBA);
  set_sampler(gl, L, L, R, R);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_3D);
  gl.LineWidth(3.0f);
  gl.Begin(GL_LINES);
  for (int i = 0; i < 6; ++i) {
    gl.TexCoord3f(0.1f * float(i), 0.2f, 0.0f);
    gl.Vertex2f(-0.9f, -0.9f + 0.3f * float(i));
    gl.TexCoord3f(0.9f, 0.7f, 0.15f * float(i) + 0.2f);
    gl.Vertex2f(0.9f, -0.6f + 0.25f * float(i));
  }
  gl.End();
  gl.LineWidth(1.0f);
  gl.PointSize(5.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 8; ++i) {
    gl.TexCoord3f(0.3f, 0.6f, (float(i) + 0.5f) / 8.0f);
    gl.Vertex2f(-0.8f + 0.2f * float(i), 0.85f);
  }
  gl.End();
  gl.PointSize(1.0f);
  end_scene(gl);
}

// glDrawPixels and glCopyPixels fragments textured by a 3D texture at the
// current texture coordinates (r and q included), as Mesa's drawpixels
// lowering textures them.
void draw_pixels_textured(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.2f, 0.3f, 1.0f);
  gl.BindTexture(GL_TEXTURE_3D, 13);
  upload(gl, 8, 8, 4, GL_RGBA);
  set_sampler(gl, L, L, R, R);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.Enable(GL_TEXTURE_3D);
  const std::vector<uint8_t> rect = volume(12, 10, 1, 2, 3);
  const float coords[][4] = {{0.3f, 0.6f, 0.7f, 1.0f}, {0.45f, 0.2f, 0.1f, 1.0f},
                             {0.9f, 0.4f, 1.6f, 2.0f}};
  for (int i = 0; i < 3; ++i) {
    gl.TexCoord4f(coords[i][0], coords[i][1], coords[i][2], coords[i][3]);
    gl.RasterPos2f(-0.9f + 0.6f * float(i), -0.8f + 0.5f * float(i));
    gl.DrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, rect.data());
  }
  gl.TexCoord3f(0.6f, 0.3f, 0.55f);
  gl.RasterPos2f(0.2f, -0.9f);
  gl.Enable(GL_BLEND);  // a copy with a fragment operation is drawn, not blitted
  gl.BlendFunc(GL_ONE, GL_ZERO);
  gl.CopyPixels(0, 0, 16, 12, GL_COLOR);
  gl.Disable(GL_BLEND);
  end_scene(gl);
}

}  // namespace

void add_texture3d_scenes(std::vector<Scene>& scenes) {
  for (const Case3D& c : kCases)
    scenes.push_back(make(c.name, 64, 64, [c](const GLDispatch& gl, int w, int h) {
      draw_case(gl, w, h, c);
    }));
  for (const MipCase3D& c : kMipCases)
    scenes.push_back(make(c.name, 64, 64, [c](const GLDispatch& gl, int w, int h) {
      draw_mip(gl, w, h, c);
    }));
  scenes.push_back(make("tex3d_gen_r_object", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_texgen_r(gl, w, h, GL_OBJECT_LINEAR, false);
  }));
  scenes.push_back(make("tex3d_gen_r_eye_matrix", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_texgen_r(gl, w, h, GL_EYE_LINEAR, true);
  }));
  scenes.push_back(make("tex3d_matrix_r_projective", 64, 64, draw_texture_matrix_r));
  scenes.push_back(make("tex3d_sub_and_copy", 64, 64, draw_sub_and_copy));
  scenes.push_back(make("tex3d_lists_push_pop", 64, 64, draw_lists));
  scenes.push_back(make("tex3d_border_clamp", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_border(gl, w, h, C);
  }));
  scenes.push_back(make("tex3d_border_clamp_to_border", 64, 64,
                        [](const GLDispatch& gl, int w, int h) { draw_border(gl, w, h, B); }));
  scenes.push_back(make("tex3d_hostile_coordinates", 64, 64, draw_hostile));
  scenes.push_back(make("tex3d_lines_points", 64, 64, draw_lines_points));
  scenes.push_back(make("tex3d_draw_copy_pixels", 64, 64, draw_pixels_textured));
}
