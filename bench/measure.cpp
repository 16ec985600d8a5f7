#include "measure.h"

BenchResult measure_scene(const Libraries& libs, const BenchScene& bench, int frames) {
  BenchResult r;
  r.bench = &bench;
  const Scene& scene = bench.scene;
  r.fixedgl_frame = render_frame(libs.fixedgl, scene);
  r.osmesa_frame = render_frame(libs.osmesa, scene);
  r.diff = compare_frames(scene, r.fixedgl_frame, r.osmesa_frame);
  r.fixedgl_error.failure = r.osmesa_error.failure = "not asked";
  if (r.failed()) return r;
  r.timing = time_scene(libs.fixedgl, libs.osmesa, scene, frames, r.fixedgl_frame, r.osmesa_frame);
  if (!r.timing.failure.empty()) r.diff.problems.push_back(r.timing.failure);
  if (libs.exact) {
    ExactErrors errors =
        measure_against_refgl(*libs.exact, scene, r.fixedgl_frame, r.osmesa_frame);
    r.fixedgl_error = std::move(errors.fixedgl);
    r.osmesa_error = std::move(errors.osmesa);
  }
  return r;
}

void measure_pair(const Libraries& libs, BenchResult& r, const BenchResult& baseline, int frames) {
  const Scene& scene = r.bench->scene;
  const Scene& base = baseline.bench->scene;
  r.fixedgl_pair_ratio = time_ratio(libs.fixedgl, scene, base, frames);
  r.osmesa_pair_ratio = time_ratio(libs.osmesa, scene, base, frames);
}
