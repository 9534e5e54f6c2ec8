// SPDX-License-Identifier: GPL-3.0-or-later
// Equation (1) of Wang 2009: the field filled from its constraints, layer by layer.
#include "hf/field/vector_field.h"

#include <algorithm>
#include <cmath>

#include "hf/assert.h"
#include "hf/exception.h"

namespace hf {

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
