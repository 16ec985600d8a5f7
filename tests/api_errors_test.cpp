// GL errors against Mesa: each case runs the same call sequence in a fresh
// FixedGL context and a fresh Mesa context and compares every glGetError()
// and every state query the case makes. The queries after a failing call
// check that it changed nothing (GL 1.x 2.5: "the offending command is
// ignored"). Each case also names the error the spec asks for, and fails
// as "test case is wrong" if Mesa does not give it, so a "bad" argument
// that is actually legal cannot pass silently.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

struct ApiCase {
  std::string name;
  Script script;
  ContextSpec spec = {};
};

void run_table(const std::vector<ApiCase>& cases) {
  for (const ApiCase& c : cases) {
    SCOPED_TRACE(c.name);
    expect_same_as_mesa(c.script, c.spec);
  }
}

constexpr GLenum kBadEnum = 0x1234;  // no GL 1.x-4.6 enum has this value

// A non-trivial matrix to check that failing matrix commands keep it.
void load_some_matrix(const GLDispatch& gl) {
  gl.LoadIdentity();
  gl.Translatef(1.0f, -2.0f, 0.5f);
  gl.Rotatef(33.0f, 0.3f, 0.4f, 0.5f);
}

// --- Bad enums --------------------------------------------------------------

TEST(ApiErrorsVsMesa, BadEnumsGiveInvalidEnumAndChangeNothing) {
  run_table({
      {"glMatrixMode(bad)",
       [](Trace& t) {
         t.gl.MatrixMode(GL_PROJECTION);
         t.error("setup");
         t.gl.MatrixMode(kBadEnum);
         t.error("glMatrixMode(0x1234)", GL_INVALID_ENUM);
         t.gl.MatrixMode(GL_TEXTURE_2D);
         t.error("glMatrixMode(GL_TEXTURE_2D)", GL_INVALID_ENUM);
         t.integers(GL_MATRIX_MODE, 1, "GL_MATRIX_MODE");
       }},
      {"glEnable/glDisable/glIsEnabled(bad)",
       [](Trace& t) {
         t.gl.Enable(kBadEnum);
         t.error("glEnable(0x1234)", GL_INVALID_ENUM);
         t.gl.Enable(GL_FRONT);
         t.error("glEnable(GL_FRONT)", GL_INVALID_ENUM);
         t.gl.Disable(GL_DEPTH_FUNC);
         t.error("glDisable(GL_DEPTH_FUNC)", GL_INVALID_ENUM);
         t.is_enabled(kBadEnum, "glIsEnabled(0x1234)");
         t.error("glIsEnabled(0x1234)", GL_INVALID_ENUM);
         t.is_enabled(GL_DEPTH_TEST, "GL_DEPTH_TEST");
         t.is_enabled(GL_CULL_FACE, "GL_CULL_FACE");
       }},
      {"glDepthFunc(bad)",
       [](Trace& t) {
         t.gl.DepthFunc(GL_GREATER);
         t.error("setup");
         for (GLenum bad : {GLenum(GL_NEVER - 1), GLenum(GL_ALWAYS + 1), GLenum(GL_FRONT), 0u}) {
           t.gl.DepthFunc(bad);
           t.error("glDepthFunc(" + error_name(bad) + ")", GL_INVALID_ENUM);
         }
         t.integers(GL_DEPTH_FUNC, 1, "GL_DEPTH_FUNC");
       }},
      {"glShadeModel(bad)",
       [](Trace& t) {
         t.gl.ShadeModel(GL_FLAT);
         t.error("setup");
         t.gl.ShadeModel(GL_SMOOTH + 1);
         t.error("glShadeModel(GL_SMOOTH + 1)", GL_INVALID_ENUM);
         t.gl.ShadeModel(GL_FRONT);
         t.error("glShadeModel(GL_FRONT)", GL_INVALID_ENUM);
         t.integers(GL_SHADE_MODEL, 1, "GL_SHADE_MODEL");
       }},
      {"glCullFace(bad)",
       [](Trace& t) {
         t.gl.CullFace(GL_FRONT);
         t.error("setup");
         t.gl.CullFace(GL_LEFT);
         t.error("glCullFace(GL_LEFT)", GL_INVALID_ENUM);
         t.gl.CullFace(GL_CCW);
         t.error("glCullFace(GL_CCW)", GL_INVALID_ENUM);
         t.integers(GL_CULL_FACE_MODE, 1, "GL_CULL_FACE_MODE");
       }},
      {"glFrontFace(bad)",
       [](Trace& t) {
         t.gl.FrontFace(GL_CW);
         t.error("setup");
         t.gl.FrontFace(GL_CCW + 1);
         t.error("glFrontFace(GL_CCW + 1)", GL_INVALID_ENUM);
         t.gl.FrontFace(GL_FRONT);
         t.error("glFrontFace(GL_FRONT)", GL_INVALID_ENUM);
         t.integers(GL_FRONT_FACE, 1, "GL_FRONT_FACE");
       }},
      {"glHint(bad target or mode)",
       [](Trace& t) {
         t.gl.Hint(GL_FOG_HINT, GL_NICEST);
         t.error("setup");
         t.gl.Hint(kBadEnum, GL_FASTEST);
         t.error("glHint(0x1234, GL_FASTEST)", GL_INVALID_ENUM);
         t.gl.Hint(GL_FOG_HINT, kBadEnum);
         t.error("glHint(GL_FOG_HINT, 0x1234)", GL_INVALID_ENUM);
         t.gl.Hint(GL_FOG_HINT, GL_FRONT);
         t.error("glHint(GL_FOG_HINT, GL_FRONT)", GL_INVALID_ENUM);
         t.integers(GL_FOG_HINT, 1, "GL_FOG_HINT");
       }},
      {"glGet*v(bad) write nothing",
       [](Trace& t) {
         t.integers(GL_TRIANGLES, 4, "glGetIntegerv(GL_TRIANGLES)");
         t.error("glGetIntegerv(GL_TRIANGLES)", GL_INVALID_ENUM);
         t.integers(0xffff, 4, "glGetIntegerv(0xffff)");
         t.error("glGetIntegerv(0xffff)", GL_INVALID_ENUM);
         t.floats(kBadEnum, 4, "glGetFloatv(0x1234)");
         t.error("glGetFloatv(0x1234)", GL_INVALID_ENUM);
         t.doubles(kBadEnum, 4, "glGetDoublev(0x1234)");
         t.error("glGetDoublev(0x1234)", GL_INVALID_ENUM);
         t.booleans(kBadEnum, 4, "glGetBooleanv(0x1234)");
         t.error("glGetBooleanv(0x1234)", GL_INVALID_ENUM);
       }},
      {"glBegin(bad) does not start a primitive",
       [](Trace& t) {
         t.gl.Begin(0x0020);
         t.error("glBegin(0x0020)", GL_INVALID_ENUM);
         t.gl.Begin(0xffff);
         t.error("glBegin(0xffff)", GL_INVALID_ENUM);
         // Still outside glBegin/glEnd: queries work, glEnd is an error.
         t.integers(GL_MATRIX_MODE, 1, "GL_MATRIX_MODE");
         t.error("query after the failed glBegin", GL_NO_ERROR);
         t.gl.End();
         t.error("glEnd after the failed glBegin", GL_INVALID_OPERATION);
       }},
      {"glGetString(bad)",
       [](Trace& t) {
         const GLubyte* s = t.gl.GetString(kBadEnum);
         t.note("glGetString(0x1234) result", s ? "non-null" : "null");
         t.error("glGetString(0x1234)", GL_INVALID_ENUM);
         t.note("glGetString(GL_VERSION) result", t.gl.GetString(GL_VERSION) ? "non-null" : "null");
         t.error("glGetString(GL_VERSION)", GL_NO_ERROR);
       }},
      {"glPixelStorei(bad name)",
       [](Trace& t) {
         t.gl.PixelStorei(kBadEnum, 1);
         t.error("glPixelStorei(0x1234, 1)", GL_INVALID_ENUM);
         t.gl.PixelStorei(GL_TEXTURE_2D, 4);
         t.error("glPixelStorei(GL_TEXTURE_2D, 4)", GL_INVALID_ENUM);
       }},
      {"glReadPixels(bad format or type)",
       [](Trace& t) {
         std::vector<uint8_t> out(64 * 64 * 16);
         t.gl.ReadPixels(0, 0, 2, 2, kBadEnum, GL_UNSIGNED_BYTE, out.data());
         t.error("glReadPixels(format 0x1234)", GL_INVALID_ENUM);
         t.gl.ReadPixels(0, 0, 2, 2, GL_RGBA, kBadEnum, out.data());
         t.error("glReadPixels(type 0x1234)", GL_INVALID_ENUM);
         t.gl.ReadPixels(0, 0, 2, 2, GL_RGBA, GL_RGBA, out.data());
         t.error("glReadPixels(type GL_RGBA)", GL_INVALID_ENUM);
       }},
  });
}

// --- Bad values -------------------------------------------------------------

