// GL 1.4 depth textures (ARB_depth_texture, ARB_shadow): each compare
// function with nearest and linear filtering, each GL_DEPTH_TEXTURE_MODE with
// and without the compare, every depth format from several client types,
// r projected by q, 1D shadow textures (t is the comparator), mipmaps, the
// border, hostile r, and a shadow map made by glCopyTexImage from the depth
// buffer and sampled with eye-linear texgen and the texture matrix.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace {

using namespace scene;

constexpr GLenum kDepthTextureMode = 0x884B, kCompareMode = 0x884C, kCompareFunc = 0x884D;
constexpr GLenum kCompareRToTexture = 0x884E;
constexpr GLint kDepth16 = 0x81A5, kDepth24 = 0x81A6, kDepth32 = 0x81A7;
constexpr GLint kDepth32F = 0x8CAC, kDepth24Stencil8 = 0x88F0;
constexpr GLenum kClampToBorder = 0x812D;

// A w x h depth image in [0, 1]: a diagonal ramp with rings, so that every
// comparison meets values above and below the comparator.
std::vector<float> depth_image(int w, int h) {
  std::vector<float> d(size_t(w) * size_t(h));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float u = (float(i) + 0.5f) / float(w), v = (float(j) + 0.5f) / float(h);
      const float ring = 0.15f * std::sin(9.0f * std::sqrt(u * u + v * v));
      const float z = 0.5f * (u + v) + ring;
      d[size_t(j) * size_t(w) + size_t(i)] = z < 0.0f ? 0.0f : (z > 1.0f ? 1.0f : z);
    }
  return d;
}

// Uploads the image as `type` data (floats, or unsigned integers scaled to
// the type's range).
void upload_depth(const GLDispatch& gl, GLenum target, int level, GLint internal_format, int w,
                  int h, GLenum type) {
  const std::vector<float> d = depth_image(w, h);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  auto image = [&](const void* p) {
    if (target == GL_TEXTURE_1D)
      gl.TexImage1D(target, level, internal_format, w, 0, GL_DEPTH_COMPONENT, type, p);
    else
      gl.TexImage2D(target, level, internal_format, w, h, 0, GL_DEPTH_COMPONENT, type, p);
  };
  if (type == GL_UNSIGNED_SHORT) {
    std::vector<uint16_t> u(d.size());
    for (size_t i = 0; i < d.size(); ++i) u[i] = uint16_t(d[i] * 65535.0f);
    image(u.data());
  } else if (type == GL_UNSIGNED_INT) {
    std::vector<uint32_t> u(d.size());
    for (size_t i = 0; i < d.size(); ++i) u[i] = uint32_t(double(d[i]) * 4294967295.0);
    image(u.data());
  } else if (type == GL_UNSIGNED_BYTE) {
    std::vector<uint8_t> u(d.size());
    for (size_t i = 0; i < d.size(); ++i) u[i] = uint8_t(d[i] * 255.0f);
    image(u.data());
  } else if (type == GL_SHORT) {
    std::vector<int16_t> u(d.size());
    for (size_t i = 0; i < d.size(); ++i) u[i] = int16_t(d[i] * 40000.0f - 4000.0f);  // some < 0
    image(u.data());
  } else {
    image(d.data());
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void set_depth_sampler(const GLDispatch& gl, GLenum target, GLenum filter, GLenum wrap,
                       GLenum compare_func, bool compare, GLenum mode) {
  gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GLint(filter));
  gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GLint(filter == GL_NEAREST ? GL_NEAREST : GL_LINEAR));
  gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GLint(wrap));
  gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GLint(wrap));
  gl.TexParameteri(target, kCompareMode, compare ? GLint(kCompareRToTexture) : GL_NONE);
  gl.TexParameteri(target, kCompareFunc, GLint(compare_func));
  gl.TexParameteri(target, kDepthTextureMode, GLint(mode));
  const float border[4] = {0.6f, 0.2f, 0.9f, 0.4f};
  gl.TexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
}

