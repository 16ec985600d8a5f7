// Runs the same GL calls on FixedGL and on Mesa's OSMesa in one process and
// compares what they answer. Both libraries export the same names, so every
// call goes through a GLDispatch (conformance/gl_dispatch.h); each library
// keeps its own current context, so both can be current at once.
//
// The expectation is always Mesa's answer in the same run, never a value
// written into the test.
#pragma once

#include <GL/osmesa.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gl_dispatch.h"

namespace fgltest {

// Both libraries, loaded once per process (paths from the build:
// FIXEDGL_LIBRARY_PATH, MESA_OSMESA_LIBRARY_PATH). `error` is empty when both
// loaded.
struct Implementations {
  GLDispatch fixedgl;
  GLDispatch mesa;
  std::string error;
};
const Implementations& implementations();

// Fails the current test (and returns false) unless both libraries loaded.
bool both_loaded();

struct ContextSpec {
  int depth_bits = 24;
  int stencil_bits = 8;
  int accum_bits = 0;  // above 0: with an accumulation buffer
  int width = 16;
  int height = 16;
};

// An OSMESA_RGBA context on its own colour buffer, made current on
// construction; released and destroyed on destruction.
class OffscreenContext {
 public:
  OffscreenContext(const GLDispatch& gl, const ContextSpec& spec);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  bool ok() const { return ok_; }
  const GLDispatch& gl;

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<uint32_t> buffer_;
  bool ok_ = false;
};

// What one implementation did: labelled observations in call order.
class Trace {
 public:
  Trace(const GLDispatch& gl, bool is_reference) : gl(gl), is_reference(is_reference) {}
  const GLDispatch& gl;
  const bool is_reference;  // this is Mesa's trace

  // glGetError(), by name ("GL_INVALID_ENUM").
  void error(const std::string& label);
  // The same, and checks that Mesa indeed answers `spec_error`: a case whose
  // "bad" argument Mesa accepts would otherwise test nothing.
  void error(const std::string& label, GLenum spec_error);
  // glGet*v(pname) with `count` values. The output array is pre-filled with a
  // sentinel, so a query that writes nothing shows up as "untouched".
  void integers(GLenum pname, int count, const std::string& label);
  void floats(GLenum pname, int count, const std::string& label);
  void doubles(GLenum pname, int count, const std::string& label);
  void booleans(GLenum pname, int count, const std::string& label);
  void is_enabled(GLenum cap, const std::string& label);
  void note(const std::string& label, const std::string& value);
  // glReadPixels of the window's bottom-left w x h RGBA bytes, in hex.
  void pixels(const std::string& label, int w, int h);

  struct Line {
    std::string label, value;
  };
  std::vector<Line> lines;
};

using Script = std::function<void(Trace&)>;

// Runs `script` in a fresh context of each library and EXPECTs the two traces
// to be identical, line by line (Mesa's line is the expectation).
void expect_same_as_mesa(const Script& script, const ContextSpec& spec = {});

// Formatting shared by the tests' messages.
std::string error_name(GLenum e);
std::string float_bits(float f);    // "1.5 (0x3fc00000)"
std::string double_bits(double d);  // "1.5 (0x3ff8000000000000)"

// A full-window quad with one colour per corner (lower left, lower right,
// upper right, upper left): a gradient for the readback tests.
void corner_gradient_quad(const GLDispatch& gl, const float (&colors)[4][4]);

}  // namespace fgltest
