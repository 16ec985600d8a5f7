// Tile binning for fill-bound draws. A framebuffer of 1024x1024 RGBA8 and
// Z24S8 is 8 MB: drawing large overlapping triangles one after another
// streams it through the cache once per triangle. A TriangleBin keeps the
// set-up triangles of one draw instead and shades them tile by tile, so a
// tile's colour and depth stay in the cache while every triangle over it is
// drawn. Each pixel still sees the triangles in submission order, so the
// result is the same as drawing them one at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/depth_bounds.h"
#include "raster/setup.h"

namespace fgl::raster {

// The bin's buffers, kept by the context from draw to draw.
struct BinStorage {
  std::vector<PrimitiveSetup> triangles;  // each tile draws its own cut copy
  std::vector<std::vector<uint32_t>> tiles;  // per tile, indices into triangles
  DepthBounds depth_bounds;  // for the triangles drawn at once
};

class TriangleBin {
 public:
  // One bin per draw: the depth bounds start over with it.
  TriangleBin(BinStorage& storage, const DrawTarget& target) : storage_(storage), target_(target) {
    if (target.fb) storage.depth_bounds.begin(*target.fb);
  }
  TriangleBin(const TriangleBin&) = delete;
  TriangleBin& operator=(const TriangleBin&) = delete;
  ~TriangleBin() { flush(); }

  // Sets the triangle up and draws it now, or bins it: once a large one has
  // arrived, every later one of the same key goes to the bin too, to keep
  // the order. `key` must outlive the bin's next flush.
  void triangle(const RasterKey& key, const RasterVertex& v0, const RasterVertex& v1,
                const RasterVertex& v2);

  // Draws what is binned; before anything else draws into the target.
  void flush();

 private:
  void add(const PrimitiveSetup& s);
  // The fill kernel of `key`, picked once for each key the bin sees.
  FillFn kernel(const RasterKey& key);

  BinStorage& storage_;
  const DrawTarget& target_;
  const RasterKey* key_ = nullptr;  // the binned triangles' key, nullptr when empty
  const RasterKey* kernel_key_ = nullptr;
  FillFn kernel_ = nullptr;  // kernel_key_'s
  bool bounds_usable_ = false;  // DepthBounds::usable for kernel_key_
  int tiles_x_ = 0, tiles_y_ = 0;
};

}  // namespace fgl::raster
