// Matrix commands against Mesa, bit for bit: the same glRotate/glTranslate/
// glScale/glFrustum/glOrtho/glMultMatrix/glLoadMatrix/push/pop sequence is
// applied to a FixedGL and a Mesa context, and after every command the three
// current matrices are read back with glGetFloatv and compared with memcmp.
// Mesa's result in the same run is the expectation (mesa-reference.md: the
// matrices must agree to the last bit, or clip coordinates differ).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "support/dual_gl.h"
#include "support/rng.h"

namespace fgltest {
namespace {

// One GL command, with the text the failure messages show.
struct Op {
  std::string text;
  std::function<void(const GLDispatch&)> apply;
};

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

template <class T>
std::string list16(const T* m) {
  std::string s = "{";
  for (int i = 0; i < 16; ++i) s += fmt(i ? ", %.9g" : "%.9g", double(m[i]));
  return s + "}";
}

// --- The commands ---------------------------------------------------------

Op rotatef(float a, float x, float y, float z) {
  return {fmt("glRotatef(%.9g, %.9g, %.9g, %.9g)", a, x, y, z),
          [=](const GLDispatch& gl) { gl.Rotatef(a, x, y, z); }};
}
Op rotated(double a, double x, double y, double z) {
  return {fmt("glRotated(%.17g, %.17g, %.17g, %.17g)", a, x, y, z),
          [=](const GLDispatch& gl) { gl.Rotated(a, x, y, z); }};
}
Op translatef(float x, float y, float z) {
  return {fmt("glTranslatef(%.9g, %.9g, %.9g)", x, y, z),
          [=](const GLDispatch& gl) { gl.Translatef(x, y, z); }};
}
Op translated(double x, double y, double z) {
  return {fmt("glTranslated(%.17g, %.17g, %.17g)", x, y, z),
          [=](const GLDispatch& gl) { gl.Translated(x, y, z); }};
}
Op scalef(float x, float y, float z) {
  return {fmt("glScalef(%.9g, %.9g, %.9g)", x, y, z),
          [=](const GLDispatch& gl) { gl.Scalef(x, y, z); }};
}
Op scaled(double x, double y, double z) {
  return {fmt("glScaled(%.17g, %.17g, %.17g)", x, y, z),
          [=](const GLDispatch& gl) { gl.Scaled(x, y, z); }};
}
Op frustum(double l, double r, double b, double t, double n, double f) {
  return {fmt("glFrustum(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g)", l, r, b, t, n, f),
          [=](const GLDispatch& gl) { gl.Frustum(l, r, b, t, n, f); }};
}
Op ortho(double l, double r, double b, double t, double n, double f) {
  return {fmt("glOrtho(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g)", l, r, b, t, n, f),
          [=](const GLDispatch& gl) { gl.Ortho(l, r, b, t, n, f); }};
}

enum class MatrixCall {
  kLoadf, kLoadd, kMultf, kMultd, kLoadTransposef, kLoadTransposed, kMultTransposef,
  kMultTransposed
};

Op matrix_call(MatrixCall call, const std::array<double, 16>& m) {
  std::array<float, 16> f;
  for (int i = 0; i < 16; ++i) f[i] = float(m[i]);
  switch (call) {
    case MatrixCall::kLoadf:
      return {"glLoadMatrixf" + list16(f.data()), [=](const GLDispatch& gl) { gl.LoadMatrixf(f.data()); }};
    case MatrixCall::kLoadd:
      return {"glLoadMatrixd" + list16(m.data()), [=](const GLDispatch& gl) { gl.LoadMatrixd(m.data()); }};
    case MatrixCall::kMultf:
      return {"glMultMatrixf" + list16(f.data()), [=](const GLDispatch& gl) { gl.MultMatrixf(f.data()); }};
    case MatrixCall::kMultd:
      return {"glMultMatrixd" + list16(m.data()), [=](const GLDispatch& gl) { gl.MultMatrixd(m.data()); }};
    case MatrixCall::kLoadTransposef:
      return {"glLoadTransposeMatrixf" + list16(f.data()),
              [=](const GLDispatch& gl) { gl.LoadTransposeMatrixf(f.data()); }};
    case MatrixCall::kLoadTransposed:
      return {"glLoadTransposeMatrixd" + list16(m.data()),
              [=](const GLDispatch& gl) { gl.LoadTransposeMatrixd(m.data()); }};
    case MatrixCall::kMultTransposef:
      return {"glMultTransposeMatrixf" + list16(f.data()),
              [=](const GLDispatch& gl) { gl.MultTransposeMatrixf(f.data()); }};
    case MatrixCall::kMultTransposed:
      return {"glMultTransposeMatrixd" + list16(m.data()),
              [=](const GLDispatch& gl) { gl.MultTransposeMatrixd(m.data()); }};
  }
  return {};
}

const char* mode_name(GLenum mode) {
  return mode == GL_MODELVIEW ? "GL_MODELVIEW" : mode == GL_PROJECTION ? "GL_PROJECTION" : "GL_TEXTURE";
}
Op matrix_mode(GLenum mode) {
  return {fmt("glMatrixMode(%s)", mode_name(mode)),
          [=](const GLDispatch& gl) { gl.MatrixMode(mode); }};
}
Op push_matrix() { return {"glPushMatrix()", [](const GLDispatch& gl) { gl.PushMatrix(); }}; }
Op pop_matrix() { return {"glPopMatrix()", [](const GLDispatch& gl) { gl.PopMatrix(); }}; }
Op load_identity() { return {"glLoadIdentity()", [](const GLDispatch& gl) { gl.LoadIdentity(); }}; }
// A draw makes Mesa validate its state, which re-analyses the modelview
// matrix (main/matrix.c _mesa_update_modelview_project) and so changes which
// product later commands on it use (m_matrix.c matrix_multf).
Op draw_point() {
  return {"glBegin(GL_POINTS) glVertex2f(0, 0) glEnd()", [](const GLDispatch& gl) {
            gl.Begin(GL_POINTS);
            gl.Vertex2f(0.0f, 0.0f);
            gl.End();
          }};
}

// --- Lockstep execution -----------------------------------------------------

// How FixedGL's state differs from Mesa's after a command.
enum class Difference { kNone, kError, kSignedZerosOnly, kBits };

// A FixedGL and a Mesa context side by side. Each case runs on a pushed
// copy of the initial matrices (glPushMatrix on every stack, undone after
// the case), not merely after glLoadIdentity: Mesa's matrices carry flags
// that decide which product later commands use, and glLoadIdentity keeps
// them (m_matrix.c _math_matrix_set_identity). A pushed copy carries the
// initial flags (_math_matrix_push_copy), so every case starts exactly as
// in a fresh context, and a reported case reproduces from its own command
// list, without the cost of a new Mesa context per case (10 ms under ASan).
class Lockstep {
 public:
  Lockstep()
      : mesa_(implementations().mesa, ContextSpec{}),
        fixedgl_(implementations().fixedgl, ContextSpec{}) {}

