// glPolygonMode: outlines and vertices of every polygon primitive, front and
// back modes apart, edge flags (immediate and arrays), clipping by the
// frustum and by user planes, polygon offset for each mode, flat shading,
// two-sided lighting, wide lines and large points.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <vector>

namespace {

using namespace scene;

void perspective(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.6, 0.45, 1.0, 20.0);
}

// One of each polygon primitive, some of each winding, in a row.
void primitives(const GLDispatch& gl) {
  auto color = [&](int i) {
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
  };
  gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 6; ++i) {
    color(i);
    const float x = -0.95f + 0.1f * float(i / 3) * 3.0f;
    gl.Vertex2f(x + (i % 3 == 1 ? 0.25f : 0.0f), -0.9f + (i % 3 == 2 ? 0.3f : 0.0f) + (i >= 3 ? 0.05f : 0.0f));
  }
  gl.End();
  gl.Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 8; ++i) {
    color(i + 3);
    gl.Vertex2f(-0.3f + 0.12f * float(i / 2), -0.9f + 0.35f * float(i % 2));
  }
  gl.End();
  gl.Begin(GL_TRIANGLE_FAN);
  color(9);
  gl.Vertex2f(0.6f, -0.6f);
  for (int i = 0; i <= 6; ++i) {
    color(10 + i);
    const float a = float(i) * 0.9f;
    gl.Vertex2f(0.6f + 0.3f * std::cos(a), -0.6f + 0.3f * std::sin(a));
  }
  gl.End();
  gl.Begin(GL_QUADS);
  for (int q = 0; q < 3; ++q) {
    const float x = -0.9f + 0.3f * float(q), y = -0.1f;
    const float s = q == 1 ? -1.0f : 1.0f;  // the middle one winds the other way
    color(q * 4);
    gl.Vertex2f(x, y);
    color(q * 4 + 1);
    gl.Vertex2f(x + 0.25f * (s > 0 ? 1.0f : 0.0f), y + 0.25f * (s > 0 ? 0.0f : 1.0f));
    color(q * 4 + 2);
    gl.Vertex2f(x + 0.25f, y + 0.28f);
    color(q * 4 + 3);
    gl.Vertex2f(x + 0.25f * (s > 0 ? 0.0f : 1.0f), y + 0.25f * (s > 0 ? 1.0f : 0.0f));
  }
  gl.End();
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i < 10; ++i) {
    color(i + 20);
    gl.Vertex2f(0.05f + 0.1f * float(i / 2), -0.1f + 0.3f * float(i % 2) + 0.04f * float(i / 2));
  }
  gl.End();
  gl.Begin(GL_POLYGON);
  for (int i = 0; i < 7; ++i) {
    color(i + 30);
    const float a = float(i) * 0.8975979f;
    gl.Vertex2f(-0.5f + 0.35f * std::cos(a), 0.6f + 0.3f * std::sin(a));
  }
  gl.End();
  gl.Begin(GL_POLYGON);  // clockwise
  for (int i = 0; i < 5; ++i) {
    color(i + 40);
    const float a = -float(i) * 1.2566371f;
    gl.Vertex2f(0.45f + 0.3f * std::cos(a), 0.6f + 0.3f * std::sin(a));
  }
  gl.End();
}

void modes(const GLDispatch& gl, int w, int h, GLenum front, GLenum back, GLenum shade,
           float line_width, float point_size, bool cull) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.ShadeModel(shade);
  gl.LineWidth(line_width);
  gl.PointSize(point_size);
  if (cull) {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
  }
  gl.PolygonMode(GL_FRONT, front);
  gl.PolygonMode(GL_BACK, back);
  primitives(gl);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.Disable(GL_CULL_FACE);
  gl.LineWidth(1.0f);
  gl.PointSize(1.0f);
  gl.ShadeModel(GL_SMOOTH);
}

