// refgl: the double-precision OpenGL 1.x reference. See refgl.h for what it
// computes and which choices it makes; section numbers refer to the OpenGL
// 1.5 specification.
#include "refgl.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace refgl {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A pixel centre closer than this (in pixels) to an edge is on the edge.
constexpr double kTieDistance = 1e-9;
// A pixel centre closer than this to an edge of a drawn triangle is marked
// ambiguous (a near tie an implementation with snapped vertices may flip).
constexpr double kNearEdge = 1.0 / 128.0;
// A hit point closer to the near or far plane than this fraction of the
// triangle's clip-coordinate scale (max |z| + |w| of its vertices) is a near
// tie: single-precision clip coordinates cannot tell the sides apart.
constexpr double kNearClip = 1.0 / 65536.0;
constexpr int kMaxLights = 8;
constexpr int kMaxViewport = 16384;

using Mat = std::array<double, 16>;  // column-major, like GL: m[col * 4 + row]
using Vec4 = std::array<double, 4>;

Mat identity() {
  Mat m{};
  m[0] = m[5] = m[10] = m[15] = 1.0;
  return m;
}

Mat multiply(const Mat& a, const Mat& b) {
  Mat r{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      r[col * 4 + row] = s;
    }
  return r;
}

Vec4 transform(const Mat& m, const Vec4& v) {
  Vec4 r{};
  for (int row = 0; row < 4; ++row)
    r[row] = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2] + m[12 + row] * v[3];
  return r;
}

// A matrix from its rows (row-major literal), for readability.
Mat from_rows(const double (&r)[16]) {
  Mat m{};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col * 4 + row] = r[row * 4 + col];
  return m;
}

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void normalize3(double* v) {
  double len = std::sqrt(dot3(v, v));
  if (len > 0.0)
    for (int i = 0; i < 3; ++i) v[i] /= len;
}

// [0, 1]; NaN (undefined in GL) becomes 0.
double clamp01(double x) { return !(x > 0.0) ? 0.0 : x > 1.0 ? 1.0 : x; }

std::uint8_t to_unorm8(double c) {
  return static_cast<std::uint8_t>(std::floor(clamp01(c) * 255.0 + 0.5));
}

// Table 2.9 of the GL 1.x spec: signed integers map (2c + 1) / (2^b - 1),
// unsigned ones c / (2^b - 1).
double from_byte(GLbyte c) { return (2.0 * c + 1.0) / 255.0; }
double from_ubyte(GLubyte c) { return c / 255.0; }
double from_short(GLshort c) { return (2.0 * c + 1.0) / 65535.0; }
double from_ushort(GLushort c) { return c / 65535.0; }
double from_int(GLint c) { return (2.0 * c + 1.0) / 4294967295.0; }
double from_uint(GLuint c) { return c / 4294967295.0; }

// 6.1.2: a colour queried as an integer maps 1.0 to the largest integer and
// -1.0 to the smallest; other values round to the nearest integer.
GLint color_to_int(double c) {
  double v = std::clamp((4294967295.0 * c - 1.0) / 2.0, -2147483648.0, 2147483647.0);
  return static_cast<GLint>(std::llround(v));
}
GLint value_to_int(double v) {
  return static_cast<GLint>(std::llround(std::clamp(v, -2147483648.0, 2147483647.0)));
}

// Stores n query values into a GLfloat/GLdouble/GLint/GLboolean array.
template <typename T>
void store_query(const double* v, int n, bool color, T* out) {
  for (int i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, GLboolean>)
      out[i] = v[i] != 0.0 ? GL_TRUE : GL_FALSE;
    else if constexpr (std::is_same_v<T, GLint>)
      out[i] = color ? color_to_int(v[i]) : value_to_int(v[i]);
    else
      out[i] = static_cast<T>(v[i]);
  }
}

struct Light {
  bool enabled = false;
  Vec4 ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
  Vec4 position{0, 0, 1, 0};  // eye coordinates
  double spot_direction[3] = {0, 0, -1};  // eye coordinates
  double spot_exponent = 0.0, spot_cutoff = 180.0;
  double attenuation[3] = {1.0, 0.0, 0.0};  // constant, linear, quadratic
};

struct Material {
  Vec4 ambient{0.2, 0.2, 0.2, 1.0}, diffuse{0.8, 0.8, 0.8, 1.0};
  Vec4 specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
  double shininess = 0.0;
};

// A vertex after per-vertex operations: clip coordinates and the clamped
// colours of both faces, primary and secondary.
struct Vertex {
  Vec4 clip;
  Vec4 color[2][2];  // [front/back][primary/secondary]
  // Non-finite input went in: GL leaves the result open. Its position (the
  // triangle's coverage and depth), or only its colours.
  bool undefined_position = false, undefined_color = false;
};

struct MatrixStack {
  std::vector<Mat> stack{identity()};
  std::size_t max_depth;
  explicit MatrixStack(std::size_t depth) : max_depth(depth) {}
  Mat& top() { return stack.back(); }
};

// One client vertex array (2.8).
struct ClientArray {
  bool enabled = false;
  int size = 4;
  GLenum type = GL_FLOAT;
  int stride = 0;
  const void* pointer = nullptr;
};

struct Context {
  GLenum format;
  int depth_bits;  // of the depth buffer: 0, 16 or 24
  int stencil_bits;

  // The bound buffer.
  void* buffer = nullptr;
  int width = 0, height = 0;
  bool bound_once = false;
  int row_length = 0;  // OSMESA_ROW_LENGTH, 0: the width
  bool y_up = true;

  // The exact images (and the words OSMesaGetDepthBuffer hands out).
  ExactImage image;
  std::vector<std::uint16_t> depth16;
  std::vector<std::uint32_t> depth32;

  GLenum error = GL_NO_ERROR;
  // The first thing the frame used that refgl does not model (its image is
  // then not the exact one), or empty.
  std::string unsupported;
  // A buffer object was bound: array pointers may be buffer offsets, which
  // refgl (no buffer objects) must never read as addresses.
  bool buffer_objects = false;

  // Transformation state.
  MatrixStack modelview{32}, projection{32}, texture{10};
  GLenum matrix_mode = GL_MODELVIEW;
  int viewport[4] = {0, 0, 0, 0};
  double depth_near = 0.0, depth_far = 1.0;

  // Current attributes.
  Vec4 color{1, 1, 1, 1};
  double normal[3] = {0, 0, 1};

  // Lighting.
  Light lights[kMaxLights];
  Material material[2];  // front, back
  Vec4 light_model_ambient{0.2, 0.2, 0.2, 1.0};
  bool local_viewer = false, two_side = false, separate_specular = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;

  // Enables.
  bool depth_test = false, cull = false, lighting = false, normalize = false;
  bool rescale_normal = false, color_material = false;
  std::map<GLenum, bool> other_caps{{GL_DITHER, true}};

  // Rasterization and fragment state.
  GLenum shade_model = GL_SMOOTH;
  GLenum cull_face = GL_BACK, front_face = GL_CCW;
  GLenum depth_func = GL_LESS;
  bool depth_mask = true;
  bool color_mask[4] = {true, true, true, true};
  Vec4 clear_color{0, 0, 0, 0};
  double clear_depth = 1.0;

  // Vertex arrays.
  ClientArray vertex_array, normal_array, color_array;

  // Display lists (5.4): name -> commands, as closures over by-value
  // arguments (pointer arguments are dereferenced when compiled).
  std::map<GLuint, std::vector<std::function<void()>>> lists;
  GLuint compiling = 0;  // the list between glNewList and glEndList, or 0
  GLenum list_mode = GL_COMPILE;
  std::vector<std::function<void()>> building;
  int executing = 0;  // nesting of glCallList
  GLuint list_base = 0;

  // glBegin/glEnd.
  bool inside_begin = false;
  GLenum primitive = GL_POINTS;
  std::vector<Vertex> vertices;

  Context(GLenum f, int d, int s) : format(f), depth_bits(d), stencil_bits(s) {
    lights[0].diffuse = {1, 1, 1, 1};
    lights[0].specular = {1, 1, 1, 1};
  }
};

Context* current = nullptr;
ExactImage last;

void set_error(GLenum e) {
  if (current && current->error == GL_NO_ERROR) current->error = e;
}

// The common prologue of a command that is not allowed between glBegin and
// glEnd: false (after recording GL_INVALID_OPERATION) when it must be ignored.
bool outside_begin() {
  if (!current) return false;
  if (current->inside_begin) {
    set_error(GL_INVALID_OPERATION);
    return false;
  }
  return true;
}

// REFGL_TRACE_PIXEL=x,y prints every fragment refgl generates at that pixel
// (and every near miss) to stderr, for debugging a disagreement.
bool trace_pixel(int x, int y) {
  static int tx = -2, ty = -2;
  if (tx == -2) {
    tx = ty = -1;
    if (const char* env = std::getenv("REFGL_TRACE_PIXEL")) std::sscanf(env, "%d,%d", &tx, &ty);
  }
  return x == tx && y == ty;
}

void note_unsupported(const std::string& what) {
  if (current && current->unsupported.empty()) current->unsupported = what;
}

// Capabilities refgl does not model that cannot change a filled triangle.
bool harmless_cap(GLenum cap) {
  switch (cap) {
    case GL_DITHER:        // no visible dithering at 8 bits per channel
    case GL_POINT_SMOOTH:  // points and lines only
    case GL_LINE_SMOOTH:
    case GL_LINE_STIPPLE:
    case GL_TEXTURE_1D:    // no texture can be specified: texturing stays off
    case GL_TEXTURE_2D:
      return true;
  }
  return false;
}

// While a display list is being compiled, appends `command` to it and
// returns true when it must not also run now (GL_COMPILE). Commands run by
// glCallList are never recorded again.
template <typename F>
bool record(F&& command) {
  if (!current || !current->compiling || current->executing) return false;
  current->building.emplace_back(std::forward<F>(command));
  return current->list_mode == GL_COMPILE;
}

// The first statement of every command a display list compiles.
#define RECORD(call)                \
  do {                              \
    if (record([=] { call; })) return; \
  } while (0)

// --- The colour buffer -----------------------------------------------------

int bytes_per_pixel(GLenum format) { return format == OSMESA_RGB ? 3 : 4; }

// Writes pixel (x, y) of the correctly rounded image into the user buffer.
void store_pixel(Context& c, int x, int y) {
  if (!c.buffer) return;
  const double* rgba = &c.image.color[4 * (static_cast<std::size_t>(y) * c.width + x)];
  std::uint8_t r = to_unorm8(rgba[0]), g = to_unorm8(rgba[1]), b = to_unorm8(rgba[2]),
               a = to_unorm8(rgba[3]);
  int stride = c.row_length > 0 ? c.row_length : c.width;
  int row = c.y_up ? y : c.height - 1 - y;
  int bpp = bytes_per_pixel(c.format);
  std::uint8_t* p = static_cast<std::uint8_t*>(c.buffer) +
                    (static_cast<std::size_t>(row) * stride + x) * bpp;
  switch (c.format) {
    case OSMESA_BGRA: p[0] = b; p[1] = g; p[2] = r; p[3] = a; break;
    case OSMESA_ARGB: p[0] = a; p[1] = r; p[2] = g; p[3] = b; break;
    case OSMESA_RGB: p[0] = r; p[1] = g; p[2] = b; break;
    default: p[0] = r; p[1] = g; p[2] = b; p[3] = a; break;
  }
}

