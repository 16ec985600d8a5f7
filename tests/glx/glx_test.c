/* GLX unit test: a real X program linked with -lGL, run on FixedGL under
 * Xvfb. Checks visuals, FBConfigs and their attributes, binding, drawing and
 * presentation (read back from the window with XGetImage), the framebuffer
 * following a resized window, single-buffered windows, pixmaps, pbuffers,
 * glXGetProcAddress against dlsym, glXCopyContext, and X errors (no
 * display, a window destroyed under a current context) that must not
 * crash. */
#define _GNU_SOURCE
#include <GL/glx.h>
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond)                                                   \
  do {                                                                \
    if (!(cond)) {                                                    \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                     \
    }                                                                 \
  } while (0)

static Display *dpy;

static int config_attrib(GLXFBConfig c, int attribute) {
  int value = -12345;
  CHECK(glXGetFBConfigAttrib(dpy, c, attribute, &value) == Success);
  return value;
}

static int visual_attrib(XVisualInfo *vis, int attribute) {
  int value = -12345;
  CHECK(glXGetConfig(dpy, vis, attribute, &value) == Success);
  return value;
}

static Window make_window(XVisualInfo *vis, int w, int h) {
  XSetWindowAttributes attrs;
  Window root = RootWindow(dpy, vis->screen);
  attrs.colormap = XCreateColormap(dpy, root, vis->visual, AllocNone);
  attrs.border_pixel = 0;
  attrs.background_pixel = 0;
  Window win = XCreateWindow(dpy, root, 0, 0, (unsigned)w, (unsigned)h, 0, vis->depth,
                             InputOutput, vis->visual,
                             CWColormap | CWBorderPixel | CWBackPixel, &attrs);
  XMapWindow(dpy, win);
  XSync(dpy, False);
  return win;
}

/* The pixel X shows at (x, y) (top-left origin), as 0xRRGGBB. */
static unsigned long shown_pixel(Drawable d, int x, int y) {
  XImage *img = XGetImage(dpy, d, x, y, 1, 1, AllPlanes, ZPixmap);
  unsigned long p;
  if (!img) return 0xdeadbeef;
  p = XGetPixel(img, 0, 0) & 0xffffff;
  XDestroyImage(img);
  return p;
}

