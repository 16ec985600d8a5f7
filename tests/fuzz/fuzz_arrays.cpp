// Generators for what reads or writes application memory: client arrays,
// the array draws, glReadPixels. Every pointer points into a buffer the
// harness sized for the call (GL 1.1 2.8: reading past a client array is the
// application's fault), so any out-of-bounds access ASan sees is FixedGL's.
#include <algorithm>
#include <cstring>
#include <iterator>
#include <limits>

#include "fuzz.h"
#include "fuzz_ops.h"

namespace fuzz {

namespace {

int type_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
  }
}

// How to ask GL about one client array (GL 1.1 table 6.6).
struct ArrayQuery {
  GLenum cap, pointer, size, type, stride;  // size/type 0: fixed_size/fixed_type
  int fixed_size;
  GLenum fixed_type;
};

constexpr ArrayQuery kArrays[] = {
    {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_POINTER, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
     GL_VERTEX_ARRAY_STRIDE, 0, 0},
    {GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_POINTER, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, 3, 0},
    {GL_COLOR_ARRAY, GL_COLOR_ARRAY_POINTER, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE,
     GL_COLOR_ARRAY_STRIDE, 0, 0},
    {GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_SIZE,
     GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE, 0, 0},
    {GL_EDGE_FLAG_ARRAY, GL_EDGE_FLAG_ARRAY_POINTER, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE, 1, GL_UNSIGNED_BYTE},
    {GL_INDEX_ARRAY, GL_INDEX_ARRAY_POINTER, 0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, 1, 0},
    {GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY_POINTER, GL_SECONDARY_COLOR_ARRAY_SIZE,
     GL_SECONDARY_COLOR_ARRAY_TYPE, GL_SECONDARY_COLOR_ARRAY_STRIDE, 0, 0},
    {GL_FOG_COORD_ARRAY, GL_FOG_COORD_ARRAY_POINTER, 0, GL_FOG_COORD_ARRAY_TYPE,
     GL_FOG_COORD_ARRAY_STRIDE, 1, 0},
};

constexpr int64_t kNoArrayLimit = 1 << 20;

// The highest index at which `q`'s array, if enabled, lies inside the arena.
int64_t array_limit(const Harness& h, const ArrayQuery& q) {
  if (!glIsEnabled(q.cap)) return kNoArrayLimit;
  GLvoid* p = nullptr;
  glGetPointerv(q.pointer, &p);
  const auto* ptr = static_cast<const uint8_t*>(p);
  const uint8_t* begin = h.arena.data();
  const uint8_t* end = begin + h.arena.size();
  if (ptr < begin || ptr >= end) return -1;
  const int size = q.size ? get_int(q.size) : q.fixed_size;
  const GLenum type = q.type ? GLenum(get_int(q.type)) : q.fixed_type;
  const int64_t element = int64_t(size) * type_bytes(type);
  const int64_t stride = get_int(q.stride);
  const int64_t step = stride ? stride : element;
  const int64_t room = end - ptr;
  if (room < element) return -1;
  return step ? (room - element) / step : kNoArrayLimit;
}

}  // namespace

int64_t client_array_limit(const Harness& h) {
  int64_t limit = kNoArrayLimit;
  for (const ArrayQuery& q : kArrays) limit = std::min(limit, array_limit(h, q));
  return limit;
}

namespace {

// Where draws may read: asked now when outside glBegin/glEnd, as cached at
// glBegin inside (array state cannot change there).
int64_t read_limit(Harness& h) {
  FuzzContext* c = h.ctx();
  if (!c) return 0;  // nothing is read without a context
  return c->inside ? c->begin_array_limit : client_array_limit(h);
}

bool valid_mode(GLenum mode) { return mode <= GL_POLYGON; }

bool one_of(GLenum v, std::initializer_list<GLenum> set) {
  return std::find(set.begin(), set.end(), v) != set.end();
}

// --- pointers and client state ---------------------------------------------------------

GLenum pick_array_type(Input& in) {
  static const GLenum kTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                  GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_FLOAT, 0x1234, GL_2_BYTES};
  return kTypes[in.below(11)];
}

GLsizei pick_stride(Input& in) {
  static const GLsizei kStrides[] = {0, 0, 0, 1, 2, 3, 4, 8, 12, 16, 24, 32, 64, 255, -1, 4096};
  return kStrides[in.below(16)];
}

const GLvoid* arena_pointer(Harness& h) { return h.arena.data() + h.in.below(64); }

