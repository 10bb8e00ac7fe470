#include "transfer_function.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <nlohmann/json.hpp>

#include "input_error.h"
#include "io/file_access.h"

namespace tc {

namespace {

using nlohmann::json;

Rgba lerp(const ControlPoint& a, const ControlPoint& b, double t) {
  const auto f = static_cast<float>(t);
  return {a.color[0] + (b.color[0] - a.color[0]) * f, a.color[1] + (b.color[1] - a.color[1]) * f,
          a.color[2] + (b.color[2] - a.color[2]) * f, a.opacity + (b.opacity - a.opacity) * f};
}

Rgba of(const ControlPoint& p) { return {p.color[0], p.color[1], p.color[2], p.opacity}; }

// Weight of a widget at (value, gradient), 0..1.
double widgetWeight(const Widget2D& w, double value, double gradient) {
  if (gradient < w.gradientLo || gradient > w.gradientHi || value < w.valueLo || value > w.valueHi) return 0.0;
  if (w.shape == WidgetShape::Rectangle) return 1.0;
  if (value < w.topLo) return w.topLo > w.valueLo ? (value - w.valueLo) / (w.topLo - w.valueLo) : 1.0;
  if (value > w.topHi) return w.valueHi > w.topHi ? (w.valueHi - value) / (w.valueHi - w.topHi) : 1.0;
  return 1.0;
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": expected a number, got " + j.dump().substr(0, 40));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": not finite");
  return v;
}

float unit(const json& j, const std::string& where) {
  const double v = number(j, where);
  if (v < 0 || v > 1) throw InputError(where + ": " + j.dump() + ", expected 0..1");
  return static_cast<float>(v);
}

std::array<float, 3> color(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw InputError(where + ": expected [r, g, b] in 0..1");
  return {unit(j[0], where + "[0]"), unit(j[1], where + "[1]"), unit(j[2], where + "[2]")};
}

const json& member(const json& object, const char* name, const std::string& where) {
  if (!object.is_object()) throw InputError(where + ": expected an object");
  const auto it = object.find(name);
  if (it == object.end()) throw InputError(where + "." + name + ": missing");
  return *it;
}

void interval(const json& j, const std::string& where, double& lo, double& hi) {
  if (!j.is_array() || j.size() != 2) throw InputError(where + ": expected [low, high]");
  lo = number(j[0], where + "[0]");
  hi = number(j[1], where + "[1]");
  if (!(lo < hi)) throw InputError(where + ": low " + j[0].dump() + " is not below high " + j[1].dump());
}

const json& list(const json& root, const char* name, const std::string& source) {
  const json& items = member(root, name, source);
  if (!items.is_array() || items.empty()) throw InputError(source + ": " + name + ": expected a non-empty list");
  if (items.size() > kMaxTransferFunctionEntries)
    throw InputError(source + ": " + name + ": " + std::to_string(items.size()) + " entries, at most " +
                     std::to_string(kMaxTransferFunctionEntries));
  return items;
}

}  // namespace

Rgba TransferFunction::classify(double value) const {
  if (points.empty()) return {};
  if (!(value > points.front().value)) return of(points.front());  // also NaN
  if (value >= points.back().value) return of(points.back());
  const auto hi = std::upper_bound(points.begin(), points.end(), value,
                                   [](double v, const ControlPoint& p) { return v < p.value; });
  const ControlPoint& b = *hi;
  const ControlPoint& a = *(hi - 1);
  return lerp(a, b, (value - a.value) / (b.value - a.value));
}

Rgba TransferFunction::classify(double value, double gradientMagnitude) const {
  if (kind == Kind::OneD) return classify(value);
  double alpha = 0, r = 0, g = 0, b = 0;
  for (const Widget2D& w : widgets) {
    const double a = w.opacity * widgetWeight(w, value, gradientMagnitude);
    alpha += a;
    r += a * w.color[0];
    g += a * w.color[1];
    b += a * w.color[2];
  }
  if (alpha <= 0) return {};
  return {static_cast<float>(r / alpha), static_cast<float>(g / alpha), static_cast<float>(b / alpha),
          static_cast<float>(std::min(alpha, 1.0))};
}