static void clear_to(float r, float g, float b) {
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* A green quad over the left half, in window coordinates of a w x h window. */
static void draw_left_half_green(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glVertex2i(0, 0);
  glVertex2i(w / 2, 0);
  glVertex2i(w / 2, h);
  glVertex2i(0, h);
  glEnd();
}

static void check_versions(void) {
  int major = 0, minor = 0, error_base, event_base;
  const char *ext = glXQueryExtensionsString(dpy, DefaultScreen(dpy));
  CHECK(glXQueryExtension(dpy, &error_base, &event_base));
  CHECK(glXQueryVersion(dpy, &major, &minor));
  CHECK(major == 1 && minor >= 3);
  CHECK(ext && strstr(ext, "GLX_ARB_get_proc_address"));
  CHECK(ext && !strstr(ext, "GLX_ARB_create_context"));
  CHECK(glXGetClientString(dpy, GLX_VENDOR) != NULL);
  CHECK(glXQueryServerString(dpy, DefaultScreen(dpy), GLX_VERSION) != NULL);
}

static void check_no_display(void) {
  int attribs[] = {GLX_RGBA, None}, n = -1, major;
  CHECK(glXChooseVisual(NULL, 0, attribs) == NULL);
  CHECK(!glXQueryVersion(NULL, &major, &major));
  CHECK(!glXQueryExtension(NULL, NULL, NULL));
  CHECK(glXGetFBConfigs(NULL, 0, &n) == NULL && n == 0);
  CHECK(glXCreateNewContext(NULL, NULL, GLX_RGBA_TYPE, NULL, True) == NULL);
  CHECK(!glXMakeCurrent(NULL, 1234, (GLXContext)8));
  CHECK(!glXMakeContextCurrent(NULL, 1234, 1235, (GLXContext)8));
  CHECK(!glXMakeCurrentReadSGI(NULL, 1234, None, NULL));
  glXSwapBuffers(NULL, 1234);
  glXCopySubBufferMESA(NULL, 1234, 0, 0, 1, 1);
  glXDestroyWindow(NULL, 1234);
  glXQueryDrawable(NULL, None, GLX_WIDTH, (unsigned int *)&n);
}

static void check_visuals(void) {
  int dbl[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, 1,
               GLX_STENCIL_SIZE, 1, None};
  int sgl[] = {GLX_RGBA, None};
  int ci[] = {GLX_BUFFER_SIZE, 8, None};
  XVisualInfo *vis = glXChooseVisual(dpy, DefaultScreen(dpy), dbl);
  CHECK(vis != NULL);
  if (vis) {
    CHECK(vis->depth == 24 && vis->class == TrueColor);
    CHECK(visual_attrib(vis, GLX_USE_GL) == True);
    CHECK(visual_attrib(vis, GLX_RGBA) == True);
    CHECK(visual_attrib(vis, GLX_DOUBLEBUFFER) == True);
    CHECK(visual_attrib(vis, GLX_RED_SIZE) == 8);
    CHECK(visual_attrib(vis, GLX_ALPHA_SIZE) == 8);
    CHECK(visual_attrib(vis, GLX_DEPTH_SIZE) == 24);
    CHECK(visual_attrib(vis, GLX_STENCIL_SIZE) == 8);
    XFree(vis);
  }
  vis = glXChooseVisual(dpy, DefaultScreen(dpy), sgl);
  CHECK(vis != NULL);
  if (vis) {
    CHECK(visual_attrib(vis, GLX_DOUBLEBUFFER) == False);
    CHECK(visual_attrib(vis, GLX_DEPTH_SIZE) == 0);
    XFree(vis);
  }
  CHECK(glXChooseVisual(dpy, DefaultScreen(dpy), ci) == NULL); /* no colour index */
}

static void check_fbconfig(GLXFBConfig c, int *ids_seen) {
  XVisualInfo *vis = glXGetVisualFromFBConfig(dpy, c);
  const int id = config_attrib(c, GLX_FBCONFIG_ID);
  CHECK(id > 0 && id < 64 && !ids_seen[id]);
  if (id > 0 && id < 64) ids_seen[id] = 1;
  CHECK(config_attrib(c, GLX_RENDER_TYPE) & GLX_RGBA_BIT);
  CHECK(config_attrib(c, GLX_DRAWABLE_TYPE) & GLX_WINDOW_BIT);
  CHECK(config_attrib(c, GLX_DRAWABLE_TYPE) & GLX_PBUFFER_BIT);
  CHECK(config_attrib(c, GLX_X_RENDERABLE) == True);
  CHECK(config_attrib(c, GLX_X_VISUAL_TYPE) == GLX_TRUE_COLOR);
  CHECK(config_attrib(c, GLX_CONFIG_CAVEAT) == GLX_NONE);
  CHECK(config_attrib(c, GLX_RED_SIZE) == 8 && config_attrib(c, GLX_BLUE_SIZE) == 8);
  CHECK(vis != NULL);
  if (!vis) return;
  CHECK((int)vis->visualid == config_attrib(c, GLX_VISUAL_ID));
  /* The visual names this config back: glXGetConfig agrees with it. */
  CHECK(visual_attrib(vis, GLX_DOUBLEBUFFER) == config_attrib(c, GLX_DOUBLEBUFFER));
  CHECK(visual_attrib(vis, GLX_STENCIL_SIZE) == config_attrib(c, GLX_STENCIL_SIZE));
  XFree(vis);
}

static void check_fbconfigs(void) {
  int n = 0, i, ids_seen[64] = {0}, dont_care_depth = 0;
  int depth24 = 0, stencil8 = 0, no_stencil = 0, singles = 0, doubles = 0;
  /* glretrace's request: RGBA8 with depth and stencil, double-buffered. */
  const int retrace[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                         GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                         GLX_ALPHA_SIZE, 8, GLX_DEPTH_SIZE, 1, GLX_STENCIL_SIZE, 1,
                         GLX_DOUBLEBUFFER, True, None};
  GLXFBConfig *all = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n), *chosen;
  CHECK(all != NULL && n >= 4);
  for (i = 0; all && i < n; ++i) {
    check_fbconfig(all[i], ids_seen);
    depth24 += config_attrib(all[i], GLX_DEPTH_SIZE) == 24;
    stencil8 += config_attrib(all[i], GLX_STENCIL_SIZE) == 8;
    no_stencil += config_attrib(all[i], GLX_STENCIL_SIZE) == 0;
    doubles += config_attrib(all[i], GLX_DOUBLEBUFFER) == True;
    singles += config_attrib(all[i], GLX_DOUBLEBUFFER) == False;
  }
  CHECK(depth24 >= 4 && stencil8 >= 2 && no_stencil >= 2 && singles >= 2 && doubles >= 2);
  if (all) XFree(all);
  chosen = glXChooseFBConfig(dpy, DefaultScreen(dpy), retrace, &n);
  CHECK(chosen != NULL && n >= 1);
  if (chosen) {
    CHECK(config_attrib(chosen[0], GLX_DOUBLEBUFFER) == True);
    CHECK(config_attrib(chosen[0], GLX_DEPTH_SIZE) == 24);
    CHECK(config_attrib(chosen[0], GLX_STENCIL_SIZE) == 8);
    XFree(chosen);
  }
  {
    const int any_depth[] = {GLX_DEPTH_SIZE, (int)GLX_DONT_CARE, None};
    chosen = glXChooseFBConfig(dpy, DefaultScreen(dpy), any_depth, &dont_care_depth);
    CHECK(chosen != NULL && dont_care_depth >= 4);
    if (chosen) XFree(chosen);
  }
}

static GLXFBConfig pick_config(int double_buffer) {
  const int attribs[] = {GLX_DOUBLEBUFFER, double_buffer, GLX_DEPTH_SIZE, 24,
                         GLX_STENCIL_SIZE, 8, None};
  int n = 0;
  GLXFBConfig *list = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n), c = NULL;
  if (list && n > 0) c = list[0];
  if (list) XFree(list);
  return c;
}

static void check_procs(void) {
  static const char *names[] = {"glBegin", "glVertex3f", "glClear", "glDrawElements",
                                "glReadPixels", "glXSwapBuffers", "glXGetProcAddressARB",
                                "glXCreateNewContext"};
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
    void *by_dlsym = dlsym(RTLD_DEFAULT, names[i]);
    void (*by_glx)(void) = glXGetProcAddress((const GLubyte *)names[i]);
    CHECK(by_dlsym != NULL);
    CHECK((void *)by_glx == by_dlsym);
    CHECK((void *)glXGetProcAddressARB((const GLubyte *)names[i]) == by_dlsym);
  }
  CHECK(glXGetProcAddress((const GLubyte *)"glNoSuchFunctionAnywhere") == NULL);
}

