// The numerical stress suite (issue 7): many small named cases, one hostile
// input each, so a failure names what broke. Every case is an ordinary exact
// scene (FixedGL must match OSMesa bit for bit, colour and depth), and the
// stress ctest (runner --stress) also measures both libraries against refgl,
// the double-precision reference: FixedGL may never be farther from it than
// OSMesa is.
//
// The cases (README, "The stress suite", lists them all): coordinate
// magnitudes, non-finite input (vertices, colours, normals, matrices, light
// and material state, clear values, depth range) through each submission
// path, homogeneous w, the near plane, the normal matrix, normalizing,
// specular and spot exponents, attenuation, slivers and degenerate
// triangles, tiny and huge framebuffers and viewports, far-reaching and
// million-vertex primitives, depth precision, and hostile input to what
// refgl does not model (those only against OSMesa): lines, points, fog,
// GL 1.4's secondary colour, fog coordinate and point parameters, and
// occlusion query counts.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace scene;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// Red, green and blue corners: interpolation errors show in every channel.
const Color kCorner[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};

// The three vertices of a smooth triangle, vertex i coloured kCorner[i].
void append_corner_triangle(std::vector<Vertex>& vs, const float (&v)[3][4]) {
  for (int i = 0; i < 3; ++i) vs.push_back(Vertex{v[i][0], v[i][1], v[i][2], v[i][3], kCorner[i]});
}

// One smooth triangle, vertex i coloured kCorner[i]; w = 1 uses glVertex3f.
void corner_triangle(const GLDispatch& gl, const float (&v)[3][4]) {
  std::vector<Vertex> vs;
  append_corner_triangle(vs, v);
  emit(gl, GL_TRIANGLES, vs);
}

// How a case hands its vertices to GL: each path has its own code in
// FixedGL (immediate mode, the array fetch, the display-list compiler).
enum class Path { kImmediate, kArrays, kList };

// Compiles `draw` into a display list (GL_COMPILE), calls it and deletes it.
void call_compiled(const GLDispatch& gl, const std::function<void()>& draw) {
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  draw();
  gl.EndList();
  gl.CallList(list);
  gl.DeleteLists(list, 1);
}

void submit(const GLDispatch& gl, Path path, GLenum mode, const std::vector<Vertex>& vs) {
  switch (path) {
    case Path::kImmediate: emit(gl, mode, vs); return;
    case Path::kList: return call_compiled(gl, [&] { emit(gl, mode, vs); });
    case Path::kArrays: {
      std::vector<GLfloat> position, colour;
      for (const Vertex& v : vs) {
        position.insert(position.end(), {v.x, v.y, v.z, v.w});
        colour.insert(colour.end(), {v.c.r, v.c.g, v.c.b, v.c.a});
      }
      gl.EnableClientState(GL_VERTEX_ARRAY);
      gl.EnableClientState(GL_COLOR_ARRAY);
      gl.VertexPointer(4, GL_FLOAT, 0, position.data());
      gl.ColorPointer(4, GL_FLOAT, 0, colour.data());
      gl.DrawArrays(mode, 0, static_cast<GLsizei>(vs.size()));
      gl.DisableClientState(GL_VERTEX_ARRAY);
      gl.DisableClientState(GL_COLOR_ARRAY);
      return;
    }
  }
}

// NDC setup, a dark clear and the depth test on (LESS).
void ndc_frame(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.DepthFunc(GL_LESS);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
}

// --- Coordinate magnitudes ---------------------------------------------------

// Three overlapping triangles (depth-tested) in units of `s`, seen through
// glOrtho(-s, s, -s, s, -s, s): the image is the same for every s the
// arithmetic survives.
void scaled_coords(const GLDispatch& gl, int w, int h, double s) {
  setup_ndc(gl, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.Ortho(-s, s, -s, s, -s, s);
  gl.MatrixMode(GL_MODELVIEW);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  const float f = static_cast<float>(s);
  const float tris[][3][4] = {
      {{-0.9f * f, -0.8f * f, 0.5f * f, 1}, {0.7f * f, -0.6f * f, -0.5f * f, 1}, {-0.1f * f, 0.9f * f, 0, 1}},
      {{-0.6f * f, 0.7f * f, -0.3f * f, 1}, {-0.3f * f, -0.9f * f, 0.2f * f, 1}, {0.9f * f, 0.2f * f, 0.1f * f, 1}},
      {{0.1f * f, 0.1f * f, -0.9f * f, 1}, {0.3f * f, 0.15f * f, -0.9f * f, 1}, {0.2f * f, 0.4f * f, 0.9f * f, 1}},
  };
  for (const auto& t : tris) corner_triangle(gl, t);
  gl.Disable(GL_DEPTH_TEST);
}

// Vertices far outside the view volume (identity projection): the clipper
// cuts 1e10..1e30 down to the window.
void huge_clipped(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  const float tris[][3][4] = {
      {{-1e30f, -0.9f, 0, 1}, {1e30f, -0.8f, 0, 1}, {0, -0.2f, 0, 1}},
      {{-0.9f, 1e20f, 0.2f, 1}, {-0.8f, -1e20f, 0.2f, 1}, {-0.2f, 0, 0.2f, 1}},
      {{0.2f, 0.2f, 1e10f, 1}, {0.9f, 0.3f, -1e10f, 1}, {0.5f, 0.9f, 0, 1}},
      {{-1e30f, 1e30f, 0, 1}, {1e30f, 1e30f, 0, 1}, {0, -1e30f, 0.5f, 1}},
  };
  for (const auto& t : tris) corner_triangle(gl, t);
  gl.Disable(GL_DEPTH_TEST);
}

// --- Non-finite inputs -------------------------------------------------------

// A row of triangles, each with `bad` in component `slot` (0-3: x, y, z, w)
// of one vertex, next to a finite triangle; then one with every vertex bad.
void nonfinite_vertices(const GLDispatch& gl, int w, int h, float bad, Path path) {
  ndc_frame(gl, w, h);
  std::vector<Vertex> vs;
  for (int slot = 0; slot < 4; ++slot) {
    const float x = -0.95f + 0.48f * slot;
    float t[3][4] = {{x, -0.9f, 0, 1}, {x + 0.4f, -0.9f, 0, 1}, {x + 0.2f, -0.1f, 0, 1}};
    t[slot % 3][slot] = bad;
    append_corner_triangle(vs, t);
    const float ok[3][4] = {{x, 0.1f, 0, 1}, {x + 0.4f, 0.1f, 0, 1}, {x + 0.2f, 0.9f, 0, 1}};
    append_corner_triangle(vs, ok);
  }
  const float all_bad[3][4] = {{bad, bad, bad, bad}, {bad, 0, 0, 1}, {0, bad, 0, 1}};
  append_corner_triangle(vs, all_bad);
  submit(gl, path, GL_TRIANGLES, vs);
  gl.Disable(GL_DEPTH_TEST);
}

// Triangles whose colours carry `bad` in one channel each (unlit: clamped
// colours, GL leaves a NaN's value open).
void nonfinite_colours(const GLDispatch& gl, int w, int h, float bad, Path path) {
  ndc_frame(gl, w, h);
  std::vector<Vertex> vs;
  for (int channel = 0; channel < 4; ++channel) {
    const float x = -0.95f + 0.48f * channel;
    const size_t first = vs.size();
    vs.insert(vs.end(), {vtx(x, -0.9f, 0, kCorner[0]), vtx(x + 0.4f, -0.9f, 0, kCorner[1]),
                         vtx(x + 0.2f, 0.9f, 0, kCorner[2])});
    float* c = &vs[first + 1].c.r;
    c[channel] = bad;
    vs[first + 2].c.a = -bad;
  }
  submit(gl, path, GL_TRIANGLES, vs);
  gl.Disable(GL_DEPTH_TEST);
}

// A matrix with `bad` at column-major index `at`, loaded into `mode`; a
// triangle drawn through it, then one through the identity beside it.
void nonfinite_matrix(const GLDispatch& gl, int w, int h, GLenum mode, float bad, int at) {
  ndc_frame(gl, w, h);
  GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m[at] = bad;
  gl.MatrixMode(mode);
  gl.LoadMatrixf(m);
  const float t[3][4] = {{-0.9f, -0.9f, 0, 1}, {0.5f, -0.7f, 0, 1}, {-0.2f, 0.8f, 0, 1}};
  corner_triangle(gl, t);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  const float u[3][4] = {{0.1f, -0.2f, 0.5f, 1}, {0.9f, -0.1f, 0.5f, 1}, {0.6f, 0.9f, 0.5f, 1}};
  corner_triangle(gl, u);
  gl.Disable(GL_DEPTH_TEST);
}

// A modelview of 1e30 and a projection of 1e-30: the product is the
// identity, the factors overflow and underflow a vertex of 1e9 on their own.
void matrix_overflow(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.Scalef(1e-30f, 1e-30f, 1e-30f);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Scalef(1e30f, 1e30f, 1e30f);
  const float t[3][4] = {{-0.9f, -0.9f, 0, 1}, {0.9f, -0.6f, 0.5f, 1}, {0, 0.9f, -0.5f, 1}};
  corner_triangle(gl, t);
  const float big[3][4] = {{-1e9f, -1e9f, 0, 1}, {1e9f, -1e9f, 0, 1}, {0, 1e9f, 0, 1}};
  corner_triangle(gl, big);
  gl.LoadIdentity();
  gl.Disable(GL_DEPTH_TEST);
}

// Non-finite clear values and depth range (clamped to [0, 1] by GL), then
// depth-tested triangles over the cleared buffers.
void nonfinite_clear_and_range(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.DepthFunc(GL_LESS);
  gl.ClearColor(kNaN, kInf, -kInf, 0.5f);
  gl.ClearDepth(kInf);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthRange(kNaN, 1.0);
  const float t[3][4] = {{-0.9f, -0.9f, 0.5f, 1}, {0.5f, -0.7f, -0.5f, 1}, {-0.2f, 0.8f, 0, 1}};
  corner_triangle(gl, t);
  gl.DepthRange(0.0, kInf);
  const float u[3][4] = {{0.1f, -0.2f, 0.5f, 1}, {0.9f, -0.1f, -0.5f, 1}, {0.6f, 0.9f, 0, 1}};
  corner_triangle(gl, u);
  gl.DepthRange(0.0, 1.0);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

// Flat shading with a NaN in the provoking (last) vertex's colour, and in a
// non-provoking one (which flat shading ignores).
void flat_nan_colour(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  gl.ShadeModel(GL_FLAT);
  emit(gl, GL_TRIANGLES, {vtx(-0.9f, -0.9f, 0, kCorner[0]), vtx(-0.1f, -0.9f, 0, kCorner[1]),
                          vtx(-0.5f, 0.9f, 0, Color{kNaN, 0.5f, 0.25f, 1})});
  emit(gl, GL_TRIANGLES, {vtx(0.1f, -0.9f, 0, Color{kNaN, kNaN, 0, 1}), vtx(0.9f, -0.9f, 0, kCorner[1]),
                          vtx(0.5f, 0.9f, 0, Color{0.25f, 0.5f, 0.75f, 1})});
  gl.ShadeModel(GL_SMOOTH);
  gl.Disable(GL_DEPTH_TEST);
}

// --- Homogeneous w -------------------------------------------------------------

// The same NDC triangle with all three w at `w`, for each w in the list,
// side by side; x y z scaled by w so the divide recovers them.
void small_w(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  const float ws[] = {1e-3f, 1e-7f, 1e-20f, 1e-38f, 1e-40f};
  int i = 0;
  for (float q : ws) {
    const float x = -0.95f + 0.38f * i++;
    const float t[3][4] = {{x * q, -0.9f * q, 0, q}, {(x + 0.35f) * q, -0.9f * q, 0.3f * q, q},
                           {(x + 0.1f) * q, 0.9f * q, -0.3f * q, q}};
    corner_triangle(gl, t);
  }
  // One vertex's w tends to 0 from above: the triangle reaches to infinity.
  const float reach[3][4] = {{-0.5f, 0.2f, 0, 1}, {0.5f, 0.2f, 0, 1}, {0.0f, 0.5f, 0, 1e-6f}};
  corner_triangle(gl, reach);
  gl.Disable(GL_DEPTH_TEST);
}

// w < 0: entirely negative (GL clips it all away: |x| <= w has no solution),
// and triangles whose vertices straddle w = 0 (external triangles).
void negative_w(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  const float tris[][3][4] = {
      {{0.5f, 0.5f, 0, -1}, {-0.5f, 0.5f, 0, -1}, {0, -0.5f, 0, -1}},
      {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, -1}},
      {{-0.3f, 0.2f, 0.1f, -0.5f}, {0.6f, 0.1f, 0.2f, 1}, {0.2f, 0.8f, -0.2f, 2}},
      {{-0.9f, -0.9f, 0, 1}, {-0.2f, -0.9f, 0, -1e-7f}, {-0.9f, -0.2f, 0, 1}},
  };
  for (const auto& t : tris) corner_triangle(gl, t);
  gl.Disable(GL_DEPTH_TEST);
}

// glFrustum(near 1, far 100); triangles nearly parallel to the near plane
// and crossing it (the cut line moves far for a small change of slope), and
// triangles nearly edge-on to the eye that pierce it.
void near_plane_grazing(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 1.0, 1.0, 1.0, 100.0);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  const float tris[][3][4] = {
      {{-2, -2, -1.0001f, 1}, {2, -2, -0.9999f, 1}, {0, 2, -1.00001f, 1}},
      {{-0.9f, 0.1f, -1.000001f, 1}, {0.9f, 0.3f, -0.999999f, 1}, {0, 0.9f, -1, 1}},
      {{-0.5f, -0.5f, -0.5f, 1}, {0.5f, -0.5f, -0.5f, 1}, {0, -0.499f, -60, 1}},
      {{-0.4f, 0.3f, -0.2f, 1}, {-0.39f, 0.3f, -80, 1}, {-0.4f, 0.31f, -80, 1}},
  };
  for (const auto& t : tris) corner_triangle(gl, t);
  gl.Disable(GL_DEPTH_TEST);
}

