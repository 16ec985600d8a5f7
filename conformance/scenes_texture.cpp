// GL 1.x texturing: 1D and 2D textures of several sizes and formats,
// magnified and minified, rotated and in perspective, every image filter,
// REPEAT and CLAMP_TO_EDGE, every environment mode, lit and fogged
// textured geometry, the texture matrix, display lists and texture objects
// switched mid-frame.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace scene;

// A smooth gradient with irregular steps (every texel differs from its
// neighbours, so filtering errors show).
std::vector<uint8_t> gradient_image(int w, int h) {
  std::vector<uint8_t> p(size_t(w) * size_t(h) * 4);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      uint8_t* t = &p[(size_t(j) * size_t(w) + size_t(i)) * 4];
      t[0] = uint8_t((i * 255) / (w > 1 ? w - 1 : 1));
      t[1] = uint8_t((j * 255) / (h > 1 ? h - 1 : 1));
      t[2] = uint8_t((i * 37 + j * 91) % 256);
      t[3] = uint8_t(128 + (i * 13 + j * 7) % 128);
    }
  return p;
}

struct TexCase {
  const char* name;
  int w, h;
  bool checker;
  GLint internal_format;
  GLenum min_filter, mag_filter, wrap;
  GLenum env;
  float repeat;  // texture coordinates run from 0 to this over the quad
  float angle;   // rotation of the quad about z
  bool perspective;
  GLenum wrap_t = 0;  // 0: as wrap
};

void upload(const GLDispatch& gl, const TexCase& c) {
  const std::vector<uint8_t> img = c.checker ? checker_image(c.w, c.h, 2) : gradient_image(c.w, c.h);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, c.internal_format, c.w, c.h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                img.data());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(c.min_filter));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(c.mag_filter));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(c.wrap));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(c.wrap_t ? c.wrap_t : c.wrap));
  const float border[4] = {0.9f, 0.2f, 0.5f, 0.7f};
  gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
}

// A quad with smooth colours and texture coordinates [-r/4, r] (a little
// below zero so that the wrap modes show).
void textured_quad(const GLDispatch& gl, float r, float z_far) {
  const float lo = -0.25f * r;
  gl.Begin(GL_QUADS);
  gl.Color4f(1.0f, 0.9f, 0.8f, 1.0f);
  gl.TexCoord2f(lo, lo);
  gl.Vertex3f(-0.8f, -0.8f, -1.0f);
  gl.Color4f(0.6f, 1.0f, 0.7f, 0.8f);
  gl.TexCoord2f(r, lo);
  gl.Vertex3f(0.8f, -0.8f, -1.0f);
  gl.Color4f(0.7f, 0.8f, 1.0f, 0.9f);
  gl.TexCoord2f(r, r);
  gl.Vertex3f(0.8f, 0.8f, z_far);
  gl.Color4f(1.0f, 1.0f, 0.5f, 0.7f);
  gl.TexCoord2f(lo, r);
  gl.Vertex3f(-0.8f, 0.8f, z_far);
  gl.End();
}

void draw_case(const GLDispatch& gl, int w, int h, const TexCase& c) {
  if (c.perspective)
    setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  else
    setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.1f, 0.3f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 1);
  upload(gl, c);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(c.env));
  const float env_color[4] = {0.2f, 0.7f, 0.4f, 0.6f};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  gl.Enable(GL_TEXTURE_2D);
  if (c.perspective) gl.Translatef(0.0f, 0.0f, -0.5f);
  gl.Rotatef(c.angle, 0.0f, 0.0f, 1.0f);
  textured_quad(gl, c.repeat, c.perspective ? -6.0f : -1.0f);
  gl.Disable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

constexpr GLenum N = GL_NEAREST, L = GL_LINEAR, R = GL_REPEAT, E = GL_CLAMP_TO_EDGE;
constexpr GLenum C = GL_CLAMP, B = 0x812D /* GL_CLAMP_TO_BORDER */, M = 0x8370 /* GL_MIRRORED_REPEAT */;

