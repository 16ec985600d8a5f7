// Seeded random scenes: mixes of every polygon primitive with random colours,
// shading, depth and cull state under random perspective or orthographic
// projections. The geometry deliberately crosses the clip volume on all
// sides, including vertices behind the eye (clip w < 0).
//
// Each scene is generated once, from its own std::mt19937 seed, into a plain
// description; the draw function only replays that description, so it is
// repeatable and identical for both libraries. (The scenes are stable from run
// to run of one build; another standard library's distributions would give
// other scenes.)
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <tuple>

namespace {

using namespace scene;

constexpr int kRandomSceneCount = 200;
constexpr unsigned kFirstSeed = 1000;
constexpr float kPi = 3.14159265358979f;

// How a primitive passes its attributes, to spread the corpus over the API.
enum class ColorCall { Color4f, Color3f, Color4ub };
enum class VertexCall { Vertex3f, Vertex3d, Vertex4fScaled };

struct Primitive {
  GLenum mode;
  std::vector<Vertex> vertices;
  ColorCall color_call;
  VertexCall vertex_call;
  float w_scale;  // Vertex4fScaled sends (x, y, z, 1) * w_scale: same point, other w
};

struct Projection {
  bool perspective;
  double left, right, bottom, top, near, far;
};

struct RandomScene {
  int width, height;
  int viewport[4];
  double depth_range[2];
  Projection projection;
  float translate[3], angle, axis[3], scale[3];
  Color clear_color;
  double clear_depth;
  int clear_stencil;
  bool depth_test, depth_mask, cull;
  GLenum depth_func, cull_face, front_face, shade_model;
  std::vector<Primitive> primitives;
};

// Thin wrapper over std::mt19937 with the distributions the generator needs.
class Random {
 public:
  explicit Random(unsigned seed) : rng_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  template <typename T, size_t N>
  T pick(const T (&options)[N]) {
    return options[integer(0, static_cast<int>(N) - 1)];
  }
  Color color() { return Color{uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1)}; }

 private:
  std::mt19937 rng_;
};

struct Vec3 {
  float x, y, z;
};

Vec3 random_point(Random& r, float extent) {
  return Vec3{r.uniform(-extent, extent), r.uniform(-extent, extent), r.uniform(-extent, extent)};
}

Vertex at(const Vec3& p, Color c) { return vtx(p.x, p.y, p.z, c); }

// n points on an ellipse in a random plane, at increasing angles: a planar
// convex polygon (or fan rim when `span` < 2 pi).
std::vector<Vec3> ellipse(Random& r, int n, float span) {
  Vec3 centre = random_point(r, 3.5f), u = random_point(r, 3.0f), v = random_point(r, 3.0f);
  float start = r.uniform(0, 2 * kPi);
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    float a = start + span * static_cast<float>(i) / static_cast<float>(n);
    float cu = std::cos(a), sv = std::sin(a);
    points.push_back({centre.x + cu * u.x + sv * v.x, centre.y + cu * u.y + sv * v.y,
                      centre.z + cu * u.z + sv * v.z});
  }
  return points;
}

// Two rails of a wobbly ribbon, interleaved: the vertex order of triangle and
// quad strips.
std::vector<Vec3> ribbon(Random& r, int pairs) {
  Vec3 p = random_point(r, 3.5f), step = random_point(r, 1.2f), across = random_point(r, 1.5f);
  std::vector<Vec3> points;
  for (int i = 0; i < pairs; ++i) {
    Vec3 wobble = random_point(r, 0.3f);
    points.push_back({p.x + wobble.x, p.y + wobble.y, p.z + wobble.z});
    points.push_back({p.x + across.x, p.y + across.y, p.z + across.z});
    p = {p.x + step.x, p.y + step.y, p.z + step.z};
  }
  return points;
}

std::vector<Vec3> triangle_points(Random& r) {
  std::vector<Vec3> points;
  for (int t = r.integer(1, 4); t > 0; --t) {
    Vec3 centre = random_point(r, 3.5f);
    float size = r.uniform(0.3f, 6.0f);
    for (int k = 0; k < 3; ++k) {
      Vec3 d = random_point(r, size);
      points.push_back({centre.x + d.x, centre.y + d.y, centre.z + d.z});
    }
  }
  return points;
}

std::vector<Vec3> primitive_points(Random& r, GLenum mode) {
  switch (mode) {
    case GL_TRIANGLES: return triangle_points(r);
    case GL_TRIANGLE_STRIP: {
      std::vector<Vec3> points = ribbon(r, r.integer(2, 5));
      if (r.chance(0.5)) points.push_back(random_point(r, 3.5f));  // odd vertex count
      return points;
    }
    case GL_QUAD_STRIP: return ribbon(r, r.integer(2, 6));
    case GL_TRIANGLE_FAN: {
      int count = r.integer(3, 9);
      float span = r.uniform(kPi, 2 * kPi);
      std::vector<Vec3> rim = ellipse(r, count, span);
      Vec3 centre = rim[0];
      Vec3 shift = random_point(r, 0.8f);
      rim.insert(rim.begin(), {centre.x + shift.x, centre.y + shift.y, centre.z + shift.z});
      return rim;
    }
    case GL_QUADS: {
      std::vector<Vec3> points;
      for (int q = r.integer(1, 3); q > 0; --q) {
        std::vector<Vec3> quad = ellipse(r, 4, 2 * kPi);
        points.insert(points.end(), quad.begin(), quad.end());
      }
      return points;
    }
    default: return ellipse(r, r.integer(3, 9), 2 * kPi);  // GL_POLYGON
  }
}