/* Draw, swap, read back both through GL and from the window. */
static void check_double_buffered(Window win, GLXContext ctx, int w, int h) {
  GLubyte px[4] = {0};
  CHECK(glXMakeContextCurrent(dpy, win, win, ctx));
  CHECK(glXGetCurrentContext() == ctx);
  CHECK(glXGetCurrentDrawable() == win && glXGetCurrentReadDrawable() == win);
  CHECK(glXGetCurrentDisplay() == dpy);
  CHECK(glXIsDirect(dpy, ctx));
  {
    GLint draw = 0, read = 0;
    GLboolean dbl = GL_FALSE;
    glGetIntegerv(GL_DRAW_BUFFER, &draw);
    glGetIntegerv(GL_READ_BUFFER, &read);
    glGetBooleanv(GL_DOUBLEBUFFER, &dbl);
    CHECK(draw == GL_BACK && read == GL_BACK && dbl);
    glDrawBuffer(GL_FRONT);
    glDrawBuffer(GL_BACK);
    CHECK(glGetError() == GL_NO_ERROR);
  }
  clear_to(1.0f, 0.0f, 0.0f);
  draw_left_half_green(w, h);
  glReadPixels(w / 4, h / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[0] == 0 && px[1] == 255 && px[2] == 0);
  glReadPixels(3 * w / 4, h / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[0] == 255 && px[1] == 0 && px[2] == 0);
  glXSwapBuffers(dpy, win);
  CHECK(shown_pixel(win, w / 4, h / 2) == 0x00ff00);
  CHECK(shown_pixel(win, 3 * w / 4, h / 2) == 0xff0000);
  /* Row 0 of the window is the top: a quad over the bottom rows in GL shows
   * at the bottom of the window. */
  glColor3f(0.0f, 0.0f, 1.0f);
  glRecti(0, 0, w, 2);
  glXSwapBuffers(dpy, win);
  CHECK(shown_pixel(win, 3 * w / 4, h - 1) == 0x0000ff);
  CHECK(shown_pixel(win, 3 * w / 4, 0) == 0xff0000);
  CHECK(glGetError() == GL_NO_ERROR);
}

/* The red channel GL reads at (x, y) from `buffer`. */
static int red_at(GLenum buffer, int x, int y) {
  GLubyte px[4] = {0};
  glReadBuffer(buffer);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  return px[0];
}

/* The colour and depth buffers are the drawable's: two contexts bound to
 * one window draw into the same pixels, and one context bound to two
 * windows keeps each window's pixels, front and back. The front holds what
 * the swap showed. */
static void check_drawable_buffers(Window win, GLXContext ctx, GLXFBConfig config,
                                   XVisualInfo *vis, int w, int h) {
  Window other = make_window(vis, w, h);
  GLXContext a = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  GLXContext b = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  CHECK(a && b && glXMakeCurrent(dpy, win, a));
  clear_to(1.0f, 0.0f, 0.0f);
  glXSwapBuffers(dpy, win);
  /* A front never used: the back keeps its image across the swap, as under
   * Mesa's xlib driver (programs that draw incrementally rely on it). */
  CHECK(red_at(GL_BACK, 1, 1) == 255);
  clear_to(0.5f, 0.0f, 0.0f); /* win: front red, back half red */
  CHECK(glXMakeCurrent(dpy, win, b));
  CHECK(red_at(GL_BACK, 1, 1) == 128 && red_at(GL_FRONT, 1, 1) == 255);
  CHECK(glXMakeCurrent(dpy, other, b));
  clear_to(0.25f, 1.0f, 0.0f);
  CHECK(red_at(GL_BACK, 1, 1) == 64);
  CHECK(glXMakeCurrent(dpy, win, b));
  CHECK(red_at(GL_BACK, 1, 1) == 128 && red_at(GL_FRONT, 1, 1) == 255);
  CHECK(glXMakeCurrent(dpy, win, ctx)); /* as the checks after this one expect */
  glXDestroyContext(dpy, a);
  glXDestroyContext(dpy, b);
  XDestroyWindow(dpy, other);
  CHECK(glGetError() == GL_NO_ERROR);
}

/* The framebuffer follows the window: at glViewport, and at a swap. */
static void check_resize(Window win, int w, int h) {
  const int w2 = w + 60, h2 = h + 40, w3 = w + 10, h3 = h + 90;
  unsigned int qw = 0, qh = 0;
  GLubyte px[4] = {0};
  XResizeWindow(dpy, win, (unsigned)w2, (unsigned)h2);
  XSync(dpy, False);
  glXQueryDrawable(dpy, win, GLX_WIDTH, &qw);
  glXQueryDrawable(dpy, win, GLX_HEIGHT, &qh);
  CHECK(qw == (unsigned)w2 && qh == (unsigned)h2);
  glViewport(0, 0, w2, h2); /* glretrace's order: resize, then glViewport */
  clear_to(0.0f, 0.0f, 1.0f);
  glReadPixels(w2 - 1, h2 - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[2] == 255 && px[0] == 0);
  glXSwapBuffers(dpy, win);
  CHECK(shown_pixel(win, w2 - 1, h2 - 1) == 0x0000ff);
  /* Without glViewport: the swap notices, and the next frame has the size. */
  XResizeWindow(dpy, win, (unsigned)w3, (unsigned)h3);
  XSync(dpy, False);
  glXSwapBuffers(dpy, win);
  clear_to(1.0f, 1.0f, 0.0f);
  glXSwapBuffers(dpy, win);
  CHECK(shown_pixel(win, w3 - 1, h3 - 1) == 0xffff00);
}

