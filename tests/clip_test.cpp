// Triangle clipping through the internal API (fgl::tnl::clip_triangle),
// checked against the view volume's definition, -w <= x, y, z <= w (GL 1.x
// 2.11), evaluated here in double, and against a double-precision
// Sutherland-Hodgman clipper written for this test.
//
// clip_triangle returns window positions, so clip coordinates are recovered
// from them: w = 1/oow, and (x, y, z) = ((win - translate) / scale) * w.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "support/rng.h"
#include "tnl/clip.h"

namespace fgltest {
namespace {

using fgl::Vec4;
using fgl::raster::RasterVertex;
using fgl::tnl::ClipVertex;
using fgl::tnl::kMaxClippedVertices;
using fgl::tnl::Viewport;
namespace tnl = fgl::tnl;

constexpr double kEps = 1.0 / (1 << 24);  // half an ulp of 1.0f

// A 100x100 window, y flipped for the framebuffer's row order (as OSMesa's
// viewport is), depth range [0, 1].
Viewport window() { return Viewport{{50.0f, -50.0f, 0.5f}, {50.0f, 50.0f, 0.5f}}; }

// Outcodes straight from the volume's definition; a NaN is outside every
// plane (no comparison with it holds).
uint32_t outcode(const Vec4& c) {
  uint32_t m = 0;
  if (!(c[3] - c[0] >= 0)) m |= tnl::kClipRight;
  if (!(c[3] + c[0] >= 0)) m |= tnl::kClipLeft;
  if (!(c[3] - c[1] >= 0)) m |= tnl::kClipTop;
  if (!(c[3] + c[1] >= 0)) m |= tnl::kClipBottom;
  if (!(c[3] + c[2] >= 0)) m |= tnl::kClipNear;
  if (!(c[3] - c[2] >= 0)) m |= tnl::kClipFar;
  return m;
}

// A vertex with its outcode and, when inside, its window position.
ClipVertex make_vertex(const Vec4& clip, const std::array<float, 4>& color) {
  ClipVertex v{};
  v.clip = clip;
  v.clipmask = outcode(clip);
  const Viewport vp = window();
  const double w = clip[3];
  v.win = {float(clip[0] / w * vp.scale[0] + vp.translate[0]),
           float(clip[1] / w * vp.scale[1] + vp.translate[1]),
           float(clip[2] / w * vp.scale[2] + vp.translate[2]), float(1.0 / w), color, {}};
  return v;
}

const std::array<float, 4> kRed{1.0f, 0.0f, 0.0f, 1.0f};
const std::array<float, 4> kGreen{0.0f, 1.0f, 0.0f, 0.75f};
const std::array<float, 4> kBlue{0.0f, 0.0f, 1.0f, 0.5f};

struct ClipResult {
  int n = 0;
  RasterVertex polygon[kMaxClippedVertices];  // the window positions and colours
};

ClipResult clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, bool flat = false,
                uint32_t mask = ~0u) {
  ClipResult r;
  if (mask == ~0u) mask = a.clipmask | b.clipmask | c.clipmask;
  ClipVertex polygon[kMaxClippedVertices];
  bool edges[kMaxClippedVertices];
  tnl::ClipTexCoords texcoords;
  r.n = tnl::clip_triangle(a, b, c, mask, window(), flat, tnl::kAllEdges, polygon, edges, texcoords);
  for (int i = 0; i < r.n; ++i) r.polygon[i] = polygon[i].win;
  return r;
}

bool same_bits(const RasterVertex& a, const RasterVertex& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Clip coordinates recovered from a window position.
struct Clip4 {
  double x, y, z, w;
};
Clip4 recover_clip(const RasterVertex& v) {
  const Viewport vp = window();
  const double w = 1.0 / double(v.oow);
  return {(v.x - double(vp.translate[0])) / vp.scale[0] * w,
          (v.y - double(vp.translate[1])) / vp.scale[1] * w,
          (v.z - double(vp.translate[2])) / vp.scale[2] * w, w};
}

// Window position and colour of clip point `c`, in double.
struct Expected {
  double x, y, z, oow;
  std::array<double, 4> color;
};
Expected to_window(const std::array<double, 4>& c, const std::array<double, 4>& color) {
  const Viewport vp = window();
  return {c[0] / c[3] * vp.scale[0] + vp.translate[0], c[1] / c[3] * vp.scale[1] + vp.translate[1],
          c[2] / c[3] * vp.scale[2] + vp.translate[2], 1.0 / c[3], color};
}

std::string show(const RasterVertex& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "win (%.9g, %.9g, %.9g) oow %.9g colour (%.6g, %.6g, %.6g, %.6g)",
                v.x, v.y, v.z, v.oow, v.color[0], v.color[1], v.color[2], v.color[3]);
  return buf;
}

// --- Inside ---------------------------------------------------------------

// Nothing to clip: the same three vertices, in order, to the bit, whether
// the clipper is told about no planes or about all six.
TEST(Clip, TriangleInsideComesBackUnchanged) {
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    ClipVertex v[3];
    const std::array<float, 4> colors[3] = {kRed, kGreen, kBlue};
    for (int k = 0; k < 3; ++k) {
      const float w = float(rng.uniform(0.2, 5.0));
      v[k] = make_vertex({float(rng.uniform(-0.99, 0.99)) * w, float(rng.uniform(-0.99, 0.99)) * w,
                          float(rng.uniform(-0.99, 0.99)) * w, w},
                         colors[k]);
      ASSERT_EQ(v[k].clipmask, 0u);
    }
    for (uint32_t mask : {0u, 0x3fu}) {
      const ClipResult r = clip(v[0], v[1], v[2], false, mask);
      ASSERT_EQ(r.n, 3) << "mask " << mask;
      for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(same_bits(r.polygon[k], v[k].win))
            << "vertex " << k << " with mask " << mask << ": " << show(r.polygon[k]) << " vs "
            << show(v[k].win);
    }
  }
}

