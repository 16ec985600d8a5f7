// The fuzzer's byte reader, error sets, and the OSMesa contexts with their
// guard-banded colour buffers.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "fuzz.h"

namespace fuzz {

void fail(const char* fmt, ...) {
  std::va_list args;
  va_start(args, fmt);
  std::fprintf(stderr, "fixedgl_fuzzer: ");
  std::vfprintf(stderr, fmt, args);
  std::fprintf(stderr, "\n");
  va_end(args);
  std::abort();
}

// --- Input ---------------------------------------------------------------------

float Input::any_float() {
  const uint8_t sel = u8();
  if (sel < 48) {
    static const float kSpecial[] = {0.0f, -0.0f, 1.0f, -1.0f,
                                     std::numeric_limits<float>::quiet_NaN(),
                                     std::numeric_limits<float>::infinity(),
                                     -std::numeric_limits<float>::infinity(),
                                     std::numeric_limits<float>::max(),
                                     -std::numeric_limits<float>::max(),
                                     std::numeric_limits<float>::denorm_min(), 1e30f, -1e-30f};
    return kSpecial[sel % 12];
  }
  if (sel < 64) {
    const uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  return float(int16_t(u16())) / 8192.0f;  // [-4, 4): what scenes use
}

double Input::any_double() {
  const uint8_t sel = u8();
  if (sel < 16) {
    static const double kSpecial[] = {std::numeric_limits<double>::max(), -1e300, 1e-300,
                                      std::numeric_limits<double>::denorm_min()};
    return kSpecial[sel % 4];
  }
  if (sel < 24) {
    const uint64_t lo = u32();
    const uint64_t bits = lo | uint64_t(u32()) << 32;
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  return double(any_float());
}

int32_t Input::any_int() {
  const uint8_t sel = u8();
  if (sel < 40) {
    static const int32_t kSpecial[] = {0,      1,          -1,    2,     std::numeric_limits<int32_t>::max(),
                                       std::numeric_limits<int32_t>::min(), 16384, 16385, -16385, 65536};
    return kSpecial[sel % 10];
  }
  if (sel < 64) return int32_t(u32());
  return int32_t(u8() % 64);
}

uint32_t Input::any_enum() {
  const uint8_t sel = u8();
  if (sel < 16) {
    static const uint32_t kSpecial[] = {0x1234, 0xffffffffu, 0, GL_ALL_ATTRIB_BITS,
                                        GL_CLIENT_ALL_ATTRIB_BITS, 0x7fffffff, 0x10000, 0x8000};
    return kSpecial[sel % 8];
  }
  if (sel < 32) return 1u << (u8() % 32);  // a single bitfield bit
  if (sel < 48) return u32();
  // Every GL 1.x enum lives in one of these pages; the low byte picks in it.
  static const uint32_t kPages[] = {0x0000, 0x0100, 0x0200, 0x0300, 0x0400, 0x0500, 0x0600,
                                    0x0700, 0x0800, 0x0900, 0x0a00, 0x0b00, 0x0c00, 0x0d00,
                                    0x0e00, 0x0f00, 0x1000, 0x1100, 0x1200, 0x1300, 0x1400,
                                    0x1500, 0x1600, 0x1700, 0x1800, 0x1900, 0x1a00, 0x1b00,
                                    0x1c00, 0x1d00, 0x1e00, 0x1f00, 0x2000, 0x2100, 0x2200,
                                    0x2300, 0x2400, 0x2500, 0x2600, 0x2700, 0x2800, 0x2900,
                                    0x2a00, 0x3000, 0x4000, 0x8000, 0x8000, 0x8100, 0x8300,
                                    0x8400, 0x8500, 0x8600, 0x8700, 0x8800, 0x8900};
  const uint32_t page = kPages[u8() % (sizeof kPages / sizeof kPages[0])];
  return page + (page == 0x0000 ? u8() % 16 : u8());
}

int32_t Input::count(int max) {
  const uint8_t sel = u8();
  if (sel < 8) return -1;
  if (sel < 12) return std::numeric_limits<int32_t>::min();
  if (sel < 16) return 0;
  return int32_t(u16() % uint32_t(max + 1));
}

ErrorSet error_bit(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return kNoError;
    case GL_INVALID_ENUM: return kInvalidEnum;
    case GL_INVALID_VALUE: return kInvalidValue;
    case GL_INVALID_OPERATION: return kInvalidOperation;
    case GL_STACK_OVERFLOW: return kStackOverflow;
    case GL_STACK_UNDERFLOW: return kStackUnderflow;
    case GL_OUT_OF_MEMORY: return kOutOfMemory;
    default: return 1u << 31;
  }
}

// --- contexts ------------------------------------------------------------------

namespace {

constexpr size_t kGuard = FuzzContext::kGuardBytes;

// The byte a guard band holds at offset i: position-dependent, so a stray
// write of one constant value is caught too.
uint8_t guard_byte(size_t i) { return uint8_t(0x5a + i * 31); }

int bytes_per_pixel(GLenum format) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB: return 4;
    case OSMESA_RGB: return 3;
    case OSMESA_RGB_565: return 2;
    default: return 4;  // formats MakeCurrent refuses
  }
}

GLenum type_for(GLenum format) {
  return format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
}

bool renderable(GLenum format) {
  return format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB ||
         format == OSMESA_RGB || format == OSMESA_RGB_565;
}

// Sizes: mostly small (fast), 1x1, a few long strips; 0, -1 and past
// OSMESA_MAX_WIDTH must fail.
int pick_size(Input& in) {
  static const int kSizes[] = {1, 2, 3, 5, 8, 16, 17, 31, 32, 64, 100, 128, 1, 7, 0, -1, 16385, 300};
  const int i = in.below(sizeof kSizes / sizeof kSizes[0]);
  return kSizes[i];
}

GLenum pick_format(Input& in) {
  static const GLenum kFormats[] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB,
                                    OSMESA_RGB_565, OSMESA_RGBA, OSMESA_BGR, OSMESA_COLOR_INDEX,
                                    0x1234};
  return kFormats[in.below(sizeof kFormats / sizeof kFormats[0])];
}

