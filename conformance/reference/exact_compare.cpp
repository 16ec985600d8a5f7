#include "reference/exact_compare.h"

#include "compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

// The RGBA bytes of pixel p of a frame in the scene's format (alpha 255 for
// OSMESA_RGB, which has none).
void rgba_of(const Frame& f, GLenum format, std::size_t p, std::uint8_t out[4]) {
  const std::uint8_t* s = &f.color[p * f.bytes_per_pixel];
  switch (format) {
    case OSMESA_BGRA: out[0] = s[2]; out[1] = s[1]; out[2] = s[0]; out[3] = s[3]; break;
    case OSMESA_ARGB: out[0] = s[1]; out[1] = s[2]; out[2] = s[3]; out[3] = s[0]; break;
    case OSMESA_RGB: out[0] = s[0]; out[1] = s[1]; out[2] = s[2]; out[3] = 255; break;
    default: out[0] = s[0]; out[1] = s[1]; out[2] = s[2]; out[3] = s[3]; break;
  }
}

}  // namespace

double ExactError::mean_all() const {
  double s = 0;
  for (int c = 0; c < channels; ++c) s += mean(c);
  return s / channels;
}

double ExactError::max_all() const {
  double m = 0;
  for (int c = 0; c < channels; ++c) m = std::max(m, max[c]);
  return m;
}

void ExactError::add(const ExactError& o) {
  if (!o.failure.empty()) return;
  both += o.both;
  cover_diff += o.cover_diff;
  cover_diff_ambiguous += o.cover_diff_ambiguous;
  for (int c = 0; c < 4; ++c) {
    if (c < o.channels) max[c] = std::max(max[c], o.max[c]);
    sum[c] += c < o.channels ? o.sum[c] : 0.0;
  }
  exact_pixels += o.exact_pixels;
  interior += o.interior;
  interior_sum += o.interior_sum;
  defined += o.defined;
  defined_sum += o.defined_sum;
  defined_max = std::max(defined_max, o.defined_max);
  unsound += o.unsound;
  interior_max = std::max(interior_max, o.interior_max);
  background_max = std::max(background_max, o.background_max);
  if (o.depth_compared) {
    depth_compared = true;
    max_depth_lsb = std::max(max_depth_lsb, o.max_depth_lsb);
  }
}

namespace {

// What one library's pixel is against the exact image.
struct PixelJudgement {
  bool ref_covered = false, lib_covered = false;
  bool ambiguous = false;  // a near tie or undefined input: either answer is right
  bool undefined = false;  // undefined input reached the pixel: any value is right
  double err[4] = {0, 0, 0, 0};  // per channel, against the closer quad split
  double largest = 0;
  bool use_alt = false;
  double bg_err = 0;  // neither covers: the clear colour's conversion error
  double depth_err = 0;  // in LSBs, when both cover and depth is compared
};

struct Judge {
  const Scene& scene;
  const Frame& frame;
  const refgl::ExactImage& exact;
  int channels;
  bool depth;
  double depth_max;

  Judge(const Scene& s, const Frame& f, const refgl::ExactImage& e)
      : scene(s), frame(f), exact(e), channels(s.format == OSMESA_RGB ? 3 : 4) {
    const int depth_bits = f.depth_bytes == 2 ? 16 : f.depth_bytes == 4 ? 24 : 0;
    depth = depth_bits && e.depth_bits && f.depth.size() == e.depth.size();
    depth_max = depth ? std::ldexp(1.0, depth_bits) - 1.0 : 0.0;
  }

