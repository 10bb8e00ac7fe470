#pragma once
// A run's sample values fetched eight at a time where the CPU allows (fastSamples8, the same
// bits as sampleOf), for walks that visit samples one by one and may stop or jump at any: a
// visit inside the fast span that misses the eight held fetches the eight from it.
#include <climits>

#include "renderer/cast/mip_kernels.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {

class RunValues {
 public:
  RunValues(const VolumeSampler& s, const SampleRun& run) : s_(s), run_(run), wide_(s.wideMip()) {}

  [[gnu::always_inline]] float at(int k) {
    if (!wide_ || !inFastSpan(run_, k)) return sampleOf(s_, run_, k);
    if (k < base_ || k >= base_ + 8) fetch(k);
    return v_[k - base_];
  }

 private:
  void fetch(int k) {
    base_ = k;
    fastSamples8(s_, run_, k, v_);  // past the span's end: its last sample again (unused)
  }

  const VolumeSampler& s_;
  const SampleRun& run_;
  bool wide_;
  int base_ = INT_MIN / 2;
  alignas(32) float v_[8];
};

}  // namespace tc
