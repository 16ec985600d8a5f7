// Regression tests for what the GL-call fuzzer (tests/fuzz/) found, each
// compared with Mesa as api_errors_test.cpp does: the same calls on FixedGL
// and on OSMesa, every error and query answer alike. The fuzzer saw these
// as crashes or undefined behaviour; the tests pin down the defined answer.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kHuge = std::numeric_limits<float>::max();

struct FindingCase {
  std::string name;
  Script script;
};

void run_table(const std::vector<FindingCase>& cases) {
  for (const FindingCase& c : cases) {
    SCOPED_TRACE(c.name);
    expect_same_as_mesa(c.script);
  }
}

// glPixelStoref rounds through a 64-bit lroundf: NaN and infinities arrive
// as 0, values beyond int wrap (5e9 is 705032704, -3e9 is 1294967296).
TEST(FuzzFindingsVsMesa, PixelStorefOutOfIntRange) {
  run_table({{"glPixelStoref(NaN, inf, huge)", [](Trace& t) {
                for (float v : {kNaN, kInf, -kInf, kHuge, -kHuge, 3e9f, 5e9f, -3e9f, 2.5f, -2.5f, 0.49999997f}) {
                  const std::string value = float_bits(v);
                  t.gl.PixelStoref(GL_PACK_SWAP_BYTES, 0.0f);
                  t.gl.PixelStoref(GL_PACK_SWAP_BYTES, v);
                  t.error("GL_PACK_SWAP_BYTES " + value);
                  t.integers(GL_PACK_SWAP_BYTES, 1, "GL_PACK_SWAP_BYTES after " + value);
                  t.gl.PixelStoref(GL_UNPACK_ROW_LENGTH, v);
                  t.error("GL_UNPACK_ROW_LENGTH " + value);
                  t.gl.PixelStoref(GL_PACK_ALIGNMENT, v);
                  t.error("GL_PACK_ALIGNMENT " + value);
                }
                t.integers(GL_UNPACK_ROW_LENGTH, 1, "GL_UNPACK_ROW_LENGTH");
                t.integers(GL_PACK_ALIGNMENT, 1, "GL_PACK_ALIGNMENT");
              }}});
}

// Light names far from GL_LIGHT0 (the subtraction overflowed an int).
TEST(FuzzFindingsVsMesa, LightNamesFarFromLight0) {
  run_table({{"glLight*(0x80000000 and others)", [](Trace& t) {
                for (GLenum light : {0x80000000u, 0xffffffffu, 0x7fffffffu, GLenum(GL_LIGHT0 - 1),
                                     GLenum(GL_LIGHT0 + 8)}) {
                  const std::string name = error_name(light);
                  t.gl.Lightf(light, GL_SPOT_EXPONENT, 1.0f);
                  t.error("glLightf(" + name + ")", GL_INVALID_ENUM);
                  GLfloat v[4] = {-7.0f, -7.0f, -7.0f, -7.0f};
                  t.gl.GetLightfv(light, GL_AMBIENT, v);
                  t.error("glGetLightfv(" + name + ")", GL_INVALID_ENUM);
                  t.note("glGetLightfv(" + name + ") wrote", float_bits(v[0]));
                }
              }}});
}

// glCallLists(GL_FLOAT): names are the floats cast to GLint (truncated;
// NaN and out-of-range values become 0x80000000). Each candidate name holds
// a list setting its own line width, so the width tells which one ran.
TEST(FuzzFindingsVsMesa, CallListsFloatNamesOutOfRange) {
  run_table({{"glCallLists(GL_FLOAT, NaN, -2.7, 4e9, ...)", [](Trace& t) {
                const GLuint names[] = {0xfffffffdu, 0xfffffffeu, 0x80000000u, 4000000000u, 2u, 3u};
                for (size_t i = 0; i < 6; ++i) {
                  t.gl.NewList(names[i], GL_COMPILE);
                  t.gl.LineWidth(float(2 + i));
                  t.gl.EndList();
                }
                t.error("setup");
                for (float v : {-2.7f, 2.7f, kNaN, kHuge, -kHuge, 4e9f, -3e9f, -0.5f, kInf}) {
                  t.gl.LineWidth(1.0f);
                  t.gl.CallLists(1, GL_FLOAT, &v);
                  t.error("glCallLists(" + float_bits(v) + ")");
                  t.floats(GL_LINE_WIDTH, 1, "list run for " + float_bits(v));
                }
              }}});
}

