// Google Benchmark microbenchmarks of FixedGL's hot kernels, linked with the
// library's objects (fixedgl_core), so internal functions are callable.
// State is set through the public GL API on a FixedGL OSMesa context (the
// way a program sets it), then the kernel under test is called directly:
//
//   BM_VertexSubmission  glBegin/glNormal3f/glVertex3f/glEnd through the API.
//                        GL_POINTS are batched exactly like triangles but not
//                        drawn yet (README, "Not yet"), so this is the API and
//                        Mesa-style batching alone, without the vertex stage.
//   BM_LightVertex       LightingSetup::light_vertex, one vertex per item.
//   BM_TriangleSetup     raster::draw_triangle on ~1 px triangles: setup cost.
//   BM_SmallTriangleFill raster::draw_triangle on ~18-pixel triangles.
//   BM_SpanFill          raster::draw_triangle on two triangles covering a
//                        256x256 target: per-pixel cost, items are pixels.
//
// Run by scripts/bench (not by ctest): build/bench/fixedgl_kernels.
#include <benchmark/benchmark.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <vector>

#include "numerics/numerics.h"
#include "raster/framebuffer.h"
#include "raster/rasterizer.h"
#include "state/context.h"
#include "tnl/lighting.h"

namespace {

constexpr int kSize = 256;

// A current FixedGL context drawing into its own RGBA buffer.
class CurrentContext {
 public:
  CurrentContext() : buffer_(size_t(kSize) * kSize) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize);
  }
  ~CurrentContext() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;
  fgl::Context& internal() { return *fgl::current_context(); }

 private:
  std::vector<uint32_t> buffer_;
  OSMesaContext ctx_;
};

// --- Vertex submission --------------------------------------------------------

void BM_VertexSubmission(benchmark::State& state) {
  CurrentContext context;
  const int vertices = int(state.range(0));
  for (auto _ : state) {
    glBegin(GL_POINTS);
    for (int i = 0; i < vertices; ++i) {
      const float t = float(i) * 1e-3f;
      glNormal3f(t, 0.0f, 1.0f);
      glVertex3f(t, -t, 0.5f);
    }
    glEnd();
  }
  glFinish();
  state.SetItemsProcessed(state.iterations() * vertices);
}
BENCHMARK(BM_VertexSubmission)->Arg(3000)->Arg(30000);

// --- Lighting per vertex -------------------------------------------------------

// Lights 0..lights-1: directional, positional and spot in turn, all with
// specular; optionally local viewer and two-sided.
void set_up_lights(int lights, bool local_viewer_two_sided) {
  glEnable(GL_LIGHTING);
  for (int i = 0; i < lights; ++i) {
    const GLenum id = GLenum(GL_LIGHT0 + i);
    const float position[4] = {1.0f + float(i), 1.0f, 2.0f, i % 3 == 0 ? 0.0f : 1.0f};
    const float white[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glLightfv(id, GL_POSITION, position);
    glLightfv(id, GL_DIFFUSE, white);
    glLightfv(id, GL_SPECULAR, white);
    if (i % 3 == 2) glLightf(id, GL_SPOT_CUTOFF, 40.0f);
    glEnable(id);
  }
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer_two_sided);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, local_viewer_two_sided);
}

void BM_LightVertex(benchmark::State& state) {
  CurrentContext context;
  set_up_lights(int(state.range(0)), state.range(1) != 0);
  fgl::Context& ctx = context.internal();
  ctx.validate();
  const fgl::tnl::LightingSetup setup = fgl::tnl::setup_lighting(ctx);
  fgl::tnl::MaterialCache cache;
  const fgl::tnl::MaterialProducts& material =
      cache.get(setup, ctx.lighting.material, fgl::Vec4{1.0f, 1.0f, 1.0f, 1.0f});
  // Distinct normals, so no result is reused.
  std::vector<fgl::Vec3> normals(1024);
  for (size_t i = 0; i < normals.size(); ++i) {
    const float a = float(i) * 0.01f;
    normals[i] = {std::sin(a), std::cos(a) * 0.5f, 0.8f};
  }
  const fgl::numerics::DenormalsAreZero daz;  // as the vertex stage runs
  fgl::tnl::LitColors out;
  for (auto _ : state) {
    for (const fgl::Vec3& n : normals) {
      const fgl::Vec4 position{n[0], n[1], -n[2], 1.0f};
      setup.light_vertex(setup, position, n, material, out);
      benchmark::DoNotOptimize(out);
    }
  }
  state.SetItemsProcessed(state.iterations() * int64_t(normals.size()));
}
// (lights, local viewer + two-sided)
BENCHMARK(BM_LightVertex)->Args({1, 0})->Args({8, 0})->Args({8, 1});

