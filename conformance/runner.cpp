// fixedgl_conformance: renders every scene of the corpus through FixedGL and
// through Mesa's OSMesa in the same process and compares the results bit for
// bit. See --help.
#include "compare.h"
#include "gl_dispatch.h"
#include "images.h"
#include "reference/exact_compare.h"
#include "reference/refgl.h"
#include "render.h"
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#ifndef FIXEDGL_DEFAULT_LIBRARY
#define FIXEDGL_DEFAULT_LIBRARY ""
#endif

namespace {

constexpr const char* kDefaultReference = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
constexpr int kExitFailed = 1;  // some scene failed
constexpr int kExitSetup = 2;   // bad arguments, or a library did not load

struct Options {
  std::string fixedgl = FIXEDGL_DEFAULT_LIBRARY;
  std::string reference = kDefaultReference;
  std::string filter;
  std::string out = "conformance-out";
  bool html = false;
  bool list = false;
  bool exact_reference = false;
  bool stress = false;  // the stress verdict (implies exact_reference)
  int time_frames = 0;  // 0: no timing
};

void print_usage(const char* program) {
  std::printf(
      "usage: %s [options]\n"
      "  --fixedgl PATH    library under test (default: %s)\n"
      "  --reference PATH  reference OSMesa (default: %s)\n"
      "  --filter TEXT     only scenes whose name contains TEXT\n"
      "  --out DIR         where images go (default: conformance-out); written for\n"
      "                    failing scenes, or for all with --html\n"
      "  --html            also write DIR/index.html with every scene's images\n"
      "  --time N          render each scene N more times per library, alternating,\n"
      "                    and report the median ms per frame (ratio: FixedGL/OSMesa)\n"
      "  --exact-reference also render each scene through refgl, the double-precision\n"
      "                    GL reference (conformance/reference), and report FixedGL's\n"
      "                    and OSMesa's errors against the exact image (informational:\n"
      "                    it does not change which scenes pass)\n"
      "  --stress          the stress check (implies --exact-reference): also fail\n"
      "                    when FixedGL is farther from refgl than OSMesa is, in mean\n"
      "                    or maximum error, coverage, or at any pixel where OSMesa is\n"
      "                    sound (a NaN reaching a pixel); prints the stress table\n"
      "                    instead of the exact-reference one (use with --filter stress_)\n"
      "  --list            list the scenes and exit\n",
      program, *FIXEDGL_DEFAULT_LIBRARY ? FIXEDGL_DEFAULT_LIBRARY : "none, give --fixedgl",
      kDefaultReference);
}

// Returns false (after a message) on a bad command line.
bool parse_options(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        return false;
      }
      into = argv[++i];
      return true;
    };
    std::string number;
    if (arg == "--fixedgl") {
      if (!value(o.fixedgl)) return false;
    } else if (arg == "--reference") {
      if (!value(o.reference)) return false;
    } else if (arg == "--filter") {
      if (!value(o.filter)) return false;
    } else if (arg == "--out") {
      if (!value(o.out)) return false;
    } else if (arg == "--time") {
      if (!value(number)) return false;
      o.time_frames = std::atoi(number.c_str());
      if (o.time_frames < 1) {
        std::fprintf(stderr, "--time needs a positive frame count\n");
        return false;
      }
    } else if (arg == "--html") {
      o.html = true;
    } else if (arg == "--list") {
      o.list = true;
    } else if (arg == "--exact-reference") {
      o.exact_reference = true;
    } else if (arg == "--stress") {
      o.stress = o.exact_reference = true;
    } else if (arg == "--help" || arg == "-h") {
      print_usage(argv[0]);
      std::exit(0);
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      return false;
    }
  }
  if (o.fixedgl.empty() && !o.list) {
    std::fprintf(stderr, "no FixedGL library: give --fixedgl PATH\n");
    return false;
  }
  return true;
}

std::vector<Scene> select_scenes(const std::string& filter) {
  std::vector<Scene> selected;
  for (Scene& s : all_scenes())
    if (s.name.find(filter) != std::string::npos) selected.push_back(std::move(s));
  return selected;
}

void list_scenes(const std::vector<Scene>& scenes) {
  for (const Scene& s : scenes)
    std::printf("%-36s %4dx%-4d depth %2d stencil %d format 0x%x%s\n", s.name.c_str(), s.width,
                s.height, s.depth_bits, s.stencil_bits, s.format, s.exact ? "" : " (approximate)");
}

void print_header(bool timing) {
  std::printf("%-36s %8s %7s %8s %9s %8s  %-6s", "scene", "colour", "maxerr", "depth",
              "maxdepth", "stencil", "result");
  if (timing) std::printf(" %10s %10s %7s", "ms FixedGL", "ms OSMesa", "ratio");
  std::printf("\n");
}

