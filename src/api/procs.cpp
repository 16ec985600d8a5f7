#include "api/procs.h"

#include <GL/gl.h>

#include <cstring>

namespace fgl::api {

namespace {

struct NamedProc {
  const char* name;
  Proc proc;
};

#define FGL_ENTRY(ret, name, params, args) {"gl" #name, reinterpret_cast<Proc>(&gl##name)},
const NamedProc kGLProcs[] = {
#include <GL/fixedgl_entrypoints.h>
};
#undef FGL_ENTRY

}  // namespace

Proc find_gl_proc(const char* name) {
  if (!name) return nullptr;
  for (const NamedProc& p : kGLProcs)
    if (std::strcmp(p.name, name) == 0) return p.proc;
  return nullptr;
}

}  // namespace fgl::api
