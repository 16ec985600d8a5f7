// State queries against Mesa: implementation limits, values after the
// commands that set them, and the glGet type conversions (GL 1.x 6.1.2:
// colours and depths map linearly to integers, other floats round, anything
// non-zero is GL_TRUE). Each query goes through all four glGet*v where the
// conversion could differ. Strings such as GL_VENDOR differ legitimately
// and are not compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"

namespace fgltest {
namespace {

struct StateCase {
  std::string name;
  Script script;
  ContextSpec spec = {};
};

void run_table(const std::vector<StateCase>& cases) {
  for (const StateCase& c : cases) {
    SCOPED_TRACE(c.name);
    expect_same_as_mesa(c.script, c.spec);
  }
}

// The value through every glGet entry point.
void all_types(Trace& t, GLenum pname, int count, const std::string& label) {
  t.integers(pname, count, label);
  t.floats(pname, count, label);
  t.doubles(pname, count, label);
  t.booleans(pname, count, label);
  t.error(label + " queries", GL_NO_ERROR);
}

TEST(StateVsMesa, ImplementationLimitsMatch) {
  run_table({{"limits", [](Trace& t) {
                all_types(t, GL_MAX_MODELVIEW_STACK_DEPTH, 1, "GL_MAX_MODELVIEW_STACK_DEPTH");
                all_types(t, GL_MAX_PROJECTION_STACK_DEPTH, 1, "GL_MAX_PROJECTION_STACK_DEPTH");
                all_types(t, GL_MAX_TEXTURE_STACK_DEPTH, 1, "GL_MAX_TEXTURE_STACK_DEPTH");
                all_types(t, GL_MAX_VIEWPORT_DIMS, 2, "GL_MAX_VIEWPORT_DIMS");
                all_types(t, GL_SUBPIXEL_BITS, 1, "GL_SUBPIXEL_BITS");
                all_types(t, GL_LINE_WIDTH_RANGE, 2, "GL_LINE_WIDTH_RANGE");
                all_types(t, GL_ALIASED_LINE_WIDTH_RANGE, 2, "GL_ALIASED_LINE_WIDTH_RANGE");
                all_types(t, GL_LINE_WIDTH_GRANULARITY, 1, "GL_LINE_WIDTH_GRANULARITY");
                all_types(t, GL_POINT_SIZE_RANGE, 2, "GL_POINT_SIZE_RANGE");
                all_types(t, GL_ALIASED_POINT_SIZE_RANGE, 2, "GL_ALIASED_POINT_SIZE_RANGE");
                all_types(t, GL_POINT_SIZE_GRANULARITY, 1, "GL_POINT_SIZE_GRANULARITY");
                for (GLenum bits : {GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS})
                  t.integers(bits, 1, "colour bits " + error_name(bits));
              }}});
}

// The viewport starts as the drawable's size at the first MakeCurrent;
// glViewport clamps the size to GL_MAX_VIEWPORT_DIMS.
TEST(StateVsMesa, ViewportMatches) {
  run_table({
      {"after MakeCurrent, square", [](Trace& t) { all_types(t, GL_VIEWPORT, 4, "GL_VIEWPORT"); }},
      {"after MakeCurrent, 37x23",
       [](Trace& t) { all_types(t, GL_VIEWPORT, 4, "GL_VIEWPORT"); }, ContextSpec{24, 8, 37, 23}},
      {"after glViewport",
       [](Trace& t) {
         t.gl.Viewport(3, -2, 20, 10);
         all_types(t, GL_VIEWPORT, 4, "GL_VIEWPORT");
       }},
      {"after a glViewport larger than the maximum",
       [](Trace& t) {
         t.gl.Viewport(-5, 7, 100000, 30000);
         all_types(t, GL_VIEWPORT, 4, "GL_VIEWPORT");
       }},
  });
}

// glDepthRange clamps to [0,1]; the range converts to integers linearly.
TEST(StateVsMesa, DepthRangeMatches) {
  run_table({
      {"default", [](Trace& t) { all_types(t, GL_DEPTH_RANGE, 2, "GL_DEPTH_RANGE"); }},
      {"glDepthRange(-1, 2)",
       [](Trace& t) {
         t.gl.DepthRange(-1.0, 2.0);
         all_types(t, GL_DEPTH_RANGE, 2, "GL_DEPTH_RANGE");
       }},
      {"glDepthRange(0.25, 0.75)",
       [](Trace& t) {
         t.gl.DepthRange(0.25, 0.75);
         all_types(t, GL_DEPTH_RANGE, 2, "GL_DEPTH_RANGE");
       }},
      {"glDepthRange(1, 0)",
       [](Trace& t) {
         t.gl.DepthRange(1.0, 0.0);
         all_types(t, GL_DEPTH_RANGE, 2, "GL_DEPTH_RANGE");
       }},
  });
}

// Clear values: glClearColor/glClearDepth take clamped values (GL 1.x
// 4.2.3), the queries convert linearly.
TEST(StateVsMesa, ClearValuesMatch) {
  run_table({
      {"defaults",
       [](Trace& t) {
         all_types(t, GL_COLOR_CLEAR_VALUE, 4, "GL_COLOR_CLEAR_VALUE");
         all_types(t, GL_DEPTH_CLEAR_VALUE, 1, "GL_DEPTH_CLEAR_VALUE");
       }},
      {"in range",
       [](Trace& t) {
         t.gl.ClearColor(0.2f, 0.4f, 0.6f, 0.8f);
         t.gl.ClearDepth(0.3);
         all_types(t, GL_COLOR_CLEAR_VALUE, 4, "GL_COLOR_CLEAR_VALUE");
         all_types(t, GL_DEPTH_CLEAR_VALUE, 1, "GL_DEPTH_CLEAR_VALUE");
       }},
      {"depth out of range",
       [](Trace& t) {
         t.gl.ClearDepth(2.0);
         all_types(t, GL_DEPTH_CLEAR_VALUE, 1, "GL_DEPTH_CLEAR_VALUE (2.0)");
         t.gl.ClearDepth(-1.0);
         all_types(t, GL_DEPTH_CLEAR_VALUE, 1, "GL_DEPTH_CLEAR_VALUE (-1.0)");
       }},
  });
}

// glClearColor clamps to [0, 1] (GL 1.x 4.2.3), and so does the query
// (Mesa: for a fixed-point colour buffer, get.c GL_COLOR_CLEAR_VALUE).
TEST(StateVsMesa, ClearColorOutOfRangeIsClampedWhenQueried) {
  run_table({{"glClearColor(1.5, -0.5, 0.25, 2)", [](Trace& t) {
                t.gl.ClearColor(1.5f, -0.5f, 0.25f, 2.0f);
                all_types(t, GL_COLOR_CLEAR_VALUE, 4, "GL_COLOR_CLEAR_VALUE");
              }}});
}

// The current colour keeps what glColor converted (ubytes as u/255).
TEST(StateVsMesa, CurrentColorMatches) {
  run_table({
      {"default", [](Trace& t) { all_types(t, GL_CURRENT_COLOR, 4, "GL_CURRENT_COLOR"); }},
      {"glColor4ub",
       [](Trace& t) {
         t.gl.Color4ub(255, 128, 7, 0);
         all_types(t, GL_CURRENT_COLOR, 4, "GL_CURRENT_COLOR");
       }},
      {"glColor3ub then glColor4f",
       [](Trace& t) {
         t.gl.Color3ub(1, 254, 77);
         all_types(t, GL_CURRENT_COLOR, 4, "after glColor3ub");
         t.gl.Color4f(0.1f, 0.9f, 0.333f, 0.5f);
         all_types(t, GL_CURRENT_COLOR, 4, "after glColor4f");
       }},
      {"unclamped glColor4f",
       [](Trace& t) {
         t.gl.Color4f(2.0f, -1.0f, 0.5f, 0.25f);
         t.floats(GL_CURRENT_COLOR, 4, "GL_CURRENT_COLOR");
       }},
  });
}

// OSMesa's depth/stencil format choice as seen through GL_DEPTH_BITS and
// GL_STENCIL_BITS.
TEST(StateVsMesa, DepthAndStencilBitsMatchForEachContextFormat) {
  const int formats[][2] = {{16, 0}, {24, 0}, {24, 8}, {32, 0}, {16, 8}, {0, 0}, {8, 0}};
  std::vector<StateCase> cases;
  for (const auto& f : formats) {
    cases.push_back({"depth " + std::to_string(f[0]) + ", stencil " + std::to_string(f[1]),
                     [](Trace& t) {
                       t.integers(GL_DEPTH_BITS, 1, "GL_DEPTH_BITS");
                       t.integers(GL_STENCIL_BITS, 1, "GL_STENCIL_BITS");
                       t.error("queries", GL_NO_ERROR);
                     },
                     ContextSpec{f[0], f[1], 16, 16}});
  }
  run_table(cases);
}

TEST(StateVsMesa, WriteMasksAndEnablesMatch) {
  run_table({
      {"defaults",
       [](Trace& t) {
         all_types(t, GL_DEPTH_WRITEMASK, 1, "GL_DEPTH_WRITEMASK");
         all_types(t, GL_COLOR_WRITEMASK, 4, "GL_COLOR_WRITEMASK");
         t.is_enabled(GL_DEPTH_TEST, "GL_DEPTH_TEST");
         t.is_enabled(GL_CULL_FACE, "GL_CULL_FACE");
         t.is_enabled(GL_DITHER, "GL_DITHER");
         all_types(t, GL_DEPTH_TEST, 1, "GL_DEPTH_TEST");
         all_types(t, GL_DEPTH_FUNC, 1, "GL_DEPTH_FUNC");
         all_types(t, GL_SHADE_MODEL, 1, "GL_SHADE_MODEL");
         all_types(t, GL_CULL_FACE_MODE, 1, "GL_CULL_FACE_MODE");
         all_types(t, GL_FRONT_FACE, 1, "GL_FRONT_FACE");
         all_types(t, GL_MATRIX_MODE, 1, "GL_MATRIX_MODE");
       }},
      {"after setting them",
       [](Trace& t) {
         t.gl.DepthMask(GL_FALSE);
         t.gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
         t.gl.Enable(GL_DEPTH_TEST);
         t.gl.Enable(GL_CULL_FACE);
         t.gl.Disable(GL_DITHER);
         all_types(t, GL_DEPTH_WRITEMASK, 1, "GL_DEPTH_WRITEMASK");
         all_types(t, GL_COLOR_WRITEMASK, 4, "GL_COLOR_WRITEMASK");
         t.is_enabled(GL_DEPTH_TEST, "GL_DEPTH_TEST");
         t.is_enabled(GL_CULL_FACE, "GL_CULL_FACE");
         t.is_enabled(GL_DITHER, "GL_DITHER");
         all_types(t, GL_DEPTH_TEST, 1, "GL_DEPTH_TEST");
         t.gl.Disable(GL_DEPTH_TEST);
         t.is_enabled(GL_DEPTH_TEST, "GL_DEPTH_TEST after glDisable");
       }},
  });
}

TEST(StateVsMesa, PixelStoreValuesMatch) {
  run_table({
      {"defaults",
       [](Trace& t) {
         for (GLenum p : {GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
                          GL_PACK_SKIP_ROWS, GL_PACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST})
           t.integers(p, 1, "pixel store " + error_name(p));
       }},
      {"after glPixelStorei",
       [](Trace& t) {
         t.gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
         t.gl.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
         t.gl.PixelStorei(GL_PACK_ROW_LENGTH, 7);
         t.gl.PixelStorei(GL_PACK_SWAP_BYTES, 5);  // booleans store GL_TRUE
         t.error("glPixelStorei calls", GL_NO_ERROR);
         all_types(t, GL_PACK_ALIGNMENT, 1, "GL_PACK_ALIGNMENT");
         all_types(t, GL_UNPACK_ALIGNMENT, 1, "GL_UNPACK_ALIGNMENT");
         all_types(t, GL_PACK_ROW_LENGTH, 1, "GL_PACK_ROW_LENGTH");
         all_types(t, GL_PACK_SWAP_BYTES, 1, "GL_PACK_SWAP_BYTES");
       }},
      {"after glPixelStoref (rounds)",
       [](Trace& t) {
         t.gl.PixelStoref(GL_PACK_ROW_LENGTH, 6.5f);
         t.gl.PixelStoref(GL_PACK_SKIP_ROWS, 2.4f);
         t.error("glPixelStoref calls", GL_NO_ERROR);
         t.integers(GL_PACK_ROW_LENGTH, 1, "GL_PACK_ROW_LENGTH");
         t.integers(GL_PACK_SKIP_ROWS, 1, "GL_PACK_SKIP_ROWS");
       }},
      // GL 1.2's 3D-image parameters: glretrace's snapshots query them.
      {"image height and skip images",
       [](Trace& t) {
         for (GLenum p : {GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, GL_UNPACK_IMAGE_HEIGHT,
                          GL_UNPACK_SKIP_IMAGES})
           t.integers(p, 1, "default " + error_name(p));
         t.gl.PixelStorei(GL_PACK_IMAGE_HEIGHT, 9);
         t.gl.PixelStoref(GL_UNPACK_SKIP_IMAGES, 3.6f);
         t.error("glPixelStore calls", GL_NO_ERROR);
         t.gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, -1);
         t.error("glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, -1)", GL_INVALID_VALUE);
         all_types(t, GL_PACK_IMAGE_HEIGHT, 1, "GL_PACK_IMAGE_HEIGHT");
         all_types(t, GL_UNPACK_SKIP_IMAGES, 1, "GL_UNPACK_SKIP_IMAGES");
         t.integers(GL_UNPACK_IMAGE_HEIGHT, 1, "GL_UNPACK_IMAGE_HEIGHT after the error");
       }},
  });
}

// glPixelZoom and glPixelTransfer: defaults, values after the calls through
// every glGet, and GL_PIXEL_MODE_BIT saving and restoring them (also from
// a display list).
TEST(StateVsMesa, PixelZoomAndTransferMatch) {
  const GLenum kFloats[] = {GL_ZOOM_X,     GL_ZOOM_Y,      GL_RED_SCALE,   GL_GREEN_SCALE,
                            GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_RED_BIAS,    GL_GREEN_BIAS,
                            GL_BLUE_BIAS,  GL_ALPHA_BIAS,  GL_DEPTH_SCALE, GL_DEPTH_BIAS};
  const GLenum kOthers[] = {GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET};
  auto all = [&](Trace& t, const std::string& label) {
    for (GLenum p : kFloats) all_types(t, p, 1, label + " " + error_name(p));
    for (GLenum p : kOthers) all_types(t, p, 1, label + " " + error_name(p));
  };
  auto set_all = [&](const GLDispatch& gl) {
    gl.PixelZoom(-2.5f, 0.3f);
    float v = 0.25f;
    for (size_t i = 2; i < std::size(kFloats); ++i, v += 0.5f) gl.PixelTransferf(kFloats[i], v);
    gl.PixelTransferi(GL_MAP_COLOR, 1);
    gl.PixelTransferf(GL_MAP_STENCIL, 0.5f);
    gl.PixelTransferi(GL_INDEX_SHIFT, -3);
    gl.PixelTransferf(GL_INDEX_OFFSET, 1e10f);
  };
  run_table({
      {"defaults", [&](Trace& t) { all(t, "default"); }},
      {"after the calls",
       [&](Trace& t) {
         set_all(t.gl);
         t.error("the calls", GL_NO_ERROR);
         all(t, "set");
       }},
      {"GL_PIXEL_MODE_BIT",
       [&](Trace& t) {
         t.gl.PushAttrib(GL_PIXEL_MODE_BIT);
         set_all(t.gl);
         t.gl.PopAttrib();
         all(t, "restored");
         t.gl.PushAttrib(GL_CURRENT_BIT);
         set_all(t.gl);
         t.gl.PopAttrib();
         all(t, "kept by another bit");
       }},
      {"in a display list",
       [&](Trace& t) {
         const GLuint list = t.gl.GenLists(1);
         t.gl.NewList(list, GL_COMPILE);
         set_all(t.gl);
         t.gl.EndList();
         all(t, "compiled only");
         t.gl.CallList(list);
         all(t, "executed");
         t.gl.DeleteLists(list, 1);
       }},
  });
}

// A matrix through glGetFloatv/glGetDoublev keeps its bits; through
// glGetBooleanv anything but +-0 is GL_TRUE (NaN and denormals included).
// (glGetIntegerv is not compared: Mesa converts matrix elements like
// colours, (GLint)(2147483647.0 * f), where GL 1.x 6.1.2 asks for rounding,
// and out of [-1, 1] its result is whatever the x86 conversion gives.)
TEST(StateVsMesa, MatrixQueriesConvertLikeMesa) {
  run_table({{"special elements", [](Trace& t) {
                const float m[16] = {0.49999997f, 1.5f,    -2.5f,   -0.0f,   0.0f,  1e-45f,
                                     -1e-45f,     100.7f,  1e30f,   -1e30f,  0.5f,  -0.49999997f,
                                     1e-30f,      7.5f,    -7.5f,   1.0f};
                t.gl.LoadMatrixf(m);
                t.floats(GL_MODELVIEW_MATRIX, 16, "GL_MODELVIEW_MATRIX");
                t.doubles(GL_MODELVIEW_MATRIX, 16, "GL_MODELVIEW_MATRIX");
                t.booleans(GL_MODELVIEW_MATRIX, 16, "GL_MODELVIEW_MATRIX");
                t.floats(GL_TRANSPOSE_MODELVIEW_MATRIX, 16, "GL_TRANSPOSE_MODELVIEW_MATRIX");
                t.doubles(GL_TRANSPOSE_MODELVIEW_MATRIX, 16, "GL_TRANSPOSE_MODELVIEW_MATRIX");
                t.booleans(GL_TRANSPOSE_MODELVIEW_MATRIX, 16, "GL_TRANSPOSE_MODELVIEW_MATRIX");
                t.error("queries", GL_NO_ERROR);
              }}});
}


// GL 1.4's secondary colour and fog coordinate: current values with each
// command's conversion, the arrays' pointer state and errors, the enables,
// and the attribute groups that save them.
TEST(StateVsMesa, SecondaryColorAndFogCoordMatch) {
  run_table({
      {"current values",
       [](Trace& t) {
         all_types(t, GL_CURRENT_SECONDARY_COLOR, 4, "default GL_CURRENT_SECONDARY_COLOR");
         all_types(t, GL_CURRENT_FOG_COORD, 1, "default GL_CURRENT_FOG_COORD");
         t.gl.SecondaryColor3ub(255, 128, 7);
         all_types(t, GL_CURRENT_SECONDARY_COLOR, 4, "after glSecondaryColor3ub");
         t.gl.SecondaryColor3s(-32768, 16384, 32767);
         t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "after glSecondaryColor3s");
         const GLdouble d[3] = {1.5, -0.25, 0.125};
         t.gl.SecondaryColor3dv(d);
         t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "after glSecondaryColor3dv (unclamped)");
         t.gl.SecondaryColor3ui(0xffffffffu, 0u, 0x80000000u);
         t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "after glSecondaryColor3ui");
         t.gl.FogCoordf(-3.5f);
         all_types(t, GL_CURRENT_FOG_COORD, 1, "after glFogCoordf");
         t.gl.FogCoordd(1e40);
         t.floats(GL_CURRENT_FOG_COORD, 1, "after glFogCoordd(1e40)");
         t.gl.Begin(GL_POINTS);
         t.gl.SecondaryColor3f(0.25f, 0.5f, 0.75f);  // legal inside glBegin/glEnd
         t.gl.FogCoordf(2.0f);
         t.gl.End();
         t.error("inside glBegin/glEnd", GL_NO_ERROR);
         t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "after glBegin/glEnd");
         t.floats(GL_CURRENT_FOG_COORD, 1, "fog coordinate after glBegin/glEnd");
       }},
      {"arrays and enables",
       [](Trace& t) {
         for (GLenum p : {GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE,
                          GL_SECONDARY_COLOR_ARRAY_STRIDE, GL_FOG_COORD_ARRAY_TYPE,
                          GL_FOG_COORD_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
                          GL_FOG_COORD_ARRAY_BUFFER_BINDING})
           t.integers(p, 1, "default " + error_name(p));
         static const GLubyte data[64] = {};
         t.gl.SecondaryColorPointer(4, GL_UNSIGNED_BYTE, 8, data);
         t.gl.FogCoordPointer(GL_DOUBLE, 16, data);
         t.error("valid pointers", GL_NO_ERROR);
         t.integers(GL_SECONDARY_COLOR_ARRAY_SIZE, 1, "secondary size");
         t.integers(GL_SECONDARY_COLOR_ARRAY_TYPE, 1, "secondary type");
         t.integers(GL_SECONDARY_COLOR_ARRAY_STRIDE, 1, "secondary stride");
         t.integers(GL_FOG_COORD_ARRAY_TYPE, 1, "fog type");
         t.integers(GL_FOG_COORD_ARRAY_STRIDE, 1, "fog stride");
         GLvoid* p = nullptr;
         t.gl.GetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
         t.note("secondary pointer", p == data ? "data" : "other");
         t.gl.GetPointerv(GL_FOG_COORD_ARRAY_POINTER, &p);
         t.note("fog pointer", p == data ? "data" : "other");
         t.gl.SecondaryColorPointer(2, GL_FLOAT, 0, data);
         t.error("glSecondaryColorPointer(size 2)", GL_INVALID_VALUE);
         t.gl.SecondaryColorPointer(3, GL_2_BYTES, 0, data);
         t.error("glSecondaryColorPointer(GL_2_BYTES)", GL_INVALID_ENUM);
         t.integers(GL_SECONDARY_COLOR_ARRAY_SIZE, 1, "secondary size after the errors");
         // Mesa 22 raises GL_INVALID_VALUE for a negative stride but stores
         // the array anyway (validate_array's errors do not stop
         // update_array); FixedGL keeps the old one, as the spec says, so
         // the state is not compared after this one.
         t.gl.SecondaryColorPointer(3, GL_FLOAT, -4, data);
         t.error("glSecondaryColorPointer(stride -4)", GL_INVALID_VALUE);
         t.gl.FogCoordPointer(GL_INT, 0, data);
         t.error("glFogCoordPointer(GL_INT)", GL_INVALID_ENUM);
         t.gl.FogCoordPointer(GL_FLOAT, -1, data);
         t.error("glFogCoordPointer(stride -1)", GL_INVALID_VALUE);
         for (GLenum cap : {GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_COLOR_SUM}) {
           t.is_enabled(cap, "default " + error_name(cap));
           if (cap == GL_COLOR_SUM)
             t.gl.Enable(cap);
           else
             t.gl.EnableClientState(cap);
           t.is_enabled(cap, "enabled " + error_name(cap));
           t.booleans(cap, 1, "glGet " + error_name(cap));
         }
         t.error("enables", GL_NO_ERROR);
       }},
      {"attribute groups",
       [](Trace& t) {
         t.gl.SecondaryColor3f(0.1f, 0.2f, 0.3f);
         t.gl.FogCoordf(4.0f);
         t.gl.PushAttrib(GL_CURRENT_BIT | GL_FOG_BIT);
         t.gl.SecondaryColor3f(0.9f, 0.9f, 0.9f);
         t.gl.FogCoordf(-1.0f);
         t.gl.Enable(GL_COLOR_SUM);
         t.gl.PopAttrib();
         t.floats(GL_CURRENT_SECONDARY_COLOR, 4, "secondary colour after glPopAttrib");
         t.floats(GL_CURRENT_FOG_COORD, 1, "fog coordinate after glPopAttrib");
         t.is_enabled(GL_COLOR_SUM, "GL_COLOR_SUM after glPopAttrib(GL_FOG_BIT)");
         t.gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
         t.gl.EnableClientState(GL_FOG_COORD_ARRAY);
         t.gl.SecondaryColorPointer(3, GL_SHORT, 6, nullptr);
         t.gl.PopClientAttrib();
         t.is_enabled(GL_FOG_COORD_ARRAY, "fog array after glPopClientAttrib");
         t.integers(GL_SECONDARY_COLOR_ARRAY_TYPE, 1, "secondary type after glPopClientAttrib");
         t.error("attribute groups", GL_NO_ERROR);
       }},
  });
}

