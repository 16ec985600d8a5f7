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

BenchResult measure_scene(const Libraries& libs, const BenchScene& bench, int frames);

// The pair ratios of a feature-off scene `r` against its baseline's result:
// measured apart, each scene's median would carry whatever the machine did
// while it alone ran.
void measure_pair(const Libraries& libs, BenchResult& r, const BenchResult& baseline, int frames);
