#include "gears.h"

#include "scene_util.h"

#include <cmath>

namespace scene {

namespace {

constexpr float kPi = 3.14159265358979f;

// One gear: front and back faces, teeth, outward faces and the inner hole.
void gear(const GLDispatch& gl, float inner, float outer, float width, int teeth, float depth) {
  const float r0 = inner, r1 = outer - depth / 2.0f, r2 = outer + depth / 2.0f;
  const float da = 2.0f * kPi / float(teeth) / 4.0f;
  gl.ShadeModel(GL_FLAT);
  gl.Normal3f(0.0f, 0.0f, 1.0f);
  for (float side : {1.0f, -1.0f}) {  // front then back face
    const float z = side * width * 0.5f;
    gl.Normal3f(0.0f, 0.0f, side);
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= teeth; ++i) {
      const float a = float(i) * 2.0f * kPi / float(teeth);
      gl.Vertex3f(r0 * std::cos(a), r0 * std::sin(a), z);
      gl.Vertex3f(r1 * std::cos(a), r1 * std::sin(a), z);
      if (i < teeth) {
        gl.Vertex3f(r0 * std::cos(a), r0 * std::sin(a), z);
        gl.Vertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), z);
      }
    }
    gl.End();
    gl.Begin(GL_QUADS);
    for (int i = 0; i < teeth; ++i) {
      const float a = float(i) * 2.0f * kPi / float(teeth);
      gl.Vertex3f(r1 * std::cos(a), r1 * std::sin(a), z);
      gl.Vertex3f(r2 * std::cos(a + da), r2 * std::sin(a + da), z);
      gl.Vertex3f(r2 * std::cos(a + 2 * da), r2 * std::sin(a + 2 * da), z);
      gl.Vertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), z);
    }
    gl.End();
  }
  // Outward faces of the teeth.
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i < teeth; ++i) {
    const float a = float(i) * 2.0f * kPi / float(teeth);
    const float angles[4] = {a, a + da, a + 2 * da, a + 3 * da};
    const float radii[4] = {r1, r2, r2, r1};
    for (int k = 0; k < 4; ++k) {
      const float c = std::cos(angles[k]), s = std::sin(angles[k]);
      gl.Normal3f(c, s, 0.0f);
      gl.Vertex3f(radii[k] * c, radii[k] * s, width * 0.5f);
      gl.Vertex3f(radii[k] * c, radii[k] * s, -width * 0.5f);
    }
  }
  gl.Vertex3f(r1, 0.0f, width * 0.5f);
  gl.Vertex3f(r1, 0.0f, -width * 0.5f);
  gl.End();
  // Inside of the hole, smooth.
  gl.ShadeModel(GL_SMOOTH);
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= teeth; ++i) {
    const float a = float(i) * 2.0f * kPi / float(teeth);
    gl.Normal3f(-std::cos(a), -std::sin(a), 0.0f);
    gl.Vertex3f(r0 * std::cos(a), r0 * std::sin(a), -width * 0.5f);
    gl.Vertex3f(r0 * std::cos(a), r0 * std::sin(a), width * 0.5f);
  }
  gl.End();
}

}  // namespace

void gears_state(const GLDispatch& gl, int w, int h) {
  static const GLfloat pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  const double aspect = double(h) / double(w);
  gl.Frustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0.0f, 0.0f, -40.0f);
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  gl.Enable(GL_CULL_FACE);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_NORMALIZE);
}

void compile_gears(const GLDispatch& gl, GLuint base) {
  static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f}, green[4] = {0.0f, 0.8f, 0.2f, 1.0f},
                       blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
  const GLfloat* colors[3] = {red, green, blue};
  const float params[3][5] = {{1.0f, 4.0f, 1.0f, 20, 0.7f}, {0.5f, 2.0f, 2.0f, 10, 0.7f},
                              {1.3f, 2.0f, 0.5f, 10, 0.7f}};
  for (int g = 0; g < 3; ++g) {
    gl.NewList(base + GLuint(g), GL_COMPILE);
    gl.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[g]);
    gear(gl, params[g][0], params[g][1], params[g][2], int(params[g][3]), params[g][4]);
    gl.EndList();
  }
}

void call_gears(const GLDispatch& gl, GLuint base) {
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.PushMatrix();
  gl.Rotatef(20.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(30.0f, 0.0f, 1.0f, 0.0f);
  const float place[3][3] = {{-3.0f, -2.0f, 0.0f}, {3.1f, -2.0f, 0.0f}, {-3.1f, 4.2f, 0.0f}};
  const float spin[3] = {17.0f, -2.0f * 17.0f - 9.0f, -2.0f * 17.0f - 25.0f};
  for (int g = 0; g < 3; ++g) {
    gl.PushMatrix();
    gl.Translatef(place[g][0], place[g][1], place[g][2]);
    gl.Rotatef(spin[g], 0.0f, 0.0f, 1.0f);
    gl.CallList(base + GLuint(g));
    gl.PopMatrix();
  }
  gl.PopMatrix();
}

}  // namespace scene
