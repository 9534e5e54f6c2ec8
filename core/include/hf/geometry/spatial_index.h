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
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< nearest point on the surface, metres
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  ///< smooth outward normal there (barycentric blend of vertex normals)
  double distance = 0.0;   ///< |query - point|, metres
  std::int32_t face = -1;  ///< face index in the mesh the index was built from
  /// \brief Whether the query is on the inner side: the angle-weighted pseudonormal of the
  /// nearest feature (face, edge or vertex) points away from the query.
  bool inside = false;
};

/// \brief The first intersection of a ray with a triangle set.
struct RayHit {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double t = 0.0;          ///< distance along the (unit) ray direction, metres
  std::int32_t face = -1;  ///< face index in the mesh the index was built from
};

/// \brief Closest-point, ray and inside queries over a subset of a mesh's faces.
///
/// Backed by a CGAL AABB tree, kept behind a pimpl so this header carries no CGAL. CGAL is
/// compiled in two translation units of core/src/geometry/: spatial_index.cpp (the tree) and
/// polygon_soup.cpp (CGAL's OFF, PLY and STL readers), both mapping CGAL's failures to ours
/// through geometry/cgal_errors.h. Queries are const and thread-safe once constructed.
class SpatialIndex {
 public:
  /// \brief Indexes the faces `faceIds` of `mesh` (all faces when `faceIds` is empty).
  /// Vertex normals and pseudonormals are computed over the indexed faces only.
  /// \throws InvalidInput when no non-degenerate face remains, or CGAL fails to build the tree.
  /// \complexity O(F log F).
  SpatialIndex(const TriangleMesh& mesh, const std::vector<std::int32_t>& faceIds = {});
  ~SpatialIndex();
  SpatialIndex(SpatialIndex&&) noexcept;
  SpatialIndex& operator=(SpatialIndex&&) noexcept;
  SpatialIndex(const SpatialIndex&) = delete;
  SpatialIndex& operator=(const SpatialIndex&) = delete;

  /// \brief Nearest surface point to `p` with its smooth normal and an inside flag.
  /// \throws InvalidInput when `p` is not finite or CGAL's search fails (the message names it).
  ClosestPoint closestPoint(const Eigen::Vector3d& p) const;
  /// \brief As `closestPoint`, starting the tree search from `hint` (a nearby query's answer),
  /// which prunes most of the tree when queries are coherent, as on a grid row.
  /// \throws InvalidInput as `closestPoint(p)`.
  ClosestPoint closestPoint(const Eigen::Vector3d& p, const ClosestPoint& hint) const;
  /// \brief Nearest point to `p` among the mesh faces `faceIds` only (faces not indexed are
  /// skipped), with the same normal and inside rules; `face` is -1 when none applies.
  /// \complexity O(count), no tree traversal.
  ClosestPoint closestPointAmong(const Eigen::Vector3d& p, const std::int32_t* faceIds,
                                 std::size_t count) const;
  /// \brief First hit of the ray origin + t * direction, t > 0 (`direction` need not be unit).
  /// \throws InvalidInput when CGAL's ray query fails (the message names it).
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