// --- Lighting ----------------------------------------------------------------

using NormalFn = std::function<void(float x, float y, float n[3])>;

// An n x n grid of triangles over [-0.9, 0.9]^2 at z = 0, each vertex with
// the normal `normal` gives it.
void lit_grid(const GLDispatch& gl, int n, const NormalFn& normal) {
  gl.Begin(GL_TRIANGLES);
  auto vertex = [&](int i, int j) {
    const float x = -0.9f + 1.8f * i / n, y = -0.9f + 1.8f * j / n;
    float nv[3];
    normal(x, y, nv);
    gl.Normal3f(nv[0], nv[1], nv[2]);
    gl.Vertex3f(x, y, 0.0f);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1);
      vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1);
    }
  gl.End();
}

void light(const GLDispatch& gl, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  gl.Lightfv(GL_LIGHT0, pname, v);
}

void material(const GLDispatch& gl, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  gl.Materialfv(GL_FRONT_AND_BACK, pname, v);
}

// Every lighting state a lit case touches, set explicitly (a scene must be
// repeatable in one context): light 0 a white directional light along +z
// with a dim ambient, a plastic material, normalizing off.
void lit_frame(const GLDispatch& gl, int w, int h, float shininess = 20.0f) {
  ndc_frame(gl, w, h);
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Disable(GL_NORMALIZE);
  gl.Disable(GL_RESCALE_NORMAL);
  light(gl, GL_POSITION, 0, 0, 1, 0);
  light(gl, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1);
  light(gl, GL_DIFFUSE, 0.9f, 0.8f, 0.7f, 1);
  light(gl, GL_SPECULAR, 1, 1, 1, 1);
  light(gl, GL_SPOT_DIRECTION, 0, 0, -1, 0);
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
  gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
  gl.Lightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
  material(gl, GL_AMBIENT, 0.3f, 0.2f, 0.2f, 1);
  material(gl, GL_DIFFUSE, 0.5f, 0.6f, 0.4f, 0.8f);
  material(gl, GL_SPECULAR, 0.3f, 0.3f, 0.35f, 1);
  material(gl, GL_EMISSION, 0, 0, 0, 1);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

void unlit(const GLDispatch& gl) {
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_NORMALIZE);
  gl.Disable(GL_RESCALE_NORMAL);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

// A normal tilted from +z by up to `spread` (radians) across the grid.
NormalFn tilted(float spread, float length = 1.0f) {
  return [spread, length](float x, float y, float n[3]) {
    const double ax = spread * x / 0.9, ay = spread * y / 0.9;
    n[0] = static_cast<float>(length * std::sin(ax) * std::cos(ay));
    n[1] = static_cast<float>(length * std::sin(ay));
    n[2] = static_cast<float>(length * std::cos(ax) * std::cos(ay));
  };
}

// Non-finite normals: a NaN or Inf component in a band of the grid.
void nonfinite_normals(const GLDispatch& gl, int w, int h, float bad, bool normalize) {
  lit_frame(gl, w, h);
  if (normalize) gl.Enable(GL_NORMALIZE);
  lit_grid(gl, 6, [bad](float x, float y, float n[3]) {
    tilted(0.8f)(x, y, n);
    if (y > -0.4f && y < 0.4f) n[x < -0.3f ? 0 : x < 0.3f ? 1 : 2] = bad;
  });
  unlit(gl);
}

// The modelview scales z by `sz` (0: singular). The grid lies at z = 0, so
// the image keeps its shape, but the normal matrix (the inverse transpose)
// grows as 1/sz, and GL leaves it undefined when there is no inverse.
void scaled_modelview(const GLDispatch& gl, int w, int h, float sz, bool normalize) {
  lit_frame(gl, w, h);
  if (normalize) gl.Enable(GL_NORMALIZE);
  gl.Scalef(1.0f, 1.0f, sz);
  lit_grid(gl, 6, tilted(0.9f));
  unlit(gl);
}

// Normals of length `length` under GL_NORMALIZE (or GL_RESCALE_NORMAL with a
// modelview scaled by `scale`, undone by the projection).
void short_normals(const GLDispatch& gl, int w, int h, float length, GLenum fix, float scale) {
  lit_frame(gl, w, h);
  gl.Enable(fix);
  gl.MatrixMode(GL_PROJECTION);
  gl.Scalef(1.0f / scale, 1.0f / scale, 1.0f / scale);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Scalef(scale, scale, scale);
  lit_grid(gl, 6, tilted(0.9f, length));
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  unlit(gl);
}

// Specular highlights with the light and viewer along +z, so H = +z and
// N.H = n_z: normals spread by up to `spread` from +z (N.H near 1), or lying
// almost in the plane, n_z from -0.02 to 0.02 (N.H near 0; N.L = N.H too,
// so the highlight switches off where N.L reaches 0).
void shininess_case(const GLDispatch& gl, int w, int h, float shininess, bool near_one) {
  lit_frame(gl, w, h, shininess);
  material(gl, GL_DIFFUSE, 0.1f, 0.1f, 0.1f, 1);
  if (near_one) {
    lit_grid(gl, 8, tilted(0.15f));
  } else {
    lit_grid(gl, 8, [](float x, float y, float n[3]) {
      const double nz = 0.02 * y / 0.9, a = 2.0 * x;
      const double r = std::sqrt(1.0 - nz * nz);
      n[0] = static_cast<float>(r * std::cos(a));
      n[1] = static_cast<float>(r * std::sin(a));
      n[2] = static_cast<float>(nz);
    });
  }
  unlit(gl);
}

// A spot light above the grid at (0.1, 0.05, 1) aimed down -z.
void spot_case(const GLDispatch& gl, int w, int h, float cutoff, float exponent) {
  lit_frame(gl, w, h);
  light(gl, GL_POSITION, 0.1f, 0.05f, 1.0f, 1.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
  lit_grid(gl, 12, tilted(0.3f));
  unlit(gl);
}

// Light and material state GL accepts although it is NaN (Mesa's range
// checks are ordered comparisons, which a NaN passes): `which` picks the
// parameter (0 spot cutoff, 1 spot exponent, 2 shininess, 3 spot
// direction), the rest ordinary, on a spot light.
void nan_light_state(const GLDispatch& gl, int w, int h, int which) {
  lit_frame(gl, w, h);
  light(gl, GL_POSITION, 0.2f, 0.1f, 1.5f, 1.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, which == 0 ? kNaN : 60.0f);
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, which == 1 ? kNaN : 4.0f);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, which == 2 ? kNaN : 20.0f);
  light(gl, GL_SPOT_DIRECTION, 0, which == 3 ? kNaN : 0.0f, -1, 0);
  lit_grid(gl, 6, tilted(0.5f));
  unlit(gl);
}

