// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/wisp_regions.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "hf/exception.h"

namespace hf {
namespace {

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

/// Nearest-centre queries through a dense uniform grid of buckets (CSR) over the centres' box.
class CentreLocator {
 public:
  CentreLocator(const std::vector<Eigen::Vector3d>& centres, double cell) : centres_(centres), cell_(cell) {
    for (const auto& c : centres) box_.extend(c);
    for (int a = 0; a < 3; ++a) {
      dims_[static_cast<std::size_t>(a)] = std::max(1, static_cast<int>(std::floor(box_.size()[a] / cell_)) + 1);
    }
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(dims_[2]);
    start_.assign(cells + 1, 0);
    std::vector<std::size_t> cellOfCentre(centres.size());
    for (std::size_t c = 0; c < centres.size(); ++c) {
      cellOfCentre[c] = flat(cellOf(centres[c]));
      ++start_[cellOfCentre[c] + 1];
    }
    for (std::size_t i = 0; i < cells; ++i) start_[i + 1] += start_[i];
    ids_.resize(centres.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t c = 0; c < centres.size(); ++c) ids_[fill[cellOfCentre[c]]++] = static_cast<std::int32_t>(c);
  }

  std::int32_t nearest(const Eigen::Vector3d& p) const {
    const auto home = cellOf(p);
    std::int32_t best = -1;
    double bestD2 = std::numeric_limits<double>::infinity();
    const int maxRing = std::max({dims_[0], dims_[1], dims_[2]});
    for (int ring = 0; ring <= maxRing; ++ring) {
      for (int dz = -ring; dz <= ring; ++dz) {
        const int z = home[2] + dz;
        if (z < 0 || z >= dims_[2]) continue;
        for (int dy = -ring; dy <= ring; ++dy) {
          const int y = home[1] + dy;
          if (y < 0 || y >= dims_[1]) continue;
          const bool shell = std::abs(dz) == ring || std::abs(dy) == ring;
          for (int dx = -ring; dx <= ring; dx += (shell || ring == 0) ? 1 : 2 * ring) {
            const int x = home[0] + dx;
            if (x < 0 || x >= dims_[0]) continue;
            const std::size_t cell = flat({x, y, z});
            for (std::uint32_t i = start_[cell]; i < start_[cell + 1]; ++i) {
              const std::int32_t c = ids_[i];
              const double d2 = (centres_[static_cast<std::size_t>(c)] - p).squaredNorm();
              if (d2 < bestD2 || (d2 == bestD2 && c < best)) {
                bestD2 = d2;
                best = c;
              }
            }
          }
        }
      }
      // Centres not yet seen lie outside the searched block of cells, so at least as far from
      // p as the nearest face of the block that has cells beyond it.
      if (best >= 0) {
        double unseen = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
          const auto u = static_cast<std::size_t>(a);
          if (home[u] - ring > 0) unseen = std::min(unseen, p[a] - (box_.min[a] + (home[u] - ring) * cell_));
          if (home[u] + ring + 1 < dims_[u]) unseen = std::min(unseen, box_.min[a] + (home[u] + ring + 1) * cell_ - p[a]);
        }
        if (bestD2 <= unseen * unseen || unseen == std::numeric_limits<double>::infinity()) return best;
      }
    }
    return best;
  }

 private:
  std::array<int, 3> cellOf(const Eigen::Vector3d& p) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const int v = static_cast<int>(std::floor((p[a] - box_.min[a]) / cell_));
      c[static_cast<std::size_t>(a)] = std::clamp(v, 0, dims_[static_cast<std::size_t>(a)] - 1);
    }
    return c;
  }
  std::size_t flat(const std::array<int, 3>& c) const {
    return static_cast<std::size_t>(c[0]) +
           static_cast<std::size_t>(dims_[0]) * (static_cast<std::size_t>(c[1]) + static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(c[2]));
  }
  const std::vector<Eigen::Vector3d>& centres_;
  double cell_;
  Box3 box_;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<std::int32_t> ids_;
};

}  // namespace

