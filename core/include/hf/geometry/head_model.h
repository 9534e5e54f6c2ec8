// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hf/geometry/mesh.h"
#include "hf/geometry/spatial_index.h"

namespace hf {

// === Options

/// \brief The documented hairline rule, used when a mesh has no `scalp` group and no scalp mesh
/// is given. Heights are measured down from the top of the mesh (its largest y), in metres.
///
/// A face is scalp when its centroid is within `crownDepth` of the top, and, if its normal faces
/// forward (n.z > `faceNormalZ`), also within `foreheadDepth` of the top: the forehead and face
/// stay bare. Faces whose normal points down (n.y < -0.5) are never scalp.
struct HairlineRule {
  double crownDepth = 0.115;
  double foreheadDepth = 0.05;
  double faceNormalZ = 0.55;
};

// === Head model

/// \brief A head mesh with its scalp, and the queries hair growth and sketching need.
///
/// Owns two spatial indices: one over every face (inside/outside, collision) and one over the
/// scalp faces (roots, sketch rays, ponytail constraints). Immutable once built; queries are
/// thread-safe.
///
/// Inside/outside uses the angle-weighted pseudonormal of the nearest feature (Baerentzen and
/// Aanaes 2005). It is exact for closed, consistently oriented meshes. On an open mesh it stays
/// correct wherever the nearest surface point is not on a hole's rim: a point whose nearest
/// feature is a boundary edge or vertex is judged by that feature's one-sided normal, so the
/// space in front of a hole (neck opening, eye sockets) counts as outside.
class HeadModel {
 public:
  /// \brief Builds the model from `mesh` with scalp faces `scalpFaces` (mesh face ids).
  /// Flips every face if the mesh is wound inward (negative signed volume).
  /// \throws InvalidInput when the mesh has no faces, non-finite coordinates, out-of-range
  ///   indices, or no scalp face.
  HeadModel(TriangleMesh mesh, std::vector<std::int32_t> scalpFaces);

  /// \brief Scalp from the mesh's group called `scalp` if present, else from `rule`
  /// (scalpFacesOf).
  /// \throws InvalidInput as the constructor, or when the rule selects no face.
  static HeadModel withScalpGroupOrRule(TriangleMesh mesh, const HairlineRule& rule = {});

  const TriangleMesh& mesh() const noexcept { return mesh_; }
  const std::vector<std::int32_t>& scalpFaces() const noexcept { return scalpFaces_; }
  const SpatialIndex& headIndex() const noexcept { return *head_; }
  const SpatialIndex& scalpIndex() const noexcept { return *scalp_; }
  /// \brief Area-weighted centroid of the scalp (the paper's "centric of the scalp", §2.1.3).
  /// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.3 (the UP vector).
  const Eigen::Vector3d& scalpCentroid() const noexcept { return scalpCentroid_; }
  /// \brief Bounding box of the scalp faces.
  const Box3& scalpBounds() const noexcept { return scalpBounds_; }
  double scalpArea() const noexcept { return scalp_->area(); }

  /// \brief Nearest scalp point with its smooth outward normal.
  ClosestPoint closestScalpPoint(const Eigen::Vector3d& p) const { return scalp_->closestPoint(p); }
  /// \brief Nearest head point; `inside` tells whether `p` is inside the head.
  ClosestPoint closestHeadPoint(const Eigen::Vector3d& p) const { return head_->closestPoint(p); }
  bool inside(const Eigen::Vector3d& p) const { return head_->closestPoint(p).inside; }
  /// \brief Distance to the head surface, negative inside (metres).
  double signedDistance(const Eigen::Vector3d& p) const;
  /// \brief Where a sketch ray first meets the head, if that point is on the scalp.
  /// Returns nullopt when the ray misses the head or first hits skin that is not scalp.
  std::optional<RayHit> scalpRayHit(const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction) const;
  /// \brief First hit of a ray on any face of the head.
  std::optional<RayHit> headRayHit(const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction) const {
    return head_->rayHit(origin, direction);
  }

 private:
  TriangleMesh mesh_;
  std::vector<std::int32_t> scalpFaces_;
  std::vector<bool> isScalp_;
  std::unique_ptr<SpatialIndex> head_;
  std::unique_ptr<SpatialIndex> scalp_;
  Eigen::Vector3d scalpCentroid_ = Eigen::Vector3d::Zero();
  Box3 scalpBounds_;
};

// === Scalp selection

/// \brief Faces of `mesh` the hairline rule selects as scalp.
std::vector<std::int32_t> scalpFacesByRule(const TriangleMesh& mesh, const HairlineRule& rule);

/// \brief Faces of `mesh` in its group named `scalp`, in face order; empty when it has no such
/// group or the group has no face.
std::vector<std::int32_t> scalpGroupFaces(const TriangleMesh& mesh);

/// \brief The scalp of `mesh`: its `scalp` group (scalpGroupFaces) when that has a face, else
/// the faces `rule` selects (scalpFacesByRule); empty when neither selects any.
std::vector<std::int32_t> scalpFacesOf(const TriangleMesh& mesh, const HairlineRule& rule);

}  // namespace hf
