// raster::DepthBounds, the test that skips triangles the depth test hides
// entirely. It may only call a triangle hidden when every fragment of its
// box fails the depth test, and it must see depth written between draws.
// The conformance scenes hidden_layers_* check whole frames against Mesa;
// these check the edges directly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "numerics/numerics.h"
#include "raster/depth_bounds.h"
#include "raster/framebuffer.h"

namespace fgltest {
namespace {

using fgl::DepthFormat;
using fgl::Framebuffer;
using fgl::raster::DepthBounds;
using fgl::raster::PrimitiveSetup;
using fgl::raster::RasterKey;

constexpr uint32_t kStencil = 0xA5000000u;  // in the top byte, never a depth

class DepthBoundsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fb_.resize(43, 29, DepthFormat::kZ24S8);  // partial 8x8 blocks at the edges
    fill(1.0f);
    key_.depth_test = true;
    key_.depth_func = GL_LESS;
    key_.depth_write = true;
    bounds_.begin(fb_);
  }

  void fill(float z) {
    for (uint32_t& d : fb_.depth32) d = kStencil | fgl::numerics::float_to_z24(z);
  }

  // A box with the depth plane z = a0 + dadx*px + dady*py.
  static PrimitiveSetup box(int x0, int y0, int x1, int y1, float a0, float dadx = 0.0f,
                            float dady = 0.0f) {
    PrimitiveSetup s;
    s.x0 = x0, s.y0 = y0, s.x1 = x1, s.y1 = y1;
    s.z = {a0, dadx, dady};
    return s;
  }

  Framebuffer fb_;
  RasterKey key_;
  DepthBounds bounds_;
};

TEST_F(DepthBoundsTest, HidesWhatIsBehindAndKeepsWhatIsLevelUnderLequal) {
  fill(0.25f);
  EXPECT_TRUE(bounds_.hides(key_, fb_, box(3, 2, 20, 17, 0.5f)));
  // At exactly the stored depth GL_LEQUAL passes. (GL_LESS fails, but the
  // test keeps a margin for the kernels' rounding and may draw it.)
  key_.depth_func = GL_LEQUAL;
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(3, 2, 20, 17, 0.25f)));
  EXPECT_TRUE(bounds_.hides(key_, fb_, box(3, 2, 20, 17, 0.5f)));
}

TEST_F(DepthBoundsTest, KeepsATriangleWithOneFragmentInFront) {
  fill(0.5f);
  // The depth plane falls to the right: its last column is about one z24
  // step in front of the stored depth.
  const float step = 1.0f / 16777215.0f;
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 20, 20, 0.5f + 19 * step, -step)));
  // One stored depth behind the triangle keeps it, but only in its block.
  fill(0.25f);
  fb_.depth32[size_t(17) * 43 + 41] = kStencil | fgl::numerics::float_to_z24(0.75f);
  bounds_.begin(fb_);
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(36, 10, 42, 28, 0.5f)));
  EXPECT_TRUE(bounds_.hides(key_, fb_, box(16, 5, 39, 28, 0.5f)));
}

TEST_F(DepthBoundsTest, ReadsDepthNotStencil) {
  fill(0.75f);
  for (uint32_t& d : fb_.depth32) d &= 0x00ffffffu;
  fb_.depth32[3] = 0xff000000u | fgl::numerics::float_to_z24(0.25f);  // in block (0, 0)
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.5f)));
}

TEST_F(DepthBoundsTest, PolygonOffsetCounts) {
  fill(0.25f);
  PrimitiveSetup s = box(0, 0, 15, 15, 0.5f);
  s.z_offset = -0.3f;
  EXPECT_FALSE(bounds_.hides(key_, fb_, s));
  s.z_offset = 0.1f;
  EXPECT_TRUE(bounds_.hides(key_, fb_, s));
}

TEST_F(DepthBoundsTest, ReadsTheBufferAgainInEachDraw) {
  fill(0.25f);
  EXPECT_TRUE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.5f)));
  fill(1.0f);  // written between draws (a clear, glDrawPixels, the application)
  bounds_.begin(fb_);
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.5f)));
}

TEST_F(DepthBoundsTest, NeverHidesOnNaNOrAtTheNearPlane) {
  fill(0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, nan)));
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.5f, nan)));
  // Depths clamped to 0 may equal a stored 0: not provably hidden.
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, -1.0f)));
}

TEST_F(DepthBoundsTest, PausesWhereNothingIsHiddenAndTriesAgainLater) {
  fill(0.25f);
  int hidden = 0;
  for (int i = 0; i < 256; ++i) hidden += bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.1f));
  EXPECT_EQ(hidden, 0);
  for (int i = 0; i < 4096; ++i) hidden += bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.5f));
  EXPECT_EQ(hidden, 0);  // paused
  EXPECT_TRUE(bounds_.hides(key_, fb_, box(0, 0, 7, 7, 0.5f)));
}

TEST_F(DepthBoundsTest, LeavesLargeTrianglesToTheFill) {
  fill(0.25f);
  EXPECT_TRUE(bounds_.hides(key_, fb_, box(0, 0, 23, 23, 0.5f)));
  EXPECT_FALSE(bounds_.hides(key_, fb_, box(0, 0, 24, 23, 0.5f)));
}

TEST_F(DepthBoundsTest, UsableOnlyForTestsThatLowerDepthAndWriteNothingElse) {
  EXPECT_TRUE(DepthBounds::usable(key_, fb_));
  key_.depth_func = GL_LEQUAL;
  EXPECT_TRUE(DepthBounds::usable(key_, fb_));
  for (GLenum func : {GL_GREATER, GL_GEQUAL, GL_ALWAYS, GL_NOTEQUAL, GL_EQUAL, GL_NEVER}) {
    key_.depth_func = func;
    EXPECT_FALSE(DepthBounds::usable(key_, fb_)) << func;
  }
  key_.depth_func = GL_LESS;
  key_.stencil_test = true;  // a zfail operation writes the stencil
  EXPECT_FALSE(DepthBounds::usable(key_, fb_));
  key_.stencil_test = false;
  key_.depth_test = false;
  EXPECT_FALSE(DepthBounds::usable(key_, fb_));
  key_.depth_test = true;
  Framebuffer z16;
  z16.resize(8, 8, DepthFormat::kZ16);
  EXPECT_FALSE(DepthBounds::usable(key_, z16));
}

}  // namespace
}  // namespace fgltest
