#include "cerebral_tree.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "deterministic_random.h"
#include "perpendicular.h"

namespace tc {

MurraySplit murraySplit(double r0, double asymmetry) {
  const double a = std::clamp(asymmetry, 1e-3, 1.0);
  MurraySplit m;
  m.r1 = r0 / std::cbrt(1.0 + a * a * a);
  m.r2 = a * m.r1;
  const auto angle = [r0](double ri, double rj) {
    const double c = (std::pow(r0, 4) + std::pow(ri, 4) - std::pow(rj, 4)) / (2.0 * r0 * r0 * ri * ri);
    return std::acos(std::clamp(c, -1.0, 1.0));
  };
  m.angle1 = angle(m.r1, m.r2);
  m.angle2 = angle(m.r2, m.r1);
  return m;
}

namespace {

// `v` turned by `angle` about the unit `axis` (Rodrigues).
glm::dvec3 turned(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
  return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) + axis * glm::dot(axis, v) * (1 - std::cos(angle));
}

// The points grown so far, hashed by 2 mm cells: for collisions and for the push away from
// what is already there.
class PointGrid {
 public:
  struct Entry {
    glm::dvec3 p;
    double r;
    int vessel;
    double arc;  // path length along its vessel
  };
  void add(const Entry& e) {
    cells_[key(e.p)].push_back(static_cast<int>(entries_.size()));
    entries_.push_back(e);
  }

  // Calls f(entry) for every entry within `reach` mm of p.
  template <typename F>
  void near(const glm::dvec3& p, double reach, F&& f) const {
    const int n = static_cast<int>(std::ceil(reach / kCell));
    const glm::ivec3 c = cell(p);
    for (int z = -n; z <= n; ++z)
      for (int y = -n; y <= n; ++y)
        for (int x = -n; x <= n; ++x) {
          const auto it = cells_.find(pack(c + glm::ivec3(x, y, z)));
          if (it == cells_.end()) continue;
          for (int i : it->second)
            if (glm::distance(entries_[static_cast<std::size_t>(i)].p, p) <= reach) f(entries_[static_cast<std::size_t>(i)]);
        }
  }

 private:
  static constexpr double kCell = 2.0;
  static glm::ivec3 cell(const glm::dvec3& p) { return glm::ivec3(glm::floor(p / kCell)); }
  static std::int64_t pack(const glm::ivec3& c) {
    return (static_cast<std::int64_t>(c.x + 4096) << 26) | (static_cast<std::int64_t>(c.y + 4096) << 13) | (c.z + 4096);
  }
  static std::int64_t key(const glm::dvec3& p) { return pack(cell(p)); }
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<Entry> entries_;
};

// A vessel waiting to grow: where it starts, its direction and radius, and whose branch it is.
struct Sprout {
  int parentId, parentPoint;
  TubePoint start;
  glm::dvec3 dir;
  double parentRadius;
};

class CerebralGrower {
 public:
  CerebralGrower(const CerebralTreeOptions& o) : o_(o), rng_(o.seed) {}

  VesselTree grow() {
    const glm::dvec3 size = o_.hi - o_.lo;
    for (int r = 0; r < o_.roots; ++r) {
      // Two carotid-like roots side by side at the front, a basilar-like one behind.
      const double u = o_.roots == 1 ? 0.5 : static_cast<double>(r) / (o_.roots - 1);
      const glm::dvec3 at(o_.lo.x + size.x * (0.3 + 0.4 * u), o_.lo.y + size.y * (r % 2 ? 0.62 : 0.38), o_.lo.z + 2.0 * o_.rootRadiusMm);
      queue_.push_back({Vessel::kNoParent, -1, {at, o_.rootRadiusMm}, glm::normalize(glm::dvec3(rng_.uniform(-0.2, 0.2), rng_.uniform(-0.2, 0.2), 1)), 0});
    }
    for (std::size_t q = 0; q < queue_.size() && nextId_ <= o_.maxVessels; ++q) growVessel(queue_[q]);
    return std::move(builder_).build();
  }

 private:
  // The next direction: the current one, bent a little at random, pushed from the walls and from
  // the vessels nearby.
  glm::dvec3 steer(const glm::dvec3& p, glm::dvec3 dir, double r, int id, double arc) {
    glm::dvec3 walls(0), push(0);
    const glm::dvec3 size = o_.hi - o_.lo;
    for (int a = 0; a < 3; ++a) {
      const double wall = std::min(0.2 * size[a], 8.0);
      const double toLo = p[a] - r - o_.lo[a], toHi = o_.hi[a] - r - p[a];
      if (toLo < wall) walls[a] += (wall - toLo) / wall;
      if (toHi < wall) walls[a] -= (wall - toHi) / wall;
    }
    grid_.near(p, 6.0 * r + 3.0, [&](const PointGrid::Entry& e) {
      if (e.vessel == id && arc - e.arc < 8.0 * r) return;
      const glm::dvec3 d = p - e.p;
      const double len = glm::length(d);
      if (len > 1e-9) push += 0.6 * d / (len * len) * e.r;
    });
    bend_ = glm::normalize(bend_ + 0.2 * rng_.unitVector());
    bend_ = glm::normalize(bend_ - glm::dot(bend_, dir) * dir + 1e-9);
    dir += o_.stepMm * (0.03 * bend_ + 0.6 * walls + 0.08 * push);
    return glm::normalize(dir);
  }

