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

}  // namespace bench
