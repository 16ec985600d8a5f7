// Per-vertex attributes in display lists against Mesa: which values a
// list's vertices carry (seen through feedback, which reports each
// vertex's colour and texture coordinate) and which values calling a list
// leaves current, also for immediate-mode vertices drawn right after it,
// which Mesa takes from its vertex template rather than the current
// values while the attribute stays in the immediate vertex format.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

void current_attribs(Trace& t, const std::string& label) {
  t.floats(GL_CURRENT_COLOR, 4, label + " colour");
  t.floats(GL_CURRENT_NORMAL, 3, label + " normal");
  t.floats(GL_CURRENT_SECONDARY_COLOR, 4, label + " secondary colour");
  t.floats(GL_CURRENT_FOG_COORD, 1, label + " fog coordinate");
  t.floats(GL_CURRENT_TEXTURE_COORDS, 4, label + " texture coordinate");
  t.booleans(GL_EDGE_FLAG, 1, label + " edge flag");
}

void reset_current(const GLDispatch& gl) {
  gl.Color4f(0.0f, 0.0f, 0.0f, 1.0f);
  gl.Normal3f(0.0f, 0.0f, 1.0f);
  gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
  gl.FogCoordf(0.0f);
  gl.TexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
  gl.EdgeFlag(GL_TRUE);
}

void all_attribs(const GLDispatch& gl, float k) {
  gl.Color3f(k, 0.5f, 0.25f);
  gl.Normal3f(0.0f, k, 1.0f);
  gl.SecondaryColor3f(0.5f, k, 0.0f);
  gl.FogCoordf(2.0f * k);
  gl.TexCoord2f(k, 3.0f);
  gl.EdgeFlag(GL_FALSE);
}

// Where in a list the attributes are given, each compiled and called once.
// Not compared: attributes given after the last vertex before glEnd, where
// Mesa's copy to current reads past the vertices it stored (values differ
// from run to run).
TEST(ListAttribsVsMesa, CallingAListLeavesItsLastValuesCurrent) {
  struct Case {
    const char* name;
    void (*body)(const GLDispatch&);
  };
  const Case cases[] = {
      {"before the first vertex",
       [](const GLDispatch& gl) {
         gl.Begin(GL_LINES);
         all_attribs(gl, 0.75f);
         gl.Vertex2f(0.0f, 0.0f);
         gl.Vertex2f(1.0f, 1.0f);
         gl.End();
       }},
      {"after the first line",
       [](const GLDispatch& gl) {
         gl.Begin(GL_LINES);
         gl.Vertex2f(0.0f, 0.0f);
         gl.Vertex2f(1.0f, 1.0f);
         all_attribs(gl, 0.5f);
         gl.Vertex2f(0.0f, 0.0f);
         gl.Vertex2f(1.0f, 1.0f);
         gl.End();
       }},
      {"in a second primitive",
       [](const GLDispatch& gl) {
         gl.Begin(GL_TRIANGLES);
         gl.Vertex2f(0.0f, 0.0f);
         gl.Vertex2f(1.0f, 0.0f);
         gl.Vertex2f(0.0f, 1.0f);
         gl.End();
         gl.Begin(GL_TRIANGLES);
         all_attribs(gl, 0.25f);
         gl.Vertex2f(0.0f, 0.0f);
         gl.Vertex2f(1.0f, 0.0f);
         gl.Vertex2f(0.0f, 1.0f);
         gl.End();
       }},
      {"outside glBegin/glEnd, then inside",
       [](const GLDispatch& gl) {
         all_attribs(gl, 0.125f);
         gl.Begin(GL_POINTS);
         gl.Vertex2f(0.0f, 0.0f);
         all_attribs(gl, 0.875f);
         gl.Vertex2f(0.5f, 0.5f);
         gl.End();
       }},
      {"a node ended by a command",
       [](const GLDispatch& gl) {
         gl.Begin(GL_POINTS);
         all_attribs(gl, 0.375f);
         gl.Vertex2f(0.0f, 0.0f);
         gl.End();
         gl.ShadeModel(GL_FLAT);
         gl.Begin(GL_POINTS);
         gl.Vertex2f(0.5f, 0.0f);
         gl.End();
         gl.ShadeModel(GL_SMOOTH);
       }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    expect_same_as_mesa([&c](Trace& t) {
      reset_current(t.gl);
      t.gl.NewList(1, GL_COMPILE);
      c.body(t.gl);
      t.gl.EndList();
      current_attribs(t, "after compiling");
      t.gl.CallList(1);
      current_attribs(t, "after calling");
      reset_current(t.gl);
      t.gl.NewList(2, GL_COMPILE_AND_EXECUTE);
      c.body(t.gl);
      t.gl.EndList();
      current_attribs(t, "after compile and execute");
      t.error("no errors", GL_NO_ERROR);
    });
  }
}

// Vertices drawn right after a list: an attribute the immediate-mode
// vertex format still holds comes from Mesa's vertex template (the value
// before the list), one it does not hold from the current value the list
// left; queries in between change which (they flush the template).
TEST(ListAttribsVsMesa, ImmediateVerticesAfterAListTakeMesasValues) {
  const auto strip = [](const GLDispatch& gl) {
    gl.Begin(GL_TRIANGLE_STRIP);
    gl.Color3f(0.3f, 0.3f, 0.3f);
    gl.Vertex2f(-1.0f, -1.0f);
    gl.Vertex2f(-1.0f, 1.0f);
    gl.Vertex2f(1.0f, -1.0f);
    gl.Vertex2f(1.0f, 1.0f);
    gl.End();
  };
  const auto compile = [](const GLDispatch& gl, GLuint name, bool command_first) {
    gl.NewList(name, GL_COMPILE);
    if (command_first) gl.SecondaryColor3f(0.0f, 0.0f, 0.9f);
    gl.Begin(GL_LINES);
    gl.SecondaryColor3f(0.6f, 0.2f, 0.0f);
    gl.Vertex2f(0.0f, 0.0f);
    gl.Vertex2f(1.0f, 1.0f);
    gl.End();
    gl.EndList();
  };
  expect_same_as_mesa([&](Trace& t) {
    t.gl.Enable(GL_COLOR_SUM);
    t.gl.SecondaryColor3f(0.0f, 0.0f, 0.9f);
    compile(t.gl, 1, false);
    t.gl.CallList(1);
    strip(t.gl);
    t.pixels("list of values only", 4, 4);
    t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "after it");
    t.gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
    compile(t.gl, 2, true);
    t.gl.CallList(2);
    strip(t.gl);
    t.pixels("list with a command first, just compiled", 4, 4);
    t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "after it");
    t.gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
    t.gl.CallList(2);
    strip(t.gl);
    t.pixels("the same list again", 4, 4);
    t.gl.SecondaryColor3f(0.0f, 0.0f, 0.0f);
    t.gl.CallList(2);
    t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "queried before drawing");
    strip(t.gl);
    t.pixels("after the query", 4, 4);
    t.gl.SecondaryColor3f(0.0f, 0.5f, 0.0f);
    strip(t.gl);
    t.gl.CallList(1);
    strip(t.gl);
    t.pixels("list after immediate vertices", 4, 4);
    t.error("no errors", GL_NO_ERROR);
  });
}

