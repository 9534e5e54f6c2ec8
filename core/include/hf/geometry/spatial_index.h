// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hf/geometry/mesh.h"

namespace hf {

/// \brief The nearest point of a triangle set to a query point.
struct ClosestPoint {
  Eigen::Vector3d point;   ///< nearest point on the surface, metres
  Eigen::Vector3d normal;  ///< smooth outward normal there (barycentric blend of vertex normals)
  double distance = 0.0;   ///< |query - point|, metres
  std::int32_t face = -1;  ///< face index in the mesh the index was built from
  /// \brief Whether the query is on the inner side: the angle-weighted pseudonormal of the
  /// nearest feature (face, edge or vertex) points away from the query.
  bool inside = false;
};

/// \brief The first intersection of a ray with a triangle set.
struct RayHit {
  Eigen::Vector3d point;
  double t = 0.0;          ///< distance along the (unit) ray direction, metres
  std::int32_t face = -1;  ///< face index in the mesh the index was built from
};

/// \brief Closest-point, ray and inside queries over a subset of a mesh's faces.
///
/// Backed by a CGAL AABB tree (kept behind a pimpl so CGAL stays in one translation unit).
/// Queries are const and thread-safe once constructed.
class SpatialIndex {
 public:
  /// \brief Indexes the faces `faceIds` of `mesh` (all faces when `faceIds` is empty).
  /// Vertex normals and pseudonormals are computed over the indexed faces only.
  /// \throws InvalidInput when no non-degenerate face remains.
  /// \complexity O(F log F).
  SpatialIndex(const TriangleMesh& mesh, const std::vector<std::int32_t>& faceIds = {});
  ~SpatialIndex();
  SpatialIndex(SpatialIndex&&) noexcept;
  SpatialIndex& operator=(SpatialIndex&&) noexcept;
  SpatialIndex(const SpatialIndex&) = delete;
  SpatialIndex& operator=(const SpatialIndex&) = delete;

  /// \brief Nearest surface point to `p` with its smooth normal and an inside flag.
  ClosestPoint closestPoint(const Eigen::Vector3d& p) const;
  /// \brief First hit of the ray origin + t * direction, t > 0 (`direction` need not be unit).
  std::optional<RayHit> rayHit(const Eigen::Vector3d& origin,
                               const Eigen::Vector3d& direction) const;
  /// \brief Faces indexed (mesh face ids).
  const std::vector<std::int32_t>& faces() const noexcept;
  /// \brief Total area of the indexed faces, m^2.
  double area() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf
