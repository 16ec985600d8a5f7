// The accumulation buffer: every glAccum op, glClearAccum and the
// GL_ACCUM_BUFFER_BIT clear, under the scissor test and the colour mask,
// with values outside [-1, 1] (Mesa's 16-bit buffer wraps), and the multi-
// pass uses it exists for (motion blur, averaging jittered frames). The
// buffer itself is only seen through GL_RETURN, so the scenes return
// several times into scissored bands, some with large scales that bring
// its low bits into the image. Mesa allocates the buffer uninitialised:
// every scene clears or loads it before reading it.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <limits>

namespace {

using namespace scene;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A smooth-shaded picture covering the window, colours and alpha varying
// across it, offset by (dx, dy) in NDC.
void picture(const GLDispatch& gl, float dx = 0.0f, float dy = 0.0f) {
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1.0f, 0.1f, 0.0f, 1.0f);
  gl.Vertex2f(-1.0f + dx, -1.0f + dy);
  gl.Color4f(0.0f, 1.0f, 0.3f, 0.5f);
  gl.Vertex2f(1.0f + dx, -0.8f + dy);
  gl.Color4f(0.2f, 0.4f, 1.0f, 0.0f);
  gl.Vertex2f(0.1f + dx, 1.0f + dy);
  gl.Color4f(0.9f, 0.9f, 0.2f, 0.75f);
  gl.Vertex2f(-1.0f + dx, 1.0f + dy);
  gl.Color4f(0.3f, 0.0f, 0.6f, 0.25f);
  gl.Vertex2f(-0.4f + dx, 0.9f + dy);
  gl.Color4f(1.0f, 1.0f, 1.0f, 1.0f);
  gl.Vertex2f(-0.9f + dx, 0.2f + dy);
  gl.End();
}

// glAccum(GL_RETURN, value) into the horizontal band [y0, y0 + h).
void return_band(const GLDispatch& gl, int w, int y0, int h, float value) {
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, y0, w, h);
  gl.Accum(GL_RETURN, value);
  gl.Disable(GL_SCISSOR_TEST);
}

// Returns the buffer into four bands: as is, negated (negative values
// show), and scaled up twice (the low bits show: 128.5 maps one unit of
// the buffer to about one colour step).
void return_bands(const GLDispatch& gl, int w, int h) {
  return_band(gl, w, 0, h / 4, 1.0f);
  return_band(gl, w, h / 4, h / 4, -1.0f);
  return_band(gl, w, h / 2, h / 4, 8.0f);
  return_band(gl, w, 3 * h / 4, h - 3 * h / 4, 128.5f);
  gl.Scissor(0, 0, w, h);
}

