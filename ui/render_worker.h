#pragma once
// Renders frames on a thread of its own so that the window's event loop never waits for one:
// the loop submits the newest view (a job not yet started is replaced) and picks up finished
// frames when they are ready; the worker wakes the loop with glfwPostEmptyEvent-like callback.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "model/scene.h"
#include "model/flow/flow_lines.h"
#include "renderer/frame_renderer.h"
#include "renderer/lines/line_image.h"
#include "renderer/lines/line_raster.h"

namespace tc {

struct RenderJob {
  std::shared_ptr<const Scene> scene;
  Camera camera;
  ViewSettings settings;
  bool block = false;       // the block path only (no tree, or block mode)
  bool sideBySide = false;  // selective in `frame`, block in `blockFrame`
  std::vector<std::uint8_t> visibility;
  bool reduced = false;
  std::uint64_t id = 0;
  // Flow lines drawn first: their depth ends the rays (unless drawn in front), and the frames
  // carry them to the display.
  std::shared_ptr<const FlowLines> lines;
  LineStyle lineStyle;
  bool linesInFront = false;
};

struct RenderedFrames {
  std::uint64_t id = 0;
  bool reduced = false;
  Camera camera;
  Frame frame, blockFrame;
  RenderStats stats, blockStats;
  LineStats lineStats;
  double ms = 0;
  std::string error;  // non-empty: the frame failed (the frames are not valid)
};

class RenderWorker {
 public:
  // `wake` is called (on the worker's thread) when a result is ready.
  RenderWorker(int threads, std::function<void()> wake);
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  void submit(RenderJob job);
  std::optional<RenderedFrames> take();
  // Frames the window is done with, rendered into again: a frame of the same size keeps its pages
  // and its record of background tiles, where a fresh one faults in and clears every buffer
  // (some 70 MB at 1920x1080). Only frames whose render succeeded.
  void recycle(Frame frame, Frame blockFrame);
  bool idle() const;  // nothing pending and nothing running
  int threads() const { return pool_.threads(); }

 private:
  void loop();
  void renderJob(const RenderJob& job, RenderedFrames& out);

  TilePool pool_;
  FrameRenderer selective_, block_;
  LineImage lineImage_;
  std::shared_ptr<const Scene> lastScene_;  // kept alive so that its address is not reused
  std::function<void()> wake_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<RenderJob> pending_;
  std::optional<RenderedFrames> done_;
  Frame spareFrame_, spareBlockFrame_;  // recycled; empty (0 x 0) when none
  bool running_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace tc
