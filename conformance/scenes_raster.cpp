// Rasterization and per-fragment scenes: coverage (fill rule, pixel-centre
// and pixel-edge vertices, tiny and huge triangles), primitive assembly and
// shading, depth test, culling, colour mask, buffer formats and GL errors.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace {

using namespace scene;

constexpr Color kRed{1.0f, 0.0f, 0.0f, 1.0f};
constexpr Color kGreen{0.0f, 1.0f, 0.0f, 1.0f};
constexpr Color kBlue{0.0f, 0.0f, 1.0f, 1.0f};
constexpr float kPi = 3.14159265358979f;

// --- Single triangles -------------------------------------------------------

void smooth_triangle(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.8f, -0.7f, 0.0f, kRed), vtx(0.9f, -0.3f, 0.0f, kGreen),
        vtx(-0.1f, 0.85f, 0.0f, kBlue)});
}

// One counter-clockwise and one clockwise triangle: llvmpipe reorders
// clockwise vertices, and flat shading must still take the provoking (last)
// vertex's colour.
void flat_triangles(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.ShadeModel(GL_FLAT);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.9f, -0.8f, 0.0f, kRed), vtx(0.1f, -0.6f, 0.0f, kGreen),
        vtx(-0.5f, 0.7f, 0.0f, palette(3)), vtx(0.2f, -0.7f, 0.0f, kBlue),
        vtx(0.4f, 0.8f, 0.0f, kRed), vtx(0.9f, -0.5f, 0.0f, palette(5))});
}

// --- Fill rule --------------------------------------------------------------

// Emits one triangle in a single colour, so shading mode does not matter and
// a pixel claimed by the wrong neighbour is a colour error.
void solid_triangle(const GLDispatch& gl, float ax, float ay, float bx, float by, float cx,
                   float cy, Color c) {
  gl.Color4f(c.r, c.g, c.b, c.a);
  gl.Vertex2f(ax, ay);
  gl.Vertex2f(bx, by);
  gl.Vertex2f(cx, cy);
}

// A grid of cells covering the window exactly, each split into two
// triangles. Interior grid points are jittered in steps of `step` pixels, so
// many shared edges pass exactly through pixel centres and corners, where
// the fill rule decides. Windings and diagonals alternate by cell.
void jittered_grid(const GLDispatch& gl, int w, int h, int cols, int rows, float step,
                  unsigned seed) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  std::mt19937 rng(seed);
  std::vector<float> px((cols + 1) * (rows + 1)), py(px.size());
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= cols; ++i) {
      bool interior = i > 0 && i < cols && j > 0 && j < rows;
      int jx = interior ? static_cast<int>(rng() % 9) - 4 : 0;
      int jy = interior ? static_cast<int>(rng() % 9) - 4 : 0;
      px[j * (cols + 1) + i] = static_cast<float>(i) * w / cols + jx * step;
      py[j * (cols + 1) + i] = static_cast<float>(j) * h / rows + jy * step;
    }
  }
  auto at = [&](int i, int j) { return j * (cols + 1) + i; };
  gl.Begin(GL_TRIANGLES);
  int k = 0;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i + j) % 2) {  // diagonal a-c, counter-clockwise
        solid_triangle(gl, px[a], py[a], px[b], py[b], px[c], py[c], palette(k++));
        solid_triangle(gl, px[a], py[a], px[c], py[c], px[d], py[d], palette(k++));
      } else {  // diagonal b-d, clockwise
        solid_triangle(gl, px[a], py[a], px[d], py[d], px[b], py[b], palette(k++));
        solid_triangle(gl, px[b], py[b], px[d], py[d], px[c], py[c], palette(k++));
      }
    }
  }
  gl.End();
}

// A flat-shaded triangle fan around (cx, cy) reaching past the window edges;
// every slice takes its own provoking-vertex colour.
void fan(const GLDispatch& gl, int w, int h, float cx, float cy, int slices) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  gl.ShadeModel(GL_FLAT);
  float radius = 1.5f * static_cast<float>(w > h ? w : h);
  std::vector<Vertex> vertices{vtx(cx, cy, 0.0f, palette(0))};
  for (int i = 0; i <= slices; ++i) {
    float angle = 2.0f * kPi * static_cast<float>(i % slices) / static_cast<float>(slices);
    vertices.push_back(vtx(cx + radius * std::cos(angle), cy + radius * std::sin(angle), 0.0f,
                           palette(i + 1)));
  }
  emit(gl, GL_TRIANGLE_FAN, vertices);
}

// --- Pixel-aligned vertices ------------------------------------------------