  bool ok() const { return mesa_.ok() && fixedgl_.ok(); }
  int compared() const { return compared_; }  // commands run and compared so far

  // Runs the commands on both, comparing all three matrices and the error
  // after each; stops at the first difference, describing it in `report`.
  Difference run(const std::vector<Op>& ops, std::string& report) {
    begin_case();
    std::string history;
    Difference d = Difference::kNone;
    for (const Op& op : ops) {
      history += "  " + op.text + "\n";
      op.apply(mesa_.gl);
      op.apply(fixedgl_.gl);
      ++compared_;
      d = compare(report);
      if (d != Difference::kNone) {
        report += "after:\n" + history;
        break;
      }
    }
    end_case();
    return d;
  }

 private:
  static constexpr GLenum kModes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
  static GLenum depth_query(GLenum mode) {
    return mode == GL_MODELVIEW    ? GL_MODELVIEW_STACK_DEPTH
           : mode == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH
                                   : GL_TEXTURE_STACK_DEPTH;
  }

  void begin_case() {
    for (const GLDispatch* gl : {&mesa_.gl, &fixedgl_.gl}) {
      for (GLenum mode : kModes) {
        gl->MatrixMode(mode);
        gl->PushMatrix();
      }
      gl->MatrixMode(GL_MODELVIEW);
      gl->GetError();
    }
  }

