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

// One directional pass: border voxels whose neighbour in `dir` is outside, nearest the
// background first, removed one by one while each is still simple and not a line end.
bool thinDirection(Grid& g, int dir, const std::vector<float>& distance) {
  static constexpr int kDir[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  std::vector<std::size_t> border;
  for (std::int64_t z = 0; z < g.nz; ++z)
    for (std::int64_t y = 0; y < g.ny; ++y)
      for (std::int64_t x = 0; x < g.nx; ++x) {
        const auto i = static_cast<std::size_t>(x + g.nx * (y + g.ny * z));
        if (g.m[i] && !g.at(x + kDir[dir][0], y + kDir[dir][1], z + kDir[dir][2])) border.push_back(i);
      }
  if (!distance.empty())
    std::stable_sort(border.begin(), border.end(), [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  bool changed = false;
  for (std::size_t i : border) {
    const std::int64_t x = static_cast<std::int64_t>(i) % g.nx, y = static_cast<std::int64_t>(i) / g.nx % g.ny,
                       z = static_cast<std::int64_t>(i) / (g.nx * g.ny);
    const auto nb = g.neighbourhood(x, y, z);
    const int neighbours = std::accumulate(nb.begin(), nb.end(), 0) - 1;
    if (neighbours <= 1 || !isSimplePoint(nb)) continue;  // a line end, or removal would change the topology
    g.m[i] = 0;
    changed = true;
  }
  return changed;
}

}  // namespace

void thin3d(std::vector<std::uint8_t>& mask, const std::array<std::int64_t, 3>& n, const std::vector<float>& distanceMm,
            const ExtractionControl& control) {
  Grid g{mask, n[0], n[1], n[2]};
  for (int pass = 0;; ++pass) {
    control.checkCancel();
    control.report("thinning", std::min(0.95, pass / 20.0));
    bool changed = false;
    for (int dir = 0; dir < 6; ++dir) changed |= thinDirection(g, dir, distanceMm);
    if (!changed) break;
  }
  control.report("thinning", 1.0);
}

}  // namespace tc
