// The GLX layer's backend in libfixedgl.so: FixedGL's own OSMesa.
#include "winsys/glx/backend.h"
#include "winsys/osmesa_hooks.h"

namespace fgl::glx::backend {

void observe(OSMesaContext c, bool double_buffered) {
  winsys::OSMesaHooks hooks;
  hooks.double_buffered = double_buffered;
  hooks.after_present = &after_flush;
  hooks.viewport_changed = &glx::viewport_changed;
  winsys::set_osmesa_hooks(c, hooks);
}

void finish() { glFinish(); }

__GLXextFuncPtr override_proc(const char*) { return nullptr; }

}  // namespace fgl::glx::backend
