#include "render.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <utility>

namespace {

// The user buffer starts filled with this byte: OSMesa overwrites the whole
// buffer at glFinish, so a pixel a library never writes shows as a mismatch.
constexpr std::uint8_t kFill = 0xA5;
// Bytes after the colour buffer that no library may touch.
constexpr std::size_t kGuardBytes = 256;
constexpr std::uint8_t kGuard = 0x5A;
// glGetError() calls after a draw, in case a library never returns GL_NO_ERROR.
constexpr int kMaxErrors = 8;
// Untimed frames per library before timing: the first frames of a context pay
// for llvmpipe's shader compilation and first-use allocations.
constexpr int kWarmupFrames = 2;

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%x", value);
  return text;
}

}  // namespace

int format_bytes_per_pixel(GLenum format) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB: return 4;
    case OSMESA_RGB: return 3;
  }
  return 0;
}

Surface::Surface(const GLDispatch& gl, const Scene& scene) : gl_(gl), scene_(scene) {
  int bpp = format_bytes_per_pixel(scene.format);
  if (bpp == 0) {
    failure_ = "colour format " + hex(scene.format) + " is not supported by the runner";
    return;
  }
  color_bytes_ = static_cast<std::size_t>(scene.width) * scene.height * bpp;
  buffer_.assign(color_bytes_, kFill);
  buffer_.resize(color_bytes_ + kGuardBytes, kGuard);
  context_ = gl.OSMesaCreateContextExt(scene.format, scene.depth_bits, scene.stencil_bits,
                                       scene.accum_bits, nullptr);
  if (!context_) failure_ = "OSMesaCreateContextExt failed";
}

Surface::~Surface() {
  if (!context_) return;
  // Unbind first (Mesa's documented NULL/NULL form), so no library is left
  // with a dangling current context.
  gl_.OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  gl_.OSMesaDestroyContext(context_);
}

bool Surface::bind() {
  if (!failure_.empty()) return false;
  if (!gl_.OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, scene_.width,
                             scene_.height)) {
    failure_ = "OSMesaMakeCurrent failed";
    return false;
  }
  if (gl_.OSMesaGetCurrentContext() != context_) {
    failure_ = "OSMesaGetCurrentContext is not the context just made current";
    return false;
  }
  return true;
}

void Surface::draw_frame() {
  scene_.draw(gl_);
  gl_.Finish();
}

Frame Surface::capture() {
  Frame frame;
  frame.failure = failure_;
  if (!frame.failure.empty()) return frame;
  for (int i = 0; i < kMaxErrors; ++i) {
    GLenum error = gl_.GetError();
    if (error == GL_NO_ERROR) break;
    frame.errors.push_back(error);
  }
  if (std::any_of(buffer_.begin() + color_bytes_, buffer_.end(),
                  [](std::uint8_t b) { return b != kGuard; })) {
    frame.failure = "wrote past the end of the colour buffer";
    return frame;
  }
  frame.width = scene_.width;
  frame.height = scene_.height;
  frame.bytes_per_pixel = format_bytes_per_pixel(scene_.format);
  frame.color.assign(buffer_.begin(), buffer_.begin() + color_bytes_);
  read_depth(frame);
  frame.osmesa_state = query_state();
  return frame;
}

void Surface::read_depth(Frame& frame) {
  GLint width = 0, height = 0, bytes = 0;
  void* data = nullptr;
  if (!gl_.OSMesaGetDepthBuffer(context_, &width, &height, &bytes, &data)) return;
  if (width != scene_.width || height != scene_.height || (bytes != 2 && bytes != 4) || !data) {
    frame.failure = "OSMesaGetDepthBuffer returned " + std::to_string(width) + "x" +
                    std::to_string(height) + ", " + std::to_string(bytes) + " bytes per value";
    return;
  }
  std::size_t count = static_cast<std::size_t>(width) * height;
  frame.depth_bytes = bytes;
  frame.depth.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (bytes == 2) {
      std::uint16_t word;
      std::memcpy(&word, static_cast<const std::uint8_t*>(data) + 2 * i, 2);
      frame.depth[i] = word;
    } else {
      std::memcpy(&frame.depth[i], static_cast<const std::uint8_t*>(data) + 4 * i, 4);
    }
  }
}

