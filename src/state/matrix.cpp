#include "state/matrix.h"

#include <cmath>
#include <cstring>

namespace fgl {

Mat4 Mat4::identity() {
  Mat4 r{};
  r.m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  return r;
}

Mat4 Mat4::transposed() const {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) r.at(row, col) = at(col, row);
  return r;
}

bool Mat4::operator==(const Mat4& o) const { return std::memcmp(m.data(), o.m.data(), sizeof m) == 0; }

bool TrackedMatrix::operator==(const TrackedMatrix& o) const {
  return m == o.m && inv == o.inv && flags == o.flags && type == o.type;
}

namespace {

constexpr uint32_t kGeometryFlags = kMatGeneral | kMatRotation | kMatTranslation |
                                    kMatUniformScale | kMatGeneralScale | kMatGeneral3D |
                                    kMatPerspective | kMatSingular;
constexpr uint32_t k3DFlags =
    kMatRotation | kMatTranslation | kMatUniformScale | kMatGeneralScale | kMatGeneral3D;
constexpr uint32_t kAnglePreservingFlags = kMatRotation | kMatTranslation | kMatUniformScale;
constexpr uint32_t kDirtyFlags = kMatDirtyType | kMatDirtyFlags | kMatDirtyInverse;

// TEST_MAT_FLAGS: every geometry flag set is among `allowed`.
bool only_flags(uint32_t flags, uint32_t allowed) { return (kGeometryFlags & ~allowed & flags) == 0; }

// matmul4: P(i,j) = ((ai0*b0j + ai1*b1j) + ai2*b2j) + ai3*b3j.
Mat4 matmul4(const Mat4& a, const Mat4& b) {
  Mat4 p;
  for (int i = 0; i < 4; ++i) {
    const float ai0 = a.at(i, 0), ai1 = a.at(i, 1), ai2 = a.at(i, 2), ai3 = a.at(i, 3);
    for (int j = 0; j < 4; ++j)
      p.at(i, j) = ai0 * b.at(0, j) + ai1 * b.at(1, j) + ai2 * b.at(2, j) + ai3 * b.at(3, j);
  }
  return p;
}

// matmul34: for 3D matrices; the last row is set, not computed.
Mat4 matmul34(const Mat4& a, const Mat4& b) {
  Mat4 p;
  for (int i = 0; i < 3; ++i) {
    const float ai0 = a.at(i, 0), ai1 = a.at(i, 1), ai2 = a.at(i, 2), ai3 = a.at(i, 3);
    for (int j = 0; j < 3; ++j)
      p.at(i, j) = ai0 * b.at(0, j) + ai1 * b.at(1, j) + ai2 * b.at(2, j);
    p.at(i, 3) = ai0 * b.at(0, 3) + ai1 * b.at(1, 3) + ai2 * b.at(2, 3) + ai3;
  }
  p.at(3, 0) = 0;
  p.at(3, 1) = 0;
  p.at(3, 2) = 0;
  p.at(3, 3) = 1;
  return p;
}

// matrix_multf: post-multiplies by an operation matrix of kind `op_flags`.
void multiply_by(TrackedMatrix& mat, const Mat4& op, uint32_t op_flags) {
  mat.flags |= op_flags | kMatDirtyType | kMatDirtyInverse;
  mat.m = only_flags(mat.flags, k3DFlags) ? matmul34(mat.m, op) : matmul4(mat.m, op);
}

float dot2(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1]; }
float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
float sq(float x) { return x * x; }

// analyse_from_scratch: which entries are 0 and 1 decide the type.
void analyse_from_scratch(TrackedMatrix& mat) {
  const float* m = mat.m.m.data();
  auto zero = [](int i) { return 1u << i; };
  auto one = [](int i) { return 1u << (i + 16); };
  uint32_t mask = 0;
  for (int i = 0; i < 16; ++i)
    if (m[i] == 0.0f) mask |= zero(i);
  if (m[0] == 1.0f) mask |= one(0);
  if (m[5] == 1.0f) mask |= one(5);
  if (m[10] == 1.0f) mask |= one(10);
  if (m[15] == 1.0f) mask |= one(15);

  const uint32_t no_translation = zero(12) | zero(13) | zero(14);
  const uint32_t no_2d_scale = one(0) | one(5);
  const uint32_t identity = one(0) | zero(4) | zero(8) | zero(12) | zero(1) | one(5) | zero(9) |
                            zero(13) | zero(2) | zero(6) | one(10) | zero(14) | zero(3) |
                            zero(7) | zero(11) | one(15);
  const uint32_t two_d_no_rot = zero(4) | zero(8) | zero(1) | zero(9) | zero(2) | zero(6) |
                                one(10) | zero(14) | zero(3) | zero(7) | zero(11) | one(15);
  const uint32_t two_d = zero(8) | zero(9) | zero(2) | zero(6) | one(10) | zero(14) | zero(3) |
                         zero(7) | zero(11) | one(15);
  const uint32_t three_d_no_rot = zero(4) | zero(8) | zero(1) | zero(9) | zero(2) | zero(6) |
                                  zero(3) | zero(7) | zero(11) | one(15);
  const uint32_t three_d = zero(3) | zero(7) | zero(11) | one(15);
  const uint32_t perspective = zero(4) | zero(12) | zero(1) | zero(13) | zero(2) | zero(6) |
                               zero(3) | zero(7) | zero(15);

  mat.flags &= ~kGeometryFlags;
  if ((mask & no_translation) != no_translation) mat.flags |= kMatTranslation;

  const float eps2 = sq(1e-6f);
  if (mask == identity) {
    mat.type = MatrixType::kIdentity;
  } else if ((mask & two_d_no_rot) == two_d_no_rot) {
    mat.type = MatrixType::k2DNoRot;
    if ((mask & no_2d_scale) != no_2d_scale) mat.flags |= kMatGeneralScale;
  } else if ((mask & two_d) == two_d) {
    const float mm = dot2(m, m), m4m4 = dot2(m + 4, m + 4), mm4 = dot2(m, m + 4);
    mat.type = MatrixType::k2D;
    if (sq(mm - 1) > eps2 || sq(m4m4 - 1) > eps2) mat.flags |= kMatGeneralScale;
    mat.flags |= sq(mm4) > eps2 ? kMatGeneral3D : kMatRotation;
  } else if ((mask & three_d_no_rot) == three_d_no_rot) {
    mat.type = MatrixType::k3DNoRot;
    if (sq(m[0] - m[5]) < eps2 && sq(m[0] - m[10]) < eps2) {
      if (sq(m[0] - 1.0f) > eps2) mat.flags |= kMatUniformScale;
    } else {
      mat.flags |= kMatGeneralScale;
    }
  } else if ((mask & three_d) == three_d) {
    const float c1 = dot3(m, m), c2 = dot3(m + 4, m + 4), c3 = dot3(m + 8, m + 8);
    const float d1 = dot3(m, m + 4);
    mat.type = MatrixType::k3D;
    if (sq(c1 - c2) < eps2 && sq(c1 - c3) < eps2) {
      if (sq(c1 - 1.0f) > eps2) mat.flags |= kMatUniformScale;
    } else {
      mat.flags |= kMatGeneralScale;
    }
    if (sq(d1) < eps2) {
      // The third column must be the cross product of the first two.
      float cp[3] = {m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6],
                     m[0] * m[5] - m[1] * m[4]};
      for (int i = 0; i < 3; ++i) cp[i] = cp[i] - m[8 + i];
      mat.flags |= dot3(cp, cp) < eps2 ? kMatRotation : kMatGeneral3D;
    } else {
      mat.flags |= kMatGeneral3D;  // shear
    }
  } else if ((mask & perspective) == perspective && m[11] == -1.0f) {
    mat.type = MatrixType::kPerspective;
    mat.flags |= kMatGeneral;
  } else {
    mat.type = MatrixType::kGeneral;
    mat.flags |= kMatGeneral;
  }
}

