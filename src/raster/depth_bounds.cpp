#include "raster/depth_bounds.h"

#include <algorithm>
#include <cmath>

#include <immintrin.h>

#include "numerics/numerics.h"

namespace fgl::raster {

namespace {

constexpr int kBlockSide = 8;
// A block's bound is read again after this many queries: the draw's own
// writes lower the true maximum, and a fresh bound hides more.
constexpr uint64_t kBoundLifetime = 64;

// The highest z24 of the `w` x `h` pixels from `first`, rows `stride` apart.
uint32_t max_depth_scalar(const uint32_t* first, size_t stride, int w, int h) {
  uint32_t m = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m = std::max(m, first[size_t(y) * stride + size_t(x)] & 0xffffffu);
  return m;
}

FGL_FMA_KERNEL uint32_t max_depth_avx2(const uint32_t* first, size_t stride, int h) {
  const __m256i depth_bits = _mm256_set1_epi32(0xffffff);  // not the stencil byte
  __m256i m = _mm256_setzero_si256();
  for (int y = 0; y < h; ++y) {
    const auto* row_pixels = reinterpret_cast<const __m256i*>(first + size_t(y) * stride);
    const __m256i row = _mm256_loadu_si256(row_pixels);
    m = _mm256_max_epu32(m, _mm256_and_si256(row, depth_bits));
  }
  __m128i q = _mm_max_epu32(_mm256_castsi256_si128(m), _mm256_extracti128_si256(m, 1));
  q = _mm_max_epu32(q, _mm_shuffle_epi32(q, _MM_SHUFFLE(1, 0, 3, 2)));
  q = _mm_max_epu32(q, _mm_shuffle_epi32(q, _MM_SHUFFLE(2, 3, 0, 1)));
  return uint32_t(_mm_cvtsi128_si32(q));
}

// A lower bound on the z24 value of every fragment in the box of `s`, or -1
// when none is known (NaN planes, or depths that may reach 0). The kernels
// evaluate a0 + dadx*px + dady*py in float (fused or not), add the offset,
// clamp to [0, 1] and convert: all monotonic after the evaluation, whose
// error is far below the 2^-20 relative margin taken here. The lowest exact
// value over the box is at a corner.
int64_t lowest_fragment_depth(const PrimitiveSetup& s) {
  const double a0 = s.z.a0, dadx = s.z.dadx, dady = s.z.dady, offset = s.z_offset;
  const double x0 = s.x0, x1 = s.x1, y0 = s.y0, y1 = s.y1;  // all >= 0
  const double lowest =
      a0 + std::min(dadx * x0, dadx * x1) + std::min(dady * y0, dady * y1) + offset;
  const double size =
      std::fabs(a0) + std::fabs(dadx) * x1 + std::fabs(dady) * y1 + std::fabs(offset) + 1.0;
  const double z = lowest - size * 0x1p-20;
  if (!(z > 0.0)) return -1;  // false for NaN too
  return int64_t(std::min(z, 1.0) * 16777215.0) - 1;  // truncated: rounded down
}

}  // namespace

void DepthBounds::begin(const Framebuffer& fb) {
  blocks_x_ = (fb.width + kBlockSide - 1) / kBlockSide;
  blocks_y_ = (fb.height + kBlockSide - 1) / kBlockSide;
  const size_t blocks = size_t(blocks_x_) * size_t(blocks_y_);
  if (bound_.size() != blocks) {
    bound_.assign(blocks, 0);
    read_at_.assign(blocks, 0);
  }
  start_ = ++query_;  // every block was read before this
}

bool DepthBounds::usable(const RasterKey& key, const Framebuffer& fb) {
  return key.depth_test && (key.depth_func == GL_LESS || key.depth_func == GL_LEQUAL) &&
         !key.stencil_test && fb.depth_bits() == 24;
}

uint32_t DepthBounds::bound(const Framebuffer& fb, int bx, int by) {
  const size_t b = size_t(by) * size_t(blocks_x_) + size_t(bx);
  if (read_at_[b] >= start_ && query_ - read_at_[b] < kBoundLifetime) return bound_[b];
  const int x = bx * kBlockSide, y = by * kBlockSide;
  const int w = std::min(kBlockSide, fb.width - x), h = std::min(kBlockSide, fb.height - y);
  const uint32_t* first = &fb.depth32[size_t(y) * size_t(fb.width) + size_t(x)];
  bound_[b] = w == kBlockSide && numerics::cpu_has_fma()
                  ? max_depth_avx2(first, size_t(fb.width), h)
                  : max_depth_scalar(first, size_t(fb.width), w, h);
  read_at_[b] = query_;
  return bound_[b];
}

bool DepthBounds::test(const RasterKey& key, const Framebuffer& fb, const PrimitiveSetup& s) {
  if (window_queries_ == kWindow) {
    const bool pays = window_hidden_ >= kMinHidden;
    window_queries_ = window_hidden_ = 0;
    if (!pays) {
      paused_ = pause_ - 1;  // this triangle is the first left untested
      pause_ = std::min(2 * pause_, kLongestPause);
      return false;
    }
    pause_ = kFirstPause;
  }
  ++query_;
  ++window_queries_;
  const int64_t lowest = lowest_fragment_depth(s);
  if (lowest < 0) return false;
  // GL_LESS fails where fragment >= stored, GL_LEQUAL where fragment > stored.
  const int64_t hidden_from = key.depth_func == GL_LESS ? lowest : lowest - 1;
  const int bx0 = s.x0 / kBlockSide, bx1 = s.x1 / kBlockSide;
  const int by0 = s.y0 / kBlockSide, by1 = s.y1 / kBlockSide;
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      if (int64_t(bound(fb, bx, by)) > hidden_from) return false;
  ++window_hidden_;
  return true;
}

}  // namespace fgl::raster
