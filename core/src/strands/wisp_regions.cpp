// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/wisp_regions.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "hf/assert.h"

namespace hf {
namespace {

/// Relative and absolute slack on a gap bound, so rounding never excludes a point that can
/// still shrink a gap.
constexpr double kReachRelativeSlack = 1e-9;
constexpr double kReachAbsoluteSlack = 1e-24;
/// Smallest cell (metres) of the Lloyd iterations' lookup grid.
constexpr double kMinLookupCell = 1e-4;

/// Area-uniform points on the scalp faces.
class ScalpSampler {
 public:
  explicit ScalpSampler(const HeadModel& head) : mesh_(head.mesh()), faces_(head.scalpIndex().faces()) {
    cdf_.reserve(faces_.size());
    double total = 0.0;
    for (const auto f : faces_) {
      total += mesh_.faceArea(static_cast<std::size_t>(f));
      cdf_.push_back(total);
    }
    total_ = total;
  }

  Eigen::Vector3d operator()(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double pick = uniform(rng) * total_;
    const auto at = static_cast<std::size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), pick) - cdf_.begin());
    const auto& t = mesh_.faces[static_cast<std::size_t>(faces_[std::min(at, faces_.size() - 1)])];
    const double r1 = std::sqrt(uniform(rng)), r2 = uniform(rng);
    return (1.0 - r1) * mesh_.vertices[static_cast<std::size_t>(t[0])] +
           r1 * (1.0 - r2) * mesh_.vertices[static_cast<std::size_t>(t[1])] +
           r1 * r2 * mesh_.vertices[static_cast<std::size_t>(t[2])];
  }

 private:
  const TriangleMesh& mesh_;
  const std::vector<std::int32_t>& faces_;
  std::vector<double> cdf_;
  double total_ = 0.0;
};