// analyse_from_flags: the flags are trusted; only the type is derived.
void analyse_from_flags(TrackedMatrix& mat) {
  const float* m = mat.m.m.data();
  if (only_flags(mat.flags, 0)) {
    mat.type = MatrixType::kIdentity;
  } else if (only_flags(mat.flags, kMatTranslation | kMatUniformScale | kMatGeneralScale)) {
    mat.type = (m[10] == 1.0f && m[14] == 0.0f) ? MatrixType::k2DNoRot : MatrixType::k3DNoRot;
  } else if (only_flags(mat.flags, k3DFlags)) {
    const bool flat = m[8] == 0.0f && m[9] == 0.0f && m[2] == 0.0f && m[6] == 0.0f &&
                      m[10] == 1.0f && m[14] == 0.0f;
    mat.type = flat ? MatrixType::k2D : MatrixType::k3D;
  } else if (m[4] == 0.0f && m[12] == 0.0f && m[1] == 0.0f && m[13] == 0.0f && m[2] == 0.0f &&
             m[6] == 0.0f && m[3] == 0.0f && m[7] == 0.0f && m[11] == -1.0f && m[15] == 0.0f) {
    mat.type = MatrixType::kPerspective;
  } else {
    mat.type = MatrixType::kGeneral;
  }
}

// util_invert_mat4x4: Gaussian elimination with partial pivoting.
bool invert_general(const Mat4& in, Mat4& out) {
  float wtmp[4][8];
  float* r[4] = {wtmp[0], wtmp[1], wtmp[2], wtmp[3]};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) r[i][j] = in.at(i, j);
    for (int j = 4; j < 8; ++j) r[i][j] = (j - 4 == i) ? 1.0f : 0.0f;
  }
  auto pivot = [&](int col, int from) {
    // Mesa compares bottom-up: swap 3<->2, 2<->1, ... when strictly larger.
    for (int i = 3; i > from; --i)
      if (std::fabs(r[i][col]) > std::fabs(r[i - 1][col])) std::swap(r[i], r[i - 1]);
    return r[from][col] != 0.0f;
  };
  auto eliminate = [&](int col) {
    for (int i = col + 1; i < 4; ++i) {
      const float mi = r[i][col] / r[col][col];
      for (int j = col + 1; j < 8; ++j) {
        const float s = r[col][j];
        // The right half skips zero pivot-row entries; the left never does.
        if (j >= 4 && col < 2 && s == 0.0f) continue;
        r[i][j] -= mi * s;
      }
    }
  };
  for (int col = 0; col < 3; ++col) {
    if (!pivot(col, col)) return false;
    eliminate(col);
  }
  if (r[3][3] == 0.0f) return false;

  float s = 1.0f / r[3][3];
  for (int j = 4; j < 8; ++j) r[3][j] *= s;
  // Back substitution, row by row as written out in u_math.c.
  float m2 = r[2][3];
  s = 1.0f / r[2][2];
  for (int j = 4; j < 8; ++j) r[2][j] = s * (r[2][j] - r[3][j] * m2);
  float m1 = r[1][3];
  for (int j = 4; j < 8; ++j) r[1][j] -= r[3][j] * m1;
  float m0 = r[0][3];
  for (int j = 4; j < 8; ++j) r[0][j] -= r[3][j] * m0;
  m1 = r[1][2];
  s = 1.0f / r[1][1];
  for (int j = 4; j < 8; ++j) r[1][j] = s * (r[1][j] - r[2][j] * m1);
  m0 = r[0][2];
  for (int j = 4; j < 8; ++j) r[0][j] -= r[2][j] * m0;
  m0 = r[0][1];
  s = 1.0f / r[0][0];
  for (int j = 4; j < 8; ++j) r[0][j] = s * (r[0][j] - r[1][j] * m0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.at(i, j) = r[i][4 + j];
  return true;
}

