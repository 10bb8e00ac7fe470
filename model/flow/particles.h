#pragma once
// Particles carried by a velocity field: seeded uniformly in a mask, integrated by RK4 in space
// and time (the field trilinear in space, linear between phases), reseeded when they leave the
// mask or outlive their lifetime, each trailing the points it passed over the last trailMs: its
// path line (a stream line in a steady field). A line is a vortex once its direction has turned
// through `vortexTurns` full turns, counted along its path line from historyMs before it was
// seeded (the path line followed back), laminar before. The turning is measured between chords
// of half a voxel, so that slow steps near a wall, whose directions wander, add nothing.
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "model/flow/flow_lines.h"
#include "model/flow/flow_mask.h"
#include "model/flow/velocity_field.h"

namespace tc {

struct ParticleOptions {
  int count = 2000;
  double stepMs = std::numeric_limits<double>::quiet_NaN();      // NaN: defaultStepMs
  double trailMs = 100;
  double lifetimeMs = std::numeric_limits<double>::quiet_NaN();  // NaN: a cycle (steady: 4 trails)
  double vortexTurns = 1.0;
  double historyMs = std::numeric_limits<double>::quiet_NaN();   // NaN: half a cycle (steady: 2 trails)
  std::uint64_t seed = 1;
  int threads = 2;
};

// Half the smallest voxel at the field's top speed (inside `mask` when given: outside it the
// phase of a PC-MRI is noise), at most a tenth of a phase (and 10 ms).
double defaultStepMs(const VelocityField& field, const FlowMask* mask = nullptr);

// Seeds per cm^3 of the mask as a particle count.
int particlesForDensity(const FlowMask& mask, double perCm3);

// One RK4 step of dt ms from (x, t): the new position (mm).
glm::dvec3 rk4Step(const VelocitySampler& v, const glm::dvec3& x, double tMs, double dtMs);

class ParticleSystem {
 public:
  ParticleSystem(const VelocityField& field, FlowMask mask, const ParticleOptions& options, double startMs = 0);

  // Integrates every particle to `timeMs` (>= now) in steps of at most stepMs.
  void advanceTo(double timeMs);
  double timeMs() const { return now_; }
  double stepMs() const { return step_; }
  std::size_t count() const { return pos_.size(); }
  const glm::dvec3& position(std::size_t i) const { return pos_[i]; }
  FlowClass classOf(std::size_t i) const;
  std::uint64_t reseeded() const { return reseeded_; }
  // Each particle's trail, oldest point first (lines of fewer than two points left out).
  void trails(FlowLines& out, bool hideLaminar = false) const;
  void setVortexTurns(double turns) { options_.vortexTurns = turns; }

 private:
  struct TrailPoint {
    glm::vec3 p;
    float speed, time;
  };
  void seed(std::size_t i, double t);
  double pastTurning(const glm::dvec3& x, double t, glm::dvec3& lastChord) const;
  bool stepParticle(std::size_t i, double t, double dt);  // true: it left and was reseeded
  VelocitySampler sampler_;
  FlowMask mask_;
  ParticleOptions options_;
  double step_, lifetime_, now_, history_, chordMm_;
  double recordMs_;  // a trail keeps a point this often (the newest follows the particle)
  std::size_t trailCapacity_;
  std::vector<glm::dvec3> pos_, anchor_, lastChord_;  // the turning is counted between chords
  std::vector<double> age_, turned_, sinceRecord_;
  std::vector<std::uint32_t> generation_, trailHead_, trailSize_;
  std::vector<TrailPoint> trail_;  // trailCapacity_ per particle, a ring each
  std::uint64_t reseeded_ = 0;
};

}  // namespace tc
