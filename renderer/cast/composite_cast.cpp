#include "renderer/cast/composite_cast.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "renderer/modes/compositing.h"
#include "model/volume.h"
#include "renderer/cast/box_replay.h"
#include "renderer/cast/brick_walk.h"
#include "renderer/cast/cast_pass.h"
#include "renderer/cast/run_values.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What a block walk may jump over, by the volume's min-max bricks (none: nothing): bricks below
// the loopback structure's threshold while looking for it, and bricks that hold nothing for the
// accumulator: wholly transparent ones for post-classified 1D DVR, for MIP those no brighter
// than its maximum so far. Skipping them leaves every result bit for bit the same.
struct BlockSkip {
  const MinMaxBricks* bricks = nullptr;
  const Classifier* transparent = nullptr;  // set only where transparent samples add nothing
  float structureStored = std::numeric_limits<float>::quiet_NaN();  // NaN: the structure is a mask volume

  bool noStructure(std::size_t b) const { return static_cast<float>(bricks->max(b)) + kBrickSlack < structureStored; }
  template <class Acc>
  bool emptyFor(const Acc& acc, std::size_t b) const {
    if constexpr (std::is_same_v<Acc, MipAccumulator>) return static_cast<float>(bricks->max(b)) + kBrickSlack <= acc.best;
    else return transparent && transparent->transparentOver(static_cast<float>(bricks->min(b)) - kBrickSlack, static_cast<float>(bricks->max(b)) + kBrickSlack);
  }
};

// Samples of [a, b) into `acc`, each standing for one step of the ray; false once the
// accumulator is done. `skip` (block path) jumps over bricks that hold nothing for it.
template <class Acc>
bool walkInterval(const VolumeSampler& s, const IndexRay& r, double a, double b, double step, double boxT0, double boxT1,
                  bool atLeastOne, Acc& acc, std::uint64_t& samples, const BlockSkip& skip = {}) {
  if (atLeastOne && a + 0.5 * step >= b) {
    const double t = 0.5 * (a + b);
    if (!(t >= boxT0 && t <= boxT1)) return true;
    const glm::dvec3 p = r.origin + t * r.direction;
    ++samples;
    return acc.add(s.sample(p), t, std::max(b - a, 0.0), SamplePoint{&s, p});
  }
  const SampleRun run = sampleRun(s, r, a, b, step, boxT0, boxT1);
  // The last sample stands for the rest of the interval (between half a step and one and a half),
  // so that compositing sees the interval's true length, not a whole number of steps.
  const double end = std::min(b, boxT1);
  bool going = true;
  RunValues values(s, run);
  std::uint64_t visited = 0;  // counted here, in a register, not in the caller's counters
  walkBricks(s, skip.bricks, r, run, 0, [&](std::size_t brick) { return skip.emptyFor(acc, brick); }, [&](int k) {
    ++visited;
    const float v = values.at(k);
    if (ignoresSample(acc, v)) return true;
    const double t = run.t0 + k * step;
    const double length = k + 1 < run.count ? step : std::clamp(end - t + 0.5 * step, 0.0, 1.5 * step);
    return going = acc.add(v, t, length, SamplePoint{&s, run.origin + t * run.direction});
  });
  samples += visited;
  return going;
}

// The block path's structure for loopback: a mask volume (nearest voxel, value >= 0.5) or
// samples at or above a stored threshold.
struct BlockMask {
  const Volume* mask = nullptr;
  glm::dmat3 linear{1.0};  // main volume index -> mask index
  glm::dvec3 offset{0.0};
  float thresholdStored = 0;
  bool inside(float v, const glm::dvec3& p) const {
    if (!mask) return v >= thresholdStored;
    const glm::dvec3 q = linear * p + offset;
    std::int64_t i[3];
    for (int a = 0; a < 3; ++a) {
      if (!(q[a] >= -0.5 && q[a] < static_cast<double>(mask->dims[static_cast<std::size_t>(a)]) - 0.5)) return false;
      i[a] = std::min<std::int64_t>(static_cast<std::int64_t>(std::floor(q[a] + 0.5)), mask->dims[static_cast<std::size_t>(a)] - 1);
    }
    return mask->toValue(mask->at(i[0], i[1], i[2])) >= 0.5;
  }
};

// How a loopback walk ended: where it left the structure (the sample that showed it left), or
// that it ended inside it and rendered from near its end, or neither (nothing rendered).
struct LoopbackEnd {
  BoxReplay::Kind kind = BoxReplay::Kind::Nothing;
  int exit = 0;
};