// glCallList between a compiled glBegin and glEnd (legal, GL 1.x 2.6.3):
// the primitive is split around the called list, as in Mesa, and both
// parts are drawn. Compiling this used to index the empty primitive list of
// the node after the split.
TEST(FuzzFindingsVsMesa, CallListInsideCompiledBeginEnd) {
  run_table({{"glNewList; glBegin; glVertex x3; glCallList; glVertex x3; glEnd", [](Trace& t) {
                t.gl.NewList(2, GL_COMPILE);
                t.gl.EndList();
                t.gl.NewList(1, GL_COMPILE);
                t.gl.Begin(GL_TRIANGLES);
                t.gl.Vertex2f(-1.0f, -1.0f);
                t.gl.Vertex2f(0.0f, -1.0f);
                t.gl.Vertex2f(-1.0f, 0.0f);
                t.gl.CallList(2);
                t.gl.Vertex2f(0.0f, 0.0f);
                t.gl.Vertex2f(1.0f, 0.0f);
                t.gl.Vertex2f(0.0f, 1.0f);
                t.gl.End();
                t.gl.EndList();
                t.error("compile");
                t.gl.CallList(1);
                t.error("execute");
                std::vector<uint32_t> pixels(16 * 16, 0);
                t.gl.ReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
                std::string image;
                for (uint32_t p : pixels) image += p == 0 ? '.' : p == 0xffffffffu ? 'w' : '?';
                t.note("pixels", image);
              }}});
}

// GL_LIST_BASE and GL_LIST_INDEX of names past INT_MAX (converting them
// to GLint was undefined).
TEST(FuzzFindingsVsMesa, ListNamesPastIntMax) {
  run_table({{"glListBase / glNewList(0xdb25e900)", [](Trace& t) {
                for (GLuint name : {0x80000000u, 0xdb25e900u, 0xffffffffu}) {
                  t.gl.ListBase(name);
                  t.integers(GL_LIST_BASE, 1, "GL_LIST_BASE");
                  t.floats(GL_LIST_BASE, 1, "GL_LIST_BASE");
                  t.doubles(GL_LIST_BASE, 1, "GL_LIST_BASE");
                  t.gl.NewList(name, GL_COMPILE);
                  t.integers(GL_LIST_INDEX, 1, "GL_LIST_INDEX");
                  t.floats(GL_LIST_INDEX, 1, "GL_LIST_INDEX");
                  t.gl.EndList();
                  t.error("queries");
                }
              }}});
}

// GL_LIGHT_MODEL_COLOR_CONTROL given as a float that is no enum: negative,
// NaN, a fraction next to a valid value.
TEST(FuzzFindingsVsMesa, LightModelColorControlFloats) {
  run_table({{"glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, ...)", [](Trace& t) {
                const float kSeparate = float(GL_SEPARATE_SPECULAR_COLOR);
                for (float v : {-2147483648.0f, kNaN, kInf, kSeparate + 0.5f, kSeparate - 0.25f, kSeparate,
                                float(GL_SINGLE_COLOR)}) {
                  t.gl.LightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, v);
                  t.error("glLightModelf(" + float_bits(v) + ")");
                  t.integers(GL_LIGHT_MODEL_COLOR_CONTROL, 1, "after " + float_bits(v));
                }
                const GLint bad[] = {-2147483647 - 1};
                t.gl.LightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, bad);
                t.error("glLightModeliv(INT_MIN)");
              }}});
}

