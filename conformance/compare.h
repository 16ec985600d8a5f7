// Pixel-by-pixel comparison of two libraries' frames for one scene.
#pragma once

#include "render.h"
#include "scene.h"

#include <cstdint>
#include <string>
#include <vector>

struct Diff {
  // Problems that are not pixel differences: a failed render, different
  // buffer formats, GL errors or OSMesa query answers that disagree.
  std::vector<std::string> problems;
  long color_mismatches = 0;  // pixels with any channel different
  int max_channel_error = 0;  // largest |difference| of one 8-bit channel
  long depth_mismatches = 0;  // pixels whose depth bits differ
  std::uint32_t max_depth_error = 0;
  long stencil_mismatches = 0;  // Z24S8 only: pixels whose top byte differs

  bool pixels_differ() const {
    return color_mismatches || depth_mismatches || stencil_mismatches;
  }
};

// Depth value and stencil of a raw depth word: Z16 uses all 16 bits; Z24S8
// and Z24X8 keep depth in the low 24 bits, and Z24S8 stencil in the top byte
// (Z24X8's top byte is padding and never compared).
std::uint32_t depth_value(std::uint32_t word, int depth_bytes);
std::uint32_t stencil_value(std::uint32_t word);

// Compares `fixedgl` against the reference `osmesa`.
Diff compare_frames(const Scene& scene, const Frame& fixedgl, const Frame& osmesa);

// "GL_INVALID_ENUM, GL_INVALID_VALUE" or "none".
std::string describe_errors(const std::vector<GLenum>& errors);