static void check_single_buffered(void) {
  GLXFBConfig c = pick_config(False);
  XVisualInfo *vis = c ? glXGetVisualFromFBConfig(dpy, c) : NULL;
  GLXContext ctx = c ? glXCreateNewContext(dpy, c, GLX_RGBA_TYPE, NULL, True) : NULL;
  Window win;
  CHECK(vis && ctx);
  if (!vis || !ctx) return;
  win = make_window(vis, 64, 48);
  CHECK(glXMakeCurrent(dpy, win, ctx));
  {
    GLint draw = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &draw);
    CHECK(draw == GL_FRONT);
  }
  clear_to(0.0f, 1.0f, 1.0f);
  glFlush(); /* single-buffered: glFlush shows the image */
  CHECK(shown_pixel(win, 10, 10) == 0x00ffff);
  CHECK(glXMakeCurrent(dpy, None, NULL));
  CHECK(glXGetCurrentContext() == NULL);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  XFree(vis);
}

static void check_pixmap_and_pbuffer(void) {
  GLXFBConfig c = pick_config(False);
  const int pb_attribs[] = {GLX_PBUFFER_WIDTH, 40, GLX_PBUFFER_HEIGHT, 30, None};
  GLXContext ctx = c ? glXCreateNewContext(dpy, c, GLX_RGBA_TYPE, NULL, True) : NULL;
  Pixmap pixmap;
  GLXPixmap glx_pixmap;
  GLXPbuffer pbuffer;
  unsigned int width = 0;
  GLubyte px[4] = {0};
  CHECK(ctx != NULL);
  if (!ctx) return;
  pixmap = XCreatePixmap(dpy, RootWindow(dpy, DefaultScreen(dpy)), 32, 16, 24);
  glx_pixmap = glXCreatePixmap(dpy, c, pixmap, NULL);
  CHECK(glx_pixmap != None);
  CHECK(glXMakeCurrent(dpy, glx_pixmap, ctx));
  clear_to(1.0f, 0.0f, 1.0f);
  glFinish();
  CHECK(shown_pixel(pixmap, 31, 15) == 0xff00ff);
  pbuffer = glXCreatePbuffer(dpy, c, pb_attribs);
  CHECK(pbuffer != None);
  CHECK(glXMakeCurrent(dpy, pbuffer, ctx));
  glXQueryDrawable(dpy, pbuffer, GLX_WIDTH, &width);
  CHECK(width == 40);
  clear_to(0.0f, 0.5f, 0.0f);
  glReadPixels(39, 29, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[1] == 128 && px[0] == 0);
  CHECK(glXMakeCurrent(dpy, None, NULL));
  glXDestroyPbuffer(dpy, pbuffer);
  glXDestroyPixmap(dpy, glx_pixmap);
  XFreePixmap(dpy, pixmap);
  glXDestroyContext(dpy, ctx);
}

/* The last X error the handler saw; main installs the handler, since GLX
 * reports failures such as a failed glXMakeCurrent as X errors. */
static XErrorEvent last_error;
static int error_count = 0;
static int record_error(Display *d, XErrorEvent *e) {
  (void)d;
  last_error = *e;
  ++error_count;
  return 0;
}

/* Exactly one X error since the last call, `code` of GLX request `minor`. */
static int expect_error_of(int code, int minor) {
  int glx_major = 0, first_event = 0, first_error = 0;
  XQueryExtension(dpy, "GLX", &glx_major, &first_event, &first_error);
  const int ok = error_count == 1 && last_error.error_code == code &&
                 last_error.request_code == glx_major && last_error.minor_code == minor;
  if (!ok)
    fprintf(stderr, "X errors: %d, last code %d minor %d (wanted code %d minor %d)\n",
            error_count, last_error.error_code, last_error.minor_code, code, minor);
  error_count = 0;
  return ok;
}

static int glx_error(int glx_code) {
  int major = 0, first_event = 0, first_error = 0;
  XQueryExtension(dpy, "GLX", &major, &first_event, &first_error);
  return first_error + glx_code;
}

enum { kGLXBadContext = 0, kGLXBadDrawable = 2 };
enum { kMakeCurrent = 5, kCopyContext = 10, kSwapBuffers = 11, kVendorPrivateWithReply = 17,
       kMakeContextCurrent = 26 };

static int expect_x_error(int code, int glx_major) {
  (void)glx_major;
  return expect_error_of(code, kCopyContext);
}

/* Contexts are current per thread (GLX 1.3 section 3.3.7). */
struct thread_args {
  GLXContext main_ctx;
  GLXFBConfig config;
};

static void *other_thread(void *p) {
  struct thread_args *a = p;
  const int pb_attribs[] = {GLX_PBUFFER_WIDTH, 8, GLX_PBUFFER_HEIGHT, 8, None};
  GLXPbuffer pb = glXCreatePbuffer(dpy, a->config, pb_attribs);
  GLXContext mine = glXCreateNewContext(dpy, a->config, GLX_RGBA_TYPE, NULL, True);
  GLubyte px[4] = {0};
  CHECK(glXGetCurrentContext() == NULL);
  CHECK(!glXMakeCurrent(dpy, pb, a->main_ctx)); /* current on the main thread */
  CHECK(expect_error_of(BadAccess, kMakeCurrent));
  CHECK(glXMakeCurrent(dpy, pb, mine));
  clear_to(0.0f, 0.0f, 1.0f);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[2] == 255);
  CHECK(glXMakeCurrent(dpy, None, NULL));
  glXDestroyContext(dpy, mine);
  glXDestroyPbuffer(dpy, pb);
  return NULL;
}

