// Transformation scenes: perspective and orthographic projections, matrix
// calls, clipping against the near, far and side planes (including vertices
// behind the eye), viewports, depth range, and every glVertex / glColor
// variant.
#include "scene.h"
#include "scene_util.h"

#include <climits>
#include <cmath>

namespace {

using namespace scene;

constexpr Color kRed{1.0f, 0.0f, 0.0f, 1.0f};
constexpr Color kGreen{0.0f, 1.0f, 0.0f, 1.0f};
constexpr Color kBlue{0.0f, 0.0f, 1.0f, 1.0f};

// Viewport covering the window, the given frustum, identity modelview.
void setup_frustum(const GLDispatch& gl, int w, int h, double near, double far) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  double aspect = static_cast<double>(w) / h;
  gl.Frustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, near, far);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

void clear_scene(const GLDispatch& gl) { clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f); }

// --- Perspective and clipping --------------------------------------------------

// Eye-space triangles reaching from in front of the near plane (z = -1) deep
// into the frustum.
void near_clip(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 1.0, 20.0);
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES,
       {vtx(-2.0f, -1.0f, -6.0f, kRed), vtx(1.0f, -0.6f, -0.4f, kGreen),
        vtx(0.0f, 2.0f, -3.0f, kBlue),
        vtx(-0.4f, -0.3f, -0.5f, palette(1)), vtx(0.5f, 0.1f, -0.6f, palette(2)),
        vtx(-0.2f, 1.0f, -4.0f, palette(3))});
  emit(gl, GL_QUADS,  // a floor from behind the near plane to deep inside
       {vtx(-3.0f, -0.8f, -0.2f, palette(4)), vtx(3.0f, -0.8f, -0.2f, palette(5)),
        vtx(3.0f, -0.8f, -15.0f, palette(6)), vtx(-3.0f, -0.8f, -15.0f, palette(7))});
}

// Triangles far wider than the frustum on every side.
void side_clip(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 1.0, 20.0);
  clear_scene(gl);
  emit(gl, GL_TRIANGLES,
       {vtx(-20.0f, -3.0f, -5.0f, kRed), vtx(15.0f, -2.0f, -5.0f, kGreen),
        vtx(0.0f, 12.0f, -8.0f, kBlue),
        vtx(-1.0f, -9.0f, -4.0f, palette(4)), vtx(9.0f, 1.0f, -6.0f, palette(5)),
        vtx(-6.0f, 3.0f, -3.0f, palette(6))});
}

// Geometry crossing the far plane at z = -10.
void far_clip(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 1.0, 10.0);
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES,
       {vtx(-3.0f, -2.0f, -4.0f, kRed), vtx(6.0f, -1.0f, -25.0f, kGreen),
        vtx(-1.0f, 4.0f, -14.0f, kBlue),
        vtx(-5.0f, 2.0f, -30.0f, palette(1)), vtx(1.0f, -1.5f, -6.0f, palette(2)),
        vtx(2.0f, 3.0f, -9.5f, palette(3))});
}

// Vertices behind the eye (eye z > 0, so clip w < 0): one, two, and all three
// vertices of a triangle, the last of which must vanish.
void behind_eye(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 30.0);
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES,
       {vtx(-1.5f, -1.0f, -3.0f, kRed), vtx(1.0f, -1.2f, 2.0f, kGreen),
        vtx(0.2f, 1.0f, -3.0f, kBlue),
        vtx(-2.0f, 0.5f, 4.0f, palette(1)), vtx(2.0f, 0.8f, 3.0f, palette(2)),
        vtx(0.5f, -0.5f, -2.0f, palette(3)),
        vtx(-1.0f, -1.0f, 1.0f, palette(4)), vtx(1.0f, -1.0f, 2.0f, palette(5)),
        vtx(0.0f, 1.0f, 3.0f, palette(6))});
}

// A closed box of quads seen through a frustum after rotate, translate and
// scale, with depth test and back-face culling.
void box(const GLDispatch& gl) {
  static const float corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                     {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  gl.Begin(GL_QUADS);
  for (const auto& face : faces) {
    for (int index : face) {
      Color c = palette(index);
      gl.Color4f(c.r, c.g, c.b, c.a);
      gl.Vertex3fv(corner[index]);
    }
  }
  gl.End();
}

void rotate_translate_scale(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 2.0, 50.0);
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_CULL_FACE);
  gl.Translatef(0.3f, -0.2f, -7.0f);
  gl.Rotatef(33.0f, 1.0f, 1.0f, 0.0f);
  gl.Scalef(1.5f, 0.8f, 1.2f);
  box(gl);
}

