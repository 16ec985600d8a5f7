// The framebuffer configurations GLX offers: one table, from which visuals,
// FBConfigs and every attribute query are answered.
#pragma once

#include <GL/glx.h>

#include <vector>

// GLXFBConfig points at a row of the table.
struct __GLXFBConfigRec {
  int id;  // GLX_FBCONFIG_ID
  bool double_buffer;
  int depth_bits;
  int stencil_bits;
  int accum_bits;  // each of R, G, B, A; 0 for no accumulation buffer
};

namespace fgl::glx {

using Config = __GLXFBConfigRec;
struct Xlib;

// Every config, in the order glXGetFBConfigs returns them.
const std::vector<const Config*>& all_configs();

// The X visual a config renders to on `screen`: the screen's 24-bit TrueColor
// visuals taken in turn, so that each config has its own visual where the
// server offers enough of them (Xvfb and GLX servers do) and a visual ID
// names one config. 0 when the screen has no such visual.
VisualID config_visual(const Xlib& x, Display* dpy, int screen, const Config& c);

// Records that glXChooseVisual/glXGetVisualFromFBConfig returned `vis` for `c`.
void remember_visual_choice(const XVisualInfo* vis, const Config* c);

// The config of a visual, as glXCreateContext and glXGetConfig need: the one
// it was handed out for, else the first config whose visual it is, nullptr
// when none.
const Config* visual_config(const Xlib& x, Display* dpy, const XVisualInfo& vis);

// glXGetFBConfigAttrib's value of `attribute`; false for an unknown one.
bool config_attrib(const Xlib& x, Display* dpy, int screen, const Config& c, int attribute,
                   int* value);

// glXChooseVisual's choice among the configs; nullptr when none matches.
const Config* choose_visual_config(const int* attrib_list);

// glXChooseFBConfig's matches, best first (GLX 1.4 section 3.3.3 and Mesa's
// fbconfig_compare).
std::vector<const Config*> choose_fbconfigs(const int* attrib_list);

}  // namespace fgl::glx
