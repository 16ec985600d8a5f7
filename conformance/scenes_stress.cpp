// Hostile input: NaN, Inf, huge and tiny coordinates, w near 0 and negative,
// singular matrices, NaN colours and normals. Both libraries must survive,
// and FixedGL must draw exactly what Mesa draws: denormal w, for example,
// depends on the flush-to-zero mode Mesa draws under.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <limits>

namespace {

using namespace scene;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

void tri(const GLDispatch& gl, const float (*v)[4]) {
  gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) {
    gl.Color3f(float(i == 0), float(i == 1), float(i == 2));
    gl.Vertex4f(v[i][0], v[i][1], v[i][2], v[i][3]);
  }
  gl.End();
}

void hostile_vertices(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  const float cases[][3][4] = {
      {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, kNaN, 0, 1}},
      {{-0.5f, -0.5f, 0, 1}, {kInf, -0.5f, 0, 1}, {0, 0.5f, 0, 1}},
      {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, -kInf, 1}, {0, 0.5f, 0, 1}},
      {{-0.5f, -0.5f, 0, 0}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}},
      {{-0.5f, -0.5f, 0, 1e-30f}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, -1}},
      {{-1e30f, -0.9f, 0, 1}, {1e30f, -0.9f, 0, 1}, {0, 0.9f, 0, 1}},
      {{-0.2f, -0.2f, 0, 1}, {0.2f, -0.2f, 1e30f, 1}, {0, 0.2f, -1e30f, 1}},
      {{1e-30f, 1e-30f, 0, 1}, {2e-30f, 1e-30f, 0, 1}, {1e-30f, 3e-30f, 0, 1}},
      {{-0.5f, -0.5f, 0, -1}, {0.5f, -0.5f, 0, -1}, {0, 0.5f, 0, -1}},
      {{-0.5f, -0.5f, 0, 1e-38f}, {0.5f, -0.5f, 0, 1e-38f}, {0, 0.5f, 0, 1e-38f}},
  };
  for (const auto& c : cases) tri(gl, c);
}

void hostile_state(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.2f, 1.0f);
  // A singular modelview, then a NaN one, with lighting on.
  const GLfloat singular[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLfloat nan_matrix[16] = {kNaN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_NORMALIZE);
  gl.LoadMatrixf(singular);
  const float v[3][4] = {{-0.8f, -0.8f, 0, 1}, {0.8f, -0.8f, 0, 1}, {0, 0.8f, 0, 1}};
  gl.Normal3f(0.0f, 0.0f, 0.0f);  // zero normal, normalized: 0/0
  tri(gl, v);
  gl.LoadMatrixf(nan_matrix);
  tri(gl, v);
  gl.LoadIdentity();
  gl.Normal3f(kNaN, 1.0f, kInf);
  tri(gl, v);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_NORMALIZE);
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(kNaN, kInf, -kInf, 0.5f);
  gl.Vertex2f(-0.3f, -0.3f);
  gl.Vertex2f(0.3f, -0.3f);
  gl.Vertex2f(0.0f, 0.3f);
  gl.End();
  gl.Viewport(0, 0, 1 << 30, 1 << 30);  // clamped to the maximum
  gl.Begin(GL_TRIANGLES);
  gl.Vertex2f(-1.0f, -1.0f);
  gl.Vertex2f(-0.99f, -1.0f);
  gl.Vertex2f(-1.0f, -0.99f);
  gl.End();
  gl.Viewport(0, 0, w, h);
}

}  // namespace

void add_stress_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("stress_hostile_vertices", 64, 64, hostile_vertices));
  scenes.push_back(make("stress_hostile_state", 64, 64, hostile_state));
}
