// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hf {

// === Plain geometry values

/// \brief An axis-aligned box in head space (metres).
struct Box3 {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);

  bool empty() const { return (max.array() < min.array()).any(); }
  void extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Eigen::Vector3d size() const { return max - min; }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

/// \brief An indexed triangle mesh in head space: +Y up, face toward +Z, metres.
///
/// `groups` names each face's group (OBJ `g`/`o`), by index into `groupNames`; meshes from
/// formats without groups have one group named "default".
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::int32_t, 3>> faces;
  std::vector<std::int32_t> groups;        ///< one per face, index into groupNames
  std::vector<std::string> groupNames;     ///< at least one entry when faces exist

  std::size_t vertexCount() const noexcept { return vertices.size(); }
  std::size_t faceCount() const noexcept { return faces.size(); }

  /// \brief Index of the group called `name`, or -1.
  int groupIndex(const std::string& name) const;
  /// \brief Bounding box of all vertices.
  Box3 bounds() const;
  /// \brief Bounding box of the vertices of the faces in `faceIds`.
  Box3 bounds(const std::vector<std::int32_t>& faceIds) const;
  /// \brief Area of face `f` (m^2).
  double faceArea(std::size_t f) const;
  /// \brief Unit normal of face `f` by the right-hand rule (zero for degenerate faces).
  Eigen::Vector3d faceNormal(std::size_t f) const;
  /// \brief Signed volume (m^3); negative when faces are wound inward.
  double signedVolume() const;
};

/// \brief Appends `other`'s faces to `mesh` as one more group called `groupName`.
void appendMesh(TriangleMesh& mesh, const TriangleMesh& other, const std::string& groupName);

}  // namespace hf
