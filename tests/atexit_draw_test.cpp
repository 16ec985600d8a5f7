// A program that draws from an atexit handler, as piglit's teardown and
// GLUT demos do: exit() destroys the main thread's thread_local objects
// before it runs the handlers, so nothing the draw path needs may live
// there. The handler flushes vertices still pending from main(); under
// AddressSanitizer a draw through destroyed storage fails this test.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

std::vector<GLubyte> g_pixels(32 * 32 * 4, 0);

void draw_at_exit() {
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  glFinish();  // draws both batches
  const bool drawn = g_pixels[(16 * 32 + 16) * 4] == 255;
  std::printf("atexit draw: %s\n", drawn ? "drawn" : "NOT drawn");
  if (!drawn) std::_Exit(1);
}

}  // namespace

int main() {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, g_pixels.data(), GL_UNSIGNED_BYTE, 32, 32)) return 1;
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_POINTS);  // one draw now, so the draw path's storage exists
  glVertex2f(0.9f, 0.9f);
  glEnd();
  glFinish();
  glBegin(GL_TRIANGLES);  // left pending: the handler's glFinish draws it
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  std::atexit(draw_at_exit);
  return 0;  // the context is never destroyed, as in many programs
}
