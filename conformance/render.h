// Rendering one scene through one library and reading back what it produced.
#pragma once

#include "gl_dispatch.h"
#include "scene.h"

#include <cstdint>
#include <string>
#include <vector>

// Everything one library produced for one scene.
struct Frame {
  std::string failure;  // non-empty: the render could not be completed
  int width = 0, height = 0;
  int bytes_per_pixel = 0;
  std::vector<std::uint8_t> color;  // the user buffer as left by glFinish; row 0 is the bottom
  int depth_bytes = 0;              // 0 (no depth buffer), 2 or 4
  std::vector<std::uint32_t> depth; // raw OSMesaGetDepthBuffer words, widened
  std::vector<GLenum> errors;       // glGetError() until GL_NO_ERROR, after the draw
  std::string osmesa_state;         // OSMesaGetColorBuffer / OSMesaGetIntegerv answers
};

// Bytes per pixel of an OSMesa colour format with GL_UNSIGNED_BYTE, or 0 when
// the runner does not support the format.
int format_bytes_per_pixel(GLenum format);

// One library's context bound to a colour buffer the runner owns.
class Surface {
 public:
  Surface(const GLDispatch& gl, const Scene& scene);
  ~Surface();
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  // Empty while the surface is usable; otherwise why not.
  const std::string& failure() const { return failure_; }

  // OSMesaMakeCurrent on the runner's buffer; checks OSMesaGetCurrentContext.
  bool bind();
  // The scene's draw function, then glFinish.
  void draw_frame();
  // Reads back colour, depth, GL errors and OSMesa state (after draw_frame).
  Frame capture();

 private:
  void read_depth(Frame& frame);
  std::string query_state();

  const GLDispatch& gl_;
  const Scene& scene_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;  // the colour buffer followed by a guard band
  std::size_t color_bytes_ = 0;
  std::string failure_;
};

// A fresh context: create, bind, draw, glFinish, capture, destroy.
Frame render_frame(const GLDispatch& gl, const Scene& scene);

// The median of `values` (the mean of the middle two for an even count), 0
// for none.
double median(std::vector<double> values);

struct Timing {
  double fixedgl_ms = 0, osmesa_ms = 0;  // median per frame (draw + glFinish)
  // Median process CPU time per frame, all threads: on a busy machine it
  // counts the work done rather than the time waited for a core.
  double fixedgl_cpu_ms = 0, osmesa_cpu_ms = 0;
  std::string failure;
  std::vector<std::string> notes;
};

// Renders the scene `frames` times through each library, alternating, each in
// one context kept for all its frames after untimed warm-up frames (so the
// times exclude context creation and llvmpipe's shader compilation). Notes a
// library whose last timed frame differs from its fresh-context frame.
Timing time_scene(const GLDispatch& fixedgl, const GLDispatch& osmesa, const Scene& scene,
                 int frames, const Frame& fixedgl_fresh, const Frame& osmesa_fresh);

// One library's time for `scene` over its time for `baseline` (medians),
// the two drawn alternately frame by frame in the same way: how much a
// feature costs, with the machine's noise falling on both. 0 when a
// surface cannot be made.
double time_ratio(const GLDispatch& gl, const Scene& scene, const Scene& baseline, int frames);
