#include "lumen_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/lumen_section.h"

namespace tc {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

LumenSample measureAt(const Volume& volume, const PathSample& p, const WallSearch& search) {
  if (!(volume.sampleValue(volume.indexFromWorld(p.positionMm)) > search.wallValue)) return {kNaN, kNaN, kNaN, 0};  // not in a lumen
  std::vector<std::optional<glm::dvec3>> hits = wallHits(volume, p.positionMm, p.normal, p.binormal, search);
  dropFarHits(hits, p.positionMm, 2.0);
  LumenSample s;
  s.hits = static_cast<int>(std::count_if(hits.begin(), hits.end(), [](const auto& h) { return h.has_value(); }));
  if (s.hits < (3 * search.rays) / 4) return {kNaN, kNaN, kNaN, s.hits};
  s.dMinMm = 1e300, s.dMaxMm = 0;
  const std::size_t half = hits.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    if (!hits[i] || !hits[i + half]) continue;
    const double d = glm::distance(*hits[i], *hits[i + half]);
    s.dMinMm = std::min(s.dMinMm, d), s.dMaxMm = std::max(s.dMaxMm, d);
  }
  if (s.dMaxMm == 0) s.dMinMm = s.dMaxMm = kNaN;
  s.areaMm2 = hitPolygonArea(hits, p.positionMm);
  return s;
}

double meanDiameter(const LumenSample& s) { return 0.5 * (s.dMinMm + s.dMaxMm); }

// The healthy calibre about each sample: the upper quartile of the mean diameters within five
// tree diameters (at least 5 mm) either side, so a short narrowing does not pull it down.
std::vector<double> trend(const VesselPath& path, const std::vector<LumenSample>& s) {
  std::vector<double> out(s.size(), kNaN);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double reach = std::max(5.0, 10.0 * path.samples[i].radiusMm);
    std::vector<double> near;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (std::abs(path.samples[j].arcMm - path.samples[i].arcMm) <= reach && !std::isnan(s[j].dMinMm)) near.push_back(meanDiameter(s[j]));
    if (near.empty()) continue;
    std::sort(near.begin(), near.end());
    out[i] = near[(3 * near.size()) / 4 < near.size() ? (3 * near.size()) / 4 : near.size() - 1];
  }
  return out;
}

// The reference: the median mean diameter over a segment as long as two tree diameters (at
// least 2 mm) on each side of the lesion [a, b], averaged.
double referenceDiameter(const VesselPath& path, const std::vector<LumenSample>& s, std::size_t a, std::size_t b) {
  const double length = std::max(2.0, 4.0 * path.samples[a].radiusMm);
  std::vector<double> before, after;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double arc = path.samples[j].arcMm;
    if (arc < path.samples[a].arcMm && arc >= path.samples[a].arcMm - length) before.push_back(meanDiameter(s[j]));
    if (arc > path.samples[b].arcMm && arc <= path.samples[b].arcMm + length) after.push_back(meanDiameter(s[j]));
  }
  return 0.5 * (median(before) + median(after));
}

std::vector<Stenosis> findStenoses(const VesselPath& path, const std::vector<LumenSample>& s, const LumenSettings& settings) {
  const std::vector<double> healthy = trend(path, s);
  const auto narrowed = [&](std::size_t i) { return !std::isnan(s[i].dMinMm) && s[i].dMinMm < (1 - settings.lesionNarrowing) * healthy[i]; };
  std::vector<Stenosis> out;
  for (std::size_t i = 0; i < s.size();) {
    if (!narrowed(i)) {
      ++i;
      continue;
    }
    std::size_t j = i, worst = i;
    for (; j < s.size() && narrowed(j); ++j)
      if (s[j].dMinMm < s[worst].dMinMm) worst = j;
    if (i == 0 || j == s.size()) {  // no healthy segment on one side: a taper or the path's end, not a lesion
      i = j;
      continue;
    }
    Stenosis st;
    st.referenceMm = referenceDiameter(path, s, i, j - 1);
    st.dMinMm = s[worst].dMinMm, st.arcMm = path.samples[worst].arcMm;
    st.startMm = path.samples[i].arcMm, st.endMm = path.samples[j - 1].arcMm;
    st.percent = 100.0 * (1.0 - st.dMinMm / st.referenceMm);
    if (st.percent >= settings.reportPercent) out.push_back(st);
    i = j;
  }
  std::sort(out.begin(), out.end(), [](const Stenosis& a, const Stenosis& b) { return a.percent > b.percent; });
  return out;
}

}  // namespace

LumenProfile measureLumen(const Volume& volume, const VesselPath& path, const LumenSettings& settings) {
  LumenProfile profile;
  std::vector<double> centre;
  for (const PathSample& p : path.samples) centre.push_back(volume.sampleValue(volume.indexFromWorld(p.positionMm)));
  profile.bloodValue = median(centre);
  profile.backgroundValue = volumePercentile(volume, 0.5);
  profile.wallValue = 0.5 * (profile.bloodValue + profile.backgroundValue);
  // Calcified plaque is brighter than blood: a value half the contrast above the blood bounds
  // the lumen as the wall does (else a calcified stenosis would measure as open lumen).
  profile.calciumValue = profile.bloodValue + 0.5 * (profile.bloodValue - profile.backgroundValue);
  profile.inLumen = profile.bloodValue > volumePercentile(volume, 0.9);
  if (!profile.inLumen) {  // the path runs in tissue: no wall to find
    profile.samples.assign(path.samples.size(), {kNaN, kNaN, kNaN, 0});
    return profile;
  }
  const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  for (const PathSample& p : path.samples) {
    const WallSearch search{settings.rays, profile.wallValue, settings.reachRadii * p.radiusMm + 2 * voxel, 0.125 * voxel, profile.calciumValue};
    profile.samples.push_back(measureAt(volume, p, search));
  }
  profile.stenoses = findStenoses(path, profile.samples, settings);
  return profile;
}

}  // namespace tc