const TexCase kCases[] = {
    {"tex_nearest_magnified", 8, 8, true, GL_RGBA, N, N, R, GL_REPLACE, 1.0f, 0.0f, false},
    {"tex_linear_magnified", 8, 8, true, GL_RGBA, L, L, R, GL_REPLACE, 1.0f, 0.0f, false},
    {"tex_linear_magnified_edge", 8, 8, true, GL_RGBA, L, L, E, GL_REPLACE, 1.0f, 0.0f, false},
    {"tex_nearest_edge", 8, 8, true, GL_RGBA, N, N, E, GL_MODULATE, 1.0f, 0.0f, false},
    {"tex_linear_rotated", 16, 16, false, GL_RGBA, L, L, R, GL_MODULATE, 2.0f, 23.0f, false},
    {"tex_nearest_rotated", 16, 16, true, GL_RGB, N, N, R, GL_MODULATE, 2.0f, 37.0f, false},
    {"tex_linear_npot", 5, 3, false, GL_RGBA, L, L, R, GL_MODULATE, 2.5f, 11.0f, false},
    {"tex_nearest_npot", 7, 5, true, GL_RGBA, N, N, R, GL_REPLACE, 3.0f, 0.0f, false},
    {"tex_linear_npot_edge", 6, 10, false, GL_RGBA, L, L, E, GL_MODULATE, 1.5f, 5.0f, false},
    {"tex_linear_minified", 64, 64, false, GL_RGBA, L, L, R, GL_MODULATE, 3.0f, 9.0f, false},
    {"tex_nearest_minified", 64, 64, true, GL_RGBA, N, N, R, GL_REPLACE, 4.0f, 0.0f, false},
    {"tex_linear_perspective", 32, 32, true, GL_RGBA, L, L, R, GL_MODULATE, 4.0f, 0.0f, true},
    {"tex_nearest_perspective", 32, 32, true, GL_RGB, N, N, R, GL_REPLACE, 4.0f, 15.0f, true},
    {"tex_min_nearest_mag_linear", 16, 16, true, GL_RGBA, N, L, R, GL_REPLACE, 6.0f, 0.0f, true},
    {"tex_min_linear_mag_nearest", 16, 16, true, GL_RGBA, L, N, R, GL_REPLACE, 6.0f, 0.0f, true},
    {"tex_env_decal_rgba", 8, 8, true, GL_RGBA, L, L, R, GL_DECAL, 1.0f, 10.0f, false},
    {"tex_env_decal_rgb", 8, 8, true, GL_RGB, L, L, R, GL_DECAL, 1.0f, 10.0f, false},
    {"tex_env_blend_rgba", 8, 8, true, GL_RGBA, L, L, R, GL_BLEND, 1.0f, 10.0f, false},
    {"tex_env_blend_intensity", 8, 8, true, GL_INTENSITY, L, L, R, GL_BLEND, 1.0f, 10.0f, false},
    {"tex_env_add_rgba", 8, 8, true, GL_RGBA, L, L, R, GL_ADD, 1.0f, 10.0f, false},
    {"tex_env_add_intensity", 8, 8, true, GL_INTENSITY, L, L, R, GL_ADD, 1.0f, 10.0f, false},
    {"tex_env_modulate_luminance", 8, 8, true, GL_LUMINANCE, L, L, R, GL_MODULATE, 1.0f, 10.0f, false},
    {"tex_env_modulate_la", 8, 8, true, GL_LUMINANCE_ALPHA, L, L, R, GL_MODULATE, 1.0f, 10.0f, false},
    {"tex_env_modulate_alpha", 8, 8, true, GL_ALPHA, L, L, R, GL_MODULATE, 1.0f, 10.0f, false},
    {"tex_env_replace_alpha", 8, 8, true, GL_ALPHA, N, N, R, GL_REPLACE, 1.0f, 10.0f, false},
    {"tex_env_replace_luminance", 8, 8, true, GL_LUMINANCE, N, N, R, GL_REPLACE, 1.0f, 10.0f, false},
    {"tex_env_blend_luminance", 8, 8, true, GL_LUMINANCE8, L, L, R, GL_BLEND, 1.0f, 10.0f, false},
    {"tex_format_rgba4", 16, 16, false, GL_RGBA4, L, L, R, GL_REPLACE, 1.0f, 0.0f, false},
    {"tex_format_rgb5_a1", 16, 16, false, GL_RGB5_A1, N, N, R, GL_REPLACE, 1.0f, 0.0f, false},
    {"tex_format_rgb5", 16, 16, false, GL_RGB5, L, L, R, GL_REPLACE, 1.0f, 0.0f, false},
    {"tex_wrap_clamp_linear", 8, 8, true, GL_RGBA, L, L, C, GL_REPLACE, 1.5f, 7.0f, false},
    {"tex_wrap_clamp_nearest", 8, 8, true, GL_RGBA, N, N, C, GL_MODULATE, 1.5f, 7.0f, false},
    {"tex_wrap_border_linear", 8, 8, true, GL_RGB, L, L, B, GL_REPLACE, 1.5f, 7.0f, false},
    {"tex_wrap_border_nearest", 8, 8, true, GL_RGBA, N, N, B, GL_REPLACE, 1.5f, 7.0f, false},
    {"tex_wrap_border_luminance", 8, 8, false, GL_LUMINANCE, L, L, B, GL_MODULATE, 1.5f, 7.0f, false},
    {"tex_wrap_mirror_linear", 8, 8, false, GL_RGBA, L, L, M, GL_REPLACE, 3.0f, 7.0f, false},
    {"tex_wrap_mirror_nearest", 5, 6, true, GL_RGBA, N, N, M, GL_REPLACE, 3.0f, 7.0f, false},
    {"tex_wrap_clamp_s_repeat_t", 8, 8, false, GL_RGBA, L, L, C, GL_MODULATE, 2.0f, 7.0f, false, R},
    {"tex_wrap_repeat_npot_soa", 6, 5, false, GL_RGBA, L, L, R, GL_REPLACE, 2.0f, 7.0f, false, M},
    {"tex_wrap_clamp_perspective", 16, 16, true, GL_RGBA, L, L, C, GL_MODULATE, 2.0f, 0.0f, true},
};


