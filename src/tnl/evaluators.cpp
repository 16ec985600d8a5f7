#include "tnl/evaluators.h"

#include <GL/gl.h>

#include <cmath>

#include "tnl/assembly.h"

namespace fgl::tnl {

namespace {

// m_eval.c's inv_tab: 1/i in float, for the binomial coefficients.
float inverse(int i) { return 1.0f / float(i); }

// A Bezier curve whose control point i starts at cp + i * stride: Horner's
// scheme with the binomial coefficient and the power of t built up
// term by term, C(n,i) = C(n,i-1) * (n-i+1) * (1/i), all in float.
void horner_strided(const float* cp, int stride, float* out, float t, int dim, int order) {
  if (order < 2) {
    for (int k = 0; k < dim; ++k) out[k] = cp[k];
    return;
  }
  float binomial = float(order - 1);
  const float s = 1.0f - t;
  for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + binomial * t * cp[stride + k];
  float power = t * t;
  const float* p = cp + 2 * stride;
  for (int i = 2; i < order; ++i, power *= t, p += stride) {
    binomial *= float(order - i);
    binomial *= inverse(i);
    for (int k = 0; k < dim; ++k) out[k] = s * out[k] + binomial * power * p[k];
  }
}

// _math_de_casteljau_surf: the point and the two partial-derivative
// directions (unscaled) of a tensor-product Bezier surface, one component
// at a time. Repeated linear interpolation in both parameters until one
// direction has two points left; its difference is that derivative, and
// the other one comes from the last step in the other direction. The cases
// below follow m_eval.c's, whose order of operations decides the bits.
class DeCasteljau {
 public:
  DeCasteljau(const float* cn, float u, float v, int dim, int uorder, int vorder)
      : cn_(cn), u_(u), v_(v), us_(1.0f - u), vs_(1.0f - v), dim_(dim), uorder_(uorder),
        vorder_(vorder) {}

  void run(float* out, float* du, float* dv) {
    const int minorder = uorder_ < vorder_ ? uorder_ : vorder_;
    for (int k = 0; k < dim_; ++k) {
      if (minorder < 3) {
        if (uorder_ == vorder_)
          bilinear(k, out, du, dv);
        else if (minorder == uorder_)
          linear_in_v(k, out, du, dv, true);
        else
          linear_in_u(k, out, du, dv, true);
      } else {
        reduce_bilinear(k, minorder);
        if (uorder_ == vorder_)
          last_bilinear(k, out, du, dv);
        else if (minorder == uorder_)
          linear_in_v(k, out, du, dv, false);
        else
          linear_in_u(k, out, du, dv, false);
      }
    }
  }

 private:
  float cn(int i, int j, int k) const { return cn_[(i * vorder_ + j) * dim_ + k]; }
  float& d(int i, int j) { return dcn_[i * vorder_ + j]; }
  float lerp_u(float a, float b) const { return us_ * a + u_ * b; }
  float lerp_v(float a, float b) const { return vs_ * a + v_ * b; }

  // Two by two control points: the bilinear formulas directly.
  void bilinear(int k, float* out, float* du, float* dv) {
    du[k] = vs_ * (cn(1, 0, k) - cn(0, 0, k)) + v_ * (cn(1, 1, k) - cn(0, 1, k));
    dv[k] = us_ * (cn(0, 1, k) - cn(0, 0, k)) + u_ * (cn(1, 1, k) - cn(1, 0, k));
    out[k] = us_ * (vs_ * cn(0, 0, k) + v_ * cn(0, 1, k)) +
             u_ * (vs_ * cn(1, 0, k) + v_ * cn(1, 1, k));
  }

