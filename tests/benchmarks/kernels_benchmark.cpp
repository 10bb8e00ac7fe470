// Kernel microbenchmarks (Google Benchmark) to guide optimisation: one trilinear sample, one
// ray's MIP, the exact ray / round-cone test, one pixel test of a projected primitive, one
// projection tile, one whole selective frame; the flow's particles, their trails and their lines
// drawn. Run: build/tests/tubecast_kernels
#include <chrono>
#include <random>

#include <benchmark/benchmark.h>

#include "model/flow/flow_phantom.h"
#include "model/flow/particles.h"
#include "model/flow/tmip.h"
#include "model/transfer_presets.h"
#include "renderer/lines/line_raster.h"
#include "renderer/view_defaults.h"
#include "flow_fixtures.h"
#include "render_fixtures.h"
#include "test_paths.h"
#include "renderer/projection/footprint.h"
#include "renderer/projection/round_cone_x4.h"
#include "renderer/display.h"
#include "renderer/frame_renderer.h"
#include "renderer/cast/selective_mip.h"
#include "renderer/cast/mip_kernels.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {
namespace {

const Scene& phantom() { return test::smallPhantom(); }

void BM_TrilinearSample(benchmark::State& state) {
  const VolumeSampler s(phantom().volume);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  std::vector<glm::dvec3> points(4096);
  for (auto& p : points) p = {u(rng), u(rng), u(rng) * 0.5};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.sample(points[i++ & 4095]));
  }
}
BENCHMARK(BM_TrilinearSample);

void BM_RayMip100Samples(benchmark::State& state) {
  const VolumeSampler s(phantom().volume);
  const IndexRay r{{2.0, 3.0, 4.0}, glm::normalize(glm::dvec3(1.0, 0.7, 0.3)) / 0.8};
  for (auto _ : state) {
    MipSample m;
    mipAlong(s, r, 0.0, 100 * 0.4 * 0.5 + 0.1, 0.4 * 0.5, -1e9, 1e9, true, m);
    benchmark::DoNotOptimize(m.value);
  }
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(BM_RayMip100Samples);
// Short rays as a frame casts them (8 to 24 samples, random places and directions, so that their
// branches cannot be learnt), without and with the refinement of the peak (the argument).
void BM_RayMipRandom(benchmark::State& state) {
  const VolumeSampler s(phantom().volume);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct ShortRay {
    IndexRay r;
    double length;
  };
  std::vector<ShortRay> rays;
  for (int k = 0; k < 4096; ++k) {
    const glm::dvec3 origin(5 + 40 * u(rng), 5 + 40 * u(rng), 2 + 10 * u(rng));
    const glm::dvec3 d = glm::normalize(glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)) / 0.8;
    rays.push_back({{origin, d}, 0.2 * (8 + 16 * u(rng))});
  }
  std::size_t k = 0;
  for (auto _ : state) {
    MipSample m;
    const ShortRay& r = rays[k++ & 4095];
    mipAlong(s, r.r, 0.0, r.length, 0.2, -1e9, 1e9, true, m);
    if (state.range(0)) refinePeak(s, r.r, 0.0, 1e9, 0.2, m);
    benchmark::DoNotOptimize(m.value);
  }
}
BENCHMARK(BM_RayMipRandom)->Arg(0)->Arg(1);

void BM_RoundConeHit(benchmark::State& state) {
  const RoundCone c = RoundCone::make({0, 0, 0}, 2.0, {0.5, 0.1, 0}, 2.1);
  const glm::dvec3 eye(3, -300, 1);
  const auto prepared = c.prepare(eye);
  std::vector<glm::dvec3> dirs(256);
  for (int i = 0; i < 256; ++i) dirs[i] = glm::normalize(glm::dvec3(0.25 + 0.01 * (i % 16), 1, 0.01 * (i / 16)) - glm::dvec3(0.0)) ;
  for (auto& d : dirs) d = glm::normalize(glm::dvec3(-eye.x, -eye.y, -eye.z) + glm::dvec3(d.x - 0.3, 0, d.z - 0.05) * 30.0);
  std::size_t i = 0;
  for (auto _ : state) {
    double t0, t1;
    benchmark::DoNotOptimize(c.intersect(prepared, dirs[i++ & 255], t0, t1));
  }
}
BENCHMARK(BM_RoundConeHit);

