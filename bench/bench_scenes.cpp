#include "bench_scenes.h"

#include "gears.h"
#include "geometry.h"
#include "scene_util.h"

#include <array>
#include <memory>
#include <utility>

namespace {

using bench::Grid;
using Rgba = std::array<float, 4>;

// --- Frame setup ------------------------------------------------------------

void set_depth_test(const GLDispatch& gl, bool on) {
  if (on)
    gl.Enable(GL_DEPTH_TEST);
  else
    gl.Disable(GL_DEPTH_TEST);
}

// Viewport, a perspective projection (the origin 4 units away shows
// +-1.33 vertically), an identity modelview (so glLight positions given next
// are in eye space), cleared buffers and the depth test as asked.
void perspective_frame(const GLDispatch& gl, int width, int height, bool depth_test) {
  gl.Viewport(0, 0, width, height);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  const double aspect = double(width) / double(height);
  gl.Frustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.5, 20.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  scene::clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  set_depth_test(gl, depth_test);
}

// Moves the object to the origin 4 units in front of the eye, tilted about x.
void place_object(const GLDispatch& gl, float tilt_degrees) {
  gl.Translatef(0.0f, 0.0f, -4.0f);
  gl.Rotatef(tilt_degrees, 1.0f, 0.0f, 0.0f);
}

// --- Lights and materials ---------------------------------------------------

struct Light {
  Rgba position, ambient, diffuse, specular;
  std::array<float, 3> spot_direction{0.0f, 0.0f, -1.0f};
  float spot_cutoff = 180.0f, spot_exponent = 0.0f;
  float constant = 1.0f, linear = 0.0f, quadratic = 0.0f;
};

// Eight lights of every kind, in eye space: 0 is the white directional key
// light the one-light scenes use; then a directional, two positional (one
// attenuated), two spots (one attenuated), a light behind the object for the
// inside of the bowl, and a dim one from below.
const std::array<Light, 8>& mixed_lights() {
  static const std::array<Light, 8> lights = {{
      {{1, 1, 2, 0}, {0.1f, 0.1f, 0.1f, 1}, {0.8f, 0.8f, 0.8f, 1}, {1, 1, 1, 1}},
      {{-1, 0.5f, 0.5f, 0}, {0, 0, 0, 1}, {0.2f, 0.3f, 0.6f, 1}, {0.2f, 0.2f, 0.4f, 1}},
      {{2, 2, 1, 1}, {0, 0, 0, 1}, {0.7f, 0.2f, 0.1f, 1}, {0.8f, 0.5f, 0.5f, 1}},
      {{-2, -1, 2, 1}, {0, 0, 0, 1}, {0.1f, 0.7f, 0.2f, 1}, {0.3f, 0.8f, 0.3f, 1},
       {0, 0, -1}, 180.0f, 0.0f, 1.0f, 0.2f, 0.05f},
      {{0, 0, 2, 1}, {0, 0, 0, 1}, {0.6f, 0.6f, 0.1f, 1}, {0.5f, 0.5f, 0.2f, 1},
       {0, 0, -1}, 25.0f, 8.0f},
      {{1.5f, -1.5f, 1, 1}, {0, 0, 0, 1}, {0.3f, 0.3f, 0.8f, 1}, {0.4f, 0.4f, 0.9f, 1},
       {-1.5f, 1.5f, -5}, 40.0f, 2.0f, 0.5f, 0.1f, 0.0f},
      {{0, 0, -8, 1}, {0, 0, 0, 1}, {0.6f, 0.1f, 0.6f, 1}, {0.5f, 0.2f, 0.5f, 1},
       {0, 0, -1}, 180.0f, 0.0f, 1.0f, 0.0f, 0.02f},
      {{0, -1, 0.2f, 0}, {0.05f, 0.05f, 0.05f, 1}, {0.1f, 0.3f, 0.3f, 1}, {0, 0, 0, 1}},
  }};
  return lights;
}

void define_light(const GLDispatch& gl, int index, const Light& l) {
  const GLenum id = GLenum(GL_LIGHT0 + index);
  gl.Lightfv(id, GL_POSITION, l.position.data());
  gl.Lightfv(id, GL_AMBIENT, l.ambient.data());
  gl.Lightfv(id, GL_DIFFUSE, l.diffuse.data());
  gl.Lightfv(id, GL_SPECULAR, l.specular.data());
  gl.Lightfv(id, GL_SPOT_DIRECTION, l.spot_direction.data());
  gl.Lightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
  gl.Lightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
  gl.Lightf(id, GL_CONSTANT_ATTENUATION, l.constant);
  gl.Lightf(id, GL_LINEAR_ATTENUATION, l.linear);
  gl.Lightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic);
}

