// refgl: an independent double-precision OpenGL 1.x reference, written from
// the OpenGL 1.x specification (transforms 2.10-2.11, clipping 2.12, lighting
// 2.13/2.14, polygon rasterization 3.5, depth test 4.1.5), not from FixedGL's
// or Mesa's code. It is the yardstick for --exact-reference: how far FixedGL
// and OSMesa each are from the mathematically exact image.
//
// It fills a GLDispatch, so the runner renders scenes through it exactly as
// through the two libraries, including the OSMesa calls (its fake OSMesa
// writes an RGBA8-style image, correctly rounded, into the user buffer). Next
// to that 8-bit image it keeps the exact colour and depth of every pixel in
// double precision; last_image() returns them for the most recently destroyed
// context.
//
// What is exact (in double precision) and what is a choice:
//  * vertex transforms, lighting (the GL 1.x equations, including separate
//    specular, local viewer, spots, attenuation, two-sided lighting, colour
//    material, GL_NORMALIZE / GL_RESCALE_NORMAL), normals by the inverse of
//    the upper-left 3x3 of the modelview (the spec's permitted M_u form);
//  * clipping is done per pixel in homogeneous coordinates (2D homogeneous
//    rasterization): a pixel centre is covered when it lies in the triangle's
//    projection, the hit point has w > 0, -w <= z <= w, and the centre lies in
//    the viewport; this is the view-volume clip without cutting polygons;
//  * colours are interpolated with the perspective-correct (clip-space)
//    barycentrics of the pixel centre, window z is the exact z of the hit
//    point (which is affine in window x, y as the spec requires);
//  * tie rule: a centre exactly on an edge (within 1e-9 px, so that edges the
//    scene puts on centres are treated as on them despite rounding in the
//    vertex transform) is covered when the edge is a left edge or a
//    horizontal bottom edge, in GL's y-up window coordinates; likewise a hit
//    point within 1e-9 of the near or far plane (NDC z) is on it, inside;
//  * the spec allows any convex combination of the vertex colours inside a
//    polygon with more than three edges: polygons are fanned from their first
//    vertex, quads (GL_QUADS, GL_QUAD_STRIP) are split along a-c, and a
//    second colour image has them split along b-d; the comparison takes,
//    pixel by pixel, whichever of the two is closer. Flat shading takes the
//    provoking vertex of the GL primitive;
//  * depth is compared in double; the depth buffer the fake OSMesa returns
//    holds correctly rounded 16- or 24-bit values of it.
#pragma once

#include "gl_dispatch.h"

#include <cstdint>
#include <string>
#include <vector>

namespace refgl {

// The exact state of one frame. Pixels in rows, row 0 at the bottom.
struct ExactImage {
  int width = 0, height = 0;
  GLenum format = OSMESA_RGBA;
  int depth_bits = 0;                // 0: no depth buffer; 16 or 24
  std::vector<double> color;         // 4 per pixel: RGBA in [0, 1]
  // The same image with every smooth-shaded quad split along its other
  // diagonal (b-d instead of a-c); equal to `color` wherever no quad is seen.
  std::vector<double> color_alt;
  std::vector<double> depth;         // window z in [0, 1] (if depth_bits)
  std::vector<double> depth_alt;     // the same with quads split along b-d
  // What the most recent glClear left in each pixel, before any fragment.
  std::vector<double> clear_color;   // 4 per pixel
  std::vector<double> clear_depth;
  // 1 where a fragment was written (colour or depth) since the last clear.
  std::vector<std::uint8_t> written;
  // 1 where a coverage or depth decision since the last clear was a near tie:
  // the pixel centre within 1/128 px of the edge of a drawn triangle, the hit
  // point within 2^-16 of the triangle's clip-coordinate scale of the near or
  // far plane, a depth comparison closer than 4 units of the depth buffer's
  // precision, a quad whose coverage or depth depends on its split, or a
  // vertex with non-finite input.
  // Implementations that snap vertices or store quantized depth may
  // legitimately decide those pixels the other way.
  std::vector<std::uint8_t> ambiguous;
  // 1 where a triangle with a vertex of non-finite or otherwise undefined
  // input (a singular normal matrix, a zero normal to normalize, a NaN in the
  // lighting equation) reached the pixel: GL leaves its value open (such
  // pixels are also marked ambiguous).
  std::vector<std::uint8_t> undefined;
  // Non-empty when the frame used something refgl does not model (display
  // lists, points and lines, state such as blending): the image is then not
  // the exact one, and names the first such call.
  std::string unsupported;
};

// Fills every member of `gl` (GL and OSMesa entry points) with refgl.
void fill_dispatch(GLDispatch& gl);

// The exact image of the context most recently passed to
// OSMesaDestroyContext (render_frame destroys its context after capturing).
const ExactImage& last_image();

}  // namespace refgl
