// Share groups through OSMesaCreateContextExt's sharelist, against Mesa:
// display lists and buffer objects made in one context are seen, drawn and
// deleted from the others of its group, and from no context outside it.
// Also the single colour buffer of an OSMesa context (glDrawBuffer and
// glReadBuffer names, their errors and what they read). The expectation is
// Mesa's trace in the same run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr int kSize = 24;

struct Bound {
  OSMesaContext ctx = nullptr;
  std::vector<uint32_t> pixels = std::vector<uint32_t>(kSize * kSize);
};

bool bind(const GLDispatch& gl, Bound& b) {
  return gl.OSMesaMakeCurrent(b.ctx, b.pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize);
}

// What the current context shows of the group's objects: names, and the
// image a list and a buffer-object array draw.
void observe(const GLDispatch& gl, Trace& t, GLuint base, GLuint buffer, const std::string& who) {
  t.note(who + " glIsList(base)", std::to_string(gl.IsList(base)));
  t.note(who + " glIsList(base + 1)", std::to_string(gl.IsList(base + 1)));
  t.note(who + " glIsBuffer", std::to_string(gl.IsBuffer(buffer)));
  gl.ClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.CallList(base + 1);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.VertexPointer(2, GL_FLOAT, 0, nullptr);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  std::vector<uint32_t> image(kSize * kSize);
  gl.ReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  std::string hex;
  for (uint32_t v : image) hex += std::to_string(v) + ",";
  t.note(who + " image", hex);
  t.error(who + " draws");
}

void share_group_script(const GLDispatch& gl, Trace& t) {
  Bound first, second, third, alone;
  first.ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  ASSERT_TRUE(first.ctx && bind(gl, first));
  const GLuint base = gl.GenLists(2);
  gl.NewList(base, GL_COMPILE);
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(1.0f, 0.5f, 0.0f);
  gl.Vertex2f(-0.9f, -0.9f);
  gl.Color3f(0.0f, 0.5f, 1.0f);
  gl.Vertex2f(0.9f, -0.6f);
  gl.Color3f(0.5f, 1.0f, 0.5f);
  gl.Vertex2f(0.0f, 0.9f);
  gl.End();
  gl.EndList();
  gl.NewList(base + 1, GL_COMPILE);
  gl.ShadeModel(GL_FLAT);
  gl.CallList(base);
  gl.ShadeModel(GL_SMOOTH);
  gl.Color4f(0.9f, 0.9f, 0.9f, 1.0f);
  gl.EndList();
  GLuint buffer = 0;
  gl.GenBuffers(1, &buffer);
  static const float kTriangle[] = {-0.5f, 0.2f, 0.8f, 0.9f, 0.6f, 0.1f};
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof kTriangle, kTriangle, GL_STATIC_DRAW);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);

  second.ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, first.ctx);
  third.ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, second.ctx);  // transitively
  alone.ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  ASSERT_TRUE(second.ctx && third.ctx && alone.ctx);
  ASSERT_TRUE(bind(gl, second));
  observe(gl, t, base, buffer, "second");
  // A name made in one context is taken in all: glGenLists skips it.
  t.note("second glGenLists(1)", std::to_string(gl.GenLists(1) - base));
  ASSERT_TRUE(bind(gl, alone));
  t.note("alone glGenLists(1)", std::to_string(gl.GenLists(1)));
  observe(gl, t, base, buffer, "alone");
  ASSERT_TRUE(bind(gl, third));
  observe(gl, t, base, buffer, "third");
  gl.DeleteLists(base + 1, 1);
  gl.DeleteBuffers(1, &buffer);
  ASSERT_TRUE(bind(gl, first));
  observe(gl, t, base, buffer, "first after deletes");
  gl.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  gl.OSMesaDestroyContext(first.ctx);  // the group outlives it
  ASSERT_TRUE(bind(gl, second));
  observe(gl, t, base, buffer, "second after the first is destroyed");
  gl.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  for (Bound* b : {&second, &third, &alone}) gl.OSMesaDestroyContext(b->ctx);
}

// The two libraries' traces of `script`, compared line by line.
void expect_same_as_mesa_with_contexts(void (*script)(const GLDispatch&, Trace&)) {
  if (!both_loaded()) return;
  Trace fixedgl(implementations().fixedgl, false), mesa(implementations().mesa, true);
  script(implementations().fixedgl, fixedgl);
  script(implementations().mesa, mesa);
  ASSERT_EQ(fixedgl.lines.size(), mesa.lines.size());
  for (size_t i = 0; i < mesa.lines.size(); ++i) {
    EXPECT_EQ(fixedgl.lines[i].label, mesa.lines[i].label);
    EXPECT_EQ(fixedgl.lines[i].value, mesa.lines[i].value) << mesa.lines[i].label;
  }
}

TEST(ShareGroupVsMesa, ListsAndBuffersAreSharedThroughSharelist) {
  expect_same_as_mesa_with_contexts(&share_group_script);
}

// An OSMesa buffer is single: GL_BACK names the front, a right buffer is
// GL_INVALID_OPERATION, and what each readable name reads.
TEST(ShareGroupVsMesa, OSMesaHasOneColorBuffer) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    const GLenum names[] = {GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT,
                            GL_FRONT_AND_BACK, GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT,
                            GL_AUX0, GL_NONE, 0x8CE0 /* GL_COLOR_ATTACHMENT0 */, GL_DEPTH};
    for (GLenum name : names) {
      gl.DrawBuffer(name);
      t.error("glDrawBuffer(" + error_name(name) + ")");
      t.integers(GL_DRAW_BUFFER, 1, "GL_DRAW_BUFFER");
      gl.ReadBuffer(name);
      t.error("glReadBuffer(" + error_name(name) + ")");
      t.integers(GL_READ_BUFFER, 1, "GL_READ_BUFFER");
    }
    t.booleans(GL_DOUBLEBUFFER, 1, "GL_DOUBLEBUFFER");
    // Drawn through GL_BACK and GL_FRONT_AND_BACK, read through GL_BACK.
    gl.DrawBuffer(GL_BACK);
    gl.ClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.DrawBuffer(GL_FRONT_AND_BACK);
    gl.Color4f(1.0f, 0.0f, 0.5f, 1.0f);
    gl.Rectf(-0.5f, -0.5f, 0.5f, 0.5f);
    gl.ReadBuffer(GL_BACK);
    uint32_t px[2] = {0, 0};
    gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &px[0]);
    gl.ReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &px[1]);
    t.note("pixels", std::to_string(px[0]) + " " + std::to_string(px[1]));
    t.error("readback");
  });
}

}  // namespace
}  // namespace fgltest
