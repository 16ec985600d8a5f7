// Per-fragment operations beyond the depth test: the scissor test on
// triangles and on clears (a scissored clear is drawn as a quad by Mesa's
// state tracker, with the fragment path's colour and depth rounding).
#include "scene.h"
#include "scene_util.h"

#include <cmath>

namespace {

using namespace scene;

void fan(const GLDispatch& gl) {
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(1.0f, 1.0f, 1.0f);
  gl.Vertex3f(0.0f, 0.0f, -0.5f);
  for (int i = 0; i <= 8; ++i) {
    const float a = float(i) * 0.785398f;
    gl.Color3f(0.5f + 0.5f * float(i % 2), float(i) / 8.0f, 1.0f - float(i) / 8.0f);
    gl.Vertex3f(0.95f * std::cos(a), 0.95f * std::sin(a), 0.3f);
  }
  gl.End();
}

void scissored(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  gl.Disable(GL_SCISSOR_TEST);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Enable(GL_SCISSOR_TEST);
  // Scissored clears: colour values on rounding ties, a depth that differs
  // between the CPU packing and the quad's fragment conversion.
  gl.Scissor(5, 7, w / 2, h / 3);
  gl.ClearColor(0.5f, 0.25f, 1.0f / 3.0f, 0.7f);
  gl.ClearDepth(0.3);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Scissor(w / 3, -10, w, h / 2 + 10);  // partly outside the window
  gl.ClearColor(0.1f, 0.9f, 0.502f, 1.0f);
  gl.ClearDepth(0.9);  // the CPU packing and the quad give different Z24 here
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Scissor(0, 0, w, h);  // the whole window: a plain clear again
  gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.Clear(GL_STENCIL_BUFFER_BIT);
  // Triangles through two boxes, one empty.
  gl.Scissor(w / 4, h / 4, w / 2, h / 2);
  fan(gl);
  gl.Scissor(10, 10, 0, 5);
  fan(gl);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, w, h);
  gl.DepthFunc(GL_LESS);
}

}  // namespace

void add_fragment_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("scissor_clears_and_draws", 97, 61, scissored));
  scenes.push_back(make("scissor_clears_and_draws_128", 128, 128, scissored));
}
