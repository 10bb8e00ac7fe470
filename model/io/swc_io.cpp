// SWC: one point per line, "id type x y z radius parent"; parent -1 for a root.
// Vessels are the chains between forks: a vessel runs from a root or from a fork's child to the
// next fork or end point, and starts with a copy of its fork point.
#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "../input_error.h"
#include "file_access.h"
#include "text_parsing.h"
#include "tree_io.h"

namespace tc {

namespace {

struct SwcPoint {
  std::int64_t id;
  std::int64_t parent;
  TubePoint p;
  int line;
};

}  // namespace

VesselTree parseSwc(const std::string& bytes, const std::string& name) {
  std::vector<SwcPoint> pts;
  glm::dvec3 offset(0.0);
  int lineNo = 0;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    const std::string_view line = trim(std::string_view(bytes).substr(pos, end - pos));
    pos = end + 1;
    ++lineNo;
    const std::string where = name + ": line " + std::to_string(lineNo);
    if (line.empty()) continue;
    if (line.front() == '#') {
      const auto words = splitWords(line.substr(1));
      if (words.size() >= 4 && lowercase(words[0]) == "offset")
        for (int a = 0; a < 3; ++a) offset[a] = parseDouble(words[static_cast<std::size_t>(a) + 1], where + ": OFFSET");
      continue;
    }
    const auto w = splitWords(line);
    if (w.size() < 7) throw InputError(where + ": " + std::to_string(w.size()) + " columns, expected 7 (id type x y z radius parent)");
    SwcPoint s{};
    s.id = parseInteger(w[0], where + ": id");
    s.parent = parseInteger(w[6], where + ": parent");
    for (int a = 0; a < 3; ++a) s.p.positionMm[a] = parseDouble(w[static_cast<std::size_t>(a) + 2], where + ": " + "xyz"[a]) + offset[a];
    s.p.radiusMm = parseDouble(w[5], where + ": radius");
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(s.p.positionMm[a])) throw InputError(where + ": " + "xyz"[a] + " is not finite");
    if (!(s.p.radiusMm > 0) || !std::isfinite(s.p.radiusMm))
      throw InputError(where + ": radius " + std::string(w[5]) + ", expected a finite number > 0");
    s.line = lineNo;
    pts.push_back(s);
  }
  if (pts.empty()) throw InputError(name + ": no points (not an SWC file?)");
  std::unordered_map<std::int64_t, int> index;
  index.reserve(pts.size() * 2);
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!index.emplace(pts[i].id, static_cast<int>(i)).second)
      throw InputError(name + ": line " + std::to_string(pts[i].line) + ": id " + std::to_string(pts[i].id) + " appears twice");
  std::vector<int> parentOf(pts.size(), -1);
  std::vector<std::vector<int>> kids(pts.size());
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].parent < 0) continue;
    if (pts[i].parent == pts[i].id)
      throw InputError(name + ": line " + std::to_string(pts[i].line) + ": point " + std::to_string(pts[i].id) + " is its own parent");
    const auto it = index.find(pts[i].parent);
    if (it == index.end()) {
      warnings.push_back(name + ": line " + std::to_string(pts[i].line) + ": parent " + std::to_string(pts[i].parent) +
                         " does not exist; point " + std::to_string(pts[i].id) + " starts a new root");
      continue;
    }
    parentOf[i] = it->second;
    kids[static_cast<std::size_t>(it->second)].push_back(static_cast<int>(i));
  }
  // Vessels: start at roots; every child of a fork (or of a point whose chain was cut) starts one.
  struct Start {
    int point;
    int parentVessel;
    int parentPoint;
  };
  std::vector<Start> starts;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (parentOf[i] < 0) starts.push_back({static_cast<int>(i), -1, -1});
  VesselTreeBuilder builder;
  std::vector<TubePoint> chain;
  std::vector<char> visited(pts.size(), 0);
  int vesselId = 0;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const Start st = starts[s];
    chain.clear();
    if (st.parentVessel >= 0) chain.push_back(pts[static_cast<std::size_t>(parentOf[static_cast<std::size_t>(st.point)])].p);
    int cur = st.point;
    for (;;) {
      if (visited[static_cast<std::size_t>(cur)])
        throw InputError(name + ": line " + std::to_string(pts[static_cast<std::size_t>(cur)].line) + ": point " +
                         std::to_string(pts[static_cast<std::size_t>(cur)].id) + ": its parents form a cycle");
      visited[static_cast<std::size_t>(cur)] = 1;
      const TubePoint& p = pts[static_cast<std::size_t>(cur)].p;
      // A point repeating its predecessor (a zero-length edge) adds nothing to the tube.
      if (chain.empty() || chain.back().positionMm != p.positionMm) chain.push_back(p);
      else chain.back().radiusMm = std::max(chain.back().radiusMm, p.radiusMm);
      const auto& k = kids[static_cast<std::size_t>(cur)];
      if (k.size() != 1) break;
      cur = k[0];
    }
    const int myId = vesselId++;
    for (int c : kids[static_cast<std::size_t>(cur)])
      starts.push_back({c, myId, static_cast<int>(chain.size()) - 1});
    if (chain.size() == 1 && st.parentVessel >= 0) chain.push_back(chain.back());  // a lone repeated point
    builder.addVessel(myId, st.parentVessel, st.parentPoint, chain);
  }
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!visited[i])
      throw InputError(name + ": line " + std::to_string(pts[i].line) + ": point " + std::to_string(pts[i].id) +
                       ": its parents form a cycle");
  try {
    for (std::string& w : warnings) builder.addWarning(std::move(w));
    return std::move(builder).build();
  } catch (const InputError& e) {
    throw withContext(name, e);
  }
}

VesselTree readSwc(const std::string& path, const LoadLimits& limits) {
  return parseSwc(readWholeFile(path, limits), path);
}

}  // namespace tc
