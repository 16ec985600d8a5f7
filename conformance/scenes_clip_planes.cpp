// User clip planes (glClipPlane): planes given under different modelviews,
// all eight at once, a projection change after the plane was given, lines,
// points and the raster position against them, hostile equations.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <limits>

namespace {

using namespace scene;

void perspective(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.6, 0.45, 1.0, 20.0);
}

// A wavy smooth-shaded grid of quads in front of the eye.
void grid(const GLDispatch& gl, int n, float z) {
  for (int j = 0; j < n; ++j) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; ++i) {
      for (int e = 0; e < 2; ++e) {
        const float x = -2.0f + 4.0f * float(i) / float(n);
        const float y = -1.5f + 3.0f * float(j + e) / float(n);
        gl.Color3f(0.5f + 0.5f * std::sin(3.0f * x), 0.5f + 0.5f * std::cos(2.0f * y),
                   float((i + j) % 3) * 0.5f);
        gl.Vertex3f(x, y, z + 0.3f * std::sin(x * y));
      }
    }
    gl.End();
  }
}

void disable_planes(const GLDispatch& gl) {
  for (int i = 0; i < 8; ++i) gl.Disable(GL_CLIP_PLANE0 + GLenum(i));
}

// Three planes, each given under its own modelview, cutting a grid.
void planes_under_transforms(const GLDispatch& gl, int w, int h, GLenum shade) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.1f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.ShadeModel(shade);
  const GLdouble diagonal[4] = {1.0, 1.0, 0.0, 0.3};
  gl.ClipPlane(GL_CLIP_PLANE0, diagonal);
  gl.PushMatrix();
  gl.Rotatef(40.0f, 0.0f, 0.0f, 1.0f);
  gl.Translatef(0.2f, 0.0f, -6.0f);
  const GLdouble slanted[4] = {-1.0, 0.2, 0.1, 0.5};
  gl.ClipPlane(GL_CLIP_PLANE1, slanted);
  gl.PopMatrix();
  gl.Translatef(0.0f, 0.0f, -1.0f);
  const GLdouble depth_cut[4] = {0.0, 0.0, 1.0, 5.4};  // eye z > -4.4 after the translate
  gl.ClipPlane(GL_CLIP_PLANE3, depth_cut);
  gl.LoadIdentity();
  gl.Enable(GL_CLIP_PLANE0);
  gl.Enable(GL_CLIP_PLANE1);
  gl.Enable(GL_CLIP_PLANE3);
  gl.Translatef(0.0f, 0.0f, -5.0f);
  gl.Rotatef(-30.0f, 1.0f, 0.0f, 0.0f);
  grid(gl, 12, 0.0f);
  disable_planes(gl);
  gl.ShadeModel(GL_SMOOTH);
  gl.Disable(GL_DEPTH_TEST);
}

// Eight planes around the view axis leave an octagon; a plane given before
// the projection changes follows the new projection.
void all_planes(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.2f, 0.2f, 0.2f, 1.0f);
  for (int i = 0; i < 8; ++i) {
    const double a = double(i) * 0.7853981633974483;
    const GLdouble eq[4] = {-std::cos(a), -std::sin(a), -0.25, 0.0};
    gl.ClipPlane(GL_CLIP_PLANE0 + GLenum(i), eq);
    gl.Enable(GL_CLIP_PLANE0 + GLenum(i));
  }
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Translatef(0.1f, -0.05f, -4.0f);
  grid(gl, 10, 0.0f);
  disable_planes(gl);
}

// Lines and points against user planes; the raster position too.
void lines_points_raster(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const GLdouble left[4] = {1.0, 0.3, 0.0, 0.2};
  const GLdouble top[4] = {0.2, -1.0, 0.0, 0.5};
  gl.ClipPlane(GL_CLIP_PLANE2, left);
  gl.ClipPlane(GL_CLIP_PLANE5, top);
  gl.Enable(GL_CLIP_PLANE2);
  gl.Enable(GL_CLIP_PLANE5);
  gl.Begin(GL_LINES);
  for (int i = 0; i < 40; ++i) {
    const float a = float(i) * 0.157f;
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Vertex2f(0.9f * std::cos(a), 0.9f * std::sin(a));
    gl.Color3f(1.0f, 1.0f, 1.0f);
    gl.Vertex2f(-0.9f * std::cos(a * 1.3f), -0.9f * std::sin(a * 1.7f));
  }
  gl.End();
  gl.PointSize(3.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 100; ++i)
    gl.Vertex2f(-0.95f + 0.019f * float(i), 0.6f * std::sin(float(i) * 0.3f));
  gl.End();
  gl.PointSize(1.0f);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLubyte box[8] = {0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff};
  for (int i = 0; i < 10; ++i) {
    gl.Color3f(1.0f, 1.0f, 0.0f);
    gl.RasterPos2f(-0.9f + 0.2f * float(i), -0.9f + 0.19f * float(i));
    gl.Bitmap(8, 8, 0, 0, 0, 0, box);
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  disable_planes(gl);
}

// NaN, infinite and huge plane equations, and a zero plane.
void hostile_planes(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.1f, 0.0f, 1.0f);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const GLdouble planes[5][4] = {{nan, 0, 0, 1}, {0, inf, 0, 1}, {1e30, 1e30, 0, 1e-30},
                                 {0, 0, 0, 0}, {1e-38, -1e-38, 1e-38, 1e-45}};
  gl.Translatef(0.0f, 0.0f, -5.0f);
  for (int i = 0; i < 5; ++i) {
    gl.ClipPlane(GL_CLIP_PLANE0, planes[i]);
    gl.Enable(GL_CLIP_PLANE0);
    gl.PushMatrix();
    gl.Translatef(-1.6f + 0.8f * float(i), 0.0f, 0.0f);
    gl.Scalef(0.15f, 0.6f, 1.0f);
    grid(gl, 3, 0.0f);
    gl.PopMatrix();
  }
  disable_planes(gl);
}

}  // namespace

void add_clip_plane_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("clip_planes_transforms_smooth", 128, 96,
                        [](const GLDispatch& gl, int w, int h) {
                          planes_under_transforms(gl, w, h, GL_SMOOTH);
                        }));
  scenes.push_back(make("clip_planes_transforms_flat", 128, 96,
                        [](const GLDispatch& gl, int w, int h) {
                          planes_under_transforms(gl, w, h, GL_FLAT);
                        }));
  scenes.push_back(make("clip_planes_all_eight", 96, 96, all_planes));
  scenes.push_back(make("clip_planes_lines_points_raster", 96, 96, lines_points_raster));
  scenes.push_back(make("clip_planes_hostile", 128, 64, hostile_planes));
}