static void check_threads(Window win, GLXContext ctx, GLXFBConfig config) {
  struct thread_args a;
  pthread_t t;
  GLubyte px[4] = {0};
  a.main_ctx = ctx;
  a.config = config;
  clear_to(1.0f, 0.0f, 0.0f);
  CHECK(pthread_create(&t, NULL, other_thread, &a) == 0);
  pthread_join(t, NULL);
  CHECK(glXGetCurrentContext() == ctx && glXGetCurrentDrawable() == win);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[0] == 255 && px[2] == 0);
}

/* A window destroyed under a current context: drawing and swapping go on
 * without a crash, binding it again fails, releasing works. */
static void check_destroyed_window(Window win, GLXContext ctx) {
  XDestroyWindow(dpy, win);
  XSync(dpy, False);
  clear_to(0.5f, 0.5f, 0.5f);
  draw_left_half_green(10, 10);
  glXSwapBuffers(dpy, win);
  glFinish();
  CHECK(!glXMakeCurrent(dpy, win, ctx));
  CHECK(expect_error_of(glx_error(kGLXBadDrawable), kMakeCurrent));
  CHECK(glXMakeCurrent(dpy, None, NULL));
  glXDestroyContext(dpy, ctx);
}

/* The colour GL reads at (x, y) from the read drawable's `buffer`, as
 * 0xRRGGBB. */
static unsigned long rgb_at(GLenum buffer, int x, int y) {
  GLubyte px[4] = {0};
  glReadBuffer(buffer);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  return (unsigned long)px[0] << 16 | (unsigned long)px[1] << 8 | px[2];
}

static float depth_at(int x, int y) {
  GLfloat z = -1.0f;
  glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
  return z;
}

static int near_depth(float have, float want) { return have > want - 1e-5f && have < want + 1e-5f; }

static int near_byte(unsigned long rgb, int shift, int want) {
  const int have = (int)(rgb >> shift & 0xff);
  return have >= want - 1 && have <= want + 1;
}

static GLXPbuffer make_pbuffer(GLXFBConfig c, int w, int h) {
  const int attribs[] = {GLX_PBUFFER_WIDTH, w, GLX_PBUFFER_HEIGHT, h, None};
  return glXCreatePbuffer(dpy, c, attribs);
}

static void clear_drawable(GLXDrawable d, GLXContext ctx, float r, float g, float b,
                           float depth) {
  CHECK(glXMakeContextCurrent(dpy, d, d, ctx));
  glClearDepth(depth);
  clear_to(r, g, b);
}

/* A read drawable beside the draw drawable (GLX 1.3 glXMakeContextCurrent,
 * GLX_SGI_make_current_read): glReadPixels, glCopyPixels and glAccum's
 * GL_LOAD/GL_ACCUM read it, drawing and GL_RETURN go to the draw drawable.
 * The expected values are the clear colours each drawable was given. */