// A full mipmap chain of a w x h image: each level a checkerboard of its
// own hue, so the level choice and blend show.
void upload_mipmaps(const GLDispatch& gl, GLenum target, int w, int h) {
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int level = 0;; ++level) {
    std::vector<uint8_t> img = checker_image(w, h, w >= 4 ? 2 : 1);
    for (size_t k = 0; k < img.size(); k += 4) {
      img[k + 0] = uint8_t((img[k + 0] + level * 70) % 256);
      img[k + 2] = uint8_t((img[k + 2] + level * 45) % 256);
    }
    if (target == GL_TEXTURE_1D)
      gl.TexImage1D(target, level, GL_RGBA, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    else
      gl.TexImage2D(target, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    if (w == 1 && h == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// A floor receding from the eye, 16 texture repeats deep.
void receding_floor(const GLDispatch& gl, float repeat) {
  gl.Begin(GL_QUADS);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex3f(-2.0f, -1.0f, -1.2f);
  gl.TexCoord2f(repeat * 0.25f, 0.0f);
  gl.Vertex3f(2.0f, -1.0f, -1.2f);
  gl.TexCoord2f(repeat * 0.25f, repeat);
  gl.Vertex3f(2.0f, -1.0f, -40.0f);
  gl.TexCoord2f(0.0f, repeat);
  gl.Vertex3f(-2.0f, -1.0f, -40.0f);
  gl.End();
}

struct MipCase {
  const char* name;
  int w, h;
  GLenum min_filter, mag_filter;
  float angle;
  int base_level, max_level;
  GLenum wrap = GL_REPEAT;
  float min_lod = -1000.0f, max_lod = 1000.0f;
};

const MipCase kMipCases[] = {
    {"tex_mip_nearest_nearest", 32, 32, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, 0.0f, 0, 1000},
    {"tex_mip_linear_nearest", 32, 32, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, 0.0f, 0, 1000},
    {"tex_mip_nearest_linear", 32, 32, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, 0.0f, 0, 1000},
    {"tex_mip_linear_linear", 32, 32, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 0.0f, 0, 1000},
    {"tex_mip_linear_linear_rotated", 64, 32, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 25.0f, 0, 1000},
    {"tex_mip_linear_linear_mag_nearest", 16, 16, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, 40.0f, 0, 1000},
    {"tex_mip_nearest_npot", 24, 10, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 10.0f, 0, 1000},
    {"tex_mip_base_max_level", 32, 32, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 0.0f, 1, 3},
    {"tex_mip_linear_linear_clamp", 32, 32, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 20.0f, 0, 1000, GL_CLAMP},
    {"tex_mip_nearest_nearest_clamp", 32, 32, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, 20.0f, 0, 1000, GL_CLAMP},
    {"tex_mip_lod_clamp_linear", 32, 32, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 10.0f, 0, 1000, GL_REPEAT, 1.5f, 3.25f},
    {"tex_mip_lod_clamp_nearest", 32, 32, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 10.0f, 0, 1000, GL_REPEAT, 0.0f, 2.0f},
    {"tex_mip_lod_equal", 32, 32, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST, 10.0f, 0, 1000, GL_REPEAT, 2.0f, 2.0f},
};

void draw_mip(const GLDispatch& gl, int w, int h, const MipCase& c) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 50.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 2);
  upload_mipmaps(gl, GL_TEXTURE_2D, c.w, c.h);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(c.min_filter));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(c.mag_filter));
  gl.TexParameteri(GL_TEXTURE_2D, 0x813C, c.base_level);  // GL_TEXTURE_BASE_LEVEL
  gl.TexParameteri(GL_TEXTURE_2D, 0x813D, c.max_level);   // GL_TEXTURE_MAX_LEVEL
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(c.wrap));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(c.wrap));
  gl.TexParameterf(GL_TEXTURE_2D, 0x813A, c.min_lod);  // GL_TEXTURE_MIN_LOD
  gl.TexParameterf(GL_TEXTURE_2D, 0x813B, c.max_lod);  // GL_TEXTURE_MAX_LOD
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_2D);
  gl.Rotatef(c.angle, 0.0f, 0.0f, 1.0f);
  receding_floor(gl, 16.0f);
  gl.Disable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

