// Per-vertex attributes inside compiled glBegin/glEnd: secondary colours
// (GL_COLOR_SUM, and separate specular beside them), fog coordinates
// (GL_FOG_COORD_SRC = GL_FOG_COORD) and edge flags (glPolygonMode), which
// Mesa's vbo_save keeps per vertex in the list's vertex nodes. Each scene
// is drawn from a list compiled with GL_COMPILE and called with other
// current values than at compile time (what the list did not give comes
// from the current state), then again after the first call left its last
// values current; a few run GL_COMPILE_AND_EXECUTE.
#include "scene.h"
#include "scene_util.h"

#include <cmath>

namespace {

using namespace scene;

// Compiles `body` into a list and calls it twice, the second time after an
// immediate-mode strip that shows which values the first call left current.
template <class Body>
void compiled(const GLDispatch& gl, Body&& body, GLenum mode = GL_COMPILE) {
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, mode);
  body();
  gl.EndList();
  if (mode == GL_COMPILE) gl.CallList(list);
  gl.Begin(GL_TRIANGLE_STRIP);  // current secondary colour, fog coordinate, edge flag
  gl.Color3f(0.3f, 0.3f, 0.3f);
  gl.Vertex2f(-1.0f, 0.85f);
  gl.Vertex2f(-1.0f, 1.0f);
  gl.Vertex2f(1.0f, 0.85f);
  gl.Vertex2f(1.0f, 1.0f);
  gl.End();
  gl.Translatef(0.03f, -0.02f, 0.0f);
  gl.CallList(list);
  gl.LoadIdentity();
  gl.DeleteLists(list, 1);
}

// A fan whose secondary colours run round it (`every` = 1: at every
// vertex; 3: at every third, the others keeping the last value).
void secondary_fan(const GLDispatch& gl, float cx, float cy, float r, int every) {
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(0.2f, 0.2f, 0.2f);
  gl.SecondaryColor3f(0.0f, 0.1f, 0.0f);
  gl.Vertex2f(cx, cy);
  for (int i = 0; i <= 12; ++i) {
    const float a = 0.5236f * float(i);
    gl.Color3f(0.3f + 0.3f * std::cos(a), 0.1f, 0.4f);
    if (i % every == 0) gl.SecondaryColor3f(0.6f + 0.5f * std::sin(a), 0.05f * float(i), 0.3f);
    gl.Vertex2f(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  gl.End();
}

// A quad strip across the window at height y with no attribute but colour.
void plain_strip(const GLDispatch& gl, float y) {
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 6; ++i) {
    gl.Color3f(0.1f * float(i), 0.4f, 0.2f);
    gl.Vertex2f(-0.95f + 0.3f * float(i), y);
    gl.Vertex2f(-0.95f + 0.3f * float(i), y + 0.2f);
  }
  gl.End();
}

void secondary_colors(const GLDispatch& gl, int w, int h, GLenum shade, GLenum mode) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.05f, 0.05f, 0.1f, 1.0f);
  gl.ShadeModel(shade);
  gl.Enable(GL_COLOR_SUM);
  gl.SecondaryColor3f(0.5f, 1.5f, -0.25f);  // current, out of range: clamped where used
  compiled(gl, [&] {
    secondary_fan(gl, -0.45f, 0.0f, 0.5f, 1);
    secondary_fan(gl, 0.5f, 0.4f, 0.35f, 3);  // same node, same format
    plain_strip(gl, -0.6f);  // still in the node: the last secondary colour
    gl.ShadeModel(shade);    // a command: the node ends, its format too
    plain_strip(gl, -0.9f);  // the current secondary colour (the node's last)
    gl.SecondaryColor3f(0.0f, 0.0f, 0.9f);  // outside glBegin/glEnd: a command
    gl.Begin(GL_LINES);
    for (int i = 0; i < 6; ++i) {
      gl.Color3f(0.1f * float(i), 0.2f, 0.1f);
      if (i % 2) gl.SecondaryColor3f(0.8f, 0.1f * float(i), 0.0f);
      gl.Vertex2f(0.2f + 0.12f * float(i), -0.2f);
      gl.Vertex2f(0.3f + 0.12f * float(i), -0.5f);
    }
    gl.End();
  }, mode);
  gl.Disable(GL_COLOR_SUM);
  gl.ShadeModel(GL_SMOOTH);
  gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
}

// Lit with separate specular (the lit secondary colour; the list's own
// secondary colours are not used then), and unlit with GL_COLOR_SUM.
void separate_specular(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float spec[] = {1.0f, 0.8f, 0.6f, 1.0f};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_COLOR_MATERIAL);
  gl.Enable(GL_COLOR_SUM);
  compiled(gl, [&] {
    gl.Enable(GL_LIGHTING);
    gl.Begin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 10; ++i) {
      const float a = -1.2f + 0.24f * float(i);
      gl.Color3f(0.2f + 0.06f * float(i), 0.3f, 0.5f);
      gl.SecondaryColor3f(0.9f, 0.0f, 0.05f * float(i));
      gl.Normal3f(std::sin(a), 0.2f, std::cos(a));
      gl.Vertex2f(-0.9f + 0.18f * float(i), -0.2f);
      gl.Normal3f(std::sin(a), -0.3f, std::cos(a));
      gl.Vertex2f(-0.9f + 0.18f * float(i), 0.6f);
    }
    gl.End();
    gl.Disable(GL_LIGHTING);
    secondary_fan(gl, 0.0f, -0.6f, 0.3f, 2);
  });
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_COLOR_MATERIAL);
  gl.Disable(GL_COLOR_SUM);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
}