// Defines lights [0, defined) of mixed_lights(), enables [0, enabled), and
// turns lighting on.
void lights_on(const GLDispatch& gl, int defined, int enabled) {
  for (int i = 0; i < defined; ++i) define_light(gl, i, mixed_lights()[size_t(i)]);
  for (int i = 0; i < 8; ++i) {
    if (i < enabled)
      gl.Enable(GLenum(GL_LIGHT0 + i));
    else
      gl.Disable(GLenum(GL_LIGHT0 + i));
  }
  gl.Enable(GL_LIGHTING);
}

void material(const GLDispatch& gl, GLenum face, Rgba diffuse, Rgba specular, float shininess) {
  gl.Materialfv(face, GL_AMBIENT_AND_DIFFUSE, diffuse.data());
  gl.Materialfv(face, GL_SPECULAR, specular.data());
  gl.Materialf(face, GL_SHININESS, shininess);
}

constexpr Rgba kGrey{0.7f, 0.7f, 0.7f, 1.0f};
constexpr Rgba kShine{0.6f, 0.6f, 0.6f, 1.0f};
constexpr Rgba kNoShine{0.0f, 0.0f, 0.0f, 1.0f};

BenchScene bench_scene(std::string name, int size, std::string what, scene::SizedDraw draw) {
  BenchScene b;
  b.scene = scene::make(std::move(name), size, size, std::move(draw));
  b.what = std::move(what);
  return b;
}

// --- The scenes -------------------------------------------------------------

// Vertex and setup bound: 150k triangles of about one pixel each, every
// vertex sent with its own glNormal/glVertex in one glBegin(GL_TRIANGLES).
BenchScene tiny_triangles() {
  auto sheet = std::make_shared<const Grid>(bench::wave_sheet(274, 0.03f));
  auto indices = std::make_shared<const std::vector<GLuint>>(bench::triangle_indices(*sheet));
  return bench_scene("tiny_triangles_150k", 512,
                     "150k lit ~1 px triangles, immediate GL_TRIANGLES, 1 directional light",
                     [=](const GLDispatch& gl, int w, int h) {
                       perspective_frame(gl, w, h, true);
                       lights_on(gl, 1, 1);
                       material(gl, GL_FRONT_AND_BACK, kGrey, kNoShine, 0.0f);
                       place_object(gl, -20.0f);
                       bench::draw_triangles(gl, *sheet, *indices);
                     });
}

// The 20k-triangle sphere drawn as one triangle strip per stack, with light
// 0 enabled out of `defined_lights` defined; with `lit` false it is drawn
// unlit, after setting lighting up (`set_up_lighting`) or without ever
// touching it.
struct SphereLighting {
  bool set_up_lighting = true;
  bool lit = true;
  int defined_lights = 1;
};

BenchScene sphere_scene(std::string name, std::string what, SphereLighting how) {
  auto ball = std::make_shared<const Grid>(bench::sphere(100, 100, 1.0f, 3.14159265f));
  return bench_scene(std::move(name), 512, std::move(what),
                     [=](const GLDispatch& gl, int w, int h) {
                       perspective_frame(gl, w, h, true);
                       gl.Color4f(0.8f, 0.6f, 0.3f, 1.0f);
                       if (how.set_up_lighting) {
                         lights_on(gl, how.defined_lights, 1);
                         material(gl, GL_FRONT, kGrey, kShine, 40.0f);
                         if (!how.lit) gl.Disable(GL_LIGHTING);
                       }
                       place_object(gl, -60.0f);
                       bench::draw_strips(gl, *ball);
                     });
}

// Eight lights of every kind, local viewer, two-sided lighting, on an open
// bowl whose inside (back faces) faces the viewer.
BenchScene eight_lights() {
  auto bowl = std::make_shared<const Grid>(bench::sphere(96, 64, 1.0f, 0.7f * 3.14159265f));
  return bench_scene("eight_lights_two_sided", 512,
                     "8 mixed lights (directional, point, spot, attenuated), local viewer, "
                     "two-sided, open bowl of 12k triangles",
                     [=](const GLDispatch& gl, int w, int h) {
                       perspective_frame(gl, w, h, true);
                       lights_on(gl, 8, 8);
                       gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
                       gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
                       material(gl, GL_FRONT, kGrey, kShine, 40.0f);
                       material(gl, GL_BACK, {0.8f, 0.4f, 0.2f, 1.0f}, kShine, 10.0f);
                       place_object(gl, -120.0f);
                       bench::draw_strips(gl, *bowl);
                     });
}

// Fill bound: twelve lit quads, each covering most of a 1024x1024 window.
// Interleaved: tilted quads at alternating depths, so with the depth test
// many fragments of the later quads fail it. Back to front: flat quads, each
// nearer than the last, so every fragment passes the depth test and the
// image is the same with it off: the pair measures the depth test alone.
// One light, no specular, so the shading stays below white.
enum class QuadOrder { kInterleaved, kBackToFront };

