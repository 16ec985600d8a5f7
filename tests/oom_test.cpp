// Running out of memory is a GL error, not a crash: a display list compiled
// past what the process may allocate gives GL_OUT_OF_MEMORY, keeps what it
// had, and the context goes on drawing. Each test forks a child whose
// address space is limited with setrlimit(RLIMIT_AS), so the parent (and
// the rest of the test run) keeps its memory. Linked with the library's
// objects, like fixedgl_thread_tests: no Mesa in the process.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;  // their shadow memory needs an unlimited address space
#else
constexpr bool kSanitized = false;
#endif

// The address space the child may grow by: far below what the list wants
// (kMaxVertices * ~50 bytes, doubling), far above a context's needs.
constexpr rlim_t kHeadroom = rlim_t(256) << 20;
constexpr long kMaxVertices = 200'000'000;

// The current size of this process's address space, from /proc/self/statm.
rlim_t address_space_bytes() {
  unsigned long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE));
}

// Child exit codes.
enum Outcome { kOk = 0, kNoContext = 2, kNeverOutOfMemory = 3, kBrokenAfter = 4, kWrongError = 5 };

// In the child: a context, then a list of ever more vertices under the
// limit until glGetError says GL_OUT_OF_MEMORY; then the list is called and
// a triangle drawn, which must still work.
int compile_until_out_of_memory() {
  std::vector<std::uint8_t> pixels(16 * 16 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 16, 16)) return kNoContext;
  const rlimit limit{address_space_bytes() + kHeadroom, RLIM_INFINITY};
  setrlimit(RLIMIT_AS, &limit);

  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  GLenum error = GL_NO_ERROR;
  for (long i = 0; i < kMaxVertices && error == GL_NO_ERROR; ++i) {
    glColor3f(float(i % 3 == 0), float(i % 3 == 1), 1.0f);
    glVertex2f(float(i % 7) * 0.1f, float(i % 5) * 0.1f);
    if (i % 65536 == 0) error = glGetError();  // GL_COMPILE: not inside glBegin
  }
  glEnd();
  glEndList();
  if (error == GL_NO_ERROR) error = glGetError();
  if (error == GL_NO_ERROR) return kNeverOutOfMemory;
  if (error != GL_OUT_OF_MEMORY) return kWrongError;

  // The truncated list plays, and ordinary drawing goes on.
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(list);
  glDeleteLists(list, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 1, 1);
  glVertex2f(-1, -1);
  glVertex2f(3, -1);
  glVertex2f(-1, 3);
  glEnd();
  glFinish();
  while (glGetError() != GL_NO_ERROR) {
  }
  if (pixels[4 * (8 * 16 + 8)] != 255) return kBrokenAfter;
  OSMesaDestroyContext(ctx);
  return kOk;
}

// In the child: glDrawArrays of a client array (allocated before the limit)
// whose vertex batch cannot fit; then a small draw, which must still work.
int draw_array_past_the_limit() {
  constexpr GLsizei kCount = 12'000'000;  // ~100 MB of array, ~600 MB of batch
  std::vector<std::uint8_t> pixels(16 * 16 * 4);
  std::vector<GLfloat> array(2 * size_t(kCount), 0.5f);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 16, 16)) return kNoContext;
  const rlimit limit{address_space_bytes() + kHeadroom, RLIM_INFINITY};
  setrlimit(RLIMIT_AS, &limit);

  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, array.data());
  glDrawArrays(GL_TRIANGLES, 0, kCount);
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return kNeverOutOfMemory;
  if (error != GL_OUT_OF_MEMORY) return kWrongError;

  const GLfloat triangle[] = {-1, -1, 3, -1, -1, 3};
  glVertexPointer(2, GL_FLOAT, 0, triangle);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  if (glGetError() != GL_NO_ERROR || pixels[4 * (8 * 16 + 8)] != 255) return kBrokenAfter;
  OSMesaDestroyContext(ctx);
  return kOk;
}

// Runs `body` in a forked child and expects it to exit with kOk.
void expect_in_child(int (*body)()) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(body());
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), kOk) << "see enum Outcome";
}

TEST(OutOfMemory, DisplayListPastTheAddressSpaceLimit) {
  if (kSanitized) GTEST_SKIP() << "the sanitizers' shadow memory needs an unlimited address space";
  expect_in_child(compile_until_out_of_memory);
}

TEST(OutOfMemory, ArrayDrawPastTheAddressSpaceLimit) {
  if (kSanitized) GTEST_SKIP() << "the sanitizers' shadow memory needs an unlimited address space";
  expect_in_child(draw_array_past_the_limit);
}

}  // namespace
