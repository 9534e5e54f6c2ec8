// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hf/geometry/grid.h"
#include "hf/geometry/head_model.h"

namespace hf {

/// \brief Signed distance and nearest normal at a point, from the precomputed samples.
struct SurfaceSample {
  double signedDistance = 0.0;  ///< to the head, metres, negative inside
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  ///< outward normal of the nearest point
};

/// \brief Per-node samples of the head on a field grid, computed once per head and grid.
///
/// This is the paper's future work (§4: "preprocess the scalp model"): collision during growth
/// reads these samples by trilinear interpolation instead of querying the AABB tree. Outside the
/// grid, `sample()` falls back to the exact tree query.
class HeadSamples {
 public:
  /// \brief Samples `head` at every node of `grid` (TBB-parallel).
  /// \complexity one closest-point query per node on the head and on the scalp trees.
  HeadSamples(std::shared_ptr<const HeadModel> head, const Grid& grid);

  const Grid& grid() const noexcept { return grid_; }
  const HeadModel& head() const noexcept { return *head_; }
  const std::shared_ptr<const HeadModel>& headPtr() const noexcept { return head_; }

  /// \brief Signed distance to the head at node `index` (metres, negative inside).
  float headDistance(std::int64_t index) const { return headDistance_[static_cast<std::size_t>(index)]; }
  /// \brief Whether node `index` lies inside the head.
  bool blocked(std::int64_t index) const { return headDistance_[static_cast<std::size_t>(index)] < 0.0f; }
  /// \brief Unsigned distance from node `index` to the scalp, metres.
  float scalpDistance(std::int64_t index) const { return scalpDistance_[static_cast<std::size_t>(index)]; }
  /// \brief Outward scalp normal at the scalp point nearest node `index`.
  const Eigen::Vector3f& scalpNormal(std::int64_t index) const { return scalpNormal_[static_cast<std::size_t>(index)]; }
  /// \brief Nearest scalp point to node `index`.
  const Eigen::Vector3f& scalpPoint(std::int64_t index) const { return scalpPoint_[static_cast<std::size_t>(index)]; }

  /// \brief Head signed distance and normal at `p`: trilinear in the grid, exact outside it.
  SurfaceSample sample(const Eigen::Vector3d& p) const;

  /// \brief Head signed distance alone at `p` (trilinear; exact outside the grid).
  double distance(const Eigen::Vector3d& p) const;

  /// \brief Exact signed distance and outward direction at `p`, from the nearest faces of the
  /// eight surrounding nodes (no tree traversal); exact tree query outside the grid.
  SurfaceSample sampleNearSurface(const Eigen::Vector3d& p) const;

  /// \brief Moves `p` out of the head so its signed distance is at least `clearance`, along the
  /// outward direction; returns `p` unchanged when already clear. Points within a band of the
  /// surface are judged by `sampleNearSurface`, so the result is outside the head.
  Eigen::Vector3d pushOut(const Eigen::Vector3d& p, double clearance) const;

 private:
  std::shared_ptr<const HeadModel> head_;
  Grid grid_;
  std::vector<float> headDistance_;
  std::vector<Eigen::Vector3f> headNormal_;
  std::vector<std::int32_t> headFace_;
  std::vector<std::array<std::int32_t, 3>> faceNeighbours_;
  std::vector<float> scalpDistance_;
  std::vector<Eigen::Vector3f> scalpNormal_;
  std::vector<Eigen::Vector3f> scalpPoint_;
};

}  // namespace hf