// --- The near plane ---------------------------------------------------------

// Triangles with one or two vertices behind the near plane (z < -w) and
// well inside the other planes. The polygon keeps the inside vertices to
// the bit and adds one vertex on each crossing edge, at the edge's exact
// intersection with w + z = 0.
TEST(Clip, NearPlaneCrossingAddsVerticesOnThePlane) {
  Rng rng(2);
  for (int i = 0; i < 500; ++i) {
    const int outside = 1 + rng.below(2);
    ClipVertex v[3];
    const std::array<float, 4> colors[3] = {kRed, kGreen, kBlue};
    for (int k = 0; k < 3; ++k) {
      const float w = float(rng.uniform(0.2, 5.0));
      // Which vertices are behind the near plane varies with the case.
      const bool behind = ((k + i) % 3) < outside;
      const float z = behind ? -w * float(rng.uniform(1.05, 4.0)) : w * float(rng.uniform(-0.95, 0.95));
      v[k] = make_vertex({float(rng.uniform(-0.5, 0.5)) * w, float(rng.uniform(-0.5, 0.5)) * w, z, w},
                         colors[k]);
      ASSERT_EQ(v[k].clipmask, behind ? uint32_t(tnl::kClipNear) : 0u);
    }
    const ClipResult r = clip(v[0], v[1], v[2]);
    ASSERT_EQ(r.n, outside == 1 ? 4 : 3) << "case " << i;

    // The exact intersections of the crossing edges, in double.
    std::vector<Expected> crossings;
    double magnitude = 0;  // the size of the clip coordinates involved, for the tolerance
    for (int k = 0; k < 3; ++k) {
      const ClipVertex &p = v[k], &q = v[(k + 1) % 3];
      for (int c = 0; c < 4; ++c) magnitude = std::max(magnitude, double(std::fabs(p.clip[c])));
      if ((p.clipmask != 0) == (q.clipmask != 0)) continue;
      const ClipVertex& out = p.clipmask ? p : q;
      const ClipVertex& in = p.clipmask ? q : p;
      const double d_out = double(out.clip[2]) + out.clip[3], d_in = double(in.clip[2]) + in.clip[3];
      const double t = d_out / (d_out - d_in);
      std::array<double, 4> c, col;
      for (int j = 0; j < 4; ++j) {
        c[size_t(j)] = out.clip[j] + t * (double(in.clip[j]) - out.clip[j]);
        col[size_t(j)] = out.win.color[j] + t * (double(in.win.color[j]) - out.win.color[j]);
      }
      crossings.push_back(to_window(c, col));
    }

    int kept = 0, added = 0;
    for (int j = 0; j < r.n; ++j) {
      const RasterVertex& pv = r.polygon[j];
      bool original = false;
      for (const ClipVertex& in : v)
        if (in.clipmask == 0 && same_bits(pv, in.win)) original = true;
      if (original) {
        ++kept;
        continue;
      }
      ++added;
      // On the plane: w + z ~ 0 within a few ulps of the inputs' size.
      const Clip4 c = recover_clip(pv);
      EXPECT_LE(std::fabs(c.w + c.z), 16 * kEps * (4 * magnitude + std::fabs(c.w)))
          << "case " << i << ", new vertex " << j << " is off the near plane: " << show(pv);
      // At an edge's intersection, with its position and colour from clip / w.
      bool matched = false;
      for (const Expected& e : crossings) {
        matched = matched || (std::fabs(pv.x - e.x) < 1e-3 && std::fabs(pv.y - e.y) < 1e-3 &&
                              std::fabs(pv.z - e.z) < 1e-5 &&
                              std::fabs(pv.oow - e.oow) < 1e-5 * (1 + std::fabs(e.oow)) &&
                              std::fabs(pv.color[0] - e.color[0]) < 1e-5 &&
                              std::fabs(pv.color[1] - e.color[1]) < 1e-5 &&
                              std::fabs(pv.color[2] - e.color[2]) < 1e-5 &&
                              std::fabs(pv.color[3] - e.color[3]) < 1e-5);
      }
      EXPECT_TRUE(matched) << "case " << i << ", new vertex " << j
                           << " is at no edge's intersection with the plane: " << show(pv);
    }
    EXPECT_EQ(kept, 3 - outside) << "case " << i << ": inside vertices kept to the bit";
    EXPECT_EQ(added, 2) << "case " << i;
    if (HasFailure()) return;
  }
}

