#include "tnl/clip.h"

#include <array>
#include <cmath>

namespace fgl::tnl {

namespace {

// Clip-space planes: a point is inside when dot(clip, plane) >= 0.
constexpr float kPlanes[kNumFrustumPlanes][4] = {
    {-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1},
};

// The plane of clip-mask bit `bit`: the frustum's six, then the user planes.
const float* plane_of(int bit, const Viewport& vp) {
  if (bit < kNumFrustumPlanes) return kPlanes[bit];
  return (*vp.user_planes)[size_t(bit - kNumFrustumPlanes)].data();
}

// Written out in C order, so 0*inf gives NaN and the triangle is dropped,
// as in the reference (dot4 + util_is_inf_or_nan).
float plane_distance(const Vec4& c, const float* p) {
  return c[0] * p[0] + c[1] * p[1] + c[2] * p[2] + c[3] * p[3];
}

constexpr int kMaxPolygon = kMaxClippedVertices;

// interp(): the new vertex between `out` and `in` at parameter t, then its
// window position by a plain (unfused) divide-scale-translate.
// `tex`: where the new vertex's texture coordinates go, when the ends have some.
ClipVertex interpolate(float t, const ClipVertex& out, const ClipVertex& in, const Viewport& vp,
                       raster::TexCoordSet& tex) {
  auto lerp = [t](float o, float i) { return o + t * (i - o); };
  ClipVertex v;
  v.clipmask = 0;
  for (int k = 0; k < 4; ++k) v.clip[k] = lerp(out.clip[k], in.clip[k]);
  const float oow = 1.0f / v.clip[3];
  v.win.x = v.clip[0] * oow * vp.scale[0] + vp.translate[0];
  v.win.y = v.clip[1] * oow * vp.scale[1] + vp.translate[1];
  v.win.z = v.clip[2] * oow * vp.scale[2] + vp.translate[2];
  v.win.oow = oow;
  v.win.fog = lerp(out.win.fog, in.win.fog);
  v.win.point_size = lerp(out.win.point_size, in.win.point_size);
  if (out.win.texcoords && in.win.texcoords) {
    for (size_t u = 0; u < size_t(kMaxTextureUnits); ++u)
      for (size_t k = 0; k < 4; ++k) tex[u][k] = lerp(out.win.texcoord(u)[k], in.win.texcoord(u)[k]);
    v.win.texcoords = &tex;
  }
  for (int k = 0; k < 4; ++k) {
    v.win.color[k] = lerp(out.win.color[k], in.win.color[k]);
    v.win.spec[k] = lerp(out.win.spec[k], in.win.spec[k]);
    v.back_color[k] = lerp(out.back_color[k], in.back_color[k]);
    v.back_spec[k] = lerp(out.back_spec[k], in.back_spec[k]);
  }
  return v;
}

bool is_inf_or_nan(float x) { return !std::isfinite(x); }

}  // namespace

int clip_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                  uint32_t clipmask, const Viewport& vp, bool flat, uint32_t edge_flags,
                  ClipVertex polygon[kMaxClippedVertices], bool edges[kMaxClippedVertices],
                  ClipTexCoords& texcoords) {
  std::array<ClipVertex, 2 * kMaxPolygon> created;  // storage for new vertices
  int num_created = 0;
  std::array<const ClipVertex*, kMaxPolygon + 1> list_a, list_b;
  std::array<bool, kMaxPolygon + 1> edges_a, edges_b;  // edge i runs from vertex i to i+1
  const ClipVertex** in = list_a.data();
  const ClipVertex** out = list_b.data();
  bool* in_edges = edges_a.data();
  bool* out_edges = edges_b.data();
  in[0] = &v0;
  in[1] = &v1;
  in[2] = &v2;
  for (int i = 0; i < 3; ++i) in_edges[i] = edge_flags & (1u << i);
  int n = 3;

  while (clipmask && n >= 3) {
    const int plane = __builtin_ctz(clipmask);
    const float* p = plane_of(plane, vp);
    const bool user_plane = plane >= kNumFrustumPlanes;
    clipmask &= clipmask - 1;

    const ClipVertex* prev = in[0];
    bool edge_prev = in_edges[0];
    float dp_prev = plane_distance(prev->clip, p);
    if (is_inf_or_nan(dp_prev)) return 0;
    in[n] = in[0];  // close the loop without rotating the vertices
    in_edges[n] = in_edges[0];
    int count = 0;
    for (int i = 1; i <= n; ++i) {
      const ClipVertex* cur = in[i];
      const float dp = plane_distance(cur->clip, p);
      if (is_inf_or_nan(dp)) return 0;
      bool crosses;
      if (dp_prev >= 0.0f) {
        out_edges[count] = edge_prev;
        out[count++] = prev;
        crosses = dp < 0.0f;
      } else {
        crosses = !(dp < 0.0f);
      }
      if (crosses) {
        if (num_created == int(created.size()) || count == kMaxPolygon) return 0;
        raster::TexCoordSet& tex = texcoords[size_t(num_created)];
        ClipVertex& nv = created[num_created++];
        const float denom = dp - dp_prev;
        // Always interpolate from the outside vertex, with t taken from the
        // side that keeps it well conditioned (exactly as do_clip_tri).
        if (dp < 0.0f) {
          if (-dp < dp_prev)
            nv = interpolate(dp / denom, *cur, *prev, vp, tex);
          else
            nv = interpolate(-dp_prev / denom, *prev, *cur, vp, tex);
          // Going out: the edge along a user plane is drawn, one along the
          // frustum is not (do_clip_tri copies NVIDIA's behaviour).
          nv.edge = user_plane;
          out_edges[count] = user_plane ? true : edge_prev;
        } else {
          if (-dp_prev < dp)
            nv = interpolate(-dp_prev / denom, *prev, *cur, vp, tex);
          else
            nv = interpolate(dp / denom, *cur, *prev, vp, tex);
          nv.edge = prev->edge;  // coming back in
          out_edges[count] = edge_prev;
        }
        out[count++] = &nv;
      }
      prev = cur;
      edge_prev = in_edges[i];
      dp_prev = dp;
    }
    std::swap(in, out);
    std::swap(in_edges, out_edges);
    n = count;
  }
  if (n < 3) return 0;
  for (int i = 0; i < n; ++i) {
    polygon[i] = *in[i];
    edges[i] = in_edges[i];
  }
  if (flat) {
    polygon[0].win.color = v2.win.color;
    polygon[0].win.spec = v2.win.spec;
    polygon[0].back_color = v2.back_color;
    polygon[0].back_spec = v2.back_spec;
  }
  return n;
}