// Triangles whose vertices all sit at `offset` within a pixel (0.5: pixel
// centres, 0: pixel corners), with shared diagonals and horizontal/vertical
// edges running exactly along rows and columns of centres or corners.
void aligned_triangles(const GLDispatch& gl, int w, int h, float offset) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  auto p = [offset](int v) { return static_cast<float>(v) + offset; };
  gl.Begin(GL_TRIANGLES);
  // A square split along its diagonal, both windings.
  solid_triangle(gl, p(4), p(4), p(28), p(4), p(4), p(28), palette(0));
  solid_triangle(gl, p(28), p(4), p(28), p(28), p(4), p(28), palette(1));
  // A square split along the other diagonal, clockwise.
  solid_triangle(gl, p(34), p(4), p(34), p(28), p(58), p(4), palette(2));
  solid_triangle(gl, p(58), p(4), p(34), p(28), p(58), p(28), palette(3));
  // Thin slabs one and two pixels tall with edges on a row of centres/corners.
  solid_triangle(gl, p(4), p(33), p(60), p(33), p(4), p(34), palette(4));
  solid_triangle(gl, p(60), p(33), p(60), p(34), p(4), p(34), palette(5));
  solid_triangle(gl, p(4), p(36), p(60), p(38), p(4), p(38), palette(6));
  // Vertical and shallow slopes meeting at shared vertices.
  solid_triangle(gl, p(10), p(42), p(20), p(60), p(10), p(60), palette(7));
  solid_triangle(gl, p(10), p(42), p(30), p(42), p(20), p(60), palette(8));
  solid_triangle(gl, p(30), p(42), p(30), p(60), p(20), p(60), palette(9));
  solid_triangle(gl, p(32), p(42), p(62), p(43), p(32), p(61), palette(10));
  gl.End();
}

// Many sub-pixel triangles: some contain a pixel centre, most none.
void tiny_triangles(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> ux(0.0f, static_cast<float>(w));
  std::uniform_real_distribution<float> uy(0.0f, static_cast<float>(h));
  std::uniform_real_distribution<float> size(0.05f, 1.5f), angle(0.0f, 2.0f * kPi);
  gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 400; ++i) {
    float cx = ux(rng), cy = uy(rng);
    if (i % 4 == 0) {  // centred on a pixel centre
      cx = std::floor(cx) + 0.5f;
      cy = std::floor(cy) + 0.5f;
    }
    float s = size(rng), a = angle(rng);
    float x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      float ak = a + static_cast<float>(k) * 2.0f * kPi / 3.0f;
      x[k] = cx + s * std::cos(ak);
      y[k] = cy + s * std::sin(ak);
    }
    solid_triangle(gl, x[0], y[0], x[1], y[1], x[2], y[2], palette(i));
  }
  gl.End();
}

// Long triangles thinner than a pixel, at many angles.
void slivers(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> ux(0.0f, static_cast<float>(w));
  std::uniform_real_distribution<float> uy(0.0f, static_cast<float>(h));
  std::uniform_real_distribution<float> length(20.0f, 90.0f), width(0.1f, 0.9f),
      angle(0.0f, kPi);
  gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 40; ++i) {
    float cx = ux(rng), cy = uy(rng), l = length(rng), t = width(rng), a = angle(rng);
    float dx = std::cos(a), dy = std::sin(a);
    solid_triangle(gl, cx - dx * l / 2, cy - dy * l / 2, cx + dx * l / 2, cy + dy * l / 2,
                  cx - dx * l / 2 - dy * t, cy - dy * l / 2 + dx * t, palette(i));
  }
  gl.End();
}

// A huge triangle with one edge crossing the window: the edge runs through
// (x0, y0) and (x1, y1), its ends `reach` units beyond, and the third vertex
// lies `reach` units off to the left of it.
std::vector<Vertex> huge_triangle(float x0, float y0, float x1, float y1, float reach, float z,
                                 int color) {
  float dx = x1 - x0, dy = y1 - y0, length = std::sqrt(dx * dx + dy * dy);
  dx /= length;
  dy /= length;
  return {vtx(x0 - reach * dx, y0 - reach * dy, -z, palette(color)),
          vtx(x1 + reach * dx, y1 + reach * dy, z, palette(color + 1)),
          vtx(x0 - reach * dy, y0 + reach * dx, 0.0f, palette(color + 2))};
}

// Triangles far larger than the window, so the clipper cuts them down, with
// edges crossing the window at several angles and overlapping in depth.
void large_triangles(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 0.0f);
  gl.Enable(GL_DEPTH_TEST);
  for (const auto& t : {huge_triangle(0.0f, 20.0f, 97.0f, 35.0f, 3.0e3f, 0.8f, 0),
                        huge_triangle(60.0f, 61.0f, 30.0f, 0.0f, 1.0e5f, 0.5f, 3),
                        huge_triangle(97.0f, 5.0f, 0.0f, 50.0f, 1.0e7f, -0.3f, 6)})
    emit(gl, GL_TRIANGLES, t);
}

