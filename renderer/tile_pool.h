#pragma once
// A fixed pool of worker threads that runs the tiles of an image. Threads are created once and
// reused by every frame. Each tile is written by one thread only and tiles never share pixels,
// so the image is the same, bit for bit, for any thread count and tile size. The tile size is
// the pool's, so that every pass of a frame (the projection's bins, the casts) cuts the image
// the same way.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace tc {

struct Tile {
  int x0, y0, x1, y1;  // half-open pixel rectangle
};

class TilePool {
 public:
  static constexpr int kDefaultTileSize = 32;  // pixels; about 8 tiles per thread at 500x500

  explicit TilePool(int threads = 0, int tileSize = kDefaultTileSize);  // threads 0: all cores
  ~TilePool();
  TilePool(const TilePool&) = delete;
  TilePool& operator=(const TilePool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  int tileSize() const { return tileSize_; }
  void setTileSize(int pixels) { tileSize_ = pixels < 1 ? 1 : pixels; }

  // Calls work(tile, thread) for every tile of a width x height image; thread is in [0, threads()).
  // The caller's thread takes part. Returns when all tiles are done.
  template <class Work>
  void forEachTile(int width, int height, Work&& work) {
    const int tileSize = tileSize_;
    const int tilesX = (width + tileSize - 1) / tileSize, tilesY = (height + tileSize - 1) / tileSize;
    // Column by column: tiles handed out one after the other, which two threads work on at
    // once, are then vertical neighbours and share no cache line of the image's row-major
    // buffers (horizontal neighbours share one per row and buffer where a tile's row ends
    // mid-line, and writing it from two cores made the frame's buffers bounce between them).
    run(tilesX * tilesY, [&](int t, int thread) {
      const int tx = t / tilesY, ty = t % tilesY;
      const Tile tile{tx * tileSize, ty * tileSize, std::min(width, (tx + 1) * tileSize), std::min(height, (ty + 1) * tileSize)};
      work(tile, thread);
    });
  }

  // Calls task(i, thread) for i in [0, count).
  template <class Task>
  void run(int count, Task&& task) {
    runErased(count, [](void* ctx, int i, int thread) { (*static_cast<Task*>(ctx))(i, thread); }, &task);
  }

 private:
  using TaskFn = void (*)(void*, int, int);
  void runErased(int count, TaskFn fn, void* ctx);
  void workerLoop(int thread);
  void drain(int thread);

  std::vector<std::thread> workers_;
  int tileSize_ = kDefaultTileSize;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  TaskFn fn_ = nullptr;
  void* ctx_ = nullptr;
  int count_ = 0;
  int next_ = 0;     // next task index (guarded by mutex_)
  int busy_ = 0;     // workers still inside the current job
};

int defaultThreadCount();

// A process-wide pool for callers that do not keep their own (command line renders, tests).
TilePool& sharedPool(int threads);

}  // namespace tc