void fog_coordinates(const GLDispatch& gl, int w, int h, GLenum fog_mode, GLenum mode) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_MODE, fog_mode);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  gl.Fogf(GL_FOG_START, -1.0f);
  gl.Fogf(GL_FOG_END, 5.0f);
  gl.Fogf(GL_FOG_DENSITY, 0.35f);
  const float color[4] = {0.9f, 0.8f, 0.7f, 1.0f};
  gl.Fogfv(GL_FOG_COLOR, color);
  gl.FogCoordf(1.5f);  // current at the first call
  compiled(gl, [&] {
    gl.Color3f(0.1f, 0.3f, 0.9f);
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; ++i) {
      gl.FogCoordf(-4.0f + 1.25f * float(i));
      gl.Vertex2f(-0.9f + 0.225f * float(i), -0.8f);
      gl.FogCoordd(-3.5 + 1.25 * double(i));
      gl.Vertex2f(-0.9f + 0.225f * float(i), -0.2f);
    }
    gl.End();
    gl.Begin(GL_LINES);  // same node: the coordinate given at some vertices only
    for (int i = 0; i < 8; ++i) {
      if (i % 3 == 0) gl.FogCoordf(0.8f * float(i));
      gl.Vertex2f(-0.9f + 0.25f * float(i), 0.0f);
      gl.Vertex2f(-0.8f + 0.25f * float(i), 0.3f);
    }
    gl.End();
    gl.Fogf(GL_FOG_START, -1.0f);  // ends the node
    gl.Begin(GL_TRIANGLE_STRIP);   // the current coordinate
    gl.Vertex2f(-0.9f, 0.4f);
    gl.Vertex2f(-0.9f, 0.7f);
    gl.Vertex2f(0.9f, 0.4f);
    gl.Vertex2f(0.9f, 0.7f);
    gl.End();
  }, mode);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  gl.Disable(GL_FOG);
  gl.FogCoordf(0.0f);
}

// Outlines and vertices whose edges the list's edge flags hide, per
// vertex; an edge flag given outside glBegin/glEnd is a command (a current
// flag of 0 drops the unfilled faces of a draw without per-vertex flags).
void edge_flags(const GLDispatch& gl, int w, int h, GLenum front, GLenum back) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.PolygonMode(GL_FRONT, front);
  gl.PolygonMode(GL_BACK, back);
  gl.PointSize(3.0f);
  compiled(gl, [&] {
    gl.Begin(GL_TRIANGLES);
    for (int t = 0; t < 4; ++t) {
      const float x = -0.9f + 0.45f * float(t), s = t % 2 ? -1.0f : 1.0f;
      for (int v = 0; v < 3; ++v) {
        const Color c = palette(t * 3 + v);
        gl.Color3f(c.r, c.g, c.b);
        gl.EdgeFlag((t + v) % 3 != 0 ? GL_TRUE : GL_FALSE);
        gl.Vertex2f(x + (v == 1 ? 0.35f : 0.0f), -0.9f + (v == 2 ? 0.35f * s + 0.2f : 0.1f));
      }
    }
    gl.End();
    gl.Begin(GL_POLYGON);  // same node: flags at some vertices, one of 7 (not 1)
    for (int i = 0; i < 7; ++i) {
      if (i == 2) gl.EdgeFlag(GL_FALSE);
      if (i == 4) gl.EdgeFlag(7);
      if (i == 5) gl.EdgeFlag(GL_TRUE);
      const float a = float(i) * 0.8975979f;
      gl.Color3f(0.9f, 0.1f * float(i), 0.4f);
      gl.Vertex2f(-0.5f + 0.35f * std::cos(a), 0.3f + 0.3f * std::sin(a));
    }
    gl.End();
    gl.Begin(GL_QUADS);
    for (int q = 0; q < 2; ++q)
      for (int v = 0; v < 4; ++v) {
        gl.EdgeFlag(v != q + 1);
        gl.Color3f(0.2f, 0.9f - 0.2f * float(v), 0.3f * float(q));
        const float x = 0.1f + 0.4f * float(q);
        gl.Vertex2f(x + (v == 1 || v == 2 ? 0.3f : 0.0f), 0.1f + (v >= 2 ? 0.5f : 0.0f));
      }
    gl.End();
    gl.EdgeFlag(GL_FALSE);  // a command; the next node has no flags of its own
    gl.Begin(GL_TRIANGLES);
    gl.Color3f(1.0f, 1.0f, 1.0f);
    gl.Vertex2f(0.5f, -0.9f);
    gl.Vertex2f(0.9f, -0.9f);
    gl.Vertex2f(0.7f, -0.5f);
    gl.End();
    gl.EdgeFlag(GL_TRUE);
  });
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.PointSize(1.0f);
  gl.EdgeFlag(GL_TRUE);
}