TEST(ApiErrorsVsMesa, BadValuesGiveInvalidValueAndChangeNothing) {
  run_table({
      {"glViewport(negative size)",
       [](Trace& t) {
         t.gl.Viewport(1, 2, 3, 4);
         t.error("setup");
         t.gl.Viewport(0, 0, -1, 10);
         t.error("glViewport(0, 0, -1, 10)", GL_INVALID_VALUE);
         t.gl.Viewport(0, 0, 10, -1);
         t.error("glViewport(0, 0, 10, -1)", GL_INVALID_VALUE);
         t.integers(GL_VIEWPORT, 4, "GL_VIEWPORT");
       }},
      {"glPixelStorei(bad value)",
       [](Trace& t) {
         t.gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
         t.error("setup");
         t.gl.PixelStorei(GL_PACK_ALIGNMENT, 3);
         t.error("glPixelStorei(GL_PACK_ALIGNMENT, 3)", GL_INVALID_VALUE);
         t.gl.PixelStorei(GL_PACK_ALIGNMENT, 0);
         t.error("glPixelStorei(GL_PACK_ALIGNMENT, 0)", GL_INVALID_VALUE);
         t.gl.PixelStorei(GL_UNPACK_ALIGNMENT, 16);
         t.error("glPixelStorei(GL_UNPACK_ALIGNMENT, 16)", GL_INVALID_VALUE);
         t.gl.PixelStorei(GL_PACK_ROW_LENGTH, -1);
         t.error("glPixelStorei(GL_PACK_ROW_LENGTH, -1)", GL_INVALID_VALUE);
         t.integers(GL_PACK_ALIGNMENT, 1, "GL_PACK_ALIGNMENT");
         t.integers(GL_UNPACK_ALIGNMENT, 1, "GL_UNPACK_ALIGNMENT");
         t.integers(GL_PACK_ROW_LENGTH, 1, "GL_PACK_ROW_LENGTH");
       }},
      {"glClear(illegal bit)",
       [](Trace& t) {
         t.gl.Clear(0x1);
         t.error("glClear(0x1)", GL_INVALID_VALUE);
         t.gl.Clear(GL_COLOR_BUFFER_BIT | 0x80000000u);
         t.error("glClear(GL_COLOR_BUFFER_BIT | 0x80000000)", GL_INVALID_VALUE);
         t.gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
         t.error("glClear(colour|depth|stencil)", GL_NO_ERROR);
       }},
      {"glReadPixels(negative size, missing buffer)",
       [](Trace& t) {
         std::vector<uint8_t> out(64 * 64 * 16);
         t.gl.ReadPixels(0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
         t.error("glReadPixels(width -1)", GL_INVALID_VALUE);
         t.gl.ReadPixels(0, 0, 2, -1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
         t.error("glReadPixels(height -1)", GL_INVALID_VALUE);
         t.gl.ReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
         t.error("glReadPixels(GL_DEPTH_COMPONENT) without depth", GL_INVALID_OPERATION);
         t.gl.ReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out.data());
         t.error("glReadPixels(GL_STENCIL_INDEX) without stencil", GL_INVALID_OPERATION);
       },
       ContextSpec{0, 0, 16, 16}},
  });
}

// glFrustum needs 0 < near, 0 < far, near != far, left != right, bottom !=
// top; glOrtho the three inequalities. A failing call keeps the matrix.
TEST(ApiErrorsVsMesa, DegenerateFrustumAndOrthoGiveInvalidValueAndKeepTheMatrix) {
  struct Degenerate {
    const char* text;
    bool perspective;
    double l, r, b, t, n, f;
  };
  const Degenerate volumes[] = {
      {"glFrustum near = 0", true, -1, 1, -1, 1, 0, 10},
      {"glFrustum near < 0", true, -1, 1, -1, 1, -1, 10},
      {"glFrustum far = 0", true, -1, 1, -1, 1, 1, 0},
      {"glFrustum far < 0", true, -1, 1, -1, 1, 1, -10},
      {"glFrustum near = far", true, -1, 1, -1, 1, 2, 2},
      {"glFrustum left = right", true, 1, 1, -1, 1, 1, 10},
      {"glFrustum bottom = top", true, -1, 1, 0.5, 0.5, 1, 10},
      {"glOrtho left = right", false, 2, 2, -1, 1, -1, 1},
      {"glOrtho bottom = top", false, -1, 1, -3, -3, -1, 1},
      {"glOrtho near = far", false, -1, 1, -1, 1, 0.25, 0.25},
  };
  std::vector<ApiCase> cases;
  for (const Degenerate& v : volumes) {
    cases.push_back({v.text, [v](Trace& t) {
                       t.gl.MatrixMode(GL_PROJECTION);
                       load_some_matrix(t.gl);
                       t.error("setup");
                       if (v.perspective)
                         t.gl.Frustum(v.l, v.r, v.b, v.t, v.n, v.f);
                       else
                         t.gl.Ortho(v.l, v.r, v.b, v.t, v.n, v.f);
                       t.error(v.text, GL_INVALID_VALUE);
                       t.floats(GL_PROJECTION_MATRIX, 16, "GL_PROJECTION_MATRIX");
                     }});
  }
  run_table(cases);
}

// What counts as degenerate is decided on the arguments converted to float
// (main/matrix.c _mesa_Frustum/_mesa_Ortho convert before checking), and a
// NaN fails none of the comparisons.
struct Volume {
  const char* text;
  bool perspective;
  double l, r, b, t, n, f;
};

std::vector<ApiCase> volume_cases(const std::vector<Volume>& volumes) {
  std::vector<ApiCase> cases;
  for (const Volume& v : volumes) {
    cases.push_back({v.text, [v](Trace& t) {
                       t.gl.MatrixMode(GL_PROJECTION);
                       load_some_matrix(t.gl);
                       t.error("setup");
                       if (v.perspective)
                         t.gl.Frustum(v.l, v.r, v.b, v.t, v.n, v.f);
                       else
                         t.gl.Ortho(v.l, v.r, v.b, v.t, v.n, v.f);
                       t.error(v.text);
                       t.floats(GL_PROJECTION_MATRIX, 16, "GL_PROJECTION_MATRIX");
                     }});
  }
  return cases;
}

constexpr double kOnePlus = 1.0 + 1e-12;  // distinct from 1.0, but 1.0f as a float

TEST(ApiErrorsVsMesa, OrthoIsDegenerateWhenArgumentsAreEqualAsFloats) {
  run_table(volume_cases({
      {"glOrtho left, right equal as floats", false, 1.0, kOnePlus, -1, 1, -1, 1},
      {"glOrtho bottom, top equal as floats", false, -1, 1, kOnePlus, 1.0, -1, 1},
      {"glOrtho near, far equal as floats", false, -1, 1, -1, 1, 1.0, kOnePlus},
  }));
}

TEST(ApiErrorsVsMesa, FrustumIsDegenerateWhenArgumentsAreEqualAsFloats) {
  run_table(volume_cases({
      {"glFrustum left, right equal as floats", true, 1.0, kOnePlus, -1, 1, 1, 10},
      {"glFrustum near, far equal as floats", true, -1, 1, -1, 1, 1.0, kOnePlus},
      {"glFrustum near = 1e-50 (0 as a float)", true, -1, 1, -1, 1, 1e-50, 10},
  }));
}

TEST(ApiErrorsVsMesa, NaNVolumeArgumentsFollowMesa) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  run_table(volume_cases({
      {"glFrustum near NaN", true, -1, 1, -1, 1, nan, 10},
      {"glFrustum left NaN", true, nan, 1, -1, 1, 1, 10},
      {"glOrtho left NaN", false, nan, 1, -1, 1, -1, 1},
      {"glOrtho far NaN", false, -1, 1, -1, 1, -1, nan},
  }));
}

// --- Matrix stacks ----------------------------------------------------------

// Pushing until the stack is full: the push that would exceed the maximum
// depth fails with GL_STACK_OVERFLOW, and at which push that happens is
// compared too.
TEST(ApiErrorsVsMesa, PushMatrixPastTheMaximumDepthOverflows) {
  std::vector<ApiCase> cases;
  for (GLenum mode : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) {
    const GLenum depth_name = mode == GL_MODELVIEW    ? GL_MODELVIEW_STACK_DEPTH
                              : mode == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH
                                                      : GL_TEXTURE_STACK_DEPTH;
    const GLenum matrix_name = mode == GL_MODELVIEW    ? GL_MODELVIEW_MATRIX
                               : mode == GL_PROJECTION ? GL_PROJECTION_MATRIX
                                                       : GL_TEXTURE_MATRIX;
    cases.push_back({"overflow of stack " + error_name(mode), [=](Trace& t) {
                       t.gl.MatrixMode(mode);
                       load_some_matrix(t.gl);
                       for (int i = 0; i < 40; ++i) {
                         t.gl.PushMatrix();
                         t.error("push " + std::to_string(i + 1));
                       }
                       t.integers(depth_name, 1, "depth when full");
                       t.floats(matrix_name, 16, "top when full");
                       t.gl.PushMatrix();
                       t.error("one more push", GL_STACK_OVERFLOW);
                       t.integers(depth_name, 1, "depth after the failed push");
                     }});
  }
  run_table(cases);
}

TEST(ApiErrorsVsMesa, PopMatrixAtDepthOneUnderflows) {
  std::vector<ApiCase> cases;
  for (GLenum mode : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) {
    const GLenum matrix_name = mode == GL_MODELVIEW    ? GL_MODELVIEW_MATRIX
                               : mode == GL_PROJECTION ? GL_PROJECTION_MATRIX
                                                       : GL_TEXTURE_MATRIX;
    cases.push_back({"underflow of stack " + error_name(mode), [=](Trace& t) {
                       t.gl.MatrixMode(mode);
                       load_some_matrix(t.gl);
                       t.gl.PopMatrix();
                       t.error("glPopMatrix at depth 1", GL_STACK_UNDERFLOW);
                       t.floats(matrix_name, 16, "matrix after the failed pop");
                       t.gl.PushMatrix();
                       t.gl.PopMatrix();
                       t.gl.PopMatrix();
                       t.error("push, pop, pop", GL_STACK_UNDERFLOW);
                     }});
  }
  run_table(cases);
}