static void check_read_drawable(void) {
  const int attribs[] = {GLX_DOUBLEBUFFER, True, GLX_ACCUM_RED_SIZE, 16,
                         GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, None};
  int n = 0;
  GLXFBConfig *list = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
  GLXFBConfig c = list && n > 0 ? list[0] : NULL;
  if (list) XFree(list);
  CHECK(c != NULL);
  if (!c) return;
  CHECK(config_attrib(c, GLX_ACCUM_GREEN_SIZE) == 16 &&
        config_attrib(c, GLX_ACCUM_ALPHA_SIZE) == 16);
  GLXContext ctx = glXCreateNewContext(dpy, c, GLX_RGBA_TYPE, NULL, True);
  GLXPbuffer a = make_pbuffer(c, 32, 24), b = make_pbuffer(c, 32, 24);
  GLXPbuffer small = make_pbuffer(c, 16, 12);
  CHECK(ctx && a && b && small);
  clear_drawable(small, ctx, 0.0f, 1.0f, 0.0f, 0.5f);
  clear_drawable(b, ctx, 0.0f, 0.0f, 1.0f, 0.25f);
  clear_drawable(a, ctx, 1.0f, 0.0f, 0.0f, 1.0f);
  CHECK(glXMakeContextCurrent(dpy, a, b, ctx));
  CHECK(glXGetCurrentDrawable() == a && glXGetCurrentReadDrawable() == b);
  CHECK(rgb_at(GL_BACK, 5, 5) == 0x0000ff && near_depth(depth_at(5, 5), 0.25f));
  /* b's corner copied into a's: a shows it once read from itself. */
  glWindowPos2i(0, 0);
  glCopyPixels(0, 0, 8, 8, GL_COLOR);
  glReadBuffer(GL_BACK);
  glAccum(GL_LOAD, 0.5f); /* half of b's blue */
  CHECK(glXMakeContextCurrent(dpy, a, a, ctx));
  CHECK(rgb_at(GL_BACK, 3, 3) == 0x0000ff && rgb_at(GL_BACK, 20, 20) == 0xff0000);
  glAccum(GL_ACCUM, 0.5f); /* and half of a's own pixels */
  glAccum(GL_RETURN, 1.0f);
  {
    const unsigned long mixed = rgb_at(GL_BACK, 20, 20), corner = rgb_at(GL_BACK, 3, 3);
    CHECK(near_byte(mixed, 16, 128) && near_byte(mixed, 0, 128) && near_byte(mixed, 8, 0));
    CHECK(near_byte(corner, 16, 0) && near_byte(corner, 0, 255));
  }
  /* A read drawable of another size: read at the same window coordinates;
   * glAccum leaves the accumulation buffer alone where it has no pixel. */
  CHECK(glXMakeContextCurrent(dpy, a, small, ctx));
  CHECK(rgb_at(GL_BACK, 15, 11) == 0x00ff00 && near_depth(depth_at(0, 0), 0.5f));
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_RETURN, 1.0f);
  CHECK(glXMakeContextCurrent(dpy, a, a, ctx));
  {
    const unsigned long mixed = rgb_at(GL_BACK, 20, 20);
    CHECK(rgb_at(GL_BACK, 15, 11) == 0x00ff00 && rgb_at(GL_BACK, 0, 0) == 0x00ff00);
    CHECK(near_byte(mixed, 16, 128) && near_byte(mixed, 0, 128) && near_byte(mixed, 8, 0));
  }
  {
    typedef Bool (*MakeCurrentRead)(Display *, GLXDrawable, GLXDrawable, GLXContext);
    MakeCurrentRead make_current_read =
        (MakeCurrentRead)glXGetProcAddress((const GLubyte *)"glXMakeCurrentReadSGI");
    CHECK(make_current_read != NULL &&
          strstr(glXQueryExtensionsString(dpy, DefaultScreen(dpy)), "GLX_SGI_make_current_read"));
    if (make_current_read) {
      CHECK(make_current_read(dpy, small, b, ctx));
      CHECK(glXGetCurrentReadDrawable() == b && rgb_at(GL_BACK, 0, 0) == 0x0000ff);
      CHECK(!make_current_read(dpy, small, None, ctx));
      CHECK(expect_error_of(BadMatch, kVendorPrivateWithReply));
    }
  }
  CHECK(glGetError() == GL_NO_ERROR);
  /* GLX 1.4 section 3.3.7's errors; the binding stays as it was. */
  CHECK(!glXMakeContextCurrent(dpy, a, None, ctx));
  CHECK(expect_error_of(BadMatch, kMakeContextCurrent));
  CHECK(!glXMakeContextCurrent(dpy, None, None, ctx));
  CHECK(expect_error_of(BadMatch, kMakeContextCurrent));
  CHECK(!glXMakeContextCurrent(dpy, a, b, NULL));
  CHECK(expect_error_of(BadMatch, kMakeContextCurrent));
  CHECK(!glXMakeContextCurrent(dpy, a, (GLXDrawable)0x7ffff0, ctx));
  CHECK(expect_error_of(glx_error(kGLXBadDrawable), kMakeContextCurrent));
  CHECK(!glXMakeContextCurrent(dpy, a, b, (GLXContext)&last_error));
  CHECK(expect_error_of(glx_error(kGLXBadContext), kMakeContextCurrent));
  CHECK(glXGetCurrentContext() == ctx && glXGetCurrentReadDrawable() == b);
  CHECK(glXMakeContextCurrent(dpy, None, None, NULL));
  CHECK(glXGetCurrentReadDrawable() == None && error_count == 0);
  glXDestroyPbuffer(dpy, a);
  glXDestroyPbuffer(dpy, b);
  glXDestroyPbuffer(dpy, small);
  glXDestroyContext(dpy, ctx);
}

/* GLX_MESA_copy_sub_buffer: a rectangle of the back buffer reaches the
 * front and the window; the rest of both, and the back, stay. */
static void check_copy_sub_buffer(XVisualInfo *vis, GLXFBConfig config) {
  typedef void (*CopySubBuffer)(Display *, GLXDrawable, int, int, int, int);
  CopySubBuffer copy_sub_buffer =
      (CopySubBuffer)glXGetProcAddress((const GLubyte *)"glXCopySubBufferMESA");
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  Window win = make_window(vis, 40, 30);
  CHECK(copy_sub_buffer != NULL &&
        strstr(glXQueryExtensionsString(dpy, DefaultScreen(dpy)), "GLX_MESA_copy_sub_buffer"));
  if (!copy_sub_buffer) return;
  CHECK(ctx && glXMakeCurrent(dpy, win, ctx));
  clear_to(1.0f, 0.0f, 0.0f);
  glXSwapBuffers(dpy, win);
  clear_to(0.0f, 1.0f, 0.0f);
  copy_sub_buffer(dpy, win, 10, 5, 20, 10); /* GL rows 5..14: window rows 15..24 */
  CHECK(shown_pixel(win, 12, 20) == 0x00ff00 && shown_pixel(win, 12, 10) == 0xff0000);
  CHECK(shown_pixel(win, 5, 20) == 0xff0000 && shown_pixel(win, 35, 28) == 0xff0000);
  CHECK(rgb_at(GL_FRONT, 12, 8) == 0x00ff00 && rgb_at(GL_FRONT, 12, 20) == 0xff0000);
  CHECK(rgb_at(GL_BACK, 1, 1) == 0x00ff00);
  copy_sub_buffer(dpy, win, -5, -5, 0x7fffffff, 0x7fffffff); /* cut to the window */
  CHECK(shown_pixel(win, 0, 0) == 0x00ff00 && shown_pixel(win, 39, 29) == 0x00ff00);
  copy_sub_buffer(dpy, (GLXDrawable)0x7ffff0, 0, 0, 1, 1);
  CHECK(expect_error_of(glx_error(kGLXBadDrawable), 16 /* X_GLXVendorPrivate */));
  CHECK(glXMakeCurrent(dpy, None, NULL) && glGetError() == GL_NO_ERROR);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
}

