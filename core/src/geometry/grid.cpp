// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/grid.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "hf/exception.h"

namespace hf {
namespace {

/// `value` in at most `digits` significant digits, shortest form ("1e+09", "0.392", never
/// "0.000000").
std::string shortText(double value, int digits = 17) {
  char buffer[48];
  const auto result = digits >= 17 ? std::to_chars(buffer, buffer + sizeof(buffer), value)
                                   : std::to_chars(buffer, buffer + sizeof(buffer), value,
                                                   std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

}  // namespace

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
  // Node counts per axis in double, so that a huge box or a tiny cell cannot overflow; the
  // message prints them in the shortest form that reads back ("1e+09", never "0.000000").
  std::array<double, 3> n{};
  for (int a = 0; a < 3; ++a) n[static_cast<std::size_t>(a)] = std::max(2.0, std::ceil(size[a] / cell) + 1.0);
  const double total = n[0] * n[1] * n[2];
  if (!(total <= static_cast<double>(maxNodes))) {
    throw InvalidInput("a grid of " + shortText(n[0]) + "x" + shortText(n[1]) + "x" + shortText(n[2]) +
                       " nodes (" + shortText(size.x(), 3) + " x " + shortText(size.y(), 3) + " x " +
                       shortText(size.z(), 3) + " m at a cell of " + shortText(cell) +
                       " m) exceeds the limit of " + std::to_string(maxNodes) + " nodes");
  }
  for (std::size_t a = 0; a < 3; ++a) grid.dims[a] = static_cast<int>(n[a]);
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