// --- NaN and infinity -------------------------------------------------------

// A vertex with a NaN or infinite clip coordinate anywhere: nothing is
// drawn. (Another vertex is behind the near plane, so the triangle needs
// clipping even when the special vertex counts as inside, as w = +inf does.)
TEST(Clip, NaNOrInfiniteCoordinatesProduceNothing) {
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity()};
  for (int which = 0; which < 3; ++which) {
    for (int coord = 0; coord < 4; ++coord) {
      for (float special : specials) {
        for (bool flat : {false, true}) {
          ClipVertex v[3] = {make_vertex({0.1f, 0.2f, 0.5f, 1.0f}, kRed),
                             make_vertex({0.5f, -0.4f, 0.3f, 1.0f}, kGreen),
                             make_vertex({-0.3f, 0.6f, 0.1f, 2.0f}, kBlue)};
          ClipVertex& behind = v[(which + 1) % 3];
          behind = make_vertex({behind.clip[0], behind.clip[1], -3.0f * behind.clip[3], behind.clip[3]},
                               behind.win.color);
          Vec4 c = v[which].clip;
          c[size_t(coord)] = special;
          v[which] = make_vertex(c, v[which].win.color);
          const ClipResult r = clip(v[0], v[1], v[2], flat);
          EXPECT_EQ(r.n, 0) << "vertex " << which << " coordinate " << coord << " = " << special
                            << (flat ? " (flat)" : "");
        }
      }
    }
  }
}

// --- All six planes ---------------------------------------------------------

// Sutherland-Hodgman in double against dot(clip, plane) >= 0.
std::vector<std::array<double, 4>> reference_clip(std::vector<std::array<double, 4>> poly) {
  const double planes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                               {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};
  for (const auto& p : planes) {
    std::vector<std::array<double, 4>> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const auto& a = poly[i];
      const auto& b = poly[(i + 1) % poly.size()];
      const double da = a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + a[3] * p[3];
      const double db = b[0] * p[0] + b[1] * p[1] + b[2] * p[2] + b[3] * p[3];
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0)) {
        const double t = da / (da - db);
        std::array<double, 4> c;
        for (int k = 0; k < 4; ++k) c[size_t(k)] = a[size_t(k)] + t * (b[size_t(k)] - a[size_t(k)]);
        out.push_back(c);
      }
    }
    poly = out;
    if (poly.empty()) break;
  }
  return poly;
}

double area(const std::vector<std::array<double, 2>>& pts) {
  double a = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    a += p[0] * q[1] - p[1] * q[0];
  }
  return std::fabs(a) / 2;
}