  // The bilinear steps while both directions have three points or more,
  // leaving two rows (or columns) in the scratch net.
  void reduce_bilinear(int k, int minorder) {
    for (int i = 0; i < uorder_ - 1; ++i) {
      d(i, 0) = lerp_u(cn(i, 0, k), cn(i + 1, 0, k));
      for (int j = 0; j < vorder_ - 1; ++j) {
        d(i, j + 1) = lerp_u(cn(i, j + 1, k), cn(i + 1, j + 1, k));
        d(i, j) = lerp_v(d(i, j), d(i, j + 1));
      }
    }
    for (int h = 2; h < minorder - 1; ++h)
      for (int i = 0; i < uorder_ - h; ++i) {
        d(i, 0) = lerp_u(d(i, 0), d(i + 1, 0));
        for (int j = 0; j < vorder_ - h; ++j) {
          d(i, j + 1) = lerp_u(d(i, j + 1), d(i + 1, j + 1));
          d(i, j) = lerp_v(d(i, j), d(i, j + 1));
        }
      }
  }

  // Equal orders after the reduction: the last bilinear step.
  void last_bilinear(int k, float* out, float* du, float* dv) {
    du[k] = vs_ * (d(1, 0) - d(0, 0)) + v_ * (d(1, 1) - d(0, 1));
    dv[k] = us_ * (d(0, 1) - d(0, 0)) + u_ * (d(1, 1) - d(1, 0));
    out[k] = us_ * (vs_ * d(0, 0) + v_ * d(0, 1)) + u_ * (vs_ * d(1, 0) + v_ * d(1, 1));
  }

  // u has two points left (from the control net when `from_net`, else the
  // reduced net): row 0 carries the point, the difference row (1 from the
  // net, 2 after a reduction) the u derivative, both reduced along v.
  void linear_in_v(int k, float* out, float* du, float* dv, bool from_net) {
    const int diff = from_net ? 1 : 2;
    auto a = [&](int j) { return from_net ? cn(0, j, k) : d(0, j); };
    auto b = [&](int j) { return from_net ? cn(1, j, k) : d(1, j); };
    d(diff, 0) = b(0) - a(0);
    d(0, 0) = lerp_u(a(0), b(0));
    for (int j = 0; j < vorder_ - 1; ++j) {
      d(diff, j + 1) = b(j + 1) - a(j + 1);
      d(diff, j) = lerp_v(d(diff, j), d(diff, j + 1));
      d(0, j + 1) = lerp_u(a(j + 1), b(j + 1));
      d(0, j) = lerp_v(d(0, j), d(0, j + 1));
    }
    const int first = from_net ? uorder_ : (uorder_ < vorder_ ? uorder_ : vorder_);
    for (int h = first; h < vorder_ - 1; ++h)
      for (int j = 0; j < vorder_ - h; ++j) {
        d(diff, j) = lerp_v(d(diff, j), d(diff, j + 1));
        d(0, j) = lerp_v(d(0, j), d(0, j + 1));
      }
    dv[k] = d(0, 1) - d(0, 0);
    du[k] = lerp_v(d(diff, 0), d(diff, 1));
    out[k] = lerp_v(d(0, 0), d(0, 1));
  }

  // The same with the roles of u and v exchanged: column 0 the point,
  // the difference column the v derivative, both reduced along u.
  void linear_in_u(int k, float* out, float* du, float* dv, bool from_net) {
    const int diff = from_net ? 1 : 2;
    auto a = [&](int i) { return from_net ? cn(i, 0, k) : d(i, 0); };
    auto b = [&](int i) { return from_net ? cn(i, 1, k) : d(i, 1); };
    d(0, diff) = b(0) - a(0);
    d(0, 0) = lerp_v(a(0), b(0));
    for (int i = 0; i < uorder_ - 1; ++i) {
      d(i + 1, diff) = b(i + 1) - a(i + 1);
      d(i, diff) = lerp_u(d(i, diff), d(i + 1, diff));
      d(i + 1, 0) = lerp_v(a(i + 1), b(i + 1));
      d(i, 0) = lerp_u(d(i, 0), d(i + 1, 0));
    }
    const int first = from_net ? vorder_ : (uorder_ < vorder_ ? uorder_ : vorder_);
    for (int h = first; h < uorder_ - 1; ++h)
      for (int i = 0; i < uorder_ - h; ++i) {
        d(i, diff) = lerp_u(d(i, diff), d(i + 1, diff));
        d(i, 0) = lerp_u(d(i, 0), d(i + 1, 0));
      }
    du[k] = d(1, 0) - d(0, 0);
    dv[k] = lerp_u(d(0, diff), d(1, diff));
    out[k] = lerp_u(d(0, 0), d(1, 0));
  }