// glGetLightiv of positions and directions beyond int (the cast was
// undefined; Mesa's (GLint) cast gives INT_MIN on x86).
TEST(FuzzFindingsVsMesa, GetLightivBeyondInt) {
  run_table({{"glGetLightiv(GL_POSITION, GL_SPOT_DIRECTION) of huge values", [](Trace& t) {
                const GLfloat position[] = {1e30f, kNaN, -3e9f, 2.5f};
                const GLfloat direction[] = {-kInf, 2147483520.0f, -2.7f, 0.0f};
                t.gl.Lightfv(GL_LIGHT1, GL_POSITION, position);
                t.gl.Lightfv(GL_LIGHT1, GL_SPOT_DIRECTION, direction);
                t.error("setup");
                GLint v[4] = {7, 7, 7, 7};
                t.gl.GetLightiv(GL_LIGHT1, GL_POSITION, v);
                t.note("GL_POSITION", std::to_string(v[0]) + " " + std::to_string(v[1]) + " " +
                                          std::to_string(v[2]) + " " + std::to_string(v[3]));
                t.gl.GetLightiv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
                t.note("GL_SPOT_DIRECTION", std::to_string(v[0]) + " " + std::to_string(v[1]) + " " +
                                                std::to_string(v[2]));
                t.error("queries");
              }}});
}

// glGetIntegerv of float state beyond int rounds as Mesa's IROUND
// (lroundf): 5e9 wraps, NaN and infinities give 0.
TEST(FuzzFindingsVsMesa, GetIntegervOfHugeFloats) {
  run_table({{"glPolygonOffset / glLineWidth huge, then glGetIntegerv", [](Trace& t) {
                for (float v : {2.5f, -2.5f, 0.49999997f, 3e9f, 5e9f, -3e9f, kNaN, kInf, -kHuge}) {
                  t.gl.PolygonOffset(v, -v);
                  t.integers(GL_POLYGON_OFFSET_FACTOR, 1, "factor " + float_bits(v));
                  t.integers(GL_POLYGON_OFFSET_UNITS, 1, "units " + float_bits(-v));
                  t.gl.LineWidth(v);
                  t.integers(GL_LINE_WIDTH, 1, "line width " + float_bits(v));
                  t.error("after " + float_bits(v));
                }
              }}});
}

// A list whose last commands are attributes (glColor, glNormal) outside
// glBegin/glEnd still makes them current when it runs, as Mesa's ATTR
// opcodes do; so does one with a state command after them.
TEST(FuzzFindingsVsMesa, AttributeOnlyListsSetCurrentValues) {
  run_table({{"attribute-only lists", [](Trace& t) {
                t.gl.NewList(1, GL_COMPILE);
                t.gl.Color3f(1.0f, 0.0f, 0.0f);
                t.gl.Normal3f(0.0f, 1.0f, 0.0f);
                t.gl.EndList();
                t.gl.NewList(2, GL_COMPILE);
                t.gl.Color4f(0.0f, 0.5f, 1.0f, 0.25f);
                t.gl.ShadeModel(GL_FLAT);
                t.gl.EndList();
                t.floats(GL_CURRENT_COLOR, 4, "before");
                t.gl.CallList(1);
                t.floats(GL_CURRENT_COLOR, 4, "after list 1");
                t.floats(GL_CURRENT_NORMAL, 3, "normal after list 1");
                t.gl.CallList(2);
                t.floats(GL_CURRENT_COLOR, 4, "after list 2");
                t.integers(GL_SHADE_MODEL, 1, "shade model after list 2");
                t.error("no errors", GL_NO_ERROR);
              }}});
}

// glClipPlane/glGetClipPlane with enums far from GL_CLIP_PLANE0 (the
// subtraction overflowed an int), and glPolygonStipple(NULL) between
// glBegin and glEnd, which must still be GL_INVALID_OPERATION.
TEST(FuzzFindingsVsMesa, ClipPlaneNamesAndNullStippleInsideBeginEnd) {
  run_table({{"far clip plane names, null stipple", [](Trace& t) {
                const GLdouble eq[4] = {1.0, 0.0, 0.0, 0.0};
                for (GLenum plane : {GLenum(0x80000000u), GLenum(0xffffffffu), GLenum(0x7fffffffu)}) {
                  t.gl.ClipPlane(plane, eq);
                  t.error("glClipPlane(" + std::to_string(plane) + ")", GL_INVALID_ENUM);
                  GLdouble out[4];
                  t.gl.GetClipPlane(plane, out);
                  t.error("glGetClipPlane(" + std::to_string(plane) + ")", GL_INVALID_ENUM);
                }
                t.gl.Begin(GL_TRIANGLES);
                t.gl.PolygonStipple(nullptr);
                t.gl.End();
                t.error("glPolygonStipple(NULL) inside glBegin/glEnd", GL_INVALID_OPERATION);
              }}});
}

