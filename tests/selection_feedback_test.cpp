// glRenderMode against Mesa: selection (the name stack, hit records and
// their depths) and feedback (every buffer type, tokens for points, lines,
// polygons, bitmaps and pass-through) compared value for value, with the
// errors and the overflow results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

template <class T>
std::string values(const std::vector<T>& v, size_t n) {
  std::string s;
  for (size_t i = 0; i < n && i < v.size(); ++i) {
    char buf[40];
    if constexpr (std::is_same_v<T, GLfloat>)
      std::snprintf(buf, sizeof buf, "%s%.9g", i ? " " : "", double(v[i]));
    else
      std::snprintf(buf, sizeof buf, "%s%u", i ? " " : "", unsigned(v[i]));
    s += buf;
  }
  return s;
}

// A perspective view of a few shapes at different depths, each under its own
// name: one in front, one partly behind the near plane, one culled, one
// outside the view, lines and points.
void named_scene(const GLDispatch& gl) {
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.5, 0.5, -0.4, 0.4, 1.0, 20.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.InitNames();
  gl.PushName(1);
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(-0.6f, -0.5f, -2.0f);
  gl.Vertex3f(0.7f, -0.4f, -3.5f);
  gl.Vertex3f(0.0f, 0.6f, -2.7f);
  gl.End();
  gl.LoadName(2);  // crosses the near plane: the clipper's new vertices count
  gl.Begin(GL_QUADS);
  gl.Vertex3f(-0.3f, -0.3f, -0.5f);
  gl.Vertex3f(0.3f, -0.3f, -0.5f);
  gl.Vertex3f(0.3f, 0.3f, -4.0f);
  gl.Vertex3f(-0.3f, 0.3f, -4.0f);
  gl.End();
  gl.LoadName(3);  // back-facing, culled
  gl.Enable(GL_CULL_FACE);
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(0.0f, 0.0f, -5.0f);
  gl.Vertex3f(0.0f, 1.0f, -5.0f);
  gl.Vertex3f(1.0f, 0.0f, -5.0f);
  gl.End();
  gl.Disable(GL_CULL_FACE);
  gl.PushName(4);  // outside the view volume: no hit
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(5.0f, 5.0f, -2.0f);
  gl.Vertex3f(6.0f, 5.0f, -2.0f);
  gl.Vertex3f(5.0f, 6.0f, -2.0f);
  gl.End();
  gl.LoadName(5);
  gl.Begin(GL_LINE_STRIP);
  gl.Vertex3f(-2.0f, 0.1f, -3.0f);  // starts outside, clipped
  gl.Vertex3f(0.2f, 0.1f, -6.0f);
  gl.Vertex3f(0.3f, -0.2f, -19.5f);
  gl.End();
  gl.PopName();
  gl.LoadName(6);
  gl.Begin(GL_POINTS);
  gl.Vertex3f(0.1f, 0.1f, -1.0f);  // exactly on the near plane
  gl.Vertex3f(0.1f, 0.1f, -25.0f);  // beyond the far plane
  gl.End();
  gl.LoadName(7);
  gl.RasterPos3f(0.0f, 0.0f, -10.0f);
  gl.LoadName(8);
  gl.WindowPos3f(3.0f, 4.0f, 1.0f);  // depth 1 scales to 0 (Mesa's conversion)
  gl.PopName();
}

TEST(SelectionVsMesa, HitRecordsMatch) {
  expect_same_as_mesa([](Trace& t) {
    std::vector<GLuint> buffer(256, 0xdeadbeefu);
    t.gl.SelectBuffer(GLsizei(buffer.size()), buffer.data());
    t.gl.RenderMode(GL_SELECT);
    t.error("entering GL_SELECT", GL_NO_ERROR);
    t.integers(GL_RENDER_MODE, 1, "GL_RENDER_MODE");
    named_scene(t.gl);
    t.integers(GL_NAME_STACK_DEPTH, 1, "name stack depth at the end");
    const GLint hits = t.gl.RenderMode(GL_RENDER);
    t.note("hits", std::to_string(hits));
    t.note("records", values(buffer, 64));
    // A buffer too small: -1, and what fitted.
    std::vector<GLuint> small(5, 0xdeadbeefu);
    t.gl.SelectBuffer(GLsizei(small.size()), small.data());
    t.gl.RenderMode(GL_SELECT);
    named_scene(t.gl);
    t.note("hits when overflowing", std::to_string(t.gl.RenderMode(GL_RENDER)));
    t.note("what fitted", values(small, small.size()));
  });
}

