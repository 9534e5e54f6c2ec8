// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curl.h"

#include <Eigen/Geometry>
#include <cmath>

namespace hf {

std::vector<Eigen::Vector3d> curlStrand(const std::vector<Eigen::Vector3d>& strand,
                                        const CurlParams& params, const Eigen::Vector3d& upTarget) {
  constexpr double kTwoPi = 6.28318530717958647692;
  std::vector<Eigen::Vector3d> out = strand;
  if (strand.size() < 2 || !(params.amplitude > 0.0) || !(params.frequency > 0.0)) return out;
  const double A = params.amplitude, P = params.frequency;
  double t = 0.0;  // arc length from the root
  Eigen::Vector3d lastX = Eigen::Vector3d::Zero();
  Eigen::Vector3d lastZ = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i < strand.size(); ++i) {
    t += (strand[i] - strand[i - 1]).norm();
    // Frame at P_i: z from P_i to P_i+1 (the last node reuses the previous segment). A
    // zero-length segment has no direction: it keeps the last one, and before any there is
    // nothing to curl about, so the node stays.
    const Eigen::Vector3d segment =
        i + 1 < strand.size() ? strand[i + 1] - strand[i] : strand[i] - strand[i - 1];
    const double segmentLength = segment.norm();
    if (segmentLength > 0.0 && std::isfinite(segmentLength)) {
      lastZ = segment / segmentLength;
    } else if (lastZ.isZero(0.0)) {
      continue;
    }
    const Eigen::Vector3d z = lastZ;
    Eigen::Vector3d up = upTarget - strand[i];
    Eigen::Vector3d x = up.cross(z);
    if (x.norm() < 1e-9) x = lastX.norm() > 0.0 ? lastX : z.unitOrthogonal();
    x.normalize();
    lastX = x;
    const Eigen::Vector3d y = z.cross(x);
    // Equation (4) twice: phi_x = 0, Bias_x = 0; phi_y = pi/2, Bias_y = -A (zero at the root).
    const double offsetX = A * std::sin(kTwoPi * P * t);
    const double offsetY = A * std::sin(kTwoPi * P * t + 0.5 * kTwoPi / 2.0) - A;
    out[i] = strand[i] + offsetX * x + offsetY * y;
  }
  return out;
}

}  // namespace hf
