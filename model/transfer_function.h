#pragma once
// Transfer functions: what a sample's value (and, in 2D, its gradient magnitude) looks like.
//   1D: piecewise-linear control points (value -> colour, opacity), constant beyond the ends.
//   2D: widgets over (value, gradient magnitude); a rectangle is opaque over its whole box, a
//       trapezoid fades linearly from its top interval (full opacity) to its base interval
//       (zero) along the value axis. Overlapping widgets add opacity, weight colour by it.
// JSON (values in the volume's units, colours and opacities in [0, 1]):
//   {"kind": "1d", "points": [{"value": 100, "color": [1, 0.2, 0.1], "opacity": 0.05}, ...]}
//   {"kind": "2d", "widgets": [{"shape": "trapezoid", "value": [150, 600], "top": [250, 450],
//                               "gradient": [0, 80], "color": [1, 1, 1], "opacity": 0.8}]}
#include <array>
#include <string>
#include <vector>

namespace tc {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
};

struct ControlPoint {
  double value = 0;
  std::array<float, 3> color{1, 1, 1};
  float opacity = 0;
  bool operator==(const ControlPoint&) const = default;
};

enum class WidgetShape { Rectangle, Trapezoid };

struct Widget2D {
  WidgetShape shape = WidgetShape::Rectangle;
  double valueLo = 0, valueHi = 1;      // base interval along the value axis
  double topLo = 0, topHi = 1;          // trapezoid: full-opacity interval inside the base
  double gradientLo = 0, gradientHi = 1;
  std::array<float, 3> color{1, 1, 1};
  float opacity = 1;
  bool operator==(const Widget2D&) const = default;
};

struct TransferFunction {
  enum class Kind { OneD, TwoD } kind = Kind::OneD;
  std::vector<ControlPoint> points;   // 1D, sorted by value
  std::vector<Widget2D> widgets;      // 2D

  bool operator==(const TransferFunction&) const = default;
  Rgba classify(double value) const;                           // 1D
  Rgba classify(double value, double gradientMagnitude) const;  // 2D (1D ignores the gradient)
};

// Limits on what a file may hold (a function has tens of points; more is a hostile file).
constexpr std::size_t kMaxTransferFunctionEntries = 4096;

// Throws InputError "<source>: points[3].opacity: 1.5, expected 0..1" and the like.
TransferFunction parseTransferFunction(const std::string& json, const std::string& source);
std::string transferFunctionToJson(const TransferFunction& tf);
TransferFunction readTransferFunction(const std::string& path);
void writeTransferFunction(const std::string& path, const TransferFunction& tf);  // atomic

}  // namespace tc