// Big triangles sticking out through all six planes: at most 3 + 6 = 9
// vertices, all inside the volume, and the same polygon as the reference
// clipper (vertex count, every reference vertex present, area).
TEST(Clip, TriangleCrossingAllSixPlanesStaysInsideTheVolume) {
  Rng rng(3);
  int tested = 0;
  for (int attempt = 0; attempt < 200000 && tested < 300; ++attempt) {
    ClipVertex v[3];
    const std::array<float, 4> colors[3] = {kRed, kGreen, kBlue};
    for (int k = 0; k < 3; ++k) {
      const float w = float(rng.uniform(0.5, 2.0));
      v[k] = make_vertex({float(rng.uniform(-6, 6)), float(rng.uniform(-6, 6)),
                          float(rng.uniform(-6, 6)), w},
                         colors[k]);
    }
    const uint32_t any = v[0].clipmask | v[1].clipmask | v[2].clipmask;
    if (any != 0x3f || (v[0].clipmask & v[1].clipmask & v[2].clipmask)) continue;
    std::vector<std::array<double, 4>> ref_in;
    for (const ClipVertex& p : v) ref_in.push_back({p.clip[0], p.clip[1], p.clip[2], p.clip[3]});
    const auto ref = reference_clip(ref_in);
    if (ref.size() < 3) continue;  // misses the volume: a case for another test
    ++tested;

    const ClipResult r = clip(v[0], v[1], v[2]);
    ASSERT_LE(r.n, 9) << "case " << attempt;
    ASSERT_EQ(r.n, int(ref.size())) << "case " << attempt;
    std::vector<std::array<double, 2>> got, want;
    for (int j = 0; j < r.n; ++j) {
      const RasterVertex& pv = r.polygon[j];
      const Clip4 c = recover_clip(pv);
      const double tol = 1e-5 * c.w;
      EXPECT_GT(pv.oow, 0.0f);
      EXPECT_TRUE(std::fabs(c.x) <= c.w + tol && std::fabs(c.y) <= c.w + tol &&
                  std::fabs(c.z) <= c.w + tol)
          << "case " << attempt << ", vertex " << j << " outside the volume: " << show(pv);
      got.push_back({pv.x, pv.y});
    }
    for (const auto& c : ref) {
      const Expected e = to_window(c, {0, 0, 0, 0});
      want.push_back({e.x, e.y});
      bool present = false;
      for (const auto& g : got) present = present || std::hypot(g[0] - e.x, g[1] - e.y) < 1e-2;
      EXPECT_TRUE(present) << "case " << attempt << ": reference vertex (" << e.x << ", " << e.y
                           << ") missing";
    }
    EXPECT_NEAR(area(got), area(want), 1e-3 * (1 + area(want))) << "case " << attempt;
    if (HasFailure()) return;
  }
  EXPECT_EQ(tested, 300) << "too few random triangles crossed all six planes";
}

// --- Flat shading -------------------------------------------------------------

// With `flat`, polygon[0] (the vertex every fan triangle ends on, so the
// one the rasterizer takes the flat colour from) carries v2's colour, the
// provoking vertex under GL's last-vertex rule; nothing else changes.
TEST(Clip, FlatCopiesTheProvokingColourOntoTheFanVertex) {
  Rng rng(4);
  for (int i = 0; i < 300; ++i) {
    ClipVertex v[3];
    const std::array<float, 4> colors[3] = {kRed, kGreen, kBlue};
    const bool clipped = i % 2;
    for (int k = 0; k < 3; ++k) {
      const float w = float(rng.uniform(0.5, 2.0));
      const float reach = clipped ? 3.0f : 0.9f;
      v[k] = make_vertex({float(rng.uniform(-reach, reach)) * w, float(rng.uniform(-reach, reach)) * w,
                          float(rng.uniform(-reach, reach)) * w, w},
                         colors[k]);
    }
    const ClipResult smooth = clip(v[0], v[1], v[2], false);
    const ClipResult flat = clip(v[0], v[1], v[2], true);
    ASSERT_EQ(smooth.n, flat.n) << "case " << i;
    if (flat.n == 0) continue;
    EXPECT_EQ(std::memcmp(&flat.polygon[0].color, &kBlue, sizeof kBlue), 0)
        << "case " << i << ": polygon[0] " << show(flat.polygon[0]);
    for (int j = 0; j < flat.n; ++j) {
      RasterVertex expected = smooth.polygon[j];
      if (j == 0) expected.color = kBlue;
      EXPECT_TRUE(same_bits(flat.polygon[j], expected))
          << "case " << i << ", vertex " << j << ": " << show(flat.polygon[j]) << " vs "
          << show(expected);
    }
    // Unclipped, polygon[0] is v0 itself, so without `flat` it keeps red.
    if (!clipped) {
      EXPECT_TRUE(same_bits(smooth.polygon[0], v[0].win)) << "case " << i;
    }
  }
}

}  // namespace
}  // namespace fgltest