void store_all(Context& c) {
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) store_pixel(c, x, y);
}

// --- Per-vertex operations (2.10-2.14) ---------------------------------------

// The inverse of the upper-left 3x3 of m, row-major, or false if singular.
bool inverse3(const Mat& m, double inv[3][3]) {
  double a[3][3];
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) a[r][col] = m[col * 4 + r];
  double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
               a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (det == 0.0) return false;
  inv[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / det;
  inv[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
  inv[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
  inv[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / det;
  inv[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
  inv[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
  inv[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / det;
  inv[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
  inv[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
  return true;
}

// 2.11.3: the eye-space normal (nx ny nz) M_u^-1, then rescaled or
// normalized. False when GL leaves it undefined (a singular modelview, or a
// zero normal to normalize); it is then zero.
bool eye_normal(const Context& c, double out[3]) {
  double inv[3][3];
  if (!inverse3(c.modelview.stack.back(), inv)) {
    out[0] = out[1] = out[2] = 0.0;
    return false;
  }
  for (int j = 0; j < 3; ++j)
    out[j] = c.normal[0] * inv[0][j] + c.normal[1] * inv[1][j] + c.normal[2] * inv[2][j];
  if (c.normalize) {
    if (dot3(out, out) == 0.0) return false;
    normalize3(out);
  } else if (c.rescale_normal) {
    // f = 1 / sqrt(m31^2 + m32^2 + m33^2), m_ij of M_u^-1.
    double len = std::sqrt(inv[2][0] * inv[2][0] + inv[2][1] * inv[2][1] + inv[2][2] * inv[2][2]);
    if (len > 0.0)
      for (int i = 0; i < 3; ++i) out[i] /= len;
  }
  return true;
}

bool tracks(GLenum face_of_tracking, int face) {
  return face_of_tracking == GL_FRONT_AND_BACK ||
         (face == 0 ? face_of_tracking == GL_FRONT : face_of_tracking == GL_BACK);
}

// With GL_COLOR_MATERIAL the chosen material parameters follow the current
// colour (2.14.3); the tracked values stay in the material.
void apply_color_material(Context& c) {
  if (!c.color_material) return;
  for (int face = 0; face < 2; ++face) {
    if (!tracks(c.color_material_face, face)) continue;
    Material& m = c.material[face];
    switch (c.color_material_mode) {
      case GL_EMISSION: m.emission = c.color; break;
      case GL_AMBIENT: m.ambient = c.color; break;
      case GL_DIFFUSE: m.diffuse = c.color; break;
      case GL_SPECULAR: m.specular = c.color; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = c.color; break;
    }
  }
}

// P1P2 of 2.14.1 for homogeneous points: the vector from p1 to p2, and
// whether both were finite (the distance is meaningful).
bool vector_between(const Vec4& p1, const Vec4& p2, double out[3]) {
  bool finite1 = p1[3] != 0.0, finite2 = p2[3] != 0.0;
  for (int i = 0; i < 3; ++i) {
    if (finite1 && finite2)
      out[i] = p2[i] / p2[3] - p1[i] / p1[3];
    else if (finite1)  // p2 at infinity: its direction
      out[i] = p2[i];
    else if (finite2)
      out[i] = -p1[i];
    else
      out[i] = p2[i] - p1[i];
  }
  return finite1 && finite2;
}

// The lighting equation of 2.14.1 for one face: `n` is the (already flipped
// for the back face) eye-space normal, V the eye-space vertex. Returns false
// when the equation has no value (a NaN sum: an infinite attenuation, 1/0 at
// a light on the vertex, times a zero term); an infinite sum is a defined
// colour, clamped to 1.
bool light_face(const Context& c, const Material& m, const Vec4& V, const double n[3],
                Vec4& primary, Vec4& secondary) {
  double pri[3], sec[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    pri[i] = m.emission[i] + m.ambient[i] * c.light_model_ambient[i];
  for (const Light& L : c.lights) {
    if (!L.enabled) continue;
    double VP[3];
    bool finite = vector_between(V, L.position, VP);
    double distance = std::sqrt(dot3(VP, VP));
    normalize3(VP);
    double att = 1.0;
    if (L.position[3] != 0.0) {
      double d = finite ? distance : INFINITY;
      double denom = L.attenuation[0] + L.attenuation[1] * d + L.attenuation[2] * d * d;
      att = std::isinf(d) ? (L.attenuation[1] == 0 && L.attenuation[2] == 0
                                 ? 1.0 / L.attenuation[0] : 0.0)
                          : 1.0 / denom;
    }
    double spot = 1.0;
    if (L.spot_cutoff != 180.0) {
      double s[3] = {L.spot_direction[0], L.spot_direction[1], L.spot_direction[2]};
      normalize3(s);
      double PV_dot_s = -dot3(VP, s);  // P_pli V is -VP_pli
      if (PV_dot_s >= std::cos(L.spot_cutoff * kPi / 180.0))
        spot = std::pow(std::max(PV_dot_s, 0.0), L.spot_exponent);
      else
        spot = 0.0;
    }
    double k = att * spot;
    double n_dot_VP = std::max(dot3(n, VP), 0.0);
    for (int i = 0; i < 3; ++i)
      pri[i] += k * (m.ambient[i] * L.ambient[i] + n_dot_VP * m.diffuse[i] * L.diffuse[i]);
    if (n_dot_VP != 0.0) {  // f_i
      double VPe[3] = {0.0, 0.0, 1.0};
      if (c.local_viewer) {
        vector_between(V, Vec4{0, 0, 0, 1}, VPe);
        normalize3(VPe);
      }
      double h[3] = {VP[0] + VPe[0], VP[1] + VPe[1], VP[2] + VPe[2]};
      normalize3(h);
      double spec = std::pow(std::max(dot3(n, h), 0.0), m.shininess);
      double* into = c.separate_specular ? sec : pri;
      for (int i = 0; i < 3; ++i) into[i] += k * spec * m.specular[i] * L.specular[i];
    }
  }
  // 2.14.6: clamped to [0, 1]; alpha is the diffuse material alpha, the
  // secondary alpha 0.
  bool defined = true;
  for (int i = 0; i < 3; ++i) {
    defined &= !std::isnan(pri[i]) && !std::isnan(sec[i]);
    primary[i] = clamp01(pri[i]);
    secondary[i] = clamp01(sec[i]);
  }
  primary[3] = clamp01(m.diffuse[3]);
  secondary[3] = 0.0;
  return defined;
}

void emit_vertex(Context& c, double x, double y, double z, double w) {
  if (!c.inside_begin) return;  // glVertex outside glBegin/glEnd: undefined, drawn nowhere
  Vertex v;
  Vec4 obj{x, y, z, w};
  Vec4 eye = transform(c.modelview.stack.back(), obj);
  v.clip = transform(c.projection.stack.back(), eye);
  bool lighting_defined = true;
  if (c.lighting) {
    apply_color_material(c);
    double n[3];
    lighting_defined = eye_normal(c, n);
    lighting_defined &= light_face(c, c.material[0], eye, n, v.color[0][0], v.color[0][1]);
    if (c.two_side) {
      double back[3] = {-n[0], -n[1], -n[2]};
      lighting_defined &= light_face(c, c.material[1], eye, back, v.color[1][0], v.color[1][1]);
    } else {
      v.color[1][0] = v.color[0][0];
      v.color[1][1] = v.color[0][1];
    }
  } else {
    for (int f = 0; f < 2; ++f) {
      for (int i = 0; i < 4; ++i) v.color[f][0][i] = clamp01(c.color[i]);
      v.color[f][1] = Vec4{0, 0, 0, 0};
    }
  }
  auto finite4 = [](const Vec4& a) {
    return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]) && std::isfinite(a[3]);
  };
  const bool finite_normal = std::isfinite(c.normal[0]) && std::isfinite(c.normal[1]) &&
                             std::isfinite(c.normal[2]);
  // An infinite colour is defined when it is only clamped (2.14.6: +Inf is
  // 1, -Inf is 0); in the lighting equation it may meet a zero.
  auto defined_color = [&](const Vec4& a) {
    for (double x : a)
      if (std::isnan(x) || (std::isinf(x) && c.lighting)) return false;
    return true;
  };
  v.undefined_position = !finite4(eye) || !finite4(v.clip);
  v.undefined_color = c.lighting ? !defined_color(c.color) || !finite_normal || !lighting_defined
                                 : !defined_color(c.color);
  c.vertices.push_back(v);
}

// --- Rasterization (3.5) and per-fragment operations (4.1) ------------------

bool depth_passes(GLenum func, double incoming, double stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return incoming < stored;
    case GL_EQUAL: return incoming == stored;
    case GL_LEQUAL: return incoming <= stored;
    case GL_GREATER: return incoming > stored;
    case GL_NOTEQUAL: return incoming != stored;
    case GL_GEQUAL: return incoming >= stored;
    default: return true;  // GL_ALWAYS
  }
}

// The fragment colour (3.9 colour sum, clamped) at clip-space barycentrics b.
Vec4 shade(const Context& c, const Vertex* const v[3], const double b[3], const Vertex& flat,
           int face) {
  Vec4 color;
  for (int k = 0; k < 4; ++k) {
    double pri, sec;
    if (c.shade_model == GL_FLAT) {
      pri = flat.color[face][0][k];
      sec = flat.color[face][1][k];
    } else {
      pri = b[0] * v[0]->color[face][0][k] + b[1] * v[1]->color[face][0][k] +
            b[2] * v[2]->color[face][0][k];
      sec = b[0] * v[0]->color[face][1][k] + b[1] * v[1]->color[face][1][k] +
            b[2] * v[2]->color[face][1][k];
    }
    color[k] = clamp01(pri + sec);
  }
  return color;
}

// The 2D homogeneous setup of one triangle: u_i(p) = A_i px + B_i py + C_i
// is E_i(p) / det, affine in the window position p; the clip-space
// barycentrics of the point of the triangle seen at p are u_i / sum(u), and
// its clip w is 1 / sum(u).
struct Setup {
  double det;
  double A[3], B[3], C[3], len[3];
  double M[3][3];  // rows: (X, Y, W) of the vertices, window x = X / W
};

bool setup_triangle(const Context& c, const Vertex* const v[3], Setup& t) {
  const double vx = c.viewport[0], vy = c.viewport[1];
  const double vw = c.viewport[2], vh = c.viewport[3];
  auto& M = t.M;
  // 2.11.1 viewport transformation, in homogeneous form.
  for (int i = 0; i < 3; ++i) {
    const Vec4& p = v[i]->clip;
    M[i][0] = vx * p[3] + 0.5 * vw * (p[0] + p[3]);
    M[i][1] = vy * p[3] + 0.5 * vh * (p[1] + p[3]);
    M[i][2] = p[3];
  }
  double cof[3][3];  // cofactors: inverse = cof^T / det
  cof[0][0] = M[1][1] * M[2][2] - M[1][2] * M[2][1];
  cof[0][1] = M[1][2] * M[2][0] - M[1][0] * M[2][2];
  cof[0][2] = M[1][0] * M[2][1] - M[1][1] * M[2][0];
  cof[1][0] = M[0][2] * M[2][1] - M[0][1] * M[2][2];
  cof[1][1] = M[0][0] * M[2][2] - M[0][2] * M[2][0];
  cof[1][2] = M[0][1] * M[2][0] - M[0][0] * M[2][1];
  cof[2][0] = M[0][1] * M[1][2] - M[0][2] * M[1][1];
  cof[2][1] = M[0][2] * M[1][0] - M[0][0] * M[1][2];
  cof[2][2] = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  double det = M[0][0] * cof[0][0] + M[0][1] * cof[0][1] + M[0][2] * cof[0][2];
  // Zero area in window space (or the plane of the triangle through the
  // eye): no fragments. det is w0 w1 w2 times twice the signed window area;
  // its sign is the orientation of the visible part of the triangle (3.5.1).
  if (det == 0.0 || !std::isfinite(det)) return false;
  t.det = det;
  for (int i = 0; i < 3; ++i) {
    t.A[i] = cof[i][0] / det;
    t.B[i] = cof[i][1] / det;
    t.C[i] = cof[i][2] / det;
    t.len[i] = std::hypot(t.A[i], t.B[i]);
    if (t.len[i] == 0.0 || !std::isfinite(t.len[i])) return false;
  }
  return true;
}

// One triangle; `flat` is the vertex whose colours the whole triangle takes
// under GL_FLAT. `alt`, for the triangles of a quad, is the quad split along
// its other diagonal: the alternative colour image gets the colour that
// split gives the pixel (the spec leaves the choice to the implementation).
// With `mark_only`, only marks the pixels it covers as near ties (for the
// pixels of a quad whose coverage depends on how it is split).
void rasterize_triangle(Context& c, const Vertex& v0, const Vertex& v1, const Vertex& v2,
                        const Vertex& flat, const Vertex* const* alt = nullptr,
                        bool mark_only = false) {
  const Vertex* v[3] = {&v0, &v1, &v2};
  const double vx = c.viewport[0], vy = c.viewport[1];
  const double vw = c.viewport[2], vh = c.viewport[3];
  if (vw <= 0 || vh <= 0) return;
  if (!mark_only)
    for (const auto& [cap, on] : c.other_caps)
      if (on && !harmless_cap(cap)) {
        char text[64];
        std::snprintf(text, sizeof text, "glEnable(0x%04x)", cap);
        note_unsupported(text);
      }
  Setup t;
  if (!setup_triangle(c, v, t)) return;
  const auto& M = t.M;
  const double *A = t.A, *B = t.B, *C = t.C, *len = t.len;
  Setup alt_setup[2];
  bool alt_ok[2] = {false, false};
  if (alt)
    for (int k = 0; k < 2; ++k) alt_ok[k] = setup_triangle(c, alt + 3 * k, alt_setup[k]);
  bool ccw = t.det > 0.0;
  bool front = ccw == (c.front_face == GL_CCW);
  if (c.cull && !mark_only) {
    if (c.cull_face == GL_FRONT_AND_BACK) return;
    if ((c.cull_face == GL_FRONT) == front) return;
  }
  int face = (c.lighting && c.two_side && !front) ? 1 : 0;

  // The tie rule: a centre on edge i is covered when the edge is a left edge
  // (inside towards +x) or a horizontal bottom edge (inside towards +y).
  bool tie_in[3];
  for (int i = 0; i < 3; ++i) {
    bool horizontal = std::fabs(A[i]) <= 1e-12 * len[i];
    tie_in[i] = horizontal ? B[i] > 0.0 : A[i] > 0.0;
  }

  // Pixels to visit: the viewport within the window, narrowed to the
  // projected bounding box when every vertex is in front of the eye.
  int x0 = std::max(0, static_cast<int>(std::floor(vx)));
  int y0 = std::max(0, static_cast<int>(std::floor(vy)));
  int x1 = std::min(c.width, static_cast<int>(std::ceil(vx + vw)));
  int y1 = std::min(c.height, static_cast<int>(std::ceil(vy + vh)));
  if (M[0][2] > 0 && M[1][2] > 0 && M[2][2] > 0) {
    double minx = INFINITY, maxx = -INFINITY, miny = INFINITY, maxy = -INFINITY;
    for (int i = 0; i < 3; ++i) {
      double wx = M[i][0] / M[i][2], wy = M[i][1] / M[i][2];
      minx = std::min(minx, wx); maxx = std::max(maxx, wx);
      miny = std::min(miny, wy); maxy = std::max(maxy, wy);
    }
    // Clamped in double first: window coordinates can be far outside int.
    auto to_int = [](double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); };
    x0 = std::max(x0, to_int(std::floor(minx)) - 1);
    y0 = std::max(y0, to_int(std::floor(miny)) - 1);
    x1 = std::min(x1, to_int(std::ceil(maxx)) + 1);
    y1 = std::min(y1, to_int(std::ceil(maxy)) + 1);
  }
  double clip_scale = 0;
  for (int i = 0; i < 3; ++i)
    clip_scale = std::max(clip_scale, std::fabs(v[i]->clip[2]) + std::fabs(v[i]->clip[3]));
  // Flat shading reads only the provoking vertex's colours.
  const bool undefined =
      v0.undefined_position || v1.undefined_position || v2.undefined_position ||
      (c.shade_model == GL_FLAT ? flat.undefined_color
                                : v0.undefined_color || v1.undefined_color || v2.undefined_color);
  const bool has_depth = c.depth_bits > 0;
  const double depth_quantum = has_depth ? 4.0 / (std::ldexp(1.0, c.depth_bits) - 1.0) : 0.0;

  for (int y = y0; y < y1; ++y) {
    double py = y + 0.5;
    if (py < vy || py >= vy + vh) continue;
    for (int x = x0; x < x1; ++x) {
      double px = x + 0.5;
      if (px < vx || px >= vx + vw) continue;
      double u[3], d[3];
      for (int i = 0; i < 3; ++i) {
        u[i] = A[i] * px + B[i] * py + C[i];
        d[i] = u[i] / len[i];  // signed distance to edge i, in pixels
      }
      double s = u[0] + u[1] + u[2];
      if (!(s > 0.0)) continue;  // the point seen here is behind the eye
      std::size_t pixel = static_cast<std::size_t>(y) * c.width + x;
      double min_d = std::min({d[0], d[1], d[2]});
      if (min_d > -kNearEdge && min_d < kNearEdge) c.image.ambiguous[pixel] = 1;
      bool inside = true;
      for (int i = 0; i < 3 && inside; ++i) {
        if (d[i] > kTieDistance) continue;
        if (d[i] < -kTieDistance || !tie_in[i]) inside = false;
      }
      const bool trace = trace_pixel(x, y);
      if (trace && min_d > -1.0)
        std::fprintf(stderr, "refgl (%d, %d): %s, edge distances %.3g %.3g %.3g px, %s%s\n", x, y,
                     inside ? "covered" : "not covered", d[0], d[1], d[2],
                     front ? "front" : "back", mark_only ? " (marking only)" : "");
      if (!inside) continue;
      if (mark_only || undefined) {
        c.image.ambiguous[pixel] = 1;
        if (!mark_only) c.image.undefined[pixel] = 1;
        if (mark_only) continue;
      }
      double b[3] = {u[0] / s, u[1] / s, u[2] / s};
      double zc = b[0] * v0.clip[2] + b[1] * v1.clip[2] + b[2] * v2.clip[2];
      double wc = b[0] * v0.clip[3] + b[1] * v1.clip[3] + b[2] * v2.clip[3];
      double z_ndc = zc / wc;
      // The near and far clip planes; the volume is closed, and a point the
      // scene puts on a plane stays on it despite rounding.
      if (!(std::fabs(z_ndc) <= 1.0 + kTieDistance)) {
        if (std::min(std::fabs(wc + zc), std::fabs(wc - zc)) <= kNearClip * clip_scale)
          c.image.ambiguous[pixel] = 1;
        if (trace)
          std::fprintf(stderr, "refgl (%d, %d):   clipped: z_ndc %.9g, w %.9g\n", x, y, z_ndc, wc);
        continue;
      }
      if (std::min(std::fabs(wc + zc), std::fabs(wc - zc)) <= kNearClip * clip_scale)
        c.image.ambiguous[pixel] = 1;
      z_ndc = std::clamp(z_ndc, -1.0, 1.0);
      double zw = 0.5 * (c.depth_far - c.depth_near) * z_ndc + 0.5 * (c.depth_near + c.depth_far);

      // The triangle of the other split of a quad the centre is (most)
      // inside, and its barycentrics there.
      int alt_tri = -1;
      double alt_b[3] = {0, 0, 0};
      double alt_zw = zw;
      if (alt) {
        double best_min = -INFINITY;
        for (int k = 0; k < 2; ++k) {
          if (!alt_ok[k]) continue;
          const Setup& a = alt_setup[k];
          double au[3];
          for (int i = 0; i < 3; ++i) au[i] = a.A[i] * px + a.B[i] * py + a.C[i];
          double as = au[0] + au[1] + au[2];
          if (!(as > 0.0)) continue;
          double ab[3] = {au[0] / as, au[1] / as, au[2] / as};
          double m = std::min({ab[0], ab[1], ab[2]});
          if (m > best_min) {
            best_min = m;
            alt_tri = k;
            std::copy(ab, ab + 3, alt_b);
          }
        }
        // A non-planar quad: its depth here depends on the split.
        if (alt_tri >= 0 && has_depth && c.depth_test) {
          const Vertex* const* av = alt + 3 * alt_tri;
          double azc = 0, awc = 0;
          for (int i = 0; i < 3; ++i) {
            azc += alt_b[i] * av[i]->clip[2];
            awc += alt_b[i] * av[i]->clip[3];
          }
          alt_zw = 0.5 * (c.depth_far - c.depth_near) * std::clamp(azc / awc, -1.0, 1.0) +
                   0.5 * (c.depth_near + c.depth_far);
          if (std::fabs(alt_zw - zw) > depth_quantum) c.image.ambiguous[pixel] = 1;
        }
      }

      if (c.depth_test && has_depth) {
        double stored = c.image.depth[pixel];
        double gap = std::fabs(zw - stored);
        if (c.depth_func != GL_NEVER && c.depth_func != GL_ALWAYS && gap > 0.0 &&
            gap < depth_quantum)
          c.image.ambiguous[pixel] = 1;
        if (trace)
          std::fprintf(stderr, "refgl (%d, %d):   depth %.9f against %.9f: %s\n", x, y, zw,
                       stored, depth_passes(c.depth_func, zw, stored) ? "pass" : "fail");
        if (!depth_passes(c.depth_func, zw, stored)) continue;
        if (c.depth_mask) {
          c.image.depth[pixel] = zw;
          c.image.depth_alt[pixel] = alt_zw;
        }
      }
      Vec4 color = shade(c, v, b, flat, face);
      Vec4 alt_color = color;
      if (alt_tri >= 0 && c.shade_model != GL_FLAT)
        alt_color = shade(c, alt + 3 * alt_tri, alt_b, flat, face);
      double* dst = &c.image.color[4 * pixel];
      double* dst_alt = &c.image.color_alt[4 * pixel];
      for (int k = 0; k < 4; ++k)
        if (c.color_mask[k]) {
          dst[k] = color[k];
          dst_alt[k] = alt_color[k];
        }
      c.image.written[pixel] = 1;
      store_pixel(c, x, y);
    }
  }
}

// A quad a b c d, fanned from a (split along a-c) for the main image and
// split along b-d for the alternative one; flat colour from its last vertex
// in submission order (d for GL_QUADS, c for GL_QUAD_STRIP, whose quads are
// given here as v[i] v[i+1] v[i+3] v[i+2]).
// A quad not strictly convex in window space (or not entirely in front of
// the eye) is covered differently by the two splits: every pixel either
// covers is marked as a near tie first.
void draw_quad(Context& c, const Vertex& a, const Vertex& b, const Vertex& cc, const Vertex& d) {
  const Vertex& flat = c.primitive == GL_QUAD_STRIP ? cc : d;
  const Vertex* alt[6] = {&a, &b, &d, &b, &cc, &d};
  const Vertex* q[4] = {&a, &b, &cc, &d};
  bool convex = true;
  double sign = 0;
  for (int i = 0; i < 4 && convex; ++i) {
    const Vec4 &p0 = q[i]->clip, &p1 = q[(i + 1) % 4]->clip, &p2 = q[(i + 2) % 4]->clip;
    if (!(p0[3] > 0 && p1[3] > 0 && p2[3] > 0)) {
      convex = false;
      break;
    }
    // The turn at p1 in NDC x, y (the viewport scale does not change signs).
    double ex = p1[0] / p1[3] - p0[0] / p0[3], ey = p1[1] / p1[3] - p0[1] / p0[3];
    double fx = p2[0] / p2[3] - p1[0] / p1[3], fy = p2[1] / p2[3] - p1[1] / p1[3];
    double turn = ex * fy - ey * fx;
    if (turn == 0 || (sign != 0 && (turn > 0) != (sign > 0))) convex = false;
    sign = turn;
  }
  if (!convex) {
    rasterize_triangle(c, a, b, cc, flat, nullptr, true);
    rasterize_triangle(c, a, cc, d, flat, nullptr, true);
    rasterize_triangle(c, a, b, d, flat, nullptr, true);
    rasterize_triangle(c, b, cc, d, flat, nullptr, true);
  }
  rasterize_triangle(c, a, b, cc, flat, alt);
  rasterize_triangle(c, a, cc, d, flat, alt);
}

// Assembles the triangles of the finished glBegin/glEnd (2.6.1).
void draw_primitive(Context& c) {
  const std::vector<Vertex>& v = c.vertices;
  std::size_t n = v.size();
  switch (c.primitive) {
    case GL_TRIANGLES:
      for (std::size_t i = 0; i + 2 < n; i += 3) rasterize_triangle(c, v[i], v[i + 1], v[i + 2], v[i + 2]);
      break;
    case GL_TRIANGLE_STRIP:
      for (std::size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          rasterize_triangle(c, v[i], v[i + 1], v[i + 2], v[i + 2]);
        else
          rasterize_triangle(c, v[i + 1], v[i], v[i + 2], v[i + 2]);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (std::size_t i = 1; i + 1 < n; ++i) rasterize_triangle(c, v[0], v[i], v[i + 1], v[i + 1]);
      break;
    case GL_QUADS:
      for (std::size_t i = 0; i + 3 < n; i += 4) draw_quad(c, v[i], v[i + 1], v[i + 2], v[i + 3]);
      break;
    case GL_QUAD_STRIP:
      // Quad i/2 is v[i], v[i+1], v[i+3], v[i+2].
      for (std::size_t i = 0; i + 3 < n; i += 2) draw_quad(c, v[i], v[i + 1], v[i + 3], v[i + 2]);
      break;
    case GL_POLYGON:
      for (std::size_t i = 1; i + 1 < n; ++i) rasterize_triangle(c, v[0], v[i], v[i + 1], v[0]);
      break;
    default:  // points and lines: not drawn by the reference
      if (n) note_unsupported("points and lines");
      break;
  }
}

// --- Matrices ----------------------------------------------------------------

MatrixStack* current_stack(Context& c) {
  switch (c.matrix_mode) {
    case GL_PROJECTION: return &c.projection;
    case GL_TEXTURE: return &c.texture;
    default: return &c.modelview;
  }
}

void mult_matrix(const Mat& m) {
  RECORD(mult_matrix(m));
  if (!outside_begin()) return;
  Mat& top = current_stack(*current)->top();
  top = multiply(top, m);
}

void load_matrix(const Mat& m) {
  RECORD(load_matrix(m));
  if (!outside_begin()) return;
  current_stack(*current)->top() = m;
}

template <typename T>
Mat from_array(const T* m, bool transposed) {
  Mat r{};
  for (int i = 0; i < 16; ++i) r[i] = static_cast<double>(m[i]);
  if (transposed) {
    Mat t{};
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) t[col * 4 + row] = r[row * 4 + col];
    return t;
  }
  return r;
}

void rotate(double angle, double x, double y, double z) {
  double len = std::sqrt(x * x + y * y + z * z);
  if (len == 0.0) return mult_matrix(identity());  // no axis: the identity
  x /= len; y /= len; z /= len;
  double a = angle * kPi / 180.0, co = std::cos(a), si = std::sin(a), t = 1.0 - co;
  mult_matrix(from_rows({x * x * t + co, x * y * t - z * si, x * z * t + y * si, 0,
                         y * x * t + z * si, y * y * t + co, y * z * t - x * si, 0,
                         x * z * t - y * si, y * z * t + x * si, z * z * t + co, 0,
                         0, 0, 0, 1}));
}

void translate(double x, double y, double z) {
  mult_matrix(from_rows({1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1}));
}

void scale(double x, double y, double z) {
  mult_matrix(from_rows({x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1}));
}

// --- GL entry points -------------------------------------------------------

#define CTX                \
  if (!current) return;    \
  Context& c = *current;   \
  (void)c

void GLAPIENTRY Begin(GLenum mode) {
  RECORD(Begin(mode));
  CTX;
  if (c.inside_begin) return set_error(GL_INVALID_OPERATION);
  if (mode > GL_POLYGON) return set_error(GL_INVALID_ENUM);
  c.inside_begin = true;
  c.primitive = mode;
  c.vertices.clear();
}

void GLAPIENTRY End() {
  RECORD(End());
  CTX;
  if (!c.inside_begin) return set_error(GL_INVALID_OPERATION);
  c.inside_begin = false;
  draw_primitive(c);
  c.vertices.clear();
}

void vertex(double x, double y, double z, double w) {
  RECORD(vertex(x, y, z, w));
  if (current) emit_vertex(*current, x, y, z, w);
}

void GLAPIENTRY Vertex2s(GLshort x, GLshort y) { vertex(x, y, 0, 1); }
void GLAPIENTRY Vertex2sv(const GLshort* v) { vertex(v[0], v[1], 0, 1); }
void GLAPIENTRY Vertex2i(GLint x, GLint y) { vertex(x, y, 0, 1); }
void GLAPIENTRY Vertex2iv(const GLint* v) { vertex(v[0], v[1], 0, 1); }
void GLAPIENTRY Vertex2f(GLfloat x, GLfloat y) { vertex(x, y, 0, 1); }
void GLAPIENTRY Vertex2fv(const GLfloat* v) { vertex(v[0], v[1], 0, 1); }
void GLAPIENTRY Vertex2d(GLdouble x, GLdouble y) { vertex(x, y, 0, 1); }
void GLAPIENTRY Vertex2dv(const GLdouble* v) { vertex(v[0], v[1], 0, 1); }
void GLAPIENTRY Vertex3s(GLshort x, GLshort y, GLshort z) { vertex(x, y, z, 1); }
void GLAPIENTRY Vertex3sv(const GLshort* v) { vertex(v[0], v[1], v[2], 1); }
void GLAPIENTRY Vertex3i(GLint x, GLint y, GLint z) { vertex(x, y, z, 1); }
void GLAPIENTRY Vertex3iv(const GLint* v) { vertex(v[0], v[1], v[2], 1); }
void GLAPIENTRY Vertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex(x, y, z, 1); }
void GLAPIENTRY Vertex3fv(const GLfloat* v) { vertex(v[0], v[1], v[2], 1); }
void GLAPIENTRY Vertex3d(GLdouble x, GLdouble y, GLdouble z) { vertex(x, y, z, 1); }
void GLAPIENTRY Vertex3dv(const GLdouble* v) { vertex(v[0], v[1], v[2], 1); }
void GLAPIENTRY Vertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { vertex(x, y, z, w); }
void GLAPIENTRY Vertex4sv(const GLshort* v) { vertex(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Vertex4i(GLint x, GLint y, GLint z, GLint w) { vertex(x, y, z, w); }
void GLAPIENTRY Vertex4iv(const GLint* v) { vertex(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vertex(x, y, z, w); }
void GLAPIENTRY Vertex4fv(const GLfloat* v) { vertex(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Vertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { vertex(x, y, z, w); }
void GLAPIENTRY Vertex4dv(const GLdouble* v) { vertex(v[0], v[1], v[2], v[3]); }

void color(double r, double g, double b, double a) {
  RECORD(color(r, g, b, a));
  CTX;
  c.color = {r, g, b, a};
  apply_color_material(c);
}

void GLAPIENTRY Color3b(GLbyte r, GLbyte g, GLbyte b) { color(from_byte(r), from_byte(g), from_byte(b), 1); }
void GLAPIENTRY Color3bv(const GLbyte* v) { Color3b(v[0], v[1], v[2]); }
void GLAPIENTRY Color3s(GLshort r, GLshort g, GLshort b) { color(from_short(r), from_short(g), from_short(b), 1); }
void GLAPIENTRY Color3sv(const GLshort* v) { Color3s(v[0], v[1], v[2]); }
void GLAPIENTRY Color3i(GLint r, GLint g, GLint b) { color(from_int(r), from_int(g), from_int(b), 1); }
void GLAPIENTRY Color3iv(const GLint* v) { Color3i(v[0], v[1], v[2]); }
void GLAPIENTRY Color3f(GLfloat r, GLfloat g, GLfloat b) { color(r, g, b, 1); }
void GLAPIENTRY Color3fv(const GLfloat* v) { color(v[0], v[1], v[2], 1); }
void GLAPIENTRY Color3d(GLdouble r, GLdouble g, GLdouble b) { color(r, g, b, 1); }
void GLAPIENTRY Color3dv(const GLdouble* v) { color(v[0], v[1], v[2], 1); }
void GLAPIENTRY Color3ub(GLubyte r, GLubyte g, GLubyte b) { color(from_ubyte(r), from_ubyte(g), from_ubyte(b), 1); }
void GLAPIENTRY Color3ubv(const GLubyte* v) { Color3ub(v[0], v[1], v[2]); }
void GLAPIENTRY Color3us(GLushort r, GLushort g, GLushort b) { color(from_ushort(r), from_ushort(g), from_ushort(b), 1); }
void GLAPIENTRY Color3usv(const GLushort* v) { Color3us(v[0], v[1], v[2]); }
void GLAPIENTRY Color3ui(GLuint r, GLuint g, GLuint b) { color(from_uint(r), from_uint(g), from_uint(b), 1); }
void GLAPIENTRY Color3uiv(const GLuint* v) { Color3ui(v[0], v[1], v[2]); }
void GLAPIENTRY Color4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) { color(from_byte(r), from_byte(g), from_byte(b), from_byte(a)); }
void GLAPIENTRY Color4bv(const GLbyte* v) { Color4b(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4s(GLshort r, GLshort g, GLshort b, GLshort a) { color(from_short(r), from_short(g), from_short(b), from_short(a)); }
void GLAPIENTRY Color4sv(const GLshort* v) { Color4s(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4i(GLint r, GLint g, GLint b, GLint a) { color(from_int(r), from_int(g), from_int(b), from_int(a)); }
void GLAPIENTRY Color4iv(const GLint* v) { Color4i(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { color(r, g, b, a); }
void GLAPIENTRY Color4fv(const GLfloat* v) { color(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) { color(r, g, b, a); }
void GLAPIENTRY Color4dv(const GLdouble* v) { color(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) { color(from_ubyte(r), from_ubyte(g), from_ubyte(b), from_ubyte(a)); }
void GLAPIENTRY Color4ubv(const GLubyte* v) { Color4ub(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4us(GLushort r, GLushort g, GLushort b, GLushort a) { color(from_ushort(r), from_ushort(g), from_ushort(b), from_ushort(a)); }
void GLAPIENTRY Color4usv(const GLushort* v) { Color4us(v[0], v[1], v[2], v[3]); }
void GLAPIENTRY Color4ui(GLuint r, GLuint g, GLuint b, GLuint a) { color(from_uint(r), from_uint(g), from_uint(b), from_uint(a)); }
void GLAPIENTRY Color4uiv(const GLuint* v) { Color4ui(v[0], v[1], v[2], v[3]); }

void normal(double x, double y, double z) {
  RECORD(normal(x, y, z));
  CTX;
  c.normal[0] = x;
  c.normal[1] = y;
  c.normal[2] = z;
}

void GLAPIENTRY Normal3b(GLbyte x, GLbyte y, GLbyte z) { normal(from_byte(x), from_byte(y), from_byte(z)); }
void GLAPIENTRY Normal3bv(const GLbyte* v) { Normal3b(v[0], v[1], v[2]); }
void GLAPIENTRY Normal3s(GLshort x, GLshort y, GLshort z) { normal(from_short(x), from_short(y), from_short(z)); }
void GLAPIENTRY Normal3sv(const GLshort* v) { Normal3s(v[0], v[1], v[2]); }
void GLAPIENTRY Normal3i(GLint x, GLint y, GLint z) { normal(from_int(x), from_int(y), from_int(z)); }
void GLAPIENTRY Normal3iv(const GLint* v) { Normal3i(v[0], v[1], v[2]); }
void GLAPIENTRY Normal3f(GLfloat x, GLfloat y, GLfloat z) { normal(x, y, z); }
void GLAPIENTRY Normal3fv(const GLfloat* v) { normal(v[0], v[1], v[2]); }
void GLAPIENTRY Normal3d(GLdouble x, GLdouble y, GLdouble z) { normal(x, y, z); }
void GLAPIENTRY Normal3dv(const GLdouble* v) { normal(v[0], v[1], v[2]); }

// --- Vertex arrays (2.8) -------------------------------------------------------

int type_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
  }
  return 0;
}

// Component k of element i of an array, either as stored (positions) or
// mapped to [-1, 1] / [0, 1] by Table 2.9 (colours and normals).
double array_value(const ClientArray& a, GLint i, int k, bool normalized) {
  int bytes = type_size(a.type);
  int stride = a.stride ? a.stride : a.size * bytes;
  const unsigned char* p =
      static_cast<const unsigned char*>(a.pointer) + static_cast<std::ptrdiff_t>(i) * stride + k * bytes;
  auto read = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (a.type) {
    case GL_BYTE: { GLbyte v = read(GLbyte{}); return normalized ? from_byte(v) : v; }
    case GL_UNSIGNED_BYTE: { GLubyte v = read(GLubyte{}); return normalized ? from_ubyte(v) : v; }
    case GL_SHORT: { GLshort v = read(GLshort{}); return normalized ? from_short(v) : v; }
    case GL_UNSIGNED_SHORT: { GLushort v = read(GLushort{}); return normalized ? from_ushort(v) : v; }
    case GL_INT: { GLint v = read(GLint{}); return normalized ? from_int(v) : v; }
    case GL_UNSIGNED_INT: { GLuint v = read(GLuint{}); return normalized ? from_uint(v) : v; }
    case GL_FLOAT: return read(GLfloat{});
    case GL_DOUBLE: return read(GLdouble{});
  }
  return 0.0;
}

void color(double r, double g, double b, double a);
void normal(double x, double y, double z);
void vertex(double x, double y, double z, double w);

// glArrayElement: the colour, then the normal, then the vertex of element i
// of the enabled arrays.
void GLAPIENTRY ArrayElement(GLint i) {
  CTX;
  if (c.buffer_objects) return;
  if (c.color_array.enabled && c.color_array.pointer) {
    const ClientArray& a = c.color_array;
    color(array_value(a, i, 0, true), array_value(a, i, 1, true), array_value(a, i, 2, true),
          a.size == 4 ? array_value(a, i, 3, true) : 1.0);
  }
  if (c.normal_array.enabled && c.normal_array.pointer) {
    const ClientArray& a = c.normal_array;
    normal(array_value(a, i, 0, true), array_value(a, i, 1, true), array_value(a, i, 2, true));
  }
  if (c.vertex_array.enabled && c.vertex_array.pointer) {
    const ClientArray& a = c.vertex_array;
    double v[4] = {0, 0, 0, 1};
    for (int k = 0; k < a.size; ++k) v[k] = array_value(a, i, k, false);
    vertex(v[0], v[1], v[2], v[3]);
  }
}

void set_array(ClientArray* a, int size, GLenum type, GLsizei stride, const void* pointer,
               std::initializer_list<GLenum> types, int min_size, int max_size) {
  if (!outside_begin()) return;
  if (size < min_size || size > max_size || stride < 0) return set_error(GL_INVALID_VALUE);
  if (std::find(types.begin(), types.end(), type) == types.end()) return set_error(GL_INVALID_ENUM);
  *a = ClientArray{a->enabled, size, type, stride, pointer};
}

void GLAPIENTRY VertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  if (current)
    set_array(&current->vertex_array, size, type, stride, p,
              {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}, 2, 4);
}
void GLAPIENTRY NormalPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  if (current)
    set_array(&current->normal_array, 3, type, stride, p,
              {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}, 3, 3);
}
void GLAPIENTRY ColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  if (current)
    set_array(&current->color_array, size, type, stride, p,
              {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
               GL_FLOAT, GL_DOUBLE},
              3, 4);
}

ClientArray* client_array(GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return &current->vertex_array;
    case GL_NORMAL_ARRAY: return &current->normal_array;
    case GL_COLOR_ARRAY: return &current->color_array;
  }
  return nullptr;  // other arrays: accepted, not drawn by the reference
}
void GLAPIENTRY EnableClientState(GLenum cap) {
  if (!outside_begin()) return;
  if (ClientArray* a = client_array(cap)) a->enabled = true;
}
void GLAPIENTRY DisableClientState(GLenum cap) {
  if (!outside_begin()) return;
  if (ClientArray* a = client_array(cap)) a->enabled = false;
}

void GLAPIENTRY Begin(GLenum mode);
void GLAPIENTRY End();

void GLAPIENTRY DrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (!outside_begin()) return;
  if (count < 0) return set_error(GL_INVALID_VALUE);
  if (mode > GL_POLYGON) return set_error(GL_INVALID_ENUM);
  Begin(mode);
  for (GLint i = 0; i < count; ++i) ArrayElement(first + i);
  End();
}

void draw_elements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  if (!outside_begin()) return;
  if (current && current->buffer_objects) return;  // indices may be an offset
  if (count < 0) return set_error(GL_INVALID_VALUE);
  if (mode > GL_POLYGON) return set_error(GL_INVALID_ENUM);
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    return set_error(GL_INVALID_ENUM);
  Begin(mode);
  for (GLsizei k = 0; k < count; ++k) {
    GLuint index = 0;
    if (type == GL_UNSIGNED_BYTE)
      index = static_cast<const GLubyte*>(indices)[k];
    else if (type == GL_UNSIGNED_SHORT)
      index = static_cast<const GLushort*>(indices)[k];
    else
      index = static_cast<const GLuint*>(indices)[k];
    ArrayElement(static_cast<GLint>(index));
  }
  End();
}
void GLAPIENTRY DrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  draw_elements(mode, count, type, indices);
}
void GLAPIENTRY DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                  GLenum type, const GLvoid* indices) {
  if (end < start) return set_error(GL_INVALID_VALUE);
  draw_elements(mode, count, type, indices);
}

// Buffer objects are not modelled: naming or binding one makes the frame
// unsupported and stops refgl from reading array memory for the rest of it
// (pointers may then be offsets).
void note_buffer_objects() {
  if (!current) return;
  note_unsupported("buffer objects");
  current->buffer_objects = true;
}
void GLAPIENTRY GenBuffers(GLsizei n, GLuint* names) {
  note_buffer_objects();
  for (GLsizei i = 0; i < n; ++i) names[i] = GLuint(i + 1);
}
void GLAPIENTRY BindBuffer(GLenum, GLuint buffer) {
  if (buffer != 0) note_buffer_objects();
}

// --- Lighting state ----------------------------------------------------------

Light* light_of(GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) {
    set_error(GL_INVALID_ENUM);
    return nullptr;
  }
  return &current->lights[light - GL_LIGHT0];
}

// glLight with the parameters already converted to double (colours mapped
// from integers by the caller).
void light(GLenum which, GLenum pname, const double* p) {
  {
    std::array<double, 4> copy{p[0], p[1], p[2], p[3]};
    RECORD(light(which, pname, copy.data()));
  }
  if (!outside_begin()) return;
  Light* L = light_of(which);
  if (!L) return;
  Context& c = *current;
  switch (pname) {
    case GL_AMBIENT: L->ambient = {p[0], p[1], p[2], p[3]}; break;
    case GL_DIFFUSE: L->diffuse = {p[0], p[1], p[2], p[3]}; break;
    case GL_SPECULAR: L->specular = {p[0], p[1], p[2], p[3]}; break;
    case GL_POSITION:  // 2.14.2: transformed by the modelview matrix
      L->position = transform(c.modelview.stack.back(), Vec4{p[0], p[1], p[2], p[3]});
      break;
    case GL_SPOT_DIRECTION: {  // by the upper-left 3x3 of the modelview
      const Mat& m = c.modelview.stack.back();
      for (int r = 0; r < 3; ++r)
        L->spot_direction[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2];
      break;
    }
    case GL_SPOT_EXPONENT:
      if (p[0] < 0 || p[0] > 128) return set_error(GL_INVALID_VALUE);
      L->spot_exponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0 || p[0] > 90) && p[0] != 180) return set_error(GL_INVALID_VALUE);
      L->spot_cutoff = p[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (p[0] < 0) return set_error(GL_INVALID_VALUE);
      L->attenuation[pname - GL_CONSTANT_ATTENUATION] = p[0];
      break;
    default: set_error(GL_INVALID_ENUM);
  }
}

bool is_color_param(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE;
}

int param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: return 3;
    default: return 1;
  }
}

void GLAPIENTRY Lightfv(GLenum l, GLenum pname, const GLfloat* params) {
  double p[4] = {0, 0, 0, 0};
  for (int i = 0; i < param_count(pname); ++i) p[i] = params[i];
  light(l, pname, p);
}
void GLAPIENTRY Lightiv(GLenum l, GLenum pname, const GLint* params) {
  double p[4] = {0, 0, 0, 0};
  for (int i = 0; i < param_count(pname); ++i)
    p[i] = is_color_param(pname) ? from_int(params[i]) : params[i];
  light(l, pname, p);
}
void GLAPIENTRY Lightf(GLenum l, GLenum pname, GLfloat param) {
  if (param_count(pname) != 1) return set_error(GL_INVALID_ENUM);
  double p[4] = {param, 0, 0, 0};
  light(l, pname, p);
}
void GLAPIENTRY Lighti(GLenum l, GLenum pname, GLint param) { Lightf(l, pname, static_cast<GLfloat>(param)); }

template <typename T>
void get_light(GLenum which, GLenum pname, T* out) {
  if (!outside_begin()) return;
  Light* L = light_of(which);
  if (!L) return;
  double v[4] = {0, 0, 0, 0};
  auto copy4 = [&](const Vec4& s) { for (int i = 0; i < 4; ++i) v[i] = s[i]; };
  switch (pname) {
    case GL_AMBIENT: copy4(L->ambient); break;
    case GL_DIFFUSE: copy4(L->diffuse); break;
    case GL_SPECULAR: copy4(L->specular); break;
    case GL_POSITION: copy4(L->position); break;
    case GL_SPOT_DIRECTION: for (int i = 0; i < 3; ++i) v[i] = L->spot_direction[i]; break;
    case GL_SPOT_EXPONENT: v[0] = L->spot_exponent; break;
    case GL_SPOT_CUTOFF: v[0] = L->spot_cutoff; break;
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
      v[0] = L->attenuation[pname - GL_CONSTANT_ATTENUATION];
      break;
    default: return set_error(GL_INVALID_ENUM);
  }
  store_query(v, param_count(pname), is_color_param(pname), out);
}
void GLAPIENTRY GetLightfv(GLenum l, GLenum pname, GLfloat* p) { get_light(l, pname, p); }
void GLAPIENTRY GetLightiv(GLenum l, GLenum pname, GLint* p) { get_light(l, pname, p); }

void light_model(GLenum pname, const double* p) {
  {
    std::array<double, 4> copy{p[0], p[1], p[2], p[3]};
    RECORD(light_model(pname, copy.data()));
  }
  if (!outside_begin()) return;
  Context& c = *current;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: c.light_model_ambient = {p[0], p[1], p[2], p[3]}; break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: c.local_viewer = p[0] != 0.0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: c.two_side = p[0] != 0.0; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      if (p[0] == GL_SEPARATE_SPECULAR_COLOR)
        c.separate_specular = true;
      else if (p[0] == GL_SINGLE_COLOR)
        c.separate_specular = false;
      else
        set_error(GL_INVALID_ENUM);
      break;
    default: set_error(GL_INVALID_ENUM);
  }
}
void GLAPIENTRY LightModelfv(GLenum pname, const GLfloat* params) {
  double p[4] = {params[0], 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT)
    for (int i = 1; i < 4; ++i) p[i] = params[i];
  light_model(pname, p);
}
void GLAPIENTRY LightModeliv(GLenum pname, const GLint* params) {
  double p[4] = {static_cast<double>(params[0]), 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT)
    for (int i = 0; i < 4; ++i) p[i] = from_int(params[i]);
  light_model(pname, p);
}
void GLAPIENTRY LightModelf(GLenum pname, GLfloat param) {
  if (pname == GL_LIGHT_MODEL_AMBIENT) return set_error(GL_INVALID_ENUM);
  double p[4] = {param, 0, 0, 0};
  light_model(pname, p);
}
void GLAPIENTRY LightModeli(GLenum pname, GLint param) {
  if (pname == GL_LIGHT_MODEL_AMBIENT) return set_error(GL_INVALID_ENUM);
  double p[4] = {static_cast<double>(param), 0, 0, 0};
  light_model(pname, p);
}

// glMaterial is allowed between glBegin and glEnd.
void material(GLenum face, GLenum pname, const double* p) {
  {
    std::array<double, 4> copy{p[0], p[1], p[2], p[3]};
    RECORD(material(face, pname, copy.data()));
  }
  if (!current) return;
  Context& c = *current;
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
    return set_error(GL_INVALID_ENUM);
  for (int f = 0; f < 2; ++f) {
    if (!tracks(face, f)) continue;
    Material& m = c.material[f];
    Vec4 v{p[0], p[1], p[2], p[3]};
    switch (pname) {
      case GL_AMBIENT: m.ambient = v; break;
      case GL_DIFFUSE: m.diffuse = v; break;
      case GL_SPECULAR: m.specular = v; break;
      case GL_EMISSION: m.emission = v; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = v; break;
      case GL_SHININESS:
        if (p[0] < 0 || p[0] > 128) return set_error(GL_INVALID_VALUE);
        m.shininess = p[0];
        break;
      case GL_COLOR_INDEXES: break;
      default: return set_error(GL_INVALID_ENUM);
    }
  }
}
void GLAPIENTRY Materialfv(GLenum face, GLenum pname, const GLfloat* params) {
  double p[4] = {0, 0, 0, 0};
  for (int i = 0; i < param_count(pname); ++i) p[i] = params[i];
  material(face, pname, p);
}
void GLAPIENTRY Materialiv(GLenum face, GLenum pname, const GLint* params) {
  double p[4] = {0, 0, 0, 0};
  for (int i = 0; i < param_count(pname); ++i)
    p[i] = is_color_param(pname) ? from_int(params[i]) : params[i];
  material(face, pname, p);
}
void GLAPIENTRY Materialf(GLenum face, GLenum pname, GLfloat param) {
  if (pname != GL_SHININESS) return set_error(GL_INVALID_ENUM);
  double p[4] = {param, 0, 0, 0};
  material(face, pname, p);
}
void GLAPIENTRY Materiali(GLenum face, GLenum pname, GLint param) {
  Materialf(face, pname, static_cast<GLfloat>(param));
}

template <typename T>
void get_material(GLenum face, GLenum pname, T* out) {
  if (!outside_begin()) return;
  if (face != GL_FRONT && face != GL_BACK) return set_error(GL_INVALID_ENUM);
  const Material& m = current->material[face == GL_BACK ? 1 : 0];
  double v[4] = {0, 0, 0, 0};
  auto copy4 = [&](const Vec4& s) { for (int i = 0; i < 4; ++i) v[i] = s[i]; };
  switch (pname) {
    case GL_AMBIENT: copy4(m.ambient); break;
    case GL_DIFFUSE: copy4(m.diffuse); break;
    case GL_SPECULAR: copy4(m.specular); break;
    case GL_EMISSION: copy4(m.emission); break;
    case GL_SHININESS: v[0] = m.shininess; break;
    case GL_COLOR_INDEXES: break;
    default: return set_error(GL_INVALID_ENUM);
  }
  store_query(v, param_count(pname), is_color_param(pname), out);
}
void GLAPIENTRY GetMaterialfv(GLenum face, GLenum pname, GLfloat* p) { get_material(face, pname, p); }
void GLAPIENTRY GetMaterialiv(GLenum face, GLenum pname, GLint* p) { get_material(face, pname, p); }

void GLAPIENTRY ColorMaterial(GLenum face, GLenum mode) {
  RECORD(ColorMaterial(face, mode));
  if (!outside_begin()) return;
  Context& c = *current;
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
    return set_error(GL_INVALID_ENUM);
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    return set_error(GL_INVALID_ENUM);
  c.color_material_face = face;
  c.color_material_mode = mode;
  apply_color_material(c);
}

// --- Transformation state ----------------------------------------------------

void GLAPIENTRY MatrixMode(GLenum mode) {
  RECORD(MatrixMode(mode));
  if (!outside_begin()) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return set_error(GL_INVALID_ENUM);
  current->matrix_mode = mode;
}
void GLAPIENTRY LoadIdentity() { load_matrix(identity()); }
void GLAPIENTRY LoadMatrixf(const GLfloat* m) { load_matrix(from_array(m, false)); }
void GLAPIENTRY MultMatrixf(const GLfloat* m) { mult_matrix(from_array(m, false)); }
void GLAPIENTRY LoadTransposeMatrixf(const GLfloat* m) { load_matrix(from_array(m, true)); }
void GLAPIENTRY MultTransposeMatrixf(const GLfloat* m) { mult_matrix(from_array(m, true)); }
void GLAPIENTRY LoadMatrixd(const GLdouble* m) { load_matrix(from_array(m, false)); }
void GLAPIENTRY MultMatrixd(const GLdouble* m) { mult_matrix(from_array(m, false)); }
void GLAPIENTRY LoadTransposeMatrixd(const GLdouble* m) { load_matrix(from_array(m, true)); }
void GLAPIENTRY MultTransposeMatrixd(const GLdouble* m) { mult_matrix(from_array(m, true)); }
void GLAPIENTRY PushMatrix() {
  RECORD(PushMatrix());
  if (!outside_begin()) return;
  MatrixStack* s = current_stack(*current);
  if (s->stack.size() >= s->max_depth) return set_error(GL_STACK_OVERFLOW);
  s->stack.push_back(s->top());
}
void GLAPIENTRY PopMatrix() {
  RECORD(PopMatrix());
  if (!outside_begin()) return;
  MatrixStack* s = current_stack(*current);
  if (s->stack.size() <= 1) return set_error(GL_STACK_UNDERFLOW);
  s->stack.pop_back();
}
void GLAPIENTRY Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { rotate(a, x, y, z); }
void GLAPIENTRY Translatef(GLfloat x, GLfloat y, GLfloat z) { translate(x, y, z); }
void GLAPIENTRY Scalef(GLfloat x, GLfloat y, GLfloat z) { scale(x, y, z); }
void GLAPIENTRY Rotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { rotate(a, x, y, z); }
void GLAPIENTRY Translated(GLdouble x, GLdouble y, GLdouble z) { translate(x, y, z); }
void GLAPIENTRY Scaled(GLdouble x, GLdouble y, GLdouble z) { scale(x, y, z); }
void GLAPIENTRY Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (!outside_begin()) return;
  if (n <= 0 || f <= 0 || l == r || b == t || n == f) return set_error(GL_INVALID_VALUE);
  mult_matrix(from_rows({2 * n / (r - l), 0, (r + l) / (r - l), 0,
                         0, 2 * n / (t - b), (t + b) / (t - b), 0,
                         0, 0, -(f + n) / (f - n), -2 * f * n / (f - n),
                         0, 0, -1, 0}));
}
void GLAPIENTRY Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (!outside_begin()) return;
  if (l == r || b == t || n == f) return set_error(GL_INVALID_VALUE);
  mult_matrix(from_rows({2 / (r - l), 0, 0, -(r + l) / (r - l),
                         0, 2 / (t - b), 0, -(t + b) / (t - b),
                         0, 0, -2 / (f - n), -(f + n) / (f - n),
                         0, 0, 0, 1}));
}
void GLAPIENTRY Viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  RECORD(Viewport(x, y, w, h));
  if (!outside_begin()) return;
  if (w < 0 || h < 0) return set_error(GL_INVALID_VALUE);
  Context& c = *current;
  c.viewport[0] = x;
  c.viewport[1] = y;
  c.viewport[2] = std::min(w, kMaxViewport);
  c.viewport[3] = std::min(h, kMaxViewport);
}
void GLAPIENTRY DepthRange(GLclampd n, GLclampd f) {
  RECORD(DepthRange(n, f));
  if (!outside_begin()) return;
  current->depth_near = clamp01(n);
  current->depth_far = clamp01(f);
}

