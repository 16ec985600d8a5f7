// Display-list scenes: a gears scene in the manner of glxgears (flat-shaded
// quad strips and quads compiled into lists, lit), nested lists, glCallLists
// with a base and every name type, GL_COMPILE_AND_EXECUTE, state and matrix
// commands inside lists, merged strips, and colours set inside and outside
// the list. Mesa draws compiled glBegin/glEnd as merged indexed draws, which
// is what these pin down.
#include "gears.h"
#include "scene.h"
#include "scene_util.h"

#include <cmath>

namespace {

using namespace scene;

// glxgears with its lists compiled, called and deleted in one frame.
void gears(const GLDispatch& gl, int w, int h) {
  gears_state(gl, w, h);
  const GLuint base = gl.GenLists(3);
  compile_gears(gl, base);
  call_gears(gl, base);
  gl.DeleteLists(base, 3);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_NORMALIZE);
  gl.ShadeModel(GL_SMOOTH);
}

// A list of unlit primitives: colours inside glBegin/glEnd, strips that
// merge through degenerate triangles, quads that merge, then a nested list
// that sets state and draws with a colour given outside glBegin/glEnd.
void mixed_lists(const GLDispatch& gl, int w, int h, GLenum mode) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  const GLuint base = gl.GenLists(4);
  gl.NewList(base + 1, GL_COMPILE);  // inner: state + a constant-colour fan
  gl.ShadeModel(GL_FLAT);
  gl.Color3f(0.9f, 0.6f, 0.1f);
  gl.Begin(GL_TRIANGLE_FAN);
  for (int i = 0; i < 7; ++i)
    gl.Vertex2f(0.5f + 0.3f * std::cos(float(i)), 0.5f + 0.3f * std::sin(float(i)));
  gl.End();
  gl.ShadeModel(GL_SMOOTH);
  gl.EndList();
  gl.NewList(base, mode);
  for (int s = 0; s < 3; ++s) {
    gl.Begin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 5 + s; ++i) {
      gl.Color3f(float(i % 2), float(s) / 2.0f, 1.0f - float(i) / 8.0f);
      gl.Vertex2f(-0.9f + 0.15f * float(i), -0.9f + 0.3f * float(s) + 0.2f * float(i % 2));
    }
    gl.End();
  }
  for (int q = 0; q < 4; ++q) {
    gl.Begin(GL_QUADS);
    gl.Color4f(1.0f, 0.0f, float(q) / 4.0f, 1.0f);
    gl.Vertex2f(0.1f + 0.2f * float(q), -0.9f);
    gl.Color4f(0.0f, 1.0f, 0.0f, 1.0f);
    gl.Vertex2f(0.28f + 0.2f * float(q), -0.85f);
    gl.Color4f(0.0f, 0.0f, 1.0f, 1.0f);
    gl.Vertex2f(0.3f + 0.2f * float(q), -0.5f);
    gl.Vertex2f(0.12f + 0.2f * float(q), -0.45f);
    gl.End();
  }
  gl.CallList(base + 1);
  gl.Translatef(-0.2f, 0.1f, 0.0f);
  gl.EndList();
  if (mode == GL_COMPILE) gl.CallList(base);
  gl.LoadIdentity();
  // glCallLists with a base and two name types.
  gl.NewList(base + 3, GL_COMPILE);
  gl.Translatef(0.0f, 0.05f, 0.0f);
  gl.Begin(GL_TRIANGLES);
  gl.Color3ub(40, 200, 90);
  gl.Vertex2f(-0.8f, 0.3f);
  gl.Vertex2f(-0.5f, 0.3f);
  gl.Vertex2f(-0.65f, 0.5f);
  gl.End();
  gl.EndList();
  gl.ListBase(base);
  const GLubyte names_ub[3] = {3, 3, 3};
  gl.CallLists(3, GL_UNSIGNED_BYTE, names_ub);
  const GLshort names_s[2] = {3, 3};
  gl.CallLists(2, GL_SHORT, names_s);
  gl.ListBase(0);
  gl.DeleteLists(base, 4);
  gl.LoadIdentity();
}

