// The GL context: state grouped as glPushAttrib groups it, plus what is
// derived from it at validate time. api/ sets state through the context;
// tnl/ and raster/ read it.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "raster/framebuffer.h"
#include "raster/rasterizer.h"
#include "state/matrix.h"
#include "state/texture.h"

namespace fgl {

namespace lists {
struct ListState;
}
class SharedState;

using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

// A texture coordinate per unit (the rasterizer's TexCoordSet), each
// (0, 0, 0, 1) at first.
using TexCoords = raster::TexCoordSet;
inline TexCoords initial_texcoords() {
  TexCoords t;
  t.fill({0.0f, 0.0f, 0.0f, 1.0f});
  return t;
}

// GL_CURRENT_BIT
struct CurrentState {
  Vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  Vec3 normal{0.0f, 0.0f, 1.0f};
  TexCoords texcoord = initial_texcoords();  // glMultiTexCoord, per unit
  Vec4 secondary_color{0.0f, 0.0f, 0.0f, 1.0f};  // GL 1.4 glSecondaryColor (alpha unused)
  float fog_coord = 0.0f;                        // GL 1.4 glFogCoord
  // Mesa keeps the edge flag as a float attribute (glEdgeFlag(b) stores
  // (float)b) and glGet(GL_EDGE_FLAG) compares it with 1.0: glEdgeFlag(7)
  // reads back false.
  float edge_flag = 1.0f;
  // The raster position (GL 1.x 2.13): window x, y (y up), z, and clip w.
  Vec4 raster_pos{0.0f, 0.0f, 0.0f, 1.0f};
  bool raster_pos_valid = true;
  Vec4 raster_color{1.0f, 1.0f, 1.0f, 1.0f};
  Vec4 raster_secondary_color{0.0f, 0.0f, 0.0f, 1.0f};
  float raster_distance = 0.0f;
  TexCoords raster_texcoord = initial_texcoords();
};

// Mesa's glBitmap cache (st_cb_bitmap.c): consecutive bitmaps of one colour
// and depth collect in a 512x32 mask that is drawn as one quad only when
// something next draws, clears, reads or presents. It is drawn with the
// fragment state the state tracker last validated, which is the state of
// the last glBitmap that joined it. Overlapping bitmaps cover a pixel once.
struct BitmapCache {
  static constexpr int kWidth = 512, kHeight = 32;
  bool empty = true;
  int x = 0, y = 0;  // window position (y up) of the mask's first pixel
  float z = 0.0f;
  Vec4 color{};
  raster::RasterKey key;
  raster::DrawTarget target;
  std::array<uint8_t, size_t(kWidth) * kHeight> mask{};  // row-major, bottom row first
};

// Mesa's immediate-mode vertex store (src/mesa/vbo/vbo_exec_*.c), modelled
// because its flush points are visible in llvmpipe's output: every flush is
// a separate draw, and whether a draw needs the draw pipeline decides how
// quads split and whether the float cull stage runs. tnl/assembly.cpp owns
// the rules; see there.
struct VboState {
  // The vertex format: floats per attribute, 0 when absent (vtx.attr[].size).
  int position_size = 0;
  int color_size = 0;
  int color_active_size = 0;  // vtx.attr[].active_size: may lag behind size
  int normal_size = 0;
  std::array<int, kMaxTextureUnits> texcoord_size{};
  int edge_flag_size = 0;
  int secondary_color_size = 0;
  int fog_coord_size = 0;
  int vertex_size() const {
    int size = position_size + color_size + normal_size + edge_flag_size + secondary_color_size +
               fog_coord_size;
    for (int t : texcoord_size) size += t;
    return size;
  }