// The same rays four at a time (round_cone_x4.h); items are rays.
void BM_RoundConeHit4(benchmark::State& state) {
  const RoundCone c = RoundCone::make({0, 0, 0}, 2.0, {0.5, 0.1, 0}, 2.1);
  const glm::dvec3 eye(3, -300, 1);
  const auto prepared = c.prepare(eye);
  std::vector<double> dx(256 + 3), dy(256 + 3), dz(256 + 3, 1.0);
  for (int i = 0; i < 256; ++i) {
    glm::dvec3 d = glm::normalize(glm::dvec3(0.25 + 0.01 * (i % 16), 1, 0.01 * (i / 16)));
    d = glm::normalize(-eye + glm::dvec3(d.x - 0.3, 0, d.z - 0.05) * 30.0);
    dx[i] = d.x;
    dy[i] = d.y;
    dz[i] = d.z;
  }
  std::size_t i = 0;
  double t0[4], t1[4];
  for (auto _ : state) {
    const std::size_t k = (i += 4) & 255;
    benchmark::DoNotOptimize(intersect4(c, prepared, &dx[k], &dy[k], &dz[k], t0, t1));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_RoundConeHit4);

// What a dispatch to the tile pool costs: two tasks of 200 us each on two threads take 200 us
// plus the wake-up of the sleeping worker (400 us if it never wakes in time).
void BM_PoolDispatch(benchmark::State& state) {
  TilePool pool(2);
  const auto spin = [](int, int) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
    while (std::chrono::steady_clock::now() < until) {
    }
  };
  for (auto _ : state) pool.run(2, [&](int i, int t) { spin(i, t); });
}
BENCHMARK(BM_PoolDispatch)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SelectiveFramePhantom(benchmark::State& state) {
  const Scene& s = phantom();
  TilePool pool(static_cast<int>(state.range(0)));
  FrameRenderer r(pool);
  Frame f;
  const Camera c = Camera::fitted(s.tree.bounds(true), 30, 20, 1.0, 20, 500, 500);
  ViewSettings v;
  RenderStats st{};
  for (auto _ : state) {
    st = r.render(s, {}, c, v, f);
    benchmark::DoNotOptimize(f.value.data());
  }
  state.counters["project_ms"] = st.project.projectMs;
  state.counters["cast_ms"] = st.cast.castMs;
  state.counters["tests"] = static_cast<double>(st.project.pixelTests);
  state.counters["hits"] = static_cast<double>(st.project.pixelHits);
  state.counters["samples"] = static_cast<double>(st.cast.samples);
}
BENCHMARK(BM_SelectiveFramePhantom)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The CPU display pass of a full-window selective MIP frame (1920x1080, mostly background), on
// two threads, as headless renders take it (a fresh buffer, argument 0) and `bench` does (its
// buffer kept, 1).
void BM_DisplayFrame1080(benchmark::State& state) {
  const Scene& s = phantom();
  TilePool pool(2);
  FrameRenderer r(pool);
  Frame f;
  r.render(s, {}, Camera::fitted(s.tree.bounds(true), 30, 20, 1.0, 20, 1920, 1080), ViewSettings{}, f);
  DisplayOptions d;
  d.window = 1000, d.level = 500;
  std::vector<std::uint8_t> rgb;
  for (auto _ : state) {
    if (state.range(0)) displayFrameInto(f, d, rgb, &pool);
    else rgb = displayFrame(f, d, &pool);
    benchmark::DoNotOptimize(rgb.data());
  }
}
BENCHMARK(BM_DisplayFrame1080)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// One thread, the phantom seen at 500x500: what the projection and cast benchmarks share.
struct PhantomView {
  const Scene& s = phantom();
  TilePool pool{1};
  TubeProjector projector;
  Footprint fp;
  Camera c = Camera::fitted(s.tree.bounds(true), 30, 20, 1.0, 20, 500, 500);
};

