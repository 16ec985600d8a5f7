// Depth textures (GL 1.4, ARB_depth_texture) in and out. llvmpipe keeps
// them as Z16_UNORM, Z24X8_UNORM or Z32_UNORM (st_format.c); FixedGL keeps
// each texel's depth value in one word of TextureImage::texels, in the bits
// of that format (TextureFormat::depth).
#pragma once

#include "raster/pixels.h"
#include "raster/texture_store.h"
#include "state/context.h"

namespace fgl::raster {

// glTexImage/glTexSubImage of GL_DEPTH_COMPONENT data (type checked): as
// _mesa_texstore_z16/_z24_x8/_z32 store it, or the memcpy Mesa takes when
// the type is the format's own and no transfer applies.
void store_depth_texture_image(const Context& ctx, const TextureFormat& format,
                               const ClientImage& image, const TexelOffset& at, TextureImage& img);

// glCopyTexImage/glCopyTexSubImage of the read framebuffer's depth: the
// blit st_CopyTexSubImage asks for. Texels whose source is outside the
// framebuffer are left as they are.
void copy_depth_texture_image(const Context& ctx, const TextureFormat& format, int src_x,
                              int src_y, int width, int height, const TexelOffset& at,
                              TextureImage& img);

// glGetTexImage(GL_DEPTH_COMPONENT): get_tex_depth, the values unpacked to
// floats (u_format_zs.c) and packed by _mesa_pack_depth_span.
void get_depth_texture_image(const Context& ctx, const TextureImage& img,
                             const PixelStoreState& pack, GLenum type, void* pixels);

}  // namespace fgl::raster
