/* A GLX program run on FixedGL and on Mesa's OSMesa behind FixedGL's GLX
 * layer (build/mesa-glx), whose readbacks are compared pixel by pixel
 * (compare_glx.sh). Each case writes its glReadPixels images as
 * OUT/frame_NNNNN.ppm, in order.
 *
 *   glx_compare CASE OUT [--reference]
 *     buffers       front and back buffers of a double-buffered window:
 *                   drawing to GL_BACK, GL_FRONT and GL_FRONT_AND_BACK,
 *                   reading either, glXSwapBuffers. Mesa behind the GLX
 *                   layer has one colour buffer, so --reference draws the
 *                   same scenes into a single-buffered window in an order
 *                   that gives each readback the same drawing.
 *     shared-lists  display lists and a buffer object made in one context,
 *                   used from contexts sharing with it (glXCreateContext,
 *                   glXCreateNewContext).
 *     xfont         text drawn with glXUseXFont's bitmap display lists;
 *                   --reference tolerates Mesa 22.3.6's GL_OUT_OF_MEMORY
 *                   for the empty bitmaps of inkless glyphs.
 *     accum         glAccum in a double-buffered window with a 16-bit
 *                   accumulation buffer: GL_LOAD from the front, GL_ACCUM
 *                   from the back, GL_RETURN into the back and into both;
 *                   --reference draws the scenes in single-buffer order.
 *     swap-thread   a window drawn in a second thread and swapped by the
 *                   main thread, which has no context; frames are read
 *                   from the window with XGetImage.
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kWidth = 96, kHeight = 80 };

static Display *dpy;
static const char *out_dir;
static int next_image = 0;

static void fail(const char *what) {
  fprintf(stderr, "glx_compare: %s\n", what);
  exit(1);
}

/* The read buffer's pixels, bottom row last as a PPM wants. */
static void save_readback(GLenum buffer) {
  static unsigned char rgb[kWidth * kHeight * 3];
  char path[512];
  glReadBuffer(buffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  snprintf(path, sizeof path, "%s/frame_%05d.ppm", out_dir, next_image++);
  FILE *f = fopen(path, "wb");
  if (!f) fail("cannot write the output");
  fprintf(f, "P6\n%d %d\n255\n", kWidth, kHeight);
  for (int y = kHeight - 1; y >= 0; --y) fwrite(rgb + y * kWidth * 3, 1, kWidth * 3, f);
  fclose(f);
  if (glGetError() != GL_NO_ERROR) fail("GL error at a readback");
}

static GLXFBConfig pick_config(int double_buffer) {
  const int attribs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                         GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                         GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, double_buffer, None};
  int n = 0;
  GLXFBConfig *configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
  if (!configs || n == 0) fail("no FBConfig");
  GLXFBConfig c = configs[0];
  XFree(configs);
  return c;
}

static Window make_window(GLXFBConfig config) {
  XVisualInfo *vis = glXGetVisualFromFBConfig(dpy, config);
  if (!vis) fail("no visual");
  XSetWindowAttributes swa;
  swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vis->screen), vis->visual, AllocNone);
  swa.border_pixel = 0;
  Window win = XCreateWindow(dpy, RootWindow(dpy, vis->screen), 0, 0, kWidth, kHeight, 0,
                             vis->depth, InputOutput, vis->visual,
                             CWColormap | CWBorderPixel, &swa);
  XMapWindow(dpy, win);
  XSync(dpy, False);
  XFree(vis);
  return win;
}

/* Which GL is in use, for the script to check (once, at the first bind). */
static void announce(void) {
  static int done = 0;
  if (!done) fprintf(stderr, "GL_VENDOR %s\n", (const char *)glGetString(GL_VENDOR));
  done = 1;
}

