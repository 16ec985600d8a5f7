// Fixed-function lighting scenes (GL 1.x spec 2.13): tessellated spheres,
// planes, cylinders and tori lit by directional, point, spot and attenuated
// lights; the light-model switches (local viewer, two-sided, separate
// specular, global ambient); glColorMaterial in every face/mode pair; material
// tables and shininess; normal scaling (GL_NORMALIZE, GL_RESCALE_NORMAL);
// where the light position is specified relative to the viewing and model
// transforms; facet against averaged normals; the object-space path Mesa takes
// when all lights are directional and the modelview preserves lengths; glMaterial
// inside glBegin/glEnd; flat-shaded lighting; the integer entry points and the
// lighting queries and errors.
//
// Every scene starts from reset_lighting(), which puts all lighting state back
// to the GL defaults, so a second draw in the same context sees the same state
// as the first.
#include "scene.h"
#include "scene_util.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace scene;

constexpr double kPi = 3.14159265358979323846;

// --- Small vector maths (double inside, float at the GL boundary) ----------------

struct V3 {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

V3 v3(double x, double y, double z) { return V3{float(x), float(y), float(z)}; }
V3 operator+(V3 a, V3 b) { return V3{a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return V3{a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, float s) { return V3{a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z; }
V3 cross(V3 a, V3 b) {
  return v3(double(a.y) * b.z - double(a.z) * b.y, double(a.z) * b.x - double(a.x) * b.z,
            double(a.x) * b.y - double(a.y) * b.x);
}
V3 normalized(V3 a) {
  const double len = std::sqrt(dot(a, a));
  return v3(a.x / len, a.y / len, a.z / len);
}

// A colour for a vertex from its object position and unit normal; empty: no
// glColor inside the primitives.
using ColorFn = std::function<Color(V3 p, V3 n)>;

// A smooth rainbow over the normal, for per-vertex colours under colour
// material.
Color normal_rainbow(V3, V3 n) {
  return Color{0.5f + 0.45f * n.x, 0.5f + 0.45f * n.y, 0.5f - 0.45f * n.z, 1.0f};
}

// Hue around the y axis, for cylinders.
Color hue_around_y(V3 p, V3) {
  const double a = std::atan2(double(p.z), double(p.x));
  return Color{float(0.5 + 0.45 * std::cos(a)), float(0.5 + 0.45 * std::cos(a - 2.0944)),
               float(0.5 + 0.45 * std::cos(a + 2.0944)), 1.0f};
}

// How a vertex's normal reaches GL: Normal3f unless a scene tests the other
// formats.
enum class NormalCall { f, fv, d, dv, b, bv, s, sv, i, iv };

void normal(const GLDispatch& gl, V3 n, NormalCall how = NormalCall::f) {
  switch (how) {
    case NormalCall::f: gl.Normal3f(n.x, n.y, n.z); break;
    case NormalCall::fv: {
      const GLfloat v[3] = {n.x, n.y, n.z};
      gl.Normal3fv(v);
      break;
    }
    case NormalCall::d: gl.Normal3d(n.x, n.y, n.z); break;
    case NormalCall::dv: {
      const GLdouble v[3] = {n.x, n.y, n.z};
      gl.Normal3dv(v);
      break;
    }
    case NormalCall::b:
      gl.Normal3b(GLbyte(std::lround(n.x * 127.0f)), GLbyte(std::lround(n.y * 127.0f)),
                  GLbyte(std::lround(n.z * 127.0f)));
      break;
    case NormalCall::bv: {
      const GLbyte v[3] = {GLbyte(std::lround(n.x * 100.0f)), GLbyte(std::lround(n.y * 100.0f)),
                           GLbyte(std::lround(n.z * 100.0f))};
      gl.Normal3bv(v);
      break;
    }
    case NormalCall::s:
      gl.Normal3s(GLshort(std::lround(n.x * 32767.0f)), GLshort(std::lround(n.y * 32767.0f)),
                  GLshort(std::lround(n.z * 32767.0f)));
      break;
    case NormalCall::sv: {
      const GLshort v[3] = {GLshort(std::lround(n.x * 20000.0f)),
                            GLshort(std::lround(n.y * 20000.0f)),
                            GLshort(std::lround(n.z * 20000.0f))};
      gl.Normal3sv(v);
      break;
    }
    case NormalCall::i:
      gl.Normal3i(GLint(std::llround(double(n.x) * 2147483647.0)),
                  GLint(std::llround(double(n.y) * 2147483647.0)),
                  GLint(std::llround(double(n.z) * 2147483647.0)));
      break;
    case NormalCall::iv: {
      const GLint v[3] = {GLint(std::llround(double(n.x) * 1.0e9)),
                          GLint(std::llround(double(n.y) * 1.0e9)),
                          GLint(std::llround(double(n.z) * 1.0e9))};
      gl.Normal3iv(v);
      break;
    }
  }
}

// One lit vertex: optional colour, normal (times `normal_scale`), position.
void lit_vertex(const GLDispatch& gl, V3 p, V3 n, const ColorFn& color, float normal_scale = 1.0f,
                NormalCall how = NormalCall::f) {
  if (color) {
    const Color c = color(p, n);
    gl.Color4f(c.r, c.g, c.b, c.a);
  }
  normal(gl, n * normal_scale, how);
  gl.Vertex3f(p.x, p.y, p.z);
}

// --- Geometry --------------------------------------------------------------------

// A UV sphere with its poles on the y axis. Front faces face outwards (CCW).
struct SphereSpec {
  V3 center;
  float radius = 1.0f;
  int slices = 24, stacks = 16;
  // Facet normals (one per triangle, from its corners), drawn as GL_TRIANGLES.
  bool facet = false;
  // Smooth normals but GL_TRIANGLES instead of one GL_QUAD_STRIP per stack.
  bool triangles = false;
  // The longitude range; [pi, 2 pi] keeps the half with z <= 0 only.
  double phi0 = 0.0, phi1 = 2.0 * kPi;
  float normal_scale = 1.0f;
  NormalCall normal_call = NormalCall::f;
  ColorFn color;
};

void sphere(const GLDispatch& gl, const SphereSpec& s) {
  auto unit = [&](int i, int j) {
    const double t = kPi * i / s.stacks;
    const double phi = s.phi0 + (s.phi1 - s.phi0) * j / s.slices;
    return v3(std::sin(t) * std::cos(phi), std::cos(t), std::sin(t) * std::sin(phi));
  };
  auto point = [&](V3 n) { return s.center + n * s.radius; };
  if (!s.facet && !s.triangles) {
    for (int i = 0; i < s.stacks; ++i) {
      gl.Begin(GL_QUAD_STRIP);
      for (int j = 0; j <= s.slices; ++j) {
        const V3 a = unit(i + 1, j), b = unit(i, j);
        lit_vertex(gl, point(a), a, s.color, s.normal_scale, s.normal_call);
        lit_vertex(gl, point(b), b, s.color, s.normal_scale, s.normal_call);
      }
      gl.End();
    }
    return;
  }
  gl.Begin(GL_TRIANGLES);
  auto tri = [&](V3 a, V3 b, V3 c) {
    if (s.facet) {
      const V3 pa = point(a), pb = point(b), pc = point(c);
      const V3 n = normalized(cross(pb - pa, pc - pa));
      lit_vertex(gl, pa, n, s.color, s.normal_scale, s.normal_call);
      lit_vertex(gl, pb, n, s.color, s.normal_scale, s.normal_call);
      lit_vertex(gl, pc, n, s.color, s.normal_scale, s.normal_call);
    } else {
      lit_vertex(gl, point(a), a, s.color, s.normal_scale, s.normal_call);
      lit_vertex(gl, point(b), b, s.color, s.normal_scale, s.normal_call);
      lit_vertex(gl, point(c), c, s.color, s.normal_scale, s.normal_call);
    }
  };
  for (int i = 0; i < s.stacks; ++i) {
    for (int j = 0; j < s.slices; ++j) {
      // (i, j) -> (i, j+1) -> (i+1, j+1) is counter-clockwise from outside.
      if (i != 0) tri(unit(i, j), unit(i, j + 1), unit(i + 1, j + 1));
      if (i != s.stacks - 1) tri(unit(i, j), unit(i + 1, j + 1), unit(i + 1, j));
    }
  }
  gl.End();
}

// A horizontal plane y = `y` over [x0,x1] x [z0,z1] facing +y, as GL_TRIANGLE_STRIPs
// or GL_QUAD_STRIPs (one per row) or GL_QUADS.
struct GridSpec {
  float x0 = -2.5f, x1 = 2.5f, z0 = -2.5f, z1 = 2.5f, y = -1.0f;
  int nx = 24, nz = 24;
  GLenum mode = GL_TRIANGLE_STRIP;
  ColorFn color;
};

void grid(const GLDispatch& gl, const GridSpec& g) {
  const V3 up{0.0f, 1.0f, 0.0f};
  auto at = [&](int i, int k) {
    return v3(g.x0 + (g.x1 - g.x0) * i / g.nx, g.y, g.z0 + (g.z1 - g.z0) * k / g.nz);
  };
  if (g.mode == GL_QUADS) {
    gl.Begin(GL_QUADS);
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        lit_vertex(gl, at(i, k), up, g.color);
        lit_vertex(gl, at(i, k + 1), up, g.color);
        lit_vertex(gl, at(i + 1, k + 1), up, g.color);
        lit_vertex(gl, at(i + 1, k), up, g.color);
      }
    gl.End();
    return;
  }
  for (int k = 0; k < g.nz; ++k) {
    gl.Begin(g.mode);
    for (int i = 0; i <= g.nx; ++i) {
      lit_vertex(gl, at(i, k), up, g.color);
      lit_vertex(gl, at(i, k + 1), up, g.color);
    }
    gl.End();
  }
}

// An open cylinder around the y axis from y0 to y1 with outward normals (front
// faces outside), one GL_QUAD_STRIP per ring.
void cylinder(const GLDispatch& gl, V3 base, float radius, float height, int slices, int rings,
              const ColorFn& color) {
  for (int r = 0; r < rings; ++r) {
    gl.Begin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * kPi * j / slices;
      const V3 n = v3(std::cos(phi), 0.0, std::sin(phi));
      const V3 lo = base + n * radius + V3{0.0f, height * float(r) / float(rings), 0.0f};
      const V3 hi = base + n * radius + V3{0.0f, height * float(r + 1) / float(rings), 0.0f};
      lit_vertex(gl, lo, n, color);
      lit_vertex(gl, hi, n, color);
    }
    gl.End();
  }
}

// A torus around the y axis, one GL_TRIANGLE_STRIP per segment of the ring.
void torus(const GLDispatch& gl, V3 center, float major, float minor, int nu, int nv,
           const ColorFn& color) {
  auto at = [&](int i, int k, V3* n) {
    const double u = 2.0 * kPi * i / nu, v = 2.0 * kPi * k / nv;
    *n = v3(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
    return center + v3((major + minor * std::cos(v)) * std::cos(u), minor * std::sin(v),
                       (major + minor * std::cos(v)) * std::sin(u));
  };
  for (int i = 0; i < nu; ++i) {
    gl.Begin(GL_TRIANGLE_STRIP);
    for (int k = 0; k <= nv; ++k) {
      V3 n;
      V3 p = at(i + 1, k, &n);
      lit_vertex(gl, p, n, color);
      p = at(i, k, &n);
      lit_vertex(gl, p, n, color);
    }
    gl.End();
  }
}

// An axis-aligned cube of half-size `h` as GL_QUADS with face normals.
void cube(const GLDispatch& gl, V3 c, float h, const ColorFn& color) {
  struct Face {
    V3 n, u, v;  // u x v = n, so the corners below run counter-clockwise
  };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  gl.Begin(GL_QUADS);
  for (const Face& f : faces) {
    const V3 center = c + f.n * h;
    lit_vertex(gl, center - f.u * h - f.v * h, f.n, color);
    lit_vertex(gl, center + f.u * h - f.v * h, f.n, color);
    lit_vertex(gl, center + f.u * h + f.v * h, f.n, color);
    lit_vertex(gl, center - f.u * h + f.v * h, f.n, color);
  }
  gl.End();
}

// A regular icosahedron with facet normals or with vertex normals averaged
// over the five faces around each vertex.
void icosahedron(const GLDispatch& gl, V3 c, float r, bool averaged, const ColorFn& color) {
  const double X = 0.525731112119133606, Z = 0.850650808352039932;
  const V3 vdata[12] = {v3(-X, 0, Z), v3(X, 0, Z),  v3(-X, 0, -Z), v3(X, 0, -Z),
                        v3(0, Z, X),  v3(0, Z, -X), v3(0, -Z, X),  v3(0, -Z, -X),
                        v3(Z, X, 0),  v3(-Z, X, 0), v3(Z, -X, 0),  v3(-Z, -X, 0)};
  int tris[20][3] = {{0, 4, 1},  {0, 9, 4},  {9, 5, 4},  {4, 5, 8},  {4, 8, 1},
                     {8, 10, 1}, {8, 3, 10}, {5, 3, 8},  {5, 2, 3},  {2, 7, 3},
                     {7, 10, 3}, {7, 6, 10}, {7, 11, 6}, {11, 0, 6}, {0, 1, 6},
                     {6, 1, 10}, {9, 0, 11}, {9, 11, 2}, {9, 2, 5},  {7, 2, 11}};
  V3 face_n[20], vert_sum[12];
  for (int f = 0; f < 20; ++f) {
    V3 n = cross(vdata[tris[f][1]] - vdata[tris[f][0]], vdata[tris[f][2]] - vdata[tris[f][0]]);
    if (dot(n, vdata[tris[f][0]]) < 0.0) {  // make every face counter-clockwise from outside
      std::swap(tris[f][1], tris[f][2]);
      n = n * -1.0f;
    }
    face_n[f] = normalized(n);
    for (int k = 0; k < 3; ++k) vert_sum[tris[f][k]] = vert_sum[tris[f][k]] + face_n[f];
  }
  gl.Begin(GL_TRIANGLES);
  for (int f = 0; f < 20; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = tris[f][k];
      lit_vertex(gl, c + vdata[v] * r, averaged ? normalized(vert_sum[v]) : face_n[f], color);
    }
  gl.End();
}

// A ribbon along x whose cross-section turns by 180 degrees from end to end,
// so one end shows its front and the other its back. GL_TRIANGLE_STRIP.
void twisted_ribbon(const GLDispatch& gl, float half_length, float half_width, int n,
                    const ColorFn& color) {
  gl.Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= n; ++i) {
    const double x = -half_length + 2.0 * half_length * i / n;
    const double a = kPi * i / n;
    const V3 nrm = v3(0.0, -std::sin(a), std::cos(a));
    const V3 side = v3(0.0, std::cos(a) * half_width, std::sin(a) * half_width);
    const V3 mid = v3(x, 0.0, 0.0);
    lit_vertex(gl, mid + side, nrm, color);
    lit_vertex(gl, mid - side, nrm, color);
  }
  gl.End();
}

// --- State -------------------------------------------------------------------------

void light4(const GLDispatch& gl, GLenum light, GLenum pname, float a, float b, float c,
            float d) {
  const GLfloat v[4] = {a, b, c, d};
  gl.Lightfv(light, pname, v);
}

void light3(const GLDispatch& gl, GLenum light, GLenum pname, float a, float b, float c) {
  const GLfloat v[3] = {a, b, c};
  gl.Lightfv(light, pname, v);
}

void mat4(const GLDispatch& gl, GLenum face, GLenum pname, float a, float b, float c,
          float d = 1.0f) {
  const GLfloat v[4] = {a, b, c, d};
  gl.Materialfv(face, pname, v);
}

void model_ambient(const GLDispatch& gl, float r, float g, float b, float a = 1.0f) {
  const GLfloat v[4] = {r, g, b, a};
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

// A material given as a table row.
struct Material {
  float ambient[4], diffuse[4], specular[4], emission[4];
  float shininess;
};

void set_material(const GLDispatch& gl, GLenum face, const Material& m) {
  gl.Materialfv(face, GL_AMBIENT, m.ambient);
  gl.Materialfv(face, GL_DIFFUSE, m.diffuse);
  gl.Materialfv(face, GL_SPECULAR, m.specular);
  gl.Materialfv(face, GL_EMISSION, m.emission);
  gl.Materialf(face, GL_SHININESS, m.shininess);
}

// Every piece of lighting state back to the GL defaults (the modelview is the
// identity while the light positions are set), and the other state these
// scenes touch: smooth shading, no culling, CCW front faces, depth test on.
void reset_lighting(const GLDispatch& gl) {
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_COLOR_MATERIAL);
  gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  for (int i = 0; i < 8; ++i) {
    const GLenum l = GL_LIGHT0 + i;
    gl.Disable(l);
    const float on = i == 0 ? 1.0f : 0.0f;
    light4(gl, l, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(gl, l, GL_DIFFUSE, on, on, on, 1.0f);
    light4(gl, l, GL_SPECULAR, on, on, on, 1.0f);
    light4(gl, l, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light3(gl, l, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f);
    gl.Lightf(l, GL_SPOT_EXPONENT, 0.0f);
    gl.Lightf(l, GL_SPOT_CUTOFF, 180.0f);
    gl.Lightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
    gl.Lightf(l, GL_LINEAR_ATTENUATION, 0.0f);
    gl.Lightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
  }
  model_ambient(gl, 0.2f, 0.2f, 0.2f, 1.0f);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
  gl.Disable(GL_NORMALIZE);
  gl.Disable(GL_RESCALE_NORMAL);
  gl.Disable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  gl.ShadeModel(GL_SMOOTH);
  gl.Normal3f(0.0f, 0.0f, 1.0f);
  gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
}

// Viewport, a perspective frustum (near 1, vertical half-extent 0.4 at the
// near plane), the lighting defaults, identity modelview and a cleared frame.
void begin_frame(const GLDispatch& gl, int w, int h, Color clear = {0.06f, 0.06f, 0.1f, 1.0f}) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  const double aspect = double(w) / double(h);
  gl.Frustum(-0.4 * aspect, 0.4 * aspect, -0.4, 0.4, 1.0, 30.0);
  reset_lighting(gl);
  clear_all(gl, clear.r, clear.g, clear.b, clear.a);
}

// The common "look down at a floor" view: the camera 5.5 units back, tilted
// down by 32 degrees.
void floor_view(const GLDispatch& gl) {
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0.0f, -0.3f, -5.5f);
  gl.Rotatef(32.0f, 1.0f, 0.0f, 0.0f);
}

// A reddish diffuse material with a white highlight.
void plastic_material(const GLDispatch& gl, GLenum face = GL_FRONT_AND_BACK) {
  mat4(gl, face, GL_AMBIENT, 0.25f, 0.1f, 0.08f);
  mat4(gl, face, GL_DIFFUSE, 0.85f, 0.3f, 0.2f);
  mat4(gl, face, GL_SPECULAR, 0.7f, 0.7f, 0.7f);
  gl.Materialf(face, GL_SHININESS, 32.0f);
}

// --- A single sphere, unlit / flat / smooth ------------------------------------------

void sphere_basic(const GLDispatch& gl, int w, int h, bool lit, GLenum shade) {
  begin_frame(gl, w, h);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(20.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  gl.ShadeModel(shade);
  if (lit) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    plastic_material(gl);
  } else {
    gl.Color3f(0.9f, 0.5f, 0.2f);  // glColor only: a flat disc
  }
  sphere(gl, SphereSpec{});
}

// --- Light types ----------------------------------------------------------------------

// A floor and a sphere under the current lights, in the floor view.
void floor_and_sphere(const GLDispatch& gl, int floor_n = 32) {
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.15f, 0.15f, 0.15f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.75f, 0.75f, 0.7f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
  GridSpec g;
  g.nx = g.nz = floor_n;
  grid(gl, g);
  plastic_material(gl);
  SphereSpec s;
  s.center = V3{0.4f, -0.3f, -0.2f};
  s.radius = 0.7f;
  sphere(gl, s);
}

void directional_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  floor_view(gl);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  // Not unit length: the library normalises a directional position.
  light4(gl, GL_LIGHT0, GL_POSITION, -2.0f, 3.0f, 4.0f, 0.0f);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.85f, 0.8f, 1.0f);
  light4(gl, GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.15f, 1.0f);
  floor_and_sphere(gl, 8);
}

