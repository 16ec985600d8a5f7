// Evaluators: Bezier curves (glMap1, glEvalMesh1, glEvalCoord1, glEvalPoint1)
// with evaluated colours; bicubic and mixed-order surfaces (glMap2,
// glEvalMesh2 in fill, line and point modes) lit with evaluated normals or
// GL_AUTO_NORMAL, rational (four-component) patches, and a mesh from a
// display list.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <vector>

namespace {

using namespace scene;

void curves(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const GLfloat control[5][3] = {
      {-0.9f, -0.8f, 0.0f}, {-0.5f, 0.9f, 0.0f}, {0.1f, -0.9f, 0.0f}, {0.5f, 0.8f, 0.0f}, {0.9f, -0.2f, 0.0f}};
  const GLfloat colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0.5f, 1}, {0.2f, 0.3f, 1, 1}};
  gl.Map1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 5, &control[0][0]);
  gl.Map1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &colors[0][0]);
  gl.Enable(GL_MAP1_VERTEX_3);
  gl.Enable(GL_MAP1_COLOR_4);
  gl.MapGrid1f(40, 0.0f, 1.0f);
  gl.EvalMesh1(GL_LINE, 0, 40);
  gl.Translatef(0.0f, -0.1f, 0.0f);
  gl.PointSize(3.0f);
  gl.EvalMesh1(GL_POINT, 5, 30);
  gl.PointSize(1.0f);
  gl.Disable(GL_MAP1_COLOR_4);  // the current colour again
  gl.Color3f(0.9f, 0.9f, 0.2f);
  gl.Translatef(0.0f, 0.2f, 0.0f);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i <= 25; ++i) gl.EvalCoord1f(float(i) / 25.0f);
  gl.End();
  // A four-component (rational) curve over a domain other than [0, 1].
  const GLdouble rational[4][4] = {
      {-0.8, 0.6, 0, 1}, {-0.2, 1.8, 0, 2}, {0.4, -0.6, 0, 1.5}, {0.8, 0.5, 0, 1}};
  gl.Map1d(GL_MAP1_VERTEX_4, -2.0, 3.0, 4, 4, &rational[0][0]);
  gl.Enable(GL_MAP1_VERTEX_4);
  gl.MapGrid1d(17, -2.0, 3.0);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i <= 17; ++i) gl.EvalPoint1(i);
  gl.End();
  gl.Disable(GL_MAP1_VERTEX_4);
  gl.Disable(GL_MAP1_VERTEX_3);
}

struct SurfaceCase {
  const char* name;
  int uorder, vorder;
  bool rational;     // GL_MAP2_VERTEX_4
  bool auto_normal;  // else an evaluated normal map
  GLenum mode;       // glEvalMesh2's
};

// A wavy patch of uorder x vorder control points, lit by two lights (one
// sided: the mesh's strips face away, and the lit normal is the map's).
void surface(const GLDispatch& gl, int w, int h, const SurfaceCase& c) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 10.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  const GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1.0f}, red[] = {1.0f, 0.3f, 0.2f, 1.0f};
  const GLfloat light1[] = {-1.0f, 1.0f, 0.5f, 0.0f}, blue[] = {0.2f, 0.3f, 1.0f, 1.0f};
  gl.Lightfv(GL_LIGHT1, GL_POSITION, light1);
  gl.Lightfv(GL_LIGHT1, GL_DIFFUSE, blue);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  const int dim = c.rational ? 4 : 3;
  std::vector<GLfloat> points;
  std::vector<GLfloat> normals;
  for (int i = 0; i < c.uorder; ++i)
    for (int j = 0; j < c.vorder; ++j) {
      const float x = -1.0f + 2.0f * float(i) / float(c.uorder - 1);
      const float y = -1.0f + 2.0f * float(j) / float(c.vorder - 1);
      const float z = 0.6f * std::sin(2.1f * x + 0.3f) * std::cos(1.7f * y);
      const float wgt = c.rational ? 1.0f + 0.4f * float((i + j) % 3) : 1.0f;
      points.insert(points.end(), {x * wgt, y * wgt, z * wgt});
      if (c.rational) points.push_back(wgt);
      normals.insert(normals.end(), {0.3f * x, -0.2f * y, 1.0f});
    }
  const GLenum target = c.rational ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3;
  gl.Map2f(target, 0.0f, 1.0f, dim * c.vorder, c.uorder, 0.0f, 1.0f, dim, c.vorder, points.data());
  gl.Enable(target);
  if (c.auto_normal) {
    gl.Enable(GL_AUTO_NORMAL);
  } else {
    gl.Map2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 3 * c.vorder, c.uorder, 0.0f, 1.0f, 3, c.vorder,
             normals.data());
    gl.Enable(GL_MAP2_NORMAL);
  }
  gl.Translatef(0.0f, 0.0f, -3.2f);
  gl.Rotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(20.0f, 0.0f, 0.0f, 1.0f);
  gl.MapGrid2f(14, 0.0f, 1.0f, 11, 0.0f, 1.0f);
  gl.PointSize(2.0f);
  gl.EvalMesh2(c.mode, 0, 14, 0, 11);
  gl.PointSize(1.0f);
  gl.Disable(GL_AUTO_NORMAL);
  gl.Disable(GL_MAP2_NORMAL);
  gl.Disable(target);
}