// Edge flags: glEdgeFlag inside glBegin/glEnd (7 reads as "not 1", so it
// hides the edge too), and an edge flag array through glDrawElements.
void edge_flags(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.Begin(GL_POLYGON);
  for (int i = 0; i < 8; ++i) {
    gl.EdgeFlag(GLboolean(i % 3 != 0));
    gl.Color3f(1.0f, float(i) / 8.0f, 0.3f);
    const float a = float(i) * 0.785398f;
    gl.Vertex2f(-0.5f + 0.4f * std::cos(a), 0.4f + 0.4f * std::sin(a));
  }
  gl.End();
  gl.EdgeFlag(GL_TRUE);
  gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 9; ++i) {
    gl.EdgeFlag(i == 4 ? GLboolean(7) : GLboolean(i % 2));
    gl.Color3f(0.3f, 1.0f, float(i) / 9.0f);
    gl.Vertex2f(0.1f + 0.28f * float(i / 3) + (i % 3 == 1 ? 0.2f : 0.0f),
                0.1f + (i % 3 == 2 ? 0.5f : 0.0f));
  }
  gl.End();
  gl.EdgeFlag(GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  gl.PointSize(3.0f);
  const GLfloat pos[] = {-0.9f, -0.9f, -0.1f, -0.9f, -0.1f, -0.2f, -0.9f, -0.2f,
                         0.1f,  -0.9f, 0.9f,  -0.9f, 0.9f,  -0.2f, 0.1f,  -0.2f};
  const GLboolean flags[] = {1, 0, 1, 1, 0, 1, 1, 0};
  const GLushort idx[] = {0, 1, 2, 3, 4, 5, 6, 7};
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_EDGE_FLAG_ARRAY);
  gl.VertexPointer(2, GL_FLOAT, 0, pos);
  gl.EdgeFlagPointer(0, flags);
  gl.Color3f(0.4f, 0.6f, 1.0f);
  gl.DrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, idx);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.DrawArrays(GL_QUADS, 0, 8);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_EDGE_FLAG_ARRAY);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.PointSize(1.0f);
}

// Outlines cut by the frustum (no edge drawn along it) and by a user plane
// (an edge drawn along it), in perspective.
void clipped(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.15f, 1.0f);
  const GLdouble plane[4] = {1.0, 0.4, 0.0, 0.8};
  gl.ClipPlane(GL_CLIP_PLANE0, plane);
  gl.Enable(GL_CLIP_PLANE0);
  gl.PolygonMode(GL_FRONT, GL_LINE);
  gl.PolygonMode(GL_BACK, GL_POINT);
  gl.PointSize(2.0f);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(-50.0f, 1.0f, 0.2f, 0.0f);
  for (int j = 0; j < 6; ++j) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; ++i) {
      for (int e = 0; e < 2; ++e) {
        const float x = -3.0f + 6.0f * float(i) / 8.0f, y = -3.0f + 6.0f * float(j + e) / 6.0f;
        gl.Color3f(0.5f + 0.5f * std::sin(x), 0.5f + 0.5f * std::cos(y), 0.8f);
        gl.Vertex3f(x, y, 0.4f * std::sin(x * y));
      }
    }
    gl.End();
  }
  gl.Disable(GL_CLIP_PLANE0);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.PointSize(1.0f);
}