void op_array_pointer(Harness& h) {
  Input& in = h.in;
  const int which = in.below(int(std::size(kArrays)));
  const GLint size = GLint(in.below(7)) - 1;
  const GLenum type = pick_array_type(in);
  const GLsizei stride = pick_stride(in);
  const GLvoid* p = arena_pointer(h);
  bool size_ok = true, type_ok = true;
  switch (which) {
    case 0:
      size_ok = size >= 2 && size <= 4;
      type_ok = one_of(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
      break;
    case 1: type_ok = one_of(type, {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}); break;
    case 2:
    case 6:  // the secondary colour takes the colour's sizes and types
      size_ok = size == 3 || size == 4;
      type_ok = one_of(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                              GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE});
      break;
    case 7: type_ok = one_of(type, {GL_FLOAT, GL_DOUBLE}); break;
    case 3:
      size_ok = size >= 1 && size <= 4;
      type_ok = one_of(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
      break;
    case 5: type_ok = one_of(type, {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}); break;
    default: break;  // the edge flag array has neither size nor type
  }
  h.expect(outside_only(h, Checks()
                               .fail_if(!type_ok, kInvalidEnum)
                               .fail_if(!size_ok || stride < 0, kInvalidValue)
                               .result()));
  switch (which) {
    case 0: glVertexPointer(size, type, stride, p); break;
    case 1: glNormalPointer(type, stride, p); break;
    case 2: glColorPointer(size, type, stride, p); break;
    case 3: glTexCoordPointer(size, type, stride, p); break;
    case 4: glEdgeFlagPointer(stride, p); break;
    case 5: glIndexPointer(type, stride, p); break;
    case 6: glSecondaryColorPointer(size, type, stride, p); break;
    default: glFogCoordPointer(type, stride, p); break;
  }
  if (in.chance(2)) {
    h.expect(outside_only(h, kNoError));
    glEnableClientState(kArrays[which].cap);
  }
}

void op_client_state(Harness& h) {
  constexpr int kCount = int(std::size(kArrays));
  const int which = h.in.below(kCount + 1);
  const GLenum cap = which < kCount ? kArrays[which].cap : GLenum(0x1234);
  h.expect(outside_only(h, which < kCount ? kNoError : kInvalidEnum));
  if (h.in.chance(2))
    glEnableClientState(cap);
  else
    glDisableClientState(cap);
}

// glActiveTexture or glClientActiveTexture, nearly always of a real unit
// (the generic generator's enums would seldom name one), so that the other
// units' state, arrays and draws are reached.
void op_texture_unit(Harness& h) {
  const int unit = h.in.below(10);  // 8 and 9 are past the last unit
  h.expect(outside_only(h, unit < 8 ? kNoError : kInvalidEnum));
  if (h.in.chance(2))
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  else
    glClientActiveTexture(GLenum(GL_TEXTURE0 + unit));
}

void op_interleaved(Harness& h) {
  static const GLenum kFormats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F,
                                    GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F,
                                    GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                                    GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F, 0x1234, GL_RGBA};
  const int i = h.in.below(16);
  const GLsizei stride = pick_stride(h.in);
  h.expect(outside_only(h, Checks().fail_if(i >= 14, kInvalidEnum).fail_if(stride < 0, kInvalidValue).result()));
  glInterleavedArrays(kFormats[i], stride, arena_pointer(h));
}

// --- draws ---------------------------------------------------------------------------------

// A first/count pair reading only elements up to `limit`, or a bogus one
// (negative) that must be refused without reading.
struct Range {
  GLint first;
  GLsizei count;
};

Range pick_range(Input& in, int64_t limit) {
  if (in.chance(8)) return {in.chance(2) ? -1 : 0, in.chance(2) ? -1 : 0};
  if (limit < 0) return {0, 0};
  const int64_t span = std::min<int64_t>(limit, 1000);
  const GLint first = GLint(in.u16() % (span + 1));
  const GLsizei count = GLsizei(in.u16() % (span - first + 2));
  return {first, count};
}

void op_draw_arrays(Harness& h) {
  const GLenum mode = pick_mode(h.in);
  const Range r = pick_range(h.in, read_limit(h));
  h.expect(outside_only(h, Checks()
                               .fail_if(!valid_mode(mode), kInvalidEnum)
                               .fail_if(r.first < 0 || r.count < 0, kInvalidValue)
                               .result()));
  glDrawArrays(mode, r.first, r.count);
}

void op_array_element(Harness& h) {
  const int64_t limit = read_limit(h);
  const GLint i = h.in.chance(8) || limit < 0 ? -1 : GLint(h.in.u16() % (std::min<int64_t>(limit, 65535) + 1));
  FuzzContext* c = h.ctx();
  // Allowed between glBegin and glEnd, as glVertex is.
  h.expect(!c || c->compiling ? kAnyError : i < 0 ? kInvalidValue : kNoError);
  glArrayElement(i);
}

// `count` indices of `type` (GL_UNSIGNED_BYTE/SHORT/INT, or a bogus type
// stored as ints), each at most `limit`.
std::vector<uint8_t> make_indices(Input& in, GLenum type, GLsizei count, int64_t limit) {
  const int bytes = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  const int64_t max_index = std::min<int64_t>(limit, bytes == 1 ? 255 : bytes == 2 ? 65535 : 1 << 20);
  std::vector<uint8_t> out(size_t(std::max(count, 0)) * size_t(bytes));
  for (GLsizei i = 0; i < count; ++i) {
    const uint32_t v = max_index >= 0 ? uint32_t(in.u16() % (max_index + 1)) : 0;
    std::memcpy(out.data() + size_t(i) * size_t(bytes), &v, size_t(bytes));
  }
  return out;
}