// One scene of the --exact-reference report.
struct ExactRow {
  const Scene* scene;
  ExactError fixedgl, osmesa;
  bool identical;  // FixedGL's frame equals OSMesa's (colour and depth)
  long fixedgl_worse;  // pixels where OSMesa is sound and FixedGL is not
};

struct Run {
  const Options& options;
  const GLDispatch& fixedgl;
  const GLDispatch& osmesa;
  std::vector<ReportRow> rows;
  bool out_ready = false;
  const GLDispatch* exact = nullptr;  // refgl, with --exact-reference
  std::vector<ExactRow> exact_rows;
};

// Creates the output directory on first use.
bool prepare_out(Run& run) {
  if (run.out_ready) return true;
  std::error_code ec;
  std::filesystem::create_directories(run.options.out, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", run.options.out.c_str(), ec.message().c_str());
    return false;
  }
  run.out_ready = true;
  return true;
}

void print_row(const ReportRow& row, const Timing& timing, bool timed) {
  const Diff& d = row.diff;
  std::printf(" %8ld %7d %8ld %9u %8ld  %-6s", d.color_mismatches, d.max_channel_error,
              d.depth_mismatches, d.max_depth_error, d.stencil_mismatches,
              !row.passed ? "FAIL" : d.pixels_differ() ? "approx" : "ok");
  if (timed) {
    double ratio = timing.osmesa_ms > 0 ? timing.fixedgl_ms / timing.osmesa_ms : 0.0;
    std::printf(" %10.3f %10.3f %7.2f", timing.fixedgl_ms, timing.osmesa_ms, ratio);
  }
  std::printf("\n");
  for (const std::string& text : d.problems) std::printf("    - %s\n", text.c_str());
  for (const std::string& text : row.notes) std::printf("    note: %s\n", text.c_str());
}

// Writes the scene's images and records in `row` which ones exist.
void write_images(Run& run, ReportRow& row, const Frame& mine, const Frame& reference) {
  std::string err;
  if (!prepare_out(run) ||
      !write_scene_images(run.options.out, *row.scene, mine, reference, &err)) {
    if (!err.empty()) std::fprintf(stderr, "%s\n", err.c_str());
    return;
  }
  row.has_fixedgl = mine.failure.empty();
  row.has_osmesa = reference.failure.empty();
  row.has_depth = mine.depth_bytes != 0 && mine.depth_bytes == reference.depth_bytes;
}

// Renders, compares, optionally times and writes images for one scene, and
// prints its table row. Returns whether it passed.
bool run_scene(Run& run, const Scene& scene) {
  // The name goes out before rendering, so a crash shows which scene it was.
  std::printf("%-36s", scene.name.c_str());
  std::fflush(stdout);

  Frame mine = render_frame(run.fixedgl, scene);
  Frame reference = render_frame(run.osmesa, scene);
  ReportRow row{&scene, false, compare_frames(scene, mine, reference), {}, false, false, false};
  bool timed = run.options.time_frames > 0;
  Timing timing;
  if (timed && row.diff.problems.empty()) {
    timing = time_scene(run.fixedgl, run.osmesa, scene, run.options.time_frames, mine, reference);
    if (!timing.failure.empty()) row.diff.problems.push_back(timing.failure);
    row.notes = timing.notes;
  }
  row.passed = row.diff.problems.empty() && (!scene.exact || !row.diff.pixels_differ());
  print_row(row, timing, timed);
  if (run.options.html || !row.passed || row.diff.pixels_differ())
    write_images(run, row, mine, reference);
  bool passed = row.passed;
  run.rows.push_back(std::move(row));
  if (run.exact) {
    // Rendered after the comparison; refgl shares no state with either library.
    ExactErrors errors = measure_against_refgl(*run.exact, scene, mine, reference);
    ExactRow er{&scene, std::move(errors.fixedgl), std::move(errors.osmesa),
                mine.color == reference.color && mine.depth == reference.depth,
                errors.fixedgl_worse};
    run.exact_rows.push_back(std::move(er));
  }
  return passed;
}

