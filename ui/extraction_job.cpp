#include "extraction_job.h"

#include <chrono>
#include <new>

#include "model/input_error.h"

namespace tc {

ExtractionJob::~ExtractionJob() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool ExtractionJob::start(std::shared_ptr<const Scene> scene, ExtractSettings settings) {
  if (busy_) return false;
  if (worker_.joinable()) worker_.join();
  busy_ = true;
  cancel_ = false;
  {
    std::lock_guard lock(mutex_);
    progress_ = {"starting", 0.0};
    outcome_.reset();
  }
  worker_ = std::thread([this, scene = std::move(scene), settings = std::move(settings)] { run(scene, settings); });
  return true;
}

void ExtractionJob::run(std::shared_ptr<const Scene> scene, const ExtractSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExtractionControl control;
  control.cancel = &cancel_;
  control.progress = [this](const char* stage, double f) {
    std::lock_guard lock(mutex_);
    progress_ = {stage, f};
  };
  Outcome o;
  o.source = scene;
  try {
    o.result = extractTree(scene->volume, settings, control);
  } catch (const ExtractionCancelled&) {
    o.cancelled = true;
  } catch (const std::bad_alloc&) {
    o.error = "extraction: out of memory";
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::lock_guard lock(mutex_);
  outcome_ = std::move(o);
  busy_ = false;
}

ExtractionJob::Progress ExtractionJob::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

std::optional<ExtractionJob::Outcome> ExtractionJob::take() {
  std::lock_guard lock(mutex_);
  std::optional<Outcome> o = std::move(outcome_);
  outcome_.reset();
  return o;
}

Scene sceneFromExtraction(const Scene& source, ExtractResult& result) {
  Scene s;
  s.volume = cleanedVolume(source.volume, result.bone);
  s.tree = std::move(result.tree);
  return s;
}

}  // namespace tc
