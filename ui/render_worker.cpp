#include "render_worker.h"

#include <malloc.h>

#include <chrono>
#include <utility>

#include "renderer/lines/line_frame.h"

namespace tc {

RenderWorker::RenderWorker(int threads, std::function<void()> wake)
    : pool_(threads), selective_(pool_), block_(pool_), wake_(std::move(wake)), thread_([this] { loop(); }) {}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void RenderWorker::submit(RenderJob job) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(job);
  }
  cv_.notify_all();
}

std::optional<RenderedFrames> RenderWorker::take() {
  std::lock_guard lock(mutex_);
  std::optional<RenderedFrames> r = std::move(done_);
  done_.reset();
  return r;
}

void RenderWorker::recycle(Frame frame, Frame blockFrame) {
  std::lock_guard lock(mutex_);
  spareFrame_ = std::move(frame);
  spareBlockFrame_ = std::move(blockFrame);
}

bool RenderWorker::idle() const {
  std::lock_guard lock(mutex_);
  return !pending_ && !running_;
}

void RenderWorker::renderJob(const RenderJob& job, RenderedFrames& out) {
  std::span<const float> ends;
  if (job.lines) {
    out.lineStats = rasterizeLines(*job.lines, job.camera, job.lineStyle, pool_, lineImage_);
    if (!job.linesInFront) ends = lineImage_.depthMm;
  }
  ViewSettings v = job.settings;
  if (job.block) {
    v.path = RenderPath::Block;
    out.stats = block_.render(*job.scene, job.visibility, job.camera, v, out.frame, ends);
  } else {
    v.path = RenderPath::Selective;
    out.stats = selective_.render(*job.scene, job.visibility, job.camera, v, out.frame, ends);
    if (job.sideBySide) {
      v.path = RenderPath::Block;
      out.blockStats = block_.render(*job.scene, job.visibility, job.camera, v, out.blockFrame, ends);
      if (job.lines) attachLines(lineImage_, job.linesInFront, out.blockFrame);
    }
  }
  if (job.lines) attachLines(lineImage_, job.linesInFront, out.frame);
}

void RenderWorker::loop() {
  for (;;) {
    RenderJob job;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
      running_ = true;
    }
    if (job.scene != lastScene_) {
      selective_.forgetVolume();
      block_.forgetVolume();
      lastScene_ = job.scene;
      // The scene replaced (its last owner is often this thread) and its caches were freed into
      // this thread's glibc arena, after the window's trim at the load: give them back too, or
      // the resident memory creeps up scene by scene although nothing leaks.
      malloc_trim(0);
    }
    RenderedFrames out;
    {
      std::lock_guard lock(mutex_);
      out.frame = std::exchange(spareFrame_, Frame{});  // exchange: never a moved-from frame that still claims its size
      out.blockFrame = std::exchange(spareBlockFrame_, Frame{});
    }
    out.id = job.id;
    out.reduced = job.reduced;
    out.camera = job.camera;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      renderJob(job, out);
    } catch (const std::exception& e) {  // a setting the renderer refuses: reported, the window goes on
      out.error = e.what();
    }
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard lock(mutex_);
      if (done_ && done_->error.empty() && spareFrame_.width == 0) {  // never taken: its frames serve again
        spareFrame_ = std::move(done_->frame);
        spareBlockFrame_ = std::move(done_->blockFrame);
      }
      done_ = std::move(out);
      running_ = false;
    }
    if (wake_) wake_();
  }
}

}  // namespace tc