  const float* cn_;
  float u_, v_, us_, vs_;
  int dim_, uorder_, vorder_;
  float dcn_[kMaxEvalOrder * kMaxEvalOrder] = {};
};

// The map of each attribute that evaluation sets, by vbo_exec_eval_update's
// priorities (the widest enabled texture map, GL_MAP*_VERTEX_4 over _3);
// -1 when none is enabled. Colour index maps are never used in RGBA mode.
struct ActiveMaps {
  int color = -1, texcoord = -1, normal = -1, vertex = -1;
};

ActiveMaps active_maps(const std::array<bool, kEvalTargets>& enabled) {
  ActiveMaps a;
  if (enabled[kEvalColor4]) a.color = kEvalColor4;
  for (int t : {kEvalTexture4, kEvalTexture3, kEvalTexture2, kEvalTexture1})
    if (a.texcoord < 0 && enabled[size_t(t)]) a.texcoord = t;
  if (enabled[kEvalNormal]) a.normal = kEvalNormal;
  if (enabled[kEvalVertex4])
    a.vertex = kEvalVertex4;
  else if (enabled[kEvalVertex3])
    a.vertex = kEvalVertex3;
  return a;
}

// vbo_exec_EvalCoord: each evaluated attribute joins the vertex format
// with its size (in VBO attribute order: normal, colour, texture; the
// automatic normal after them), is set for this one vertex, and the current
// values come back afterwards. Colour material does not follow an
// evaluated colour here (FixedGL tracks it at glColor).
template <class Evaluate>
void evaluate_vertex(Context& ctx, const ActiveMaps& maps, bool auto_normal, Evaluate&& evaluate) {
  if (maps.normal >= 0) fix_up_attribute(ctx, VboAttrib::kNormal, 3);
  if (maps.color >= 0) fix_up_attribute(ctx, VboAttrib::kColor, 4);
  if (maps.texcoord >= 0)
    fix_up_attribute(ctx, texcoord_attrib(0), kEvalComponents[maps.texcoord]);
  if (auto_normal && maps.normal < 0) fix_up_attribute(ctx, VboAttrib::kNormal, 3);
  const Vec4 saved_color = ctx.current.color, saved_texcoord = ctx.current.texcoord[0];
  const Vec3 saved_normal = ctx.current.normal;
  // Each map's value starts from (0, 0, 0, 1), as the missing components read.
  auto evaluated = [&](int target, Vec3* normal) {
    float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    evaluate(target, v, normal);
    return Vec4{v[0], v[1], v[2], v[3]};
  };
  if (maps.color >= 0) ctx.current.color = evaluated(maps.color, nullptr);
  // GL_MAP*_TEXTURE_COORD_* evaluate unit 0's coordinate only.
  if (maps.texcoord >= 0) ctx.current.texcoord[0] = evaluated(maps.texcoord, nullptr);
  if (maps.normal >= 0) {
    const Vec4 n = evaluated(maps.normal, nullptr);
    ctx.current.normal = {n[0], n[1], n[2]};
  }
  if (maps.vertex >= 0) {
    const Vec4 position = evaluated(maps.vertex, auto_normal ? &ctx.current.normal : nullptr);
    if (maps.vertex == kEvalVertex4)
      glVertex4fv(position.data());
    else
      glVertex3fv(position.data());
  }
  ctx.current.color = saved_color;
  ctx.current.texcoord[0] = saved_texcoord;
  ctx.current.normal = saved_normal;
}

// NORMALIZE_3FV: v * (1/sqrt(len²)) when the length is not 0.
Vec3 normalized(const float (&n)[3]) {
  const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len == 0.0f) return {n[0], n[1], n[2]};
  const float inv = 1.0f / len;
  return {n[0] * inv, n[1] * inv, n[2] * inv};
}

}  // namespace

