#include "gl_dispatch.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdio>

namespace {

// The link map of the object that defines `address`, or nullptr.
const link_map* defining_object(void* address) {
  Dl_info info;
  link_map* map = nullptr;
  if (!dladdr1(address, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP)) return nullptr;
  return map;
}

// Resolves `name` in `handle` into `*slot`. dlsym() also searches the
// library's dependencies, so a symbol the library itself lacks could silently
// come from elsewhere (a system libGL, say); we insist it is defined in the
// library we opened.
template <typename Fn>
bool resolve(void* handle, const link_map* self, const char* name, Fn* slot, std::string* err) {
  void* symbol = dlsym(handle, name);
  if (!symbol) {
    *err = std::string("missing symbol ") + name;
    return false;
  }
  if (defining_object(symbol) != self) {
    *err = std::string("symbol ") + name + " is not defined in the library itself";
    return false;
  }
  *slot = reinterpret_cast<Fn>(symbol);
  return true;
}

}  // namespace

bool GLDispatch::load(const std::string& library_path, std::string* err) {
  path = library_path;
  // RTLD_LOCAL keeps this library's symbols out of the global namespace, so
  // the second library loaded cannot bind to the first one's exports. Never
  // RTLD_GLOBAL or RTLD_DEEPBIND (the latter breaks AddressSanitizer).
  void* handle = dlopen(library_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    *err = "dlopen(" + library_path + ") failed: " + (why ? why : "unknown error");
    return false;
  }
  link_map* self = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &self) != 0 || !self) {
    *err = "dlinfo(" + library_path + ") failed";
    return false;
  }

  bool ok = true;
#define FGL_ENTRY(ret, name, params, args) \
  ok = ok && resolve(handle, self, "gl" #name, &this->name, err);
#include <GL/fixedgl_entrypoints.h>
#undef FGL_ENTRY
#define FGL_OSMESA(name) ok = ok && resolve(handle, self, #name, &this->name, err);
  FGL_OSMESA(OSMesaCreateContextExt)
  FGL_OSMESA(OSMesaMakeCurrent)
  FGL_OSMESA(OSMesaDestroyContext)
  FGL_OSMESA(OSMesaGetDepthBuffer)
  FGL_OSMESA(OSMesaGetColorBuffer)
  FGL_OSMESA(OSMesaPixelStore)
  FGL_OSMESA(OSMesaGetIntegerv)
  FGL_OSMESA(OSMesaGetCurrentContext)
#undef FGL_OSMESA
  if (!ok) *err = library_path + ": " + *err;
  return ok;
}

bool load_reporting(GLDispatch& gl, const std::string& path) {
  std::string err;
  if (gl.load(path, &err)) return true;
  std::fprintf(stderr, "error: %s\n", err.c_str());
  return false;
}

// Mesa's OSMesaDestroyContext never frees the buffer object OSMesaMakeCurrent
// allocated for the context, so a sanitizer build of any program that loads
// Mesa through GLDispatch (the runner, the bench) would fail at exit on the
// reference library's own leaks. Only allocations made inside the system's
// libOSMesa are suppressed; FixedGL's leaks are still reported. (Unused
// unless built with -fsanitize=address.)
extern "C" const char* __lsan_default_suppressions() {
  return "leak:x86_64-linux-gnu/libOSMesa.so\n";
}