// One piece of hostile lighting state, set after lit_frame's defaults, on a
// positional light (some setups change it).
struct LightStateCase {
  const char* name;
  void (*setup)(const GLDispatch& gl);
};

const LightStateCase kLightStateCases[] = {
    {"stress_nan_light_position",
     [](const GLDispatch& gl) { light(gl, GL_POSITION, kNaN, 0.2f, 1.5f, 1); }},
    {"stress_inf_light_position",
     [](const GLDispatch& gl) { light(gl, GL_POSITION, 0.2f, kInf, 1.5f, 1); }},
    {"stress_inf_directional_light",
     [](const GLDispatch& gl) { light(gl, GL_POSITION, 0.2f, kInf, 1, 0); }},
    {"stress_nan_light_colours",
     [](const GLDispatch& gl) {
       light(gl, GL_AMBIENT, kNaN, 0.1f, 0.1f, 1);
       light(gl, GL_DIFFUSE, 0.9f, kNaN, 0.7f, 1);
       light(gl, GL_SPECULAR, 1, 1, kInf, 1);
     }},
    {"stress_nan_material_emission",
     [](const GLDispatch& gl) { material(gl, GL_EMISSION, kNaN, 0.1f, -kInf, kNaN); }},
    {"stress_inf_material_diffuse",
     [](const GLDispatch& gl) { material(gl, GL_DIFFUSE, kInf, 0.5f, 0.5f, kInf); }},
    {"stress_nan_light_model_ambient",
     [](const GLDispatch& gl) {
       const GLfloat v[4] = {kNaN, 0.2f, kInf, 1};
       gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
     }},
    {"stress_nan_attenuation",
     [](const GLDispatch& gl) { gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kNaN); }},
    {"stress_inf_attenuation",
     [](const GLDispatch& gl) { gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kInf); }},
    {"stress_inf_spot_exponent_direction",
     [](const GLDispatch& gl) {
       gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
       light(gl, GL_SPOT_DIRECTION, 0, 0, -kInf, 0);
     }},
    {"stress_huge_normals",
     [](const GLDispatch& gl) { gl.Scalef(1.0f, 1.0f, 1e-30f); }},  // normals * 1e30, not normalized
    {"stress_nan_color_material",
     [](const GLDispatch& gl) {
       gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
       gl.Enable(GL_COLOR_MATERIAL);
       gl.Color4f(kNaN, 0.5f, kInf, 1.0f);
     }},
    {"stress_local_viewer_vertex_at_eye",
     [](const GLDispatch& gl) {
       gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);  // the grid's centre vertex is the eye
     }},
    {"stress_singular_modelview_rescale",
     [](const GLDispatch& gl) {
       gl.Enable(GL_RESCALE_NORMAL);  // the rescale factor divides by a zero row
       gl.Scalef(1.0f, 1.0f, 0.0f);
     }},
    {"stress_normalize_and_rescale_tiny",
     [](const GLDispatch& gl) {
       gl.Enable(GL_RESCALE_NORMAL);
       gl.Enable(GL_NORMALIZE);
       gl.Scalef(1e-20f, 1e-20f, 1e-20f);
       gl.MatrixMode(GL_PROJECTION);
       gl.Scalef(1e20f, 1e20f, 1e20f);
       gl.MatrixMode(GL_MODELVIEW);
     }},
    {"stress_separate_specular_nan",
     [](const GLDispatch& gl) {
       gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
       light(gl, GL_SPECULAR, kNaN, 1, kInf, 1);
     }},
    {"stress_separate_specular_shininess_0",
     [](const GLDispatch& gl) {
       gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
       gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
       material(gl, GL_SPECULAR, 0.9f, 0.8f, 0.7f, 1);
     }},
    {"stress_light_at_eye_spot",
     [](const GLDispatch& gl) {
       light(gl, GL_POSITION, 0, 0, 0, 1);
       gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
       gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
     }},
};

void light_state_case(const GLDispatch& gl, int w, int h, const LightStateCase& c) {
  lit_frame(gl, w, h);
  light(gl, GL_POSITION, 0.2f, 0.1f, 1.5f, 1.0f);
  c.setup(gl);
  lit_grid(gl, 6, tilted(0.5f));
  gl.Disable(GL_COLOR_MATERIAL);
  gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl.Color4f(1, 1, 1, 1);
  const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1};
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  unlit(gl);
}

// Hostile matrix commands: NaN and Inf arguments to glRotate, glScale,
// glTranslate, glFrustum and glOrtho (Mesa's argument checks are ordered
// comparisons, so NaN passes), and a viewport far outside the window.
struct MatrixCase {
  const char* name;
  void (*setup)(const GLDispatch& gl);
};

const MatrixCase kMatrixCases[] = {
    {"stress_nan_rotate", [](const GLDispatch& gl) { gl.Rotatef(kNaN, 0, 0, 1); }},
    {"stress_inf_rotate_axis", [](const GLDispatch& gl) { gl.Rotatef(30, kInf, 0, 1); }},
    {"stress_inf_translate", [](const GLDispatch& gl) { gl.Translatef(0, -kInf, 0); }},
    {"stress_nan_scale", [](const GLDispatch& gl) { gl.Scalef(1, kNaN, 1); }},
    {"stress_nan_frustum",
     [](const GLDispatch& gl) {
       gl.MatrixMode(GL_PROJECTION);
       gl.Frustum(-1, 1, -1, kNaN, 1, 10);
       gl.MatrixMode(GL_MODELVIEW);
       gl.Translatef(0, 0, -2);
     }},
    {"stress_inf_ortho",
     [](const GLDispatch& gl) {
       gl.MatrixMode(GL_PROJECTION);
       gl.Ortho(-1, 1, -1, 1, -1, kInf);
       gl.MatrixMode(GL_MODELVIEW);
     }},
    {"stress_frustum_near_1e-30",
     [](const GLDispatch& gl) {
       gl.MatrixMode(GL_PROJECTION);
       gl.Frustum(-1e-30, 1e-30, -1e-30, 1e-30, 1e-30, 10);
       gl.MatrixMode(GL_MODELVIEW);
       gl.Translatef(0, 0, -2);
     }},
};

void matrix_case(const GLDispatch& gl, int w, int h, const MatrixCase& c) {
  ndc_frame(gl, w, h);
  c.setup(gl);
  const float t[3][4] = {{-0.9f, -0.9f, 0.3f, 1}, {0.8f, -0.6f, -0.3f, 1}, {-0.1f, 0.9f, 0, 1}};
  corner_triangle(gl, t);
  setup_ndc(gl, w, h);  // an ordinary triangle after it
  const float u[3][4] = {{0.2f, 0.2f, 0.5f, 1}, {0.9f, 0.3f, 0.5f, 1}, {0.5f, 0.9f, 0.5f, 1}};
  corner_triangle(gl, u);
  gl.Disable(GL_DEPTH_TEST);
}

// Viewports whose origin is far outside the window (glViewport takes any
// GLint; implementations clamp it to their viewport bounds).
void far_viewports(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  // The window sees the upper right corner of the first; the others lie
  // outside it (the first two only after clamping).
  const GLint origins[][2] = {{-16300, -16300}, {-1000000000, -16300}, {40, 2000000000}, {16000, 16000}};
  for (const auto& o : origins) {
    gl.Viewport(o[0], o[1], 40000, 40000);
    const float t[3][4] = {{1, 1, 0, 1}, {-1, 1, 0.5f, 1}, {1, -1, -0.5f, 1}};
    corner_triangle(gl, t);
  }
  gl.Viewport(0, 0, w, h);
  gl.Disable(GL_DEPTH_TEST);
}

// Hostile input to the stages refgl does not model (lines, points, fog,
// clip planes, the raster position, polygon mode, scissor): the stress
// table lists them as not measured, and they are held to the bit-exact
// comparison with OSMesa like every scene.
struct UnmodelledCase {
  const char* name;
  void (*draw)(const GLDispatch& gl);
};

// Line strip, loop and points through vertices with NaN, Inf and 1e30.
void hostile_lines_and_points(const GLDispatch& gl, GLenum mode) {
  emit(gl, mode, {vtx(-0.9f, -0.9f, 0, kCorner[0]), vtx(kNaN, 0.2f, 0, kCorner[1]), vtx(0.5f, -0.5f, 0, kCorner[2]),
                  vtx(0.9f, kInf, 0, kCorner[0]), vtx(-0.5f, 0.8f, 1e30f, kCorner[1]), vtx(-1e30f, 0.1f, 0, kCorner[2]),
                  vtx(0.3f, 0.6f, 0, Color{kNaN, 0.5f, 0.5f, 1}), vtx(0.8f, 0.7f, 0, kCorner[0])});
}