// --- Primitive types ---------------------------------------------------------

// Assigns well-separated colours to a list of 2D NDC points.
std::vector<Vertex> colored(const std::vector<std::pair<float, float>>& points, int first) {
  std::vector<Vertex> out;
  for (size_t i = 0; i < points.size(); ++i)
    out.push_back(vtx(points[i].first, points[i].second, 0.0f,
                      palette(first + static_cast<int>(i))));
  return out;
}

using Points = std::vector<std::pair<float, float>>;

// Counter-clockwise, clockwise, and a trapezoid.
Points quad_points() {
  return {{-0.9f, -0.9f}, {-0.2f, -0.85f}, {-0.15f, -0.1f}, {-0.95f, -0.2f},
          {0.1f, -0.9f},  {0.1f, -0.1f},   {0.9f, -0.15f},  {0.85f, -0.8f},
          {-0.6f, 0.1f},  {0.7f, 0.15f},   {0.4f, 0.9f},    {-0.3f, 0.8f}};
}

// Six irregular quads in a row.
Points quad_strip_points() {
  Points points;
  for (int i = 0; i < 7; ++i) {
    float x = -0.9f + 0.3f * static_cast<float>(i);
    points.push_back({x, -0.6f + 0.15f * static_cast<float>(i % 2)});
    points.push_back(
        {x + 0.05f * static_cast<float>(i % 3), 0.6f - 0.1f * static_cast<float>(i % 2)});
  }
  return points;
}

// A zigzag of eight triangles.
Points triangle_strip_points() {
  Points points;
  for (int i = 0; i < 10; ++i)
    points.push_back({-0.9f + 0.2f * static_cast<float>(i),
                      i % 2 ? 0.7f : -0.5f - 0.04f * static_cast<float>(i)});
  return points;
}

// Seven slices around an off-centre point, not closing the circle.
Points triangle_fan_points() {
  Points points{{0.0f, -0.2f}};
  for (int i = 0; i < 8; ++i) {
    float angle = 0.3f + 0.75f * static_cast<float>(i);
    points.push_back({0.85f * std::cos(angle), -0.2f + 0.75f * std::sin(angle)});
  }
  return points;
}

// A convex n-gon centred at (cx, 0); clockwise when `clockwise`.
Points polygon_points(int n, float cx, bool clockwise) {
  Points points;
  float sign = clockwise ? -1.0f : 1.0f;
  for (int i = 0; i < n; ++i) {
    float angle = sign * 2.0f * kPi * static_cast<float>(i) / static_cast<float>(n) + 0.2f;
    points.push_back({cx + 0.45f * std::cos(angle), 0.8f * std::sin(angle)});
  }
  return points;
}

void primitives(const GLDispatch& gl, int w, int h, GLenum mode, GLenum shade) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.ShadeModel(shade);
  switch (mode) {
    case GL_QUADS: emit(gl, mode, colored(quad_points(), 0)); break;
    case GL_QUAD_STRIP: emit(gl, mode, colored(quad_strip_points(), 0)); break;
    case GL_TRIANGLE_STRIP: emit(gl, mode, colored(triangle_strip_points(), 0)); break;
    case GL_TRIANGLE_FAN: emit(gl, mode, colored(triangle_fan_points(), 0)); break;
    case GL_POLYGON:
      emit(gl, mode, colored(polygon_points(6, -0.5f, false), 0));
      emit(gl, mode, colored(polygon_points(7, 0.45f, true), 10));
      break;
  }
}

// --- Depth test ----------------------------------------------------------------

// Overlapping triangles at several depths: constant z = 0 (window depth 0.5,
// equal to the cleared value), a slope through the clear depth, a triangle
// drawn twice at the same depth, and two interpenetrating triangles.
void depth_layers(const GLDispatch& gl) {
  emit(gl, GL_TRIANGLES,
       {vtx(-0.95f, -0.9f, 0.0f, palette(0)), vtx(0.3f, -0.9f, 0.0f, palette(1)),
        vtx(-0.3f, 0.9f, 0.0f, palette(2)),
        vtx(-0.9f, 0.5f, -0.9f, palette(3)), vtx(0.9f, 0.2f, 0.9f, palette(4)),
        vtx(0.6f, 0.95f, 0.1f, palette(5)),
        vtx(0.0f, -0.8f, -0.3f, palette(6)), vtx(0.9f, -0.6f, -0.3f, palette(7)),
        vtx(0.5f, 0.1f, -0.3f, palette(8)),
        vtx(0.0f, -0.8f, -0.3f, kRed), vtx(0.9f, -0.6f, -0.3f, kGreen),
        vtx(0.5f, 0.1f, -0.3f, kBlue),
        vtx(-0.9f, -0.2f, -0.7f, palette(9)), vtx(0.2f, -0.3f, 0.6f, palette(10)),
        vtx(-0.4f, 0.4f, -0.7f, palette(11)),
        vtx(-0.9f, -0.5f, 0.5f, palette(12)), vtx(0.2f, 0.1f, -0.6f, palette(13)),
        vtx(-0.7f, 0.3f, 0.5f, palette(14))});
}

