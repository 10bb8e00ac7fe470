#include "bench_scaling.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "renderer/frame_renderer.h"
#include "renderer/view_defaults.h"

namespace tc {

Volume upsampled(const Volume& v, int k) {
  Volume out;
  out.dims = {v.dims[0] * k, v.dims[1] * k, v.dims[2] * k};
  out.spacingMm = v.spacingMm / static_cast<double>(k);
  out.direction = v.direction;
  // New voxel i sits at old index (i + 0.5) / k - 0.5: the same box, k times finer.
  out.originMm = v.worldFromIndex(glm::dvec3(0.5 / k - 0.5));
  out.valueOffset = v.valueOffset;
  out.valueScale = v.valueScale;
  out.sourceType = v.sourceType;
  auto* buffer = static_cast<std::uint16_t*>(allocateConversionBuffer(ElementType::UInt16, out.voxelCount()));
  std::uint16_t* p = buffer;
  for (std::int64_t z = 0; z < out.dims[2]; ++z)
    for (std::int64_t y = 0; y < out.dims[1]; ++y)
      for (std::int64_t x = 0; x < out.dims[0]; ++x)
        *p++ = static_cast<std::uint16_t>(v.sampleStored(glm::dvec3((x + 0.5) / k - 0.5, (y + 0.5) / k - 0.5, (z + 0.5) / k - 0.5)) + 0.5f);
  out.voxels.reset(buffer);
  out.updateStoredRange();
  return out;
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

ScalingRow measure(const Scene& s, BenchPath path, int frames, int size, TilePool& pool) {
  ScalingRow row;
  row.path = path;
  row.points = s.tree.pointCount();
  row.voxels = s.volume.voxelCount();
  FrameRenderer r(pool);
  ViewSettings v;
  v.path = path == BenchPath::Selective ? RenderPath::Selective : RenderPath::Block;
  v.blockBox = path == BenchPath::BlockVessels ? BlockBox::Vessels : BlockBox::Volume;
  Frame f;
  std::vector<double> total, project, cast;
  double covered = 0, samples = 0;
  r.render(s, {}, defaultCamera(s, 0, 20.0, 1.0, 20.0, size, size), v, f);  // warm-up: buffers, caches
  for (int k = 0; k < frames; ++k) {
    const Camera c = defaultCamera(s, 360.0 * k / frames, 20.0, 1.0, 20.0, size, size);
    const auto t0 = std::chrono::steady_clock::now();
    const RenderStats st = r.render(s, {}, c, v, f);
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    project.push_back(st.project.projectMs);
    cast.push_back(st.cast.castMs);
    covered += static_cast<double>(v.path == RenderPath::Selective ? st.project.covered : st.cast.raysCast);
    samples += static_cast<double>(st.cast.samples);
  }
  row.medianMs = median(total);
  row.projectMs = median(project);
  row.castMs = median(cast);
  row.coveredPx = covered / frames;
  row.samples = samples / frames;
  return row;
}

double medianSpacing(const VesselTree& t) {
  std::vector<double> d;
  for (std::size_t v = 0; v < t.vesselCount(); ++v) {
    const auto pts = t.pointsOf(static_cast<int>(v));
    for (std::size_t i = 1; i < pts.size(); ++i) d.push_back(glm::distance(pts[i].positionMm, pts[i - 1].positionMm));
  }
  return median(d);
}

}  // namespace

std::vector<ScalingRow> runScaling(const BenchScene& scene, int frames, int size, int threads) {
  std::vector<ScalingRow> rows;
  TilePool& pool = sharedPool(threads);
  const double spacing = medianSpacing(scene.scene.tree);
  for (double f : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    Scene s;
    s.volume = upsampled(scene.scene.volume, 1);  // a copy (Volume holds a unique buffer)
    s.tree = scene.scene.tree.resampled(spacing * f);
    ScalingRow row = measure(s, BenchPath::Selective, frames, size, pool);
    row.kind = "points";
    row.factor = f;
    std::fprintf(stderr, "bench: scaling %s: spacing x%g: %llu points, %.2f ms\n", scene.name.c_str(), f,
                 static_cast<unsigned long long>(row.points), row.medianMs);
    rows.push_back(row);
  }
  for (int k : {1, 2, 4}) {
    Scene s;
    s.volume = upsampled(scene.scene.volume, k);
    s.tree = scene.scene.tree;
    for (BenchPath path : {BenchPath::Selective, BenchPath::BlockVessels, BenchPath::BlockVolume}) {
      ScalingRow row = measure(s, path, frames, size, pool);
      row.kind = "voxels";
      row.factor = k;
      std::fprintf(stderr, "bench: scaling %s: voxels x%d per axis (%llu), %s: %.2f ms\n", scene.name.c_str(), k,
                   static_cast<unsigned long long>(row.voxels), benchPathName(path), row.medianMs);
      rows.push_back(row);
    }
  }
  return rows;
}

nlohmann::ordered_json scalingJson(const std::vector<ScalingRow>& rows) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ScalingRow& r : rows)
    a.push_back({{"kind", r.kind}, {"mode", benchPathName(r.path)}, {"factor", r.factor}, {"points", r.points}, {"voxels", r.voxels},
                 {"median_ms", r.medianMs}, {"project_ms", r.projectMs}, {"cast_ms", r.castMs}, {"covered_px", r.coveredPx},
                 {"samples", r.samples}});
  return a;
}

}  // namespace tc