void point_scene(const GLDispatch& gl, int w, int h, float pw) {
  begin_frame(gl, w, h);
  floor_view(gl);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  // (-0.9, 0.2, 0.8) in homogeneous form with weight pw.
  light4(gl, GL_LIGHT0, GL_POSITION, -0.9f * pw, 0.2f * pw, 0.8f * pw, pw);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.95f, 0.85f, 1.0f);
  floor_and_sphere(gl);
}

// A spot light above the floor, pointing down in front of the sphere.
void spot_scene(const GLDispatch& gl, int w, int h, float cutoff, float exponent,
                float ambient = 0.1f) {
  begin_frame(gl, w, h);
  floor_view(gl);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.6f, 1.6f, 0.6f, 1.0f);
  light3(gl, GL_LIGHT0, GL_SPOT_DIRECTION, 0.3f, -2.6f, -0.1f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 0.9f, 1.0f);
  model_ambient(gl, ambient, ambient, 1.2f * ambient);
  if (cutoff == 0.0f) {  // the spot lights nothing: a dim directional light shows the scene
    gl.Enable(GL_LIGHT1);
    light4(gl, GL_LIGHT1, GL_POSITION, 0.5f, 1.0f, 0.8f, 0.0f);
    light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.35f, 0.35f, 0.4f, 1.0f);
  }
  floor_and_sphere(gl, 40);
}

