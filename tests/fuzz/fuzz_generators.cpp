// Hand-written generators: glBegin/glEnd, display lists, the matrix and
// attribute stacks, state enums, errors, OSMesa. Each one predicts the error
// the spec gives where the harness can know it cheaply and checks state the
// call must (or must not) have changed.
#include <algorithm>
#include <cstring>
#include <limits>

#include "fuzz.h"
#include "fuzz_ops.h"

namespace fuzz {

GLint get_int(GLenum pname) {
  GLint v = 0;
  glGetIntegerv(pname, &v);
  return v;
}

ErrorSet outside_only(Harness& h, ErrorSet outside) {
  FuzzContext* c = h.ctx();
  if (!c || c->compiling) return kAnyError;
  return c->inside ? kInvalidOperation : outside;
}

GLenum pick_mode(Input& in) {
  if (in.chance(8)) return in.chance(2) ? GL_POLYGON + 1 : in.any_enum();
  return GLenum(in.below(GL_POLYGON + 1));
}

namespace {

// --- glBegin / glEnd ---------------------------------------------------------------

void op_begin(Harness& h) {
  const GLenum mode = pick_mode(h.in);
  FuzzContext* c = h.ctx();
  if (c && !c->inside) c->begin_array_limit = client_array_limit(h);
  if (c && c->compiling) {
    h.expect(kAnyError);
    c->inside_known = false;  // GL_COMPILE records it, COMPILE_AND_EXECUTE also runs it
  } else if (c) {
    h.expect(Checks().fail_if(c->inside, kInvalidOperation).fail_if(mode > GL_POLYGON, kInvalidEnum).result());
    if (!c->inside && mode <= GL_POLYGON) c->inside = true;
  }
  glBegin(mode);
}

void op_end(Harness& h) {
  FuzzContext* c = h.ctx();
  if (c && c->compiling) {
    h.expect(kAnyError);
    c->inside_known = false;
  } else if (c) {
    h.expect(c->inside ? kNoError : kInvalidOperation);
    c->inside = false;
  }
  glEnd();
}

// A burst of vertex, colour and normal commands: never an error (GL 1.x 2.7),
// inside glBegin/glEnd or not.
void op_vertices(Harness& h) {
  Input& in = h.in;
  FuzzContext* c = h.ctx();
  h.expect(c && c->compiling ? kAnyError : kNoError);
  const int n = in.below(33);
  // Operands go through braced arrays, which evaluate left to right
  // (function arguments have no fixed order), so make_corpus.py can write them.
  for (int i = 0; i < n; ++i) {
    switch (in.below(8)) {
      case 0: {
        const GLfloat rgba[4] = {in.any_float(), in.any_float(), in.any_float(), in.any_float()};
        glColor4fv(rgba);
        break;
      }
      case 1: {
        const GLubyte rgb[3] = {in.u8(), in.u8(), in.u8()};
        glColor3ubv(rgb);
        break;
      }
      case 2: {
        const GLfloat n3[3] = {in.any_float(), in.any_float(), in.any_float()};
        glNormal3fv(n3);
        break;
      }
      case 3: {
        const GLfloat v4[4] = {in.any_float(), in.any_float(), in.any_float(), in.any_float()};
        glVertex4fv(v4);
        break;
      }
      case 4: {
        const GLdouble v3[3] = {in.any_double(), in.any_double(), in.any_double()};
        glVertex3dv(v3);
        break;
      }
      case 5: {
        const GLint v2[2] = {in.any_int(), in.any_int()};
        glVertex2iv(v2);
        break;
      }
      default: {
        const GLfloat v3[3] = {in.any_float(), in.any_float(), in.any_float()};
        glVertex3fv(v3);
        break;
      }
    }
  }
}

// --- display lists -------------------------------------------------------------------

GLuint pick_list(Input& in) {
  if (in.chance(16)) return in.chance(2) ? 0 : in.any_enum();
  return GLuint(1 + in.below(8));
}

void check_list_index(GLuint expected) {
  const GLint index = get_int(GL_LIST_INDEX);
  if (GLuint(index) != expected) fail("GL_LIST_INDEX is %d, expected %u", index, expected);
}

void op_new_list(Harness& h) {
  const GLuint list = pick_list(h.in);
  const GLenum mode = h.in.chance(8) ? h.in.any_enum() : (h.in.chance(2) ? GL_COMPILE : GL_COMPILE_AND_EXECUTE);
  FuzzContext* c = h.ctx();
  ErrorSet e = kAnyError;
  if (c) {
    e = Checks()
            .fail_if(c->inside, kInvalidOperation)
            .fail_if(list == 0, kInvalidValue)
            .fail_if(mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE, kInvalidEnum)
            .fail_if(c->compiling, kInvalidOperation)  // glNewList inside glNewList
            .result();
    h.expect(e);
  }
  glNewList(list, mode);
  if (c && e == kNoError) {
    c->compiling = true;
    c->calls_in_list = 0;
    check_list_index(list);
  }
}

void op_end_list(Harness& h) {
  FuzzContext* c = h.ctx();
  const bool ok = c && !c->inside && c->compiling;
  if (c) h.expect(ok ? kNoError : kInvalidOperation);
  glEndList();
  if (ok) {
    c->compiling = false;
    check_list_index(0);
  }
}

// A list may call one list at most: with two calls, a list calling itself
// would run 2^64 times within the nesting limit. One call still reaches
// the limit (a list calling itself, or a chain through others).
int allowed_calls(Harness& h, int wanted) {
  FuzzContext* c = h.ctx();
  if (!c || !c->compiling) return wanted;
  const int n = std::min(wanted, 1 - c->calls_in_list);
  if (n > 0) c->calls_in_list += n;
  return n;
}

void list_may_have_run(Harness& h) {
  h.expect(kAnyError);
  if (FuzzContext* c = h.ctx()) c->inside_known = false;
}

void op_call_list(Harness& h) {
  const GLuint list = pick_list(h.in);
  if (allowed_calls(h, 1) < 1) return;
  list_may_have_run(h);
  glCallList(list);
}

// glCallLists with names of each type (GL 1.x table 5.7), stored the way
// the type says, in a buffer of exactly n of them.
int name_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    default: return 4;
  }
}

