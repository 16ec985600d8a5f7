// GL 1.3 multitexture state, queries and errors against Mesa: the same calls
// in a FixedGL and a Mesa context, every glGetError and query compared
// (support/dual_gl.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

constexpr GLenum kBadEnum = 0x1234;

GLenum unit(int u) { return GLenum(GL_TEXTURE0 + u); }

// The per-unit state a unit answers while it is active.
void query_unit(Trace& t, int u, const std::string& what) {
  t.gl.ActiveTexture(unit(u));
  const std::string l = what + " unit " + std::to_string(u);
  t.integers(GL_ACTIVE_TEXTURE, 1, l + " active");
  t.is_enabled(GL_TEXTURE_1D, l + " 1d");
  t.is_enabled(GL_TEXTURE_2D, l + " 2d");
  t.is_enabled(GL_TEXTURE_GEN_S, l + " gen s");
  t.is_enabled(GL_TEXTURE_GEN_T, l + " gen t");
  t.integers(GL_TEXTURE_BINDING_1D, 1, l + " binding 1d");
  t.integers(GL_TEXTURE_BINDING_2D, 1, l + " binding 2d");
  t.floats(GL_CURRENT_TEXTURE_COORDS, 4, l + " current texcoord");
  t.floats(GL_TEXTURE_MATRIX, 16, l + " matrix");
  t.integers(GL_TEXTURE_STACK_DEPTH, 1, l + " stack depth");
  GLint mode = -7;
  t.gl.GetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  t.note(l + " env mode", std::to_string(mode));
  GLfloat color[4] = {-7, -7, -7, -7};
  t.gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  for (float f : color) t.note(l + " env color", float_bits(f));
  GLint gen = -7;
  t.gl.GetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &gen);
  t.note(l + " gen mode", std::to_string(gen));
  t.error(l + " queries");
}

void query_all_units(Trace& t, const std::string& what) {
  for (int u = 0; u < 8; ++u) query_unit(t, u, what);
  t.gl.ActiveTexture(GL_TEXTURE0);
}

// Distinct state on units 1, 2 and 5.
void set_units(Trace& t) {
  t.gl.ActiveTexture(GL_TEXTURE1);
  t.gl.BindTexture(GL_TEXTURE_2D, 7);
  t.gl.Enable(GL_TEXTURE_2D);
  t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  t.gl.MatrixMode(GL_TEXTURE);
  t.gl.Translatef(0.5f, 0.25f, 0.0f);
  t.gl.ActiveTexture(GL_TEXTURE2);
  t.gl.BindTexture(GL_TEXTURE_1D, 8);
  t.gl.Enable(GL_TEXTURE_1D);
  t.gl.Enable(GL_TEXTURE_GEN_S);
  t.gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  const float color[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  t.gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  t.gl.PushMatrix();  // unit 2's stack
  t.gl.Scalef(2.0f, 3.0f, 4.0f);
  t.gl.ActiveTexture(GL_TEXTURE5);
  t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  t.gl.Enable(GL_TEXTURE_GEN_T);
  t.gl.MatrixMode(GL_MODELVIEW);
  t.error("set units");
}

TEST(MultitextureVsMesa, LimitsAndDefaults) {
  expect_same_as_mesa([](Trace& t) {
    t.integers(GL_MAX_TEXTURE_UNITS, 1, "max units");
    t.integers(GL_ACTIVE_TEXTURE, 1, "active");
    t.integers(GL_CLIENT_ACTIVE_TEXTURE, 1, "client active");
    query_all_units(t, "defaults");
  });
}

TEST(MultitextureVsMesa, UnitErrors) {
  expect_same_as_mesa([](Trace& t) {
    t.gl.ActiveTexture(kBadEnum);
    t.error("active bad", GL_INVALID_ENUM);
    t.gl.ActiveTexture(unit(500));
    t.error("active far", GL_INVALID_ENUM);
    t.gl.ActiveTexture(GL_TEXTURE0 - 1);
    t.error("active below", GL_INVALID_ENUM);
    t.integers(GL_ACTIVE_TEXTURE, 1, "active after errors");
    t.gl.ClientActiveTexture(unit(8));
    t.error("client active past max", GL_INVALID_ENUM);
    t.gl.ClientActiveTexture(kBadEnum);
    t.error("client active bad", GL_INVALID_ENUM);
    t.integers(GL_CLIENT_ACTIVE_TEXTURE, 1, "client active after errors");
    t.gl.ActiveTexture(GL_TEXTURE7);
    t.error("active last");
    t.gl.ClientActiveTexture(GL_TEXTURE7);
    t.error("client active last");
    t.integers(GL_ACTIVE_TEXTURE, 1, "active last");
    t.integers(GL_CLIENT_ACTIVE_TEXTURE, 1, "client active last");
    t.gl.Begin(GL_TRIANGLES);
    t.gl.ActiveTexture(GL_TEXTURE1);
    t.gl.End();
    t.error("active inside begin", GL_INVALID_OPERATION);
    t.gl.Begin(GL_TRIANGLES);
    t.gl.ClientActiveTexture(GL_TEXTURE2);
    t.gl.End();
    t.error("client active inside begin", GL_INVALID_OPERATION);
    t.integers(GL_CLIENT_ACTIVE_TEXTURE, 1, "client active after begin");
    t.integers(GL_ACTIVE_TEXTURE, 1, "active after begin");
    // Combine sources of any unit (ARB_texture_env_crossbar), none past it.
    t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x8570);
    t.gl.TexEnvi(GL_TEXTURE_ENV, 0x8580, GLint(GL_TEXTURE5));
    t.error("crossbar source");
    GLint src = -7;
    t.gl.GetTexEnviv(GL_TEXTURE_ENV, 0x8580, &src);
    t.note("crossbar source", std::to_string(src));
    t.gl.TexEnvi(GL_TEXTURE_ENV, 0x8581, GLint(unit(8)));
    t.error("source past max", GL_INVALID_ENUM);
  });
}