// Spot parameters on directional lights: the cone test uses the light's
// direction, the same for every vertex. LIGHT0 and LIGHT2 are inside their
// cones, LIGHT1 outside.
void spot_directional_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  for (int i = 0; i < 3; ++i) gl.Enable(GL_LIGHT0 + i);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.0f, 0.3f, 1.0f, 0.0f);
  light3(gl, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, -0.2f, -1.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 5.0f);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.8f, 0.7f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, -1.0f, 0.0f, 0.3f, 0.0f);
  light3(gl, GL_LIGHT1, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f);
  gl.Lightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 1.0f, 1.0f);
  light4(gl, GL_LIGHT2, GL_POSITION, 1.0f, 0.5f, 0.5f, 0.0f);
  light3(gl, GL_LIGHT2, GL_SPOT_DIRECTION, -1.0f, -0.3f, -0.5f);
  gl.Lightf(GL_LIGHT2, GL_SPOT_CUTOFF, 60.0f);
  light4(gl, GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);
  light4(gl, GL_LIGHT2, GL_SPECULAR, 0.2f, 0.8f, 0.3f, 1.0f);
  plastic_material(gl);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  sphere(gl, SphereSpec{});
}

// Four spots of different cutoffs on one floor.
void spot_cutoffs_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  floor_view(gl);
  gl.Enable(GL_LIGHTING);
  const float cutoffs[4] = {5.0f, 15.0f, 45.0f, 89.0f};
  const float xs[4] = {-1.6f, -0.5f, 0.6f, 1.7f};
  const Color colours[4] = {{1, 0.3f, 0.3f, 1}, {0.3f, 1, 0.3f, 1}, {0.3f, 0.4f, 1, 1},
                            {0.6f, 0.6f, 0.3f, 1}};
  for (int i = 0; i < 4; ++i) {
    const GLenum l = GL_LIGHT0 + i;
    gl.Enable(l);
    light4(gl, l, GL_POSITION, xs[i], 1.2f, 0.0f, 1.0f);
    light3(gl, l, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.0f);
    gl.Lightf(l, GL_SPOT_CUTOFF, cutoffs[i]);
    gl.Lightf(l, GL_SPOT_EXPONENT, 2.0f);
    light4(gl, l, GL_DIFFUSE, colours[i].r, colours[i].g, colours[i].b, 1.0f);
    light4(gl, l, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  }
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.9f, 0.9f, 0.9f);
  GridSpec g;
  g.nx = g.nz = 48;
  grid(gl, g);
}

// A positional light with the given attenuation over the floor and sphere.
void attenuation_scene(const GLDispatch& gl, int w, int h, float kc, float kl, float kq) {
  begin_frame(gl, w, h);
  floor_view(gl);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.8f, -0.2f, 0.9f, 1.0f);
  light4(gl, GL_LIGHT0, GL_AMBIENT, 0.2f, 0.15f, 0.1f, 1.0f);  // attenuated too
  gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
  gl.Lightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, kq);
  model_ambient(gl, 0.05f, 0.05f, 0.05f);
  floor_and_sphere(gl);
}

// Lights with only an ambient part: one directional, one attenuated point
// light whose ambient contribution falls off over the floor.
void ambient_only_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  floor_view(gl);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_AMBIENT, 0.45f, 0.3f, 0.15f, 1.0f);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
  light4(gl, GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 1.0f, -0.6f, 0.5f, 1.0f);
  light4(gl, GL_LIGHT1, GL_AMBIENT, 0.2f, 0.6f, 1.0f, 1.0f);
  gl.Lightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.3f);
  gl.Lightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.9f);
  model_ambient(gl, 0.1f, 0.1f, 0.1f);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.9f, 0.9f, 0.9f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.2f, 0.2f);  // unused: no light diffuses
  GridSpec g;
  grid(gl, g);
  SphereSpec s;
  s.center = V3{-0.3f, -0.3f, 0.0f};
  s.radius = 0.7f;
  sphere(gl, s);
}

// Eight lights of mixed kinds, positions in world space; `count` of them on.
void mixed_lights(const GLDispatch& gl, int count, int only = -1) {
  struct L {
    float pos[4];
    float diffuse[3], specular[3], ambient[3];
    float dir[3];
    float cutoff, exponent, kc, kl, kq;
  };
  const L lights[8] = {
      // directional, white
      {{-1.0f, 1.5f, 1.0f, 0.0f}, {0.55f, 0.55f, 0.55f}, {0.6f, 0.6f, 0.6f}, {0.05f, 0.05f, 0.05f},
       {0, 0, -1}, 180, 0, 1, 0, 0},
      // point, red
      {{1.5f, 0.5f, 1.0f, 1.0f}, {0.7f, 0.15f, 0.1f}, {0.5f, 0.2f, 0.2f}, {0, 0, 0},
       {0, 0, -1}, 180, 0, 1, 0, 0},
      // spot, green
      {{-1.0f, 2.0f, 0.0f, 1.0f}, {0.15f, 0.8f, 0.25f}, {0.2f, 0.5f, 0.2f}, {0, 0, 0},
       {0.4f, -1.0f, 0.0f}, 25, 8, 1, 0, 0},
      // attenuated point, blue
      {{0.0f, 0.2f, -1.5f, 1.0f}, {0.3f, 0.35f, 1.0f}, {0.3f, 0.3f, 0.6f}, {0.0f, 0.0f, 0.1f},
       {0, 0, -1}, 180, 0, 0.5f, 0.3f, 0.2f},
      // directional from behind, dim yellow
      {{1.0f, 0.2f, -0.5f, 0.0f}, {0.3f, 0.3f, 0.1f}, {0.2f, 0.2f, 0.0f}, {0, 0, 0},
       {0, 0, -1}, 180, 0, 1, 0, 0},
      // attenuated spot, magenta
      {{1.5f, 1.5f, 1.5f, 1.0f}, {0.6f, 0.2f, 0.6f}, {0.4f, 0.1f, 0.4f}, {0, 0, 0},
       {-1.0f, -1.2f, -1.0f}, 40, 2, 1, 0.2f, 0},
      // quadratically attenuated point with ambient, cyan
      {{-1.8f, -0.5f, 1.0f, 1.0f}, {0.2f, 0.6f, 0.6f}, {0.1f, 0.3f, 0.3f}, {0.05f, 0.1f, 0.1f},
       {0, 0, -1}, 180, 0, 1, 0, 0.3f},
      // directional, specular only
      {{0.0f, 1.0f, 0.2f, 0.0f}, {0, 0, 0}, {0.6f, 0.6f, 1.0f}, {0, 0, 0},
       {0, 0, -1}, 180, 0, 1, 0, 0},
  };
  gl.Enable(GL_LIGHTING);
  for (int i = 0; i < 8; ++i) {
    const GLenum l = GL_LIGHT0 + i;
    const L& d = lights[i];
    gl.Lightfv(l, GL_POSITION, d.pos);
    light4(gl, l, GL_DIFFUSE, d.diffuse[0], d.diffuse[1], d.diffuse[2], 1.0f);
    light4(gl, l, GL_SPECULAR, d.specular[0], d.specular[1], d.specular[2], 1.0f);
    light4(gl, l, GL_AMBIENT, d.ambient[0], d.ambient[1], d.ambient[2], 1.0f);
    gl.Lightfv(l, GL_SPOT_DIRECTION, d.dir);
    gl.Lightf(l, GL_SPOT_CUTOFF, d.cutoff);
    gl.Lightf(l, GL_SPOT_EXPONENT, d.exponent);
    gl.Lightf(l, GL_CONSTANT_ATTENUATION, d.kc);
    gl.Lightf(l, GL_LINEAR_ATTENUATION, d.kl);
    gl.Lightf(l, GL_QUADRATIC_ATTENUATION, d.kq);
    if (only >= 0 ? i == only : i < count) gl.Enable(l);
  }
}

void lights_scene(const GLDispatch& gl, int w, int h, int count, int only = -1) {
  begin_frame(gl, w, h);
  floor_view(gl);
  mixed_lights(gl, count, only);
  floor_and_sphere(gl, 24);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.6f, 0.7f, 0.9f);
  icosahedron(gl, V3{-1.1f, -0.45f, 0.6f}, 0.55f, false, nullptr);
}

// --- Light model -------------------------------------------------------------------------

// Six shiny spheres spread over a wide field of view: with a local viewer the
// highlight moves with each sphere's direction from the eye.
void local_viewer_scene(const GLDispatch& gl, int w, int h, bool local) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.3f, 0.6f, 1.0f, 0.0f);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local ? GL_TRUE : GL_FALSE);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.2f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.2f, 0.3f, 0.8f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 1.0f, 1.0f, 1.0f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 3; ++col) {
      SphereSpec s;
      s.center = V3{-1.3f + 1.3f * float(col), -0.55f + 1.1f * float(row), -3.5f};
      s.radius = 0.5f;
      s.slices = 20;
      s.stacks = 14;
      sphere(gl, s);
    }
}