void check_guards(const std::vector<uint8_t>& storage) {
  if (storage.empty()) return;
  const size_t image = storage.size() - 2 * kGuard;
  for (size_t i = 0; i < kGuard; ++i) {
    if (storage[i] != guard_byte(i))
      fail("guard band before the colour buffer overwritten at byte -%zu", kGuard - i);
    if (storage[kGuard + image + i] != guard_byte(i))
      fail("guard band after the colour buffer overwritten at byte +%zu", i);
  }
}

}  // namespace

Contexts::~Contexts() {
  release_current();
  for (int i = 0; i < kMaxContexts; ++i) destroy(i);
}

void Contexts::create(Input& in) {
  const int i = in.below(kMaxContexts);
  destroy(i);
  const GLenum format = pick_format(in);
  static const int kDepthBits[] = {0, 16, 24, 32, 8, -1};
  static const int kStencilBits[] = {0, 8, 8, 0, 16, -1};
  const int depth = kDepthBits[in.below(6)], stencil = kStencilBits[in.below(6)];
  const int accum = in.chance(8) ? -1 : (in.chance(2) ? 16 : 0);
  OSMesaContext ctx = OSMesaCreateContextExt(format, depth, stencil, accum, nullptr);
  // osmesa.c: an unknown format or a negative size is refused.
  const bool valid = format != 0x1234 && depth >= 0 && stencil >= 0 && accum >= 0;
  if (valid != (ctx != nullptr))
    fail("OSMesaCreateContextExt(0x%x, %d, %d, %d) %s", format, depth, stencil, accum,
         ctx ? "succeeded" : "failed");
  if (!ctx) return;
  slots_[size_t(i)] = std::make_unique<FuzzContext>();
  slots_[size_t(i)]->ctx = ctx;
  slots_[size_t(i)]->format = format;
}

void Contexts::destroy(int i) {
  FuzzContext* c = slots_[size_t(i)].get();
  if (!c) return;
  OSMesaDestroyContext(c->ctx);
  if (current_ == c) current_ = nullptr;
  slots_[size_t(i)].reset();  // frees the colour buffer after FixedGL let go
}

void Contexts::release_current() {
  if (!OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0)) fail("OSMesaMakeCurrent(NULL, NULL) failed");
  current_ = nullptr;
}

// Binds a new guard-banded buffer. The old one is freed only when FixedGL
// accepted the new one: after a failed MakeCurrent it keeps the old binding.
bool Contexts::bind(FuzzContext& c, int width, int height, GLenum type, int pitch_extra) {
  const bool valid_size = width >= 1 && height >= 1 && width <= 16384 && height <= 16384;
  const int bpp = bytes_per_pixel(c.format);
  // A failing call gets a small buffer: FixedGL must not write to it.
  const int pitch = valid_size ? std::max(width + pitch_extra, c.row_length) : 1;
  const size_t image = size_t(pitch) * size_t(valid_size ? height : 1) * size_t(bpp);
  std::vector<uint8_t> storage(image + 2 * kGuard);
  for (size_t i = 0; i < kGuard; ++i) storage[i] = storage[kGuard + image + i] = guard_byte(i);

  const GLboolean ok = OSMesaMakeCurrent(c.ctx, storage.data() + kGuard, type, width, height);
  const bool expected = valid_size && renderable(c.format) && type == type_for(c.format);
  if (bool(ok) != expected)
    fail("OSMesaMakeCurrent(format 0x%x, type 0x%x, %dx%d) %s", c.format, type, width, height,
         ok ? "succeeded" : "failed");
  check_guards(storage);
  if (!ok) return false;
  c.storage = std::move(storage);
  c.width = width;
  c.height = height;
  c.pitch = pitch;
  c.bytes_per_pixel = bpp;
  c.bound = true;
  current_ = &c;
  return true;
}

