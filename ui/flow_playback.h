#pragma once
// The window's flow: particles carried along as the cine plays (or the phase is picked), their
// trails handed to the render worker as lines. Changing the particles or the trail starts them
// over at the current time; the class threshold and hiding laminar lines only redraw.
#include <memory>
#include <string>

#include "model/flow/flow_lines.h"
#include "model/flow/particles.h"
#include "ui/flow_setup.h"

namespace tc {

class FlowPlayback {
 public:
  bool active() const { return field_ != nullptr; }
  void start(std::shared_ptr<const VelocityField> field, FlowMask mask, const FlowSetup& setup, std::string maskHow);
  void stop();

  // Plays on by `wallMs` of the window's time at `speed` (flow ms per wall ms), in at most
  // kMaxStepsPerFrame steps. True when the lines changed.
  bool tick(double wallMs);
  bool playing() const { return playing_; }
  void setPlaying(bool on) { playing_ = on; }
  // Starts the particles over at phase k's time, their trails already drawn.
  void seekPhase(int k);
  // After the panel edited setup(): the particles start over (count, trail) or the lines are
  // redrawn (class threshold, hide laminar).
  void restart();
  void relabel();

  FlowSetup& setup() { return setup_; }
  const VelocityField& field() const { return *field_; }
  int phase() const;
  int phaseCount() const { return field_ ? static_cast<int>(field_->phases.size()) : 0; }
  double timeMs() const { return particles_ ? particles_->timeMs() : 0; }
  double speed = 0.05;  // flow ms per wall ms: a cine at a twentieth of real time
  double lastAdvanceMs() const { return lastAdvanceMs_; }
  const std::string& maskHow() const { return maskHow_; }
  std::size_t particleCount() const { return particles_ ? particles_->count() : 0; }
  std::shared_ptr<const FlowLines> lines() const { return lines_; }

  static constexpr int kMaxStepsPerFrame = 4;

 private:
  void rebuildLines();
  void startAt(double timeMs);
  std::shared_ptr<const VelocityField> field_;
  FlowMask mask_;
  FlowSetup setup_;
  std::string maskHow_;
  std::unique_ptr<ParticleSystem> particles_;
  std::shared_ptr<const FlowLines> lines_;
  bool playing_ = false;
  double lastAdvanceMs_ = 0;
};

}  // namespace tc
