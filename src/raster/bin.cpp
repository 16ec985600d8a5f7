#include "raster/bin.h"

#include <algorithm>
#include <atomic>

#include "raster/workers.h"

namespace fgl::raster {

namespace {

// llvmpipe's tile size: 64x64 RGBA8 and 32-bit depth are 32 KB.
constexpr int kTileSize = 64;
// Triangles with a smaller box are drawn at once while the bin is empty,
// on the calling thread: small ones gain nothing from the cache, and most
// draws of small triangles never start binning. (Binning them all for the
// worker threads measured no faster here: their setups cost what the
// parallel fill saved.)
constexpr int64_t kBinnedMinArea = 2 * kTileSize * kTileSize;
// Triangles kept before the bin draws them (about 1 MB of setups).
constexpr size_t kBinCapacity = 4096;

}  // namespace

void TriangleBin::triangle(const RasterKey& key, const RasterVertex& v0, const RasterVertex& v1,
                           const RasterVertex& v2) {
  if (key_ && key_ != &key) flush();
  PrimitiveSetup s;
  // Only triangles drawn at once are tested: binned ones are drawn later,
  // after the depths their test would read.
  const FillFn fill = kernel(key);
  DepthBounds* bounds = !key_ && bounds_usable_ ? &storage_.depth_bounds : nullptr;
  if (!prepare_triangle(key, target_, v0, v1, v2, s, bounds)) return;
  if (!key_) {
    const int64_t area = int64_t(s.x1 - s.x0 + 1) * int64_t(s.y1 - s.y0 + 1);
    if (area < kBinnedMinArea) return fill(key, target_, s);
    key_ = &key;
    tiles_x_ = (target_.fb->width + kTileSize - 1) / kTileSize;
    tiles_y_ = (target_.fb->height + kTileSize - 1) / kTileSize;
    if (storage_.tiles.size() < size_t(tiles_x_) * size_t(tiles_y_))
      storage_.tiles.resize(size_t(tiles_x_) * size_t(tiles_y_));
  }
  add(s);
  if (storage_.triangles.size() >= kBinCapacity) flush();
}

void TriangleBin::add(const PrimitiveSetup& s) {
  const auto index = uint32_t(storage_.triangles.size());
  storage_.triangles.push_back(s);
  for (int ty = s.y0 / kTileSize; ty <= s.y1 / kTileSize; ++ty)
    for (int tx = s.x0 / kTileSize; tx <= s.x1 / kTileSize; ++tx)
      storage_.tiles[size_t(ty) * size_t(tiles_x_) + size_t(tx)].push_back(index);
}

FillFn TriangleBin::kernel(const RasterKey& key) {
  if (&key != kernel_key_) {
    kernel_ = fill_kernel(key, target_);
    kernel_key_ = &key;
    bounds_usable_ = DepthBounds::usable(key, *target_.fb);
  }
  return kernel_;
}

void TriangleBin::flush() {
  if (!key_) return;
  const FillFn fill = kernel(*key_);
  draw_colors(target_);  // makes a separate front buffer now, not in a tile job
  std::atomic<uint64_t> samples_passed{0};
  // One job per tile: its own copy of each setup (cut to the tile) and its
  // own occlusion count, so tiles share nothing but the bin they read.
  auto shade_tile = [&](int t) {
    std::vector<uint32_t>& list = storage_.tiles[size_t(t)];
    if (list.empty()) return;
    uint64_t passed = 0;
    DrawTarget target = target_;
    if (target.samples_passed) target.samples_passed = &passed;
    const int x0 = (t % tiles_x_) * kTileSize, y0 = (t / tiles_x_) * kTileSize;
    for (uint32_t i : list) {
      PrimitiveSetup s = storage_.triangles[i];
      if (cut_to_box(s, x0, y0, x0 + kTileSize - 1, y0 + kTileSize - 1)) fill(*key_, target, s);
    }
    list.clear();
    if (passed) samples_passed.fetch_add(passed, std::memory_order_relaxed);
  };
  run_parallel(tiles_x_ * tiles_y_, shade_tile);
  if (target_.samples_passed) *target_.samples_passed += samples_passed.load();
  storage_.triangles.clear();
  key_ = nullptr;
}

}  // namespace fgl::raster