// Runs `body` directly, or compiles it into a list called twice, the second
// time moved by (shift, shift).
template <class Body>
void direct_or_listed(const GLDispatch& gl, bool in_list, float shift, Body&& body) {
  if (!in_list) return body();
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  body();
  gl.EndList();
  gl.CallList(list);
  gl.Translatef(shift, shift, 0.0f);
  gl.CallList(list);
  gl.DeleteLists(list, 1);
}

// glEvalMesh2 and glEvalCoord2 with the evaluated colour map over a mesh,
// drawn twice: immediately, or compiled into a list and called.
void colour_surface(const GLDispatch& gl, int w, int h, bool in_list) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const GLfloat patch[2][2][3] = {{{-0.9f, -0.9f, 0}, {-0.9f, 0.2f, 0}}, {{0.2f, -0.9f, 0}, {0.3f, 0.3f, 0}}};
  const GLfloat colors[3][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                   {{0, 0, 1, 1}, {1, 1, 0, 1}},
                                   {{0, 1, 1, 1}, {1, 0, 1, 1}}};
  direct_or_listed(gl, in_list, 0.6f, [&] {
    gl.Map2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &patch[0][0][0]);
    gl.Map2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 3, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    gl.Enable(GL_MAP2_VERTEX_3);
    gl.Enable(GL_MAP2_COLOR_4);
    gl.MapGrid2f(7, 0.0f, 1.0f, 5, 0.0f, 1.0f);
    gl.EvalMesh2(GL_FILL, 0, 7, 0, 5);
    gl.Begin(GL_TRIANGLES);
    gl.EvalCoord2f(0.1f, 0.9f);
    gl.EvalCoord2f(0.9f, 0.95f);
    gl.EvalPoint2(3, 4);
    gl.End();
  });
  gl.Disable(GL_MAP2_VERTEX_3);
  gl.Disable(GL_MAP2_COLOR_4);
}

// An evaluated colour under GL_COLOR_MATERIAL: a lit surface whose
// colour map drives the tracked material of each vertex (the vertex
// program's colour input), then a plain strip lit with the material state
// the evaluated vertices left, which Mesa never changes (vbo_exec restores
// its vertex template after each one), and the same once more from a list.
// `stale`: Mesa artefacts FixedGL does not model (measured, not exact):
// after glMaterial outside glBegin/glEnd the evaluated colours reach the
// tracked material state; with a glColor3f before and a normal first
// inside glBegin, the colour enters Mesa's vertex format at the
// evaluation, in a template slot it never initialises, and what the
// template restore leaves there (old template memory) becomes current.
struct ColorMaterialCase {
  const char* name;
  GLenum mode;
  bool in_list, triangle, stale;
};

