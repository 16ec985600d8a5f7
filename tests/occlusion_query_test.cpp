// GL 1.5 occlusion queries against Mesa: the object rules and errors of
// queryobj.c, and GL_SAMPLES_PASSED counts of draws that the depth, stencil,
// alpha and scissor tests, polygon stipple and the colour mask affect.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

// glGetQueryObjectuiv's answers, or "untouched" where it wrote nothing.
void query_result(Trace& t, GLuint id, const std::string& label) {
  for (GLenum pname : {GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE}) {
    GLuint value = 0xdeadbeef;
    t.gl.GetQueryObjectuiv(id, pname, &value);
    t.note(label + " " + error_name(pname), value == 0xdeadbeef ? "untouched" : std::to_string(value));
    t.error(label + " " + error_name(pname) + " error");
  }
}

void current_query(Trace& t, const std::string& label) {
  GLint v[2] = {-7, -7};
  t.gl.GetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v[0]);
  t.gl.GetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v[1]);
  t.note(label, std::to_string(v[0]) + " / " + std::to_string(v[1]) + " bits");
}

TEST(QueriesVsMesa, ObjectsAndErrorsMatch) {
  expect_same_as_mesa([](Trace& t) {
    GLuint ids[3] = {0, 0, 0};
    t.gl.GenQueries(3, ids);
    t.note("names", std::to_string(ids[0]) + " " + std::to_string(ids[1]) + " " + std::to_string(ids[2]));
    t.note("glIsQuery of a generated name", std::to_string(t.gl.IsQuery(ids[0])));
    t.gl.GenQueries(-1, ids);
    t.error("glGenQueries(-1)", GL_INVALID_VALUE);
    current_query(t, "no query active");
    query_result(t, ids[0], "never begun");
    t.gl.BeginQuery(GL_DEPTH_TEST, ids[0]);
    t.error("glBeginQuery(GL_DEPTH_TEST)", GL_INVALID_ENUM);
    t.gl.BeginQuery(GL_SAMPLES_PASSED, 0);
    t.error("glBeginQuery(name 0)", GL_INVALID_OPERATION);
    t.gl.BeginQuery(GL_SAMPLES_PASSED, ids[0]);
    t.error("glBeginQuery", GL_NO_ERROR);
    t.note("glIsQuery once begun", std::to_string(t.gl.IsQuery(ids[0])));
    current_query(t, "query active");
    t.gl.BeginQuery(GL_SAMPLES_PASSED, ids[1]);
    t.error("a second glBeginQuery", GL_INVALID_OPERATION);
    query_result(t, ids[0], "active");
    t.gl.Begin(GL_POINTS);
    t.gl.EndQuery(GL_SAMPLES_PASSED);
    t.gl.End();
    t.error("glEndQuery inside glBegin/glEnd", GL_INVALID_OPERATION);
    t.gl.EndQuery(GL_DEPTH_TEST);
    t.error("glEndQuery(GL_DEPTH_TEST)", GL_INVALID_ENUM);
    t.gl.EndQuery(GL_SAMPLES_PASSED);
    t.error("glEndQuery", GL_NO_ERROR);
    t.gl.EndQuery(GL_SAMPLES_PASSED);
    t.error("glEndQuery with none active", GL_INVALID_OPERATION);
    query_result(t, ids[0], "ended");
    GLint clamped = -1;
    t.gl.GetQueryObjectiv(ids[0], GL_QUERY_RESULT, &clamped);
    t.note("glGetQueryObjectiv", std::to_string(clamped));
    t.gl.GetQueryObjectiv(ids[0], GL_DEPTH_TEST, &clamped);
    t.error("glGetQueryObjectiv(GL_DEPTH_TEST)", GL_INVALID_ENUM);
    GLint v = 0;
    t.gl.GetQueryiv(GL_SAMPLES_PASSED, GL_DEPTH_TEST, &v);
    t.error("glGetQueryiv(pname GL_DEPTH_TEST)", GL_INVALID_ENUM);
    t.gl.GetQueryiv(GL_DEPTH_TEST, GL_CURRENT_QUERY, &v);
    t.error("glGetQueryiv(target GL_DEPTH_TEST)", GL_INVALID_ENUM);
    // A name glGenQueries never returned is accepted, and later names go
    // above it.
    t.gl.BeginQuery(GL_SAMPLES_PASSED, 100);
    t.gl.EndQuery(GL_SAMPLES_PASSED);
    t.error("glBeginQuery(100)", GL_NO_ERROR);
    t.gl.GenQueries(1, ids);
    t.note("name after 100", std::to_string(ids[0]));
    // Deleting the active query ends it.
    t.gl.BeginQuery(GL_SAMPLES_PASSED, ids[1]);
    t.gl.DeleteQueries(1, &ids[1]);
    current_query(t, "after deleting the active query");
    t.note("glIsQuery after glDeleteQueries", std::to_string(t.gl.IsQuery(ids[1])));
    query_result(t, ids[1], "deleted");
    t.gl.DeleteQueries(-2, ids);
    t.error("glDeleteQueries(-2)", GL_INVALID_VALUE);
    t.gl.Begin(GL_POINTS);
    t.note("glIsQuery inside glBegin/glEnd", std::to_string(t.gl.IsQuery(100)));
    t.gl.End();
    t.error("glIsQuery inside glBegin/glEnd", GL_INVALID_OPERATION);
  });
}