// The translation column of an affine inverse: -(t * R^-1).
void invert_translation(const Mat4& in, Mat4& out) {
  for (int i = 0; i < 3; ++i)
    out.at(i, 3) =
        -(in.at(0, 3) * out.at(i, 0) + in.at(1, 3) * out.at(i, 1) + in.at(2, 3) * out.at(i, 2));
}

// invert_matrix_3d_general: adjugate over the determinant.
bool invert_3d_general(const Mat4& in, Mat4& out) {
  auto M = [&](int r, int c) { return in.at(r, c); };
  float pos = 0.0f, neg = 0.0f;
  auto acc = [&](float t) { (t >= 0.0f ? pos : neg) += t; };
  acc(M(0, 0) * M(1, 1) * M(2, 2));
  acc(M(1, 0) * M(2, 1) * M(0, 2));
  acc(M(2, 0) * M(0, 1) * M(1, 2));
  acc(-M(2, 0) * M(1, 1) * M(0, 2));
  acc(-M(1, 0) * M(0, 1) * M(2, 2));
  acc(-M(0, 0) * M(2, 1) * M(1, 2));
  float det = pos + neg;
  if (std::fabs(det) < 1e-25f) return false;
  det = 1.0f / det;
  out.at(0, 0) = ((M(1, 1) * M(2, 2) - M(2, 1) * M(1, 2)) * det);
  out.at(0, 1) = (-(M(0, 1) * M(2, 2) - M(2, 1) * M(0, 2)) * det);
  out.at(0, 2) = ((M(0, 1) * M(1, 2) - M(1, 1) * M(0, 2)) * det);
  out.at(1, 0) = (-(M(1, 0) * M(2, 2) - M(2, 0) * M(1, 2)) * det);
  out.at(1, 1) = ((M(0, 0) * M(2, 2) - M(2, 0) * M(0, 2)) * det);
  out.at(1, 2) = (-(M(0, 0) * M(1, 2) - M(1, 0) * M(0, 2)) * det);
  out.at(2, 0) = ((M(1, 0) * M(2, 1) - M(2, 0) * M(1, 1)) * det);
  out.at(2, 1) = (-(M(0, 0) * M(2, 1) - M(2, 0) * M(0, 1)) * det);
  out.at(2, 2) = ((M(0, 0) * M(1, 1) - M(1, 0) * M(0, 1)) * det);
  invert_translation(in, out);
  return true;
}

// invert_matrix_3d: angle-preserving matrices invert by transposition.
bool invert_3d(const TrackedMatrix& mat, Mat4& out) {
  const Mat4& in = mat.m;
  if (!only_flags(mat.flags, kAnglePreservingFlags)) return invert_3d_general(in, out);
  if (mat.flags & kMatUniformScale) {
    float scale = in.at(0, 0) * in.at(0, 0) + in.at(0, 1) * in.at(0, 1) + in.at(0, 2) * in.at(0, 2);
    if (scale == 0.0f) return false;
    scale = 1.0f / scale;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.at(c, r) = scale * in.at(r, c);
  } else if (mat.flags & kMatRotation) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.at(c, r) = in.at(r, c);
  } else {  // pure translation
    out = Mat4::identity();
    for (int i = 0; i < 3; ++i) out.at(i, 3) = -in.at(i, 3);
    return true;
  }
  if (mat.flags & kMatTranslation) {
    invert_translation(in, out);
  } else {
    out.at(0, 3) = out.at(1, 3) = out.at(2, 3) = 0.0f;
  }
  return true;
}