void depth_func(const GLDispatch& gl, int w, int h, GLenum func) {
  setup_ndc(gl, w, h);
  gl.DepthMask(GL_TRUE);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f, 0.5);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(func);
  depth_layers(gl);
}

// With depth writes off, a nearer triangle passes the test but leaves the
// depth buffer alone, so a later, farther triangle still overwrites it.
void depth_mask_off(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.DepthMask(GL_TRUE);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.9f, -0.9f, 0.0f, kRed), vtx(0.9f, -0.9f, 0.2f, kGreen),
        vtx(0.0f, 0.9f, -0.2f, kBlue)});
  gl.DepthMask(GL_FALSE);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.7f, -0.5f, -0.6f, palette(1)), vtx(0.6f, -0.6f, -0.5f, palette(2)),
        vtx(-0.1f, 0.6f, -0.6f, palette(3))});
  emit(gl, GL_TRIANGLES,
       {vtx(-0.2f, -0.8f, -0.3f, palette(4)), vtx(0.9f, 0.0f, 0.5f, palette(5)),
        vtx(-0.6f, 0.7f, -0.1f, palette(6))});
}

// Two overlapping sloped triangles under the default depth test, for the
// depth buffer formats (stencil is cleared to 0x5A, the top byte of Z24S8).
void depth_slopes(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f, 1.0, 0x5A);
  gl.Enable(GL_DEPTH_TEST);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.9f, -0.9f, -0.95f, kRed), vtx(0.9f, -0.7f, 0.93f, kGreen),
        vtx(-0.2f, 0.9f, 0.31f, kBlue),
        vtx(-0.8f, 0.2f, 0.77f, palette(1)), vtx(0.8f, -0.9f, -0.41f, palette(2)),
        vtx(0.7f, 0.9f, 0.05f, palette(3))});
}

// --- Hidden triangles (raster/depth_bounds.h) -----------------------------------

// A grid of small triangles over a wavy surface (flat with `amplitude` 0),
// `z_shift` behind it, reaching `reach` from the centre each way.
std::vector<Vertex> wavy_layer(float z_shift, int first_color, float amplitude = 0.35f,
                               int cols = 26, int rows = 15, float reach = 0.95f) {
  auto corner = [&](int i, int j) {
    const float x = reach * (2.0f * float(i) / float(cols) - 1.0f);
    const float y = reach * (2.0f * float(j) / float(rows) - 1.0f);
    const float z = amplitude * std::sin(3.0f * x) * std::cos(2.0f * y) + z_shift;
    return vtx(x, y, z, palette(first_color + (i * 7 + j * 3) % 11));
  };
  std::vector<Vertex> v;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      for (auto [di, dj] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}})
        v.push_back(corner(i + di, j + dj));
  return v;
}

// The start of a hidden-layer scene: cleared buffers and the depth test;
// returns how it draws a layer, as a draw of its own.
auto start_hidden_layers(const GLDispatch& gl, int w, int h, GLenum func) {
  setup_ndc(gl, w, h);
  gl.DepthMask(GL_TRUE);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f, 1.0, 0);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(func);
  return [&gl](const std::vector<Vertex>& v) {
    emit(gl, GL_TRIANGLES, v);
    gl.Flush();
  };
}