// glPushAttrib/glPopAttrib around changes of every kept group, from a
// display list too, with the stack errors shown as coloured cells.
void attrib_stack(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.GetError();
  gl.Enable(GL_DEPTH_TEST);
  gl.Color3f(0.2f, 0.8f, 0.3f);
  auto quad = [&](float x, float y) {
    gl.Begin(GL_QUADS);
    gl.Vertex3f(x, y, 0.0f);
    gl.Vertex3f(x + 0.4f, y, 0.0f);
    gl.Vertex3f(x + 0.4f, y + 0.4f, 0.5f);
    gl.Vertex3f(x, y + 0.4f, 0.5f);
    gl.End();
  };
  gl.PushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT | GL_LIGHTING_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Color3f(1.0f, 0.0f, 0.5f);
  gl.Disable(GL_DEPTH_TEST);
  gl.ShadeModel(GL_FLAT);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Normal3f(0.0f, 0.0f, 1.0f);
  quad(-0.9f, -0.9f);
  gl.PopAttrib();
  quad(-0.4f, -0.9f);  // green again, unlit, depth test back on
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  gl.PushAttrib(GL_VIEWPORT_BIT | GL_TRANSFORM_BIT | GL_POLYGON_BIT);
  gl.Viewport(0, 0, w / 2, h / 2);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_FRONT);
  quad(0.1f, 0.1f);  // culled: counter-clockwise front face
  gl.CullFace(GL_BACK);
  quad(0.1f, 0.5f);
  gl.PopAttrib();
  gl.EndList();
  gl.CallList(list);
  quad(0.4f, -0.4f);  // full viewport, no culling
  gl.DeleteLists(list, 1);
  std::vector<GLenum> errors;
  gl.PopAttrib();
  errors.push_back(gl.GetError());  // underflow
  for (int i = 0; i < 17; ++i) gl.PushAttrib(GL_CURRENT_BIT);
  errors.push_back(gl.GetError());  // overflow on the 17th
  for (int i = 0; i < 16; ++i) gl.PopAttrib();
  gl.PopClientAttrib();
  errors.push_back(gl.GetError());
  gl.Disable(GL_DEPTH_TEST);
  for (size_t k = 0; k < errors.size(); ++k) {
    gl.Color3f(errors[k] == GL_STACK_UNDERFLOW ? 1.0f : 0.2f,
               errors[k] == GL_STACK_OVERFLOW ? 1.0f : 0.2f, errors[k] == GL_NO_ERROR ? 1.0f : 0.2f);
    quad(-0.9f + 0.45f * float(k), 0.55f);
  }
}

// glMaterial between a compiled glBegin and glEnd is per-vertex material
// (piglit's gl-1.0-dlist-materials): a lit strip whose vertices change the
// material, set on every vertex or on a few, flat and smooth; and a second
// call of the list starting from the material the first one left.
void list_vertex_materials(const GLDispatch& gl, int w, int h, GLenum shade, bool every_vertex) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const GLfloat white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
  const GLfloat palette[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2f, 0.4f, 1, 1}};
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, white);
  for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION})
    gl.Materialfv(GL_FRONT_AND_BACK, pname, black);
  gl.ShadeModel(shade);
  const GLenum pnames[] = {GL_DIFFUSE, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_SPECULAR};
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  for (int row = 0; row < 4; ++row) {
    gl.Begin(GL_TRIANGLE_STRIP);
    gl.Normal3f(0.2f, 0.3f, 0.9f);
    for (int i = 0; i < 8; ++i) {
      if (every_vertex || i % 3 == 2) gl.Materialfv(GL_FRONT_AND_BACK, pnames[row], palette[(i / 3) % 3]);
      if (row == 3 && i == 4) gl.Materialf(GL_FRONT, GL_SHININESS, 90.0f);
      gl.Vertex2f(-0.9f + 0.25f * float(i / 2), -0.9f + 0.22f * float(row) + 0.2f * float(i % 2));
    }
    gl.End();
  }
  gl.EndList();
  gl.CallList(list);
  gl.Translatef(0.0f, 0.95f, 0.0f);
  gl.CallList(list);  // starts from the material the first call left current
  gl.DeleteLists(list, 1);
}

}  // namespace

void add_list_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("attrib_stack", 96, 96, attrib_stack));
  scenes.push_back(make("list_gears", 160, 128, gears));
  scenes.push_back(make("list_mixed_compile", 96, 96, [](const GLDispatch& gl, int w, int h) {
    mixed_lists(gl, w, h, GL_COMPILE);
  }));
  scenes.push_back(make("list_mixed_compile_and_execute", 96, 96, [](const GLDispatch& gl, int w, int h) {
    mixed_lists(gl, w, h, GL_COMPILE_AND_EXECUTE);
  }));
  for (GLenum shade : {GL_FLAT, GL_SMOOTH})
    for (bool every_vertex : {false, true}) {
      const std::string name = std::string("list_vertex_materials_") +
                               (shade == GL_FLAT ? "flat" : "smooth") + (every_vertex ? "_every" : "_some");
      scenes.push_back(make(name, 96, 96, [=](const GLDispatch& gl, int w, int h) {
        list_vertex_materials(gl, w, h, shade, every_vertex);
      }));
    }
}