// invert_matrix_3d_no_rot / _2d_no_rot: reciprocal of the diagonal.
bool invert_no_rotation(const TrackedMatrix& mat, Mat4& out, int dims) {
  const Mat4& in = mat.m;
  for (int i = 0; i < dims; ++i)
    if (in.at(i, i) == 0) return false;
  out = Mat4::identity();
  for (int i = 0; i < dims; ++i) out.at(i, i) = 1.0f / in.at(i, i);
  if (mat.flags & kMatTranslation)
    for (int i = 0; i < dims; ++i) out.at(i, 3) = -(in.at(i, 3) * out.at(i, i));
  return true;
}

bool invert(const TrackedMatrix& mat, Mat4& out) {
  switch (mat.type) {
    case MatrixType::kIdentity: out = Mat4::identity(); return true;
    case MatrixType::k3DNoRot: return invert_no_rotation(mat, out, 3);
    case MatrixType::k2DNoRot: return invert_no_rotation(mat, out, 2);
    case MatrixType::k2D:
    case MatrixType::k3D: return invert_3d(mat, out);
    default: return invert_general(mat.m, out);  // general and perspective
  }
}

}  // namespace

void TrackedMatrix::analyse() {
  if (flags & kMatDirtyType) {
    if (flags & kMatDirtyFlags)
      analyse_from_scratch(*this);
    else
      analyse_from_flags(*this);
  }
  if (flags & kMatDirtyInverse) {
    // matrix_invert: writes into inv as it goes; identity on failure.
    if (invert(*this, inv)) {
      flags &= ~kMatSingular;
    } else {
      flags |= kMatSingular;
      inv = Mat4::identity();
    }
    flags &= ~kMatDirtyInverse;
  }
  flags &= ~(kMatDirtyFlags | kMatDirtyType);
}

bool TrackedMatrix::is_length_preserving() const {
  return only_flags(flags, kMatRotation | kMatTranslation);
}

void TrackedMatrix::set_identity() {
  // _math_matrix_set_identity clears only the dirty bits: the geometry flags
  // of earlier operations stay (and keep steering later choices).
  m = inv = Mat4::identity();
  type = MatrixType::kIdentity;
  flags &= ~kDirtyFlags;
}

void TrackedMatrix::load(const Mat4& values) {
  m = values;
  flags = kMatGeneral | kDirtyFlags;
}

void TrackedMatrix::multiply(const Mat4& values) {
  flags |= kMatGeneral | kDirtyFlags;
  m = matmul4(m, values);
}

void TrackedMatrix::rotate(float angle, float x, float y, float z) {
  // The angle goes through double, as `angle * M_PI / 180.0` does in C.
  const float s = std::sin(float(double(angle) * M_PI / 180.0));
  const float c = std::cos(float(double(angle) * M_PI / 180.0));
  Mat4 r = Mat4::identity();
  bool axis_aligned = false;

  if (x == 0.0f && y == 0.0f && z != 0.0f) {
    axis_aligned = true;
    r.at(0, 0) = c;
    r.at(1, 1) = c;
    r.at(0, 1) = z < 0.0f ? s : -s;
    r.at(1, 0) = z < 0.0f ? -s : s;
  } else if (x == 0.0f && y != 0.0f && z == 0.0f) {
    axis_aligned = true;
    r.at(0, 0) = c;
    r.at(2, 2) = c;
    r.at(0, 2) = y < 0.0f ? -s : s;
    r.at(2, 0) = y < 0.0f ? s : -s;
  } else if (x != 0.0f && y == 0.0f && z == 0.0f) {
    axis_aligned = true;
    r.at(1, 1) = c;
    r.at(2, 2) = c;
    r.at(1, 2) = x < 0.0f ? s : -s;
    r.at(2, 1) = x < 0.0f ? -s : s;
  }

  if (!axis_aligned) {
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (mag <= 1.0e-4f) return;  // Mesa leaves the matrix (and its flags) as they are
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z;
    const float xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s;
    const float one_c = 1.0f - c;
    r.at(0, 0) = (one_c * xx) + c;
    r.at(0, 1) = (one_c * xy) - zs;
    r.at(0, 2) = (one_c * zx) + ys;
    r.at(1, 0) = (one_c * xy) + zs;
    r.at(1, 1) = (one_c * yy) + c;
    r.at(1, 2) = (one_c * yz) - xs;
    r.at(2, 0) = (one_c * zx) - ys;
    r.at(2, 1) = (one_c * yz) + xs;
    r.at(2, 2) = (one_c * zz) + c;
  }
  multiply_by(*this, r, kMatRotation);
}

