// Vertex arrays: pointers, client state and the array draws (GL 1.1 2.8).
#include <algorithm>
#include <new>
#include <vector>

#include "api/api.h"
#include "state/enables.h"
#include "state/shared.h"
#include "tnl/arrays.h"
#include "tnl/pipeline.h"

using namespace fgl;

namespace {

bool valid_type(GLenum type, std::initializer_list<GLenum> allowed) {
  for (GLenum t : allowed)
    if (t == type) return true;
  return false;
}

// Validates and stores an array pointer (glVertexPointer etc.).
void set_pointer(Context& ctx, ClientArray& array, GLint size, GLenum type, GLsizei stride,
                 const GLvoid* pointer, bool size_ok, bool type_ok) {
  if (!type_ok) return ctx.record_error(GL_INVALID_ENUM);
  if (!size_ok || stride < 0) return ctx.record_error(GL_INVALID_VALUE);
  array.size = size;
  array.type = type;
  array.stride = stride;
  array.pointer = pointer;
  array.buffer_name = ctx.arrays.array_buffer;
  array.buffer = array.buffer_name ? ctx.shared->buffer(array.buffer_name) : nullptr;
}

void set_client_state(GLenum cap, bool enabled) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  ClientArray* a = find_client_array(ctx->arrays, cap);
  if (!a) return ctx->record_error(GL_INVALID_ENUM);
  api::set_state(*ctx, a->enabled, enabled);
}

bool is_mode(GLenum mode) { return mode <= GL_POLYGON; }

// Draws the batch built from the arrays, then leaves it empty again.
void draw_fetched(Context& ctx, GLenum mode, tnl::DrawKind kind) {
  const size_t count = ctx.batch.elements.empty() ? ctx.batch.size() : ctx.batch.elements.size();
  ctx.batch.edge_varying = ctx.arrays.edge_flag.active();
  ctx.batch.secondary_color_varying = ctx.arrays.secondary_color.active();
  tnl::draw_batch(ctx, mode, count, kind, ctx.arrays.color.active());
  tnl::flush_draw_module(ctx);
  ctx.batch.clear();
}

// Fetches the arrays into the batch with `fetch` and draws it. A draw whose
// batch does not fit in memory is dropped with GL_OUT_OF_MEMORY (as Mesa's
// failed vbo and draw allocations report), the batch left empty.
template <class Fetch>
void fetch_and_draw(Context& ctx, GLenum mode, tnl::DrawKind kind, Fetch&& fetch) {
  try {
    fetch();
    draw_fetched(ctx, mode, kind);
  } catch (const std::bad_alloc&) {
    ctx.batch.clear();
    ctx.record_error(GL_OUT_OF_MEMORY);
  }
}

// The checks common to the array draws; true when there is something to draw.
bool begin_array_draw(Context& ctx, GLenum mode, GLsizei count) {
  if (!is_mode(mode)) {
    ctx.record_error(GL_INVALID_ENUM);
    return false;
  }
  if (count < 0) {
    ctx.record_error(GL_INVALID_VALUE);
    return false;
  }
  api::flush_vertices(ctx);  // FLUSH_FOR_DRAW
  return count > 0 && ctx.arrays.vertex.active();
}

// Fetches each distinct index once and records the element list. A slot
// table indexed by the array index needs the largest index to be modest;
// beyond that every element is fetched as it comes.
template <class Index>
void fetch_indexed(Context& ctx, GLsizei count, const void* indices) {
  const Index* idx = static_cast<const Index*>(indices);
  uint32_t max_index = 0;
  for (GLsizei i = 0; i < count; ++i) max_index = std::max(max_index, uint32_t(idx[i]));
  if (size_t(max_index) > 4 * size_t(count) + 65536) {
    for (GLsizei i = 0; i < count; ++i) tnl::fetch_array_vertex(ctx, uint32_t(idx[i]));
    return;
  }
  std::vector<uint32_t>& slot_of = ctx.scratch.element_slots;  // batch slot + 1, 0 when not fetched yet
  slot_of.assign(size_t(max_index) + 1, 0);
  std::vector<uint32_t>& elements = ctx.batch.elements;
  elements.resize(size_t(count));
  for (GLsizei i = 0; i < count; ++i) {
    uint32_t& slot = slot_of[idx[i]];
    if (slot == 0) {
      tnl::fetch_array_vertex(ctx, uint32_t(idx[i]));
      slot = uint32_t(ctx.batch.size());
    }
    elements[size_t(i)] = slot - 1;
  }
}