GLenum pick_index_type(Input& in) {
  static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT,
                                  GL_UNSIGNED_INT, GL_INT, 0x1234};
  return kTypes[in.below(6)];
}

bool valid_index_type(GLenum t) { return one_of(t, {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT}); }

// With no element readable only empty or bogus counts are passed.
GLsizei pick_index_count(Input& in, int64_t limit) {
  if (in.chance(8)) return -1;
  return limit < 0 ? 0 : GLsizei(in.u16() % 257);
}

void op_draw_elements(Harness& h) {
  Input& in = h.in;
  const GLenum mode = pick_mode(in), type = pick_index_type(in);
  const int64_t limit = read_limit(h);
  const GLsizei count = pick_index_count(in, limit);
  const std::vector<uint8_t> indices = make_indices(in, type, count, limit);
  const bool ranged = in.chance(2);
  const GLuint start = in.below(4), end = in.chance(8) ? 0 : GLuint(std::max<int64_t>(limit, 0));
  h.expect(outside_only(h, Checks()
                               .fail_if(!valid_mode(mode) || !valid_index_type(type), kInvalidEnum)
                               .fail_if(count < 0 || (ranged && end < start), kInvalidValue)
                               .result()));
  if (ranged)
    glDrawRangeElements(mode, start, end, count, type, indices.data());
  else
    glDrawElements(mode, count, type, indices.data());
}

void op_multi_draw_arrays(Harness& h) {
  const GLenum mode = pick_mode(h.in);
  const GLsizei drawcount = GLsizei(h.in.below(6)) - 1;
  const int64_t limit = read_limit(h);
  std::vector<GLint> first;
  std::vector<GLsizei> count;
  bool negative = false;
  for (GLsizei i = 0; i < drawcount; ++i) {
    const Range r = pick_range(h.in, limit);
    first.push_back(r.first);
    count.push_back(r.count);
    negative |= r.count < 0;
    // Mesa checks every count first, then draws each range as glDrawArrays
    // would: a negative first fails only its own draw.
    negative |= r.first < 0 && r.count > 0;
  }
  h.expect(outside_only(h, Checks()
                               .fail_if(!valid_mode(mode), kInvalidEnum)
                               .fail_if(drawcount < 0 || negative, kInvalidValue)
                               .result()));
  glMultiDrawArrays(mode, first.data(), count.data(), drawcount);
}

void op_multi_draw_elements(Harness& h) {
  Input& in = h.in;
  const GLenum mode = pick_mode(in), type = pick_index_type(in);
  const GLsizei drawcount = GLsizei(in.below(6)) - 1;
  const int64_t limit = read_limit(h);
  std::vector<std::vector<uint8_t>> lists;
  std::vector<GLsizei> count;
  std::vector<const GLvoid*> pointers;
  for (GLsizei i = 0; i < drawcount; ++i) {
    count.push_back(pick_index_count(in, limit));
    lists.push_back(make_indices(in, type, count.back(), limit));
  }
  for (auto& l : lists) pointers.push_back(in.chance(16) ? nullptr : l.data());
  const bool negative = std::any_of(count.begin(), count.end(), [](GLsizei n) { return n < 0; });
  h.expect(outside_only(h, Checks()
                               .fail_if(!valid_mode(mode) || !valid_index_type(type), kInvalidEnum)
                               .fail_if(drawcount < 0 || negative, kInvalidValue)
                               .result()));
  glMultiDrawElements(mode, count.data(), type, pointers.data(), drawcount);
}

// --- glReadPixels ----------------------------------------------------------------------------

int components(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA: return 4;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}

// Bytes of one pixel of format/type; 16 (the most any has) when unknown.
int pixel_bytes(GLenum format, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE: return components(format);
    case GL_UNSIGNED_SHORT:
    case GL_SHORT: return 2 * components(format);
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return 4 * components(format);
    case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_5_5_5_1: return 2;
    case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: return 4;
    default: return 16;
  }
}

// The bytes a w x h image of format/type spans under the current pack or
// unpack state (GL 1.x 3.6.4 and 4.3.2: row length, alignment, skipped rows
// and pixels): what glReadPixels may write, glDrawPixels may read. A 3D
// image (`depth` > 0) of that many w x h slices adds the image height and
// skipped images (GL 1.2 3.8.1). 0 when more than the harness wants to
// allocate.
size_t image_bytes(GLsizei w, GLsizei h, GLenum format, GLenum type, bool pack, GLsizei depth = 0) {
  if (w <= 0 || h <= 0 || depth < 0) return 0;
  const int64_t bpp = pixel_bytes(format, type);
  const GLint row_length = get_int(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH);
  const int64_t pixels = row_length > 0 ? row_length : w;
  const int64_t alignment = std::max(get_int(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT), 1);
  const int64_t row_bytes = (pixels * bpp + alignment - 1) / alignment * alignment;
  const int64_t skip_rows = get_int(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS);
  const int64_t skip_pixels = get_int(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS);
  constexpr int64_t kLimit = int64_t(8) << 20;
  int64_t image_rows = 0;  // rows before the last image's first
  if (depth > 0) {
    const int64_t image_height = get_int(pack ? GL_PACK_IMAGE_HEIGHT : GL_UNPACK_IMAGE_HEIGHT);
    const int64_t images = get_int(pack ? GL_PACK_SKIP_IMAGES : GL_UNPACK_SKIP_IMAGES) + depth - 1;
    const int64_t rows = image_height > 0 ? image_height : h;
    // Beyond the limit (and the products' range) whatever the rows hold.
    if (images > kLimit || rows > kLimit || row_bytes > kLimit) return 0;
    image_rows = images * rows;
    if (image_rows > kLimit) return 0;
  }
  const int64_t bytes = (image_rows + skip_rows + h - 1) * row_bytes + (skip_pixels + w) * bpp;
  return bytes > 0 && bytes <= kLimit ? size_t(bytes) : 0;
}