  // Pops everything the case pushed and its copy of the initial matrices.
  void end_case() {
    for (const GLDispatch* gl : {&mesa_.gl, &fixedgl_.gl}) {
      for (GLenum mode : kModes) {
        gl->MatrixMode(mode);
        GLint depth = 0;
        gl->GetIntegerv(depth_query(mode), &depth);
        for (; depth > 1; --depth) gl->PopMatrix();
      }
      gl->MatrixMode(GL_MODELVIEW);
      gl->GetError();
    }
  }

 private:
  Difference compare(std::string& report) {
    const GLenum mesa_error = mesa_.gl.GetError();
    const GLenum fixedgl_error = fixedgl_.gl.GetError();
    if (mesa_error != fixedgl_error) {
      report = "glGetError after the last command: Mesa " + error_name(mesa_error) +
               ", FixedGL " + error_name(fixedgl_error) + "\n";
      return Difference::kError;
    }
    for (GLenum which : {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX}) {
      float expected[16], actual[16];
      mesa_.gl.GetFloatv(which, expected);
      fixedgl_.gl.GetFloatv(which, actual);
      if (std::memcmp(expected, actual, sizeof expected) == 0) continue;
      bool zeros_only = true;
      report = std::string(which == GL_MODELVIEW_MATRIX    ? "GL_MODELVIEW_MATRIX"
                           : which == GL_PROJECTION_MATRIX ? "GL_PROJECTION_MATRIX"
                                                           : "GL_TEXTURE_MATRIX") +
               " differs from Mesa's:\n";
      for (int i = 0; i < 16; ++i) {
        if (std::memcmp(&expected[i], &actual[i], 4) == 0) continue;
        zeros_only = zeros_only && expected[i] == 0.0f && actual[i] == 0.0f;
        report += fmt("  m[%2d]: Mesa %s, FixedGL %s\n", i, float_bits(expected[i]).c_str(),
                      float_bits(actual[i]).c_str());
      }
      return zeros_only ? Difference::kSignedZerosOnly : Difference::kBits;
    }
    return Difference::kNone;
  }