void print_exact_line(const char* scene, const char* library, const ExactError& e,
                      const char* note) {
  if (!e.failure.empty()) {
    std::printf("%-34s %-7s not measured: %s\n", scene, library, e.failure.c_str());
    return;
  }
  char max[64], mean[64];
  std::snprintf(max, sizeof max, "%.2f/%.2f/%.2f/%.2f", e.max[0], e.max[1], e.max[2],
                e.channels > 3 ? e.max[3] : 0.0);
  std::snprintf(mean, sizeof mean, "%.3f/%.3f/%.3f/%.3f", e.mean(0), e.mean(1), e.mean(2),
                e.channels > 3 ? e.mean(3) : 0.0);
  char depth[32] = "-";
  if (e.depth_compared) std::snprintf(depth, sizeof depth, "%.2f", e.max_depth_lsb);
  std::printf("%-34s %-7s %7ld %6ld %6ld %7.2f%% %-19s %-23s %7.2f %8s%s\n", scene, library,
              e.both, e.cover_diff, e.cover_diff_ambiguous,
              e.both ? 100.0 * e.exact_pixels / e.both : 100.0, max, mean, e.interior_max, depth,
              note);
}

// The --exact-reference table: every scene's FixedGL and OSMesa error
// against refgl's exact image, and a summary.
void print_exact_report(const Run& run) {
  std::printf(
      "\nexact reference (refgl, double precision): |library byte - 255 * exact value| per\n"
      "channel R/G/B/A over the pixels both the library and the reference cover (0.50 max,\n"
      "~0.25 mean is a correctly rounded exact image); cover!=: pixels only one of them\n"
      "covers, tie: of those, at near ties of the exact image; exact%%: pixels whose bytes\n"
      "are all a correct rounding of the exact colour (within 0.5); int.max: largest error\n"
      "away from near ties; maxZ: largest depth error away from near ties, in units of\n"
      "the library's depth LSB. Quads count with whichever diagonal split is closer.\n\n");
  std::printf("%-34s %-7s %7s %6s %6s %8s %-19s %-23s %7s %8s\n", "scene", "library", "pixels",
              "cover!=", "tie", "exact%", "max R/G/B/A", "mean R/G/B/A", "int.max", "maxZ");
  ExactError total_f, total_o;
  int identical = 0, fixedgl_closer = 0, osmesa_closer = 0, equal = 0, measured = 0;
  for (const ExactRow& r : run.exact_rows) {
    print_exact_line(r.scene->name.c_str(), "FixedGL", r.fixedgl,
                     r.identical ? "  (= OSMesa)" : "");
    print_exact_line("", "OSMesa", r.osmesa, "");
    if (!r.fixedgl.failure.empty() || !r.osmesa.failure.empty()) continue;
    ++measured;
    total_f.add(r.fixedgl);
    total_o.add(r.osmesa);
    if (r.identical) ++identical;
    // Closer: fewer coverage disagreements, then the smaller mean error.
    double df = r.fixedgl.cover_diff + r.fixedgl.mean_all() * 1e-6;
    double dosm = r.osmesa.cover_diff + r.osmesa.mean_all() * 1e-6;
    if (r.identical || std::fabs(df - dosm) < 1e-12)
      ++equal;
    else if (df < dosm)
      ++fixedgl_closer;
    else
      ++osmesa_closer;
  }
  std::printf("\n");
  print_exact_line("all scenes", "FixedGL", total_f, "");
  print_exact_line("", "OSMesa", total_o, "");
  std::printf(
      "exact reference summary: %d scenes measured; FixedGL identical to OSMesa in %d; "
      "as close as OSMesa in %d, closer in %d, farther in %d; mean error FixedGL %.4f, "
      "OSMesa %.4f; coverage disagreements FixedGL %ld, OSMesa %ld; largest background "
      "(clear colour) error FixedGL %.2f, OSMesa %.2f\n",
      measured, identical, equal, fixedgl_closer, osmesa_closer, total_f.mean_all(),
      total_o.mean_all(), total_f.cover_diff, total_o.cover_diff, total_f.background_max,
      total_o.background_max);
}

// Why FixedGL fails the stress check on one measured scene, or empty. Away
// from the exact image's near ties (where either answer is right) FixedGL
// must be sound wherever OSMesa is and disagree on coverage no more; over the
// pixels no undefined input reached, no farther in mean error and within
// OSMesa's maximum error (or one unit).
std::string stress_failure(const ExactRow& r) {
  const ExactError &f = r.fixedgl, &o = r.osmesa;
  const long f_cover = f.cover_diff - f.cover_diff_ambiguous;
  const long o_cover = o.cover_diff - o.cover_diff_ambiguous;
  char text[160] = "";
  if (r.fixedgl_worse > 0)
    std::snprintf(text, sizeof text, "%ld pixels unsound where OSMesa is sound", r.fixedgl_worse);
  else if (f.defined_mean() > o.defined_mean() + 1e-3)
    std::snprintf(text, sizeof text, "mean error %.4f > OSMesa's %.4f", f.defined_mean(),
                  o.defined_mean());
  else if (f.defined_max > std::max(o.defined_max, 1.0))
    std::snprintf(text, sizeof text, "max error %.2f > OSMesa's %.2f", f.defined_max,
                  o.defined_max);
  else if (f_cover > o_cover)
    std::snprintf(text, sizeof text, "%ld coverage disagreements > OSMesa's %ld", f_cover, o_cover);
  return text;
}