TEST(MultitextureVsMesa, PerUnitState) {
  expect_same_as_mesa([](Trace& t) {
    set_units(t);
    query_all_units(t, "set");
    // glMatrixMode(GL_TEXTURE) follows the active unit.
    t.gl.MatrixMode(GL_TEXTURE);
    t.gl.ActiveTexture(GL_TEXTURE2);
    t.gl.PopMatrix();
    t.gl.PopMatrix();
    t.error("pop below unit 2's bottom", GL_STACK_UNDERFLOW);
    t.gl.ActiveTexture(GL_TEXTURE3);
    for (int i = 0; i < 10; ++i) t.gl.PushMatrix();
    t.error("push past unit 3's top", GL_STACK_OVERFLOW);
    t.gl.MatrixMode(GL_MODELVIEW);
    query_all_units(t, "stacks");
    // Deleting a texture unbinds it from every unit.
    const GLuint names[2] = {7, 8};
    t.gl.DeleteTextures(2, names);
    query_all_units(t, "deleted");
  });
}

TEST(MultitextureVsMesa, CurrentCoordinates) {
  expect_same_as_mesa([](Trace& t) {
    const GLshort sv[4] = {1, -2, 3, 4};
    const GLint iv[4] = {5, 6, -7, 8};
    const GLfloat fv[4] = {0.5f, 1.5f, 2.5f, 3.5f};
    const GLdouble dv[4] = {0.25, 1e-3, 7.0, -2.0};
    t.gl.MultiTexCoord1s(GL_TEXTURE1, 3);
    t.gl.MultiTexCoord2iv(GL_TEXTURE2, iv);
    t.gl.MultiTexCoord3fv(GL_TEXTURE3, fv);
    t.gl.MultiTexCoord4dv(GL_TEXTURE4, dv);
    t.gl.MultiTexCoord4sv(GL_TEXTURE5, sv);
    t.gl.MultiTexCoord3d(GL_TEXTURE6, 1.0, 2.0, 3.0);
    t.gl.MultiTexCoord2f(unit(15), 9.0f, 10.0f);  // unit 7: the low three bits
    t.gl.MultiTexCoord1fARB(kBadEnum, 11.0f);      // unit 4 likewise, no error
    t.error("multitexcoord");
    t.gl.TexCoord2f(0.125f, 0.875f);
    query_all_units(t, "current");
    t.gl.ActiveTexture(GL_TEXTURE3);
    t.gl.RasterPos2f(0.0f, 0.0f);
    t.floats(GL_CURRENT_RASTER_TEXTURE_COORDS, 4, "raster texcoord unit 3");
    // A texture matrix on a disabled unit and on an enabled one.
    t.gl.MatrixMode(GL_TEXTURE);
    t.gl.Translatef(1.0f, 2.0f, 3.0f);
    t.gl.ActiveTexture(GL_TEXTURE1);
    t.gl.Scalef(2.0f, 4.0f, 8.0f);
    t.gl.Enable(GL_TEXTURE_2D);
    t.gl.MatrixMode(GL_MODELVIEW);
    t.gl.RasterPos2f(0.0f, 0.0f);
    for (int u : {1, 3}) {
      t.gl.ActiveTexture(unit(u));
      t.floats(GL_CURRENT_RASTER_TEXTURE_COORDS, 4, "matrix raster texcoord unit " + std::to_string(u));
    }
  });
}