// Front and back materials that look nothing alike.
void two_side_materials(const GLDispatch& gl) {
  mat4(gl, GL_FRONT, GL_AMBIENT, 0.25f, 0.2f, 0.05f);
  mat4(gl, GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.15f);
  mat4(gl, GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.6f);
  gl.Materialf(GL_FRONT, GL_SHININESS, 20.0f);
  mat4(gl, GL_BACK, GL_AMBIENT, 0.05f, 0.1f, 0.3f);
  mat4(gl, GL_BACK, GL_DIFFUSE, 0.2f, 0.4f, 0.95f);
  mat4(gl, GL_BACK, GL_SPECULAR, 0.3f, 0.9f, 0.3f);
  mat4(gl, GL_BACK, GL_EMISSION, 0.05f, 0.0f, 0.1f);
  gl.Materialf(GL_BACK, GL_SHININESS, 5.0f);
}

// An open cylinder tilted towards the viewer, so the inside of the far wall
// (back faces) shows above the near wall.
void tilted_cylinder(const GLDispatch& gl, V3 at, float scale, const ColorFn& color = nullptr) {
  gl.PushMatrix();
  gl.Translatef(at.x, at.y, at.z);
  gl.Rotatef(38.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(20.0f, 0.0f, 1.0f, 0.0f);
  cylinder(gl, V3{0.0f, -0.8f * scale, 0.0f}, 0.8f * scale, 1.6f * scale, 28, 4, color);
  gl.PopMatrix();
}

void two_side_cylinder_scene(const GLDispatch& gl, int w, int h, bool two_side) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.5f, 1.0f, 0.8f, 0.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 0.6f, -0.2f, -1.0f, 0.0f);  // from behind
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side ? GL_TRUE : GL_FALSE);
  two_side_materials(gl);
  tilted_cylinder(gl, V3{0.0f, 0.0f, -4.0f}, 1.0f);
}

void two_side_ribbon_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, -2.0f, 1.0f);  // positional, in front
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  two_side_materials(gl);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(-25.0f, 0.0f, 1.0f, 0.0f);
  gl.Rotatef(15.0f, 1.0f, 0.0f, 0.0f);
  twisted_ribbon(gl, 1.8f, 0.6f, 48, nullptr);
}

// The far half of a sphere: its inside (back faces) faces the viewer.
void two_side_cut_sphere_scene(const GLDispatch& gl, int w, int h, GLenum front_face) {
  begin_frame(gl, w, h);
  gl.FrontFace(front_face);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.8f, 1.2f, 2.5f, 1.0f);
  gl.Enable(GL_LIGHT1);  // from behind the sphere
  light4(gl, GL_LIGHT1, GL_POSITION, -0.4f, 0.5f, -1.0f, 0.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.8f, 0.6f, 0.6f, 1.0f);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  two_side_materials(gl);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(-40.0f, 0.0f, 1.0f, 0.0f);
  gl.Rotatef(20.0f, 1.0f, 0.0f, 0.0f);
  SphereSpec s;
  s.phi0 = kPi;
  s.phi1 = 2.0 * kPi;
  s.slices = 16;
  sphere(gl, s);
}

void separate_specular_scene(const GLDispatch& gl, int w, int h, GLenum shade) {
  begin_frame(gl, w, h);
  gl.ShadeModel(shade);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.5f, 0.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 2.0f, 0.5f, -1.0f, 1.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.5f, 0.3f, 1.0f);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 0.3f, 1.0f);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  // Diffuse near saturation: the summed colour differs from the clamped sum.
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.3f, 0.1f, 0.1f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 1.0f, 0.35f, 0.2f, 0.8f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.9f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 18.0f);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  SphereSpec s;
  s.center = V3{-0.55f, 0.0f, 0.0f};
  s.radius = 0.85f;
  sphere(gl, s);
  mat4(gl, GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.2f, 0.4f);
  gl.Rotatef(30.0f, 1.0f, 1.0f, 0.0f);
  torus(gl, V3{0.9f, 0.0f, 0.0f}, 0.55f, 0.22f, 24, 12, nullptr);
}

void model_ambient_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 1.0f, 0.5f, 0.6f, 0.0f);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 0.35f, 0.35f, 0.35f, 1.0f);
  model_ambient(gl, 0.55f, 0.2f, 0.4f, 0.6f);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.9f, 0.8f, 0.5f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.7f, 0.7f, 0.9f);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  sphere(gl, SphereSpec{});
}

// --- Colour material -----------------------------------------------------------------------

// Three cylinders with colour material on GL_FRONT, GL_BACK and
// GL_FRONT_AND_BACK in `mode`, with per-vertex colours around each cylinder.
// The GL_FRONT and GL_FRONT_AND_BACK ones are lit two-sided, so both material
// sets show. The GL_BACK one is lit one-sided: its back material must not
// leak into the front. (Mesa 22.3 llvmpipe does not apply GL_BACK-only colour
// material under two-sided lighting reliably: the inside shows a constant
// colour that depends on earlier frames, so that case is left out.)
// Each cylinder starts from two_side_materials(), which leaves the front
// emission alone: after the GL_FRONT cylinder in GL_EMISSION mode it keeps the
// last tracked colour, as GL says it should.
void color_material_scene(const GLDispatch& gl, int w, int h, GLenum mode) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.5f, 1.0f, 0.8f, 1.0f);
  light4(gl, GL_LIGHT0, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 0.6f, -0.2f, -1.0f, 0.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1.0f);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  const float scale = mode == GL_EMISSION ? 0.6f : 1.0f;
  const ColorFn colours = [scale](V3 p, V3 n) {
    Color c = hue_around_y(p, n);
    return Color{c.r * scale, c.g * scale, c.b * scale, 0.4f + 0.5f * (p.y + 0.5f)};
  };
  const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  for (int i = 0; i < 3; ++i) {
    gl.Disable(GL_COLOR_MATERIAL);
    gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, faces[i] == GL_BACK ? GL_FALSE : GL_TRUE);
    two_side_materials(gl);
    gl.ColorMaterial(faces[i], mode);
    gl.Enable(GL_COLOR_MATERIAL);
    tilted_cylinder(gl, V3{-1.25f + 1.25f * float(i), 0.0f, -4.0f}, 0.55f, colours);
  }
  gl.Disable(GL_COLOR_MATERIAL);
}

// The everyday use: glEnable(GL_COLOR_MATERIAL) with the default
// (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) and a colour per vertex.
void color_material_default_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 25.0f);
  gl.Enable(GL_COLOR_MATERIAL);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(30.0f, 0.0f, 1.0f, 0.0f);
  SphereSpec s;
  s.color = normal_rainbow;
  sphere(gl, s);
  gl.Disable(GL_COLOR_MATERIAL);
}

// --- Materials --------------------------------------------------------------------------------

void emission_only_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.0f, 0.0f, 0.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 0.7f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_EMISSION, 0.3f, 0.8f, 0.45f);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  sphere(gl, SphereSpec{});
  mat4(gl, GL_FRONT_AND_BACK, GL_EMISSION, 0.9f, 0.3f, 0.6f);
  torus(gl, V3{0.0f, 0.0f, 0.0f}, 1.2f, 0.15f, 32, 8, nullptr);
}

// Two rows of four spheres: shininess 0, 1, 10, 128 and 0.5, 4, 50, 127.5.
void shininess_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.05f, 0.05f, 0.1f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.2f, 0.25f, 0.5f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.9f);
  const float shininess[2][4] = {{0.0f, 1.0f, 10.0f, 128.0f}, {0.5f, 4.0f, 50.0f, 127.5f}};
  gl.Translatef(0.0f, 0.0f, -4.0f);
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 4; ++col) {
      gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess[row][col]);
      SphereSpec s;
      s.center = V3{-1.65f + 1.1f * float(col), 0.55f - 1.1f * float(row), 0.0f};
      s.radius = 0.5f;
      s.slices = 20;
      s.stacks = 14;
      sphere(gl, s);
    }
}

// Twelve materials in a 4 x 3 grid of spheres.
void materials_grid_scene(const GLDispatch& gl, int w, int h) {
  static const Material table[12] = {
      // brass
      {{0.329412f, 0.223529f, 0.027451f, 1}, {0.780392f, 0.568627f, 0.113725f, 1},
       {0.992157f, 0.941176f, 0.807843f, 1}, {0, 0, 0, 1}, 27.8974f},
      // bronze
      {{0.2125f, 0.1275f, 0.054f, 1}, {0.714f, 0.4284f, 0.18144f, 1},
       {0.393548f, 0.271906f, 0.166721f, 1}, {0, 0, 0, 1}, 25.6f},
      // chrome
      {{0.25f, 0.25f, 0.25f, 1}, {0.4f, 0.4f, 0.4f, 1}, {0.774597f, 0.774597f, 0.774597f, 1},
       {0, 0, 0, 1}, 76.8f},
      // copper
      {{0.19125f, 0.0735f, 0.0225f, 1}, {0.7038f, 0.27048f, 0.0828f, 1},
       {0.256777f, 0.137622f, 0.086014f, 1}, {0, 0, 0, 1}, 12.8f},
      // gold
      {{0.24725f, 0.1995f, 0.0745f, 1}, {0.75164f, 0.60648f, 0.22648f, 1},
       {0.628281f, 0.555802f, 0.366065f, 1}, {0, 0, 0, 1}, 51.2f},
      // emerald
      {{0.0215f, 0.1745f, 0.0215f, 0.55f}, {0.07568f, 0.61424f, 0.07568f, 0.55f},
       {0.633f, 0.727811f, 0.633f, 0.55f}, {0, 0, 0, 1}, 76.8f},
      // jade
      {{0.135f, 0.2225f, 0.1575f, 0.95f}, {0.54f, 0.89f, 0.63f, 0.95f},
       {0.316228f, 0.316228f, 0.316228f, 0.95f}, {0, 0, 0, 1}, 12.8f},
      // obsidian
      {{0.05375f, 0.05f, 0.06625f, 0.82f}, {0.18275f, 0.17f, 0.22525f, 0.82f},
       {0.332741f, 0.328634f, 0.346435f, 0.82f}, {0, 0, 0, 1}, 38.4f},
      // pearl
      {{0.25f, 0.20725f, 0.20725f, 0.922f}, {1.0f, 0.829f, 0.829f, 0.922f},
       {0.296648f, 0.296648f, 0.296648f, 0.922f}, {0, 0, 0, 1}, 11.264f},
      // ruby
      {{0.1745f, 0.01175f, 0.01175f, 0.55f}, {0.61424f, 0.04136f, 0.04136f, 0.55f},
       {0.727811f, 0.626959f, 0.626959f, 0.55f}, {0, 0, 0, 1}, 76.8f},
      // turquoise
      {{0.1f, 0.18725f, 0.1745f, 0.8f}, {0.396f, 0.74151f, 0.69102f, 0.8f},
       {0.297254f, 0.30829f, 0.306678f, 0.8f}, {0, 0, 0, 1}, 12.8f},
      // glowing lava: emission
      {{0.1f, 0.02f, 0.0f, 1}, {0.5f, 0.1f, 0.02f, 1}, {0.3f, 0.3f, 0.2f, 1},
       {0.35f, 0.08f, 0.0f, 1}, 20.0f},
  };
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.2f, 1.0f, 0.0f);
  light4(gl, GL_LIGHT0, GL_AMBIENT, 0.4f, 0.4f, 0.4f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 2.0f, -1.0f, 1.0f, 1.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
  gl.Translatef(0.0f, 0.0f, -4.2f);
  for (int i = 0; i < 12; ++i) {
    set_material(gl, GL_FRONT, table[i]);
    SphereSpec s;
    s.center = V3{-1.65f + 1.1f * float(i % 4), 1.05f - 1.05f * float(i / 4), 0.0f};
    s.radius = 0.47f;
    s.slices = 20;
    s.stacks = 14;
    sphere(gl, s);
  }
}