  size_t buffer_used = 0;  // bytes of the 512 KiB buffer taken by earlier flushes
  size_t vert_count = 0;   // vertices stored since the last flush
  size_t max_vert = 0;     // the vertex that makes the buffer wrap
  int prim_count = 0;      // primitives stored since the last flush (max 64)
  bool stored = false;     // NeedFlush & FLUSH_STORED_VERTICES
  // NeedFlush & FLUSH_UPDATE_CURRENT: an attribute was given since the last
  // flush. Mesa flushing only that (FLUSH_CURRENT) keeps the vertex format
  // and leaves NeedFlush = ~FLUSH_UPDATE_CURRENT, so `stored` is set then.
  bool update_current = false;
  // Mesa's vertex template, where it differs from the current value: a
  // display list's copy to current writes the current value of an attribute
  // the immediate-mode format holds but leaves the template, which later
  // vertices take and the next vbo_exec_copy_to_current makes current
  // again. Bit i of `stale` for tnl::VboAttrib i.
  uint32_t stale = 0;
  std::array<Vec4, 6 + kMaxTextureUnits> template_value{};  // tnl::VboAttrib order
};

// Depths as Mesa reports them (main/config.h MAX_*_STACK_DEPTH).
constexpr int kMaxModelviewStackDepth = 32;
constexpr int kMaxProjectionStackDepth = 32;
constexpr int kMaxTextureStackDepth = 10;
constexpr int kMaxViewportDim = 16384;  // llvmpipe's MaxViewportWidth/Height
// Line widths and point sizes llvmpipe rasterizes (PIPE_CAPF_*: aliased and
// smooth alike), and their granularity.
constexpr float kMinLineWidth = 1.0f, kMaxLineWidth = 255.0f;
constexpr float kMinPointSize = 1.0f, kMaxPointSize = 255.0f;
constexpr float kSizeGranularity = 0.1f;

struct MatrixStack {
  std::vector<TrackedMatrix> entries;  // entries.back() is the top
  int max_depth = 0;
  explicit MatrixStack(int depth) : entries(1), max_depth(depth) {}
  TrackedMatrix& top() { return entries.back(); }
  const TrackedMatrix& top() const { return entries.back(); }
};

// N stacks of `depth` (MatrixStack has no default depth).
template <size_t N>
std::array<MatrixStack, N> matrix_stacks(int depth) {
  return [depth]<size_t... I>(std::index_sequence<I...>) {
    return std::array<MatrixStack, N>{((void)I, MatrixStack{depth})...};
  }(std::make_index_sequence<N>{});
}

// GL_TRANSFORM_BIT
constexpr int kMaxClipPlanes = 8;  // llvmpipe's MaxClipPlanes (GLSL >= 1.30)

struct TransformState {
  GLenum matrix_mode = GL_MODELVIEW;
  bool normalize = false;
  bool rescale_normal = false;
  // glClipPlane equations in eye space (EyeUserPlane) and their enables.
  std::array<Vec4, kMaxClipPlanes> clip_plane{};
  std::array<bool, kMaxClipPlanes> clip_plane_enabled{};
};

// GL_VIEWPORT_BIT
struct ViewportState {
  int x = 0, y = 0, width = 0, height = 0;
  float near_val = 0.0f, far_val = 1.0f;  // float, as Mesa's gl_viewport_attrib
  bool initialized = false;  // set to the drawable's size at first MakeCurrent
};

// GL_DEPTH_BUFFER_BIT
struct DepthState {
  bool test = false;
  GLenum func = GL_LESS;
  bool write_mask = true;
  double clear = 1.0;
};

// GL_COLOR_BUFFER_BIT
struct ColorBufferState {
  Vec4 clear{0.0f, 0.0f, 0.0f, 0.0f};
  std::array<bool, 4> write_mask{true, true, true, true};
  bool dither = true;
  bool alpha_test = false;
  GLenum alpha_func = GL_ALWAYS;
  // As given: glGet reports it clamped (Mesa's CLAMP, NaN to 0), llvmpipe
  // clamps it its own way (NaN to 1).
  float alpha_ref = 0.0f;
  bool logic_op = false;  // GL_COLOR_LOGIC_OP
  GLenum logic_op_mode = GL_COPY;
  bool blend = false;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_equation_rgb = GL_FUNC_ADD, blend_equation_alpha = GL_FUNC_ADD;
  Vec4 blend_color{0.0f, 0.0f, 0.0f, 0.0f};  // clamped: the buffers are fixed point
  // glDrawBuffer as given (GL_BACK stays GL_BACK on a single-buffered
  // drawable, where it names the front buffer). A double-buffered drawable's
  // window system sets GL_BACK at its first bind.
  GLenum draw_buffer = GL_FRONT;
  // The colour bytes a fragment or clear may write: the write mask, or
  // nothing with glDrawBuffer(GL_NONE).
  uint32_t color_write_bits() const {
    uint32_t bits = 0;
    for (int c = 0; c < 4; ++c)
      if (write_mask[size_t(c)]) bits |= 0xffu << (8 * c);
    return draw_buffer == GL_NONE ? 0u : bits;
  }
};

// GL_ACCUM_BUFFER_BIT: glClearAccum's value, clamped to [-1, 1] as Mesa
// stores it (accum.c).
struct AccumState {
  Vec4 clear{0.0f, 0.0f, 0.0f, 0.0f};
};

// GL_POLYGON_STIPPLE_BIT: row i is window row y with y % 32 == i, bit 31
// the pixel with x % 32 == 0 (Mesa's PolygonStipple); all set at first.
struct PolygonStippleState {
  std::array<uint32_t, 32> rows;
  PolygonStippleState() { rows.fill(0xffffffffu); }
};

// GL_FOG_BIT (Mesa's gl_fog_attrib).
struct FogState {
  bool enabled = false;
  GLenum mode = GL_EXP;
  float density = 1.0f, start = 0.0f, end = 1.0f, index = 0.0f;
  Vec4 color{0.0f, 0.0f, 0.0f, 0.0f};            // clamped to [0, 1]
  Vec4 color_unclamped{0.0f, 0.0f, 0.0f, 0.0f};  // as given
  GLenum coordinate_source = GL_FRAGMENT_DEPTH;
  GLenum distance_mode = GL_EYE_PLANE_ABSOLUTE_NV;  // NV_fog_distance
  // GL_COLOR_SUM: add the secondary colour (Mesa's Fog.ColorSumEnabled;
  // glPopAttrib leaves it alone, as Mesa's attrib.c saves it nowhere).
  bool color_sum = false;
};

// GL_PIXEL_MODE_BIT: the read buffer, glPixelZoom and glPixelTransfer
// (Mesa's gl_pixel_attrib; the pixel maps are PixelMaps, in no group).
struct PixelModeState {
  GLenum read_buffer = GL_FRONT;
  float zoom_x = 1.0f, zoom_y = 1.0f;
  std::array<float, 4> scale{1.0f, 1.0f, 1.0f, 1.0f};  // GL_RED_SCALE .. GL_ALPHA_SCALE
  std::array<float, 4> bias{0.0f, 0.0f, 0.0f, 0.0f};   // GL_RED_BIAS .. GL_ALPHA_BIAS
  float depth_scale = 1.0f, depth_bias = 0.0f;
  bool map_color = false, map_stencil = false;
  int index_shift = 0, index_offset = 0;
  // The colour scale and bias stage is on (get_color_fp_variant's
  // key.scaleAndBias).
  bool scale_bias() const {
    return scale != std::array<float, 4>{1.0f, 1.0f, 1.0f, 1.0f} ||
           bias != std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f};
  }
};

