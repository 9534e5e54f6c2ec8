// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <vector>

#include "hf/expected.h"

namespace hf::detail {

/// \brief Points and polygons as a file stores them: no triangulation, no index checks.
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;             ///< file coordinates, unscaled
  std::vector<std::vector<std::size_t>> polygons;  ///< 0-based indices into `points`
};

/// \brief Reads a PLY (ASCII or binary), OFF or STL (ASCII or binary) file through CGAL's
/// polygon-soup readers; the format is chosen by the extension, in any case. STL facets share
/// points whose coordinates are identical.
/// \returns FileNotFound when `path` names no readable file, BadFormat when the extension is not
///   one of these or the bytes do not parse.
Expected<PolygonSoup> readPolygonSoup(const std::filesystem::path& path);

}  // namespace hf::detail