  PixelJudgement operator()(std::size_t p) const {
    PixelJudgement j;
    std::uint8_t lib[4];
    rgba_of(frame, scene.format, p, lib);
    const double* ref = &exact.color[4 * p];
    const double* bg = &exact.clear_color[4 * p];
    double lib_from_bg = 0, ref_from_bg = 0;  // largest channel distance, in units
    for (int c = 0; c < channels; ++c) {
      lib_from_bg = std::max(lib_from_bg, std::fabs(lib[c] - 255.0 * bg[c]));
      ref_from_bg = std::max(ref_from_bg, 255.0 * std::fabs(ref[c] - bg[c]));
    }
    double lib_z = 0, lib_z_from_bg = 0, ref_z_from_bg = 0;
    if (depth) {
      lib_z = depth_value(frame.depth[p], frame.depth_bytes);
      lib_z_from_bg = std::fabs(lib_z - exact.clear_depth[p] * depth_max);
      ref_z_from_bg = std::fabs(exact.depth[p] - exact.clear_depth[p]) * depth_max;
    }
    j.ambiguous = exact.ambiguous[p] != 0;
    j.undefined = exact.undefined[p] != 0;
    j.ref_covered = exact.written[p] != 0;
    j.lib_covered = lib_from_bg > 1.0 || lib_z_from_bg > 1.0;
    if (j.ref_covered && ref_from_bg < 1.5 && ref_z_from_bg < 1.5) j.lib_covered = true;
    if (j.lib_covered != j.ref_covered) return j;
    if (!j.lib_covered) {
      for (int c = 0; c < channels; ++c)
        j.bg_err = std::max(j.bg_err, std::fabs(lib[c] - 255.0 * bg[c]));
      return j;
    }
    // Of the two quad splits, the one closer to the library here.
    const double* alt = &exact.color_alt[4 * p];
    double err_main[4] = {0, 0, 0, 0}, err_alt[4] = {0, 0, 0, 0};
    double max_main = 0, max_alt = 0;
    for (int c = 0; c < channels; ++c) {
      err_main[c] = std::fabs(lib[c] - 255.0 * std::clamp(ref[c], 0.0, 1.0));
      err_alt[c] = std::fabs(lib[c] - 255.0 * std::clamp(alt[c], 0.0, 1.0));
      max_main = std::max(max_main, err_main[c]);
      max_alt = std::max(max_alt, err_alt[c]);
    }
    j.use_alt = max_alt < max_main;
    for (int c = 0; c < channels; ++c) j.err[c] = j.use_alt ? err_alt[c] : err_main[c];
    j.largest = std::min(max_main, max_alt);
    if (depth)
      j.depth_err = std::min(std::fabs(lib_z - std::clamp(exact.depth[p], 0.0, 1.0) * depth_max),
                             std::fabs(lib_z - std::clamp(exact.depth_alt[p], 0.0, 1.0) * depth_max));
    return j;
  }
};

// A library's pixel is sound where the reference is defined when it makes
// the reference's coverage decision and its colour is within one unit of
// the exact one.
constexpr double kSoundError = 1.0;
bool sound(const PixelJudgement& j) {
  return j.lib_covered == j.ref_covered && j.largest <= kSoundError;
}

}  // namespace