// glPixelMap's ten tables (Mesa's gl_pixelmaps), indexed by map name minus
// GL_PIXEL_MAP_I_TO_I. Each starts as one entry of 0. No attribute group
// holds them: glPushAttrib leaves them alone.
constexpr int kMaxPixelMapTable = 256;  // MAX_PIXEL_MAP_TABLE
constexpr int kPixelMaps = 10;          // GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A
struct PixelMap {
  int size = 1;
  // S_TO_S entries are rounded (roundf), I_TO_I ones kept as given, the
  // colour ones clamped to [0, 1] (store_pixelmap).
  std::array<float, kMaxPixelMapTable> values{};
};
struct PixelMaps {
  std::array<PixelMap, kPixelMaps> map;
  // The table of a map name, nullptr for a name that is none.
  const PixelMap* find(GLenum name) const {
    const unsigned i = name - GL_PIXEL_MAP_I_TO_I;
    return i < unsigned(kPixelMaps) ? &map[i] : nullptr;
  }
  PixelMap* find(GLenum name) {
    return const_cast<PixelMap*>(static_cast<const PixelMaps*>(this)->find(name));
  }
  // Entry `index` of a power-of-two table, wrapping as Mesa's lookups mask it.
  float lookup(GLenum name, uint32_t index) const {
    const PixelMap& m = *find(name);
    return m.values[index & uint32_t(m.size - 1)];
  }
};

// GL_STENCIL_BUFFER_BIT (only the clear value so far)
// One face's stencil state; [0] front, [1] back (glStencil*Separate).
struct StencilFace {
  GLenum func = GL_ALWAYS;
  GLint ref = 0;  // as given; clamped to the buffer's range when used
  GLuint value_mask = 0xff, write_mask = 0xff;  // _mesa_init_stencil
  GLenum fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
  bool operator==(const StencilFace&) const = default;
};

struct StencilState {
  int clear = 0;
  bool test = false;
  std::array<StencilFace, 2> face;
};

// GL_SCISSOR_BIT (window coordinates, y up)
struct ScissorState {
  bool test = false;
  int x = 0, y = 0, width = 0, height = 0;
};

