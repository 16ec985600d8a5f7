#include "compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

std::uint32_t depth_value(std::uint32_t word, int depth_bytes) {
  return depth_bytes == 2 ? word & 0xFFFFu : word & 0xFFFFFFu;
}

std::uint32_t stencil_value(std::uint32_t word) { return word >> 24; }

std::string describe_errors(const std::vector<GLenum>& errors) {
  if (errors.empty()) return "none";
  std::string text;
  for (GLenum e : errors) {
    if (!text.empty()) text += ", ";
    switch (e) {
      case GL_INVALID_ENUM: text += "GL_INVALID_ENUM"; break;
      case GL_INVALID_VALUE: text += "GL_INVALID_VALUE"; break;
      case GL_INVALID_OPERATION: text += "GL_INVALID_OPERATION"; break;
      case GL_STACK_OVERFLOW: text += "GL_STACK_OVERFLOW"; break;
      case GL_STACK_UNDERFLOW: text += "GL_STACK_UNDERFLOW"; break;
      case GL_OUT_OF_MEMORY: text += "GL_OUT_OF_MEMORY"; break;
      default: {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%x", e);
        text += hex;
      }
    }
  }
  return text;
}

namespace {

void compare_color(const Frame& a, const Frame& b, Diff& diff) {
  std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  int bpp = a.bytes_per_pixel;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < bpp; ++c)
      worst = std::max(worst, std::abs(a.color[p * bpp + c] - b.color[p * bpp + c]));
    if (worst) ++diff.color_mismatches;
    diff.max_channel_error = std::max(diff.max_channel_error, worst);
  }
}

void compare_depth(const Scene& scene, const Frame& a, const Frame& b, Diff& diff) {
  if (a.depth_bytes != b.depth_bytes) {
    diff.problems.push_back("depth buffer: FixedGL " + std::to_string(a.depth_bytes) +
                            " bytes per value, OSMesa " + std::to_string(b.depth_bytes));
    return;
  }
  bool has_stencil = a.depth_bytes == 4 && scene.stencil_bits > 0;
  for (std::size_t p = 0; p < a.depth.size(); ++p) {
    std::uint32_t da = depth_value(a.depth[p], a.depth_bytes);
    std::uint32_t db = depth_value(b.depth[p], b.depth_bytes);
    if (da != db) {
      ++diff.depth_mismatches;
      diff.max_depth_error = std::max(diff.max_depth_error, da > db ? da - db : db - da);
    }
    if (has_stencil && stencil_value(a.depth[p]) != stencil_value(b.depth[p]))
      ++diff.stencil_mismatches;
  }
}

}  // namespace

Diff compare_frames(const Scene& scene, const Frame& fixedgl, const Frame& osmesa) {
  Diff diff;
  if (!fixedgl.failure.empty()) diff.problems.push_back("FixedGL: " + fixedgl.failure);
  if (!osmesa.failure.empty()) diff.problems.push_back("OSMesa: " + osmesa.failure);
  if (!diff.problems.empty()) return diff;

  compare_color(fixedgl, osmesa, diff);
  compare_depth(scene, fixedgl, osmesa, diff);
  if (fixedgl.errors != osmesa.errors)
    diff.problems.push_back("glGetError: FixedGL " + describe_errors(fixedgl.errors) +
                            ", OSMesa " + describe_errors(osmesa.errors));
  if (fixedgl.osmesa_state != osmesa.osmesa_state)
    diff.problems.push_back("OSMesa queries: FixedGL {" + fixedgl.osmesa_state + "}, OSMesa {" +
                            osmesa.osmesa_state + "}");
  return diff;
}
