#include "bench_plots.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "model/input_error.h"

namespace tc {

namespace {

namespace fs = std::filesystem;

// One data block per series: "x y" lines; gnuplot reads blocks with `index`.
struct Series {
  std::string title;
  std::vector<std::pair<double, double>> points;
};

void plot(const fs::path& dir, const std::string& name, const std::string& title, const std::string& xlabel, const std::string& ylabel,
          const std::vector<Series>& series, bool logx, bool logy, std::vector<std::string>& written) {
  if (series.empty()) return;
  const fs::path data = dir / (name + ".dat"), script = dir / (name + ".gp"), png = dir / (name + ".png");
  {
    std::ofstream d(data);
    for (const Series& s : series) {
      d << "# " << s.title << "\n";
      for (const auto& [x, y] : s.points) d << x << " " << y << "\n";
      d << "\n\n";
    }
    std::ofstream g(script);
    g << "set terminal pngcairo size 800,520 noenhanced\nset output '" << png.string() << "'\n"
      << "set title '" << title << "'\nset xlabel '" << xlabel << "'\nset ylabel '" << ylabel << "'\nset grid\nset key outside right\n";
    if (logx) g << "set logscale x\n";
    if (logy) g << "set logscale y\n";
    g << "plot ";
    for (std::size_t i = 0; i < series.size(); ++i)
      g << (i ? ", " : "") << "'" << data.string() << "' index " << i << " with linespoints title '" << series[i].title << "'";
    g << "\n";
  }
  const std::string cmd = "gnuplot '" + script.string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) throw InputError("--plot: gnuplot failed on " + script.string() + " (is gnuplot-nox installed?)");
  // The picture is what is kept; its data stays in the JSON (`--json`).
  std::error_code ec;
  fs::remove(data, ec);
  fs::remove(script, ec);
  written.push_back(png.string());
}

}  // namespace

std::vector<std::string> writePlots(const nlohmann::ordered_json& results, const nlohmann::ordered_json& scaling, const std::string& d) {
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw InputError(d + ": cannot create folder: " + ec.message());
  std::vector<std::string> written;
  std::set<std::string> scenes;
  for (const auto& r : results) scenes.insert(r["scene"].get<std::string>());
  const int maxThreads = [&] {
    int t = 1;
    for (const auto& r : results) t = std::max(t, r["threads"].get<int>());
    return t;
  }();
  // Time against error: the step sweep of each mode at 500 px (or the most common size).
  for (const std::string& scene : scenes) {
    std::map<std::string, Series> bySeries;
    for (const auto& r : results)
      if (r["scene"] == scene && r["margin"] == 1.0 && r["threads"] == maxThreads && (r["width"] == 500 || r["width"] == 250)) {
        auto& s = bySeries[r["mode"].get<std::string>() + " " + std::to_string(r["width"].get<int>()) + "px"];
        s.title = r["mode"].get<std::string>() + " " + std::to_string(r["width"].get<int>()) + " px";
        s.points.push_back({r["err_mean_pct"].get<double>(), r["median_ms"].get<double>()});
      }
    std::vector<Series> series;
    for (auto& [k, s] : bySeries) {
      std::sort(s.points.begin(), s.points.end());
      series.push_back(s);
    }
    plot(d, "time-vs-error-" + scene, scene + ": time against error (steps 0.25 to 2 voxels)", "mean error (% of range)", "ms per frame",
         series, true, true, written);
  }
  // Time against image size.
  {
    std::map<std::string, Series> bySeries;
    for (const auto& r : results)
      if (r["step_vox"] == 0.5 && r["margin"] == 1.0 && r["threads"] == maxThreads) {
        const std::string key = r["scene"].get<std::string>() + " " + r["mode"].get<std::string>();
        bySeries[key].title = key;
        bySeries[key].points.push_back({static_cast<double>(r["width"].get<int>()) * r["height"].get<int>(), r["median_ms"].get<double>()});
      }
    std::vector<Series> series;
    for (auto& [k, s] : bySeries) {
      std::sort(s.points.begin(), s.points.end());
      if (s.points.size() > 1) series.push_back(s);
    }
    plot(d, "time-vs-pixels", "time against image pixels (step 0.5, margin 1)", "pixels", "ms per frame", series, true, true, written);
  }
  // Scaling: points and voxels.
  for (const char* kind : {"points", "voxels"}) {
    std::map<std::string, Series> bySeries;
    for (const auto& r : scaling)
      if (r["kind"] == kind) {
        const std::string key = r["mode"].get<std::string>();
        bySeries[key].title = key;
        bySeries[key].points.push_back({static_cast<double>(r[kind].get<std::uint64_t>()), r["median_ms"].get<double>()});
      }
    std::vector<Series> series;
    for (auto& [k, s] : bySeries) {
      std::sort(s.points.begin(), s.points.end());
      series.push_back(s);
    }
    plot(d, std::string("time-vs-") + kind, std::string("time against ") + kind + " (aorta pair, 500 px)", kind, "ms per frame", series, true,
         true, written);
  }
  return written;
}

}  // namespace tc
