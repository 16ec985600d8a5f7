#include "report.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace {

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

// "0.123" or "-" when refgl did not measure the scene.
std::string error_text(const ExactError& e, double value) {
  if (!e.failure.empty()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

}  // namespace

RunInfo describe_run(const std::string& run_label) {
  RunInfo run;
  run.mode = env("FIXEDGL_PRECISION") == "fast" ? "fast" : "exact";  // numerics::precision()
  const std::string driver = env("GALLIUM_DRIVER"), threads = env("LP_NUM_THREADS");
  // FixedGL's rule (raster/workers.cpp): FIXEDGL_THREADS, else the CPU count.
  const int fixedgl_threads = std::atoi(env("FIXEDGL_THREADS").c_str());
  run.fixedgl_threads =
      fixedgl_threads >= 1 ? fixedgl_threads : int(std::thread::hardware_concurrency());
  if (driver == "softpipe") {
    run.driver = "softpipe";
    run.osmesa_threads = 1;  // softpipe rasterizes in the calling thread
    run.run = "softpipe";
  } else {
    run.driver = "llvmpipe";
    // llvmpipe's default (lp_screen.c): one rasterizer thread per CPU.
    run.osmesa_threads =
        threads.empty() ? int(std::thread::hardware_concurrency()) : std::atoi(threads.c_str());
    run.run = threads.empty()                                 ? "default"
              : run.osmesa_threads == run.fixedgl_threads ? "equal"
                                                            : "lp" + threads;
  }
  if (!run_label.empty()) run.run = run_label;
  return run;
}

void print_run_header(const RunInfo& run, const std::string& fixedgl, const std::string& osmesa,
                      int frames, int rounds) {
  std::printf("FixedGL: %s\n  mode %s, %d thread%s%s\n", fixedgl.c_str(), run.mode.c_str(),
              run.fixedgl_threads, run.fixedgl_threads == 1 ? "" : "s",
              env("FIXEDGL_THREADS").empty() ? " (default: FIXEDGL_THREADS unset)" : "");
  std::printf("OSMesa:  %s\n  %s, %d thread%s%s\n", osmesa.c_str(), run.driver.c_str(),
              run.osmesa_threads, run.osmesa_threads == 1 ? "" : "s",
              run.run == "default" ? " (default: LP_NUM_THREADS unset)" : "");
  const int used_rounds = rounds < frames ? rounds : frames;
  std::printf("run: %s; %d frames per library in %d round%s over the scenes (median of the "
              "rounds' medians), the libraries alternating, each round after 2 warm-up frames\n\n",
              run.run.c_str(), frames, used_rounds, used_rounds == 1 ? "" : "s");
}

void print_table_header() {
  std::printf("%-26s %10s %10s %8s %8s %9s %9s %9s %9s\n", "scene", "FixedGL ms", "OSMesa ms",
              "speed-up", "cpu s-up", "colour!=", "depth!=", "err FGL", "err OSM");
}

void print_row(const BenchResult& r) {
  std::printf("%-26s", r.bench->scene.name.c_str());
  if (r.failed()) {
    std::printf(" FAILED\n");
  } else {
    std::printf(" %10.3f %10.3f %7.2fx %7.2fx %9ld %9ld %9s %9s\n", r.timing.fixedgl_ms,
                r.timing.osmesa_ms, r.speedup(), r.cpu_speedup(), r.diff.color_mismatches,
                r.diff.depth_mismatches,
                error_text(r.fixedgl_error, r.fixedgl_error.mean_all()).c_str(),
                error_text(r.osmesa_error, r.osmesa_error.mean_all()).c_str());
  }
  for (const std::string& text : r.diff.problems) std::printf("    - %s\n", text.c_str());
  for (const std::string& text : r.timing.notes) std::printf("    note: %s\n", text.c_str());
}

void print_pairs(const std::vector<BenchResult>& results) {
  bool header = false;
  for (const BenchResult& r : results) {
    const BenchResult* base = baseline_of(results, r);
    if (!base) continue;
    if (!header) {
      std::printf("\nfeature-off pairs: time of the scene / time of its baseline, the two "
                  "timed alternately (1.00: the feature costs nothing)\n");
      header = true;
    }
    std::printf("  %-26s vs %-22s FixedGL %5.2f  OSMesa %5.2f", r.bench->scene.name.c_str(),
                base->bench->scene.name.c_str(), r.fixedgl_pair_ratio, r.osmesa_pair_ratio);
    if (r.bench->same_image_as_baseline) {
      // Colour only: with the depth test off the depth buffer is not written.
      const bool same = r.fixedgl_frame.color == base->fixedgl_frame.color;
      std::printf("  %s", same ? "same colour" : "COLOURS DIFFER (the pair is not like for like)");
    }
    std::printf("\n");
  }
}

bool append_csv(const std::string& path, const RunInfo& run, int frames,
                const std::vector<BenchResult>& results, std::string* err) {
  const bool fresh = !std::ifstream(path) || std::ifstream(path).peek() == EOF;
  std::ofstream out(path, std::ios::app);
  if (!out) {
    *err = "cannot write " + path;
    return false;
  }
  if (fresh)
    out << "scene,mode,run,osmesa_driver,osmesa_threads,fixedgl_threads,frames,fixedgl_ms,"
           "osmesa_ms,speedup,mismatching_color_pixels,mismatching_depth_pixels,"
           "fixedgl_error_mean,fixedgl_error_max,osmesa_error_mean,baseline,fixedgl_cpu_ms,"
           "osmesa_cpu_ms,cpu_speedup,fixedgl_pair_ratio,osmesa_pair_ratio\n";
  for (const BenchResult& r : results) {
    if (r.failed()) continue;
    // Empty error cells: refgl did not measure the scene.
    auto cell = [](const ExactError& e, double v) {
      return e.failure.empty() ? std::to_string(v) : std::string();
    };
    // Empty pair cells: no baseline, or not measured.
    auto pair_cell = [](double ratio) { return ratio > 0 ? std::to_string(ratio) : std::string(); };
    out << r.bench->scene.name << ',' << run.mode << ',' << run.run << ',' << run.driver << ','
        << run.osmesa_threads << ',' << run.fixedgl_threads << ',' << frames << ','
        << r.timing.fixedgl_ms << ',' << r.timing.osmesa_ms << ',' << r.speedup() << ','
        << r.diff.color_mismatches << ',' << r.diff.depth_mismatches << ','
        << cell(r.fixedgl_error, r.fixedgl_error.mean_all()) << ','
        << cell(r.fixedgl_error, r.fixedgl_error.max_all()) << ','
        << cell(r.osmesa_error, r.osmesa_error.mean_all()) << ',' << r.bench->baseline << ','
        << r.timing.fixedgl_cpu_ms << ',' << r.timing.osmesa_cpu_ms << ',' << r.cpu_speedup()
        << ',' << pair_cell(r.fixedgl_pair_ratio) << ',' << pair_cell(r.osmesa_pair_ratio) << '\n';
  }
  if (!out) *err = "error writing " + path;
  return bool(out);
}