// A rotated quad, magnifying the texture, with r running from r0 to r1 and
// q per vertex (projective when not 1).
void compare_quad(const GLDispatch& gl, float r0, float r1, const float (&q)[4]) {
  gl.Rotatef(17.0f, 0.0f, 0.0f, 1.0f);
  gl.Begin(GL_QUADS);
  const float s[4] = {-0.1f, 1.1f, 1.1f, -0.1f}, t[4] = {-0.1f, -0.1f, 1.1f, 1.1f};
  const float x[4] = {-0.8f, 0.8f, 0.8f, -0.8f}, y[4] = {-0.8f, -0.8f, 0.8f, 0.8f};
  const float r[4] = {r0, 0.5f * (r0 + r1), r1, 0.3f * r0 + 0.7f * r1};
  for (int i = 0; i < 4; ++i) {
    gl.Color4f(1.0f, 0.8f + 0.05f * float(i), 0.7f, 0.9f);
    gl.TexCoord4f(s[i] * q[i], t[i] * q[i], r[i] * q[i], q[i]);
    gl.Vertex3f(x[i], y[i], -0.5f + 0.2f * float(i));
  }
  gl.End();
}

struct CompareCase {
  const char* name;
  GLint internal_format;
  GLenum type;
  GLenum filter, wrap, func;
  bool compare;
  GLenum mode, env;
  float r0, r1;
  bool projective;
  int w = 16, h = 12;
};

constexpr GLenum N = GL_NEAREST, L = GL_LINEAR, E = GL_CLAMP_TO_EDGE, R = GL_REPEAT;
constexpr GLenum kLum = GL_LUMINANCE, kInt = GL_INTENSITY, kAlpha = GL_ALPHA, kRed = GL_RED;
constexpr GLenum F = GL_FLOAT;