void op_read_pixels(Harness& h) {
  Input& in = h.in;
  static const GLenum kFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_ALPHA, GL_RED, GL_LUMINANCE,
                                    GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX,
                                    GL_BGR, 0x1234, GL_RGBA};
  static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                  GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5,
                                  GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV, 0x1234,
                                  GL_UNSIGNED_BYTE};
  const GLenum format = kFormats[in.below(12)], type = kTypes[in.below(12)];
  const GLint x = GLint(in.below(40)) - 8, y = GLint(in.below(40)) - 8;
  const GLsizei w = GLsizei(in.below(70)) - 2, hgt = GLsizei(in.below(70)) - 2;
  FuzzContext* c = h.ctx();
  // Between glBegin and glEnd the pack state cannot be asked; the call must
  // fail without writing, so it gets no buffer at all.
  const bool can_ask = c && !c->inside;
  std::vector<uint8_t> pixels(can_ask ? image_bytes(w, hgt, format, type, true) : 0);
  if (can_ask && w > 0 && hgt > 0 && pixels.empty()) return;  // too large to bother
  h.expect(outside_only(h, kAnyError));
  glReadPixels(x, y, w, hgt, format, type, pixels.data());
}

// The bytes a GL_BITMAP image of w x h takes with the pack or unpack state
// (the layout of raster/bitmap.cpp's unpack_bitmap), generously rounded; 0
// when too large to bother.
size_t bitmap_bytes(GLsizei w, GLsizei h, bool pack) {
  if (w <= 0 || h <= 0) return 0;
  const int64_t row_length = get_int(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH);
  const int64_t pixels = row_length > 0 ? row_length : w;
  const int64_t alignment = std::max(get_int(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT), 1);
  const int64_t stride = ((pixels + 7) / 8 + alignment - 1) / alignment * alignment;
  const int64_t skip_rows = get_int(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS);
  const int64_t skip_pixels = get_int(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS);
  const int64_t bytes = (skip_rows + h) * stride + (skip_pixels + w + 7) / 8 + 8;
  return bytes > 0 && bytes <= (int64_t(8) << 20) ? size_t(bytes) : 0;
}

// glBitmap, glPolygonStipple, glGetPolygonStipple and glDrawPixels with
// images sized for the current pixel store state (between glBegin and glEnd
// the state cannot be asked, and the calls fail without touching memory: no
// buffer then), filled from the arena.
bool can_ask_state(Harness& h) {
  FuzzContext* c = h.ctx();
  return c && !c->inside;
}

std::vector<uint8_t> arena_bytes(Harness& h, size_t n) {
  std::vector<uint8_t> image(n);
  for (size_t i = 0; i < image.size(); ++i) image[i] = h.arena[i % h.arena.size()];
  return image;
}

std::vector<uint8_t> image_for(Harness& h, GLsizei w, GLsizei hgt, bool pack) {
  return arena_bytes(h, can_ask_state(h) ? bitmap_bytes(w, hgt, pack) : 0);
}

void op_bitmap(Harness& h) {
  Input& in = h.in;
  const GLsizei w = GLsizei(in.below(70)) - 2, hgt = GLsizei(in.below(40)) - 2;
  const float xorig = in.any_float(), yorig = in.any_float();
  const float xmove = in.any_float(), ymove = in.any_float();
  const std::vector<uint8_t> image = image_for(h, w, hgt, false);
  if (w > 0 && hgt > 0 && image.empty() && h.ctx() && !h.ctx()->inside) return;
  h.expect(outside_only(h, kAnyError));
  glBitmap(w, hgt, xorig, yorig, xmove, ymove, image.empty() ? nullptr : image.data());
}

void op_polygon_stipple(Harness& h) {
  const std::vector<uint8_t> image = image_for(h, 32, 32, false);
  h.expect(outside_only(h, kAnyError));
  glPolygonStipple(image.empty() ? nullptr : image.data());
}

void op_get_polygon_stipple(Harness& h) {
  std::vector<uint8_t> image = image_for(h, 32, 32, true);
  h.expect(outside_only(h, kAnyError));
  glGetPolygonStipple(image.empty() ? nullptr : image.data());
}

