// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that builds CGAL AABB trees (see STYLE.md §1).
#include "hf/geometry/spatial_index.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "geometry/cgal_errors.h"
#include "geometry/triangle_distance.h"
#include "hf/exception.h"

namespace hf {
namespace {

/// Twice a face's area (m^2) at or below which it is degenerate and carries no surface.
constexpr double kMinTwiceFaceArea = 1e-18;
/// Length of a blended vertex normal below which the face normal is used instead.
constexpr double kMinNormalLength = 1e-12;

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Ray = Kernel::Ray_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;

Point toCgal(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d toEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

std::uint64_t edgeKey(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

double angleAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = (b - a).normalized();
  const Eigen::Vector3d v = (c - a).normalized();
  return std::acos(std::clamp(u.dot(v), -1.0, 1.0));
}

}  // namespace

struct SpatialIndex::Impl {
  std::vector<std::int32_t> faceIds;                // local triangle -> mesh face
  std::vector<std::array<std::int32_t, 3>> corners;  // local triangle -> mesh vertex ids
  std::vector<Triangle> triangles;
  std::vector<Eigen::Vector3d> faceNormals;           // per local triangle
  std::unordered_map<std::int32_t, Eigen::Vector3d> vertexNormals;  // angle-weighted
  std::vector<std::array<Eigen::Vector3d, 3>> edgeNormals;  // per local triangle, edge (i, i+1)
  std::vector<std::int32_t> localOf;  // mesh face -> local triangle, -1 when not indexed
  Tree tree;
  double area = 0.0;

  /// Fills normal and inside for the nearest point `q` of `p` on local triangle `local`.
  ClosestPoint describe(const Eigen::Vector3d& p, const Eigen::Vector3d& q, std::size_t local) const;
};

SpatialIndex::SpatialIndex(const TriangleMesh& mesh, const std::vector<std::int32_t>& faceIds)
    : impl_(std::make_unique<Impl>()) {
  detail::installCgalHandlers();
  auto& m = *impl_;
  std::vector<std::int32_t> ids = faceIds;
  if (ids.empty()) {
    ids.resize(mesh.faces.size());
    for (std::size_t f = 0; f < ids.size(); ++f) ids[f] = static_cast<std::int32_t>(f);
  }
  std::unordered_map<std::uint64_t, Eigen::Vector3d> edgeSum;
  m.localOf.assign(mesh.faces.size(), -1);
  for (const auto f : ids) {
    const auto& t = mesh.faces[static_cast<std::size_t>(f)];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double twiceArea = cross.norm();
    if (!(twiceArea > kMinTwiceFaceArea)) continue;  // degenerate faces carry no surface
    const Eigen::Vector3d n = cross / twiceArea;
    m.localOf[static_cast<std::size_t>(f)] = static_cast<std::int32_t>(m.faceIds.size());
    m.faceIds.push_back(f);
    m.corners.push_back(t);
    m.triangles.emplace_back(toCgal(a), toCgal(b), toCgal(c));
    m.faceNormals.push_back(n);
    m.area += 0.5 * twiceArea;
    const double angles[3] = {angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)};
    for (int i = 0; i < 3; ++i) {
      auto [it, inserted] = m.vertexNormals.try_emplace(t[static_cast<std::size_t>(i)], Eigen::Vector3d::Zero());
      it->second += angles[i] * n;
      auto [e, ignored] = edgeSum.try_emplace(edgeKey(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>((i + 1) % 3)]),
                                              Eigen::Vector3d::Zero());
      e->second += n;
    }
  }
  if (m.triangles.empty()) throw InvalidInput("mesh has no non-degenerate triangle to index");
  for (auto& [v, n] : m.vertexNormals) {
    const double len = n.norm();
    n = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitY();
  }
  m.edgeNormals.resize(m.triangles.size());
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    for (std::size_t e = 0; e < 3; ++e) {
      Eigen::Vector3d n = edgeSum.at(edgeKey(m.corners[i][e], m.corners[i][(e + 1) % 3]));
      const double len = n.norm();
      m.edgeNormals[i][e] = len > 0.0 ? Eigen::Vector3d(n / len) : m.faceNormals[i];
    }
  }
  try {
    m.tree.insert(m.triangles.cbegin(), m.triangles.cend());
    m.tree.build();
    m.tree.accelerate_distance_queries();
  } catch (const CGAL::Failure_exception& e) {
    detail::rethrowCgal(e, "building the mesh's search tree");
  }
}

SpatialIndex::~SpatialIndex() = default;
SpatialIndex::SpatialIndex(SpatialIndex&&) noexcept = default;
SpatialIndex& SpatialIndex::operator=(SpatialIndex&&) noexcept = default;

