// Vertex-array scenes: glDrawArrays, glDrawElements (every index type),
// glDrawRangeElements and glArrayElement, with strides, component types and
// sizes, lit and unlit. Array draws reach llvmpipe differently from
// glBegin/glEnd (no vbo batching; indexed draws decompose quads without the
// pass-through rectangle pairs), which these scenes pin down.
#include "scene.h"
#include "scene_util.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using namespace scene;

constexpr float kPi = 3.14159265358979f;

// Interleaved position (3 floats), normal (3 floats), colour (4 ubytes).
struct PackedVertex {
  float pos[3];
  float normal[3];
  uint8_t color[4];
};

// A UV sphere as freeglut draws it: one strip of indices per stack.
struct Sphere {
  std::vector<PackedVertex> vertices;
  std::vector<std::vector<GLushort>> strips;
};

Sphere make_sphere(int slices, int stacks) {
  Sphere s;
  for (int i = 0; i <= stacks; ++i) {
    const float t = kPi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float p = 2.0f * kPi * float(j) / float(slices);
      const float x = std::sin(t) * std::cos(p), y = std::cos(t), z = std::sin(t) * std::sin(p);
      s.vertices.push_back({{x, y, z},
                            {x, y, z},
                            {uint8_t(128 + 127 * x), uint8_t(128 + 127 * y), uint8_t(200 * (i % 2)), 255}});
    }
  }
  for (int i = 0; i < stacks; ++i) {
    std::vector<GLushort> strip;
    for (int j = 0; j <= slices; ++j) {
      strip.push_back(GLushort((i + 1) * (slices + 1) + j));
      strip.push_back(GLushort(i * (slices + 1) + j));
    }
    s.strips.push_back(strip);
  }
  return s;
}

void perspective(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0.0f, 0.0f, -3.0f);
  gl.Rotatef(25.0f, 1.0f, 0.5f, 0.0f);
  gl.Enable(GL_DEPTH_TEST);
}

void bind_sphere(const GLDispatch& gl, const Sphere& s, bool colors) {
  const GLsizei stride = sizeof(PackedVertex);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, stride, s.vertices[0].pos);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.NormalPointer(GL_FLOAT, stride, s.vertices[0].normal);
  if (colors) {
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, stride, s.vertices[0].color);
  }
}

void unbind(const GLDispatch& gl) {
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.DisableClientState(GL_COLOR_ARRAY);
}

void lit_setup(const GLDispatch& gl, bool color_material) {
  const GLfloat dir[4] = {0.4f, 0.8f, 1.0f, 0.0f}, spec[4] = {1, 1, 1, 1};
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  gl.Materialfv(GL_FRONT, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT, GL_SHININESS, 25.0f);
  if (color_material) gl.Enable(GL_COLOR_MATERIAL);
}

void unlit(const GLDispatch& gl) {
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_COLOR_MATERIAL);
}

// freeglut's glutSolidSphere: glDrawElements(GL_TRIANGLE_STRIP, ushort).
void sphere_elements(const GLDispatch& gl, int w, int h, bool lit) {
  static const Sphere s = make_sphere(24, 16);
  perspective(gl, w, h);
  clear_all(gl, 0.1f, 0.1f, 0.15f, 1.0f);
  if (lit) lit_setup(gl, true);
  bind_sphere(gl, s, true);
  for (const auto& strip : s.strips)
    gl.DrawElements(GL_TRIANGLE_STRIP, GLsizei(strip.size()), GL_UNSIGNED_SHORT, strip.data());
  unbind(gl);
  unlit(gl);
}

