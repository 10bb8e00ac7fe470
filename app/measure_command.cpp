// `tubecast measure`: the lumen along a vessel path (minimum and maximum diameter, area) as
// CSV, one row per path sample, and the stenoses found on it.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "commands.h"
#include "model/input_error.h"
#include "path_options.h"
#include "renderer/reformat/lumen_profile.h"

namespace tc {

namespace {

struct MeasureOptions {
  PathOptions path;
  std::string csv;
  LumenSettings lumen;
};

void writeProfileCsv(const std::string& file, const VesselPath& path, const LumenProfile& profile) {
  std::ofstream out(file);
  if (!out) throw InputError(file + ": cannot write");
  out << "arc_mm,x_mm,y_mm,z_mm,tx,ty,tz,nx,ny,nz,radius_tree_mm,d_min_mm,d_max_mm,area_mm2\n";
  char line[512];
  for (std::size_t i = 0; i < path.samples.size(); ++i) {
    const PathSample& p = path.samples[i];
    const LumenSample& s = profile.samples[i];
    std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.4f\n", p.arcMm, p.positionMm.x, p.positionMm.y,
                  p.positionMm.z, p.tangent.x, p.tangent.y, p.tangent.z, p.normal.x, p.normal.y, p.normal.z, p.radiusMm, s.dMinMm, s.dMaxMm, s.areaMm2);
    out << line;
  }
  if (!out.flush()) throw InputError(file + ": write failed");
}

int runMeasure(const MeasureOptions& o) {
  const LoadedPath lp = loadPath(o.path);
  const LumenProfile profile = measureLumen(lp.loaded.scene.volume, lp.path, o.lumen);
  if (!profile.inLumen)
    throw InputError("the path to vessel " + std::to_string(o.path.vessel) + " does not run in a lumen: its median value " +
                     std::to_string(profile.bloodValue) + " is not above the volume's 90th percentile (check --tubes-frame)");
  if (!o.csv.empty()) writeProfileCsv(o.csv, lp.path, profile);
  std::size_t measured = 0;
  double dMin = 1e300, dMax = 0;
  for (const LumenSample& s : profile.samples)
    if (!std::isnan(s.dMinMm)) ++measured, dMin = std::min(dMin, s.dMinMm), dMax = std::max(dMax, s.dMaxMm);
  std::printf("path %.2f mm, %zu samples (%zu measured), wall at %.6g (blood %.6g, background %.6g); diameter %.2f .. %.2f mm\n", lp.path.lengthMm(),
              lp.path.samples.size(), measured, profile.wallValue, profile.bloodValue, profile.backgroundValue, measured ? dMin : 0.0, dMax);
  for (const Stenosis& s : profile.stenoses)
    std::printf("stenosis %.1f %% at %.2f mm (d_min %.2f mm, reference %.2f mm, lesion %.2f .. %.2f mm)\n", s.percent, s.arcMm, s.dMinMm,
                s.referenceMm, s.startMm, s.endMm);
  if (profile.stenoses.empty()) std::printf("no stenosis of %.0f %% or more\n", o.lumen.reportPercent);
  if (!o.csv.empty()) std::printf("wrote %s\n", o.csv.c_str());
  return 0;
}

}  // namespace

Command addMeasureCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("measure", "Lumen diameters and area along a vessel path (CSV), and its stenoses");
  auto o = std::make_shared<MeasureOptions>();
  addPathOptions(*cmd, o->path);
  cmd->add_option("--csv", o->csv, "Write the profile here, one row per path sample");
  cmd->add_option("--rays", o->lumen.rays, "Rays about each sample")->check(CLI::Range(8, 720))->capture_default_str();
  cmd->add_option("--report", o->lumen.reportPercent, "Report stenoses from this degree (%) on")->check(CLI::Range(0.0, 100.0))->capture_default_str();
  return [o] { return runMeasure(*o); };
}

}  // namespace tc