// The --stress table: per scene, FixedGL's and OSMesa's error against refgl
// away from near ties, and the verdict. Returns the number of failures.
int print_stress_report(const Run& run) {
  std::printf(
      "\nstress table: error against refgl (double precision) in 8-bit units per channel,\n"
      "mean and max over the pixels both cover that no undefined input (NaN, Inf, a\n"
      "singular normal matrix, a zero normal) reached; cover!=:\n"
      "coverage disagreements away from near ties (in parentheses: at near ties);\n"
      "unsound: pixels away from near ties off by more than one unit or covered the\n"
      "other way; worse: pixels unsound in FixedGL where OSMesa is sound.\n\n");
  std::printf("%-38s | %8s %7s %12s %7s | %8s %7s %12s %7s | %5s | %s\n", "case", "F mean", "F max",
              "F cover!=", "F unsnd", "O mean", "O max", "O cover!=", "O unsnd", "worse", "verdict");
  auto cols = [](const ExactError& e) {
    char cover[32];
    std::snprintf(cover, sizeof cover, "%ld (%ld)", e.cover_diff - e.cover_diff_ambiguous,
                  e.cover_diff_ambiguous);
    std::printf(" %8.4f %7.2f %12s %7ld |", e.defined_mean(), e.defined_max, cover, e.unsound);
  };
  int failures = 0, measured = 0;
  for (const ExactRow& r : run.exact_rows) {
    std::printf("%-38s |", r.scene->name.c_str());
    if (!r.fixedgl.failure.empty() || !r.osmesa.failure.empty()) {
      const std::string& why = r.fixedgl.failure.empty() ? r.osmesa.failure : r.fixedgl.failure;
      std::printf(" not measured: %s\n", why.c_str());
      continue;
    }
    ++measured;
    cols(r.fixedgl);
    cols(r.osmesa);
    const std::string why = stress_failure(r);
    if (!why.empty()) ++failures;
    std::printf(" %5ld | %s%s\n", r.fixedgl_worse, why.empty() ? "ok" : "FAIL: ", why.c_str());
  }
  std::printf("\nstress check: %d scenes measured against refgl, %d failed\n", measured, failures);
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered, so the table streams under ctest and survives a crash.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  Options options;
  if (!parse_options(argc, argv, options)) {
    print_usage(argv[0]);
    return kExitSetup;
  }
  const std::vector<Scene> scenes = select_scenes(options.filter);
  if (options.list) {
    list_scenes(scenes);
    return 0;
  }

  GLDispatch fixedgl, osmesa;
  bool loaded = load_reporting(fixedgl, options.fixedgl);
  loaded = load_reporting(osmesa, options.reference) && loaded;
  if (!loaded) {
    std::printf("0 passed, %zu failed\n", scenes.size());
    return kExitSetup;
  }
  if (scenes.empty())
    std::fprintf(stderr, "warning: no scene matches '%s'\n", options.filter.c_str());

  std::printf("FixedGL: %s\nOSMesa:  %s\n\n", options.fixedgl.c_str(), options.reference.c_str());
  print_header(options.time_frames > 0);
  Run run{options, fixedgl, osmesa, {}, false, nullptr, {}};
  GLDispatch exact;
  if (options.exact_reference) {
    refgl::fill_dispatch(exact);
    run.exact = &exact;
  }
  int passed = 0, failed = 0;
  for (const Scene& scene : scenes) {
    if (run_scene(run, scene))
      ++passed;
    else
      ++failed;
  }

  if (options.html) {
    std::string err;
    if (!prepare_out(run) || !write_html_report(options.out, run.rows, &err)) {
      if (!err.empty()) std::fprintf(stderr, "%s\n", err.c_str());
    } else {
      std::printf("\nreport: %s/index.html\n", options.out.c_str());
    }
  }
  int stress_failures = 0;
  if (options.stress)
    stress_failures = print_stress_report(run);
  else if (run.exact)
    print_exact_report(run);
  if (failed) {
    std::printf("\nfailed:");
    for (const ReportRow& row : run.rows)
      if (!row.passed) std::printf(" %s", row.scene->name.c_str());
    std::printf("\n");
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  std::fflush(stdout);  // a sanitizer's leak check at exit does not flush stdio
  return failed || stress_failures ? kExitFailed : 0;
}