// --- Between glBegin and glEnd ----------------------------------------------

// Commands that are illegal between glBegin and glEnd record
// GL_INVALID_OPERATION and are ignored; the primitive itself goes on. The
// error is read after glEnd (glGetError itself is illegal inside).
TEST(ApiErrorsVsMesa, IllegalCommandsInsideBeginEndGiveInvalidOperation) {
  struct Inside {
    const char* text;
    void (*call)(const GLDispatch&);
  };
  static std::vector<uint8_t> pixels(16 * 16 * 4);
  const Inside commands[] = {
      {"glMatrixMode(GL_PROJECTION)", [](const GLDispatch& gl) { gl.MatrixMode(GL_PROJECTION); }},
      {"glLoadIdentity()", [](const GLDispatch& gl) { gl.LoadIdentity(); }},
      {"glRotatef()", [](const GLDispatch& gl) { gl.Rotatef(30, 0, 0, 1); }},
      {"glPushMatrix()", [](const GLDispatch& gl) { gl.PushMatrix(); }},
      {"glFrustum()", [](const GLDispatch& gl) { gl.Frustum(-1, 1, -1, 1, 1, 10); }},
      {"glViewport(1, 1, 4, 4)", [](const GLDispatch& gl) { gl.Viewport(1, 1, 4, 4); }},
      {"glEnable(GL_DEPTH_TEST)", [](const GLDispatch& gl) { gl.Enable(GL_DEPTH_TEST); }},
      {"glDepthFunc(GL_ALWAYS)", [](const GLDispatch& gl) { gl.DepthFunc(GL_ALWAYS); }},
      {"glClear(GL_COLOR_BUFFER_BIT)", [](const GLDispatch& gl) { gl.Clear(GL_COLOR_BUFFER_BIT); }},
      {"glGetIntegerv(GL_MATRIX_MODE)",
       [](const GLDispatch& gl) {
         GLint v[4];
         gl.GetIntegerv(GL_MATRIX_MODE, v);
       }},
      {"glFlush()", [](const GLDispatch& gl) { gl.Flush(); }},
      {"glFinish()", [](const GLDispatch& gl) { gl.Finish(); }},
      {"glPixelStorei(GL_PACK_ALIGNMENT, 1)",
       [](const GLDispatch& gl) { gl.PixelStorei(GL_PACK_ALIGNMENT, 1); }},
      {"glReadPixels()",
       [](const GLDispatch& gl) {
         gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
       }},
      {"nested glBegin(GL_POINTS)", [](const GLDispatch& gl) { gl.Begin(GL_POINTS); }},
  };
  std::vector<ApiCase> cases;
  for (const Inside& c : commands) {
    cases.push_back({c.text, [c](Trace& t) {
                       t.gl.Begin(GL_TRIANGLES);
                       t.gl.Vertex2f(0, 0);
                       c.call(t.gl);
                       t.gl.Vertex2f(1, 0);
                       t.gl.Vertex2f(0, 1);
                       t.gl.End();
                       t.error(std::string(c.text) + " inside glBegin/glEnd", GL_INVALID_OPERATION);
                       // Ignored: the state it would have set is unchanged.
                       t.integers(GL_MATRIX_MODE, 1, "GL_MATRIX_MODE");
                       t.integers(GL_MODELVIEW_STACK_DEPTH, 1, "GL_MODELVIEW_STACK_DEPTH");
                       t.floats(GL_MODELVIEW_MATRIX, 16, "GL_MODELVIEW_MATRIX");
                       t.integers(GL_VIEWPORT, 4, "GL_VIEWPORT");
                       t.is_enabled(GL_DEPTH_TEST, "GL_DEPTH_TEST");
                       t.integers(GL_DEPTH_FUNC, 1, "GL_DEPTH_FUNC");
                       t.integers(GL_PACK_ALIGNMENT, 1, "GL_PACK_ALIGNMENT");
                       t.error("after the queries", GL_NO_ERROR);
                     }});
  }
  // The per-vertex commands are what glBegin/glEnd is for: no error.
  cases.push_back({"glColor/glNormal/glVertex inside glBegin/glEnd", [](Trace& t) {
                     t.gl.Begin(GL_TRIANGLES);
                     t.gl.Color4f(1, 0, 0, 1);
                     t.gl.Normal3f(0, 0, 1);
                     t.gl.Vertex3f(0, 0, 0);
                     t.gl.Color4ub(1, 2, 3, 4);
                     t.gl.Vertex3f(1, 0, 0);
                     t.gl.Vertex3f(0, 1, 0);
                     t.gl.End();
                     t.error("legal commands", GL_NO_ERROR);
                   }});
  run_table(cases);
}

// glGetError itself is illegal inside glBegin/glEnd: it returns 0 and
// records GL_INVALID_OPERATION like any other such command (GL 1.x 2.6.3),
// which the first glGetError after glEnd returns.
TEST(ApiErrorsVsMesa, GetErrorInsideBeginEndReturnsZeroAndRecordsInvalidOperation) {
  run_table({{"glGetError inside glBegin/glEnd", [](Trace& t) {
                t.gl.Begin(GL_TRIANGLES);
                const GLenum inside = t.gl.GetError();
                t.gl.End();
                t.note("glGetError() inside returned", error_name(inside));
                t.error("after glEnd", GL_INVALID_OPERATION);
              }}});
}

TEST(ApiErrorsVsMesa, EndWithoutBeginGivesInvalidOperation) {
  run_table({
      {"glEnd() alone",
       [](Trace& t) {
         t.gl.End();
         t.error("glEnd without glBegin", GL_INVALID_OPERATION);
       }},
      {"glEnd() twice",
       [](Trace& t) {
         t.gl.Begin(GL_POINTS);
         t.gl.Vertex2f(0, 0);
         t.gl.End();
         t.error("glBegin/glEnd", GL_NO_ERROR);
         t.gl.End();
         t.error("second glEnd", GL_INVALID_OPERATION);
       }},
  });
}

// --- The error flag -----------------------------------------------------------

// Only the first error is kept until glGetError reads it; later ones are
// dropped (GL 1.x 2.5 with a single error flag).
TEST(ApiErrorsVsMesa, FirstErrorSticksUntilRead) {
  run_table({
      {"enum then value",
       [](Trace& t) {
         t.gl.MatrixMode(kBadEnum);
         t.gl.Viewport(0, 0, -1, -1);
         t.error("first read", GL_INVALID_ENUM);
         t.error("second read", GL_NO_ERROR);
       }},
      {"value then enum",
       [](Trace& t) {
         t.gl.Viewport(0, 0, -1, -1);
         t.gl.Enable(kBadEnum);
         t.error("first read", GL_INVALID_VALUE);
         t.error("second read", GL_NO_ERROR);
       }},
      {"underflow then operation",
       [](Trace& t) {
         t.gl.PopMatrix();
         t.gl.End();
         t.gl.DepthFunc(kBadEnum);
         t.error("first read", GL_STACK_UNDERFLOW);
         t.error("second read", GL_NO_ERROR);
       }},
      {"a successful call does not clear the flag",
       [](Trace& t) {
         t.gl.ShadeModel(kBadEnum);
         t.gl.ShadeModel(GL_FLAT);
         t.gl.LoadIdentity();
         t.error("first read", GL_INVALID_ENUM);
         t.integers(GL_SHADE_MODEL, 1, "GL_SHADE_MODEL");
         t.error("second read", GL_NO_ERROR);
       }},
  });
}

// --- glInterleavedArrays, glMultiDraw*, glRect ------------------------------

// The array state glInterleavedArrays sets, as glGet reports it.
void query_array_state(Trace& t) {
  for (GLenum cap : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                     GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY})
    t.is_enabled(cap, "array enable " + std::to_string(cap));
  for (GLenum pname :
       {GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_NORMAL_ARRAY_TYPE,
        GL_NORMAL_ARRAY_STRIDE, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE,
        GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE,
        GL_EDGE_FLAG_ARRAY_STRIDE, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE})
    t.integers(pname, 1, "array state " + std::to_string(pname));
}

TEST(ApiErrorsVsMesa, InterleavedArraysSetsEveryArrayAndRejectsBadArguments) {
  static float block[64];
  std::vector<ApiCase> cases;
  for (GLenum format = GL_V2F; format <= GL_T4F_C4F_N3F_V4F; ++format) {
    cases.push_back({"glInterleavedArrays(" + std::to_string(format) + ")", [format](Trace& t) {
                       t.gl.EnableClientState(GL_EDGE_FLAG_ARRAY);
                       t.gl.EnableClientState(GL_INDEX_ARRAY);
                       t.gl.InterleavedArrays(format, 0, block);
                       t.error("default stride", GL_NO_ERROR);
                       query_array_state(t);
                       t.gl.InterleavedArrays(format, 60, block);
                       t.error("stride 60", GL_NO_ERROR);
                       query_array_state(t);
                     }});
  }
  cases.push_back({"glInterleavedArrays(bad)", [](Trace& t) {
                     t.gl.InterleavedArrays(GL_C3F_V3F, 0, block);
                     t.gl.InterleavedArrays(kBadEnum, 0, block);
                     t.error("bad format", GL_INVALID_ENUM);
                     t.gl.InterleavedArrays(GL_V2F, -4, block);
                     t.error("negative stride", GL_INVALID_VALUE);
                     query_array_state(t);
                   }});
  run_table(cases);
}