// A lit, fogged, depth-tested sphere-ish strip with a modulated texture
// and separate specular colour.
void draw_lit_fogged(const GLDispatch& gl, int w, int h, bool fog) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.3f, 0.3f, 0.35f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.BindTexture(GL_TEXTURE_2D, 3);
  const std::vector<uint8_t> img = checker_image(16, 16, 4);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_2D);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const float pos[] = {1.0f, 2.0f, 1.0f, 0.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const float spec[] = {1.0f, 1.0f, 1.0f, 1.0f};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  if (fog) {
    gl.Enable(GL_FOG);
    gl.Fogi(GL_FOG_MODE, GL_LINEAR);
    gl.Fogf(GL_FOG_START, 2.0f);
    gl.Fogf(GL_FOG_END, 8.0f);
    const float fc[4] = {0.3f, 0.3f, 0.35f, 1.0f};
    gl.Fogfv(GL_FOG_COLOR, fc);
  }
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(30.0f, 1.0f, 0.3f, 0.0f);
  for (int j = 0; j < 8; ++j) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; ++i) {
      for (int e = 0; e < 2; ++e) {
        const float th = 3.14159f * float(j + e) / 8.0f, ph = 6.28318f * float(i) / 16.0f;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th), z = std::sin(th) * std::sin(ph);
        gl.Normal3f(x, y, z);
        gl.TexCoord2f(float(i) / 4.0f, float(j + e) / 4.0f);
        gl.Vertex3f(1.5f * x, 1.5f * y, 1.5f * z);
      }
    }
    gl.End();
  }
  gl.Disable(GL_FOG);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_TEXTURE_2D);
  gl.Disable(GL_DEPTH_TEST);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

// The texture matrix rotating, scaling and projecting (q != 1) the
// coordinates of a quad; glTexCoord4f with q varying too.
void draw_texture_matrix(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.2f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 4);
  const std::vector<uint8_t> img = gradient_image(8, 8);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_2D);
  gl.MatrixMode(GL_TEXTURE);
  gl.Translatef(0.5f, 0.5f, 0.0f);
  gl.Rotatef(30.0f, 0.0f, 0.0f, 1.0f);
  gl.Scalef(2.0f, 1.5f, 1.0f);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.TexCoord2f(1.0f, 0.0f);
  gl.Vertex2f(0.0f, -0.9f);
  gl.TexCoord2f(1.0f, 1.0f);
  gl.Vertex2f(0.0f, 0.0f);
  gl.End();
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
  gl.Vertex2f(0.1f, 0.1f);
  gl.TexCoord4f(2.0f, 0.0f, 0.0f, 2.0f);
  gl.Vertex2f(0.9f, 0.1f);
  gl.TexCoord4f(0.5f, 0.5f, 0.0f, 0.5f);
  gl.Vertex2f(0.9f, 0.9f);
  gl.End();
  gl.Disable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

