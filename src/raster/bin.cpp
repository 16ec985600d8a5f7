#include "raster/bin.h"

#include <algorithm>

namespace fgl::raster {

namespace {

// llvmpipe's tile size: 64x64 RGBA8 and 32-bit depth are 32 KB.
constexpr int kTileSize = 64;
// Triangles with a smaller box are drawn at once while the bin is empty:
// small ones gain nothing from it, and most draws of small triangles never
// start binning.
constexpr int64_t kBinnedMinArea = 2 * kTileSize * kTileSize;
// Triangles kept before the bin draws them (about 250 KB of setups).
constexpr size_t kBinCapacity = 1024;

}  // namespace

void TriangleBin::triangle(const RasterKey& key, const RasterVertex& v0, const RasterVertex& v1,
                           const RasterVertex& v2) {
  if (key_ && key_ != &key) flush();
  PrimitiveSetup s;
  if (!prepare_triangle(key, target_, v0, v1, v2, s)) return;
  if (!key_) {
    const int64_t area = int64_t(s.x1 - s.x0 + 1) * int64_t(s.y1 - s.y0 + 1);
    if (area < kBinnedMinArea) return fill_primitive(key, target_, s);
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
  storage_.triangles.push_back({s, s.x0, s.y0, s.x1, s.y1});
  for (int ty = s.y0 / kTileSize; ty <= s.y1 / kTileSize; ++ty)
    for (int tx = s.x0 / kTileSize; tx <= s.x1 / kTileSize; ++tx)
      storage_.tiles[size_t(ty) * size_t(tiles_x_) + size_t(tx)].push_back(index);
}

void TriangleBin::flush() {
  if (!key_) return;
  const FillFn fill = fill_kernel(*key_, target_);
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      std::vector<uint32_t>& list = storage_.tiles[size_t(ty) * size_t(tiles_x_) + size_t(tx)];
      const int x0 = tx * kTileSize, y0 = ty * kTileSize;
      for (uint32_t i : list) {
        BinStorage::Binned& b = storage_.triangles[i];
        b.setup.x0 = std::max(b.x0, x0);
        b.setup.x1 = std::min(b.x1, x0 + kTileSize - 1);
        b.setup.y0 = std::max(b.y0, y0);
        b.setup.y1 = std::min(b.y1, y0 + kTileSize - 1);
        fill(*key_, target_, b.setup);
      }
      list.clear();
    }
  }
  storage_.triangles.clear();
  key_ = nullptr;
}

}  // namespace fgl::raster
