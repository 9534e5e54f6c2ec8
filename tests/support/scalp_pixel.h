// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>

#include "hf/constraints/curve_geometry.h"
#include "hf/geometry/head_model.h"

namespace hf::test {

/// \brief The pixel of `camera`, on a lattice of `step` pixels, whose eye ray meets the scalp
/// nearest the projection of `target` (head space); nullopt when no ray meets it. For driving
/// sketch tools with mouse events.
inline std::optional<Eigen::Vector2i> scalpPixelNear(const HeadModel& head, const Camera& camera,
                                                     const Eigen::Vector3d& target, int step = 6) {
  const Eigen::Vector2d aim = projectToPixel(camera, target);
  std::optional<Eigen::Vector2i> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int y = 8; y < camera.height - 8; y += step) {
    for (int x = 8; x < camera.width - 8; x += step) {
      const auto [origin, direction] = pixelRay(camera, Eigen::Vector2d(x, y));
      if (!head.scalpRayHit(origin, direction)) continue;
      const double d = (Eigen::Vector2d(x, y) - aim).norm();
      if (d < bestDistance) {
        bestDistance = d;
        best = Eigen::Vector2i(x, y);
      }
    }
  }
  return best;
}

}  // namespace hf::test