// Two texture objects switched between primitives, a display list that
// binds and sets parameters, and a 1D texture.
void draw_objects_and_lists(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.2f, 0.1f, 1.0f);
  const std::vector<uint8_t> a = checker_image(8, 8, 1), b = gradient_image(4, 4);
  gl.BindTexture(GL_TEXTURE_2D, 5);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, a.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.BindTexture(GL_TEXTURE_2D, 6);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, b.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_2D);
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  gl.BindTexture(GL_TEXTURE_2D, 5);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(0.2f, 0.9f, 0.3f);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.TexCoord2f(2.0f, 0.0f);
  gl.Vertex2f(-0.1f, -0.9f);
  gl.TexCoord2f(0.0f, 2.0f);
  gl.Vertex2f(-0.9f, -0.1f);
  gl.End();
  gl.EndList();
  gl.BindTexture(GL_TEXTURE_2D, 6);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.Begin(GL_QUADS);
  gl.Color3f(1.0f, 0.5f, 0.2f);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(0.1f, -0.9f);
  gl.TexCoord2f(1.0f, 0.0f);
  gl.Vertex2f(0.9f, -0.9f);
  gl.TexCoord2f(1.0f, 1.0f);
  gl.Vertex2f(0.9f, -0.1f);
  gl.TexCoord2f(0.0f, 1.0f);
  gl.Vertex2f(0.1f, -0.1f);
  gl.End();
  gl.CallList(list);
  gl.DeleteLists(list, 1);
  // Back to 6 through the list's binding: the quad above again, offset.
  gl.BindTexture(GL_TEXTURE_2D, 6);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(0.1f, 0.1f);
  gl.TexCoord2f(1.0f, 0.0f);
  gl.Vertex2f(0.9f, 0.1f);
  gl.TexCoord2f(0.5f, 1.0f);
  gl.Vertex2f(0.5f, 0.9f);
  gl.End();
  gl.Disable(GL_BLEND);
  gl.Disable(GL_TEXTURE_2D);
  // A 1D texture along a strip.
  gl.BindTexture(GL_TEXTURE_1D, 7);
  const std::vector<uint8_t> line = gradient_image(16, 1);
  gl.TexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, line.data());
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.Enable(GL_TEXTURE_1D);
  gl.Begin(GL_QUADS);
  gl.TexCoord1f(-0.5f);
  gl.Vertex2f(-0.9f, 0.1f);
  gl.TexCoord1f(1.5f);
  gl.Vertex2f(-0.1f, 0.1f);
  gl.TexCoord1f(1.5f);
  gl.Vertex2f(-0.1f, 0.9f);
  gl.TexCoord1f(-0.5f);
  gl.Vertex2f(-0.9f, 0.9f);
  gl.End();
  gl.Disable(GL_TEXTURE_1D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_1D, 0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

// Textured lines and points, and the alpha test on textured alpha.
void draw_lines_points_alpha(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 8);
  const std::vector<uint8_t> img = checker_image(8, 8, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.Enable(GL_TEXTURE_2D);
  gl.LineWidth(3.0f);
  gl.Begin(GL_LINES);
  for (int i = 0; i < 6; ++i) {
    gl.TexCoord2f(0.0f, 0.15f * float(i));
    gl.Vertex2f(-0.9f, -0.9f + 0.15f * float(i));
    gl.TexCoord2f(1.0f, 0.2f * float(i));
    gl.Vertex2f(0.9f, -0.8f + 0.1f * float(i));
  }
  gl.End();
  gl.LineWidth(1.0f);
  gl.PointSize(4.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 10; ++i) {
    gl.TexCoord2f(0.11f * float(i), 0.07f * float(i));
    gl.Vertex2f(-0.9f + 0.18f * float(i), 0.0f);
  }
  gl.End();
  gl.PointSize(1.0f);
  gl.Enable(GL_ALPHA_TEST);
  gl.AlphaFunc(GL_GREATER, 0.5f);
  gl.Begin(GL_QUADS);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(-0.9f, 0.2f);
  gl.TexCoord2f(1.0f, 0.0f);
  gl.Vertex2f(0.9f, 0.2f);
  gl.TexCoord2f(1.0f, 1.0f);
  gl.Vertex2f(0.9f, 0.9f);
  gl.TexCoord2f(0.0f, 1.0f);
  gl.Vertex2f(-0.9f, 0.9f);
  gl.End();
  gl.Disable(GL_ALPHA_TEST);
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

// glTexSubImage and glCopyTexImage/glCopyTexSubImage from the framebuffer.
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
  gl.BindTexture(GL_TEXTURE_2D, 9);
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 16, 16, 0);
  const std::vector<uint8_t> patch = checker_image(4, 4, 1);
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 10, 10, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, patch.data());
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 12, 4, 2, 4, 4);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_2D);
  gl.Begin(GL_QUADS);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(0.0f, 0.0f);
  gl.TexCoord2f(1.0f, 0.0f);
  gl.Vertex2f(1.0f, 0.0f);
  gl.TexCoord2f(1.0f, 1.0f);
  gl.Vertex2f(1.0f, 1.0f);
  gl.TexCoord2f(0.0f, 1.0f);
  gl.Vertex2f(0.0f, 1.0f);
  gl.End();
  gl.Disable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}