// GL_POLYGON_BIT
struct PolygonState {
  bool cull = false;
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  bool offset_fill = false, offset_line = false, offset_point = false;
  float offset_factor = 0.0f, offset_units = 0.0f;
  GLenum front_mode = GL_FILL, back_mode = GL_FILL;  // glPolygonMode
  bool stipple = false;  // GL_POLYGON_STIPPLE (the pattern is its own group)
  bool unfilled() const { return front_mode != GL_FILL || back_mode != GL_FILL; }
};

// One light source (Mesa's gl_light_uniforms + gl_light). Position and spot
// direction are stored in eye coordinates, transformed when glLight is
// called, as the spec says.
struct LightSource {
  Vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 eye_position{0.0f, 0.0f, 1.0f, 0.0f};
  Vec3 spot_direction{0.0f, 0.0f, -1.0f};
  float spot_exponent = 0.0f;
  float spot_cutoff = 180.0f;
  float cos_cutoff = 0.0f;  // _CosCutoff: cosf(cutoff), never below 0
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;
  bool enabled = false;
};
constexpr int kMaxLights = 8;

// Material attributes indexed as Mesa's MAT_ATTRIB_*: front and back
// interleaved, so bit (1 << index) names one attribute of one face.
enum MaterialAttrib {
  kMatFrontAmbient, kMatBackAmbient, kMatFrontDiffuse, kMatBackDiffuse,
  kMatFrontSpecular, kMatBackSpecular, kMatFrontEmission, kMatBackEmission,
  kMatFrontShininess, kMatBackShininess, kMatFrontIndexes, kMatBackIndexes,
  kNumMaterialAttribs
};
using Material = std::array<Vec4, kNumMaterialAttribs>;
Material default_material();

// GL_LIGHTING_BIT
struct LightingState {
  GLenum shade_model = GL_SMOOTH;
  bool lighting = false;
  std::array<LightSource, kMaxLights> lights;
  Vec4 model_ambient{0.2f, 0.2f, 0.2f, 1.0f};
  bool local_viewer = false;
  bool two_side = false;
  GLenum color_control = GL_SINGLE_COLOR;
  Material material = default_material();
  bool color_material = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  uint32_t color_material_bits = (1u << kMatFrontAmbient) | (1u << kMatBackAmbient) |
                                 (1u << kMatFrontDiffuse) | (1u << kMatBackDiffuse);
  uint64_t material_serial = 0;  // bumped on every material change
  LightingState();
};

// GL_LINE_BIT and GL_POINT_BIT: the sizes only, until lines and points are
// drawn (README, "Not yet").
struct LineState {
  float width = 1.0f;
  bool stipple = false;  // GL_LINE_STIPPLE
  int stipple_factor = 1;  // glLineStipple, clamped to [1, 256]
  uint16_t stipple_pattern = 0xffff;
  // st_atom_rasterizer.c: an all-ones pattern is no stipple.
  bool stippled() const { return stipple && stipple_pattern != 0xffff; }
};
struct PointState {
  float size = 1.0f;
  // glPointParameter (GL 1.4). The maximum starts at Mesa's
  // MAX2(MaxPointSize, MaxPointSizeAA); the fade threshold is only state,
  // as in Mesa's gallium drivers.
  float min_size = 0.0f, max_size = 255.0f, fade_threshold = 1.0f;
  Vec3 attenuation{1.0f, 0.0f, 0.0f};  // GL_POINT_DISTANCE_ATTENUATION
  bool attenuated() const {
    return attenuation[0] != 1.0f || attenuation[1] != 0.0f || attenuation[2] != 0.0f;
  }
};

// Evaluators (GL 1.x 5.1). The nine targets of each dimension, in enum
// order from GL_MAP1_COLOR_4 (and GL_MAP2_COLOR_4), with their sizes.
constexpr int kEvalTargets = 9;
constexpr int kMaxEvalOrder = 30;  // MAX_EVAL_ORDER
constexpr int kEvalComponents[kEvalTargets] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
enum EvalTarget {
  kEvalColor4, kEvalIndex, kEvalNormal, kEvalTexture1, kEvalTexture2, kEvalTexture3,
  kEvalTexture4, kEvalVertex3, kEvalVertex4
};
// A map's control points, packed (Mesa's _mesa_copy_map_points), and its
// domain with the reciprocal extent the evaluation scales by.
struct EvalMap {
  int uorder = 1, vorder = 1;  // vorder is 1 for the curves
  float u1 = 0.0f, u2 = 1.0f, du = 0.0f;
  float v1 = 0.0f, v2 = 1.0f, dv = 0.0f;
  std::vector<float> points;
};
struct EvalMaps {
  std::array<EvalMap, kEvalTargets> map1, map2;
  EvalMaps();  // the initial points of each target (_mesa_init_eval)
};
// GL_EVAL_BIT: the enables, GL_AUTO_NORMAL and the grids (not the maps).
struct EvalState {
  std::array<bool, kEvalTargets> map1{}, map2{};
  bool auto_normal = false;
  int grid1_un = 1;
  float grid1_u1 = 0.0f, grid1_u2 = 1.0f, grid1_du = 1.0f;
  int grid2_un = 1, grid2_vn = 1;
  float grid2_u1 = 0.0f, grid2_u2 = 1.0f, grid2_du = 1.0f;
  float grid2_v1 = 0.0f, grid2_v2 = 1.0f, grid2_dv = 1.0f;
};

