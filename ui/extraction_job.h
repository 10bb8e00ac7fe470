#pragma once
// Extraction on a worker thread, so that the window stays live: the stage and its progress,
// a cancel, and the outcome once. GL-free (tested without a display).
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "model/extraction/extract.h"
#include "model/scene.h"

namespace tc {

class ExtractionJob {
 public:
  struct Outcome {
    std::shared_ptr<const Scene> source;  // the scene it was run on
    std::optional<ExtractResult> result;  // empty on failure or cancel
    std::string error;                    // one line (empty on success)
    bool cancelled = false;
    double seconds = 0;
  };
  struct Progress {
    std::string stage;
    double fraction = 0;
  };

  ~ExtractionJob();
  // Starts on `scene`'s volume; ignored while one runs (returns false).
  bool start(std::shared_ptr<const Scene> scene, ExtractSettings settings);
  bool busy() const { return busy_; }
  // Running, or finished with an outcome not yet taken.
  bool pending() const {
    std::lock_guard lock(mutex_);
    return busy_ || outcome_.has_value();
  }
  void cancel() { cancel_ = true; }
  Progress progress() const;
  // The finished outcome, once.
  std::optional<Outcome> take();

 private:
  void run(std::shared_ptr<const Scene> scene, const ExtractSettings& settings);

  std::thread worker_;
  std::atomic<bool> busy_{false}, cancel_{false};
  mutable std::mutex mutex_;
  Progress progress_;
  std::optional<Outcome> outcome_;
};

// The scene an extraction makes: its volume (the bone removed, when any was) with the tree.
Scene sceneFromExtraction(const Scene& source, ExtractResult& result);

}  // namespace tc
