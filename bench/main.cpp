// fixedgl_bench: renders the bench scenes through FixedGL and Mesa's OSMesa
// in one process, alternating, and reports per scene the median ms per frame
// of each, the speed-up (OSMesa time / FixedGL time) and how many pixels
// differ. See --help; scripts/bench runs it once per OSMesa configuration.
#include "bench_scenes.h"
#include "images.h"
#include "measure.h"
#include "reference/refgl.h"
#include "report.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#ifndef FIXEDGL_DEFAULT_LIBRARY
#define FIXEDGL_DEFAULT_LIBRARY ""
#endif

namespace {

constexpr int kExitFailed = 1;  // a scene could not be rendered or timed
constexpr int kExitSetup = 2;   // bad arguments, or a library did not load

struct Options {
  std::string fixedgl = FIXEDGL_DEFAULT_LIBRARY;
  std::string reference = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
  std::string filter, csv, run_label, images;
  int frames = 10;
  int rounds = 3;
  bool exact_reference = false;
  bool list = false;
};

void print_usage(const char* program) {
  std::printf(
      "usage: %s [options]\n"
      "  --frames N        timed frames per library and scene (default 10)\n"
      "  --rounds N        split them into N rounds over all the scenes (default 3)\n"
      "  --filter TEXT     only scenes whose name contains TEXT (=NAME: just that one)\n"
      "  --csv PATH        append one row per scene to PATH (header when new)\n"
      "  --images DIR      write each scene's FixedGL and OSMesa frames (and diffs) as PNG\n"
      "  --exact-reference also measure both libraries' error against refgl, the\n"
      "                    double-precision reference (mean |byte - 255*exact|)\n"
      "  --run LABEL       the run's label in the CSV (default: from GALLIUM_DRIVER\n"
      "                    and LP_NUM_THREADS: equal, default, softpipe)\n"
      "  --fixedgl PATH    library under test (default: %s)\n"
      "  --reference PATH  Mesa's OSMesa (default: %s)\n"
      "  --list            list the scenes and exit\n"
      "llvmpipe reads LP_NUM_THREADS once per process: set it in the environment.\n",
      program, FIXEDGL_DEFAULT_LIBRARY, Options().reference.c_str());
}

bool parse_options(int argc, char** argv, Options& o) {
  const std::pair<const char*, std::string*> text_options[] = {
      {"--fixedgl", &o.fixedgl}, {"--reference", &o.reference}, {"--filter", &o.filter},
      {"--csv", &o.csv},         {"--run", &o.run_label},        {"--images", &o.images}};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    bool known = false;
    for (const auto& [name, target] : text_options) {
      if (arg != name) continue;
      if (!has_value) return false;
      *target = argv[++i];
      known = true;
    }
    if (known) continue;
    if (arg == "--frames" && has_value) {
      o.frames = std::atoi(argv[++i]);
      if (o.frames < 1) return false;
    } else if (arg == "--rounds" && has_value) {
      o.rounds = std::atoi(argv[++i]);
      if (o.rounds < 1) return false;
    } else if (arg == "--exact-reference") {
      o.exact_reference = true;
    } else if (arg == "--list") {
      o.list = true;
    } else if (arg == "--help" || arg == "-h") {
      print_usage(argv[0]);
      std::exit(0);
    } else {
      std::fprintf(stderr, "bad argument %s\n", arg.c_str());
      return false;
    }
  }
  return true;
}

std::vector<BenchScene> select_scenes(const std::string& filter) {
  std::vector<BenchScene> selected;
  const bool exact = !filter.empty() && filter[0] == '=';
  for (BenchScene& s : bench_scenes())
    if (exact ? s.scene.name == filter.substr(1) : s.scene.name.find(filter) != std::string::npos)
      selected.push_back(std::move(s));
  return selected;
}

// The fresh-context frames as PNGs (images.h), for looking at a scene.
void write_images(const std::string& dir, const BenchResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::string err;
  if (ec || !write_scene_images(dir, r.bench->scene, r.fixedgl_frame, r.osmesa_frame, &err))
    std::fprintf(stderr, "cannot write images to %s: %s\n", dir.c_str(),
                 ec ? ec.message().c_str() : err.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  Options options;
  if (!parse_options(argc, argv, options)) {
    print_usage(argv[0]);
    return kExitSetup;
  }
  // Kept alive for the whole run: results point into it.
  const std::vector<BenchScene> scenes = select_scenes(options.filter);
  if (options.list) {
    for (const BenchScene& s : scenes)
      std::printf("%-26s %4dx%-4d %s\n", s.scene.name.c_str(), s.scene.width, s.scene.height,
                  s.what.c_str());
    return 0;
  }
  GLDispatch fixedgl, osmesa, exact;
  bool loaded = load_reporting(fixedgl, options.fixedgl);
  if (!load_reporting(osmesa, options.reference) || !loaded) return kExitSetup;
  if (options.exact_reference) refgl::fill_dispatch(exact);
  const Libraries libs{fixedgl, osmesa, options.exact_reference ? &exact : nullptr};

  const RunInfo run = describe_run(options.run_label);
  print_run_header(run, options.fixedgl, options.reference, options.frames, options.rounds);
  std::vector<BenchResult> results;
  for (const BenchScene& s : scenes) results.push_back(check_scene(libs, s));
  time_scenes(libs, results, options.frames, options.rounds);
  print_table_header();
  bool failed = false;
  for (const BenchResult& r : results) {
    print_row(r);
    if (!options.images.empty()) write_images(options.images, r);
    failed = failed || r.failed();
  }
  for (BenchResult& r : results)
    if (const BenchResult* base = baseline_of(results, r))
      measure_pair(libs, r, *base, options.frames);
  print_pairs(results);
  std::string err;
  if (!options.csv.empty() && !append_csv(options.csv, run, options.frames, results, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return kExitSetup;
  }
  return failed ? kExitFailed : 0;
}