const CompareCase kCases[] = {
    {"depthtex_never_nearest", kDepth24, F, N, E, GL_NEVER, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_less_nearest", kDepth24, F, N, E, GL_LESS, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_equal_nearest", GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, N, E, GL_EQUAL, true, kLum, GL_MODULATE, 0.0f, 1.0f, false, 4, 4},
    {"depthtex_lequal_nearest", kDepth24, F, N, E, GL_LEQUAL, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_greater_nearest", kDepth24, F, N, E, GL_GREATER, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_notequal_nearest", kDepth16, GL_UNSIGNED_SHORT, N, E, GL_NOTEQUAL, true, kLum, GL_MODULATE, 0.0f, 1.0f, false},
    {"depthtex_gequal_nearest", kDepth24, F, N, E, GL_GEQUAL, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_always_nearest", kDepth24, F, N, E, GL_ALWAYS, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_never_linear", kDepth24, F, L, E, GL_NEVER, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_less_linear", kDepth24, F, L, E, GL_LESS, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_equal_linear", GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, L, E, GL_EQUAL, true, kLum, GL_MODULATE, 0.0f, 1.0f, false, 4, 4},
    {"depthtex_lequal_linear", kDepth24, F, L, E, GL_LEQUAL, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_greater_linear", kDepth24, F, L, R, GL_GREATER, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_notequal_linear", kDepth16, GL_UNSIGNED_SHORT, L, E, GL_NOTEQUAL, true, kLum, GL_MODULATE, 0.0f, 1.0f, false},
    {"depthtex_gequal_linear", kDepth24, F, L, E, GL_GEQUAL, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    {"depthtex_always_linear", kDepth24, F, L, E, GL_ALWAYS, true, kLum, GL_MODULATE, -0.1f, 1.1f, false},
    // GL_DEPTH_TEXTURE_MODE with and without the compare, under several
    // environments (blending shows alpha).
    {"depthtex_mode_luminance", kDepth24, F, L, E, GL_LEQUAL, false, kLum, GL_MODULATE, 0.0f, 1.0f, false},
    {"depthtex_mode_intensity", kDepth24, F, L, E, GL_LEQUAL, false, kInt, GL_BLEND, 0.0f, 1.0f, false},
    {"depthtex_mode_alpha", kDepth24, F, L, E, GL_LEQUAL, false, kAlpha, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_mode_red", kDepth24, F, L, E, GL_LEQUAL, false, kRed, GL_MODULATE, 0.0f, 1.0f, false},
    {"depthtex_mode_luminance_compare", kDepth24, F, L, E, GL_LEQUAL, true, kLum, GL_DECAL, 0.0f, 1.0f, false},
    {"depthtex_mode_intensity_compare", kDepth24, F, L, E, GL_LEQUAL, true, kInt, GL_ADD, 0.0f, 1.0f, false},
    {"depthtex_mode_alpha_compare", kDepth24, F, N, E, GL_GEQUAL, true, kAlpha, GL_MODULATE, 0.0f, 1.0f, false},
    {"depthtex_mode_red_compare", kDepth24, F, L, E, GL_LESS, true, kRed, GL_REPLACE, 0.0f, 1.0f, false},
    // Formats and client types.
    {"depthtex_format_16_float", kDepth16, F, L, E, GL_LEQUAL, false, kLum, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_format_16_uint", kDepth16, GL_UNSIGNED_INT, L, E, GL_LEQUAL, true, kLum, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_format_24_ushort", kDepth24, GL_UNSIGNED_SHORT, L, E, GL_LEQUAL, false, kLum, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_format_24_short", kDepth24, GL_SHORT, N, E, GL_LEQUAL, false, kLum, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_format_32_uint", kDepth32, GL_UNSIGNED_INT, L, E, GL_LEQUAL, false, kLum, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_format_32_compare", kDepth32, F, L, E, GL_GREATER, true, kLum, GL_REPLACE, -0.2f, 1.2f, false},
    {"depthtex_format_32f", kDepth32F, F, L, E, GL_LEQUAL, false, kLum, GL_REPLACE, 0.0f, 1.0f, false},
    {"depthtex_format_32f_compare", kDepth32F, F, L, E, GL_LEQUAL, true, kLum, GL_REPLACE, -0.2f, 1.2f, false},
    {"depthtex_format_24s8_compare", kDepth24Stencil8, GL_UNSIGNED_INT, L, E, GL_LESS, true, kInt, GL_REPLACE, 0.0f, 1.0f, false},
    // Projective r: the comparator is r/q.
    {"depthtex_projective_nearest", kDepth24, F, N, E, GL_LEQUAL, true, kLum, GL_MODULATE, -0.1f, 1.1f, true},
    {"depthtex_projective_linear", kDepth24, F, L, R, GL_GEQUAL, true, kLum, GL_MODULATE, -0.1f, 1.1f, true},
    // The border colour's red is the texel outside the image.
    {"depthtex_border_linear", kDepth24, F, L, kClampToBorder, GL_LEQUAL, true, kLum, GL_MODULATE, 0.0f, 1.0f, false},
    {"depthtex_clamp_linear", kDepth24, F, L, GL_CLAMP, GL_GEQUAL, false, kLum, GL_MODULATE, 0.0f, 1.0f, false},
};

void begin(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.25f, 0.1f, 0.35f, 1.0f);
}

void end(const GLDispatch& gl, GLenum target) {
  gl.Disable(target);
  gl.Disable(GL_BLEND);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(target, 0);
}

void draw_case(const GLDispatch& gl, int w, int h, const CompareCase& c) {
  begin(gl, w, h);
  gl.BindTexture(GL_TEXTURE_2D, 1);
  upload_depth(gl, GL_TEXTURE_2D, 0, c.internal_format, c.w, c.h, c.type);
  set_depth_sampler(gl, GL_TEXTURE_2D, c.filter, c.wrap, c.func, c.compare, c.mode);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(c.env));
  const float env_color[4] = {0.2f, 0.7f, 0.4f, 0.6f};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.Enable(GL_TEXTURE_2D);
  const float flat[4] = {1.0f, 1.0f, 1.0f, 1.0f}, proj[4] = {1.0f, 2.5f, 0.6f, 1.7f};
  compare_quad(gl, c.r0, c.r1, c.projective ? proj : flat);
  end(gl, GL_TEXTURE_2D);
}

// A 1D shadow texture: the comparator is t (ff_fragment_shader's coordinate
// after s), r is ignored.
void draw_1d(const GLDispatch& gl, int w, int h, GLenum filter) {
  begin(gl, w, h);
  gl.BindTexture(GL_TEXTURE_1D, 2);
  upload_depth(gl, GL_TEXTURE_1D, 0, kDepth24, 16, 1, GL_FLOAT);
  set_depth_sampler(gl, GL_TEXTURE_1D, filter, GL_CLAMP_TO_EDGE, GL_LEQUAL, true, GL_LUMINANCE);
  gl.Enable(GL_TEXTURE_1D);
  gl.Begin(GL_QUADS);
  gl.Color3f(1.0f, 0.9f, 0.8f);
  gl.TexCoord3f(0.0f, -0.1f, 0.9f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.TexCoord3f(1.0f, -0.1f, 0.9f);
  gl.Vertex2f(0.9f, -0.9f);
  gl.TexCoord3f(1.0f, 1.1f, 0.1f);
  gl.Vertex2f(0.9f, 0.9f);
  gl.TexCoord3f(0.0f, 1.1f, 0.1f);
  gl.Vertex2f(-0.9f, 0.9f);
  gl.End();
  end(gl, GL_TEXTURE_1D);
}

// Depth mipmaps (each level its own image), minified on a receding floor,
// compared per level then blended.
void draw_mipmaps(const GLDispatch& gl, int w, int h, GLenum min_filter, bool compare) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 50.0);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  gl.BindTexture(GL_TEXTURE_2D, 3);
  for (int level = 0, size = 32; size >= 1; ++level, size /= 2)
    upload_depth(gl, GL_TEXTURE_2D, level, kDepth24, size, size, GL_FLOAT);
  set_depth_sampler(gl, GL_TEXTURE_2D, min_filter, GL_REPEAT, GL_LEQUAL, compare, GL_LUMINANCE);
  gl.Enable(GL_TEXTURE_2D);
  gl.Begin(GL_QUADS);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.TexCoord3f(0.0f, 0.0f, 0.2f);
  gl.Vertex3f(-2.0f, -1.0f, -1.2f);
  gl.TexCoord3f(4.0f, 0.0f, 0.2f);
  gl.Vertex3f(2.0f, -1.0f, -1.2f);
  gl.TexCoord3f(4.0f, 16.0f, 0.8f);
  gl.Vertex3f(2.0f, -1.0f, -40.0f);
  gl.TexCoord3f(0.0f, 16.0f, 0.8f);
  gl.Vertex3f(-2.0f, -1.0f, -40.0f);
  gl.End();
  end(gl, GL_TEXTURE_2D);
}