void colour_material_surface(const GLDispatch& gl, int w, int h, const ColorMaterialCase& c) {
  const bool stale = c.stale;
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, light);
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, white);
  // glMaterial outside glBegin/glEnd puts material attributes in Mesa's
  // immediate vertex format; evaluated vertices then leave their colour in
  // the tracked material state.
  if (stale) gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
  gl.ColorMaterial(GL_FRONT_AND_BACK, c.mode);
  gl.Enable(GL_COLOR_MATERIAL);
  if (stale)
    gl.Color3f(0.2f, 0.3f, 0.4f);
  else
    gl.Color4f(0.2f, 0.3f, 0.4f, 0.8f);
  const GLfloat patch[2][2][3] = {{{-0.9f, -0.9f, 0}, {-0.9f, 0.5f, 0.3f}}, {{0.5f, -0.9f, -0.3f}, {0.6f, 0.6f, 0}}};
  const GLfloat colors[3][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 0.5f}},
                                   {{0, 0, 1, 1}, {1, 1, 0, 1}},
                                   {{0, 1, 1, 0}, {1, 0, 1, 1}}};
  direct_or_listed(gl, c.in_list, 0.05f, [&] {
    gl.Map2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &patch[0][0][0]);
    gl.Map2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 3, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    gl.Enable(GL_MAP2_VERTEX_3);
    gl.Enable(GL_MAP2_COLOR_4);
    gl.Enable(GL_AUTO_NORMAL);
    gl.MapGrid2f(7, 0.0f, 1.0f, 5, 0.0f, 1.0f);
    gl.EvalMesh2(GL_FILL, 0, 7, 0, 5);
    // glEvalCoord and glEvalPoint among plain vertices. Inside a list (Mesa
    // falls back to replaying that glBegin/glEnd through its loopback) the
    // evaluated colours reach the current colour there: not modelled yet.
    if (c.triangle) {
      gl.Begin(GL_TRIANGLES);
      if (stale) gl.Normal3f(0.0f, 0.0f, 1.0f);
      gl.EvalCoord2f(0.1f, 0.9f);
      // Not evaluated: the colour from before. Its normal is given, as the
      // automatic normal entered Mesa's format in a slot never initialised.
      if (!stale) gl.Normal3f(0.3f, 0.2f, 1.0f);
      gl.Vertex2f(0.9f, 0.95f);
      gl.EvalPoint2(3, 4);
      gl.End();
    }
    gl.Disable(GL_AUTO_NORMAL);
    gl.Disable(GL_MAP2_VERTEX_3);
    gl.Disable(GL_MAP2_COLOR_4);
    gl.Begin(GL_TRIANGLE_STRIP);
    gl.Normal3f(0.0f, 0.0f, 1.0f);
    gl.Vertex2f(0.65f, -0.9f);
    gl.Vertex2f(0.65f, 0.3f);
    gl.Vertex2f(0.95f, -0.9f);
    gl.Vertex2f(0.95f, 0.3f);
    gl.End();
  });
  gl.Disable(GL_COLOR_MATERIAL);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
}

}  // namespace

void add_eval_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("eval_curves", 96, 96, curves));
  static const SurfaceCase kSurfaces[] = {
      {"eval_bicubic_auto_normal", 4, 4, false, true, GL_FILL},
      {"eval_bicubic_normal_map", 4, 4, false, false, GL_FILL},
      {"eval_rational_auto_normal", 4, 4, true, true, GL_FILL},
      {"eval_orders_2x5_auto_normal", 2, 5, false, true, GL_FILL},
      {"eval_orders_6x2_auto_normal", 6, 2, false, true, GL_FILL},
      {"eval_orders_3x6_auto_normal", 3, 6, false, true, GL_FILL},
      {"eval_orders_7x4_rational", 7, 4, true, true, GL_FILL},
      {"eval_orders_2x2_lines", 2, 2, false, true, GL_LINE},
      {"eval_orders_5x5_points", 5, 5, false, true, GL_POINT},
  };
  for (const SurfaceCase& c : kSurfaces)
    scenes.push_back(make(c.name, 96, 96, [c](const GLDispatch& gl, int w, int h) {
      surface(gl, w, h, c);
    }));
  static const ColorMaterialCase kColorMaterial[] = {
      {"eval_colour_material_ambient_diffuse", GL_AMBIENT_AND_DIFFUSE, false, true, false},
      {"eval_colour_material_diffuse", GL_DIFFUSE, false, true, false},
      {"eval_colour_material_specular", GL_SPECULAR, false, true, false},
      {"eval_colour_material_emission", GL_EMISSION, false, true, false},
      {"eval_colour_material_list", GL_AMBIENT_AND_DIFFUSE, true, false, false},
      {"eval_colour_material_list_eval_coord", GL_AMBIENT_AND_DIFFUSE, true, true, false},
      {"eval_colour_material_stale_template", GL_AMBIENT_AND_DIFFUSE, false, true, true},
  };
  for (const ColorMaterialCase& c : kColorMaterial) {
    Scene scene = make(c.name, 96, 96, [c](const GLDispatch& gl, int w, int h) {
      colour_material_surface(gl, w, h, c);
    });
    scene.exact = !c.stale && !(c.in_list && c.triangle);  // the measured gaps
    scenes.push_back(std::move(scene));
  }
  for (bool in_list : {false, true})
    scenes.push_back(make(in_list ? "eval_colour_surface_list" : "eval_colour_surface", 96, 96,
                          [in_list](const GLDispatch& gl, int w, int h) {
                            colour_surface(gl, w, h, in_list);
                          }));
}
