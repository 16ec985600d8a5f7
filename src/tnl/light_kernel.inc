// The per-vertex lighting of the fixed-function vertex program
// (ffvertex_prog.c build_lighting as prog_to_nir and gallivm run it), over
// the lane type `Lane`: float for one vertex, numerics::F8 for eight. Every
// operation is the program's, in its order; what the scalar program decides
// per vertex is a select. Included by lighting.cpp once per lane type, with
// FGL_LANE_ATTR set (numerics/lanes.h). No include guard.

using V4 = std::array<Lane, 4>;
using V3 = std::array<Lane, 3>;
using Products = ProductsT<Lane>;

FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 splat(const Vec4& v) {
  return {Lane(v[0]), Lane(v[1]), Lane(v[2]), Lane(v[3])};
}

FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 scale4(const V4& v, Lane s) {
  return {v[0] * s, v[1] * s, v[2] * s, v[3] * s};
}

// fdot3 summed from the last component (numerics::dot3_reversed).
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane dot3(const V4& a, const V4& b) {
  return (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0];
}

// RSQ: 1/sqrt(|x|), two roundings (numerics::rsq).
FGL_LANE_ATTR FGL_ALWAYS_INLINE Lane rsq_lanes(Lane x) {
  return Lane(1.0f) / lane_sqrt(lane_abs(x));
}

// emit_normalize_vec3: DP3, RSQ, MUL (all four components).
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 normalize_vec3(const V4& v) {
  return scale4(v, rsq_lanes(dot3(v, v)));
}

// a * b + c per component, unfused (MAD is split).
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 mad(Lane a, const V4& b, const V4& c) {
  return {a * b[0] + c[0], a * b[1] + c[1], a * b[2] + c[2], a * b[3] + c[3]};
}
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 add(const V4& a, const V4& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]};
}

// TRANSFORM_POINT by a uniform matrix, summed left to right.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 transform(const Mat4& m, const V4& p) {
  const float* M = m.m.data();
  V4 r;
  for (int k = 0; k < 4; ++k)
    r[size_t(k)] = Lane(M[k]) * p[0] + Lane(M[4 + k]) * p[1] + Lane(M[8 + k]) * p[2] +
                   Lane(M[12 + k]) * p[3];
  return r;
}

// ---- The material constants (prog_statevars.c), per lane ----------------

// A material attribute as the vertex is lit with it: its colour when
// GL_COLOR_MATERIAL tracks the attribute.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 material_attribute(const LightingSetup& s, const Material& m,
                                                      const V4& color, int attribute) {
  return (s.color_material_bits & (1u << attribute)) ? color : splat(m[size_t(attribute)]);
}

// STATE_LIGHTPROD: light colour * material, alpha from the material.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 light_product(const Vec4& light, const V4& material) {
  return {Lane(light[0]) * material[0], Lane(light[1]) * material[1],
          Lane(light[2]) * material[2], material[3]};
}

// STATE_LIGHTMODEL_SCENECOLOR: ambient * material ambient + emission,
// alpha from the diffuse material.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 scene_color(const Vec4& ambient, const V4& material_ambient,
                                               const V4& emission, const V4& diffuse) {
  V4 c;
  for (size_t i = 0; i < 3; ++i) c[i] = Lane(ambient[i]) * material_ambient[i] + emission[i];
  c[3] = diffuse[3];
  return c;
}

FGL_LANE_ATTR FGL_ALWAYS_INLINE void compute_products(const LightingSetup& s, const Material& m,
                                                      const V4& color, Products& out) {
  for (int face = 0; face < (s.two_side ? 2 : 1); ++face) {
    typename Products::Face& f = out.face[face];
    const V4 ambient = material_attribute(s, m, color, kMatFrontAmbient + face);
    const V4 diffuse = material_attribute(s, m, color, kMatFrontDiffuse + face);
    const V4 specular = material_attribute(s, m, color, kMatFrontSpecular + face);
    f.scene = scene_color(s.model_ambient, ambient,
                          material_attribute(s, m, color, kMatFrontEmission + face), diffuse);
    f.shininess = m[size_t(kMatFrontShininess + face)][0];
    for (int li = 0; li < s.num_lights; ++li) {
      const LightUnit& u = s.lights[li];
      f.ambient[li] = light_product(u.ambient, ambient);
      f.diffuse[li] = light_product(u.diffuse, diffuse);
      f.specular[li] = light_product(u.specular, specular);
    }
  }
}

// ---- The lighting program -------------------------------------------------

// prog_to_nir's LIT: (1, max(x,0), x <= 0 ? 0 : pow(max(y,0), clamp(w)), 1),
// the clamp of w as fmin then fmax (a NaN w becomes 128).
template <bool kFused>
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 lit(Lane x, Lane y, Lane w) {
  const Lane zero = 0.0f;
  const Lane ly = select(x > zero, x, zero);
  Lane wc = select(w < Lane(128.0f), w, Lane(128.0f));
  wc = select(wc > Lane(-128.0f), wc, Lane(-128.0f));
  const Lane lz = select(zero >= x, zero, pow_llvmpipe<kFused>(select(y > zero, y, zero), wc));
  return {Lane(1.0f), ly, lz, Lane(1.0f)};
}

// emit_degenerate_lit: shininess 0 makes the specular factor a step.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 degenerate_lit(Lane d) {
  const Lane zero = 0.0f, one = 1.0f;
  const Lane m = select(d > zero, d, zero);
  return {m, m, select(zero < d, one, zero), select(d > one, d, one)};
}

