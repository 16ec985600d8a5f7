#include "raster/framebuffer.h"

#include <cstddef>

namespace fgl {

void Framebuffer::resize(int w, int h, DepthFormat format, bool with_accum) {
  width = w;
  height = h;
  depth_format = format;
  const size_t n = size_t(w) * size_t(h);
  color.assign(n, 0);
  depth16.clear();
  depth32.clear();
  accum.assign(with_accum ? 4 * n : 0, 0);
  if (format == DepthFormat::kZ16)
    depth16.assign(n, 0);
  else if (format != DepthFormat::kNone)
    depth32.assign(n, 0);
}

int Framebuffer::depth_bits() const {
  switch (depth_format) {
    case DepthFormat::kZ16: return 16;
    case DepthFormat::kZ24X8:
    case DepthFormat::kZ24S8: return 24;
    default: return 0;
  }
}

}  // namespace fgl