// Loopback along the block's run: find the structure (b1), on leaving it jump back by `back`
// samples (not before its entry) and render everything from there (b2). A ray that ends inside
// the structure treats its end as the exit, unless it was cut short (at a flow line inside the
// structure, whose back then lies behind the line). `keep(k, acc)` sees the accumulator after
// each sample it took in (the replay's record).
template <class Acc, class Keep>
LoopbackEnd walkLoopbackBlock(const VolumeSampler& s, const IndexRay& r, double t0, double t1, double step, const BlockMask& mask,
                              int back, double minThicknessMm, bool cutShort, const BlockSkip& skip, Acc& acc, std::uint64_t& samples, Keep&& keep) {
  const SampleRun run = sampleRun(s, r, t0, t1, step, t0, t1);
  RunValues values(s, run);
  std::uint64_t visited = 0;  // counted here, in a register, not in the caller's counters
  bool b1 = false;
  int enter = 0, from = -1;
  LoopbackEnd end;
  const auto outside = [&](std::size_t brick) { return !b1 && !std::isnan(skip.structureStored) && skip.noStructure(brick); };
  walkBricks(s, skip.bricks, r, run, 0, outside, [&](int k) {
    const double t = run.t0 + k * step;
    const bool in = mask.inside(values.at(k), run.origin + t * run.direction);
    ++visited;
    if (!b1) {
      if (in) b1 = true, enter = k;
    } else if (!in) {
      if ((k - enter) * step >= minThicknessMm) {
        from = std::max(enter, k - back);
        end = {BoxReplay::Kind::Exit, k};
        return false;
      }
      b1 = false;  // too thin: culled
    }
    return true;
  });
  if (from < 0 && b1 && !cutShort && (run.count - enter) * step >= minThicknessMm) {
    from = std::max(enter, run.count - back);
    end.kind = BoxReplay::Kind::EndInside;
  }
  if (from >= 0) {
    walkBricks(s, skip.bricks, r, run, from, [&](std::size_t brick) { return skip.emptyFor(acc, brick); }, [&](int k) {
      ++visited;
      const float v = values.at(k);
      if (ignoresSample(acc, v)) return true;
      const double t = run.t0 + k * step;
      const bool going = acc.add(v, t, step, SamplePoint{&s, run.origin + t * run.direction});
      keep(k, acc);
      return going;
    });
    acc.gap();
  }
  samples += visited;
  return end;
}

struct CastSetup {
  const CompositeSetup& cast;
  ColourContext colour;
};

// One accumulator per ray, made for the cast's mode.
template <class Body>
void withAccumulator(const CastSetup& setup, Body&& body) {
  const ModeSettings& m = setup.cast.mode;
  switch (m.compositing) {
    case Compositing::Mip: body([] { return MipAccumulator{}; }); return;
    case Compositing::Cvp:
      body([&] {
        CvpAccumulator a;
        a.threshold = setup.cast.constants.cvpThresholdStored;
        return a;
      });
      return;
    case Compositing::Dvr: body([&] { DvrAccumulator a; a.c = &setup.colour; return a; }); return;
    case Compositing::Mida:
      body([&] {
        MidaAccumulator a;
        a.c = &setup.colour;
        a.gamma = static_cast<float>(std::clamp(m.midaGamma, -1.0, 1.0));
        return a;
      });
      return;
    case Compositing::Peel:
      body([&] {
        PeelAccumulator a;
        a.dvr.c = &setup.colour;
        a.layers = std::max(0, m.peelLayers);
        a.rise = static_cast<float>(m.peelRise);
        a.fall = static_cast<float>(m.peelFall);
        return a;
      });
      return;
  }
}

ColourContext colourContext(const Volume& volume, const CompositeSetup& c, double stepMm) {
  ColourContext cc;
  cc.classifier = c.classifier;
  cc.valueScale = std::abs(volume.valueScale);
  cc.stepMm = stepMm;
  cc.shading = c.mode.shading;
  cc.plain = c.classifier && !c.classifier->twoD() && !c.classifier->preIntegrated() && !cc.shading;
  if (cc.plain) cc.transparentBelow = c.classifier->transparentBelow();
  cc.earlyTermination = c.mode.earlyTermination;
  cc.storedLo = volume.storedMin;
  cc.storedInvSpan = static_cast<float>(1.0 / std::max(1.0, static_cast<double>(volume.storedMax) - volume.storedMin));
  return cc;
}

void checkClassifier(const CompositeSetup& c) {
  if (compositesColour(c.mode.compositing) && (!c.classifier || c.classifier->empty()))
    throw std::invalid_argument(std::string(compositingName(c.mode.compositing)) + " needs a transfer function");
}

}  // namespace

