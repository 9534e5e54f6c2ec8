// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/mesh.h"

#include <Eigen/Geometry>

namespace hf {

int TriangleMesh::groupIndex(const std::string& name) const {
  for (std::size_t i = 0; i < groupNames.size(); ++i) {
    if (groupNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Box3 TriangleMesh::bounds() const {
  Box3 box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

Box3 TriangleMesh::bounds(const std::vector<std::int32_t>& faceIds) const {
  Box3 box;
  for (const auto f : faceIds) {
    for (const auto v : faces[static_cast<std::size_t>(f)]) box.extend(vertices[static_cast<std::size_t>(v)]);
  }
  return box;
}

double TriangleMesh::faceArea(std::size_t f) const {
  const auto& t = faces[f];
  const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(t[2])];
  return 0.5 * (b - a).cross(c - a).norm();
}

Eigen::Vector3d TriangleMesh::faceNormal(std::size_t f) const {
  const auto& t = faces[f];
  const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(t[2])];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double TriangleMesh::signedVolume() const {
  double volume = 0.0;
  for (const auto& t : faces) {
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(t[2])];
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

void appendMesh(TriangleMesh& mesh, const TriangleMesh& other, const std::string& groupName) {
  const auto base = static_cast<std::int32_t>(mesh.vertices.size());
  int group = mesh.groupIndex(groupName);
  if (group < 0) {
    group = static_cast<int>(mesh.groupNames.size());
    mesh.groupNames.push_back(groupName);
  }
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.faces) {
    mesh.faces.push_back({t[0] + base, t[1] + base, t[2] + base});
    mesh.groups.push_back(group);
  }
}

}  // namespace hf