// Rotations about each axis take special cases in Mesa's matrix code.
void axis_rotations(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 2.0, 50.0);
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  const float axes[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int i = 0; i < 4; ++i) {
    gl.PushMatrix();
    gl.Translatef(-3.0f + 2.0f * static_cast<float>(i), 0.0f, -9.0f);
    gl.Rotatef(40.0f + 25.0f * static_cast<float>(i), axes[i][0], axes[i][1], axes[i][2]);
    gl.Scalef(0.7f, 0.7f, 0.7f);
    box(gl);
    gl.PopMatrix();
  }
}

// The double-precision matrix calls, with values that do not round-trip
// through float.
void double_transforms(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.71, 0.63, -0.47, 0.41, 1.3, 33.3);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  gl.Translated(0.1, 0.2, -6.1);
  gl.Rotated(71.3, 0.3, -0.7, 0.2);
  gl.Scaled(1.1, 0.9, 1.3);
  box(gl);
}

// glLoadMatrix / glMultMatrix in float and double, plain and transposed.
void matrix_load_mult(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  const GLdouble projection[16] = {1.3, 0, 0, 0, 0, 1.9, 0, 0, 0.1, -0.05, -1.2, -1,
                                   0, 0, -2.2, 0};
  const GLfloat shear[16] = {1, 0.2f, 0, 0, 0.3f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLdouble shear_t[16] = {1, 0, 0.25, 0, 0, 1, -0.1, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLfloat move_t[16] = {0.9f, 0, 0, 0.1f, 0, 0.9f, 0, -0.2f, 0, 0, 0.9f, -5, 0, 0, 0, 1};
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadMatrixd(projection);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadTransposeMatrixf(move_t);
  gl.MultMatrixf(shear);
  gl.MultTransposeMatrixd(shear_t);
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  box(gl);
  // Two more copies placed with the remaining load/mult variants; the one
  // under spin_t alone sits around the eye and is cut by the near plane.
  const GLfloat base[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 1.2f, 0.6f, -4, 1};
  const GLdouble spin_t[16] = {0.8, -0.6, 0, 0, 0.6, 0.8, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLdouble tilt[16] = {1, 0, 0, 0, 0, 0.6, 0.8, 0, 0, -0.8, 0.6, 0, 0, 0, 0, 1};
  gl.LoadMatrixf(base);
  gl.MultMatrixd(tilt);
  gl.PushMatrix();
  gl.LoadTransposeMatrixd(spin_t);
  box(gl);
  gl.PopMatrix();
  box(gl);
}

// Orthographic projection with rotation; the geometry pokes through the near
// and far planes of the ortho volume.
void ortho_transform(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(-2.0, 3.0, -1.5, 2.0, -1.0, 1.5);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_scene(gl);
  gl.Enable(GL_DEPTH_TEST);
  gl.Rotatef(-20.0f, 0.0f, 0.0f, 1.0f);
  gl.Rotatef(50.0f, 1.0f, 0.0f, 0.0f);
  gl.Scalef(1.6f, 1.6f, 1.6f);
  box(gl);
}

// Mirrored ortho axes reverse the winding of everything.
void ortho_mirrored(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(1.0, -1.0, 1.0, -1.0, 1.0, -1.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_scene(gl);
  gl.Enable(GL_CULL_FACE);
  gl.Enable(GL_DEPTH_TEST);
  gl.Rotatef(30.0f, 1.0f, 2.0f, 0.5f);
  gl.Scalef(0.5f, 0.5f, 0.5f);
  box(gl);
}

// --- Viewport and depth range ------------------------------------------------

// NDC triangles reaching past [-1, 1] under the given viewport.
void viewport_scene(const GLDispatch& gl, int w, int h, int vx, int vy, int vw, int vh) {
  setup_ndc(gl, w, h);
  clear_scene(gl);
  gl.Viewport(vx, vy, vw, vh);
  emit(gl, GL_TRIANGLES,
       {vtx(-1.5f, -1.3f, 0.0f, kRed), vtx(1.2f, -0.8f, 0.5f, kGreen),
        vtx(-0.2f, 1.6f, -0.5f, kBlue),
        vtx(0.3f, -0.2f, -0.9f, palette(1)), vtx(1.9f, 0.4f, 0.9f, palette(2)),
        vtx(0.8f, 1.1f, 0.0f, palette(3)),
        vtx(-1.0f, -1.0f, 0.2f, palette(4)), vtx(-0.5f, -1.0f, 0.2f, palette(5)),
        vtx(-1.0f, -0.5f, 0.2f, palette(6))});
}

// Two viewports in one frame.
void viewport_change(const GLDispatch& gl, int w, int h) {
  viewport_scene(gl, w, h, 0, 0, w / 2, h / 2);
  gl.Viewport(w / 2, h / 3, w - w / 2, h - h / 3);
  emit(gl, GL_TRIANGLE_FAN,
       {vtx(0.0f, 0.0f, 0.0f, palette(7)), vtx(1.0f, 0.0f, 0.0f, palette(8)),
        vtx(0.0f, 1.0f, 0.0f, palette(9)), vtx(-1.0f, 0.0f, 0.0f, palette(10)),
        vtx(0.0f, -1.0f, 0.0f, palette(11)), vtx(1.0f, 0.0f, 0.0f, palette(12))});
}

void depth_range(const GLDispatch& gl, int w, int h, double near, double far) {
  setup_ndc(gl, w, h);
  clear_scene(gl);
  gl.DepthRange(near, far);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.9f, -0.9f, -1.0f, kRed), vtx(0.9f, -0.7f, 1.0f, kGreen),
        vtx(-0.2f, 0.9f, 0.3f, kBlue),
        vtx(-0.8f, 0.2f, 0.77f, palette(1)), vtx(0.8f, -0.9f, -0.41f, palette(2)),
        vtx(0.7f, 0.9f, 0.05f, palette(3))});
}

// --- Vertex and colour variants -----------------------------------------------

// The 2-, 3- and 4-component float and double vertex calls.
void vertex_float_double(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_scene(gl);
  const GLfloat f2[2] = {-0.3f, -0.9f}, f3[3] = {0.1f, -0.2f, 0.3f};
  const GLdouble d2[2] = {0.33333333333, 0.7777777777}, d3[3] = {0.9, -0.1, -0.2};
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(1, 0, 0); gl.Vertex2d(-0.9, -0.9);
  gl.Color3f(0, 1, 0); gl.Vertex2fv(f2);
  gl.Color3f(0, 0, 1); gl.Vertex2f(-0.7f, 0.2f);
  gl.Color3f(1, 1, 0); gl.Vertex2dv(d2);
  gl.Color3f(0, 1, 1); gl.Vertex3f(-0.2f, 0.9f, 0.0f);
  gl.Color3f(1, 0, 1); gl.Vertex3fv(f3);
  gl.Color3f(0.5f, 0.2f, 0.9f); gl.Vertex3d(0.2, -0.95, -0.5);
  gl.Color3f(0.9f, 0.6f, 0.1f); gl.Vertex3dv(d3);
  gl.Color3f(0.1f, 0.8f, 0.4f); gl.Vertex3d(0.95, 0.6, 0.1);
  gl.End();
}

// glVertex4 with w != 1: the same NDC points reached through different w, so
// perspective-correct colour interpolation differs from affine. The last
// triangle has w < 0 at every vertex and lies outside the clip volume.
void vertex_w(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_scene(gl);
  const GLfloat f4[4] = {1.8f, -1.6f, 0.2f, 2.0f};
  const GLdouble d4[4] = {0.15, 0.45, 0.0, 0.5};
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(1, 0, 0); gl.Vertex4f(-2.7f, -2.4f, 0.0f, 3.0f);
  gl.Color3f(0, 1, 0); gl.Vertex4fv(f4);
  gl.Color3f(0, 0, 1); gl.Vertex4d(-0.05, 0.2, 0.1, 0.25);
  gl.Color3f(1, 1, 0); gl.Vertex4dv(d4);
  gl.Color3f(0, 1, 1); gl.Vertex4f(3.6f, 0.4f, 0.0f, 4.0f);
  gl.Color3f(1, 0, 1); gl.Vertex4d(1.6, 3.2, -0.4, 3.5);
  gl.Color3f(1, 1, 1); gl.Vertex4f(0.5f, 0.5f, 0.0f, -1.0f);
  gl.Color3f(1, 1, 1); gl.Vertex4f(-0.5f, 0.5f, 0.0f, -1.0f);
  gl.Color3f(1, 1, 1); gl.Vertex4f(0.0f, -0.5f, 0.0f, -1.0f);
  gl.End();
}

// The integer and short vertex calls in window coordinates; glVertex4 with
// w = 2 halves the position.
void vertex_int_short(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_scene(gl);
  const GLint i2[2] = {40, 3}, i3[3] = {20, 50, 0}, i4[4] = {120, 20, 1, 2};
  const GLshort s2[2] = {90, 5}, s3[3] = {60, 58, -1}, s4[4] = {190, 118, 0, 2};
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(1, 0, 0); gl.Vertex2i(2, 2);
  gl.Color3f(0, 1, 0); gl.Vertex2iv(i2);
  gl.Color3f(0, 0, 1); gl.Vertex3i(10, 40, 1);
  gl.Color3f(1, 1, 0); gl.Vertex3iv(i3);
  gl.Color3f(0, 1, 1); gl.Vertex4i(90, 60, 0, 2);
  gl.Color3f(1, 0, 1); gl.Vertex4iv(i4);
  gl.Color3f(0.5f, 0.2f, 0.9f); gl.Vertex2s(50, 30);
  gl.Color3f(0.9f, 0.6f, 0.1f); gl.Vertex2sv(s2);
  gl.Color3f(0.1f, 0.8f, 0.4f); gl.Vertex3s(95, 59, 0);
  gl.Color3f(0.3f, 0.3f, 0.3f); gl.Vertex3sv(s3);
  gl.Color3f(0.7f, 0.1f, 0.5f); gl.Vertex4s(120, 70, 0, 2);
  gl.Color3f(0.2f, 0.9f, 0.9f); gl.Vertex4sv(s4);
  gl.End();
}

// Per-vertex values for the colour variants: extremes, negatives (which clamp
// to zero) and, for float and double, values outside [0, 1].
const GLbyte kBytes[3][4] = {{127, -128, 64, 100}, {-5, 50, 127, -128}, {33, 127, -77, 127}};
const GLubyte kUbytes[3][4] = {{255, 0, 128, 77}, {1, 254, 127, 255}, {200, 13, 99, 0}};
const GLshort kShorts[3][4] = {
    {32767, -32768, 16384, 20000}, {-7, 1000, 32767, -32768}, {12345, 32767, -3, 32767}};
const GLushort kUshorts[3][4] = {
    {65535, 0, 32768, 5000}, {1, 65534, 32767, 65535}, {40000, 257, 999, 0}};
const GLint kInts[3][4] = {{INT_MAX, INT_MIN, 1 << 30, 123456789},
                           {-9, 2000000000, INT_MAX, INT_MIN},
                           {987654321, INT_MAX, -3, INT_MAX}};
const GLuint kUints[3][4] = {{UINT_MAX, 0, 1u << 31, 5000000u},
                             {1, UINT_MAX - 1, (1u << 31) - 1, UINT_MAX},
                             {3000000000u, 65537, 99999, 0}};
const GLfloat kFloats[3][4] = {{1.7f, -0.3f, 0.5f, 1.0f}, {0.2f, 0.9f, 1.2f, 0.4f},
                               {-1.0f, 0.33f, 0.66f, 2.0f}};
const GLdouble kDoubles[3][4] = {{0.123456789, 1.5, -0.25, 0.75}, {0.999999, 0.000001, 0.5, -2.0},
                                 {1.0 / 3.0, 2.0 / 3.0, 0.1, 1.0}};

using ColorCall = void (*)(const GLDispatch& gl, int vertex);

#define FGL_COLOR3(fn, table) \
  [](const GLDispatch& gl, int k) { gl.fn(table[k][0], table[k][1], table[k][2]); }
#define FGL_COLOR4(fn, table) \
  [](const GLDispatch& gl, int k) { gl.fn(table[k][0], table[k][1], table[k][2], table[k][3]); }
#define FGL_COLORV(fn, table) [](const GLDispatch& gl, int k) { gl.fn(table[k]); }

const ColorCall kColorCalls[] = {
    FGL_COLOR3(Color3b, kBytes),     FGL_COLORV(Color3bv, kBytes),
    FGL_COLOR3(Color3ub, kUbytes),   FGL_COLORV(Color3ubv, kUbytes),
    FGL_COLOR3(Color3s, kShorts),    FGL_COLORV(Color3sv, kShorts),
    FGL_COLOR3(Color3us, kUshorts),  FGL_COLORV(Color3usv, kUshorts),
    FGL_COLOR3(Color3i, kInts),      FGL_COLORV(Color3iv, kInts),
    FGL_COLOR3(Color3ui, kUints),    FGL_COLORV(Color3uiv, kUints),
    FGL_COLOR3(Color3f, kFloats),    FGL_COLORV(Color3fv, kFloats),
    FGL_COLOR3(Color3d, kDoubles),   FGL_COLORV(Color3dv, kDoubles),
    FGL_COLOR4(Color4b, kBytes),     FGL_COLORV(Color4bv, kBytes),
    FGL_COLOR4(Color4ub, kUbytes),   FGL_COLORV(Color4ubv, kUbytes),
    FGL_COLOR4(Color4s, kShorts),    FGL_COLORV(Color4sv, kShorts),
    FGL_COLOR4(Color4us, kUshorts),  FGL_COLORV(Color4usv, kUshorts),
    FGL_COLOR4(Color4i, kInts),      FGL_COLORV(Color4iv, kInts),
    FGL_COLOR4(Color4ui, kUints),    FGL_COLORV(Color4uiv, kUints),
    FGL_COLOR4(Color4f, kFloats),    FGL_COLORV(Color4fv, kFloats),
    FGL_COLOR4(Color4d, kDoubles),   FGL_COLORV(Color4dv, kDoubles),
};

#undef FGL_COLOR3
#undef FGL_COLOR4
#undef FGL_COLORV

// One smooth triangle per colour call in an 8 x 4 grid of 16-pixel cells.
// The alpha a glColor3 call leaves is 1; it is set to 0.5 first so that
// forgetting to reset it shows.
void color_variants(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  gl.Begin(GL_TRIANGLES);
  int cell = 0;
  for (ColorCall call : kColorCalls) {
    float x = static_cast<float>(cell % 8) * 16.0f, y = static_cast<float>(cell / 8) * 16.0f;
    gl.Color4f(0.5f, 0.5f, 0.5f, 0.5f);
    call(gl, 0); gl.Vertex2f(x + 1.0f, y + 1.0f);
    call(gl, 1); gl.Vertex2f(x + 15.0f, y + 2.0f);
    call(gl, 2); gl.Vertex2f(x + 6.0f, y + 15.0f);
    ++cell;
  }
  gl.End();
}

}  // namespace

