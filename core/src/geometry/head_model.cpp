// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/head_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hf/exception.h"

namespace hf {
namespace {

void checkMesh(const TriangleMesh& mesh) {
  if (mesh.faces.empty()) throw InvalidInput("the mesh has no faces");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw InvalidInput("vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  const auto count = static_cast<std::int64_t>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for (const auto v : mesh.faces[f]) {
      if (v < 0 || v >= count) {
        throw InvalidInput("face " + std::to_string(f) + " names vertex " + std::to_string(v) +
                           " of " + std::to_string(count));
      }
    }
  }
}

}  // namespace

HeadModel::HeadModel(TriangleMesh mesh, std::vector<std::int32_t> scalpFaces)
    : mesh_(std::move(mesh)), scalpFaces_(std::move(scalpFaces)) {
  checkMesh(mesh_);
  if (mesh_.signedVolume() < 0.0) {
    for (auto& t : mesh_.faces) std::swap(t[1], t[2]);
  }
  std::sort(scalpFaces_.begin(), scalpFaces_.end());
  scalpFaces_.erase(std::unique(scalpFaces_.begin(), scalpFaces_.end()), scalpFaces_.end());
  scalpFaces_.erase(std::remove_if(scalpFaces_.begin(), scalpFaces_.end(),
                                   [&](std::int32_t f) {
                                     return f < 0 || static_cast<std::size_t>(f) >= mesh_.faces.size() ||
                                            !(mesh_.faceArea(static_cast<std::size_t>(f)) > 0.0);
                                   }),
                    scalpFaces_.end());
  if (scalpFaces_.empty()) throw InvalidInput("the head has no scalp faces");
  isScalp_.assign(mesh_.faces.size(), false);
  double area = 0.0;
  for (const auto f : scalpFaces_) {
    isScalp_[static_cast<std::size_t>(f)] = true;
    const auto& t = mesh_.faces[static_cast<std::size_t>(f)];
    const double a = mesh_.faceArea(static_cast<std::size_t>(f));
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto v : t) c += mesh_.vertices[static_cast<std::size_t>(v)] / 3.0;
    scalpCentroid_ += a * c;
    area += a;
  }
  scalpCentroid_ /= area;
  scalpBounds_ = mesh_.bounds(scalpFaces_);
  head_ = std::make_unique<SpatialIndex>(mesh_);
  scalp_ = std::make_unique<SpatialIndex>(mesh_, scalpFaces_);
}

HeadModel HeadModel::withScalpGroupOrRule(TriangleMesh mesh, const HairlineRule& rule) {
  checkMesh(mesh);
  std::vector<std::int32_t> scalp = scalpFacesOf(mesh, rule);
  if (scalp.empty()) throw InvalidInput("the hairline rule selects no scalp face on this mesh");
  return HeadModel(std::move(mesh), std::move(scalp));
}

double HeadModel::signedDistance(const Eigen::Vector3d& p) const {
  const ClosestPoint c = head_->closestPoint(p);
  return c.inside ? -c.distance : c.distance;
}

std::optional<RayHit> HeadModel::scalpRayHit(const Eigen::Vector3d& origin,
                                             const Eigen::Vector3d& direction) const {
  const auto hit = head_->rayHit(origin, direction);
  if (!hit || !isScalp_[static_cast<std::size_t>(hit->face)]) return std::nullopt;
  return hit;
}

std::vector<std::int32_t> scalpGroupFaces(const TriangleMesh& mesh) {
  std::vector<std::int32_t> scalp;
  const int group = mesh.groupIndex("scalp");
  if (group < 0) return scalp;
  for (std::size_t f = 0; f < mesh.faces.size() && f < mesh.groups.size(); ++f) {
    if (mesh.groups[f] == group) scalp.push_back(static_cast<std::int32_t>(f));
  }
  return scalp;
}

std::vector<std::int32_t> scalpFacesOf(const TriangleMesh& mesh, const HairlineRule& rule) {
  std::vector<std::int32_t> scalp = scalpGroupFaces(mesh);
  return scalp.empty() ? scalpFacesByRule(mesh, rule) : scalp;
}

std::vector<std::int32_t> scalpFacesByRule(const TriangleMesh& mesh, const HairlineRule& rule) {
  std::vector<std::int32_t> scalp;
  if (mesh.faces.empty()) return scalp;
  const double top = mesh.bounds().max.y();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto v : t) c += mesh.vertices[static_cast<std::size_t>(v)] / 3.0;
    const Eigen::Vector3d n = mesh.faceNormal(f);
    const double depth = top - c.y();
    if (depth > rule.crownDepth) continue;
    if (n.y() < -0.5) continue;
    if (n.z() > rule.faceNormalZ && depth > rule.foreheadDepth) continue;
    scalp.push_back(static_cast<std::int32_t>(f));
  }
  return scalp;
}

}  // namespace hf