// --- Normals and scaling ------------------------------------------------------------------------

enum class NormalFix { none, normalize, rescale };

void enable_fix(const GLDispatch& gl, NormalFix fix) {
  if (fix == NormalFix::normalize) gl.Enable(GL_NORMALIZE);
  if (fix == NormalFix::rescale) gl.Enable(GL_RESCALE_NORMAL);
}

// Two spheres drawn under a scaled modelview: non-uniform (1.6, 0.6, 1) and
// (0.6, 1.3, 0.8), or uniform 0.5 and 1.7.
void scaled_scene(const GLDispatch& gl, int w, int h, bool uniform, NormalFix fix) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.6f, 0.8f, 1.0f, 0.0f);
  plastic_material(gl);
  enable_fix(gl, fix);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.PushMatrix();
  gl.Translatef(-0.9f, 0.0f, 0.0f);
  gl.Rotatef(25.0f, 0.0f, 0.0f, 1.0f);
  if (uniform)
    gl.Scalef(0.5f, 0.5f, 0.5f);
  else
    gl.Scalef(0.6f, 1.3f, 0.8f);
  sphere(gl, SphereSpec{});
  gl.PopMatrix();
  gl.Translatef(0.9f, 0.0f, 0.0f);
  if (uniform)
    gl.Scalef(0.85f, 0.85f, 0.85f);
  else
    gl.Scalef(0.8f, 0.5f, 0.5f);
  gl.Rotatef(-30.0f, 1.0f, 0.0f, 0.0f);
  sphere(gl, SphereSpec{});
}

// Spheres whose normals have length 0.5 (left) and 3 (right).
void unnormalized_scene(const GLDispatch& gl, int w, int h, bool normalize, bool positional) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  if (positional)
    light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.5f, -1.0f, 1.0f);
  else
    light4(gl, GL_LIGHT0, GL_POSITION, -0.6f, 0.8f, 1.0f, 0.0f);
  plastic_material(gl);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.45f, 0.2f, 0.15f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f);
  if (normalize) gl.Enable(GL_NORMALIZE);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  SphereSpec s;
  s.radius = 0.8f;
  s.center = V3{-0.9f, 0.0f, 0.0f};
  s.normal_scale = 0.5f;
  sphere(gl, s);
  s.center = V3{0.9f, 0.0f, 0.0f};
  s.normal_scale = 3.0f;
  sphere(gl, s);
}

// The same sphere with normals from each glNormal3* variant (the byte and
// short ones quantise visibly).
void normal_formats_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.7f, 0.6f, 1.0f, 0.0f);
  plastic_material(gl);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  const NormalCall calls[10] = {NormalCall::f,  NormalCall::fv, NormalCall::d, NormalCall::dv,
                                NormalCall::b,  NormalCall::bv, NormalCall::s, NormalCall::sv,
                                NormalCall::i,  NormalCall::iv};
  for (int i = 0; i < 10; ++i) {
    SphereSpec s;
    s.center = V3{-1.7f + 0.85f * float(i % 5), 0.5f - 1.0f * float(i / 5), 0.0f};
    s.radius = 0.42f;
    s.slices = 16;
    s.stacks = 10;
    s.normal_call = calls[i];
    sphere(gl, s);
  }
}

// --- Where the light position is specified ---------------------------------------------------------

enum class LightFrame { eye, world, object };

// A floor, a sphere and a cube; the "model" transform rotates and moves the
// sphere and cube. The point light and the spot are specified in the eye
// (before the viewing transform), world (after it) or object (after the model
// transform) frame.
void light_frame_scene(const GLDispatch& gl, int w, int h, LightFrame frame) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  auto specify = [&] {
    light4(gl, GL_LIGHT0, GL_POSITION, 0.8f, 0.9f, 0.7f, 1.0f);
    light4(gl, GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.75f, 0.6f, 1.0f);
    light4(gl, GL_LIGHT1, GL_POSITION, -1.0f, 1.2f, 0.5f, 1.0f);
    light3(gl, GL_LIGHT1, GL_SPOT_DIRECTION, 0.4f, -0.8f, -0.6f);
    gl.Lightf(GL_LIGHT1, GL_SPOT_CUTOFF, 35.0f);
    gl.Lightf(GL_LIGHT1, GL_SPOT_EXPONENT, 4.0f);
    light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
    light4(gl, GL_LIGHT1, GL_SPECULAR, 0.3f, 0.5f, 0.9f, 1.0f);
  };
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  if (frame == LightFrame::eye) specify();
  // Viewing transform, gluLookAt-like.
  gl.Translatef(0.0f, -0.2f, -5.5f);
  gl.Rotatef(30.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  if (frame == LightFrame::world) specify();
  GridSpec g;
  g.nx = g.nz = 32;
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.7f, 0.7f, 0.7f);
  grid(gl, g);
  // Model transform.
  gl.Translatef(0.3f, -0.2f, 0.2f);
  gl.Rotatef(70.0f, 0.0f, 1.0f, 0.0f);
  gl.Rotatef(-20.0f, 1.0f, 0.0f, 0.0f);
  if (frame == LightFrame::object) specify();
  plastic_material(gl);
  SphereSpec s;
  s.center = V3{-0.6f, 0.0f, 0.0f};
  s.radius = 0.6f;
  sphere(gl, s);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.7f, 0.4f);
  cube(gl, V3{0.7f, -0.2f, 0.0f}, 0.45f, nullptr);
}

// The spot direction is given under a rotated modelview (it is transformed by
// its upper 3x3), then the view changes.
void spot_direction_rotated_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Translatef(0.2f, 0.3f, -1.0f);
  gl.Rotatef(40.0f, 0.0f, 0.0f, 1.0f);
  gl.Rotatef(-25.0f, 1.0f, 0.0f, 0.0f);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
  light3(gl, GL_LIGHT0, GL_SPOT_DIRECTION, -0.15f, 0.3f, -1.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 15.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
  model_ambient(gl, 0.08f, 0.08f, 0.08f);
  floor_view(gl);
  floor_and_sphere(gl, 40);
}

// --- Facet against averaged normals ----------------------------------------------------------------

void coarse_scene(const GLDispatch& gl, int w, int h, bool averaged) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.7f, 0.9f, 1.0f, 0.0f);
  plastic_material(gl);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(15.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(20.0f, 0.0f, 1.0f, 0.0f);
  icosahedron(gl, V3{-0.9f, 0.0f, 0.0f}, 0.8f, averaged, nullptr);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.6f, 0.85f);
  SphereSpec s;
  s.center = V3{0.9f, 0.0f, 0.0f};
  s.radius = 0.8f;
  s.slices = 6;
  s.stacks = 4;
  s.facet = !averaged;
  s.triangles = true;
  sphere(gl, s);
}

// --- Object-space lighting ------------------------------------------------------------------------

enum class ObjSpace { rotate_translate, forced_eye, load_matrix, ortho_rotate };