// The same grid of smooth quads three ways: glDrawArrays (linear), and
// glDrawElements with ubyte and uint indices (indexed).
void quad_grid(const GLDispatch& gl, int w, int h, int how) {
  std::vector<float> pos;
  std::vector<float> col;
  const int n = 6;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x0 = -0.9f + 0.3f * float(i), y0 = -0.9f + 0.3f * float(j);
      const float xs[4] = {x0, x0 + 0.27f, x0 + 0.3f, x0 - 0.02f};
      const float ys[4] = {y0, y0 + 0.03f, y0 + 0.29f, y0 + 0.26f};
      for (int k = 0; k < 4; ++k) {
        pos.insert(pos.end(), {xs[k], ys[k], 0.1f * float(k)});
        col.insert(col.end(), {float(k == 0), float(k == 1), float(k == 2), 1.0f});
      }
    }
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, pos.data());
  gl.ColorPointer(4, GL_FLOAT, 0, col.data());
  const GLsizei count = GLsizei(pos.size() / 3);
  if (how == 0) {
    gl.DrawArrays(GL_QUADS, 0, count);
  } else if (how == 1) {
    std::vector<GLubyte> idx;
    for (GLsizei i = 0; i < count; ++i) idx.push_back(GLubyte(i));
    gl.DrawElements(GL_QUADS, count, GL_UNSIGNED_BYTE, idx.data());
  } else {
    std::vector<GLuint> idx;
    for (GLsizei i = 0; i < count; ++i) idx.push_back(GLuint(i));
    gl.DrawRangeElements(GL_QUADS, 0, GLuint(count - 1), count, GL_UNSIGNED_INT, idx.data());
  }
  unbind(gl);
}

// Component types and sizes: short 2D positions, double positions, byte and
// short normals (SNORM), ubyte, ushort and uint colours (UNORM), lit.
void types_mix(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  lit_setup(gl, true);
  const GLdouble pos[] = {-1, -1, 0, 1, -1, 0.2, 1, 1, 0, -1, 1, -0.3, 0, 0, 0.8, 0.5, -0.6, 0.1};
  const GLbyte nrm[] = {0, 0, 127, 40, 40, 100, -128, 20, 90, 10, -100, 80, 0, 127, 0, 64, 64, 64};
  const GLushort col[] = {65535, 0, 0, 65535, 0, 65535, 0, 65535, 0, 0, 65535, 65535,
                          40000, 40000, 0, 65535, 1234, 60000, 30000, 65535};
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_DOUBLE, 0, pos);
  gl.NormalPointer(GL_BYTE, 0, nrm);
  gl.ColorPointer(4, GL_UNSIGNED_SHORT, 0, col);
  gl.DrawArrays(GL_TRIANGLE_FAN, 0, 5);
  const GLshort spos[] = {-1, 0, 0, -1, 1, 0, 0, 1};
  const GLuint ucol[] = {4294967295u, 0, 2147483648u, 1000000000u, 3000000000u,
                         123456789u, 77u, 4000000000u, 2500000000u, 16777217u};
  const GLshort snrm[] = {0, 0, 32767, 10000, -20000, 30000, -32768, 0, 16000, 0, 32767, 0};
  gl.VertexPointer(2, GL_SHORT, 0, spos);
  gl.NormalPointer(GL_SHORT, 0, snrm);
  gl.ColorPointer(3, GL_UNSIGNED_INT, 8, ucol);  // stride 8: every other colour word pair
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  unbind(gl);
  unlit(gl);
}

// glArrayElement inside glBegin/glEnd replays through the immediate commands.
void array_element(const GLDispatch& gl, int w, int h) {
  static const Sphere s = make_sphere(12, 8);
  perspective(gl, w, h);
  clear_all(gl, 0.2f, 0.0f, 0.0f, 1.0f);
  lit_setup(gl, true);
  bind_sphere(gl, s, true);
  for (const auto& strip : s.strips) {
    gl.Begin(GL_TRIANGLE_STRIP);
    for (GLushort i : strip) gl.ArrayElement(i);
    gl.End();
  }
  unbind(gl);
  unlit(gl);
}

