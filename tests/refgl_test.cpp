// Self-checks of refgl, the double-precision reference behind the conformance
// runner's --exact-reference: a few pixels whose exact value follows from the
// GL 1.x equations by hand (lighting, perspective-correct interpolation,
// depth range, tie rule, provoking vertices). Independent of FixedGL and Mesa.
#include "reference/refgl.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace {

constexpr int kSize = 16;

// Renders `draw` into a fresh kSize x kSize context and returns the exact image.
const refgl::ExactImage& render(const std::function<void(const GLDispatch&)>& draw) {
  static GLDispatch gl;
  if (!gl.Begin) refgl::fill_dispatch(gl);
  std::vector<unsigned char> buffer(kSize * kSize * 4);
  OSMesaContext ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  EXPECT_TRUE(gl.OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw(gl);
  gl.Finish();
  gl.OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  gl.OSMesaDestroyContext(ctx);
  return refgl::last_image();
}

const double* pixel(const refgl::ExactImage& im, int x, int y) {
  return &im.color[4 * (static_cast<std::size_t>(y) * im.width + x)];
}

// Window coordinates as object coordinates: x.5 is a pixel centre.
void window_ortho(const GLDispatch& gl) {
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, kSize, 0, kSize, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

long written(const refgl::ExactImage& im) {
  long n = 0;
  for (auto w : im.written) n += w;
  return n;
}

TEST(Refgl, DirectionalLightWithSpecular) {
  // Normal (0,0,1), light direction (0,1,1)/sqrt2, infinite viewer: n.L =
  // 1/sqrt2 and the half vector is 22.5 degrees off the normal.
  const auto& im = render([](const GLDispatch& gl) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    const GLfloat pos[4] = {0, 1, 1, 0};
    gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
    const GLfloat diffuse[4] = {0.8f, 0.6f, 0.4f, 0.9f}, specular[4] = {0.5f, 0.5f, 0.5f, 1};
    gl.Materialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    gl.Materialfv(GL_FRONT, GL_SPECULAR, specular);
    gl.Materialf(GL_FRONT, GL_SHININESS, 10);
    gl.Normal3f(0, 0, 1);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex2f(-1, -1);
    gl.Vertex2f(3, -1);
    gl.Vertex2f(-1, 3);
    gl.End();
  });
  const double n_dot_l = 1.0 / std::sqrt(2.0);
  const double spec = 0.5 * std::pow(std::cos(M_PI / 8), 10.0);
  const double ambient = 0.2 * 0.2;  // model ambient times material ambient
  const double* c = pixel(im, 8, 8);
  EXPECT_NEAR(c[0], ambient + n_dot_l * double(0.8f) + spec, 1e-12);
  EXPECT_NEAR(c[1], ambient + n_dot_l * double(0.6f) + spec, 1e-12);
  EXPECT_NEAR(c[2], ambient + n_dot_l * double(0.4f) + spec, 1e-12);
  EXPECT_NEAR(c[3], double(0.9f), 1e-12);
}

TEST(Refgl, AttenuatedSpotAtAVertexCentre) {
  // The vertex lies on pixel (8, 8)'s centre, so the pixel takes its colour.
  // Light at (8.5, 10.5, 2): VP = (0, 2, 2), distance 2 sqrt2; spot towards
  // -z, cutoff 60, exponent 2: (cos 45)^2 = 1/2.
  const auto& im = render([](const GLDispatch& gl) {
    window_ortho(gl);
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    const GLfloat pos[4] = {8.5f, 10.5f, 2, 1}, dir[3] = {0, 0, -1};
    const GLfloat amb[4] = {0.1f, 0.1f, 0.1f, 1}, zero[4] = {0, 0, 0, 1};
    gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
    gl.Lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60);
    gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2);
    gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
    gl.Lightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25f);
    gl.Lightfv(GL_LIGHT0, GL_AMBIENT, amb);
    gl.Lightfv(GL_LIGHT0, GL_SPECULAR, zero);
    gl.Normal3f(0, 0, 1);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex2f(8.5f, 8.5f);
    gl.Vertex2f(14.5f, 8.5f);
    gl.Vertex2f(8.5f, 14.5f);
    gl.End();
  });
  const double d = 2 * std::sqrt(2.0);
  const double att = 1.0 / (1 + 0.5 * d + 0.25 * d * d), spot = 0.5;
  const double expected =
      0.2 * 0.2 + att * spot * (0.2 * double(0.1f) + (1 / std::sqrt(2.0)) * 0.8);  // default diffuse
  const double* c = pixel(im, 8, 8);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected, 1e-12) << k;
}