// glDrawPixels of every kind of image (colour, index, depth, stencil,
// depth-stencil, bitmaps, packed types, bogus enums), sometimes with no
// image at all.
void op_draw_pixels(Harness& h) {
  Input& in = h.in;
  static const GLenum kFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                    GL_ALPHA, GL_RED, GL_COLOR_INDEX, GL_DEPTH_COMPONENT,
                                    GL_STENCIL_INDEX, 0x84F9 /* GL_DEPTH_STENCIL */, 0x1234};
  static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                  GL_UNSIGNED_INT, GL_INT, GL_FLOAT, 0x140B /* GL_HALF_FLOAT */,
                                  GL_BITMAP, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_SHORT_5_6_5,
                                  GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_INT_2_10_10_10_REV,
                                  0x84FA /* GL_UNSIGNED_INT_24_8 */,
                                  0x8DAD /* GL_FLOAT_32_UNSIGNED_INT_24_8_REV */, 0x1234};
  const GLenum format = kFormats[in.below(12)], type = kTypes[in.below(16)];
  const GLsizei w = GLsizei(in.below(70)) - 2, hgt = GLsizei(in.below(70)) - 2;
  const bool no_image = in.chance(16);
  const bool can_ask = can_ask_state(h);
  size_t bytes = 0;
  if (can_ask)
    bytes = type == GL_BITMAP ? bitmap_bytes(w, hgt, false) : image_bytes(w, hgt, format, type, false);
  if (can_ask && w > 0 && hgt > 0 && bytes == 0) return;  // too large to bother
  const std::vector<uint8_t> image = arena_bytes(h, no_image ? 0 : bytes);
  h.expect(outside_only(h, kAnyError));
  glDrawPixels(w, hgt, format, type, image.empty() ? nullptr : image.data());
}

// Buffer objects: stores filled from the arena (16 KiB, more than any size
// drawn here), bad targets, usages, sizes and ranges. While a buffer is
// bound, the array ops' pointers become offsets into it, which FixedGL must
// bound-check.
GLenum buffer_target(Input& in) {
  static const GLenum kTargets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, 0x1234};
  return kTargets[in.below(3)];
}

GLsizeiptr buffer_extent(Input& in) { return in.chance(8) ? -1 : GLsizeiptr(in.below(4096)); }

// glGen/glDelete of buffers and queries with arrays as long as the count
// says (the generic generator's 16-value block cannot follow n).
void op_gen_delete_names(Harness& h) {
  Input& in = h.in;
  const GLsizei n = GLsizei(in.below(40)) - 2;
  std::vector<GLuint> names(64);
  for (GLuint& name : names) name = in.chance(4) ? in.u32() : in.below(8);
  std::vector<GLclampf> priorities(64);
  for (GLclampf& p : priorities) p = in.any_float();
  std::vector<GLboolean> resident(64, 7);
  h.expect(outside_only(h, kAnyError));
  switch (in.below(8)) {
    case 0: glGenBuffers(n, names.data()); break;
    case 1: glDeleteBuffers(n, names.data()); break;
    case 2: glGenQueries(n, names.data()); break;
    case 3: glDeleteQueries(n, names.data()); break;
    case 4: glGenTextures(n, names.data()); break;
    case 5: glDeleteTextures(n, names.data()); break;
    case 6: glPrioritizeTextures(n, names.data(), priorities.data()); break;
    default: glAreTexturesResident(n, names.data(), resident.data()); break;
  }
}

// glPixelMap and glGetPixelMap with tables as long as any size they may
// read or write (MAX_PIXEL_MAP_TABLE, 256), and sizes around the limits.
void op_pixel_map(Harness& h) {
  Input& in = h.in;
  static const GLenum kMaps[] = {GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R,
                                 GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A,
                                 GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B,
                                 GL_PIXEL_MAP_A_TO_A, GL_PIXEL_MAP_I_TO_I_SIZE, 0x1234};
  static const GLsizei kSizes[] = {-1, 0, 1, 2, 3, 4, 16, 100, 255, 256, 257, 1 << 30};
  const GLenum map = kMaps[in.below(12)];
  const GLsizei size = kSizes[in.below(12)];
  std::vector<GLfloat> f(300);
  std::vector<GLuint> ui(300);
  std::vector<GLushort> us(300);
  for (size_t i = 0; i < f.size(); ++i) {
    f[i] = in.chance(4) ? in.any_float() : float(in.below(300)) / 255.0f;
    ui[i] = in.u32();
    us[i] = in.u16();
  }
  h.expect(outside_only(h, kAnyError));
  switch (in.below(6)) {
    case 0: glPixelMapfv(map, size, f.data()); break;
    case 1: glPixelMapuiv(map, size, ui.data()); break;
    case 2: glPixelMapusv(map, size, us.data()); break;
    case 3: glGetPixelMapfv(map, f.data()); break;
    case 4: glGetPixelMapuiv(map, ui.data()); break;
    default: glGetPixelMapusv(map, us.data()); break;
  }
}

