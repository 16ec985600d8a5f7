// Lines and points: every line mode, widths, the diamond-exit end rules on
// and off pixel centres, clipping, perspective colour, lighting, the
// fragment operations, point sizes and their rounding, and hostile sizes.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using namespace scene;

// Uniform in [lo, hi) from mt19937's raw bits (its distributions are not
// specified bit for bit).
float uniform(std::mt19937& gen, float lo, float hi) {
  return lo + (hi - lo) * float(gen() >> 8) * (1.0f / 16777216.0f);
}

// Segments from the centre in 48 directions, so every octant and both
// majors appear, with a smooth colour ramp along each.
void star(const GLDispatch& gl, int w, int h, float cx, float cy) {
  gl.Begin(GL_LINES);
  for (int i = 0; i < 48; ++i) {
    const float a = float(i) * (6.2831853f / 48.0f);
    const float r = 0.45f * float(std::min(w, h));
    gl.Color3f(1.0f, 1.0f, 1.0f);
    gl.Vertex2f(cx, cy);
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Vertex2f(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  gl.End();
}

void lines_star(const GLDispatch& gl, int w, int h, float width, float cx, float cy) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.LineWidth(width);
  star(gl, w, h, cx, cy);
  gl.LineWidth(1.0f);
}

// Short segments whose ends sit on pixel centres, corners, edge midpoints
// and just beside them: the diamond-exit cases of both majors and signs.
void line_ends(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  const float fractions[] = {0.0f, 0.5f, 0.25f, 0.75f, 0.4999f, 0.5001f, 0.99f};
  const float directions[][2] = {{3, 0}, {-3, 0}, {0, 3}, {0, -3}, {3, 1}, {-3, -1},
                                 {1, 3}, {-1, -3}, {3, 3}, {-3, 3}, {2, -3}, {3, -2}};
  gl.Begin(GL_LINES);
  int k = 0;
  for (float fy : fractions) {
    for (float fx : fractions) {
      for (const auto& d : directions) {
        const float x = 2.0f + float(k % 24) * 5.0f + fx;
        const float y = 2.0f + float(k / 24) * 5.0f + fy;
        const Color c = palette(k);
        ++k;
        if (x + 4 > float(w) || y + 4 > float(h)) continue;
        gl.Color3f(c.r, c.g, c.b);
        gl.Vertex2f(x, y);
        gl.Vertex2f(x + d[0], y + d[1]);
      }
    }
  }
  gl.End();
}

// A spiral as one strip and a polygon outline as one loop, depth tested
// against each other at different depths.
void strip_and_loop(const GLDispatch& gl, int w, int h, GLenum shade) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.2f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.ShadeModel(shade);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i < 120; ++i) {
    const float t = float(i) * 0.21f, r = 0.05f + float(i) * 0.0075f;
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Vertex3f(r * std::cos(t), r * std::sin(t), -0.9f + float(i) * 0.015f);
  }
  gl.End();
  gl.Begin(GL_LINE_LOOP);
  for (int i = 0; i < 7; ++i) {
    const float t = float(i) * 0.8975979f;
    gl.Color3f(float(i) / 6.0f, 1.0f - float(i) / 6.0f, 0.5f);
    gl.Vertex3f(0.8f * std::cos(t), 0.8f * std::sin(t), 0.0f);
  }
  gl.End();
  // Degenerate loops: two vertices draw the segment twice, one draws nothing.
  gl.Begin(GL_LINE_LOOP);
  gl.Vertex2f(-0.9f, -0.95f);
  gl.Vertex2f(0.9f, -0.93f);
  gl.End();
  gl.Begin(GL_LINE_LOOP);
  gl.Vertex2f(0.0f, 0.0f);
  gl.End();
  gl.Begin(GL_LINES);  // an odd vertex is dropped
  gl.Vertex2f(-0.9f, 0.95f);
  gl.Vertex2f(0.9f, 0.9f);
  gl.Vertex2f(0.0f, -0.5f);
  gl.End();
  gl.ShadeModel(GL_SMOOTH);
  gl.Disable(GL_DEPTH_TEST);
}