CastStats castSelectiveComposite(const Volume& volume, const VesselTree& tree, const Footprint& fp, const Camera& camera,
                                 const CompositeSetup& c, double stepVoxels, TilePool& pool, Frame& frame, std::span<const float> rayEndMm) {
  checkClassifier(c);
  if (!fp.hasIntervals()) throw std::invalid_argument("castSelectiveComposite: the footprint has no intervals");
  CastPass pass(volume, camera, stepVoxels, pool, frame);
  pass.rayEnd = rayEndMm;
  frame.setColour(compositesColour(c.mode.compositing));
  CastSetup setup{c, colourContext(volume, c, pass.stepMm)};
  const auto vessels = tree.vessels();
  const bool loop = c.mode.loopback.enabled;
  const bool every = c.naming == RayVessels::Every;
  const double minThick = c.mode.loopback.minThicknessMm, back = c.constants.loopbackDistanceMm;
  withAccumulator(setup, [&](auto make) {
    pass.forEachCoveredPixel(pool, frame, fp, [&](int x, int y, std::size_t i, CastStats& st) {
      const std::int32_t v = fp.vessel[i];
      frame.vesselId[i] = vessels[static_cast<std::size_t>(v)].id;
      ++st.raysCast;
      const Ray world = pass.rays.ray(x, y);
      const IndexRay r = pass.sampler.toIndex(world);
      double b0 = -kInf, b1 = kInf;
      if (!VolumeSampler::clipToBox(r, pass.sampler.boxLo(), pass.sampler.boxHi(), b0, b1)) return;
      b1 = std::min(b1, pass.endOf(i));
      auto acc = make();
      ColourContext local = setup.colour;  // per ray: the headlight follows the ray
      local.towardsEye = -world.direction;
      if constexpr (requires { acc.c; }) acc.c = &local;
      if constexpr (requires { acc.dvr; }) acc.dvr.c = &local;
      bool started = !loop;
      // Through the union of the vessels (a stretch where two overlap is sampled once).
      const auto intervals = fp.intervals(i);
      forEachUnionStretch(intervals, [&](double a, double b) {
        if (!started) {
          if (b - a < minThick) return true;  // thinner than the minimum structure: culled
          a = std::max(a, b - back);
          started = true;
        }
        if (a > b1) return false;
        if (!walkInterval(pass.sampler, r, a, b, pass.stepMm, b0, b1, true, acc, st.samples)) return false;
        acc.gap();
        return true;
      });
      acc.store(frame, i);
      // Named after the vessel that holds the sample kept.
      if (every && !std::isnan(frame.depthMm[i]))
        if (const RayInterval* at = intervalHolding(intervals, frame.depthMm[i])) {
          frame.vesselId[i] = vessels[static_cast<std::size_t>(at->vessel)].id;
          frame.pointId[i] = at->point;
        }
    });
  });
  return pass.finish();
}

