// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hf/exception.h"

namespace hf {

Grid Grid::covering(const Box3& box, double cell, double padding, std::int64_t maxNodes) {
  if (!(cell > 0.0) || !std::isfinite(cell)) throw InvalidInput("grid cell must be positive");
  if (!(padding >= 0.0) || !std::isfinite(padding)) {
    throw InvalidInput("grid padding must be zero or positive");
  }
  if (box.empty()) throw InvalidInput("grid box is empty");
  Grid grid;
  grid.cell = cell;
  const Eigen::Vector3d lo = box.min - Eigen::Vector3d::Constant(padding);
  const Eigen::Vector3d size = box.size() + Eigen::Vector3d::Constant(2.0 * padding);
  std::int64_t total = 1;
  for (int a = 0; a < 3; ++a) {
    const double n = std::ceil(size[a] / cell) + 1.0;
    if (n > 1e6) throw InvalidInput("grid too large: cell " + std::to_string(cell) + " m");
    grid.dims[static_cast<std::size_t>(a)] = std::max(2, static_cast<int>(n));
    total *= grid.dims[static_cast<std::size_t>(a)];
  }
  if (total > maxNodes) {
    throw InvalidInput("a grid of " + std::to_string(grid.dims[0]) + "x" + std::to_string(grid.dims[1]) +
                       "x" + std::to_string(grid.dims[2]) + " nodes exceeds the limit of " +
                       std::to_string(maxNodes) + " nodes: use a larger cell");
  }
  // Centre the nodes on the padded box.
  const Eigen::Vector3d span =
      cell * Eigen::Vector3d(grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1);
  grid.origin = lo - 0.5 * (span - size);
  return grid;
}

std::optional<Grid::CellLocation> Grid::locate(const Eigen::Vector3d& p) const noexcept {
  const Eigen::Vector3d q = (p - origin) / cell;
  CellLocation at;
  for (int a = 0; a < 3; ++a) {
    const auto axis = static_cast<std::size_t>(a);
    if (!(q[a] >= 0.0) || q[a] > dims[axis] - 1) return std::nullopt;
    at.corner[axis] = std::min(static_cast<int>(q[a]), dims[axis] - 2);
    at.fraction[a] = q[a] - at.corner[axis];
  }
  return at;
}

bool Grid::contains(const Eigen::Vector3d& p) const noexcept {
  const Eigen::Vector3d hi = extent();
  return (p.array() >= origin.array()).all() && (p.array() <= hi.array()).all();
}

}  // namespace hf
