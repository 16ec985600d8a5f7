#include "raster/bitmap.h"

#include <algorithm>
#include <cmath>

#include "numerics/numerics.h"
#include "raster/clear.h"
#include "raster/draw_target.h"
#include "raster/setup.h"
#include "tnl/pipeline.h"

namespace fgl::raster {

namespace {

// The fragment key of the bitmap quad: the current fragment state, a
// constant colour that no vertex stage clamped, no offset, no culling. The
// fragment program is the current one, so unlit GL_COLOR_SUM adds the
// current secondary colour (lit, it adds the quad's unwritten secondary
// varying: nothing; measured).
RasterKey bitmap_key(const Context& ctx, const Vec4& color) {
  RasterKey key = tnl::fragment_key(ctx);
  key.flat = key.constant_color = true;
  for (size_t c = 0; c < 4; ++c) key.constant_rgba[c] = color[c];
  if (!ctx.lighting.lighting) tnl::use_constant_secondary_color(ctx, key);
  return key;
}

// The quad's pixels: (x + i, y + j) where mask[j * stride + i] is set.
void draw_mask(Context& ctx, const RasterKey& key, const DrawTarget& target, int x, int y,
               int width, int height, const uint8_t* mask, size_t stride, float z) {
  const Framebuffer& fb = *target.fb;
  const float window_z = meta_quad_window_z(ctx, z * 2.0f - 1.0f);
  const numerics::DenormalsAreZero daz;
  for (int j = 0; j < height; ++j) {
    const int row = fb.height - 1 - (y + j);  // framebuffer rows run down
    if (row < target.y0 || row >= target.y1) continue;
    const uint8_t* bits = mask + size_t(j) * stride;
    for (int i = 0; i < width;) {
      if (!bits[i]) {
        ++i;
        continue;
      }
      const int start = i;
      while (i < width && bits[i]) ++i;
      fill_run(key, target, row, x + start, x + i - 1, window_z, key.constant_rgba);
    }
  }
}

// accum_bitmap: joins the cache when the bitmap fits beside what it holds
// and has the same colour and (within 1e-6) depth; otherwise the cache is
// drawn and restarts here, the bitmap centred vertically in it.
bool accumulate(Context& ctx, int x, int y, int width, int height, const uint8_t* mask) {
  BitmapCache& c = ctx.bitmap_cache;
  if (width > BitmapCache::kWidth || height > BitmapCache::kHeight) return false;
  const float z = ctx.current.raster_pos[2];
  const Vec4& color = ctx.current.raster_color;
  // st_Bitmap validates before accum_bitmap, so a cache this bitmap does
  // not fit is drawn with the state of now.
  c.target = draw_target(ctx);
  if (!c.empty) {
    c.key = bitmap_key(ctx, c.color);
    const int px = x - c.x, py = y - c.y;
    if (px < 0 || px + width > BitmapCache::kWidth || py < 0 ||
        py + height > BitmapCache::kHeight || color != c.color ||
        std::fabs(z - c.z) > 1e-06)
      flush_bitmap_cache(ctx);
  }
  if (c.empty) {
    c.empty = false;
    c.x = x;
    c.y = y - (BitmapCache::kHeight - height) / 2;
    c.z = z;
    c.color = color;
    c.mask.fill(0);
  }
  // Until the next glBitmap, this validation is the state the cache is
  // drawn with.
  c.key = bitmap_key(ctx, c.color);
  const int px = x - c.x, py = y - c.y;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      c.mask[size_t(py + j) * BitmapCache::kWidth + size_t(px + i)] |= mask[size_t(j * width + i)];
  return true;
}

}  // namespace

size_t bitmap_row_stride(const PixelStoreState& unpack, int width) {
  const int pixels = unpack.row_length > 0 ? unpack.row_length : width;
  size_t bytes = size_t(pixels + 7) / 8;
  const size_t align = size_t(unpack.alignment);
  if (bytes % align) bytes += align - bytes % align;
  return bytes;
}

bool bitmap_bit(const PixelStoreState& unpack, int width, const GLubyte* bitmap, int i, int j) {
  const size_t stride = bitmap_row_stride(unpack, width);
  const int bit = (unpack.skip_pixels & 7) + i;
  const GLubyte* row = bitmap + size_t(unpack.skip_rows + j) * stride +
                       size_t(unpack.skip_pixels / 8) + size_t(bit / 8);
  const int shift = unpack.lsb_first ? bit & 7 : 7 - (bit & 7);
  return (*row >> shift) & 1u;
}

std::vector<uint8_t> unpack_bitmap(const PixelStoreState& unpack, int width, int height,
                                   const GLubyte* bitmap) {
  std::vector<uint8_t> mask(size_t(width) * size_t(height), 0);
  if (!bitmap) return mask;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      mask[size_t(j * width + i)] = bitmap_bit(unpack, width, bitmap, i, j);
  return mask;
}

void pack_bitmap(const PixelStoreState& pack, int width, int height, const uint8_t* mask,
                 GLubyte* bitmap) {
  const size_t stride = bitmap_row_stride(pack, width);
  GLubyte* first = bitmap + size_t(pack.skip_rows) * stride + size_t(pack.skip_pixels / 8);
  const int first_bit = pack.skip_pixels & 7;
  for (int j = 0; j < height; ++j) {
    GLubyte* row = first + size_t(j) * stride;
    for (int i = 0; i < width; ++i) {
      const int bit = first_bit + i;
      const GLubyte m = GLubyte(1u << (pack.lsb_first ? bit & 7 : 7 - (bit & 7)));
      if (mask[size_t(j * width + i)])
        row[bit / 8] |= m;
      else
        row[bit / 8] &= GLubyte(~m);
    }
  }
}

void draw_bitmap(Context& ctx, int x, int y, int width, int height, const uint8_t* mask,
                 bool from_list) {
  if (!ctx.draw_buffer) return;
  ctx.validate();
  if (from_list) flush_bitmap_cache(ctx);
  if (!from_list && accumulate(ctx, x, y, width, height, mask)) return;
  // Drawn at once, ahead of whatever the cache still holds.
  const DrawTarget target = draw_target(ctx);
  draw_mask(ctx, bitmap_key(ctx, ctx.current.raster_color), target, x, y, width, height, mask,
            size_t(width), ctx.current.raster_pos[2]);
}

void flush_bitmap_cache(Context& ctx) {
  BitmapCache& c = ctx.bitmap_cache;
  if (c.empty) return;
  c.empty = true;
  if (!c.target.fb || c.target.fb != ctx.draw_buffer) return;
  // The drawable may have been resized since: stay inside it.
  DrawTarget target = c.target;
  target.x1 = std::min(target.x1, target.fb->width);
  target.y1 = std::min(target.y1, target.fb->height);
  draw_mask(ctx, c.key, target, c.x, c.y, BitmapCache::kWidth, BitmapCache::kHeight,
            c.mask.data(), BitmapCache::kWidth, c.z);
}

}  // namespace fgl::raster