  OffscreenContext mesa_;
  OffscreenContext fixedgl_;
  int compared_ = 0;
};

// Runs `cases` cases of make_case(rng), each from the initial state. Every
// differing case fails the test; the first few are shown in full, then a
// count of all of them, split by kind, so one bug does not hide another.
template <class MakeCase>
void run_cases(uint32_t seed, int cases, MakeCase&& make_case) {
  if (!both_loaded()) return;
  Rng rng(seed);
  Lockstep step;
  ASSERT_TRUE(step.ok());
  int differing[4] = {0, 0, 0, 0};
  int shown = 0;
  for (int i = 0; i < cases; ++i) {
    const std::vector<Op> ops = make_case(rng);
    std::string report;
    const Difference d = step.run(ops, report);
    if (d == Difference::kNone) continue;
    ++differing[int(d)];
    if (shown++ < 3) ADD_FAILURE() << report << "(case " << i << " of seed " << seed << ")";
  }
  EXPECT_GE(step.compared(), cases) << "the cases ran no commands";
  const int total = differing[1] + differing[2] + differing[3];
  EXPECT_EQ(total, 0) << total << " of " << cases << " cases differ from Mesa: "
                      << differing[int(Difference::kError)] << " in glGetError, "
                      << differing[int(Difference::kSignedZerosOnly)]
                      << " only in the sign of zero elements, "
                      << differing[int(Difference::kBits)] << " in other bits";
}

// --- Random arguments -------------------------------------------------------

double random_angle(Rng& rng) {
  switch (rng.below(6)) {
    case 0: return 90.0 * double(rng.below(9) - 4);  // exact quarter turns, and 0
    case 1: return rng.sign() * rng.uniform(1e-6, 1e-3);
    case 2: return rng.uniform(-1e4, 1e4);
    default: return rng.uniform(-360.0, 360.0);
  }
}

// A rotation about every kind of axis Mesa's _math_matrix_rotate tells apart:
// a single non-zero component (its axis-aligned special cases, either sign,
// any magnitude), general axes, the zero axis, and axes whose length is
// below, at or just above the 1e-4 cut-off under which Mesa leaves the
// matrix alone.
std::array<double, 3> random_axis(Rng& rng) {
  std::array<double, 3> a{0.0, 0.0, 0.0};
  switch (rng.below(8)) {
    case 0:
    case 1: {  // axis-aligned
      static const double kMagnitudes[] = {1.0, 2.5, 1e-30, 1e-6, 1e6};
      a[rng.below(3)] = rng.sign() * (rng.chance(0.5) ? kMagnitudes[rng.below(5)]
                                                      : rng.uniform(0.01, 10.0));
      break;
    }
    case 2: {  // two components, the third exactly zero
      const int zero = rng.below(3);
      for (int k = 0; k < 3; ++k) a[k] = k == zero ? 0.0 : rng.uniform(-2.0, 2.0);
      break;
    }
    case 3: break;  // the zero axis
    case 4:        // tiny: |axis| < 1e-4 with every component non-zero
      for (double& c : a) c = rng.sign() * rng.uniform(1e-6, 5e-5);
      break;
    case 5: {  // length within 0.1% of the 1e-4 cut-off, either side
      double len2 = 0.0;
      for (double& c : a) c = rng.uniform(0.1, 1.0), len2 += c * c;
      const double scale = 1e-4 * (1.0 + rng.uniform(-1e-3, 1e-3)) / std::sqrt(len2);
      for (double& c : a) c *= rng.sign() * scale;
      break;
    }
    default:
      for (double& c : a) c = rng.uniform(-3.0, 3.0);
  }
  return a;
}

Op random_rotation(Rng& rng) {
  const double angle = random_angle(rng);
  const auto a = random_axis(rng);
  if (rng.chance(0.5)) return rotatef(float(angle), float(a[0]), float(a[1]), float(a[2]));
  return rotated(angle, a[0], a[1], a[2]);
}

Op random_translation(Rng& rng) {
  const double x = rng.uniform(-10, 10), y = rng.uniform(-10, 10), z = rng.uniform(-10, 10);
  return rng.chance(0.5) ? translatef(float(x), float(y), float(z)) : translated(x, y, z);
}

Op random_scale(Rng& rng) {
  auto factor = [&] {
    switch (rng.below(10)) {
      case 0: return 0.0;
      case 1: return -0.0;  // signed zeros in the matrix exercise the products' zero terms
      case 2: return -1.0;
      default: return rng.uniform(-3.0, 3.0);
    }
  };
  const double x = factor(), y = factor(), z = factor();
  return rng.chance(0.5) ? scalef(float(x), float(y), float(z)) : scaled(x, y, z);
}

Op random_frustum(Rng& rng) {
  const double l = -rng.uniform(0.01, 3), r = rng.uniform(0.01, 3);
  const double b = -rng.uniform(0.01, 3), t = rng.uniform(0.01, 3);
  const double n = rng.uniform(0.001, 5), f = n + rng.uniform(0.01, 1000);
  // Asymmetric volumes too: the off-centre terms a, b of the matrix.
  const double shift = rng.chance(0.5) ? rng.uniform(-2, 2) : 0.0;
  return frustum(l + shift, r + shift, b, t, n, f);
}

Op random_ortho(Rng& rng) {
  double l = rng.uniform(-100, 100), r = rng.uniform(-100, 100);
  double b = rng.uniform(-100, 100), t = rng.uniform(-100, 100);
  double n = rng.uniform(-100, 100), f = rng.uniform(-100, 100);
  if (l == r) r += 1;
  if (b == t) t += 1;
  if (n == f) f += 1;
  return ortho(l, r, b, t, n, f);
}

std::array<double, 16> random_matrix(Rng& rng, bool transposed) {
  std::array<double, 16> m;
  for (double& v : m) v = rng.uniform(-2.0, 2.0);
  switch (rng.below(4)) {
    case 0: {  // affine: last row (0, 0, 0, 1)
      for (int col = 0; col < 4; ++col) {
        double& v = m[transposed ? 12 + col : col * 4 + 3];
        v = col == 3 ? 1.0 : 0.0;
      }
      break;
    }
    case 1:  // the identity: Mesa's glMultMatrix skips it
      for (int i = 0; i < 16; ++i) m[i] = i % 5 == 0 ? 1.0 : 0.0;
      break;
    default: break;
  }
  return m;
}

Op random_matrix_call(Rng& rng) {
  const auto call = MatrixCall(rng.below(8));
  const bool transposed = call == MatrixCall::kLoadTransposef ||
                          call == MatrixCall::kLoadTransposed ||
                          call == MatrixCall::kMultTransposef ||
                          call == MatrixCall::kMultTransposed;
  return matrix_call(call, random_matrix(rng, transposed));
}

// A generic modelview a test can start from: not the identity, not axis
// aligned, so rotations have non-trivial products to get right.
std::vector<Op> random_base(Rng& rng) {
  std::vector<Op> ops;
  ops.push_back(random_translation(rng));
  ops.push_back(rotatef(float(rng.uniform(-180, 180)), float(rng.uniform(-1, 1)),
                        float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))));
  ops.push_back(scalef(float(rng.uniform(0.2, 3)), float(rng.uniform(0.2, 3)),
                       float(rng.uniform(0.2, 3))));
  return ops;
}

