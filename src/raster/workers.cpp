#include "raster/workers.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include <immintrin.h>

namespace fgl::raster {

namespace {

constexpr int kMaxThreads = 64;

int threads_from_environment() {
  const char* text = std::getenv("FIXEDGL_THREADS");
  if (text && *text) {
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (*end == '\0' && n >= 1) return int(std::min<long>(n, kMaxThreads));
  }
  const unsigned cpus = std::thread::hardware_concurrency();
  return cpus == 0 ? 1 : int(std::min<unsigned>(cpus, kMaxThreads));
}

// A fixed set of threads that sleep until a batch of jobs is posted. One
// batch at a time: the caller of run() holds `submit_` until it is done.
class WorkerPool {
 public:
  explicit WorkerPool(int helpers) {
    for (int i = 0; i < helpers; ++i) std::thread([this] { serve(); }).detach();
  }

  void run(int count, const std::function<void(int)>& job) {
    std::lock_guard<std::mutex> one_batch(submit_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      count_ = count;
      csr_ = _mm_getcsr();
      next_.store(0);
      busy_ = 0;
      ++generation_;
    }
    wake_.notify_all();
    take_jobs(job, count);
    std::unique_lock<std::mutex> lock(mutex_);
    // Every helper that joined this batch has left it before job_ goes away.
    done_.wait(lock, [this] { return busy_ == 0; });
    job_ = nullptr;
  }

 private:
  void take_jobs(const std::function<void(int)>& job, int count) {
    for (int i = next_.fetch_add(1); i < count; i = next_.fetch_add(1)) job(i);
  }

  void serve() {
    uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return generation_ != seen && job_ != nullptr; });
      seen = generation_;
      const std::function<void(int)>* job = job_;
      const int count = count_;
      const unsigned csr = csr_;
      ++busy_;
      lock.unlock();
      // The caller's floating-point mode (the draw's denormals-are-zero),
      // so a tile's arithmetic does not depend on the thread it runs on.
      const unsigned saved = _mm_getcsr();
      _mm_setcsr(csr);
      take_jobs(*job, count);
      _mm_setcsr(saved);
      lock.lock();
      if (--busy_ == 0) done_.notify_one();
    }
  }

  std::mutex submit_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int count_ = 0;
  int busy_ = 0;  // helpers inside the current batch
  unsigned csr_ = 0;  // the caller's MXCSR
  uint64_t generation_ = 0;
  std::atomic<int> next_{0};
};

// The pool is never destroyed: programs draw from atexit handlers, after
// static destructors may have run. A forked child has none of the parent's
// threads, so it starts a pool of its own.
std::atomic<WorkerPool*> g_pool{nullptr};
std::atomic<pid_t> g_pool_owner{0};

WorkerPool& pool() {
  const pid_t pid = getpid();
  WorkerPool* p = g_pool.load(std::memory_order_acquire);
  if (p && g_pool_owner.load(std::memory_order_acquire) == pid) return *p;
  static std::mutex creating;
  std::lock_guard<std::mutex> lock(creating);
  p = g_pool.load(std::memory_order_acquire);
  if (!p || g_pool_owner.load(std::memory_order_acquire) != pid) {
    p = new WorkerPool(worker_threads() - 1);
    g_pool_owner.store(pid, std::memory_order_release);
    g_pool.store(p, std::memory_order_release);
  }
  return *p;
}

}  // namespace

int worker_threads() {
  static const int threads = threads_from_environment();
  return threads;
}

void run_parallel(int count, const std::function<void(int)>& job) {
  if (worker_threads() == 1 || count <= 1) {
    for (int i = 0; i < count; ++i) job(i);
    return;
  }
  pool().run(count, job);
}

}  // namespace fgl::raster
