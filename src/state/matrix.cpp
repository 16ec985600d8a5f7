#include "state/matrix.h"

#include <cmath>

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

namespace {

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

// matmul34: both operands affine; the translation column adds ai3 itself.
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

}  // namespace

// Mesa picks matmul34 from its matrix-type flags; an exactly affine last row
// is what those flags certify, so testing the row gives the same choice.
Mat4 multiply(const Mat4& a, const Mat4& b) {
  return (a.is_affine() && b.is_affine()) ? matmul34(a, b) : matmul4(a, b);
}

Mat4 multiply_general(const Mat4& a, const Mat4& b) { return matmul4(a, b); }

void rotate(Mat4& mat, float angle, float x, float y, float z) {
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
    if (mag <= 1.0e-4f) return;  // Mesa leaves the matrix as it is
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
  mat = multiply(mat, r);
}

void translate(Mat4& mat, float x, float y, float z) {
  float* m = mat.m.data();
  m[12] = m[0] * x + m[4] * y + m[8] * z + m[12];
  m[13] = m[1] * x + m[5] * y + m[9] * z + m[13];
  m[14] = m[2] * x + m[6] * y + m[10] * z + m[14];
  m[15] = m[3] * x + m[7] * y + m[11] * z + m[15];
}

void scale(Mat4& mat, float x, float y, float z) {
  float* m = mat.m.data();
  for (int row = 0; row < 4; ++row) {
    m[row] *= x;
    m[4 + row] *= y;
    m[8 + row] *= z;
  }
}

void frustum(Mat4& mat, float left, float right, float bottom, float top, float near_val,
             float far_val) {
  const float x = (2.0f * near_val) / (right - left);
  const float y = (2.0f * near_val) / (top - bottom);
  const float a = (right + left) / (right - left);
  const float b = (top + bottom) / (top - bottom);
  const float c = -(far_val + near_val) / (far_val - near_val);
  const float d = -(2.0f * far_val * near_val) / (far_val - near_val);
  Mat4 f{};
  f.m.fill(0.0f);
  f.at(0, 0) = x;
  f.at(0, 2) = a;
  f.at(1, 1) = y;
  f.at(1, 2) = b;
  f.at(2, 2) = c;
  f.at(2, 3) = d;
  f.at(3, 2) = -1.0f;
  mat = matmul4(mat, f);  // MAT_FLAG_PERSPECTIVE: never the affine product
}

void ortho(Mat4& mat, float left, float right, float bottom, float top, float near_val,
           float far_val) {
  Mat4 o = Mat4::identity();
  o.at(0, 0) = 2.0f / (right - left);
  o.at(0, 3) = -(right + left) / (right - left);
  o.at(1, 1) = 2.0f / (top - bottom);
  o.at(1, 3) = -(top + bottom) / (top - bottom);
  o.at(2, 2) = -2.0f / (far_val - near_val);
  o.at(2, 3) = -(far_val + near_val) / (far_val - near_val);
  mat = multiply(mat, o);
}

}  // namespace fgl
