// Contexts on several threads at once (OSMesa makes a context current per
// thread), and create/draw/destroy cycles that must leave nothing behind.
// Linked with the library's objects like fixedgl_internal_tests, so the gl*
// calls are FixedGL's and nothing else is loaded. scripts/test also runs
// this executable under ThreadSanitizer (FIXEDGL_TSAN, build-tsan).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <barrier>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace {

constexpr int kThreads = 4;

// One scene per thread, each exercising a different part of the pipeline.
using Scene = void (*)();

void lit_sphere_of_triangles() {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat position[] = {1.0f, 1.0f, 2.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.0f, 0.0f, 1.0f);
  for (int i = 0; i <= 24; ++i) {
    const float a = float(i) * 6.2831853f / 24.0f;
    glNormal3f(std::cos(a), std::sin(a), 0.3f);
    glVertex3f(std::cos(a), std::sin(a), 0.0f);
  }
  glEnd();
}

void blended_quads() {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (int i = 0; i < 8; ++i) {
    glColor4f(0.1f * float(i), 1.0f - 0.1f * float(i), 0.5f, 0.4f);
    const float o = -0.9f + 0.2f * float(i);
    glRectf(o, o, o + 0.8f, o + 0.6f);
  }
}

void display_list_grid() {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex2f(0.0f, 0.0f);
  glVertex2f(0.15f, 0.0f);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex2f(0.15f, 0.15f);
  glVertex2f(0.0f, 0.15f);
  glEnd();
  glEndList();
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) {
      glPushMatrix();
      glTranslatef(-1.0f + 0.4f * float(x), -1.0f + 0.4f * float(y), 0.0f);
      glCallList(list);
      glPopMatrix();
    }
  glDeleteLists(list, 1);
}

void stencilled_arrays() {
  static const GLfloat kVertices[] = {-1, -1, 1, -1, 0, 1, -0.5f, -1, 1, 0.5f, 0.5f, -1};
  static const GLubyte kColors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255,
                                    255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, kVertices);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, kColors);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glStencilFunc(GL_EQUAL, 2, 0xff);
  glDisableClientState(GL_COLOR_ARRAY);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glDisableClientState(GL_VERTEX_ARRAY);
}

const Scene kScenes[kThreads] = {lit_sphere_of_triangles, blended_quads, display_list_grid,
                                 stencilled_arrays};
// Large enough that the full-screen triangles are binned and shaded by
// the worker threads (raster/bin.h), which TSan then watches too.
constexpr int kSize = 160;

// A context of its own, current on the calling thread while it lives.
class Offscreen {
 public:
  Offscreen() : ctx_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)), pixels_(kSize * kSize) {
    ok_ = ctx_ && OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, kSize, kSize);
  }
  ~Offscreen() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;
  bool ok() const { return ok_; }

  // Clears, draws `scene` from the same state every time (the attribute
  // stack does not hold matrices, so those are reset), returns the image.
  std::vector<uint32_t> render(Scene scene) {
    for (GLenum mode : {GL_PROJECTION, GL_MODELVIEW}) {
      glMatrixMode(mode);
      glLoadIdentity();
    }
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    scene();
    glFinish();
    glPopAttrib();
    return pixels_;
  }

 private:
  OSMesaContext ctx_;
  std::vector<uint32_t> pixels_;
  bool ok_ = false;
};

std::vector<uint32_t> render_once(Scene scene) {
  Offscreen c;
  EXPECT_TRUE(c.ok());
  return c.render(scene);
}

// Each thread renders its scene many times while the others render theirs;
// every image must equal the one rendered with no other thread running.
TEST(Threads, ConcurrentContextsRenderAsSingleThreaded) {
  std::vector<std::vector<uint32_t>> expected;
  for (Scene s : kScenes) expected.push_back(render_once(s));
  for (size_t i = 1; i < expected.size(); ++i) ASSERT_NE(expected[i], expected[0]) << "scenes must differ";

  constexpr int kFrames = 200;
  std::atomic<int> mismatches[kThreads] = {};
  std::barrier start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      Offscreen c;
      if (!c.ok()) return mismatches[t].store(-1);
      start.arrive_and_wait();  // all contexts exist before anyone draws
      for (int frame = 0; frame < kFrames; ++frame)
        if (c.render(kScenes[t]) != expected[size_t(t)]) ++mismatches[t];
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t].load(), 0) << "thread " << t;
}