  // The step from p along dir, or, if that is blocked, along the nearest of a few turned
  // directions that is clear; false when none is.
  bool stepClear(glm::dvec3& p, glm::dvec3& dir, double r, int id, double arc, const Sprout& s) {
    for (int k = 0; k < 9; ++k) {
      glm::dvec3 d = dir;
      if (k > 0) d = glm::normalize(turned(dir, turned(anyPerpendicular(dir), dir, 0.7 * k), 0.12 * ((k + 1) / 2)));
      if (clear(p + o_.stepMm * d, r, id, arc + o_.stepMm, s)) {
        dir = d;
        p += o_.stepMm * d;
        return true;
      }
    }
    return false;
  }

  // Whether a sphere (p, r) stays in the box and clear of every other vessel (the start of
  // this one, where it leaves its parent, excepted).
  bool clear(const glm::dvec3& p, double r, int id, double arc, const Sprout& s) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] - r < o_.lo[a] || p[a] + r > o_.hi[a]) return false;
    const double grace = 2.5 * (s.parentRadius + r);
    bool ok = true;
    grid_.near(p, r + 2.0 * o_.rootRadiusMm + 0.3, [&](const PointGrid::Entry& e) {
      if (!ok) return;
      if (e.vessel == id && arc - e.arc < 4.0 * r + 1.0) return;
      if (arc < grace && glm::distance(e.p, s.start.positionMm) < grace + e.r) return;
      if (glm::distance(e.p, p) < r + e.r + 0.3) ok = false;
    });
    return ok;
  }

  void growVessel(const Sprout& s) {
    const int id = nextId_++;
    std::vector<TubePoint> pts{s.start};
    glm::dvec3 dir = s.dir, p = s.start.positionMm;
    double r = s.start.radiusMm, arc = 0, nextSplit = rng_.uniform(6, 10) * r;
    bend_ = anyPerpendicular(dir);
    std::vector<PointGrid::Entry> mine;
    std::vector<Sprout> children;
    const double length = std::min(30.0 * r + 6.0, 2.0 * glm::length(o_.hi - o_.lo));
    while (arc < length) {
      dir = steer(p, dir, r, id, arc);
      if (!stepClear(p, dir, r, id, arc, s)) break;
      arc += o_.stepMm;
      pts.push_back({p, r});
      mine.push_back({p, r, id, arc});
      if (mine.size() > 3) grid_.add(mine[mine.size() - 4]);  // behind the tip: its own neighbours do not push it
      if (arc >= nextSplit) {
        const MurraySplit m = murraySplit(r, rng_.uniform(0.45, 0.9));
        if (m.r2 >= o_.minRadiusMm) {
          // The daughters in one plane with the parent's axis, on either side of it.
          const glm::dvec3 side = turned(anyPerpendicular(dir), dir, rng_.uniform(0, 6.283185307179586));
          const glm::dvec3 normal = glm::normalize(glm::cross(dir, side));
          children.push_back({id, static_cast<int>(pts.size()) - 1, {p, m.r2}, glm::normalize(turned(dir, normal, -m.angle2)), r});
          dir = glm::normalize(turned(dir, normal, m.angle1));
          r = m.r1;
        } else {
          r = std::max(o_.minRadiusMm, 0.97 * r);  // too thin to split: it tapers on
        }
        nextSplit = arc + rng_.uniform(6, 10) * r;
      }
    }
    for (std::size_t k = mine.size() > 3 ? mine.size() - 3 : 0; k < mine.size(); ++k) grid_.add(mine[k]);
    if (pts.size() < 3) return;  // a sprout with no room: not a vessel
    builder_.addVessel(id, s.parentId, s.parentPoint, pts);
    // Children only where the vessel went on past them (one that stopped at its branch point
    // would leave a daughter without her sister, and Murray's law unkept).
    for (const Sprout& c : children)
      if (c.parentPoint + 1 < static_cast<int>(pts.size())) queue_.push_back(c);
  }

  CerebralTreeOptions o_;
  DeterministicRandom rng_;
  PointGrid grid_;
  VesselTreeBuilder builder_;
  std::vector<Sprout> queue_;
  glm::dvec3 bend_{1, 0, 0};
  int nextId_ = 1;
};

}  // namespace

VesselTree growCerebralTree(const CerebralTreeOptions& options) { return CerebralGrower(options).grow(); }

}  // namespace tc