void Contexts::make_current(Input& in) {
  const int i = in.below(kMaxContexts + 1);
  if (i == kMaxContexts) return release_current();
  FuzzContext* c = slot(i);
  const int width = pick_size(in), height = pick_size(in);
  const int pitch_extra = in.below(4) == 0 ? in.below(9) : 0;
  if (!c) {
    uint8_t dummy[4];
    if (OSMesaMakeCurrent(nullptr, dummy, GL_UNSIGNED_BYTE, 1, 1)) fail("OSMesaMakeCurrent(NULL ctx) succeeded");
    return;
  }
  GLenum type = type_for(c->format);
  if (in.chance(64)) type = in.chance(2) ? GL_FLOAT : GL_UNSIGNED_SHORT;  // refused, and printed
  bind(*c, width, height, type, pitch_extra);
}

bool Contexts::rebind(int i) {
  FuzzContext* c = slot(i);
  if (!c || !c->bound) return false;
  if (!OSMesaMakeCurrent(c->ctx, c->image(), type_for(c->format), c->width, c->height))
    fail("OSMesaMakeCurrent with the context's own buffer failed");
  current_ = c;
  return true;
}

// OSMESA_ROW_LENGTH never beyond the buffer's pitch (a longer row is the
// application's promise that the buffer is larger); OSMESA_Y_UP either way.
void Contexts::pixel_store(Input& in) {
  FuzzContext* c = current_;
  if (!c) return;
  if (in.chance(2)) {
    OSMesaPixelStore(OSMESA_Y_UP, in.below(2));
    return;
  }
  const int choices[] = {0, c->width, c->pitch, in.below(c->pitch + 1), -1};
  const int value = choices[in.below(5)];
  OSMesaPixelStore(OSMESA_ROW_LENGTH, value);
  if (value >= 0) c->row_length = value;
  GLint got = -7;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &got);
  if (got != c->row_length) fail("OSMESA_ROW_LENGTH is %d, set %d", got, c->row_length);
}

// Reads every byte OSMesaGetColorBuffer/GetDepthBuffer hand out (ASan checks
// they are as large as they say).
void Contexts::read_back_buffers() {
  FuzzContext* c = current_;
  if (!c) return;
  GLint w = 0, h = 0, bytes = 0;
  void* p = nullptr;
  unsigned sum = 0;
  if (OSMesaGetDepthBuffer(c->ctx, &w, &h, &bytes, &p)) {
    if (w != c->width || h != c->height) fail("OSMesaGetDepthBuffer size %dx%d", w, h);
    const auto* b = static_cast<const uint8_t*>(p);
    for (size_t i = 0; i < size_t(w) * size_t(h) * size_t(bytes); ++i) sum += b[i];
  }
  GLint format = 0;
  if (!OSMesaGetColorBuffer(c->ctx, &w, &h, &format, &p)) fail("OSMesaGetColorBuffer failed");
  if (p != c->image() || GLenum(format) != c->format) fail("OSMesaGetColorBuffer answers another buffer");
  volatile unsigned sink = sum;
  (void)sink;
}

void Contexts::check_invariants() {
  for (auto& c : slots_)
    if (c) check_guards(c->storage);
  OSMesaContext expected = current_ ? current_->ctx : nullptr;
  if (OSMesaGetCurrentContext() != expected) fail("OSMesaGetCurrentContext is not the context made current");
}

// --- after each op -----------------------------------------------------------------

namespace {

// Inside glBegin/glEnd a query does nothing (and records
// GL_INVALID_OPERATION): the one way to ask whether a list left us there.
bool probe_inside_begin_end() {
  GLint mode = -12345;
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  return mode == -12345;
}

}  // namespace

void after_op(Contexts& contexts) {
  contexts.check_invariants();
  FuzzContext* c = contexts.current();
  if (!c) {
    if (glGetError() != GL_NO_ERROR) fail("glGetError without a current context");
    return;
  }
  if (!c->inside_known) {
    c->inside = probe_inside_begin_end();
    c->inside_known = true;
    if (c->inside) {
      c->pending = then(c->pending, kInvalidOperation);
      c->begin_array_limit = -1;  // a list's glBegin: the arrays were not asked
    }
  }
  if (c->inside) return;  // glGetError itself would be an error here
  c->begin_array_limit = -1;
  const GLenum e = glGetError();
  if (!(error_bit(e) & c->pending)) fail("glGetError() = 0x%x, expected set 0x%x", e, c->pending);
  c->pending = kNoError;
}

}  // namespace fuzz