TEST(StateVsMesa, PointParametersMatch) {
  run_table({
      {"values and errors",
       [](Trace& t) {
         for (GLenum p : {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE})
           all_types(t, p, 1, "default " + error_name(p));
         all_types(t, GL_POINT_DISTANCE_ATTENUATION, 3, "default attenuation");
         const GLfloat f[3] = {0.5f, -0.25f, 1e-3f};
         t.gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, f);
         t.floats(GL_POINT_DISTANCE_ATTENUATION, 3, "attenuation from floats");
         const GLint i[3] = {2, 0, -7};
         t.gl.PointParameteriv(GL_POINT_DISTANCE_ATTENUATION, i);
         all_types(t, GL_POINT_DISTANCE_ATTENUATION, 3, "attenuation from integers");
         t.gl.PointParameterf(GL_POINT_SIZE_MIN, 2.5f);
         t.gl.PointParameteri(GL_POINT_SIZE_MAX, 1000);
         t.gl.PointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 0.0f);
         t.error("valid values", GL_NO_ERROR);
         for (GLenum p : {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE})
           t.floats(p, 1, "set " + error_name(p));
         for (GLenum p : {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE}) {
           t.gl.PointParameterf(p, -0.5f);
           t.error("negative " + error_name(p), GL_INVALID_VALUE);
           t.floats(p, 1, error_name(p) + " after the error");
         }
         const float nan = std::numeric_limits<float>::quiet_NaN();
         t.gl.PointParameterf(GL_POINT_SIZE_MAX, nan);
         t.error("NaN maximum", GL_NO_ERROR);
         t.gl.PointParameterf(GL_POINT_SIZE_MAX, 64.0f);
         t.gl.PointParameterf(GL_POINT_SIZE, 3.0f);
         t.error("glPointParameterf(GL_POINT_SIZE)", GL_INVALID_ENUM);
         t.gl.PointParameteri(GL_FOG_START, 3);
         t.error("glPointParameteri(GL_FOG_START)", GL_INVALID_ENUM);
         t.gl.Begin(GL_POINTS);
         t.gl.PointParameterf(GL_POINT_SIZE_MIN, 1.0f);
         t.gl.End();
         t.error("glPointParameterf inside glBegin/glEnd", GL_INVALID_OPERATION);
         t.floats(GL_POINT_SIZE_MIN, 1, "minimum after the call inside glBegin/glEnd");
       }},
      {"display lists and attribute groups",
       [](Trace& t) {
         const GLuint list = t.gl.GenLists(1);
         t.gl.NewList(list, GL_COMPILE);
         const GLfloat f[3] = {0.0f, 1.0f, 0.5f};
         t.gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, f);
         t.gl.PointParameterf(GL_POINT_SIZE_MAX, 8.0f);
         t.gl.PointParameterf(GL_POINT_SIZE_MIN, -1.0f);  // the error is raised at execution
         t.gl.EndList();
         t.error("compiled", GL_NO_ERROR);
         t.floats(GL_POINT_DISTANCE_ATTENUATION, 3, "attenuation after compiling");
         t.gl.CallList(list);
         t.error("executed", GL_INVALID_VALUE);
         t.floats(GL_POINT_DISTANCE_ATTENUATION, 3, "attenuation after glCallList");
         t.floats(GL_POINT_SIZE_MAX, 1, "maximum after glCallList");
         t.gl.PushAttrib(GL_POINT_BIT);
         const GLfloat g[3] = {3.0f, 2.0f, 1.0f};
         t.gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, g);
         t.gl.PointParameterf(GL_POINT_SIZE_MIN, 4.0f);
         t.gl.PointParameterf(GL_POINT_SIZE_MAX, 5.0f);
         t.gl.PointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 6.0f);
         t.gl.PopAttrib();
         t.floats(GL_POINT_DISTANCE_ATTENUATION, 3, "attenuation after glPopAttrib");
         for (GLenum p : {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE})
           t.floats(p, 1, error_name(p) + " after glPopAttrib");
         t.gl.DeleteLists(list, 1);
         t.error("lists and groups", GL_NO_ERROR);
       }},
  });
}