// Layers drawn behind, at and in front of others, for the test that skips
// triangles the depth test hides entirely (raster/depth_bounds.h). Here,
// flat ones: layers in front of a scissored depth clear and of far depths
// the application wrote through OSMesaGetDepthBuffer, each starting where
// the draw before ended, so that bounds outliving their draw would hide
// them; then one at exactly a layer's depth (hidden under GL_LESS, drawn
// under GL_LEQUAL). glFlush ends each draw (Mesa would merge them), and the
// first layers are coarse: the test pauses after a run of triangles it
// cannot hide. The size leaves partial 8x8 blocks.
void flat_hidden_layers(const GLDispatch& gl, int w, int h, GLenum func) {
  const auto layer = start_hidden_layers(gl, w, h, func);
  // The layers run bottom to top; these top to bottom.
  auto top_first = [](std::vector<Vertex> v) { return std::vector<Vertex>(v.rbegin(), v.rend()); };
  // Coarse and over the whole buffer, so that testing never pauses in it,
  // then again behind, so that the bounds it reads last, at the top, are
  // those of its own depths.
  std::vector<Vertex> first = wavy_layer(-0.5f, 0, 0.0f, 10, 6, 1.0f);
  const std::vector<Vertex> again = wavy_layer(0.9f, 1, 0.0f, 10, 6, 1.0f);
  first.insert(first.end(), again.begin(), again.end());
  layer(first);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(w / 5, h * 3 / 4, w / 3, h / 4);  // the top
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  layer(top_first(wavy_layer(0.0f, 2, 0.0f)));
  // Far depths written straight into the bottom rows (Z24S8: depth in the low
  // 24 bits; OSMesa's rows run bottom to top).
  GLint bw = 0, bh = 0, bytes = 0;
  void* buffer = nullptr;
  if (gl.OSMesaGetDepthBuffer(gl.OSMesaGetCurrentContext(), &bw, &bh, &bytes, &buffer) &&
      bytes == 4) {
    auto* depth = static_cast<uint32_t*>(buffer);
    for (int y = 0; y < bh / 4; ++y)
      for (int x = bw / 2; x < bw - 3; ++x) depth[size_t(y) * size_t(bw) + size_t(x)] |= 0xffffffu;
  }
  layer(wavy_layer(0.1f, 4, 0.0f));
  std::vector<Vertex> same = wavy_layer(-0.5f, 0, 0.0f, 10, 6, 1.0f);
  for (Vertex& v : same) v.c = kRed;
  layer(same);
}

// The wavy hidden layers (see flat_hidden_layers): ones hidden by a layer
// drawn before and by a patch in their own draw, hidden ones with depth
// writes off, hidden ones whose stencil zfail operation must still run, and
// one that glPolygonOffset pulls in front.
void wavy_hidden_layers(const GLDispatch& gl, int w, int h, GLenum func) {
  const auto layer = start_hidden_layers(gl, w, h, func);
  // Coarse, so that the test does not pause before the hidden layers.
  layer(wavy_layer(0.0f, 0, 0.35f, 10, 6));
  layer(wavy_layer(0.3f, 7));
  std::vector<Vertex> patch = wavy_layer(-0.2f, 9);
  patch.resize(patch.size() / 5);  // the bottom rows
  const std::vector<Vertex> behind = wavy_layer(0.25f, 4);
  patch.insert(patch.end(), behind.begin(), behind.end());
  layer(patch);
  gl.DepthMask(GL_FALSE);
  layer(wavy_layer(0.45f, 1));
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  gl.StencilOp(GL_KEEP, GL_INCR, GL_KEEP);
  layer(wavy_layer(0.4f, 5));
  gl.Disable(GL_STENCIL_TEST);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(0.0f, -1.5e6f);
  layer(wavy_layer(0.15f, 6));
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(0.0f, 0.0f);
  gl.DepthFunc(GL_LESS);
}

void add_hidden_layer_scenes(std::vector<Scene>& scenes) {
  for (GLenum func : {GL_LESS, GL_LEQUAL}) {
    const std::string suffix = func == GL_LESS ? "_less" : "_lequal";
    scenes.push_back(make("hidden_layers_flat" + suffix, 133, 77,
                          [func](const GLDispatch& gl, int w, int h) {
                            flat_hidden_layers(gl, w, h, func);
                          }));
    scenes.push_back(make("hidden_layers_wavy" + suffix, 133, 77,
                          [func](const GLDispatch& gl, int w, int h) {
                            wavy_hidden_layers(gl, w, h, func);
                          }));
  }
}

// --- Culling -------------------------------------------------------------------

// Counter-clockwise and clockwise triangles side by side, then a strip, a quad
// and a polygon of each winding.
void winding_mix(const GLDispatch& gl) {
  gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 8; ++i) {
    float x = -0.95f + 0.24f * static_cast<float>(i), y = -0.9f;
    Color c = palette(i);
    gl.Color4f(c.r, c.g, c.b, c.a);
    gl.Vertex2f(x, y);
    if (i % 2) {
      gl.Vertex2f(x + 0.1f, y + 0.5f);
      gl.Vertex2f(x + 0.2f, y);
    } else {
      gl.Vertex2f(x + 0.2f, y);
      gl.Vertex2f(x + 0.1f, y + 0.5f);
    }
  }
  gl.End();
  emit(gl, GL_TRIANGLE_STRIP,
       colored({{-0.9f, -0.3f}, {-0.9f, 0.1f}, {-0.6f, -0.3f}, {-0.6f, 0.1f}, {-0.3f, -0.25f}},
               8));
  emit(gl, GL_QUADS,
       colored({{0.0f, -0.3f}, {0.4f, -0.3f}, {0.4f, 0.1f}, {0.0f, 0.1f},  // CCW
                {0.5f, -0.3f}, {0.5f, 0.1f}, {0.9f, 0.1f}, {0.9f, -0.3f}},  // CW
               13));
  emit(gl, GL_POLYGON, colored({{-0.8f, 0.3f}, {-0.2f, 0.35f}, {-0.3f, 0.9f}, {-0.7f, 0.8f}}, 21));
  emit(gl, GL_POLYGON, colored({{0.2f, 0.3f}, {0.3f, 0.9f}, {0.8f, 0.8f}, {0.9f, 0.35f}}, 25));
}