// --- Rasterization and fragment state ---------------------------------------

void GLAPIENTRY ShadeModel(GLenum mode) {
  RECORD(ShadeModel(mode));
  if (!outside_begin()) return;
  if (mode != GL_FLAT && mode != GL_SMOOTH) return set_error(GL_INVALID_ENUM);
  current->shade_model = mode;
}
void GLAPIENTRY CullFace(GLenum mode) {
  RECORD(CullFace(mode));
  if (!outside_begin()) return;
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK)
    return set_error(GL_INVALID_ENUM);
  current->cull_face = mode;
}
void GLAPIENTRY FrontFace(GLenum mode) {
  RECORD(FrontFace(mode));
  if (!outside_begin()) return;
  if (mode != GL_CW && mode != GL_CCW) return set_error(GL_INVALID_ENUM);
  current->front_face = mode;
}
void GLAPIENTRY DepthFunc(GLenum func) {
  RECORD(DepthFunc(func));
  if (!outside_begin()) return;
  if (func < GL_NEVER || func > GL_ALWAYS) return set_error(GL_INVALID_ENUM);
  current->depth_func = func;
}
void GLAPIENTRY DepthMask(GLboolean flag) {
  RECORD(DepthMask(flag));
  if (!outside_begin()) return;
  current->depth_mask = flag != GL_FALSE;
}
void GLAPIENTRY ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  RECORD(ColorMask(r, g, b, a));
  if (!outside_begin()) return;
  bool* m = current->color_mask;
  m[0] = r != GL_FALSE; m[1] = g != GL_FALSE; m[2] = b != GL_FALSE; m[3] = a != GL_FALSE;
}

