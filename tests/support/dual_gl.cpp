#include "support/dual_gl.h"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fgltest {

void corner_gradient_quad(const GLDispatch& gl, const float (&colors)[4][4]) {
  const float corners[4][2] = {{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}};
  gl.Begin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    gl.Color4fv(colors[i]);
    gl.Vertex2fv(corners[i]);
  }
  gl.End();
}

namespace {

Implementations* load_both() {
  // llvmpipe's output does not depend on its thread count
  // (mesa-reference.md); without worker threads contexts are cheaper to make.
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  auto* impl = new Implementations;
  std::string err;
  if (!impl->fixedgl.load(FIXEDGL_LIBRARY_PATH, &err))
    impl->error = "cannot load FixedGL: " + err;
  else if (!impl->mesa.load(MESA_OSMESA_LIBRARY_PATH, &err))
    impl->error = "cannot load Mesa's OSMesa (the reference): " + err;
  return impl;
}

}  // namespace

const Implementations& implementations() {
  static const Implementations* impl = load_both();
  return *impl;
}

bool both_loaded() {
  const Implementations& impl = implementations();
  if (impl.error.empty()) return true;
  ADD_FAILURE() << impl.error;
  return false;
}

OffscreenContext::OffscreenContext(const GLDispatch& gl_in, const ContextSpec& spec)
    : gl(gl_in), buffer_(size_t(spec.width) * size_t(spec.height), 0u) {
  ctx_ = gl.OSMesaCreateContextExt(OSMESA_RGBA, spec.depth_bits, spec.stencil_bits,
                                   spec.accum_bits, nullptr);
  ok_ = ctx_ && gl.OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, spec.width,
                                     spec.height);
  if (!ok_) ADD_FAILURE() << gl.path << ": cannot create and bind an OSMesa context";
}

OffscreenContext::~OffscreenContext() {
  gl.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  if (ctx_) gl.OSMesaDestroyContext(ctx_);
}

std::string error_name(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", unsigned(e));
  return buf;
}

std::string float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g (0x%08" PRIx32 ")", double(f), u);
  return buf;
}

std::string double_bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, 8);
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.17g (0x%016" PRIx64 ")", d, u);
  return buf;
}

namespace {

// Values no implementation writes for the queries we make: a slot still
// holding one was not written.
constexpr GLint kIntSentinel = -0x5a5a5a5a;
constexpr float kFloatSentinel = -1234.5f;
constexpr double kDoubleSentinel = -98765.25;
constexpr GLboolean kBoolSentinel = 0x5a;

template <class T, class Format>
std::string join(const T* v, int count, T sentinel, Format&& format) {
  std::string s;
  for (int i = 0; i < count; ++i) {
    if (i) s += ", ";
    s += std::memcmp(&v[i], &sentinel, sizeof(T)) == 0 ? "untouched" : format(v[i]);
  }
  return s;
}

}  // namespace

void Trace::error(const std::string& label) {
  lines.push_back({label + ": glGetError", error_name(gl.GetError())});
}

void Trace::error(const std::string& label, GLenum spec_error) {
  const GLenum e = gl.GetError();
  if (is_reference && e != spec_error)
    ADD_FAILURE() << "test case is wrong: " << label << " gives " << error_name(e)
                  << " in Mesa, the case expects " << error_name(spec_error);
  lines.push_back({label + ": glGetError", error_name(e)});
}

void Trace::integers(GLenum pname, int count, const std::string& label) {
  GLint v[16];
  for (GLint& x : v) x = kIntSentinel;
  gl.GetIntegerv(pname, v);
  lines.push_back({label + ": glGetIntegerv",
                   join(v, count, kIntSentinel, [](GLint x) { return std::to_string(x); })});
}

void Trace::floats(GLenum pname, int count, const std::string& label) {
  GLfloat v[16];
  for (GLfloat& x : v) x = kFloatSentinel;
  gl.GetFloatv(pname, v);
  lines.push_back({label + ": glGetFloatv", join(v, count, kFloatSentinel, float_bits)});
}

void Trace::doubles(GLenum pname, int count, const std::string& label) {
  GLdouble v[16];
  for (GLdouble& x : v) x = kDoubleSentinel;
  gl.GetDoublev(pname, v);
  lines.push_back({label + ": glGetDoublev", join(v, count, kDoubleSentinel, double_bits)});
}

void Trace::booleans(GLenum pname, int count, const std::string& label) {
  GLboolean v[16];
  for (GLboolean& x : v) x = kBoolSentinel;
  gl.GetBooleanv(pname, v);
  lines.push_back({label + ": glGetBooleanv",
                   join(v, count, kBoolSentinel, [](GLboolean b) { return std::to_string(b); })});
}

void Trace::is_enabled(GLenum cap, const std::string& label) {
  lines.push_back({label + ": glIsEnabled", std::to_string(gl.IsEnabled(cap))});
}

void Trace::note(const std::string& label, const std::string& value) {
  lines.push_back({label, value});
}

void Trace::pixels(const std::string& label, int w, int h) {
  std::vector<uint8_t> rgba(size_t(w) * size_t(h) * 4);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  std::string hex;
  for (uint8_t b : rgba) {
    char text[4];
    std::snprintf(text, sizeof text, "%02x", b);
    hex += text;
  }
  lines.push_back({label + ": glReadPixels", hex});
}

void expect_same_as_mesa(const Script& script, const ContextSpec& spec) {
  if (!both_loaded()) return;
  const Implementations& impl = implementations();
  Trace mesa(impl.mesa, true), fixedgl(impl.fixedgl, false);
  {
    OffscreenContext ctx(impl.mesa, spec);
    if (!ctx.ok()) return;
    script(mesa);
  }
  {
    OffscreenContext ctx(impl.fixedgl, spec);
    if (!ctx.ok()) return;
    script(fixedgl);
  }
  ASSERT_EQ(mesa.lines.size(), fixedgl.lines.size()) << "the script is not deterministic";
  for (size_t i = 0; i < mesa.lines.size(); ++i) {
    EXPECT_EQ(mesa.lines[i].value, fixedgl.lines[i].value)
        << "step " << i << ", " << mesa.lines[i].label << " (Mesa: expected, FixedGL: actual)";
  }
}

}  // namespace fgltest
