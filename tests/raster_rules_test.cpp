// Triangle coverage through the internal API (fgl::raster::draw_triangle),
// checked against the GL rules computed here, independently of FixedGL:
//
//  * point sampling: a pixel is covered when its centre (px + 1/2, py + 1/2)
//    is inside the triangle (GL 1.x 3.5.1);
//  * vertices are first snapped to the 1/256-pixel grid (GL_SUBPIXEL_BITS is
//    8; round to nearest even, mesa-reference.md "Snap");
//  * a centre exactly on an edge belongs to the triangle on the edge's +x
//    side (a left edge), and for a horizontal edge to the triangle above it
//    in GL's y-up window coordinates (a bottom edge). Framebuffer rows run
//    down, so "above in GL" is "smaller row", and a GL bottom edge is the
//    edge with the larger row. Adjacent triangles then cover every shared
//    centre exactly once.
//
// All positions here are in framebuffer coordinates (y down, row 0 on top),
// as RasterVertex takes them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "raster/framebuffer.h"
#include "raster/rasterizer.h"
#include "support/rng.h"

namespace fgltest {
namespace {

using fgl::Framebuffer;
using fgl::raster::DrawTarget;
using fgl::raster::RasterVertex;
using fgl::raster::RasterKey;

// A point on the 1/256-pixel grid, in 1/256 pixel units.
struct Point {
  int64_t x, y;
};
Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
int64_t cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }

// The centre of pixel (px, py).
Point centre(int px, int py) { return {256 * int64_t(px) + 128, 256 * int64_t(py) + 128}; }

// A vertex exactly at p (p / 256 is exact in float for |p| < 2^24).
RasterVertex vertex(Point p) {
  return {float(p.x) / 256.0f, float(p.y) / 256.0f, 0.5f, 1.0f, {1.0f, 1.0f, 1.0f, 1.0f}, {}};
}

// The snapped position of an arbitrary vertex (pixel units -> 1/256 units,
// ties to even). Exact in double for the coordinates the tests use.
Point snapped(const RasterVertex& v) {
  return {int64_t(std::nearbyint(double(v.x) * 256.0)), int64_t(std::nearbyint(double(v.y) * 256.0))};
}

// --- The expected coverage ----------------------------------------------------

// Does the triangle (a, b, c) own point p, by the rules above?
bool owns(Point a, Point b, Point c, Point p) {
  const int64_t area = cross(b - a, c - a);
  if (area == 0) return false;  // zero area: nothing
  if (area < 0) std::swap(b, c);
  const Point edges[3][2] = {{a, b}, {b, c}, {c, a}};
  for (const auto& e : edges) {
    const Point d = e[1] - e[0];
    const int64_t side = cross(d, p - e[0]);  // > 0: on the interior side
    if (side < 0) return false;
    if (side == 0) {
      // The inward normal (-d.y, d.x): a left edge has it pointing to +x, a
      // GL bottom edge (horizontal) to smaller rows.
      const int64_t nx = -d.y, ny = d.x;
      if (!(nx > 0 || (nx == 0 && ny < 0))) return false;
    }
  }
  return true;
}

// --- Running the rasterizer ---------------------------------------------------

// Flat white, no depth test, no culling: a written pixel is a covered pixel.
RasterKey coverage_key() {
  RasterKey key;
  key.flat = true;
  key.depth_test = false;
  key.draw_front = key.draw_back = true;
  return key;
}

// The pixels one triangle covers, as a 0/1 mask over the framebuffer.
std::vector<uint8_t> coverage(Framebuffer& fb, const RasterVertex& a, const RasterVertex& b,
                              const RasterVertex& c) {
  std::fill(fb.color.begin(), fb.color.end(), 0u);
  const DrawTarget target{&fb, 0, 0, fb.width, fb.height};
  fgl::raster::draw_triangle(coverage_key(), target, a, b, c);
  std::vector<uint8_t> mask(fb.color.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = fb.color[i] != 0;
  return mask;
}

std::vector<uint8_t> coverage(Framebuffer& fb, Point a, Point b, Point c) {
  return coverage(fb, vertex(a), vertex(b), vertex(c));
}

std::vector<uint8_t> expected_coverage(const Framebuffer& fb, Point a, Point b, Point c) {
  std::vector<uint8_t> mask(size_t(fb.width) * size_t(fb.height));
  for (int py = 0; py < fb.height; ++py)
    for (int px = 0; px < fb.width; ++px)
      mask[size_t(py) * size_t(fb.width) + size_t(px)] = owns(a, b, c, centre(px, py));
  return mask;
}

std::string describe(Point a, Point b, Point c) {
  auto p = [](Point q) {
    return "(" + std::to_string(double(q.x) / 256.0) + ", " + std::to_string(double(q.y) / 256.0) + ")";
  };
  return "triangle " + p(a) + " " + p(b) + " " + p(c);
}

// Compares masks, listing the first few differing pixels.
::testing::AssertionResult same_pixels(const Framebuffer& fb, const std::vector<uint8_t>& expected,
                                       const std::vector<uint8_t>& actual) {
  std::string diff;
  int count = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (expected[i] == actual[i]) continue;
    if (++count <= 8)
      diff += " (" + std::to_string(i % size_t(fb.width)) + "," + std::to_string(i / size_t(fb.width)) +
              ")" + (expected[i] ? " missing" : " extra");
  }
  if (count == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << count << " pixels differ:" << diff;
}

Framebuffer make_framebuffer(int w, int h) {
  Framebuffer fb;
  fb.resize(w, h, fgl::DepthFormat::kNone);
  return fb;
}

// --- Meshes -----------------------------------------------------------------

struct Triangle {
  Point a, b, c;
};

// Point-in-polygon on a simple polygon, exactly: +1 strictly inside, 0 on
// the boundary, -1 outside (winding number by crossings).
int polygon_side(const std::vector<Point>& poly, Point p) {
  int winding = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Point u = poly[i], v = poly[(i + 1) % poly.size()];
    const int64_t side = cross(v - u, p - u);
    if (side == 0 && std::min(u.x, v.x) <= p.x && p.x <= std::max(u.x, v.x) &&
        std::min(u.y, v.y) <= p.y && p.y <= std::max(u.y, v.y))
      return 0;
    if (u.y <= p.y) {
      if (v.y > p.y && side > 0) ++winding;
    } else if (v.y <= p.y && side < 0) {
      --winding;
    }
  }
  return winding != 0 ? 1 : -1;
}

// Draws every triangle into its own cleared framebuffer and checks the sum:
// centres strictly inside the union exactly once, outside never, on its
// boundary at most once.
void expect_mesh_tiles_exactly(const std::vector<Triangle>& mesh, const std::vector<Point>& outline,
                               int size, const std::string& what) {
  Framebuffer fb = make_framebuffer(size, size);
  std::vector<int> count(size_t(size) * size_t(size), 0);
  for (const Triangle& t : mesh) {
    const std::vector<uint8_t> mask = coverage(fb, t.a, t.b, t.c);
    for (size_t i = 0; i < mask.size(); ++i) count[i] += mask[i];
  }
  int wrong = 0;
  for (int py = 0; py < size; ++py) {
    for (int px = 0; px < size; ++px) {
      const int n = count[size_t(py) * size_t(size) + size_t(px)];
      const int side = polygon_side(outline, centre(px, py));
      const bool ok = side > 0 ? n == 1 : side < 0 ? n == 0 : n <= 1;
      if (!ok && ++wrong <= 5)
        ADD_FAILURE() << what << ": pixel (" << px << ", " << py << ") covered " << n
                      << " times, its centre is "
                      << (side > 0 ? "inside" : side < 0 ? "outside" : "on the boundary");
    }
  }
  EXPECT_EQ(wrong, 0) << what << ": " << mesh.size() << " triangles";
}

Point random_grid_point(Rng& rng, double lo, double hi) {
  return {int64_t(rng.uniform(lo, hi) * 256.0), int64_t(rng.uniform(lo, hi) * 256.0)};
}

// A fan of triangles around an interior point; the rim is star-shaped
// around it, so the fan tiles the rim polygon.
bool make_fan(Rng& rng, std::vector<Triangle>& mesh, std::vector<Point>& rim) {
  const Point c = random_grid_point(rng, 40.0, 88.0);
  const int n = 3 + rng.below(22);
  std::vector<double> angles(static_cast<size_t>(n));
  for (double& a : angles) a = rng.uniform(0.0, 2.0 * M_PI);
  std::sort(angles.begin(), angles.end());
  rim.clear();
  for (double a : angles) {
    const double r = rng.uniform(3.0, 38.0) * 256.0;
    rim.push_back({c.x + int64_t(std::lround(r * std::cos(a))), c.y + int64_t(std::lround(r * std::sin(a)))});
  }
  mesh.clear();
  for (int i = 0; i < n; ++i) {
    const Triangle t{c, rim[size_t(i)], rim[size_t(i + 1) % size_t(n)]};
    if (cross(t.b - t.a, t.c - t.a) <= 0) return false;  // a gap of 180 degrees or more
    mesh.push_back(t);
  }
  return true;
}

TEST(RasterRules, TriangleFanCoversEachInteriorPixelExactlyOnce) {
  Rng rng(11);
  int made = 0;
  while (made < 40) {
    std::vector<Triangle> mesh;
    std::vector<Point> rim;
    if (!make_fan(rng, mesh, rim)) continue;
    expect_mesh_tiles_exactly(mesh, rim, 128, "fan " + std::to_string(made));
    if (HasFailure()) return;
    ++made;
  }
}

// A grid of quads with jittered corners (at most 1/8 cell, so every triangle
// keeps its orientation), each split along a random diagonal.
TEST(RasterRules, JitteredQuadGridCoversEachInteriorPixelExactlyOnce) {
  Rng rng(22);
  for (int round = 0; round < 12; ++round) {
    const int cells = 3 + rng.below(8);
    const double cell = 96.0 / cells;
    const double x0 = rng.uniform(4.0, 24.0), y0 = rng.uniform(4.0, 24.0);
    std::vector<std::vector<Point>> grid(size_t(cells + 1), std::vector<Point>(size_t(cells + 1)));
    for (int j = 0; j <= cells; ++j) {
      for (int i = 0; i <= cells; ++i) {
        const double jx = rng.uniform(-cell / 8, cell / 8), jy = rng.uniform(-cell / 8, cell / 8);
        grid[size_t(j)][size_t(i)] = {int64_t((x0 + i * cell + jx) * 256.0),
                                      int64_t((y0 + j * cell + jy) * 256.0)};
      }
    }
    std::vector<Triangle> mesh;
    for (int j = 0; j < cells; ++j) {
      for (int i = 0; i < cells; ++i) {
        const Point p00 = grid[size_t(j)][size_t(i)], p10 = grid[size_t(j)][size_t(i + 1)];
        const Point p01 = grid[size_t(j + 1)][size_t(i)], p11 = grid[size_t(j + 1)][size_t(i + 1)];
        if (rng.chance(0.5)) {
          mesh.push_back({p00, p10, p11});
          mesh.push_back({p00, p11, p01});
        } else {
          mesh.push_back({p00, p10, p01});
          mesh.push_back({p10, p11, p01});
        }
      }
    }
    std::vector<Point> outline;  // the grid's boundary, in order
    for (int i = 0; i < cells; ++i) outline.push_back(grid[0][size_t(i)]);
    for (int j = 0; j < cells; ++j) outline.push_back(grid[size_t(j)][size_t(cells)]);
    for (int i = cells; i > 0; --i) outline.push_back(grid[size_t(cells)][size_t(i)]);
    for (int j = cells; j > 0; --j) outline.push_back(grid[size_t(j)][0]);
    expect_mesh_tiles_exactly(mesh, outline, 128, "grid " + std::to_string(round));
    if (HasFailure()) return;
  }
}

// --- Tie rules on edges through pixel centres ------------------------------

// Every vertex order of a triangle: the rules do not depend on winding or
// on which vertex comes first.
std::vector<std::vector<uint8_t>> coverage_in_all_orders(Framebuffer& fb, Point a, Point b, Point c) {
  return {coverage(fb, a, b, c), coverage(fb, b, c, a), coverage(fb, c, a, b),
          coverage(fb, a, c, b), coverage(fb, c, b, a), coverage(fb, b, a, c)};
}

// An axis-aligned rectangle whose edges run through pixel centres: columns
// [left, right) and rows (top, bottom] (the left and the GL bottom edge are
// in, the right and the GL top edge are out), drawn as two triangles along
// either diagonal, each pixel exactly once.
TEST(RasterRules, RectangleThroughPixelCentresOwnsLeftAndBottomEdges) {
  Framebuffer fb = make_framebuffer(24, 24);
  const int rects[][4] = {{2, 3, 6, 8}, {0, 0, 1, 1}, {5, 5, 6, 20}, {1, 10, 22, 11}, {3, 2, 19, 23}};
  for (const auto& r : rects) {
    const int left = r[0], top = r[1], right = r[2], bottom = r[3];
    const Point tl = centre(left, top), tr = centre(right, top);
    const Point bl = centre(left, bottom), br = centre(right, bottom);
    std::vector<uint8_t> expected(fb.color.size(), 0);
    for (int py = top + 1; py <= bottom; ++py)
      for (int px = left; px < right; ++px) expected[size_t(py) * 24 + size_t(px)] = 1;
    const Triangle halves[2][2] = {{{tl, tr, br}, {tl, br, bl}}, {{tl, tr, bl}, {tr, br, bl}}};
    for (const auto& split : halves) {
      const auto m0 = coverage(fb, split[0].a, split[0].b, split[0].c);
      const auto m1 = coverage(fb, split[1].a, split[1].b, split[1].c);
      std::vector<uint8_t> sum(m0.size());
      bool overlap = false;
      for (size_t i = 0; i < sum.size(); ++i) {
        sum[i] = m0[i] + m1[i];
        overlap = overlap || sum[i] > 1;
      }
      EXPECT_FALSE(overlap) << "the two halves overlap";
      EXPECT_TRUE(same_pixels(fb, expected, sum))
          << "rectangle columns [" << left << "," << right << ") rows (" << top << "," << bottom << "]";
    }
  }
}

// Right triangles with legs through pixel centres and a 45-degree
// hypotenuse through centres too, the right angle at each corner (named in
// GL's y-up sense). The expected sets are written out from the rules: legs
// and hypotenuse are included exactly when they are left or bottom edges.
TEST(RasterRules, RightTrianglesThroughPixelCentresFollowTheTieRules) {
  Framebuffer fb = make_framebuffer(32, 32);
  const int a = 12, b = 14;  // the right angle's pixel
  for (int n : {1, 2, 5, 9}) {
    struct Case {
      const char* corner;
      Point v1, v2;  // the other two vertices
      bool (*inside)(int d_x, int d_y, int n);  // d = (px - a, py - b)
    };
    const Case cases[] = {
        // Left leg in, bottom leg in, hypotenuse (interior to its -x side) out.
        {"bottom-left", centre(a + n, b), centre(a, b - n),
         [](int dx, int dy, int n) { return dx >= 0 && dy <= 0 && dx - dy < n; }},
        // Right leg out, bottom leg in, hypotenuse (interior to +x) in.
        {"bottom-right", centre(a - n, b), centre(a, b - n),
         [](int dx, int dy, int n) { return dx < 0 && dy <= 0 && -dx - dy <= n; }},
        // Left leg in, top leg out, hypotenuse (interior to -x) out.
        {"top-left", centre(a + n, b), centre(a, b + n),
         [](int dx, int dy, int n) { return dx >= 0 && dy > 0 && dx + dy < n; }},
        // Right leg out, top leg out, hypotenuse (interior to +x) in.
        {"top-right", centre(a - n, b), centre(a, b + n),
         [](int dx, int dy, int n) { return dx < 0 && dy > 0 && -dx + dy <= n; }},
    };
    for (const Case& c : cases) {
      std::vector<uint8_t> expected(fb.color.size(), 0);
      for (int py = 0; py < 32; ++py)
        for (int px = 0; px < 32; ++px) expected[size_t(py) * 32 + size_t(px)] = c.inside(px - a, py - b, n);
      const auto orders = coverage_in_all_orders(fb, centre(a, b), c.v1, c.v2);
      for (size_t k = 0; k < orders.size(); ++k)
        EXPECT_TRUE(same_pixels(fb, expected, orders[k]))
            << "right angle at the GL " << c.corner << ", legs " << n << ", vertex order " << k;
    }
  }
}

// --- Tiny and degenerate triangles -------------------------------------------

// A triangle smaller than a pixel in both directions holds at most one
// pixel centre: it covers that pixel when the centre is strictly inside,
// none when no centre is inside or on it, and ties follow the edge rule.
TEST(RasterRules, SubPixelTrianglesCoverAtMostTheOnePixelWhoseCentreTheyContain) {
  Framebuffer fb = make_framebuffer(8, 8);
  Rng rng(33);
  int containing = 0;
  for (int i = 0; i < 20000; ++i) {
    // Near the centre of pixel (3, 4), spanning at most 255/256 pixel.
    const Point origin = {centre(3, 4).x - rng.between(0, 255), centre(3, 4).y - rng.between(0, 255)};
    Point v[3];
    for (Point& p : v) p = {origin.x + rng.between(0, 255), origin.y + rng.between(0, 255)};
    if (rng.chance(0.1)) {  // slivers: v1 right next to v0, still inside the box
      v[1].x = std::clamp(v[0].x + rng.between(-3, 3), origin.x, origin.x + 255);
      v[1].y = std::clamp(v[0].y + rng.between(-3, 3), origin.y, origin.y + 255);
    }
    const auto mask = coverage(fb, v[0], v[1], v[2]);
    int covered = 0;
    for (uint8_t m : mask) covered += m;
    ASSERT_LE(covered, 1) << describe(v[0], v[1], v[2]);
    const auto expected = expected_coverage(fb, v[0], v[1], v[2]);
    for (uint8_t e : expected) containing += e;
    ASSERT_TRUE(same_pixels(fb, expected, mask)) << describe(v[0], v[1], v[2]);
  }
  EXPECT_GT(containing, 1000) << "too few cases actually contained a centre";
}

// Zero area, before or after snapping to the 1/256 grid: nothing at all.
TEST(RasterRules, ZeroAreaTrianglesCoverNothing) {
  Framebuffer fb = make_framebuffer(64, 64);
  auto v = [](double x, double y) {
    return RasterVertex{float(x), float(y), 0.5f, 1.0f, {1.0f, 1.0f, 1.0f, 1.0f}, {}};
  };
  const RasterVertex cases[][3] = {
      {v(3.5, 3.5), v(3.5, 3.5), v(3.5, 3.5)},           // one point, a pixel centre
      {v(2.5, 2.5), v(40.5, 2.5), v(2.5, 2.5)},          // repeated vertex, along a row of centres
      {v(2.5, 2.5), v(20.5, 2.5), v(60.5, 2.5)},         // collinear along a row of centres
      {v(7.5, 1.5), v(7.5, 62.5), v(7.5, 30.5)},         // collinear along a column of centres
      {v(0.5, 0.5), v(30.5, 20.5), v(60.5, 40.5)},       // collinear through centres, slanted
      {v(1.0, 1.0), v(63.0, 63.0), v(20.0, 20.0)},       // the diagonal, through pixel corners
      // Distinct in float, the same point once snapped (1/1024 apart).
      {v(10.5, 10.5), v(10.5 + 1.0 / 1024, 10.5), v(10.5, 10.5 + 1.0 / 1024)},
      // A needle whose width snaps to zero.
      {v(5.5, 5.5), v(50.5, 5.5 + 1.0 / 1024), v(30.5, 5.5 - 1.0 / 1024)},
  };
  for (const auto& c : cases) {
    for (int order = 0; order < 2; ++order) {
      const auto mask = order ? coverage(fb, c[0], c[1], c[2]) : coverage(fb, c[2], c[1], c[0]);
      int covered = 0;
      for (uint8_t m : mask) covered += m;
      EXPECT_EQ(covered, 0) << "triangle (" << c[0].x << ", " << c[0].y << ") (" << c[1].x << ", "
                            << c[1].y << ") (" << c[2].x << ", " << c[2].y << ")";
    }
  }
}

// --- Huge triangles -----------------------------------------------------------

// Triangles across a 4096x4096 framebuffer whose long edge is the
// anti-diagonal x + y = 4096: one half owns the centres with
// px + py + 1 < 4096, the other (whose diagonal is a left edge) the rest,
// including the centres on the diagonal. Vertices far outside the
// framebuffer must not change that.
TEST(RasterRules, HugeTrianglesCoverExactlyTheirHalfOf4096Squared) {
  const int size = 4096;
  Framebuffer fb = make_framebuffer(size, size);
  auto px = [](int64_t x, int64_t y) { return Point{x * 256, y * 256}; };
  struct Case {
    const char* what;
    Point a, b, c;
    bool upper_left;  // the half towards the origin (smaller x + y)
  };
  const Case cases[] = {
      {"corner triangle", px(0, 0), px(size, 0), px(0, size), true},
      {"opposite corner triangle", px(size, 0), px(size, size), px(0, size), false},
      {"vertices far outside", px(-size, 2 * size), px(2 * size, -size), px(-2 * size, -2 * size), true},
      {"opposite, far outside", px(3 * size, 3 * size), px(2 * size, -size), px(-size, 2 * size), false},
  };
  for (const Case& c : cases) {
    const auto mask = coverage(fb, c.a, c.b, c.c);
    int64_t wrong = 0, covered = 0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const bool in = c.upper_left ? x + y + 1 < size : x + y + 1 >= size;
        const bool got = mask[size_t(y) * size_t(size) + size_t(x)];
        covered += got;
        if (in != got && ++wrong <= 5)
          ADD_FAILURE() << c.what << ": pixel (" << x << ", " << y << ") " << (got ? "extra" : "missing");
      }
    }
    const int64_t half = int64_t(size - 1) * size / 2;  // pixels with x + y <= 4094
    EXPECT_EQ(covered, c.upper_left ? half : int64_t(size) * size - half) << c.what;
    EXPECT_EQ(wrong, 0) << c.what;
  }
}

