// Every exported gl* entry point, callable with arguments drawn from the
// input: the table is GL/fixedgl_entrypoints.h itself, so a new entry point
// is fuzzed without anyone listing it here. Argument types come from the
// function's own signature.
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>

#include "fuzz.h"

namespace fuzz {
namespace {

// Pointer arguments point here: one block per parameter, as large as any
// GL 1.x vector argument reads or writes (a matrix of 16 doubles).
struct Scratch {
  alignas(8) uint8_t block[6][16 * sizeof(GLdouble)];
};

template <class T>
T value(Input& in) {
  if constexpr (std::is_same_v<T, GLfloat>) {
    return in.any_float();
  } else if constexpr (std::is_same_v<T, GLdouble>) {
    return in.any_double();
  } else if constexpr (std::is_same_v<T, GLuint>) {  // also GLenum, GLbitfield
    return in.any_enum();
  } else if constexpr (std::is_same_v<T, GLint>) {  // also GLsizei
    return in.any_int();
  } else if constexpr (std::is_same_v<T, GLsizeiptr>) {  // also GLintptr (glBufferData)
    return GLsizeiptr(in.any_int());
  } else if constexpr (std::is_same_v<T, GLshort>) {
    return in.chance(2) ? GLshort(in.any_int()) : GLshort(int8_t(in.u8()));
  } else if constexpr (std::is_same_v<T, GLushort>) {
    return in.u16();
  } else {  // GLbyte, GLubyte, GLboolean
    static_assert(sizeof(T) == 1, "an argument type the fuzzer cannot make");
    static const uint8_t kBytes[] = {0, 1, 2, 127, 128, 255};
    return T(in.chance(2) ? kBytes[in.below(6)] : in.u8());
  }
}

// A pointer the harness cannot size from the signature: client arrays,
// index lists, pixel buffers (const void*, void*, const void* const*).
template <class T>
constexpr bool is_raw_buffer() {
  if constexpr (!std::is_pointer_v<T>) {
    return false;
  } else {
    using E = std::remove_cv_t<std::remove_pointer_t<T>>;
    return std::is_void_v<E> || (std::is_pointer_v<E> && !std::is_same_v<E, void*>);
  }
}

template <class T>
T arg(Input& in, Scratch& s, size_t index) {
  if constexpr (is_raw_buffer<T>()) {
    return nullptr;  // never called: such entries have hand-written generators
  } else if constexpr (std::is_pointer_v<T>) {
    using E = std::remove_cv_t<std::remove_pointer_t<T>>;
    uint8_t* block = s.block[index];
    if constexpr (!std::is_pointer_v<E>) {  // an input vector, or a result to fill
      for (size_t i = 0; i < sizeof s.block[0] / sizeof(E); ++i) {
        const E v = value<E>(in);
        std::memcpy(block + i * sizeof(E), &v, sizeof v);
      }
    }
    return reinterpret_cast<T>(block);
  } else {
    return value<T>(in);
  }
}

template <class R, class... A>
constexpr bool takes_raw_buffer(R (*)(A...)) {
  return (is_raw_buffer<A>() || ...);
}

template <class R, class... A, size_t... I>
void call_with_input(R (*fn)(A...), Input& in, std::index_sequence<I...>) {
  Scratch scratch;
  // Braced initialisation evaluates left to right: the same bytes give the
  // same arguments with every compiler.
  std::tuple<A...> args{arg<A>(in, scratch, I)...};
  std::apply(fn, args);
}

template <class R, class... A>
constexpr size_t arity(R (*)(A...)) {
  return sizeof...(A);
}

template <auto Fn>
void call_generic(Harness& h) {
  call_with_input(Fn, h.in, std::make_index_sequence<arity(Fn)>{});
}

}  // namespace

// Entry points FixedGL only stubs (FGL_PENDING) are left out: they change
// no state and read no memory (their glBegin/glEnd rule has a unit test),
// and the op byte has room for 256 ops only.
const std::vector<EntryPoint>& entry_points() {
#define FGL_ENTRY(ret, name, params, args) \
  {#name, &call_generic<&gl##name>, takes_raw_buffer(&gl##name)},
#define FGL_PENDING(ret, name, params, args, in_begin_end)
// An extension's name calls the same function as the core one.
#define FGL_ALIAS(ret, name, params, args, core)
  static const std::vector<EntryPoint> table = {
#include <GL/fixedgl_entrypoints.h>
  };
#undef FGL_ALIAS
#undef FGL_PENDING
#undef FGL_ENTRY
  return table;
}

}  // namespace fuzz
