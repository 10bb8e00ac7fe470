#include "bench_reformat.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "renderer/reformat/reformat_render.h"

namespace tc {

namespace {

// The slab sampled at a sixteenth of a voxel, with the same layout.
ReformatImage fineSlab(const Volume& volume, const ReformatLayout& l, const SlabSettings& slab, TilePool& pool) {
  ReformatImage out;
  renderReformat(volume, l, {slab.thicknessMm, slab.mode, 1.0 / 16}, pool, out);
  return out;
}

struct SlabError {
  double meanPct = 0, maxPct = 0;
};

SlabError compare(const ReformatImage& a, const ReformatImage& b, double range) {
  SlabError e;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (std::isnan(a.values[i]) || std::isnan(b.values[i])) continue;
    const double d = 100.0 * std::abs(a.values[i] - b.values[i]) / range;
    e.meanPct += d, e.maxPct = std::max(e.maxPct, d), ++n;
  }
  if (n) e.meanPct /= static_cast<double>(n);
  return e;
}

}  // namespace

nlohmann::ordered_json runReformatBench(const BenchScene& scene, int size, int threads, int repeats) {
  const Volume& volume = scene.scene.volume;
  const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  const VesselPath path = longestLeafPath(scene.scene.tree, {0.25 * voxel, 0});
  TilePool pool(threads);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::printf("\nvessel views (%s, path %.1f mm, %dx%d, %d threads): view, slab, median_ms, p90_ms, err_mean%%, err_max%% (against a 1/16-voxel slab step)\n",
              scene.name.c_str(), path.lengthMm(), size, size, pool.threads());
  for (ReformatView view : {ReformatView::Cross, ReformatView::Straightened, ReformatView::Stretched, ReformatView::Projected, ReformatView::Axial}) {
    for (const SlabSettings slab : {SlabSettings{0, SlabMode::Mip}, SlabSettings{5, SlabMode::Mip}, SlabSettings{5, SlabMode::Mean}}) {
      ReformatSettings s;
      s.view = view, s.width = s.height = size;
      std::vector<double> ms;
      ReformatImage image;
      for (int k = 0; k < repeats; ++k) {
        s.cursorArcMm = path.lengthMm() * (k + 0.5) / repeats;  // the cursor dragged along the path
        const auto t0 = std::chrono::steady_clock::now();
        const ReformatLayout l = layoutReformat(path, volume, s);
        renderReformat(volume, l, slab, pool, image);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      const ReformatLayout l = layoutReformat(path, volume, s);
      renderReformat(volume, l, slab, pool, image);
      const SlabError e = slab.thicknessMm > 0 ? compare(image, fineSlab(volume, l, slab, pool), volume.valueMax() - volume.valueMin()) : SlabError{};
      std::sort(ms.begin(), ms.end());
      const double median = ms[ms.size() / 2], p90 = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
      const char* mode = slab.thicknessMm == 0 ? "plane" : slab.mode == SlabMode::Mip ? "mip 5 mm" : "mean 5 mm";
      std::printf("%-8s %-13s %-10s %8.2f %8.2f %9.4f %9.4f\n", scene.name.c_str(), reformatViewName(view), mode, median, p90, e.meanPct, e.maxPct);
      rows.push_back({{"scene", scene.name}, {"view", reformatViewName(view)}, {"slab", mode}, {"size", size}, {"threads", pool.threads()},
                      {"median_ms", median}, {"p90_ms", p90}, {"err_mean_pct", e.meanPct}, {"err_max_pct", e.maxPct}});
    }
  }
  return rows;
}

}  // namespace tc