// glTexImage1D/2D, glTexSubImage1D/2D, glCopyTexImage1D/2D and
// glGetTexImage with images sized for the unpack or pack state and the
// level's size (between glBegin and glEnd the state cannot be asked and the
// calls fail without touching memory: no image then), bad targets, levels,
// formats and borders too; colour and depth (GL 1.4) internal formats and
// the depth textures' parameters.
void op_tex_image(Harness& h) {
  Input& in = h.in;
  static const GLenum kTargets[] = {GL_TEXTURE_2D, GL_TEXTURE_1D, GL_PROXY_TEXTURE_2D,
                                    GL_PROXY_TEXTURE_1D, 0x1234, GL_TEXTURE_2D};
  static const GLint kInternal[] = {
      GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY, GL_RGBA4,
      GL_RGB5_A1, GL_RGB10_A2, 3, 0x1234, GL_RGBA8, GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16,
      GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, 0x8CAC /* GL_DEPTH_COMPONENT32F */,
      0x88F0 /* GL_DEPTH24_STENCIL8 */, 0x8CAD /* GL_DEPTH32F_STENCIL8 */,
      0x84F9 /* GL_DEPTH_STENCIL */};
  static const GLenum kFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                    GL_ALPHA, GL_RED, GL_COLOR_INDEX, GL_DEPTH_COMPONENT,
                                    0x1234, GL_RGBA, GL_RGBA, GL_DEPTH_COMPONENT,
                                    0x84F9 /* GL_DEPTH_STENCIL */, GL_STENCIL_INDEX};
  static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                  GL_UNSIGNED_INT, GL_FLOAT, GL_BITMAP, GL_UNSIGNED_SHORT_4_4_4_4,
                                  GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8_REV, 0x1234,
                                  GL_UNSIGNED_BYTE, GL_INT, 0x140B /* GL_HALF_FLOAT */,
                                  0x84FA /* GL_UNSIGNED_INT_24_8 */,
                                  0x8DAD /* GL_FLOAT_32_UNSIGNED_INT_24_8_REV */};
  static const GLenum kParams[][2] = {
      {GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR}, {GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER},
      {GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE}, {GL_TEXTURE_COMPARE_MODE, GL_NONE},
      {GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL}, {GL_TEXTURE_COMPARE_FUNC, 0x1234},
      {GL_DEPTH_TEXTURE_MODE, GL_ALPHA}, {GL_DEPTH_TEXTURE_MODE, GL_RGBA}};
  constexpr auto count = [](const auto& table) { return int(sizeof table / sizeof table[0]); };
  const GLenum target = kTargets[in.below(6)];
  const GLint level = GLint(in.below(16)) - 2;
  const GLint internal = kInternal[in.below(count(kInternal))];
  const GLenum format = kFormats[in.below(count(kFormats))];
  const GLenum type = kTypes[in.below(count(kTypes))];
  const GLsizei w = GLsizei(in.below(70)) - 2, hgt = GLsizei(in.below(70)) - 2;
  const GLint x = GLint(in.below(40)) - 8, y = GLint(in.below(40)) - 8;
  const GLint border = in.chance(8) ? GLint(in.below(3)) : 0;
  const bool one_d = target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D;
  const bool can_ask = can_ask_state(h);
  const int kind = int(in.below(6));
  const bool no_image = in.chance(16);
  h.expect(outside_only(h, kAnyError));
  if (kind == 5) {  // glCopyTexImage from the colour or depth buffer
    if (one_d)
      glCopyTexImage1D(target, level, GLenum(internal), x, y, w, border);
    else
      glCopyTexImage2D(target, level, GLenum(internal), x, y, w, hgt, border);
    return;
  }
  if (kind == 4) {  // glGetTexImage into a buffer for the level's size
    const GLenum read_target = one_d ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    GLint lw = 0, lh = 0;
    if (can_ask && level >= 0 && level <= 12) {  // levels every texture has
      glGetTexLevelParameteriv(read_target, level, GL_TEXTURE_WIDTH, &lw);
      glGetTexLevelParameteriv(read_target, level, GL_TEXTURE_HEIGHT, &lh);
    }
    const size_t bytes = can_ask ? image_bytes(std::max(lw, 1), std::max(lh, 1), format, type, true) : 0;
    if (can_ask && bytes == 0) return;  // too large to bother
    std::vector<uint8_t> out(bytes + 64);
    glGetTexImage(read_target, level, format, type,
                  no_image || !can_ask ? nullptr : out.data());
    return;
  }
  const GLsizei rows = one_d ? 1 : hgt;
  size_t bytes = 0;
  if (can_ask)
    bytes = type == GL_BITMAP ? bitmap_bytes(w, rows, false) : image_bytes(w, rows, format, type, false);
  if (can_ask && w > 0 && rows > 0 && bytes == 0) return;  // too large to bother
  const std::vector<uint8_t> image = arena_bytes(h, no_image ? 0 : bytes);
  const void* pixels = image.empty() ? nullptr : image.data();
  switch (kind) {
    case 0:
      if (one_d)
        glTexImage1D(target, level, internal, w, border, format, type, pixels);
      else
        glTexImage2D(target, level, internal, w, hgt, border, format, type, pixels);
      break;
    case 1:
      if (one_d)
        glTexSubImage1D(target, level, x, w, format, type, pixels);
      else
        glTexSubImage2D(target, level, x, y, w, hgt, format, type, pixels);
      break;
    case 2: glBindTexture(one_d ? GL_TEXTURE_1D : GL_TEXTURE_2D, in.below(4)); break;
    default: {
      const GLenum* p = kParams[in.below(count(kParams))];
      glTexParameteri(one_d ? GL_TEXTURE_1D : GL_TEXTURE_2D, p[0], GLint(p[1]));
      break;
    }
  }
}

