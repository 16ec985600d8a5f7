#include "scene_util.h"

#include <cmath>
#include <utility>

namespace scene {

Color palette(int i) {
  // Golden-ratio steps through the unit cube; never exactly 0 or 1 so every
  // channel exercises the unorm8 rounding.
  auto fraction = [](double x) { return static_cast<float>(x - static_cast<long>(x)); };
  return Color{0.05f + 0.9f * fraction(0.13 + i * 0.618034),
               0.05f + 0.9f * fraction(0.47 + i * 0.414214),
               0.05f + 0.9f * fraction(0.79 + i * 0.732051),
               0.05f + 0.9f * fraction(0.31 + i * 0.236068)};
}

void setup_ndc(const GLDispatch& gl, int width, int height) {
  gl.Viewport(0, 0, width, height);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

void setup_window_ortho(const GLDispatch& gl, int width, int height) {
  gl.Viewport(0, 0, width, height);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0.0, width, 0.0, height, -1.0, 1.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

void setup_frustum(const GLDispatch& gl, int width, int height, double half_width,
                   double half_height, double near_val, double far_val) {
  gl.Viewport(0, 0, width, height);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-half_width, half_width, -half_height, half_height, near_val, far_val);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

void clear_all(const GLDispatch& gl, float r, float g, float b, float a, double depth,
              int stencil) {
  gl.ClearColor(r, g, b, a);
  gl.ClearDepth(depth);
  gl.ClearStencil(stencil);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void emit_vertices(const GLDispatch& gl, const std::vector<Vertex>& vertices) {
  for (const Vertex& v : vertices) {
    gl.Color4f(v.c.r, v.c.g, v.c.b, v.c.a);
    if (v.w == 1.0f)
      gl.Vertex3f(v.x, v.y, v.z);
    else
      gl.Vertex4f(v.x, v.y, v.z, v.w);
  }
}

void emit(const GLDispatch& gl, GLenum mode, const std::vector<Vertex>& vertices) {
  gl.Begin(mode);
  emit_vertices(gl, vertices);
  gl.End();
}

Scene make(std::string name, int width, int height, SizedDraw draw) {
  Scene s;
  s.name = std::move(name);
  s.width = width;
  s.height = height;
  s.draw = [width, height, draw = std::move(draw)](const GLDispatch& gl) {
    draw(gl, width, height);
  };
  return s;
}

void wavy_quad_strip(const GLDispatch& gl) {
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 10; ++i) {
    const float x = -1.2f + 0.24f * float(i);
    gl.Color3f(1.0f, 0.8f - 0.05f * float(i), 0.6f);
    gl.Vertex3f(x, -1.0f, 0.3f * std::sin(float(i)));
    gl.Vertex3f(x, 1.0f, 0.3f * std::cos(float(i)));
  }
  gl.End();
}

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

}  // namespace scene
