#include "session.h"

#include <cmath>
#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "model/input_error.h"
#include "model/io/file_access.h"
#include "model/load_limits.h"
#include "model/transfer_function.h"
#include "model/tubes_frame.h"
#include "renderer/camera_json.h"
#include "renderer/view_defaults.h"

namespace tc {

namespace {

using nlohmann::json;

constexpr int kVersion = 1;

const char* viewModeName(ViewMode m) {
  switch (m) {
    case ViewMode::Selective: return "selective";
    case ViewMode::Block: return "block";
    case ViewMode::SideBySide: return "side-by-side";
  }
  return "selective";
}

json numberOrNull(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

json modeToJson(const ModeSettings& m) {
  return {{"compositing", compositingName(m.compositing)},
          {"cvp_threshold", numberOrNull(m.cvpThreshold)},
          {"cvp_fraction", m.cvpFraction},
          {"pre_integrated", m.preIntegrated},
          {"shading", m.shading},
          {"early_termination", m.earlyTermination},
          {"mida_gamma", m.midaGamma},
          {"peel_layers", m.peelLayers},
          {"peel_rise", m.peelRise},
          {"peel_fall", m.peelFall},
          {"loopback", m.loopback.enabled},
          {"loopback_distance_mm", numberOrNull(m.loopback.distanceMm)},
          {"min_thickness_mm", m.loopback.minThicknessMm},
          {"loopback_threshold", numberOrNull(m.loopback.thresholdValue)}};
}

// Reads the fields of one JSON object, each checked, errors naming "source: field".
class Fields {
 public:
  Fields(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) throw InputError(where_ + ": expected an object");
  }
  bool has(const char* k) const { return j_.contains(k) && !j_[k].is_null(); }
  double number(const char* k, double fallback, double lo, double hi) const {
    if (!has(k)) return fallback;
    const json& v = j_[k];
    if (!v.is_number()) throw InputError(where_ + "." + k + ": expected a number, got " + v.dump().substr(0, 40));
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) throw InputError(where_ + "." + k + ": " + v.dump() + " is outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    return d;
  }
  bool flag(const char* k, bool fallback) const {
    if (!has(k)) return fallback;
    if (!j_[k].is_boolean()) throw InputError(where_ + "." + k + ": expected true or false");
    return j_[k].get<bool>();
  }
  std::string text(const char* k) const {
    if (!has(k)) return "";
    if (!j_[k].is_string()) throw InputError(where_ + "." + k + ": expected a string");
    return j_[k].get<std::string>();
  }
  const json& at(const char* k) const { return j_[k]; }
  std::string where(const char* k) const { return where_ + "." + k; }

 private:
  const json& j_;
  std::string where_;
};

ModeSettings modeFromJson(const Fields& f) {
  ModeSettings m;
  const std::string c = f.text("compositing");
  if (!c.empty() && !parseCompositing(c, m.compositing)) throw InputError(f.where("compositing") + ": unknown mode '" + c + "'");
  const double big = 1e12;
  m.cvpThreshold = f.number("cvp_threshold", std::nan(""), -big, big);
  m.cvpFraction = f.number("cvp_fraction", m.cvpFraction, 0, 1);
  m.preIntegrated = f.flag("pre_integrated", false);
  m.shading = f.flag("shading", false);
  m.earlyTermination = f.number("early_termination", m.earlyTermination, 0.5, 1);
  m.midaGamma = f.number("mida_gamma", m.midaGamma, -1, 1);
  m.peelLayers = static_cast<int>(f.number("peel_layers", m.peelLayers, 0, 64));
  m.peelRise = f.number("peel_rise", m.peelRise, 0, 1);
  m.peelFall = f.number("peel_fall", m.peelFall, 0, 1);
  m.loopback.enabled = f.flag("loopback", false);
  m.loopback.distanceMm = f.number("loopback_distance_mm", std::nan(""), 0, 1e4);
  m.loopback.minThicknessMm = f.number("min_thickness_mm", 0, 0, 1e4);
  m.loopback.thresholdValue = f.number("loopback_threshold", std::nan(""), -big, big);
  return m;
}

std::string absolutePath(const std::string& p) { return p.empty() ? p : std::filesystem::absolute(p).lexically_normal().string(); }

std::string resolved(const std::string& p, const std::string& baseDir) {
  if (p.empty() || baseDir.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(baseDir) / p).lexically_normal().string();
}

}  // namespace

std::string sessionToJson(const Session& s) {
  const ViewSettings& v = s.settings;
  json j = {{"tubecast_session", kVersion},
            {"volume", absolutePath(s.volume)},
            {"tubes", absolutePath(s.tubes)},
            {"tubes_frame", s.tubesFrame},
            {"view", viewModeName(s.view)},
            {"hidden", s.hiddenIds},
            {"margin", v.tubes.margin},
            {"extra_margin_mm", v.tubes.extraMarginMm},
            {"step_voxels", v.sampling.stepVoxels},
            {"ray_vessels", rayVesselsName(v.sampling.vessels)},
            {"block_box", v.blockBox == BlockBox::Vessels ? "vessels" : "volume"},
            {"mode", modeToJson(v.mode)},
            {"window", numberOrNull(s.windowValue)},
            {"level", numberOrNull(s.levelValue)},
            {"depth_cue", s.depthCue},
            {"window_layout",
             {{"annotate", s.layout.annotate},
              {"ras_coordinates", s.layout.rasCoordinates},
              {"vessel_views", s.layout.vesselViews},
              {"resolution_scale", s.layout.resolutionScale}}}};
  if (s.hasCamera) j["camera"] = json::parse(cameraToJson(s.camera));
  if (v.mode.transferFunction) j["transfer_function"] = json::parse(transferFunctionToJson(*v.mode.transferFunction));
  return j.dump(2) + "\n";
}

Session sessionFromJson(const std::string& text, const std::string& source, const std::string& baseDir) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(source + ": not valid JSON");
  const Fields f(j, source);
  if (!f.has("tubecast_session")) throw InputError(source + ": not a tubecast session (no \"tubecast_session\" field)");
  if (f.number("tubecast_session", 0, 0, 1e9) != kVersion) throw InputError(source + ": tubecast_session: version " + j["tubecast_session"].dump() + " is not 1");
  Session s;
  s.volume = resolved(f.text("volume"), baseDir);
  s.tubes = resolved(f.text("tubes"), baseDir);
  s.tubesFrame = f.text("tubes_frame");
  if (!s.tubesFrame.empty() && !parseTubesFrame(s.tubesFrame)) throw InputError(f.where("tubes_frame") + ": '" + s.tubesFrame + "' is not lps, ras, vtk or index");
  const std::string view = f.text("view");
  if (view == "block") s.view = ViewMode::Block;
  else if (view == "side-by-side") s.view = ViewMode::SideBySide;
  else if (!view.empty() && view != "selective") throw InputError(f.where("view") + ": '" + view + "' is not selective, block or side-by-side");
  if (f.has("hidden")) {
    const json& h = f.at("hidden");
    if (!h.is_array()) throw InputError(f.where("hidden") + ": expected a list of vessel ids");
    for (const json& id : h) {
      if (!id.is_number_integer()) throw InputError(f.where("hidden") + ": expected vessel ids, got " + id.dump().substr(0, 40));
      s.hiddenIds.push_back(id.get<int>());
    }
  }
  ViewSettings& v = s.settings;
  v.tubes.margin = f.number("margin", v.tubes.margin, 0.1, 50);
  v.tubes.extraMarginMm = f.number("extra_margin_mm", 0, 0, 1000);
  v.sampling.stepVoxels = f.number("step_voxels", v.sampling.stepVoxels, 1e-3, 100);
  const std::string rays = f.text("ray_vessels");
  if (!rays.empty() && !parseRayVessels(rays, v.sampling.vessels)) throw InputError(f.where("ray_vessels") + ": '" + rays + "' is not every or nearest");
  const std::string box = f.text("block_box");
  if (box == "vessels") v.blockBox = BlockBox::Vessels;
  else if (!box.empty() && box != "volume") throw InputError(f.where("block_box") + ": '" + box + "' is not volume or vessels");
  v.path = s.view == ViewMode::Block ? RenderPath::Block : RenderPath::Selective;
  if (f.has("mode")) v.mode = modeFromJson(Fields(f.at("mode"), f.where("mode")));
  if (f.has("transfer_function"))
    v.mode.transferFunction = std::make_shared<const TransferFunction>(parseTransferFunction(f.at("transfer_function").dump(), f.where("transfer_function")));
  s.windowValue = f.number("window", std::nan(""), 0, 1e12);
  s.levelValue = f.number("level", std::nan(""), -1e12, 1e12);
  s.depthCue = f.flag("depth_cue", false);
  if (f.has("window_layout")) {
    const Fields l(f.at("window_layout"), f.where("window_layout"));
    s.layout.annotate = l.flag("annotate", true);
    s.layout.rasCoordinates = l.flag("ras_coordinates", false);
    s.layout.vesselViews = l.flag("vessel_views", false);
    s.layout.resolutionScale = l.number("resolution_scale", 1.0, 0.25, 1.0);
  }
  if (f.has("camera")) {
    s.camera = cameraFromJson(f.at("camera").dump(), f.where("camera"), Camera{});
    s.hasCamera = true;
  }
  return s;
}