bool* cap_flag(Context& c, GLenum cap) {
  switch (cap) {
    case GL_DEPTH_TEST: return &c.depth_test;
    case GL_CULL_FACE: return &c.cull;
    case GL_LIGHTING: return &c.lighting;
    case GL_NORMALIZE: return &c.normalize;
    case GL_RESCALE_NORMAL: return &c.rescale_normal;
    case GL_COLOR_MATERIAL: return &c.color_material;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &c.lights[cap - GL_LIGHT0].enabled;
  return nullptr;
}

void enable(GLenum cap, bool on) {
  RECORD(enable(cap, on));
  if (!outside_begin()) return;
  Context& c = *current;
  if (bool* flag = cap_flag(c, cap)) {
    *flag = on;
    if (cap == GL_COLOR_MATERIAL) apply_color_material(c);
  } else {
    c.other_caps[cap] = on;  // recorded for glIsEnabled only
  }
}
void GLAPIENTRY Enable(GLenum cap) { enable(cap, true); }
void GLAPIENTRY Disable(GLenum cap) { enable(cap, false); }
GLboolean GLAPIENTRY IsEnabled(GLenum cap) {
  if (!outside_begin()) return GL_FALSE;
  Context& c = *current;
  if (bool* flag = cap_flag(c, cap)) return *flag ? GL_TRUE : GL_FALSE;
  auto it = c.other_caps.find(cap);
  return it != c.other_caps.end() && it->second ? GL_TRUE : GL_FALSE;
}

// --- Framebuffer ---------------------------------------------------------------

void GLAPIENTRY Clear(GLbitfield mask) {
  RECORD(Clear(mask));
  if (!outside_begin()) return;
  Context& c = *current;
  std::size_t pixels = static_cast<std::size_t>(c.width) * c.height;
  ExactImage& im = c.image;
  if (mask & GL_COLOR_BUFFER_BIT) {
    for (std::size_t p = 0; p < pixels; ++p)
      for (int k = 0; k < 4; ++k)
        if (c.color_mask[k]) im.color[4 * p + k] = im.color_alt[4 * p + k] = c.clear_color[k];
  }
  if ((mask & GL_DEPTH_BUFFER_BIT) && c.depth_bits && c.depth_mask)
  {
    std::fill(im.depth.begin(), im.depth.end(), c.clear_depth);
    std::fill(im.depth_alt.begin(), im.depth_alt.end(), c.clear_depth);
  }
  // A new frame starts for the comparison: what the clear left is the
  // background, and near ties of earlier drawing no longer matter.
  if (mask & (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)) {
    im.clear_color = im.color;
    if (c.depth_bits) im.clear_depth = im.depth;
    std::fill(im.written.begin(), im.written.end(), 0);
    std::fill(im.ambiguous.begin(), im.ambiguous.end(), 0);
    std::fill(im.undefined.begin(), im.undefined.end(), 0);
  }
  store_all(c);
}
void GLAPIENTRY ClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  RECORD(ClearColor(r, g, b, a));
  if (!outside_begin()) return;
  current->clear_color = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
}
void GLAPIENTRY ClearDepth(GLclampd d) {
  RECORD(ClearDepth(d));
  if (!outside_begin()) return;
  current->clear_depth = clamp01(d);
}
void GLAPIENTRY Flush() {
  if (outside_begin()) store_all(*current);
}
void GLAPIENTRY Finish() {
  if (outside_begin()) store_all(*current);
}
GLenum GLAPIENTRY GetError() {
  if (!current) return GL_NO_ERROR;
  GLenum e = current->error;
  current->error = GL_NO_ERROR;
  return e;
}
// glGet* for the state refgl keeps; other names leave `out` untouched.
template <typename T>
void get(GLenum pname, T* out) {
  if (!outside_begin()) return;
  Context& c = *current;
  double v[16] = {};
  int n = 1;
  bool color = false;
  auto copy = [&](const auto& src, int count) {
    for (int i = 0; i < count; ++i) v[i] = src[i];
    n = count;
  };
  switch (pname) {
    case GL_MAX_LIGHTS: v[0] = kMaxLights; break;
    case GL_MAX_VIEWPORT_DIMS: v[0] = v[1] = kMaxViewport; n = 2; break;
    case GL_LIGHT_MODEL_AMBIENT: copy(c.light_model_ambient, 4); color = true; break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: v[0] = c.local_viewer; break;
    case GL_LIGHT_MODEL_TWO_SIDE: v[0] = c.two_side; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      v[0] = c.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR;
      break;
    case GL_COLOR_MATERIAL_FACE: v[0] = c.color_material_face; break;
    case GL_COLOR_MATERIAL_PARAMETER: v[0] = c.color_material_mode; break;
    case GL_SHADE_MODEL: v[0] = c.shade_model; break;
    case GL_CULL_FACE_MODE: v[0] = c.cull_face; break;
    case GL_FRONT_FACE: v[0] = c.front_face; break;
    case GL_DEPTH_FUNC: v[0] = c.depth_func; break;
    case GL_DEPTH_WRITEMASK: v[0] = c.depth_mask; break;
    case GL_COLOR_WRITEMASK: for (int i = 0; i < 4; ++i) v[i] = c.color_mask[i]; n = 4; break;
    case GL_MATRIX_MODE: v[0] = c.matrix_mode; break;
    case GL_VIEWPORT: copy(c.viewport, 4); break;
    case GL_DEPTH_RANGE: v[0] = c.depth_near; v[1] = c.depth_far; n = 2; color = true; break;
    case GL_COLOR_CLEAR_VALUE: copy(c.clear_color, 4); color = true; break;
    case GL_DEPTH_CLEAR_VALUE: v[0] = c.clear_depth; color = true; break;
    case GL_CURRENT_COLOR: copy(c.color, 4); color = true; break;
    case GL_CURRENT_NORMAL: copy(c.normal, 3); color = true; break;
    case GL_MODELVIEW_MATRIX: copy(c.modelview.stack.back(), 16); break;
    case GL_PROJECTION_MATRIX: copy(c.projection.stack.back(), 16); break;
    case GL_MODELVIEW_STACK_DEPTH: v[0] = static_cast<double>(c.modelview.stack.size()); break;
    case GL_PROJECTION_STACK_DEPTH: v[0] = static_cast<double>(c.projection.stack.size()); break;
    default:
      if (bool* flag = cap_flag(c, pname)) {
        v[0] = *flag;
        break;
      }
      {
        char text[64];
        std::snprintf(text, sizeof text, "glGet(0x%04x)", pname);
        note_unsupported(text);  // the caller's memory is left as it was
      }
      return;
  }
  store_query(v, n, color, out);
}
void GLAPIENTRY GetBooleanv(GLenum pname, GLboolean* p) { get(pname, p); }
void GLAPIENTRY GetIntegerv(GLenum pname, GLint* p) { get(pname, p); }
void GLAPIENTRY GetFloatv(GLenum pname, GLfloat* p) { get(pname, p); }
void GLAPIENTRY GetDoublev(GLenum pname, GLdouble* p) { get(pname, p); }