uint32_t clipped_triangle_edges(const bool* edges, int n, int i) {
  // emit_poly with the last vertex provoking: triangle (i-1, i, 0) owns
  // polygon edge i-1 as its edge 0, the polygon's first edge (0 to 1) as its
  // edge 2 when it is the first triangle, and the closing edge as its edge 1
  // when it is the last.
  uint32_t flags = edges[i - 1] ? kEdge0 : 0;
  if (i == 2) flags |= kResetStipple;  // emit_poly's first triangle, always
  if (i == 2 && edges[0]) flags |= kEdge2;
  if (i == n - 1 && edges[i]) flags |= kEdge1;
  return flags;
}

bool clip_line(const ClipVertex& v0, const ClipVertex& v1, uint32_t clipmask, const Viewport& vp,
               bool flat, ClipVertex out[2], ClipTexCoords& texcoords) {
  float t0 = 0.0f, t1 = 0.0f;
  while (clipmask) {
    const float* p = plane_of(__builtin_ctz(clipmask), vp);
    clipmask &= clipmask - 1;
    const float dp0 = plane_distance(v0.clip, p);
    const float dp1 = plane_distance(v1.clip, p);
    if (is_inf_or_nan(dp0) || is_inf_or_nan(dp1)) return false;
    if (dp1 < 0.0f) {
      const float t = dp1 / (dp1 - dp0);
      t1 = t1 > t ? t1 : t;  // MAX2
    }
    if (dp0 < 0.0f) {
      const float t = dp0 / (dp0 - dp1);
      t0 = t0 > t ? t0 : t;
    }
    if (t0 + t1 >= 1.0f) return false;
  }
  out[0] = v0.clipmask ? interpolate(t0, v0, v1, vp, texcoords[0]) : v0;
  out[1] = v1.clipmask ? interpolate(t1, v1, v0, vp, texcoords[1]) : v1;
  for (int i = 0; i < 2; ++i) {
    if (!flat || !(i == 0 ? v0.clipmask : v1.clipmask)) continue;
    out[i].win.color = v1.win.color;  // copy_flat from the provoking vertex
    out[i].win.spec = v1.win.spec;
  }
  return true;
}

}  // namespace fgl::tnl