// glReadPixels into GL 1.2's packed types: a smooth gradient (every 8-bit
// value in some channel) read back as each type and format Mesa accepts,
// byte for byte; the formats a packed type does not take are errors.
TEST(StateVsMesa, ReadPixelsPackedTypesMatch) {
  ContextSpec spec;
  spec.width = 64;
  spec.height = 8;
  expect_same_as_mesa(
      [](Trace& t) {
        const GLDispatch& gl = t.gl;
        corner_gradient_quad(gl, {{0.0f, 1.0f, 0.3f, 0.0f}, {1.0f, 0.0f, 0.7f, 1.0f},
                                  {0.5f, 0.2f, 1.0f, 0.6f}, {0.1f, 0.9f, 0.0f, 0.3f}});
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        const GLenum types[] = {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV,
                                GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
                                GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV,
                                GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
                                GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
        for (GLenum type : types)
          for (GLenum format : std::initializer_list<GLenum>{GL_RGB, GL_RGBA, GL_BGRA, GL_BGR,
                                                             GL_ABGR_EXT, GL_DEPTH_COMPONENT}) {
            std::vector<uint8_t> out(64 * 8 * 4 * sizeof(GLfloat) + 16, 0xa5);  // the largest: RGBA floats
            gl.ReadPixels(0, 0, 64, 8, format, type, out.data());
            const std::string label = error_name(type) + " " + error_name(format);
            t.error(label);
            std::string bytes;
            for (uint8_t b : out) bytes += "0123456789abcdef"[b >> 4], bytes += "0123456789abcdef"[b & 15];
            t.note(label, bytes);
          }
      },
      spec);
}

// Evaluator state against Mesa: glMap1/glMap2 errors in Mesa's order (also
// from a display list, which checks when it runs), glGetMap in every type
// for the initial and the set maps, glMapGrid, the enables and GL_EVAL_BIT.
TEST(StateVsMesa, EvaluatorStateMatches) {
  expect_same_as_mesa([](Trace& t) {
    const GLDispatch& gl = t.gl;
    auto map_values = [&](GLenum target, const std::string& label) {
      for (GLenum query : {GL_COEFF, GL_ORDER, GL_DOMAIN}) {
        GLfloat f[64];
        GLdouble d[64];
        GLint i[64];
        std::fill(std::begin(f), std::end(f), -99.0f);
        std::fill(std::begin(d), std::end(d), -99.0);
        std::fill(std::begin(i), std::end(i), -99);
        gl.GetMapfv(target, query, f);
        gl.GetMapdv(target, query, d);
        gl.GetMapiv(target, query, i);
        std::string v;
        for (int k = 0; k < 12; ++k)
          v += float_bits(f[k]) + "/" + double_bits(d[k]) + "/" + std::to_string(i[k]) + " ";
        t.note(label + " " + error_name(target) + " " + error_name(query), v);
      }
      t.error(label + " queries");
    };
    for (GLenum target = GL_MAP1_COLOR_4; target <= GL_MAP1_VERTEX_4; ++target) map_values(target, "initial");
    for (GLenum target = GL_MAP2_COLOR_4; target <= GL_MAP2_VERTEX_4; ++target) map_values(target, "initial");
    const GLfloat pts[24] = {0.5f, -1.25f, 2.5f, 3.75f, 1.5f, 0.49999997f, -2.5f, 7.0f,
                             1.0f, 2.0f,  3.0f, 4.0f,  5.0f, 6.0f,        7.0f, 8.0f,
                             9.0f, 10.f,  11.f, 12.f,  13.f, 14.f,        15.f, 16.f};
    gl.Map1f(GL_MAP1_VERTEX_3, 0.25f, 2.5f, 4, 3, pts);  // stride 4 skips a value
    map_values(GL_MAP1_VERTEX_3, "set");
    const GLdouble dpts[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    gl.Map2d(GL_MAP2_TEXTURE_COORD_2, -1.0, 1.0, 6, 2, 0.5, 2.5, 2, 3, dpts);
    map_values(GL_MAP2_TEXTURE_COORD_2, "set");
    gl.Map1f(GL_MAP1_COLOR_4, 1.0f, 1.0f, 4, 2, pts);
    t.error("glMap1 u1 == u2", GL_INVALID_VALUE);
    gl.Map1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 0, pts);
    t.error("glMap1 order 0", GL_INVALID_VALUE);
    gl.Map1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 31, pts);
    t.error("glMap1 order 31", GL_INVALID_VALUE);
    gl.Map1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, nullptr);
    t.error("glMap1 without points", GL_INVALID_VALUE);
    gl.Map1f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, pts);
    t.error("glMap1 with a 2D target", GL_INVALID_ENUM);
    gl.Map1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 3, 2, pts);
    t.error("glMap1 stride 3 for 4 components", GL_INVALID_VALUE);
    gl.Map2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 2, 2, pts);
    t.error("glMap2 vstride 2", GL_INVALID_VALUE);
    gl.Map2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.5f, 0.5f, 3, 2, pts);
    t.error("glMap2 v1 == v2", GL_INVALID_VALUE);
    map_values(GL_MAP1_COLOR_4, "after the errors");
    gl.GetMapfv(GL_MAP1_COLOR_4, GL_DEPTH_TEST, nullptr);
    t.error("glGetMapfv(bad query)", GL_INVALID_ENUM);
    gl.GetMapfv(GL_DEPTH_TEST, GL_COEFF, nullptr);
    t.error("glGetMapfv(bad target)", GL_INVALID_ENUM);
    // Compiled: a target without components is replayed without points.
    const GLuint list = gl.GenLists(1);
    gl.NewList(list, GL_COMPILE);
    gl.Map1f(GL_DEPTH_TEST, 0.0f, 1.0f, 4, 2, pts);
    gl.Map2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, pts);
    gl.MapGrid2f(3, 0.0f, 2.0f, 5, -1.0f, 1.0f);
    gl.EndList();
    t.error("compiled", GL_NO_ERROR);
    gl.CallList(list);
    t.error("the list's glMap1(GL_DEPTH_TEST)", GL_INVALID_VALUE);
    map_values(GL_MAP2_COLOR_4, "from the list");
    t.floats(GL_MAP2_GRID_DOMAIN, 4, "GL_MAP2_GRID_DOMAIN from the list");
    t.integers(GL_MAP2_GRID_SEGMENTS, 2, "GL_MAP2_GRID_SEGMENTS from the list");
    gl.DeleteLists(list, 1);
    gl.MapGrid1f(0, 0.0f, 1.0f);
    t.error("glMapGrid1f(0)", GL_INVALID_VALUE);
    gl.MapGrid2d(4, 0.0, 1.0, 0, 0.0, 1.0);
    t.error("glMapGrid2d(vn 0)", GL_INVALID_VALUE);
    gl.MapGrid1d(7, -3.0, 9.5);
    t.floats(GL_MAP1_GRID_DOMAIN, 2, "GL_MAP1_GRID_DOMAIN");
    t.integers(GL_MAP1_GRID_SEGMENTS, 1, "GL_MAP1_GRID_SEGMENTS");
    t.integers(GL_MAX_EVAL_ORDER, 1, "GL_MAX_EVAL_ORDER");
    gl.EvalMesh1(GL_FILL, 0, 3);
    t.error("glEvalMesh1(GL_FILL)", GL_INVALID_ENUM);
    gl.EvalMesh2(GL_LINE_STRIP, 0, 3, 0, 3);
    t.error("glEvalMesh2(GL_LINE_STRIP)", GL_INVALID_ENUM);
    gl.Begin(GL_POINTS);
    gl.EvalMesh1(GL_POINT, 0, 3);
    gl.End();
    t.error("glEvalMesh1 inside glBegin/glEnd", GL_INVALID_OPERATION);
    gl.Begin(GL_POINTS);
    gl.EvalCoord1f(0.5f);
    gl.EvalPoint2(1, 1);
    gl.End();
    t.error("glEvalCoord inside glBegin/glEnd", GL_NO_ERROR);
    // Enables, GL_AUTO_NORMAL and GL_EVAL_BIT.
    gl.Enable(GL_MAP1_VERTEX_4);
    gl.Enable(GL_MAP2_TEXTURE_COORD_3);
    gl.Enable(GL_AUTO_NORMAL);
    gl.PushAttrib(GL_EVAL_BIT);
    gl.Disable(GL_MAP1_VERTEX_4);
    gl.Disable(GL_AUTO_NORMAL);
    gl.Enable(GL_MAP2_INDEX);
    gl.MapGrid1f(2, 5.0f, 6.0f);
    gl.PopAttrib();
    for (GLenum cap : {GL_MAP1_VERTEX_4, GL_MAP2_TEXTURE_COORD_3, GL_AUTO_NORMAL, GL_MAP2_INDEX})
      t.is_enabled(cap, "after glPopAttrib " + error_name(cap));
    t.floats(GL_MAP1_GRID_DOMAIN, 2, "GL_MAP1_GRID_DOMAIN after glPopAttrib");
    t.booleans(GL_AUTO_NORMAL, 1, "glGet GL_AUTO_NORMAL");
    t.error("evaluator state", GL_NO_ERROR);
  });
}

}  // namespace
}  // namespace fgltest