// An attribute first given after a node's first primitive, and after the
// first vertex of a primitive (vbo_save upgrades its vertex format there).
void late_attributes(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_COLOR_SUM);
  gl.PolygonMode(GL_BACK, GL_LINE);
  compiled(gl, [&] {
    plain_strip(gl, -0.9f);
    secondary_fan(gl, -0.4f, 0.1f, 0.4f, 2);
    gl.Begin(GL_TRIANGLES);
    gl.Color3f(0.2f, 0.5f, 0.9f);
    gl.Vertex2f(0.1f, -0.5f);
    gl.SecondaryColor3f(0.7f, 0.0f, 0.0f);
    gl.EdgeFlag(GL_FALSE);
    gl.Vertex2f(0.5f, 0.2f);  // clockwise: outlined
    gl.Vertex2f(0.9f, -0.5f);
    gl.End();
  });
  gl.Disable(GL_COLOR_SUM);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
  gl.EdgeFlag(GL_TRUE);
}

// A list of loose vertices with their attributes, called between glBegin
// and glEnd, and a compiled glBegin/glEnd with a glCallList inside it
// (replayed as Mesa's loopback does).
void called_inside_begin_end(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_COLOR_SUM);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_MODE, GL_LINEAR);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  gl.Fogf(GL_FOG_START, 0.0f);
  gl.Fogf(GL_FOG_END, 4.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  const GLuint lists = gl.GenLists(2);
  gl.NewList(lists, GL_COMPILE);
  gl.SecondaryColor3f(0.0f, 0.6f, 0.0f);
  gl.FogCoordf(1.0f);
  gl.EdgeFlag(GL_FALSE);
  gl.Vertex2f(0.8f, 0.8f);
  gl.EdgeFlag(GL_TRUE);
  gl.FogCoordf(3.0f);
  gl.Vertex2f(-0.2f, 0.9f);
  gl.EndList();
  gl.NewList(lists + 1, GL_COMPILE);
  gl.Begin(GL_POLYGON);
  gl.Color3f(0.9f, 0.3f, 0.1f);
  gl.SecondaryColor3f(0.0f, 0.0f, 0.5f);
  gl.FogCoordf(0.5f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.EdgeFlag(GL_FALSE);
  gl.FogCoordf(2.5f);
  gl.Vertex2f(0.6f, -0.8f);
  gl.CallList(lists);
  gl.Vertex2f(-0.8f, 0.2f);
  gl.End();
  gl.EndList();
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(0.4f, 0.4f, 0.9f);
  gl.Vertex2f(-0.1f, -0.1f);
  gl.Vertex2f(0.3f, -0.3f);
  gl.CallList(lists);
  gl.End();
  gl.Translatef(0.05f, 0.02f, 0.0f);
  gl.CallList(lists + 1);
  gl.LoadIdentity();
  gl.DeleteLists(lists, 2);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.Disable(GL_FOG);
  gl.Disable(GL_COLOR_SUM);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
  gl.FogCoordf(0.0f);
  gl.EdgeFlag(GL_TRUE);
}

}  // namespace

void add_list_attrib_scenes(std::vector<Scene>& scenes) {
  const auto add = [&](std::string name, SizedDraw draw) {
    scenes.push_back(make("list_" + std::move(name), 96, 96, std::move(draw)));
  };
  add("secondary_color_smooth", [](const GLDispatch& gl, int w, int h) {
    secondary_colors(gl, w, h, GL_SMOOTH, GL_COMPILE);
  });
  add("secondary_color_flat", [](const GLDispatch& gl, int w, int h) {
    secondary_colors(gl, w, h, GL_FLAT, GL_COMPILE);
  });
  add("secondary_color_compile_execute", [](const GLDispatch& gl, int w, int h) {
    secondary_colors(gl, w, h, GL_SMOOTH, GL_COMPILE_AND_EXECUTE);
  });
  add("separate_specular", separate_specular);
  add("fog_coord_linear", [](const GLDispatch& gl, int w, int h) {
    fog_coordinates(gl, w, h, GL_LINEAR, GL_COMPILE);
  });
  add("fog_coord_exp2", [](const GLDispatch& gl, int w, int h) {
    fog_coordinates(gl, w, h, GL_EXP2, GL_COMPILE_AND_EXECUTE);
  });
  add("edge_flags_line", [](const GLDispatch& gl, int w, int h) {
    edge_flags(gl, w, h, GL_LINE, GL_LINE);
  });
  add("edge_flags_line_point", [](const GLDispatch& gl, int w, int h) {
    edge_flags(gl, w, h, GL_LINE, GL_POINT);
  });
  add("edge_flags_fill_line", [](const GLDispatch& gl, int w, int h) {
    edge_flags(gl, w, h, GL_FILL, GL_LINE);
  });
  add("late_attributes", late_attributes);
  add("attributes_called_inside_begin_end", called_inside_begin_end);
}
