// glAccum and glClearAccum against Mesa: errors, queries, the attribute
// stack and display lists, each case run in a fresh FixedGL and a fresh Mesa
// context (with or without an accumulation buffer) and compared step by
// step. The images glAccum makes are the conformance scenes' (accum_*).
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr GLenum kBadEnum = 0x1234;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

ContextSpec with_accum(int bits = 16) {
  ContextSpec spec;
  spec.accum_bits = bits;
  return spec;
}

struct AccumCase {
  std::string name;
  Script script;
  ContextSpec spec;
};

void run_table(const std::vector<AccumCase>& cases) {
  for (const AccumCase& c : cases) {
    SCOPED_TRACE(c.name);
    expect_same_as_mesa(c.script, c.spec);
  }
}

void clear_value_all_types(Trace& t, const std::string& label) {
  t.floats(GL_ACCUM_CLEAR_VALUE, 4, label);
  t.doubles(GL_ACCUM_CLEAR_VALUE, 4, label);
  t.integers(GL_ACCUM_CLEAR_VALUE, 4, label);
  t.booleans(GL_ACCUM_CLEAR_VALUE, 4, label);
}

void accum_bits(Trace& t) {
  for (GLenum pname : {GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS,
                       GL_ACCUM_ALPHA_BITS}) {
    t.integers(pname, 1, "GL_ACCUM_*_BITS");
    t.booleans(pname, 1, "GL_ACCUM_*_BITS");
  }
  t.error("after the queries", GL_NO_ERROR);
}

// A smooth triangle over most of the window.
void triangle(const GLDispatch& gl) {
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1.0f, 0.2f, 0.0f, 1.0f);
  gl.Vertex2f(-1.0f, -1.0f);
  gl.Color4f(0.0f, 0.7f, 0.4f, 0.5f);
  gl.Vertex2f(1.0f, -1.0f);
  gl.Color4f(0.3f, 0.1f, 1.0f, 0.0f);
  gl.Vertex2f(0.0f, 1.0f);
  gl.End();
}

TEST(AccumVsMesa, BitsAreSixteenWithAnAccumulationBufferAndZeroWithout) {
  run_table({
      {"no accumulation buffer", accum_bits, ContextSpec{}},
      {"accumBits 16", accum_bits, with_accum(16)},
      {"accumBits 1", accum_bits, with_accum(1)},
      {"accumBits 64", accum_bits, with_accum(64)},
  });
}

// glClearAccum clamps to [-1, 1] (NaN to -1); the integer query maps
// [-1, 1] linearly onto the integers.
TEST(AccumVsMesa, ClearValueIsClampedAndConvertedByEveryQuery) {
  const auto set = [](float r, float g, float b, float a) {
    return [=](Trace& t) {
      t.gl.ClearAccum(r, g, b, a);
      t.error("glClearAccum", GL_NO_ERROR);
      clear_value_all_types(t, "GL_ACCUM_CLEAR_VALUE");
    };
  };
  run_table({
      {"default", [](Trace& t) { clear_value_all_types(t, "GL_ACCUM_CLEAR_VALUE"); },
       with_accum()},
      {"in range", set(0.25f, -0.5f, 1.0f / 3, -1.0f), with_accum()},
      {"out of range", set(2.0f, -7.0f, 1.0000001f, -1.0000001f), with_accum()},
      {"NaN and infinities", set(kNaN, kInf, -kInf, 0.0f), with_accum()},
      {"without an accumulation buffer", set(0.5f, 0.5f, -0.5f, 3.0f), ContextSpec{}},
  });
}

