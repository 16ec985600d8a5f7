// Xlib and MIT-SHM reached through dlopen()/dlsym(): libfixedgl.so must not
// need libX11 (headless OSMesa programs run without X), so X is loaded the
// first time a GLX function needs it. The X11 headers give only the types.
#pragma once

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

namespace fgl::glx {

// FGL_XLIB(return type, name, parameters): the libX11 functions used.
#define FGL_XLIB_FUNCTIONS(FGL_XLIB)                                                        \
  FGL_XLIB(int, XSync, (Display*, Bool))                                                    \
  FGL_XLIB(unsigned long, XNextRequest, (Display*))                                         \
  FGL_XLIB(int, XFlush, (Display*))                                                         \
  FGL_XLIB(int, XFree, (void*))                                                             \
  FGL_XLIB(int, XDefaultScreen, (Display*))                                                 \
  FGL_XLIB(int, XScreenCount, (Display*))                                                   \
  FGL_XLIB(Window, XRootWindow, (Display*, int))                                            \
  FGL_XLIB(XErrorHandler, XSetErrorHandler, (XErrorHandler))                                \
  FGL_XLIB(XVisualInfo*, XGetVisualInfo, (Display*, long, XVisualInfo*, int*))              \
  FGL_XLIB(Status, XGetGeometry,                                                            \
           (Display*, Drawable, Window*, int*, int*, unsigned*, unsigned*, unsigned*,       \
            unsigned*))                                                                     \
  FGL_XLIB(Status, XGetWindowAttributes, (Display*, Window, XWindowAttributes*))            \
  FGL_XLIB(Bool, XQueryExtension, (Display*, const char*, int*, int*, int*))                \
  FGL_XLIB(GC, XCreateGC, (Display*, Drawable, unsigned long, XGCValues*))                  \
  FGL_XLIB(int, XFreeGC, (Display*, GC))                                                    \
  FGL_XLIB(Pixmap, XCreatePixmap, (Display*, Drawable, unsigned, unsigned, unsigned))       \
  FGL_XLIB(int, XFreePixmap, (Display*, Pixmap))                                            \
  FGL_XLIB(XImage*, XCreateImage,                                                           \
           (Display*, Visual*, unsigned, int, int, char*, unsigned, unsigned, int, int))    \
  FGL_XLIB(int, XPutImage,                                                                  \
           (Display*, Drawable, GC, XImage*, int, int, int, int, unsigned, unsigned))       \
  FGL_XLIB(XImage*, XGetImage,                                                              \
           (Display*, Drawable, int, int, unsigned, unsigned, unsigned long, int))          \
  FGL_XLIB(XFontStruct*, XQueryFont, (Display*, XID))                                       \
  FGL_XLIB(int, XFreeFontInfo, (char**, XFontStruct*, int))                                 \
  FGL_XLIB(int, XSetForeground, (Display*, GC, unsigned long))                              \
  FGL_XLIB(int, XFillRectangle, (Display*, Drawable, GC, int, int, unsigned, unsigned))     \
  FGL_XLIB(int, XDrawString16, (Display*, Drawable, GC, int, int, const XChar2b*, int))

// The MIT-SHM functions of libXext.
#define FGL_XEXT_FUNCTIONS(FGL_XLIB)                                                        \
  FGL_XLIB(Bool, XShmQueryExtension, (Display*))                                            \
  FGL_XLIB(XImage*, XShmCreateImage,                                                        \
           (Display*, Visual*, unsigned, int, char*, XShmSegmentInfo*, unsigned, unsigned)) \
  FGL_XLIB(Bool, XShmAttach, (Display*, XShmSegmentInfo*))                                  \
  FGL_XLIB(Bool, XShmDetach, (Display*, XShmSegmentInfo*))                                  \
  FGL_XLIB(Bool, XShmPutImage,                                                              \
           (Display*, Drawable, GC, XImage*, int, int, int, int, unsigned, unsigned, Bool))

struct Xlib {
#define FGL_XLIB_POINTER(ret, name, params) ret(*name) params = nullptr;
  FGL_XLIB_FUNCTIONS(FGL_XLIB_POINTER)
  FGL_XEXT_FUNCTIONS(FGL_XLIB_POINTER)
#undef FGL_XLIB_POINTER
  bool has_shm = false;  // libXext loaded with every MIT-SHM function
};

// libX11 (and libXext when present), loaded once; nullptr when libX11 cannot
// be loaded, which every GLX entry point treats as "no display".
const Xlib* xlib();

// Catches the X errors of the requests made during its lifetime instead of
// letting Xlib's default handler exit the program (a window destroyed under
// a context, a MIT-SHM attach refused by a remote server). The constructor
// and destructor XSync so that exactly those requests are covered. Xlib's
// handler is process-wide; traps nest but do not run on two threads at once.
class ErrorTrap {
 public:
  ErrorTrap(const Xlib& x, Display* dpy);
  ~ErrorTrap();
  ErrorTrap(const ErrorTrap&) = delete;
  ErrorTrap& operator=(const ErrorTrap&) = delete;
  // Whether an error arrived (syncs first, so that it has).
  bool failed();

 private:
  const Xlib& x_;
  Display* dpy_;
  XErrorHandler previous_;
  int errors_before_;
};

// GLX's error numbers (glxproto.h) and the minor opcodes of the requests
// whose errors FixedGL reports as X errors.
constexpr int kGlxBadContext = 0;
constexpr int kGlxBadDrawable = 2;
constexpr int kGlxBadFBConfig = 9;
constexpr int kGlxBadWindow = 12;
constexpr int kGlxMakeCurrentRequest = 5;                // X_GLXMakeCurrent
constexpr int kGlxCopyContextRequest = 10;               // X_GLXCopyContext
constexpr int kGlxSwapBuffersRequest = 11;               // X_GLXSwapBuffers
constexpr int kGlxVendorPrivateRequest = 16;             // extensions' requests without a reply
constexpr int kGlxVendorPrivateWithReplyRequest = 17;    // and with one
constexpr int kGlxCreateNewContextRequest = 24;          // X_GLXCreateNewContext
constexpr int kGlxMakeContextCurrentRequest = 26;        // X_GLXMakeContextCurrent
constexpr int kGlxGetDrawableAttributesRequest = 29;     // X_GLXGetDrawableAttributes
constexpr int kGlxDestroyWindowRequest = 32;             // X_GLXDestroyWindow

// How GLX reports the error of a call that returns nothing: an X error
// event given to the program's error handler as if the server had sent it
// (Mesa's __glXSendError). A GLX error's code counts from the server's GLX
// error base; every error carries GLX's major opcode and `minor_opcode`.
// With Xlib's default handler the program exits, as under Mesa.
void send_x_error(const Xlib& x, Display* dpy, int code, bool glx_error, XID resource,
                  int minor_opcode);

}  // namespace fgl::glx
