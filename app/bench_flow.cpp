#include "bench_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "model/extraction/extract.h"
#include "model/flow/flow_phantom.h"
#include "model/io/volume_io.h"
#include "model/flow/particles.h"
#include "model/flow/tmip.h"
#include "model/flow/velocity_io.h"
#include "model/transfer_presets.h"
#include "renderer/frame_renderer.h"
#include "renderer/lines/line_frame.h"
#include "renderer/lines/line_raster.h"
#include "renderer/view_defaults.h"
#include "ui/flow_setup.h"

namespace tc {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// One turn of solid-body rotation (5 rad/s) at multiples of the default step: how far the circle
// of radius 20 mm misses closing, as a share of the radius.
nlohmann::ordered_json integratorRows() {
  VelocityField f;
  f.grid.dims = {96, 96, 4};
  f.grid.originMm = glm::dvec3(-47.5, -47.5, -1.5);
  std::vector<float> v(3 * f.grid.voxelCount());
  for (std::size_t i = 0; i < f.grid.voxelCount(); ++i) {
    const glm::dvec3 p = f.grid.worldFromIndex(glm::dvec3(static_cast<double>(i % 96), static_cast<double>(i / 96 % 96), 0));
    v[3 * i] = static_cast<float>(-5 * p.y), v[3 * i + 1] = static_cast<float>(5 * p.x);
  }
  f.phases.push_back(std::move(v));
  const VelocitySampler s(f);
  const double turnMs = 1000 * 2 * M_PI / 5, step = defaultStepMs(f);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (double k : {1.0, 4.0, 16.0, 64.0}) {
    const int n = static_cast<int>(std::ceil(turnMs / (k * step)));
    glm::dvec3 x(20, 0, 0);
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) x = rk4Step(s, x, 0, turnMs / n);
    const double ms = msSince(t0), miss = glm::distance(x, glm::dvec3(20, 0, 0)) / 20;
    std::printf("flow     rk4 solid-body turn        step %6.2f ms (%3.0fx default): %5d steps, closes within %.2e of the radius, %.0f ns a step\n",
                turnMs / n, k, n, miss, 1e6 * ms / n);
    rows.push_back({{"what", "integrator"}, {"step_ms", turnMs / n}, {"steps_per_turn", n}, {"closure_error", miss}, {"ns_per_step", 1e6 * ms / n}});
  }
  return rows;
}

// The lines of one camera drawn exactly (every segment) and merged (the default): times, and
// the merged picture against the exact one (covered pixels that differ; median depth gap).
nlohmann::ordered_json lineRows(const std::string& name, const FlowLines& lines, const Camera& c, TilePool& pool) {
  LineStyle exact;
  exact.simplifyPx = 0;
  LineImage a, b;
  std::vector<double> exactMs, mergedMs;
  LineStats sa, sb;
  for (int k = 0; k < 5; ++k) {
    sa = rasterizeLines(lines, c, exact, pool, a);
    sb = rasterizeLines(lines, c, LineStyle{}, pool, b);
    exactMs.push_back(sa.rasterMs);
    mergedMs.push_back(sb.rasterMs);
  }
  std::size_t covered = 0, differ = 0;
  std::vector<double> gaps;
  for (std::size_t i = 0; i < a.depthMm.size(); ++i) {
    covered += a.covered(i);
    differ += a.covered(i) != b.covered(i);
    if (a.covered(i) && b.covered(i)) gaps.push_back(std::abs(a.depthMm[i] - b.depthMm[i]));
  }
  const double differPct = covered ? 100.0 * static_cast<double>(differ) / static_cast<double>(covered) : 0.0, gap = median(gaps);
  std::printf("flow     %-8s lines 500x500: exact %.1f ms (%llu segments), merged %.1f ms (%llu segments); %.2f %% of covered pixels differ, "
              "median depth gap %.3f mm\n",
              name.c_str(), median(exactMs), static_cast<unsigned long long>(sa.segments), median(mergedMs), static_cast<unsigned long long>(sb.segments),
              differPct, gap);
  return {{"what", "lines"}, {"scene", name}, {"size", 500}, {"exact_ms", median(exactMs)}, {"exact_segments", sa.segments},
          {"merged_ms", median(mergedMs)}, {"merged_segments", sb.segments}, {"covered_differ_percent", differPct}, {"median_depth_gap_mm", gap}};
}

// The flow bench's view of the anatomy: DVR with loopback, through the box or the tree.
ViewSettings flowView(const Scene& s, RenderPath path) {
  ViewSettings view;
  view.path = path;
  view.mode.compositing = Compositing::Dvr;
  view.mode.loopback.enabled = true;
  view.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
  return view;
}

