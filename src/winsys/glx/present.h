// Presentation: RGBA8 images with row 0 on top, put into an X drawable with
// XShmPutImage when the server offers MIT-SHM (Xvfb does), else XPutImage,
// converted to the visual's pixel layout through its masks.
#pragma once

#include <cstdint>

#include "winsys/glx/xlib.h"

namespace fgl::glx {

class Presenter {
 public:
  Presenter(const Xlib& x, Display* dpy, Drawable target, Visual* visual, int depth);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // False when X refused (the drawable is gone): the caller reports it.
  bool put(const uint8_t* rgba, int width, int height);

 private:
  bool ensure_image(int width, int height);
  bool create_shm_image(int width, int height);
  bool create_plain_image(int width, int height);
  void destroy_image();
  void convert(const uint8_t* rgba);

  const Xlib& x_;
  Display* dpy_;
  Drawable target_;
  Visual* visual_;
  int depth_;
  GC gc_ = nullptr;
  XImage* image_ = nullptr;
  XShmSegmentInfo shm_{};
  bool shm_attached_ = false;
  bool try_shm_;
};

// FIXEDGL_CAPTURE=DIR: writes the frame as DIR/frame_NNNNN.ppm (binary P6),
// numbered across the process, for tests to compare.
void capture_frame(const uint8_t* rgba, int width, int height);

}  // namespace fgl::glx