Session readSession(const std::string& path) {
  const std::string text = readWholeFile(path, LoadLimits{});
  return sessionFromJson(text, path, std::filesystem::path(path).parent_path().string());
}

void writeSession(const std::string& path, const Session& s) {
  const std::string text = sessionToJson(s);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

Session sessionOf(const ViewerState& st, const Scene& scene, const std::string& volume, const std::string& tubes,
                  const std::string& tubesFrame) {
  Session s;
  s.volume = volume;
  s.tubes = tubes;
  s.tubesFrame = tubesFrame;
  s.hasCamera = true;
  s.camera = st.camera;
  for (int v = 0; v < static_cast<int>(scene.tree.vesselCount()); ++v)
    if (!st.visibility.visible(v)) s.hiddenIds.push_back(scene.tree.vessels()[static_cast<std::size_t>(v)].id);
  s.view = st.mode;
  s.settings = st.settings;
  s.windowValue = st.display.window * scene.volume.valueScale;
  s.levelValue = scene.volume.toValue(st.display.level);
  s.depthCue = st.display.depthCue;
  s.layout.resolutionScale = st.resolutionScale;
  return s;
}

void applySession(const Session& session, const Scene& scene, const std::string& source, ViewerState& st) {
  for (int id : session.hiddenIds) st.visibility.setOne(vesselIndexOrThrow(scene.tree, id, source + ": hidden"), false);
  if (session.hasCamera) {
    const int w = st.camera.width, h = st.camera.height;
    st.camera = session.camera;
    st.camera.width = w;
    st.camera.height = h;
    st.camera.clipTo(sceneBounds(scene));
  }
  std::shared_ptr<const TransferFunction> tf = st.settings.mode.transferFunction;
  st.settings = session.settings;
  if (!st.settings.mode.transferFunction) st.settings.mode.transferFunction = tf;
  st.mode = session.view;
  st.display.depthCue = session.depthCue;
  st.resolutionScale = session.layout.resolutionScale;
  if (!std::isnan(session.windowValue) && !std::isnan(session.levelValue)) {
    st.display.window = session.windowValue / scene.volume.valueScale;
    st.display.level = scene.volume.toStored(session.levelValue);
    st.autoWindowPending = false;
  }
}

}  // namespace tc