const GLubyte* GLAPIENTRY GetString(GLenum name) {
  static const char* strings[] = {"refgl", "refgl double-precision reference", "1.5 refgl", ""};
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>(strings[0]);
    case GL_RENDERER: return reinterpret_cast<const GLubyte*>(strings[1]);
    case GL_VERSION: return reinterpret_cast<const GLubyte*>(strings[2]);
    case GL_EXTENSIONS: return reinterpret_cast<const GLubyte*>(strings[3]);
  }
  return nullptr;
}

// --- OSMesa ------------------------------------------------------------------

Context* as_context(OSMesaContext ctx) { return reinterpret_cast<Context*>(ctx); }

OSMesaContext GLAPIENTRY CreateContextExt(GLenum format, GLint depth_bits, GLint stencil_bits,
                                          GLint, OSMesaContext) {
  if (format != OSMESA_RGBA && format != OSMESA_BGRA && format != OSMESA_ARGB &&
      format != OSMESA_RGB)
    return nullptr;
  int depth = depth_bits <= 0 ? 0 : depth_bits <= 16 ? 16 : 24;
  return reinterpret_cast<OSMesaContext>(new Context(format, depth, std::max(0, stencil_bits)));
}

GLboolean GLAPIENTRY MakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                 GLsizei height) {
  if (!ctx) {
    current = nullptr;
    return GL_TRUE;
  }
  if (!buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1) return GL_FALSE;
  Context& c = *as_context(ctx);
  if (c.width != width || c.height != height) {
    std::size_t pixels = static_cast<std::size_t>(width) * height;
    c.width = width;
    c.height = height;
    ExactImage& im = c.image;
    im.width = width;
    im.height = height;
    im.format = c.format;
    im.depth_bits = c.depth_bits;
    im.color.assign(4 * pixels, 0.0);
    im.color_alt = im.clear_color = im.color;
    im.depth.assign(c.depth_bits ? pixels : 0, 1.0);
    im.depth_alt = im.clear_depth = im.depth;
    im.written.assign(pixels, 0);
    im.ambiguous.assign(pixels, 0);
    im.undefined.assign(pixels, 0);
  }
  c.buffer = buffer;
  if (!c.bound_once) {
    c.bound_once = true;
    c.viewport[0] = c.viewport[1] = 0;
    c.viewport[2] = width;
    c.viewport[3] = height;
  }
  current = &c;
  return GL_TRUE;
}