// glRenderMode's selection and feedback (GL 1.x 5.2, 5.3; Mesa's
// feedback.c). Neither is pushed by glPushAttrib.
constexpr int kMaxNameStackDepth = 64;  // MAX_NAME_STACK_DEPTH
struct SelectionState {
  GLuint* buffer = nullptr;
  GLsizei size = 0;
  size_t count = 0;  // values written or, past size, that would have been
  GLint hits = 0;
  std::array<GLuint, kMaxNameStackDepth> names{};
  int depth = 0;
  bool hit = false;
  float min_z = 1.0f, max_z = 0.0f;  // window z of the hit primitives' vertices
};
struct FeedbackState {
  GLfloat* buffer = nullptr;
  GLsizei size = 0;
  GLenum type = GL_2D;
  size_t count = 0;
  // The next line starts a polygon outline (GL_LINE_RESET_TOKEN instead
  // of GL_LINE_TOKEN); the unfilled stage's reset_stipple_counter sets it.
  bool line_reset = false;
};

// GL 1.5 occlusion queries (Mesa's queryobj.c): the objects by name, and
// the count of the one GL_SAMPLES_PASSED query that may be active.
struct QueryObject {
  bool ever_bound = false;  // glIsQuery is false for a name glBeginQuery never used
  uint64_t result = 0;
};
struct QueryState {
  std::map<GLuint, QueryObject> objects;
  GLuint max_name = 0;  // glGenQueries hands out names above the highest used
  GLuint active = 0;    // the query counting, 0 for none
  // Written by the fragment kernels through DrawTarget, which the draw
  // paths build from a const Context.
  mutable uint64_t samples_passed = 0;
  uint64_t* samples_passed_counter() const { return active ? &samples_passed : nullptr; }
};

// GL_HINT_BIT
struct HintState {
  GLenum perspective_correction = GL_DONT_CARE;
  GLenum point_smooth = GL_DONT_CARE;
  GLenum line_smooth = GL_DONT_CARE;
  GLenum polygon_smooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE;
};

// glPixelStore, one set for packing (glReadPixels) and one for unpacking.
// Booleans are kept as ints so one table (PixelStoreParam) covers all.
struct PixelStoreState {
  int alignment = 4;
  int row_length = 0;
  int skip_rows = 0;
  int skip_pixels = 0;
  int image_height = 0;  // GL 1.2's 3D images: stored and answered only
  int skip_images = 0;
  int swap_bytes = 0;
  int lsb_first = 0;
};

// The one table of glPixelStore names (also answered by glGet).
struct PixelStoreParam {
  GLenum pname;
  bool pack;  // GL_PACK_* (else GL_UNPACK_*)
  int PixelStoreState::*field;
  bool is_boolean;
};
inline constexpr PixelStoreParam kPixelStoreParams[] = {
    {GL_PACK_SWAP_BYTES, true, &PixelStoreState::swap_bytes, true},
    {GL_PACK_LSB_FIRST, true, &PixelStoreState::lsb_first, true},
    {GL_PACK_ROW_LENGTH, true, &PixelStoreState::row_length, false},
    {GL_PACK_SKIP_ROWS, true, &PixelStoreState::skip_rows, false},
    {GL_PACK_SKIP_PIXELS, true, &PixelStoreState::skip_pixels, false},
    {GL_PACK_ALIGNMENT, true, &PixelStoreState::alignment, false},
    {GL_PACK_IMAGE_HEIGHT, true, &PixelStoreState::image_height, false},
    {GL_PACK_SKIP_IMAGES, true, &PixelStoreState::skip_images, false},
    {GL_UNPACK_SWAP_BYTES, false, &PixelStoreState::swap_bytes, true},
    {GL_UNPACK_LSB_FIRST, false, &PixelStoreState::lsb_first, true},
    {GL_UNPACK_ROW_LENGTH, false, &PixelStoreState::row_length, false},
    {GL_UNPACK_SKIP_ROWS, false, &PixelStoreState::skip_rows, false},
    {GL_UNPACK_SKIP_PIXELS, false, &PixelStoreState::skip_pixels, false},
    {GL_UNPACK_ALIGNMENT, false, &PixelStoreState::alignment, false},
    {GL_UNPACK_IMAGE_HEIGHT, false, &PixelStoreState::image_height, false},
    {GL_UNPACK_SKIP_IMAGES, false, &PixelStoreState::skip_images, false},
};

