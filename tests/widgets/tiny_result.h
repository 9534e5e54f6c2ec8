// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <memory>
#include <vector>
#include <numbers>

#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf::test {

/// \brief A small hand-made pipeline result on `sphereHead()`: `wisps` wisps of one master and
/// `members` members, falling from the upper cap, plus one straight, one ponytail and one curl
/// curve. No pipeline stage runs, so widgets tests do not depend on the core's solvers.
inline PipelineResult tinyResult(int wisps = 12, int members = 8) {
  PipelineResult result;
  result.head = sphereHead(3);
  const Eigen::Vector3d centre(0.0, 0.2, 0.0);
  auto strand = [&](double azimuth, double elevation, double length) {
    const Eigen::Vector3d out(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                              std::cos(elevation) * std::cos(azimuth));
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector3d p = centre + 0.1 * out;
    Eigen::Vector3d direction = out;
    for (int k = 0; k < 30; ++k) {
      points.push_back(p);
      direction = (direction - 0.12 * Eigen::Vector3d::UnitY()).normalized();
      p += length / 29.0 * direction;
    }
    return points;
  };
  StrandSet masters, memberSet;
  for (int w = 0; w < wisps; ++w) {
    const double azimuth = 2.0 * std::numbers::pi * w / wisps;
    masters.add(strand(azimuth, 0.9, 0.2), w, true, StopReason::MaxNodes);
    for (int m = 0; m < members; ++m) {
      const double jitter = 0.04 * (m - members / 2.0) / members;
      memberSet.add(strand(azimuth + jitter, 0.9 + jitter, 0.19), w, false,
                    StopReason::MemberLength);
    }
  }
  result.masters = std::make_shared<const StrandSet>(std::move(masters));
  result.members = std::make_shared<const StrandSet>(std::move(memberSet));

  std::vector<CurveGeometry> curves(3);
  curves[0].type = CurveType::Straight;
  curves[0].points = strand(0.5, 0.5, 0.15);
  curves[1].type = CurveType::Ponytail;
  curves[1].points = strand(std::numbers::pi, 0.6, 0.12);
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 16.0;
    curves[1].circle.push_back(centre + 0.1 * Eigen::Vector3d(0.2 * std::cos(a), 0.95,
                                                              -0.3 + 0.2 * std::sin(a))
                                                  .normalized());
  }
  curves[1].tiePoint = centre + Eigen::Vector3d(0.0, 0.1, -0.05);
  curves[2].type = CurveType::Curl;
  curves[2].points = strand(-1.2, 0.4, 0.15);
  for (std::size_t k = 0; k < curves[2].points.size(); ++k) {
    const double offset = 0.01 * std::sin(0.8 * static_cast<double>(k));
    curves[2].wavy.push_back(curves[2].points[k] + offset * Eigen::Vector3d::UnitX());
  }
  result.curves = std::make_shared<const std::vector<CurveGeometry>>(std::move(curves));
  return result;
}

}  // namespace hf::test