void store_name(GLenum type, uint32_t name, float as_float, uint8_t* dst) {
  const int bytes = name_bytes(type);
  if (type == GL_FLOAT) {
    std::memcpy(dst, &as_float, 4);
  } else if (type == GL_2_BYTES || type == GL_3_BYTES || type == GL_4_BYTES) {
    for (int i = 0; i < bytes; ++i) dst[i] = uint8_t(name >> (8 * (bytes - 1 - i)));  // big-endian
  } else {
    std::memcpy(dst, &name, size_t(bytes));  // little-endian host: the low bytes
  }
}

void op_call_lists(Harness& h) {
  Input& in = h.in;
  static const GLenum kTypes[] = {GL_BYTE,  GL_UNSIGNED_BYTE, GL_SHORT,   GL_UNSIGNED_SHORT,
                                  GL_INT,   GL_UNSIGNED_INT,  GL_FLOAT,   GL_2_BYTES,
                                  GL_3_BYTES, GL_4_BYTES,     0x1234,     GL_DOUBLE};
  const GLenum type = kTypes[in.below(12)];
  int32_t n = in.count(8);
  if (n > 0) n = allowed_calls(h, n);
  std::vector<uint8_t> names(size_t(std::max(n, 0)) * size_t(name_bytes(type)));
  for (int32_t i = 0; i < n; ++i) {
    const uint32_t name = in.chance(8) ? in.any_enum() : pick_list(in);
    const float f = in.chance(4) ? in.any_float() : float(name) + 0.25f;
    store_name(type, name, f, names.data() + size_t(i) * size_t(name_bytes(type)));
  }
  if (n < 0 && h.predictable())
    h.expect(kInvalidValue | kInvalidEnum);
  else
    list_may_have_run(h);
  glCallLists(n, type, names.data());
}