// Inside a display list the arrays are read now and compiled as the
// immediate-mode commands glArrayElement issues (GL 1.1 spec 5.4).
bool compile_elements(Context& ctx, GLenum mode, GLsizei count, const GLuint* indices, GLint first) {
  if (!lists::compiling(ctx)) return false;
  glBegin(mode);
  for (GLsizei i = 0; i < count; ++i) glArrayElement(indices ? GLint(indices[i]) : first + i);
  glEnd();
  return true;
}

void draw_elements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    return ctx->record_error(GL_INVALID_ENUM);
  // With GL_ELEMENT_ARRAY_BUFFER bound, `indices` is an offset into it; a
  // range past its end draws nothing.
  if (ctx->arrays.element_array_buffer) {
    const std::shared_ptr<BufferObject> b = ctx->shared->buffer(ctx->arrays.element_array_buffer);
    const size_t size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    const size_t offset = reinterpret_cast<uintptr_t>(indices);
    if (!b || count < 0 || offset > b->data.size() ||
        (b->data.size() - offset) / size < size_t(count)) {
      if (!lists::compiling(*ctx)) begin_array_draw(*ctx, mode, count);  // its errors still apply
      return;
    }
    indices = b->data.data() + offset;
  }
  if (lists::compiling(*ctx) && count > 0 && indices) {
    std::vector<GLuint> idx(static_cast<size_t>(count));
    for (GLsizei i = 0; i < count; ++i)
      idx[size_t(i)] = type == GL_UNSIGNED_BYTE    ? static_cast<const GLubyte*>(indices)[i]
                       : type == GL_UNSIGNED_SHORT ? static_cast<const GLushort*>(indices)[i]
                                                   : static_cast<const GLuint*>(indices)[i];
    compile_elements(*ctx, mode, count, idx.data(), 0);
    return;
  }
  if (!begin_array_draw(*ctx, mode, count) || !indices) return;
  fetch_and_draw(*ctx, mode, tnl::DrawKind::kIndexed, [&] {
    if (type == GL_UNSIGNED_BYTE)
      fetch_indexed<GLubyte>(*ctx, count, indices);
    else if (type == GL_UNSIGNED_SHORT)
      fetch_indexed<GLushort>(*ctx, count, indices);
    else
      fetch_indexed<GLuint>(*ctx, count, indices);
  });
}

// The glInterleavedArrays formats (GL 1.1 spec table 2.5): which arrays each
// enables, their sizes and byte offsets, and the stride when 0 is given.
// Offsets count in floats; kColorUB is the 4-byte colour of the C4UB formats,
// which takes one float's room.
struct InterleavedLayout {
  GLenum format;
  GLint texcoord_size, color_size;  // 0: array disabled
  GLenum color_type;
  bool normal;
  GLint vertex_size;
  GLint color_offset, normal_offset, vertex_offset, stride;  // in floats
};