static unsigned int back_buffer_age(GLXDrawable d) {
  unsigned int age = 12345;
  glXQueryDrawable(dpy, d, GLX_BACK_BUFFER_AGE_EXT, &age);
  return age;
}

/* GLX_EXT_buffer_age: 0 before a frame, 1 while the back keeps the image
 * just shown (the front unused), 2 once the two are exchanged: the back then
 * holds the frame of two swaps ago. */
static void check_buffer_age(XVisualInfo *vis, GLXFBConfig config) {
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  Window win = make_window(vis, 20, 20);
  CHECK(strstr(glXQueryExtensionsString(dpy, DefaultScreen(dpy)), "GLX_EXT_buffer_age") != NULL);
  back_buffer_age(win); /* not current: GLXBadDrawable */
  CHECK(expect_error_of(glx_error(kGLXBadDrawable), 29 /* X_GLXGetDrawableAttributes */));
  CHECK(ctx && glXMakeCurrent(dpy, win, ctx));
  CHECK(back_buffer_age(win) == 0);
  clear_to(1.0f, 0.0f, 0.0f);
  glXSwapBuffers(dpy, win);
  CHECK(back_buffer_age(win) == 1 && rgb_at(GL_BACK, 1, 1) == 0xff0000);
  CHECK(rgb_at(GL_FRONT, 1, 1) == 0xff0000); /* the front is in use from now on */
  clear_to(0.0f, 1.0f, 0.0f);
  glXSwapBuffers(dpy, win);
  CHECK(back_buffer_age(win) == 2 && rgb_at(GL_BACK, 1, 1) == 0xff0000);
  glXSwapBuffers(dpy, win);
  CHECK(back_buffer_age(win) == 2 && rgb_at(GL_BACK, 1, 1) == 0x00ff00);
  XResizeWindow(dpy, win, 30, 20); /* new buffers: no frame in them */
  XSync(dpy, False);
  glViewport(0, 0, 30, 20);
  CHECK(back_buffer_age(win) == 0 && error_count == 0);
  CHECK(glXMakeCurrent(dpy, None, NULL));
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
}

/* glXSwapBuffers of a window whose context is current in another thread,
 * and of one current nowhere: the window's buffers are swapped (GLX 1.4
 * section 3.3.10), not only the calling thread's own drawable's. */
struct swap_args {
  Window win;
  GLXFBConfig config;
  pthread_mutex_t lock;
  pthread_cond_t changed;
  int drawn, swapped;
};

static void *draw_then_wait(void *p) {
  struct swap_args *a = p;
  GLXContext mine = glXCreateNewContext(dpy, a->config, GLX_RGBA_TYPE, NULL, True);
  CHECK(mine && glXMakeCurrent(dpy, a->win, mine));
  clear_to(0.0f, 1.0f, 0.0f);
  glFinish();
  pthread_mutex_lock(&a->lock);
  a->drawn = 1;
  pthread_cond_broadcast(&a->changed);
  while (!a->swapped) pthread_cond_wait(&a->changed, &a->lock);
  pthread_mutex_unlock(&a->lock);
  CHECK(glXMakeCurrent(dpy, None, NULL));
  glXDestroyContext(dpy, mine);
  return NULL;
}

static void check_swap_elsewhere(XVisualInfo *vis, GLXFBConfig config) {
  struct swap_args a;
  pthread_t t;
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  GLXPbuffer pb = make_pbuffer(config, 8, 8);
  a.win = make_window(vis, 40, 30);
  a.config = config;
  a.drawn = a.swapped = 0;
  pthread_mutex_init(&a.lock, NULL);
  pthread_cond_init(&a.changed, NULL);
  CHECK(ctx && pb && glXMakeCurrent(dpy, pb, ctx)); /* the caller's context draws elsewhere */
  clear_to(1.0f, 0.0f, 1.0f);
  CHECK(pthread_create(&t, NULL, draw_then_wait, &a) == 0);
  pthread_mutex_lock(&a.lock);
  while (!a.drawn) pthread_cond_wait(&a.changed, &a.lock);
  CHECK(shown_pixel(a.win, 5, 5) != 0x00ff00); /* the back buffer is not shown yet */
  glXSwapBuffers(dpy, a.win);
  CHECK(shown_pixel(a.win, 5, 5) == 0x00ff00);
  a.swapped = 1;
  pthread_cond_broadcast(&a.changed);
  pthread_mutex_unlock(&a.lock);
  pthread_join(t, NULL);
  /* Current nowhere: drawn, released (which flushes but shows no back
   * buffer), then swapped from a thread whose context draws elsewhere. */
  CHECK(glXMakeCurrent(dpy, a.win, ctx));
  clear_to(1.0f, 1.0f, 0.0f);
  CHECK(glXMakeCurrent(dpy, pb, ctx));
  CHECK(shown_pixel(a.win, 5, 5) == 0x00ff00);
  glXSwapBuffers(dpy, a.win);
  CHECK(shown_pixel(a.win, 5, 5) == 0xffff00);
  CHECK(rgb_at(GL_BACK, 1, 1) == 0xff00ff); /* the caller's own drawable is untouched */
  glXSwapBuffers(dpy, (GLXDrawable)0x7ffff0); /* no such drawable */
  CHECK(expect_error_of(glx_error(kGLXBadDrawable), kSwapBuffers));
  CHECK(glXMakeCurrent(dpy, None, NULL) && error_count == 0);
  glXDestroyContext(dpy, ctx);
  glXDestroyPbuffer(dpy, pb);
  XDestroyWindow(dpy, a.win);
  pthread_mutex_destroy(&a.lock);
  pthread_cond_destroy(&a.changed);
}


