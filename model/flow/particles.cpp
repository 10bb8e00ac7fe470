#include "model/flow/particles.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace tc {

namespace {
constexpr double kTrailPoints = 48;  // enough for a smooth curve on screen
}  // namespace

namespace {

// The top speed at the mask's voxels over every phase.
double topSpeedIn(const VelocityField& field, const FlowMask& mask) {
  const VelocitySampler s(field);
  const FieldGrid& g = mask.grid();
  double top = 0;
  for (std::int64_t z = 0; z < g.dims[2]; ++z)
    for (std::int64_t y = 0; y < g.dims[1]; ++y)
      for (std::int64_t x = 0; x < g.dims[0]; ++x) {
        const glm::dvec3 p = g.worldFromIndex(glm::dvec3(x, y, z));
        if (!mask.contains(p)) continue;
        for (std::size_t k = 0; k < field.phases.size(); ++k) top = std::max(top, glm::length(s.at(p, static_cast<double>(k) * field.phaseMs)));
      }
  return top;
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(a, b) / (glm::length(a) * glm::length(b)), -1.0, 1.0));
}

}  // namespace

double defaultStepMs(const VelocityField& field, const FlowMask* mask) {
  const double h = std::min({field.grid.spacingMm.x, field.grid.spacingMm.y, field.grid.spacingMm.z});
  const double top = mask ? topSpeedIn(field, *mask) : field.maxSpeedMmS();
  double step = top > 0 ? 1000.0 * 0.5 * h / top : 10.0;
  if (!field.steady()) step = std::min(step, 0.1 * field.phaseMs);
  return std::clamp(step, 1e-3, 10.0);
}

int particlesForDensity(const FlowMask& mask, double perCm3) {
  return static_cast<int>(std::clamp(std::round(perCm3 * mask.insideVolumeMm3() / 1000.0), 0.0, 1e7));
}

glm::dvec3 rk4Step(const VelocitySampler& v, const glm::dvec3& x, double t, double dt) {
  const double h = dt / 1000.0;  // mm/s times seconds
  const glm::dvec3 k1 = v.at(x, t);
  const glm::dvec3 k2 = v.at(x + 0.5 * h * k1, t + 0.5 * dt);
  const glm::dvec3 k3 = v.at(x + 0.5 * h * k2, t + 0.5 * dt);
  const glm::dvec3 k4 = v.at(x + h * k3, t + dt);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

ParticleSystem::ParticleSystem(const VelocityField& field, FlowMask mask, const ParticleOptions& o, double startMs)
    : sampler_(field), mask_(std::move(mask)), options_(o), now_(startMs) {
  if (mask_.empty()) throw std::invalid_argument("ParticleSystem: the seed mask is empty");
  step_ = std::isnan(o.stepMs) ? defaultStepMs(field, &mask_) : o.stepMs;
  if (!(step_ > 0)) throw std::invalid_argument("ParticleSystem: the step must be positive");
  lifetime_ = !std::isnan(o.lifetimeMs) ? o.lifetimeMs : field.steady() ? 4 * o.trailMs : field.cycleMs();
  recordMs_ = std::max(step_, o.trailMs / kTrailPoints);
  history_ = !std::isnan(o.historyMs) ? o.historyMs : field.steady() ? 2 * o.trailMs : 0.5 * field.cycleMs();
  trailCapacity_ = static_cast<std::size_t>(std::ceil(std::max(0.0, o.trailMs) / recordMs_ - 1e-9)) + 1;
  const std::size_t n = static_cast<std::size_t>(std::max(0, o.count));
  pos_.resize(n);
  lastChord_.assign(n, glm::dvec3(0.0));
  anchor_.assign(n, glm::dvec3(0.0));
  chordMm_ = 0.5 * std::min({field.grid.spacingMm.x, field.grid.spacingMm.y, field.grid.spacingMm.z});
  age_.resize(n);
  turned_.resize(n);
  sinceRecord_.resize(n);
  generation_.assign(n, 0);
  trailHead_.resize(n);
  trailSize_.resize(n);
  trail_.resize(n * trailCapacity_);
  for (std::size_t i = 0; i < n; ++i) seed(i, now_);
  // Ages spread over the lifetime, so that particles are not all reseeded at once.
  for (std::size_t i = 0; i < n; ++i) age_[i] = lifetime_ * static_cast<double>(i) / static_cast<double>(std::max<std::size_t>(1, n));
}

// A particle's own random stream (its index and generation), so that the result does not
// depend on how particles are shared among threads.
void ParticleSystem::seed(std::size_t i, double t) {
  DeterministicRandom r(options_.seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(i) << 20) ^ generation_[i]++);
  pos_[i] = mask_.randomPoint(r);
  age_[i] = 0;
  sinceRecord_[i] = 0;
  turned_[i] = pastTurning(pos_[i], t, lastChord_[i]);
  anchor_[i] = pos_[i];
  trailHead_[i] = 0;
  trailSize_[i] = 1;
  trail_[i * trailCapacity_] = {glm::vec3(pos_[i]), static_cast<float>(glm::length(sampler_.at(pos_[i], t))), static_cast<float>(t)};
}

// The path line through (x, t) followed back over historyMs (or until it enters the mask), in
// steps of four: how far it had turned before the particle was seeded on it, so that its class
// does not wait for it to age. `lastChord` becomes the chord that ends at x.
double ParticleSystem::pastTurning(const glm::dvec3& x, double t, glm::dvec3& lastChord) const {
  lastChord = glm::dvec3(0.0);
  const double dt = 4 * step_;
  const int n = static_cast<int>(history_ / dt);
  glm::dvec3 at = x, anchor = x, later(0.0);
  double turned = 0;
  for (int k = 0; k < n; ++k) {
    const glm::dvec3 prev = rk4Step(sampler_, at, t - k * dt, -dt);
    if (!mask_.contains(prev)) break;
    at = prev;
    const glm::dvec3 c = anchor - at;  // a chord, forwards in time
    if (glm::length(c) < chordMm_) continue;
    if (glm::length(later) > 0) turned += angleBetween(c, later);
    else lastChord = c;  // the chord that ends at x
    later = c;
    anchor = at;
  }
  return turned;
}

