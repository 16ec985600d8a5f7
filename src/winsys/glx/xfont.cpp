// glXUseXFont (GLX 1.4 section 3.3.10): one display list per glyph of an X
// font, holding a glBitmap of the glyph as the X server draws it. The
// bitmap's size, origin and advance follow the GLX spec as Mesa's
// src/glx/xfont.c reads it: width rbearing - lbearing, height ascent +
// descent, origin (-lbearing, descent - 1), advance the glyph's width; a
// glyph the font lacks gets an empty bitmap that advances by max_bounds'
// width. The GL calls are the current context's own, so the lists are made
// exactly as the program would make them.
#include <GL/gl.h>

#include <new>
#include <vector>

#include "winsys/glx/backend.h"
#include "winsys/glx/state.h"

namespace fgl::glx {

namespace {

// The metrics of glyph `c`, or nullptr when the font has no such glyph.
// Fonts with one row of glyphs are indexed by the character; "matrix" fonts
// by its high byte (the row) and low byte.
const XCharStruct* glyph_metrics(const XFontStruct& fs, unsigned c) {
  const unsigned rows = fs.max_byte1 - fs.min_byte1 + 1;
  const unsigned columns = fs.max_char_or_byte2 - fs.min_char_or_byte2 + 1;
  const unsigned byte1 = rows == 1 ? 0 : c >> 8, byte2 = rows == 1 ? c : c & 0xff;
  if (byte2 < fs.min_char_or_byte2 || byte2 > fs.max_char_or_byte2) return nullptr;
  if (rows != 1 && (byte1 < fs.min_byte1 || byte1 > fs.max_byte1)) return nullptr;
  if (!fs.per_char) return &fs.min_bounds;  // every glyph has the same metrics
  const unsigned row = rows == 1 ? 0 : byte1 - fs.min_byte1;
  return &fs.per_char[row * columns + (byte2 - fs.min_char_or_byte2)];
}

// The unpack state the bitmaps are made for (rows of whole bytes, most
// significant bit leftmost, nothing skipped), set for the lifetime of the
// object and then restored.
class BitmapUnpackState {
 public:
  BitmapUnpackState() {
    for (size_t i = 0; i < kCount; ++i) {
      glGetIntegerv(kNames[i], &saved_[i]);
      glPixelStorei(kNames[i], kNames[i] == GL_UNPACK_ALIGNMENT ? 1 : 0);
    }
  }
  ~BitmapUnpackState() {
    for (size_t i = 0; i < kCount; ++i) glPixelStorei(kNames[i], saved_[i]);
  }
  BitmapUnpackState(const BitmapUnpackState&) = delete;
  BitmapUnpackState& operator=(const BitmapUnpackState&) = delete;

 private:
  static constexpr size_t kCount = 6;
  static constexpr GLenum kNames[kCount] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,
                                            GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
                                            GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT};
  GLint saved_[kCount] = {};
};

// Draws glyphs into a 1-bit pixmap large enough for any glyph of the font
// and reads them back as GL bitmaps.
class GlyphReader {
 public:
  GlyphReader(const Xlib& x, Display* dpy, const XFontStruct& fs, unsigned width, unsigned height)
      : x_(x), dpy_(dpy) {
    pixmap_ = x_.XCreatePixmap(dpy_, x_.XRootWindow(dpy_, x_.XDefaultScreen(dpy_)), width, height,
                               1);
    XGCValues values{};
    values.font = fs.fid;
    gc_ = x_.XCreateGC(dpy_, pixmap_, GCFont, &values);
  }
  ~GlyphReader() {
    if (gc_) x_.XFreeGC(dpy_, gc_);
    x_.XFreePixmap(dpy_, pixmap_);
  }
  GlyphReader(const GlyphReader&) = delete;
  GlyphReader& operator=(const GlyphReader&) = delete;

