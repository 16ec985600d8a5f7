#include "tnl/arrays.h"

#include <cstring>

#include "tnl/assembly.h"

namespace fgl::tnl {

int array_type_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

namespace {

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// lp_build_unsigned_norm_to_float: x * (1/(2^n - 1)) in float. 32-bit
// channels are fetched by the C fallback instead (u_format_table.c), which
// computes in double.
float unorm_to_float(uint32_t x, int bits) {
  if (bits <= 24) return float(x) * float(1.0 / double((1ull << bits) - 1));
  return float(double(x) * (1.0 / 4294967295.0));
}

// SNORM: x / (2^(n-1) - 1), clamped at -1.
float snorm_to_float(int32_t x, int bits) {
  const float f = float(x) * float(1.0 / double((1ull << (bits - 1)) - 1));
  return f < -1.0f ? -1.0f : f;
}

float component(const uint8_t* p, GLenum type, bool normalized) {
  switch (type) {
    case GL_BYTE: return normalized ? snorm_to_float(load<int8_t>(p), 8) : float(load<int8_t>(p));
    case GL_UNSIGNED_BYTE: return normalized ? unorm_to_float(load<uint8_t>(p), 8) : float(load<uint8_t>(p));
    case GL_SHORT: return normalized ? snorm_to_float(load<int16_t>(p), 16) : float(load<int16_t>(p));
    case GL_UNSIGNED_SHORT:
      return normalized ? unorm_to_float(load<uint16_t>(p), 16) : float(load<uint16_t>(p));
    case GL_INT: return normalized ? snorm_to_float(load<int32_t>(p), 32) : float(load<int32_t>(p));
    case GL_UNSIGNED_INT:
      return normalized ? unorm_to_float(load<uint32_t>(p), 32) : float(load<uint32_t>(p));
    case GL_DOUBLE: return float(load<double>(p));
    default: return load<float>(p);
  }
}

// Reads `a.size` components of element `index`; missing ones are (0, 0, 0, 1).
Vec4 element(const ClientArray& a, uint32_t index, bool normalized) {
  const int csize = array_type_size(a.type);
  const uint8_t* p = a.element_ptr(index, csize);
  Vec4 v{0.0f, 0.0f, 0.0f, 1.0f};
  for (int c = 0; c < a.size; ++c) v[size_t(c)] = component(p + c * csize, a.type, normalized);
  return v;
}

}  // namespace

void fetch_array_vertex(Context& ctx, uint32_t index) {
  const ClientArrayState& arrays = ctx.arrays;
  VertexBatch& b = ctx.batch;
  b.position.push_back(element(arrays.vertex, index, false));
  b.color.push_back(arrays.color.active() ? element(arrays.color, index, true) : vertex_color(ctx));
  if (arrays.normal.active()) {
    const Vec4 n = element(arrays.normal, index, true);
    b.normal.push_back({n[0], n[1], n[2]});
  } else {
    b.normal.push_back(ctx.current.normal);
  }
  b.secondary_color.push_back(arrays.secondary_color.active()
                                  ? element(arrays.secondary_color, index, true)
                                  : ctx.current.secondary_color);
  b.fog_coord.push_back(arrays.fog_coord.active() ? element(arrays.fog_coord, index, false)[0]
                                                 : ctx.current.fog_coord);
  raster::for_each_unit(ctx.texcoord_units, [&](size_t u) {
    const ClientArray& a = arrays.texcoord[u];
    b.texcoord[u].push_back(a.active() ? element(a, index, false) : ctx.current.texcoord[u]);
  });
  if (arrays.edge_flag.active())
    b.edge.push_back(b.drawn_edge(float(*arrays.edge_flag.element_ptr(index, 1))));
  else
    b.edge.push_back(b.drawn_edge(ctx.current.edge_flag));
  if (b.material_serial != ctx.lighting.material_serial) {
    b.materials.push_back(ctx.lighting.material);
    b.material_serial = ctx.lighting.material_serial;
  }
  b.material_index.push_back(uint32_t(b.materials.size() - 1));
}

}  // namespace fgl::tnl