// Directional lights only, infinite viewer, single colour and a modelview that
// only rotates and translates: Mesa may light in object space. `forced_eye`
// adds glScalef(1, 1, 1.0001), which makes it light in eye space.
void object_space_scene(const GLDispatch& gl, int w, int h, ObjSpace variant) {
  begin_frame(gl, w, h);
  if (variant == ObjSpace::ortho_rotate) {
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    const double aspect = double(w) / double(h);
    gl.Ortho(-2.0 * aspect, 2.0 * aspect, -2.0, 2.0, -3.0, 3.0);
    gl.MatrixMode(GL_MODELVIEW);
  }
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.6f, 0.9f, 1.0f, 0.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 1.0f, -0.3f, 0.4f, 0.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 0.6f, 1.0f);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.5f, 0.5f, 0.9f, 1.0f);
  plastic_material(gl);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0f);
  switch (variant) {
    case ObjSpace::rotate_translate:
    case ObjSpace::forced_eye:
      gl.Translatef(0.1f, -0.1f, -4.5f);
      gl.Rotatef(35.0f, 1.0f, 0.0f, 0.0f);
      gl.Rotatef(-50.0f, 0.0f, 1.0f, 0.0f);
      break;
    case ObjSpace::load_matrix: {
      // The same kind of matrix, but loaded: its type is found by analysis.
      const double a = 35.0 * kPi / 180.0, b = -50.0 * kPi / 180.0;
      const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
      // Rx(a) * Ry(b), column-major, translation (0.1, -0.1, -4.5).
      const GLfloat m[16] = {float(cb),      float(sa * sb), float(-ca * sb), 0.0f,
                             0.0f,           float(ca),      float(sa),       0.0f,
                             float(sb),      float(-sa * cb), float(ca * cb), 0.0f,
                             0.1f,           -0.1f,          -4.5f,           1.0f};
      gl.LoadMatrixf(m);
      break;
    }
    case ObjSpace::ortho_rotate:
      gl.Rotatef(35.0f, 1.0f, 0.0f, 0.0f);
      gl.Rotatef(-50.0f, 0.0f, 1.0f, 0.0f);
      break;
  }
  if (variant == ObjSpace::forced_eye) gl.Scalef(1.0f, 1.0f, 1.0001f);
  SphereSpec s;
  s.center = V3{-0.8f, 0.3f, 0.0f};
  s.radius = 0.75f;
  sphere(gl, s);
  gl.PushMatrix();
  gl.Translatef(0.9f, 0.2f, 0.3f);
  gl.Rotatef(33.0f, 0.3f, 1.0f, 0.2f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.75f, 0.4f);
  icosahedron(gl, V3{0.0f, 0.0f, 0.0f}, 0.6f, true, nullptr);
  gl.PopMatrix();
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.7f, 0.7f, 0.7f);
  GridSpec g;
  g.x0 = g.z0 = -1.8f;
  g.x1 = g.z1 = 1.8f;
  g.y = -0.6f;
  g.nx = g.nz = 10;
  grid(gl, g);
}

// --- glMaterial between glBegin and glEnd ---------------------------------------------------------

void material_in_begin_end_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.5f, 1.0f, 1.0f, 0.0f);
  plastic_material(gl);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(20.0f, 1.0f, 0.0f, 0.0f);
  // A sphere whose diffuse colour changes per vertex inside each strip, and
  // whose shininess and specular change per strip (also mid-strip).
  const int slices = 24, stacks = 16;
  auto unit = [&](int i, int j) {
    const double t = kPi * i / stacks, phi = 2.0 * kPi * j / slices;
    return v3(std::sin(t) * std::cos(phi), std::cos(t), std::sin(t) * std::sin(phi));
  };
  for (int i = 0; i < stacks; ++i) {
    gl.Begin(GL_QUAD_STRIP);
    gl.Materialf(GL_FRONT, GL_SHININESS, 4.0f + 8.0f * float(i));
    for (int j = 0; j <= slices; ++j) {
      if (j % 3 == 0) {
        const GLfloat d[4] = {0.5f + 0.45f * std::sin(0.5f * float(j)), 0.3f + 0.04f * float(i),
                              0.5f + 0.45f * std::cos(0.3f * float(j)), 1.0f};
        gl.Materialfv(GL_FRONT, GL_DIFFUSE, d);
      }
      if (j == slices / 2) mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.2f, 0.9f, 0.2f);
      if (j == 0) mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f);
      const V3 a = unit(i + 1, j), b = unit(i, j);
      lit_vertex(gl, a, a, nullptr);
      lit_vertex(gl, b, b, nullptr);
    }
    gl.End();
  }
  // A triangle fan with ambient, emission and GL_AMBIENT_AND_DIFFUSE changes.
  gl.Begin(GL_TRIANGLE_FAN);
  mat4(gl, GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f);
  gl.Normal3f(0.0f, 0.0f, 1.0f);
  gl.Vertex3f(-1.5f, -1.2f, 0.5f);
  for (int k = 0; k <= 6; ++k) {
    const double a = kPi * 0.5 * k / 6;
    if (k % 2 == 0)
      mat4(gl, GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f * float(k), 0.9f - 0.1f * float(k), 0.4f);
    else
      mat4(gl, GL_FRONT, GL_EMISSION, 0.1f * float(k), 0.0f, 0.2f);
    gl.Normal3f(float(0.5 * std::cos(a)), float(0.5 * std::sin(a)), 0.7f);
    gl.Vertex3f(-1.5f + 0.9f * float(std::cos(a)), -1.2f + 0.9f * float(std::sin(a)), 0.5f);
  }
  gl.End();
  mat4(gl, GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f);
}

// --- Other primitives with depth test; flat shading --------------------------------------------------

void quads_depth_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.5f, 2.0f, 1.0f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 1.0f, 0.3f, 1.0f, 0.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.5f, 1.0f);
  plastic_material(gl);
  gl.Translatef(0.0f, 0.0f, -5.0f);
  gl.Rotatef(25.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(35.0f, 0.0f, 1.0f, 0.0f);
  cube(gl, V3{-0.3f, 0.0f, 0.0f}, 0.8f, nullptr);
  gl.Rotatef(45.0f, 0.0f, 0.0f, 1.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.2f, 0.6f, 0.9f);
  cube(gl, V3{0.6f, 0.3f, 0.3f}, 0.6f, nullptr);  // interpenetrates the first
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.6f);
  GridSpec g;
  g.mode = GL_QUADS;
  g.x0 = g.z0 = -2.0f;
  g.x1 = g.z1 = 2.0f;
  g.y = -0.5f;
  g.nx = g.nz = 12;
  grid(gl, g);  // cuts through both cubes
}

void tristrip_depth_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -0.5f, 1.0f, 1.0f, 0.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 1.5f, -1.0f, 0.5f, 1.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.2f, 0.6f, 1.0f);
  gl.Lightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
  plastic_material(gl);
  gl.Translatef(0.0f, 0.0f, -4.5f);
  gl.Rotatef(50.0f, 1.0f, 0.0f, 0.0f);
  torus(gl, V3{-0.45f, 0.0f, 0.0f}, 0.9f, 0.3f, 32, 16, nullptr);
  gl.Rotatef(90.0f, 1.0f, 0.0f, 0.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.25f, 0.7f, 0.35f);
  torus(gl, V3{0.45f, 0.0f, 0.0f}, 0.9f, 0.3f, 32, 16, nullptr);  // linked rings
}

// Flat-shaded lighting: every primitive type with widely varying per-vertex
// normals, so the provoking vertex's lit colour decides each face.
void flat_provoking_scene(const GLDispatch& gl, int w, int h, bool two_side) {
  begin_frame(gl, w, h);
  gl.ShadeModel(GL_FLAT);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 2.0f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 1.0f, -0.5f, 0.5f, 0.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.4f, 0.8f, 1.0f);
  if (two_side) {
    gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    two_side_materials(gl);
  } else {
    plastic_material(gl);
  }
  gl.Translatef(0.0f, 0.0f, -4.0f);
  if (two_side) gl.Rotatef(160.0f, 0.0f, 1.0f, 0.0f);  // mostly the back faces
  uint32_t state = 12345u;
  auto rnd = [&state] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  auto vertex = [&](float x, float y) {
    gl.Normal3f(rnd() * 2.0f - 1.0f, rnd() * 2.0f - 1.0f, 0.3f + rnd());
    gl.Vertex3f(x, y, 0.2f * (rnd() - 0.5f));
  };
  const GLenum modes[6] = {GL_TRIANGLES,  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                           GL_QUADS,      GL_QUAD_STRIP,     GL_POLYGON};
  gl.Enable(GL_NORMALIZE);
  for (int m = 0; m < 6; ++m) {
    const float cx = -1.2f + 1.2f * float(m % 3), cy = 0.6f - 1.2f * float(m / 3);
    gl.Begin(modes[m]);
    switch (modes[m]) {
      case GL_TRIANGLES:
        for (int k = 0; k < 3; ++k) {
          vertex(cx - 0.5f, cy - 0.5f + 0.33f * float(k));
          vertex(cx + 0.5f, cy - 0.4f + 0.33f * float(k));
          vertex(cx, cy - 0.2f + 0.33f * float(k));
        }
        break;
      case GL_TRIANGLE_STRIP:
      case GL_QUAD_STRIP:
        for (int k = 0; k < 5; ++k) {
          vertex(cx - 0.5f + 0.25f * float(k), cy - 0.5f);
          vertex(cx - 0.5f + 0.25f * float(k), cy + 0.5f);
        }
        break;
      case GL_TRIANGLE_FAN:
      case GL_POLYGON:
        if (modes[m] == GL_TRIANGLE_FAN) vertex(cx, cy);
        for (int k = 0; k < 7; ++k) {
          const double a = 2.0 * kPi * k / 7.0;
          vertex(cx + 0.5f * float(std::cos(a)), cy + 0.5f * float(std::sin(a)));
        }
        if (modes[m] == GL_TRIANGLE_FAN) vertex(cx + 0.5f, cy);
        break;
      case GL_QUADS:
        for (int k = 0; k < 2; ++k) {
          const float x0 = cx - 0.5f + 0.5f * float(k);
          vertex(x0, cy - 0.5f);
          vertex(x0 + 0.45f, cy - 0.5f);
          vertex(x0 + 0.45f, cy + 0.5f);
          vertex(x0, cy + 0.5f);
        }
        break;
      default: break;
    }
    gl.End();
  }
}

// --- Entry-point variants, queries and errors -------------------------------------------------------