// Lines through the side planes and the near plane in perspective: clipped
// ends, perspective-correct colour, flat colour kept through clipping.
void clipped_lines(const GLDispatch& gl, int w, int h, GLenum shade) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 10.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.ShadeModel(shade);
  gl.Begin(GL_LINES);
  for (int i = 0; i < 40; ++i) {
    const float a = float(i) * 0.157f;
    const Color c0 = palette(i), c1 = palette(i + 7);
    gl.Color3f(c0.r, c0.g, c0.b);
    gl.Vertex3f(6.0f * std::cos(a), 6.0f * std::sin(a), -4.0f);  // beyond the sides
    gl.Color3f(c1.r, c1.g, c1.b);
    gl.Vertex3f(0.3f * std::cos(a * 3.0f), 0.3f * std::sin(a * 3.0f), -1.5f + 0.2f * float(i % 5));
  }
  // Through the near plane, and wholly behind the eye.
  for (int i = 0; i < 10; ++i) {
    gl.Color3f(1.0f, float(i) / 10.0f, 0.0f);
    gl.Vertex3f(-0.6f + 0.12f * float(i), -0.3f, 0.5f);
    gl.Color3f(0.0f, 1.0f, float(i) / 10.0f);
    gl.Vertex3f(-0.3f + 0.06f * float(i), 0.3f, -3.0f);
  }
  gl.Vertex3f(0.0f, 0.0f, 1.0f);
  gl.Vertex3f(0.1f, 0.1f, 2.0f);
  gl.End();
  gl.ShadeModel(GL_SMOOTH);
  gl.Disable(GL_DEPTH_TEST);
}

// Lit line strips: lighting runs on line vertices like any other.
void lit_lines(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const float pos[] = {0.3f, 0.5f, 1.0f, 0.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const float spec[] = {1.0f, 1.0f, 1.0f, 1.0f};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
  for (int row = 0; row < 12; ++row) {
    gl.Begin(GL_LINE_STRIP);
    for (int i = 0; i <= 30; ++i) {
      const float t = float(i) / 30.0f * 3.1415926f;
      gl.Normal3f(std::cos(t), float(row - 6) * 0.1f, std::sin(t));
      gl.Vertex2f(-0.95f + 1.9f * float(i) / 30.0f, -0.9f + 0.15f * float(row) + 0.05f * std::sin(t));
    }
    gl.End();
  }
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
}

// Overlapping lines through blending, stencil and a logic op: each pixel's
// coverage count shows, so a doubled or missing pixel is visible.
void lines_fragment_ops(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  gl.StencilOp(GL_KEEP, GL_INCR, GL_INCR);
  gl.Color4f(0.3f, 0.2f, 0.1f, 0.5f);
  star(gl, w, h, float(w) * 0.5f + 0.3f, float(h) * 0.5f + 0.1f);
  gl.Disable(GL_BLEND);
  // Where the star drew at most once, XOR a loop over it.
  gl.StencilFunc(GL_GREATER, 2, 0xff);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.Enable(GL_COLOR_LOGIC_OP);
  gl.LogicOp(GL_XOR);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.Begin(GL_LINE_LOOP);
  for (int i = 0; i < 9; ++i) {
    const float a = float(i) * 0.6981317f;
    gl.Vertex2f(float(w) * (0.5f + 0.3f * std::cos(a)), float(h) * (0.5f + 0.3f * std::sin(a)));
  }
  gl.End();
  gl.Disable(GL_COLOR_LOGIC_OP);
  gl.Disable(GL_STENCIL_TEST);
  gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
}

// Seeded random segments with random widths, positions anywhere in the
// pixel, partly off the window.
void random_lines(const GLDispatch& gl, int w, int h, uint32_t seed, bool wide) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  std::mt19937 gen(seed);
  for (int i = 0; i < 300; ++i) {
    if (wide) gl.LineWidth(uniform(gen, 1.0f, 9.0f));
    gl.Begin(GL_LINES);
    for (int k = 0; k < 2; ++k) {
      gl.Color3f(uniform(gen, 0, 1), uniform(gen, 0, 1), uniform(gen, 0, 1));
      gl.Vertex3f(uniform(gen, -8.0f, float(w) + 8.0f), uniform(gen, -8.0f, float(h) + 8.0f),
                  uniform(gen, -1.0f, 1.0f));
    }
    gl.End();
  }
  gl.LineWidth(1.0f);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
}

// Points of every size class at positions across the pixel: odd sizes centre
// on a pixel, even ones on a corner, fractions round with ties down.
void point_sizes(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float sizes[] = {1.0f, 1.5f, 1.51f, 2.0f, 2.5f, 2.51f, 3.0f, 4.0f, 5.49f, 6.0f, 7.5f, 9.0f};
  const float fractions[] = {0.0f, 0.25f, 0.5f, 0.75f, 0.999f};
  int k = 0;
  for (int s = 0; s < 12; ++s) {
    gl.PointSize(sizes[s]);
    gl.Begin(GL_POINTS);
    for (int f = 0; f < 5; ++f) {
      const Color c = palette(k++);
      gl.Color3f(c.r, c.g, c.b);
      gl.Vertex2f(8.0f + float(f) * 12.0f + fractions[f], 6.0f + float(s) * 10.0f + fractions[4 - f]);
    }
    gl.End();
  }
  gl.PointSize(1.0f);
}