// get_transformed_normal.
FGL_LANE_ATTR FGL_ALWAYS_INLINE V4 transformed_normal(const LightingSetup& s, const V3& n) {
  const V4 t0{n[0], n[1], n[2], Lane(0.0f)};
  if (!s.eye_space && !s.normalize && s.rescale) return t0;
  V4 t = t0;
  if (s.eye_space) {
    const float* inv = s.modelview_inverse.m.data();  // STATE_MODELVIEW_MATRIX_INVTRANS rows
    for (int r = 0; r < 3; ++r)
      t[size_t(r)] = (n[2] * Lane(inv[4 * r + 2]) + n[1] * Lane(inv[4 * r + 1])) +
                     n[0] * Lane(inv[4 * r]);
  }
  if (s.normalize) return normalize_vec3(t);
  if (s.eye_space == s.rescale) return scale4(t, Lane(s.normal_scale));
  return t;
}

// One face's contribution of one light (the MAD chain of build_lighting).
template <bool kFused, unsigned kFlags>
FGL_LANE_ATTR FGL_ALWAYS_INLINE void accumulate(bool has_att, Lane att, Lane dx, Lane dy, Lane shin,
                                                const V4& ambient, const V4& diffuse,
                                                const V4& specular, V4& col0, V4& col1) {
  V4 l;
  if (has_att) {
    l = scale4(lit<kFused>(dx, dy, shin), att);
    col0 = mad(l[0], ambient, col0);
  } else {
    if constexpr (kFlags & kShininessZero)
      l = degenerate_lit(dx);
    else
      l = lit<kFused>(dx, dy, shin);
    col0 = add(ambient, col0);
  }
  col0 = mad(l[1], diffuse, col0);
  if constexpr (kFlags & kSeparateSpecular)
    col1 = mad(l[2], specular, col1);
  else
    col0 = mad(l[2], specular, col0);  // _col1 is _col0
}

// The lit colours of one vertex (or eight): what the scene does not use is
// compiled out through kFlags, not tested per vertex.
template <bool kFused, unsigned kFlags>
FGL_LANE_ATTR FGL_ALWAYS_INLINE void light_lanes(const LightingSetup& s, const V4& position,
                                                 const V3& normal, const Products& m,
                                                 V4& front0, V4& front1, V4& back0, V4& back1) {
  constexpr bool two_side = kFlags & kTwoSide;
  constexpr bool shininess_zero = kFlags & kShininessZero;
  const typename Products::Face& front = m.face[0];
  const typename Products::Face& back = m.face[1];
  const V4 n = transformed_normal(s, normal);
  V4 eye{}, eye_hat{};
  if constexpr (kFlags & kEyePosition) {
    eye = transform(s.modelview, position);
    if (s.local_viewer) eye_hat = normalize_vec3(eye);
  }
  const Lane front_shin = front.shininess;
  const Lane back_shin = two_side ? back.shininess : Lane(0.0f);
  V4 col0 = front.scene, col1 = splat({0.0f, 0.0f, 0.0f, 1.0f});
  V4 bcol0 = two_side ? back.scene : V4{}, bcol1 = col1;
  const Lane front_alpha = col0[3], back_alpha = bcol0[3];

  for (int li = 0; li < s.num_lights; ++li) {
    const LightUnit& u = s.lights[li];
    V4 vp = splat(u.position);
    Lane r = 0.0f, d2 = 0.0f;
    if (!u.directional) {
      for (size_t k = 0; k < 4; ++k) vp[k] = vp[k] - eye[k];
      d2 = dot3(vp, vp);
      r = rsq_lanes(d2);
      vp = scale4(vp, r);
    }
    // calculate_light_attenuation
    bool has_att = false;
    Lane att = 0.0f;
    if (u.spot) {
      const V4 neg{-vp[0], -vp[1], -vp[2], -vp[3]};
      Lane spot = dot3(neg, splat(u.spot_dir));
      const Lane slt = select(Lane(u.spot_dir[3]) < spot, Lane(1.0f), Lane(0.0f));
      spot = pow_llvmpipe<kFused>(lane_abs(spot), Lane(u.attenuation[3]));
      att = slt * spot;
      has_att = true;
    }
    if (u.attenuated && !u.directional) {
      // RCP of the RSQ result: nir_opt_algebraic folds frcp(frsq(x)) into
      // fsqrt(x), so the distance is one correctly rounded square root.
      const Lane dy = lane_sqrt(lane_abs(d2)), dx = r * dy, dz = dy * dy;
      const V4 dist{dx, dy, dz, r};
      const Lane d = dot3(splat(u.attenuation), dist);
      att = u.spot ? (Lane(1.0f) / d) * att : Lane(1.0f) / d;
      has_att = true;
    }
    V4 half{};
    if constexpr (!shininess_zero) {
      if (s.local_viewer) {
        for (size_t k = 0; k < 4; ++k) half[k] = vp[k] - eye_hat[k];
        half = normalize_vec3(half);
      } else if (u.directional) {
        half = splat(u.half_vector);
      } else {
        half = normalize_vec3(add(vp, splat({0.0f, 0.0f, 1.0f, 0.0f})));
      }
    }
    const Lane dx = dot3(n, vp);
    const Lane dy = shininess_zero ? dx : dot3(n, half);
    accumulate<kFused, kFlags>(has_att, att, dx, dy, shininess_zero ? dx : front_shin,
                               front.ambient[li], front.diffuse[li], front.specular[li], col0,
                               col1);
    if constexpr (two_side)
      accumulate<kFused, kFlags>(has_att, att, -dx, -dy, shininess_zero ? -dx : back_shin,
                                 back.ambient[li], back.diffuse[li], back.specular[li], bcol0,
                                 bcol1);
  }
  front0 = {col0[0], col0[1], col0[2], front_alpha};
  front1 = col1;
  back0 = {bcol0[0], bcol0[1], bcol0[2], back_alpha};
  back1 = bcol1;
}