// What a list holds of glBegin/glEnd misuse, as Mesa's dlist.c/vbo_save
// compile it: a command illegal between a compiled glBegin and glEnd is
// compiled as GL_INVALID_OPERATION (raised each time the list runs, and at
// once under GL_COMPILE_AND_EXECUTE); a bad glBegin mode as
// GL_INVALID_ENUM; loose vertices and a glEnd outside a compiled glBegin
// as themselves, so such lists continue the primitive they are called in;
// a list that draws, called between glBegin and glEnd, is an error.
std::string probe_image(Trace& t) {
  std::vector<uint32_t> pixels(16 * 16, 0);
  t.gl.ReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  std::string image;
  for (uint32_t p : pixels) image += p == 0 ? '.' : p == 0xff00ff00u ? 'g' : p == 0xff0000ffu ? 'r' : '?';
  return image;
}

void loose_green_quad(Trace& t) {
  t.gl.Color4f(0.0f, 1.0f, 0.0f, 1.0f);
  t.gl.Vertex2f(-1.0f, -1.0f);
  t.gl.Vertex2f(1.0f, -1.0f);
  t.gl.Vertex2f(1.0f, 1.0f);
  t.gl.Vertex2f(-1.0f, 1.0f);
}

TEST(FuzzFindingsVsMesa, ListsCompileBeginEndMisuseAsMesa) {
  run_table({
      {"illegal commands compiled between glBegin and glEnd", [](Trace& t) {
         for (GLenum mode : {GLenum(GL_COMPILE), GLenum(GL_COMPILE_AND_EXECUTE)}) {
           t.gl.NewList(1, mode);
           t.gl.Begin(GL_POINTS);
           t.gl.LineWidth(5.0f);
           t.gl.Clear(GL_COLOR_BUFFER_BIT);
           t.gl.Rectf(0.0f, 0.0f, 1.0f, 1.0f);
           t.gl.ClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
           t.gl.End();
           t.gl.EndList();
           t.error("compile " + error_name(mode));
           t.gl.CallList(1);
           t.error("run " + error_name(mode));
           t.floats(GL_LINE_WIDTH, 1, "line width");
         }
       }},
      {"a list of commands called between glBegin and glEnd", [](Trace& t) {
         t.gl.NewList(1, GL_COMPILE);
         t.gl.AlphaFunc(GL_LESS, 0.5f);
         t.gl.EndList();
         t.gl.Begin(GL_POINTS);
         t.gl.CallList(1);
         t.gl.End();
         t.error("glCallList inside glBegin/glEnd");
         t.integers(GL_ALPHA_TEST_FUNC, 1, "alpha func");
       }},
      {"loose vertices called between glBegin and glEnd", [](Trace& t) {
         t.gl.NewList(1, GL_COMPILE);
         loose_green_quad(t);
         t.gl.EndList();
         t.gl.Begin(GL_QUADS);
         t.gl.CallList(1);
         t.gl.End();
         t.error("called inside");
         t.note("pixels", probe_image(t));
         t.gl.Clear(GL_COLOR_BUFFER_BIT);
         t.gl.NewList(2, GL_COMPILE_AND_EXECUTE);  // nested: glCallList in a compiled glBegin
         t.gl.Begin(GL_QUADS);
         t.gl.CallList(1);
         t.gl.End();
         t.gl.EndList();
         t.note("pixels compiling", probe_image(t));
         t.gl.Clear(GL_COLOR_BUFFER_BIT);
         t.gl.CallList(2);
         t.error("list 2");
         t.note("pixels of list 2", probe_image(t));
       }},
      {"a drawing list called between glBegin and glEnd", [](Trace& t) {
         t.gl.NewList(1, GL_COMPILE);
         loose_green_quad(t);
         t.gl.Color4f(1.0f, 0.0f, 0.0f, 1.0f);
         t.gl.Rectf(-1.0f, -1.0f, 1.0f, 1.0f);
         t.gl.EndList();
         t.gl.Begin(GL_QUADS);
         t.gl.CallList(1);
         t.gl.End();
         t.error("glRect in a list called inside glBegin/glEnd");
         t.note("pixels", probe_image(t));
       }},
      {"glBegin, vertices and glEnd in separate lists", [](Trace& t) {
         t.gl.NewList(1, GL_COMPILE);
         t.gl.Begin(GL_QUADS);
         t.gl.EndList();
         t.gl.NewList(2, GL_COMPILE);
         loose_green_quad(t);
         t.gl.EndList();
         t.gl.NewList(3, GL_COMPILE);
         t.gl.End();
         t.gl.EndList();
         t.error("compile");
         t.gl.Begin(GL_QUADS);
         t.gl.CallList(1);
         t.error("list 1 inside glBegin");
         t.gl.CallList(2);
         t.gl.CallList(3);
         t.error("lists 2 and 3");
         t.note("pixels", probe_image(t));
       }},
      {"bad glBegin mode in a list", [](Trace& t) {
         t.gl.NewList(1, GL_COMPILE_AND_EXECUTE);
         t.gl.Begin(10000);
         loose_green_quad(t);
         t.gl.End();
         t.gl.EndList();
         t.error("compile and execute");
         t.gl.Clear(GL_COLOR_BUFFER_BIT);
         t.gl.CallList(1);
         t.error("run");
         t.note("pixels", probe_image(t));
       }},
      {"the fuzzer's reproducer: glLineWidth list called in a compiled triangle", [](Trace& t) {
         t.gl.NewList(2, GL_COMPILE);
         t.gl.LineWidth(5.0f);
         t.gl.EndList();
         t.gl.NewList(1, GL_COMPILE);
         t.gl.Begin(GL_TRIANGLES);
         t.gl.Color4f(0.0f, 1.0f, 0.0f, 1.0f);
         t.gl.Vertex2f(-1.0f, -1.0f);
         t.gl.Vertex2f(1.0f, -1.0f);
         t.gl.CallList(2);
         t.gl.Vertex2f(0.0f, 1.0f);
         t.gl.End();
         t.gl.EndList();
         t.gl.CallList(1);
         t.error("run");
         t.floats(GL_LINE_WIDTH, 1, "line width");
         t.note("pixels", probe_image(t));
       }},
  });
}