TEST(ApiErrorsVsMesa, MultiDrawAndRectErrors) {
  static const GLint first[2] = {0, 3};
  static const GLsizei counts[2] = {3, 3}, negative[2] = {3, -1};
  static const GLushort idx[6] = {0, 1, 2, 3, 4, 5};
  static const GLvoid* const ptrs[2] = {idx, idx + 3};
  run_table({
      {"glMultiDrawArrays",
       [](Trace& t) {
         t.gl.MultiDrawArrays(GL_TRIANGLES, first, counts, -1);
         t.error("drawcount -1", GL_INVALID_VALUE);
         t.gl.MultiDrawArrays(kBadEnum, first, counts, 2);
         t.error("bad mode", GL_INVALID_ENUM);
         t.gl.MultiDrawArrays(GL_TRIANGLES, first, negative, 2);
         t.error("a negative count", GL_INVALID_VALUE);
         t.gl.MultiDrawArrays(GL_TRIANGLES, first, counts, 0);
         t.error("drawcount 0", GL_NO_ERROR);
       }},
      {"glMultiDrawElements",
       [](Trace& t) {
         t.gl.MultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, ptrs, -1);
         t.error("drawcount -1", GL_INVALID_VALUE);
         t.gl.MultiDrawElements(kBadEnum, counts, GL_UNSIGNED_SHORT, ptrs, 2);
         t.error("bad mode", GL_INVALID_ENUM);
         t.gl.MultiDrawElements(GL_TRIANGLES, counts, GL_FLOAT, ptrs, 2);
         t.error("bad type", GL_INVALID_ENUM);
         t.gl.MultiDrawElements(GL_TRIANGLES, negative, GL_UNSIGNED_SHORT, ptrs, 2);
         t.error("a negative count", GL_INVALID_VALUE);
       }},
      {"glMultiDraw* and glRect inside glBegin/glEnd",
       [](Trace& t) {
         t.gl.Begin(GL_TRIANGLES);
         t.gl.MultiDrawArrays(GL_TRIANGLES, first, counts, 2);
         t.gl.End();
         t.error("glMultiDrawArrays", GL_INVALID_OPERATION);
         t.gl.Begin(GL_TRIANGLES);
         t.gl.MultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, ptrs, 2);
         t.gl.End();
         t.error("glMultiDrawElements", GL_INVALID_OPERATION);
         t.gl.Begin(GL_TRIANGLES);
         t.gl.Rectf(0, 0, 1, 1);
         t.gl.End();
         t.error("glRectf", GL_INVALID_OPERATION);
         t.gl.Rectf(0, 0, 1, 1);
         t.error("glRectf outside", GL_NO_ERROR);
       }},
  });
}

TEST(ApiErrorsVsMesa, AlphaFuncValidatesClampsAndIsSavedWithTheColourBufferBit) {
  run_table({
      {"glAlphaFunc",
       [](Trace& t) {
         t.gl.AlphaFunc(GL_GEQUAL, 0.25f);
         t.error("setup");
         t.gl.AlphaFunc(kBadEnum, 0.75f);
         t.error("bad func", GL_INVALID_ENUM);
         t.integers(GL_ALPHA_TEST_FUNC, 1, "GL_ALPHA_TEST_FUNC");
         t.floats(GL_ALPHA_TEST_REF, 1, "GL_ALPHA_TEST_REF");
         t.integers(GL_ALPHA_TEST_REF, 1, "GL_ALPHA_TEST_REF as integer");
         t.gl.AlphaFunc(GL_LESS, 7.0f);
         t.floats(GL_ALPHA_TEST_REF, 1, "GL_ALPHA_TEST_REF clamped above");
         t.gl.AlphaFunc(GL_LESS, -7.0f);
         t.floats(GL_ALPHA_TEST_REF, 1, "GL_ALPHA_TEST_REF clamped below");
         t.gl.AlphaFunc(GL_LESS, std::numeric_limits<float>::quiet_NaN());
         t.floats(GL_ALPHA_TEST_REF, 1, "GL_ALPHA_TEST_REF of NaN");
         t.gl.Begin(GL_TRIANGLES);
         t.gl.AlphaFunc(GL_NEVER, 0.5f);
         t.gl.End();
         t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
         t.integers(GL_ALPHA_TEST_FUNC, 1, "GL_ALPHA_TEST_FUNC after");
       }},
      {"GL_ALPHA_TEST with glPushAttrib",
       [](Trace& t) {
         t.gl.Enable(GL_ALPHA_TEST);
         t.gl.AlphaFunc(GL_GREATER, 0.5f);
         t.gl.PushAttrib(GL_COLOR_BUFFER_BIT);
         t.gl.Disable(GL_ALPHA_TEST);
         t.gl.AlphaFunc(GL_EQUAL, 0.125f);
         t.is_enabled(GL_ALPHA_TEST, "disabled inside");
         t.gl.PopAttrib();
         t.is_enabled(GL_ALPHA_TEST, "restored");
         t.integers(GL_ALPHA_TEST_FUNC, 1, "GL_ALPHA_TEST_FUNC restored");
         t.floats(GL_ALPHA_TEST_REF, 1, "GL_ALPHA_TEST_REF restored");
         t.error("no errors", GL_NO_ERROR);
       }},
  });
}

TEST(ApiErrorsVsMesa, BlendStateValidatesAndIsSavedWithTheColourBufferBit) {
  auto query_blend = [](Trace& t, const std::string& when) {
    for (GLenum pname : {GL_BLEND_SRC, GL_BLEND_DST, GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB,
                         GL_BLEND_SRC_ALPHA, GL_BLEND_DST_ALPHA, GL_BLEND_EQUATION,
                         GL_BLEND_EQUATION_ALPHA})
      t.integers(pname, 1, when + " blend state " + std::to_string(pname));
    t.floats(GL_BLEND_COLOR, 4, when + " GL_BLEND_COLOR");
    t.is_enabled(GL_BLEND, when + " GL_BLEND");
  };
  run_table({
      {"glBlendFunc and glBlendEquation errors",
       [query_blend](Trace& t) {
         query_blend(t, "initial");
         t.gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_DST_ALPHA);
         t.gl.BlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
         t.gl.BlendColor(0.25f, 2.0f, -1.0f, 0.5f);
         t.error("setup", GL_NO_ERROR);
         t.gl.BlendFunc(kBadEnum, GL_ONE);
         t.error("bad source factor", GL_INVALID_ENUM);
         t.gl.BlendFunc(GL_ONE, kBadEnum);
         t.error("bad destination factor", GL_INVALID_ENUM);
         t.gl.BlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, kBadEnum);
         t.error("bad destination alpha factor", GL_INVALID_ENUM);
         t.gl.BlendEquation(kBadEnum);
         t.error("bad equation", GL_INVALID_ENUM);
         t.gl.BlendEquationSeparate(GL_FUNC_ADD, GL_LOGIC_OP);
         t.error("bad alpha equation", GL_INVALID_ENUM);
         query_blend(t, "after errors");
         t.gl.BlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
         t.error("saturate as destination (ARB_blend_func_extended)", GL_NO_ERROR);
         t.gl.Begin(GL_TRIANGLES);
         t.gl.BlendFunc(GL_ZERO, GL_ZERO);
         t.gl.End();
         t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
         query_blend(t, "final");
       }},
      {"blend state with glPushAttrib",
       [query_blend](Trace& t) {
         t.gl.Enable(GL_BLEND);
         t.gl.BlendFunc(GL_SRC_ALPHA, GL_ONE);
         t.gl.BlendColor(0.1f, 0.2f, 0.3f, 0.4f);
         t.gl.PushAttrib(GL_COLOR_BUFFER_BIT);
         t.gl.Disable(GL_BLEND);
         t.gl.BlendFunc(GL_ZERO, GL_ONE);
         t.gl.BlendEquation(GL_MIN);
         t.gl.BlendColor(1.0f, 1.0f, 1.0f, 1.0f);
         query_blend(t, "inside");
         t.gl.PopAttrib();
         query_blend(t, "restored");
         t.error("no errors", GL_NO_ERROR);
       }},
  });
}