void cull(const GLDispatch& gl, int w, int h, GLenum face, GLenum front) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(face);
  gl.FrontFace(front);
  winding_mix(gl);
}

// --- Colour mask ----------------------------------------------------------------

// A masked clear and triangles drawn through different channel masks.
void color_mask_partial(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  clear_all(gl, 0.2f, 0.4f, 0.6f, 0.8f);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE);
  gl.ClearColor(0.9f, 0.9f, 0.1f, 0.3f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.9f, -0.9f, 0.0f, kRed), vtx(0.6f, -0.8f, 0.0f, kGreen),
        vtx(-0.3f, 0.8f, 0.0f, kBlue)});
  gl.ColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.4f, -0.7f, 0.0f, palette(1)), vtx(0.9f, -0.2f, 0.0f, palette(2)),
        vtx(0.2f, 0.9f, 0.0f, palette(3))});
}

// A triangle that writes only depth (all channels masked) hides part of a
// farther one drawn afterwards.
void color_mask_depth_only(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.5f, -0.9f, -0.5f, kRed), vtx(0.5f, -0.9f, -0.4f, kRed),
        vtx(0.0f, 0.9f, -0.6f, kRed)});
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  emit(gl, GL_TRIANGLES,
       {vtx(-0.9f, -0.6f, 0.2f, kGreen), vtx(0.9f, -0.5f, 0.0f, kBlue),
        vtx(0.1f, 0.8f, 0.1f, palette(4))});
}

// A viewport inside the window: smooth triangles reaching past it (clipped
// to the viewport), wide lines and big points crossing its edge (drawn
// whole, cut only by the window), with the viewport's origin at fractional
// and odd positions. Rendered into the buffer formats below, with and
// without a depth buffer: llvmpipe changes its clipping (a guard band and a
// viewport scissor) for a BGRA buffer without depth and stencil, and
// scissors to the viewport when point sizes come from the vertices (here by
// a distance attenuation that leaves the size as it is).
void inset_viewport(const GLDispatch& gl, int w, int h, bool per_vertex_point_size) {
  gl.Viewport(0, 0, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.Viewport(13, 9, w - 30, h - 21);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  emit(gl, GL_TRIANGLES,
       {vtx(-1.6f, -1.3f, 0.0f, kRed), vtx(1.4f, -0.6f, 0.0f, kGreen),
        vtx(-0.2f, 1.7f, 0.0f, kBlue), vtx(0.6f, 0.2f, 0.0f, palette(3)),
        vtx(2.5f, 0.5f, 0.0f, palette(4)), vtx(0.9f, 2.2f, 0.0f, palette(5))});
  gl.LineWidth(5.0f);
  emit(gl, GL_LINES,
       {vtx(-0.9f, -0.98f, 0.0f, palette(6)), vtx(0.9f, -1.0f, 0.0f, palette(7)),
        vtx(0.99f, -0.8f, 0.0f, palette(8)), vtx(1.0f, 0.7f, 0.0f, palette(9))});
  gl.LineWidth(1.0f);
  gl.PointSize(9.0f);
  const GLfloat attenuation[3] = {1.0f, 0.0f, per_vertex_point_size ? 1e-6f : 0.0f};
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);  // eye z 0: size 9
  emit(gl, GL_POINTS,
       {vtx(-0.97f, 0.2f, 0.0f, palette(10)), vtx(0.5f, 0.99f, 0.0f, palette(11)),
        vtx(0.98f, 0.97f, 0.0f, palette(12))});
  const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
  gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
  gl.PointSize(1.0f);
}

// --- Buffer formats and errors -------------------------------------------------

Scene with_format(Scene s, GLenum format, int depth_bits, int stencil_bits) {
  s.format = format;
  s.depth_bits = depth_bits;
  s.stencil_bits = stencil_bits;
  return s;
}

// Invalid calls around a normal draw. Mesa keeps only the first error until
// glGetError reads it, so the runner's error list checks that too.
void gl_errors(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  gl.ShadeModel(GL_TRIANGLES);  // GL_INVALID_ENUM, recorded
  gl.DepthFunc(0x1234);         // GL_INVALID_ENUM, dropped: an error is pending
  gl.Viewport(0, 0, -1, 5);     // GL_INVALID_VALUE, dropped
  emit(gl, GL_TRIANGLES,
       {vtx(-0.8f, -0.7f, 0.0f, kRed), vtx(0.9f, -0.3f, 0.0f, kGreen),
        vtx(-0.1f, 0.85f, 0.0f, kBlue)});
  gl.End();  // GL_INVALID_OPERATION outside glBegin/glEnd, dropped
}