// --- Tests ------------------------------------------------------------------

// Each of the six signed axes, for the angles where the special cases could
// go wrong (quarter turns, exact sin/cos values, tiny and huge angles), at
// several axis magnitudes, through glRotatef and glRotated.
TEST(MatrixVsMesa, AxisAlignedRotationsOfBothSignsMatchBitForBit) {
  const double angles[] = {90, -90, 180, -180, 270, 360, 30, -45, 1e-3, 12345.678, 0.5};
  const double magnitudes[] = {1.0, 3.0, 1e-30};
  uint32_t round = 0;
  run_cases(101, 2 * 6 * 11 * 3, [&](Rng& rng) {
    const uint32_t i = round++;
    const bool use_double = i % 2;
    const int axis = int(i / 2 % 3);
    const double sign = (i / 6) % 2 ? -1.0 : 1.0;
    const double angle = angles[i / 12 % 11];
    const double mag = magnitudes[i / 132 % 3];
    std::array<double, 3> a{0, 0, 0};
    a[axis] = sign * mag;
    std::vector<Op> ops = random_base(rng);
    ops.push_back(use_double ? rotated(angle, a[0], a[1], a[2])
                             : rotatef(float(angle), float(a[0]), float(a[1]), float(a[2])));
    return ops;
  });
}

// General, zero, tiny and near-threshold axes, one rotation on a random base.
TEST(MatrixVsMesa, RotationsAboutAnyAxisMatchBitForBit) {
  run_cases(202, 600, [](Rng& rng) {
    std::vector<Op> ops = random_base(rng);
    ops.push_back(random_rotation(rng));
    ops.push_back(random_rotation(rng));
    return ops;
  });
}

// The zero axis, and axes shorter than 1e-4, leave the matrix as it was.
TEST(MatrixVsMesa, ZeroAndTinyAxesMatchBitForBit) {
  run_cases(303, 40, [](Rng& rng) {
    std::vector<Op> ops = random_base(rng);
    ops.push_back(rotatef(float(rng.uniform(-360, 360)), 0, 0, 0));
    ops.push_back(rotatef(float(rng.uniform(-360, 360)), 5e-5f, -5e-5f, 5e-5f));
    ops.push_back(rotated(rng.uniform(-360, 360), 1e-5, 1e-5, 0));
    ops.push_back(rotatef(float(rng.uniform(-360, 360)), 1e-20f, 1e-20f, 1e-20f));
    return ops;
  });
}

// Projections on top of a projection, on a random modelview base too.
TEST(MatrixVsMesa, FrustumAndOrthoMatchBitForBit) {
  run_cases(404, 150, [](Rng& rng) {
    std::vector<Op> ops;
    if (rng.chance(0.5)) ops.push_back(matrix_mode(GL_PROJECTION));
    else ops = random_base(rng);
    for (int k = 1 + rng.below(2); k > 0; --k)
      ops.push_back(rng.chance(0.5) ? random_frustum(rng) : random_ortho(rng));
    ops.push_back(random_translation(rng));
    ops.push_back(random_rotation(rng));
    return ops;
  });
}