// glTexGen: object-linear S and eye-linear T on a rotated, lit strip, with
// the texture matrix after the generation.
void draw_texgen(const GLDispatch& gl, int w, int h, bool texmat) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.1f, 0.1f, 0.2f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 10);
  const std::vector<uint8_t> img = checker_image(16, 16, 2);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_2D);
  const float splane[4] = {0.5f, 0.1f, 0.2f, 0.3f}, tplane[4] = {0.05f, 0.4f, -0.3f, 0.1f};
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.TexGenfv(GL_S, GL_OBJECT_PLANE, splane);
  gl.Translatef(0.0f, 0.0f, -3.0f);  // the eye plane goes through this modelview
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.TexGenfv(GL_T, GL_EYE_PLANE, tplane);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  if (texmat) {
    gl.MatrixMode(GL_TEXTURE);
    gl.Rotatef(20.0f, 0.0f, 0.0f, 1.0f);
    gl.Scalef(1.5f, 1.0f, 1.0f);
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
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}


// GL_COMBINE: one quad per combiner setup, side by side.
struct CombineSetup {
  GLenum rgb, alpha;
  GLenum src_rgb[3], src_alpha[3], op_rgb[3], op_alpha[3];
  float rgb_scale, alpha_scale;
};

constexpr GLenum kTex = GL_TEXTURE, kConst = 0x8576, kPrim = 0x8577, kPrev = 0x8578;
constexpr GLenum SC = GL_SRC_COLOR, OMC = GL_ONE_MINUS_SRC_COLOR, SA = GL_SRC_ALPHA,
                 OMA = GL_ONE_MINUS_SRC_ALPHA;

const CombineSetup kCombines[] = {
    {GL_REPLACE, GL_REPLACE, {kTex, kPrev, kConst}, {kTex, kPrev, kConst}, {SC, SC, SA}, {SA, SA, SA}, 1, 1},
    {GL_MODULATE, GL_ADD, {kTex, kPrim, kConst}, {kTex, kConst, kConst}, {SC, OMC, SA}, {SA, OMA, SA}, 2, 1},
    {GL_ADD, GL_MODULATE, {kTex, kConst, kConst}, {kPrim, kTex, kConst}, {SC, SC, SA}, {SA, SA, SA}, 1, 4},
    {0x8574, 0x8574, {kTex, kPrim, kConst}, {kTex, kPrim, kConst}, {SC, SC, SA}, {SA, SA, SA}, 1, 1},
    {0x8575, 0x8575, {kTex, kPrim, kConst}, {kTex, kPrim, kConst}, {SC, SC, SA}, {SA, SA, OMA}, 1, 1},
    {0x84E7, GL_REPLACE, {kTex, kPrim, kConst}, {kConst, kPrim, kConst}, {SC, SA, SA}, {SA, SA, SA}, 2, 2},
    {0x86AE, GL_REPLACE, {kTex, kPrim, kConst}, {kTex, kPrim, kConst}, {SC, SC, SA}, {SA, SA, SA}, 1, 1},
    {0x86AF, GL_REPLACE, {kTex, kConst, kConst}, {kTex, kPrim, kConst}, {SC, OMC, SA}, {SA, SA, SA}, 2, 1},
};