const UnmodelledCase kUnmodelledCases[] = {
    {"stress_nan_line_strip", [](const GLDispatch& gl) { hostile_lines_and_points(gl, GL_LINE_STRIP); }},
    {"stress_nan_line_loop_wide",
     [](const GLDispatch& gl) {
       gl.LineWidth(7.5f);
       hostile_lines_and_points(gl, GL_LINE_LOOP);
       gl.LineWidth(1.0f);
     }},
    {"stress_nan_points_large",
     [](const GLDispatch& gl) {
       gl.PointSize(9.0f);
       hostile_lines_and_points(gl, GL_POINTS);
       gl.PointSize(1.0f);
     }},
    {"stress_huge_line_width_point_size",
     [](const GLDispatch& gl) {
       gl.LineWidth(1e30f);
       emit(gl, GL_LINES, {vtx(-0.5f, -0.5f, 0, kCorner[0]), vtx(0.5f, 0.2f, 0, kCorner[1])});
       gl.LineWidth(kNaN);
       emit(gl, GL_LINES, {vtx(-0.9f, 0.5f, 0, kCorner[2]), vtx(0.9f, 0.6f, 0, kCorner[1])});
       gl.PointSize(kInf);
       emit(gl, GL_POINTS, {vtx(0.6f, -0.6f, 0, kCorner[2])});
       gl.LineWidth(1.0f);
       gl.PointSize(1.0f);
     }},
    {"stress_nan_quads_polygon",
     [](const GLDispatch& gl) {
       emit(gl, GL_QUADS, {vtx(-0.9f, -0.9f, 0, kCorner[0]), vtx(-0.1f, -0.9f, 0, kCorner[1]),
                           vtx(-0.1f, kNaN, 0, kCorner[2]), vtx(-0.9f, -0.1f, 0, kCorner[0])});
       emit(gl, GL_POLYGON, {vtx(0.1f, 0.1f, 0, kCorner[0]), vtx(0.9f, 0.1f, 0, kCorner[1]), vtx(0.9f, 0.9f, kInf, kCorner[2]),
                             vtx(0.5f, 0.95f, 0, kCorner[1]), vtx(0.1f, 0.9f, 0, kCorner[0])});
       emit(gl, GL_QUAD_STRIP, {vtx(0.1f, -0.9f, 0, kCorner[0]), vtx(0.1f, -0.1f, 0, kCorner[1]), vtx(0.5f, -0.9f, 0, kCorner[2]),
                                vtx(0.5f, -0.1f, 0, Color{kNaN, 0, 0, 1}), vtx(0.9f, -0.9f, 0, kCorner[1]),
                                vtx(0.9f, -0.1f, 0, kCorner[0])});
     }},
    {"stress_nan_polygon_mode_line",
     [](const GLDispatch& gl) {
       gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
       const float t[3][4] = {{-0.9f, -0.9f, 0, 1}, {0.9f, kNaN, 0, 1}, {0, 0.9f, 0, 1}};
       corner_triangle(gl, t);
       const float u[3][4] = {{-0.8f, -0.8f, 0, 1}, {0.8f, -0.7f, 0, 1}, {0, 0.8f, 1e30f, 1}};
       corner_triangle(gl, u);
       gl.PolygonMode(GL_FRONT_AND_BACK, GL_POINT);
       const float v[3][4] = {{-0.5f, 0.1f, 0, 1}, {0.5f, 0.1f, 0, 1e-30f}, {0, 0.6f, 0, -1}};
       corner_triangle(gl, v);
       gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
     }},
    {"stress_fog_start_equals_end",
     [](const GLDispatch& gl) {
       gl.Enable(GL_FOG);
       gl.Fogi(GL_FOG_MODE, GL_LINEAR);
       gl.Fogf(GL_FOG_START, 0.5f);
       gl.Fogf(GL_FOG_END, 0.5f);  // 1 / (end - start) is infinite
       const float t[3][4] = {{-0.9f, -0.9f, -0.9f, 1}, {0.9f, -0.7f, 0.9f, 1}, {0, 0.9f, 0, 1}};
       corner_triangle(gl, t);
       gl.Fogf(GL_FOG_START, 0.0f);
       gl.Fogf(GL_FOG_END, 1.0f);
       gl.Disable(GL_FOG);
     }},
    {"stress_nan_fog",
     [](const GLDispatch& gl) {
       gl.Enable(GL_FOG);
       gl.Fogi(GL_FOG_MODE, GL_EXP2);
       gl.Fogf(GL_FOG_DENSITY, kInf);
       const GLfloat colour[4] = {kNaN, 0.5f, kInf, 1};
       gl.Fogfv(GL_FOG_COLOR, colour);
       const float t[3][4] = {{-0.9f, -0.9f, -0.5f, 1}, {0.0f, -0.7f, 0.5f, 1}, {-0.5f, 0.9f, 0, 1}};
       corner_triangle(gl, t);
       gl.Fogi(GL_FOG_MODE, GL_EXP);
       gl.Fogf(GL_FOG_DENSITY, kNaN);
       const float u[3][4] = {{0.1f, -0.9f, -0.5f, 1}, {0.9f, -0.7f, 0.5f, 1}, {0.5f, 0.9f, 0, 1}};
       corner_triangle(gl, u);
       gl.Fogf(GL_FOG_DENSITY, 1.0f);
       const GLfloat black[4] = {0, 0, 0, 0};
       gl.Fogfv(GL_FOG_COLOR, black);
       gl.Disable(GL_FOG);
     }},
    {"stress_nan_clip_plane",
     [](const GLDispatch& gl) {
       const GLdouble nan_plane[4] = {1, kNaN, 0, 0}, huge_plane[4] = {1e300, 1e300, 0, 1e290};
       gl.ClipPlane(GL_CLIP_PLANE0, nan_plane);
       gl.ClipPlane(GL_CLIP_PLANE1, huge_plane);
       gl.Enable(GL_CLIP_PLANE0);
       const float t[3][4] = {{-0.9f, -0.9f, 0, 1}, {0.9f, -0.7f, 0, 1}, {0, 0.9f, 0, 1}};
       corner_triangle(gl, t);
       gl.Disable(GL_CLIP_PLANE0);
       gl.Enable(GL_CLIP_PLANE1);
       const float u[3][4] = {{-0.8f, 0.1f, 0.2f, 1}, {0.8f, 0.2f, 0.2f, 1}, {0.1f, -0.8f, 0.2f, 1}};
       corner_triangle(gl, u);
       gl.Disable(GL_CLIP_PLANE1);
     }},
    {"stress_nan_raster_pos_bitmap",
     [](const GLDispatch& gl) {
       static const GLubyte pattern[32] = {0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff,
                                           0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff};
       gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
       const float positions[][4] = {{kNaN, 0, 0, 1}, {0.1f, 0.1f, 0, kInf}, {-0.5f, -0.5f, 1e30f, 1},
                                     {0.2f, -0.4f, 0, 1e-30f}, {-0.6f, 0.5f, 0, 1}};
       for (const auto& p : positions) {
         gl.Color4f(p[0], 0.8f, 0.3f, 1);
         gl.RasterPos4f(p[0], p[1], p[2], p[3]);
         gl.Bitmap(8, 16, 0, 0, kNaN, kInf, pattern);
         gl.Bitmap(8, 16, 4, 4, 12, 0, pattern);
       }
       gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
     }},
    {"stress_huge_scissor",
     [](const GLDispatch& gl) {
       gl.Enable(GL_SCISSOR_TEST);
       gl.Scissor(-2000000000, -5, 2000000030, 2000000000);
       const float t[3][4] = {{-0.9f, -0.9f, 0, 1}, {0.9f, -0.7f, 0, 1}, {0, 0.9f, 0, 1}};
       corner_triangle(gl, t);
       gl.Scissor(0, 0, 64, 64);
       gl.Disable(GL_SCISSOR_TEST);
     }},
};

// Two-sided lighting with NaN normals in part of the grid, seen from the
// back (the grid is wound clockwise by a mirrored modelview).
void two_side_nan_normals(const GLDispatch& gl, int w, int h) {
  lit_frame(gl, w, h);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  gl.Scalef(-1.0f, 1.0f, 1.0f);
  lit_grid(gl, 6, [](float x, float y, float n[3]) {
    tilted(0.8f)(x, y, n);
    n[2] = -n[2];
    if (x > 0.2f && y > 0.2f) n[1] = kNaN;
  });
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
  unlit(gl);
}

// A positional light at (0, 0, 2) with attenuation factors that overflow
// single precision, or vanish: each quarter of the window one set.
void attenuation_overflow(const GLDispatch& gl, int w, int h) {
  lit_frame(gl, w, h);
  const float factors[][3] = {{0, 0, 3e38f}, {0, 3e38f, 0}, {1e-30f, 0, 1e-30f}, {3e38f, 3e38f, 3e38f}};
  for (int q = 0; q < 4; ++q) {
    gl.Viewport((q % 2) * w / 2, (q / 2) * h / 2, w / 2, h / 2);
    light(gl, GL_POSITION, 0, 0, 2, 1);
    gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, factors[q][0]);
    gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, factors[q][1]);
    gl.Lightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, factors[q][2]);
    lit_grid(gl, 4, tilted(0.5f));
  }
  gl.Viewport(0, 0, w, h);
  unlit(gl);
}

// A light at distance 0 from some vertices (constant attenuation 0: 1/0).
void light_at_vertex(const GLDispatch& gl, int w, int h) {
  lit_frame(gl, w, h);
  light(gl, GL_POSITION, 0, 0, 0, 1);
  gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0f);
  lit_grid(gl, 4, tilted(0.5f));
  unlit(gl);
}

// --- Rasterization -----------------------------------------------------------

// Long thin triangles, from a thousandth to a millionth of a pixel wide, at
// several angles, and a fan of slivers around a point (each pixel centre at
// most once).
void slivers(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  const float widths[] = {1e-1f, 1e-3f, 1e-6f};
  int k = 0;
  for (float t : widths)
    for (int a = 0; a < 4; ++a, ++k) {
      const double angle = 0.3 + 0.37 * a;
      const float cx = 8.0f + 5.0f * k, cy = 32.0f;
      const float dx = static_cast<float>(30 * std::cos(angle)), dy = static_cast<float>(30 * std::sin(angle));
      std::vector<Vertex> vs = {vtx(cx - dx, cy - dy, 0, palette(k)), vtx(cx + dx, cy + dy, 0, kCorner[1]),
                                vtx(cx + dx + t, cy + dy - t, 0, kCorner[2])};
      emit(gl, GL_TRIANGLES, vs);
    }
  std::vector<Vertex> fan = {vtx(47.5f, 47.5f, 0, kCorner[0])};
  for (int i = 0; i <= 400; ++i) {
    const double a = 2 * kPi * i / 400;
    fan.push_back(vtx(47.5f + static_cast<float>(15 * std::cos(a)), 47.5f + static_cast<float>(15 * std::sin(a)),
                      0, palette(i)));
  }
  emit(gl, GL_TRIANGLE_FAN, fan);
}

