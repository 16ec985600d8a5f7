#include "geometry.h"

#include <cmath>
#include <functional>

namespace bench {

namespace {

constexpr float kPi = 3.14159265358979f;

// Samples f(u, v) for u, v in [0, 1] on the grid; f gives position and normal.
Grid sample(int cols, int rows, const std::function<void(float, float, Vec3&, Vec3&)>& f) {
  Grid g;
  g.cols = cols;
  g.rows = rows;
  for (int r = 0; r <= rows; ++r) {
    for (int c = 0; c <= cols; ++c) {
      Vec3 p, n;
      f(float(c) / float(cols), float(r) / float(rows), p, n);
      g.position.push_back(p);
      g.normal.push_back(n);
    }
  }
  return g;
}

void emit(const GLDispatch& gl, const Grid& grid, int i) {
  gl.Normal3fv(grid.normal[size_t(i)].data());
  gl.Vertex3fv(grid.position[size_t(i)].data());
}

}  // namespace

Grid sphere(int slices, int stacks, float radius, float max_polar) {
  return sample(slices, stacks, [=](float u, float v, Vec3& p, Vec3& n) {
    const float azimuth = 2.0f * kPi * u, polar = max_polar * v;
    n = {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
         std::cos(polar)};
    p = {radius * n[0], radius * n[1], radius * n[2]};
  });
}

Grid wave_sheet(int cells, float amplitude) {
  constexpr float k = 3.0f * kPi;  // one and a half waves across the sheet
  return sample(cells, cells, [=](float u, float v, Vec3& p, Vec3& n) {
    const float x = 2.0f * u - 1.0f, y = 2.0f * v - 1.0f;
    const float z = amplitude * std::sin(k * x) * std::cos(k * y);
    // The normal of z = h(x, y) is (-dh/dx, -dh/dy, 1), normalised.
    const float dx = amplitude * k * std::cos(k * x) * std::cos(k * y);
    const float dy = -amplitude * k * std::sin(k * x) * std::sin(k * y);
    const float len = std::sqrt(dx * dx + dy * dy + 1.0f);
    p = {x, y, z};
    n = {-dx / len, -dy / len, 1.0f / len};
  });
}

std::vector<GLuint> triangle_indices(const Grid& grid) {
  std::vector<GLuint> indices;
  indices.reserve(size_t(grid.rows) * size_t(grid.cols) * 6);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const GLuint a = GLuint(grid.index(r, c)), b = GLuint(grid.index(r, c + 1));
      const GLuint d = GLuint(grid.index(r + 1, c)), e = GLuint(grid.index(r + 1, c + 1));
      indices.insert(indices.end(), {a, b, e, a, e, d});
    }
  }
  return indices;
}

void draw_strips(const GLDispatch& gl, const Grid& grid) {
  for (int r = 0; r < grid.rows; ++r) {
    gl.Begin(GL_TRIANGLE_STRIP);
    for (int c = 0; c <= grid.cols; ++c) {
      emit(gl, grid, grid.index(r + 1, c));
      emit(gl, grid, grid.index(r, c));
    }
    gl.End();
  }
}

void draw_triangles(const GLDispatch& gl, const Grid& grid, const std::vector<GLuint>& indices) {
  gl.Begin(GL_TRIANGLES);
  for (GLuint i : indices) emit(gl, grid, int(i));
  gl.End();
}

void draw_elements(const GLDispatch& gl, const Grid& grid, const std::vector<GLuint>& indices) {
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, grid.position.data());
  gl.NormalPointer(GL_FLOAT, 0, grid.normal.data());
  gl.DrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, indices.data());
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.DisableClientState(GL_VERTEX_ARRAY);
}