namespace {

// Everything a block cast reads but the rays' ends, for BoxReplay.
BoxReplay::Key replayKey(const Volume& volume, const Camera& camera, const CompositeSetup& c, double stepVoxels, const glm::dvec3& lo,
                         const glm::dvec3& hi, int tileSize) {
  BoxReplay::Key k;
  for (const glm::dvec3& v : {camera.position, camera.focalPoint, camera.viewUp, lo, hi})
    for (int a = 0; a < 3; ++a) k.add(v[a]);
  for (double v : {camera.viewAngleDeg, camera.parallelScale, camera.nearMm, camera.farMm, stepVoxels}) k.add(v);
  for (std::int64_t v : {std::int64_t{camera.parallel}, std::int64_t{camera.width}, std::int64_t{camera.height}, std::int64_t{tileSize}}) k.add(v);
  k.add(volume.voxels.get());
  const ModeSettings& m = c.mode;
  for (double v : {m.cvpThreshold, m.cvpFraction, m.earlyTermination, m.midaGamma, m.peelRise, m.peelFall, m.loopback.distanceMm,
                   m.loopback.minThicknessMm, m.loopback.thresholdValue, c.constants.loopbackDistanceMm,
                   static_cast<double>(c.constants.cvpThresholdStored), static_cast<double>(c.constants.loopbackThresholdStored)})
    k.add(v);
  for (std::int64_t v : {static_cast<std::int64_t>(m.compositing), std::int64_t{m.preIntegrated}, std::int64_t{m.shading},
                         std::int64_t{m.peelLayers}, std::int64_t{m.loopback.enabled}})
    k.add(v);
  k.add(m.transferFunction.get());
  k.add(m.loopback.mask.get());
  k.add(c.classifier);
  k.add(c.bricks);
  k.pinned[0] = m.transferFunction;
  k.pinned[1] = m.loopback.mask;
  return k;
}

// An accumulator's colour context: the ray's own (its headlight follows the ray).
template <class Acc>
void pointAt(Acc& acc, const ColourContext* local) {
  if constexpr (requires { acc.c; }) acc.c = local;
  if constexpr (requires { acc.dvr; }) acc.dvr.c = local;
}

// The loopback structure of a block cast: the mask volume, or the threshold.
BlockMask blockMaskFor(const Volume& volume, const CompositeSetup& c) {
  BlockMask mask;
  mask.thresholdStored = c.constants.loopbackThresholdStored;
  if (const Volume* m = c.mode.loopback.mask.get()) {
    mask.mask = m;
    const glm::dmat3 toMask = glm::inverse(m->worldFromIndexLinear());
    mask.linear = toMask * volume.worldFromIndexLinear();
    mask.offset = toMask * (volume.originMm - m->originMm);
  }
  return mask;
}

BlockSkip blockSkipFor(const CompositeSetup& c, const BlockMask& mask) {
  BlockSkip skip;
  skip.bricks = c.bricks;
  if (c.mode.compositing == Compositing::Dvr && !c.classifier->preIntegrated() && !c.classifier->twoD()) skip.transparent = c.classifier;
  if (!mask.mask) skip.structureStored = mask.thresholdStored;
  return skip;
}

// What every loopback ray of a block cast shares.
struct LoopbackRays {
  const CastPass& pass;
  glm::dvec3 lo, hi;
  BlockMask mask;
  BlockSkip skip;
  int back = 0;
  double minThickMm = 0;

  // The ray's stretch in the box from the near plane; false if none.
  bool clip(const Ray& world, IndexRay& r, double& t0, double& t1) const {
    r = pass.sampler.toIndex(world);
    t0 = pass.rays.nearT(world), t1 = kInf;
    return VolumeSampler::clipToBox(r, lo, hi, t0, t1);
  }
  template <class Acc, class Keep>
  LoopbackEnd walk(const IndexRay& r, double t0, double t1, bool cutShort, Acc& acc, std::uint64_t& samples, Keep&& keep) const {
    return walkLoopbackBlock(pass.sampler, r, t0, t1, pass.stepMm, mask, back, minThickMm, cutShort, skip, acc, samples, keep);
  }
};

// Pixel i's uncut ray walked into the replay: its stretch, how it ended, its states. `acc`
// starts the ray.
template <class Acc>
void recordRay(const LoopbackRays& w, BoxReplay& replay, Acc acc, const Ray& world, std::size_t tile, std::size_t i, CastStats& st) {
  BoxReplay::Pixel& px = replay.pixel(i);
  px = {};
  IndexRay r;
  double t0, t1;
  if (!w.clip(world, r, t0, t1) || !(t1 > t0)) return;
  px.t0 = t0, px.t1 = t1, px.first = replay.kept(tile);
  if (replay.full()) {
    px.kind = BoxReplay::Kind::Uncached;
    return;
  }
  // Only states that differ from the one before are kept (a sample may add nothing).
  Acc last = acc;
  const LoopbackEnd e = w.walk(r, t0, t1, false, acc, st.samples, [&](int k, const Acc& a) {
    if (std::memcmp(&a, &last, sizeof a) == 0) return;
    replay.keep(tile, k, a);
    last = a;
  });
  px.kind = e.kind, px.exit = e.exit, px.count = replay.kept(tile) - px.first;
  replay.held(px.count);
}

// What the walk of pixel i stopped at `end` gives, from the replay: the same cases as
// walkLoopbackBlock, decided by the uncut ray's record. `acc` starts the ray.
template <class Acc>
void replayRay(const LoopbackRays& w, const BoxReplay& replay, Acc acc, const ColourContext* local, const Ray& world, std::size_t tile,
               std::size_t i, double end, Frame& frame, CastStats& st) {
  const BoxReplay::Pixel& px = replay.pixel(i);
  if (px.kind == BoxReplay::Kind::Miss) return;
  const double t1 = std::min(px.t1, end);
  if (t1 <= px.t0) return;
  ++st.raysCast;
  if (px.kind == BoxReplay::Kind::Uncached) {
    w.walk(w.pass.sampler.toIndex(world), px.t0, t1, end < px.t1, acc, st.samples, [](int, const Acc&) {});
    acc.store(frame, i);
    return;
  }
  int upTo = std::numeric_limits<int>::max();
  bool shown = px.kind == BoxReplay::Kind::EndInside && !(end < px.t1);  // not cut short
  if (px.kind == BoxReplay::Kind::Exit) {
    double first;
    upTo = sampleCount(px.t0, t1, w.pass.stepMm, px.t0, t1, first);
    shown = upTo > px.exit;  // the cut walk still reaches the exit
  }
  if (shown) {
    // A kept state points at the recording ray's colour context: point it at this ray's.
    if (replay.stateBefore(tile, px, upTo, acc)) pointAt(acc, local);
    acc.gap();
  }
  acc.store(frame, i);
}

// The replay for this cast, begun if the view has stayed for a second cast; null: cast plainly.
BoxReplay* replayFor(BoxReplay* replay, BoxReplay::Key key, std::size_t pixels, std::size_t tiles, std::size_t stateBytes, bool& record) {
  record = false;
  if (!replay || replay->holds(key)) return replay;
  if (!replay->worthRecording(key)) return nullptr;
  replay->begin(std::move(key), pixels, tiles, stateBytes);
  record = true;
  return replay;
}

}  // namespace