// NaN, infinite and huge r and q: the comparator's clamp sends NaN to 1.
void draw_hostile(const GLDispatch& gl, int w, int h) {
  begin(gl, w, h);
  gl.BindTexture(GL_TEXTURE_2D, 4);
  upload_depth(gl, GL_TEXTURE_2D, 0, kDepth16, 8, 8, GL_FLOAT);
  set_depth_sampler(gl, GL_TEXTURE_2D, GL_LINEAR, GL_REPEAT, GL_LESS, true, GL_INTENSITY);
  gl.Enable(GL_TEXTURE_2D);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float rs[4] = {nan, inf, -inf, 1e30f};
  for (int i = 0; i < 4; ++i) {
    const float x = -0.9f + 0.45f * float(i);
    gl.Begin(GL_TRIANGLES);
    gl.Color3f(1.0f, 0.5f, 0.25f);
    gl.TexCoord3f(0.0f, 0.0f, rs[i]);
    gl.Vertex2f(x, -0.9f);
    gl.TexCoord3f(1.0f, 0.0f, 0.5f);
    gl.Vertex2f(x + 0.4f, -0.9f);
    gl.TexCoord4f(0.5f, 1.0f, rs[(i + 1) % 4], i == 3 ? 0.0f : 1.0f);
    gl.Vertex2f(x + 0.2f, 0.9f);
    gl.End();
  }
  end(gl, GL_TEXTURE_2D);
}