void TrackedMatrix::translate(float x, float y, float z) {
  float* p = m.m.data();
  p[12] = p[0] * x + p[4] * y + p[8] * z + p[12];
  p[13] = p[1] * x + p[5] * y + p[9] * z + p[13];
  p[14] = p[2] * x + p[6] * y + p[10] * z + p[14];
  p[15] = p[3] * x + p[7] * y + p[11] * z + p[15];
  flags |= kMatTranslation | kMatDirtyType | kMatDirtyInverse;
}

void TrackedMatrix::scale(float x, float y, float z) {
  float* p = m.m.data();
  for (int row = 0; row < 4; ++row) {
    p[row] *= x;
    p[4 + row] *= y;
    p[8 + row] *= z;
  }
  const bool uniform = std::fabs(x - y) < 1e-8f && std::fabs(x - z) < 1e-8f;
  flags |= (uniform ? kMatUniformScale : kMatGeneralScale) | kMatDirtyType | kMatDirtyInverse;
}

void TrackedMatrix::frustum(float left, float right, float bottom, float top, float near_val,
                            float far_val) {
  const float x = (2.0f * near_val) / (right - left);
  const float y = (2.0f * near_val) / (top - bottom);
  const float a = (right + left) / (right - left);
  const float b = (top + bottom) / (top - bottom);
  const float c = -(far_val + near_val) / (far_val - near_val);
  const float d = -(2.0f * far_val * near_val) / (far_val - near_val);
  Mat4 f;
  f.m.fill(0.0f);
  f.at(0, 0) = x;
  f.at(0, 2) = a;
  f.at(1, 1) = y;
  f.at(1, 2) = b;
  f.at(2, 2) = c;
  f.at(2, 3) = d;
  f.at(3, 2) = -1.0f;
  multiply_by(*this, f, kMatPerspective);
}

void TrackedMatrix::ortho(float left, float right, float bottom, float top, float near_val,
                          float far_val) {
  Mat4 o = Mat4::identity();
  o.at(0, 0) = 2.0f / (right - left);
  o.at(0, 3) = -(right + left) / (right - left);
  o.at(1, 1) = 2.0f / (top - bottom);
  o.at(1, 3) = -(top + bottom) / (top - bottom);
  o.at(2, 2) = -2.0f / (far_val - near_val);
  o.at(2, 3) = -(far_val + near_val) / (far_val - near_val);
  multiply_by(*this, o, kMatGeneralScale | kMatTranslation);
}

std::array<float, 4> transform_vector(const std::array<float, 4>& v, const Mat4& m) {
  const float* M = m.m.data();  // M[row + 4*col]
  std::array<float, 4> u;
  for (int c = 0; c < 4; ++c)
    u[size_t(c)] = v[0] * M[0 + 4 * c] + v[1] * M[1 + 4 * c] + v[2] * M[2 + 4 * c] + v[3] * M[3 + 4 * c];
  return u;
}

TrackedMatrix multiply(const TrackedMatrix& a, const TrackedMatrix& b) {
  TrackedMatrix r;
  r.flags = a.flags | b.flags | kMatDirtyType | kMatDirtyInverse;
  r.m = only_flags(r.flags, k3DFlags) ? matmul34(a.m, b.m) : matmul4(a.m, b.m);
  return r;
}

}  // namespace fgl
