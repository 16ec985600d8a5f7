// GL 1.4's vertex attributes: the secondary colour with GL_COLOR_SUM (per
// vertex in immediate mode and from an array, a constant current value, with
// and without lighting, under fog) and the fog coordinate
// (GL_FOG_COORD_SRC = GL_FOG_COORD: per vertex, from an array, negative
// values, the current value) over lines and points too. Point parameters:
// distance attenuation with its min/max clamp, the clamp without
// attenuation, attenuated points from polygon mode and clipped triangles.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <vector>

namespace {

using namespace scene;

// A fan of smooth triangles whose secondary colours run round the circle,
// the primary colours across it.
void secondary_fan(const GLDispatch& gl, float cx, float cy, float r, bool per_vertex) {
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(0.2f, 0.2f, 0.2f);
  if (per_vertex) gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
  gl.Vertex2f(cx, cy);
  for (int i = 0; i <= 12; ++i) {
    const float a = 0.5236f * float(i);
    gl.Color3f(0.3f + 0.3f * std::cos(a), 0.1f, 0.4f);
    if (per_vertex) gl.SecondaryColor3f(0.6f + 0.5f * std::sin(a), 0.05f * float(i), 0.3f);
    gl.Vertex2f(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  gl.End();
}

struct ColorSumCase {
  const char* name;
  GLenum shade;
  bool per_vertex;  // glSecondaryColor at each vertex, else one current value
  bool fog;
};

void color_sum(const GLDispatch& gl, int w, int h, const ColorSumCase& c) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.05f, 0.05f, 0.1f, 1.0f);
  gl.ShadeModel(c.shade);
  gl.Enable(GL_COLOR_SUM);
  if (c.fog) {
    gl.Enable(GL_FOG);
    gl.Fogi(GL_FOG_MODE, GL_LINEAR);
    gl.Fogf(GL_FOG_START, -1.0f);
    gl.Fogf(GL_FOG_END, 1.5f);
    const float color[4] = {0.1f, 0.3f, 0.1f, 1.0f};
    gl.Fogfv(GL_FOG_COLOR, color);
  }
  // A current secondary colour out of range: clamped where it is used.
  gl.SecondaryColor3f(0.5f, 1.5f, -0.25f);
  secondary_fan(gl, -0.45f, 0.0f, 0.5f, c.per_vertex);
  gl.Disable(GL_COLOR_SUM);
  secondary_fan(gl, 0.5f, 0.5f, 0.4f, c.per_vertex);  // the sum off: primary only
  gl.Enable(GL_COLOR_SUM);
  // Lines and points take the sum too.
  gl.Begin(GL_LINES);
  for (int i = 0; i < 6; ++i) {
    gl.Color3f(0.1f * float(i), 0.2f, 0.1f);
    if (c.per_vertex) gl.SecondaryColor3f(0.8f, 0.1f * float(i), 0.0f);
    gl.Vertex2f(0.2f + 0.12f * float(i), -0.2f);
    gl.Vertex2f(0.3f + 0.12f * float(i), -0.9f);
  }
  gl.End();
  gl.PointSize(4.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 5; ++i) gl.Vertex2f(-0.9f + 0.1f * float(i), 0.85f);
  gl.End();
}

// Both colours from arrays (glDrawElements), then the secondary array off
// so the current value is the constant.
void color_sum_arrays(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_COLOR_SUM);
  std::vector<GLfloat> pos, col;
  std::vector<GLubyte> sec;
  for (int j = 0; j <= 6; ++j)
    for (int i = 0; i <= 6; ++i) {
      pos.insert(pos.end(), {-0.9f + 0.28f * float(i), -0.9f + 0.28f * float(j)});
      col.insert(col.end(), {0.1f * float(i), 0.05f * float(j), 0.3f, 1.0f});
      sec.insert(sec.end(), {GLubyte(30 * j), GLubyte(200 - 25 * i), GLubyte(17 * (i + j)), 255});
    }
  std::vector<GLushort> idx;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      const GLushort a = GLushort(j * 7 + i);
      idx.insert(idx.end(), {a, GLushort(a + 1), GLushort(a + 8), a, GLushort(a + 8), GLushort(a + 7)});
    }
  gl.VertexPointer(2, GL_FLOAT, 0, pos.data());
  gl.ColorPointer(4, GL_FLOAT, 0, col.data());
  gl.SecondaryColorPointer(3, GL_UNSIGNED_BYTE, 4, sec.data());  // 3 of each 4 bytes
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.EnableClientState(GL_SECONDARY_COLOR_ARRAY);
  gl.DrawElements(GL_TRIANGLES, GLsizei(idx.size() / 2), GL_UNSIGNED_SHORT, idx.data());
  gl.DisableClientState(GL_SECONDARY_COLOR_ARRAY);
  gl.SecondaryColor3ub(40, 0, 220);
  gl.DrawElements(GL_TRIANGLES, GLsizei(idx.size() / 2), GL_UNSIGNED_SHORT,
                  idx.data() + idx.size() / 2);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_COLOR_ARRAY);
}

