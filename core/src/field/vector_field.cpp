// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/vector_field.h"

#include <algorithm>
#include <cmath>

#include "hf/assert.h"
#include "hf/exception.h"

namespace hf {

namespace {

/// Distance (in cells) from a node below which equation (2) takes that node's vector itself
/// (its weight 1/d would overflow).
constexpr double kAtNodeCells = 1e-9;

}  // namespace

Eigen::Vector3d VectorField::sample(const Eigen::Vector3d& p, Sampling sampling) const {
  const auto at = grid.locate(p);
  if (!at) return Eigen::Vector3d::Zero();
  const auto [i0, j0, k0] = at->corner;
  const double fx = at->fraction.x(), fy = at->fraction.y(), fz = at->fraction.z();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weights = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const auto idx = static_cast<std::size_t>(grid.index(i0 + di, j0 + dj, k0 + dk));
    if (hops[idx] < 0) continue;  // blocked or unreached: no value to interpolate
    const double ox = di ? 1.0 - fx : fx, oy = dj ? 1.0 - fy : fy, oz = dk ? 1.0 - fz : fz;
    double w;
    if (sampling == Sampling::Trilinear) {
      w = (1.0 - ox) * (1.0 - oy) * (1.0 - oz);
    } else {
      // Equation (2): weight inversely proportional to the distance to the node.
      const double d = std::sqrt(ox * ox + oy * oy + oz * oz);
      if (d < kAtNodeCells) return vectors[idx].cast<double>();
      w = 1.0 / d;
    }
    sum += w * vectors[idx].cast<double>();
    weights += w;
  }
  return weights > 0.0 ? Eigen::Vector3d(sum / weights) : Eigen::Vector3d::Zero();
}

VectorField solveField(const ConstraintSet& constraints, const HeadSamples& samples,
                       const FieldOptions& options, ProgressSink* progress) {
  // A precondition, not a user error: validateDocument checked field.sigma.
  HF_ASSERT(options.sigma > 0.0 && options.sigma <= 1.0, "solveField: sigma must be in (0, 1]");
  const Grid& grid = samples.grid();
  const auto n = static_cast<std::size_t>(grid.nodeCount());
  // Work on a copy padded by one blocked node on every side: neighbours need no bounds checks.
  const std::int64_t px = grid.dims[0] + 2, py = grid.dims[1] + 2, pz = grid.dims[2] + 2;
  const std::int64_t pxy = px * py;
  const auto padded = static_cast<std::size_t>(pxy * pz);
  auto pad = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return (i + 1) + px * ((j + 1) + py * (k + 1)); };
  std::vector<std::int32_t> hops(padded, VectorField::kBlocked);
  std::vector<Eigen::Vector3f> vectors(padded, Eigen::Vector3f::Zero());
  for (int k = 0; k < grid.dims[2]; ++k) {
    for (int j = 0; j < grid.dims[1]; ++j) {
      std::int64_t from = grid.index(0, j, k), to = pad(0, j, k);
      for (int i = 0; i < grid.dims[0]; ++i, ++from, ++to) {
        if (!samples.blocked(from)) hops[static_cast<std::size_t>(to)] = VectorField::kUnreached;
      }
    }
  }
  VectorField field;
  field.grid = grid;
  field.constrained.assign(n, 0);
  field.curve.assign(n, -1);
  std::vector<std::int64_t> layer;
  layer.reserve(constraints.nodes.size());
  for (std::size_t c = 0; c < constraints.nodes.size(); ++c) {
    const auto idx = static_cast<std::size_t>(constraints.nodes[c]);
    const auto ijk = grid.ijk(constraints.nodes[c]);
    const std::int64_t p = pad(ijk[0], ijk[1], ijk[2]);
    vectors[static_cast<std::size_t>(p)] = constraints.vectors[c];
    hops[static_cast<std::size_t>(p)] = 0;
    field.constrained[idx] = 1;
    field.curve[idx] = constraints.curves[c];
    layer.push_back(p);
  }
  const std::int64_t offsets[6] = {-1, 1, -px, px, -pxy, pxy};
  const float sigma = static_cast<float>(options.sigma);
  std::vector<std::int64_t> next;
  std::int32_t hop = 0;
  std::size_t done = layer.size();
  while (!layer.empty()) {
    if (progress) {
      if (progress->cancelled()) throw Cancelled();
      progress->progress(static_cast<double>(done) / static_cast<double>(n));
    }
    next.clear();
    const std::int32_t nextHop = hop + 1;
    // Mark layer hop + 1: every unset, unblocked 6-neighbour of layer hop.
    for (const std::int64_t idx : layer) {
      for (const std::int64_t o : offsets) {
        std::int32_t& h = hops[static_cast<std::size_t>(idx + o)];
        if (h == VectorField::kUnreached) {
          h = nextHop;
          next.push_back(idx + o);
        }
      }
    }
    // Equation (1): sigma times the mean of the neighbours set in earlier layers.
    for (const std::int64_t idx : next) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      int count = 0;
      for (const std::int64_t o : offsets) {
        const auto m = static_cast<std::size_t>(idx + o);
        const std::int32_t h = hops[m];
        if (h >= 0 && h <= hop) {
          sum += vectors[m];
          ++count;
        }
      }
      vectors[static_cast<std::size_t>(idx)] = sigma * sum / static_cast<float>(count);
    }
    done += next.size();
    layer.swap(next);
    hop = nextHop;
  }
  field.vectors.resize(n);
  field.hops.resize(n);
  for (int k = 0; k < grid.dims[2]; ++k) {
    for (int j = 0; j < grid.dims[1]; ++j) {
      auto to = static_cast<std::size_t>(grid.index(0, j, k));
      auto from = static_cast<std::size_t>(pad(0, j, k));
      for (int i = 0; i < grid.dims[0]; ++i, ++from, ++to) {
        field.vectors[to] = vectors[from];
        field.hops[to] = hops[from];
      }
    }
  }
  return field;
}

}  // namespace hf

namespace hf {

FieldProbe probeField(const VectorField& field, const Eigen::Vector3d& p, Sampling sampling) {
  FieldProbe probe;
  probe.position = p;
  const Grid& grid = field.grid;
  probe.insideGrid = grid.contains(p);
  if (!probe.insideGrid) return probe;
  probe.vector = field.sample(p, sampling);
  probe.magnitude = probe.vector.norm();
  const Eigen::Vector3d q = (p - grid.origin) / grid.cell;
  const int i = std::clamp(static_cast<int>(std::lround(q.x())), 0, grid.dims[0] - 1);
  const int j = std::clamp(static_cast<int>(std::lround(q.y())), 0, grid.dims[1] - 1);
  const int k = std::clamp(static_cast<int>(std::lround(q.z())), 0, grid.dims[2] - 1);
  probe.node = grid.index(i, j, k);
  const auto idx = static_cast<std::size_t>(probe.node);
  probe.nodePosition = grid.position(i, j, k);
  probe.nodeVector = field.vectors[idx].cast<double>();
  probe.constrained = field.constrained[idx] != 0;
  probe.curve = field.curve[idx];
  probe.hops = field.hops[idx];
  return probe;
}

}  // namespace hf