// One client vertex array (glVertexPointer and friends).
// A buffer object (GL 1.5 2.9): the data store arrays and element indices
// can be read from.
struct BufferObject {
  std::vector<uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
};

// What a read past the end of a buffer object yields (the draw module's
// bounds-checked fetch gives zeros); large enough for any one element.
extern const uint8_t kZeroElement[64];

struct ClientArray {
  bool enabled = false;
  int size = 4;
  GLenum type = GL_FLOAT;
  int stride = 0;  // as given; 0 means tightly packed
  const void* pointer = nullptr;  // an offset into `buffer` when there is one
  // The GL_ARRAY_BUFFER bound when the pointer was given, kept alive even if
  // it is deleted later (so a stale binding never reads freed memory).
  std::shared_ptr<BufferObject> buffer = nullptr;
  GLuint buffer_name = 0;

  // Enabled and with somewhere to read from: a client pointer, or a buffer
  // object, where a null pointer is offset 0. An enabled array with a null
  // client pointer is ignored (Mesa would read address 0).
  bool active() const { return enabled && (pointer || buffer); }

  // The first byte of element `index`, components `component_bytes` wide;
  // inside a buffer object, zeros when the element runs past its end.
  const uint8_t* element_ptr(size_t index, int component_bytes) const {
    const size_t step = stride ? size_t(stride) : size_t(component_bytes) * size_t(size);
    if (!buffer) return static_cast<const uint8_t*>(pointer) + index * step;
    const size_t offset = reinterpret_cast<uintptr_t>(pointer) + index * step;
    const size_t bytes = size_t(component_bytes) * size_t(size);
    if (offset > buffer->data.size() || buffer->data.size() - offset < bytes) return kZeroElement;
    return buffer->data.data() + offset;
  }
};

// GL_CLIENT_VERTEX_ARRAY_BIT
struct ClientArrayState {
  ClientArray vertex, normal{false, 3}, color, edge_flag{false, 1, GL_UNSIGNED_BYTE},
      index{false, 1}, secondary_color{false, 3}, fog_coord{false, 1};
  std::array<ClientArray, kMaxTextureUnits> texcoord;  // per unit
  // glClientActiveTexture: the unit glTexCoordPointer and
  // GL_TEXTURE_COORD_ARRAY address (part of this group, GL 1.3 table 6.8).
  int client_active_texture = 0;
  GLuint array_buffer = 0, element_array_buffer = 0;  // the buffer bindings
};

// Vertices collected between glBegin and glEnd, structure of arrays.
// Materials are per vertex too (glMaterial is legal inside glBegin/glEnd),
// kept as snapshots that vertices index.
struct VertexBatch {
  std::vector<Vec4> position;  // object coordinates
  std::vector<Vec4> color;
  std::vector<Vec3> normal;
  // Immediate mode stores these three (secondary_color, fog_coord, edge)
  // only while they are in the vertex format, as Mesa's vbo does: each then
  // holds its attribute for the first vertices only (all of them while in
  // the format; fog_coord_at gives the current value past its end), and a
  // draw reads edge and secondary_color only when they vary.
  std::vector<Vec4> secondary_color;
  std::vector<float> fog_coord;
  // Texture coordinates per unit, kept only for the units of
  // Context::texcoord_units (feedback's unit 0, enabled units); empty
  // otherwise, and the current one is used.
  std::array<std::vector<Vec4>, kMaxTextureUnits> texcoord;
  std::vector<uint32_t> material_index;
  // The vertex's edge flag as the draw module sees it (drawn_edge). Used by
  // glPolygonMode.
  std::vector<uint8_t> edge;
  // The float attribute equal to 1: glEdgeFlag(7) hides the edge.
  static bool drawn_edge(float flag) { return flag == 1.0f; }
  // The edge flag is a per-vertex attribute of this draw (st_update_edgeflags:
  // in the vbo format, or an enabled array); otherwise every vertex's edge
  // is drawn, and a current edge flag of 0 culls the unfilled faces.
  bool edge_varying = false;
  // The secondary colour is a per-vertex attribute of this draw (in the vbo
  // format, or an enabled array); otherwise the current one is a constant.
  bool secondary_color_varying = false;
  std::vector<Material> materials;
  uint64_t material_serial = ~uint64_t(0);  // of materials.back()
  bool varying_shininess = false;           // glMaterial(GL_SHININESS) inside glBegin/glEnd
  // An indexed array draw's element list into the vertices above (each
  // index fetched once); empty for every other draw.
  std::vector<uint32_t> elements;