// GL_COLOR_SUM with lighting: with separate specular it is the lit
// secondary colour as without the sum; with a single colour the vertex
// program writes no secondary colour.
void color_sum_lit(const GLDispatch& gl, int w, int h, GLenum color_control) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const float spec[] = {1.0f, 0.8f, 0.6f, 1.0f};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GLint(color_control));
  gl.Enable(GL_COLOR_SUM);
  gl.SecondaryColor3f(0.0f, 0.9f, 0.0f);  // not used while lit
  gl.Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 10; ++i) {
    const float x = -0.9f + 0.18f * float(i);
    gl.Normal3f(0.3f * std::sin(3.0f * x), 0.4f, 1.0f);
    gl.Vertex2f(x, -0.6f);
    gl.Normal3f(-0.2f, 0.3f * std::cos(2.0f * x), 1.0f);
    gl.Vertex2f(x, 0.6f);
  }
  gl.End();
}

struct FogCoordCase {
  const char* name;
  GLenum mode;
  bool from_array;
};

// Fog by glFogCoord: a grid whose vertices carry coordinates from -4 to 6
// (the absolute value is used), then a row with the current value only.
void fog_coord(const GLDispatch& gl, int w, int h, const FogCoordCase& c) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.2f, 0.2f, 0.2f, 1.0f);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  gl.Fogi(GL_FOG_MODE, GLint(c.mode));
  gl.Fogf(GL_FOG_START, 0.5f);
  gl.Fogf(GL_FOG_END, 5.0f);
  gl.Fogf(GL_FOG_DENSITY, 0.35f);
  const float color[4] = {0.9f, 0.8f, 0.7f, 1.0f};
  gl.Fogfv(GL_FOG_COLOR, color);
  std::vector<GLfloat> pos, fog;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i <= 8; ++i) {
      pos.insert(pos.end(), {-0.9f + 0.225f * float(i), -0.8f + 0.6f * float(j)});
      fog.push_back(-4.0f + 1.25f * float(i) + 0.5f * float(j));
    }
  gl.Color3f(0.1f, 0.3f, 0.9f);
  if (c.from_array) {
    gl.VertexPointer(2, GL_FLOAT, 0, pos.data());
    gl.FogCoordPointer(GL_FLOAT, 0, fog.data());
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_FOG_COORD_ARRAY);
    std::vector<GLuint> idx;
    for (GLuint i = 0; i <= 8; ++i) idx.insert(idx.end(), {i, i + 9});
    gl.DrawElements(GL_QUAD_STRIP, GLsizei(idx.size()), GL_UNSIGNED_INT, idx.data());
    gl.DisableClientState(GL_FOG_COORD_ARRAY);
    gl.DisableClientState(GL_VERTEX_ARRAY);
  } else {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; ++i) {
      gl.FogCoordf(fog[size_t(i)]);
      gl.Vertex2fv(&pos[size_t(2 * i)]);
      gl.FogCoordd(double(fog[size_t(9 + i)]));
      gl.Vertex2fv(&pos[size_t(18 + 2 * i)]);
    }
    gl.End();
  }
  // One current coordinate for a whole strip, lines and points.
  gl.FogCoordf(-2.0f);
  gl.Begin(GL_TRIANGLE_STRIP);
  gl.Vertex2f(-0.9f, 0.3f);
  gl.Vertex2f(-0.9f, 0.6f);
  gl.Vertex2f(0.9f, 0.3f);
  gl.Vertex2f(0.9f, 0.6f);
  gl.End();
  gl.Begin(GL_LINES);
  for (int i = 0; i < 8; ++i) {
    gl.FogCoordf(0.8f * float(i));
    gl.Vertex2f(-0.9f + 0.25f * float(i), 0.7f);
    gl.Vertex2f(-0.8f + 0.25f * float(i), 0.95f);
  }
  gl.End();
  gl.Fogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
}

