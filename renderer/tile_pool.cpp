#include "renderer/tile_pool.h"

#include <algorithm>
#include <map>
#include <memory>

namespace tc {

int defaultThreadCount() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

TilePool::TilePool(int threads, int tileSize) {
  setTileSize(tileSize);
  const int n = threads > 0 ? threads : defaultThreadCount();
  for (int i = 1; i < n; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

TilePool::~TilePool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

// Tasks are handed out one at a time under the mutex: a tile is thousands of rays, so the lock
// costs nothing measurable and keeps the pool simple.
void TilePool::drain(int thread) {
  for (;;) {
    int i;
    {
      std::lock_guard lock(mutex_);
      if (next_ >= count_) return;
      i = next_++;
    }
    fn_(ctx_, i, thread);
  }
}

void TilePool::workerLoop(int thread) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      ++busy_;
    }
    drain(thread);
    {
      std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_all();
    }
  }
}

void TilePool::runErased(int count, TaskFn fn, void* ctx) {
  if (count <= 0) return;
  if (workers_.empty() || count == 1) {
    for (int i = 0; i < count; ++i) fn(ctx, i, 0);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    fn_ = fn;
    ctx_ = ctx;
    count_ = count;
    next_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock lock(mutex_);
  // Every task has been taken; wait until the workers that took one have finished it.
  done_.wait(lock, [&] { return busy_ == 0; });
  count_ = 0;
}

TilePool& sharedPool(int threads) {
  static std::mutex m;
  static std::map<int, std::unique_ptr<TilePool>> pools;
  const int n = threads > 0 ? threads : defaultThreadCount();
  std::lock_guard lock(m);
  auto& p = pools[n];
  if (!p) p = std::make_unique<TilePool>(n);
  return *p;
}

}  // namespace tc
