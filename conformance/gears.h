// glxgears (Brian Paul's gears: three lit gears of flat-shaded quad strips
// and quads, compiled into display lists), as the conformance list scenes
// and bench/ draw it. One frame: gears_state, compile_gears (once per
// context, or per frame), call_gears.
#pragma once

#include "gl_dispatch.h"

namespace scene {

// Viewport and glxgears' frustum for w x h, the modelview 40 units back,
// light 0 at (5, 5, 10, 0); culling, lighting, light 0, the depth test and
// GL_NORMALIZE enabled.
void gears_state(const GLDispatch& gl, int w, int h);

// Compiles the three gears (red, green, blue) into lists base .. base + 2,
// GL_COMPILE, each setting its front material first.
void compile_gears(const GLDispatch& gl, GLuint base);

// Clears, then calls the three lists at glxgears' places and angles for one
// fixed frame of its animation.
void call_gears(const GLDispatch& gl, GLuint base);

}  // namespace scene
