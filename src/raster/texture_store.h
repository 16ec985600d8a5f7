// Texture images in and out: glTexImage/glTexSubImage store client images
// as Mesa's texstore does for the format llvmpipe chose (texture.h), and
// glCopyTexImage/glCopyTexSubImage store framebuffer pixels; glGetTexImage
// packs them back as glReadPixels packs.
#pragma once

#include "raster/pixels.h"
#include "state/context.h"

namespace fgl::raster {

// Where a region of a texture image starts.
struct TexelOffset {
  int x, y, z;
};

// Stores the client image (format and type already checked; pixels may be
// null: the texels become zero), its depth slices one after the other,
// into `img` at `at`, where it must fit.
void store_texture_image(const Context& ctx, const TextureFormat& format, const ClientImage& image,
                         const TexelOffset& at, TextureImage& img);

// Stores the read buffer's pixels from GL window (src_x, src_y), width by
// height, into slice at.z of `img` at (at.x, at.y). Pixels outside the
// framebuffer read as zero.
void copy_texture_image(const Context& ctx, const TextureFormat& format, int src_x, int src_y,
                        int width, int height, const TexelOffset& at, TextureImage& img);

// GL_GENERATE_MIPMAP after the base level changed (st_generate_mipmap):
// the levels below it down to 1x1 (or GL_TEXTURE_MAX_LEVEL) made as
// util_gen_mipmap makes them, each a linear-filtered blit of the level
// above. False when memory ran out.
bool generate_mipmaps(TextureObject& t);

// Packs the image (every slice) in the colour format and type (checked)
// under the pack state `pack`.
void get_texture_image(const TextureImage& img, const PixelStoreState& pack, GLenum format,
                       GLenum type, void* pixels);

}  // namespace fgl::raster