TEST(SelectionVsMesa, ErrorsMatch) {
  expect_same_as_mesa([](Trace& t) {
    t.gl.LoadName(3);
    t.error("glLoadName outside GL_SELECT is ignored", GL_NO_ERROR);
    t.gl.PushName(3);
    t.integers(GL_NAME_STACK_DEPTH, 1, "glPushName outside GL_SELECT");
    t.gl.RenderMode(GL_SELECT);
    t.error("glRenderMode(GL_SELECT) without a buffer", GL_INVALID_OPERATION);
    t.integers(GL_RENDER_MODE, 1, "mode after that");
    t.gl.RenderMode(GL_RENDER);
    GLuint buffer[64];
    t.gl.SelectBuffer(-1, buffer);
    t.error("glSelectBuffer(-1)", GL_INVALID_VALUE);
    t.gl.SelectBuffer(64, buffer);
    t.integers(GL_SELECTION_BUFFER_SIZE, 1, "GL_SELECTION_BUFFER_SIZE");
    t.gl.RenderMode(GL_SELECT);
    t.gl.SelectBuffer(64, buffer);
    t.error("glSelectBuffer in GL_SELECT", GL_INVALID_OPERATION);
    t.gl.LoadName(1);
    t.error("glLoadName on an empty stack", GL_INVALID_OPERATION);
    t.gl.PopName();
    t.error("glPopName on an empty stack", GL_STACK_UNDERFLOW);
    for (int i = 0; i < 65; ++i) t.gl.PushName(GLuint(i));
    t.error("the 65th glPushName", GL_STACK_OVERFLOW);
    t.integers(GL_NAME_STACK_DEPTH, 1, "depth after the overflow");
    t.integers(GL_MAX_NAME_STACK_DEPTH, 1, "GL_MAX_NAME_STACK_DEPTH");
    t.gl.Begin(GL_POINTS);
    t.gl.PushName(1);
    t.gl.End();
    t.error("glPushName inside glBegin/glEnd", GL_INVALID_OPERATION);
    t.gl.RenderMode(0x1234);
    t.error("glRenderMode(bad)", GL_INVALID_ENUM);
    t.integers(GL_RENDER_MODE, 1, "mode after the bad one");
    t.integers(GL_NAME_STACK_DEPTH, 1, "depth after the bad one");
    t.note("leaving", std::to_string(t.gl.RenderMode(GL_RENDER)));
    // Name-stack commands in a display list act when it runs.
    const GLuint list = t.gl.GenLists(1);
    t.gl.NewList(list, GL_COMPILE);
    t.gl.InitNames();
    t.gl.PushName(9);
    t.gl.PushName(10);
    t.gl.EndList();
    t.gl.SelectBuffer(64, buffer);
    t.gl.RenderMode(GL_SELECT);
    t.gl.CallList(list);
    t.integers(GL_NAME_STACK_DEPTH, 1, "depth after the list");
    t.gl.RenderMode(GL_RENDER);
    t.gl.DeleteLists(list, 1);
    t.error("lists", GL_NO_ERROR);
  });
}