/// Points bucketed in a uniform grid of cells over their bounding box, stored cell by cell
/// (CSR, a counting sort), for exact nearest-point queries that read only the cells near the
/// query, and for visiting the points near a point cell by cell.
class PointGrid {
 public:
  /// Buckets the first `count` of `points` in cells of about `cell` metres (more on a box so
  /// thin or scattered that it would need over eight cells per point).
  PointGrid(const std::vector<Eigen::Vector3d>& points, std::size_t count, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < count; ++i) box_.extend(points[i]);
    const Eigen::Vector3d size = box_.size().cwiseMax(0.0);
    const double cap = 8.0 * static_cast<double>(count) + 4096.0;
    cell_ = std::max(cell_, std::cbrt((size.x() + cell_) * (size.y() + cell_) * (size.z() + cell_) / cap));
    for (int a = 0; a < 3; ++a) dims_[static_cast<std::size_t>(a)] = static_cast<int>(std::floor(size[a] / cell_)) + 1;
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(dims_[2]);
    start_.assign(cells + 1, 0);
    std::vector<std::size_t> cellOfPoint(count);
    for (std::size_t i = 0; i < count; ++i) {
      cellOfPoint[i] = flat(cellOf(points[i]));
      ++start_[cellOfPoint[i] + 1];
    }
    for (std::size_t i = 0; i < cells; ++i) {
      if (start_[i + 1] > 0) occupied_.push_back(i);
      start_[i + 1] += start_[i];
    }
    ids_.resize(count);
    sorted_.resize(count);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t at = fill[cellOfPoint[i]]++;
      ids_[at] = static_cast<std::uint32_t>(i);
      sorted_[at] = points[i];
    }
  }

  /// The nearest bucketed point to p (its index among the points given); of equally near ones,
  /// the lowest index, so the answer depends neither on the grid nor on the order of reading.
  /// Rings of cells grow around p's cell until one holds a point; then only the cells of the box
  /// around the ball through that point can hold a nearer one, and of those only the cells
  /// nearer than the best so far are read.
  std::int32_t nearest(const Eigen::Vector3d& p) const {
    const auto home = cellOf(p);
    std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
    double bestD2 = std::numeric_limits<double>::infinity();
    auto visitCell = [&](std::size_t cell) {
      for (std::uint32_t j = start_[cell]; j < start_[cell + 1]; ++j) {
        const double d2 = (sorted_[j] - p).squaredNorm();
        if (d2 < bestD2 || (d2 == bestD2 && ids_[j] < best)) {
          bestD2 = d2;
          best = ids_[j];
        }
      }
    };
    const int maxRing = std::max({dims_[0], dims_[1], dims_[2]});
    for (int ring = 0; ring <= maxRing && bestD2 == std::numeric_limits<double>::infinity(); ++ring) {
      for (int dz = -ring; dz <= ring; ++dz) {
        const int z = home[2] + dz;
        if (z < 0 || z >= dims_[2]) continue;
        for (int dy = -ring; dy <= ring; ++dy) {
          const int y = home[1] + dy;
          if (y < 0 || y >= dims_[1]) continue;
          const bool shell = std::abs(dz) == ring || std::abs(dy) == ring;
          for (int dx = -ring; dx <= ring; dx += (shell || ring == 0) ? 1 : 2 * ring) {
            const int x = home[0] + dx;
            if (x >= 0 && x < dims_[0]) visitCell(flat({x, y, z}));
          }
        }
      }
    }
    if (bestD2 == std::numeric_limits<double>::infinity()) return -1;
    // Cells read by the rings are read again harmlessly: the tie rule keeps the answer.
    forEachCellWithin(p, bestD2, visitCell);
    return static_cast<std::int32_t>(best);
  }

  /// Calls visit(cell) for every cell nearer to p than sqrt(d2) (by its box), reading the
  /// current d2 before each cell so a shrinking bound prunes the rest; every occupied cell
  /// when d2 is infinite or the box around the ball has more cells than are occupied.
  template <class Visit>
  void forEachCellWithin(const Eigen::Vector3d& p, const double& d2, Visit&& visit) const {
    const double r = std::sqrt(d2);
    std::array<int, 3> lo{}, hi{};
    double boxCells = 1.0;
    for (int a = 0; a < 3; ++a) {
      const auto u = static_cast<std::size_t>(a);
      lo[u] = axisCell(p[a] - r, a);
      hi[u] = axisCell(p[a] + r, a);
      boxCells *= hi[u] - lo[u] + 1;
    }
    if (!(boxCells < static_cast<double>(occupied_.size()))) {
      for (const std::size_t cell : occupied_) visit(cell);
      return;
    }
    // Squared distance from p to the slab of cells with index i along axis a.
    auto gap2 = [&](int i, int a) {
      const double low = box_.min[a] + i * cell_, high = low + cell_;
      const double d = p[a] < low ? low - p[a] : (p[a] > high ? p[a] - high : 0.0);
      return d * d;
    };
    for (int z = lo[2]; z <= hi[2]; ++z) {
      const double gz = gap2(z, 2);
      if (gz > d2) continue;
      for (int y = lo[1]; y <= hi[1]; ++y) {
        const double gzy = gz + gap2(y, 1);
        if (gzy > d2) continue;
        for (int x = lo[0]; x <= hi[0]; ++x) {
          if (gzy + gap2(x, 0) <= d2) visit(flat({x, y, z}));
        }
      }
    }
  }

  std::size_t cellCount() const noexcept { return start_.size() - 1; }
  /// Points of `cell` are sortedPoints()[cellBegin(cell) .. cellBegin(cell + 1)).
  std::uint32_t cellBegin(std::size_t cell) const { return start_[cell]; }
  /// The bucketed points cell by cell, and the index of each among the points given.
  const std::vector<Eigen::Vector3d>& sortedPoints() const noexcept { return sorted_; }
  const std::vector<std::uint32_t>& sortedIds() const noexcept { return ids_; }

 private:
  /// The cell along axis a holding coordinate x, clamped to the grid (in double first, so a far
  /// or infinite x never overflows the cast).
  int axisCell(double x, int a) const {
    const double v = std::floor((x - box_.min[a]) / cell_);
    const double top = dims_[static_cast<std::size_t>(a)] - 1;
    return static_cast<int>(v >= 0.0 ? std::min(v, top) : 0.0);
  }
  std::array<int, 3> cellOf(const Eigen::Vector3d& p) const {
    return {axisCell(p.x(), 0), axisCell(p.y(), 1), axisCell(p.z(), 2)};
  }
  std::size_t flat(const std::array<int, 3>& c) const {
    return static_cast<std::size_t>(c[0]) +
           static_cast<std::size_t>(dims_[0]) * (static_cast<std::size_t>(c[1]) + static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(c[2]));
  }
  double cell_;
  Box3 box_;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> ids_;
  std::vector<Eigen::Vector3d> sorted_;
  std::vector<std::size_t> occupied_;  ///< cells holding at least one point, ascending
};