// Zero-area primitives: collinear vertices, repeated vertices, a quad folded
// onto a line, polygons of one and two vertices, degenerate triangles inside
// a strip; then one ordinary triangle (the frame is not empty).
void degenerate(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  emit(gl, GL_TRIANGLES, {vtx(2.5f, 2.5f, 0, kCorner[0]), vtx(30.5f, 30.5f, 0, kCorner[1]), vtx(60.5f, 60.5f, 0, kCorner[2]),
                          vtx(10, 50, 0, kCorner[0]), vtx(10, 50, 0, kCorner[1]), vtx(10, 50, 0, kCorner[2]),
                          vtx(5, 40, 0, kCorner[0]), vtx(25, 40, 0, kCorner[1]), vtx(5, 40, 0, kCorner[2])});
  emit(gl, GL_QUADS, {vtx(40, 10, 0, kCorner[0]), vtx(50, 20, 0, kCorner[1]), vtx(60, 30, 0, kCorner[2]),
                      vtx(50, 20, 0, kCorner[0])});
  emit(gl, GL_POLYGON, {vtx(20, 20, 0, kCorner[0])});
  emit(gl, GL_POLYGON, {vtx(20, 20, 0, kCorner[0]), vtx(40, 40, 0, kCorner[1])});
  emit(gl, GL_TRIANGLE_STRIP, {vtx(34, 2, 0, kCorner[0]), vtx(34, 2, 0, kCorner[1]), vtx(44, 2, 0, kCorner[2]),
                               vtx(44, 12, 0, kCorner[0]), vtx(44, 12, 0, kCorner[1]), vtx(54, 12, 0, kCorner[2]),
                               vtx(54, 2, 0, kCorner[0])});
  emit(gl, GL_TRIANGLES, {vtx(12, 12, 0, kCorner[0]), vtx(28, 14, 0, kCorner[1]), vtx(14, 30, 0, kCorner[2])});
}

// A grid of triangles smaller than a pixel at sub-pixel offsets that sweep
// the pixel: some cover a centre, most cover none.
void subpixel(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Begin(GL_TRIANGLES);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const float x = 4.0f * i + i / 16.0f, y = 4.0f * j + j / 16.0f;
      const float size = 0.2f + 0.05f * ((i + j) % 8);
      const Color c = palette(16 * j + i);
      gl.Color4f(c.r, c.g, c.b, c.a);
      gl.Vertex2f(x, y);
      gl.Vertex2f(x + size, y + 0.1f * size);
      gl.Vertex2f(x + 0.3f * size, y + size);
    }
  gl.End();
}

// A 1x1 window: a triangle that covers the only centre, one that misses it,
// and one with the centre on its edge.
void one_pixel(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES, {vtx(0.6f, 0.6f, 0.5f, kCorner[0]), vtx(0.9f, 0.6f, 0.5f, kCorner[1]),
                          vtx(0.6f, 0.9f, 0.5f, kCorner[2])});
  emit(gl, GL_TRIANGLES, {vtx(-3, -3, 0.2f, kCorner[0]), vtx(4, -3, 0.6f, kCorner[1]), vtx(-3, 4, -0.6f, kCorner[2])});
  emit(gl, GL_TRIANGLES, {vtx(0.5f, 0, 0, kCorner[2]), vtx(1, 1, 0, kCorner[0]), vtx(0.5f, 1, -0.9f, kCorner[1])});
  gl.Disable(GL_DEPTH_TEST);
}

// A 1x1 viewport inside a larger window.
void viewport_1x1(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  gl.Viewport(w / 2 - 1, h / 3, 1, 1);
  const float t[3][4] = {{-1.5f, -1.5f, 0, 1}, {3, -1, 0.5f, 1}, {-1, 3, -0.5f, 1}};
  corner_triangle(gl, t);
  gl.Viewport(7, 9, 1, 1);
  const float miss[3][4] = {{0.1f, 0.1f, 0, 1}, {0.9f, 0.1f, 0, 1}, {0.1f, 0.9f, 0, 1}};
  corner_triangle(gl, miss);
  gl.Viewport(0, 0, w, h);
  gl.Disable(GL_DEPTH_TEST);
}

// The largest viewport GL_MAX_VIEWPORT_DIMS allows (asked of each library),
// placed so the window sees a part of it near the viewport's centre, and
// then past it (glViewport clamps the size).
void max_viewport(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  GLint dims[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  gl.Viewport(w / 2 - dims[0] / 2, h / 2 - dims[1] / 2, dims[0], dims[1]);
  const float sx = 2.0f * w / dims[0], sy = 2.0f * h / dims[1];  // one window in NDC
  const float t[3][4] = {{-0.45f * sx, -0.4f * sy, 0, 1}, {0.4f * sx, -0.3f * sy, 0.5f, 1},
                         {0.1f * sx, 0.45f * sy, -0.5f, 1}};
  corner_triangle(gl, t);
  gl.Viewport(0, 0, 4 * dims[0], 4 * dims[1]);
  const float corner[3][4] = {{-1, -1, 0.2f, 1}, {-1 + 1.5f * sx, -1, 0.2f, 1}, {-1, -1 + 1.5f * sy, 0.2f, 1}};
  corner_triangle(gl, corner);
  gl.Viewport(0, 0, w, h);
  gl.Disable(GL_DEPTH_TEST);
}

// Window-wide triangles on a window of the largest width or height OSMesa
// accepts (OSMESA_MAX_WIDTH/HEIGHT, 16384 on llvmpipe) but only a few pixels
// in the other direction.
void long_window(const GLDispatch& gl, int w, int h) {
  ndc_frame(gl, w, h);
  const float t[3][4] = {{-1, -1, 0, 1}, {1, -0.5f, 0.5f, 1}, {-0.3f, 1, -0.5f, 1}};
  corner_triangle(gl, t);
  const float u[3][4] = {{0.999f, -1, 0.9f, 1}, {1, 1, -0.9f, 1}, {-0.999f, 1, 0, 1}};
  corner_triangle(gl, u);
  gl.Disable(GL_DEPTH_TEST);
}

// Triangles reaching `extent` pixels past the window on every side (the
// rasterizer's fixed-point range and the clipper's guard band), crossing
// each other over the window, depth-tested, plus one whose edge passes
// exactly through pixel centres from far away.
void far_reaching(const GLDispatch& gl, int w, int h, float extent) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  const float e = extent, cx = 0.5f * w, cy = 0.5f * h;
  emit(gl, GL_TRIANGLES, {vtx(cx - e, cy - 0.7f * e, 0.9f, kCorner[0]), vtx(cx + e, cy - 0.2f * e, -0.9f, kCorner[1]),
                          vtx(cx + 0.1f * e, cy + e, 0, kCorner[2])});
  emit(gl, GL_TRIANGLES, {vtx(cx + 0.3f * e, cy - e, -0.5f, palette(1)), vtx(cx + 0.2f, cy + 0.5f * e, 0.5f, palette(2)),
                          vtx(cx - e, cy + 0.1f * e, 0.4f, palette(3))});
  // Slope 1/2 through (0.5, 10.5): centres (2k + 0.5, 10.5 + k) lie on it.
  emit(gl, GL_TRIANGLES, {vtx(0.5f - 2 * e, 10.5f - e, -0.95f, palette(4)), vtx(0.5f + 2 * e, 10.5f + e, -0.95f, palette(5)),
                          vtx(0.5f + 2 * e, 10.5f - e, -0.95f, palette(6))});
  gl.Disable(GL_DEPTH_TEST);
}

// --- Huge primitives ---------------------------------------------------------

constexpr int kMillion = 1000000;

// A colour that varies smoothly across the window (the slivers of the
// million-vertex primitives are far thinner than the sub-pixel grid, so a
// colour changing from vertex to vertex would measure only the snapping).
Color smooth_colour(float x, float y) {
  return Color{0.5f + 0.45f * std::sin(0.11f * x), 0.5f + 0.45f * std::cos(0.07f * y),
               0.5f + 0.45f * std::sin(0.05f * (x + y)), 1.0f};
}

void smooth_colour(const GLDispatch& gl, float x, float y) {
  const Color c = smooth_colour(x, y);
  gl.Color3f(c.r, c.g, c.b);
}

// One GL_TRIANGLE_STRIP of a million vertices zig-zagging along a band about
// two pixels high across the window: half a million slivers.
void million_strip(const GLDispatch& gl, int w, int h, Path path) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  std::vector<Vertex> vs;
  vs.reserve(kMillion);
  for (int i = 0; i < kMillion; ++i) {
    const float x = 2.0f + 60.0f * i / kMillion;
    const float y = 30.7f + 2.6f * (i % 2) + 0.2f * std::sin(0.001f * i);
    vs.push_back(vtx(x, y, 0, smooth_colour(x, y)));
  }
  submit(gl, path, GL_TRIANGLE_STRIP, vs);
}

// One GL_POLYGON of a million vertices on a circle of radius 10 around
// (cx, cy) (a convex polygon GL draws as a fan from its first vertex); near
// a corner of the window the clipper cuts it.
void million_polygon(const GLDispatch& gl, int w, int h, float cx, float cy) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Begin(GL_POLYGON);
  for (int i = 0; i < kMillion; ++i) {
    const double a = 2 * kPi * i / kMillion;
    const float x = static_cast<float>(cx + 10 * std::cos(a));
    const float y = static_cast<float>(cy + 10 * std::sin(a));
    smooth_colour(gl, x, y);
    gl.Vertex2f(x, y);
  }
  gl.End();
}

// A million-vertex GL_TRIANGLE_STRIP in perspective (glFrustum near 1),
// a band receding from z = -0.5 to z = -4: the first eighth of its
// triangles lies in front of the near plane, and those crossing it are cut.
void million_strip_near_plane(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 1.0, 1.0, 1.0, 10.0);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < kMillion; ++i) {
    const float t = float(i) / kMillion;
    const float z = -0.5f - 3.5f * t;
    const float x = (i % 2 ? 0.3f : -0.3f) * -z;
    const float y = (-0.6f + 1.2f * t) * -z;
    smooth_colour(gl, 64 * t, 32 + x);
    gl.Vertex3f(x, y, z);
  }
  gl.End();
  gl.Disable(GL_DEPTH_TEST);
}

// --- Depth precision -----------------------------------------------------------