// Lights and materials set through the integer and scalar entry points:
// glLightiv colours map [-2^31, 2^31-1] to [-1, 1]; positions are not scaled.
void integer_params_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT2);
  const GLint half = INT_MAX / 2;
  const GLint diffuse[4] = {INT_MAX, half, half / 2, INT_MAX};
  gl.Lightiv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  const GLint position[4] = {-2, 3, 4, 0};
  gl.Lightiv(GL_LIGHT0, GL_POSITION, position);
  const GLint pos2[4] = {2, 1, 1, 1};
  gl.Lightiv(GL_LIGHT2, GL_POSITION, pos2);
  const GLint spot_dir[3] = {-2, -1, -5};
  gl.Lightiv(GL_LIGHT2, GL_SPOT_DIRECTION, spot_dir);
  gl.Lighti(GL_LIGHT2, GL_SPOT_CUTOFF, 30);
  gl.Lighti(GL_LIGHT2, GL_SPOT_EXPONENT, 5);
  gl.Lighti(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 1);
  const GLint d2[4] = {half / 3, half, half, INT_MAX};
  gl.Lightiv(GL_LIGHT2, GL_DIFFUSE, d2);
  gl.Lightiv(GL_LIGHT2, GL_SPECULAR, d2);
  const GLint amb[4] = {half / 4, half / 8, half / 3, INT_MAX};
  gl.LightModeliv(GL_LIGHT_MODEL_AMBIENT, amb);
  gl.LightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
  const GLint one = 1;
  gl.LightModeliv(GL_LIGHT_MODEL_TWO_SIDE, &one);
  const GLint mat_ad[4] = {half + half / 2, half, INT_MAX / 5, INT_MAX};
  gl.Materialiv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_ad);
  const GLint mat_s[4] = {INT_MAX, INT_MAX, INT_MAX, INT_MAX};
  gl.Materialiv(GL_FRONT, GL_SPECULAR, mat_s);
  gl.Materiali(GL_FRONT, GL_SHININESS, 30);
  const GLint mat_e[4] = {0, 0, half / 4, INT_MAX};
  gl.Materialiv(GL_BACK, GL_EMISSION, mat_e);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  SphereSpec s;
  s.center = V3{-0.7f, 0.0f, 0.0f};
  sphere(gl, s);
  tilted_cylinder(gl, V3{1.0f, 0.0f, 0.0f}, 0.6f);
}

// Lighting state read back with glGetLight*/glGetMaterial*/glGet* and shown
// as the colours of unlit cells (value v -> 0.5 + 0.25 v).
void queries_scene(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  reset_lighting(gl);
  gl.GetError();
  // State to query: set under a rotated and translated modelview.
  gl.Translatef(1.0f, -2.0f, 0.5f);
  gl.Rotatef(30.0f, 0.0f, 0.0f, 1.0f);
  gl.Rotatef(-45.0f, 1.0f, 0.0f, 0.0f);
  light4(gl, GL_LIGHT3, GL_POSITION, 0.5f, 0.25f, -0.75f, 1.0f);
  light4(gl, GL_LIGHT4, GL_POSITION, 1.0f, 2.0f, 3.0f, 0.0f);
  light3(gl, GL_LIGHT3, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.5f);
  gl.Lightf(GL_LIGHT3, GL_SPOT_CUTOFF, 42.5f);
  gl.Lightf(GL_LIGHT3, GL_SPOT_EXPONENT, 17.25f);
  gl.Lightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 0.375f);
  light4(gl, GL_LIGHT3, GL_DIFFUSE, 0.3f, -0.2f, 0.9f, 0.6f);
  mat4(gl, GL_BACK, GL_SPECULAR, 0.1f, 0.7f, 0.35f, 0.8f);
  gl.Materialf(GL_BACK, GL_SHININESS, 66.5f);
  mat4(gl, GL_FRONT, GL_EMISSION, -0.25f, 0.5f, 0.125f, 1.0f);
  gl.ColorMaterial(GL_BACK, GL_SPECULAR);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  gl.Enable(GL_LIGHT6);
  std::vector<float> values;
  auto add = [&values](const float* v, int n) { values.insert(values.end(), v, v + n); };
  auto add_i = [&values](const GLint* v, int n, double scale) {
    for (int k = 0; k < n; ++k) values.push_back(float(double(v[k]) * scale));
  };
  GLfloat f[4];
  GLint iv[4];
  gl.GetLightfv(GL_LIGHT3, GL_POSITION, f); add(f, 4);
  gl.GetLightfv(GL_LIGHT4, GL_POSITION, f); add(f, 4);
  gl.GetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, f); add(f, 3);
  gl.GetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, f); values.push_back(f[0] / 90.0f);
  gl.GetLightfv(GL_LIGHT3, GL_SPOT_EXPONENT, f); values.push_back(f[0] / 64.0f);
  gl.GetLightfv(GL_LIGHT3, GL_LINEAR_ATTENUATION, f); add(f, 1);
  gl.GetLightfv(GL_LIGHT3, GL_CONSTANT_ATTENUATION, f); add(f, 1);
  gl.GetLightfv(GL_LIGHT3, GL_DIFFUSE, f); add(f, 4);
  gl.GetLightfv(GL_LIGHT0, GL_SPECULAR, f); add(f, 4);
  gl.GetLightfv(GL_LIGHT1, GL_SPECULAR, f); add(f, 4);
  gl.GetLightiv(GL_LIGHT3, GL_DIFFUSE, iv); add_i(iv, 4, 1.0 / 2147483647.0);
  gl.GetLightiv(GL_LIGHT3, GL_POSITION, iv); add_i(iv, 4, 0.25);
  gl.GetLightiv(GL_LIGHT3, GL_SPOT_CUTOFF, iv); add_i(iv, 1, 1.0 / 90.0);
  gl.GetLightiv(GL_LIGHT3, GL_SPOT_EXPONENT, iv); add_i(iv, 1, 1.0 / 64.0);
  gl.GetMaterialfv(GL_BACK, GL_SPECULAR, f); add(f, 4);
  gl.GetMaterialfv(GL_BACK, GL_SHININESS, f); values.push_back(f[0] / 128.0f);
  gl.GetMaterialfv(GL_FRONT, GL_EMISSION, f); add(f, 4);
  gl.GetMaterialfv(GL_FRONT, GL_AMBIENT, f); add(f, 4);
  gl.GetMaterialiv(GL_FRONT, GL_EMISSION, iv); add_i(iv, 4, 1.0 / 2147483647.0);
  gl.GetMaterialiv(GL_BACK, GL_SHININESS, iv); add_i(iv, 1, 1.0 / 128.0);
  gl.GetFloatv(GL_LIGHT_MODEL_AMBIENT, f); add(f, 4);
  GLint n = 0;
  gl.GetIntegerv(GL_MAX_LIGHTS, &n); values.push_back(float(n) / 16.0f);
  gl.GetIntegerv(GL_COLOR_MATERIAL_FACE, &n); values.push_back(float(n & 0xff) / 255.0f);
  gl.GetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &n); values.push_back(float(n & 0xff) / 255.0f);
  gl.GetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &n); values.push_back(float(n & 0xff) / 255.0f);
  GLboolean b = GL_FALSE;
  gl.GetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b); values.push_back(b ? 1.0f : 0.0f);
  gl.GetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b); values.push_back(b ? 1.0f : 0.0f);
  values.push_back(gl.IsEnabled(GL_LIGHT6) ? 1.0f : 0.0f);
  values.push_back(gl.IsEnabled(GL_LIGHT5) ? 1.0f : 0.0f);
  values.push_back(float(gl.GetError() & 0xff) / 255.0f);
  // Draw the values, unlit, three to a cell (r, g, b).
  reset_lighting(gl);
  gl.Disable(GL_DEPTH_TEST);
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const int cols = 6, cell_w = w / cols, cell_h = 12;
  auto value = [&values](size_t k) {
    return k < values.size() ? 0.5f + 0.25f * values[k] : 0.0f;
  };
  for (size_t k = 0, cell = 0; k < values.size(); k += 3, ++cell) {
    const float x = float(int(cell % cols) * cell_w), y = float(h - cell_h * (int(cell / cols) + 1));
    gl.Color3f(value(k), value(k + 1), value(k + 2));
    gl.Begin(GL_QUADS);
    gl.Vertex2f(x, y);
    gl.Vertex2f(x + float(cell_w - 1), y);
    gl.Vertex2f(x + float(cell_w - 1), y + float(cell_h - 1));
    gl.Vertex2f(x, y + float(cell_h - 1));
    gl.End();
  }
}

// Invalid lighting calls: each error code is shown as a cell, and the lit
// sphere drawn afterwards shows that the rejected calls changed nothing.
void errors_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.GetError();
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, -1.5f, 1.5f, 2.0f, 1.0f);
  light3(gl, GL_LIGHT0, GL_SPOT_DIRECTION, 1.5f, -1.8f, -6.0f);  // at the sphere
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.0f);
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
  plastic_material(gl);
  std::vector<GLenum> errors;
  auto check = [&] { errors.push_back(gl.GetError()); };
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0f); check();
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0f); check();
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0f); check();
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, -0.5f); check();
  gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1.0f); check();
  gl.Lightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -0.1f); check();
  gl.Lightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f); check();
  gl.Lightf(GL_LIGHT0, GL_SHININESS, 1.0f); check();
  gl.Materialf(GL_FRONT, GL_SHININESS, 200.0f); check();
  gl.Materialf(GL_FRONT, GL_SHININESS, -3.0f); check();
  gl.Materialf(GL_FRONT, GL_SPOT_EXPONENT, 3.0f); check();
  gl.ColorMaterial(GL_FRONT, GL_SHININESS); check();
  gl.ColorMaterial(GL_LIGHT0, GL_DIFFUSE); check();
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_RED); check();
  gl.LightModelf(GL_SPOT_CUTOFF, 1.0f); check();
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f); check();  // valid
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f); check();   // valid
  gl.Translatef(0.0f, -0.3f, -4.0f);
  SphereSpec s;
  s.radius = 0.8f;
  sphere(gl, s);
  // The error cells, unlit, along the top.
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_DEPTH_TEST);
  setup_window_ortho(gl, w, h);
  for (size_t k = 0; k < errors.size(); ++k) {
    const float x = 2.0f + 7.0f * float(k), y = float(h - 9);
    const GLenum e = errors[k];
    gl.Color3f(e == GL_INVALID_ENUM ? 1.0f : 0.2f, e == GL_INVALID_VALUE ? 1.0f : 0.2f,
               e == GL_NO_ERROR ? 1.0f : (e == GL_INVALID_OPERATION ? 0.6f : 0.2f));
    gl.Begin(GL_QUADS);
    gl.Vertex2f(x, y);
    gl.Vertex2f(x + 6.0f, y);
    gl.Vertex2f(x + 6.0f, y + 7.0f);
    gl.Vertex2f(x, y + 7.0f);
    gl.End();
  }
}

