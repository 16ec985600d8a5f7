// 4x4 matrices with Mesa's float arithmetic (src/mesa/math/m_matrix.c): the
// same operation order, the same axis-aligned special cases, so matrices and
// therefore clip coordinates agree with the reference to the last bit.
#pragma once

#include <array>

namespace fgl {

// Column-major, as OpenGL stores it: m[col * 4 + row].
struct Mat4 {
  std::array<float, 16> m;

  static Mat4 identity();
  float& at(int row, int col) { return m[col * 4 + row]; }
  float at(int row, int col) const { return m[col * 4 + row]; }
  // The last row is exactly (0, 0, 0, 1): Mesa multiplies such matrices with
  // matmul34, which never adds the fourth-row terms.
  bool is_affine() const { return m[3] == 0.0f && m[7] == 0.0f && m[11] == 0.0f && m[15] == 1.0f; }
  Mat4 transposed() const;
};

// a * b with Mesa's left-to-right sums: matmul34 when both are affine,
// matmul4 otherwise (m_matrix.c matrix_multf / _math_matrix_mul_matrix).
Mat4 multiply(const Mat4& a, const Mat4& b);
// Always the general product matmul4 (_math_matrix_mul_floats: glMultMatrix).
Mat4 multiply_general(const Mat4& a, const Mat4& b);

// The glRotate/glTranslate/glScale/glFrustum/glOrtho matrices applied to `mat`
// (mat = mat * op), exactly as _math_matrix_* compute them.
void rotate(Mat4& mat, float angle_degrees, float x, float y, float z);
void translate(Mat4& mat, float x, float y, float z);
void scale(Mat4& mat, float x, float y, float z);
void frustum(Mat4& mat, float left, float right, float bottom, float top, float near_val,
             float far_val);
void ortho(Mat4& mat, float left, float right, float bottom, float top, float near_val,
           float far_val);

}  // namespace fgl