// GL_INVALID_ENUM for an unknown op comes first, then GL_INVALID_OPERATION
// without an accumulation buffer; a failing glAccum changes nothing.
TEST(AccumVsMesa, ErrorsFollowTheSpecAndMesasOrder) {
  std::vector<AccumCase> cases;
  for (bool has_buffer : {false, true}) {
    const ContextSpec spec = has_buffer ? with_accum() : ContextSpec{};
    const std::string where = has_buffer ? " with an accumulation buffer" : " without one";
    cases.push_back({"bad op" + where,
                     [](Trace& t) {
                       t.gl.Accum(kBadEnum, 1.0f);
                       t.error("glAccum(0x1234)", GL_INVALID_ENUM);
                       t.gl.Accum(GL_ACCUM_BUFFER_BIT, 1.0f);
                       t.error("glAccum(GL_ACCUM_BUFFER_BIT)", GL_INVALID_ENUM);
                     },
                     spec});
    for (GLenum op : {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD}) {
      cases.push_back({"op 0x" + std::to_string(op) + where,
                       [op, has_buffer](Trace& t) {
                         t.gl.Accum(op, 0.5f);
                         t.error("glAccum", has_buffer ? GL_NO_ERROR : GL_INVALID_OPERATION);
                       },
                       spec});
    }
    cases.push_back({"glClear(GL_ACCUM_BUFFER_BIT)" + where,
                     [](Trace& t) {
                       t.gl.Clear(GL_ACCUM_BUFFER_BIT);
                       t.error("glClear(GL_ACCUM_BUFFER_BIT)", GL_NO_ERROR);
                     },
                     spec});
  }
  run_table(cases);
}

// Both commands are illegal between glBegin and glEnd: GL_INVALID_OPERATION
// and the clear value unchanged; the primitive goes on.
TEST(AccumVsMesa, InsideBeginEndGiveInvalidOperation) {
  run_table({
      {"glAccum",
       [](Trace& t) {
         t.gl.Begin(GL_TRIANGLES);
         t.gl.Vertex2f(0, 0);
         t.gl.Accum(GL_LOAD, 1.0f);
         t.gl.Vertex2f(1, 0);
         t.gl.Vertex2f(0, 1);
         t.gl.End();
         t.error("glAccum inside glBegin/glEnd", GL_INVALID_OPERATION);
       },
       with_accum()},
      {"glAccum with a bad op",
       [](Trace& t) {
         t.gl.Begin(GL_POINTS);
         t.gl.Accum(kBadEnum, 1.0f);
         t.gl.End();
         t.error("glAccum(0x1234) inside glBegin/glEnd", GL_INVALID_OPERATION);
       },
       with_accum()},
      {"glClearAccum",
       [](Trace& t) {
         t.gl.Begin(GL_POINTS);
         t.gl.ClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
         t.gl.End();
         t.error("glClearAccum inside glBegin/glEnd", GL_INVALID_OPERATION);
         clear_value_all_types(t, "GL_ACCUM_CLEAR_VALUE");
       },
       with_accum()},
  });
}

