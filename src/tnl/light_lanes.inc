// The entry point of a many-lane lighting kernel: its vertices' positions,
// normals and colours gathered into lanes, the products, light_lanes
// (light_kernel.inc), and the lit colours stored, clamped, into each vertex.
// Included by lighting.cpp after light_kernel.inc in the namespace of each
// lane type wider than one, with Lane, kLaneCount, set_lanes,
// clamp01_nan_to_one, store_rows and FGL_LANE_ATTR defined. No include guard.

// Lane j: component k of item j (built in registers: lanes stored one by
// one and loaded as a vector would wait for the stores).
template <size_t N, size_t... J>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane gather(const std::array<float, N>* items, size_t k,
                                            std::index_sequence<J...>) {
  return set_lanes(items[J][k]...);
}

template <size_t N>
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane gather(const std::array<float, N>* items, size_t k) {
  return gather(items, k, std::make_index_sequence<kLaneCount>{});
}

// clamp_vertex_color lane by lane: min(x, 1) then max(x, 0) with the
// vector's minps/maxps operand order, so a NaN becomes 1.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 clamp_colors(const V4& v) {
  V4 c;
  for (size_t k = 0; k < 4; ++k) c[k] = clamp01_nan_to_one(v[k]);
  return c;
}

// Lane j's colour of `v`, clamped, to the four floats at `member` of out[j].
template <class Member>
FGL_LANE_ATTR FGL_ALWAYS_INLINE void store_clamped(const V4& v, ClipVertex* out, Member&& member) {
  float* rows[kLaneCount];
  for (size_t j = 0; j < kLaneCount; ++j) rows[j] = member(out[j]);
  store_rows(clamp_colors(v), rows);
}

// The products of the lanes' vertices: the uniform ones in every lane, or
// those of the material with each vertex's colour.
FGL_LANE_ATTR FGL_ALWAYS_INLINE void lane_products(const LightingSetup& s,
                                                   const MaterialProducts* uniform,
                                                   const Material& material, const Vec4* colors,
                                                   Products& out) {
  if (!uniform) {
    V4 color;
    for (size_t k = 0; k < 4; ++k) color[k] = gather(colors, k);
    compute_products(s, material, color, out);
    return;
  }
  for (int face = 0; face < (s.two_side ? 2 : 1); ++face) {
    const MaterialProducts::Face& f = uniform->face[face];
    Products::Face& l = out.face[face];
    l.scene = splat(f.scene);
    l.shininess = f.shininess;
    for (int li = 0; li < s.num_lights; ++li) {
      l.ambient[li] = splat(f.ambient[li]);
      l.diffuse[li] = splat(f.diffuse[li]);
      l.specular[li] = splat(f.specular[li]);
    }
  }
}

// A LightVerticesFn (lighting.h), fused (the lanes need FMA anyway).
template <unsigned kFlags>
FGL_LANE_ATTR void light_vertices(const LightingSetup& s, const Vec4* positions,
                                  const Vec3* normals, const MaterialProducts* uniform,
                                  const Material& material, const Vec4* colors, ClipVertex* out) {
  V4 p;
  V3 n;
  for (size_t k = 0; k < 4; ++k) p[k] = gather(positions, k);
  for (size_t k = 0; k < 3; ++k) n[k] = gather(normals, k);
  Products m;
  lane_products(s, uniform, material, colors, m);
  V4 front0, front1, back0, back1;
  light_lanes<true, kFlags>(s, p, n, m, front0, front1, back0, back1);
  store_clamped(front0, out, [](ClipVertex& v) { return v.win.color.data(); });
  store_clamped(front1, out, [](ClipVertex& v) { return v.win.spec.data(); });
  if constexpr ((kFlags & kTwoSide) != 0) {
    store_clamped(back0, out, [](ClipVertex& v) { return v.back_color.data(); });
    store_clamped(back1, out, [](ClipVertex& v) { return v.back_spec.data(); });
  }
}