void add_transform_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("persp_near_clip", 97, 61, near_clip));
  scenes.push_back(make("persp_side_clip", 97, 61, side_clip));
  scenes.push_back(make("persp_far_clip", 97, 61, far_clip));
  scenes.push_back(make("persp_behind_eye", 97, 61, behind_eye));
  scenes.push_back(make("persp_behind_eye_256", 256, 256, behind_eye));
  scenes.push_back(make("transform_rotate_translate_scale", 97, 61, rotate_translate_scale));
  scenes.push_back(make("transform_axis_rotations", 128, 64, axis_rotations));
  scenes.push_back(make("transform_double", 97, 61, double_transforms));
  scenes.push_back(make("transform_matrix_load_mult", 97, 61, matrix_load_mult));
  scenes.push_back(make("ortho_transform", 97, 61, ortho_transform));
  scenes.push_back(make("ortho_mirrored", 64, 64, ortho_mirrored));

  scenes.push_back(make("viewport_small_offset", 97, 61, [](const GLDispatch& gl, int w, int h) {
    viewport_scene(gl, w, h, 13, 9, 40, 30);
  }));
  scenes.push_back(make("viewport_larger", 97, 61, [](const GLDispatch& gl, int w, int h) {
    viewport_scene(gl, w, h, -30, -20, 160, 110);
  }));
  scenes.push_back(make("viewport_partly_outside", 97, 61, [](const GLDispatch& gl, int w, int h) {
    viewport_scene(gl, w, h, 60, 30, 80, 50);
  }));
  scenes.push_back(make("viewport_change", 97, 61, viewport_change));
  scenes.push_back(make("depth_range_02_07", 97, 61, [](const GLDispatch& gl, int w, int h) {
    depth_range(gl, w, h, 0.2, 0.7);
  }));
  scenes.push_back(make("depth_range_reversed", 97, 61, [](const GLDispatch& gl, int w, int h) {
    depth_range(gl, w, h, 0.9, 0.1);
  }));

  scenes.push_back(make("vertex_float_double", 97, 61, vertex_float_double));
  scenes.push_back(make("vertex_4_w", 97, 61, vertex_w));
  scenes.push_back(make("vertex_int_short", 97, 61, vertex_int_short));
  scenes.push_back(make("color_variants", 128, 64, color_variants));
}