const char* mode_name(GLenum mode) {
  switch (mode) {
    case GL_QUADS: return "quads";
    case GL_QUAD_STRIP: return "quad_strip";
    case GL_TRIANGLE_STRIP: return "triangle_strip";
    case GL_TRIANGLE_FAN: return "triangle_fan";
    case GL_POLYGON: return "polygon";
  }
  return "unknown";
}

void add_primitive_scenes(std::vector<Scene>& scenes) {
  for (GLenum mode : {GL_QUADS, GL_QUAD_STRIP, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_POLYGON}) {
    for (GLenum shade : {GL_SMOOTH, GL_FLAT}) {
      std::string name = std::string("prim_") + mode_name(mode) +
                         (shade == GL_SMOOTH ? "_smooth" : "_flat");
      scenes.push_back(make(name, 97, 61, [mode, shade](const GLDispatch& gl, int w, int h) {
        primitives(gl, w, h, mode, shade);
      }));
    }
  }
}

void add_depth_scenes(std::vector<Scene>& scenes) {
  const std::pair<GLenum, const char*> funcs[] = {
      {GL_NEVER, "never"},   {GL_LESS, "less"},         {GL_EQUAL, "equal"},
      {GL_LEQUAL, "lequal"}, {GL_GREATER, "greater"},   {GL_NOTEQUAL, "notequal"},
      {GL_GEQUAL, "gequal"}, {GL_ALWAYS, "always"}};
  for (const auto& entry : funcs) {
    GLenum func = entry.first;  // not a structured binding: older clang cannot capture those
    scenes.push_back(make(std::string("depth_func_") + entry.second, 97, 61,
                          [func](const GLDispatch& gl, int w, int h) {
                            depth_func(gl, w, h, func);
                          }));
  }
  scenes.push_back(make("depth_mask_false", 97, 61, depth_mask_off));
  scenes.push_back(with_format(make("depth_z16", 97, 61, depth_slopes), OSMESA_RGBA, 16, 0));
  scenes.push_back(with_format(make("depth_z24x8", 97, 61, depth_slopes), OSMESA_RGBA, 24, 0));
  scenes.push_back(with_format(make("depth_z24s8", 97, 61, depth_slopes), OSMESA_RGBA, 24, 8));
  // 32 requested bits still give Z24X8; no depth bits give no depth buffer,
  // where the enabled depth test must pass everything.
  scenes.push_back(
      with_format(make("depth_z32_requested", 97, 61, depth_slopes), OSMESA_RGBA, 32, 0));
  scenes.push_back(with_format(make("depth_none", 97, 61, depth_slopes), OSMESA_RGBA, 0, 0));
}

// glRect in every type: runs of rectangles that Mesa merges into one
// GL_QUADS batch, reversed corners (clockwise, culled when enabled), edges
// on pixel centres, colour changes between rectangles, a clipped one and
// rectangles compiled into a display list.
void rects(const GLDispatch& gl, int w, int h) {
  setup_window_ortho(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  for (int i = 0; i < 6; ++i) {
    const Color c = palette(i);
    gl.Color3f(c.r, c.g, c.b);
    gl.Rectf(2.0f + 10.0f * float(i), 2.0f, 9.5f + 10.0f * float(i), 11.25f);
  }
  gl.Color3ub(200, 80, 40);
  const GLshort s1[2] = {4, 14}, s2[2] = {30, 24};
  gl.Rectsv(s1, s2);
  gl.Recti(60, 24, 34, 14);  // reversed: clockwise
  const GLdouble d1[2] = {4.5, 27.5}, d2[2] = {40.5, 35.5};
  gl.Color3f(0.3f, 0.9f, 0.6f);
  gl.Rectdv(d1, d2);
  gl.Rectd(50.25, 27.75, 200.0, 33.0);  // clipped at the window's right edge
  const GLint i1[2] = {70, 2}, i2[2] = {90, 20};
  gl.Rectiv(i1, i2);
  gl.Enable(GL_CULL_FACE);
  gl.Rects(70, 40, 90, 24);  // clockwise: culled
  gl.Rects(70, 24, 90, 40);
  gl.Disable(GL_CULL_FACE);
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  gl.Color3f(0.9f, 0.9f, 0.2f);
  gl.Rectf(3.0f, 40.0f, 20.0f, 55.0f);
  const GLfloat f1[2] = {22.0f, 40.5f}, f2[2] = {41.0f, 58.0f};
  gl.Rectfv(f1, f2);
  gl.EndList();
  gl.CallList(list);
  gl.Translatef(40.0f, 0.0f, 0.0f);
  gl.CallList(list);
  gl.DeleteLists(list, 1);
}

void add_cull_scenes(std::vector<Scene>& scenes) {
  auto add = [&](const char* name, GLenum face, GLenum front) {
    scenes.push_back(make(name, 64, 64, [face, front](const GLDispatch& gl, int w, int h) {
      cull(gl, w, h, face, front);
    }));
  };
  add("cull_back", GL_BACK, GL_CCW);
  add("cull_front", GL_FRONT, GL_CCW);
  add("cull_front_and_back", GL_FRONT_AND_BACK, GL_CCW);
  add("cull_back_cw", GL_BACK, GL_CW);
  add("cull_front_cw", GL_FRONT, GL_CW);
}

}  // namespace