bool ParticleSystem::stepParticle(std::size_t i, double t, double dt) {
  const glm::dvec3 next = rk4Step(sampler_, pos_[i], t, dt);
  age_[i] += dt;
  if (!mask_.contains(next) || !sampler_.holds(next) || age_[i] > lifetime_) {
    seed(i, t + dt);
    return true;
  }
  const glm::dvec3 previous = pos_[i];
  pos_[i] = next;
  const glm::dvec3 c = next - anchor_[i];
  if (glm::length(c) >= chordMm_) {
    if (glm::length(lastChord_[i]) > 0) turned_[i] += angleBetween(lastChord_[i], c);
    lastChord_[i] = c;
    anchor_[i] = next;
  }
  // A new trail point once recordMs has passed since the last; until then the newest moves along.
  sinceRecord_[i] += dt;
  if (trailSize_[i] < 2 || sinceRecord_[i] >= recordMs_ - 1e-9) {
    sinceRecord_[i] = 0;
    trailHead_[i] = static_cast<std::uint32_t>((trailHead_[i] + 1) % trailCapacity_);
    trailSize_[i] = static_cast<std::uint32_t>(std::min<std::size_t>(trailSize_[i] + 1, trailCapacity_));
  }
  // The step's mean speed (RK4's weighted velocity): no fifth sample of the field per step.
  const float speed = static_cast<float>(1000.0 * glm::length(next - previous) / dt);
  trail_[i * trailCapacity_ + trailHead_[i]] = {glm::vec3(next), speed, static_cast<float>(t + dt)};
  return false;
}

// Particles go to the threads in chunks taken in turn: ages spread by index make the reseeds
// (with their path lines followed back, several times a step's cost) come in runs of indices,
// so equal halves would leave one thread waiting. Each thread counts its reseeds in a local:
// counters side by side in one cache line would be written by both threads at every step.
void ParticleSystem::advanceTo(double timeMs) {
  if (!(timeMs > now_)) return;
  const int steps = static_cast<int>(std::ceil((timeMs - now_) / step_ - 1e-9));
  const double dt = (timeMs - now_) / steps, t0 = now_;
  const std::size_t n = pos_.size(), chunk = 256, chunks = (n + chunk - 1) / chunk;
  const int threads = n < chunk ? 1 : std::clamp(options_.threads, 1, 64);
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> reseeds{0};
  auto work = [&] {
    std::uint64_t mine = 0;
    for (std::size_t c; (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;)
      for (std::size_t i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i)
        for (int s = 0; s < steps; ++s) mine += stepParticle(i, t0 + s * dt, dt);
    reseeds += mine;
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  reseeded_ += reseeds;
  now_ = timeMs;
}

FlowClass ParticleSystem::classOf(std::size_t i) const {
  return turned_[i] >= 2 * M_PI * options_.vortexTurns ? FlowClass::Vortex : FlowClass::Laminar;
}

// Sized first, then filled by index on the particles' threads: the copy is memory-bound, and
// three push_backs a point cost as much again.
void ParticleSystem::trails(FlowLines& out, bool hideLaminar) const {
  // The points are resized, not cleared: what they held is overwritten, and only growth is
  // zero-filled.
  out.lineStart.assign(1, 0);
  out.lineClass.clear();
  std::vector<std::uint32_t> shown;  // the particle of each line
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    if (trailSize_[i] < 2) continue;
    const FlowClass c = classOf(i);
    if (hideLaminar && c == FlowClass::Laminar) continue;
    shown.push_back(static_cast<std::uint32_t>(i));
    out.beginLine(c);
    out.lineStart.push_back(out.lineStart.back() + trailSize_[i]);
  }
  // Room for every trail full, once: a total that grows from frame to frame (trails filling,
  // reseeds) would otherwise reallocate and fault in fresh pages every frame (4-11 ms).
  const std::size_t most = pos_.size() * trailCapacity_, total = out.lineStart.back();
  if (out.points.capacity() < most) {
    out.points.reserve(most);
    out.speedMmS.reserve(most);
    out.timeMs.reserve(most);
  }
  out.points.resize(total);
  out.speedMmS.resize(total);
  out.timeMs.resize(total);
  auto copy = [&](std::size_t l0, std::size_t l1) {
    for (std::size_t l = l0; l < l1; ++l) {
      const std::size_t i = shown[l];
      const TrailPoint* ring = &trail_[i * trailCapacity_];
      std::size_t k = (trailHead_[i] + trailCapacity_ + 1 - trailSize_[i]) % trailCapacity_;
      for (std::size_t at = out.lineStart[l]; at < out.lineStart[l + 1]; ++at, k = k + 1 == trailCapacity_ ? 0 : k + 1) {
        out.points[at] = ring[k].p;
        out.speedMmS[at] = ring[k].speed;
        out.timeMs[at] = ring[k].time;
      }
    }
  };
  const std::size_t lines = shown.size(), threads = lines < 256 ? 1 : static_cast<std::size_t>(std::clamp(options_.threads, 1, 64));
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < threads; ++k) pool.emplace_back(copy, lines * k / threads, lines * (k + 1) / threads);
  copy(0, lines / threads);
  for (auto& t : pool) t.join();
}

}  // namespace tc