// The composited frame, turning (a new view every frame, as while the camera is dragged): lines
// drawn, the cast (block, or selective when the scene has a tree) stopped at them, median ms.
nlohmann::ordered_json compositedFrame(const std::string& name, const Scene& s, const FlowLines& lines, int threads, int repeats) {
  TilePool pool(threads);
  FrameRenderer renderer(pool);
  const ViewSettings view = flowView(s, s.tree.empty() ? RenderPath::Block : RenderPath::Selective);
  Camera c = defaultCamera(s, 0, 30, 1.0, 20, 500, 500);
  std::vector<double> raster, total, cast;
  LineImage image;
  Frame f;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = Clock::now();
    const LineStats st = rasterizeLines(lines, c, LineStyle{}, pool, image);
    const RenderStats rs = renderer.render(s, {}, c, view, f, image.depthMm);
    attachLines(image, false, f);
    total.push_back(msSince(t0));
    raster.push_back(st.rasterMs);
    cast.push_back(rs.cast.castMs);
    c.orbit(360.0 / repeats, 0);
  }
  const char* path = s.tree.empty() ? "block" : "selective";
  std::printf("flow     %-8s %-9s DVR+loopback+lines 500x500, %zu lines: median %.1f ms a frame (lines %.1f ms, cast %.1f ms), %d threads\n", name.c_str(),
              path, lines.lineCount(), median(total), median(raster), median(cast), threads);
  return {{"what", "composited frame"}, {"scene", name},           {"path", path},          {"size", 500},
          {"lines", lines.lineCount()}, {"median_ms", median(total)}, {"lines_ms", median(raster)}, {"cast_ms", median(cast)},
          {"threads", threads}};
}

// The first `count` of `lines`.
FlowLines firstLines(const FlowLines& lines, std::size_t count) {
  FlowLines some;
  for (std::size_t l = 0; l < std::min(count, lines.lineCount()); ++l) {
    some.beginLine(lines.lineClass[l]);
    for (std::uint32_t i = lines.lineStart[l]; i < lines.lineStart[l + 1]; ++i) some.addPoint(lines.points[i], lines.speedMmS[i], lines.timeMs[i]);
    some.endLine();
  }
  return some;
}

// The composited frame of cine playback through the box: the camera still, the particles moved
// on by a cine frame (4 steps, untimed: the particle rows time them) before each frame, their
// first `count` lines drawn and the cast stopped at them (replayed from the kept cast once the
// view has stayed for two frames), median ms.
nlohmann::ordered_json cineFrame(const std::string& name, const Scene& s, ParticleSystem& ps, std::size_t count, int threads, int repeats) {
  TilePool pool(threads);
  FrameRenderer renderer(pool);
  const ViewSettings view = flowView(s, RenderPath::Block);
  const Camera c = defaultCamera(s, 0, 30, 1.0, 20, 500, 500);
  std::vector<double> raster, total, cast;
  double recordMs = 0;  // the second frame: every ray walked to the box's end and kept
  LineImage image;
  Frame f;
  FlowLines lines;
  for (int k = 0; k < repeats + 2; ++k) {  // the first two cast afresh and record
    ps.advanceTo(ps.timeMs() + 4 * ps.stepMs());
    ps.trails(lines);
    const FlowLines some = firstLines(lines, count);
    const auto t0 = Clock::now();
    const LineStats st = rasterizeLines(some, c, LineStyle{}, pool, image);
    const RenderStats rs = renderer.render(s, {}, c, view, f, image.depthMm);
    attachLines(image, false, f);
    if (k == 1) recordMs = msSince(t0);
    if (k < 2) continue;
    total.push_back(msSince(t0));
    raster.push_back(st.rasterMs);
    cast.push_back(rs.cast.castMs);
  }
  const std::size_t drawn = std::min(count, lines.lineCount());
  const double keptMb = static_cast<double>(renderer.replayBytes()) / (1 << 20);
  std::printf("flow     %-8s block     DVR+loopback+lines 500x500, %zu lines, cine (camera still, particles moving): median %.1f ms a frame (lines %.1f ms, "
              "cast %.1f ms; the kept cast %.1f MB, kept in a frame of %.1f ms), %d threads\n",
              name.c_str(), drawn, median(total), median(raster), median(cast), keptMb, recordMs, threads);
  return {{"what", "composited cine frame"}, {"scene", name}, {"path", "block"}, {"size", 500}, {"lines", drawn}, {"median_ms", median(total)},
          {"lines_ms", median(raster)}, {"cast_ms", median(cast)}, {"kept_cast_mb", keptMb}, {"recording_frame_ms", recordMs}, {"threads", threads}};
}

