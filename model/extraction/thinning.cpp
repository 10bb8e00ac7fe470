#include "thinning.h"

#include <algorithm>
#include <numeric>

namespace tc {

namespace {

constexpr int kCentre = 13;

struct Offsets {
  int dx[27], dy[27], dz[27];
  std::vector<int> adj26[27], adj6[27];
  bool in18[27];
  Offsets() {
    for (int i = 0; i < 27; ++i) {
      dx[i] = i % 3 - 1;
      dy[i] = i / 3 % 3 - 1;
      dz[i] = i / 9 - 1;
      in18[i] = i != kCentre && std::abs(dx[i]) + std::abs(dy[i]) + std::abs(dz[i]) <= 2;
    }
    for (int i = 0; i < 27; ++i)
      for (int j = 0; j < 27; ++j) {
        if (i == j || i == kCentre || j == kCentre) continue;
        const int ax = std::abs(dx[i] - dx[j]), ay = std::abs(dy[i] - dy[j]), az = std::abs(dz[i] - dz[j]);
        if (std::max({ax, ay, az}) == 1) adj26[i].push_back(j);
        if (ax + ay + az == 1) adj6[i].push_back(j);
      }
  }
};
const Offsets& offsets() {
  static const Offsets o;
  return o;
}

// Components of the cells for which `member` holds, under adjacency `adj`; with `mustTouch`,
// only components containing one of the centre's six face neighbours count.
template <class Member>
int components(const std::vector<int>* adj, Member member, bool mustTouch) {
  bool seen[27] = {};
  int stack[27], count = 0;
  for (int start = 0; start < 27; ++start) {
    if (start == kCentre || seen[start] || !member(start)) continue;
    bool touches = false;
    int top = 0;
    stack[top++] = start;
    seen[start] = true;
    while (top > 0) {
      const int c = stack[--top];
      touches |= c == 4 || c == 10 || c == 12 || c == 14 || c == 16 || c == 22;
      for (int nb : adj[c])
        if (!seen[nb] && member(nb)) {
          seen[nb] = true;
          stack[top++] = nb;
        }
    }
    count += !mustTouch || touches;
  }
  return count;
}

}  // namespace

bool isSimplePoint(const std::array<std::uint8_t, 27>& nb) {
  const Offsets& o = offsets();
  if (components(o.adj26, [&](int i) { return nb[static_cast<std::size_t>(i)] != 0; }, false) != 1) return false;
  return components(o.adj6, [&](int i) { return o.in18[i] && nb[static_cast<std::size_t>(i)] == 0; }, true) == 1;
}

namespace {

struct Grid {
  std::vector<std::uint8_t>& m;
  std::int64_t nx, ny, nz;
  std::uint8_t at(std::int64_t x, std::int64_t y, std::int64_t z) const {
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return 0;
    return m[static_cast<std::size_t>(x + nx * (y + ny * z))];
  }
  std::array<std::uint8_t, 27> neighbourhood(std::int64_t x, std::int64_t y, std::int64_t z) const {
    std::array<std::uint8_t, 27> nb{};
    const Offsets& o = offsets();
    for (int i = 0; i < 27; ++i) nb[static_cast<std::size_t>(i)] = at(x + o.dx[i], y + o.dy[i], z + o.dz[i]);
    return nb;
  }
};

bool onBorder(const Grid& g, std::size_t i) {
  const auto x = static_cast<std::int64_t>(i) % g.nx, y = static_cast<std::int64_t>(i) / g.nx % g.ny, z = static_cast<std::int64_t>(i) / (g.nx * g.ny);
  return g.m[i] && (!g.at(x - 1, y, z) || !g.at(x + 1, y, z) || !g.at(x, y - 1, z) || !g.at(x, y + 1, z) || !g.at(x, y, z - 1) || !g.at(x, y, z + 1));
}

// One directional pass over the border voxels whose neighbour in `dir` is outside, nearest the
// background first, each removed while it is still simple and not a line end. Removed voxels
// go to `removed`.
void thinDirection(Grid& g, int dir, const std::vector<std::size_t>& active, const DistanceMap& distance, std::vector<std::size_t>& removed) {
  static constexpr int kDir[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  std::vector<std::size_t> border;
  for (std::size_t i : active) {
    const auto x = static_cast<std::int64_t>(i) % g.nx, y = static_cast<std::int64_t>(i) / g.nx % g.ny, z = static_cast<std::int64_t>(i) / (g.nx * g.ny);
    if (g.m[i] && !g.at(x + kDir[dir][0], y + kDir[dir][1], z + kDir[dir][2])) border.push_back(i);
  }
  std::stable_sort(border.begin(), border.end(), [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  for (std::size_t i : border) {
    const auto x = static_cast<std::int64_t>(i) % g.nx, y = static_cast<std::int64_t>(i) / g.nx % g.ny, z = static_cast<std::int64_t>(i) / (g.nx * g.ny);
    const auto nb = g.neighbourhood(x, y, z);
    const int neighbours = std::accumulate(nb.begin(), nb.end(), 0) - 1;
    if (neighbours <= 1 || !isSimplePoint(nb)) continue;  // a line end, or removal would change the topology
    g.m[i] = 0;
    removed.push_back(i);
  }
}

// The border voxels after a pass: those of `active` still on the border, and the mask voxels
// next to a removed one (they may have become border), each once.
std::vector<std::size_t> nextActive(const Grid& g, const std::vector<std::size_t>& active, const std::vector<std::size_t>& removed) {
  std::vector<std::size_t> next;
  for (std::size_t i : active)
    if (onBorder(g, i)) next.push_back(i);
  for (std::size_t i : removed) {
    const auto x = static_cast<std::int64_t>(i) % g.nx, y = static_cast<std::int64_t>(i) / g.nx % g.ny, z = static_cast<std::int64_t>(i) / (g.nx * g.ny);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!g.at(x + dx, y + dy, z + dz)) continue;
          const auto j = static_cast<std::size_t>((x + dx) + g.nx * ((y + dy) + g.ny * (z + dz)));
          if (onBorder(g, j)) next.push_back(j);
        }
  }
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  return next;
}

}  // namespace

void thin3d(std::vector<std::uint8_t>& mask, const std::array<std::int64_t, 3>& n, const DistanceMap& distanceMm,
            const ExtractionControl& control) {
  Grid g{mask, n[0], n[1], n[2]};
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (onBorder(g, i)) active.push_back(i);
  for (int pass = 0;; ++pass) {
    control.checkCancel();
    control.report("thinning", std::min(0.95, pass / 20.0));
    std::vector<std::size_t> removed;
    for (int dir = 0; dir < 6; ++dir) thinDirection(g, dir, active, distanceMm, removed);
    if (removed.empty()) break;
    active = nextActive(g, active, removed);
  }
  control.report("thinning", 1.0);
}

}  // namespace tc
