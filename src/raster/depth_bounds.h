// Coarse depth bounds for rejecting hidden triangles before their shading
// planes and fill. A closed mesh drawn in no particular order sends about
// half of its triangles behind ones already drawn (64% of the bench
// sphere's); every fragment of those fails the depth test, so they change
// nothing, yet each costs a full setup and a fill of depth tests.
//
// For each 8x8 block of the depth buffer an upper bound on the depth it
// holds is kept; a small triangle whose lowest possible fragment depth over
// its box is at or behind the bounds of every block the box touches is
// hidden. Testing pauses, for longer each time, where it hides little.
// The bounds are only ever too high, never too low: within one draw with
// GL_LESS or GL_LEQUAL every depth write lowers the stored value, so a bound
// read earlier in the draw still holds. Each draw starts with every bound
// unknown, so nothing else that writes depth (clears, glDrawPixels, the
// application through OSMesaGetDepthBuffer) needs to know about them.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/setup.h"

namespace fgl::raster {

class DepthBounds {
 public:
  static constexpr int kLargestBox = 24;  // pixels each way, so at most 4x4 blocks
  // A new draw into `fb`: every bound is unknown.
  void begin(const Framebuffer& fb);

  // Whether triangles of `key` may be tested: a 24-bit depth test that can
  // only lower stored depths and whose failing fragments change nothing
  // else (no stencil test, whose zfail operation writes).
  static bool usable(const RasterKey& key, const Framebuffer& fb);

  // True when every pixel of the box of `s` fails the depth test of `key`
  // (which must be usable): then drawing `s` changes nothing.
  // Only small triangles are tested: a large one would read many blocks,
  // and its fill is cheap per pixel anyway.
  bool hides(const RasterKey& key, const Framebuffer& fb, const PrimitiveSetup& s) {
    if (s.x1 - s.x0 >= kLargestBox || s.y1 - s.y0 >= kLargestBox) return false;
    if (paused_ > 0) return --paused_, false;
    return test(key, fb, s);
  }

 private:
  // The bound of block (bx, by), read from the buffer when unknown or old.
  uint32_t bound(const Framebuffer& fb, int bx, int by);
  bool test(const RasterKey& key, const Framebuffer& fb, const PrimitiveSetup& s);

  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<uint32_t> bound_;  // per block: the highest stored z24 when read
  std::vector<uint64_t> read_at_;  // per block: query_ when read; below start_: unknown
  uint64_t query_ = 0;  // queries so far, over every draw
  uint64_t start_ = 0;  // query_ at this draw's start
  // Testing pauses when fewer than kMinHidden of the last kWindow triangles
  // tested were hidden (a surface seen from one side): for kFirstPause
  // triangles, and twice as long after each further such window, up to
  // kLongestPause, so that scenes where it never pays soon stop paying for it.
  static constexpr int kWindow = 256, kMinHidden = 16;
  static constexpr int kFirstPause = 4096, kLongestPause = 1 << 20;
  int window_queries_ = 0, window_hidden_ = 0;
  int paused_ = 0;  // triangles left untested
  int pause_ = kFirstPause;  // the next pause
};

}  // namespace fgl::raster