// A textual summary of what the OSMesa queries answer, compared verbatim
// between the libraries.
std::string Surface::query_state() {
  GLint width = 0, height = 0, format = 0;
  void* data = nullptr;
  std::string state = "OSMesaGetColorBuffer: ";
  if (gl_.OSMesaGetColorBuffer(context_, &width, &height, &format, &data)) {
    state += std::to_string(width) + "x" + std::to_string(height) + " format " + hex(format) +
             (data == buffer_.data() ? " (our buffer)" : " (another buffer)");
  } else {
    state += "failed";
  }
  const std::pair<GLint, const char*> queries[] = {{OSMESA_WIDTH, "width"},
                                                   {OSMESA_HEIGHT, "height"},
                                                   {OSMESA_FORMAT, "format"},
                                                   {OSMESA_TYPE, "type"}};
  state += "; OSMesaGetIntegerv:";
  for (const auto& [pname, name] : queries) {
    GLint value = -1;
    gl_.OSMesaGetIntegerv(pname, &value);
    state += std::string(" ") + name + "=" + hex(static_cast<unsigned>(value));
  }
  return state;
}

Frame render_frame(const GLDispatch& gl, const Scene& scene) {
  Surface surface(gl, scene);
  if (surface.bind()) surface.draw_frame();
  return surface.capture();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

namespace {

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// One frame's wall time and the CPU time of every thread of the process
// (both libraries' workers included) in ms.
std::pair<double, double> timed_frame(Surface& surface) {
  const double cpu_start = process_cpu_ms();
  auto start = std::chrono::steady_clock::now();
  surface.draw_frame();
  auto end = std::chrono::steady_clock::now();
  return {std::chrono::duration<double, std::milli>(end - start).count(),
          process_cpu_ms() - cpu_start};
}

// A frame rendered in a long-lived context should equal the fresh-context one.
void check_repeatable(const char* library, const Frame& last, const Frame& fresh,
                     std::vector<std::string>& notes) {
  if (!fresh.failure.empty()) return;
  if (last.color != fresh.color || last.depth != fresh.depth)
    notes.push_back(std::string(library) +
                    ": a repeated frame in one context differs from the fresh-context frame");
}

}  // namespace

namespace {

// The median wall and CPU ms per frame of two bound surfaces drawn
// alternately, `frames` timed frames each after untimed warm-up frames:
// whatever the machine does meanwhile falls on both alike.
struct Alternation {
  double wall_a, wall_b, cpu_a, cpu_b;
};

Alternation alternate(Surface& a, Surface& b, int frames) {
  for (int i = 0; i < kWarmupFrames; ++i) {
    a.bind();
    a.draw_frame();
    b.bind();
    b.draw_frame();
  }
  std::vector<double> ta, tb, cpu_a, cpu_b;
  for (int i = 0; i < frames; ++i) {
    a.bind();
    const auto [wall_a, used_a] = timed_frame(a);
    b.bind();
    const auto [wall_b, used_b] = timed_frame(b);
    ta.push_back(wall_a);
    tb.push_back(wall_b);
    cpu_a.push_back(used_a);
    cpu_b.push_back(used_b);
  }
  return {median(ta), median(tb), median(cpu_a), median(cpu_b)};
}

}  // namespace

Timing time_scene(const GLDispatch& fixedgl, const GLDispatch& osmesa, const Scene& scene,
                 int frames, const Frame& fixedgl_fresh, const Frame& osmesa_fresh) {
  Timing timing;
  Surface a(fixedgl, scene), b(osmesa, scene);  // a: FixedGL, b: OSMesa
  // Each bind() also makes that library current again: with two Mesa copies
  // (the self-test) they share libglapi's current context.
  if (!a.bind() || !b.bind()) {
    timing.failure = "timing: " + (a.failure().empty() ? b.failure() : a.failure());
    return timing;
  }
  const Alternation t = alternate(a, b, frames);
  timing.fixedgl_ms = t.wall_a;
  timing.osmesa_ms = t.wall_b;
  timing.fixedgl_cpu_ms = t.cpu_a;
  timing.osmesa_cpu_ms = t.cpu_b;
  a.bind();
  check_repeatable("FixedGL", a.capture(), fixedgl_fresh, timing.notes);
  b.bind();
  check_repeatable("OSMesa", b.capture(), osmesa_fresh, timing.notes);
  return timing;
}

double time_ratio(const GLDispatch& gl, const Scene& scene, const Scene& baseline, int frames) {
  Surface a(gl, scene), b(gl, baseline);
  if (!a.bind() || !b.bind()) return 0.0;
  const Alternation t = alternate(a, b, frames);
  return t.wall_b > 0 ? t.wall_a / t.wall_b : 0.0;
}
