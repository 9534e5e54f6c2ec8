// SPDX-License-Identifier: GPL-3.0-or-later
// Equation (2) of Wang 2009: v(p), the field read between its nodes, and the probe.
#include "hf/field/vector_field.h"

#include <algorithm>
#include <cmath>

namespace hf {
namespace {

/// Distance (in cells) from a node below which equation (2) takes that node's vector itself
/// (its weight 1/d would overflow).
constexpr double kAtNodeCells = 1e-9;

/// Equation (2) at p; with kWeights, also the nodes read and their weights in `out` (the
/// arithmetic of v(p) is the same either way, so both give the same vector bit for bit).
template <bool kWeights>
Eigen::Vector3d sampleField(const VectorField& field, const Eigen::Vector3d& p, Sampling sampling,
                            VectorField::WeightedSample* out) {
  const Grid& grid = field.grid;
  const auto at = grid.locate(p);
  if (!at) return Eigen::Vector3d::Zero();
  const auto [i0, j0, k0] = at->corner;
  const double fx = at->fraction.x(), fy = at->fraction.y(), fz = at->fraction.z();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weights = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const auto idx = static_cast<std::size_t>(grid.index(i0 + di, j0 + dj, k0 + dk));
    if (field.hops[idx] < 0) continue;  // blocked or unreached: no value to interpolate
    const double ox = di ? 1.0 - fx : fx, oy = dj ? 1.0 - fy : fy, oz = dk ? 1.0 - fz : fz;
    double w;
    if (sampling == Sampling::Trilinear) {
      w = (1.0 - ox) * (1.0 - oy) * (1.0 - oz);
    } else {
      // Equation (2): weight inversely proportional to the distance to the node.
      const double d = std::sqrt(ox * ox + oy * oy + oz * oz);
      if (d < kAtNodeCells) {
        if constexpr (kWeights) {
          out->count = 1;
          out->node[0] = static_cast<std::int64_t>(idx);
          out->weight[0] = 1.0;
        }
        return field.vectors[idx].cast<double>();
      }
      w = 1.0 / d;
    }
    sum += w * field.vectors[idx].cast<double>();
    weights += w;
    if constexpr (kWeights) {
      out->node[static_cast<std::size_t>(out->count)] = static_cast<std::int64_t>(idx);
      out->weight[static_cast<std::size_t>(out->count)] = w;
      ++out->count;
    }
  }
  if constexpr (kWeights) {
    if (!(weights > 0.0)) out->count = 0;
    for (int n = 0; n < out->count; ++n) out->weight[static_cast<std::size_t>(n)] /= weights;
  }
  return weights > 0.0 ? Eigen::Vector3d(sum / weights) : Eigen::Vector3d::Zero();
}

}  // namespace

Eigen::Vector3d VectorField::sample(const Eigen::Vector3d& p, Sampling sampling) const {
  return sampleField<false>(*this, p, sampling, nullptr);
}

VectorField::WeightedSample VectorField::sampleWithWeights(const Eigen::Vector3d& p, Sampling sampling) const {
  WeightedSample out;
  out.vector = sampleField<true>(*this, p, sampling, &out);
  return out;
}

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