// Strided positions crossing the near plane, so the pipeline path runs.
void clipped_arrays(const GLDispatch& gl, int w, int h) {
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-1, 1, -1, 1, 1, 5);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_all(gl, 0.0f, 0.1f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  struct V {
    float x, y, z, pad;
    float r, g, b;
  };
  const V v[] = {{-2, -1, -0.5f, 0, 1, 0, 0}, {2, -1, -3, 0, 0, 1, 0}, {2, 1, -3, 0, 0, 0, 1},
                 {-2, 1, -0.5f, 0, 1, 1, 0},  {0, 0, -4, 0, 1, 0, 1},  {1, -2, -2, 0, 0, 1, 1}};
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, sizeof(V), &v[0].x);
  gl.ColorPointer(3, GL_FLOAT, sizeof(V), &v[0].r);
  gl.DrawArrays(GL_QUADS, 0, 4);
  const GLubyte idx[] = {0, 1, 2, 3, 4, 5, 3, 1};
  gl.DrawElements(GL_TRIANGLE_FAN, 6, GL_UNSIGNED_BYTE, idx);
  gl.DrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, idx);
  unbind(gl);
}

// glMultiDrawArrays and glMultiDrawElements over the quad grid's vertices:
// strips of different lengths, an empty range in the middle.
void multi_draw(const GLDispatch& gl, int w, int h, bool elements) {
  std::vector<float> pos;
  const int n = 8;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i)
      for (int k = 0; k < 2; ++k)
        pos.insert(pos.end(), {-0.95f + 0.23f * float(i) + 0.03f * float(j),
                               -0.9f + 0.22f * float(j) + 0.2f * float(k), 0.1f * float(i % 3)});
  std::vector<float> col;
  for (size_t v = 0; v < pos.size() / 3; ++v)
    col.insert(col.end(), {float(v % 3) * 0.5f, float(v % 5) * 0.25f, float(v % 7) / 6.0f, 1.0f});
  gl.Viewport(0, 0, w, h);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, pos.data());
  gl.ColorPointer(4, GL_FLOAT, 0, col.data());
  const int per_row = 2 * (n + 1);
  std::vector<GLint> first;
  std::vector<GLsizei> count;
  std::vector<std::vector<GLushort>> idx(n);
  std::vector<const GLvoid*> idx_ptr;
  for (int j = 0; j < n; ++j) {
    first.push_back(j * per_row);
    count.push_back(j == 3 ? 0 : per_row - 2 * (j % 3));
    for (int v = 0; v < count.back(); ++v) idx[size_t(j)].push_back(GLushort(j * per_row + v));
    idx_ptr.push_back(idx[size_t(j)].data());
  }
  if (elements) {
    // The empty range gets a valid pointer; then the same call again, offset
    // in depth, with a null pointer for an empty range, which Mesa skips whole.
    static const GLushort unused = 0;
    idx_ptr[3] = &unused;
    gl.MultiDrawElements(GL_TRIANGLE_STRIP, count.data(), GL_UNSIGNED_SHORT, idx_ptr.data(), n);
    idx_ptr[3] = nullptr;
    gl.DepthFunc(GL_ALWAYS);
    gl.MultiDrawElements(GL_TRIANGLES, count.data(), GL_UNSIGNED_SHORT, idx_ptr.data(), n);
    gl.DepthFunc(GL_LESS);
  } else {
    gl.MultiDrawArrays(GL_TRIANGLE_STRIP, first.data(), count.data(), n);
  }
  gl.Disable(GL_DEPTH_TEST);
  unbind(gl);
}

