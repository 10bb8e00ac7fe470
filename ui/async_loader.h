#pragma once
// Loads a scene on a worker thread so that the window stays responsive, with progress.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "model/flow/velocity_field.h"
#include "model/scene_loader.h"
#include "ui/flow_setup.h"

namespace tc {

class AsyncSceneLoader {
 public:
  struct Result {
    std::optional<LoadedScene> scene;  // empty on failure
    std::string error;                 // one line naming the file and the field
    std::string what;                  // the files asked for
    std::shared_ptr<const VelocityField> field;  // with a flow setup: the velocity field
  };

  ~AsyncSceneLoader();
  // Starts loading; ignored while a load is running (returns false). With `flow`, the velocity
  // field too, and with no volume asked for its TMIP is the volume.
  bool start(SceneRequest request, std::string what, std::optional<FlowSetup> flow = std::nullopt);
  bool busy() const { return busy_; }
  // Loading, or finished with a result not yet taken.
  bool pending() const {
    std::lock_guard lock(mutex_);
    return busy_ || result_.has_value();
  }
  double progress() const { return progress_; }
  // The finished result, once.
  std::optional<Result> take();

 private:
  std::thread worker_;
  std::atomic<bool> busy_{false};
  std::atomic<double> progress_{0.0};
  mutable std::mutex mutex_;
  std::optional<Result> result_;
};

}  // namespace tc
