#include "tnl/feedback.h"

#include <cstdint>

namespace fgl::tnl {

namespace {

void write_select_value(SelectionState& s, GLuint value) {
  if (s.buffer && s.count < size_t(s.size)) s.buffer[s.count] = value;
  ++s.count;
}

// (GLuint)((GLfloat)0xffffffff * z) as GCC compiles it for x86-64: the
// float is 2^32, converted through a 64-bit integer (cvttss2si) and cut to
// 32 bits, so a depth of exactly 1 gives 0, as on Mesa.
GLuint scaled_depth(float z) {
  const float f = float(0xffffffffu) * z;
  if (!(f > -9.2e18f && f < 9.2e18f)) return 0;  // NaN, huge: 0x8000000000000000
  return GLuint(uint64_t(int64_t(f)));
}

}  // namespace

void select_hit(Context& ctx, float z) {
  SelectionState& s = ctx.selection;
  s.hit = true;
  if (z < s.min_z) s.min_z = z;
  if (z > s.max_z) s.max_z = z;
}

void write_hit_record(Context& ctx) {
  SelectionState& s = ctx.selection;
  if (!s.hit) return;
  write_select_value(s, GLuint(s.depth));
  write_select_value(s, scaled_depth(s.min_z));
  write_select_value(s, scaled_depth(s.max_z));
  for (int i = 0; i < s.depth; ++i) write_select_value(s, s.names[size_t(i)]);
  s.hit = false;
  s.min_z = 1.0f;
  s.max_z = -1.0f;  // as update_hit_record leaves it
  ++s.hits;
}

void feedback_token(Context& ctx, float value) {
  FeedbackState& f = ctx.feedback;
  if (f.count < size_t(f.size)) f.buffer[f.count] = value;
  ++f.count;
}

void feedback_vertex(Context& ctx, const Vec4& window, const Vec4& color, const Vec4& texcoord) {
  const GLenum type = ctx.feedback.type;
  feedback_token(ctx, window[0]);
  feedback_token(ctx, window[1]);
  if (type != GL_2D) feedback_token(ctx, window[2]);
  if (type == GL_4D_COLOR_TEXTURE) feedback_token(ctx, window[3]);
  if (type == GL_2D || type == GL_3D) return;
  for (float c : color) feedback_token(ctx, c);
  if (type == GL_3D_COLOR) return;
  for (float t : texcoord) feedback_token(ctx, t);
}

void feedback_raster_position(Context& ctx, GLenum token) {
  const CurrentState& cur = ctx.current;
  feedback_token(ctx, float(token));
  feedback_vertex(ctx, cur.raster_pos, cur.raster_color, cur.raster_texcoord[0]);
}

}  // namespace fgl::tnl
