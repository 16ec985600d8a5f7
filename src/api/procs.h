// Name -> function lookup for GetProcAddress, built from the entry-point table.
#pragma once

namespace fgl::api {

using Proc = void (*)(void);

// FixedGL's own GL entry point called `name`, or nullptr.
Proc find_gl_proc(const char* name);

}  // namespace fgl::api
