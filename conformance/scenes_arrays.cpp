// Vertex-array scenes: glDrawArrays, glDrawElements (every index type),
// glDrawRangeElements and glArrayElement, with strides, component types and
// sizes, lit and unlit. Array draws reach llvmpipe differently from
// glBegin/glEnd (no vbo batching; indexed draws decompose quads without the
// pass-through rectangle pairs), which these scenes pin down.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace scene;

constexpr float kPi = 3.14159265358979f;

// Interleaved position (3 floats), normal (3 floats), colour (4 ubytes).
struct PackedVertex {
  float pos[3];
  float normal[3];
  uint8_t color[4];
};

// A UV sphere as freeglut draws it: one strip of indices per stack.
struct Sphere {
  std::vector<PackedVertex> vertices;
  std::vector<std::vector<GLushort>> strips;
};

Sphere make_sphere(int slices, int stacks) {
  Sphere s;
  for (int i = 0; i <= stacks; ++i) {
    const float t = kPi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float p = 2.0f * kPi * float(j) / float(slices);
      const float x = std::sin(t) * std::cos(p), y = std::cos(t), z = std::sin(t) * std::sin(p);
      s.vertices.push_back({{x, y, z},
                            {x, y, z},
                            {uint8_t(128 + 127 * x), uint8_t(128 + 127 * y), uint8_t(200 * (i % 2)), 255}});
    }
  }
  for (int i = 0; i < stacks; ++i) {
    std::vector<GLushort> strip;
    for (int j = 0; j <= slices; ++j) {
      strip.push_back(GLushort((i + 1) * (slices + 1) + j));
      strip.push_back(GLushort(i * (slices + 1) + j));
    }
    s.strips.push_back(strip);
  }
  return s;
}

void perspective(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0.0f, 0.0f, -3.0f);
  gl.Rotatef(25.0f, 1.0f, 0.5f, 0.0f);
  gl.Enable(GL_DEPTH_TEST);
}

void bind_sphere(const GLDispatch& gl, const Sphere& s, bool colors) {
  const GLsizei stride = sizeof(PackedVertex);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, stride, s.vertices[0].pos);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.NormalPointer(GL_FLOAT, stride, s.vertices[0].normal);
  if (colors) {
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, stride, s.vertices[0].color);
  }
}

void unbind(const GLDispatch& gl) {
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.DisableClientState(GL_COLOR_ARRAY);
}

void lit_setup(const GLDispatch& gl, bool color_material) {
  const GLfloat dir[4] = {0.4f, 0.8f, 1.0f, 0.0f}, spec[4] = {1, 1, 1, 1};
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  gl.Materialfv(GL_FRONT, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT, GL_SHININESS, 25.0f);
  if (color_material) gl.Enable(GL_COLOR_MATERIAL);
}

void unlit(const GLDispatch& gl) {
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_COLOR_MATERIAL);
}

// freeglut's glutSolidSphere: glDrawElements(GL_TRIANGLE_STRIP, ushort).
void sphere_elements(const GLDispatch& gl, int w, int h, bool lit) {
  static const Sphere s = make_sphere(24, 16);
  perspective(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  if (lit) lit_setup(gl, true);
  bind_sphere(gl, s, true);
  for (const auto& strip : s.strips)
    gl.DrawElements(GL_TRIANGLE_STRIP, GLsizei(strip.size()), GL_UNSIGNED_SHORT, strip.data());
  unbind(gl);
  unlit(gl);
}

// The same grid of smooth quads three ways: glDrawArrays (linear), and
// glDrawElements with ubyte and uint indices (indexed).
void quad_grid(const GLDispatch& gl, int w, int h, int how) {
  std::vector<float> pos;
  std::vector<float> col;
  const int n = 6;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x0 = -0.9f + 0.3f * float(i), y0 = -0.9f + 0.3f * float(j);
      const float xs[4] = {x0, x0 + 0.27f, x0 + 0.3f, x0 - 0.02f};
      const float ys[4] = {y0, y0 + 0.03f, y0 + 0.29f, y0 + 0.26f};
      for (int k = 0; k < 4; ++k) {
        pos.insert(pos.end(), {xs[k], ys[k], 0.1f * float(k)});
        col.insert(col.end(), {float(k == 0), float(k == 1), float(k == 2), 1.0f});
      }
    }
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, pos.data());
  gl.ColorPointer(4, GL_FLOAT, 0, col.data());
  const GLsizei count = GLsizei(pos.size() / 3);
  if (how == 0) {
    gl.DrawArrays(GL_QUADS, 0, count);
  } else if (how == 1) {
    std::vector<GLubyte> idx;
    for (GLsizei i = 0; i < count; ++i) idx.push_back(GLubyte(i));
    gl.DrawElements(GL_QUADS, count, GL_UNSIGNED_BYTE, idx.data());
  } else {
    std::vector<GLuint> idx;
    for (GLsizei i = 0; i < count; ++i) idx.push_back(GLuint(i));
    gl.DrawRangeElements(GL_QUADS, 0, GLuint(count - 1), count, GL_UNSIGNED_INT, idx.data());
  }
  unbind(gl);
}

