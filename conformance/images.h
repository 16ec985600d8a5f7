// Image files and the HTML report: what a human looks at when a scene fails.
#pragma once

#include "compare.h"
#include "render.h"
#include "scene.h"

#include <string>
#include <vector>

// Writes, for whichever frames exist, DIR/<scene>_fixedgl.png and
// DIR/<scene>_osmesa.png (RGB, upright), DIR/<scene>_diff.png (per-channel
// colour differences x32; alpha-only differences grey) and, when the scene
// has a depth buffer, DIR/<scene>_depthdiff.png (depth mismatches yellow,
// brighter for larger errors; stencil mismatches add blue).
// Returns false with a message on the first file that cannot be written.
bool write_scene_images(const std::string& dir, const Scene& scene, const Frame& fixedgl,
                      const Frame& osmesa, std::string* err);

struct ReportRow {
  const Scene* scene;
  bool passed;
  Diff diff;
  std::vector<std::string> notes;
  bool has_fixedgl, has_osmesa, has_depth;  // which images write_scene_images wrote
};

// DIR/index.html: one row per scene with its numbers and the images side by
// side, scaled up with crisp pixels.
bool write_html_report(const std::string& dir, const std::vector<ReportRow>& rows,
                     std::string* err);