ExactError measure_exact_error(const Scene& scene, const Frame& frame,
                               const refgl::ExactImage& exact, const char* library) {
  ExactError e;
  if (!frame.failure.empty()) {
    e.failure = frame.failure;
    return e;
  }
  if (frame.width != exact.width || frame.height != exact.height || frame.color.empty() ||
      exact.color.size() != 4u * exact.width * exact.height) {
    e.failure = "the exact image does not match the frame";
    return e;
  }
  const Judge judge(scene, frame, exact);
  e.channels = judge.channels;
  e.depth_compared = judge.depth;

  const char* debug_env = std::getenv("REFGL_DEBUG_PIXELS");
  const int debug = debug_env ? std::atoi(debug_env) : 0;
  struct Worst {
    double err;
    std::size_t p;
    const char* what;
    bool alt;  // measured against the other quad split
  };
  std::vector<Worst> worst;

  std::size_t pixels = static_cast<std::size_t>(frame.width) * frame.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    const PixelJudgement j = judge(p);
    if (j.lib_covered != j.ref_covered) {
      ++e.cover_diff;
      if (j.ambiguous) ++e.cover_diff_ambiguous;
      else ++e.unsound;
      if (debug) worst.push_back({1e9, p, j.lib_covered ? "only the library covers" : "only the reference covers", false});
      continue;
    }
    if (!j.lib_covered) {
      e.background_max = std::max(e.background_max, j.bg_err);
      continue;
    }
    ++e.both;
    bool all_exact = true;
    for (int c = 0; c < e.channels; ++c) {
      e.max[c] = std::max(e.max[c], j.err[c]);
      e.sum[c] += j.err[c];
      // Correctly rounded, a tie either way (1e-4: a float input such as 0.1f
      // lands within 1e-5 of a tie the scene meant).
      all_exact &= j.err[c] <= 0.5 + 1e-4;
    }
    if (all_exact) ++e.exact_pixels;
    if (!j.undefined) {
      ++e.defined;
      e.defined_max = std::max(e.defined_max, j.largest);
      for (int c = 0; c < e.channels; ++c) e.defined_sum += j.err[c];
    }
    if (!j.ambiguous) {
      ++e.interior;
      e.interior_max = std::max(e.interior_max, j.largest);
      for (int c = 0; c < e.channels; ++c) e.interior_sum += j.err[c];
      if (!sound(j)) ++e.unsound;
      if (judge.depth) e.max_depth_lsb = std::max(e.max_depth_lsb, j.depth_err);
    }
    if (debug && j.largest > 0.5) worst.push_back({j.largest, p, "colour", j.use_alt});
  }
  if (debug) {
    std::sort(worst.begin(), worst.end(), [](const Worst& a, const Worst& b) { return a.err > b.err; });
    if (worst.size() > static_cast<std::size_t>(debug)) worst.resize(debug);
    for (const Worst& w : worst) {
      std::uint8_t lib[4];
      rgba_of(frame, scene.format, w.p, lib);
      const double* ref = &(w.alt ? exact.color_alt : exact.color)[4 * w.p];
      std::fprintf(stderr,
                   "%s %s (%zu, %zu) %s: library %d %d %d %d, exact %.2f %.2f %.2f %.2f%s\n",
                   scene.name.c_str(), library, w.p % frame.width, w.p / frame.width, w.what,
                   lib[0], lib[1], lib[2], lib[3], 255 * ref[0], 255 * ref[1], 255 * ref[2],
                   255 * ref[3], exact.ambiguous[w.p] ? " (near tie)" : "");
    }
  }
  return e;
}

long count_worse_pixels(const Scene& scene, const Frame& fixedgl, const Frame& osmesa,
                        const refgl::ExactImage& exact) {
  const Judge f(scene, fixedgl, exact), o(scene, osmesa, exact);
  long worse = 0;
  const std::size_t pixels = static_cast<std::size_t>(exact.width) * exact.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    if (exact.ambiguous[p]) continue;
    if (sound(o(p)) && !sound(f(p))) ++worse;
  }
  return worse;
}

ExactErrors measure_against_refgl(const GLDispatch& refgl, const Scene& scene,
                                  const Frame& fixedgl, const Frame& osmesa) {
  ExactErrors e;
  // render_frame destroys its context, and refgl keeps that context's image.
  const Frame exact_frame = render_frame(refgl, scene);
  const refgl::ExactImage& exact = refgl::last_image();
  if (!exact_frame.failure.empty()) {
    e.fixedgl.failure = e.osmesa.failure = "refgl: " + exact_frame.failure;
  } else if (!exact.unsupported.empty()) {
    e.fixedgl.failure = e.osmesa.failure = "refgl does not model " + exact.unsupported;
  } else {
    e.fixedgl = measure_exact_error(scene, fixedgl, exact, "FixedGL");
    e.osmesa = measure_exact_error(scene, osmesa, exact, "OSMesa");
    if (e.fixedgl.failure.empty() && e.osmesa.failure.empty())
      e.fixedgl_worse = count_worse_pixels(scene, fixedgl, osmesa, exact);
  }
  return e;
}
