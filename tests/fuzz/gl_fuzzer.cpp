// fixedgl_fuzzer: libFuzzer's entry point and the op table. See fuzz.h for
// what an input means; scripts/fuzz runs it.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "fuzz.h"
#include "fuzz_ops.h"

namespace fuzz {

namespace {

// Entry points the generic caller must leave to hand-written generators:
// they take buffers whose size depends on other arguments, change what the
// harness tracks (glBegin/glEnd, lists), read client arrays, or would
// swallow the error the harness checks (glGetError).
constexpr const char* kHandGenerated[] = {
    "Begin", "End", "NewList", "EndList", "CallList", "CallLists", "GenLists", "GetError",
    "VertexPointer", "NormalPointer", "ColorPointer", "TexCoordPointer", "EdgeFlagPointer",
    "IndexPointer", "SecondaryColorPointer", "FogCoordPointer", "ArrayElement", "DrawArrays", "DrawElements", "DrawRangeElements",
    "MultiDrawArrays", "MultiDrawElements", "InterleavedArrays", "ReadPixels",
    "BufferData", "BufferSubData", "GetBufferSubData", "Bitmap", "PolygonStipple",
    "GetPolygonStipple", "GenBuffers", "DeleteBuffers", "GenQueries", "DeleteQueries",
    "SelectBuffer", "FeedbackBuffer", "DrawPixels", "Map1f", "Map1d", "Map2f", "Map2d",
    "GetMapfv", "GetMapdv", "GetMapiv",
    "VertexPointerEXT", "NormalPointerEXT", "ColorPointerEXT", "IndexPointerEXT",
    "TexCoordPointerEXT", "EdgeFlagPointerEXT",
    "GenTextures", "DeleteTextures", "PrioritizeTextures", "AreTexturesResident",
    "PixelMapfv", "PixelMapuiv", "PixelMapusv", "GetPixelMapfv", "GetPixelMapuiv",
    "GetPixelMapusv", "TexImage1D", "TexImage2D", "TexSubImage1D", "TexSubImage2D",
    "GetTexImage", "TexImage3D", "TexSubImage3D", "TexImage3DEXT", "TexSubImage3DEXT",
    "ActiveTexture", "ClientActiveTexture",
};

bool starts_with(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }
bool ends_with(const char* s, const char* suffix) {
  const size_t n = std::strlen(s), m = std::strlen(suffix);
  return n >= m && std::strcmp(s + n - m, suffix) == 0;
}

// GL 1.x 2.6.3: the commands allowed between glBegin and glEnd.
bool allowed_inside_begin_end(const char* name) {
  static const char* const kAllowed[] = {"Vertex",   "Color",     "Normal",       "Material",
                                         "TexCoord", "EdgeFlag",  "Index",        "EvalCoord",
                                         "EvalPoint", "ArrayElement", "CallList", "SecondaryColor",
                                         "FogCoord", "MultiTexCoord"};
  if (ends_with(name, "Pointer") || !std::strcmp(name, "ColorMaterial") || !std::strcmp(name, "ColorMask"))
    return false;
  for (const char* p : kAllowed)
    if (starts_with(name, p)) return true;
  return false;
}

// glVertex, glColor and glNormal never make an error (GL 1.x 2.7).
bool never_errors(const char* name) {
  return (starts_with(name, "Vertex") && name[6] >= '2' && name[6] <= '4') ||
         (starts_with(name, "Color") && (name[5] == '3' || name[5] == '4')) || starts_with(name, "Normal3");
}

ErrorSet generic_expectation(Harness& h, const char* name) {
  FuzzContext* c = h.ctx();
  if (!c || c->compiling) return kAnyError;
  if (never_errors(name)) return kNoError;
  if (c->inside && !allowed_inside_begin_end(name)) return kInvalidOperation;
  return kAnyError;
}

// An op is one byte, or 255 and a second byte for ops 255..510, so the
// first 255 ops keep their one-byte inputs as the table grows past them
// (tests/fuzz/make_corpus.py writes the same encoding).
constexpr size_t kMaxOpIndex = 255 + 255;

size_t read_op_index(Input& in) {
  const size_t first = in.u8();
  return first == 255 ? first + in.u8() : first;
}

std::vector<Op> build_ops() {
  std::vector<Op> table;
  for (std::span<const Op> hand : {state_ops(), array_ops()}) table.insert(table.end(), hand.begin(), hand.end());
  for (const EntryPoint& e : entry_points()) {
    if (has_hand_generator(e.name)) continue;
    if (e.needs_hand_generator) fail("gl%s takes a raw buffer: give it a hand-written generator", e.name);
    table.push_back({e.name, e.call, true});
  }
  if (table.size() > kMaxOpIndex + 1) fail("%zu ops do not fit in the op encoding", table.size());
  return table;
}

// FIXEDGL_FUZZ_TRACE=1 prints each op: how a reproducer is read.
bool tracing() {
  static const bool on = std::getenv("FIXEDGL_FUZZ_TRACE") != nullptr;
  return on;
}

// Client arrays read floats, ints and bytes from here: mostly coordinates a
// scene would use, some raw bits (NaNs, denormals, huge values).
std::vector<uint8_t> make_arena(uint32_t seed) {
  std::vector<uint8_t> arena(16 * 1024);
  std::minstd_rand rng(seed | 1);
  for (size_t i = 0; i + 4 <= arena.size(); i += 4) {
    const uint32_t r = uint32_t(rng());
    const float f = (r % 8 == 0) ? 0.0f : float(int(r % 4096) - 2048) / 1024.0f;
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    if (r % 16 == 1) bits = uint32_t(rng()) * 2654435761u;
    std::memcpy(&arena[i], &bits, 4);
  }
  return arena;
}

}  // namespace

bool has_hand_generator(const char* entry_point) {
  for (const char* name : kHandGenerated)
    if (!std::strcmp(name, entry_point)) return true;
  return false;
}

const std::vector<Op>& ops() {
  static const std::vector<Op> table = build_ops();
  return table;
}

Harness::Harness(Input& input) : in(input), arena(make_arena(input.u32())) {}

void Harness::expect(ErrorSet e) {
  if (FuzzContext* c = ctx()) c->pending = then(c->pending, e);
}

bool Harness::predictable() {
  FuzzContext* c = ctx();
  return c && !c->inside && !c->compiling;
}

// The longest program one input runs; longer inputs are cut there.
constexpr int kMaxOps = 4000;

void run_program(Input& in) {
  const std::vector<Op>& table = ops();
  Harness h(in);
  // Start with a context made current, as nearly every program does.
  h.contexts.create(in);
  h.contexts.make_current(in);
  after_op(h.contexts);
  for (int n = 0; n < kMaxOps && !in.empty(); ++n) {
    const Op& op = table[read_op_index(in) % table.size()];
    if (tracing()) std::fprintf(stderr, "op %d: %s\n", n, op.name);
    if (op.generic) h.expect(generic_expectation(h, op.name));
    op.run(h);
    after_op(h.contexts);
  }
}

}  // namespace fuzz

// FIXEDGL_FUZZ_LIST_OPS=1 prints the op table ("index name" per line) and
// exits: tests/fuzz/make_corpus.py writes seeds by op name from it.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (!std::getenv("FIXEDGL_FUZZ_LIST_OPS")) return 0;
  const std::vector<fuzz::Op>& table = fuzz::ops();
  for (size_t i = 0; i < table.size(); ++i) std::printf("%zu %s\n", i, table[i].name);
  std::exit(0);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Input in(data, size);
  fuzz::run_program(in);
  return 0;
}
