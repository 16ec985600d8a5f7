/* A freeglut program: lit solid shapes (freeglut 3.4 draws them with
 * vertex arrays and glDrawElements) in a fixed number of deterministic
 * frames, so FixedGL's frames can be compared with Mesa's.
 *
 *   glut_shapes [--frames N] [--single] [--text]
 *     --single  a single-buffered window, shown by glFlush
 *     --text    bitmap text (glutBitmapString: glRasterPos + glBitmap) */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int frame_count = 4, frame = 0, single = 0, text = 0;

static void lights(void) {
  static const GLfloat position[4] = {2.0f, 3.0f, 4.0f, 0.0f};
  static const GLfloat ambient[4] = {0.15f, 0.15f, 0.2f, 1.0f};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
}

static void material(GLfloat r, GLfloat g, GLfloat b) {
  const GLfloat diffuse[4] = {r, g, b, 1.0f};
  static const GLfloat specular[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

static void shape_at(float x, float y, float angle) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(angle, 1.0f, 1.0f, 0.0f);
}

static void label(void) {
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRasterPos2i(-3, -3);
  glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"FixedGL freeglut");
}

static void display(void) {
  const float angle = 20.0f * (float)frame;
  if (frame == 0) fprintf(stderr, "GL_VENDOR %s\n", (const char *)glGetString(GL_VENDOR));
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -9.0f);
  lights();
  material(0.9f, 0.3f, 0.2f);
  shape_at(-1.8f, 1.5f, angle);
  glutSolidSphere(1.0, 24, 16);
  glPopMatrix();
  material(0.2f, 0.8f, 0.3f);
  shape_at(1.8f, 1.5f, angle);
  glutSolidTorus(0.35, 0.9, 16, 32);
  glPopMatrix();
  material(0.3f, 0.4f, 0.9f);
  shape_at(-1.8f, -1.5f, angle);
  glutSolidTeapot(0.9);
  glPopMatrix();
  material(0.9f, 0.8f, 0.2f);
  shape_at(1.8f, -1.5f, angle);
  glutSolidCone(0.8, 1.6, 20, 8);
  glPopMatrix();
  if (text) label();
  if (single)
    glFlush();
  else
    glutSwapBuffers();
  if (++frame >= frame_count) glutLeaveMainLoop();
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.5, 20.0);
}

int main(int argc, char **argv) {
  int i;
  glutInit(&argc, argv);
  for (i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) frame_count = atoi(argv[++i]);
    else if (strcmp(argv[i], "--single") == 0) single = 1;
    else if (strcmp(argv[i], "--text") == 0) text = 1;
  }
  glutInitDisplayMode((single ? GLUT_SINGLE : GLUT_DOUBLE) | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("glut_shapes");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutMainLoop();
  printf("%d frames\n", frame);
  return 0;
}
