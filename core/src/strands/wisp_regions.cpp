// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/wisp_regions.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <limits>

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
      // Centres not yet seen lie outside the searched block, at least `ring` cells from p's
      // cell, so at least (ring * cell - distance of p outside its cell) away; p is inside its
      // (clamped) cell only when within the box, hence the conservative extra ring.
      if (best >= 0 && std::sqrt(bestD2) <= (ring - outside(p)) * cell_) return best;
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
  /// How many cells p lies outside the buckets' box (0 inside).
  double outside(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d lo = (box_.min - p).cwiseMax(0.0);
    const Eigen::Vector3d hi = (p - (box_.min + cell_ * Eigen::Vector3d(dims_[0], dims_[1], dims_[2]))).cwiseMax(0.0);
    return std::ceil((lo + hi).maxCoeff() / cell_);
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
  // Seed the centres by farthest-point sampling of the pool (well spread, deterministic), then
  // Lloyd iterations: a centroidal Voronoi tessellation of the scalp, cells of about equal area.
  std::vector<Eigen::Vector3d> centres{regions.samples.front()};
  {
    std::vector<double> gap(poolSize, std::numeric_limits<double>::infinity());
    std::size_t last = 0;
    while (centres.size() < K) {
      std::size_t far = 0;
      for (std::size_t i = 0; i < poolSize; ++i) {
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
    for (std::size_t i = 0; i < poolSize; ++i) {
      const auto c = locator.nearest(regions.samples[i]);
      regions.sampleRegion[i] = c;
      sum[static_cast<std::size_t>(c)] += regions.samples[i];
      ++count[static_cast<std::size_t>(c)];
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
    const CentreLocator locator(centres, cell);
    std::size_t missing = K * quota;
    const std::size_t budget = 50 * K * quota + 10000;
    for (std::size_t tries = 0; missing > 0 && tries < budget; ++tries) {
      const Eigen::Vector3d p = sampler(rng);
      auto& bucket = roots[static_cast<std::size_t>(locator.nearest(p))];
      if (bucket.size() < quota) {
        bucket.push_back(p);
        --missing;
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
