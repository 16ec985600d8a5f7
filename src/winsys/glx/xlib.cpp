#include "winsys/glx/xlib.h"

#include <dlfcn.h>

#include <atomic>
#include <mutex>

namespace fgl::glx {

namespace {

template <class F>
bool resolve(void* lib, const char* name, F& fn) {
  fn = reinterpret_cast<F>(dlsym(lib, name));
  return fn != nullptr;
}

bool load(Xlib& x) {
  // RTLD_LOCAL: a program that links X itself gets the same copy; one that
  // does not gets no X symbols it did not ask for.
  void* x11 = dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
  if (!x11) return false;
  bool ok = true;
#define FGL_XLIB_RESOLVE(ret, name, params) ok = resolve(x11, #name, x.name) && ok;
  FGL_XLIB_FUNCTIONS(FGL_XLIB_RESOLVE)
#undef FGL_XLIB_RESOLVE
  if (!ok) return false;
  if (void* xext = dlopen("libXext.so.6", RTLD_NOW | RTLD_LOCAL)) {
    bool shm = true;
#define FGL_XEXT_RESOLVE(ret, name, params) shm = resolve(xext, #name, x.name) && shm;
    FGL_XEXT_FUNCTIONS(FGL_XEXT_RESOLVE)
#undef FGL_XEXT_RESOLVE
    x.has_shm = shm;
  }
  return true;
}

std::atomic<int> g_error_count{0};

int count_error(Display*, XErrorEvent*) {
  g_error_count.fetch_add(1);
  return 0;
}

std::recursive_mutex g_trap_mutex;

}  // namespace

const Xlib* xlib() {
  static Xlib x;
  static const bool loaded = load(x);
  return loaded ? &x : nullptr;
}

ErrorTrap::ErrorTrap(const Xlib& x, Display* dpy) : x_(x), dpy_(dpy) {
  g_trap_mutex.lock();
  x_.XSync(dpy_, False);
  errors_before_ = g_error_count.load();
  previous_ = x_.XSetErrorHandler(&count_error);
}

ErrorTrap::~ErrorTrap() {
  x_.XSync(dpy_, False);
  x_.XSetErrorHandler(previous_);
  g_trap_mutex.unlock();
}

void send_x_error(const Xlib& x, Display* dpy, int code, bool glx_error, XID resource,
                  int minor_opcode) {
  int major = 0, first_event = 0, first_error = 0;
  x.XQueryExtension(dpy, "GLX", &major, &first_event, &first_error);
  XErrorEvent event{};
  event.type = 0;  // X_Error
  event.display = dpy;
  event.resourceid = resource;
  event.serial = x.XNextRequest(dpy) - 1;
  event.error_code = static_cast<unsigned char>(glx_error ? first_error + code : code);
  event.request_code = static_cast<unsigned char>(major);
  event.minor_code = static_cast<unsigned char>(minor_opcode);
  XErrorHandler handler;
  {
    // Xlib only hands out the handler by replacing it; no trap may be
    // installing its own meanwhile.
    std::lock_guard lock(g_trap_mutex);
    handler = x.XSetErrorHandler(nullptr);
    x.XSetErrorHandler(handler);
  }
  if (handler) handler(dpy, &event);
}

bool ErrorTrap::failed() {
  x_.XSync(dpy_, False);
  return g_error_count.load() != errors_before_;
}

}  // namespace fgl::glx