void GLAPIENTRY DestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  Context* c = as_context(ctx);
  last = c->image;
  last.unsupported = c->unsupported;
  if (current == c) current = nullptr;
  delete c;
}

GLboolean GLAPIENTRY GetDepthBuffer(OSMesaContext ctx, GLint* width, GLint* height,
                                    GLint* bytes_per_value, void** buffer) {
  Context* c = as_context(ctx);
  if (!c || !c->depth_bits || !c->width) {
    *width = *height = *bytes_per_value = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  *width = c->width;
  *height = c->height;
  std::size_t pixels = static_cast<std::size_t>(c->width) * c->height;
  if (c->depth_bits == 16) {
    c->depth16.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p)
      c->depth16[p] = static_cast<std::uint16_t>(std::floor(c->image.depth[p] * 65535.0 + 0.5));
    *bytes_per_value = 2;
    *buffer = c->depth16.data();
  } else {
    c->depth32.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p)
      c->depth32[p] = static_cast<std::uint32_t>(std::floor(c->image.depth[p] * 16777215.0 + 0.5));
    *bytes_per_value = 4;
    *buffer = c->depth32.data();
  }
  return GL_TRUE;
}

GLboolean GLAPIENTRY GetColorBuffer(OSMesaContext ctx, GLint* width, GLint* height,
                                    GLint* format, void** buffer) {
  Context* c = as_context(ctx);
  if (!c || !c->buffer) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  *width = c->width;
  *height = c->height;
  *format = static_cast<GLint>(c->format);
  *buffer = c->buffer;
  return GL_TRUE;
}

