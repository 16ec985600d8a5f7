// The GL-call fuzzer's shared pieces: the byte reader, the model of what the
// harness knows about each context, and the error expectations.
//
// One input is a program: a few bytes choose the first context, then each op
// byte picks a generator (fuzz_generators.cpp) that reads its own operands.
// Running out of bytes reads zeros and ends the program. The harness owns
// every buffer it hands to FixedGL and sizes it for what it passes (client
// arrays, index lists, glReadPixels, the OSMesa colour buffer): reading or
// writing past one is FixedGL's fault, and ASan says so.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace fuzz {

// Reports a broken expectation and aborts, so libFuzzer records the input.
[[noreturn]] void fail(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// --- bytes to values ---------------------------------------------------------

class Input {
 public:
  Input(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }

  uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  // Little-endian. One read per statement: the operands of | have no order.
  uint16_t u16() {
    const uint16_t lo = u8();
    return uint16_t(lo | u8() << 8);
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    return lo | uint32_t(u16()) << 16;
  }
  // Uniform-ish in [0, n), n <= 256.
  int below(int n) { return u8() % n; }
  bool chance(int one_in) { return below(one_in) == 0; }

  // Values biased towards the ones that break things: NaN, infinities,
  // extremes, denormals, negative zero; otherwise values a scene would use.
  float any_float();
  double any_double();
  int32_t any_int();
  // Enums and bitfields: real GL enums, near misses, bogus values, masks.
  uint32_t any_enum();
  // A small count: mostly 0..max, sometimes negative or huge.
  int32_t count(int max);

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// --- expected GL errors --------------------------------------------------------

// A set of errors glGetError may answer; bit 0 is GL_NO_ERROR.
using ErrorSet = uint32_t;
ErrorSet error_bit(GLenum e);  // an unknown code maps to a bit no set allows
constexpr ErrorSet kNoError = 1u << 0;
constexpr ErrorSet kInvalidEnum = 1u << 1;
constexpr ErrorSet kInvalidValue = 1u << 2;
constexpr ErrorSet kInvalidOperation = 1u << 3;
constexpr ErrorSet kStackOverflow = 1u << 4;
constexpr ErrorSet kStackUnderflow = 1u << 5;
constexpr ErrorSet kOutOfMemory = 1u << 6;
constexpr ErrorSet kAnyError = (1u << 7) - 1;  // the harness cannot tell

// The sticky first error: after calls a then b, glGetError answers a's
// error if a made one, else b's.
inline ErrorSet then(ErrorSet a, ErrorSet b) { return (a & kNoError) ? (a & ~kNoError) | b : a; }

// Errors for a command that checks several conditions: the spec does not say
// which one a call breaking two of them reports, so any of those.
class Checks {
 public:
  Checks& fail_if(bool broken, ErrorSet e) {
    if (broken) set_ |= e;
    return *this;
  }
  ErrorSet result() const { return set_ ? set_ : kNoError; }

 private:
  ErrorSet set_ = 0;
};

// --- contexts ------------------------------------------------------------------

// One OSMesa context and what the harness knows about its GL state.
struct FuzzContext {
  OSMesaContext ctx = nullptr;
  GLenum format = OSMESA_RGBA;

  // The bound colour buffer: guard band, pitch * height pixels, guard band.
  std::vector<uint8_t> storage;
  int width = 0, height = 0, pitch = 0, bytes_per_pixel = 0;
  bool bound = false;
  int row_length = 0;  // OSMESA_ROW_LENGTH as the harness last set it

  bool inside = false;        // between glBegin and glEnd
  bool inside_known = true;   // false after list execution: probe again
  bool compiling = false;     // between a successful glNewList and glEndList
  int calls_in_list = 0;      // glCallList names compiled into the open list
  ErrorSet pending = kNoError;  // what glGetError should answer now
  // Highest element index every enabled client array can be read at,
  // cached at glBegin for glArrayElement inside; -1 when not known.
  int64_t begin_array_limit = -1;

  uint8_t* image() { return storage.data() + kGuardBytes; }
  static constexpr size_t kGuardBytes = 256;
};

// All live contexts (at most kMaxContexts) and which one is current.
class Contexts {
 public:
  static constexpr int kMaxContexts = 3;
  ~Contexts();

  FuzzContext* current() { return current_; }
  FuzzContext* slot(int i) { return slots_[size_t(i)].get(); }

  void create(Input& in);
  void make_current(Input& in);
  void destroy(int i);
  void release_current();
  // Binds context i again with its own buffer and size (no resize).
  bool rebind(int i);
  void pixel_store(Input& in);
  void read_back_buffers();

  // Every guard band still holds its pattern; OSMesaGetCurrentContext agrees.
  void check_invariants();

 private:
  bool bind(FuzzContext& c, int width, int height, GLenum type, int pitch_extra);
  std::array<std::unique_ptr<FuzzContext>, kMaxContexts> slots_;
  FuzzContext* current_ = nullptr;
};

// --- the program ---------------------------------------------------------------

// Runs one input as a program of GL and OSMesa calls.
void run_program(Input& in);

// Settles what the harness knows after an op and checks glGetError.
void after_op(Contexts& contexts);

// The op table: hand-written generators, then every entry point of
// GL/fixedgl_entrypoints.h (fuzz_entrypoints.cpp) that has none.
struct Harness;
using Generator = void (*)(Harness&);
struct Op {
  const char* name;
  Generator run;
  bool generic = false;  // an entry point called with arbitrary arguments
};
const std::vector<Op>& ops();

struct Harness {
  Input& in;
  // Client arrays point into this; its end is the end of what may be read.
  // Declared before the contexts, so they are destroyed first.
  std::vector<uint8_t> arena;
  Contexts contexts;

  explicit Harness(Input& input);
  FuzzContext* ctx() { return contexts.current(); }
  // Adds the errors the next call may make to the current context's pending set.
  void expect(ErrorSet e);
  // True when the current context is outside glBegin/glEnd and not compiling:
  // the states in which the harness predicts errors exactly.
  bool predictable();
};

// Generic calls through the entry-point table (fuzz_entrypoints.cpp).
struct EntryPoint {
  const char* name;
  Generator call;
  bool needs_hand_generator;  // takes a raw buffer pointer
};
const std::vector<EntryPoint>& entry_points();

// Index of the largest element every enabled client array can supply from
// the arena: -1 when none can, or when an enabled array points elsewhere.
int64_t client_array_limit(const Harness& h);

}  // namespace fuzz