// glTexImage3D, glTexSubImage3D (and their EXT names) and glGetTexImage of
// GL_TEXTURE_3D with volumes sized for the unpack or pack state, the image
// height and skipped images included, and the level's size; bad targets,
// levels, sizes and borders too.
void op_tex_image_3d(Harness& h) {
  Input& in = h.in;
  static const GLenum kTargets[] = {GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D, GL_TEXTURE_2D, 0x1234};
  static const GLint kInternal[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_INTENSITY8, GL_RGBA4, GL_DEPTH_COMPONENT24};
  static const GLenum kFormats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_DEPTH_COMPONENT, 0x1234, GL_RGBA};
  static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT_4_4_4_4, GL_BITMAP,
                                  0x1234, GL_UNSIGNED_BYTE};
  static const GLsizei kHuge[] = {2048, 2049, 2050, 1 << 16, 1 << 30, -1};
  const GLenum target = kTargets[in.below(4)];
  const GLint level = GLint(in.below(16)) - 2;
  const GLint internal = kInternal[in.below(6)];
  const GLenum format = kFormats[in.below(6)], type = kTypes[in.below(6)];
  auto size = [&] { return in.chance(16) ? kHuge[in.below(6)] : GLsizei(in.below(20)) - 2; };
  const GLsizei w = size(), hgt = size(), d = size();
  const GLint x = GLint(in.below(20)) - 4, y = GLint(in.below(20)) - 4, z = GLint(in.below(20)) - 4;
  const GLint border = in.chance(8) ? GLint(in.below(3)) : 0;
  const bool can_ask = can_ask_state(h);
  const int kind = int(in.below(6));
  const bool no_image = in.chance(16);
  h.expect(outside_only(h, kAnyError));
  if (kind == 5) {  // glGetTexImage into a buffer for the level's size
    GLint lw = 0, lh = 0, ld = 0;
    if (can_ask && level >= 0 && level <= 10) {  // levels every 3D texture has
      glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_WIDTH, &lw);
      glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_HEIGHT, &lh);
      glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_DEPTH, &ld);
    }
    const size_t bytes =
        can_ask ? image_bytes(std::max(lw, 1), std::max(lh, 1), format, type, true, std::max(ld, 1)) : 0;
    if (can_ask && bytes == 0) return;  // too large to bother
    std::vector<uint8_t> out(bytes + 64);
    glGetTexImage(GL_TEXTURE_3D, level, format, type, no_image || !can_ask ? nullptr : out.data());
    return;
  }
  size_t bytes = 0;
  if (can_ask) bytes = image_bytes(w, hgt, type == GL_BITMAP ? GL_LUMINANCE : format,
                                   type == GL_BITMAP ? GL_UNSIGNED_BYTE : type, false, d);
  if (can_ask && w > 0 && hgt > 0 && d > 0 && bytes == 0) return;  // too large to bother
  const std::vector<uint8_t> image = arena_bytes(h, no_image ? 0 : bytes);
  const void* pixels = image.empty() ? nullptr : image.data();
  const bool ext = in.chance(4);
  switch (kind) {
    case 0:
      if (ext)
        glTexImage3DEXT(target, level, GLenum(internal), w, hgt, d, border, format, type, pixels);
      else
        glTexImage3D(target, level, internal, w, hgt, d, border, format, type, pixels);
      break;
    case 1:
      if (ext)
        glTexSubImage3DEXT(target, level, x, y, z, w, hgt, d, format, type, pixels);
      else
        glTexSubImage3D(target, level, x, y, z, w, hgt, d, format, type, pixels);
      break;
    case 2: glBindTexture(GL_TEXTURE_3D, in.below(4)); break;
    case 3: glPixelStorei(in.chance(2) ? GL_UNPACK_IMAGE_HEIGHT : GL_UNPACK_SKIP_IMAGES, size()); break;
    default:
      glTexParameteri(GL_TEXTURE_3D, in.chance(2) ? GL_TEXTURE_MIN_FILTER : GL_TEXTURE_WRAP_R,
                      in.chance(2) ? GL_LINEAR_MIPMAP_LINEAR : GL_CLAMP_TO_BORDER);
      break;
  }
}