WispRegions partitionScalp(const HeadModel& head, const RegionOptions& options) {
  if (options.count < 1) throw InvalidInput("wisps.count must be at least 1");
  if (options.membersPerWisp < 0) throw InvalidInput("members per wisp must not be negative");
  const auto K = static_cast<std::size_t>(options.count);
  std::mt19937_64 rng(options.seed);
  const ScalpSampler sampler(head);
  WispRegions regions;
  const std::size_t poolSize = K * static_cast<std::size_t>(std::max(4, options.samplesPerRegion));
  regions.samples.reserve(poolSize);
  for (std::size_t i = 0; i < poolSize; ++i) regions.samples.push_back(sampler(rng));
  // Seed the centres by farthest-point sampling (well spread, deterministic) of the pool's first
  // four samples per region (the pool is in random order, so they are area-uniform too; FPS
  // costs K times its input), then Lloyd iterations over the whole pool: a centroidal Voronoi
  // tessellation of the scalp, cells of about equal area.
  std::vector<Eigen::Vector3d> centres{regions.samples.front()};
  {
    const std::size_t seeds = std::min(poolSize, 4 * K);
    std::vector<double> gap(seeds, std::numeric_limits<double>::infinity());
    std::size_t last = 0;
    while (centres.size() < K) {
      std::size_t far = 0;
      for (std::size_t i = 0; i < seeds; ++i) {
        gap[i] = std::min(gap[i], (regions.samples[i] - regions.samples[last]).squaredNorm());
        if (gap[i] > gap[far]) far = i;
      }
      centres.push_back(regions.samples[far]);
      last = far;
    }
  }
  // About one centre per bucket: a region's diameter is about sqrt(area / K).
  const double cell = std::max(1e-4, std::sqrt(head.scalpArea() / static_cast<double>(K)));
  regions.sampleRegion.assign(poolSize, 0);
  for (int iteration = 0; iteration <= options.lloydIterations; ++iteration) {
    const CentreLocator locator(centres, cell);
    std::vector<Eigen::Vector3d> sum(K, Eigen::Vector3d::Zero());
    std::vector<int> count(K, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, poolSize, 1024), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) regions.sampleRegion[i] = locator.nearest(regions.samples[i]);
    });
    for (std::size_t i = 0; i < poolSize; ++i) {  // in order, so the sums do not depend on threads
      const auto c = static_cast<std::size_t>(regions.sampleRegion[i]);
      sum[c] += regions.samples[i];
      ++count[c];
    }
    if (iteration == options.lloydIterations) break;
    for (std::size_t c = 0; c < K; ++c) {
      if (count[c] > 0) centres[c] = head.closestScalpPoint(sum[c] / count[c]).point;
    }
  }
  regions.centres = centres;
  regions.centreNormals.reserve(K);
  for (const auto& c : centres) regions.centreNormals.push_back(head.closestScalpPoint(c).normal);

  // Member roots: area-uniform samples kept by the region they fall in, until every region
  // has its quota (or a generous sample budget runs out on a degenerate scalp).
  const auto quota = static_cast<std::size_t>(options.membersPerWisp);
  std::vector<std::vector<Eigen::Vector3d>> roots(K);
  if (quota > 0) {
    // In batches: drawn in order from the one generator, located in parallel, kept in order,
    // so the roots do not depend on thread scheduling.
    const CentreLocator locator(centres, cell);
    std::size_t missing = K * quota;
    const std::size_t budget = 50 * K * quota + 10000;
    std::vector<Eigen::Vector3d> batch;
    std::vector<std::int32_t> region;
    for (std::size_t tries = 0; missing > 0 && tries < budget;) {
      batch.resize(std::min(budget - tries, std::max<std::size_t>(2 * missing, 1024)));
      for (auto& p : batch) p = sampler(rng);
      tries += batch.size();
      region.resize(batch.size());
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batch.size(), 1024), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) region[i] = locator.nearest(batch[i]);
      });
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