struct PointParamCase {
  const char* name;
  GLfloat attenuation[3];
  GLfloat size, min_size, max_size;
  bool lit;  // lighting computes the eye position the distance reuses
};

// Points on a spiral going into the screen, so the attenuated size shrinks
// with depth; depth tested, a colour each.
void point_attenuation(const GLDispatch& gl, int w, int h, const PointParamCase& c) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 30.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  if (c.lit) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    gl.Enable(GL_COLOR_MATERIAL);
  }
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, c.attenuation);
  gl.PointParameterf(GL_POINT_SIZE_MIN, c.min_size);
  gl.PointParameterf(GL_POINT_SIZE_MAX, c.max_size);
  gl.PointSize(c.size);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 90; ++i) {
    const float a = float(i) * 0.41f, z = -1.1f - 0.3f * float(i);
    const Color col = palette(i);
    gl.Color3f(col.r, col.g, col.b);
    gl.Normal3f(std::cos(a), std::sin(a), 1.0f);
    const float r = (0.05f + 0.005f * float(i)) * -z;  // the projected radius grows
    gl.Vertex3f(r * std::cos(a), r * std::sin(a), z);
  }
  gl.End();
  const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
  gl.PointParameterf(GL_POINT_SIZE_MIN, 0.0f);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 255.0f);
  gl.PointSize(1.0f);
}

// Without attenuation the size is clamped to [min, max] as well: sizes
// across rows, limits across columns, min above max in the last one.
void point_size_clamp(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float sizes[] = {0.5f, 1.0f, 2.5f, 4.0f, 7.0f, 12.0f};
  const float limits[][2] = {{0.0f, 255.0f}, {3.0f, 255.0f}, {0.0f, 2.0f}, {2.5f, 5.5f}, {6.0f, 3.0f}};
  for (int l = 0; l < 5; ++l) {
    gl.PointParameterf(GL_POINT_SIZE_MIN, limits[l][0]);
    gl.PointParameteri(GL_POINT_SIZE_MAX, GLint(limits[l][1]));  // integer entry point
    for (int s = 0; s < 6; ++s) {
      gl.PointSize(sizes[s]);
      const Color col = palette(l * 6 + s);
      gl.Color3f(col.r, col.g, col.b);
      gl.Begin(GL_POINTS);
      gl.Vertex2f(10.0f + 18.0f * float(l), 8.0f + 15.0f * float(s));
      gl.End();
    }
  }
  gl.PointParameterf(GL_POINT_SIZE_MIN, 0.0f);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 255.0f);
  gl.PointSize(1.0f);
}

