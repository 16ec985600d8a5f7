// glPushAttrib/glPopAttrib and the client attribute stack. The context's
// state is grouped as these groups are, so a push copies whole groups.
#pragma once

#include <GL/gl.h>

#include <vector>

#include "state/context.h"

namespace fgl {

// Mesa's MAX_ATTRIB_STACK_DEPTH and MAX_CLIENT_ATTRIB_STACK_DEPTH.
constexpr int kMaxAttribStackDepth = 16;
constexpr int kMaxClientAttribStackDepth = 16;

struct AttribSnapshot {
  GLbitfield mask = 0;
  CurrentState current;
  TransformState transform;
  ViewportState viewport;
  DepthState depth;
  ColorBufferState color_buffer;
  StencilState stencil;
  AccumState accum;
  ScissorState scissor;
  PolygonState polygon;
  LightingState lighting;
  HintState hint;
  LineState line;
  PointState point;
  PixelModeState pixel_mode;
  FogState fog;
  PolygonStippleState polygon_stipple;
  EvalState eval;
  TextureState texture;
  GLuint list_base = 0;
  std::vector<bool> enables;  // GL_ENABLE_BIT: every capability of the table
};

struct ClientAttribSnapshot {
  GLbitfield mask = 0;
  PixelStoreState pack, unpack;
  ClientArrayState arrays;
};

AttribSnapshot save_attribs(Context& ctx, GLbitfield mask);
void restore_attribs(Context& ctx, const AttribSnapshot& s);
ClientAttribSnapshot save_client_attribs(const Context& ctx, GLbitfield mask);
void restore_client_attribs(Context& ctx, const ClientAttribSnapshot& s);

}  // namespace fgl