void draw_combine(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.2f, 0.2f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 11);
  const std::vector<uint8_t> img = gradient_image(8, 8);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x8570);  // GL_COMBINE
  const float env_color[4] = {0.3f, 0.6f, 0.9f, 0.4f};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  for (int k = 0; k < 8; ++k) {
    const CombineSetup& c = kCombines[k];
    gl.TexEnvi(GL_TEXTURE_ENV, 0x8571, GLint(c.rgb));
    gl.TexEnvi(GL_TEXTURE_ENV, 0x8572, GLint(c.alpha));
    for (int i = 0; i < 3; ++i) {
      gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8580 + i), GLint(c.src_rgb[i]));
      gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8588 + i), GLint(c.src_alpha[i]));
      gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8590 + i), GLint(c.op_rgb[i]));
      gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8598 + i), GLint(c.op_alpha[i]));
    }
    gl.TexEnvf(GL_TEXTURE_ENV, 0x8573, c.rgb_scale);
    gl.TexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, c.alpha_scale);
    const float x = -1.0f + 0.5f * float(k % 4), y = k < 4 ? 0.0f : -1.0f;
    gl.Begin(GL_QUADS);
    gl.Color4f(0.9f, 0.3f, 0.5f, 0.8f);
    gl.TexCoord2f(0.0f, 0.0f);
    gl.Vertex2f(x, y);
    gl.Color4f(0.2f, 0.8f, 0.4f, 0.3f);
    gl.TexCoord2f(1.0f, 0.0f);
    gl.Vertex2f(x + 0.5f, y);
    gl.Color4f(0.5f, 0.5f, 1.0f, 1.0f);
    gl.TexCoord2f(1.0f, 1.0f);
    gl.Vertex2f(x + 0.5f, y + 1.0f);
    gl.Color4f(1.0f, 1.0f, 0.0f, 0.6f);
    gl.TexCoord2f(0.0f, 1.0f);
    gl.Vertex2f(x, y + 1.0f);
    gl.End();
  }
  // Back to the defaults.
  gl.TexEnvi(GL_TEXTURE_ENV, 0x8571, GL_MODULATE);
  gl.TexEnvi(GL_TEXTURE_ENV, 0x8572, GL_MODULATE);
  const GLenum src_defaults[3] = {kTex, kPrev, kConst};
  for (int i = 0; i < 3; ++i) {
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8580 + i), GLint(src_defaults[i]));
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8588 + i), GLint(src_defaults[i]));
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8590 + i), i < 2 ? GL_SRC_COLOR : GL_SRC_ALPHA);
    gl.TexEnvi(GL_TEXTURE_ENV, GLenum(0x8598 + i), GL_SRC_ALPHA);
  }
  gl.TexEnvf(GL_TEXTURE_ENV, 0x8573, 1.0f);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}


// Hostile texture coordinates: NaN, Inf, 1e30, denormals and q = 0 or
// negative, through every wrap mode and filter, and a NaN texture matrix.
void draw_hostile(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float nan = std::nanf(""), inf = INFINITY;
  gl.BindTexture(GL_TEXTURE_2D, 12);
  const std::vector<uint8_t> img = checker_image(8, 4, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  const float border[4] = {0.9f, 0.2f, 0.5f, 0.7f};
  gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  gl.Enable(GL_TEXTURE_2D);
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, 0x812D, 0x8370};
  const GLenum filters[] = {GL_NEAREST, GL_LINEAR};
  const float bad[][4] = {{nan, 0.5f, 0.0f, 1.0f}, {inf, -inf, 0.0f, 1.0f}, {1e30f, -1e30f, 0.0f, 1.0f},
                          {1e-40f, 0.5f, 0.0f, 0.0f}, {0.5f, 0.5f, 0.0f, -1.0f}, {0.3f, nan, 0.0f, nan}};
  int k = 0;
  for (GLenum wrap : wraps)
    for (GLenum filter : filters) {
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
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
  // A mipmapped texture under NaN and huge derivatives, and a NaN matrix.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  upload_mipmaps(gl, GL_TEXTURE_2D, 8, 4);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(-1.0f, 0.0f);
  gl.TexCoord2f(1e20f, 0.0f);
  gl.Vertex2f(0.0f, 0.0f);
  gl.TexCoord2f(nan, 1e-30f);
  gl.Vertex2f(-1.0f, 1.0f);
  gl.End();
  gl.MatrixMode(GL_TEXTURE);
  const float m[16] = {nan, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, inf, 0, 1};
  gl.LoadMatrixf(m);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Begin(GL_TRIANGLES);
  gl.TexCoord2f(0.0f, 0.0f);
  gl.Vertex2f(0.0f, 0.0f);
  gl.TexCoord2f(1.0f, 0.0f);
  gl.Vertex2f(1.0f, 0.0f);
  gl.TexCoord2f(0.0f, 1.0f);
  gl.Vertex2f(0.0f, 1.0f);
  gl.End();
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}


// GL_GENERATE_MIPMAP: the levels made from the base level, sampled with
// the linear mipmap filter over a receding floor.
void draw_generated_mipmaps(const GLDispatch& gl, int w, int h, int tw, int th) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 50.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 13);
  gl.TexParameteri(GL_TEXTURE_2D, 0x8191, GL_TRUE);  // GL_GENERATE_MIPMAP
  const std::vector<uint8_t> img = checker_image(tw, th, 3);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.Enable(GL_TEXTURE_2D);
  receding_floor(gl, 16.0f);
  gl.Disable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.TexParameteri(GL_TEXTURE_2D, 0x8191, GL_FALSE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}


