// The conformance scene corpus: GL programs rendered through both FixedGL and
// Mesa's OSMesa. A scene carries no expected image; the expectation is always
// OSMesa's rendering of the same scene in the same run.
#pragma once

#include "gl_dispatch.h"

#include <functional>
#include <string>
#include <vector>

struct Scene {
  std::string name;  // unique; also used for file names, so [a-z0-9_] only
  int width = 64, height = 64;
  int depth_bits = 24, stencil_bits = 8;
  // OSMesaCreateContextExt's accumBits: above 0, the context has an
  // accumulation buffer (16 bits a channel in Mesa, whatever the number).
  int accum_bits = 0;
  GLenum format = OSMESA_RGBA;
  // Issues every GL call of the frame, including glViewport, the matrices and
  // glClear; the runner calls glFinish afterwards. It must be repeatable: a
  // second call in the same context must produce the same image (--time
  // renders each scene many times in one context), so a scene that changes
  // state part-way through resets that state before its glClear.
  std::function<void(const GLDispatch&)> draw;
  // An exact scene fails on any colour, depth or stencil difference; a
  // non-exact one only reports its differences.
  bool exact = true;
};

// Every scene, in a fixed order: the hand-written ones, then the seeded random
// ones.
std::vector<Scene> all_scenes();

// The parts of the corpus: rasterization and per-fragment state
// (scenes_raster.cpp), transformation, clipping and vertex formats
// (scenes_transform.cpp), seeded random mixes (scenes_random.cpp), and
void add_raster_scenes(std::vector<Scene>& scenes);
void add_transform_scenes(std::vector<Scene>& scenes);
void add_random_scenes(std::vector<Scene>& scenes);
// Immediate-mode batching: merges, buffer wraps, format changes
// (scenes_batching.cpp).
void add_batching_scenes(std::vector<Scene>& scenes);
// Vertex arrays (scenes_arrays.cpp).
void add_array_scenes(std::vector<Scene>& scenes);
// Fixed-function lighting: light types, light model, colour material, normals
// (scenes_lighting.cpp).
void add_lighting_scenes(std::vector<Scene>& scenes);
// NaN, Inf, huge coordinates, singular matrices (scenes_stress.cpp).
void add_stress_scenes(std::vector<Scene>& scenes);
// The numerical stress suite: one hostile input per scene
// (scenes_stress_suite.cpp).
void add_stress_suite_scenes(std::vector<Scene>& scenes);
// Display lists (scenes_lists.cpp).
void add_list_scenes(std::vector<Scene>& scenes);
// Secondary colours, fog coordinates and edge flags per vertex in display
// lists (scenes_list_attribs.cpp).
void add_list_attrib_scenes(std::vector<Scene>& scenes);
// GL_FOG (scenes_fog.cpp).
void add_fog_scenes(std::vector<Scene>& scenes);
// Texturing (scenes_texture.cpp).
void add_texture_scenes(std::vector<Scene>& scenes);
// 3D textures (scenes_texture3d.cpp).
void add_texture3d_scenes(std::vector<Scene>& scenes);
// GL 1.3 multitexture (scenes_multitexture.cpp).
void add_multitexture_scenes(std::vector<Scene>& scenes);
// GL 1.4 depth textures and shadow comparison (scenes_depthtex.cpp).
void add_depth_texture_scenes(std::vector<Scene>& scenes);
// GL 1.4 vertex attributes: secondary colour (GL_COLOR_SUM), fog coordinate.
void add_gl14_scenes(std::vector<Scene>& scenes);
// Evaluators: curves, surfaces, automatic normals (scenes_eval.cpp).
void add_eval_scenes(std::vector<Scene>& scenes);
// glPolygonMode and edge flags (scenes_polygon_mode.cpp).
void add_polygon_mode_scenes(std::vector<Scene>& scenes);
// User clip planes (scenes_clip_planes.cpp).
void add_clip_plane_scenes(std::vector<Scene>& scenes);
// The raster position and glBitmap (scenes_bitmap.cpp).
void add_bitmap_scenes(std::vector<Scene>& scenes);
// glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer (scenes_pixels.cpp).
void add_pixel_scenes(std::vector<Scene>& scenes);
// Lines and points (scenes_lines.cpp).
void add_line_scenes(std::vector<Scene>& scenes);
// Per-fragment operations: scissor (scenes_fragment.cpp).
void add_fragment_scenes(std::vector<Scene>& scenes);
// glAccum and the accumulation buffer (scenes_accum.cpp).
void add_accum_scenes(std::vector<Scene>& scenes);
