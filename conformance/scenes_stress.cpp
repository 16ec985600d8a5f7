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

// Non-finite per-fragment state, one part per scene: NaN and infinite
// polygon-offset factors and units, a NaN/Inf blend colour, a NaN alpha
// reference, each on smooth triangles.
void hostile_fragment_state(const GLDispatch& gl, int w, int h, int part) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.2f, 0.2f, 0.5f);
  gl.Enable(GL_DEPTH_TEST);
  const float offsets[][2] = {{nan, 0.0f}, {0.0f, nan}, {inf, 1.0f}, {-inf, 1.0f}, {1.0f, inf}};
  int i = 0;
  auto tri = [&] {
    const float x = -0.9f + 0.3f * float(i++ % 6);
    gl.Begin(GL_TRIANGLES);
    gl.Color4f(1.0f, 0.0f, 0.0f, 0.2f);
    gl.Vertex3f(x, -0.9f, -0.5f);
    gl.Color4f(0.0f, 1.0f, 0.0f, 0.6f);
    gl.Vertex3f(x + 0.5f, 0.9f, 0.7f);
    gl.Color4f(0.0f, 0.0f, 1.0f, 1.0f);
    gl.Vertex3f(x + 0.2f, 0.9f, 0.0f);
    gl.End();
  };
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  for (const auto& o : offsets) {
    gl.PolygonOffset(o[0], o[1]);
    if (part == 0) tri();
  }
  gl.PolygonOffset(0.0f, 0.0f);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.DepthFunc(GL_ALWAYS);
  gl.Enable(GL_BLEND);
  gl.BlendColor(nan, 0.5f, inf, -inf);
  gl.BlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
  if (part == 1) tri();
  gl.BlendFunc(GL_ONE, GL_ZERO);
  gl.BlendColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.Disable(GL_BLEND);
  gl.Enable(GL_ALPHA_TEST);
  gl.AlphaFunc(GL_LESS, nan);
  if (part == 2) tri();
  gl.AlphaFunc(GL_ALWAYS, 0.0f);
  gl.Disable(GL_ALPHA_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

void add_stress_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("stress_hostile_vertices", 64, 64, hostile_vertices));
  scenes.push_back(make("stress_hostile_state", 64, 64, hostile_state));
  const char* const fragment_parts[] = {"stress_hostile_polygon_offset",
                                        "stress_hostile_blend_color",
                                        "stress_hostile_alpha_ref"};
  for (int part = 0; part < 3; ++part)
    scenes.push_back(make(fragment_parts[part], 64, 64, [part](const GLDispatch& gl, int w, int h) {
      hostile_fragment_state(gl, w, h, part);
    }));
}
