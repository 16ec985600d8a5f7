// Measuring one bench scene: exactness (FixedGL against OSMesa, pixel by
// pixel), time (render.h's time_scene: the libraries alternate, medians), and
// optionally both libraries' error against refgl's double-precision image.
#pragma once

#include "bench_scenes.h"
#include "compare.h"
#include "gl_dispatch.h"
#include "reference/exact_compare.h"
#include "render.h"

#include <string>
#include <vector>

struct Libraries {
  const GLDispatch& fixedgl;
  const GLDispatch& osmesa;
  const GLDispatch* exact = nullptr;  // refgl, when errors against it are wanted
};

struct BenchResult {
  const BenchScene* bench = nullptr;
  Diff diff;      // FixedGL against OSMesa, fresh contexts
  Timing timing;  // median ms per frame
  // Against refgl; failure says why not measured (not asked, or refgl does
  // not model the scene, e.g. display lists).
  ExactError fixedgl_error, osmesa_error;
  // The fresh-context frames: the feature-off pairs' image check and --images.
  Frame fixedgl_frame, osmesa_frame;
  // A feature-off scene's time over its baseline's, each library timing the
  // two alternately (measure_pair); 0 until measured.
  double fixedgl_pair_ratio = 0, osmesa_pair_ratio = 0;

  bool failed() const { return !diff.problems.empty(); }
  double speedup() const {
    return timing.fixedgl_ms > 0 ? timing.osmesa_ms / timing.fixedgl_ms : 0.0;
  }
  // The same from CPU time (Timing::fixedgl_cpu_ms).
  double cpu_speedup() const {
    return timing.fixedgl_cpu_ms > 0 ? timing.osmesa_cpu_ms / timing.fixedgl_cpu_ms : 0.0;
  }
};

// Exactness (and refgl's error, when asked) of one scene; no timing yet.
BenchResult check_scene(const Libraries& libs, const BenchScene& bench);

// Times every scene that passed check_scene in `rounds` rounds of about
// frames / rounds frames each, the rounds going over all the scenes in
// turn, so that a burst of other work on the machine falls on one round of
// several scenes rather than on every frame of one. Each library's time is
// the median of its round medians.
void time_scenes(const Libraries& libs, std::vector<BenchResult>& results, int frames, int rounds);

// The result of the baseline of the feature-off scene `r`, or nullptr when
// `r` has none or either of the two failed.
const BenchResult* baseline_of(const std::vector<BenchResult>& results, const BenchResult& r);

// The pair ratios of a feature-off scene `r` against its baseline's result:
// measured apart, each scene's median would carry whatever the machine did
// while it alone ran.
void measure_pair(const Libraries& libs, BenchResult& r, const BenchResult& baseline, int frames);
