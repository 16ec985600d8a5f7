// The extensions FixedGL advertises: each one implemented in full by the
// core entry points it became, and exported under its own names too
// (FGL_ALIAS in GL/fixedgl_entrypoints.h). Programs written before GL 1.5
// look for these names rather than for the version.
#include <string>

#include "api/api.h"

// Each alias forwards to its core function, so lists, errors and state are
// the core command's.
#define FGL_ENTRY(ret, name, params, args)
#define FGL_PENDING(ret, name, params, args, in_begin_end)
#define FGL_ALIAS(ret, name, params, args, core) \
  FGL_EXPORT ret GLAPIENTRY gl##name params { return gl##core args; }
#include <GL/fixedgl_entrypoints.h>
#undef FGL_ALIAS
#undef FGL_PENDING
#undef FGL_ENTRY

// GL_EXT_vertex_array's pointer commands: the count is ignored (varray.c).
FGL_EXPORT void GLAPIENTRY glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei,
                                              const GLvoid* pointer) {
  glVertexPointer(size, type, stride, pointer);
}
FGL_EXPORT void GLAPIENTRY glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei,
                                              const GLvoid* pointer) {
  glNormalPointer(type, stride, pointer);
}
FGL_EXPORT void GLAPIENTRY glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei,
                                             const GLvoid* pointer) {
  glColorPointer(size, type, stride, pointer);
}
FGL_EXPORT void GLAPIENTRY glIndexPointerEXT(GLenum type, GLsizei stride, GLsizei,
                                             const GLvoid* pointer) {
  glIndexPointer(type, stride, pointer);
}
FGL_EXPORT void GLAPIENTRY glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei,
                                                const GLvoid* pointer) {
  glTexCoordPointer(size, type, stride, pointer);
}
FGL_EXPORT void GLAPIENTRY glEdgeFlagPointerEXT(GLsizei stride, GLsizei, const GLboolean* pointer) {
  glEdgeFlagPointer(stride, pointer);
}

namespace fgl::api {

namespace {

// Sorted by name, as Mesa lists them. The ones without entry points of their
// own are enums or behaviour FixedGL has (GL_NV_fog_distance: fog.cpp).
constexpr const char* kExtensions[] = {
    "GL_ARB_depth_texture",
    "GL_ARB_multitexture",        "GL_ARB_occlusion_query",     "GL_ARB_point_parameters",
    "GL_ARB_shadow",
    "GL_ARB_texture_env_add",     "GL_ARB_texture_env_combine", "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3",    "GL_ARB_transpose_matrix",    "GL_ARB_vertex_buffer_object",
    "GL_ARB_window_pos",          "GL_EXT_abgr",                "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate", "GL_EXT_blend_minmax",        "GL_EXT_blend_subtract",
    "GL_EXT_draw_range_elements", "GL_EXT_fog_coord",           "GL_EXT_multi_draw_arrays",
    "GL_EXT_point_parameters",    "GL_EXT_rescale_normal",      "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color",
    "GL_EXT_shadow_funcs",
    "GL_EXT_stencil_wrap",    "GL_EXT_texture3D",
    "GL_EXT_vertex_array",
    "GL_NV_fog_distance",
};

}  // namespace

const char* extension_string() {
  static const std::string joined = [] {
    std::string s;
    for (const char* e : kExtensions) s += std::string(s.empty() ? "" : " ") + e;
    return s;
  }();
  return joined.c_str();
}

}  // namespace fgl::api
