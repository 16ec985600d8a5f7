// Small helpers shared by the scene files: common frame setup and immediate-
// mode emission of vertex lists.
#pragma once

#include "gl_dispatch.h"
#include "scene.h"

#include <cstdint>
#include <vector>

namespace scene {

struct Color {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

struct Vertex {
  float x, y, z = 0.0f, w = 1.0f;
  Color c;
};

// A vertex with w = 1.
inline Vertex vtx(float x, float y, float z, Color c) { return Vertex{x, y, z, 1.0f, c}; }

// The i-th of a sequence of well-separated colours, for telling neighbouring
// primitives apart (a pixel given to the wrong one shows up as a colour error).
Color palette(int i);

// Viewport covering the whole window, identity projection and modelview:
// coordinates are normalised device coordinates.
void setup_ndc(const GLDispatch& gl, int width, int height);

// Viewport covering the whole window and glOrtho(0, W, 0, H, -1, 1): x and y
// are window coordinates, so integer values lie on pixel corners and x.5 on
// pixel centres.
void setup_window_ortho(const GLDispatch& gl, int width, int height);

// Viewport covering the whole window, glFrustum(-half_width, half_width,
// -half_height, half_height, near, far) and an identity modelview.
void setup_frustum(const GLDispatch& gl, int width, int height, double half_width,
                   double half_height, double near_val, double far_val);

// glClearColor/glClearDepth/glClearStencil then clears all three buffers.
void clear_all(const GLDispatch& gl, float r, float g, float b, float a, double depth = 1.0,
              int stencil = 0);

// glColor4f + glVertex3f (glVertex4f when w != 1) for each vertex.
void emit_vertices(const GLDispatch& gl, const std::vector<Vertex>& vertices);

// glBegin(mode), emit_vertices, glEnd.
void emit(const GLDispatch& gl, GLenum mode, const std::vector<Vertex>& vertices);

// A 2.4 x 2 quad strip of ten quads with wavy z and a colour ramp, for
// texgen scenes (the coordinates come from the planes).
void wavy_quad_strip(const GLDispatch& gl);

// The draw function of a scene, given the scene's window size.
// A w x h RGBA8 image: a checkerboard of `cell` texels whose colours
// drift across the image, alpha ramping along the rows.
std::vector<uint8_t> checker_image(int w, int h, int cell);

using SizedDraw = std::function<void(const GLDispatch& gl, int width, int height)>;

// A scene with the default buffer formats whose draw function receives the
// window size.
Scene make(std::string name, int width, int height, SizedDraw draw);

}  // namespace scene