  void clear() {
    elements.clear();
    position.clear();
    color.clear();
    normal.clear();
    secondary_color.clear();
    fog_coord.clear();
    for (std::vector<Vec4>& t : texcoord) t.clear();
    edge.clear();
    edge_varying = false;
    secondary_color_varying = false;
    material_index.clear();
    materials.clear();
    material_serial = ~uint64_t(0);
    varying_shininess = false;
  }
  // Keeps vertex 0 when `keep_first`, then the vertices from `from` on, and
  // drops the others (material snapshots stay until clear()). In place, so
  // the capacity stays for the vertices that follow a wrapped buffer.
  void keep_vertices(bool keep_first, size_t from) {
    const size_t start = keep_first ? 1 : 0;  // from >= start
    auto keep = [&](auto& v) {
      // Empty for texture units whose coordinates are not kept; shorter than
      // the batch for attributes that left the vertex format.
      if (v.size() <= from) return v.resize(std::min(v.size(), start));
      std::copy(v.begin() + ptrdiff_t(from), v.end(), v.begin() + ptrdiff_t(start));
      v.resize(start + v.size() - from);
    };
    keep(position);
    keep(color);
    keep(normal);
    keep(secondary_color);
    keep(fog_coord);
    for (std::vector<Vec4>& t : texcoord) keep(t);
    keep(edge);
    keep(material_index);
  }
  size_t size() const { return position.size(); }
  float fog_coord_at(size_t i, float current) const {
    return i < fog_coord.size() ? fog_coord[i] : current;
  }
};

// Derived at validate time from the state above.
struct DerivedState {
  Mat4 mvp;
  // The enabled user clip planes in clip space (_ClipUserPlane: the eye
  // plane times the projection's inverse), bit i for GL_CLIP_PLANEi.
  uint32_t user_clip_mask = 0;
  std::array<Vec4, kMaxClipPlanes> user_clip_plane{};
  // Viewport transform in the framebuffer's y-down orientation
  // (st_atom_viewport.c flips y for window-system framebuffers).
  float scale[3];
  float translate[3];
  bool fused_mul_add = false;
  // Bit u: unit u's texture matrix is not the identity (Mesa's
  // _TexMatEnabled: the fixed-function vertex program transforms the unit's
  // texture coordinates).
  uint32_t texture_matrix = 0;
};

struct Context {
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Display lists being compiled and called (lists/display_list.h).
  std::unique_ptr<lists::ListState> lists;
  // The display lists and buffer objects of the context's share group
  // (state/shared.h): its own unless made sharing another's.
  std::shared_ptr<SharedState> shared;
  // glPushAttrib / glPushClientAttrib (state/attrib_stack.h).
  std::vector<std::shared_ptr<const struct AttribSnapshot>> attrib_stack;
  std::vector<std::shared_ptr<const struct ClientAttribSnapshot>> client_attrib_stack;

  // Errors: the first one sticks until glGetError reads it.
  GLenum error = GL_NO_ERROR;
  void record_error(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }

  // glBegin/glEnd. `batch` holds the pending (merged, not yet drawn)
  // primitive in its first `pending_count` vertices, then the vertices of the
  // glBegin in progress (tnl/assembly.h).
  bool inside_begin_end = false;
  GLenum begin_mode = 0;
  VertexBatch batch;
  GLenum pending_mode = 0;
  size_t pending_count = 0;

