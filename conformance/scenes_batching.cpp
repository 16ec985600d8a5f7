// Scenes that exercise how Mesa cuts the immediate-mode stream into draws:
// long batches that overflow its 512 KiB vertex buffer mid-primitive, runs of
// mergeable glBegin/glEnd pairs where only some vertices are clipped, and
// vertex-format changes (glColor3f vs glColor4f, glVertex2/3/4) between and
// inside primitives. Each cut decides on its own whether llvmpipe takes the
// draw pipeline, which changes quad splitting and culling.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <random>

namespace {

using namespace scene;

// A perspective view of a wavy grid that reaches past the near and side
// planes, so some draws clip and others do not.
void perspective_setup(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.6, 0.6, -0.45, 0.45, 1.0, 30.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0.2f, -0.8f, -6.0f);
  gl.Rotatef(-62.0f, 1.0f, 0.1f, 0.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
}

float wave(float x, float y) { return 0.35f * std::sin(1.7f * x) * std::cos(1.3f * y); }

// One glBegin(GL_QUADS)/glEnd per grid cell (they merge), or one for the
// whole grid; smooth colours show which diagonal each quad was split along.
// With `redundant_state`, calls that leave the state as it is (which must not
// end the merge) stand between the cells, and every 50th cell a real change.
// With `texcoords`, every vertex also carries texture coordinates, which
// enlarge Mesa's vertex and so move where the buffer wraps.
void quad_grid(const GLDispatch& gl, int w, int h, int n, bool one_begin, bool flat, bool cull,
               bool redundant_state = false, bool texcoords = false) {
  perspective_setup(gl, w, h);
  gl.ShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  if (cull) gl.Enable(GL_CULL_FACE);
  clear_all(gl, 0.05f, 0.05f, 0.1f, 1.0f);
  const float step = 8.0f / float(n);
  if (one_begin) gl.Begin(GL_QUADS);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (redundant_state) {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        gl.ShadeModel(GL_SMOOTH);
        gl.MatrixMode(GL_MODELVIEW);
        gl.ClearColor(0.05f, 0.05f, 0.1f, 1.0f);
        gl.DepthMask(GL_TRUE);
        const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        gl.MultMatrixf(identity);
        if ((i + j * n) % 50 == 0) gl.DepthFunc(GL_LEQUAL);
        if ((i + j * n) % 50 == 1) gl.DepthFunc(GL_LESS);
      }
      if (!one_begin) gl.Begin(GL_QUADS);
      const float x0 = -4.0f + step * float(i), y0 = -4.0f + step * float(j);
      const float xs[4] = {x0, x0 + step, x0 + step, x0};
      const float ys[4] = {y0, y0, y0 + step, y0 + step};
      for (int k = 0; k < 4; ++k) {
        gl.Color4f(0.5f + 0.5f * std::sin(3.1f * xs[k]), 0.5f + 0.5f * std::cos(2.3f * ys[k]),
                   float((i + j + k) % 3) * 0.5f, 1.0f);
        if (texcoords) gl.TexCoord4f(xs[k], ys[k], 0.0f, 1.0f);
        gl.Vertex3f(xs[k], ys[k], wave(xs[k], ys[k]));
      }
      if (!one_begin) gl.End();
    }
  }
  if (one_begin) gl.End();
  gl.Disable(GL_CULL_FACE);
  gl.ShadeModel(GL_SMOOTH);
}

// Long strips: each is cut when the vertex buffer fills, with the last two
// (or three) vertices copied into the continuation. Texture coordinates and
// edge flags (drawn with nothing, but part of Mesa's vertex format) move
// the cut points.
void long_strips(const GLDispatch& gl, int w, int h, GLenum mode, bool texcoords = false) {
  perspective_setup(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const int rows = 6, columns = 6000;
  for (int r = 0; r < rows; ++r) {
    gl.Begin(mode);
    for (int c = 0; c <= columns; ++c) {
      const float x = -4.5f + 9.0f * float(c) / float(columns);
      for (int e = 0; e < 2; ++e) {
        const float y = -4.0f + 8.0f * float(r + e) / float(rows) + 0.01f * float(c % 7);
        gl.Color3f(0.5f + 0.5f * std::sin(40.0f * x), float(e), float(c % 5) * 0.25f);
        if (texcoords) {
          gl.TexCoord3f(x, y, 0.5f);
          if (r >= 3) gl.EdgeFlag(GLboolean(c % 2));
        }
        gl.Vertex3f(x, y, wave(x, y));
      }
    }
    gl.End();
  }
}

// Colour and position formats change between and inside primitives; with
// `texcoords`, texture coordinates of growing size join the format too.
void format_changes(const GLDispatch& gl, int w, int h, bool texcoords = false) {
  perspective_setup(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.1f, 1.0f);
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f), c(0.0f, 1.0f);
  for (int p = 0; p < 300; ++p) {
    gl.Begin(p % 5 == 0 ? GL_QUADS : GL_TRIANGLES);
    const int n = p % 5 == 0 ? 8 : 6;
    for (int v = 0; v < n; ++v) {
      switch ((p * 7 + v) % 4) {
        case 0: gl.Color3f(c(rng), c(rng), c(rng)); break;
        case 1: gl.Color4f(c(rng), c(rng), c(rng), c(rng)); break;
        case 2: gl.Color4ub(GLubyte(p), GLubyte(v * 40), 200, 128); break;
        default: break;  // keep the previous colour
      }
      if (texcoords && (p + v) % 13 == 0) gl.TexCoord1f(float(v));
      if (texcoords && p % 37 == 5 && v == 2) gl.TexCoord4f(1.0f, 2.0f, 3.0f, 4.0f);
      const float x = u(rng), y = u(rng);
      if ((p + v) % 3 == 0)
        gl.Vertex4f(2.0f * x, 2.0f * y, 2.0f * wave(x, y), 2.0f);
      else if ((p + v) % 3 == 1)
        gl.Vertex3f(x, y, wave(x, y));
      else
        gl.Vertex2f(x, y);
    }
    gl.End();
  }
}