// --- Arbitrary triangles, both windings -------------------------------------

// Random triangles with arbitrary float vertices (some partly outside the
// framebuffer): coverage is exactly the rule's on the snapped positions,
// and identical for every vertex order, i.e. both windings, with culling off.
TEST(RasterRules, RandomTrianglesCoverTheSampledPixelsInEveryVertexOrder) {
  Framebuffer fb = make_framebuffer(48, 48);
  Rng rng(44);
  for (int i = 0; i < 600; ++i) {
    RasterVertex v[3];
    const double spread = rng.chance(0.3) ? 4.0 : 40.0;
    const double cx = rng.uniform(0.0, 48.0), cy = rng.uniform(0.0, 48.0);
    for (RasterVertex& p : v) {
      p = {float(cx + rng.uniform(-spread, spread)), float(cy + rng.uniform(-spread, spread)), 0.5f,
           1.0f, {1.0f, 1.0f, 1.0f, 1.0f}, {}};
      p.x = std::max(p.x, 1.0f);  // keep (x - 1/2) * 256 exact in float (see snapped())
      p.y = std::max(p.y, 1.0f);
    }
    // The snap is measured from the pixel centre: (x - 1/2) * 256.
    auto snap = [](const RasterVertex& p) {
      RasterVertex q = p;
      q.x -= 0.5f;
      q.y -= 0.5f;
      const Point s = snapped(q);
      return Point{s.x + 128, s.y + 128};
    };
    const auto expected = expected_coverage(fb, snap(v[0]), snap(v[1]), snap(v[2]));
    const RasterVertex orders[6][3] = {{v[0], v[1], v[2]}, {v[1], v[2], v[0]}, {v[2], v[0], v[1]},
                                       {v[0], v[2], v[1]}, {v[2], v[1], v[0]}, {v[1], v[0], v[2]}};
    for (int k = 0; k < 6; ++k) {
      const auto mask = coverage(fb, orders[k][0], orders[k][1], orders[k][2]);
      ASSERT_TRUE(same_pixels(fb, expected, mask))
          << "case " << i << ", vertex order " << k << ": (" << v[0].x << ", " << v[0].y << ") ("
          << v[1].x << ", " << v[1].y << ") (" << v[2].x << ", " << v[2].y << ")";
    }
  }
}

}  // namespace
}  // namespace fgltest