TEST(Refgl, PerspectiveCorrectColourAndDepthRange) {
  // Clip (-1,-1,0,1) red, (1,-1,0,1) green, (0,2,0,2) blue (window apex at
  // the top middle): at a centre with screen-space barycentrics l_i the
  // colour weights are (l_i / w_i) / sum(l_j / w_j).
  const auto& im = render([](const GLDispatch& gl) {
    gl.DepthRange(0.2, 0.7);
    gl.Enable(GL_DEPTH_TEST);
    gl.Begin(GL_TRIANGLES);
    gl.Color3f(1, 0, 0);
    gl.Vertex4f(-1, -1, 0, 1);
    gl.Color3f(0, 1, 0);
    gl.Vertex4f(1, -1, 0, 1);
    gl.Color3f(0, 0, 1);
    gl.Vertex4f(0, 2, 0, 2);
    gl.End();
  });
  const double px = 7.5, py = 6.5;  // pixel (7, 6)
  const double ax = 0, ay = 0, bx = 16, by = 0, cx = 8, cy = 16;  // window vertices
  const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const double l0 = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
  const double l1 = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
  const double l2 = 1 - l0 - l1;
  const double q0 = l0 / 1, q1 = l1 / 1, q2 = l2 / 2, sum = q0 + q1 + q2;
  const double* c = pixel(im, 7, 6);
  EXPECT_NEAR(c[0], q0 / sum, 1e-12);
  EXPECT_NEAR(c[1], q1 / sum, 1e-12);
  EXPECT_NEAR(c[2], q2 / sum, 1e-12);
  // z_ndc is 0 everywhere: window depth (n + f) / 2.
  EXPECT_NEAR(im.depth[6 * kSize + 7], 0.45, 1e-15);
}

TEST(Refgl, TieRuleLeftAndBottomIn) {
  // Left edge x = 4.5 and bottom edge y = 4.5 through centres (in), the
  // sloped edge x + y = 15 through centres with the inside below-left (out):
  // pixels i, j >= 4 with i + j <= 13.
  const auto& im = render([](const GLDispatch& gl) {
    window_ortho(gl);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex2f(4.5f, 4.5f);
    gl.Vertex2f(10.5f, 4.5f);
    gl.Vertex2f(4.5f, 10.5f);
    gl.End();
  });
  EXPECT_EQ(written(im), 21);
  EXPECT_TRUE(im.written[4 * kSize + 4]);
  EXPECT_FALSE(im.written[4 * kSize + 10]);  // on the sloped edge
  // Two triangles sharing a diagonal cover a square exactly once: 8 x 8.
  const auto& square = render([](const GLDispatch& gl) {
    window_ortho(gl);
    gl.Begin(GL_QUADS);
    gl.Vertex2f(4, 4);
    gl.Vertex2f(12, 4);
    gl.Vertex2f(12, 12);
    gl.Vertex2f(4, 12);
    gl.End();
  });
  EXPECT_EQ(written(square), 64);
}

TEST(Refgl, FlatShadingProvokingVertex) {
  // GL_POLYGON takes its first vertex, GL_QUADS the last of each quad.
  for (GLenum mode : {GL_POLYGON, GL_QUADS}) {
    const auto& im = render([mode](const GLDispatch& gl) {
      window_ortho(gl);
      gl.ShadeModel(GL_FLAT);
      gl.Begin(mode);
      gl.Color3f(1, 0, 0);
      gl.Vertex2f(2, 2);
      gl.Color3f(0, 1, 0);
      gl.Vertex2f(14, 2);
      gl.Color3f(0, 0, 1);
      gl.Vertex2f(14, 14);
      gl.Color3f(1, 1, 0);
      gl.Vertex2f(2, 14);
      gl.End();
    });
    const double* c = pixel(im, 5, 9);
    if (mode == GL_POLYGON) {
      EXPECT_EQ(c[0], 1.0);
      EXPECT_EQ(c[1], 0.0);
    } else {
      EXPECT_EQ(c[0], 1.0);
      EXPECT_EQ(c[1], 1.0);
    }
    EXPECT_EQ(c[2], 0.0);
  }
}

