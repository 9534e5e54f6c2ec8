// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/builders.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <utility>

#include "hf/constraints/curve_geometry.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/mesh_io.h"

namespace hf::test {

TriangleMesh sphereMesh(double radius, const Eigen::Vector3d& centre, int level) {
  TriangleMesh mesh;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::int32_t, 3>> f = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<std::int32_t, 3>> next;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]);
      const int b = midpoint(tri[1], tri[2]);
      const int c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  for (auto& p : v) mesh.vertices.push_back(centre + radius * p);
  mesh.faces = f;
  mesh.groupNames = {"default"};
  mesh.groups.assign(mesh.faces.size(), 0);
  return mesh;
}

std::shared_ptr<const HeadModel> sphereHead(int level) {
  TriangleMesh mesh = sphereMesh(0.1, Eigen::Vector3d(0.0, 0.2, 0.0), level);
  std::vector<std::int32_t> scalp;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto v : mesh.faces[f]) c += mesh.vertices[static_cast<std::size_t>(v)] / 3.0;
    if (c.y() > 0.22) scalp.push_back(static_cast<std::int32_t>(f));
  }
  return std::make_shared<const HeadModel>(std::move(mesh), std::move(scalp));
}

std::shared_ptr<const HeadModel> mannequinHeadModel() {
  static std::once_flag once;
  static std::shared_ptr<const HeadModel> head;
  std::call_once(once, [] {
    head = std::make_shared<const HeadModel>(HeadModel::withScalpGroupOrRule(mannequinHead()));
  });
  return head;
}

std::filesystem::path sharedHeadsDir() { return std::filesystem::path(HF_SHARED_HEADS_DIR); }

std::string sharedHeadsMissing() {
  for (const char* name : {"lps_head.obj", "ponytail_head.obj"}) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(sharedHead(name), ec)) {
      return "shared real heads not found (" + sharedHead(name).string() +
             "): they live beside the repository, not in it; set HF_SHARED_HEADS_DIR to their folder";
    }
  }
  return {};
}

std::filesystem::path sharedHead(const std::string& name) { return sharedHeadsDir() / name; }

std::shared_ptr<const HeadModel> sharedHeadModel(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const HeadModel>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[name];
  if (!slot) {
    auto mesh = readMesh(sharedHead(name));
    slot = std::make_shared<const HeadModel>(HeadModel::withScalpGroupOrRule(std::move(mesh.value())));
  }
  return slot;
}

std::filesystem::path dataPath(const std::string& relative) {
  return std::filesystem::path(HF_TEST_DATA_DIR) / relative;
}

}  // namespace hf::test

namespace hf::test {

ConstraintSet slabConstraints(const HeadSamples& samples, const std::vector<SlabConstraint>& slabs) {
  ConstraintSet set;
  set.grid = samples.grid();
  for (std::int64_t i = 0; i < set.grid.nodeCount(); ++i) {
    if (samples.blocked(i)) continue;
    for (const SlabConstraint& slab : slabs) {
      if (set.grid.ijk(i)[0] != slab.planeX) continue;
      set.nodes.push_back(i);
      set.vectors.push_back(slab.vector);
      set.curves.push_back(slab.curve);
      break;
    }
  }
  for (const SlabConstraint& slab : slabs) {
    const auto c = static_cast<std::size_t>(slab.curve);
    if (set.reached.size() <= c) set.reached.resize(c + 1, 0);
    set.reached[c] = 1;
  }
  return set;
}

VectorField uniformField(const HeadSamples& samples, const Eigen::Vector3f& vector) {
  ConstraintSet set;
  set.grid = samples.grid();
  for (std::int64_t i = 0; i < set.grid.nodeCount(); ++i) {
    if (samples.blocked(i)) continue;
    set.nodes.push_back(i);
    set.vectors.push_back(vector);
    set.curves.push_back(0);
  }
  return solveField(set, samples, FieldOptions{1.0});
}

HairCurve fallingCurve(const HeadModel& head, double azimuthDeg, double elevationDeg, double drop) {
  const double az = azimuthDeg * std::numbers::pi / 180.0,
               el = elevationDeg * std::numbers::pi / 180.0;
  const Eigen::Vector3d horizontal(std::sin(az), 0.0, -std::cos(az));
  const Eigen::Vector3d dir = std::cos(el) * horizontal + std::sin(el) * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d c = head.scalpCentroid() - 0.03 * Eigen::Vector3d::UnitY();
  const ClosestPoint root = head.closestScalpPoint(c + 0.3 * dir);
  HairCurve curve;
  curve.type = CurveType::Straight;
  const Eigen::Vector3d r = root.point + 0.002 * root.normal;
  curve.points = {r, r + 0.015 * root.normal + 0.02 * horizontal,
                  r + 0.03 * root.normal + 0.04 * horizontal - 0.3 * drop * Eigen::Vector3d::UnitY(),
                  r + 0.035 * root.normal + 0.05 * horizontal - drop * Eigen::Vector3d::UnitY()};
  curve.points.front() = root.point;
  return curve;
}

HairCurve backPonytail(const HeadModel& head) {
  HairCurve pony;
  pony.type = CurveType::Ponytail;
  const Eigen::Vector3d back = head.scalpCentroid() + Eigen::Vector3d(0.0, 0.0, -0.2);
  const ClosestPoint c = head.closestScalpPoint(back);
  const Eigen::Vector3d t1 = c.normal.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d t2 = c.normal.cross(t1);
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 16.0;
    pony.circle.push_back(head.closestScalpPoint(c.point + 0.015 * (std::cos(a) * t1 + std::sin(a) * t2)).point);
  }
  pony.points = {c.point, c.point + 0.04 * c.normal - 0.03 * Eigen::Vector3d::UnitY(),
                 c.point + 0.05 * c.normal - 0.15 * Eigen::Vector3d::UnitY()};
  return pony;
}

Camera sideCamera() {
  Camera c;
  c.position = Eigen::Vector3d(1.0, 0.2, 0.0);
  c.focalPoint = Eigen::Vector3d(0.0, 0.2, 0.0);
  c.viewUp = Eigen::Vector3d::UnitY();
  return c;
}

HairCurve wavyCurve(const HairCurve& base, double amplitude, double period) {
  const auto line = resampleCurve(base.points, 0.001, 2);
  Eigen::Vector3d horizontal = base.points.back() - base.points.front();
  horizontal.y() = 0.0;
  const Eigen::Vector3d normal = horizontal.normalized().cross(Eigen::Vector3d::UnitY());
  HairCurve wavy;
  wavy.type = CurveType::Curl;
  double arc = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i > 0) arc += (line[i] - line[i - 1]).norm();
    const Eigen::Vector3d t = (i + 1 < line.size() ? line[i + 1] - line[i] : line[i] - line[i - 1]).normalized();
    wavy.points.push_back(line[i] + amplitude * std::sin(2.0 * std::numbers::pi * arc / period) *
                                        t.cross(normal).normalized());
  }
  return wavy;
}

HairstyleDocument documentWith(std::vector<HairCurve> curves, int wisps, int strands) {
  HairstyleDocument doc;
  doc.curves = std::move(curves);
  doc.wisps.count = wisps;
  doc.wisps.strands = strands;
  return doc;
}

}  // namespace hf::test
