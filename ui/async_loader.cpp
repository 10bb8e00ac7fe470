#include "async_loader.h"

#include <new>

namespace tc {

AsyncSceneLoader::~AsyncSceneLoader() {
  if (worker_.joinable()) worker_.join();
}

bool AsyncSceneLoader::start(SceneRequest request, std::string what, std::optional<FlowSetup> flow) {
  if (busy_) return false;
  if (worker_.joinable()) worker_.join();
  busy_ = true;
  progress_ = 0.0;
  worker_ = std::thread([this, request = std::move(request), what = std::move(what), flow = std::move(flow)]() mutable {
    request.progress = [this](double f) { progress_ = f; };
    Result r;
    r.what = what;
    try {
      if (flow) {
        auto field = std::make_shared<VelocityField>(readVelocityField(flow->sources, request.limits, [this](double f) { progress_ = 0.5 * f; }));
        r.field = field;
        if (request.volumePath.empty()) {
          r.scene = flowAnatomyScene(*flow, *field);
          if (!request.treePath.empty()) addTree(*r.scene, request);
        }
      }
      if (!r.scene) r.scene = loadScene(request);
    } catch (const std::bad_alloc&) {
      r.error = what + ": out of memory";
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    {
      std::lock_guard lock(mutex_);
      result_ = std::move(r);
    }
    busy_ = false;
  });
  return true;
}

std::optional<AsyncSceneLoader::Result> AsyncSceneLoader::take() {
  std::lock_guard lock(mutex_);
  std::optional<Result> r = std::move(result_);
  result_.reset();
  return r;
}

}  // namespace tc