Primitive random_primitive(Random& r) {
  const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                          GL_QUADS,     GL_QUAD_STRIP,     GL_POLYGON};
  const ColorCall colors[] = {ColorCall::Color4f, ColorCall::Color3f, ColorCall::Color4ub};
  const VertexCall vertices[] = {VertexCall::Vertex3f, VertexCall::Vertex3d,
                                 VertexCall::Vertex4fScaled};
  Primitive p;
  p.mode = r.pick(modes);
  for (const Vec3& point : primitive_points(r, p.mode)) p.vertices.push_back(at(point, r.color()));
  p.color_call = r.pick(colors);
  p.vertex_call = r.pick(vertices);
  p.w_scale = r.uniform(0.25f, 3.0f);
  return p;
}

Projection random_projection(Random& r, int width, int height) {
  Projection p;
  p.perspective = r.chance(0.65);
  float aspect = static_cast<float>(width) / static_cast<float>(height);
  if (p.perspective) {
    p.near = r.uniform(0.2f, 2.0f);
    p.far = p.near + r.uniform(12.0f, 60.0f);
    double half = p.near * std::tan(r.uniform(0.3f, 1.1f));
    double shift_x = r.uniform(-0.3f, 0.3f) * half, shift_y = r.uniform(-0.3f, 0.3f) * half;
    p.left = -half * aspect + shift_x;
    p.right = half * aspect + shift_x;
    p.bottom = -half + shift_y;
    p.top = half + shift_y;
  } else {
    double half = r.uniform(2.0f, 6.0f);
    double cx = r.uniform(-1.0f, 1.0f), cy = r.uniform(-1.0f, 1.0f);
    p.left = cx - half * aspect;
    p.right = cx + half * aspect;
    p.bottom = cy - half;
    p.top = cy + half;
    p.near = r.uniform(-3.0f, 0.5f);
    p.far = p.near + r.uniform(1.0f, 8.0f);
  }
  return p;
}

// The depth function and a clear depth under which it lets something
// through: LESS-like functions start from a far clear value (perspective
// depths crowd towards 1), GREATER-like ones from a near one. NEVER and EQUAL
// (which pass nothing or almost nothing) are rare, so most scenes show
// geometry.
void random_depth(Random& r, RandomScene& s) {
  const GLenum common[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_GEQUAL, GL_NOTEQUAL, GL_ALWAYS};
  const GLenum rare[] = {GL_NEVER, GL_EQUAL};
  s.depth_test = r.chance(0.75);
  s.depth_func = r.chance(0.05) ? r.pick(rare) : r.pick(common);
  s.depth_mask = r.chance(0.85);
  bool greater = s.depth_func == GL_GREATER || s.depth_func == GL_GEQUAL;
  bool less = s.depth_func == GL_LESS || s.depth_func == GL_LEQUAL;
  if (greater)
    s.clear_depth = r.chance(0.7) ? 0.0 : r.uniform(0.0f, 0.4f);
  else if (less)
    s.clear_depth = r.chance(0.7) ? 1.0 : r.uniform(0.95f, 1.0f);
  else
    s.clear_depth = r.chance(0.5) ? 0.5 : r.uniform(0.0f, 1.0f);
  s.clear_stencil = r.integer(0, 255);
}

// Cull and shading state. Culling both faces leaves nothing, so it is rare.
void random_raster_state(Random& r, RandomScene& s) {
  const GLenum faces[] = {GL_BACK, GL_FRONT};
  const GLenum windings[] = {GL_CCW, GL_CW};
  s.cull = r.chance(0.4);
  s.cull_face = r.chance(0.05) ? GL_FRONT_AND_BACK : r.pick(faces);
  s.front_face = r.pick(windings);
  s.shade_model = r.chance(0.5) ? GL_SMOOTH : GL_FLAT;
}

void random_viewport(Random& r, RandomScene& s) {
  s.viewport[0] = 0;
  s.viewport[1] = 0;
  s.viewport[2] = s.width;
  s.viewport[3] = s.height;
  if (r.chance(0.2)) {  // offset, and possibly reaching past the window
    s.viewport[0] = r.integer(-s.width / 4, s.width / 2);
    s.viewport[1] = r.integer(-s.height / 4, s.height / 2);
    s.viewport[2] = r.integer(s.width / 4, s.width + s.width / 2);
    s.viewport[3] = r.integer(s.height / 4, s.height + s.height / 2);
  }
  s.depth_range[0] = 0.0;
  s.depth_range[1] = 1.0;
  if (r.chance(0.2)) {
    s.depth_range[0] = r.uniform(0.0f, 0.5f);
    s.depth_range[1] = r.uniform(0.5f, 1.0f);
  }
}

