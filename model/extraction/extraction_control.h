#pragma once
// What a long extraction reports and obeys: progress by stage (0..1 within the stage), and a
// flag that cancels it between steps (the stage then throws ExtractionCancelled).
#include <atomic>
#include <functional>
#include <stdexcept>

namespace tc {

struct ExtractionControl {
  std::function<void(const char* stage, double fraction)> progress;
  const std::atomic<bool>* cancel = nullptr;

  void report(const char* stage, double fraction) const {
    if (progress) progress(stage, fraction);
  }
  void checkCancel() const;
};

struct ExtractionCancelled : std::runtime_error {
  ExtractionCancelled() : std::runtime_error("extraction cancelled") {}
};

inline void ExtractionControl::checkCancel() const {
  if (cancel && cancel->load()) throw ExtractionCancelled();
}

}  // namespace tc
