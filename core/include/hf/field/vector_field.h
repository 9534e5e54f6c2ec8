// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "hf/constraints/constraint_set.h"
#include "hf/document/hairstyle_document.h"
#include "hf/progress.h"

namespace hf {

// === Result

/// \brief The discrete vector field of §1.2 on a uniform grid, with its provenance per node.
struct VectorField {
  static constexpr std::int32_t kUnreached = -1;  ///< hops of nodes no constraint reaches
  static constexpr std::int32_t kBlocked = -2;    ///< hops of nodes inside the head

  Grid grid;
  std::vector<Eigen::Vector3f> vectors;   ///< V_i per node (zero where blocked or unreached)
  std::vector<std::uint8_t> constrained;  ///< 1 where a curve set the node
  std::vector<std::int32_t> hops;         ///< layer of equation (1) that set the node; 0: constrained
  std::vector<std::int32_t> curve;        ///< the constraining curve, -1 for filled nodes

  /// \brief v(p) by equation (2) (inverse-distance weights over the 8 surrounding nodes) or
  /// trilinear weights. Blocked and unreached nodes are left out and the weights renormalised;
  /// returns zero outside the grid or when all 8 nodes are left out.
  /// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2, equation (2).
  Eigen::Vector3d sample(const Eigen::Vector3d& p, Sampling sampling) const;

  /// \brief One v(p) of equation (2) with the nodes it read and their weights.
  struct WeightedSample {
    Eigen::Vector3d vector = Eigen::Vector3d::Zero();  ///< v(p), as sample() returns it
    int count = 0;                                     ///< nodes used (0 to 8)
    std::array<std::int64_t, 8> node{};                ///< grid index of each
    std::array<double, 8> weight{};  ///< normalised weight of each; they sum to 1 when count > 0
  };
  /// \brief sample(p, sampling), the same vector bit for bit, with the surrounding nodes it
  /// used (blocked and unreached ones are left out) and their normalised weights: v(p) is the
  /// sum of weight * V over them. A point within 1e-9 cells of a node takes that node's vector
  /// alone (weight 1). `count` is 0 when v(p) is zero for want of nodes (outside the grid, or
  /// all 8 left out).
  /// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2, equation (2).
  WeightedSample sampleWithWeights(const Eigen::Vector3d& p, Sampling sampling) const;
};

// === Fill

struct FieldOptions {
  double sigma = params::kFieldSigma.defaultValue;  ///< σ of equation (1), in (0, 1]
};

/// \brief Fills the field from its constraints by equation (1), layer by layer.
///
/// Layer 0 is the constrained nodes. Layer k + 1 is every node not yet set, not inside the
/// head, and face-adjacent (6-neighbourhood) to a node of layer k; each gets σ times the mean
/// of its 6-neighbours set in layers 0..k. A layer reads only earlier layers, so the result does
/// not depend on visiting order. `hops` is the layer index (the 6-connected hop distance from
/// the nearest constraint through space outside the head).
/// \pre `options.sigma` in (0, 1] (validateDocument checks field.sigma; HF_ASSERT).
/// \throws hf::Cancelled when `progress` was cancelled (checked once per layer).
/// \complexity O(nodes).
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2, equation (1).
VectorField solveField(const ConstraintSet& constraints, const HeadSamples& samples,
                       const FieldOptions& options, ProgressSink* progress = nullptr);

}  // namespace hf

namespace hf {

// === Inspection

/// \brief What the field holds at a point, for the probe tool.
struct FieldProbe {
  bool insideGrid = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the probed point, metres
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();    ///< v(p), sampled as requested
  double magnitude = 0.0;                              ///< |v(p)|
  std::int64_t node = -1;                              ///< the grid node nearest p
  Eigen::Vector3d nodePosition = Eigen::Vector3d::Zero();
  Eigen::Vector3d nodeVector = Eigen::Vector3d::Zero();  ///< V at that node
  bool constrained = false;                            ///< whether a curve set that node
  std::int32_t curve = -1;                             ///< the curve that set it, or -1
  std::int32_t hops = VectorField::kUnreached;         ///< its layer of equation (1)
};

/// \brief Samples `field` at `p` and reports the nearest node's provenance.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2, equation (2).
FieldProbe probeField(const VectorField& field, const Eigen::Vector3d& p, Sampling sampling);

}  // namespace hf