void op_gen_lists(Harness& h) {
  static const GLsizei kRanges[] = {-1, 0, 1, 2, 3, 8, 64, std::numeric_limits<GLsizei>::min()};
  const GLsizei range = kRanges[h.in.below(8)];
  h.expect(outside_only(h, range < 0 ? kInvalidValue : kNoError));
  const GLuint first = glGenLists(range);
  if (range > 0 && h.predictable() && (first == 0 || !glIsList(first) || !glIsList(first + GLuint(range) - 1)))
    fail("glGenLists(%d) = %u: not all names are lists", range, first);
}

void op_delete_lists(Harness& h) {
  static const GLsizei kRanges[] = {-1, 0, 1, 2, 8, std::numeric_limits<GLsizei>::max()};
  const GLuint list = pick_list(h.in);
  const GLsizei range = kRanges[h.in.below(6)];
  h.expect(outside_only(h, range < 0 ? kInvalidValue : kNoError));
  glDeleteLists(list, range);
}

void op_list_base(Harness& h) {
  h.expect(kAnyError);
  glListBase(h.in.chance(4) ? h.in.any_enum() : GLuint(h.in.below(4)));
}

// --- matrix and attribute stacks ------------------------------------------------------

void op_matrix_mode(Harness& h) {
  static const GLenum kModes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR, 0x1234};
  const GLenum mode = h.in.chance(4) ? h.in.any_enum() : kModes[h.in.below(5)];
  const bool valid = mode == GL_MODELVIEW || mode == GL_PROJECTION || mode == GL_TEXTURE;
  if (!h.predictable()) {
    h.expect(outside_only(h, kAnyError));
    return glMatrixMode(mode);
  }
  const GLint before = get_int(GL_MATRIX_MODE);
  h.expect(valid ? kNoError : kInvalidEnum);
  glMatrixMode(mode);
  const GLint after = get_int(GL_MATRIX_MODE);
  if (after != (valid ? GLint(mode) : before)) fail("glMatrixMode(0x%x): GL_MATRIX_MODE is 0x%x", mode, after);
}

struct Stack {
  GLenum depth, max_depth;
  GLint min_depth;  // 1 for matrix stacks: the top cannot be popped
};

Stack matrix_stack() {
  switch (get_int(GL_MATRIX_MODE)) {
    case GL_PROJECTION: return {GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, 1};
    case GL_TEXTURE: return {GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, 1};
    default: return {GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, 1};
  }
}

// A push at the maximum depth overflows, a pop at the minimum underflows;
// either leaves the depth alone (GL 1.x 2.10.2, 6.1.14).
template <class Call>
void stack_op(Harness& h, Stack s, bool push, Call call) {
  if (!h.predictable()) {
    h.expect(outside_only(h, kAnyError));
    return call();
  }
  const GLint depth = get_int(s.depth), max_depth = get_int(s.max_depth);
  const bool broken = push ? depth >= max_depth : depth <= s.min_depth;
  h.expect(broken ? (push ? kStackOverflow : kStackUnderflow) : kNoError);
  call();
  const GLint expected = broken ? depth : depth + (push ? 1 : -1);
  if (get_int(s.depth) != expected)
    fail("stack depth 0x%x is %d after a %s at %d", s.depth, get_int(s.depth), push ? "push" : "pop", depth);
}

// The stack glPush/PopMatrix work on follows the matrix mode, which lists
// and glPopAttrib may have changed: ask (only where queries are legal).
void op_push_matrix(Harness& h) {
  stack_op(h, h.predictable() ? matrix_stack() : Stack{}, true, [] { glPushMatrix(); });
}
void op_pop_matrix(Harness& h) {
  stack_op(h, h.predictable() ? matrix_stack() : Stack{}, false, [] { glPopMatrix(); });
}