namespace {

// glxgears' vertices: radius r at angle a, at depth z.
void ring_vertex(const GLDispatch& gl, float r, float a, float z) {
  gl.Vertex3f(r * std::cos(a), r * std::sin(a), z);
}

// The normal of the tooth flank from (r_from, a_from) to (r_to, a_to),
// pointing outward: the edge direction turned by -90 degrees.
void flank_normal(const GLDispatch& gl, float r_from, float a_from, float r_to, float a_to) {
  const float u = r_to * std::cos(a_to) - r_from * std::cos(a_from);
  const float v = r_to * std::sin(a_to) - r_from * std::sin(a_from);
  const float len = std::sqrt(u * u + v * v);
  gl.Normal3f(v / len, -u / len, 0.0f);
}

// A face of the gear at depth z (front: +width/2, facing +z; back: -width/2,
// the same vertices in the mirrored order so it faces -z): the ring between
// r0 and r1 as a quad strip, then the teeth between r1 and r2 as quads.
void gear_face(const GLDispatch& gl, const GearShape& s, float r0, float r1, float r2, bool front) {
  const float z = front ? 0.5f * s.width : -0.5f * s.width;
  const float da = 2.0f * kPi / float(s.teeth) / 4.0f;
  gl.Normal3f(0.0f, 0.0f, front ? 1.0f : -1.0f);
  // Each pair is emitted inner-outer on the front, outer-inner on the back.
  auto pair = [&](float ra, float aa, float rb, float ab) {
    if (front) {
      ring_vertex(gl, ra, aa, z);
      ring_vertex(gl, rb, ab, z);
    } else {
      ring_vertex(gl, rb, ab, z);
      ring_vertex(gl, ra, aa, z);
    }
  };
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= s.teeth; ++i) {
    const float a = float(i) * 2.0f * kPi / float(s.teeth);
    pair(r0, a, r1, a);
    if (i < s.teeth) pair(r0, a, r1, a + 3.0f * da);
  }
  gl.End();
  gl.Begin(GL_QUADS);
  for (int i = 0; i < s.teeth; ++i) {
    const float a = float(i) * 2.0f * kPi / float(s.teeth);
    const float corner_r[4] = {r1, r2, r2, r1};
    const float corner_a[4] = {a, a + da, a + 2.0f * da, a + 3.0f * da};
    for (int k = 0; k < 4; ++k) {
      const int j = front ? k : 3 - k;
      ring_vertex(gl, corner_r[j], corner_a[j], z);
    }
  }
  gl.End();
}

// The outward faces of the teeth: one quad strip around the gear, a normal
// per flank and per tooth top.
void gear_teeth_outside(const GLDispatch& gl, const GearShape& s, float r1, float r2) {
  const float half = 0.5f * s.width;
  const float da = 2.0f * kPi / float(s.teeth) / 4.0f;
  auto edge = [&](float r, float a) {
    ring_vertex(gl, r, a, half);
    ring_vertex(gl, r, a, -half);
  };
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i < s.teeth; ++i) {
    const float a = float(i) * 2.0f * kPi / float(s.teeth);
    edge(r1, a);
    flank_normal(gl, r1, a, r2, a + da);
    edge(r2, a + da);
    gl.Normal3f(std::cos(a), std::sin(a), 0.0f);
    edge(r2, a + 2.0f * da);
    flank_normal(gl, r2, a + 2.0f * da, r1, a + 3.0f * da);
    edge(r1, a + 3.0f * da);
    gl.Normal3f(std::cos(a), std::sin(a), 0.0f);
  }
  edge(r1, 0.0f);
  gl.End();
}

}  // namespace

void draw_gear(const GLDispatch& gl, const GearShape& s) {
  const float r0 = s.inner_radius;
  const float r1 = s.outer_radius - s.tooth_depth / 2.0f;
  const float r2 = s.outer_radius + s.tooth_depth / 2.0f;
  gl.ShadeModel(GL_FLAT);
  gear_face(gl, s, r0, r1, r2, true);
  gear_face(gl, s, r0, r1, r2, false);
  gear_teeth_outside(gl, s, r1, r2);
  gl.ShadeModel(GL_SMOOTH);
  // The inside of the hole, smooth-shaded, normals pointing at the axis.
  const float half = 0.5f * s.width;
  gl.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= s.teeth; ++i) {
    const float a = float(i) * 2.0f * kPi / float(s.teeth);
    gl.Normal3f(-std::cos(a), -std::sin(a), 0.0f);
    ring_vertex(gl, r0, a, -half);
    ring_vertex(gl, r0, a, half);
  }
  gl.End();
}

}  // namespace bench