TEST(ApiErrorsVsMesa, StencilStateValidatesClampsAndIsSavedWithTheStencilBit) {
  auto query_stencil = [](Trace& t, const std::string& when) {
    for (GLenum pname :
         {GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_WRITEMASK,
          GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS,
          GL_STENCIL_BACK_FUNC, GL_STENCIL_BACK_REF, GL_STENCIL_BACK_VALUE_MASK,
          GL_STENCIL_BACK_WRITEMASK, GL_STENCIL_BACK_FAIL, GL_STENCIL_BACK_PASS_DEPTH_FAIL,
          GL_STENCIL_BACK_PASS_DEPTH_PASS})
      t.integers(pname, 1, when + " stencil state " + std::to_string(pname));
    t.is_enabled(GL_STENCIL_TEST, when + " GL_STENCIL_TEST");
  };
  run_table({
      {"glStencil* errors and queries",
       [query_stencil](Trace& t) {
         query_stencil(t, "initial");
         t.gl.StencilFunc(GL_LEQUAL, 300, 0x0f);
         t.gl.StencilOp(GL_INCR_WRAP, GL_INVERT, GL_DECR);
         t.gl.StencilMaskSeparate(GL_BACK, 0x3c);
         t.gl.StencilFuncSeparate(GL_BACK, GL_GREATER, -4, 0xf0f0);
         t.error("setup", GL_NO_ERROR);
         query_stencil(t, "set (reference clamped to the 8 bits)");
         t.gl.StencilFunc(kBadEnum, 1, 1);
         t.error("bad func", GL_INVALID_ENUM);
         t.gl.StencilOp(GL_KEEP, kBadEnum, GL_KEEP);
         t.error("bad op", GL_INVALID_ENUM);
         t.gl.StencilFuncSeparate(kBadEnum, GL_LESS, 1, 1);
         t.error("bad face", GL_INVALID_ENUM);
         t.gl.StencilOpSeparate(GL_FRONT_AND_BACK, GL_KEEP, GL_KEEP, GL_NEVER);
         t.error("bad separate op", GL_INVALID_ENUM);
         t.gl.StencilMaskSeparate(GL_LEFT, 1);
         t.error("bad mask face", GL_INVALID_ENUM);
         t.gl.Begin(GL_TRIANGLES);
         t.gl.StencilMask(0);
         t.gl.End();
         t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
         query_stencil(t, "after errors");
       }},
      {"stencil state with glPushAttrib",
       [query_stencil](Trace& t) {
         t.gl.Enable(GL_STENCIL_TEST);
         t.gl.StencilFunc(GL_EQUAL, 7, 0x70);
         t.gl.StencilOp(GL_REPLACE, GL_ZERO, GL_INCR);
         t.gl.PushAttrib(GL_STENCIL_BUFFER_BIT);
         t.gl.Disable(GL_STENCIL_TEST);
         t.gl.StencilFunc(GL_NEVER, 1, 1);
         t.gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
         t.gl.StencilMask(0x11);
         query_stencil(t, "inside");
         t.gl.PopAttrib();
         query_stencil(t, "restored");
         t.error("no errors", GL_NO_ERROR);
       }},
  });
}

TEST(ApiErrorsVsMesa, LogicOpValidatesAndIsSavedWithTheColourBufferBit) {
  run_table({{"glLogicOp", [](Trace& t) {
                t.integers(GL_LOGIC_OP_MODE, 1, "initial");
                t.gl.LogicOp(GL_XOR);
                t.gl.Enable(GL_COLOR_LOGIC_OP);
                t.gl.LogicOp(GL_SET + 1);
                t.error("one past GL_SET", GL_INVALID_ENUM);
                t.gl.LogicOp(GL_CLEAR - 1);
                t.error("one before GL_CLEAR", GL_INVALID_ENUM);
                t.integers(GL_LOGIC_OP_MODE, 1, "kept");
                t.gl.PushAttrib(GL_COLOR_BUFFER_BIT);
                t.gl.LogicOp(GL_NAND);
                t.gl.Disable(GL_COLOR_LOGIC_OP);
                t.gl.PopAttrib();
                t.integers(GL_LOGIC_OP_MODE, 1, "restored");
                t.is_enabled(GL_COLOR_LOGIC_OP, "restored enable");
                t.error("no errors", GL_NO_ERROR);
              }}});
}