// Modelview: translate * rotate * scale. Perspective scenes put the object
// centre 1..8 units in front of the eye, so an object of radius ~5 often
// reaches behind it.
void random_modelview(Random& r, RandomScene& s) {
  bool perspective = s.projection.perspective;
  s.translate[0] = r.uniform(-1.5f, 1.5f);
  s.translate[1] = r.uniform(-1.5f, 1.5f);
  s.translate[2] = perspective ? -r.uniform(1.0f, 8.0f) : -r.uniform(0.0f, 2.0f);
  s.angle = r.uniform(-180.0f, 180.0f);
  Vec3 axis = random_point(r, 1.0f);
  s.axis[0] = axis.x;
  s.axis[1] = axis.y;
  s.axis[2] = axis.z;
  for (float& v : s.scale) v = r.uniform(0.7f, 1.8f);
}

RandomScene generate(unsigned seed) {
  Random r(seed);
  const std::pair<int, int> sizes[] = {{64, 64},   {97, 61}, {128, 128},
                                       {256, 256}, {61, 97}, {33, 17}};
  RandomScene s;
  std::tie(s.width, s.height) = r.pick(sizes);
  random_viewport(r, s);
  s.projection = random_projection(r, s.width, s.height);
  random_modelview(r, s);
  s.clear_color = r.color();
  random_depth(r, s);
  random_raster_state(r, s);
  for (int n = r.integer(5, 16); n > 0; --n) s.primitives.push_back(random_primitive(r));
  return s;
}

// --- Replay -------------------------------------------------------------------

void set_enabled(const GLDispatch& gl, GLenum cap, bool on) {
  if (on)
    gl.Enable(cap);
  else
    gl.Disable(cap);
}

GLubyte to_ubyte(float c) { return static_cast<GLubyte>(std::lround(c * 255.0f)); }

void emit_primitive(const GLDispatch& gl, const Primitive& p) {
  gl.Begin(p.mode);
  for (const Vertex& v : p.vertices) {
    switch (p.color_call) {
      case ColorCall::Color4f: gl.Color4f(v.c.r, v.c.g, v.c.b, v.c.a); break;
      case ColorCall::Color3f: gl.Color3f(v.c.r, v.c.g, v.c.b); break;
      case ColorCall::Color4ub:
        gl.Color4ub(to_ubyte(v.c.r), to_ubyte(v.c.g), to_ubyte(v.c.b), to_ubyte(v.c.a));
        break;
    }
    switch (p.vertex_call) {
      case VertexCall::Vertex3f: gl.Vertex3f(v.x, v.y, v.z); break;
      case VertexCall::Vertex3d: gl.Vertex3d(v.x, v.y, v.z); break;
      case VertexCall::Vertex4fScaled:
        gl.Vertex4f(v.x * p.w_scale, v.y * p.w_scale, v.z * p.w_scale, p.w_scale);
        break;
    }
  }
  gl.End();
}

void set_projection(const GLDispatch& gl, const Projection& p) {
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  if (p.perspective)
    gl.Frustum(p.left, p.right, p.bottom, p.top, p.near, p.far);
  else
    gl.Ortho(p.left, p.right, p.bottom, p.top, p.near, p.far);
}

void draw_random(const GLDispatch& gl, const RandomScene& s) {
  gl.Viewport(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
  gl.DepthRange(s.depth_range[0], s.depth_range[1]);
  set_projection(gl, s.projection);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(s.translate[0], s.translate[1], s.translate[2]);
  gl.Rotatef(s.angle, s.axis[0], s.axis[1], s.axis[2]);
  gl.Scalef(s.scale[0], s.scale[1], s.scale[2]);

  gl.DepthMask(GL_TRUE);  // before the clear, or a repeated frame keeps old depth
  clear_all(gl, s.clear_color.r, s.clear_color.g, s.clear_color.b, s.clear_color.a, s.clear_depth,
           s.clear_stencil);
  set_enabled(gl, GL_DEPTH_TEST, s.depth_test);
  gl.DepthFunc(s.depth_func);
  gl.DepthMask(s.depth_mask ? GL_TRUE : GL_FALSE);
  set_enabled(gl, GL_CULL_FACE, s.cull);
  gl.CullFace(s.cull_face);
  gl.FrontFace(s.front_face);
  gl.ShadeModel(s.shade_model);
  for (const Primitive& p : s.primitives) emit_primitive(gl, p);
}

}  // namespace

void add_random_scenes(std::vector<Scene>& scenes) {
  for (int i = 0; i < kRandomSceneCount; ++i) {
    auto description = std::make_shared<const RandomScene>(generate(kFirstSeed + i));
    Scene s;
    s.name = "random_" + std::string(i < 10 ? "0" : "") + std::to_string(i);
    s.width = description->width;
    s.height = description->height;
    s.draw = [description](const GLDispatch& gl) { draw_random(gl, *description); };
    scenes.push_back(std::move(s));
  }
}