// glFrustum with far/near = 1e7 (near 0.01, far 1e5): pairs of crossing
// planes at eye distances 1, 100 and 1e4, so the depth test must resolve
// their intersection lines with what precision is left far away.
void depth_ratio(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.01, 0.01, 0.01, 1e5);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  const float distances[] = {1.0f, 100.0f, 1e4f};
  int k = 0;
  for (float d : distances) {
    const float y0 = (-0.9f + 0.6f * k++) * d, y1 = y0 + 0.55f * d;
    const float tilt = 0.05f * d;
    emit(gl, GL_QUADS, {vtx(-d, y0, -d - tilt, kCorner[0]), vtx(d, y0, -d + tilt, kCorner[0]),
                        vtx(d, y1, -d + tilt, kCorner[1]), vtx(-d, y1, -d - tilt, kCorner[1])});
    emit(gl, GL_QUADS, {vtx(-d, y0, -d + tilt, kCorner[2]), vtx(d, y0, -d - tilt, kCorner[2]),
                        vtx(d, y1, -d - tilt, palette(k)), vtx(-d, y1, -d + tilt, palette(k))});
  }
  gl.Disable(GL_DEPTH_TEST);
}

// Degenerate depth ranges: reversed (1, 0) with GL_GREATER, collapsed
// (0.5, 0.5) with GL_EQUAL against a 0.5 clear, and triangles lying exactly
// on the near and far planes (z = -w and z = w) with GL_LEQUAL.
void depth_range_edges(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f, 0.5);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthRange(1.0, 0.0);
  gl.DepthFunc(GL_GREATER);
  corner_triangle(gl, {{-0.95f, -0.95f, -0.9f, 1}, {-0.05f, -0.95f, 0.9f, 1}, {-0.5f, -0.05f, 0.0f, 1}});
  gl.DepthRange(0.5, 0.5);
  gl.DepthFunc(GL_EQUAL);
  corner_triangle(gl, {{0.05f, -0.95f, -0.7f, 1}, {0.95f, -0.95f, 0.7f, 1}, {0.5f, -0.05f, 0.3f, 1}});
  gl.DepthRange(0.0, 1.0);
  gl.DepthFunc(GL_ALWAYS);
  corner_triangle(gl, {{-0.95f, 0.05f, -1, 1}, {-0.05f, 0.05f, -1, 1}, {-0.5f, 0.95f, -1, 1}});
  corner_triangle(gl, {{0.05f, 0.05f, 2, 2}, {0.95f, 0.05f, 1, 1}, {0.5f, 0.95f, 0.5f, 0.5f}});
  gl.DepthFunc(GL_LEQUAL);
  corner_triangle(gl, {{-0.7f, 0.3f, 1, 1}, {0.7f, 0.3f, 1, 1}, {0.0f, 0.7f, 1, 1}});
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

// --- GL 1.4 attributes ---------------------------------------------------------
// Hostile secondary colours (GL_COLOR_SUM), fog coordinates
// (GL_FOG_COORD_SRC = GL_FOG_COORD) and point parameters. refgl models none
// of them: these cases are held to the bit-exact comparison with OSMesa
// (the stress table lists them as not measured).

// The extreme values a row of triangles (or a column of points) gets, one each.
constexpr float kHostile[] = {kNaN, kInf, -kInf, 1e30f, -1e30f, 1e-39f};
constexpr int kHostileCount = int(sizeof kHostile / sizeof kHostile[0]);

// A vertex with GL 1.4's attributes besides the primary colour.
struct Gl14Vertex {
  float x, y;
  Color colour;
  float secondary[3];
  float fog;
};

// Two rows of triangles: in the lower one, vertex 1 of triangle k carries
// kHostile[k] in secondary channel k % 3 and as its fog coordinate; in the
// upper one every vertex of triangle k does.
std::vector<Gl14Vertex> hostile_gl14_rows() {
  std::vector<Gl14Vertex> vs;
  const float width = 1.9f / kHostileCount;
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < kHostileCount; ++k) {
      const float x = -0.95f + width * float(k), y = row ? 0.1f : -0.9f;
      const float xs[3] = {x, x + 0.9f * width, x + 0.45f * width};
      const float ys[3] = {y, y, y + 0.8f};
      for (int i = 0; i < 3; ++i) {
        Gl14Vertex v{xs[i], ys[i], kCorner[i], {0.3f, 0.6f, 0.2f}, 0.5f};
        if (row == 1 || i == 1) {
          v.secondary[k % 3] = kHostile[k];
          v.fog = kHostile[k];
        }
        vs.push_back(v);
      }
    }
  return vs;
}

// Every attribute given before its vertex (immediate mode, or compiled).
void emit_gl14(const GLDispatch& gl, GLenum mode, const std::vector<Gl14Vertex>& vs) {
  gl.Begin(mode);
  for (const Gl14Vertex& v : vs) {
    gl.Color4f(v.colour.r, v.colour.g, v.colour.b, v.colour.a);
    gl.SecondaryColor3fv(v.secondary);
    gl.FogCoordf(v.fog);
    gl.Vertex2f(v.x, v.y);
  }
  gl.End();
}

// Every attribute from one interleaved client array (glDrawArrays).
void draw_gl14_arrays(const GLDispatch& gl, GLenum mode, const std::vector<Gl14Vertex>& vs) {
  const GLsizei stride = sizeof(Gl14Vertex);
  gl.VertexPointer(2, GL_FLOAT, stride, &vs[0].x);
  gl.ColorPointer(4, GL_FLOAT, stride, &vs[0].colour.r);
  gl.SecondaryColorPointer(3, GL_FLOAT, stride, vs[0].secondary);
  gl.FogCoordPointer(GL_FLOAT, stride, &vs[0].fog);
  const GLenum arrays[] = {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                           GL_FOG_COORD_ARRAY};
  for (GLenum a : arrays) gl.EnableClientState(a);
  gl.DrawArrays(mode, 0, GLsizei(vs.size()));
  for (GLenum a : arrays) gl.DisableClientState(a);
}

// Separate triangles, each with vertex 1's secondary colour and fog
// coordinate as current values set before its glBegin.
void emit_gl14_current_per_triangle(const GLDispatch& gl, const std::vector<Gl14Vertex>& vs) {
  for (size_t t = 0; t + 2 < vs.size(); t += 3) {
    gl.SecondaryColor3fv(vs[t + 1].secondary);
    gl.FogCoordf(vs[t + 1].fog);
    gl.Begin(GL_TRIANGLES);
    for (size_t i = t; i < t + 3; ++i) {
      gl.Color4f(vs[i].colour.r, vs[i].colour.g, vs[i].colour.b, vs[i].colour.a);
      gl.Vertex2f(vs[i].x, vs[i].y);
    }
    gl.End();
  }
}

// GL_TRIANGLES through `path`. A display list keeps secondary colours and
// fog coordinates only outside glBegin/glEnd (README: Mesa keeps them per
// vertex too), so the list path compiles them as current values between
// the triangles.
void submit_gl14(const GLDispatch& gl, Path path, const std::vector<Gl14Vertex>& vs) {
  switch (path) {
    case Path::kImmediate: return emit_gl14(gl, GL_TRIANGLES, vs);
    case Path::kArrays: return draw_gl14_arrays(gl, GL_TRIANGLES, vs);
    case Path::kList: return call_compiled(gl, [&] { emit_gl14_current_per_triangle(gl, vs); });
  }
}

// A small triangle at the top right with no per-vertex secondary colour or
// fog coordinate: the current values (a constant in llvmpipe's shaders).
void current_value_triangle(const GLDispatch& gl) {
  const float t[3][4] = {{0.55f, 0.92f, 0, 1}, {0.95f, 0.92f, 0, 1}, {0.75f, 0.99f, 0, 1}};
  corner_triangle(gl, t);
}

// GL_COLOR_SUM with the hostile rows, smooth, then flat (the provoking
// vertex's secondary colour) over them, then a non-finite current value.
void hostile_secondary_colours(const GLDispatch& gl, int w, int h, Path path) {
  ndc_frame(gl, w, h);
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_COLOR_SUM);
  const std::vector<Gl14Vertex> rows = hostile_gl14_rows();
  submit_gl14(gl, path, rows);
  gl.ShadeModel(GL_FLAT);
  gl.Scalef(1.0f, 0.5f, 1.0f);  // the same rows at half height, flat
  submit_gl14(gl, path, rows);
  gl.LoadIdentity();
  gl.ShadeModel(GL_SMOOTH);
  gl.SecondaryColor3f(kNaN, kInf, -kInf);
  current_value_triangle(gl);
  gl.SecondaryColor3f(0, 0, 0);
  gl.Disable(GL_COLOR_SUM);
}

// The fog equations of the four quarters of the window: GL_LINEAR over
// [0, 1] and over an empty range (an infinite scale), GL_EXP and GL_EXP2.
struct FogQuarter {
  GLenum mode;
  float start, end;
};
constexpr FogQuarter kFogQuarters[] = {
    {GL_LINEAR, 0.0f, 1.0f}, {GL_EXP, 0.0f, 1.0f}, {GL_EXP2, 0.0f, 1.0f}, {GL_LINEAR, 0.5f, 0.5f}};

// The hostile rows fogged by their fog coordinates, once per quarter,
// each with a non-finite current fog coordinate for a last triangle.
void hostile_fog_coords(const GLDispatch& gl, int w, int h, Path path) {
  ndc_frame(gl, w, h);
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  gl.Fogf(GL_FOG_DENSITY, 2.0f);
  const GLfloat colour[4] = {0.9f, 0.8f, 0.7f, 1.0f};
  gl.Fogfv(GL_FOG_COLOR, colour);
  const std::vector<Gl14Vertex> rows = hostile_gl14_rows();
  for (int q = 0; q < 4; ++q) {
    gl.Viewport((q % 2) * w / 2, (q / 2) * h / 2, w / 2, h / 2);
    gl.Fogi(GL_FOG_MODE, GLint(kFogQuarters[q].mode));
    gl.Fogf(GL_FOG_START, kFogQuarters[q].start);
    gl.Fogf(GL_FOG_END, kFogQuarters[q].end);
    submit_gl14(gl, path, rows);
    gl.FogCoordf(kHostile[q]);
    current_value_triangle(gl);
  }
  gl.Viewport(0, 0, w, h);
  gl.FogCoordf(0);
  gl.Fogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  gl.Fogf(GL_FOG_START, 0.0f);
  gl.Fogf(GL_FOG_END, 1.0f);
  gl.Fogf(GL_FOG_DENSITY, 1.0f);
  gl.Disable(GL_FOG);
}