static void projection(void) {
  announce();
  glViewport(0, 0, kWidth, kHeight);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/* --- buffers --- */

static void scene_a(void) { /* a clear and a smooth triangle */
  glClearColor(0.2f, 0.0f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.9f, -0.8f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(0.7f, -0.6f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(-0.2f, 0.9f);
  glEnd();
}

static void blended(void (*draw)(void)) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  draw();
  glDisable(GL_BLEND);
}

static void quad_b(void) {
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.9f, 0.2f, 0.5f); glVertex2f(-0.5f, -0.3f);
  glColor4f(0.2f, 0.9f, 0.9f, 0.7f); glVertex2f(0.8f, -0.3f);
  glColor4f(0.9f, 0.2f, 0.9f, 0.3f); glVertex2f(0.8f, 0.5f);
  glColor4f(0.9f, 0.9f, 0.9f, 0.6f); glVertex2f(-0.5f, 0.5f);
  glEnd();
}
static void scene_b(void) { blended(quad_b); } /* drawn over what is there */

static void scene_c(void) { /* another clear and a fan */
  glClearColor(0.0f, 0.1f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(0.1f, 0.0f);
  for (int i = 0; i <= 6; ++i) {
    glColor3f(0.15f * (float)i, 0.5f, 1.0f - 0.15f * (float)i);
    glVertex2f(0.1f + 0.8f * (float)(i % 2 ? 1 : -1) * 0.7f, -0.9f + 0.3f * (float)i);
  }
  glEnd();
}

static void triangle_d(void) {
  glBegin(GL_TRIANGLES);
  glColor4f(0.1f, 1.0f, 0.3f, 0.4f); glVertex2f(-1.0f, 0.9f);
  glColor4f(1.0f, 0.5f, 0.0f, 0.8f); glVertex2f(0.9f, 0.8f);
  glColor4f(0.3f, 0.3f, 1.0f, 0.6f); glVertex2f(0.0f, -1.0f);
  glEnd();
}
static void scene_d(void) { blended(triangle_d); } /* blends with each buffer's own pixels */

/* A partial colour mask: the clear goes through Mesa's clear quad. */
static void scene_e(void) {
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClearColor(0.6f, 0.6f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* The double-buffered sequence; each readback named by what it holds. */
static void buffers_double(Window win) {
  glDrawBuffer(GL_BACK);
  scene_a();
  glXSwapBuffers(dpy, win);
  save_readback(GL_FRONT); /* A: the swap made the back the front */
  glDrawBuffer(GL_FRONT);
  scene_b();
  glFlush();
  save_readback(GL_FRONT); /* A+B */
  glDrawBuffer(GL_BACK);
  scene_c();
  save_readback(GL_BACK);  /* C */
  save_readback(GL_FRONT); /* A+B: drawing to the back left it alone */
  glDrawBuffer(GL_FRONT_AND_BACK);
  scene_d();
  scene_e();
  save_readback(GL_BACK);  /* C+D+E */
  save_readback(GL_FRONT); /* A+B+D+E */
  glDrawBuffer(GL_BACK);
  glReadBuffer(GL_FRONT);  /* a copy from the front into the back */
  glRasterPos2f(-1.0f, -1.0f);
  glCopyPixels(kWidth / 4, kHeight / 4, kWidth / 2, kHeight / 2, GL_COLOR);
  save_readback(GL_BACK);  /* C+D+E, front's middle copied to the corner */
  glXSwapBuffers(dpy, win);
  save_readback(GL_FRONT); /* the same, now the front */
}

/* The same drawings on a single colour buffer, redrawn where the double-
 * buffered sequence reads a buffer the other one overwrote. */
static void buffers_reference(void) {
  scene_a();
  save_readback(GL_FRONT);
  scene_b();
  save_readback(GL_FRONT);
  scene_c();
  save_readback(GL_FRONT);
  scene_a(); scene_b();
  save_readback(GL_FRONT);
  scene_c(); scene_d(); scene_e();
  save_readback(GL_FRONT);
  scene_a(); scene_b(); scene_d(); scene_e();
  save_readback(GL_FRONT);
  static unsigned char middle[kWidth / 2 * kHeight / 2 * 4];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glReadPixels(kWidth / 4, kHeight / 4, kWidth / 2, kHeight / 2, GL_RGBA, GL_UNSIGNED_BYTE,
               middle);
  scene_c(); scene_d(); scene_e();
  glRasterPos2f(-1.0f, -1.0f);
  glDrawPixels(kWidth / 2, kHeight / 2, GL_RGBA, GL_UNSIGNED_BYTE, middle);
  save_readback(GL_FRONT);
  save_readback(GL_FRONT);
}

static void run_buffers(int reference) {
  GLXFBConfig config = pick_config(reference ? False : True);
  Window win = make_window(config);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  if (!ctx || !glXMakeContextCurrent(dpy, win, win, ctx)) fail("no context");
  projection();
  if (reference)
    buffers_reference();
  else
    buffers_double(win);
  glXMakeContextCurrent(dpy, None, None, NULL);
  glXDestroyContext(dpy, ctx);
}

/* --- shared-lists --- */

static const GLfloat kStrip[] = {-0.8f, -0.8f, -0.8f, 0.8f, 0.8f, -0.6f, 0.6f, 0.9f};

static GLuint compile_lists(GLuint *buffer) {
  GLuint base = glGenLists(2);
  glNewList(base, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.5f, 0.0f); glVertex2f(-0.9f, -0.9f);
  glColor3f(0.0f, 0.5f, 1.0f); glVertex2f(0.9f, -0.7f);
  glColor3f(0.5f, 1.0f, 0.5f); glVertex2f(0.1f, 0.9f);
  glEnd();
  glEndList();
  glNewList(base + 1, GL_COMPILE); /* state and a call of the first list */
  glShadeModel(GL_FLAT);
  glCallList(base);
  glShadeModel(GL_SMOOTH);
  glEndList();
  glGenBuffers(1, buffer);
  glBindBuffer(GL_ARRAY_BUFFER, *buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof kStrip, kStrip, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return base;
}

/* The shared objects drawn from the current context. */
static void draw_shared(GLuint base, GLuint buffer) {
  projection();
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(base);
  save_readback(GL_FRONT);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(base + 1);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glVertexPointer(2, GL_FLOAT, 0, NULL);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor4f(0.3f, 0.3f, 0.9f, 1.0f);
  glDrawArrays(GL_LINE_STRIP, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  save_readback(GL_FRONT);
  if (!glIsList(base) || !glIsBuffer(buffer)) fail("a shared object is missing");
}

static void run_shared_lists(void) {
  GLXFBConfig config = pick_config(False);
  Window win = make_window(config);
  XVisualInfo *vis = glXGetVisualFromFBConfig(dpy, config);
  GLXContext first = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  if (!first || !glXMakeContextCurrent(dpy, win, win, first)) fail("no context");
  GLuint buffer = 0;
  const GLuint base = compile_lists(&buffer);
  GLXContext second = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, first, True);
  GLXContext third = glXCreateContext(dpy, vis, second, True); /* shares transitively */
  GLXContext alone = glXCreateContext(dpy, vis, NULL, True);
  if (!second || !third || !alone) fail("no sharing context");
  if (!glXMakeCurrent(dpy, win, second)) fail("cannot bind the second context");
  draw_shared(base, buffer);
  if (!glXMakeCurrent(dpy, win, third)) fail("cannot bind the third context");
  draw_shared(base, buffer);
  /* A list deleted in one context is gone from the others. */
  glDeleteLists(base + 1, 1);
  glXMakeCurrent(dpy, win, first);
  if (glIsList(base + 1) || !glIsList(base)) fail("glDeleteLists did not reach the group");
  glXMakeCurrent(dpy, win, alone);
  if (glIsList(base)) fail("a context outside the group sees the list");
  glXMakeCurrent(dpy, None, NULL);
  /* The group outlives the context that made it. */
  glXDestroyContext(dpy, first);
  glXMakeCurrent(dpy, win, third);
  projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(base);
  save_readback(GL_FRONT);
  glXMakeCurrent(dpy, None, NULL);
  glXDestroyContext(dpy, second);
  glXDestroyContext(dpy, third);
  glXDestroyContext(dpy, alone);
  XFree(vis);
}

/* --- xfont --- */

/* Text covers some pixels but not most: the lists were made and drew. */
static void check_text_drawn(void) {
  static unsigned char rgb[kWidth * kHeight * 3];
  glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  int lit = 0;
  for (int i = 0; i < kWidth * kHeight; ++i) lit += rgb[3 * i] > 128;
  if (lit < 100 || lit > kWidth * kHeight / 2) fail("the text did not draw");
}

/* A font id that is no font: GL_INVALID_VALUE (Mesa), and no list is made. */
static void check_bad_font(void) {
  const GLuint list = glGenLists(1);
  glXUseXFont((Font)0x7fffffe, 65, 1, (int)list);
  if (glGetError() != GL_INVALID_VALUE) fail("a bad font gave no GL_INVALID_VALUE");
  glXMakeContextCurrent(dpy, None, None, NULL);
  glXUseXFont((Font)0x7fffffe, 65, 1, (int)list);  /* no context: nothing happens */
}

/* The raster position's x after `text`, drawn from x = 10. */
static float advance_of(const char *text) {
  GLfloat pos[4];
  glWindowPos2i(10, 10);
  glCallLists((GLsizei)strlen(text), GL_UNSIGNED_BYTE, text);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  return pos[0];
}

/* Each glyph moves the raster position by its width, the inkless space
 * too (not checked on Mesa, see run_xfont). */
static void check_advances(const XFontStruct *font) {
  const XCharStruct *space =
      font->per_char ? &font->per_char[' ' - font->min_char_or_byte2] : &font->min_bounds;
  if (advance_of("A A") - advance_of("AA") != (float)space->width)
    fail("the space glyph's list does not advance by its width");
}

static void run_xfont(int reference) {
  GLXFBConfig config = pick_config(False);
  Window win = make_window(config);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  if (!ctx || !glXMakeContextCurrent(dpy, win, win, ctx)) fail("no context");
  XFontStruct *font = XLoadQueryFont(dpy, "fixed");
  if (!font) fail("no font 'fixed'");
  const GLuint base = glGenLists(128);
  glXUseXFont(font->fid, 32, 96, base + 32);
  /* Mesa 22.3.6 cannot compile the empty glBitmap of a glyph without ink
   * (space, and glyphs the font lacks): GL_OUT_OF_MEMORY, and the list
   * does not advance. FixedGL keeps the advance, as the GLX spec says. */
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR && !(reference && error == GL_OUT_OF_MEMORY))
    fail("glXUseXFont raised a GL error");
  projection();
  glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glListBase(base);
  /* No spaces: Mesa's lists of inkless glyphs do not advance. */
  static const char *lines[] = {"FixedGL", "glXUseXFont", "{|}~!@#$%^&*()", "0123456789"};
  for (int i = 0; i < 4; ++i) {
    glColor3f(1.0f, 1.0f - 0.2f * (float)i, 0.3f * (float)i);
    glWindowPos2i(2 - i, kHeight - 14 - 18 * i); /* the first starts left of the window */
    glCallLists((GLsizei)strlen(lines[i]), GL_UNSIGNED_BYTE, lines[i]);
  }
  check_text_drawn();
  save_readback(GL_FRONT);
  if (!reference) check_advances(font);
  /* A second font at an odd first glyph, drawn through the raster position
   * the first lists advanced. */
  XFontStruct *big = XLoadQueryFont(dpy, "-*-*-*-*-*-*-20-*-*-*-*-*-iso8859-1");
  if (big) {
    const GLuint big_base = glGenLists(256);
    glXUseXFont(big->fid, 65, 26, big_base + 65);
    glListBase(big_base);
    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(1, 30);
    glCallLists(7, GL_UNSIGNED_BYTE, "XYZABCW");
    XFreeFont(dpy, big);
  }
  save_readback(GL_FRONT);
  XFreeFont(dpy, font);
  check_bad_font();
  glXDestroyContext(dpy, ctx);
}

/* --- accum --- */

/* The window's pixels as X shows them (XGetImage), as the next frame. */
static void save_window(Window win) {
  static unsigned char rgb[kWidth * kHeight * 3];
  char path[512];
  XImage *img = XGetImage(dpy, win, 0, 0, kWidth, kHeight, AllPlanes, ZPixmap);
  if (!img) fail("XGetImage failed");
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const unsigned long p = XGetPixel(img, x, y);
      unsigned char *out = rgb + 3 * (y * kWidth + x);
      out[0] = (unsigned char)(p >> 16), out[1] = (unsigned char)(p >> 8), out[2] = (unsigned char)p;
    }
  XDestroyImage(img);
  snprintf(path, sizeof path, "%s/frame_%05d.ppm", out_dir, next_image++);
  FILE *f = fopen(path, "wb");
  if (!f) fail("cannot write the output");
  fprintf(f, "P6\n%d %d\n255\n", kWidth, kHeight);
  fwrite(rgb, 1, sizeof rgb, f);
  fclose(f);
}

static GLXFBConfig pick_accum_config(void) {
  const int attribs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                         GLX_DOUBLEBUFFER, True, GLX_ACCUM_RED_SIZE, 16, GLX_ACCUM_GREEN_SIZE, 16,
                         GLX_ACCUM_BLUE_SIZE, 16, GLX_ACCUM_ALPHA_SIZE, 16, None};
  int n = 0;
  GLXFBConfig *configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
  if (!configs || n == 0) fail("no FBConfig with an accumulation buffer");
  GLXFBConfig c = configs[0];
  XFree(configs);
  return c;
}

/* Mesa's OSMesa copies its buffer out at glFlush/glFinish only when a draw
 * (not glAccum) touched it since the last copy (st_manager_flush_frontbuffer
 * checks `defined`): a point drawn after GL_RETURN makes the reference show
 * what GL_RETURN wrote. */
static void mark_drawn(void) {
  glBegin(GL_POINTS);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 0.0f);
  glEnd();
}

/* Scaling and biasing what is accumulated, then GL_RETURN. */
static void accum_finish(void) {
  glAccum(GL_MULT, 0.9f);
  glAccum(GL_ADD, 0.05f);
  glAccum(GL_RETURN, 1.0f);
}

/* A frame mixed in the accumulation buffer of a double-buffered window:
 * GL_LOAD from the front (the last frame shown), GL_ACCUM from the back,
 * GL_RETURN into the back, shown by the swap, then GL_RETURN into both. */
static void accum_double(Window win) {
  glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glDrawBuffer(GL_BACK);
  scene_a();
  glXSwapBuffers(dpy, win);
  scene_c();
  glReadBuffer(GL_FRONT);
  glAccum(GL_LOAD, 0.5f);
  glReadBuffer(GL_BACK);
  glAccum(GL_ACCUM, 0.5f);
  accum_finish();
  save_readback(GL_BACK);
  glXSwapBuffers(dpy, win);
  save_window(win);
  glAccum(GL_RETURN, 1.0f); /* the back again: a swap leaves it undefined */
  glDrawBuffer(GL_FRONT_AND_BACK);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 5, kWidth / 2, kHeight / 2);
  glAccum(GL_RETURN, 0.6f);
  glDisable(GL_SCISSOR_TEST);
  mark_drawn();
  glFlush();
  save_readback(GL_BACK);
  save_readback(GL_FRONT);
  save_window(win);
}