// A quad in NDC at depth z.
void quad(const GLDispatch& gl, float x0, float y0, float x1, float y1, float z) {
  gl.Begin(GL_QUADS);
  gl.Vertex3f(x0, y0, z);
  gl.Vertex3f(x1, y0, z);
  gl.Vertex3f(x1, y1, z);
  gl.Vertex3f(x0, y1, z);
  gl.End();
}

// Counts one draw step between glBeginQuery and glEndQuery.
void count(Trace& t, GLuint id, const std::string& label, const std::function<void()>& draw) {
  t.gl.BeginQuery(GL_SAMPLES_PASSED, id);
  draw();
  t.gl.EndQuery(GL_SAMPLES_PASSED);
  query_result(t, id, label);
}

// Counts of the depth and stencil tests: overlapping quads, a draw that
// writes nothing, and a stencil-masked full-screen quad.
void depth_and_stencil_counts(Trace& t, GLuint id) {
  const GLDispatch& gl = t.gl;
  gl.Enable(GL_DEPTH_TEST);
  count(t, id, "depth: a quad in front, one behind", [&] {
    quad(gl, -0.9f, -0.9f, 0.1f, 0.3f, 0.5f);
    quad(gl, -0.3f, -0.2f, 0.9f, 0.9f, -0.5f);
    quad(gl, -0.95f, -0.95f, 0.95f, 0.95f, 0.2f);
  });
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.DepthMask(GL_FALSE);
  count(t, id, "nothing written still counts", [&] { quad(gl, -1.0f, -1.0f, 1.0f, 1.0f, -0.9f); });
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 1, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  quad(gl, -0.5f, -0.5f, 0.5f, 0.5f, 0.0f);
  gl.StencilFunc(GL_NOTEQUAL, 1, 0xff);
  count(t, id, "stencil: outside the marked square", [&] { quad(gl, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f); });
  gl.Disable(GL_STENCIL_TEST);
}