TEST(Refgl, NearPlaneClipsInHomogeneousSpace) {
  // A triangle from z_ndc = -3 (in front of the near plane) to +0.5: only
  // the part with z_ndc >= -1 is drawn, and its depth there is >= 0.
  const auto& im = render([](const GLDispatch& gl) {
    gl.Enable(GL_DEPTH_TEST);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex3f(-1, -1, -3);
    gl.Vertex3f(1, -1, -3);
    gl.Vertex3f(0, 1, 0.5f);
    gl.End();
  });
  // z_ndc = -3 + 3.5 t with t = (y_ndc + 1) / 2 = window y / 16: z_ndc >= -1
  // from t = 4/7 (window y 9.14); the centre of row 9 has t = 9.5 / 16.
  EXPECT_FALSE(im.written[8 * kSize + 8]);
  EXPECT_TRUE(im.written[9 * kSize + 8]);
  EXPECT_NEAR(im.depth[9 * kSize + 8], 0.5 * (-3 + 3.5 * (9.5 / 16) + 1), 1e-12);
}

// A triangle over the whole window from window (-4, -4), (40, -4), (-4, 40).
void window_triangle(const GLDispatch& gl) {
  gl.Begin(GL_TRIANGLES);
  gl.Vertex2f(-4, -4);
  gl.Vertex2f(40, -4);
  gl.Vertex2f(-4, 40);
  gl.End();
}

TEST(Refgl, InfiniteUnlitColourClampsAndIsDefined) {
  // 2.14.6 clamps colours to [0, 1]: +Inf is 1, -Inf is 0, a defined value.
  const float inf = INFINITY;
  const auto& im = render([inf](const GLDispatch& gl) {
    window_ortho(gl);
    gl.Color4f(inf, -inf, 0.5f, inf);
    window_triangle(gl);
  });
  const double* c = pixel(im, 8, 8);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 0.0);
  EXPECT_EQ(c[2], 0.5);
  EXPECT_EQ(c[3], 1.0);
  EXPECT_FALSE(im.undefined[8 * kSize + 8]);
}

TEST(Refgl, NaNColourIsUndefined) {
  const float nan = NAN;
  const auto& im = render([nan](const GLDispatch& gl) {
    window_ortho(gl);
    gl.Color4f(nan, 0, 0, 1);
    window_triangle(gl);
  });
  EXPECT_TRUE(im.written[8 * kSize + 8]);
  EXPECT_TRUE(im.undefined[8 * kSize + 8]);
  EXPECT_TRUE(im.ambiguous[8 * kSize + 8]);
}

TEST(Refgl, LightOnTheVertexWithoutConstantAttenuationIsUndefined) {
  // Attenuation 1 / (0 + 1 * 0) is infinite at distance 0, and the
  // ambient term's infinity meets the zero of n.VP (VP has no direction):
  // the equation has no value at that vertex.
  const auto& im = render([](const GLDispatch& gl) {
    window_ortho(gl);
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    const GLfloat at[4] = {-4, -4, 0, 1}, ambient[4] = {0, 0, 0, 1};
    gl.Lightfv(GL_LIGHT0, GL_POSITION, at);
    gl.Lightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
    gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0f);
    window_triangle(gl);
  });
  EXPECT_TRUE(im.undefined[8 * kSize + 8]);
}

TEST(Refgl, MaxViewportDims) {
  GLint dims[2] = {0, 0};
  render([&dims](const GLDispatch& gl) { gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, dims); });
  EXPECT_EQ(dims[0], 16384);
  EXPECT_EQ(dims[1], 16384);
  EXPECT_TRUE(refgl::last_image().unsupported.empty());
}

}  // namespace
