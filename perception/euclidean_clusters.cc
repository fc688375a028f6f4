// Euclidean clustering without PCL: connected components of "distance <= tolerance" by a
// cell grid and union-find. pcl::EuclideanClusterExtraction answers nearly the same question
// (float coordinates, strictly closer than the tolerance: pairs within ~1e-7 m of it may go
// the other way) with one kd-tree radius search per point, which took 8 us a point here
// (0.47 s of a 15-object scene's fitting stage); this takes well under 1 us.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/format.h"
#include "perception/segmentation.h"

namespace supportbench {
namespace {

// Cell coordinates packed 21 bits per axis (2^21 cells of 1 cm = 21 km).
constexpr int kFieldBits = 21;
constexpr std::int64_t kFieldOffset = std::int64_t{1} << (kFieldBits - 1);
constexpr std::uint64_t kFieldMask = (std::uint64_t{1} << kFieldBits) - 1;

std::uint64_t PackCell(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto field = [](std::int64_t v) {
    return static_cast<std::uint64_t>(v + kFieldOffset) & kFieldMask;
  };
  return (field(x) << (2 * kFieldBits)) | (field(y) << kFieldBits) | field(z);
}

// Disjoint sets over point indices; the smaller index becomes the root.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void Unite(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Throws std::invalid_argument for a tolerance that is not finite and > 0, or a point that
// is not finite.
void CheckClusterInput(const std::vector<Eigen::Vector3d>& p_W, double tolerance_m) {
  if (!(tolerance_m > 0) || !std::isfinite(tolerance_m)) {
    throw std::invalid_argument("EuclideanClusters: tolerance_m must be > 0, got " +
                                ExactNumber(tolerance_m));
  }
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    if (!p_W[i].allFinite()) {
      throw std::invalid_argument("EuclideanClusters: point " + std::to_string(i) +
                                  " is not finite");
    }
  }
}

// Points sorted by cell (cubes of the tolerance; ties by index): neighbours lie in the 27
// cells around. keys are the occupied cells in order, ranges[c] their entries [begin, end).
struct CellGrid {
  struct Entry {
    std::uint64_t cell;
    int index;
  };
  std::vector<Eigen::Matrix<std::int64_t, 3, 1>> cell_of;  // per point
  std::vector<Entry> entries;
  std::vector<std::uint64_t> keys;
  std::vector<std::pair<int, int>> ranges;

  CellGrid(const std::vector<Eigen::Vector3d>& p_W, double cell_m) {
    const int n = static_cast<int>(p_W.size());
    cell_of.resize(n);
    entries.resize(n);
    for (int i = 0; i < n; ++i) {
      cell_of[i] = (p_W[i] / cell_m).array().floor().cast<std::int64_t>();
      entries[i] = {PackCell(cell_of[i].x(), cell_of[i].y(), cell_of[i].z()), i};
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.cell != b.cell ? a.cell < b.cell : a.index < b.index;
    });
    for (int begin = 0; begin < n;) {
      int end = begin;
      while (end < n && entries[end].cell == entries[begin].cell) ++end;
      keys.push_back(entries[begin].cell);
      ranges.push_back({begin, end});
      begin = end;
    }
  }

  // The index of the occupied cell with this key, or -1.
  int FindCell(std::uint64_t key) const {
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return it != keys.end() && *it == key ? static_cast<int>(it - keys.begin()) : -1;
  }
};

// Unites every pair of points at most tolerance_m apart: each cell with itself and with the
// neighbouring cells of larger key (so each pair of cells is visited once).
void UniteCloseNeighbours(const CellGrid& grid, const std::vector<Eigen::Vector3d>& p_W,
                          double tolerance_m, DisjointSets* sets) {
  const double tolerance_sq = tolerance_m * tolerance_m;
  for (std::size_t c = 0; c < grid.keys.size(); ++c) {
    const auto& cell = grid.cell_of[grid.entries[grid.ranges[c].first].index];
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint64_t key = PackCell(cell.x() + dx, cell.y() + dy, cell.z() + dz);
          if (key < grid.keys[c]) continue;
          const int other = grid.FindCell(key);
          if (other < 0) continue;
          const bool same = other == static_cast<int>(c);
          for (int a = grid.ranges[c].first; a < grid.ranges[c].second; ++a) {
            const int i = grid.entries[a].index;
            for (int b = same ? a + 1 : grid.ranges[other].first; b < grid.ranges[other].second;
                 ++b) {
              const int j = grid.entries[b].index;
              if ((p_W[i] - p_W[j]).squaredNorm() <= tolerance_sq) sets->Unite(i, j);
            }
          }
        }
      }
    }
  }
}

}  // namespace

std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3d>& p_W,
                                                double tolerance_m, int min_size) {
  CheckClusterInput(p_W, tolerance_m);
  std::vector<std::vector<int>> out;
  const int n = static_cast<int>(p_W.size());
  if (n == 0) return out;
  DisjointSets sets(n);
  UniteCloseNeighbours(CellGrid(p_W, tolerance_m), p_W, tolerance_m, &sets);

  // Components of at least min_size points, each in index order; largest first, ties by
  // the smallest first index.
  std::vector<std::vector<int>> by_root(n);
  for (int i = 0; i < n; ++i) by_root[sets.Find(i)].push_back(i);
  for (auto& group : by_root) {
    if (!group.empty() && static_cast<int>(group.size()) >= std::max(1, min_size)) {
      out.push_back(std::move(group));
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return out;
}

}  // namespace supportbench