TEST(MultitextureVsMesa, ClientArraysPerUnit) {
  expect_same_as_mesa([](Trace& t) {
    static const GLfloat a0[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const GLshort a3[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    t.gl.ClientActiveTexture(GL_TEXTURE3);
    t.gl.TexCoordPointer(3, GL_SHORT, 6, a3);
    t.gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    t.gl.ClientActiveTexture(GL_TEXTURE0);
    t.gl.TexCoordPointer(2, GL_FLOAT, 0, a0);
    for (int u : {0, 3, 5}) {
      t.gl.ClientActiveTexture(unit(u));
      const std::string l = "array unit " + std::to_string(u);
      t.integers(GL_CLIENT_ACTIVE_TEXTURE, 1, l + " client active");
      t.integers(GL_TEXTURE_COORD_ARRAY_SIZE, 1, l + " size");
      t.integers(GL_TEXTURE_COORD_ARRAY_TYPE, 1, l + " type");
      t.integers(GL_TEXTURE_COORD_ARRAY_STRIDE, 1, l + " stride");
      t.is_enabled(GL_TEXTURE_COORD_ARRAY, l + " enabled");
      void* p = nullptr;
      t.gl.GetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
      t.note(l + " pointer", p == a0 ? "a0" : p == a3 ? "a3" : p ? "other" : "null");
    }
    // glPushClientAttrib saves every unit's array and the client active unit.
    t.gl.ClientActiveTexture(GL_TEXTURE3);
    t.gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    t.gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    t.gl.ClientActiveTexture(GL_TEXTURE6);
    t.gl.TexCoordPointer(4, GL_DOUBLE, 0, a0);
    t.gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    t.gl.PopClientAttrib();
    t.integers(GL_CLIENT_ACTIVE_TEXTURE, 1, "client active after pop");
    for (int u : {3, 6}) {
      t.gl.ClientActiveTexture(unit(u));
      const std::string l = "popped unit " + std::to_string(u);
      t.integers(GL_TEXTURE_COORD_ARRAY_SIZE, 1, l + " size");
      t.is_enabled(GL_TEXTURE_COORD_ARRAY, l + " enabled");
    }
    t.error("arrays");
  });
}

TEST(MultitextureVsMesa, PushAttribSavesEveryUnit) {
  expect_same_as_mesa([](Trace& t) {
    set_units(t);
    t.gl.ActiveTexture(GL_TEXTURE4);
    t.gl.PushAttrib(GL_TEXTURE_BIT);
    t.gl.ActiveTexture(GL_TEXTURE1);
    t.gl.Disable(GL_TEXTURE_2D);
    t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    t.gl.BindTexture(GL_TEXTURE_2D, 9);
    t.gl.ActiveTexture(GL_TEXTURE6);
    t.gl.Enable(GL_TEXTURE_2D);
    t.gl.PopAttrib();
    t.integers(GL_ACTIVE_TEXTURE, 1, "active after texture pop");
    query_all_units(t, "texture pop");
    t.gl.PushAttrib(GL_ENABLE_BIT);
    t.gl.ActiveTexture(GL_TEXTURE2);
    t.gl.Disable(GL_TEXTURE_1D);
    t.gl.Disable(GL_TEXTURE_GEN_S);
    t.gl.ActiveTexture(GL_TEXTURE7);
    t.gl.Enable(GL_TEXTURE_1D);
    t.gl.PopAttrib();
    t.integers(GL_ACTIVE_TEXTURE, 1, "active after enable pop");
    query_all_units(t, "enable pop");
  });
}

TEST(MultitextureVsMesa, DisplayLists) {
  expect_same_as_mesa([](Trace& t) {
    t.gl.NewList(1, GL_COMPILE);
    t.gl.ActiveTexture(GL_TEXTURE2);
    t.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    t.gl.MultiTexCoord3f(GL_TEXTURE1, 1.0f, 2.0f, 3.0f);
    t.gl.Begin(GL_POINTS);
    t.gl.MultiTexCoord2f(GL_TEXTURE4, 4.0f, 5.0f);
    t.gl.Vertex2f(0.0f, 0.0f);
    t.gl.End();
    t.gl.EndList();
    t.error("compile");
    t.integers(GL_ACTIVE_TEXTURE, 1, "active after compile");
    query_all_units(t, "compiled");
    t.gl.CallList(1);
    t.integers(GL_ACTIVE_TEXTURE, 1, "active after call");
    query_all_units(t, "called");
  });
}

// Feedback reports unit 0's coordinate only, with unit 0 textured or not
// and other units textured, texgen and texture matrices on both, from
// immediate mode and a display list.
TEST(MultitextureVsMesa, FeedbackReportsUnitZero) {
  for (bool unit0_enabled : {false, true}) {
    expect_same_as_mesa([unit0_enabled](Trace& t) {
      const unsigned char texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 9};
      for (int u : {0, 1}) {
        t.gl.ActiveTexture(unit(u));
        t.gl.BindTexture(GL_TEXTURE_2D, GLuint(3 + u));
        t.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        if (u == 1 || unit0_enabled) t.gl.Enable(GL_TEXTURE_2D);
        t.gl.MatrixMode(GL_TEXTURE);
        t.gl.Scalef(2.0f + float(u), 0.5f, 1.0f);
        t.gl.MatrixMode(GL_MODELVIEW);
      }
      t.gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
      t.gl.Enable(GL_TEXTURE_GEN_S);  // unit 1's
      std::vector<GLfloat> buffer(512, -777.0f);
      t.gl.FeedbackBuffer(GLsizei(buffer.size()), GL_4D_COLOR_TEXTURE, buffer.data());
      t.gl.RenderMode(GL_FEEDBACK);
      t.gl.NewList(1, GL_COMPILE_AND_EXECUTE);
      t.gl.Begin(GL_TRIANGLES);
      for (int v = 0; v < 3; ++v) {
        t.gl.MultiTexCoord2f(GL_TEXTURE0, 0.25f * float(v), 0.5f);
        t.gl.MultiTexCoord3f(GL_TEXTURE1, 0.75f, 0.125f * float(v), 1.0f);
        t.gl.Vertex2f(v == 1 ? 0.5f : -0.5f, v == 2 ? 0.5f : -0.5f);
      }
      t.gl.End();
      t.gl.EndList();
      t.gl.CallList(1);
      t.gl.MultiTexCoord2f(GL_TEXTURE0, 0.3f, 0.6f);
      t.gl.RasterPos2f(0.1f, 0.1f);
      t.gl.PassThrough(1.0f);
      t.gl.DrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
      const GLint n = t.gl.RenderMode(GL_RENDER);
      t.note("values", std::to_string(n));
      for (GLint i = 0; i < n && i < GLint(buffer.size()); ++i) t.note("value", float_bits(buffer[size_t(i)]));
      t.error("feedback");
    });
  }
}

}  // namespace
}  // namespace fgltest
