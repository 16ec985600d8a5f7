#include "winsys/glx/present.h"

#include "winsys/glx/state.h"

#include <sys/ipc.h>
#include <sys/shm.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace fgl::glx {

namespace {

// Where an 8-bit channel goes in a pixel with channel mask `mask`.
struct ChannelPlace {
  int drop = 0;   // low bits of the 8-bit value the mask has no room for
  int shift = 0;  // the mask's lowest bit
};

ChannelPlace place_of(unsigned long mask) {
  ChannelPlace p;
  if (mask == 0) return p;
  p.shift = __builtin_ctzl(mask);
  const int bits = __builtin_popcountl(mask);
  p.drop = bits < 8 ? 8 - bits : 0;
  return p;
}

unsigned long pack(const uint8_t* px, const ChannelPlace (&places)[3],
                   const unsigned long (&masks)[3]) {
  unsigned long v = 0;
  for (int i = 0; i < 3; ++i)
    v |= (static_cast<unsigned long>(px[i] >> places[i].drop) << places[i].shift) & masks[i];
  return v;
}

bool native_lsb_first() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace

Presenter::Presenter(const Xlib& x, Display* dpy, Drawable target, Visual* visual, int depth)
    : x_(x), dpy_(dpy), target_(target), visual_(visual), depth_(depth) {
  try_shm_ = x_.has_shm && x_.XShmQueryExtension(dpy_);
}

Presenter::~Presenter() {
  ErrorTrap trap(x_, dpy_);  // the drawable may be gone already
  destroy_image();
  if (gc_) x_.XFreeGC(dpy_, gc_);
}

void Presenter::destroy_image() {
  if (!image_) return;
  if (shm_attached_) {
    x_.XShmDetach(dpy_, &shm_);
    shmdt(shm_.shmaddr);
    shm_attached_ = false;
  }
  XDestroyImage(image_);  // frees a plain image's data; XShmCreateImage's frees none
  image_ = nullptr;
}

bool Presenter::create_shm_image(int width, int height) {
  image_ = x_.XShmCreateImage(dpy_, visual_, unsigned(depth_), ZPixmap, nullptr, &shm_,
                              unsigned(width), unsigned(height));
  if (!image_) return false;
  shm_.shmid = shmget(IPC_PRIVATE, size_t(image_->bytes_per_line) * size_t(height),
                      IPC_CREAT | 0600);
  void* addr = shm_.shmid >= 0 ? shmat(shm_.shmid, nullptr, 0) : reinterpret_cast<void*>(-1);
  bool attached = false;
  if (addr != reinterpret_cast<void*>(-1)) {
    shm_.shmaddr = image_->data = static_cast<char*>(addr);
    shm_.readOnly = False;
    // A remote server cannot attach our segment: it answers with an error.
    ErrorTrap trap(x_, dpy_);
    attached = x_.XShmAttach(dpy_, &shm_) && !trap.failed();
  }
  // Removed now, freed once both sides detach.
  if (shm_.shmid >= 0) shmctl(shm_.shmid, IPC_RMID, nullptr);
  if (attached) {
    shm_attached_ = true;
    return true;
  }
  if (addr != reinterpret_cast<void*>(-1)) shmdt(addr);
  image_->data = nullptr;
  XDestroyImage(image_);
  image_ = nullptr;
  return false;
}

bool Presenter::create_plain_image(int width, int height) {
  const int pad = 32;
  image_ = x_.XCreateImage(dpy_, visual_, unsigned(depth_), ZPixmap, 0, nullptr,
                           unsigned(width), unsigned(height), pad, 0);
  if (!image_) return false;
  image_->data = static_cast<char*>(std::malloc(size_t(image_->bytes_per_line) * size_t(height)));
  if (image_->data) return true;
  XDestroyImage(image_);
  image_ = nullptr;
  return false;
}

bool Presenter::ensure_image(int width, int height) {
  if (image_ && image_->width == width && image_->height == height) return true;
  destroy_image();
  if (try_shm_ && create_shm_image(width, height)) return true;
  if (try_shm_) debug_note("MIT-SHM refused; presenting with XPutImage");
  try_shm_ = false;  // refused once: the server will not attach later either
  return create_plain_image(width, height);
}

void Presenter::convert(const uint8_t* rgba) {
  const unsigned long masks[3] = {visual_->red_mask, visual_->green_mask, visual_->blue_mask};
  const ChannelPlace places[3] = {place_of(masks[0]), place_of(masks[1]), place_of(masks[2])};
  const bool direct32 = image_->bits_per_pixel == 32 &&
                        (image_->byte_order == LSBFirst) == native_lsb_first();
  for (int y = 0; y < image_->height; ++y) {
    const uint8_t* src = rgba + size_t(y) * size_t(image_->width) * 4;
    auto* row = reinterpret_cast<uint8_t*>(image_->data) + size_t(y) * size_t(image_->bytes_per_line);
    for (int x = 0; x < image_->width; ++x, src += 4) {
      const unsigned long v = pack(src, places, masks);
      if (direct32) {
        const uint32_t word = uint32_t(v);
        std::memcpy(row + 4 * x, &word, 4);
      } else {
        XPutPixel(image_, x, y, v);
      }
    }
  }
}

bool Presenter::put(const uint8_t* rgba, int width, int height) {
  if (width < 1 || height < 1 || !visual_) return false;
  if (!ensure_image(width, height)) return false;  // traps its own SHM errors
  ErrorTrap trap(x_, dpy_);
  if (!gc_) gc_ = x_.XCreateGC(dpy_, target_, 0, nullptr);
  if (!gc_) return false;
  convert(rgba);
  if (shm_attached_)
    x_.XShmPutImage(dpy_, target_, gc_, image_, 0, 0, 0, 0, unsigned(width), unsigned(height),
                    False);
  else
    x_.XPutImage(dpy_, target_, gc_, image_, 0, 0, 0, 0, unsigned(width), unsigned(height));
  // The trap's XSync also keeps the next frame from overwriting the shared
  // segment while the server still reads it.
  return !trap.failed();
}

void capture_frame(const uint8_t* rgba, int width, int height) {
  static const char* dir = std::getenv("FIXEDGL_CAPTURE");
  static std::atomic<int> next_frame{0};
  if (!dir || !*dir) return;
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%05d.ppm", next_frame.fetch_add(1));
  // Written under a temporary name and renamed: a program killed mid-frame
  // (glxgears has no frame limit) leaves no torn frame behind.
  const std::string path = std::string(dir) + name, partial = path + ".partial";
  FILE* f = std::fopen(partial.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6\n%d %d\n255\n", width, height);
  std::vector<uint8_t> row(size_t(width) * 3);
  for (int y = 0; y < height; ++y) {
    const uint8_t* src = rgba + size_t(y) * size_t(width) * 4;
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) row[size_t(x) * 3 + size_t(c)] = src[4 * x + c];
    std::fwrite(row.data(), 1, row.size(), f);
  }
  if (std::fclose(f) == 0) std::rename(partial.c_str(), path.c_str());
}

}  // namespace fgl::glx