constexpr InterleavedLayout kInterleavedLayouts[] = {
    {GL_V2F, 0, 0, GL_FLOAT, false, 2, 0, 0, 0, 2},
    {GL_V3F, 0, 0, GL_FLOAT, false, 3, 0, 0, 0, 3},
    {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, 1, 3},
    {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, 1, 4},
    {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3, 0, 0, 3, 6},
    {GL_N3F_V3F, 0, 0, GL_FLOAT, true, 3, 0, 0, 3, 6},
    {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3, 0, 4, 7, 10},
    {GL_T2F_V3F, 2, 0, GL_FLOAT, false, 3, 0, 0, 2, 5},
    {GL_T4F_V4F, 4, 0, GL_FLOAT, false, 4, 0, 0, 4, 8},
    {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3, 2, 0, 3, 6},
    {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3, 2, 0, 5, 8},
    {GL_T2F_N3F_V3F, 2, 0, GL_FLOAT, true, 3, 0, 2, 5, 8},
    {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3, 2, 6, 9, 12},
    {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4, 4, 8, 11, 15},
};

const InterleavedLayout* interleaved_layout(GLenum format) {
  for (const InterleavedLayout& l : kInterleavedLayouts)
    if (l.format == format) return &l;
  return nullptr;
}

// Enables `array` and points it into the interleaved block, or disables it.
void set_interleaved(ClientArray& array, GLint size, GLenum type, GLsizei stride,
                     const GLubyte* base, GLint offset_floats) {
  array.enabled = size > 0;
  if (!array.enabled) return;
  array.size = size;
  array.type = type;
  array.stride = stride;
  array.pointer = base + offset_floats * GLint(sizeof(GLfloat));
}

}  // namespace

FGL_EXPORT void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride,
                                           const GLvoid* pointer) {
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.vertex, size, type, stride, pointer, size >= 2 && size <= 4,
                valid_type(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* pointer) {
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.normal, 3, type, stride, pointer, true,
                valid_type(type, {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride,
                                          const GLvoid* pointer) {
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.color, size, type, stride, pointer, size == 3 || size == 4,
                valid_type(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                  GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride,
                                             const GLvoid* pointer) {
  // Stored for queries and glPushClientAttrib; texturing is not implemented.
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.texcoord[size_t(ctx->arrays.client_active_texture)], size, type, stride, pointer, size >= 1 && size <= 4,
                valid_type(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride,
                                                   const GLvoid* pointer) {
  // Mesa takes 3 or 4 components (compatibility profile), read as three.
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.secondary_color, size, type, stride, pointer,
                size == 3 || size == 4,
                valid_type(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                  GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid* pointer) {
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.fog_coord, 1, type, stride, pointer, true,
                valid_type(type, {GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* pointer) {
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.edge_flag, 1, GL_UNSIGNED_BYTE, stride, pointer, true, true);
}

FGL_EXPORT void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid* pointer) {
  if (Context* ctx = api::immediate_context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.index, 1, type, stride, pointer, true,
                valid_type(type, {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

FGL_EXPORT void GLAPIENTRY glEnableClientState(GLenum cap) { set_client_state(cap, true); }
FGL_EXPORT void GLAPIENTRY glDisableClientState(GLenum cap) { set_client_state(cap, false); }

FGL_EXPORT void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx || !params) return;
  const ClientArrayState& a = ctx->arrays;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *params = const_cast<void*>(a.vertex.pointer); break;
    case GL_NORMAL_ARRAY_POINTER: *params = const_cast<void*>(a.normal.pointer); break;
    case GL_COLOR_ARRAY_POINTER: *params = const_cast<void*>(a.color.pointer); break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *params = const_cast<void*>(a.texcoord[size_t(a.client_active_texture)].pointer); break;
    case GL_EDGE_FLAG_ARRAY_POINTER: *params = const_cast<void*>(a.edge_flag.pointer); break;
    case GL_INDEX_ARRAY_POINTER: *params = const_cast<void*>(a.index.pointer); break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER:
      *params = const_cast<void*>(a.secondary_color.pointer);
      break;
    case GL_FOG_COORD_ARRAY_POINTER: *params = const_cast<void*>(a.fog_coord.pointer); break;
    case GL_SELECTION_BUFFER_POINTER: *params = ctx->selection.buffer; break;
    case GL_FEEDBACK_BUFFER_POINTER: *params = ctx->feedback.buffer; break;
    default: ctx->record_error(GL_INVALID_ENUM);
  }
}

FGL_EXPORT void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (count > 0 && first >= 0 && compile_elements(*ctx, mode, count, nullptr, first)) return;
  if (first < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!begin_array_draw(*ctx, mode, count)) return;
  fetch_and_draw(*ctx, mode, tnl::DrawKind::kLinear, [&] {
    for (GLsizei i = 0; i < count; ++i) tnl::fetch_array_vertex(*ctx, uint32_t(first + i));
  });
}

FGL_EXPORT void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type,
                                          const GLvoid* indices) {
  draw_elements(mode, count, type, indices);
}

FGL_EXPORT void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end,
                                               GLsizei count, GLenum type, const GLvoid* indices) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (end < start) return ctx->record_error(GL_INVALID_VALUE);
  draw_elements(mode, count, type, indices);
}

// Mesa validates every count before drawing any, then draws each range as
// its own draw, as glDrawArrays would.
FGL_EXPORT void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count,
                                             GLsizei drawcount) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (drawcount < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!is_mode(mode)) return ctx->record_error(GL_INVALID_ENUM);
  if (drawcount > 0 && (!first || !count)) return;
  for (GLsizei i = 0; i < drawcount; ++i)
    if (count[i] < 0) return ctx->record_error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < drawcount; ++i)
    if (count[i] > 0) glDrawArrays(mode, first[i], count[i]);
}