// Resets the point state hostile_* cases change.
void default_points(const GLDispatch& gl) {
  const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
  gl.PointParameterf(GL_POINT_SIZE_MIN, 0.0f);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 255.0f);
  gl.PointSize(1.0f);
}

// A row of points at eye distances from 0 to 9e29 (an orthographic
// projection 1e30 deep): d * d overflows from about 1.8e19 on.
void points_at_distances(const GLDispatch& gl, float y, int colour) {
  const float eye_z[] = {0.0f, -1e-20f, -0.5f, -2.0f, -1e10f, -1e19f, -1e20f, -9e29f};
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 8; ++i) {
    const Color c = palette(colour + i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Normal3f(0.0f, 0.6f, 0.8f);
    gl.Vertex3f(-0.875f + 0.25f * float(i), y, eye_z[i]);
  }
  gl.End();
}

// GL_POINT_DISTANCE_ATTENUATION factors with NaN, Inf, overflowing and
// vanishing terms, a row each: size / sqrt(a + b d + c d^2) clamped to
// [1, 12]. With `lit`, the distance comes from the eye position lighting
// computes rather than its own dot product.
void hostile_attenuation(const GLDispatch& gl, int w, int h, bool lit) {
  setup_ndc(gl, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.Ortho(-1, 1, -1, 1, -1e30, 1e30);
  gl.MatrixMode(GL_MODELVIEW);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  if (lit) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    gl.Enable(GL_COLOR_MATERIAL);
  }
  const GLfloat factors[][3] = {{kNaN, 0, 0}, {0, kNaN, 0}, {0, kInf, 0}, {0, 0, kInf},
                                {0, 0, 1},    {-kInf, 0, 0}, {1e-30f, 0, 0}, {0, 0, 0}};
  gl.PointSize(6.0f);
  gl.PointParameterf(GL_POINT_SIZE_MIN, 1.0f);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 12.0f);
  for (int row = 0; row < 8; ++row) {
    gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, factors[row]);
    points_at_distances(gl, -0.875f + 0.25f * float(row), 8 * row);
  }
  default_points(gl);
  gl.Disable(GL_COLOR_MATERIAL);
  unlit(gl);
}

// Hostile point sizes (columns) under hostile GL_POINT_SIZE_MIN/MAX pairs
// (rows, min above max among them), with or without attenuation (then
// the limits apply to the size itself).
void hostile_point_limits(const GLDispatch& gl, int w, int h, bool attenuated) {
  ndc_frame(gl, w, h);
  gl.Disable(GL_DEPTH_TEST);
  const float sizes[] = {kNaN, kInf, 1e30f, 1e-30f, 4.0f};
  const float limits[][2] = {{kNaN, 255}, {0, kNaN}, {kNaN, kNaN}, {0, kInf},
                             {1e30f, 255}, {5, 2},   {0, 0},       {1e-30f, 1e-30f}};
  const GLfloat factors[3] = {0.5f, 0.5f, 0.0f};
  if (attenuated) gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, factors);
  for (int row = 0; row < 8; ++row) {
    gl.PointParameterf(GL_POINT_SIZE_MIN, limits[row][0]);
    gl.PointParameterf(GL_POINT_SIZE_MAX, limits[row][1]);
    for (int col = 0; col < 5; ++col) {
      gl.PointSize(sizes[col]);
      const Color c = palette(5 * row + col);
      gl.Color3f(c.r, c.g, c.b);
      gl.Begin(GL_POINTS);
      gl.Vertex3f(-0.8f + 0.4f * float(col), -0.875f + 0.25f * float(row), 0.3f);
      gl.End();
    }
  }
  default_points(gl);
}

// Points above llvmpipe's wide point threshold (10000 pixels), drawn as
// two triangles whose edges (biased by 1/8 pixel) cross the window: each
// centre is in a viewport far wider than the window, half the point's size
// from an edge. With attenuation the glPointSize is above the threshold and
// the vertices' sizes (clamped to 255) below it: still two triangles.
void wide_point_edges(const GLDispatch& gl, int w, int h, bool attenuated) {
  ndc_frame(gl, w, h);
  gl.PointParameterf(GL_POINT_SIZE_MAX, 1e5f);
  const float sizes[] = {10000.5f, 12000.3f, 20001.0f, 16383.75f};
  const float edges[][2] = {{20.3f, 30.6f}, {40.1f, 12.5f}, {52.0f, 50.0f}, {30.7f, 44.2f}};
  constexpr int kViewport = 16000;  // within GL_MAX_VIEWPORT_DIMS
  for (int i = 0; i < 4; ++i) {
    const float size = attenuated ? 100.5f + 10.3f * float(i) : sizes[i];
    const GLfloat factors[3] = {(sizes[i] / size) * (sizes[i] / size), 0.0f, 0.0f};
    if (attenuated) gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, factors);
    const float side = i % 2 ? -0.5f : 0.5f;  // the right or the left edge, the top or the bottom
    gl.Viewport(int(edges[i][0] - side * size) - kViewport / 2,
                int(edges[i][1] - side * size) - kViewport / 2, kViewport, kViewport);
    gl.PointSize(sizes[i]);
    const Color c = palette(3 * i + 1);
    gl.Color3f(c.r, c.g, c.b);
    // A fraction of a pixel off the viewport's centre.
    const float x = (0.37f + 0.11f * float(i)) / (kViewport / 2);
    const float y = (0.61f - 0.13f * float(i)) / (kViewport / 2);
    gl.Begin(GL_POINTS);
    gl.Vertex3f(x, y, 0.2f * float(i) - 0.3f);
    gl.End();
  }
  gl.Viewport(0, 0, w, h);
  default_points(gl);
  gl.Disable(GL_DEPTH_TEST);
}

// --- GL 1.5 occlusion queries ----------------------------------------------------

// The GL_SAMPLES_PASSED count of `draw`.
GLuint samples_passed(const GLDispatch& gl, const std::function<void()>& draw) {
  GLuint query = 0;
  gl.GenQueries(1, &query);
  gl.BeginQuery(GL_SAMPLES_PASSED, query);
  draw();
  gl.EndQuery(GL_SAMPLES_PASSED);
  GLuint count = 0;
  gl.GetQueryObjectuiv(query, GL_QUERY_RESULT, &count);
  gl.DeleteQueries(1, &query);
  return count;
}

// Writes counts into the image, one a row from the top: bit k of a count
// is pixel k of its row, white or black, by a scissored clear.
void write_counts(const GLDispatch& gl, int h, const std::vector<GLuint>& counts) {
  gl.Enable(GL_SCISSOR_TEST);
  for (size_t row = 0; row < counts.size(); ++row)
    for (int k = 0; k < 32; ++k) {
      gl.Scissor(k, h - 1 - int(row), 1, 1);
      const float bit = (counts[row] >> k) & 1u ? 1.0f : 0.0f;
      gl.ClearColor(bit, bit, bit, 1.0f);
      gl.Clear(GL_COLOR_BUFFER_BIT);
    }
  gl.Disable(GL_SCISSOR_TEST);
}

// Samples counted over hostile draws (each clears the frame first), the
// counts written over the last one's image: NaN and Inf vertices
// (immediate, array, list), NaN colours under the alpha test, points
// under NaN attenuation, a point above the wide point threshold, and
// triangles 1e7 pixels across.
void occlusion_of_hostile_draws(const GLDispatch& gl, int w, int h) {
  const Path paths[] = {Path::kImmediate, Path::kArrays, Path::kList};
  std::vector<GLuint> counts;
  for (int p = 0; p < 3; ++p)
    counts.push_back(samples_passed(gl, [&] { nonfinite_vertices(gl, w, h, p == 1 ? kInf : kNaN, paths[p]); }));
  counts.push_back(samples_passed(gl, [&] {
    gl.Enable(GL_ALPHA_TEST);
    gl.AlphaFunc(GL_GREATER, 0.5f);
    nonfinite_colours(gl, w, h, kNaN, Path::kImmediate);
    gl.Disable(GL_ALPHA_TEST);
  }));
  counts.push_back(samples_passed(gl, [&] {
    const GLfloat factors[3] = {0, kNaN, 0};
    gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, factors);
    gl.PointParameterf(GL_POINT_SIZE_MIN, 3.0f);
    hostile_lines_and_points(gl, GL_POINTS);
    default_points(gl);
  }));
  counts.push_back(samples_passed(gl, [&] {
    gl.PointParameterf(GL_POINT_SIZE_MAX, 1e5f);
    gl.PointSize(10001.0f);
    emit(gl, GL_POINTS, {vtx(0.2f, 0.1f, 0.3f, kCorner[1])});
    default_points(gl);
  }));
  counts.push_back(samples_passed(gl, [&] { far_reaching(gl, w, h, 1e7f); }));
  write_counts(gl, h, counts);
}

// --- The table -----------------------------------------------------------------

struct Case {
  std::string name;
  int width, height;
  SizedDraw draw;
  int depth_bits = 24;
};

