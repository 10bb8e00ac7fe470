#include "ui/flow_playback.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tc {

void FlowPlayback::start(std::shared_ptr<const VelocityField> field, FlowMask mask, const FlowSetup& setup, std::string maskHow) {
  field_ = std::move(field);
  mask_ = std::move(mask);
  setup_ = setup;
  maskHow_ = std::move(maskHow);
  playing_ = !field_->steady();
  startAt(0);
}

void FlowPlayback::stop() {
  particles_.reset();
  lines_.reset();
  field_.reset();
  playing_ = false;
}

// Seeded a trail's length before `timeMs` and carried to it, so that the trails are full.
void FlowPlayback::startAt(double timeMs) {
  particles_ = std::make_unique<ParticleSystem>(*field_, mask_, particleOptionsFor(setup_, mask_), timeMs - setup_.trailMs);
  particles_->advanceTo(timeMs);
  rebuildLines();
}

void FlowPlayback::rebuildLines() {
  particles_->setVortexTurns(setup_.vortexTurns);
  auto l = std::make_shared<FlowLines>();
  particles_->trails(*l, setup_.hideLaminar);
  lines_ = std::move(l);
}

bool FlowPlayback::tick(double wallMs) {
  if (!active() || !playing_) return false;
  const auto t0 = std::chrono::steady_clock::now();
  const double dt = std::min(wallMs * speed, kMaxStepsPerFrame * particles_->stepMs());
  if (!(dt > 0)) return false;
  particles_->advanceTo(particles_->timeMs() + dt);
  rebuildLines();
  lastAdvanceMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

void FlowPlayback::seekPhase(int k) {
  if (!active()) return;
  startAt(field_->steady() ? 0 : std::clamp(k, 0, phaseCount() - 1) * field_->phaseMs);
}

void FlowPlayback::restart() {
  if (active()) startAt(particles_ ? particles_->timeMs() : 0);
}

void FlowPlayback::relabel() {
  if (active()) rebuildLines();
}

int FlowPlayback::phase() const {
  if (!active() || field_->steady()) return 0;
  const double u = std::fmod(timeMs() / field_->phaseMs, static_cast<double>(phaseCount()));
  return std::clamp(static_cast<int>(std::floor(u < 0 ? u + phaseCount() : u)), 0, phaseCount() - 1);
}

}  // namespace tc