constexpr Stack kAttribStack{GL_ATTRIB_STACK_DEPTH, GL_MAX_ATTRIB_STACK_DEPTH, 0};
constexpr Stack kClientAttribStack{GL_CLIENT_ATTRIB_STACK_DEPTH, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 0};

GLbitfield pick_mask(Input& in) {
  static const GLbitfield kMasks[] = {GL_ALL_ATTRIB_BITS, GL_TRANSFORM_BIT, GL_ENABLE_BIT,
                                      GL_LIGHTING_BIT, GL_CURRENT_BIT, GL_COLOR_BUFFER_BIT, 0};
  return in.chance(2) ? kMasks[in.below(7)] : in.any_enum();
}

void op_push_attrib(Harness& h) {
  const GLbitfield mask = pick_mask(h.in);
  stack_op(h, kAttribStack, true, [mask] { glPushAttrib(mask); });
}
void op_pop_attrib(Harness& h) { stack_op(h, kAttribStack, false, [] { glPopAttrib(); }); }

// glPushClientAttrib is never compiled into a list; under predictable()
// that does not matter.
void op_push_client_attrib(Harness& h) {
  const GLbitfield mask = h.in.chance(2) ? GL_CLIENT_ALL_ATTRIB_BITS : h.in.any_enum();
  stack_op(h, kClientAttribStack, true, [mask] { glPushClientAttrib(mask); });
}
void op_pop_client_attrib(Harness& h) { stack_op(h, kClientAttribStack, false, [] { glPopClientAttrib(); }); }

// --- single-enum state commands ------------------------------------------------------

struct EnumCommand {
  void (*call)(GLenum);
  GLenum first, last;  // the valid enums are first..last
  GLenum also;         // and this one (0: none)
};

void enable(GLenum cap) { glEnable(cap); }
void disable(GLenum cap) { glDisable(cap); }
void is_enabled(GLenum cap) { (void)glIsEnabled(cap); }

const EnumCommand kEnumCommands[] = {
    {glDepthFunc, GL_NEVER, GL_ALWAYS, 0},
    {glShadeModel, GL_FLAT, GL_SMOOTH, 0},
    {glCullFace, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK},
    {glFrontFace, GL_CW, GL_CCW, 0},
    {glLogicOp, GL_CLEAR, GL_SET, 0},
    // No capability has these values: glEnable and friends must refuse them.
    {enable, GL_LIGHTING, GL_LIGHTING, 0},
    {disable, GL_DEPTH_TEST, GL_DEPTH_TEST, 0},
    {is_enabled, GL_CULL_FACE, GL_CULL_FACE, 0},
};

GLenum bogus_cap(Input& in) {
  static const GLenum kBogus[] = {0x1234, 0xffff, GL_FRONT, GL_TRIANGLES, GL_DEPTH_FUNC, GL_RGBA};
  return kBogus[in.below(6)];
}

void op_enum_command(Harness& h) {
  const EnumCommand& cmd = kEnumCommands[h.in.below(sizeof kEnumCommands / sizeof kEnumCommands[0])];
  const bool is_cap = cmd.first == cmd.last;
  GLenum v = cmd.first + GLenum(h.in.below(int(cmd.last - cmd.first) + 1));
  if (h.in.chance(2)) v = is_cap ? bogus_cap(h.in) : h.in.any_enum();
  const bool valid = (v >= cmd.first && v <= cmd.last) || (cmd.also && v == cmd.also);
  h.expect(outside_only(h, valid ? kNoError : kInvalidEnum));
  cmd.call(v);
}

// glLineWidth / glPointSize: "width <= 0" is GL_INVALID_VALUE, as written
// (a NaN is not <= 0).
void op_width(Harness& h) {
  const float v = h.in.any_float();
  h.expect(outside_only(h, v <= 0.0f ? kInvalidValue : kNoError));
  if (h.in.chance(2))
    glLineWidth(v);
  else
    glPointSize(v);
}