// GL errors and state belong to the context current on the thread: an
// error made on one thread is not seen on the others, and stays on its own.
TEST(Threads, ErrorsAndStateArePerContext) {
  std::barrier step(kThreads);
  std::atomic<int> failures{0};
  auto check = [&](bool ok) {
    if (!ok) ++failures;
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      Offscreen c;
      check(c.ok());
      step.arrive_and_wait();
      if (t == 0) {
        glEnd();  // GL_INVALID_OPERATION, on thread 0 only
        glMatrixMode(GL_PROJECTION);
      }
      step.arrive_and_wait();
      if (t != 0) {
        check(glGetError() == GL_NO_ERROR);
        GLint mode = 0;
        glGetIntegerv(GL_MATRIX_MODE, &mode);
        check(mode == GL_MODELVIEW);
      }
      step.arrive_and_wait();
      if (t == 0) {
        check(glGetError() == GL_INVALID_OPERATION);
        check(glGetError() == GL_NO_ERROR);
      }
    });
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
}

// A share group used from several threads at once: each thread's context
// shares the lists and buffer objects of one made first. One thread keeps
// recompiling a list between two versions and making and deleting names
// while the others play the lists: every image is one of the versions, and
// the stable list always draws the same.
void stable_list_body() {
  glColor4f(0.2f, 0.8f, 0.4f, 1.0f);
  glRectf(-0.8f, -0.8f, 0.3f, 0.5f);
}
void version_body(int version) {
  glColor4f(version ? 1.0f : 0.0f, 0.3f, version ? 0.0f : 1.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.9f, 0.9f);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(0.0f, version ? -0.9f : -0.2f);
  glEnd();
}

class SharingOffscreen {
 public:
  explicit SharingOffscreen(OSMesaContext share)
      : ctx_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, share)), pixels_(kSize * kSize) {
    ok_ = ctx_ && OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, kSize, kSize);
  }
  ~SharingOffscreen() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  SharingOffscreen(const SharingOffscreen&) = delete;
  SharingOffscreen& operator=(const SharingOffscreen&) = delete;
  bool ok() const { return ok_; }
  OSMesaContext context() const { return ctx_; }
  std::vector<uint32_t> call(GLuint list) {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    glFinish();
    return pixels_;
  }

 private:
  OSMesaContext ctx_;
  std::vector<uint32_t> pixels_;
  bool ok_ = false;
};

void compile(GLuint list, void (*body)()) {
  glNewList(list, GL_COMPILE);
  body();
  glEndList();
}

TEST(Threads, SharedListsAcrossThreads) {
  SharingOffscreen owner(nullptr);
  ASSERT_TRUE(owner.ok());
  const GLuint stable = glGenLists(2), changing = stable + 1;
  compile(stable, stable_list_body);
  compile(changing, [] { version_body(0); });
  const std::vector<uint32_t> stable_image = owner.call(stable);
  const std::vector<uint32_t> version_image[2] = {owner.call(changing),
                                                  (compile(changing, [] { version_body(1); }),
                                                   owner.call(changing))};
  ASSERT_NE(version_image[0], version_image[1]);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);

  constexpr int kRounds = 150;
  std::atomic<int> failures{0};
  std::barrier start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      SharingOffscreen c(owner.context());
      if (!c.ok()) return void(++failures);
      start.arrive_and_wait();
      for (int round = 0; round < kRounds; ++round) {
        if (t == 0) {
          compile(changing, round % 2 ? [] { version_body(1); } : [] { version_body(0); });
          const GLuint scratch = glGenLists(3);
          compile(scratch + 1, stable_list_body);
          glDeleteLists(scratch, 3);
          continue;
        }
        if (c.call(stable) != stable_image) ++failures;
        const std::vector<uint32_t> image = c.call(changing);
        if (image != version_image[0] && image != version_image[1]) ++failures;
      }
    });
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
}

// Contexts created, drawn with and destroyed in a loop, some left in the
// middle of things (a list being compiled, attributes pushed, a primitive
// open): under LeakSanitizer (the ASan build) nothing may remain.
TEST(Leaks, CreateDrawDestroyCycles) {
  for (int cycle = 0; cycle < 40; ++cycle) {
    std::vector<uint32_t> pixels(32 * 32);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, cycle % 2 ? 24 : 0, cycle % 3 ? 8 : 0, 0, nullptr);
    ASSERT_TRUE(ctx);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 32, 32));
    kScenes[cycle % kThreads]();
    const GLuint lists = glGenLists(3);
    glNewList(lists, GL_COMPILE);
    blended_quads();
    glEndList();
    glCallList(lists);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    if (cycle % 2) glNewList(lists + 1, GL_COMPILE_AND_EXECUTE);  // never ended
    glBegin(GL_TRIANGLES);  // never ended either
    glVertex2f(0.0f, 0.0f);
    OSMesaDestroyContext(ctx);  // destroyed while current
    ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
  }
}

}  // namespace
