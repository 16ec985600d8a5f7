// FIXEDGL_THREADS: the threads that shade a flushed bin's tiles in parallel
// (default: the CPU count; 1 draws everything on the calling thread). Tiles
// are disjoint and each sees its triangles in submission order, so the
// image is the same for every thread count.
#pragma once

#include <functional>

namespace fgl::raster {

// The thread count FIXEDGL_THREADS asks for (read once per process).
int worker_threads();

// Runs job(0) .. job(count - 1) on the worker threads and the calling one,
// and returns when all have finished. Jobs must not call run_parallel.
void run_parallel(int count, const std::function<void(int)>& job);

}  // namespace fgl::raster
