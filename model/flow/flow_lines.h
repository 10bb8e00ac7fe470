#pragma once
// Path or stream lines as flat arrays: points, and per point the speed and the time it was
// passed; per line a range of points and a class (laminar or vortex).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tc {

enum class FlowClass : std::uint8_t { Laminar = 0, Vortex = 1 };

struct FlowLines {
  std::vector<glm::vec3> points;        // world mm
  std::vector<float> speedMmS, timeMs;  // per point
  std::vector<std::uint32_t> lineStart{0};  // line k: points [lineStart[k], lineStart[k + 1])
  std::vector<FlowClass> lineClass;

  std::size_t lineCount() const { return lineClass.size(); }
  void clear();
  void beginLine(FlowClass c) { lineClass.push_back(c); }
  void addPoint(const glm::vec3& p, float speed, float time) {
    points.push_back(p);
    speedMmS.push_back(speed);
    timeMs.push_back(time);
  }
  void endLine() { lineStart.push_back(static_cast<std::uint32_t>(points.size())); }
};

// VTK XML PolyData (ASCII): the lines as polylines with point arrays "speed" (mm/s), "time" (ms)
// and "class" (0 laminar, 1 vortex), for ParaView or VTK. Throws InputError if it cannot write.
void writeLinesVtp(const std::string& path, const FlowLines& lines);

}  // namespace tc