// Draws longer than one of the draw module's segments: a spiral fan whose
// second half winds back (back faces), a convex polygon reaching past the
// view, both cut into 1024-vertex fan segments that restart from the hub,
// and a band of GL_TRIANGLES cut into 4096-vertex segments. Textured and lit
// two-sided, so every per-vertex output crosses the cuts (FixedGL shades such
// draws one segment at a time).
void long_fans_textured(const GLDispatch& gl, int w, int h) {
  perspective_setup(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  const std::vector<uint8_t> img = checker_image(16, 16, 2);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.Enable(GL_TEXTURE_2D);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  gl.Enable(GL_COLOR_MATERIAL);
  auto vertex = [&](float x, float y, int k) {
    gl.Color3f(0.5f + 0.5f * std::sin(0.01f * float(k)), float(k % 3) * 0.5f, 0.8f);
    gl.Normal3f(0.3f * std::cos(0.02f * float(k)), 0.2f, 1.0f);
    gl.TexCoord2f(0.3f * x, 0.3f * y);
    gl.Vertex3f(x, y, wave(x, y));
  };
  const int rim = 5000;
  gl.Begin(GL_TRIANGLE_FAN);
  vertex(-1.5f, 0.0f, 0);
  for (int k = 0; k < rim; ++k) {
    const bool back = k >= rim / 2;  // winding back along a wider spiral
    const float turn = float(back ? rim - k : k) / float(rim / 2);
    const float a = 6.2831853f * 2.0f * turn, r = 0.5f + 2.5f * turn + (back ? 0.8f : 0.0f);
    vertex(-1.5f + r * std::cos(a), r * std::sin(a), k);
  }
  gl.End();
  gl.Begin(GL_POLYGON);
  for (int k = 0; k < rim; ++k) {
    const float a = 6.2831853f * float(k) / float(rim);
    vertex(2.5f + 2.2f * std::cos(a), 1.0f + 2.2f * std::sin(a), k);
  }
  gl.End();
  gl.Begin(GL_TRIANGLES);
  for (int t = 0; t < 1800; ++t) {
    const float x = -4.5f + 9.0f * float(t) / 1800.0f, y = -3.0f + 0.5f * std::sin(0.05f * float(t));
    const float flip = t % 2 ? -1.0f : 1.0f;  // every other triangle faces away
    vertex(x, y, t);
    vertex(x + 0.08f, y + 0.02f * flip, t + 1);
    vertex(x + 0.02f, y + 0.3f * flip, t + 2);
  }
  gl.End();
}

}  // namespace

void add_batching_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("batch_quads_merged", 128, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 24, false, false, false);
  }));
  scenes.push_back(make("batch_quads_one_begin", 128, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 24, true, false, false);
  }));
  scenes.push_back(make("batch_quads_redundant_state", 128, 96,
                        [](const GLDispatch& gl, int w, int h) {
                          quad_grid(gl, w, h, 24, false, false, false, true);
                        }));
  scenes.push_back(make("batch_quads_culled", 128, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 24, false, true, true);
  }));
  // 160 x 160 quads: 102400 vertices, several buffer wraps.
  scenes.push_back(make("batch_quads_wrapping", 256, 192, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 160, true, false, false);
  }));
  scenes.push_back(make("batch_quads_wrapping_merged", 256, 192,
                        [](const GLDispatch& gl, int w, int h) { quad_grid(gl, w, h, 160, false, false, false); }));
  scenes.push_back(make("batch_long_tristrips", 256, 192, [](const GLDispatch& gl, int w, int h) {
    long_strips(gl, w, h, GL_TRIANGLE_STRIP);
  }));
  scenes.push_back(make("batch_long_quadstrips", 256, 192, [](const GLDispatch& gl, int w, int h) {
    long_strips(gl, w, h, GL_QUAD_STRIP);
  }));
  scenes.push_back(make("batch_format_changes", 128, 96,
                        [](const GLDispatch& gl, int w, int h) { format_changes(gl, w, h); }));
  scenes.push_back(make("batch_format_changes_texcoord", 128, 96,
                        [](const GLDispatch& gl, int w, int h) { format_changes(gl, w, h, true); }));
  scenes.push_back(make("batch_long_quadstrips_texcoord", 256, 192,
                        [](const GLDispatch& gl, int w, int h) {
                          long_strips(gl, w, h, GL_QUAD_STRIP, true);
                        }));
  scenes.push_back(make("batch_quads_wrapping_texcoord", 256, 192,
                        [](const GLDispatch& gl, int w, int h) {
                          quad_grid(gl, w, h, 160, true, false, false, false, true);
                        }));
  scenes.push_back(make("batch_long_fans_textured", 256, 192,
                        [](const GLDispatch& gl, int w, int h) { long_fans_textured(gl, w, h); }));
}