// Component types and sizes: short 2D positions, double positions, byte and
// short normals (SNORM), ubyte, ushort and uint colours (UNORM), lit.
void types_mix(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  lit_setup(gl, true);
  const GLdouble pos[] = {-1, -1, 0, 1, -1, 0.2, 1, 1, 0, -1, 1, -0.3, 0, 0, 0.8, 0.5, -0.6, 0.1};
  const GLbyte nrm[] = {0, 0, 127, 40, 40, 100, -128, 20, 90, 10, -100, 80, 0, 127, 0, 64, 64, 64};
  const GLushort col[] = {65535, 0, 0, 65535, 0, 65535, 0, 65535, 0, 0, 65535, 65535,
                          40000, 40000, 0, 65535, 1234, 60000, 30000, 65535};
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_DOUBLE, 0, pos);
  gl.NormalPointer(GL_BYTE, 0, nrm);
  gl.ColorPointer(4, GL_UNSIGNED_SHORT, 0, col);
  gl.DrawArrays(GL_TRIANGLE_FAN, 0, 5);
  const GLshort spos[] = {-1, 0, 0, -1, 1, 0, 0, 1};
  const GLuint ucol[] = {4294967295u, 0, 2147483648u, 1000000000u, 3000000000u,
                         123456789u, 77u, 4000000000u, 2500000000u, 16777217u};
  const GLshort snrm[] = {0, 0, 32767, 10000, -20000, 30000, -32768, 0, 16000, 0, 32767, 0};
  gl.VertexPointer(2, GL_SHORT, 0, spos);
  gl.NormalPointer(GL_SHORT, 0, snrm);
  gl.ColorPointer(3, GL_UNSIGNED_INT, 8, ucol);  // stride 8: every other colour word pair
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  unbind(gl);
  unlit(gl);
}

// glArrayElement inside glBegin/glEnd replays through the immediate commands.
void array_element(const GLDispatch& gl, int w, int h) {
  static const Sphere s = make_sphere(12, 8);
  perspective(gl, w, h);
  clear_all(gl, 0.2f, 0.0f, 0.0f, 1.0f);
  lit_setup(gl, true);
  bind_sphere(gl, s, true);
  for (const auto& strip : s.strips) {
    gl.Begin(GL_TRIANGLE_STRIP);
    for (GLushort i : strip) gl.ArrayElement(i);
    gl.End();
  }
  unbind(gl);
  unlit(gl);
}

// Strided positions crossing the near plane, so the pipeline path runs.
void clipped_arrays(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-1, 1, -1, 1, 1, 5);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_all(gl, 0.0f, 0.1f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  struct V {
    float x, y, z, pad;
    float r, g, b;
  };
  const V v[] = {{-2, -1, -0.5f, 0, 1, 0, 0}, {2, -1, -3, 0, 0, 1, 0}, {2, 1, -3, 0, 0, 0, 1},
                 {-2, 1, -0.5f, 0, 1, 1, 0},  {0, 0, -4, 0, 1, 0, 1},  {1, -2, -2, 0, 0, 1, 1}};
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, sizeof(V), &v[0].x);
  gl.ColorPointer(3, GL_FLOAT, sizeof(V), &v[0].r);
  gl.DrawArrays(GL_QUADS, 0, 4);
  const GLubyte idx[] = {0, 1, 2, 3, 4, 5, 3, 1};
  gl.DrawElements(GL_TRIANGLE_FAN, 6, GL_UNSIGNED_BYTE, idx);
  gl.DrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, idx);
  unbind(gl);
}

}  // namespace

void add_array_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("array_sphere_elements_unlit", 96, 96, [](const GLDispatch& gl, int w, int h) {
    sphere_elements(gl, w, h, false);
  }));
  scenes.push_back(make("array_sphere_elements_lit", 96, 96, [](const GLDispatch& gl, int w, int h) {
    sphere_elements(gl, w, h, true);
  }));
  scenes.push_back(make("array_quads_drawarrays", 96, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 0);
  }));
  scenes.push_back(make("array_quads_elements_ubyte", 96, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 1);
  }));
  scenes.push_back(make("array_quads_range_uint", 96, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 2);
  }));
  scenes.push_back(make("array_types_mix", 96, 96, types_mix));
  scenes.push_back(make("array_element_lit", 96, 96, array_element));
  scenes.push_back(make("array_clipped", 96, 96, clipped_arrays));
}
