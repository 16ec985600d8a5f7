// How far one library's frame is from refgl's exact image of the same scene
// (the runner's --exact-reference report). Informational only: it never
// decides whether a scene passes.
#pragma once

#include "reference/refgl.h"
#include "render.h"
#include "scene.h"

#include <string>

struct ExactError {
  std::string failure;  // non-empty: nothing was measured
  int channels = 4;     // 3 for OSMESA_RGB (no alpha)
  // Coverage: the reference covers the pixels where it wrote a fragment since
  // the last glClear; the library those whose colour or depth is more than
  // one unit away from what that clear left in the exact image (so that the
  // library's own rounding of the clear colour is not coverage). Where the
  // reference's fragment is itself within 1.5 units of the background in
  // colour and depth, the library cannot be judged and counts as covering.
  long both = 0;                  // pixels both cover: the colour statistics below
  long cover_diff = 0;            // pixels exactly one of them covers
  long cover_diff_ambiguous = 0;  // of those, pixels the reference marks as near ties
  // |library byte - 255 * exact value|, per channel, over `both`.
  double max[4] = {0, 0, 0, 0};
  double sum[4] = {0, 0, 0, 0};
  long exact_pixels = 0;  // of `both`: every channel within 0.5 (a correct rounding)
  // The largest channel error over the pixels of `both` the reference does
  // not mark as near ties (edges within 1/128 px, close depth comparisons).
  long interior = 0;
  double interior_max = 0;
  double interior_sum = 0;  // of every compared channel's error, over `interior`
  // The pixels of `both` no undefined input reached (near ties included),
  // the sum of every compared channel's error over them and the largest.
  long defined = 0;
  double defined_sum = 0, defined_max = 0;
  // Pixels away from near ties where the library is not sound: it decides
  // coverage the other way, or a channel is more than one unit off (a NaN or
  // a collapse of precision reaching the pixel, not a rounding).
  long unsound = 0;
  // The largest channel error over the pixels neither covers (the clear
  // colour's conversion).
  double background_max = 0;
  // Depth, in units of the library's depth buffer LSB, over the pixels of
  // `both` away from near ties (there a different surface may own a pixel).
  bool depth_compared = false;
  double max_depth_lsb = 0;

  double mean(int c) const { return both ? sum[c] / both : 0.0; }
  double mean_all() const;  // over the compared channels
  double interior_mean() const { return interior ? interior_sum / (interior * channels) : 0.0; }
  double defined_mean() const { return defined ? defined_sum / (defined * channels) : 0.0; }
  double max_all() const;
  // Accumulates another scene into a total.
  void add(const ExactError& other);
};

// With the environment variable REFGL_DEBUG_PIXELS=N, also prints the N
// pixels with the largest colour errors (and the coverage disagreements) to
// stderr, labelled with `library`.
ExactError measure_exact_error(const Scene& scene, const Frame& frame,
                               const refgl::ExactImage& exact, const char* library = "");

// Both libraries' frames of one scene against refgl's exact image: renders
// the scene through `refgl` (a fresh context, sharing no state with either
// library) and measures each frame; when refgl fails or does not model the
// scene, both errors carry the reason as their failure.
struct ExactErrors {
  ExactError fixedgl, osmesa;
  // Pixels away from near ties where OSMesa is sound and FixedGL is not.
  long fixedgl_worse = 0;
};
// Pixels away from the exact image's near ties where OSMesa's frame is sound
// (the reference's coverage, every channel within one unit) and FixedGL's is
// not: where OSMesa is defined, FixedGL must be too.
long count_worse_pixels(const Scene& scene, const Frame& fixedgl, const Frame& osmesa,
                        const refgl::ExactImage& exact);

ExactErrors measure_against_refgl(const GLDispatch& refgl, const Scene& scene,
                                  const Frame& fixedgl, const Frame& osmesa);