void add_raster_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("tri_smooth_64", 64, 64, smooth_triangle));
  scenes.push_back(make("tri_smooth_97x61", 97, 61, smooth_triangle));
  scenes.push_back(make("tri_smooth_256", 256, 256, smooth_triangle));
  scenes.push_back(make("tri_flat_64", 64, 64, flat_triangles));
  scenes.push_back(make("tri_flat_97x61", 97, 61, flat_triangles));

  scenes.push_back(make("fill_grid_97x61", 97, 61, [](const GLDispatch& gl, int w, int h) {
    jittered_grid(gl, w, h, 12, 8, 0.25f, 7);
  }));
  scenes.push_back(make("fill_grid_256", 256, 256, [](const GLDispatch& gl, int w, int h) {
    jittered_grid(gl, w, h, 32, 32, 0.5f, 11);
  }));
  scenes.push_back(make("fill_fan_corner_64", 64, 64, [](const GLDispatch& gl, int w, int h) {
    fan(gl, w, h, 32.0f, 32.0f, 24);
  }));
  scenes.push_back(make("fill_fan_centre_97x61", 97, 61, [](const GLDispatch& gl, int w, int h) {
    fan(gl, w, h, 48.5f, 30.5f, 37);
  }));
  scenes.push_back(make("pixel_centres_64", 64, 64, [](const GLDispatch& gl, int w, int h) {
    aligned_triangles(gl, w, h, 0.5f);
  }));
  scenes.push_back(make("pixel_edges_64", 64, 64, [](const GLDispatch& gl, int w, int h) {
    aligned_triangles(gl, w, h, 0.0f);
  }));
  scenes.push_back(make("tiny_triangles_97x61", 97, 61, tiny_triangles));
  scenes.push_back(make("thin_slivers_97x61", 97, 61, slivers));
  scenes.push_back(make("large_triangles_97x61", 97, 61, large_triangles));

  add_primitive_scenes(scenes);
  add_depth_scenes(scenes);
  add_hidden_layer_scenes(scenes);
  add_cull_scenes(scenes);

  scenes.push_back(make("colormask_partial", 97, 61, color_mask_partial));
  scenes.push_back(make("colormask_depth_only", 97, 61, color_mask_depth_only));

  scenes.push_back(with_format(make("format_bgra", 97, 61, smooth_triangle), OSMESA_BGRA, 24, 8));
  scenes.push_back(with_format(make("format_argb", 97, 61, smooth_triangle), OSMESA_ARGB, 24, 8));
  const struct {
    const char* name;
    GLenum format;
    int depth_bits, stencil_bits;
    bool per_vertex_point_size;
  } inset_cases[] = {
      {"inset_viewport_rgba", OSMESA_RGBA, 24, 8, false},
      {"inset_viewport_bgra", OSMESA_BGRA, 24, 8, false},
      {"inset_viewport_bgra_no_depth", OSMESA_BGRA, 0, 0, false},
      {"inset_viewport_rgba_no_depth", OSMESA_RGBA, 0, 0, false},
      {"inset_viewport_point_attenuation", OSMESA_RGBA, 24, 8, true},
  };
  for (const auto& c : inset_cases) {
    const bool per_vertex = c.per_vertex_point_size;
    scenes.push_back(with_format(make(c.name, 97, 61,
                                      [per_vertex](const GLDispatch& gl, int w, int h) {
                                        inset_viewport(gl, w, h, per_vertex);
                                      }),
                                 c.format, c.depth_bits, c.stencil_bits));
  }
  // llvmpipe's R8G8B8 render target is corrupt (pixels come out rotated and
  // stray zeroes appear, even in clears), so FixedGL writes correct RGB and
  // this scene only reports the difference.
  Scene rgb = with_format(make("format_rgb", 97, 61, smooth_triangle), OSMESA_RGB, 24, 8);
  rgb.exact = false;
  scenes.push_back(rgb);
  scenes.push_back(make("gl_errors", 64, 64, gl_errors));
  scenes.push_back(make("rects", 97, 61, rects));
}
