// The one table of glGet*v state: each name with its value kind, so the four
// glGet entry points apply GL's conversion rules uniformly (GL 1.x 6.1.2).
#pragma once

#include <GL/gl.h>

#include "state/context.h"

namespace fgl {

enum class GetKind {
  kBoolean,
  kInteger,     // integers and enums
  kFloat,       // converted to integers by rounding
  kNormalized,  // colours, depth values: mapped linearly to integers
};

struct GetValues {
  double v[16];
  int count = 0;
  void push(double x) { v[count++] = x; }
};

struct GetParam {
  GLenum pname;
  GetKind kind;
  void (*read)(const Context&, GetValues&);
};

// Finds the entry for pname (enable capabilities and pixel-store names
// included), filling `out`. Returns false for unknown names.
bool get_state(Context& ctx, GLenum pname, GetKind& kind, GetValues& out);

// The current vertex attributes, which Mesa's glGet reads after
// FLUSH_CURRENT (get_hash_params.py: extra_flush_current).
bool reads_current_attrib(GLenum pname);

}  // namespace fgl