// GL_ACCUM_BUFFER_BIT saves the clear value; other groups leave it alone.
TEST(AccumVsMesa, PushAttribSavesTheClearValue) {
  run_table({
      {"GL_ACCUM_BUFFER_BIT",
       [](Trace& t) {
         t.gl.ClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
         t.gl.PushAttrib(GL_ACCUM_BUFFER_BIT);
         t.gl.ClearAccum(-0.5f, 0.5f, -0.25f, 1.0f);
         clear_value_all_types(t, "pushed, changed");
         t.gl.PopAttrib();
         clear_value_all_types(t, "popped");
         t.error("push/pop", GL_NO_ERROR);
       },
       with_accum()},
      {"GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT",
       [](Trace& t) {
         t.gl.PushAttrib(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
         t.gl.ClearAccum(-0.5f, 0.5f, -0.25f, 1.0f);
         t.gl.PopAttrib();
         clear_value_all_types(t, "popped other groups");
       },
       with_accum()},
      {"GL_ALL_ATTRIB_BITS",
       [](Trace& t) {
         t.gl.PushAttrib(GL_ALL_ATTRIB_BITS);
         t.gl.ClearAccum(0.75f, 0.5f, -0.25f, 1.0f);
         t.gl.PopAttrib();
         clear_value_all_types(t, "popped all");
       },
       with_accum()},
  });
}

// In lists both are recorded, errors included, and checked when the list
// runs; inside a compiled glBegin/glEnd they compile to an error.
TEST(AccumVsMesa, DisplayListsRecordBothCommands) {
  run_table({
      {"compiled, then called",
       [](Trace& t) {
         const GLuint list = t.gl.GenLists(1);
         t.gl.NewList(list, GL_COMPILE);
         t.gl.ClearAccum(0.5f, -0.5f, 2.0f, 0.25f);
         t.gl.Accum(kBadEnum, 1.0f);
         t.gl.EndList();
         t.error("compiling", GL_NO_ERROR);
         clear_value_all_types(t, "after compiling");
         t.gl.CallList(list);
         t.error("calling", GL_INVALID_ENUM);
         clear_value_all_types(t, "after calling");
       },
       with_accum()},
      {"compiled without an accumulation buffer",
       [](Trace& t) {
         const GLuint list = t.gl.GenLists(1);
         t.gl.NewList(list, GL_COMPILE_AND_EXECUTE);
         t.gl.Accum(GL_RETURN, 1.0f);
         t.gl.EndList();
         t.error("compile and execute", GL_INVALID_OPERATION);
         t.gl.CallList(list);
         t.error("calling", GL_INVALID_OPERATION);
       },
       ContextSpec{}},
      {"inside a compiled glBegin/glEnd",
       [](Trace& t) {
         const GLuint list = t.gl.GenLists(1);
         t.gl.NewList(list, GL_COMPILE);
         t.gl.Begin(GL_TRIANGLES);
         t.gl.Accum(GL_LOAD, 1.0f);
         t.gl.ClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
         t.gl.End();
         t.gl.EndList();
         t.error("compiling", GL_NO_ERROR);
         t.gl.CallList(list);
         t.error("calling", GL_INVALID_OPERATION);
         clear_value_all_types(t, "after calling");
       },
       with_accum()},
  });
}

// Values NaN and infinite are no error; the image they leave is Mesa's.
TEST(AccumVsMesa, NonFiniteValuesAreNoErrorAndGiveMesasImage) {
  std::vector<AccumCase> cases;
  for (GLenum op : {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD}) {
    for (float value : {kNaN, kInf, -kInf, 1e38f}) {
      cases.push_back({"op 0x" + std::to_string(op) + " value " + std::to_string(value),
                       [op, value](Trace& t) {
                         t.gl.ClearAccum(0.5f, -0.25f, 1.0f, 0.125f);
                         t.gl.Clear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
                         triangle(t.gl);
                         t.gl.Accum(GL_ACCUM, 0.5f);
                         t.gl.Accum(op, value);
                         t.error("glAccum", GL_NO_ERROR);
                         t.gl.Accum(GL_RETURN, 1.0f);
                         t.pixels("returned", 16, 16);
                         t.gl.Accum(GL_RETURN, -64.0f);
                         t.pixels("returned negated and scaled up", 16, 16);
                       },
                       with_accum()});
    }
  }
  run_table(cases);
}

// Selection and feedback accumulate nothing and raise nothing.
TEST(AccumVsMesa, SelectionAndFeedbackModesDoNothing) {
  run_table({{"GL_SELECT and GL_FEEDBACK",
              [](Trace& t) {
                t.gl.Clear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
                triangle(t.gl);
                t.gl.Accum(GL_LOAD, 1.0f);
                GLuint names[8];
                t.gl.SelectBuffer(8, names);
                t.gl.RenderMode(GL_SELECT);
                t.gl.Accum(GL_ADD, 0.5f);
                t.gl.RenderMode(GL_RENDER);
                GLfloat feedback[8];
                t.gl.FeedbackBuffer(8, GL_2D, feedback);
                t.gl.RenderMode(GL_FEEDBACK);
                t.gl.Accum(GL_RETURN, 0.5f);
                t.gl.RenderMode(GL_RENDER);
                t.error("after both modes", GL_NO_ERROR);
                t.pixels("colour buffer untouched", 16, 16);
                t.gl.Accum(GL_RETURN, 1.0f);
                t.pixels("accumulation buffer untouched", 16, 16);
              },
              with_accum()}});
}

}  // namespace
}  // namespace fgltest
