// GL_FOG: linear, exp and exp2 over a receding grid in perspective, flat
// and smooth, with lighting (eye position reused), separate specular, the
// eye-distance modes of NV_fog_distance, fog over lines, points and
// bitmaps, blending and alpha test, and hostile fog parameters.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <limits>

namespace {

using namespace scene;

void perspective(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.6, 0.45, 1.0, 30.0);
}

// A floor receding from the eye, smooth colours, and a row of points and a
// line strip above it.
void floor(const GLDispatch& gl) {
  for (int j = 0; j < 12; ++j) {
    gl.Begin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; ++i) {
      for (int e = 0; e < 2; ++e) {
        const float x = -4.0f + float(i), z = -1.5f - 2.0f * float(j + e);
        gl.Normal3f(0.1f * float(i - 4), 1.0f, 0.05f * float(j));
        gl.Color3f(0.5f + 0.5f * std::sin(x), 0.6f, 0.5f + 0.5f * std::cos(z));
        gl.Vertex3f(x, -1.2f + 0.1f * std::sin(x * z), z);
      }
    }
    gl.End();
  }
  gl.PointSize(3.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 20; ++i) {
    gl.Color3f(1.0f, 1.0f, 0.2f);
    gl.Vertex3f(-2.0f + 0.2f * float(i), 0.6f, -2.0f - 1.2f * float(i));
  }
  gl.End();
  gl.PointSize(1.0f);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i < 20; ++i) {
    gl.Color3f(0.2f, 1.0f, 1.0f);
    gl.Vertex3f(2.0f - 0.15f * float(i), 0.2f + 0.2f * std::sin(float(i)), -2.0f - 1.3f * float(i));
  }
  gl.End();
}

struct FogCase {
  const char* name;
  GLenum mode;
  float density, start, end;
  GLenum shade;
  bool lit;
  GLint distance;  // 0: default
};

void fogged(const GLDispatch& gl, int w, int h, const FogCase& c) {
  perspective(gl, w, h);
  clear_all(gl, 0.3f, 0.3f, 0.35f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.ShadeModel(c.shade);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_MODE, GLint(c.mode));
  gl.Fogf(GL_FOG_DENSITY, c.density);
  gl.Fogf(GL_FOG_START, c.start);
  gl.Fogf(GL_FOG_END, c.end);
  const float color[4] = {0.3f, 0.3f, 0.35f, 1.0f};
  gl.Fogfv(GL_FOG_COLOR, color);
  if (c.distance) gl.Fogi(GL_FOG_DISTANCE_MODE_NV, c.distance);
  if (c.lit) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    const float pos[] = {1.0f, 3.0f, -4.0f, 1.0f};  // positional: the eye position is computed
    gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
    const float spec[] = {1.0f, 1.0f, 1.0f, 1.0f};
    gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  }
  gl.Rotatef(8.0f, 0.0f, 1.0f, 0.0f);
  floor(gl);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_PLANE_ABSOLUTE_NV);
  gl.Disable(GL_FOG);
  gl.ShadeModel(GL_SMOOTH);
  gl.Disable(GL_DEPTH_TEST);
}

// Fog with blending and the alpha test, over bitmaps, with a constant
// colour (the flat kernel), and hostile parameters: start == end, NaN and
// huge densities, an out-of-range colour.
void fog_mixed(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_FOG);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float hot[4] = {1.5f, -0.2f, 0.5f, 2.0f};
  gl.Fogfv(GL_FOG_COLOR, hot);
  const struct {
    GLenum mode;
    float density, start, end;
  } params[] = {{GL_LINEAR, 1.0f, 3.0f, 3.0f}, {GL_EXP, nan, 0.0f, 1.0f},
                {GL_EXP2, 1e30f, 0.0f, 1.0f}, {GL_LINEAR, 1.0f, 10.0f, 2.0f},
                {GL_EXP, 0.15f, 0.0f, 1.0f}};
  for (int i = 0; i < 5; ++i) {
    gl.Fogi(GL_FOG_MODE, GLint(params[i].mode));
    gl.Fogf(GL_FOG_DENSITY, params[i].density);
    gl.Fogf(GL_FOG_START, params[i].start);
    gl.Fogf(GL_FOG_END, params[i].end);
    gl.Color4f(0.2f * float(i), 1.0f, 0.5f, 0.6f);  // unlit constant colour
    gl.Begin(GL_TRIANGLES);
    const float x = -2.5f + 1.2f * float(i);
    gl.Vertex3f(x, -1.0f, -2.0f);
    gl.Vertex3f(x + 1.0f, -1.0f, -9.0f);
    gl.Vertex3f(x + 0.5f, 1.0f, -4.0f);
    gl.End();
  }
  gl.Fogi(GL_FOG_MODE, GL_LINEAR);
  gl.Fogf(GL_FOG_START, 1.0f);
  gl.Fogf(GL_FOG_END, 6.0f);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.Enable(GL_ALPHA_TEST);
  gl.AlphaFunc(GL_GREATER, 0.2f);
  gl.Begin(GL_QUADS);
  gl.Color4f(1.0f, 0.0f, 0.0f, 0.1f);
  gl.Vertex3f(-2.0f, 0.2f, -1.5f);
  gl.Color4f(0.0f, 1.0f, 0.0f, 0.9f);
  gl.Vertex3f(2.0f, 0.2f, -1.5f);
  gl.Color4f(0.0f, 0.0f, 1.0f, 0.9f);
  gl.Vertex3f(2.0f, 1.5f, -8.0f);
  gl.Color4f(1.0f, 1.0f, 0.0f, 0.5f);
  gl.Vertex3f(-2.0f, 1.5f, -8.0f);
  gl.End();
  gl.Disable(GL_ALPHA_TEST);
  gl.Disable(GL_BLEND);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLubyte box[8] = {0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff};
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.RasterPos3f(-0.5f, -0.4f, -2.0f);
  gl.Bitmap(8, 8, 0, 0, 10, 0, box);
  gl.Bitmap(8, 8, 0, 0, 10, 0, box);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.Disable(GL_FOG);
}

}  // namespace

void add_fog_scenes(std::vector<Scene>& scenes) {
  const FogCase cases[] = {
      {"fog_linear", GL_LINEAR, 1.0f, 2.0f, 20.0f, GL_SMOOTH, false, 0},
      {"fog_exp", GL_EXP, 0.12f, 0.0f, 1.0f, GL_SMOOTH, false, 0},
      {"fog_exp2", GL_EXP2, 0.08f, 0.0f, 1.0f, GL_SMOOTH, false, 0},
      {"fog_linear_flat", GL_LINEAR, 1.0f, 0.0f, 15.0f, GL_FLAT, false, 0},
      {"fog_exp_lit", GL_EXP, 0.1f, 0.0f, 1.0f, GL_SMOOTH, true, 0},
      {"fog_linear_lit_flat", GL_LINEAR, 1.0f, 3.0f, 25.0f, GL_FLAT, true, 0},
      {"fog_exp2_radial", GL_EXP2, 0.07f, 0.0f, 1.0f, GL_SMOOTH, false, GL_EYE_RADIAL_NV},
      {"fog_linear_eye_plane", GL_LINEAR, 1.0f, -20.0f, -2.0f, GL_SMOOTH, false, GL_EYE_PLANE},
  };
  for (const FogCase& c : cases)
    scenes.push_back(make(c.name, 128, 96, [c](const GLDispatch& gl, int w, int h) {
      fogged(gl, w, h, c);
    }));
  scenes.push_back(make("fog_mixed", 128, 96, fog_mixed));
}
