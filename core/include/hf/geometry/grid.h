// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "hf/geometry/mesh.h"

namespace hf {

/// \brief A uniform 3D grid of nodes: node (i, j, k) sits at origin + cell * (i, j, k).
///
/// Nodes are stored x fastest: index = i + nx * (j + ny * k).
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2 (the uniform grid).
struct Grid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< position of node (0, 0, 0), metres
  double cell = 0.01;                                ///< node spacing, metres
  std::array<int, 3> dims{0, 0, 0};                  ///< node counts along x, y, z

  /// \brief The grid whose nodes cover `box` grown by `padding` on every side, spacing `cell`.
  /// \throws InvalidInput when cell <= 0, padding < 0, box empty, or the grid exceeds
  ///   `maxNodes` nodes.
  static Grid covering(const Box3& box, double cell, double padding,
                       std::int64_t maxNodes = 64LL * 1024 * 1024);

  std::int64_t nodeCount() const noexcept {
    return static_cast<std::int64_t>(dims[0]) * dims[1] * dims[2];
  }
  std::int64_t index(int i, int j, int k) const noexcept {
    return i + static_cast<std::int64_t>(dims[0]) * (j + static_cast<std::int64_t>(dims[1]) * k);
  }
  std::array<int, 3> ijk(std::int64_t index) const noexcept {
    const auto nx = static_cast<std::int64_t>(dims[0]);
    const auto ny = static_cast<std::int64_t>(dims[1]);
    return {static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
            static_cast<int>(index / (nx * ny))};
  }
  Eigen::Vector3d position(int i, int j, int k) const noexcept {
    return origin + cell * Eigen::Vector3d(i, j, k);
  }
  Eigen::Vector3d position(std::int64_t index) const noexcept {
    const auto c = ijk(index);
    return position(c[0], c[1], c[2]);
  }
  /// \brief Corner of the grid's box opposite to `origin`.
  Eigen::Vector3d extent() const noexcept {
    return origin + cell * Eigen::Vector3d(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  }
  /// \brief Whether `p` lies in the closed box spanned by the nodes.
  bool contains(const Eigen::Vector3d& p) const noexcept;

  /// \brief The cell holding `p`: its lowest corner node and p's fractional position in it.
  struct CellLocation {
    std::array<int, 3> corner{0, 0, 0};
    Eigen::Vector3d fraction = Eigen::Vector3d::Zero();  ///< each in [0, 1]
  };
  /// \brief The cell whose eight corner nodes surround `p`, or nullopt outside the grid. Points
  /// on the far faces belong to the last cell.
  std::optional<CellLocation> locate(const Eigen::Vector3d& p) const noexcept;

  bool operator==(const Grid& other) const {
    return origin == other.origin && cell == other.cell && dims == other.dims;
  }
};

}  // namespace hf
