// Buffer objects (GL 1.5 2.9) for vertex arrays and element indices, with
// Mesa's errors (main/bufferobj.c). They belong to the context's share group
// (state/shared.h), and are never compiled into display lists (GL 1.5 5.4).
#include <algorithm>
#include <cstring>
#include <new>

#include "api/api.h"
#include "state/shared.h"

using namespace fgl;

namespace {

bool is_usage(GLenum usage) {
  switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: return true;
    default: return false;
  }
}

// The binding point of `target`, or nullptr (GL_INVALID_ENUM).
GLuint* binding(Context& ctx, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &ctx.arrays.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx.arrays.element_array_buffer;
    default: return nullptr;
  }
}

// The buffer bound to `target`, recording Mesa's error when there is none.
std::shared_ptr<BufferObject> bound_buffer(Context& ctx, GLenum target) {
  GLuint* b = binding(ctx, target);
  if (!b) {
    ctx.record_error(GL_INVALID_ENUM);
    return nullptr;
  }
  if (*b == 0) {
    ctx.record_error(GL_INVALID_OPERATION);
    return nullptr;
  }
  // A name another context of the share group deleted is unbound here too
  // (FixedGL's bindings are names; GL would keep the object bound).
  std::shared_ptr<BufferObject> object = ctx.shared->buffer(*b);
  if (!object) ctx.record_error(GL_INVALID_OPERATION);
  return object;
}

// offset and size within the store, both non-negative (GL_INVALID_VALUE).
bool in_range(Context& ctx, const BufferObject& b, GLintptr offset, GLsizeiptr size) {
  if (offset < 0 || size < 0 || size_t(offset) > b.data.size() ||
      b.data.size() - size_t(offset) < size_t(size)) {
    ctx.record_error(GL_INVALID_VALUE);
    return false;
  }
  return true;
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  ctx->shared->gen_buffers(n, buffers);
}

FGL_EXPORT void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return ctx->record_error(GL_INVALID_VALUE);
  api::flush_vertices(*ctx);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = buffers[i];
    if (name == 0 || !ctx->shared->delete_buffer(name)) continue;
    // Bindings to it revert to 0; arrays keep the store they point into.
    for (GLuint* b : {&ctx->arrays.array_buffer, &ctx->arrays.element_array_buffer})
      if (*b == name) *b = 0;
  }
}

FGL_EXPORT GLboolean GLAPIENTRY glIsBuffer(GLuint buffer) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  return ctx->shared->is_buffer(buffer) ? GL_TRUE : GL_FALSE;
}

FGL_EXPORT void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  GLuint* b = binding(*ctx, target);
  if (!b) return ctx->record_error(GL_INVALID_ENUM);
  if (buffer != 0) ctx->shared->bind_buffer(buffer);
  *b = buffer;
}

FGL_EXPORT void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data,
                                        GLenum usage) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (!binding(*ctx, target)) return ctx->record_error(GL_INVALID_ENUM);
  if (size < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!is_usage(usage)) return ctx->record_error(GL_INVALID_ENUM);
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b) return;
  api::flush_vertices(*ctx);
  try {
    std::vector<uint8_t> store(static_cast<size_t>(size));
    if (data) std::memcpy(store.data(), data, size_t(size));
    b->data = std::move(store);
  } catch (const std::bad_alloc&) {
    return ctx->record_error(GL_OUT_OF_MEMORY);
  }
  b->usage = usage;
  b->mapped = false;  // a new store unmaps the old one
}

FGL_EXPORT void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size,
                                           const void* data) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b || !in_range(*ctx, *b, offset, size)) return;
  if (b->mapped) return ctx->record_error(GL_INVALID_OPERATION);
  api::flush_vertices(*ctx);
  if (data && size) std::memcpy(b->data.data() + offset, data, size_t(size));
}

FGL_EXPORT void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size,
                                              void* data) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b || !in_range(*ctx, *b, offset, size)) return;
  if (b->mapped) return ctx->record_error(GL_INVALID_OPERATION);
  if (data && size) std::memcpy(data, b->data.data() + offset, size_t(size));
}

FGL_EXPORT void* GLAPIENTRY glMapBuffer(GLenum target, GLenum access) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return nullptr;
  if (!binding(*ctx, target)) {
    ctx->record_error(GL_INVALID_ENUM);
    return nullptr;
  }
  if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
    ctx->record_error(GL_INVALID_ENUM);
    return nullptr;
  }
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b) return nullptr;
  if (b->mapped) {
    ctx->record_error(GL_INVALID_OPERATION);
    return nullptr;
  }
  b->mapped = true;
  b->access = access;
  return b->data.data();
}

FGL_EXPORT GLboolean GLAPIENTRY glUnmapBuffer(GLenum target) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b) return GL_FALSE;
  if (!b->mapped) {
    ctx->record_error(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  b->mapped = false;
  return GL_TRUE;
}

FGL_EXPORT void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b) return;
  switch (pname) {
    case GL_BUFFER_SIZE: *params = GLint(std::min<size_t>(b->data.size(), 0x7fffffff)); break;
    case GL_BUFFER_USAGE: *params = GLint(b->usage); break;
    case GL_BUFFER_ACCESS: *params = GLint(b->access); break;
    case GL_BUFFER_MAPPED: *params = b->mapped ? GL_TRUE : GL_FALSE; break;
    default: ctx->record_error(GL_INVALID_ENUM);
  }
}

FGL_EXPORT void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, void** params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (pname != GL_BUFFER_MAP_POINTER) return ctx->record_error(GL_INVALID_ENUM);
  const std::shared_ptr<BufferObject> b = bound_buffer(*ctx, target);
  if (!b) return;
  *params = b->mapped ? b->data.data() : nullptr;
}