ClosestPoint SpatialIndex::Impl::describe(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                          std::size_t local) const {
  ClosestPoint result;
  result.point = q;
  result.face = faceIds[local];
  result.distance = (p - q).norm();

  // Barycentric coordinates of the nearest point in its triangle.
  const Triangle& tri = triangles[local];
  const Eigen::Vector3d a = toEigen(tri.vertex(0));
  const Eigen::Vector3d b = toEigen(tri.vertex(1));
  const Eigen::Vector3d c = toEigen(tri.vertex(2));
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denom = d00 * d11 - d01 * d01;
  double wb = (d11 * d20 - d01 * d21) / denom;
  double wc = (d00 * d21 - d01 * d20) / denom;
  double wa = 1.0 - wb - wc;
  wa = std::clamp(wa, 0.0, 1.0);
  wb = std::clamp(wb, 0.0, 1.0);
  wc = std::clamp(wc, 0.0, 1.0);
  const auto& t = corners[local];
  const Eigen::Vector3d& na = vertexNormals.at(t[0]);
  const Eigen::Vector3d& nb = vertexNormals.at(t[1]);
  const Eigen::Vector3d& nc = vertexNormals.at(t[2]);
  const Eigen::Vector3d smooth = wa * na + wb * nb + wc * nc;
  const double len = smooth.norm();
  result.normal = len > kMinNormalLength ? Eigen::Vector3d(smooth / len) : faceNormals[local];

  // The pseudonormal of the nearest feature decides the side (Baerentzen and Aanaes 2005).
  constexpr double kFeatureEps = 1e-6;
  Eigen::Vector3d pseudo;
  if (wa > 1.0 - kFeatureEps) {
    pseudo = na;
  } else if (wb > 1.0 - kFeatureEps) {
    pseudo = nb;
  } else if (wc > 1.0 - kFeatureEps) {
    pseudo = nc;
  } else if (wc < kFeatureEps) {
    pseudo = edgeNormals[local][0];  // edge a-b
  } else if (wa < kFeatureEps) {
    pseudo = edgeNormals[local][1];  // edge b-c
  } else if (wb < kFeatureEps) {
    pseudo = edgeNormals[local][2];  // edge c-a
  } else {
    pseudo = faceNormals[local];
  }
  result.inside = (p - q).dot(pseudo) < 0.0;
  return result;
}

ClosestPoint SpatialIndex::closestPoint(const Eigen::Vector3d& p) const {
  const auto& m = *impl_;
  if (!p.allFinite()) throw InvalidInput("closest point query at a non-finite point");
  try {
    const auto [point, primitive] = m.tree.closest_point_and_primitive(toCgal(p));
    return m.describe(p, toEigen(point), static_cast<std::size_t>(primitive - m.triangles.cbegin()));
  } catch (const CGAL::Failure_exception& e) {
    detail::rethrowCgal(e, "closest point query");
  }
}

ClosestPoint SpatialIndex::closestPoint(const Eigen::Vector3d& p, const ClosestPoint& hint) const {
  const auto& m = *impl_;
  const std::int32_t local = hint.face >= 0 && static_cast<std::size_t>(hint.face) < m.localOf.size()
                                 ? m.localOf[static_cast<std::size_t>(hint.face)]
                                 : -1;
  if (local < 0) return closestPoint(p);
  if (!p.allFinite()) throw InvalidInput("closest point query at a non-finite point");
  try {
    const Tree::Point_and_primitive_id start(toCgal(hint.point), m.triangles.cbegin() + local);
    const auto [point, primitive] = m.tree.closest_point_and_primitive(toCgal(p), start);
    return m.describe(p, toEigen(point), static_cast<std::size_t>(primitive - m.triangles.cbegin()));
  } catch (const CGAL::Failure_exception& e) {
    detail::rethrowCgal(e, "closest point query");
  }
}

ClosestPoint SpatialIndex::closestPointAmong(const Eigen::Vector3d& p, const std::int32_t* faceIds,
                                             std::size_t count) const {
  const auto& m = *impl_;
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestLocal = 0;
  Point bestPoint(0.0, 0.0, 0.0);
  bool found = false;
  for (std::size_t i = 0; i < count; ++i) {
    const auto f = static_cast<std::size_t>(faceIds[i]);
    if (faceIds[i] < 0 || f >= m.localOf.size() || m.localOf[f] < 0) continue;
    const auto local = static_cast<std::size_t>(m.localOf[f]);
    const Triangle& t = m.triangles[local];
    const Eigen::Vector3d e = detail::closestOnTriangle(p, toEigen(t.vertex(0)), toEigen(t.vertex(1)), toEigen(t.vertex(2)));
    const Point q = toCgal(e);
    const double d = (e - p).squaredNorm();
    if (d < best) {
      best = d;
      bestLocal = local;
      bestPoint = q;
      found = true;
    }
  }
  if (!found) {
    ClosestPoint none;
    none.distance = std::numeric_limits<double>::infinity();
    return none;
  }
  return m.describe(p, toEigen(bestPoint), bestLocal);
}

std::optional<RayHit> SpatialIndex::rayHit(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction) const {
  const auto& m = *impl_;
  const double len = direction.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !origin.allFinite()) return std::nullopt;
  const Eigen::Vector3d dir = direction / len;
  // Far from the origin a unit step may not change the point: CGAL's ray would be degenerate.
  if (origin + dir == origin) return std::nullopt;
  boost::optional<Tree::Intersection_and_primitive_id<Ray>::Type> hit;
  try {
    const Ray ray(toCgal(origin), toCgal(origin + dir));
    hit = m.tree.first_intersection(ray);
  } catch (const CGAL::Failure_exception& e) {
    detail::rethrowCgal(e, "ray query");
  }
  if (!hit) return std::nullopt;
  const Point* point = boost::get<Point>(&hit->first);
  Eigen::Vector3d where;
  if (point != nullptr) {
    where = toEigen(*point);
  } else {
    const auto* segment = boost::get<Kernel::Segment_3>(&hit->first);
    if (segment == nullptr) return std::nullopt;
    where = toEigen(segment->source());
  }
  RayHit result;
  result.point = where;
  result.t = (where - origin).dot(dir);
  result.face = m.faceIds[static_cast<std::size_t>(hit->second - m.triangles.cbegin())];
  return result;
}

const std::vector<std::int32_t>& SpatialIndex::faces() const noexcept { return impl_->faceIds; }

double SpatialIndex::area() const noexcept { return impl_->area; }

}  // namespace hf