// Points in perspective (colour through 1/w and back), near the window
// edges (boxes cut by the window, centres outside dropped), depth tested,
// flat and smooth.
void perspective_points(const GLDispatch& gl, int w, int h, GLenum shade) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 10.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.ShadeModel(shade);
  gl.PointSize(4.0f);
  gl.Begin(GL_POINTS);
  for (int i = 0; i < 200; ++i) {
    const float a = float(i) * 0.37f, r = 0.02f * float(i);
    const float z = -1.2f - 0.04f * float(i);
    const Color c = palette(i);
    gl.Color4f(c.r * 0.37f, c.g * 0.91f, c.b * 0.53f, 0.3f);
    gl.Vertex3f(r * std::cos(a) * -z * 0.5f, r * std::sin(a) * -z * 0.5f, z);
  }
  gl.End();
  gl.PointSize(1.0f);
  gl.ShadeModel(GL_SMOOTH);
  gl.Disable(GL_DEPTH_TEST);
}

// Hostile sizes and vertices: NaN and huge widths and sizes, NaN and Inf
// positions (the clip test drops them), a zero-length segment. Each case
// is scissored to its own row, so a 255-pixel line cannot hide the others.
void hostile_lines_points(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float widths[] = {nan, 1e30f, 300.0f, 0.25f, inf};
  for (int i = 0; i < 5; ++i) {
    gl.LineWidth(widths[i]);
    gl.PointSize(widths[i]);
    const float y = 6.0f + float(i) * 12.0f;
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(0, int(y) - 5, w, 12);
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Begin(GL_LINES);
    gl.Vertex2f(4.3f, y);
    gl.Vertex2f(30.7f, y + 3.0f);
    gl.Vertex2f(10.0f, y);
    gl.Vertex2f(10.0f, y);  // zero length
    gl.Vertex2f(nan, y);
    gl.Vertex2f(20.0f, y);
    gl.End();
    gl.Begin(GL_POINTS);
    gl.Vertex2f(40.5f + float(i), y);
    gl.Vertex2f(inf, y);
    gl.Vertex2f(nan, nan);
    gl.End();
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.LineWidth(1.0f);
  gl.PointSize(1.0f);
}

// Line stipple: patterns and factors on strips (continuing), separate lines
// (each restarting), a loop, clipped lines in perspective, wide lines, and
// outlines of unfilled polygons (continuing around a quad).
void stippled(const GLDispatch& gl, int w, int h, float width, GLenum shade) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LINE_STIPPLE);
  gl.LineWidth(width);
  gl.ShadeModel(shade);
  const struct {
    GLint factor;
    GLushort pattern;
  } styles[] = {{1, 0x0f0f}, {2, 0xaaaa}, {3, 0x1c47}, {1, 0x0001}, {7, 0xff00}, {1, 0xffff}};
  for (int s = 0; s < 6; ++s) {
    gl.LineStipple(styles[s].factor, styles[s].pattern);
    const float y = 6.0f + 14.0f * float(s);
    gl.Begin(GL_LINE_STRIP);
    for (int i = 0; i < 6; ++i) {
      const Color c = palette(i + s);
      gl.Color3f(c.r, c.g, c.b);
      gl.Vertex2f(3.3f + 9.7f * float(i), y + (i % 2 ? 6.3f : 0.0f));
    }
    gl.End();
    gl.Begin(GL_LINES);
    for (int i = 0; i < 4; ++i) {
      gl.Color3f(1.0f, 1.0f, float(i) / 4.0f);
      gl.Vertex2f(64.5f + 8.0f * float(i), y);
      gl.Vertex2f(70.25f + 8.0f * float(i), y + 9.0f);
    }
    gl.End();
  }
  gl.LineStipple(2, 0x3f07);
  gl.Begin(GL_LINE_LOOP);
  for (int i = 0; i < 9; ++i) {
    const float a = float(i) * 0.6981317f;
    gl.Color3f(0.5f + 0.5f * std::cos(a), 0.5f, 0.5f + 0.5f * std::sin(a));
    gl.Vertex2f(float(w) * 0.82f + 14.0f * std::cos(a), float(h) * 0.5f + 30.0f * std::sin(a));
  }
  gl.End();
  // Unfilled quads and a polygon: the pattern runs on around each outline.
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.LineStipple(1, 0x33ff);
  gl.Begin(GL_QUADS);
  for (int q = 0; q < 3; ++q) {
    gl.Color3f(0.3f, 1.0f, 0.3f);
    gl.Vertex2f(100.0f + 8.0f * float(q), 4.0f + 20.0f * float(q));
    gl.Vertex2f(118.0f + 8.0f * float(q), 4.0f + 20.0f * float(q));
    gl.Color3f(1.0f, 0.3f, 0.3f);
    gl.Vertex2f(118.0f + 8.0f * float(q), 20.0f + 20.0f * float(q));
    gl.Vertex2f(100.0f + 8.0f * float(q), 20.0f + 20.0f * float(q));
  }
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.LineStipple(1, 0xffff);
  gl.Disable(GL_LINE_STIPPLE);
  gl.LineWidth(1.0f);
  gl.ShadeModel(GL_SMOOTH);
}