CastStats castBlockComposite(const Volume& volume, const VesselTree* boxTree, const Camera& camera, const CompositeSetup& c,
                             double stepVoxels, TilePool& pool, Frame& frame, int stride, std::span<const float> rayEndMm) {
  checkClassifier(c);
  CastPass pass(volume, camera, stepVoxels, pool, frame);
  pass.rayEnd = rayEndMm;
  frame.setColour(compositesColour(c.mode.compositing));
  CastSetup setup{c, colourContext(volume, c, pass.stepMm)};
  glm::dvec3 lo = pass.sampler.boxLo(), hi = pass.sampler.boxHi();
  if (boxTree && !boxTree->empty()) clipToTreeBox(volume, *boxTree, lo, hi);
  const bool loop = c.mode.loopback.enabled;
  const BlockMask mask = blockMaskFor(volume, c);
  const LoopbackRays w{pass, lo, hi, mask, blockSkipFor(c, mask), static_cast<int>(std::ceil(c.constants.loopbackDistanceMm / pass.stepMm)),
                       c.mode.loopback.minThicknessMm};
  // Replay only where ray ends are given (flow lines) and may change from frame to frame.
  const bool mayReplay = loop && !rayEndMm.empty() && stride == 1 && c.replay;
  const int ts = pool.tileSize();
  const std::size_t tilesX = static_cast<std::size_t>((frame.width + ts - 1) / ts), tilesY = static_cast<std::size_t>((frame.height + ts - 1) / ts);
  const auto tileOf = [&](int x, int y) { return static_cast<std::size_t>(y / ts) * tilesX + static_cast<std::size_t>(x / ts); };
  bool record = false;
  BoxReplay* replay = nullptr;
  withAccumulator(setup, [&](auto make) {
    using Acc = decltype(make());
    if (mayReplay) replay = replayFor(c.replay, replayKey(volume, camera, c, stepVoxels, lo, hi, ts), frame.value.size(), tilesX * tilesY, sizeof(Acc), record);
    pass.forEachPixel(pool, frame, pass.pixelsMeeting(volume, lo, hi), [&](int x, int y, std::size_t i, CastStats& st) {
      if (stride > 1 && (x % stride || y % stride)) return;
      const Ray world = pass.rays.ray(x, y);
      ColourContext local = setup.colour;  // per ray: the headlight follows the ray
      local.towardsEye = -world.direction;
      const auto start = [&] {
        auto acc = make();
        pointAt(acc, &local);
        return acc;
      };
      if (replay) {
        const std::size_t tile = tileOf(x, y);
        if (record) recordRay(w, *replay, start(), world, tile, i, st);
        replayRay(w, *replay, start(), &local, world, tile, i, pass.endOf(i), frame, st);
        return;
      }
      IndexRay r;
      double t0, t1;
      if (!w.clip(world, r, t0, t1)) return;
      const bool cutShort = pass.endOf(i) < t1;
      t1 = std::min(t1, pass.endOf(i));
      if (t1 <= t0) return;
      ++st.raysCast;
      auto acc = start();
      if (loop) w.walk(r, t0, t1, cutShort, acc, st.samples, [](int, const Acc&) {});
      else if (walkInterval(pass.sampler, r, t0, t1, pass.stepMm, t0, t1, false, acc, st.samples, w.skip)) acc.gap();
      acc.store(frame, i);
    });
  });
  if (record) replay->finish();
  return pass.finish();
}

}  // namespace tc