void op_viewport(Harness& h) {
  static const GLint kPos[] = {0, 1, -1, -16384, 16383, std::numeric_limits<GLint>::min(),
                               std::numeric_limits<GLint>::max()};
  static const GLsizei kSize[] = {0, 1, 2, 16, -1, 16384, 16385, std::numeric_limits<GLsizei>::max()};
  const GLint x = kPos[h.in.below(7)], y = kPos[h.in.below(7)];
  const GLsizei w = kSize[h.in.below(8)], hgt = kSize[h.in.below(8)];
  h.expect(outside_only(h, w < 0 || hgt < 0 ? kInvalidValue : kNoError));
  if (h.in.chance(2))
    glViewport(x, y, w, hgt);
  else
    glScissor(x, y, w, hgt);
}

void op_clear(Harness& h) {
  constexpr GLbitfield kBuffers =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  const GLbitfield mask = h.in.chance(2) ? kBuffers & h.in.u32() : h.in.any_enum();
  h.expect(outside_only(h, mask & ~kBuffers ? kInvalidValue : kNoError));
  glClear(mask);
}

void op_finish(Harness& h) {
  h.expect(outside_only(h, kNoError));
  if (h.in.chance(2))
    glFinish();
  else
    glFlush();
}

// --- errors and contexts ---------------------------------------------------------------

// glGetError between glBegin and glEnd is itself an error and answers 0.
void op_get_error(Harness& h) {
  FuzzContext* c = h.ctx();
  if (!c || !c->inside) return;  // outside, after_op() asks anyway
  if (const GLenum e = glGetError()) fail("glGetError inside glBegin/glEnd answered 0x%x", e);
  h.expect(kInvalidOperation);
}

// An error on one context must not be seen on another: provoke one, switch
// to another context (after_op checks that one's errors), and the error is
// checked when this context is current again.
void op_error_then_switch(Harness& h) {
  FuzzContext* c = h.ctx();
  if (!c || !h.predictable()) return;
  for (int i = 0; i < Contexts::kMaxContexts; ++i) {
    FuzzContext* other = h.contexts.slot(i);
    if (!other || other == c || !other->bound) continue;
    h.expect(kInvalidOperation);
    glEnd();
    h.contexts.rebind(i);
    return;
  }
}

void op_create_context(Harness& h) { h.contexts.create(h.in); }
void op_make_current(Harness& h) { h.contexts.make_current(h.in); }
void op_destroy_context(Harness& h) { h.contexts.destroy(h.in.below(Contexts::kMaxContexts)); }
void op_pixel_store(Harness& h) { h.contexts.pixel_store(h.in); }
void op_read_back(Harness& h) { h.contexts.read_back_buffers(); }

}  // namespace

std::span<const Op> state_ops() {
  static const Op kOps[] = {
      {"CreateContext", op_create_context},     {"MakeCurrent", op_make_current},
      {"DestroyContext", op_destroy_context},   {"Begin", op_begin},
      {"End", op_end},                          {"Vertices", op_vertices},
      {"NewList", op_new_list},                 {"EndList", op_end_list},
      {"CallList", op_call_list},               {"CallLists", op_call_lists},
      {"GenLists", op_gen_lists},               {"DeleteLists", op_delete_lists},
      {"ListBase", op_list_base},               {"MatrixMode", op_matrix_mode},
      {"PushMatrix", op_push_matrix},           {"PopMatrix", op_pop_matrix},
      {"PushAttrib", op_push_attrib},           {"PopAttrib", op_pop_attrib},
      {"PushClientAttrib", op_push_client_attrib}, {"PopClientAttrib", op_pop_client_attrib},
      {"EnumCommand", op_enum_command},         {"LineWidth/PointSize", op_width},
      {"Viewport/Scissor", op_viewport},        {"Clear", op_clear},
      {"Finish/Flush", op_finish},              {"GetError", op_get_error},
      {"ErrorThenSwitch", op_error_then_switch}, {"OSMesaPixelStore", op_pixel_store},
      {"OSMesaGetBuffers", op_read_back},
  };
  return kOps;
}

}  // namespace fuzz