void horner_curve(const float* cp, float* out, float t, int dim, int order) {
  horner_strided(cp, dim, out, t, dim, order);
}

// _math_horner_bezier_surf: the control polygon of the curve in the
// direction with more points, then that curve (ties evaluate v first).
void horner_surface(const float* cn, float* out, float u, float v, int dim, int uorder,
                    int vorder) {
  float cp[kMaxEvalOrder * 4];
  const int uinc = vorder * dim;
  if (vorder > uorder) {
    if (uorder < 2) return horner_curve(cn, out, v, dim, vorder);
    for (int j = 0; j < vorder; ++j) horner_strided(cn + j * dim, uinc, cp + j * dim, u, dim, uorder);
    return horner_curve(cp, out, v, dim, vorder);
  }
  if (vorder < 2) return horner_curve(cn, out, u, dim, uorder);
  for (int i = 0; i < uorder; ++i) horner_curve(cn + i * uinc, cp + i * dim, v, dim, vorder);
  horner_curve(cp, out, u, dim, uorder);
}

void eval_coord1(Context& ctx, float u) {
  const ActiveMaps maps = active_maps(ctx.eval.map1);
  if (maps.vertex >= 0) fix_up_attribute(ctx, VboAttrib::kPosition, kEvalComponents[maps.vertex]);
  evaluate_vertex(ctx, maps, false, [&](int target, float* out, Vec3*) {
    const EvalMap& m = ctx.eval_maps.map1[size_t(target)];
    horner_curve(m.points.data(), out, (u - m.u1) * m.du, kEvalComponents[target], m.uorder);
  });
}

void eval_coord2(Context& ctx, float u, float v) {
  const ActiveMaps maps = active_maps(ctx.eval.map2);
  if (maps.vertex >= 0) fix_up_attribute(ctx, VboAttrib::kPosition, kEvalComponents[maps.vertex]);
  // `normal` is given for the vertex map under GL_AUTO_NORMAL only.
  evaluate_vertex(ctx, maps, ctx.eval.auto_normal, [&](int target, float* out, Vec3* normal) {
    const EvalMap& m = ctx.eval_maps.map2[size_t(target)];
    const int dim = kEvalComponents[target];
    const float uu = (u - m.u1) * m.du, vv = (v - m.v1) * m.dv;
    if (!normal)
      return horner_surface(m.points.data(), out, uu, vv, dim, m.uorder, m.vorder);
    // GL_AUTO_NORMAL: the normal is the normalized cross product of the
    // partial derivatives (of x/w for a four-component map).
    float du[4] = {0.0f, 0.0f, 0.0f, 0.0f}, dv[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    if (m.uorder < 2 || m.vorder < 2)  // a curve: Mesa reads past its net here
      horner_surface(m.points.data(), out, uu, vv, dim, m.uorder, m.vorder);
    else
      DeCasteljau(m.points.data(), uu, vv, dim, m.uorder, m.vorder).run(out, du, dv);
    if (dim == 4) {
      for (int k = 0; k < 3; ++k) {
        du[k] = du[k] * out[3] - du[3] * out[k];
        dv[k] = dv[k] * out[3] - dv[3] * out[k];
      }
    }
    const float n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                        du[0] * dv[1] - du[1] * dv[0]};
    *normal = normalized(n);
  });
}

}  // namespace fgl::tnl