// Feedback reports each vertex's colour and texture coordinate: a list's
// own per vertex, the current ones where it gave none; polygon outlines
// follow its edge flags.
TEST(ListAttribsVsMesa, FeedbackSeesEachVertexsAttributes) {
  ContextSpec spec;
  spec.width = 32;
  spec.height = 32;
  expect_same_as_mesa(
      [](Trace& t) {
        t.gl.NewList(1, GL_COMPILE);
        t.gl.Begin(GL_TRIANGLES);
        for (int i = 0; i < 6; ++i) {
          t.gl.Color3f(0.1f * float(i), 0.5f, 0.2f);
          if (i != 3) t.gl.TexCoord4f(float(i), 0.5f * float(i), -1.0f, 2.0f);
          t.gl.Vertex2f(-0.8f + 0.3f * float(i % 3), -0.5f + 0.4f * float(i / 3));
        }
        t.gl.End();
        t.gl.ShadeModel(GL_SMOOTH);  // a new node: no texture coordinates of its own
        t.gl.Begin(GL_POINTS);
        t.gl.Vertex2f(0.5f, 0.5f);
        t.gl.End();
        t.gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        t.gl.Begin(GL_QUADS);
        t.gl.TexCoord1f(7.0f);
        t.gl.Vertex2f(-0.5f, 0.2f);
        t.gl.EdgeFlag(GL_FALSE);
        t.gl.Vertex2f(0.5f, 0.2f);
        t.gl.EdgeFlag(GL_TRUE);
        t.gl.Vertex2f(0.5f, 0.8f);
        t.gl.Vertex2f(-0.5f, 0.8f);
        t.gl.End();
        t.gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        t.gl.EndList();
        std::vector<GLfloat> buffer(1024, -777.0f);
        t.gl.TexCoord4f(9.0f, 8.0f, 7.0f, 6.0f);
        t.gl.FeedbackBuffer(GLsizei(buffer.size()), GL_4D_COLOR_TEXTURE, buffer.data());
        t.gl.RenderMode(GL_FEEDBACK);
        t.gl.CallList(1);
        const GLint n = t.gl.RenderMode(GL_RENDER);
        std::string text;
        for (GLint i = 0; i < n && i < GLint(buffer.size()); ++i)
          text += float_bits(buffer[size_t(i)]) + " ";
        t.note("values", std::to_string(n));
        t.note("buffer", text);
        t.error("feedback", GL_NO_ERROR);
      },
      spec);
}

}  // namespace
}  // namespace fgltest