// Shapes for feedback: smooth and flat coloured triangles, a lit quad, a
// clipped triangle, line strips and loops, points, a polygon-mode outline,
// a bitmap, pixel rectangles and pass-through tokens.
void feedback_scene(const GLDispatch& gl) {
  gl.Viewport(0, 0, 64, 48);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.5, 0.5, -0.4, 0.4, 1.0, 20.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.TexCoord4f(0.25f, 0.5f, 0.75f, 1.0f);
  gl.PassThrough(42.0f);
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1.0f, 0.0f, 0.0f, 1.0f);
  gl.Vertex3f(-0.6f, -0.5f, -2.0f);
  gl.Color4f(0.0f, 1.0f, 0.0f, 0.5f);
  gl.TexCoord2f(0.5f, -1.0f);  // per vertex from here on
  gl.Vertex3f(0.7f, -0.4f, -3.5f);
  gl.Color4f(0.0f, 0.0f, 1.0f, 0.25f);
  gl.TexCoord3f(2.0f, 3.0f, 4.0f);
  gl.Vertex3f(0.0f, 0.6f, -2.7f);
  gl.End();
  // Texture coordinates from an array, through the clipper.
  static const GLfloat positions[] = {-0.3f, -0.2f, -0.5f, 0.3f, -0.2f, -3.0f, 0.0f, 0.3f, -3.0f};
  static const GLfloat texcoords[] = {0.0f, 0.0f, 1.0f, 0.5f, 0.25f, 1.0f};
  gl.VertexPointer(3, GL_FLOAT, 0, positions);
  gl.TexCoordPointer(2, GL_FLOAT, 0, texcoords);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.TexCoord4f(0.25f, 0.5f, 0.75f, 1.0f);
  gl.ShadeModel(GL_FLAT);
  gl.Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 5; ++i) {
    gl.Color3f(0.2f * float(i), 0.5f, 1.0f - 0.2f * float(i));
    gl.Vertex3f(-0.5f + 0.25f * float(i), i % 2 ? 0.2f : -0.1f, -3.0f);
  }
  gl.End();
  gl.ShadeModel(GL_SMOOTH);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Begin(GL_QUADS);
  gl.Normal3f(0.0f, 0.3f, 1.0f);
  gl.Vertex3f(-0.3f, -0.3f, -2.5f);
  gl.Vertex3f(0.3f, -0.3f, -2.5f);
  gl.Normal3f(0.2f, 0.0f, 1.0f);
  gl.Vertex3f(0.3f, 0.3f, -3.5f);
  gl.Vertex3f(-0.3f, 0.3f, -3.5f);
  gl.End();
  gl.Disable(GL_LIGHTING);
  gl.Color3f(0.9f, 0.8f, 0.7f);
  gl.Begin(GL_TRIANGLES);  // crosses the near plane
  gl.Vertex3f(-0.3f, -0.2f, -0.5f);
  gl.Vertex3f(0.3f, -0.2f, -3.0f);
  gl.Vertex3f(0.0f, 0.3f, -3.0f);
  gl.End();
  gl.Begin(GL_LINE_STRIP);
  gl.Vertex3f(-2.0f, 0.1f, -3.0f);
  gl.Vertex3f(0.2f, 0.1f, -6.0f);
  gl.Vertex3f(0.3f, -0.2f, -9.0f);
  gl.End();
  gl.Begin(GL_LINE_LOOP);
  gl.Vertex3f(-0.2f, -0.2f, -4.0f);
  gl.Vertex3f(0.2f, -0.2f, -4.0f);
  gl.Vertex3f(0.0f, 0.2f, -4.0f);
  gl.End();
  gl.Begin(GL_LINES);
  gl.Vertex3f(-0.1f, 0.0f, -2.0f);
  gl.Vertex3f(0.1f, 0.0f, -2.0f);
  gl.Vertex3f(-0.1f, 0.1f, -2.0f);
  gl.Vertex3f(0.1f, 0.1f, -2.0f);
  gl.End();
  gl.Begin(GL_POINTS);
  gl.Vertex3f(0.1f, 0.1f, -1.5f);
  gl.Vertex3f(9.0f, 0.1f, -1.5f);  // clipped away
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.Begin(GL_POLYGON);
  gl.Vertex3f(-0.4f, -0.3f, -5.0f);
  gl.EdgeFlag(GL_FALSE);
  gl.Vertex3f(0.4f, -0.3f, -5.0f);
  gl.EdgeFlag(GL_TRUE);
  gl.Vertex3f(0.5f, 0.3f, -5.0f);
  gl.Vertex3f(-0.4f, 0.3f, -5.0f);
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(-0.4f, -0.3f, -6.0f);
  gl.Vertex3f(0.4f, -0.3f, -6.0f);
  gl.Vertex3f(0.0f, 0.3f, -6.0f);
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(2.0f, 4.0f);
  gl.Begin(GL_TRIANGLES);  // offset in the pipeline's offset stage
  gl.Vertex3f(-0.4f, -0.3f, -6.0f);
  gl.Vertex3f(0.4f, -0.3f, -7.0f);
  gl.Vertex3f(0.0f, 0.3f, -6.5f);
  gl.End();
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  // 8 rows of one byte, each padded to GL_UNPACK_ALIGNMENT's 4 bytes.
  static const GLubyte bits[32] = {0xff, 0, 0xff, 0, 0xff, 0, 0xff, 0};
  gl.RasterPos3f(0.0f, 0.0f, -3.0f);
  gl.Bitmap(8, 8, 0.0f, 0.0f, 4.0f, 2.0f, bits);
  static const GLubyte pixels[16] = {};
  gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  gl.DrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);  // a token all the same
  gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
  gl.CopyPixels(0, 0, 0, 2, GL_COLOR);  // no token
  gl.PassThrough(-1.5f);
}