void GLAPIENTRY PixelStore(GLint pname, GLint value) {
  if (!current) return;
  if (pname == OSMESA_ROW_LENGTH && value >= 0) current->row_length = value;
  if (pname == OSMESA_Y_UP) current->y_up = value != 0;
}

void GLAPIENTRY OsGetIntegerv(GLint pname, GLint* value) {
  Context* c = current;
  switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; break;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; break;
    case OSMESA_FORMAT: *value = c ? static_cast<GLint>(c->format) : 0; break;
    case OSMESA_TYPE: *value = c ? GL_UNSIGNED_BYTE : 0; break;
    case OSMESA_ROW_LENGTH: *value = c ? c->row_length : 0; break;
    case OSMESA_Y_UP: *value = c ? c->y_up : 0; break;
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = kMaxViewport; break;
    case OSMESA_DEPTH_BITS: *value = c ? c->depth_bits : 0; break;
    case OSMESA_STENCIL_BITS: *value = c ? c->stencil_bits : 0; break;
    default: break;
  }
}

OSMesaContext GLAPIENTRY GetCurrentContext() { return reinterpret_cast<OSMesaContext>(current); }

// --- Display lists (5.4) -------------------------------------------------------

constexpr int kMaxListNesting = 64;

GLuint GLAPIENTRY GenLists(GLsizei range) {
  if (!outside_begin()) return 0;
  if (range < 0) {
    set_error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  Context& c = *current;
  // The first of `range` consecutive unused names.
  for (GLuint first = 1;; ++first) {
    bool free = true;
    for (GLuint k = 0; k < static_cast<GLuint>(range) && free; ++k) free = !c.lists.count(first + k);
    if (free) {
      for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) c.lists[first + k];  // reserved, empty
      return first;
    }
  }
}