void draw_fill_quads(const GLDispatch& gl, int width, int height, QuadOrder order,
                     bool depth_test) {
  scene::setup_ndc(gl, width, height);
  scene::clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  set_depth_test(gl, depth_test);
  lights_on(gl, 1, 1);
  material(gl, GL_FRONT, kGrey, kNoShine, 0.0f);
  const bool interleaved = order == QuadOrder::kInterleaved;
  constexpr float kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  gl.Begin(GL_QUADS);
  for (int q = 0; q < 12; ++q) {
    const float shear = 0.05f * float(q % 4);
    // Window depth grows with NDC z: GL_LESS keeps the smaller.
    const float depth = interleaved ? (q % 2 ? 0.5f : -0.5f) * float(q) / 12.0f
                                    : 0.5f - 0.08f * float(q);
    const float tilt = interleaved ? 0.2f : 0.0f;
    for (const auto& c : kCorners) {
      // Normals lean apart at the corners so the shading varies across a quad.
      gl.Normal3f(0.8f * c[0] - 0.3f, 0.6f * c[1] + 0.2f * float(q % 3), 1.0f);
      gl.Vertex3f(0.9f * c[0] + shear * c[1], 0.9f * c[1] - shear, depth + tilt * c[0]);
    }
  }
  gl.End();
}

BenchScene fill_quads(std::string name, std::string what, QuadOrder order, bool depth_test) {
  return bench_scene(std::move(name), 1024, std::move(what),
                     [=](const GLDispatch& gl, int w, int h) {
                       draw_fill_quads(gl, w, h, order, depth_test);
                     });
}

// glxgears (conformance/gears.h), its lists compiled once per context.
BenchScene gears() {
  return bench_scene("gears_display_lists", 300,
                     "glxgears: 3 gears in display lists, flat shaded, 1 light",
                     [](const GLDispatch& gl, int w, int h) {
                       constexpr GLuint kBase = 1;
                       scene::gears_state(gl, w, h);
                       // As glxgears at start-up: the warm-up frames pay for
                       // compiling, the timed frames only call the lists.
                       if (!gl.IsList(kBase)) scene::compile_gears(gl, kBase);
                       scene::call_gears(gl, kBase);
                     });
}

// A 32k-triangle rippled mesh from vertex and normal arrays, one
// glDrawElements, lit by a directional and a positional light with specular.
BenchScene draw_elements_mesh() {
  auto sheet = std::make_shared<const Grid>(bench::wave_sheet(128, 0.12f));
  auto indices = std::make_shared<const std::vector<GLuint>>(bench::triangle_indices(*sheet));
  return bench_scene("mesh_draw_elements", 512,
                     "32k-triangle mesh, glDrawElements (GL_UNSIGNED_INT), 2 lights, specular",
                     [=](const GLDispatch& gl, int w, int h) {
                       perspective_frame(gl, w, h, true);
                       lights_on(gl, 3, 1);
                       gl.Enable(GL_LIGHT2);
                       material(gl, GL_FRONT_AND_BACK, kGrey, kShine, 30.0f);
                       place_object(gl, -50.0f);
                       bench::draw_elements(gl, *sheet, *indices);
                     });
}

BenchScene feature_off(BenchScene scene, std::string baseline, bool same_image) {
  scene.baseline = std::move(baseline);
  scene.same_image_as_baseline = same_image;
  return scene;
}

}  // namespace

std::vector<BenchScene> bench_scenes() {
  // Each feature-off scene right after its baseline, so that on a shared
  // machine the two are timed as close together as possible.
  std::vector<BenchScene> s;
  s.push_back(tiny_triangles());
  s.push_back(sphere_scene("sphere_20k_specular",
                           "20k-triangle sphere, strips, 1 directional light with specular", {}));
  s.push_back(feature_off(
      sphere_scene("sphere_20k_8defined_1on", "sphere_20k_specular with lights 1-7 defined, off",
                   {true, true, 8}),
      "sphere_20k_specular", true));
  s.push_back(eight_lights());
  s.push_back(fill_quads("fill_quads_1024",
                         "12 overlapping lit quads at 1024x1024, depth test rejecting many",
                         QuadOrder::kInterleaved, true));
  s.push_back(fill_quads("fill_quads_1024_ordered",
                         "12 lit quads back to front, depth test on, every fragment passes",
                         QuadOrder::kBackToFront, true));
  s.push_back(feature_off(fill_quads("fill_quads_1024_no_depth",
                                     "the back-to-front quads with the depth test off",
                                     QuadOrder::kBackToFront, false),
                          "fill_quads_1024_ordered", true));
  s.push_back(gears());
  s.push_back(draw_elements_mesh());
  s.push_back(sphere_scene("sphere_20k_never_lit",
                           "the sphere, unlit, lighting never set up (baseline)", {false, false}));
  s.push_back(feature_off(
      sphere_scene("sphere_20k_lighting_off", "the sphere, lights set up, GL_LIGHTING off",
                   {true, false}),
      "sphere_20k_never_lit", true));
  return s;
}