// glDrawPixels at window positions near INT_MIN and INT_MAX, with and
// without the skips: the clip to the window overflowed int (UBSan). The
// image lands only where it is inside the window: a green one drawn at
// (-2^31 + 2, y) is nothing, as on Mesa.
TEST(FuzzFindingsVsMesa, DrawPixelsAtExtremeWindowPositions) {
  run_table({{"glDrawPixels near the int limits", [](Trace& t) {
                std::vector<uint32_t> green(8 * 8, 0xff00ff00u);
                const GLint kMin = std::numeric_limits<GLint>::min();
                const GLint kMax = std::numeric_limits<GLint>::max();
                const GLint positions[][2] = {{kMin, 3}, {kMin + 2, 3}, {3, kMin}, {kMax - 2, 3},
                                              {3, kMax - 1}, {kMax, kMax}, {-4, -5}};
                for (const auto& p : positions) {
                  const std::string at = std::to_string(p[0]) + "," + std::to_string(p[1]);
                  t.gl.Clear(GL_COLOR_BUFFER_BIT);
                  t.gl.WindowPos2i(p[0], p[1]);
                  t.gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
                  t.gl.DrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, green.data());
                  t.error("at " + at);
                  t.note("pixels at " + at, probe_image(t));
                  t.gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 8);
                  t.gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, kMax - 4);
                  t.gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
                  t.error("with a huge skip at " + at);
                  t.gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
                }
              }}});
}

}  // namespace
}  // namespace fgltest
