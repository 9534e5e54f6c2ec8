// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curl_owner.h"

#include <array>
#include <cmath>

namespace hf {
namespace {

/// Per grid node, the curve whose constrained node is nearest in hops (at most `reach`), or -1:
/// a breadth-first spread from the constrained nodes through the nodes the field reached, in
/// layers, so a node takes the curve of the first layer that touches it (where two curves reach
/// it in the same layer, the one met first in node order: the result does not depend on threads).
std::vector<std::int32_t> nearestCurve(const VectorField& field, int reach) {
  const Grid& g = field.grid;
  const auto n = static_cast<std::size_t>(g.nodeCount());
  std::vector<std::int32_t> label(n, -1);
  std::vector<std::int64_t> layer;
  for (std::size_t i = 0; i < n && i < field.constrained.size(); ++i) {
    if (field.constrained[i] && field.curve[i] >= 0) {
      label[i] = field.curve[i];
      layer.push_back(static_cast<std::int64_t>(i));
    }
  }
  std::vector<std::int64_t> next;
  for (int hop = 0; hop < reach && !layer.empty(); ++hop) {
    next.clear();
    for (const std::int64_t node : layer) {
      const auto c = g.ijk(node);
      const std::array<std::array<int, 3>, 6> around{{{c[0] - 1, c[1], c[2]}, {c[0] + 1, c[1], c[2]},
                                                      {c[0], c[1] - 1, c[2]}, {c[0], c[1] + 1, c[2]},
                                                      {c[0], c[1], c[2] - 1}, {c[0], c[1], c[2] + 1}}};
      for (const auto& q : around) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= g.dims[0] || q[1] >= g.dims[1] || q[2] >= g.dims[2]) continue;
        const auto m = static_cast<std::size_t>(g.index(q[0], q[1], q[2]));
        if (field.hops[m] < 0) continue;  // inside the head, or never reached
        std::int32_t& to = label[m];
        if (to == -1) {
          to = label[static_cast<std::size_t>(node)];
          next.push_back(static_cast<std::int64_t>(m));
        }
      }
    }
    layer.swap(next);
  }
  return label;
}

/// The grid node nearest `p`, or -1 outside the grid.
std::int64_t nearestNode(const Grid& g, const Eigen::Vector3d& p) {
  const Eigen::Vector3d u = (p - g.origin) / g.cell;
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double r = std::round(u[a]);
    if (!(r >= 0.0) || r > g.dims[static_cast<std::size_t>(a)] - 1) return -1;
    c[static_cast<std::size_t>(a)] = static_cast<int>(r);
  }
  return g.index(c[0], c[1], c[2]);
}

}  // namespace

std::vector<std::int32_t> curlOwners(const VectorField& field, const std::vector<CurveGeometry>& curves,
                                     const StrandSet& masters, const CurlOwnerOptions& options) {
  std::vector<std::int32_t> owner(masters.strandCount(), -1);
  bool anyCurl = false;
  for (const auto& c : curves) anyCurl = anyCurl || c.type == CurveType::Curl;
  if (!anyCurl || field.hops.empty()) return owner;
  const std::vector<std::int32_t> label = nearestCurve(field, options.reachCells);
  std::vector<double> along(curves.size());
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    const Eigen::Vector3d* p = masters.begin(w);
    const std::size_t count = masters.size(w);
    std::fill(along.begin(), along.end(), 0.0);
    double length = 0.0;
    for (std::size_t k = 1; k < count; ++k) {
      const double segment = (p[k] - p[k - 1]).norm();
      length += segment;
      const std::int64_t node = nearestNode(field.grid, 0.5 * (p[k] + p[k - 1]));
      if (node < 0) continue;
      const std::int32_t c = label[static_cast<std::size_t>(node)];
      if (c >= 0 && static_cast<std::size_t>(c) < curves.size()) along[static_cast<std::size_t>(c)] += segment;
    }
    if (!(length > 0.0)) continue;
    std::int32_t best = -1;
    for (std::size_t c = 0; c < curves.size(); ++c) {
      if (curves[c].type != CurveType::Curl || !(along[c] > options.share * length)) continue;
      if (best < 0 || along[c] > along[static_cast<std::size_t>(best)]) best = static_cast<std::int32_t>(c);
    }
    owner[w] = best;
  }
  return owner;
}

}  // namespace hf
