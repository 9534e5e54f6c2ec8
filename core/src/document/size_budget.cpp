// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/size_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace hf {
namespace {

// Bytes per item at the peak, from `/usr/bin/time -v hairflow generate DOC --out x.obj` (maximum
// resident set; .obj and .vtp cost the most, .usda about 0.55 and .hair 0.15 of their extra) on the
// built-in head: K x N x max_nodes of 2000 x 100 x 25 and x 250, 5000 x 100 x 25 and x 100,
// 10000 x 100 x 25, 20000 x 100 x 25 fit 58 MB + 129 B a node + 41 B a strand within 0.6 %;
// K x 1 runs give the regions and masters. Rounded up (docs/document-format.md has the runs).
constexpr double kFixedBytes = 32e6;           // program, head, spatial indices
constexpr double kBytesPerGridNode = 134.0;    // head samples + field (grids of 0.2 to 6.1 M nodes)
// field.method "laplace" on top: the propagated field kept beside the harmonic one, CG's vectors
// of x, y and z in doubles, the multigrid levels (Fig. 10 at 4 mm cells, 2.2 M nodes: 1,029 MB
// against 341 MB propagated, 310 B a node).
constexpr double kBytesPerLaplaceNode = 320.0;
constexpr double kBytesPerRegion = 2000.0;     // scalp sample pool, regions, their grids
constexpr double kBytesPerMasterNode = 180.0;  // grown + curled masters, guides, exported copy, text
constexpr double kBytesPerStrand = 60.0;       // member root, offsets, ids, stop codes, text
constexpr double kBytesPerMemberNode = 130.0;  // member + exported copy (24 B each) + text

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}

}  // namespace

MemoryEstimate estimateMemory(const HairstyleDocument& d, std::int64_t gridNodes) {
  const std::int64_t K = std::max(1, d.wisps.count);
  // As the pipeline grows them: max(1, round(density x N)) roots per wisp, master included.
  const double density = std::isfinite(d.wisps.density) ? std::clamp(d.wisps.density, 0.0, 1.0) : 1.0;
  const std::int64_t perWisp = std::max<std::int64_t>(1, std::llround(density * std::max(1, d.wisps.strands)));
  const std::int64_t maxNodes = std::max(1, d.growth.maxNodes);
  MemoryEstimate e;
  e.strands = K * perWisp;
  e.nodes = e.strands * maxNodes;
  e.fixedBytes = kFixedBytes;
  const double perGridNode =
      kBytesPerGridNode + (d.field.method == FieldMethod::Laplace ? kBytesPerLaplaceNode : 0.0);
  e.gridBytes = perGridNode * static_cast<double>(std::max<std::int64_t>(0, gridNodes));
  e.regionBytes = kBytesPerRegion * static_cast<double>(K) +
                  kBytesPerMasterNode * static_cast<double>(K) * static_cast<double>(maxNodes);
  e.strandBytes = kBytesPerStrand * static_cast<double>(e.strands - K) +
                  kBytesPerMemberNode * static_cast<double>(e.strands - K) * static_cast<double>(maxNodes);
  return e;
}

std::int64_t gridNodesFor(const HairstyleDocument& d, const HeadModel& head) {
  return gridNodesFor(d, head.scalpBounds());
}

std::int64_t gridNodesFor(const HairstyleDocument& d, const Box3& box) {
  const double cell = d.grid.cell, padding = d.grid.padding;
  if (!(cell > 0.0 && std::isfinite(cell) && padding >= 0.0 && std::isfinite(padding)) || box.empty()) return 0;
  // As Grid::covering: ceil(size / cell) + 1 nodes along each axis, at least 2.
  std::int64_t nodes = 1;
  for (int a = 0; a < 3; ++a) {
    const double n = std::ceil((box.size()[a] + 2.0 * padding) / cell) + 1.0;
    if (!(n <= 1e6)) return 0;
    nodes *= std::max<std::int64_t>(2, static_cast<std::int64_t>(n));
  }
  return nodes;
}

Expected<void> checkSizeBudget(const HairstyleDocument& d, std::int64_t gridNodes) {
  const MemoryEstimate e = estimateMemory(d, gridNodes);
  if (e.total() <= kMemoryBudgetBytes) return {};
  const std::string limit = " over the " + gigabytes(kMemoryBudgetBytes) + " limit";
  // Name the factor farthest above its default.
  const HairstyleDocument defaults;
  const double ratios[3] = {static_cast<double>(d.wisps.count) / defaults.wisps.count,
                            static_cast<double>(d.wisps.strands) / defaults.wisps.strands,
                            static_cast<double>(d.growth.maxNodes) / defaults.growth.maxNodes};
  static constexpr const char* kKeys[3] = {"wisps.count", "wisps.strands", "growth.max_nodes"};
  const auto worst = static_cast<std::size_t>(std::max_element(ratios, ratios + 3) - ratios);
  std::string grid;
  if (gridNodes > 0) grid = " and a field grid of " + std::to_string(gridNodes) + " nodes";
  return makeError(ErrorCode::BadParameter,
                   std::string(kKeys[worst]) + ": " + std::to_string(d.wisps.count) + " wisps x " +
                       std::to_string(e.strands / std::max(1, d.wisps.count)) + " strands x " +
                       std::to_string(d.growth.maxNodes) + " nodes" + grid + " need up to about " +
                       gigabytes(e.total()) + "," + limit +
                       " (lower wisps.count, wisps.strands or growth.max_nodes)");
}

Expected<void> checkSizeBudget(const HairstyleDocument& d, const HeadModel& head) {
  return checkSizeBudget(d, head.scalpBounds());
}

Expected<void> checkSizeBudget(const HairstyleDocument& d, const Box3& covered) {
  const std::int64_t nodes = gridNodesFor(d, covered);
  // A grid over its own cap is refused by that check, which names grid.cell.
  return checkSizeBudget(d, nodes <= kMaxGridNodes ? nodes : 0);
}

}  // namespace hf
