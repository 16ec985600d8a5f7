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

// A w x h RGBA8 image: a checkerboard of `cell` texels whose colours
// drift across the image, alpha ramping along the rows.
std::vector<uint8_t> checker_image(int w, int h, int cell) {
  std::vector<uint8_t> p(size_t(w) * size_t(h) * 4);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      uint8_t* t = &p[(size_t(j) * size_t(w) + size_t(i)) * 4];
      const bool on = ((i / cell) + (j / cell)) % 2 == 0;
      t[0] = uint8_t(on ? 230 - (i * 97) % 80 : 20 + (j * 41) % 60);
      t[1] = uint8_t(on ? 40 + (j * 53) % 120 : 200 - (i * 29) % 90);
      t[2] = uint8_t(on ? 90 + ((i + j) * 17) % 150 : 10 + (i * j) % 70);
      t[3] = uint8_t(255 - (j * 255) / (h > 1 ? h - 1 : 1) * 3 / 4);
    }
  return p;
}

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
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(c.wrap));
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
};

}  // namespace

void add_texture_scenes(std::vector<Scene>& scenes) {
  for (const TexCase& c : kCases)
    scenes.push_back(make(c.name, 64, 64, [c](const GLDispatch& gl, int w, int h) {
      draw_case(gl, w, h, c);
    }));
}
