/* An ordinary OSMesa program, built against the system's Mesa headers and
 * linked with Mesa's libOSMesa.so.8. The drop-in test runs it unchanged on
 * Mesa, then with FixedGL put in place by LD_LIBRARY_PATH and by LD_PRELOAD,
 * and compares the bytes it writes: colour and depth. */
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 160, H = 120 };

static void draw(void) {
  static const GLfloat light_pos[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  int i;
  glViewport(0, 0, W, H);
  glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.0f);
  glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
  /* Unlit, smooth and flat, every polygon primitive. */
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0); glVertex3f(-1, -1, 1);
  glColor3f(0, 1, 0); glVertex3f(1, -1, 1);
  glColor3f(0, 0, 1); glVertex3f(1, 1, 1);
  glColor3f(1, 1, 0); glVertex3f(-1, 1, 1);
  glEnd();
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLE_FAN);
  for (i = 0; i < 8; ++i) {
    glColor3ub((GLubyte)(i * 30), 200, (GLubyte)(255 - i * 30));
    glVertex3f(cosf(i * 0.7f) * 1.5f, sinf(i * 0.7f) * 1.5f, -1.0f);
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  /* Lit, a strip crossing the near plane. */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i < 10; ++i) {
    glNormal3f(0.0f, 0.3f * (float)i, 1.0f);
    glVertex3f(-2.0f + 0.4f * (float)i, (float)(i & 1) - 0.5f, 2.5f - 0.5f * (float)i);
  }
  glEnd();
  glFinish();
}

int main(int argc, char **argv) {
  GLubyte *color = malloc(W * H * 4);
  GLint dw, dh, bpv;
  void *depth;
  FILE *out;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (argc < 2 || !ctx || !color || !OSMesaMakeCurrent(ctx, color, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "usage: %s OUTPUT (and a working OSMesa)\n", argv[0]);
    return 2;
  }
  draw();
  if (!OSMesaGetDepthBuffer(ctx, &dw, &dh, &bpv, &depth)) return 3;
  out = fopen(argv[1], "wb");
  if (!out) return 4;
  fwrite(color, 1, W * H * 4, out);
  fwrite(depth, 1, (size_t)(dw * dh * bpv), out);
  fclose(out);
  printf("vendor: %s\n", (const char *)glGetString(GL_VENDOR));
  OSMesaDestroyContext(ctx);
  free(color);
  return 0;
}