// The casting scene of the shadow map: two boxes over a floor, seen from
// the light.
void caster_geometry(const GLDispatch& gl) {
  gl.Begin(GL_QUADS);
  gl.Color3f(0.8f, 0.8f, 0.7f);
  gl.Vertex3f(-3.0f, -1.0f, 3.0f);
  gl.Vertex3f(3.0f, -1.0f, 3.0f);
  gl.Vertex3f(3.0f, -1.0f, -3.0f);
  gl.Vertex3f(-3.0f, -1.0f, -3.0f);
  for (int b = 0; b < 2; ++b) {
    const float cx = b ? 0.8f : -0.7f, cz = b ? -0.5f : 0.6f, top = b ? 0.2f : -0.3f;
    gl.Color3f(0.3f + 0.4f * float(b), 0.5f, 0.9f - 0.5f * float(b));
    gl.Vertex3f(cx - 0.4f, top, cz + 0.4f);
    gl.Vertex3f(cx + 0.4f, top, cz + 0.4f);
    gl.Vertex3f(cx + 0.4f, top, cz - 0.4f);
    gl.Vertex3f(cx - 0.4f, top, cz - 0.4f);
    gl.Vertex3f(cx - 0.4f, -1.0f, cz + 0.4f);
    gl.Vertex3f(cx + 0.4f, -1.0f, cz + 0.4f);
    gl.Vertex3f(cx + 0.4f, top, cz + 0.4f);
    gl.Vertex3f(cx - 0.4f, top, cz + 0.4f);
  }
  gl.End();
}

void light_view(const GLDispatch& gl) {
  gl.Translatef(0.0f, 0.0f, -6.0f);
  gl.Rotatef(60.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(25.0f, 0.0f, 1.0f, 0.0f);
}

// The classic two-pass shadow map: the scene's depth from the light, copied
// by glCopyTexImage2D (a sub-region again by glCopyTexSubImage2D), then the
// scene from the eye with eye-linear texgen (identity planes) and the
// texture matrix bias * light projection * light view * eye view inverse.
void draw_shadow_map(const GLDispatch& gl, int w, int h, GLint internal_format, GLenum filter) {
  setup_frustum(gl, w, h, 0.6, 0.6, 2.0, 20.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.PolygonOffset(2.0f, 4.0f);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  light_view(gl);
  caster_geometry(gl);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.BindTexture(GL_TEXTURE_2D, 5);
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, internal_format, 0, 0, w, h, 0);
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 6, 4, 6, w / 2, h / 3);
  set_depth_sampler(gl, GL_TEXTURE_2D, filter, GL_CLAMP_TO_EDGE, GL_LEQUAL, true, GL_LUMINANCE);

  clear_all(gl, 0.1f, 0.1f, 0.2f, 1.0f);
  const float planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  for (int i = 0; i < 4; ++i) {  // eye planes under the identity modelview
    gl.TexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    gl.TexGenfv(coords[i], GL_EYE_PLANE, planes[i]);
  }
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  gl.Enable(GL_TEXTURE_GEN_R);
  gl.Enable(GL_TEXTURE_GEN_Q);
  // The eye looks from lower and from the other side; the texture matrix
  // takes its eye coordinates back to the world (the eye view's inverse),
  // into the light's clip space and [0, 1].
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.Translatef(0.5f, 0.5f, 0.5f);
  gl.Scalef(0.5f, 0.5f, 0.5f);
  gl.Frustum(-0.6, 0.6, -0.6, 0.6, 2.0, 20.0);
  light_view(gl);
  gl.Rotatef(30.0f, 0.0f, 1.0f, 0.0f);
  gl.Rotatef(-35.0f, 1.0f, 0.0f, 0.0f);
  gl.Translatef(0.0f, 0.0f, 6.0f);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Translatef(0.0f, 0.0f, -6.0f);
  gl.Rotatef(35.0f, 1.0f, 0.0f, 0.0f);
  gl.Rotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.Enable(GL_TEXTURE_2D);
  caster_geometry(gl);
  gl.Disable(GL_TEXTURE_GEN_S);
  gl.Disable(GL_TEXTURE_GEN_T);
  gl.Disable(GL_TEXTURE_GEN_R);
  gl.Disable(GL_TEXTURE_GEN_Q);
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.Disable(GL_DEPTH_TEST);
  end(gl, GL_TEXTURE_2D);
}

