// Vertex arrays: fetching array elements into the vertex batch, with the
// conversions of the draw module's vertex fetch (the arrays' gallium
// formats: integer colours and normals are UNORM/SNORM, positions plain).
#pragma once

#include "state/context.h"

namespace fgl::tnl {

// Appends vertex `index` of the enabled arrays to ctx.batch; attributes
// without an enabled array take the current values.
void fetch_array_vertex(Context& ctx, uint32_t index);

// Bytes per component of an array type, 0 for an invalid one.
int array_type_size(GLenum type);

}  // namespace fgl::tnl