// Stippled lines clipped by the frustum in perspective.
void stippled_clipped(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 10.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_LINE_STIPPLE);
  gl.LineStipple(2, 0x27ff);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i < 30; ++i) {
    const float a = float(i) * 0.41f;
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Vertex3f(3.0f * std::cos(a), 2.0f * std::sin(a * 1.3f), -2.0f - 0.2f * float(i % 7));
  }
  gl.End();
  gl.LineStipple(1, 0xffff);
  gl.Disable(GL_LINE_STIPPLE);
}

}  // namespace

void add_line_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("lines_star", 97, 83, [](const GLDispatch& gl, int w, int h) {
    lines_star(gl, w, h, 1.0f, 48.5f, 41.5f);
  }));
  scenes.push_back(make("lines_star_off_centre", 97, 83, [](const GLDispatch& gl, int w, int h) {
    lines_star(gl, w, h, 1.0f, 48.27f, 41.81f);
  }));
  scenes.push_back(make("lines_star_on_corner", 97, 83, [](const GLDispatch& gl, int w, int h) {
    lines_star(gl, w, h, 1.0f, 48.0f, 41.0f);
  }));
  for (float width : {2.0f, 3.0f, 4.49f, 7.0f}) {
    const std::string name = "lines_star_wide_" + std::to_string(int(width * 100.0f));
    scenes.push_back(make(name, 97, 83, [width](const GLDispatch& gl, int w, int h) {
      lines_star(gl, w, h, width, 48.37f, 41.62f);
    }));
  }
  scenes.push_back(make("lines_ends", 128, 128, line_ends));
  scenes.push_back(make("lines_strip_loop_smooth", 96, 96, [](const GLDispatch& gl, int w, int h) {
    strip_and_loop(gl, w, h, GL_SMOOTH);
  }));
  scenes.push_back(make("lines_strip_loop_flat", 96, 96, [](const GLDispatch& gl, int w, int h) {
    strip_and_loop(gl, w, h, GL_FLAT);
  }));
  scenes.push_back(make("lines_clipped_smooth", 96, 96, [](const GLDispatch& gl, int w, int h) {
    clipped_lines(gl, w, h, GL_SMOOTH);
  }));
  scenes.push_back(make("lines_clipped_flat", 96, 96, [](const GLDispatch& gl, int w, int h) {
    clipped_lines(gl, w, h, GL_FLAT);
  }));
  scenes.push_back(make("lines_lit", 96, 96, lit_lines));
  scenes.push_back(make("lines_fragment_ops", 97, 83, lines_fragment_ops));
  for (uint32_t seed : {1u, 2u, 3u}) {
    scenes.push_back(make("lines_random_" + std::to_string(seed), 128, 96,
                          [seed](const GLDispatch& gl, int w, int h) {
                            random_lines(gl, w, h, seed, false);
                          }));
    scenes.push_back(make("lines_random_wide_" + std::to_string(seed), 128, 96,
                          [seed](const GLDispatch& gl, int w, int h) {
                            random_lines(gl, w, h, seed, true);
                          }));
  }
  Scene z16 = make("lines_random_z16", 128, 96, [](const GLDispatch& gl, int w, int h) {
    random_lines(gl, w, h, 4u, true);
  });
  z16.depth_bits = 16;
  z16.stencil_bits = 0;
  scenes.push_back(z16);
  scenes.push_back(make("points_sizes", 72, 128, point_sizes));
  scenes.push_back(make("points_perspective_smooth", 96, 96, [](const GLDispatch& gl, int w, int h) {
    perspective_points(gl, w, h, GL_SMOOTH);
  }));
  scenes.push_back(make("points_perspective_flat", 96, 96, [](const GLDispatch& gl, int w, int h) {
    perspective_points(gl, w, h, GL_FLAT);
  }));
  scenes.push_back(make("lines_points_hostile", 64, 64, hostile_lines_points));
  scenes.push_back(make("lines_stipple", 160, 96, [](const GLDispatch& gl, int w, int h) {
    stippled(gl, w, h, 1.0f, GL_SMOOTH);
  }));
  scenes.push_back(make("lines_stipple_wide_flat", 160, 96, [](const GLDispatch& gl, int w, int h) {
    stippled(gl, w, h, 3.0f, GL_FLAT);
  }));
  scenes.push_back(make("lines_stipple_clipped", 96, 96, stippled_clipped));
}
