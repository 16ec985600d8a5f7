// The one table of glEnable/glDisable/glIsEnabled capabilities. glGet*v
// answers every capability from it too.
#pragma once

#include <GL/gl.h>

#include <span>

#include "state/context.h"

namespace fgl {

struct EnableCap {
  GLenum cap;
  const char* name;
  // Where the flag lives; nullptr for capabilities FixedGL accepts and
  // remembers but does not implement yet (see README, "Not yet").
  bool& (*flag)(Context&);
  // Saved by glPushAttrib(GL_ENABLE_BIT). Mesa's attrib.c saves every
  // capability but GL_COLOR_SUM (in neither GL_ENABLE_BIT nor GL_FOG_BIT).
  bool saved = true;
  // For a texture unit's capability, its flag in any unit (GL_ENABLE_BIT
  // saves every unit's); nullptr for the others.
  bool& (*unit_flag)(TextureUnitState&) = nullptr;
};

std::span<const EnableCap> enable_caps();
const EnableCap* find_enable_cap(GLenum cap);

// The flag of `cap` in `ctx` (the pending store for unimplemented ones).
bool& enable_flag(Context& ctx, const EnableCap& cap);

// The client-side array of a glEnableClientState capability (GL_VERTEX_ARRAY
// ...), or nullptr. glEnable, glIsEnabled and glGet accept these too, as in
// Mesa's compatibility profile.
ClientArray* find_client_array(ClientArrayState& arrays, GLenum cap);

}  // namespace fgl