std::vector<Case> stress_cases() {
  std::vector<Case> cases = {
      {"stress_coords_1e-30", 64, 64, [](auto& gl, int w, int h) { scaled_coords(gl, w, h, 1e-30); }},
      {"stress_coords_1e30", 64, 64, [](auto& gl, int w, int h) { scaled_coords(gl, w, h, 1e30); }},
      {"stress_coords_1e30_clipped", 64, 64, huge_clipped},
      {"stress_denormal_vertices", 64, 64, [](auto& gl, int w, int h) { scaled_coords(gl, w, h, 4e-39); }},
      {"stress_nan_normals", 64, 64, [](auto& gl, int w, int h) { nonfinite_normals(gl, w, h, kNaN, false); }},
      {"stress_inf_normals_normalize", 64, 64, [](auto& gl, int w, int h) { nonfinite_normals(gl, w, h, kInf, true); }},
      {"stress_nan_clear_and_depth_range", 64, 64, nonfinite_clear_and_range},
      {"stress_flat_nan_colour", 64, 64, flat_nan_colour},
      {"stress_nan_spot_cutoff", 64, 64, [](auto& gl, int w, int h) { nan_light_state(gl, w, h, 0); }},
      {"stress_nan_spot_exponent", 64, 64, [](auto& gl, int w, int h) { nan_light_state(gl, w, h, 1); }},
      {"stress_nan_shininess", 64, 64, [](auto& gl, int w, int h) { nan_light_state(gl, w, h, 2); }},
      {"stress_nan_spot_direction", 64, 64, [](auto& gl, int w, int h) { nan_light_state(gl, w, h, 3); }},
      {"stress_two_side_nan_normals", 64, 64, two_side_nan_normals},
      {"stress_nan_modelview", 64, 64, [](auto& gl, int w, int h) { nonfinite_matrix(gl, w, h, GL_MODELVIEW, kNaN, 5); }},
      {"stress_inf_modelview", 64, 64, [](auto& gl, int w, int h) { nonfinite_matrix(gl, w, h, GL_MODELVIEW, kInf, 12); }},
      {"stress_nan_projection", 64, 64, [](auto& gl, int w, int h) { nonfinite_matrix(gl, w, h, GL_PROJECTION, kNaN, 15); }},
      {"stress_inf_projection", 64, 64, [](auto& gl, int w, int h) { nonfinite_matrix(gl, w, h, GL_PROJECTION, -kInf, 10); }},
      {"stress_matrix_overflow", 64, 64, matrix_overflow},
      {"stress_w_near_zero", 64, 64, small_w},
      {"stress_negative_w", 64, 64, negative_w},
      {"stress_near_plane_grazing", 64, 64, near_plane_grazing},
      {"stress_singular_modelview_normals", 64, 64, [](auto& gl, int w, int h) { scaled_modelview(gl, w, h, 0.0f, false); }},
      {"stress_singular_modelview_normalize", 64, 64, [](auto& gl, int w, int h) { scaled_modelview(gl, w, h, 0.0f, true); }},
      {"stress_near_singular_modelview", 64, 64, [](auto& gl, int w, int h) { scaled_modelview(gl, w, h, 1e-7f, true); }},
      {"stress_near_singular_modelview_1e-30", 64, 64, [](auto& gl, int w, int h) { scaled_modelview(gl, w, h, 1e-30f, true); }},
      {"stress_zero_normal_normalize", 64, 64, [](auto& gl, int w, int h) { short_normals(gl, w, h, 0.0f, GL_NORMALIZE, 1.0f); }},
      {"stress_tiny_normal_normalize", 64, 64, [](auto& gl, int w, int h) { short_normals(gl, w, h, 1e-20f, GL_NORMALIZE, 1.0f); }},
      {"stress_denormal_normal_normalize", 64, 64, [](auto& gl, int w, int h) { short_normals(gl, w, h, 1e-39f, GL_NORMALIZE, 1.0f); }},
      {"stress_tiny_normal_rescale", 64, 64, [](auto& gl, int w, int h) { short_normals(gl, w, h, 1e-20f, GL_RESCALE_NORMAL, 1.0f); }},
      {"stress_rescale_scale_1e-20", 64, 64, [](auto& gl, int w, int h) { short_normals(gl, w, h, 1.0f, GL_RESCALE_NORMAL, 1e-20f); }},
      {"stress_rescale_scale_1e20", 64, 64, [](auto& gl, int w, int h) { short_normals(gl, w, h, 1.0f, GL_RESCALE_NORMAL, 1e20f); }},
      {"stress_attenuation_overflow", 64, 64, attenuation_overflow},
      {"stress_light_at_vertex", 64, 64, light_at_vertex},
      {"stress_slivers", 64, 64, slivers},
      {"stress_degenerate", 64, 64, degenerate},
      {"stress_subpixel", 64, 64, subpixel},
      {"stress_framebuffer_1x1", 1, 1, one_pixel},
      {"stress_viewport_1x1", 64, 64, viewport_1x1},
      {"stress_max_viewport", 64, 64, max_viewport},
      {"stress_framebuffer_max_width", 16384, 3, long_window},
      {"stress_framebuffer_max_height", 3, 16384, long_window},
      {"stress_million_vertex_strip", 64, 64, [](auto& gl, int w, int h) { million_strip(gl, w, h, Path::kImmediate); }},
      {"stress_million_vertex_strip_arrays", 64, 64, [](auto& gl, int w, int h) { million_strip(gl, w, h, Path::kArrays); }},
      {"stress_million_vertex_strip_list", 64, 64, [](auto& gl, int w, int h) { million_strip(gl, w, h, Path::kList); }},
      {"stress_million_vertex_polygon", 64, 64, [](auto& gl, int w, int h) { million_polygon(gl, w, h, 32, 32); }},
      {"stress_million_vertex_polygon_clipped", 64, 64, [](auto& gl, int w, int h) { million_polygon(gl, w, h, 3, 58.5f); }},
      {"stress_million_vertex_strip_near_plane", 64, 64, million_strip_near_plane},
      {"stress_depth_ratio_1e7", 64, 64, depth_ratio},
      {"stress_depth_ratio_1e7_z16", 64, 64, depth_ratio, 16},
      {"stress_depth_range_edges", 64, 64, depth_range_edges},
      {"stress_depth_range_edges_z16", 64, 64, depth_range_edges, 16},
  };
  // NaN and Inf vertices and colours through each submission path.
  const std::pair<const char*, Path> paths[] = {
      {"", Path::kImmediate}, {"_arrays", Path::kArrays}, {"_list", Path::kList}};
  for (const auto& [suffix, path] : paths)
    for (const auto& [word, bad] : {std::pair{"nan", kNaN}, std::pair{"inf", kInf}}) {
      const std::string tail = std::string(suffix);
      cases.push_back({std::string("stress_") + word + "_vertices" + tail, 64, 64,
                       [bad = bad, path = path](auto& gl, int w, int h) {
                         nonfinite_vertices(gl, w, h, bad, path);
                       }});
      cases.push_back({std::string("stress_") + word + "_colours" + tail, 64, 64,
                       [bad = bad, path = path](auto& gl, int w, int h) {
                         nonfinite_colours(gl, w, h, bad, path);
                       }});
    }
  for (const LightStateCase& c : kLightStateCases)
    cases.push_back({c.name, 64, 64, [&c](auto& gl, int w, int h) { light_state_case(gl, w, h, c); }});
  for (const MatrixCase& c : kMatrixCases)
    cases.push_back({c.name, 64, 64, [&c](auto& gl, int w, int h) { matrix_case(gl, w, h, c); }});
  cases.push_back({"stress_far_viewports", 64, 64, far_viewports});
  // Guard band and fixed-point range: triangles reaching 1e3 to 1e7 pixels.
  for (const auto& [name, extent] : {std::pair{"1e3", 1e3f}, std::pair{"1e4", 1e4f}, std::pair{"3e4", 3e4f},
                                     std::pair{"1e5", 1e5f}, std::pair{"1e6", 1e6f}, std::pair{"1e7", 1e7f}})
    cases.push_back({std::string("stress_far_reaching_") + name, 64, 64,
                     [extent = extent](auto& gl, int w, int h) { far_reaching(gl, w, h, extent); }});
  // GL 1.4's attributes, the vertex ones through each submission path.
  for (const auto& [suffix, path] : paths) {
    cases.push_back({std::string("stress_hostile_secondary_colours") + suffix, 64, 64,
                     [path = path](auto& gl, int w, int h) { hostile_secondary_colours(gl, w, h, path); }});
    cases.push_back({std::string("stress_hostile_fog_coords") + suffix, 64, 64,
                     [path = path](auto& gl, int w, int h) { hostile_fog_coords(gl, w, h, path); }});
  }
  for (bool lit : {false, true})
    cases.push_back({std::string("stress_hostile_point_attenuation") + (lit ? "_lit" : ""), 64, 64,
                     [lit](auto& gl, int w, int h) { hostile_attenuation(gl, w, h, lit); }});
  for (bool attenuated : {false, true})
    cases.push_back({std::string("stress_hostile_point_limits") + (attenuated ? "_attenuated" : ""),
                     64, 64,
                     [attenuated](auto& gl, int w, int h) { hostile_point_limits(gl, w, h, attenuated); }});
  for (bool attenuated : {false, true})
    cases.push_back({std::string("stress_wide_point_edges") + (attenuated ? "_attenuated" : ""), 64, 64,
                     [attenuated](auto& gl, int w, int h) { wide_point_edges(gl, w, h, attenuated); }});
  cases.push_back({"stress_occlusion_of_hostile_draws", 64, 64, occlusion_of_hostile_draws});
  for (const UnmodelledCase& c : kUnmodelledCases)
    cases.push_back({c.name, 64, 64, [&c](auto& gl, int w, int h) {
                       ndc_frame(gl, w, h);
                       gl.Disable(GL_DEPTH_TEST);
                       c.draw(gl);
                     }});
  // Shininess 0 and 128 with N.H near 0 and near 1.
  for (float shininess : {0.0f, 128.0f})
    for (bool near_one : {false, true}) {
      std::string name = std::string("stress_shininess_") + (shininess == 0 ? "0" : "128") +
                         "_ndoth_near_" + (near_one ? "1" : "0");
      cases.push_back({name, 64, 64, [=](auto& gl, int w, int h) {
                         shininess_case(gl, w, h, shininess, near_one);
                       }});
    }
  // Spot cutoffs 0, 90 and 180 (no spot) with exponents 0 and 128.
  for (int cutoff : {0, 90, 180})
    for (int exponent : {0, 128})
      cases.push_back({"stress_spot_cutoff_" + std::to_string(cutoff) + "_exp_" +
                           std::to_string(exponent),
                       64, 64, [=](auto& gl, int w, int h) {
                         spot_case(gl, w, h, float(cutoff), float(exponent));
                       }});
  return cases;
}

}  // namespace

void add_stress_suite_scenes(std::vector<Scene>& scenes) {
  for (Case& c : stress_cases()) {
    Scene s = make(std::move(c.name), c.width, c.height, std::move(c.draw));
    s.depth_bits = c.depth_bits;
    scenes.push_back(std::move(s));
  }
}
