// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hf {

/// \brief The two offset functions of equation (4): same A and P, different φ and Bias.
///
/// We take φ_x = 0, Bias_x = 0 and φ_y = π/2, Bias_y = -A, so both offsets are zero at the root
/// (the root never moves) and the displaced strand winds around a helix of radius A whose
/// period along the strand is 1/P.
struct CurlParams {
  double amplitude = 0.0;  ///< A, metres
  double frequency = 0.0;  ///< P, cycles per metre of strand
};

/// \brief Offsets each node p of `strand` by Offset_x(t) x + Offset_y(t) y (§2.1.3), t the arc
/// length from the root, in the node's frame: z along the strand (P_i -> P_i+1), UP toward
/// `upTarget` (the scalp centroid), x = UP x z normalised, y = z x x.
/// The frames are those of the input strand.
std::vector<Eigen::Vector3d> curlStrand(const std::vector<Eigen::Vector3d>& strand,
                                        const CurlParams& params, const Eigen::Vector3d& upTarget);

}  // namespace hf
