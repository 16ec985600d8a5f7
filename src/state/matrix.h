// 4x4 matrices with Mesa's float arithmetic (src/mesa/math/m_matrix.c): the
// same operation order, the same axis-aligned special cases, and the same
// bookkeeping of what kind of matrix it is. The kind is not cosmetic: it picks
// the product (matmul34 or matmul4), the inversion algorithm, and whether
// lighting may run in object space, so it must evolve exactly as Mesa's does
// (including flags that outlive glLoadIdentity).
#pragma once

#include <array>
#include <cstdint>

namespace fgl {

// Column-major, as OpenGL stores it: m[col * 4 + row].
struct Mat4 {
  std::array<float, 16> m;

  static Mat4 identity();
  float& at(int row, int col) { return m[col * 4 + row]; }
  float at(int row, int col) const { return m[col * 4 + row]; }
  Mat4 transposed() const;
  bool operator==(const Mat4& o) const;  // bitwise, as Mesa's memcmp
};

// m_matrix.c MAT_FLAG_* and MAT_DIRTY_*.
enum MatrixFlag : uint32_t {
  kMatGeneral = 0x1,
  kMatRotation = 0x2,
  kMatTranslation = 0x4,
  kMatUniformScale = 0x8,
  kMatGeneralScale = 0x10,
  kMatGeneral3D = 0x20,
  kMatPerspective = 0x40,
  kMatSingular = 0x80,
  kMatDirtyType = 0x100,
  kMatDirtyFlags = 0x200,
  kMatDirtyInverse = 0x400,
};

// GLmatrixtype, in Mesa's order (it indexes the inversion table).
enum class MatrixType { kGeneral, kIdentity, k3DNoRot, kPerspective, k2D, k2DNoRot, k3D };

// A matrix with Mesa's GLmatrix bookkeeping: type, flags and inverse.
struct TrackedMatrix {
  Mat4 m = Mat4::identity();
  Mat4 inv = Mat4::identity();
  uint32_t flags = 0;
  MatrixType type = MatrixType::kIdentity;

  // _math_matrix_analyse: brings type, flags and inverse up to date.
  void analyse();
  bool is_dirty() const { return flags & (kMatDirtyType | kMatDirtyFlags | kMatDirtyInverse); }
  // TEST_MAT_FLAGS(m, MAT_FLAGS_LENGTH_PRESERVING): rotation and translation only.
  bool is_length_preserving() const;
  bool operator==(const TrackedMatrix& o) const;

  // The GL commands, as _math_matrix_* apply them (mat = mat * op).
  void set_identity();
  void load(const Mat4& values);
  void multiply(const Mat4& values);  // glMultMatrix: always the general product
  void rotate(float angle_degrees, float x, float y, float z);
  void translate(float x, float y, float z);
  void scale(float x, float y, float z);
  void frustum(float left, float right, float bottom, float top, float near_val, float far_val);
  void ortho(float left, float right, float bottom, float top, float near_val, float far_val);
};

// _mesa_transform_vector: the row vector v times m (planes transform by the
// inverse this way), in Mesa's float order.
std::array<float, 4> transform_vector(const std::array<float, 4>& v, const Mat4& m);

// _math_matrix_mul_matrix: a * b with the flags of both.
TrackedMatrix multiply(const TrackedMatrix& a, const TrackedMatrix& b);

}  // namespace fgl