TransferFunction parseTransferFunction(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(source + ": not JSON: " + e.what());
  }
  if (!root.is_object()) throw InputError(source + ": expected a JSON object with \"kind\"");
  const json& kind = member(root, "kind", source);
  TransferFunction tf;
  if (kind == "1d") {
    tf.kind = TransferFunction::Kind::OneD;
    const json& items = list(root, "points", source);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = source + ": points[" + std::to_string(i) + "]";
      ControlPoint p;
      p.value = number(member(items[i], "value", where), where + ".value");
      p.color = color(member(items[i], "color", where), where + ".color");
      p.opacity = unit(member(items[i], "opacity", where), where + ".opacity");
      if (!tf.points.empty() && !(p.value > tf.points.back().value))
        throw InputError(where + ".value: " + std::to_string(p.value) + ", expected values in increasing order");
      tf.points.push_back(p);
    }
  } else if (kind == "2d") {
    tf.kind = TransferFunction::Kind::TwoD;
    const json& items = list(root, "widgets", source);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = source + ": widgets[" + std::to_string(i) + "]";
      Widget2D w;
      const json& shape = member(items[i], "shape", where);
      if (shape == "rectangle") w.shape = WidgetShape::Rectangle;
      else if (shape == "trapezoid") w.shape = WidgetShape::Trapezoid;
      else throw InputError(where + ".shape: " + shape.dump().substr(0, 40) + ", expected \"rectangle\" or \"trapezoid\"");
      interval(member(items[i], "value", where), where + ".value", w.valueLo, w.valueHi);
      interval(member(items[i], "gradient", where), where + ".gradient", w.gradientLo, w.gradientHi);
      w.topLo = w.valueLo;
      w.topHi = w.valueHi;
      if (w.shape == WidgetShape::Trapezoid) {
        interval(member(items[i], "top", where), where + ".top", w.topLo, w.topHi);
        if (w.topLo < w.valueLo || w.topHi > w.valueHi) throw InputError(where + ".top: expected inside .value");
      }
      w.color = color(member(items[i], "color", where), where + ".color");
      w.opacity = unit(member(items[i], "opacity", where), where + ".opacity");
      tf.widgets.push_back(w);
    }
  } else {
    throw InputError(source + ": kind: " + kind.dump().substr(0, 40) + ", expected \"1d\" or \"2d\"");
  }
  return tf;
}

std::string transferFunctionToJson(const TransferFunction& tf) {
  json root;
  const auto rgb = [](const std::array<float, 3>& c) { return json::array({c[0], c[1], c[2]}); };
  if (tf.kind == TransferFunction::Kind::OneD) {
    root["kind"] = "1d";
    root["points"] = json::array();
    for (const ControlPoint& p : tf.points)
      root["points"].push_back({{"value", p.value}, {"color", rgb(p.color)}, {"opacity", p.opacity}});
  } else {
    root["kind"] = "2d";
    root["widgets"] = json::array();
    for (const Widget2D& w : tf.widgets) {
      json j = {{"shape", w.shape == WidgetShape::Rectangle ? "rectangle" : "trapezoid"},
                {"value", {w.valueLo, w.valueHi}},
                {"gradient", {w.gradientLo, w.gradientHi}},
                {"color", rgb(w.color)},
                {"opacity", w.opacity}};
      if (w.shape == WidgetShape::Trapezoid) j["top"] = {w.topLo, w.topHi};
      root["widgets"].push_back(j);
    }
  }
  return root.dump(2) + "\n";
}

TransferFunction readTransferFunction(const std::string& path) {
  LoadLimits limits;
  limits.maxBytes = 16u << 20;  // a function is a few kilobytes
  return parseTransferFunction(readWholeFile(path, limits), path);
}

void writeTransferFunction(const std::string& path, const TransferFunction& tf) {
  writeFileAtomically(path, [&](std::ostream& out) { out << transferFunctionToJson(tf); });
}

}  // namespace tc