// Every glLoad/glMult[Transpose]Matrix{f,d}, affine and identity arguments
// included, followed by the commands whose product choice depends on what
// came before.
TEST(MatrixVsMesa, LoadAndMultMatrixVariantsMatchBitForBit) {
  run_cases(505, 200, [](Rng& rng) {
    std::vector<Op> ops;
    if (rng.chance(0.5)) ops = random_base(rng);
    ops.push_back(random_matrix_call(rng));
    ops.push_back(random_matrix_call(rng));
    ops.push_back(random_rotation(rng));
    ops.push_back(random_translation(rng));
    return ops;
  });
}

// glPushMatrix copies, glPopMatrix restores what was pushed, on all stacks.
TEST(MatrixVsMesa, PushAndPopRestoreTheSavedMatrix) {
  run_cases(606, 60, [](Rng& rng) {
    std::vector<Op> ops;
    for (GLenum mode : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) {
      ops.push_back(matrix_mode(mode));
      ops.push_back(random_rotation(rng));
      ops.push_back(push_matrix());
      ops.push_back(random_translation(rng));
      ops.push_back(push_matrix());
      ops.push_back(random_matrix_call(rng));
      ops.push_back(pop_matrix());
      ops.push_back(random_scale(rng));
      ops.push_back(pop_matrix());
    }
    return ops;
  });
}

// Long random mixtures of everything, modes and draws included.
TEST(MatrixVsMesa, RandomCommandSequencesMatchBitForBit) {
  run_cases(707, 1000, [](Rng& rng) {
    std::vector<Op> ops;
    int depth[3] = {1, 1, 1};  // modelview, projection, texture
    int mode = 0;
    const GLenum modes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
    for (int n = 2 + rng.below(10); n > 0; --n) {
      switch (rng.below(14)) {
        case 0:
        case 1:
        case 2: ops.push_back(random_rotation(rng)); break;
        case 3: ops.push_back(random_translation(rng)); break;
        case 4: ops.push_back(random_scale(rng)); break;
        case 5: ops.push_back(random_frustum(rng)); break;
        case 6: ops.push_back(random_ortho(rng)); break;
        case 7:
        case 8: ops.push_back(random_matrix_call(rng)); break;
        case 9:
          if (depth[mode] < 8) ops.push_back(push_matrix()), ++depth[mode];
          break;
        case 10:
          if (depth[mode] > 1) ops.push_back(pop_matrix()), --depth[mode];
          break;
        case 11:
          mode = rng.below(3);
          ops.push_back(matrix_mode(modes[mode]));
          break;
        case 12: ops.push_back(draw_point()); break;
        default: ops.push_back(load_identity()); break;
      }
    }
    return ops;
  });
}

// --- Signed zeros, infinities, NaN -------------------------------------------
//
// Random values almost never make a product's zero terms matter. These
// matrices do: with -0 elements, a product that adds one more `+0` term
// (a*0 + ... + 0) turns -0 into +0, and with an infinite element an extra
// `inf * 0` term makes NaN. So they tell apart products and commands that
// random cases cannot.

std::vector<std::array<double, 16>> special_matrices() {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {
      {-0.0, -0.0, 0, 0, 0, -0.0, 0, 0, 0, 0, -0.0, 0, 0, 0, 0, 1},  // signed-zero diagonal
      {1, -0.0, -0.0, 0, -0.0, 1, -0.0, 0, -0.0, -0.0, 1, 0, 0, 0, 0, 1},
      {-0.0, -0.0, -0.0, 0, -0.0, -0.0, -0.0, 0, -0.0, -0.0, -0.0, 0, 5, -7, 3, 1},
      {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, inf, 0, 0, 1},  // affine, infinite translation
      {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, -inf, nan, 1},
      {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -0.0},
  };
}

const std::array<double, 16> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
// Equal to the identity element by element, not bit for bit.
const std::array<double, 16> kSignedZeroIdentity = {1, -0.0, -0.0, -0.0, -0.0, 1, -0.0, -0.0,
                                                    -0.0, -0.0, 1, -0.0, -0.0, -0.0, -0.0, 1};