/* glXCopyContext: the groups of the mask reach the destination, nothing
 * else does; errors are X errors to the program's handler (GLXBadContext
 * from the GLX error base, BadAccess for a current destination). */
static void check_copy_context(Window win, GLXFBConfig config) {
  GLXContext src = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  GLXContext dst = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  GLXContext all = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  int glx_major = 0, first_event = 0, first_error = 0;
  GLfloat color[4], width = 0.0f, clear[4];
  GLint shade = 0;
  CHECK(XQueryExtension(dpy, "GLX", &glx_major, &first_event, &first_error));
  CHECK(src && dst && all && glXMakeCurrent(dpy, win, src));
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);  /* still in the vertex store: the copy flushes it */
  glLineWidth(3.0f);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_FLAT);
  glXCopyContext(dpy, src, dst, GL_CURRENT_BIT | GL_LINE_BIT);
  glXCopyContext(dpy, src, all, GL_ALL_ATTRIB_BITS);
  CHECK(error_count == 0);
  CHECK(glXMakeCurrent(dpy, win, dst));
  glGetFloatv(GL_CURRENT_COLOR, color);
  glGetFloatv(GL_LINE_WIDTH, &width);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  glGetIntegerv(GL_SHADE_MODEL, &shade);
  CHECK(color[0] == 0.25f && color[1] == 0.5f && color[2] == 0.75f && width == 3.0f);
  CHECK(clear[0] == 0.0f && !glIsEnabled(GL_LIGHTING) && shade == GL_SMOOTH);
  glXCopyContext(dpy, src, dst, GL_LINE_BIT);  /* dst is current: BadAccess */
  CHECK(expect_x_error(BadAccess, glx_major));
  glXCopyContext(dpy, src, (GLXContext)&last_error, GL_LINE_BIT);  /* not a context */
  CHECK(expect_x_error(first_error + 0 /* GLXBadContext */, glx_major));
  CHECK(glXMakeCurrent(dpy, win, all));
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  glGetIntegerv(GL_SHADE_MODEL, &shade);
  CHECK(clear[2] == 0.3f && glIsEnabled(GL_LIGHTING) && shade == GL_FLAT);
  CHECK(glGetError() == GL_NO_ERROR);
  glXMakeCurrent(dpy, None, NULL);
  glXDestroyContext(dpy, src);
  glXDestroyContext(dpy, dst);
  glXDestroyContext(dpy, all);
}

/* glXGetProcAddress gives the exported function itself for every gl* and
 * glX* name read from stdin (nm -D of the library): no display needed. */
static int check_every_export(void) {
  char name[256];
  int checked = 0;
  while (scanf("%255s", name) == 1) {
    void *by_dlsym;
    if (strncmp(name, "gl", 2) != 0) continue;
    by_dlsym = dlsym(RTLD_DEFAULT, name);
    CHECK(by_dlsym != NULL);
    if ((void *)glXGetProcAddressARB((const GLubyte *)name) != by_dlsym) {
      fprintf(stderr, "glXGetProcAddressARB(\"%s\") is not the exported function\n", name);
      ++failures;
    }
    ++checked;
  }
  CHECK(checked > 500);
  printf("%s: %d exported names checked\n", failures ? "FAIL" : "PASS", checked);
  return failures ? 1 : 0;
}

int main(int argc, char **argv) {
  const int w = 96, h = 72;
  GLXFBConfig c;
  XVisualInfo *vis;
  GLXContext ctx;
  Window win;
  if (argc > 1 && strcmp(argv[1], "--every-export-from-stdin") == 0) return check_every_export();
  check_no_display();
  XInitThreads();
  dpy = XOpenDisplay(NULL);
  if (!dpy) {
    fprintf(stderr, "no X display\n");
    return 2;
  }
  XSetErrorHandler(record_error);
  check_versions();
  check_visuals();
  check_fbconfigs();
  check_procs();
  c = pick_config(True);
  vis = c ? glXGetVisualFromFBConfig(dpy, c) : NULL;
  ctx = c ? glXCreateNewContext(dpy, c, GLX_RGBA_TYPE, NULL, True) : NULL;
  CHECK(vis && ctx);
  if (vis && ctx) {
    win = make_window(vis, w, h);
    check_double_buffered(win, ctx, w, h);
    check_resize(win, w, h);
    check_drawable_buffers(win, ctx, c, vis, w, h);
    check_threads(win, ctx, c);
    check_copy_context(win, c);
    check_swap_elsewhere(vis, c);
    check_copy_sub_buffer(vis, c);
    check_buffer_age(vis, c);
    check_read_drawable();
    check_destroyed_window(win, ctx);
  }
  check_single_buffered();
  check_pixmap_and_pbuffer();
  if (vis) XFree(vis);
  XCloseDisplay(dpy);
  printf("%s (%d failures) on %s\n", failures ? "FAIL" : "PASS", failures,
         glXGetClientString(NULL, GLX_VENDOR));
  return failures ? 1 : 0;
}