// The scene's composited frame with `lines`, and with the first `fewer` of them (the window's
// default particle count); through the whole box, then through `tree` (extracted from the
// anatomy: the selective path the window takes once a tree is given).
void compositedRows(const std::string& name, Scene& s, VesselTree tree, ParticleSystem& ps, std::size_t fewer, int threads, int repeats,
                    nlohmann::ordered_json& rows) {
  TilePool pool(threads);
  FlowLines lines;
  ps.trails(lines);
  rows.push_back(lineRows(name, lines, defaultCamera(s, 0, 30, 1.0, 20, 500, 500), pool));
  const FlowLines some = firstLines(lines, fewer);
  for (int withTree = 0; withTree < 2; ++withTree) {
    if (withTree) s.tree = std::move(tree);
    rows.push_back(compositedFrame(name, s, lines, threads, repeats));
    if (some.lineCount() < lines.lineCount()) rows.push_back(compositedFrame(name, s, some, threads, repeats));
    if (withTree) continue;
    rows.push_back(cineFrame(name, s, ps, lines.lineCount(), threads, repeats));
    if (some.lineCount() < lines.lineCount()) rows.push_back(cineFrame(name, s, ps, fewer, threads, repeats));
  }
}

// A tree from a segmentation on the anatomy's grid: its voxels >= 0.5 grown from the largest
// vesselness.
VesselTree treeOfMask(const Volume& grid, const std::vector<std::uint8_t>& inside) {
  ExtractSettings e;
  e.threshold = std::pair(0.5, 1.0);
  return extractTree(volumeOnGrid(grid, std::span<const std::uint8_t>(inside)), e).tree;
}

}  // namespace

nlohmann::ordered_json runFlowBench(const std::string& dataDir, int particles, int threads, int repeats) {
  nlohmann::ordered_json rows = integratorRows();
  FlowPhantomOptions po;
  po.inletMeanMS = readInletWaveform(dataDir + "/flow4d-inlet-profiles");
  const FlowPhantom ph = makeFlowPhantom(po);
  ParticleOptions o;
  o.count = particles;
  o.threads = threads;
  ParticleSystem ps(ph.field, FlowMask(ph.field.grid, ph.lumen), o, 250 - o.trailMs);
  ps.advanceTo(250);
  std::vector<double> step, frame;
  FlowLines lines;
  for (int k = 0; k < repeats; ++k) {
    auto t0 = Clock::now();
    ps.advanceTo(ps.timeMs() + ps.stepMs());
    ps.trails(lines);
    step.push_back(msSince(t0));
    t0 = Clock::now();
    ps.advanceTo(ps.timeMs() + 4 * ps.stepMs());  // a cine frame at a twentieth of real time
    ps.trails(lines);
    frame.push_back(msSince(t0));
  }
  std::printf("flow     phantom  %d particles: one step and the trails %.2f ms, a cine frame (4 steps) %.2f ms, %d threads\n", particles, median(step),
              median(frame), threads);
  rows.push_back({{"what", "particles"}, {"particles", particles}, {"step_ms", ps.stepMs()}, {"one_step_and_trails_ms", median(step)},
                  {"cine_frame_ms", median(frame)}, {"threads", threads}});
  Scene phantom;
  phantom.volume = temporalMaximum(ph.field.grid, ph.magnitude);
  compositedRows("phantom", phantom, treeOfMask(phantom.volume, ph.lumen), ps, FlowSetup{}.particles, threads, repeats, rows);
  FlowSetup carotid;
  carotid.sources.fields = {dataDir + "/vtk-carotid-pcmra/carotid.vtk"};
  carotid.sources.unit = VelocityUnit::CentimetresPerSecond;
  carotid.particles = particles;
  const VelocityField cf = readVelocityField(carotid.sources);
  LoadedScene cs = flowAnatomyScene(carotid, cf);
  std::string how;
  const FlowMask mask = particleMask(carotid, cs.scene, defaultTransferFunction(cs.scene.volume, cs.scene.tree), how);
  ParticleSystem cp(cf, mask, particleOptionsFor(carotid, mask), -4 * carotid.trailMs);
  cp.advanceTo(0);
  // The carotid's tree: the cerebral MRA mask of its intensities (the file's scalars). Its lines
  // stay those seeded without the tree (the window reseeds them inside it).
  ExtractSettings e;
  e.method = ExtractMethod::MraMask;
  VesselTree ctree = extractTree(readVolume(carotid.sources.fields.front()), e).tree;
  compositedRows("carotid", cs.scene, std::move(ctree), cp, FlowSetup{}.particles, threads, repeats, rows);
  return rows;
}

}  // namespace tc
