#include "winsys/glx/configs.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <utility>

#include "winsys/glx/xlib.h"

namespace fgl::glx {

namespace {

// RGBA8 colour always (the only colour format FixedGL renders); depth 24
// with and without stencil 8, and no depth, each double- and single-buffered;
// depth 24 + stencil 8 with a 16-bit accumulation buffer, as Mesa's xlib GLX
// offers it (default_accum_bits), double- and single-buffered.
// Depth 24 + stencil 8 first: it is the config a visual without a remembered
// choice falls back to. New configs go at the end, so that the visuals of
// the others stay (config_visual).
const Config kConfigs[] = {
    {1, true, 24, 8, 0},  {2, true, 24, 0, 0},  {3, false, 24, 8, 0},  {4, false, 24, 0, 0},
    {5, true, 0, 0, 0},   {6, false, 0, 0, 0},  {7, true, 24, 8, 16},  {8, false, 24, 8, 16},
};

constexpr int kColorBits = 8;
constexpr int kMaxPbufferSize = 16384;  // llvmpipe's largest texture, as OSMesa's
constexpr int kDrawableTypes = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT;

using Requirement = std::pair<int, int>;  // attribute, value

std::vector<XVisualInfo> truecolor_visuals(const Xlib& x, Display* dpy, int screen) {
  XVisualInfo tmpl{};
  tmpl.screen = screen;
  tmpl.depth = 24;
  tmpl.c_class = TrueColor;
  int n = 0;
  XVisualInfo* list = x.XGetVisualInfo(
      dpy, VisualScreenMask | VisualDepthMask | VisualClassMask, &tmpl, &n);
  std::vector<XVisualInfo> visuals(list, list + (list ? n : 0));
  if (list) x.XFree(list);
  std::sort(visuals.begin(), visuals.end(),
            [](const XVisualInfo& a, const XVisualInfo& b) { return a.visualid < b.visualid; });
  return visuals;
}

// How glXChooseFBConfig selects on an attribute (GLX 1.4 table 3.4).
enum class Rule { kExact, kMinimum, kMask, kIgnore };

struct Attribute {
  int name;
  Rule rule;
  int (*value)(const Config&);
};

constexpr int zero(const Config&) { return 0; }
constexpr int yes(const Config&) { return True; }
constexpr int none(const Config&) { return GLX_NONE; }
constexpr int color_bits(const Config&) { return kColorBits; }
constexpr int accum_bits(const Config& c) { return c.accum_bits; }

// Every attribute a config answers, with its selection rule: the one table
// behind glXGetConfig, glXGetFBConfigAttrib, glXChooseVisual and
// glXChooseFBConfig. GLX_VISUAL_ID and GLX_SCREEN depend on the display and
// are answered by config_attrib.
const Attribute kAttributes[] = {
    {GLX_USE_GL, Rule::kExact, yes},
    {GLX_BUFFER_SIZE, Rule::kMinimum, [](const Config&) { return 4 * kColorBits; }},
    {GLX_LEVEL, Rule::kExact, zero},
    {GLX_RGBA, Rule::kExact, yes},
    {GLX_DOUBLEBUFFER, Rule::kExact, [](const Config& c) { return int(c.double_buffer); }},
    {GLX_STEREO, Rule::kExact, zero},
    {GLX_AUX_BUFFERS, Rule::kMinimum, zero},
    {GLX_RED_SIZE, Rule::kMinimum, color_bits},
    {GLX_GREEN_SIZE, Rule::kMinimum, color_bits},
    {GLX_BLUE_SIZE, Rule::kMinimum, color_bits},
    {GLX_ALPHA_SIZE, Rule::kMinimum, color_bits},
    {GLX_DEPTH_SIZE, Rule::kMinimum, [](const Config& c) { return c.depth_bits; }},
    {GLX_STENCIL_SIZE, Rule::kMinimum, [](const Config& c) { return c.stencil_bits; }},
    {GLX_ACCUM_RED_SIZE, Rule::kMinimum, accum_bits},
    {GLX_ACCUM_GREEN_SIZE, Rule::kMinimum, accum_bits},
    {GLX_ACCUM_BLUE_SIZE, Rule::kMinimum, accum_bits},
    {GLX_ACCUM_ALPHA_SIZE, Rule::kMinimum, accum_bits},
    {GLX_CONFIG_CAVEAT, Rule::kExact, none},
    {GLX_X_VISUAL_TYPE, Rule::kExact, [](const Config&) { return GLX_TRUE_COLOR; }},
    {GLX_TRANSPARENT_TYPE, Rule::kExact, none},
    // Transparent values select only with a transparent type, which no config has.
    {GLX_TRANSPARENT_INDEX_VALUE, Rule::kIgnore, zero},
    {GLX_TRANSPARENT_RED_VALUE, Rule::kIgnore, zero},
    {GLX_TRANSPARENT_GREEN_VALUE, Rule::kIgnore, zero},
    {GLX_TRANSPARENT_BLUE_VALUE, Rule::kIgnore, zero},
    {GLX_TRANSPARENT_ALPHA_VALUE, Rule::kIgnore, zero},
    {GLX_DRAWABLE_TYPE, Rule::kMask, [](const Config&) { return kDrawableTypes; }},
    {GLX_RENDER_TYPE, Rule::kMask, [](const Config&) { return int(GLX_RGBA_BIT); }},
    {GLX_X_RENDERABLE, Rule::kExact, yes},
    {GLX_FBCONFIG_ID, Rule::kExact, [](const Config& c) { return c.id; }},
    {GLX_MAX_PBUFFER_WIDTH, Rule::kIgnore, [](const Config&) { return kMaxPbufferSize; }},
    {GLX_MAX_PBUFFER_HEIGHT, Rule::kIgnore, [](const Config&) { return kMaxPbufferSize; }},
    {GLX_MAX_PBUFFER_PIXELS, Rule::kIgnore,
     [](const Config&) { return kMaxPbufferSize * kMaxPbufferSize; }},
    {GLX_SAMPLE_BUFFERS, Rule::kMinimum, zero},
    {GLX_SAMPLES, Rule::kMinimum, zero},
};

const Attribute* find_attribute(int name) {
  for (const Attribute& a : kAttributes)
    if (a.name == name) return &a;
  return nullptr;
}

// Whether one requirement of an attribute list holds. Attributes the table
// does not know are ignored.
bool satisfies(const Config& c, const Requirement& r) {
  const auto [name, wanted] = r;
  const Attribute* a = find_attribute(name);
  if (!a || unsigned(wanted) == GLX_DONT_CARE) return true;
  const int have = a->value(c);
  switch (a->rule) {
    case Rule::kExact: return have == wanted;
    case Rule::kMinimum: return have >= wanted;
    case Rule::kMask: return (wanted & ~have) == 0;  // every bit asked for
    default: return true;
  }
}

bool satisfies_all(const Config& c, const std::vector<Requirement>& reqs) {
  return std::all_of(reqs.begin(), reqs.end(),
                     [&](const Requirement& r) { return satisfies(c, r); });
}

std::vector<const Config*> matching(const std::vector<Requirement>& reqs) {
  std::vector<const Config*> out;
  for (const Config* c : all_configs())
    if (satisfies_all(*c, reqs)) out.push_back(c);
  return out;
}

// Mesa's PREFER_LARGER_OR_ZERO: no buffer first, then the largest.
bool larger_or_zero_first(int a, int b) { return a == 0 ? b != 0 : (b != 0 && a > b); }

// glXChooseFBConfig's order among configs that differ only where the table
// does: single-buffered first, depth larger-or-zero, stencil smaller,
// accumulation larger-or-zero.
bool fbconfig_before(const Config* a, const Config* b) {
  if (a->double_buffer != b->double_buffer) return !a->double_buffer;
  if (a->depth_bits != b->depth_bits) return larger_or_zero_first(a->depth_bits, b->depth_bits);
  if (a->stencil_bits != b->stencil_bits) return a->stencil_bits < b->stencil_bits;
  return larger_or_zero_first(a->accum_bits, b->accum_bits);
}

// The config each XVisualInfo we handed out was chosen for, with its visual
// ID (a freed and reused pointer then no longer matches): on a server with
// a single TrueColor visual all configs share it, and only this tells a
// single-buffered choice from the double-buffered config the visual falls
// back to.
std::mutex g_choices_mutex;
std::map<const XVisualInfo*, std::pair<VisualID, const Config*>> g_choices;

bool takes_no_value(int attribute) {
  return attribute == GLX_USE_GL || attribute == GLX_RGBA || attribute == GLX_DOUBLEBUFFER ||
         attribute == GLX_STEREO;
}

}  // namespace

const std::vector<const Config*>& all_configs() {
  static const std::vector<const Config*> configs = [] {
    std::vector<const Config*> v;
    for (const Config& c : kConfigs) v.push_back(&c);
    return v;
  }();
  return configs;
}

VisualID config_visual(const Xlib& x, Display* dpy, int screen, const Config& c) {
  const std::vector<XVisualInfo> visuals = truecolor_visuals(x, dpy, screen);
  if (visuals.empty()) return 0;
  return visuals[size_t(&c - kConfigs) % visuals.size()].visualid;
}

void remember_visual_choice(const XVisualInfo* vis, const Config* c) {
  std::lock_guard lock(g_choices_mutex);
  g_choices[vis] = {vis->visualid, c};
}

const Config* visual_config(const Xlib& x, Display* dpy, const XVisualInfo& vis) {
  {
    std::lock_guard lock(g_choices_mutex);
    auto it = g_choices.find(&vis);
    if (it != g_choices.end() && it->second.first == vis.visualid) return it->second.second;
  }
  for (const Config* c : all_configs())
    if (config_visual(x, dpy, vis.screen, *c) == vis.visualid) return c;
  return nullptr;
}

bool config_attrib(const Xlib& x, Display* dpy, int screen, const Config& c, int attribute,
                   int* value) {
  switch (attribute) {
    case GLX_VISUAL_ID: *value = int(config_visual(x, dpy, screen, c)); return true;
    case GLX_SCREEN: *value = screen; return true;
    default: {
      const Attribute* a = find_attribute(attribute);
      if (a) *value = a->value(c);
      return a != nullptr;
    }
  }
}

const Config* choose_visual_config(const int* attrib_list) {
  // glXChooseVisual's defaults: colour index and single-buffered unless asked.
  std::vector<Requirement> reqs;
  bool rgba = false, double_buffer = false;
  int depth_wanted = 0;
  for (int i = 0; attrib_list && attrib_list[i] != None; ++i) {
    const int attribute = attrib_list[i];
    if (attribute == GLX_RGBA) rgba = true;
    if (attribute == GLX_DOUBLEBUFFER) double_buffer = true;
    if (attribute == GLX_STEREO) reqs.push_back({GLX_STEREO, True});
    if (takes_no_value(attribute)) continue;
    const int value = attrib_list[++i];
    if (attribute == GLX_DEPTH_SIZE) depth_wanted = value;
    reqs.push_back({attribute, value});
  }
  if (!rgba) return nullptr;  // no colour-index visuals
  reqs.push_back({GLX_DOUBLEBUFFER, double_buffer});
  std::vector<const Config*> found = matching(reqs);
  // The smallest depth buffer when none is asked for, else the largest; the
  // smallest stencil and accumulation buffers (glXChooseVisual's man page).
  auto before = [depth_wanted](const Config* a, const Config* b) {
    if (a->depth_bits != b->depth_bits)
      return depth_wanted == 0 ? a->depth_bits < b->depth_bits : a->depth_bits > b->depth_bits;
    if (a->stencil_bits != b->stencil_bits) return a->stencil_bits < b->stencil_bits;
    return a->accum_bits < b->accum_bits;
  };
  std::stable_sort(found.begin(), found.end(), before);
  return found.empty() ? nullptr : found.front();
}

std::vector<const Config*> choose_fbconfigs(const int* attrib_list) {
  // Table 3.4's defaults that select anything, overridden by the list.
  std::map<int, int> asked = {{GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT},
                              {GLX_RENDER_TYPE, GLX_RGBA_BIT}};
  for (int i = 0; attrib_list && attrib_list[i] != None; i += 2)
    asked[attrib_list[i]] = attrib_list[i + 1];
  if (auto id = asked.find(GLX_FBCONFIG_ID);
      id != asked.end() && unsigned(id->second) != GLX_DONT_CARE) {
    // A config ID selects that config alone, whatever else is asked.
    for (const Config* c : all_configs())
      if (c->id == id->second) return {c};
    return {};
  }
  asked.erase(GLX_VISUAL_ID);  // not a selection attribute (table 3.4)
  std::vector<const Config*> found = matching({asked.begin(), asked.end()});
  std::stable_sort(found.begin(), found.end(), fbconfig_before);
  return found;
}

}  // namespace fgl::glx