/* The same on Mesa, whose OSMesa buffer behind the GLX layer is one colour
 * buffer: each accumulation reads the scene drawn just before. */
static void accum_reference(Window win) {
  glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_ACCUM_BUFFER_BIT);
  scene_a();
  glAccum(GL_LOAD, 0.5f);
  scene_c();
  glAccum(GL_ACCUM, 0.5f);
  accum_finish();
  save_readback(GL_BACK);
  glXSwapBuffers(dpy, win);
  save_window(win);
  glAccum(GL_RETURN, 1.0f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 5, kWidth / 2, kHeight / 2);
  glAccum(GL_RETURN, 0.6f);
  glDisable(GL_SCISSOR_TEST);
  mark_drawn();
  glXSwapBuffers(dpy, win); /* the reference's way to show its one buffer */
  save_readback(GL_BACK);
  save_readback(GL_FRONT);
  save_window(win);
}

static void run_accum(int reference) {
  GLXFBConfig config = pick_accum_config();
  Window win = make_window(config);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  GLint bits = 0;
  if (!ctx || !glXMakeContextCurrent(dpy, win, win, ctx)) fail("no context");
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  if (bits != 16) fail("the context has no 16-bit accumulation buffer");
  projection();
  if (reference)
    accum_reference(win);
  else
    accum_double(win);
  if (glGetError() != GL_NO_ERROR) fail("GL error in the accum case");
  glXMakeContextCurrent(dpy, None, None, NULL);
  glXDestroyContext(dpy, ctx);
}