TEST(ApiErrorsVsMesa, LineWidthAndPointSizeValidateAndAreSavedWithTheirBits) {
  run_table({{"glLineWidth and glPointSize", [](Trace& t) {
                t.gl.LineWidth(1.0f);
                t.gl.PointSize(1.0f);
                t.error("unchanged values", GL_NO_ERROR);
                t.gl.LineWidth(0.0f);
                t.error("line width 0", GL_INVALID_VALUE);
                t.gl.PointSize(-2.0f);
                t.error("point size -2", GL_INVALID_VALUE);
                t.gl.LineWidth(3.5f);
                t.gl.PointSize(7.25f);
                t.error("legal sizes", GL_NO_ERROR);
                t.floats(GL_LINE_WIDTH, 1, "GL_LINE_WIDTH");
                t.floats(GL_POINT_SIZE, 1, "GL_POINT_SIZE");
                t.gl.PushAttrib(GL_LINE_BIT | GL_POINT_BIT);
                t.gl.LineWidth(9.0f);
                t.gl.PointSize(9.0f);
                t.gl.PopAttrib();
                t.floats(GL_LINE_WIDTH, 1, "GL_LINE_WIDTH restored");
                t.floats(GL_POINT_SIZE, 1, "GL_POINT_SIZE restored");
                t.gl.Begin(GL_POINTS);
                t.gl.PointSize(2.0f);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

TEST(ApiErrorsVsMesa, PolygonOffsetStateIsQueriedAndSavedWithThePolygonBit) {
  run_table({{"glPolygonOffset", [](Trace& t) {
                t.gl.PolygonOffset(1.5f, -2.0f);
                t.gl.Enable(GL_POLYGON_OFFSET_FILL);
                t.floats(GL_POLYGON_OFFSET_FACTOR, 1, "factor");
                t.floats(GL_POLYGON_OFFSET_UNITS, 1, "units");
                t.integers(GL_POLYGON_OFFSET_UNITS, 1, "units as integer");
                t.gl.PushAttrib(GL_POLYGON_BIT);
                t.gl.PolygonOffset(0.0f, 0.0f);
                t.gl.Disable(GL_POLYGON_OFFSET_FILL);
                t.gl.Enable(GL_POLYGON_OFFSET_LINE);
                t.gl.PopAttrib();
                for (GLenum cap : {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                                   GL_POLYGON_OFFSET_POINT})
                  t.is_enabled(cap, "restored enable " + std::to_string(cap));
                t.floats(GL_POLYGON_OFFSET_FACTOR, 1, "restored factor");
                t.gl.Begin(GL_TRIANGLES);
                t.gl.PolygonOffset(9.0f, 9.0f);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
                t.floats(GL_POLYGON_OFFSET_UNITS, 1, "units after");
              }}});
}

// OSMesa's buffer is single-buffered: the back-buffer names select the front
// one and stay as given; right, aux and attachment names name buffers that
// do not exist (GL_INVALID_OPERATION), anything else is GL_INVALID_ENUM.
TEST(ApiErrorsVsMesa, DrawAndReadBufferNamesValidateAsOnASingleBufferedDrawable) {
  run_table({{"glDrawBuffer and glReadBuffer", [](Trace& t) {
                t.integers(GL_DRAW_BUFFER, 1, "initial draw buffer");
                t.integers(GL_READ_BUFFER, 1, "initial read buffer");
                t.booleans(GL_DOUBLEBUFFER, 1, "GL_DOUBLEBUFFER");
                t.integers(GL_AUX_BUFFERS, 1, "GL_AUX_BUFFERS");
                const GLenum names[] = {GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT,
                                        GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT,
                                        GL_FRONT_AND_BACK, GL_NONE, GL_AUX0, GL_AUX3,
                                        GL_AUX3 + 1, 0x8CE0, 0x8CFF, 0x8D00, kBadEnum};
                for (GLenum name : names) {
                  t.gl.DrawBuffer(name);
                  t.error("glDrawBuffer(" + error_name(name) + ")");
                  t.integers(GL_DRAW_BUFFER, 1, "draw buffer after " + error_name(name));
                  t.gl.ReadBuffer(name);
                  t.error("glReadBuffer(" + error_name(name) + ")");
                  t.integers(GL_READ_BUFFER, 1, "read buffer after " + error_name(name));
                }
                t.gl.DrawBuffer(GL_BACK);
                t.gl.ReadBuffer(GL_BACK);
                t.gl.PushAttrib(GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT);
                t.gl.DrawBuffer(GL_NONE);
                t.gl.ReadBuffer(GL_NONE);
                GLubyte pixel[4];
                t.gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
                t.error("glReadPixels with no read buffer", GL_INVALID_OPERATION);
                t.gl.PopAttrib();
                t.integers(GL_DRAW_BUFFER, 1, "restored draw buffer");
                t.integers(GL_READ_BUFFER, 1, "restored read buffer");
                t.gl.Begin(GL_TRIANGLES);
                t.gl.DrawBuffer(GL_FRONT);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// Texture coordinates take (0, 0, 1) for the components a call omits; the
// edge flag is a float attribute that reads back true only when it is 1.
TEST(ApiErrorsVsMesa, TexCoordAndEdgeFlagAreCurrentState) {
  run_table({{"glTexCoord and glEdgeFlag", [](Trace& t) {
                t.floats(GL_CURRENT_TEXTURE_COORDS, 4, "initial");
                t.gl.TexCoord2f(0.5f, 0.25f);
                t.floats(GL_CURRENT_TEXTURE_COORDS, 4, "glTexCoord2f");
                t.gl.TexCoord4d(1.0, 2.0, 3.0, 4.0);
                t.gl.TexCoord1i(9);
                t.floats(GL_CURRENT_TEXTURE_COORDS, 4, "glTexCoord4d then glTexCoord1i");
                const GLshort sv[3] = {-3, 7, 11};
                t.gl.TexCoord3sv(sv);
                t.floats(GL_CURRENT_TEXTURE_COORDS, 4, "glTexCoord3sv");
                t.gl.Begin(GL_TRIANGLES);
                t.gl.TexCoord4f(1.0f, 2.0f, 3.0f, 4.0f);
                t.gl.TexCoord2f(7.0f, 8.0f);
                t.gl.Vertex2f(0.0f, 0.0f);
                t.gl.End();
                t.floats(GL_CURRENT_TEXTURE_COORDS, 4, "inside glBegin/glEnd");
                t.booleans(GL_EDGE_FLAG, 1, "initial edge flag");
                t.gl.EdgeFlag(GL_FALSE);
                t.booleans(GL_EDGE_FLAG, 1, "glEdgeFlag(GL_FALSE)");
                t.gl.EdgeFlag(7);
                t.booleans(GL_EDGE_FLAG, 1, "glEdgeFlag(7)");
                const GLboolean on = GL_TRUE;
                t.gl.EdgeFlagv(&on);
                t.booleans(GL_EDGE_FLAG, 1, "glEdgeFlagv(GL_TRUE)");
                t.gl.PushAttrib(GL_CURRENT_BIT);
                t.gl.TexCoord2f(-1.0f, -1.0f);
                t.gl.EdgeFlag(GL_FALSE);
                t.gl.PopAttrib();
                t.floats(GL_CURRENT_TEXTURE_COORDS, 4, "restored texcoord");
                t.booleans(GL_EDGE_FLAG, 1, "restored edge flag");
                t.error("no errors", GL_NO_ERROR);
              }}});
}

// Entry points FixedGL exports but does not implement yet still follow the
// glBegin/glEnd rule, so a program's error checks behave.
TEST(ApiErrorsVsMesa, UnimplementedEntryPointsStillRejectCallsInsideBeginEnd) {
  run_table({{"pending entry points inside glBegin/glEnd", [](Trace& t) {
                const GLfloat map[1] = {0.5f};
                t.gl.Begin(GL_TRIANGLES);
                t.gl.PixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, map);
                t.gl.End();
                t.error("glPixelMapfv", GL_INVALID_OPERATION);
                t.gl.Begin(GL_TRIANGLES);
                t.gl.Accum(GL_ACCUM, 0.5f);
                t.gl.End();
                t.error("glAccum", GL_INVALID_OPERATION);
                t.gl.Begin(GL_TRIANGLES);
                t.gl.Indexf(1.0f);  // legal there
                t.gl.End();
                t.error("glIndexf", GL_NO_ERROR);
              }}});
}

// The raster position: transformed, clip-tested and coloured as Mesa's
// fixed-function glRasterPos does; glWindowPos; glBitmap's move and errors.
TEST(ApiErrorsVsMesa, RasterPositionStateMatches) {
  auto raster_state = [](Trace& t, const std::string& label) {
    t.floats(GL_CURRENT_RASTER_POSITION, 4, label + " position");
    t.booleans(GL_CURRENT_RASTER_POSITION_VALID, 1, label + " valid");
    t.floats(GL_CURRENT_RASTER_COLOR, 4, label + " colour");
    t.floats(GL_CURRENT_RASTER_DISTANCE, 1, label + " distance");
    t.floats(GL_CURRENT_RASTER_TEXTURE_COORDS, 4, label + " texcoords");
  };
  run_table({{"glRasterPos, glWindowPos, glBitmap", [&](Trace& t) {
                raster_state(t, "initial");
                t.gl.MatrixMode(GL_PROJECTION);
                t.gl.Frustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
                t.gl.MatrixMode(GL_MODELVIEW);
                t.gl.Translatef(0.3f, -0.2f, -5.0f);
                t.gl.Rotatef(33.0f, 0.2f, 1.0f, 0.1f);
                t.gl.Color4f(1.5f, -0.25f, 0.5f, 0.75f);
                t.gl.TexCoord2f(0.25f, 0.5f);
                t.gl.RasterPos3f(0.7f, 0.1f, -0.3f);
                raster_state(t, "transformed");
                t.gl.RasterPos4i(1, 2, 3, 2);
                raster_state(t, "glRasterPos4i");
                t.gl.RasterPos3f(0.0f, 0.0f, 10.0f);
                raster_state(t, "behind the eye");
                // Four rows of one byte each, padded to the default unpack alignment 4.
                const GLubyte bits[16] = {0xff, 0, 0, 0, 0x81, 0, 0, 0, 0x81, 0, 0, 0, 0xff, 0, 0, 0};
                t.gl.Bitmap(8, 4, 0.0f, 0.0f, 5.0f, 6.0f, bits);
                raster_state(t, "glBitmap at an invalid position");
                t.gl.WindowPos3f(10.5f, -3.0f, 1.5f);
                raster_state(t, "glWindowPos3f");
                t.gl.Bitmap(8, 4, 0.0f, 0.0f, 5.0f, 6.0f, bits);
                raster_state(t, "moved by glBitmap");
                t.gl.Bitmap(0, 0, 0.0f, 0.0f, -2.5f, 0.25f, nullptr);
                raster_state(t, "moved by an empty glBitmap");
                t.gl.Bitmap(-1, 4, 0.0f, 0.0f, 5.0f, 6.0f, bits);
                t.error("negative width", GL_INVALID_VALUE);
                raster_state(t, "after the error");
                t.gl.PushAttrib(GL_CURRENT_BIT);
                t.gl.WindowPos2i(1, 1);
                t.gl.PopAttrib();
                raster_state(t, "restored");
                t.gl.Begin(GL_POINTS);
                t.gl.RasterPos2f(0.0f, 0.0f);
                t.gl.End();
                t.error("glRasterPos inside glBegin/glEnd", GL_INVALID_OPERATION);
                t.gl.Begin(GL_POINTS);
                t.gl.Bitmap(8, 4, 0.0f, 0.0f, 5.0f, 6.0f, bits);
                t.gl.End();
                t.error("glBitmap inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// glDrawPixels and glCopyPixels: drawpix.c's checks in its order (size,
// integer formats, _mesa_error_check_format_and_type, missing buffers),
// nothing drawn at an invalid raster position, GL_OUT_OF_MEMORY for a null
// image that would be drawn, and the pixel transfer and zoom errors.
// (GL_STENCIL_INDEX with GL_BITMAP is not called: it passes Mesa's checks,
// then make_texture asks _mesa_format_from_format_and_type for a format it
// has none for and reaches unreachable(); the release build loops printing
// "Unsupported format/type". FixedGL draws the bits as indices 0 and 1, as
// GL 1.5 3.6.4 says.)
TEST(ApiErrorsVsMesa, DrawAndCopyPixelsErrorsFollowMesa) {
  const GLubyte pixels[64 * 4] = {};
  run_table({{"glDrawPixels", [&](Trace& t) {
                t.gl.WindowPos2i(2, 2);
                t.gl.DrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
                t.error("negative width", GL_INVALID_VALUE);
                t.gl.DrawPixels(2, -1, kBadEnum, GL_UNSIGNED_BYTE, pixels);
                t.error("negative height before a bad format", GL_INVALID_VALUE);
                t.gl.DrawPixels(2, 2, kBadEnum, GL_UNSIGNED_BYTE, pixels);
                t.error("bad format", GL_INVALID_ENUM);
                t.gl.DrawPixels(2, 2, GL_RGBA, kBadEnum, pixels);
                t.error("bad type", GL_INVALID_ENUM);
                t.gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, pixels);
                t.error("5_6_5 with RGBA", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, pixels);
                t.error("8_8_8_8 with RGB", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT_4_4_4_4, pixels);
                t.error("4_4_4_4 with luminance", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_BGR, GL_UNSIGNED_SHORT_5_6_5, pixels);
                t.error("5_6_5 with BGR", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_RGBA, GL_BITMAP, pixels);
                t.error("bitmap with RGBA", GL_INVALID_ENUM);
                t.gl.DrawPixels(2, 2, 0x8D99 /* GL_RGBA_INTEGER */, GL_UNSIGNED_BYTE, pixels);
                t.error("integer format", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, 0x84F9 /* GL_DEPTH_STENCIL */, GL_UNSIGNED_BYTE, pixels);
                t.error("depth-stencil with bytes", GL_INVALID_ENUM);
                t.gl.DrawPixels(2, 2, GL_RGBA, 0x84FA /* GL_UNSIGNED_INT_24_8 */, pixels);
                t.error("24_8 with RGBA", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_COLOR_INDEX, GL_FLOAT, pixels);
                t.error("colour index through the default maps");
                t.gl.DrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
                t.error("empty and null", GL_NO_ERROR);
                t.gl.DrawPixels(3, 3, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
                t.error("null pixels that would be drawn", GL_OUT_OF_MEMORY);
                t.gl.WindowPos2i(200, 200);
                t.gl.DrawPixels(3, 3, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
                t.error("null pixels clipped away", GL_NO_ERROR);
                t.gl.RasterPos3f(0.0f, 0.0f, 5.0f);
                t.gl.DrawPixels(3, 3, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
                t.error("invalid raster position", GL_NO_ERROR);
                t.gl.DrawPixels(3, 3, kBadEnum, GL_UNSIGNED_BYTE, pixels);
                t.error("invalid raster position, bad format", GL_INVALID_ENUM);
                t.gl.Begin(GL_POINTS);
                t.gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }},
             {"glDrawPixels without depth or stencil", [&](Trace& t) {
                t.gl.WindowPos2i(2, 2);
                t.gl.DrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, pixels);
                t.error("no depth buffer", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pixels);
                t.error("no stencil buffer", GL_INVALID_OPERATION);
                t.gl.DrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, pixels);
                t.error("a packed type before the missing buffer", GL_INVALID_OPERATION);
                t.gl.CopyPixels(0, 0, 2, 2, GL_DEPTH);
                t.error("glCopyPixels of depth", GL_INVALID_OPERATION);
                t.gl.CopyPixels(0, 0, 2, 2, GL_STENCIL);
                t.error("glCopyPixels of stencil", GL_INVALID_OPERATION);
                t.gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
                t.error("glCopyPixels of colour", GL_NO_ERROR);
              }, ContextSpec{0, 0, 16, 16}},
             {"glCopyPixels", [&](Trace& t) {
                t.gl.WindowPos2i(2, 2);
                t.gl.CopyPixels(0, 0, -1, 2, GL_COLOR);
                t.error("negative width", GL_INVALID_VALUE);
                t.gl.CopyPixels(0, 0, 2, -2, kBadEnum);
                t.error("negative height before a bad type", GL_INVALID_VALUE);
                t.gl.CopyPixels(0, 0, 2, 2, kBadEnum);
                t.error("bad type", GL_INVALID_ENUM);
                t.gl.CopyPixels(0, 0, 2, 2, GL_RGBA);
                t.error("a format as type", GL_INVALID_ENUM);
                t.gl.CopyPixels(0, 0, 2, 2, 0x84F9 /* GL_DEPTH_STENCIL */);
                t.error("depth and stencil");
                t.gl.ReadBuffer(GL_NONE);
                t.gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
                t.error("no read buffer", GL_INVALID_OPERATION);
                t.gl.CopyPixels(0, 0, 2, 2, GL_DEPTH);
                t.error("depth without a colour read buffer", GL_NO_ERROR);
                t.gl.ReadBuffer(GL_FRONT);
                t.gl.CopyPixels(0, 0, 0, 0, GL_COLOR);
                t.error("empty", GL_NO_ERROR);
                t.gl.CopyPixels(-100000, 500000, 4, 4, GL_COLOR);
                t.error("all outside", GL_NO_ERROR);
                t.gl.Begin(GL_POINTS);
                t.gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }},
             {"glPixelTransfer and glPixelZoom", [&](Trace& t) {
                t.gl.PixelTransferf(kBadEnum, 1.0f);
                t.error("bad pname", GL_INVALID_ENUM);
                t.gl.PixelTransferi(GL_UNPACK_ALIGNMENT, 1);
                t.error("a pixel store name", GL_INVALID_ENUM);
                t.gl.PixelTransferf(GL_INDEX_SHIFT, 2.7f);
                t.integers(GL_INDEX_SHIFT, 1, "index shift truncated");
                t.gl.PixelTransferf(GL_INDEX_OFFSET, -3.9f);
                t.integers(GL_INDEX_OFFSET, 1, "index offset truncated");
                t.gl.PixelTransferf(GL_MAP_COLOR, std::nanf(""));
                t.booleans(GL_MAP_COLOR, 1, "NaN maps colours");
                t.gl.PixelTransferi(GL_MAP_STENCIL, 7);
                t.booleans(GL_MAP_STENCIL, 1, "7 maps stencil");
                t.gl.PixelZoom(std::nanf(""), -1e30f);
                t.floats(GL_ZOOM_X, 1, "NaN zoom");
                t.floats(GL_ZOOM_Y, 1, "huge zoom");
                t.gl.Begin(GL_POINTS);
                t.gl.PixelTransferf(GL_RED_SCALE, 2.0f);
                t.gl.End();
                t.error("glPixelTransfer inside glBegin/glEnd", GL_INVALID_OPERATION);
                t.floats(GL_RED_SCALE, 1, "unchanged");
                t.gl.Begin(GL_POINTS);
                t.gl.PixelZoom(2.0f, 2.0f);
                t.gl.End();
                t.error("glPixelZoom inside glBegin/glEnd", GL_INVALID_OPERATION);
              }},
             {"compiled between glBegin and glEnd", [&](Trace& t) {
                for (GLenum mode : {GLenum(GL_COMPILE), GLenum(GL_COMPILE_AND_EXECUTE)}) {
                  t.gl.WindowPos2i(2, 2);
                  t.gl.NewList(1, mode);
                  t.gl.Begin(GL_POINTS);
                  t.gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
                  t.gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
                  t.gl.PixelZoom(2.0f, 3.0f);
                  t.gl.PixelTransferf(GL_RED_SCALE, 2.0f);
                  t.gl.End();
                  t.gl.EndList();
                  t.error("compile " + error_name(mode));
                  t.gl.CallList(1);
                  t.error("run " + error_name(mode));
                  t.floats(GL_ZOOM_Y, 1, "zoom");
                  t.floats(GL_RED_SCALE, 1, "red scale");
                }
              }}});
}

// glClipPlane keeps the eye-space plane (the inverse modelview of the call),
// eight planes exist, and they travel with GL_TRANSFORM_BIT and
// GL_ENABLE_BIT.
TEST(ApiErrorsVsMesa, ClipPlanesAreEyeSpaceStateWithErrors) {
  auto planes = [](Trace& t, const std::string& label) {
    for (GLenum p = GL_CLIP_PLANE0; p < GL_CLIP_PLANE0 + 8; ++p) {
      GLdouble eq[4] = {-7, -7, -7, -7};
      t.gl.GetClipPlane(p, eq);
      const std::string name = label + " plane " + std::to_string(p - GL_CLIP_PLANE0);
      for (int i = 0; i < 4; ++i) t.note(name, double_bits(eq[i]));
      t.is_enabled(p, name + " enabled");
    }
  };
  run_table({{"glClipPlane", [&](Trace& t) {
                t.integers(GL_MAX_CLIP_PLANES, 1, "GL_MAX_CLIP_PLANES");
                planes(t, "initial");
                t.gl.Translatef(1.0f, 2.0f, -3.0f);
                t.gl.Rotatef(30.0f, 0.2f, 0.5f, 1.0f);
                t.gl.Scalef(2.0f, 0.5f, 1.0f);
                const GLdouble eq[4] = {1.0, -2.0, 0.5, 3.0};
                t.gl.ClipPlane(GL_CLIP_PLANE0, eq);
                t.gl.ClipPlane(GL_CLIP_PLANE0 + 7, eq);
                t.gl.Enable(GL_CLIP_PLANE0 + 7);
                planes(t, "set under a modelview");
                t.gl.ClipPlane(GL_CLIP_PLANE0 + 8, eq);
                t.error("GL_CLIP_PLANE8", GL_INVALID_ENUM);
                t.gl.ClipPlane(GL_CLIP_PLANE0 - 1, eq);
                t.error("below GL_CLIP_PLANE0", GL_INVALID_ENUM);
                GLdouble out[4];
                t.gl.GetClipPlane(GL_CLIP_PLANE0 + 8, out);
                t.error("glGetClipPlane(GL_CLIP_PLANE8)", GL_INVALID_ENUM);
                t.gl.PushAttrib(GL_TRANSFORM_BIT);
                const GLdouble other[4] = {0.0, 0.0, 1.0, 0.0};
                t.gl.ClipPlane(GL_CLIP_PLANE0, other);
                t.gl.Disable(GL_CLIP_PLANE0 + 7);
                t.gl.PopAttrib();
                planes(t, "restored");
                t.gl.Begin(GL_TRIANGLES);
                t.gl.ClipPlane(GL_CLIP_PLANE1, eq);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// glPolygonMode checks the mode before the face, both GL_INVALID_ENUM, and
// saves with GL_POLYGON_BIT.
TEST(ApiErrorsVsMesa, PolygonModeValidatesAndIsSavedWithThePolygonBit) {
  run_table({{"glPolygonMode", [](Trace& t) {
                t.integers(GL_POLYGON_MODE, 2, "initial");
                t.gl.PolygonMode(GL_FRONT, GL_LINE);
                t.integers(GL_POLYGON_MODE, 2, "front line");
                t.gl.PolygonMode(GL_BACK, GL_POINT);
                t.integers(GL_POLYGON_MODE, 2, "back point");
                t.gl.PolygonMode(GL_FRONT_AND_BACK, kBadEnum);
                t.error("bad mode", GL_INVALID_ENUM);
                t.gl.PolygonMode(kBadEnum, GL_FILL);
                t.error("bad face", GL_INVALID_ENUM);
                t.gl.PolygonMode(GL_LEFT, GL_LINE);
                t.error("GL_LEFT", GL_INVALID_ENUM);
                t.integers(GL_POLYGON_MODE, 2, "kept");
                t.gl.PushAttrib(GL_POLYGON_BIT);
                t.gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
                t.gl.PopAttrib();
                t.integers(GL_POLYGON_MODE, 2, "restored");
                t.gl.Begin(GL_TRIANGLES);
                t.gl.PolygonMode(GL_FRONT, GL_FILL);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// glLineStipple clamps the factor to [1, 256]; GL_LINE_BIT saves the
// pattern, factor and enable.
TEST(ApiErrorsVsMesa, LineStippleClampsAndIsSavedWithTheLineBit) {
  run_table({{"glLineStipple", [](Trace& t) {
                t.integers(GL_LINE_STIPPLE_PATTERN, 1, "initial pattern");
                t.integers(GL_LINE_STIPPLE_REPEAT, 1, "initial factor");
                for (GLint factor : {0, -5, 1, 256, 257, 1 << 30}) {
                  t.gl.LineStipple(factor, 0x1234);
                  t.integers(GL_LINE_STIPPLE_REPEAT, 1, "factor " + std::to_string(factor));
                }
                t.gl.Enable(GL_LINE_STIPPLE);
                t.gl.PushAttrib(GL_LINE_BIT);
                t.gl.LineStipple(3, 0xff00);
                t.gl.Disable(GL_LINE_STIPPLE);
                t.gl.PopAttrib();
                t.integers(GL_LINE_STIPPLE_PATTERN, 1, "restored pattern");
                t.is_enabled(GL_LINE_STIPPLE, "restored enable");
                t.gl.Begin(GL_LINES);
                t.gl.LineStipple(2, 0xf0f0);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// glFog: Mesa's checks and conversions, queries, GL_FOG_BIT.
TEST(ApiErrorsVsMesa, FogValidatesConvertsAndIsSavedWithTheFogBit) {
  auto fog_state = [](Trace& t, const std::string& label) {
    t.integers(GL_FOG_MODE, 1, label + " mode");
    t.floats(GL_FOG_DENSITY, 1, label + " density");
    t.floats(GL_FOG_START, 1, label + " start");
    t.floats(GL_FOG_END, 1, label + " end");
    t.floats(GL_FOG_COLOR, 4, label + " colour");
    t.integers(GL_FOG_COLOR, 4, label + " colour as integers");
    t.integers(GL_FOG_COORD_SRC, 1, label + " coordinate source");
    t.integers(GL_FOG_DISTANCE_MODE_NV, 1, label + " distance mode");
    t.is_enabled(GL_FOG, label + " enabled");
  };
  run_table({{"glFog", [&](Trace& t) {
                fog_state(t, "initial");
                t.gl.Fogi(GL_FOG_MODE, GL_LINEAR);
                t.gl.Fogf(GL_FOG_DENSITY, 0.5f);
                t.gl.Fogf(GL_FOG_START, -3.0f);
                t.gl.Fogf(GL_FOG_END, 7.5f);
                const GLint icolor[4] = {0x7fffffff, 0, -0x7fffffff, 0x40000000};
                t.gl.Fogiv(GL_FOG_COLOR, icolor);
                t.gl.Enable(GL_FOG);
                fog_state(t, "set");
                const float hot[4] = {2.0f, -1.0f, 0.25f, 0.5f};
                t.gl.Fogfv(GL_FOG_COLOR, hot);
                fog_state(t, "out-of-range colour");
                t.gl.Fogi(GL_FOG_MODE, GL_NEAREST);
                t.error("bad mode", GL_INVALID_ENUM);
                t.gl.Fogf(GL_FOG_MODE, std::numeric_limits<float>::quiet_NaN());
                t.error("NaN mode", GL_INVALID_ENUM);
                t.gl.Fogf(GL_FOG_DENSITY, -1.0f);
                t.error("negative density", GL_INVALID_VALUE);
                t.gl.Fogi(kBadEnum, 1);
                t.error("bad pname", GL_INVALID_ENUM);
                t.gl.Fogi(GL_FOG_COORD_SRC, GL_LINEAR);
                t.error("bad coordinate source", GL_INVALID_ENUM);
                t.gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV);
                fog_state(t, "after the errors");
                t.gl.PushAttrib(GL_FOG_BIT);
                t.gl.Fogi(GL_FOG_MODE, GL_EXP2);
                t.gl.Disable(GL_FOG);
                t.gl.PopAttrib();
                fog_state(t, "restored");
                t.gl.Begin(GL_POINTS);
                t.gl.Fogf(GL_FOG_START, 1.0f);
                t.gl.End();
                t.error("inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// glPolygonStipple reads the pattern with the unpack state and
// glGetPolygonStipple writes it with the pack state; GL_POLYGON_STIPPLE_BIT.
TEST(ApiErrorsVsMesa, PolygonStippleUnpacksPacksAndIsSaved) {
  run_table({{"glPolygonStipple", [](Trace& t) {
                auto readback = [&t](const std::string& label) {
                  GLubyte out[256];
                  for (GLubyte& b : out) b = 0x5a;
                  t.gl.GetPolygonStipple(out);
                  std::string bytes;
                  for (GLubyte b : out) bytes += std::to_string(b) + ",";
                  t.note(label, bytes);
                };
                readback("initial");
                // Room for the largest layout read below (row length 40, 8 bytes a
                // row) from an offset of 7.
                GLubyte pattern[512];
                for (int i = 0; i < 512; ++i) pattern[i] = GLubyte(i * 37 + 11);
                t.gl.PolygonStipple(pattern);
                readback("set");
                t.gl.PixelStorei(GL_UNPACK_LSB_FIRST, 1);
                t.gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
                t.gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 40);
                t.gl.PolygonStipple(pattern);
                readback("unpacked LSB first, skipped, row length 40");
                t.gl.PixelStorei(GL_PACK_LSB_FIRST, 1);
                t.gl.PixelStorei(GL_PACK_ALIGNMENT, 8);
                readback("packed LSB first, alignment 8");
                t.gl.PushAttrib(GL_POLYGON_STIPPLE_BIT);
                t.gl.PolygonStipple(pattern + 7);
                t.gl.PopAttrib();
                readback("restored");
                t.error("no errors", GL_NO_ERROR);
              }}});
}

// Buffer objects: Mesa's errors for each command, names reserved by
// glGenBuffers but buffers only once bound, bindings reverting on delete.
TEST(ApiErrorsVsMesa, BufferObjectsValidateLikeMesa) {
  run_table({{"buffer objects", [](Trace& t) {
                auto parameters = [&t](GLenum target, const std::string& label) {
                  for (GLenum p : {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED}) {
                    GLint v = -7;
                    t.gl.GetBufferParameteriv(target, p, &v);
                    t.note(label + " " + std::to_string(p), std::to_string(v));
                  }
                  t.error(label + " errors");
                };
                GLuint names[3] = {0, 0, 0};
                t.gl.GenBuffers(3, names);
                t.note("names", std::to_string(names[0]) + "," + std::to_string(names[1]) + "," +
                                    std::to_string(names[2]));
                t.note("glIsBuffer before bind", std::to_string(t.gl.IsBuffer(names[0])));
                t.gl.BufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW);
                t.error("glBufferData with nothing bound", GL_INVALID_OPERATION);
                t.gl.BindBuffer(0x1234, names[0]);
                t.error("glBindBuffer(bad target)", GL_INVALID_ENUM);
                t.gl.BindBuffer(GL_ARRAY_BUFFER, names[0]);
                t.note("glIsBuffer after bind", std::to_string(t.gl.IsBuffer(names[0])));
                t.integers(GL_ARRAY_BUFFER_BINDING, 1, "GL_ARRAY_BUFFER_BINDING");
                parameters(GL_ARRAY_BUFFER, "fresh");
                t.gl.BufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW);
                t.error("negative size", GL_INVALID_VALUE);
                t.gl.BufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_FLOAT);
                t.error("bad usage", GL_INVALID_ENUM);
                const GLubyte bytes[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
                t.gl.BufferData(GL_ARRAY_BUFFER, 16, bytes, GL_DYNAMIC_DRAW);
                parameters(GL_ARRAY_BUFFER, "filled");
                t.gl.BufferSubData(GL_ARRAY_BUFFER, 12, 8, bytes);
                t.error("glBufferSubData past the end", GL_INVALID_VALUE);
                t.gl.BufferSubData(GL_ARRAY_BUFFER, -1, 2, bytes);
                t.error("negative offset", GL_INVALID_VALUE);
                t.gl.BufferSubData(GL_ARRAY_BUFFER, 4, 4, bytes + 8);
                GLubyte back[16] = {};
                t.gl.GetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back);
                std::string read;
                for (GLubyte b : back) read += std::to_string(b) + ",";
                t.note("contents", read);
                t.note("map", t.gl.MapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) ? "pointer" : "null");
                parameters(GL_ARRAY_BUFFER, "mapped");
                t.note("map twice", t.gl.MapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) ? "pointer" : "null");
                t.error("mapped twice", GL_INVALID_OPERATION);
                t.gl.BufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
                t.error("glBufferSubData while mapped", GL_INVALID_OPERATION);
                t.note("unmap", std::to_string(t.gl.UnmapBuffer(GL_ARRAY_BUFFER)));
                t.note("unmap again", std::to_string(t.gl.UnmapBuffer(GL_ARRAY_BUFFER)));
                t.error("unmapped twice", GL_INVALID_OPERATION);
                t.note("map bad access", t.gl.MapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW) ? "pointer" : "null");
                t.error("bad access", GL_INVALID_ENUM);
                t.gl.VertexPointer(3, GL_FLOAT, 0, nullptr);
                t.integers(GL_VERTEX_ARRAY_BUFFER_BINDING, 1, "GL_VERTEX_ARRAY_BUFFER_BINDING");
                t.gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, names[1]);
                t.integers(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1, "GL_ELEMENT_ARRAY_BUFFER_BINDING");
                t.gl.DeleteBuffers(2, names);
                t.integers(GL_ARRAY_BUFFER_BINDING, 1, "array binding after delete");
                t.integers(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1, "element binding after delete");
                t.note("glIsBuffer after delete", std::to_string(t.gl.IsBuffer(names[0])));
                t.gl.GenBuffers(-1, names);
                t.error("glGenBuffers(-1)", GL_INVALID_VALUE);
                t.gl.DeleteBuffers(-1, names);
                t.error("glDeleteBuffers(-1)", GL_INVALID_VALUE);
              }}});
}

}  // namespace
}  // namespace fgltest
