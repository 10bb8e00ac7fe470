#include "renderer/camera_json.h"

#include <cmath>
#include <ostream>

#include <nlohmann/json.hpp>

#include "model/input_error.h"
#include "model/io/file_access.h"
#include "model/load_limits.h"

namespace tc {

namespace {

using nlohmann::json;

double finiteNumber(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": expected a number, got " + j.dump().substr(0, 40));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": not finite");
  return v;
}

glm::dvec3 vector3(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw InputError(where + ": expected [x, y, z], got " + j.dump().substr(0, 40));
  return {finiteNumber(j[0], where + "[0]"), finiteNumber(j[1], where + "[1]"), finiteNumber(j[2], where + "[2]")};
}

}  // namespace

std::string cameraToJson(const Camera& c) {
  const json j = {{"position", {c.position.x, c.position.y, c.position.z}},
                  {"focal_point", {c.focalPoint.x, c.focalPoint.y, c.focalPoint.z}},
                  {"view_up", {c.viewUp.x, c.viewUp.y, c.viewUp.z}},
                  {"view_angle", c.viewAngleDeg},
                  {"parallel_projection", c.parallel},
                  {"parallel_scale", c.parallelScale},
                  {"clipping_range", {c.nearMm, c.farMm}},
                  {"image_size", {c.width, c.height}}};
  return j.dump(2) + "\n";
}

Camera cameraFromJson(const std::string& text, const std::string& source, const Camera& defaults, bool* hasClippingRange) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers too large for a double
    throw InputError(source + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object with VTK camera fields");
  Camera c = defaults;
  const auto field = [&](const char* name) { return source + ": " + name; };
  if (j.contains("position")) c.position = vector3(j["position"], field("position"));
  if (j.contains("focal_point")) c.focalPoint = vector3(j["focal_point"], field("focal_point"));
  if (j.contains("view_up")) c.viewUp = vector3(j["view_up"], field("view_up"));
  if (j.contains("view_angle")) c.viewAngleDeg = finiteNumber(j["view_angle"], field("view_angle"));
  if (j.contains("parallel_projection")) {
    const json& p = j["parallel_projection"];
    if (p.is_boolean()) c.parallel = p.get<bool>();
    else if (p.is_number_integer()) c.parallel = p.get<double>() != 0;  // VTK writes 0/1
    else throw InputError(field("parallel_projection") + ": expected true/false or 0/1");
  }
  if (j.contains("parallel_scale")) c.parallelScale = finiteNumber(j["parallel_scale"], field("parallel_scale"));
  if (hasClippingRange) *hasClippingRange = j.contains("clipping_range");
  if (j.contains("clipping_range")) {
    const json& r = j["clipping_range"];
    if (!r.is_array() || r.size() != 2) throw InputError(field("clipping_range") + ": expected [near, far]");
    c.nearMm = finiteNumber(r[0], field("clipping_range[0]"));
    c.farMm = finiteNumber(r[1], field("clipping_range[1]"));
    if (!c.parallel && (c.nearMm <= 0 || c.farMm <= c.nearMm))
      throw InputError(field("clipping_range") + ": expected 0 < near < far for a perspective camera");
  }
  if (glm::length(c.focalPoint - c.position) < 1e-9) throw InputError(field("focal_point") + ": equals the position");
  if (glm::length(glm::cross(c.focalPoint - c.position, c.viewUp)) < 1e-12 * glm::length(c.focalPoint - c.position))
    throw InputError(field("view_up") + ": zero or along the view direction");
  if (c.viewAngleDeg <= 0 || c.viewAngleDeg >= 180) throw InputError(field("view_angle") + ": expected degrees in (0, 180)");
  if (c.parallelScale <= 0) throw InputError(field("parallel_scale") + ": expected > 0");
  return c;
}

Camera readCamera(const std::string& path, const Camera& defaults, bool* hasClippingRange) {
  LoadLimits limits;
  limits.maxBytes = 16u << 20;  // a camera is a few hundred bytes
  return cameraFromJson(readWholeFile(path, limits), path, defaults, hasClippingRange);
}

void writeCamera(const std::string& path, const Camera& c) {
  writeFileAtomically(path, [&](std::ostream& out) { out << cameraToJson(c); });
}

}  // namespace tc
