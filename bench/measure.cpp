#include "measure.h"

#include <algorithm>

BenchResult check_scene(const Libraries& libs, const BenchScene& bench) {
  BenchResult r;
  r.bench = &bench;
  const Scene& scene = bench.scene;
  r.fixedgl_frame = render_frame(libs.fixedgl, scene);
  r.osmesa_frame = render_frame(libs.osmesa, scene);
  r.diff = compare_frames(scene, r.fixedgl_frame, r.osmesa_frame);
  r.fixedgl_error.failure = r.osmesa_error.failure = "not asked";
  if (r.failed()) return r;
  if (libs.exact) {
    ExactErrors errors =
        measure_against_refgl(*libs.exact, scene, r.fixedgl_frame, r.osmesa_frame);
    r.fixedgl_error = std::move(errors.fixedgl);
    r.osmesa_error = std::move(errors.osmesa);
  }
  return r;
}

namespace {

// One Timing from the rounds' (all without failure).
Timing combine(const std::vector<Timing>& rounds) {
  auto over_rounds = [&](double Timing::*ms) {
    std::vector<double> v;
    for (const Timing& t : rounds) v.push_back(t.*ms);
    return median(std::move(v));
  };
  Timing t;
  t.fixedgl_ms = over_rounds(&Timing::fixedgl_ms);
  t.osmesa_ms = over_rounds(&Timing::osmesa_ms);
  t.fixedgl_cpu_ms = over_rounds(&Timing::fixedgl_cpu_ms);
  t.osmesa_cpu_ms = over_rounds(&Timing::osmesa_cpu_ms);
  for (const Timing& round : rounds)
    for (const std::string& note : round.notes)
      if (std::find(t.notes.begin(), t.notes.end(), note) == t.notes.end()) t.notes.push_back(note);
  return t;
}

}  // namespace

void time_scenes(const Libraries& libs, std::vector<BenchResult>& results, int frames, int rounds) {
  rounds = std::max(1, std::min(rounds, frames));
  const int per_round = (frames + rounds - 1) / rounds;
  std::vector<std::vector<Timing>> timings(results.size());
  for (int round = 0; round < rounds; ++round) {
    for (size_t i = 0; i < results.size(); ++i) {
      BenchResult& r = results[i];
      if (r.failed()) continue;
      Timing t = time_scene(libs.fixedgl, libs.osmesa, r.bench->scene, per_round, r.fixedgl_frame,
                            r.osmesa_frame);
      if (!t.failure.empty()) {
        r.diff.problems.push_back(t.failure);
        continue;
      }
      timings[i].push_back(std::move(t));
    }
  }
  for (size_t i = 0; i < results.size(); ++i)
    if (!results[i].failed()) results[i].timing = combine(timings[i]);
}

const BenchResult* baseline_of(const std::vector<BenchResult>& results, const BenchResult& r) {
  if (r.bench->baseline.empty() || r.failed()) return nullptr;
  for (const BenchResult& base : results)
    if (base.bench->scene.name == r.bench->baseline) return base.failed() ? nullptr : &base;
  return nullptr;
}

void measure_pair(const Libraries& libs, BenchResult& r, const BenchResult& baseline, int frames) {
  const Scene& scene = r.bench->scene;
  const Scene& base = baseline.bench->scene;
  r.fixedgl_pair_ratio = time_ratio(libs.fixedgl, scene, base, frames);
  r.osmesa_pair_ratio = time_ratio(libs.osmesa, scene, base, frames);
}