  // Glyph `c` drawn with its origin at (-lbearing, ascent), as `height`
  // rows of `row_bytes` bytes, bottom row first (GL's order, X's is top
  // first). False when X gave no image.
  bool read(unsigned c, const XCharStruct& ch, unsigned row_bytes, unsigned height,
            std::vector<GLubyte>& bits) {
    const unsigned width = 8 * row_bytes;
    x_.XSetForeground(dpy_, gc_, 0);
    x_.XFillRectangle(dpy_, pixmap_, gc_, 0, 0, width, height);
    x_.XSetForeground(dpy_, gc_, 1);
    const XChar2b glyph{static_cast<unsigned char>(c >> 8), static_cast<unsigned char>(c)};
    x_.XDrawString16(dpy_, pixmap_, gc_, -ch.lbearing, ch.ascent, &glyph, 1);
    XImage* image = x_.XGetImage(dpy_, pixmap_, 0, 0, width, height, 1, XYPixmap);
    if (!image) return false;
    bits.assign(size_t(row_bytes) * height, 0);
    for (unsigned y = 0; y < height; ++y)
      for (unsigned x = 0; x < width; ++x)
        if (XGetPixel(image, int(x), int(y)))
          bits[size_t(row_bytes) * (height - 1 - y) + x / 8] |= GLubyte(0x80u >> (x % 8));
    XDestroyImage(image);
    return true;
  }

 private:
  const Xlib& x_;
  Display* dpy_;
  Pixmap pixmap_ = None;
  GC gc_ = nullptr;
};

// The list of one glyph: its bitmap, or only its advance.
void compile_glyph(GlyphReader& reader, unsigned c, const XCharStruct* ch,
                   const XCharStruct& missing, GLuint list, std::vector<GLubyte>& bits) {
  const XCharStruct& m = ch ? *ch : missing;
  const int width = m.rbearing - m.lbearing, height = m.ascent + m.descent;
  glNewList(list, GL_COMPILE);
  if (ch && width > 0 && height > 0 &&
      reader.read(c, m, unsigned(width + 7) / 8, unsigned(height), bits))
    glBitmap(width, height, GLfloat(-m.lbearing), GLfloat(m.descent - 1), GLfloat(m.width), 0.0f,
             bits.data());
  else
    glBitmap(0, 0, 0.0f, 0.0f, GLfloat(m.width), 0.0f, nullptr);
  glEndList();
}

void use_x_font(const Xlib& x, Display* dpy, Font font, int first, int count, int list_base) {
  ErrorTrap trap(x, dpy);  // a bad font is BadFont from X: reported as GL's error
  XFontStruct* fs = x.XQueryFont(dpy, font);
  if (!fs || trap.failed()) {
    if (fs) x.XFreeFontInfo(nullptr, fs, 1);
    return backend::record_gl_error(GL_INVALID_VALUE);  // as Mesa's DRI_glXUseXFont
  }
  const int max_width = fs->max_bounds.rbearing - fs->min_bounds.lbearing;
  const int max_height = fs->max_bounds.ascent + fs->max_bounds.descent;
  try {
    GlyphReader reader(x, dpy, *fs, 8 * unsigned(max_width > 0 ? (max_width + 7) / 8 : 1),
                       unsigned(max_height > 0 ? max_height : 1));
    BitmapUnpackState unpack;
    std::vector<GLubyte> bits;
    for (int i = 0; i < count; ++i) {
      const unsigned c = unsigned(first + i);
      compile_glyph(reader, c, glyph_metrics(*fs, c), fs->max_bounds, GLuint(list_base + i),
                    bits);
    }
  } catch (const std::bad_alloc&) {
    backend::record_gl_error(GL_OUT_OF_MEMORY);
  }
  x.XFreeFontInfo(nullptr, fs, 1);
}

}  // namespace

}  // namespace fgl::glx

using namespace fgl::glx;

// Uses the current context and its display; without one it does nothing,
// as Mesa's.
FGL_GLX_EXPORT void glXUseXFont(Font font, int first, int count, int list_base) {
  GLXContext ctx = current_context();
  const Xlib* x = ctx ? x_for(ctx->dpy) : nullptr;
  if (x) use_x_font(*x, ctx->dpy, font, first, count, list_base);
}