// glInterleavedArrays in each colour/normal format, one fan per format, lit
// where the format has normals; the last one with an explicit stride.
void interleaved(const GLDispatch& gl, int w, int h) {
  perspective(gl, w, h);
  clear_all(gl, 0.05f, 0.05f, 0.1f, 1.0f);
  // A hexagonal fan of 8 vertices around (cx, cy), written in `format`'s layout.
  struct Block {
    std::vector<float> data;
    GLsizei stride_floats;
  };
  auto make_block = [](GLenum format, float cx, float cy, GLsizei pad) {
    Block b;
    for (int v = 0; v < 8; ++v) {
      const float a = v == 0 ? 0.0f : 2.0f * kPi * float(v - 1) / 6.0f;
      const float r = v == 0 ? 0.0f : 0.45f;
      const float x = cx + r * std::cos(a), y = cy + r * std::sin(a), z = 0.2f * std::sin(3.0f * a);
      const float nx = 0.3f * std::cos(a) * (v > 0), ny = 0.3f * std::sin(a) * (v > 0), nz = 1.0f;
      const float cr = 0.2f + 0.1f * float(v), cg = 1.0f - 0.1f * float(v), cb = 0.5f;
      std::vector<float> t2 = {0.25f, 0.75f}, t4 = {0.25f, 0.75f, 0.0f, 1.0f};
      std::vector<float> c3 = {cr, cg, cb}, c4 = {cr, cg, cb, 1.0f}, n3 = {nx, ny, nz};
      std::vector<float> v3 = {x, y, z}, v4 = {2.0f * x, 2.0f * y, 2.0f * z, 2.0f};
      float ub;  // four unsigned bytes in one float's room
      const uint8_t bytes[4] = {uint8_t(cr * 255), uint8_t(cg * 255), uint8_t(cb * 255), 255};
      std::memcpy(&ub, bytes, 4);
      std::vector<std::vector<float>> parts;
      switch (format) {
        case GL_C4UB_V3F: parts = {{ub}, v3}; break;
        case GL_C3F_V3F: parts = {c3, v3}; break;
        case GL_N3F_V3F: parts = {n3, v3}; break;
        case GL_C4F_N3F_V3F: parts = {c4, n3, v3}; break;
        case GL_T2F_C4UB_V3F: parts = {t2, {ub}, v3}; break;
        case GL_T2F_C3F_V3F: parts = {t2, c3, v3}; break;
        case GL_T2F_C4F_N3F_V3F: parts = {t2, c4, n3, v3}; break;
        default: parts = {t4, c4, n3, v4}; break;  // GL_T4F_C4F_N3F_V4F
      }
      b.stride_floats = pad;
      for (const auto& part : parts) {
        b.data.insert(b.data.end(), part.begin(), part.end());
        b.stride_floats += GLsizei(part.size());
      }
      b.data.insert(b.data.end(), size_t(pad), -7.0f);  // never read
    }
    return b;
  };
  const GLenum formats[] = {GL_C4UB_V3F,    GL_C3F_V3F,         GL_N3F_V3F,
                            GL_C4F_N3F_V3F, GL_T2F_C4UB_V3F,    GL_T2F_C3F_V3F,
                            GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
  gl.Color4f(0.9f, 0.6f, 0.3f, 1.0f);
  for (int f = 0; f < 8; ++f) {
    const bool explicit_stride = f == 7;
    const Block b = make_block(formats[f], -1.1f + 0.75f * float(f % 4), -0.45f + 0.9f * float(f / 4),
                               explicit_stride ? 2 : 0);
    const bool lit = formats[f] == GL_N3F_V3F || formats[f] == GL_C4F_N3F_V3F || f >= 6;
    if (lit) lit_setup(gl, true);
    gl.InterleavedArrays(formats[f], explicit_stride ? GLsizei(b.stride_floats * 4) : 0,
                         b.data.data());
    gl.DrawArrays(GL_TRIANGLE_FAN, 0, 8);
    unlit(gl);
  }
  gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  unbind(gl);
}

}  // namespace