// glSelectBuffer and glFeedbackBuffer keep their pointer until the next
// call: both point into the arena, which outlives every context, with a
// size that fits it (or a null pointer, which FixedGL never writes).
void op_select_feedback_buffer(Harness& h) {
  Input& in = h.in;
  static const GLenum kTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                  GL_4D_COLOR_TEXTURE, 0x1234};
  const GLsizei n = GLsizei(in.below(int(h.arena.size() / 4) + 2)) - 1;
  void* p = in.chance(8) ? nullptr : h.arena.data();
  h.expect(outside_only(h, kAnyError));
  if (in.chance(2))
    glSelectBuffer(n, static_cast<GLuint*>(p));
  else
    glFeedbackBuffer(n, kTypes[in.below(6)], static_cast<GLfloat*>(p));
}

constexpr int kMaxEvalOrderForFuzz = 30;  // GL_MAX_EVAL_ORDER

// glMap1/glMap2 with orders and strides that stay inside the control point
// block (negative strides are refused before any read), and glGetMap with
// room for the largest map.
void op_map(Harness& h) {
  Input& in = h.in;
  static std::vector<GLfloat> block(kMaxEvalOrderForFuzz * kMaxEvalOrderForFuzz * 4 * 2, 0.5f);
  static std::vector<GLfloat> out(kMaxEvalOrderForFuzz * kMaxEvalOrderForFuzz * 4 + 4);
  const bool two_d = in.chance(2);
  const GLenum target = in.chance(8) ? in.any_enum()
                                     : GLenum((two_d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4) + in.below(9));
  const GLint uorder = GLint(in.below(33)) - 1, vorder = GLint(in.below(33)) - 1;
  const GLint vstride = GLint(in.below(10)) - 1, ustride = GLint(in.below(two_d ? 160 : 10)) - 1;
  const int64_t last = int64_t(std::max(uorder - 1, 0)) * std::max(ustride, 0) +
                       int64_t(std::max(vorder - 1, 0)) * std::max(vstride, 0) + 4;
  h.expect(outside_only(h, kAnyError));
  if (in.chance(4)) {
    glGetMapfv(target, GLenum(GL_COEFF + in.below(4)), out.data());
  } else if (last <= int64_t(block.size())) {
    const float u1 = in.any_float(), u2 = in.any_float();
    if (two_d)
      glMap2f(target, u1, u2, ustride, uorder, in.any_float(), in.any_float(), vstride, vorder,
              block.data());
    else
      glMap1f(target, u1, u2, ustride, uorder, block.data());
  }
}

void op_buffer_data(Harness& h) {
  Input& in = h.in;
  static const GLenum kUsages[] = {GL_STATIC_DRAW, GL_DYNAMIC_DRAW, GL_STREAM_READ, 0x1234};
  const GLenum target = buffer_target(in);
  const GLsizeiptr size = buffer_extent(in);
  const GLenum usage = kUsages[in.below(4)];
  const void* data = in.chance(2) ? h.arena.data() : nullptr;
  h.expect(outside_only(h, kAnyError));
  glBufferData(target, size, data, usage);
}

void op_buffer_sub_data(Harness& h) {
  Input& in = h.in;
  const GLenum target = buffer_target(in);
  const GLintptr offset = buffer_extent(in);
  const GLsizeiptr size = buffer_extent(in);
  h.expect(outside_only(h, kAnyError));
  glBufferSubData(target, offset, size, h.arena.data());
}

void op_get_buffer_sub_data(Harness& h) {
  Input& in = h.in;
  const GLenum target = buffer_target(in);
  const GLintptr offset = buffer_extent(in);
  const GLsizeiptr size = buffer_extent(in);
  std::vector<uint8_t> out(size > 0 ? size_t(size) : 0);
  h.expect(outside_only(h, kAnyError));
  glGetBufferSubData(target, offset, size, out.data());
}

}  // namespace

std::span<const Op> array_ops() {
  static const Op kOps[] = {
      {"ArrayPointer", op_array_pointer},     {"ClientState", op_client_state},
      {"InterleavedArrays", op_interleaved},  {"DrawArrays", op_draw_arrays},
      {"ArrayElement", op_array_element},     {"DrawElements", op_draw_elements},
      {"MultiDrawArrays", op_multi_draw_arrays}, {"MultiDrawElements", op_multi_draw_elements},
      {"ReadPixels", op_read_pixels},         {"BufferData", op_buffer_data},
      {"BufferSubData", op_buffer_sub_data},  {"GetBufferSubData", op_get_buffer_sub_data},
      {"Bitmap", op_bitmap},                  {"PolygonStipple", op_polygon_stipple},
      {"GenDeleteNames", op_gen_delete_names},
      {"SelectFeedbackBuffer", op_select_feedback_buffer},
      {"Map", op_map},
      {"GetPolygonStipple", op_get_polygon_stipple},
      {"DrawPixels", op_draw_pixels},
      {"PixelMap", op_pixel_map},
      {"TexImage", op_tex_image},
      {"TexImage3D", op_tex_image_3d},
      {"TextureUnit", op_texture_unit},
  };
  return kOps;
}

}  // namespace fuzz