void GLAPIENTRY DeleteLists(GLuint list, GLsizei range) {
  if (!outside_begin()) return;
  if (range < 0) return set_error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < range; ++k) current->lists.erase(list + k);
}

GLboolean GLAPIENTRY IsList(GLuint list) {
  if (!outside_begin()) return GL_FALSE;
  return current->lists.count(list) ? GL_TRUE : GL_FALSE;
}

void GLAPIENTRY NewList(GLuint list, GLenum mode) {
  if (!outside_begin()) return;
  Context& c = *current;
  if (list == 0) return set_error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return set_error(GL_INVALID_ENUM);
  if (c.compiling) return set_error(GL_INVALID_OPERATION);
  c.compiling = list;
  c.list_mode = mode;
  c.building.clear();
}

void GLAPIENTRY EndList() {
  if (!outside_begin()) return;
  Context& c = *current;
  if (!c.compiling) return set_error(GL_INVALID_OPERATION);
  c.lists[c.compiling] = std::move(c.building);  // replaces the old list now
  c.building.clear();
  c.compiling = 0;
}

void GLAPIENTRY CallList(GLuint list) {
  RECORD(CallList(list));
  if (!current) return;
  Context& c = *current;
  auto it = c.lists.find(list);
  if (it == c.lists.end() || c.executing >= kMaxListNesting) return;
  // A copy: the list may be redefined while it runs.
  std::vector<std::function<void()>> commands = it->second;
  ++c.executing;
  for (const auto& command : commands) command();
  --c.executing;
}

void GLAPIENTRY CallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  if (!current) return;
  if (n < 0) return set_error(GL_INVALID_VALUE);
  std::vector<GLuint> names;
  const auto* bytes = static_cast<const unsigned char*>(lists);
  for (GLsizei k = 0; k < n; ++k) {
    GLuint name;
    switch (type) {
      case GL_BYTE: name = static_cast<GLuint>(static_cast<const GLbyte*>(lists)[k]); break;
      case GL_UNSIGNED_BYTE: name = bytes[k]; break;
      case GL_SHORT: name = static_cast<GLuint>(static_cast<const GLshort*>(lists)[k]); break;
      case GL_UNSIGNED_SHORT: name = static_cast<const GLushort*>(lists)[k]; break;
      case GL_INT: name = static_cast<GLuint>(static_cast<const GLint*>(lists)[k]); break;
      case GL_UNSIGNED_INT: name = static_cast<const GLuint*>(lists)[k]; break;
      case GL_FLOAT: name = static_cast<GLuint>(static_cast<const GLfloat*>(lists)[k]); break;
      case GL_2_BYTES: name = bytes[2 * k] * 256u + bytes[2 * k + 1]; break;
      case GL_3_BYTES: name = (bytes[3 * k] * 256u + bytes[3 * k + 1]) * 256u + bytes[3 * k + 2]; break;
      case GL_4_BYTES:
        name = ((bytes[4 * k] * 256u + bytes[4 * k + 1]) * 256u + bytes[4 * k + 2]) * 256u +
               bytes[4 * k + 3];
        break;
      default: return set_error(GL_INVALID_ENUM);
    }
    names.push_back(name);
  }
  // Compiled with its names; the list base applies when it runs.
  auto run = [names] {
    for (GLuint name : names) CallList(current->list_base + name);
  };
  if (record(run)) return;
  run();
}

void GLAPIENTRY ListBase(GLuint base) {
  RECORD(ListBase(base));
  if (outside_begin()) current->list_base = base;
}

// Entry points refgl does not implement that cannot change the image.
bool harmless_entry(const char* name) {
  static const char* const names[] = {
      "Hint", "PixelStorei", "PixelStoref", "ReadPixels", "GetPointerv", "TexCoordPointer",
      "EdgeFlagPointer", "IndexPointer", "ClearStencil"};
  for (const char* n : names)
    if (std::strcmp(n, name) == 0) return true;
  return std::strncmp(name, "Get", 3) == 0 || std::strncmp(name, "Is", 2) == 0;
}

void unimplemented(const char* name) {
  if (!harmless_entry(name)) note_unsupported(std::string("gl") + name);
}

// One stub per entry point: does nothing (returns zero) and notes the call
// when it could have changed the image.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define FGL_ENTRY(ret, name, params, args) \
  ret GLAPIENTRY stub_##name params {      \
    unimplemented(#name);                  \
    return static_cast<ret>(0);            \
  }
#include <GL/fixedgl_entrypoints.h>
#undef FGL_ENTRY
#pragma GCC diagnostic pop

}  // namespace

void fill_dispatch(GLDispatch& gl) {
  // Everything first a no-op, then what the reference implements.
#define FGL_ENTRY(ret, name, params, args) gl.name = &stub_##name;
#include <GL/fixedgl_entrypoints.h>
#undef FGL_ENTRY
#define REF(name) gl.name = &name;
  REF(Begin) REF(End)
  REF(Vertex2s) REF(Vertex2sv) REF(Vertex2i) REF(Vertex2iv) REF(Vertex2f) REF(Vertex2fv)
  REF(Vertex2d) REF(Vertex2dv) REF(Vertex3s) REF(Vertex3sv) REF(Vertex3i) REF(Vertex3iv)
  REF(Vertex3f) REF(Vertex3fv) REF(Vertex3d) REF(Vertex3dv) REF(Vertex4s) REF(Vertex4sv)
  REF(Vertex4i) REF(Vertex4iv) REF(Vertex4f) REF(Vertex4fv) REF(Vertex4d) REF(Vertex4dv)
  REF(Color3b) REF(Color3bv) REF(Color3s) REF(Color3sv) REF(Color3i) REF(Color3iv)
  REF(Color3f) REF(Color3fv) REF(Color3d) REF(Color3dv) REF(Color3ub) REF(Color3ubv)
  REF(Color3us) REF(Color3usv) REF(Color3ui) REF(Color3uiv)
  REF(Color4b) REF(Color4bv) REF(Color4s) REF(Color4sv) REF(Color4i) REF(Color4iv)
  REF(Color4f) REF(Color4fv) REF(Color4d) REF(Color4dv) REF(Color4ub) REF(Color4ubv)
  REF(Color4us) REF(Color4usv) REF(Color4ui) REF(Color4uiv)
  REF(Normal3b) REF(Normal3bv) REF(Normal3s) REF(Normal3sv) REF(Normal3i) REF(Normal3iv)
  REF(Normal3f) REF(Normal3fv) REF(Normal3d) REF(Normal3dv)
  REF(Lightf) REF(Lighti) REF(Lightfv) REF(Lightiv) REF(GetLightfv) REF(GetLightiv)
  REF(LightModelf) REF(LightModeli) REF(LightModelfv) REF(LightModeliv)
  REF(Materialf) REF(Materiali) REF(Materialfv) REF(Materialiv)
  REF(GetMaterialfv) REF(GetMaterialiv) REF(ColorMaterial)
  REF(MatrixMode) REF(LoadIdentity) REF(LoadMatrixf) REF(MultMatrixf)
  REF(LoadTransposeMatrixf) REF(MultTransposeMatrixf) REF(LoadMatrixd) REF(MultMatrixd)
  REF(LoadTransposeMatrixd) REF(MultTransposeMatrixd) REF(PushMatrix) REF(PopMatrix)
  REF(Rotatef) REF(Translatef) REF(Scalef) REF(Rotated) REF(Translated) REF(Scaled)
  REF(Frustum) REF(Ortho) REF(Viewport) REF(DepthRange)
  REF(ShadeModel) REF(CullFace) REF(FrontFace) REF(DepthFunc) REF(DepthMask) REF(ColorMask)
  REF(Enable) REF(Disable) REF(IsEnabled)
  REF(Clear) REF(ClearColor) REF(ClearDepth) REF(Flush) REF(Finish)
  REF(VertexPointer) REF(NormalPointer) REF(ColorPointer) REF(EnableClientState)
  REF(DisableClientState) REF(ArrayElement) REF(DrawArrays) REF(DrawElements) REF(GenBuffers)
  REF(BindBuffer)
  REF(DrawRangeElements)
  REF(GenLists) REF(DeleteLists) REF(IsList) REF(NewList) REF(EndList) REF(CallList)
  REF(CallLists) REF(ListBase)
  REF(GetError) REF(GetString) REF(GetBooleanv) REF(GetIntegerv) REF(GetFloatv) REF(GetDoublev)
#undef REF
  gl.OSMesaCreateContextExt = &CreateContextExt;
  gl.OSMesaMakeCurrent = &MakeCurrent;
  gl.OSMesaDestroyContext = &DestroyContext;
  gl.OSMesaGetDepthBuffer = &GetDepthBuffer;
  gl.OSMesaGetColorBuffer = &GetColorBuffer;
  gl.OSMesaPixelStore = &PixelStore;
  gl.OSMesaGetIntegerv = &OsGetIntegerv;
  gl.OSMesaGetCurrentContext = &GetCurrentContext;
  gl.path = "refgl (double-precision reference)";
}

const ExactImage& last_image() { return last; }

}  // namespace refgl