/* --- swap-thread --- */

/* A window drawn by a context current in another thread and swapped by the
 * main thread, which has no context (GLX 1.4 section 3.3.10): each swap
 * shows what the other thread finished. */
struct swap_thread {
  Window win;
  GLXFBConfig config;
  pthread_mutex_t lock;
  pthread_cond_t changed;
  int frames_drawn, frames_swapped;
};

static void wait_for(struct swap_thread *s, const int *counter, int value) {
  pthread_mutex_lock(&s->lock);
  while (*counter < value) pthread_cond_wait(&s->changed, &s->lock);
  pthread_mutex_unlock(&s->lock);
}

static void bump(struct swap_thread *s, int *counter) {
  pthread_mutex_lock(&s->lock);
  ++*counter;
  pthread_cond_broadcast(&s->changed);
  pthread_mutex_unlock(&s->lock);
}

static void *swap_thread_draw(void *p) {
  struct swap_thread *s = p;
  GLXContext ctx = glXCreateNewContext(dpy, s->config, GLX_RGBA_TYPE, NULL, True);
  if (!ctx || !glXMakeContextCurrent(dpy, s->win, s->win, ctx)) fail("no context");
  projection();
  void (*scenes[])(void) = {scene_a, scene_c};
  for (int i = 0; i < 2; ++i) {
    scenes[i]();
    if (i == 1) scene_b();
    glFinish();
    bump(s, &s->frames_drawn);
    wait_for(s, &s->frames_swapped, i + 1);
  }
  glXMakeContextCurrent(dpy, None, None, NULL);
  glXDestroyContext(dpy, ctx);
  return NULL;
}