// Arrays and indices from buffer objects (GL 1.5): interleaved positions,
// normals and colours in one buffer at an offset, indices in another,
// updated with glBufferSubData and through glMapBuffer between draws, a
// client array mixed in, lit, drawn with glDrawElements and glDrawArrays.
void buffer_objects(const GLDispatch& gl, int w, int h) {
  setup_frustum(gl, w, h, 0.5, 0.5, 1.0, 10.0);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Enable(GL_COLOR_MATERIAL);
  constexpr int kN = 9;  // grid of kN x kN vertices
  std::vector<GLfloat> interleaved;  // x y z, nx ny nz, r g b
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const float x = -1.0f + 2.0f * float(i) / (kN - 1), y = -1.0f + 2.0f * float(j) / (kN - 1);
      const float z = 0.3f * std::sin(2.0f * x) * std::cos(2.0f * y);
      interleaved.insert(interleaved.end(), {x, y, z, -0.6f * std::cos(2.0f * x), 0.3f, 1.0f,
                                             0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.8f});
    }
  std::vector<GLushort> indices;
  for (int j = 0; j + 1 < kN; ++j)
    for (int i = 0; i + 1 < kN; ++i) {
      const GLushort a = GLushort(j * kN + i);
      indices.insert(indices.end(), {a, GLushort(a + 1), GLushort(a + kN), GLushort(a + 1),
                                     GLushort(a + kN + 1), GLushort(a + kN)});
    }
  GLuint buffers[2] = {0, 0};
  gl.GenBuffers(2, buffers);
  const GLsizei stride = 9 * sizeof(GLfloat);
  const size_t lead = 64;  // the data starts at an offset into the buffer
  gl.BindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(lead + interleaved.size() * sizeof(GLfloat)), nullptr,
                GL_STATIC_DRAW);
  gl.BufferSubData(GL_ARRAY_BUFFER, GLintptr(lead), GLsizeiptr(interleaved.size() * sizeof(GLfloat)),
                   interleaved.data());
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLushort)),
                indices.data(), GL_STATIC_DRAW);
  auto offset = [](size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, stride, offset(lead));
  gl.NormalPointer(GL_FLOAT, stride, offset(lead + 3 * sizeof(GLfloat)));
  gl.ColorPointer(3, GL_FLOAT, stride, offset(lead + 6 * sizeof(GLfloat)));
  gl.Translatef(-0.55f, 0.0f, -4.0f);
  gl.Rotatef(-40.0f, 1.0f, 0.0f, 0.0f);
  gl.Scalef(0.5f, 0.5f, 0.5f);
  gl.DrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_SHORT, offset(0));
  // Rewrite some colours through a mapping, then draw half the indices again.
  auto* mapped = static_cast<GLfloat*>(gl.MapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  if (mapped) {
    GLfloat* v = reinterpret_cast<GLfloat*>(reinterpret_cast<char*>(mapped) + lead);
    for (int k = 0; k < kN * kN; k += 2) v[k * 9 + 6] = 1.0f, v[k * 9 + 7] = 0.1f;
    gl.UnmapBuffer(GL_ARRAY_BUFFER);
  }
  gl.LoadIdentity();
  gl.Translatef(0.55f, 0.0f, -4.0f);
  gl.Rotatef(30.0f, 0.0f, 1.0f, 0.0f);
  gl.Scalef(0.5f, 0.5f, 0.5f);
  gl.DrawElements(GL_TRIANGLES, GLsizei(indices.size() / 2), GL_UNSIGNED_SHORT,
                  offset(indices.size()));  // the second half, by byte offset
  // A client colour array beside buffer positions, with glDrawArrays.
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  std::vector<GLfloat> colors(kN * kN * 3, 0.9f);
  gl.ColorPointer(3, GL_FLOAT, 0, colors.data());
  gl.Translatef(0.0f, 0.0f, 0.5f);
  gl.DrawArrays(GL_POINTS, 0, kN * kN);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.DisableClientState(GL_COLOR_ARRAY);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl.DeleteBuffers(2, buffers);
  gl.Disable(GL_COLOR_MATERIAL);
  gl.Disable(GL_LIGHT0);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_DEPTH_TEST);
}