// --- Triangle setup and span fill ---------------------------------------------

fgl::raster::RasterKey smooth_depth_key() {
  fgl::raster::RasterKey key;
  key.fused_mul_add = fgl::numerics::cpu_has_fma();
  key.depth_test = true;
  key.depth_write = true;
  return key;
}

fgl::raster::RasterVertex raster_vertex(float x, float y, float z, float shade) {
  return {x, y, z, 1.0f, {shade, 0.5f, 1.0f - shade, 1.0f}, {}};
}

struct Target {
  fgl::Framebuffer fb;
  fgl::raster::DrawTarget target;
  Target() {
    fb.resize(kSize, kSize, fgl::DepthFormat::kZ24S8);
    target = {&fb, 0, 0, kSize, kSize};
  }
  // Depth cleared to far, so every fragment passes GL_LESS.
  void clear_depth() { std::fill(fb.depth32.begin(), fb.depth32.end(), 0xffffffu); }
};

// Draws `count` right triangles with legs of `leg` pixels, on a grid of
// `columns` cells `cell` pixels apart at sub-pixel offsets, each a little
// nearer than the last so the depth test keeps passing within a pass;
// items are triangles.
void draw_triangle_grid(benchmark::State& state, int count, int columns, float cell, float leg) {
  Target t;
  const fgl::raster::RasterKey key = smooth_depth_key();
  std::vector<fgl::raster::RasterVertex> v;
  for (int i = 0; i < count; ++i) {
    const float x = float(i % columns) * cell + 0.3f, y = float(i / columns) * cell + 0.2f;
    const float z = 1.0f - float(i) / float(count);
    v.push_back(raster_vertex(x, y, z, 0.2f));
    v.push_back(raster_vertex(x + leg, y, z, 0.5f));
    v.push_back(raster_vertex(x, y + leg, z, 0.8f));
  }
  for (auto _ : state) {
    state.PauseTiming();
    t.clear_depth();
    state.ResumeTiming();
    for (size_t i = 0; i < v.size(); i += 3)
      fgl::raster::draw_triangle(key, t.target, v[i], v[i + 1], v[i + 2]);
  }
  state.SetItemsProcessed(state.iterations() * count);
}

// ~1-pixel triangles: the setup cost.
void BM_TriangleSetup(benchmark::State& state) { draw_triangle_grid(state, 4096, 64, 4.0f, 1.4f); }
BENCHMARK(BM_TriangleSetup);

// Legs of 6 pixels (about 18 pixels, boxes of 6x6): the eight-wide
// edge-function path of the fragment kernels.
void BM_SmallTriangleFill(benchmark::State& state) { draw_triangle_grid(state, 1024, 32, 8.0f, 6.0f); }
BENCHMARK(BM_SmallTriangleFill);

// Two triangles covering the whole target: range 0 flat without depth, 1
// smooth with the depth test, 2 smooth without it (1 - 2 is the depth test's
// share, 2 - 0 the colour interpolation's).
void BM_SpanFill(benchmark::State& state) {
  Target t;
  fgl::raster::RasterKey key = smooth_depth_key();
  key.flat = state.range(0) == 0;
  if (state.range(0) != 1) key.depth_test = key.depth_write = false;
  const float s = float(kSize);
  const fgl::raster::RasterVertex a = raster_vertex(0, 0, 0.5f, 0.1f);
  const fgl::raster::RasterVertex b = raster_vertex(s, 0, 0.4f, 0.5f);
  const fgl::raster::RasterVertex c = raster_vertex(s, s, 0.3f, 0.9f);
  const fgl::raster::RasterVertex d = raster_vertex(0, s, 0.4f, 0.3f);
  for (auto _ : state) {
    state.PauseTiming();
    t.clear_depth();
    state.ResumeTiming();
    fgl::raster::draw_triangle(key, t.target, a, b, c);
    fgl::raster::draw_triangle(key, t.target, a, c, d);
  }
  state.SetItemsProcessed(state.iterations() * kSize * kSize);
}
BENCHMARK(BM_SpanFill)->Arg(0)->Arg(1)->Arg(2);

}  // namespace

BENCHMARK_MAIN();
