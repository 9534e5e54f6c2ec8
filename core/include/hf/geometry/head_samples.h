// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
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
  /// \complexity one closest-point query per node on the head and on the scalp trees, and a
  /// face list per cell near the surface (about 45 faces per cell next to it).
  /// \throws InvalidInput when `head` is null, or as `SpatialIndex::closestPoint`.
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

  /// \brief Exact signed distance and outward direction at `p`: the nearest of the faces listed
  /// for p's cell (every face within half a cell of it) when that one is within half a cell, the
  /// tree otherwise and outside the grid.
  SurfaceSample sampleNearSurface(const Eigen::Vector3d& p) const;

  /// \brief A lower bound on the distance from `p` to the head, positive only when `p` is
  /// outside: the best of the corners of p's cell, each at least its sampled distance d_c from
  /// every face, so p is at least d_c - |p - c| from them (distance is 1-Lipschitz) and on c's
  /// side. Zero or less says nothing; it is never above the truth. Exact tree query outside
  /// the grid.
  double clearanceBound(const Eigen::Vector3d& p) const;

  /// \brief Moves `p` out of the head so its signed distance is at least `clearance`, along the
  /// outward direction; returns `p` unchanged when already clear. A point is left alone only
  /// when a corner of its cell proves it clear (as in `clearanceBound`); every other point is
  /// judged by the exact
  /// `sampleNearSurface`, so the result is outside the head by the clearance (up to 16 steps;
  /// a point deep in a crease may end nearer, but outside).
  /// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2 (hair-scalp collision).
  Eigen::Vector3d pushOut(const Eigen::Vector3d& p, double clearance) const;

  // === Serialisation (for the on-disk cache of hf/io/samples_cache.h)

  /// \brief Every per-node and per-cell array, as raw little-endian bytes, for `fromBytes` on the
  /// same head and grid. Holds no integrity check of its own: the cache adds one.
  std::string toBytes() const;
  /// \brief The samples of `head` on `grid` from the bytes `toBytes` wrote for them, or nullopt
  /// when `bytes` does not hold arrays of the sizes and index ranges this head and grid need.
  static std::optional<HeadSamples> fromBytes(std::shared_ptr<const HeadModel> head, const Grid& grid,
                                              std::string_view bytes);

 private:
  /// One face's corners and bounding sphere, for the exact search of `sampleNearSurface`.
  struct FaceGeometry {
    Eigen::Vector3d a, b, c, centre;
    double radius = 0.0;
    bool valid = false;  ///< false for a degenerate face (no surface)
  };
  /// One entry of a cell's face list: the face and a bounding sphere that contains it.
  struct CellFace {
    std::int32_t face = -1;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    float radius = 0.0f;
  };
  /// How far (in cells) around each cell its face list reaches.
  static constexpr double kCellPadCells = 0.5;

  HeadSamples(std::shared_ptr<const HeadModel> head, const Grid& grid, bool build);
  void buildFaceGeometry();
  void buildCellFaces();
  double interpolate(const Grid::CellLocation& at) const;
  bool cornersClear(const Grid::CellLocation& at, double clearance) const;
  ClosestPoint nearestInCell(const Eigen::Vector3d& p, const Grid::CellLocation& at) const;

  std::shared_ptr<const HeadModel> head_;
  Grid grid_;
  std::vector<float> headDistance_;
  std::vector<Eigen::Vector3f> headNormal_;
  std::vector<std::int32_t> headFace_;
  std::vector<FaceGeometry> faceGeometry_;  ///< per mesh face
  double cellPad_ = 0.0;                     ///< reach of the cell face lists, metres
  std::vector<std::int32_t> cellFaceOffsets_;  ///< per cell (lowest corner node) into cellFaces_
  std::vector<CellFace> cellFaces_;            ///< faces near each cell, see buildCellFaces()
  std::vector<float> scalpDistance_;
  std::vector<Eigen::Vector3f> scalpNormal_;
  std::vector<Eigen::Vector3f> scalpPoint_;
};

}  // namespace hf