FGL_EXPORT void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type,
                                               const GLvoid* const* indices, GLsizei drawcount) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (drawcount < 0) return ctx->record_error(GL_INVALID_VALUE);
  if (!is_mode(mode)) return ctx->record_error(GL_INVALID_ENUM);
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    return ctx->record_error(GL_INVALID_ENUM);
  if (drawcount > 0 && (!count || !indices)) return;
  for (GLsizei i = 0; i < drawcount; ++i)
    if (count[i] < 0) return ctx->record_error(GL_INVALID_VALUE);
  // Without an element buffer Mesa draws nothing at all, without an error,
  // when any index pointer is null, even one whose count is 0. With one, a
  // null pointer is offset 0.
  for (GLsizei i = 0; i < drawcount && !ctx->arrays.element_array_buffer; ++i)
    if (!indices[i]) return;
  for (GLsizei i = 0; i < drawcount; ++i)
    if (count[i] > 0) draw_elements(mode, count[i], type, indices[i]);
}

// Sets the vertex, normal, colour and texture-coordinate arrays from one
// interleaved block and disables the edge-flag and index arrays.
FGL_EXPORT void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride,
                                               const GLvoid* pointer) {
  Context* ctx = api::immediate_context_outside_begin_end();
  if (!ctx) return;
  if (stride < 0) return ctx->record_error(GL_INVALID_VALUE);
  const InterleavedLayout* l = interleaved_layout(format);
  if (!l) return ctx->record_error(GL_INVALID_ENUM);
  api::flush_vertices(*ctx);
  if (stride == 0) stride = l->stride * GLsizei(sizeof(GLfloat));
  const GLubyte* base = static_cast<const GLubyte*>(pointer);
  ClientArrayState& a = ctx->arrays;
  a.edge_flag.enabled = false;
  a.index.enabled = false;
  set_interleaved(a.texcoord[size_t(a.client_active_texture)], l->texcoord_size, GL_FLOAT, stride, base, 0);
  set_interleaved(a.color, l->color_size, l->color_type, stride, base, l->color_offset);
  set_interleaved(a.normal, l->normal ? 3 : 0, GL_FLOAT, stride, base, l->normal_offset);
  set_interleaved(a.vertex, l->vertex_size, GL_FLOAT, stride, base, l->vertex_offset);
  ctx->dirty = true;
}
