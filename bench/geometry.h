// The geometry the bench scenes draw. Meshes are generated once, when the
// scene list is built, so a timed frame is only GL calls; both libraries get
// the same floats.
#pragma once

#include "gl_dispatch.h"

#include <array>
#include <vector>

namespace bench {

using Vec3 = std::array<float, 3>;

// A parametric surface sampled on (rows + 1) x (cols + 1) vertices, row by
// row, with a normal per vertex.
struct Grid {
  int cols = 0, rows = 0;
  std::vector<Vec3> position, normal;
  int index(int row, int col) const { return row * (cols + 1) + col; }
};

// A sphere of `radius` around the origin: `slices` around the z axis,
// `stacks` from the north pole (+z) down to polar angle `max_polar` (pi for
// a closed sphere; less leaves a bowl open at the bottom, whose inside shows
// back faces).
Grid sphere(int slices, int stacks, float radius, float max_polar);

// A rippled sheet over [-1, 1]^2 in the z = 0 plane, cells x cells quads,
// with its analytic normals (z = amplitude * sin(kx) * cos(ky)).
Grid wave_sheet(int cells, float amplitude);

// Two counter-clockwise triangles per grid cell (as seen from the side the
// normals point to), for glDrawElements or immediate GL_TRIANGLES.
std::vector<GLuint> triangle_indices(const Grid& grid);

// Immediate mode: one GL_TRIANGLE_STRIP per row, glNormal3fv + glVertex3fv
// per vertex (how glutSolidSphere-style code draws).
void draw_strips(const GLDispatch& gl, const Grid& grid);

// Immediate mode: one glBegin(GL_TRIANGLES) with glNormal3fv + glVertex3fv
// for every index (three vertices per triangle, nothing shared).
void draw_triangles(const GLDispatch& gl, const Grid& grid, const std::vector<GLuint>& indices);

// Vertex and normal arrays, one glDrawElements(GL_TRIANGLES,
// GL_UNSIGNED_INT); the arrays are disabled again afterwards.
void draw_elements(const GLDispatch& gl, const Grid& grid, const std::vector<GLuint>& indices);

}  // namespace bench