/// Farthest-point sampling of the first `count` points, starting from points 0 .. fixed - 1
/// (from point 0 when fixed is 0): each further pick is the point farthest from all earlier
/// picks (of equally far ones, the lowest index). The same picks
/// as the plain picks x count scan, in about count log(picks): a pick can only lower the gaps
/// (squared distances to the nearest pick) of points nearer to it than the largest gap, which
/// lie in few cells of a grid; each cell keeps its largest gap, and a max-heap over cells gives
/// the next pick (an entry is stale once its cell's largest gap changed: gaps only shrink).
std::vector<std::size_t> farthestPoints(const std::vector<Eigen::Vector3d>& points, std::size_t count,
                                        std::size_t picks, double cell, std::size_t fixed = 0) {
  const PointGrid grid(points, count, cell);
  const auto& at = grid.sortedPoints();
  const auto& id = grid.sortedIds();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> gap(count, kInf);  // in the grid's order
  struct Best {
    double gap;
    std::uint32_t id;  ///< the point's index among `points`
    std::uint32_t cell;
  };
  // Order: the larger gap, then the lower index; the heap's top is the greatest.
  auto less = [](const Best& a, const Best& b) { return a.gap < b.gap || (a.gap == b.gap && a.id > b.id); };
  std::vector<Best> cellBest(grid.cellCount(), Best{-1.0, 0, 0});
  std::vector<Best> heap;
  std::vector<std::size_t> chosen{0};
  for (std::size_t i = 1; i < fixed; ++i) chosen.push_back(i);
  double largest = kInf;
  // Gaps are first lowered by every fixed pick, then by each new pick in turn.
  for (std::size_t absorbed = 0; chosen.size() < picks || absorbed < chosen.size();) {
    if (absorbed == chosen.size()) chosen.push_back(heap.front().id);
    const Eigen::Vector3d last = points[chosen[absorbed++]];
    // Gaps are at most `largest`, so only points within its root (and rounding) can shrink.
    const double reach =
        largest < kInf ? largest * (1.0 + kReachRelativeSlack) + kReachAbsoluteSlack : kInf;
    grid.forEachCellWithin(last, reach, [&](std::size_t c) {
      bool changed = false;
      Best top{-1.0, 0, static_cast<std::uint32_t>(c)};
      for (std::uint32_t j = grid.cellBegin(c); j < grid.cellBegin(c + 1); ++j) {
        const double d2 = (at[j] - last).squaredNorm();
        if (d2 < gap[j]) {
          gap[j] = d2;
          changed = true;
        }
        const Best here{gap[j], id[j], static_cast<std::uint32_t>(c)};
        if (less(top, here)) top = here;
      }
      if (changed) {
        cellBest[c] = top;
        heap.push_back(top);
        std::push_heap(heap.begin(), heap.end(), less);
      }
    });
    for (;;) {
      const Best& t = heap.front();
      const Best& now = cellBest[t.cell];
      if (t.gap == now.gap && t.id == now.id) break;
      std::pop_heap(heap.begin(), heap.end(), less);
      heap.pop_back();
    }
    largest = heap.front().gap;
  }
  chosen.resize(std::min(chosen.size(), picks));
  return chosen;
}

/// Cell size of the centres' grid, in region diameters: about four centres a cell reads fewer
/// cells per query than one, and the grid is eight times smaller (measured with
/// `hf_bench --benchmark_filter=scalpRegions`: the same time at K = 20,000 and 100,000).
constexpr double kCentreCells = 2.0;

/// regions[i] = the nearest centre to points[i], where `points` is bucketed in `order`: in
/// parallel, read cell by cell for the cache; each answer is exact, so neither the order nor
/// the threads change it.
void locate(const PointGrid& centres, const PointGrid& order, std::vector<std::int32_t>& regions) {
  const auto& ids = order.sortedIds();
  const auto& at = order.sortedPoints();
  regions.resize(ids.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ids.size(), 1024), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) regions[ids[k]] = centres.nearest(at[k]);
  });
}

}  // namespace

