// GLX queries: visuals and FBConfigs from the config table, version and
// strings, and glXGetProcAddress.
#include <cstdlib>
#include <cstring>

#include "winsys/glx/backend.h"
#include "winsys/glx/state.h"

#ifndef FGL_GLX_VENDOR
#define FGL_GLX_VENDOR "FixedGL"
#endif

namespace fgl::glx {

namespace {

constexpr int kMajor = 1, kMinor = 4;
constexpr const char* kVersionString = "1.4";
// GLX_ARB_create_context is left out on purpose: waffle and glretrace then
// use glXCreateNewContext, which is all a GL 1.x library can honour.
constexpr const char* kExtensions =
    "GLX_ARB_get_proc_address GLX_EXT_visual_info GLX_EXT_visual_rating "
    "GLX_EXT_buffer_age GLX_MESA_copy_sub_buffer GLX_SGI_make_current_read ";

const char* glx_string(int name) {
  switch (name) {
    case GLX_VENDOR: return FGL_GLX_VENDOR;
    case GLX_VERSION: return kVersionString;
    case GLX_EXTENSIONS: return kExtensions;
    default: return nullptr;
  }
}

// An XVisualInfo list of one, allocated by Xlib so the program can XFree it.
XVisualInfo* visual_info(const Xlib& x, Display* dpy, int screen, const Config* c) {
  if (!c) return nullptr;
  XVisualInfo tmpl{};
  tmpl.visualid = config_visual(x, dpy, screen, *c);
  tmpl.screen = screen;
  int n = 0;
  XVisualInfo* vis =
      tmpl.visualid ? x.XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &tmpl, &n) : nullptr;
  if (vis) remember_visual_choice(vis, c);
  return vis;
}

// A malloc()ed array of configs, as glXGetFBConfigs hands out for XFree.
GLXFBConfig* config_array(const std::vector<const Config*>& configs, int* n) {
  if (n) *n = int(configs.size());
  if (configs.empty()) return nullptr;
  auto* out = static_cast<GLXFBConfig*>(std::malloc(configs.size() * sizeof(GLXFBConfig)));
  if (!out) return nullptr;
  for (size_t i = 0; i < configs.size(); ++i) out[i] = const_cast<Config*>(configs[i]);
  return out;
}

bool valid_screen(const Xlib& x, Display* dpy, int screen) {
  return screen >= 0 && screen < x.XScreenCount(dpy);
}

struct NamedProc {
  const char* name;
  __GLXextFuncPtr proc;
};

#define FGL_GLX_ENTRY(ret, name, params) \
  {"glX" #name, reinterpret_cast<__GLXextFuncPtr>(&glX##name)},
const NamedProc kGlxProcs[] = {
#include <GL/fixedgl_glx_entrypoints.h>
};
#undef FGL_GLX_ENTRY

__GLXextFuncPtr find_proc(const char* name) {
  if (!name) return nullptr;
  for (const NamedProc& p : kGlxProcs)
    if (std::strcmp(p.name, name) == 0) return p.proc;
  if (__GLXextFuncPtr p = backend::override_proc(name)) return p;
  return reinterpret_cast<__GLXextFuncPtr>(OSMesaGetProcAddress(name));
}

}  // namespace

}  // namespace fgl::glx

using namespace fgl::glx;

FGL_GLX_EXPORT XVisualInfo* glXChooseVisual(Display* dpy, int screen, int* attrib_list) {
  const Xlib* x = x_for(dpy);
  if (!x || !valid_screen(*x, dpy, screen)) return nullptr;
  return visual_info(*x, dpy, screen, choose_visual_config(attrib_list));
}

FGL_GLX_EXPORT XVisualInfo* glXGetVisualFromFBConfig(Display* dpy, GLXFBConfig config) {
  const Xlib* x = x_for(dpy);
  if (!x) return nullptr;
  for (const Config* c : all_configs())
    if (c == config) return visual_info(*x, dpy, x->XDefaultScreen(dpy), c);
  return nullptr;
}

FGL_GLX_EXPORT int glXGetConfig(Display* dpy, XVisualInfo* visual, int attrib, int* value) {
  const Xlib* x = x_for(dpy);
  if (!x) return GLX_NO_EXTENSION;
  if (!visual || !value) return GLX_BAD_VISUAL;
  const Config* c = visual_config(*x, dpy, *visual);
  if (!c) {
    if (attrib != GLX_USE_GL) return GLX_BAD_VISUAL;
    *value = False;  // a visual GL cannot render to
    return Success;
  }
  return config_attrib(*x, dpy, visual->screen, *c, attrib, value) ? Success
                                                                    : GLX_BAD_ATTRIBUTE;
}

FGL_GLX_EXPORT GLXFBConfig* glXGetFBConfigs(Display* dpy, int screen, int* nelements) {
  const Xlib* x = x_for(dpy);
  if (nelements) *nelements = 0;
  if (!x || !valid_screen(*x, dpy, screen)) return nullptr;
  return config_array(all_configs(), nelements);
}

FGL_GLX_EXPORT GLXFBConfig* glXChooseFBConfig(Display* dpy, int screen, const int* attrib_list,
                                              int* nitems) {
  const Xlib* x = x_for(dpy);
  if (nitems) *nitems = 0;
  if (!x || !valid_screen(*x, dpy, screen)) return nullptr;
  return config_array(choose_fbconfigs(attrib_list), nitems);
}

FGL_GLX_EXPORT int glXGetFBConfigAttrib(Display* dpy, GLXFBConfig config, int attribute,
                                        int* value) {
  const Xlib* x = x_for(dpy);
  if (!x) return GLX_NO_EXTENSION;
  for (const Config* c : all_configs())
    if (c == config && value)
      return config_attrib(*x, dpy, x->XDefaultScreen(dpy), *c, attribute, value)
                 ? Success
                 : GLX_BAD_ATTRIBUTE;
  return GLX_BAD_ATTRIBUTE;  // GLXBadFBConfig has no return-code spelling
}

FGL_GLX_EXPORT Bool glXQueryExtension(Display* dpy, int* error_base, int* event_base) {
  const Xlib* x = x_for(dpy);
  if (!x) return False;
  // The server's own GLX numbers where it has the extension: GLX errors and
  // events programs decode then keep their usual meaning.
  int opcode = 0, errors = 0, events = 0;
  if (!x->XQueryExtension(dpy, GLX_EXTENSION_NAME, &opcode, &events, &errors)) errors = events = 0;
  if (error_base) *error_base = errors;
  if (event_base) *event_base = events;
  return True;
}

FGL_GLX_EXPORT Bool glXQueryVersion(Display* dpy, int* major, int* minor) {
  if (!x_for(dpy)) return False;
  if (major) *major = kMajor;
  if (minor) *minor = kMinor;
  return True;
}

FGL_GLX_EXPORT const char* glXQueryExtensionsString(Display* dpy, int /*screen*/) {
  return x_for(dpy) ? kExtensions : nullptr;
}

FGL_GLX_EXPORT const char* glXQueryServerString(Display* dpy, int /*screen*/, int name) {
  return x_for(dpy) ? glx_string(name) : nullptr;
}

FGL_GLX_EXPORT const char* glXGetClientString(Display* /*dpy*/, int name) {
  return glx_string(name);
}

FGL_GLX_EXPORT __GLXextFuncPtr glXGetProcAddress(const GLubyte* proc_name) {
  return find_proc(reinterpret_cast<const char*>(proc_name));
}

FGL_GLX_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte* proc_name) {
  return find_proc(reinterpret_cast<const char*>(proc_name));
}