// Hidden-line drawing (fill with offset, then outlines), offset of lines and
// points themselves, and a draw whose first triangle's facing decides the
// offset of all of it (offset_first_tri).
void offsets(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Translatef(-0.8f, 0.0f, -5.0f);
  gl.Rotatef(35.0f, 1.0f, 1.0f, 0.0f);
  auto sphere_band = [&](float r) {
    for (int j = 0; j < 4; ++j) {
      gl.Begin(GL_QUAD_STRIP);
      for (int i = 0; i <= 12; ++i) {
        for (int e = 0; e < 2; ++e) {
          const float t = float(i) * 0.5235988f, p = -0.8f + 0.4f * float(j + e);
          gl.Vertex3f(r * std::cos(p) * std::cos(t), r * std::sin(p), r * std::cos(p) * std::sin(t));
        }
      }
      gl.End();
    }
  };
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(1.0f, 1.0f);
  gl.Color3f(0.2f, 0.3f, 0.5f);
  sphere_band(1.0f);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.Color3f(1.0f, 1.0f, 0.4f);
  sphere_band(1.0f);
  // Lines offset towards the eye, points away, over a filled twin.
  gl.LoadIdentity();
  gl.Translatef(0.9f, 0.0f, -5.0f);
  gl.Rotatef(-25.0f, 1.0f, 1.0f, 0.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.Color3f(0.5f, 0.2f, 0.2f);
  sphere_band(0.9f);
  gl.Enable(GL_POLYGON_OFFSET_LINE);
  gl.PolygonOffset(-2.0f, -4.0f);
  gl.PolygonMode(GL_FRONT, GL_LINE);
  gl.PolygonMode(GL_BACK, GL_POINT);  // the first triangle's facing picks one rule
  gl.Color3f(0.3f, 1.0f, 0.3f);
  sphere_band(0.9f);
  gl.Disable(GL_POLYGON_OFFSET_LINE);
  gl.Enable(GL_POLYGON_OFFSET_POINT);
  gl.PolygonOffset(0.0f, 8.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  gl.PointSize(2.0f);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  sphere_band(0.9f);
  gl.Disable(GL_POLYGON_OFFSET_POINT);
  gl.PolygonOffset(0.0f, 0.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.PointSize(1.0f);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

// Two-sided lighting in line mode, flat shaded: the outline takes each
// triangle's provoking colour, front or back.
void lit_two_sided(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  const float back[] = {0.9f, 0.2f, 0.1f, 1.0f};
  gl.Materialfv(GL_BACK, GL_DIFFUSE, back);
  gl.ShadeModel(GL_FLAT);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(70.0f, 0.0f, 1.0f, 0.2f);
  gl.Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 16; ++i) {
    const float x = -2.0f + 0.25f * float(i), y = (i % 2) ? 0.8f : -0.8f;
    gl.Normal3f(std::sin(x), 0.2f, std::cos(x));
    gl.Vertex3f(x, y, 0.3f * std::cos(x * 2.0f));
  }
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.ShadeModel(GL_SMOOTH);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
}

// GL_POLYGON_STIPPLE: a pattern over filled primitives in a window whose
// height is not a multiple of 32 (the pattern is anchored at GL's bottom
// row), killed fragments writing no depth, lines and points not stippled,
// and polygon-mode outlines after a filled triangle of the same draw (the
// pstipple stage's shader is bound by then).
void polygon_stipple(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  GLubyte pattern[128];
  for (int row = 0; row < 32; ++row)
    for (int b = 0; b < 4; ++b)
      pattern[row * 4 + b] = GLubyte(((row / 4 + b) % 2 ? 0xf0 : 0x0f) ^ (row % 3 ? 0x00 : 0x81));
  gl.PolygonStipple(pattern);
  gl.Enable(GL_POLYGON_STIPPLE);
  gl.Enable(GL_DEPTH_TEST);
  primitives(gl);
  // Behind the stippled ones: shows through where they were killed.
  gl.Disable(GL_POLYGON_STIPPLE);
  gl.Begin(GL_QUADS);
  gl.Color3f(0.25f, 0.25f, 0.6f);
  gl.Vertex3f(-1.0f, -1.0f, 0.5f);
  gl.Vertex3f(1.0f, -1.0f, 0.5f);
  gl.Vertex3f(1.0f, 1.0f, 0.5f);
  gl.Vertex3f(-1.0f, 1.0f, 0.5f);
  gl.End();
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_POLYGON_STIPPLE);
  gl.Begin(GL_LINES);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.Vertex2f(-0.95f, 0.95f);
  gl.Vertex2f(0.95f, 0.9f);
  gl.End();
  gl.PolygonMode(GL_FRONT, GL_FILL);
  gl.PolygonMode(GL_BACK, GL_LINE);
  gl.Begin(GL_TRIANGLE_STRIP);  // alternating facing: fills and outlines
  for (int i = 0; i < 10; ++i) {
    gl.Color3f(1.0f, float(i) / 10.0f, 0.2f);
    gl.Vertex2f(-0.9f + 0.2f * float(i), (i % 2) ? 0.8f : 0.35f + 0.02f * float(i));
  }
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.Disable(GL_POLYGON_STIPPLE);
}

}  // namespace

void add_polygon_mode_scenes(std::vector<Scene>& scenes) {
  struct Case {
    const char* name;
    GLenum front, back, shade;
    float width, size;
    bool cull;
  };
  const Case cases[] = {
      {"polygon_mode_line", GL_LINE, GL_LINE, GL_SMOOTH, 1.0f, 1.0f, false},
      {"polygon_mode_point", GL_POINT, GL_POINT, GL_SMOOTH, 1.0f, 1.0f, false},
      {"polygon_mode_line_point_flat", GL_LINE, GL_POINT, GL_FLAT, 1.0f, 3.0f, false},
      {"polygon_mode_fill_line_culled", GL_FILL, GL_LINE, GL_SMOOTH, 1.0f, 1.0f, true},
      {"polygon_mode_point_fill_wide", GL_POINT, GL_FILL, GL_SMOOTH, 3.0f, 5.0f, false},
      {"polygon_mode_line_wide_flat", GL_LINE, GL_LINE, GL_FLAT, 4.0f, 1.0f, false},
  };
  for (const Case& c : cases)
    scenes.push_back(make(c.name, 128, 96, [c](const GLDispatch& gl, int w, int h) {
      modes(gl, w, h, c.front, c.back, c.shade, c.width, c.size, c.cull);
    }));
  scenes.push_back(make("polygon_mode_edge_flags", 96, 96, edge_flags));
  scenes.push_back(make("polygon_mode_clipped", 128, 96, clipped));
  scenes.push_back(make("polygon_mode_offsets", 128, 96, offsets));
  scenes.push_back(make("polygon_mode_lit_two_sided", 128, 96, lit_two_sided));
  scenes.push_back(make("polygon_stipple", 128, 97, polygon_stipple));
  scenes.push_back(make("polygon_stipple_tall", 61, 133, polygon_stipple));
}