// Every special matrix, loaded (then, with `analysed`, drawn with, so that
// Mesa re-derives its matrix flags from the values), followed by each list.
void run_on_special_matrices(uint32_t seed, bool analysed, const std::vector<std::vector<Op>>& follow_ups) {
  std::vector<std::vector<Op>> cases;
  for (const auto& m : special_matrices()) {
    for (const auto& follow : follow_ups) {
      cases.push_back({matrix_call(MatrixCall::kLoadd, m)});
      if (analysed) cases.back().push_back(draw_point());
      cases.back().insert(cases.back().end(), follow.begin(), follow.end());
    }
  }
  size_t next = 0;
  run_cases(seed, int(cases.size()), [&](Rng&) { return cases[next++]; });
}

// A rotation by zero degrees (after the conversion to float) changes
// nothing at all: Mesa skips it (main/matrix.c matrix_rotate: `if (angle !=
// 0.0F)`), so not even the sign of a zero element may change.
TEST(MatrixVsMesa, ZeroAngleRotationLeavesTheMatrixBitForBit) {
  run_on_special_matrices(808, true,
                          {{rotatef(0.0f, 0, 0, 1)},
                           {rotatef(0.0f, 1, 2, 3)},
                           {rotatef(-0.0f, 1, 0, 0)},
                           {rotated(1e-60, 0, 1, 0)}});  // 0 once converted to float
}

// Multiplying by an exact identity changes nothing: Mesa skips it
// (main/matrix.c matrix_mult: `_mesa_matrix_is_identity(m)`), through every
// glMult[Transpose]Matrix{f,d}.
TEST(MatrixVsMesa, IdentityMultMatrixLeavesTheMatrixBitForBit) {
  run_on_special_matrices(809, true,
                          {{matrix_call(MatrixCall::kMultf, kIdentity)},
                           {matrix_call(MatrixCall::kMultd, kIdentity)},
                           {matrix_call(MatrixCall::kMultTransposef, kIdentity)},
                           {matrix_call(MatrixCall::kMultTransposed, kIdentity)},
                           {matrix_call(MatrixCall::kMultf, kSignedZeroIdentity)},
                           {matrix_call(MatrixCall::kMultTransposed, kSignedZeroIdentity)}});
}

// Which product Mesa uses (matmul34, which skips the fourth row, or matmul4)
// follows the matrix's flags (m_matrix.c matrix_multf), not its values:
// glLoadMatrix and glMultMatrix mark the matrix general until a draw
// re-analyses it (analyse_from_scratch, which also marks a singular matrix,
// and singular is not "3D"), glFrustum marks it perspective, and
// glLoadIdentity keeps whatever flags it had (_math_matrix_set_identity).
// The commands below run on the special matrices both before and after
// such an analysis.
TEST(MatrixVsMesa, ProductsFollowMesasMatrixFlags) {
  const std::vector<std::vector<Op>> follow_ups = {
      {rotatef(90.0f, 0, 0, 1)},  {rotatef(-90.0f, 1, 0, 0)},
      {rotatef(37.0f, 0, -1, 0)}, {rotatef(37.0f, 1, 1, 0)},
      {ortho(-1, 1, -1, 1, -1, 1)}, {frustum(-1, 1, -1, 1, 1, 10)},
      {translatef(1, 2, 3)},      {scalef(-0.0f, 1, 1)},
  };
  run_on_special_matrices(810, false, follow_ups);
  run_on_special_matrices(811, true, follow_ups);
  // Flags that outlive glLoadIdentity: after a glFrustum, this modelview is
  // "perspective" for Mesa however affine its values are.
  run_cases(812, 1, [](Rng&) {
    return std::vector<Op>{frustum(-1, 1, -1, 1, 1, 10), load_identity(),
                           scalef(-0.0f, -0.0f, -0.0f), rotatef(90.0f, 0, 0, 1)};
  });
  // The same without the glFrustum: both use the affine product.
  run_cases(813, 1, [](Rng&) {
    return std::vector<Op>{load_identity(), scalef(-0.0f, -0.0f, -0.0f), rotatef(90.0f, 0, 0, 1)};
  });
}

}  // namespace
}  // namespace fgltest