WispRegions partitionScalp(const HeadModel& head, const RegionOptions& options) {
  // Preconditions, not user errors: validateDocument checked wisps.count and wisps.strands.
  HF_ASSERT(options.count >= 1, "partitionScalp: count must be at least 1");
  HF_ASSERT(options.membersPerWisp >= 0, "partitionScalp: membersPerWisp must not be negative");
  const auto K = static_cast<std::size_t>(options.count);
  std::mt19937_64 rng(options.seed);
  const ScalpSampler sampler(head);
  WispRegions regions;
  const std::size_t poolSize = K * static_cast<std::size_t>(std::max(4, options.samplesPerRegion));
  regions.samples.reserve(poolSize);
  for (std::size_t i = 0; i < poolSize; ++i) regions.samples.push_back(sampler(rng));
  // Seed the centres by farthest-point sampling (well spread, deterministic) of the pool's first
  // four samples per region (the pool is in random order, so they are area-uniform too), then
  // Lloyd iterations over the whole pool: a centroidal Voronoi tessellation of the scalp, cells
  // of about equal area. Grids are sized in region diameters, about sqrt(area / K); their cell
  // sizes change only the time, never a result.
  const double cell =
      std::max(kMinLookupCell, std::sqrt(head.scalpArea() / static_cast<double>(K)));
  // The curves' roots, on the scalp, are the first centres and stay where they are.
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(K);
  regions.curveWisp.assign(options.curveRoots.size(), -1);
  const double shared2 = (kSharedSeedRadius * cell) * (kSharedSeedRadius * cell);
  for (std::size_t k = 0; k < options.curveRoots.size(); ++k) {
    if (!options.curveRoots[k].allFinite()) continue;
    const Eigen::Vector3d root = head.closestScalpPoint(options.curveRoots[k]).point;
    std::size_t at = 0;
    while (at < centres.size() && (centres[at] - root).squaredNorm() >= shared2) ++at;
    if (at == centres.size()) {
      if (centres.size() == K) continue;  // no wisp left: this curve has none of its own
      centres.push_back(root);
    }
    regions.curveWisp[k] = static_cast<std::int32_t>(at);
  }
  const std::size_t fixed = centres.size();
  {
    const std::size_t candidates = std::min(poolSize, 4 * K);
    std::vector<Eigen::Vector3d> points(centres);
    points.insert(points.end(), regions.samples.begin(), regions.samples.begin() + static_cast<std::ptrdiff_t>(candidates));
    const std::vector<std::size_t> picks = farthestPoints(points, points.size(), K, 2.0 * cell, fixed);
    for (std::size_t i = fixed; i < picks.size(); ++i) centres.push_back(points[picks[i]]);
  }
  const PointGrid poolOrder(regions.samples, poolSize, 2.0 * cell);
  for (int iteration = 0; iteration <= options.lloydIterations; ++iteration) {
    locate(PointGrid(centres, K, kCentreCells * cell), poolOrder, regions.sampleRegion);
    if (iteration == options.lloydIterations) break;
    std::vector<Eigen::Vector3d> sum(K, Eigen::Vector3d::Zero());
    std::vector<int> count(K, 0);
    for (std::size_t i = 0; i < poolSize; ++i) {  // in order, so the sums do not depend on threads
      const auto c = static_cast<std::size_t>(regions.sampleRegion[i]);
      sum[c] += regions.samples[i];
      ++count[c];
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, K, 64), [&](const auto& range) {
      for (std::size_t c = range.begin(); c != range.end(); ++c) {
        if (c >= fixed && count[c] > 0) centres[c] = head.closestScalpPoint(sum[c] / count[c]).point;
      }
    });
  }
  regions.centres = centres;
  regions.centreNormals.resize(K);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, K, 64), [&](const auto& range) {
    for (std::size_t c = range.begin(); c != range.end(); ++c) regions.centreNormals[c] = head.closestScalpPoint(centres[c]).normal;
  });

  // Member roots: area-uniform samples kept by the region they fall in, until every region
  // has its quota (or a generous sample budget runs out on a degenerate scalp).
  const auto quota = static_cast<std::size_t>(options.membersPerWisp);
  std::vector<std::vector<Eigen::Vector3d>> roots(K);
  if (quota > 0) {
    // In batches: drawn in order from the one generator, located in parallel, kept in order,
    // so the roots do not depend on thread scheduling.
    const PointGrid locator(centres, K, kCentreCells * cell);
    std::size_t missing = K * quota;
    const std::size_t budget = 50 * K * quota + 10000;
    std::vector<Eigen::Vector3d> batch;
    std::vector<std::int32_t> region;
    for (std::size_t tries = 0; missing > 0 && tries < budget;) {
      batch.resize(std::min(budget - tries, std::max<std::size_t>(2 * missing, 1024)));
      for (auto& p : batch) p = sampler(rng);
      tries += batch.size();
      locate(locator, PointGrid(batch, batch.size(), 2.0 * cell), region);
      for (std::size_t i = 0; i < batch.size() && missing > 0; ++i) {
        auto& bucket = roots[static_cast<std::size_t>(region[i])];
        if (bucket.size() < quota) {
          bucket.push_back(batch[i]);
          --missing;
        }
      }
    }
  }
  for (const auto& bucket : roots) {
    regions.memberRoots.insert(regions.memberRoots.end(), bucket.begin(), bucket.end());
    regions.memberOffsets.push_back(static_cast<std::uint32_t>(regions.memberRoots.size()));
  }
  return regions;
}

}  // namespace hf