// Attenuated points from polygon mode: a fan through the near plane, so
// the clipper makes vertices whose sizes are interpolated; then hostile
// factors (a negative sum gives NaN, which the MAX turns into the minimum;
// zero gives infinity, clamped to the maximum) from a display list.
void point_attenuation_polygon_mode(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 30.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const GLint factors[3] = {0, 1, 0};
  gl.PointParameteriv(GL_POINT_DISTANCE_ATTENUATION, factors);
  gl.PointSize(14.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.Vertex3f(0.0f, 0.0f, -4.0f);
  for (int i = 0; i <= 10; ++i) {
    const float a = 0.6283f * float(i);
    const Color col = palette(i);
    gl.Color3f(col.r, col.g, col.b);
    gl.Vertex3f(1.5f * std::cos(a), 1.5f * std::sin(a), i % 2 ? -0.5f : -2.0f);
  }
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  const GLfloat negative[3] = {-1.0f, 0.0f, 0.0f}, zero[3] = {0.0f, 0.0f, 0.0f};
  gl.PointParameterf(GL_POINT_SIZE_MIN, 3.0f);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 9.0f);
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, negative);
  gl.Begin(GL_POINTS);
  gl.Vertex3f(-1.0f, 1.2f, -3.0f);
  gl.End();
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, zero);
  gl.Begin(GL_POINTS);
  gl.Vertex3f(1.0f, 1.2f, -3.0f);
  gl.End();
  gl.EndList();
  gl.CallList(list);
  gl.DeleteLists(list, 1);
  const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
  gl.PointParameterf(GL_POINT_SIZE_MIN, 0.0f);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 255.0f);
  gl.PointSize(1.0f);
}

}  // namespace

void add_gl14_scenes(std::vector<Scene>& scenes) {
  static const ColorSumCase kColorSum[] = {
      {"color_sum_smooth", GL_SMOOTH, true, false},
      {"color_sum_flat", GL_FLAT, true, false},
      {"color_sum_current", GL_SMOOTH, false, false},
      {"color_sum_fog", GL_SMOOTH, true, true},
      {"color_sum_current_fog", GL_SMOOTH, false, true},
  };
  for (const ColorSumCase& c : kColorSum)
    scenes.push_back(make(c.name, 96, 96, [c](const GLDispatch& gl, int w, int h) {
      color_sum(gl, w, h, c);
    }));
  scenes.push_back(make("color_sum_arrays", 96, 96, color_sum_arrays));
  scenes.push_back(make("color_sum_lit_separate", 96, 96, [](const GLDispatch& gl, int w, int h) {
    color_sum_lit(gl, w, h, GL_SEPARATE_SPECULAR_COLOR);
  }));
  scenes.push_back(make("color_sum_lit_single", 96, 96, [](const GLDispatch& gl, int w, int h) {
    color_sum_lit(gl, w, h, GL_SINGLE_COLOR);
  }));
  static const FogCoordCase kFogCoord[] = {
      {"fog_coord_linear", GL_LINEAR, false},
      {"fog_coord_exp", GL_EXP, false},
      {"fog_coord_exp2_array", GL_EXP2, true},
      {"fog_coord_linear_array", GL_LINEAR, true},
  };
  for (const FogCoordCase& c : kFogCoord)
    scenes.push_back(make(c.name, 96, 96, [c](const GLDispatch& gl, int w, int h) {
      fog_coord(gl, w, h, c);
    }));
  static const PointParamCase kPointParams[] = {
      {"point_attenuation_quadratic", {0.0f, 0.0f, 0.02f}, 4.0f, 0.0f, 255.0f, false},
      {"point_attenuation_clamped", {0.5f, 0.3f, 0.01f}, 30.0f, 2.5f, 9.0f, false},
      {"point_attenuation_lit", {0.2f, 0.25f, 0.0f}, 20.0f, 1.5f, 16.0f, true},
  };
  for (const PointParamCase& c : kPointParams)
    scenes.push_back(make(c.name, 96, 96, [c](const GLDispatch& gl, int w, int h) {
      point_attenuation(gl, w, h, c);
    }));
  scenes.push_back(make("point_size_min_max", 96, 96, point_size_clamp));
  scenes.push_back(make("point_attenuation_polygon_mode", 96, 96, point_attenuation_polygon_mode));
}