void BM_ProjectionOnly(benchmark::State& state) {
  PhantomView v;
  TubeSettings o;
  o.simplifyTolerance = static_cast<double>(state.range(0)) / 1000.0;
  ProjectStats st{};
  for (auto _ : state) st = v.projector.project(v.s.tree, {}, v.c, o, false, v.pool, v.fp);
  state.counters["tests"] = static_cast<double>(st.pixelTests);
  state.counters["ns_per_test"] = benchmark::Counter(static_cast<double>(st.pixelTests), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ProjectionOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_CastOnly(benchmark::State& state) {
  PhantomView v;
  v.projector.project(v.s.tree, {}, v.c, {}, false, v.pool, v.fp);
  Frame f;
  CastStats st{};
  for (auto _ : state) st = castSelectiveMip(v.s.volume, v.s.tree, v.fp, v.c, {}, v.pool, f);
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(st.samples), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CastOnly)->Unit(benchmark::kMillisecond);

// 10,000 particles in the flow phantom: one RK4 step each (reseeds included; with the path line
// followed back for their class, 1, or not, 0), on one thread or two (the second argument);
// then their trails copied into lines.
using test::flowPhantom;

ParticleSystem tenThousandParticles(bool history = true, int threads = 1) {
  ParticleOptions o;
  o.count = 10000;
  if (!history) o.historyMs = 0;  // reseeds then skip the path line followed back
  o.threads = threads;
  ParticleSystem ps(flowPhantom().field, FlowMask(flowPhantom().field.grid, flowPhantom().lumen), o, 150);
  ps.advanceTo(250);
  return ps;
}

void BM_ParticleStep(benchmark::State& state) {
  ParticleSystem ps = tenThousandParticles(state.range(0) != 0, static_cast<int>(state.range(1)));
  for (auto _ : state) ps.advanceTo(ps.timeMs() + ps.stepMs());
  state.counters["reseeds/step"] = benchmark::Counter(static_cast<double>(ps.reseeded()) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_ParticleStep)->Args({1, 1})->Args({0, 1})->Args({1, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParticleTrails(benchmark::State& state) {
  const ParticleSystem ps = tenThousandParticles(true, static_cast<int>(state.range(0)));
  FlowLines lines;
  for (auto _ : state) ps.trails(lines);
}
BENCHMARK(BM_ParticleTrails)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// A frame's particle work as the window does it on two threads: one step, then the trails.
void BM_ParticleStepAndTrails(benchmark::State& state) {
  ParticleSystem ps = tenThousandParticles(true, 2);
  FlowLines lines;
  for (auto _ : state) {
    ps.advanceTo(ps.timeMs() + ps.stepMs());
    ps.trails(lines);
  }
}
BENCHMARK(BM_ParticleStepAndTrails)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 10,000 particles' trails, the phantom's TMIP and the flow bench's camera at 500x500, on
// two threads: what the line and box-cast benchmarks share.
struct FlowView {
  FlowLines lines;
  Scene s;
  Camera c;
  TilePool pool{2};
  FlowView() {
    tenThousandParticles(true, 2).trails(lines);
    s.volume = temporalMaximum(flowPhantom().field.grid, flowPhantom().magnitude);
    c = defaultCamera(s, 0, 30, 1.0, 20, 500, 500);
  }
};

// Those trails drawn, merged as the window draws them.
void BM_LineRaster(benchmark::State& state) {
  FlowView v;
  LineImage image;
  LineStats st;
  for (auto _ : state) st = rasterizeLines(v.lines, v.c, LineStyle{}, v.pool, image);
  state.counters["segments"] = static_cast<double>(st.segments);
  state.counters["pixels"] = static_cast<double>(st.pixelsWritten);
}
BENCHMARK(BM_LineRaster)->Unit(benchmark::kMillisecond)->UseRealTime();

// The flow bench's composited frame through the box, the cast alone: DVR with loopback of the
// TMIP, each ray stopped at those lines' depth. Arg 0: the camera nudged every frame, so each is
// cast afresh; arg 1: the camera still, so frames are replayed from the kept cast (box_replay.h).
void BM_BoxDvrLoopbackCast(benchmark::State& state) {
  FlowView v;
  LineImage image;
  rasterizeLines(v.lines, v.c, LineStyle{}, v.pool, image);
  FrameRenderer renderer(v.pool);
  ViewSettings view;
  view.path = RenderPath::Block;
  view.mode.compositing = Compositing::Dvr;
  view.mode.loopback.enabled = true;
  view.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(v.s.volume, v.s.tree));
  Camera nudged[2] = {v.c, v.c};
  if (state.range(0) == 0) nudged[1].orbit(1e-6, 0);
  Frame f;
  RenderStats st;
  int k = 0;
  for (auto _ : state) st = renderer.render(v.s, {}, nudged[k++ % 2], view, f, image.depthMm);
  state.counters["samples"] = static_cast<double>(st.cast.samples);
  state.counters["rays"] = static_cast<double>(st.cast.raysCast);
}
BENCHMARK(BM_BoxDvrLoopbackCast)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tc

BENCHMARK_MAIN();