static void run_swap_thread(void) {
  struct swap_thread s;
  pthread_t t;
  s.config = pick_config(True);
  s.win = make_window(s.config);
  s.frames_drawn = s.frames_swapped = 0;
  pthread_mutex_init(&s.lock, NULL);
  pthread_cond_init(&s.changed, NULL);
  if (pthread_create(&t, NULL, swap_thread_draw, &s) != 0) fail("no thread");
  for (int i = 0; i < 2; ++i) {
    wait_for(&s, &s.frames_drawn, i + 1);
    glXSwapBuffers(dpy, s.win);
    XSync(dpy, False);
    save_window(s.win);
    bump(&s, &s.frames_swapped);
  }
  pthread_join(t, NULL);
  pthread_mutex_destroy(&s.lock);
  pthread_cond_destroy(&s.changed);
}

int main(int argc, char **argv) {
  if (argc < 3) fail("usage: glx_compare CASE OUT [--reference]");
  out_dir = argv[2];
  const int reference = argc > 3 && strcmp(argv[3], "--reference") == 0;
  XInitThreads(); /* swap-thread binds in a second thread */
  dpy = XOpenDisplay(NULL);
  if (!dpy) fail("no display");
  if (strcmp(argv[1], "buffers") == 0)
    run_buffers(reference);
  else if (strcmp(argv[1], "shared-lists") == 0)
    run_shared_lists();
  else if (strcmp(argv[1], "xfont") == 0)
    run_xfont(reference);
  else if (strcmp(argv[1], "accum") == 0)
    run_accum(reference);
  else if (strcmp(argv[1], "swap-thread") == 0)
    run_swap_thread();
  else
    fail("unknown case");
  XCloseDisplay(dpy);
  return 0;
}