TEST(QueriesVsMesa, SamplesPassedMatch) {
  ContextSpec spec;
  spec.width = 64;
  spec.height = 48;
  expect_same_as_mesa(
      [](Trace& t) {
        const GLDispatch& gl = t.gl;
        GLuint id = 0;
        gl.GenQueries(1, &id);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        count(t, id, "a quad, no tests", [&] { quad(gl, -0.7f, -0.6f, 0.5f, 0.8f, 0.0f); });
        count(t, id, "a clear counts nothing", [&] { gl.Clear(GL_COLOR_BUFFER_BIT); });
        depth_and_stencil_counts(t, id);
        gl.Enable(GL_ALPHA_TEST);
        gl.AlphaFunc(GL_GREATER, 0.5f);
        count(t, id, "alpha test on a gradient", [&] {
          gl.Begin(GL_TRIANGLES);
          gl.Color4f(1, 1, 1, 0.0f);
          gl.Vertex2f(-0.9f, -0.9f);
          gl.Color4f(1, 1, 1, 1.0f);
          gl.Vertex2f(0.9f, -0.8f);
          gl.Color4f(1, 1, 1, 0.7f);
          gl.Vertex2f(0.1f, 0.9f);
          gl.End();
        });
        gl.Disable(GL_ALPHA_TEST);
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(5, 7, 20, 11);
        gl.Enable(GL_POLYGON_STIPPLE);
        GLubyte stipple[128];
        for (int i = 0; i < 128; ++i) stipple[i] = GLubyte(i % 8 < 4 ? 0x5a : 0xc3);
        gl.PolygonStipple(stipple);
        count(t, id, "scissored and stippled", [&] { quad(gl, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f); });
        gl.Disable(GL_POLYGON_STIPPLE);
        gl.Disable(GL_SCISSOR_TEST);
        gl.PointSize(3.0f);
        gl.LineWidth(2.0f);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // the bitmaps' rows are one byte
        count(t, id, "points, lines and a bitmap", [&] {
          gl.Begin(GL_POINTS);
          for (int i = 0; i < 7; ++i) gl.Vertex2f(-0.8f + 0.2f * float(i), 0.5f);
          gl.End();
          gl.Begin(GL_LINE_LOOP);
          gl.Vertex2f(-0.7f, -0.7f);
          gl.Vertex2f(0.6f, -0.5f);
          gl.Vertex2f(0.2f, 0.4f);
          gl.End();
          static const GLubyte bits[8] = {0xff, 0x81, 0x81, 0xa5, 0x81, 0x81, 0x81, 0xff};
          gl.RasterPos2f(0.1f, 0.1f);
          gl.Bitmap(8, 8, 0, 0, 9, 0, bits);
          gl.Bitmap(8, 8, 0, 0, 9, 0, bits);
        });
        // Drawn before glBeginQuery but still cached: not counted.
        static const GLubyte block[8] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
        gl.RasterPos2f(-0.5f, -0.5f);
        gl.Bitmap(8, 8, 0, 0, 0, 0, block);
        count(t, id, "a bitmap cached before glBeginQuery", [&] { quad(gl, 0.8f, 0.8f, 0.9f, 0.9f, 0.0f); });
        // Pixel rectangles: glDrawPixels' quad counts, and so do a
        // glCopyPixels quad and a copy Mesa blits (llvmpipe's blitter draws a
        // quad too).
        static const GLubyte image[6 * 5 * 4] = {};
        static const GLfloat depths[6 * 5] = {};
        gl.WindowPos2i(3, 4);
        count(t, id, "glDrawPixels", [&] { gl.DrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, image); });
        count(t, id, "glDrawPixels of depth", [&] { gl.DrawPixels(6, 5, GL_DEPTH_COMPONENT, GL_FLOAT, depths); });
        gl.WindowPos2i(30, 20);
        count(t, id, "glCopyPixels as a blit", [&] { gl.CopyPixels(0, 0, 7, 6, GL_COLOR); });
        gl.WindowPos2i(60, 45);
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(0, 0, 62, 64);
        count(t, id, "a blit cut by the scissor and the edge", [&] { gl.CopyPixels(0, 0, 7, 6, GL_COLOR); });
        gl.Disable(GL_SCISSOR_TEST);
        gl.WindowPos2i(30, 20);
        gl.PixelZoom(2.0f, 1.5f);
        count(t, id, "glCopyPixels zoomed", [&] { gl.CopyPixels(0, 0, 7, 6, GL_COLOR); });
        gl.PixelZoom(1.0f, 1.0f);
        count(t, id, "glCopyPixels of depth", [&] { gl.CopyPixels(0, 0, 7, 6, GL_DEPTH); });
        // A display list compiles glBeginQuery and glEndQuery.
        const GLuint list = gl.GenLists(1);
        gl.NewList(list, GL_COMPILE);
        gl.BeginQuery(GL_SAMPLES_PASSED, id);
        quad(gl, -0.2f, -0.2f, 0.3f, 0.1f, 0.0f);
        gl.EndQuery(GL_SAMPLES_PASSED);
        gl.EndList();
        current_query(t, "after compiling");
        gl.CallList(list);
        query_result(t, id, "from a display list");
        gl.DeleteLists(list, 1);
        gl.DeleteQueries(1, &id);
        t.error("counts", GL_NO_ERROR);
      },
      spec);
}

// Large triangles are binned and shaded tile by tile, on the worker threads
// (raster/bin.h, FIXEDGL_THREADS): the tiles' counts must add up to Mesa's.
TEST(QueriesVsMesa, SamplesPassedMatchForBinnedTriangles) {
  ContextSpec spec;
  spec.width = 320;
  spec.height = 240;
  expect_same_as_mesa(
      [](Trace& t) {
        GLuint id = 0;
        t.gl.GenQueries(1, &id);
        t.gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        depth_and_stencil_counts(t, id);
        t.gl.DeleteQueries(1, &id);
        t.error("counts", GL_NO_ERROR);
      },
      spec);
}

}  // namespace
}  // namespace fgltest