// Negative light and material colours (allowed; the sums are clamped at the
// end): a light that darkens what the others lit.
void negative_colors_scene(const GLDispatch& gl, int w, int h) {
  begin_frame(gl, w, h);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_LIGHT1);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.0f, 0.3f, 1.0f, 0.0f);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.9f, 0.8f, 1.0f);
  light4(gl, GL_LIGHT1, GL_POSITION, 1.0f, 1.0f, -0.5f, 1.0f);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, -0.8f, -0.3f, -0.5f, 1.0f);
  light4(gl, GL_LIGHT1, GL_SPECULAR, -0.5f, 0.4f, -0.5f, 1.0f);
  model_ambient(gl, -0.1f, 0.05f, 0.1f);
  mat4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.5f, 0.5f, 0.5f);
  mat4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.9f, 0.7f, -0.2f, 1.0f);
  mat4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f);
  mat4(gl, GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, -0.1f, 0.3f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
  gl.Translatef(0.0f, 0.0f, -4.0f);
  sphere(gl, SphereSpec{});
}

}  // namespace

void add_lighting_scenes(std::vector<Scene>& scenes) {
  auto add = [&scenes](const char* name, int w, int h, SizedDraw draw) {
    scenes.push_back(make(name, w, h, std::move(draw)));
  };
  using G = const GLDispatch&;

  // A single sphere.
  add("light_sphere_unlit", 96, 96, [](G gl, int w, int h) { sphere_basic(gl, w, h, false, GL_SMOOTH); });
  add("light_sphere_flat", 96, 96, [](G gl, int w, int h) { sphere_basic(gl, w, h, true, GL_FLAT); });
  add("light_sphere_smooth", 96, 96, [](G gl, int w, int h) { sphere_basic(gl, w, h, true, GL_SMOOTH); });

  // Light types.
  add("light_directional", 128, 96, directional_scene);
  add("light_point", 128, 96, [](G gl, int w, int h) { point_scene(gl, w, h, 1.0f); });
  add("light_point_w2", 128, 96, [](G gl, int w, int h) { point_scene(gl, w, h, 2.0f); });
  add("light_point_w_half", 128, 96, [](G gl, int w, int h) { point_scene(gl, w, h, 0.5f); });
  add("light_spot_c30_e0", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 30.0f, 0.0f); });
  add("light_spot_c30_e1", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 30.0f, 1.0f); });
  add("light_spot_c30_e20", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 30.0f, 20.0f); });
  add("light_spot_c30_e128", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 30.0f, 128.0f); });
  add("light_spot_c90", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 90.0f, 2.0f); });
  // Cutoff exactly 180 with a direction and exponent set: a plain point light.
  add("light_spot_c180", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 180.0f, 20.0f); });
  add("light_spot_c0", 128, 96, [](G gl, int w, int h) { spot_scene(gl, w, h, 0.0f, 0.0f); });
  add("light_spot_cutoffs", 128, 96, spot_cutoffs_scene);
  add("light_spot_directional", 96, 96, spot_directional_scene);
  add("light_atten_linear", 128, 96, [](G gl, int w, int h) { attenuation_scene(gl, w, h, 1.0f, 0.6f, 0.0f); });
  add("light_atten_quadratic", 128, 96, [](G gl, int w, int h) { attenuation_scene(gl, w, h, 1.0f, 0.0f, 0.5f); });
  add("light_atten_all", 128, 96, [](G gl, int w, int h) { attenuation_scene(gl, w, h, 0.7f, 0.25f, 0.15f); });
  add("light_atten_dim", 128, 96, [](G gl, int w, int h) { attenuation_scene(gl, w, h, 2.0f, 1.5f, 2.5f); });
  add("light_atten_bright", 128, 96, [](G gl, int w, int h) { attenuation_scene(gl, w, h, 0.05f, 0.0f, 0.02f); });
  add("light_ambient_only", 128, 96, ambient_only_scene);
  add("light_lights_1", 128, 96, [](G gl, int w, int h) { lights_scene(gl, w, h, 1); });
  add("light_lights_2", 128, 96, [](G gl, int w, int h) { lights_scene(gl, w, h, 2); });
  add("light_lights_4", 128, 96, [](G gl, int w, int h) { lights_scene(gl, w, h, 4); });
  add("light_lights_8", 128, 96, [](G gl, int w, int h) { lights_scene(gl, w, h, 8); });
  add("light_lights_8_defined_1_on", 128, 96, [](G gl, int w, int h) { lights_scene(gl, w, h, 0, 5); });

  // Light model.
  add("light_local_viewer_off", 128, 96, [](G gl, int w, int h) { local_viewer_scene(gl, w, h, false); });
  add("light_local_viewer_on", 128, 96, [](G gl, int w, int h) { local_viewer_scene(gl, w, h, true); });
  add("light_two_side_cylinder", 96, 96, [](G gl, int w, int h) { two_side_cylinder_scene(gl, w, h, true); });
  add("light_one_side_cylinder", 96, 96, [](G gl, int w, int h) { two_side_cylinder_scene(gl, w, h, false); });
  add("light_two_side_ribbon", 128, 96, two_side_ribbon_scene);
  add("light_two_side_cut_sphere", 96, 96, [](G gl, int w, int h) { two_side_cut_sphere_scene(gl, w, h, GL_CCW); });
  add("light_two_side_cut_sphere_cw", 96, 96, [](G gl, int w, int h) { two_side_cut_sphere_scene(gl, w, h, GL_CW); });
  add("light_separate_specular", 128, 96, [](G gl, int w, int h) { separate_specular_scene(gl, w, h, GL_SMOOTH); });
  add("light_separate_specular_flat", 128, 96, [](G gl, int w, int h) { separate_specular_scene(gl, w, h, GL_FLAT); });
  add("light_model_ambient", 96, 96, model_ambient_scene);

  // Colour material.
  add("light_colormat_emission", 128, 96, [](G gl, int w, int h) { color_material_scene(gl, w, h, GL_EMISSION); });
  add("light_colormat_ambient", 128, 96, [](G gl, int w, int h) { color_material_scene(gl, w, h, GL_AMBIENT); });
  add("light_colormat_diffuse", 128, 96, [](G gl, int w, int h) { color_material_scene(gl, w, h, GL_DIFFUSE); });
  add("light_colormat_specular", 128, 96, [](G gl, int w, int h) { color_material_scene(gl, w, h, GL_SPECULAR); });
  add("light_colormat_ambient_and_diffuse", 128, 96, [](G gl, int w, int h) { color_material_scene(gl, w, h, GL_AMBIENT_AND_DIFFUSE); });
  add("light_colormat_default", 96, 96, color_material_default_scene);

  // Materials.
  add("light_emission_only", 96, 96, emission_only_scene);
  add("light_shininess", 128, 96, shininess_scene);
  add("light_materials_grid", 128, 96, materials_grid_scene);
  add("light_negative_colors", 96, 96, negative_colors_scene);

  // Normals under scaled modelviews.
  add("light_scale_nonuniform_none", 128, 96, [](G gl, int w, int h) { scaled_scene(gl, w, h, false, NormalFix::none); });
  add("light_scale_nonuniform_normalize", 128, 96, [](G gl, int w, int h) { scaled_scene(gl, w, h, false, NormalFix::normalize); });
  add("light_scale_nonuniform_rescale", 128, 96, [](G gl, int w, int h) { scaled_scene(gl, w, h, false, NormalFix::rescale); });
  add("light_scale_uniform_none", 128, 96, [](G gl, int w, int h) { scaled_scene(gl, w, h, true, NormalFix::none); });
  add("light_scale_uniform_normalize", 128, 96, [](G gl, int w, int h) { scaled_scene(gl, w, h, true, NormalFix::normalize); });
  add("light_scale_uniform_rescale", 128, 96, [](G gl, int w, int h) { scaled_scene(gl, w, h, true, NormalFix::rescale); });
  add("light_normals_unnormalized", 128, 96, [](G gl, int w, int h) { unnormalized_scene(gl, w, h, false, false); });
  add("light_normals_unnormalized_normalize", 128, 96, [](G gl, int w, int h) { unnormalized_scene(gl, w, h, true, false); });
  add("light_normals_unnormalized_point", 128, 96, [](G gl, int w, int h) { unnormalized_scene(gl, w, h, false, true); });
  add("light_normal_formats", 128, 96, normal_formats_scene);

  // Where the light is specified.
  add("light_pos_eye_fixed", 128, 96, [](G gl, int w, int h) { light_frame_scene(gl, w, h, LightFrame::eye); });
  add("light_pos_world_fixed", 128, 96, [](G gl, int w, int h) { light_frame_scene(gl, w, h, LightFrame::world); });
  add("light_pos_object_fixed", 128, 96, [](G gl, int w, int h) { light_frame_scene(gl, w, h, LightFrame::object); });
  add("light_spot_direction_rotated", 128, 96, spot_direction_rotated_scene);

  // Facet against averaged normals.
  add("light_coarse_facet", 128, 96, [](G gl, int w, int h) { coarse_scene(gl, w, h, false); });
  add("light_coarse_averaged", 128, 96, [](G gl, int w, int h) { coarse_scene(gl, w, h, true); });

  // Object-space lighting and what forces eye space.
  add("light_objspace_rotate_translate", 128, 96, [](G gl, int w, int h) { object_space_scene(gl, w, h, ObjSpace::rotate_translate); });
  add("light_objspace_forced_eye", 128, 96, [](G gl, int w, int h) { object_space_scene(gl, w, h, ObjSpace::forced_eye); });
  add("light_objspace_load_matrix", 128, 96, [](G gl, int w, int h) { object_space_scene(gl, w, h, ObjSpace::load_matrix); });
  add("light_objspace_ortho_rotate", 128, 96, [](G gl, int w, int h) { object_space_scene(gl, w, h, ObjSpace::ortho_rotate); });

  // Per-vertex material, other primitives, flat shading.
  add("light_material_in_begin_end", 128, 96, material_in_begin_end_scene);
  add("light_quads_depth", 128, 96, quads_depth_scene);
  add("light_tristrip_depth", 128, 96, tristrip_depth_scene);
  add("light_flat_provoking", 128, 96, [](G gl, int w, int h) { flat_provoking_scene(gl, w, h, false); });
  add("light_flat_two_side", 128, 96, [](G gl, int w, int h) { flat_provoking_scene(gl, w, h, true); });

  // Entry-point variants, queries and errors.
  add("light_integer_params", 128, 96, integer_params_scene);
  add("light_queries", 96, 64, queries_scene);
  add("light_errors", 128, 96, errors_scene);
}