void start(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.Disable(GL_SCISSOR_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.ClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
}

// GL_LOAD then GL_RETURN at several scales, including the identity.
void load_return(const GLDispatch& gl, int w, int h, float load) {
  start(gl, w, h);
  picture(gl);
  gl.Accum(GL_LOAD, load);
  gl.ClearColor(0.2f, 0.3f, 0.4f, 0.5f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  return_bands(gl, w, h);
}

// glClearAccum values, clamped to [-1, 1] (NaN too), cleared and returned.
void clear_values(const GLDispatch& gl, int w, int h, float r, float g, float b, float a) {
  start(gl, w, h);
  gl.ClearAccum(r, g, b, a);
  gl.Clear(GL_ACCUM_BUFFER_BIT);
  return_bands(gl, w, h);
}

// Two pictures summed with weights, then scaled and biased.
void accum_mult_add(const GLDispatch& gl, int w, int h, float mult, float add) {
  start(gl, w, h);
  picture(gl);
  gl.Accum(GL_LOAD, 0.375f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  picture(gl, 0.3f, -0.2f);
  gl.Accum(GL_ACCUM, 0.625f);
  gl.Accum(GL_MULT, mult);
  gl.Accum(GL_ADD, add);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  return_bands(gl, w, h);
}

// Values far outside [-1, 1]: Mesa's 16-bit arithmetic wraps (it does not
// saturate), and float-to-short conversions beyond 2^31, NaN and infinity
// give 0. Each op works on its own band of the buffer.
void out_of_range(const GLDispatch& gl, int w, int h, GLenum op, const float (&values)[4]) {
  start(gl, w, h);
  picture(gl);
  gl.Accum(GL_LOAD, 0.75f);
  gl.Enable(GL_SCISSOR_TEST);
  for (int i = 0; i < 4; ++i) {
    gl.Scissor(0, i * h / 4, w, h / 4);
    gl.Accum(op, values[i]);
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  for (int i = 0; i < 4; ++i) {
    gl.Scissor(i * w / 4, 0, w / 4, h);
    gl.Accum(GL_RETURN, i == 0 ? 1.0f : (i == 1 ? -1.0f : (i == 2 ? 16.0f : 128.5f)));
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
}

// GL_RETURN with scales that overflow, NaN and infinities (the colour
// conversion's clamps and its NaN rule).
void return_extremes(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  gl.ClearAccum(0.5f, -0.5f, 0.0f, 1.0f);
  gl.Clear(GL_ACCUM_BUFFER_BIT);
  const float values[] = {kNaN, kInf, -kInf, 1e30f, -1e30f, 0.0f, 2.0000002f, 1e-30f};
  gl.Enable(GL_SCISSOR_TEST);
  for (int i = 0; i < 8; ++i) {
    gl.Scissor(i * w / 8, 0, w / 8, h);
    gl.Accum(GL_RETURN, values[i]);
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
}

// Scissored accumulation-buffer clears and ops: only the box changes.
void scissored(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  picture(gl);
  gl.Accum(GL_LOAD, 1.0f);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(5, 9, w / 2, h / 3);
  gl.ClearAccum(-0.25f, 0.75f, 0.5f, 1.0f);
  gl.Clear(GL_ACCUM_BUFFER_BIT);
  gl.Scissor(w / 3, -10, w, h / 2 + 10);  // partly outside the window
  gl.Accum(GL_MULT, 0.5f);
  gl.Scissor(-4, h / 2, w / 2, h);
  gl.Accum(GL_ADD, 0.2f);
  gl.Scissor(w / 4, h / 4, w / 2, h / 2);
  gl.Accum(GL_ACCUM, -0.5f);
  gl.Scissor(10, 10, 0, 5);  // empty
  gl.Accum(GL_LOAD, 0.0f);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
  gl.ClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(3, 2, w - 6, h - 5);
  gl.Accum(GL_RETURN, 1.0f);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
}

// Motion blur as the Red Book does it: each frame drawn, then accumulated
// with weight 1/n; the sum returned once. Depth tested, so each pass
// clears colour and depth.
void motion_blur(const GLDispatch& gl, int w, int h, int passes) {
  start(gl, w, h);
  gl.Enable(GL_DEPTH_TEST);
  for (int i = 0; i < passes; ++i) {
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const float t = float(i) / float(passes);
    picture(gl, 0.4f * t, 0.1f * t);
    gl.Begin(GL_QUADS);  // a nearer square moving the other way
    gl.Color3f(0.1f, 0.8f, 0.9f);
    const float x = 0.3f - 0.6f * t;
    gl.Vertex3f(x - 0.3f, -0.3f, -0.5f);
    gl.Vertex3f(x + 0.3f, -0.3f, -0.5f);
    gl.Vertex3f(x + 0.3f, 0.3f, -0.5f);
    gl.Vertex3f(x - 0.3f, 0.3f, -0.5f);
    gl.End();
    gl.Accum(i == 0 ? GL_LOAD : GL_ACCUM, 1.0f / float(passes));
  }
  gl.Accum(GL_RETURN, 1.0f);
  gl.Disable(GL_DEPTH_TEST);
}

// GL_RETURN under a partial colour mask: masked channels keep the buffer.
void color_mask(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  picture(gl);
  gl.Accum(GL_LOAD, 0.9f);
  gl.ClearColor(0.3f, 0.6f, 0.9f, 0.4f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  const GLboolean masks[4][4] = {{1, 0, 1, 0}, {0, 1, 0, 1}, {0, 0, 0, 0}, {1, 1, 1, 0}};
  for (int i = 0; i < 4; ++i) {
    gl.Scissor(0, i * h / 4, w, h / 4);
    gl.ColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
    gl.Accum(GL_RETURN, 1.5f);
  }
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
}

// Without a read buffer GL_LOAD and GL_ACCUM read nothing (the buffer
// keeps its value); without a draw buffer GL_RETURN writes nothing.
void no_read_or_draw_buffer(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  gl.ClearAccum(0.25f, 0.5f, 0.75f, 1.0f);
  gl.Clear(GL_ACCUM_BUFFER_BIT);
  picture(gl);
  gl.ReadBuffer(GL_NONE);
  gl.Accum(GL_LOAD, 1.0f);
  gl.Accum(GL_ACCUM, 0.5f);
  gl.ReadBuffer(GL_FRONT);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h / 2);
  gl.DrawBuffer(GL_NONE);
  gl.Accum(GL_RETURN, 1.0f);
  gl.DrawBuffer(GL_FRONT);
  gl.Scissor(0, h / 2, w, h - h / 2);
  gl.Accum(GL_RETURN, 1.0f);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
}

// glAccum and glClearAccum compiled into a list (GL_COMPILE, then
// GL_COMPILE_AND_EXECUTE), with an illegal op recorded too.
void in_display_list(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  const GLuint list = gl.GenLists(2);
  gl.NewList(list, GL_COMPILE);
  gl.ClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
  gl.Clear(GL_ACCUM_BUFFER_BIT);
  picture(gl);
  gl.Accum(GL_ACCUM, 0.5f);
  gl.Accum(0x1234, 1.0f);  // GL_INVALID_ENUM when the list runs
  gl.EndList();
  gl.NewList(list + 1, GL_COMPILE_AND_EXECUTE);
  gl.Accum(GL_MULT, 1.5f);
  gl.EndList();
  gl.CallList(list);
  gl.CallList(list + 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.CallList(list);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  return_bands(gl, w, h);
  gl.DeleteLists(list, 2);
  gl.ClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
}

// glAccum between two glBegin/glEnd pairs draws the first pair (it flushes
// the stored vertices, also when it fails), so the two do not merge.
void splits_batches(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  const auto quad = [&](float x0, float y0, float x1, float y1, float r, float b) {
    gl.Begin(GL_QUADS);
    gl.Color3f(r, 0.5f, b);
    gl.Vertex2f(x0, y0);
    gl.Vertex2f(x1, y0);
    gl.Vertex2f(x1, y1);
    gl.Vertex2f(x0, y1);
    gl.End();
  };
  quad(-0.9f, -0.9f, 0.5f, 0.1f, 1.0f, 0.0f);
  gl.Accum(GL_LOAD, 1.0f);
  gl.Accum(0x1234, 1.0f);
  quad(-0.5f, -0.5f, 0.9f, 0.9f, 0.0f, 1.0f);
  gl.Accum(GL_ACCUM, -0.5f);
  gl.Accum(GL_RETURN, 1.0f);
}

// A glBitmap waiting in Mesa's bitmap cache is not drawn by glAccum (only
// at the next draw or clear), so GL_LOAD reads the buffer without it.
void bitmap_cache(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  picture(gl);
  static const GLubyte kBits[16] = {0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff,
                                    0x18, 0x3c, 0x7e, 0xff, 0xff, 0x7e, 0x3c, 0x18};
  gl.Color3f(1.0f, 1.0f, 0.0f);
  gl.RasterPos2f(-0.5f, -0.5f);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.Bitmap(8, 16, 0.0f, 0.0f, 10.0f, 0.0f, kBits);
  gl.Accum(GL_LOAD, 0.5f);
  gl.Bitmap(8, 16, 0.0f, 0.0f, 10.0f, 0.0f, kBits);
  gl.Accum(GL_RETURN, 1.0f);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// In selection mode glAccum does nothing (and raises nothing).
void select_mode(const GLDispatch& gl, int w, int h) {
  start(gl, w, h);
  picture(gl);
  gl.Accum(GL_LOAD, 1.0f);
  GLuint names[16];
  gl.SelectBuffer(16, names);
  gl.RenderMode(GL_SELECT);
  gl.Accum(GL_MULT, 0.0f);
  gl.Clear(GL_ACCUM_BUFFER_BIT);
  gl.RenderMode(GL_RENDER);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Accum(GL_RETURN, 1.0f);
}

// A context without an accumulation buffer: glAccum is
// GL_INVALID_OPERATION (GL_INVALID_ENUM first for a bad op), clearing
// GL_ACCUM_BUFFER_BIT is no error and clears the rest.
void no_accum_buffer(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.ClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
  picture(gl);
  gl.Accum(GL_RETURN, 1.0f);
  gl.Accum(0x1234, 1.0f);
}

}  // namespace

void add_accum_scenes(std::vector<Scene>& scenes) {
  const auto add = [&](std::string name, SizedDraw draw, int accum_bits = 16) {
    Scene s = make("accum_" + std::move(name), 64, 64, std::move(draw));
    s.accum_bits = accum_bits;
    scenes.push_back(std::move(s));
  };
  add("load_return", [](const GLDispatch& gl, int w, int h) { load_return(gl, w, h, 1.0f); });
  add("load_half", [](const GLDispatch& gl, int w, int h) { load_return(gl, w, h, 0.5f); });
  add("load_third", [](const GLDispatch& gl, int w, int h) { load_return(gl, w, h, 1.0f / 3); });
  add("load_negative", [](const GLDispatch& gl, int w, int h) { load_return(gl, w, h, -0.7f); });
  add("clear_values", [](const GLDispatch& gl, int w, int h) {
    clear_values(gl, w, h, 0.5f, -0.25f, 1.0f / 3, 0.999f);
  });
  add("clear_clamped", [](const GLDispatch& gl, int w, int h) {
    clear_values(gl, w, h, 2.0f, -3.0f, kNaN, -1.0f);
  });
  add("clear_tiny", [](const GLDispatch& gl, int w, int h) {
    clear_values(gl, w, h, 1e-5f, -1e-5f, 1.0f / 65535, -1.0f / 65535);
  });
  add("accum_mult_add", [](const GLDispatch& gl, int w, int h) {
    accum_mult_add(gl, w, h, 0.8f, 0.1f);
  });
  add("mult_add_negative", [](const GLDispatch& gl, int w, int h) {
    accum_mult_add(gl, w, h, -1.25f, -0.3f);
  });
  add("load_out_of_range", [](const GLDispatch& gl, int w, int h) {
    out_of_range(gl, w, h, GL_LOAD, {2.0f, -3.5f, 1e5f, kNaN});
  });
  add("accum_out_of_range", [](const GLDispatch& gl, int w, int h) {
    out_of_range(gl, w, h, GL_ACCUM, {1.5f, -2.0f, kInf, 70000.0f});
  });
  add("mult_out_of_range", [](const GLDispatch& gl, int w, int h) {
    out_of_range(gl, w, h, GL_MULT, {3.0f, -1.0f, kNaN, 1e10f});
  });
  add("add_out_of_range", [](const GLDispatch& gl, int w, int h) {
    out_of_range(gl, w, h, GL_ADD, {0.9f, -1.7f, 2.5f, -kInf});
  });
  add("return_extremes", return_extremes);
  add("scissored", scissored);
  add("motion_blur_4", [](const GLDispatch& gl, int w, int h) { motion_blur(gl, w, h, 4); });
  add("motion_blur_7", [](const GLDispatch& gl, int w, int h) { motion_blur(gl, w, h, 7); });
  add("color_mask", color_mask);
  add("no_read_or_draw_buffer", no_read_or_draw_buffer);
  add("in_display_list", in_display_list);
  add("splits_batches", splits_batches);
  add("bitmap_cache", bitmap_cache);
  add("select_mode", select_mode);
  add("no_accum_buffer", no_accum_buffer, 0);
  // Any positive accumBits gives Mesa's 16-bit buffer.
  add("one_bit_asked", [](const GLDispatch& gl, int w, int h) { load_return(gl, w, h, 0.6f); },
      1);
}