TEST(FeedbackVsMesa, BuffersMatchForEveryType) {
  for (GLenum type : {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE}) {
    SCOPED_TRACE(error_name(type));
    ContextSpec spec;
    spec.width = 64;
    spec.height = 48;
    expect_same_as_mesa(
        [type](Trace& t) {
          std::vector<GLfloat> buffer(4096, -777.0f);
          t.gl.FeedbackBuffer(GLsizei(buffer.size()), type, buffer.data());
          t.gl.RenderMode(GL_FEEDBACK);
          t.error("entering GL_FEEDBACK", GL_NO_ERROR);
          feedback_scene(t.gl);
          const GLint n = t.gl.RenderMode(GL_RENDER);
          t.note("values", std::to_string(n));
          t.note("buffer", values(buffer, size_t(std::max(n, 0))));
          t.error("feedback", GL_NO_ERROR);
        },
        spec);
  }
}

// Points around the selection and feedback draw context's wide point
// threshold (1000, st_get_draw_context): above it the draw module's wide
// point stage sends two triangles (polygon tokens) instead of the point.
void wide_points_scene(const GLDispatch& gl) {
  gl.PointParameterf(GL_POINT_SIZE_MAX, 1e30f);
  for (float size : {999.0f, 1000.5f, 4096.25f, 1e30f}) {
    gl.PointSize(size);
    gl.Begin(GL_POINTS);
    gl.Color3f(0.5f, 0.25f, 1.0f);
    gl.Vertex3f(0.1f, -0.2f, 0.3f);
    gl.End();
  }
  // With attenuation the threshold is on glPointSize, the sizes are the
  // vertices' own (clamped to 255).
  const GLfloat factors[3] = {4.0f, 0.0f, 0.0f};
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, factors);
  gl.PointSize(2000.0f);
  gl.Begin(GL_POINTS);
  gl.Vertex3f(-0.3f, 0.4f, -0.5f);
  gl.End();
}

TEST(FeedbackVsMesa, WidePointsMatch) {
  ContextSpec spec;
  spec.width = 64;
  spec.height = 48;
  expect_same_as_mesa(
      [](Trace& t) {
        std::vector<GLfloat> buffer(1024, -777.0f);
        t.gl.FeedbackBuffer(GLsizei(buffer.size()), GL_3D_COLOR, buffer.data());
        t.gl.RenderMode(GL_FEEDBACK);
        wide_points_scene(t.gl);
        const GLint n = t.gl.RenderMode(GL_RENDER);
        t.note("values", std::to_string(n));
        t.note("buffer", values(buffer, size_t(std::max(n, 0))));
        t.error("feedback", GL_NO_ERROR);
      },
      spec);
}

TEST(FeedbackVsMesa, ErrorsAndOverflowMatch) {
  expect_same_as_mesa([](Trace& t) {
    GLfloat buffer[16];
    t.gl.FeedbackBuffer(-1, GL_3D, buffer);
    t.error("glFeedbackBuffer(-1)", GL_INVALID_VALUE);
    t.gl.FeedbackBuffer(16, GL_RGBA, buffer);
    t.error("glFeedbackBuffer(GL_RGBA)", GL_INVALID_ENUM);
    t.gl.FeedbackBuffer(4, GL_2D, nullptr);
    t.error("glFeedbackBuffer(4, null)", GL_INVALID_VALUE);
    t.gl.FeedbackBuffer(16, GL_3D_COLOR, buffer);
    t.integers(GL_FEEDBACK_BUFFER_SIZE, 1, "GL_FEEDBACK_BUFFER_SIZE");
    t.integers(GL_FEEDBACK_BUFFER_TYPE, 1, "GL_FEEDBACK_BUFFER_TYPE");
    t.gl.RenderMode(GL_FEEDBACK);
    t.gl.FeedbackBuffer(16, GL_3D, buffer);
    t.error("glFeedbackBuffer in GL_FEEDBACK", GL_INVALID_OPERATION);
    t.gl.Begin(GL_TRIANGLES);  // 2 + 3 * 7 values: more than 16
    t.gl.Vertex2f(-0.5f, -0.5f);
    t.gl.Vertex2f(0.5f, -0.5f);
    t.gl.Vertex2f(0.0f, 0.5f);
    t.gl.End();
    t.note("overflow", std::to_string(t.gl.RenderMode(GL_RENDER)));
    t.error("overflow", GL_NO_ERROR);
    t.gl.RenderMode(GL_FEEDBACK);
    t.gl.Clear(GL_COLOR_BUFFER_BIT);
    t.note("a clear writes nothing", std::to_string(t.gl.RenderMode(GL_RENDER)));
  });
}

}  // namespace
}  // namespace fgltest