// GL_SPHERE_MAP on a lit sphere, with GL_NORMALIZE and without, and a
// rescaled one (eye-space lighting is forced by the texgen).
void draw_sphere_map(const GLDispatch& gl, int w, int h, GLenum normal_mode, bool lit) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 20.0);
  clear_all(gl, 0.1f, 0.1f, 0.2f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.BindTexture(GL_TEXTURE_2D, 14);
  const std::vector<uint8_t> img = gradient_image(16, 16);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_2D);
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  if (normal_mode) gl.Enable(normal_mode);
  if (lit) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
  }
  gl.Translatef(0.2f, -0.1f, -4.0f);
  gl.Rotatef(25.0f, 1.0f, 0.4f, 0.0f);
  gl.Scalef(1.3f, 1.3f, 1.3f);
  for (int j = 0; j < 8; ++j) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; ++i)
      for (int e = 0; e < 2; ++e) {
        const float th = 3.14159f * float(j + e) / 8.0f, ph = 6.28318f * float(i) / 16.0f;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th), z = std::sin(th) * std::sin(ph);
        gl.Normal3f(x * 2.0f, y * 2.0f, z * 2.0f);
        gl.Vertex3f(x, y, z);
      }
    gl.End();
  }
  if (lit) {
    gl.Disable(GL_LIGHT0);
    gl.Disable(GL_LIGHTING);
  }
  if (normal_mode) gl.Disable(normal_mode);
  gl.Disable(GL_TEXTURE_GEN_S);
  gl.Disable(GL_TEXTURE_GEN_T);
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  gl.Disable(GL_TEXTURE_2D);
  gl.Disable(GL_DEPTH_TEST);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace

void add_texture_scenes(std::vector<Scene>& scenes) {
  for (const TexCase& c : kCases)
    scenes.push_back(make(c.name, 64, 64, [c](const GLDispatch& gl, int w, int h) {
      draw_case(gl, w, h, c);
    }));
  for (const MipCase& c : kMipCases)
    scenes.push_back(make(c.name, 64, 64, [c](const GLDispatch& gl, int w, int h) {
      draw_mip(gl, w, h, c);
    }));
  scenes.push_back(make("tex_lit", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_lit_fogged(gl, w, h, false);
  }));
  scenes.push_back(make("tex_lit_fogged", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_lit_fogged(gl, w, h, true);
  }));
  scenes.push_back(make("tex_matrix_projective", 64, 64, draw_texture_matrix));
  scenes.push_back(make("tex_objects_lists_1d", 64, 64, draw_objects_and_lists));
  scenes.push_back(make("tex_lines_points_alpha", 64, 64, draw_lines_points_alpha));
  scenes.push_back(make("tex_sub_and_copy", 64, 64, draw_sub_and_copy));
  scenes.push_back(make("tex_env_combine", 64, 64, draw_combine));
  scenes.push_back(make("tex_hostile_coordinates", 64, 64, draw_hostile));
  scenes.push_back(make("tex_gen_sphere_map", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_sphere_map(gl, w, h, 0, false);
  }));
  scenes.push_back(make("tex_gen_sphere_map_normalize_lit", 64, 64,
                        [](const GLDispatch& gl, int w, int h) {
                          draw_sphere_map(gl, w, h, GL_NORMALIZE, true);
                        }));
  scenes.push_back(make("tex_gen_sphere_map_rescale", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_sphere_map(gl, w, h, GL_RESCALE_NORMAL, false);
  }));
  scenes.push_back(make("tex_generate_mipmap", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_generated_mipmaps(gl, w, h, 32, 32);
  }));
  scenes.push_back(make("tex_generate_mipmap_npot", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_generated_mipmaps(gl, w, h, 24, 10);
  }));
  scenes.push_back(make("tex_gen_object_eye", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_texgen(gl, w, h, false);
  }));
  scenes.push_back(make("tex_gen_with_matrix", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_texgen(gl, w, h, true);
  }));
}