// A depth texture on unit 1 (compared, as luminance) modulating unit 0's
// colour texture, and the reverse: the depth sampler is per unit.
void draw_second_unit(const GLDispatch& gl, int w, int h, bool depth_first) {
  begin(gl, w, h);
  const GLenum colour_unit = depth_first ? GL_TEXTURE1 : GL_TEXTURE0;
  const GLenum depth_unit = depth_first ? GL_TEXTURE0 : GL_TEXTURE1;
  gl.ActiveTexture(colour_unit);
  gl.BindTexture(GL_TEXTURE_2D, 6);
  std::vector<uint8_t> checker(8 * 8 * 4);
  for (size_t i = 0; i < checker.size(); ++i) checker[i] = uint8_t((i * 41 + (i / 32) * 97) & 0xff);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.Enable(GL_TEXTURE_2D);
  gl.ActiveTexture(depth_unit);
  gl.BindTexture(GL_TEXTURE_2D, 7);
  upload_depth(gl, GL_TEXTURE_2D, 0, kDepth24, 16, 12, GL_FLOAT);
  set_depth_sampler(gl, GL_TEXTURE_2D, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_LEQUAL, true, GL_LUMINANCE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.Enable(GL_TEXTURE_2D);
  gl.Begin(GL_QUADS);
  const float x[4] = {-0.9f, 0.9f, 0.9f, -0.9f}, y[4] = {-0.9f, -0.9f, 0.9f, 0.9f};
  const float s[4] = {0.0f, 1.0f, 1.0f, 0.0f}, t[4] = {0.0f, 0.0f, 1.0f, 1.0f};
  for (int i = 0; i < 4; ++i) {
    gl.Color3f(1.0f, 0.9f, 0.8f);
    gl.MultiTexCoord2f(colour_unit, 2.0f * s[i], 2.0f * t[i]);
    gl.MultiTexCoord4f(depth_unit, s[i] * 1.3f, t[i] * 1.3f, (0.2f + 0.2f * float(i)) * 1.3f, 1.3f);
    gl.Vertex2f(x[i], y[i]);
  }
  gl.End();
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.ActiveTexture(colour_unit);
  gl.Disable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace

void add_depth_texture_scenes(std::vector<Scene>& scenes) {
  for (const CompareCase& c : kCases)
    scenes.push_back(make(c.name, 64, 64, [c](const GLDispatch& gl, int w, int h) {
      draw_case(gl, w, h, c);
    }));
  scenes.push_back(make("depthtex_1d_nearest", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_1d(gl, w, h, GL_NEAREST);
  }));
  scenes.push_back(make("depthtex_1d_linear", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_1d(gl, w, h, GL_LINEAR);
  }));
  scenes.push_back(make("depthtex_mip_linear_linear", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_mipmaps(gl, w, h, GL_LINEAR_MIPMAP_LINEAR, true);
  }));
  scenes.push_back(make("depthtex_mip_nearest_nearest", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_mipmaps(gl, w, h, GL_NEAREST_MIPMAP_NEAREST, true);
  }));
  scenes.push_back(make("depthtex_mip_no_compare", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_mipmaps(gl, w, h, GL_LINEAR_MIPMAP_LINEAR, false);
  }));
  scenes.push_back(make("depthtex_hostile_r", 64, 64, draw_hostile));
  scenes.push_back(make("depthtex_unit1_shadow", 64, 64, [](const GLDispatch& gl, int w, int h) {
    draw_second_unit(gl, w, h, false);
  }));
  scenes.push_back(make("depthtex_unit0_shadow_unit1_colour", 64, 64,
                        [](const GLDispatch& gl, int w, int h) { draw_second_unit(gl, w, h, true); }));
  const struct {
    const char* name;
    GLint format;
    GLenum filter;
    int depth_bits;
  } maps[] = {
      {"depthtex_shadow_map_nearest", GL_DEPTH_COMPONENT, GL_NEAREST, 24},
      {"depthtex_shadow_map_linear", kDepth24, GL_LINEAR, 24},
      {"depthtex_shadow_map_16_from_24", kDepth16, GL_LINEAR, 24},
      {"depthtex_shadow_map_z16_buffer", kDepth16, GL_LINEAR, 16},
      {"depthtex_shadow_map_32f", kDepth32F, GL_LINEAR, 24},
  };
  for (const auto& m : maps) {
    Scene s = make(m.name, 64, 64, [m](const GLDispatch& gl, int w, int h) {
      draw_shadow_map(gl, w, h, m.format, m.filter);
    });
    s.depth_bits = m.depth_bits;
    if (m.depth_bits == 16) s.stencil_bits = 0;
    scenes.push_back(s);
  }
}