// Arrays at offset 0 of a buffer object (a null pointer is a valid offset
// there): a store created empty and filled through glMapBuffer, the
// pointers given while it is mapped (as piglit's drawarrays-vertex-count
// does), drawn by glDrawArrays, glArrayElement, glDrawRangeElements and
// glMultiDrawElements with indices at offset 0 of an element buffer.
void buffer_objects_offset_zero(const GLDispatch& gl, int w, int h) {
  setup_ndc(gl, w, h);
  clear_all(gl, 0.0f, 0.0f, 0.0f, 1.0f);
  constexpr int kN = 24;  // vertices of a zig-zag strip
  const GLsizeiptr position_bytes = kN * 2 * sizeof(GLfloat);
  GLuint buffer = 0;
  gl.GenBuffers(1, &buffer);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.BufferData(GL_ARRAY_BUFFER, position_bytes + kN * 4 * sizeof(GLfloat), nullptr, GL_STREAM_DRAW);
  auto* data = static_cast<GLfloat*>(gl.MapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  gl.VertexPointer(2, GL_FLOAT, 0, nullptr);
  gl.ColorPointer(4, GL_FLOAT, 0, reinterpret_cast<const void*>(position_bytes));
  if (data) {
    for (int i = 0; i < kN; ++i) {
      data[2 * i] = -0.9f + 1.8f * float(i / 2) / (kN / 2 - 1);
      data[2 * i + 1] = i % 2 ? -0.2f : -0.8f;
      const Color c = palette(i);
      GLfloat* rgba = data + 2 * kN + 4 * i;
      rgba[0] = c.r, rgba[1] = c.g, rgba[2] = c.b, rgba[3] = 1.0f;
    }
    gl.UnmapBuffer(GL_ARRAY_BUFFER);
  }
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, kN);
  gl.Translatef(0.0f, 0.7f, 0.0f);
  gl.Begin(GL_LINE_STRIP);
  for (int i = 0; i < kN; ++i) gl.ArrayElement(i);
  gl.End();
  gl.Translatef(0.0f, 0.45f, 0.0f);
  const GLubyte indices[] = {0, 1, 2, 3, 4, 5, 10, 11, 12, 13};
  gl.PointSize(3.0f);
  gl.DrawRangeElements(GL_POINTS, 0, 13, 10, GL_UNSIGNED_BYTE, indices);
  gl.PointSize(1.0f);
  // Indices from an element buffer: glMultiDrawElements with the first
  // draw's indices at offset 0, a null pointer there.
  GLuint element_buffer = 0;
  gl.GenBuffers(1, &element_buffer);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, element_buffer);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
  const GLsizei counts[2] = {6, 4};
  const GLvoid* const offsets[2] = {nullptr, reinterpret_cast<const void*>(6)};
  gl.Translatef(0.05f, -1.3f, 0.0f);
  gl.MultiDrawElements(GL_LINES, counts, GL_UNSIGNED_BYTE, offsets, 2);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl.DeleteBuffers(1, &element_buffer);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_COLOR_ARRAY);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl.DeleteBuffers(1, &buffer);
}

void add_array_scenes(std::vector<Scene>& scenes) {
  scenes.push_back(make("array_buffer_objects", 128, 96, buffer_objects));
  scenes.push_back(make("array_buffer_offset_zero", 96, 96, buffer_objects_offset_zero));
  scenes.push_back(make("array_sphere_elements_unlit", 96, 96, [](const GLDispatch& gl, int w, int h) {
    sphere_elements(gl, w, h, false);
  }));
  scenes.push_back(make("array_sphere_elements_lit", 96, 96, [](const GLDispatch& gl, int w, int h) {
    sphere_elements(gl, w, h, true);
  }));
  scenes.push_back(make("array_quads_drawarrays", 96, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 0);
  }));
  scenes.push_back(make("array_quads_elements_ubyte", 96, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 1);
  }));
  scenes.push_back(make("array_quads_range_uint", 96, 96, [](const GLDispatch& gl, int w, int h) {
    quad_grid(gl, w, h, 2);
  }));
  scenes.push_back(make("array_types_mix", 96, 96, types_mix));
  scenes.push_back(make("array_element_lit", 96, 96, array_element));
  scenes.push_back(make("array_clipped", 96, 96, clipped_arrays));
  scenes.push_back(make("array_multidraw_arrays", 96, 96, [](const GLDispatch& gl, int w, int h) {
    multi_draw(gl, w, h, false);
  }));
  scenes.push_back(make("array_multidraw_elements", 96, 96, [](const GLDispatch& gl, int w, int h) {
    multi_draw(gl, w, h, true);
  }));
  scenes.push_back(make("array_interleaved_formats", 128, 96, interleaved));
}
