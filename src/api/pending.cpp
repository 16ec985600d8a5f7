// The entry points FixedGL exports but does not implement yet (FGL_PENDING in
// GL/fixedgl_entrypoints.h). Programs that merely link them, or call them
// for features they can do without, run; nothing pretends to work: a call
// changes no state, returns zero, and is reported once per function on
// stderr when FIXEDGL_DEBUG is set. Outside the commands the spec allows
// between glBegin and glEnd, a call there is still GL_INVALID_OPERATION.
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>
#include <type_traits>

#include "api/api.h"

namespace fgl::api {
namespace {

void report_once(const char* name) {
  static const bool debug = std::getenv("FIXEDGL_DEBUG") != nullptr;
  if (!debug) return;
  static std::mutex mutex;
  static std::set<std::string> reported;
  std::lock_guard<std::mutex> lock(mutex);
  if (reported.insert(name).second)
    std::fprintf(stderr, "FixedGL: gl%s is not implemented yet; the call does nothing\n", name);
}

// The pending commands a list never records (GL 1.5 spec 5.4), by name.
bool never_listed(const std::string& name) {
  static const char* const kPrefixes[] = {"Get", "Is", "Gen", "Delete", "AreTextures"};
  for (const char* p : kPrefixes)
    if (name.rfind(p, 0) == 0) return true;
  return false;
}

void pending_call(const char* name, bool allowed_in_begin_end) {
  Context* ctx = current_context();
  if (!ctx) return;
  // A list records the call as a command that does nothing but keep its
  // error between glBegin and glEnd when the list runs there; the vertex
  // attribute commands among them are recorded as glTexCoord is.
  const auto replay = [=] { pending_call(name, allowed_in_begin_end); };
  if (!never_listed(name) && (allowed_in_begin_end ? lists::record_attribute(*ctx, replay)
                                                   : lists::record(*ctx, replay)))
    return;
  if (!allowed_in_begin_end && !context_outside_begin_end()) return;
  report_once(name);
}

template <class T>
T zero() {
  if constexpr (!std::is_void_v<T>) return T{};
}

}  // namespace
}  // namespace fgl::api

// The parameters are part of the exported signature and deliberately unused.
#pragma GCC diagnostic ignored "-Wunused-parameter"

#define FGL_ENTRY(ret, name, params, args)
#define FGL_PENDING(ret, name, params, args, in_begin_end)    \
  FGL_EXPORT ret GLAPIENTRY gl##name params {                 \
    fgl::api::pending_call(#name, in_begin_end);              \
    return fgl::api::zero<ret>();                             \
  }
#include <GL/fixedgl_entrypoints.h>
#undef FGL_PENDING
#undef FGL_ENTRY
