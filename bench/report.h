// What the bench prints and writes: the table, the feature-off pairs, the CSV.
#pragma once

#include "measure.h"

#include <string>
#include <vector>

// How this process measures: one process is one OSMesa configuration,
// because llvmpipe reads LP_NUM_THREADS (and Mesa GALLIUM_DRIVER) once, when
// its screen is created.
struct RunInfo {
  // FixedGL's precision mode (FIXEDGL_PRECISION): exact or fast. The plot
  // and the CSV are keyed on it, one point per scene and mode.
  std::string mode = "exact";
  std::string run;     // equal (same thread count), default, softpipe, or as given
  std::string driver;  // llvmpipe or softpipe
  int osmesa_threads = 1;
  int fixedgl_threads = 1;  // FIXEDGL_THREADS, or the CPU count
};

// From GALLIUM_DRIVER and LP_NUM_THREADS; `run_label` overrides the label.
RunInfo describe_run(const std::string& run_label);

void print_run_header(const RunInfo& run, const std::string& fixedgl, const std::string& osmesa,
                      int frames, int rounds);
void print_table_header();
void print_row(const BenchResult& r);
// Each feature-off scene against its baseline: the time ratios (from
// measure_pair) and whether the images agree where they must.
void print_pairs(const std::vector<BenchResult>& results);

// Appends one row per scene to `path`, writing the header first when the
// file is new or empty. Returns false with a message on failure.
bool append_csv(const std::string& path, const RunInfo& run, int frames,
                const std::vector<BenchResult>& results, std::string* err);