  CurrentState current;
  VboState vbo;
  TransformState transform;
  MatrixStack modelview{kMaxModelviewStackDepth};
  MatrixStack projection{kMaxProjectionStackDepth};
  // glMatrixMode(GL_TEXTURE): one stack per unit, the active unit's.
  std::array<MatrixStack, kMaxTextureUnits> texture_matrix =
      matrix_stacks<kMaxTextureUnits>(kMaxTextureStackDepth);
  ViewportState viewport;
  DepthState depth;
  ColorBufferState color_buffer;
  StencilState stencil;
  AccumState accum;
  ScissorState scissor;
  PolygonState polygon;
  LightingState lighting;
  HintState hint;
  LineState line;
  PointState point;
  PixelStoreState pack;
  PixelStoreState unpack;
  PixelModeState pixel_mode;
  PixelMaps pixel_maps;
  FogState fog;
  PolygonStippleState polygon_stipple;
  QueryState queries;
  EvalState eval;
  EvalMaps eval_maps;
  TextureState texture;  // GL_TEXTURE_BIT
  // GL_PROXY_TEXTURE_1D, _2D and _3D (images without texels).
  std::array<TextureObject, 3> proxy_texture;
  // Buffers the draw paths reuse from draw to draw. They belong to the
  // context rather than to thread_local storage: programs draw from atexit
  // handlers (piglit's teardown, GLUT demos), after the thread's
  // thread_local objects have been destroyed.
  struct DrawScratch {
    std::shared_ptr<void> clip_vertices;  // std::vector<tnl::ClipVertex>, tnl/pipeline.cpp
    std::vector<raster::TexCoordSet> vertex_texcoords;  // theirs, when a draw keeps some
    std::shared_ptr<void> triangle_bin;   // raster::BinStorage, tnl/pipeline.cpp
    std::vector<int> segment_indices;     // tnl/segments.h
    std::vector<uint32_t> element_slots;  // api/arrays.cpp
  } scratch;
  GLenum render_mode = GL_RENDER;
  SelectionState selection;
  FeedbackState feedback;
  BitmapCache bitmap_cache;
  // What the draw module's stages keep between the primitives of one of
  // Mesa's draws, until llvmpipe's draw_flush at its end: the offset stage's
  // first-triangle decision (-1: none yet). tnl::flush_draw_module resets it.
  int draw_offset_decision = -1;
  // The pstipple stage binds its fragment shader at the draw's first filled
  // triangle; polygon-mode lines and points after it are stippled too.
  bool draw_stipple_bound = false;
  ClientArrayState arrays;

  // Capabilities accepted but not implemented yet (state/enables.cpp).
  std::map<GLenum, bool> pending_caps;
  std::set<GLenum> warned_caps;

  Framebuffer* draw_buffer = nullptr;  // Mesa's ctx->DrawBuffer
  // Mesa's ctx->ReadBuffer, which glReadPixels, glCopyPixels and glAccum's
  // GL_LOAD/GL_ACCUM read: the draw framebuffer unless the window system
  // binds a separate read drawable (glXMakeContextCurrent).
  Framebuffer* read_framebuffer = nullptr;
  // What glFlush/glFinish do with the finished image (winsys/).
  void (*present)(Context&) = nullptr;
  // What glViewport tells the window system: GLX re-reads its drawable's
  // size there, as Mesa's xlib driver does, because programs (glretrace)
  // resize the window after making the context current.
  void (*viewport_changed)(Context&) = nullptr;
  void* winsys = nullptr;

  // Each unit's bound texture as the kernels sample it, made by each draw
  // that textures (tnl::texture_samplers); raster keys point at them.
  mutable raster::TextureUnits texture_samplers;

  // Validation: setters that affect derived state set `dirty`.
  bool dirty = true;
  DerivedState derived;
  const DerivedState& validate();

  MatrixStack& current_matrix_stack();

  // The units whose texture coordinates vertices keep (bit u for unit u):
  // feedback reports unit 0's, an enabled unit samples with its own. Kept
  // up to date by update_texcoord_units, since every vertex reads it.
  uint32_t texcoord_units = 0;
  void update_texcoord_units() {
    uint32_t units = render_mode == GL_FEEDBACK ? 1u : 0u;
    for (int u = 0; u < kMaxTextureUnits; ++u)
      if (texture.unit[size_t(u)].enabled()) units |= 1u << u;
    texcoord_units = units;
  }
};

// The calling thread's current context (GLX and OSMesa: current per thread).
// Every GL call reads it, so it is initial-exec TLS (one fs-relative load,
// no __tls_get_addr), as Mesa's libGL does for its dispatch pointer.
extern __thread Context* t_current_context __attribute__((tls_model("initial-exec")));
inline Context* current_context() { return t_current_context; }
void set_current_context(Context* ctx);

}  // namespace fgl
