// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/head_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <type_traits>

#include "geometry/triangle_distance.h"
#include "hf/exception.h"

namespace hf {
namespace {

/// Nodes closer than this many cells to the surface get exact samples.
constexpr double kBandCells = 3.0;
/// Bounds the rounding of node distances stored in single precision (metres).
constexpr double kNodeDistanceError = 1e-7;
/// Most steps of pushOut along the outward direction.
constexpr int kPushIterations = 16;

/// Distance (metres) below which a point is on the surface and its normal is the outward way.
constexpr double kOnSurface = 1e-9;
/// Squared twice-area (m^4) at or below which a face is degenerate and carries no surface.
constexpr double kMinTwiceAreaSquared = 1e-36;
/// Relative growth of a face's bounding radius, and of the cell pad (with an absolute metre
/// more), so that rounding only ever adds faces to a cell.
constexpr double kRadiusSlack = 1e-12;
constexpr double kPadRelativeSlack = 1e-9;
constexpr double kPadAbsoluteSlack = 1e-12;
/// Relative error of a single-precision face centre, covered by growing its radius by this much
/// per metre of |centre| (plus one).
constexpr double kFloatCentreError = 1e-6;
/// Length of an interpolated normal below which +Y is used instead.
constexpr double kMinNormalLength = 1e-12;
/// Extra distance (metres) each pushOut step goes, so a point exactly at the clearance is left.
constexpr double kPushOvershoot = 1e-7;

/// The outward gradient of the signed distance at p (the surface normal when p is on it).
Eigen::Vector3d outwardDirection(const Eigen::Vector3d& p, const ClosestPoint& h) {
  if (!(h.distance > kOnSurface)) return h.normal;
  const Eigen::Vector3d away = (p - h.point) / h.distance;
  return h.inside ? Eigen::Vector3d(-away) : away;
}

/// Nearest face per grid node, for nodes within `band` of some face (-1 elsewhere).
struct NearestFaces {
  std::vector<std::int32_t> face;
  std::vector<float> distance2;
};

NearestFaces scanFaces(const TriangleMesh& mesh, const std::vector<std::int32_t>& subset,
                       const Grid& grid, double band) {
  const auto n = static_cast<std::size_t>(grid.nodeCount());
  NearestFaces out;
  out.face.assign(n, -1);
  out.distance2.assign(n, std::numeric_limits<float>::infinity());
  const std::size_t faceCount = subset.empty() ? mesh.faces.size() : subset.size();
  const double band2 = band * band;
  const int slabs = std::max(1, std::min(grid.dims[2], 16));
  tbb::parallel_for(0, slabs, [&](int slab) {
    const int k0 = grid.dims[2] * slab / slabs, k1 = grid.dims[2] * (slab + 1) / slabs - 1;
    for (std::size_t t = 0; t < faceCount; ++t) {
      const auto f = subset.empty() ? static_cast<std::int32_t>(t) : subset[t];
      const auto& tri = mesh.faces[static_cast<std::size_t>(f)];
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
      const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
      const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
      const Eigen::Vector3d lo = ((a.cwiseMin(b).cwiseMin(c)).array() - band - grid.origin.array()) / grid.cell;
      const Eigen::Vector3d hi = ((a.cwiseMax(b).cwiseMax(c)).array() + band - grid.origin.array()) / grid.cell;
      // Clamped in double first: a face far from the grid must not overflow the int cast.
      const auto node = [](double x, int first, int last) {
        return static_cast<int>(std::clamp(x, first - 1.0, last + 1.0));
      };
      const int ka = std::max(k0, node(std::ceil(lo.z()), k0, k1));
      const int kb = std::min(k1, node(std::floor(hi.z()), k0, k1));
      if (ka > kb) continue;
      const int ja = std::max(0, node(std::ceil(lo.y()), 0, grid.dims[1] - 1));
      const int jb = std::min(grid.dims[1] - 1, node(std::floor(hi.y()), 0, grid.dims[1] - 1));
      const int ia = std::max(0, node(std::ceil(lo.x()), 0, grid.dims[0] - 1));
      const int ib = std::min(grid.dims[0] - 1, node(std::floor(hi.x()), 0, grid.dims[0] - 1));
      if (ja > jb || ia > ib) continue;
      // A degenerate face carries no surface.
      if (!((b - a).cross(c - a).squaredNorm() > kMinTwiceAreaSquared)) continue;
      for (int k = ka; k <= kb; ++k) {
        for (int j = ja; j <= jb; ++j) {
          for (int i = ia; i <= ib; ++i) {
            const Eigen::Vector3d p = grid.position(i, j, k);
            const double d2 = (detail::closestOnTriangle(p, a, b, c) - p).squaredNorm();
            const auto idx = static_cast<std::size_t>(grid.index(i, j, k));
            if (d2 <= band2 && d2 < out.distance2[idx]) {
              out.distance2[idx] = static_cast<float>(d2);
              out.face[idx] = f;
            }
          }
        }
      }
    }
  });
  return out;
}

}  // namespace

HeadSamples::HeadSamples(std::shared_ptr<const HeadModel> head, const Grid& grid)
    : HeadSamples(std::move(head), grid, true) {}

HeadSamples::HeadSamples(std::shared_ptr<const HeadModel> head, const Grid& grid, bool build)
    : head_(std::move(head)), grid_(grid) {
  if (!head_) throw InvalidInput("HeadSamples needs a head");
  buildFaceGeometry();
  if (!build) return;
  const auto n = static_cast<std::size_t>(grid_.nodeCount());
  const HeadModel& model = *head_;
  const double band = kBandCells * grid_.cell;

  // 1. Narrow band: every node within `band` of a face gets its exact nearest face, by
  //    scanning each face's padded bounding box (z-slabs in parallel, so no two tasks write
  //    the same node).
  const NearestFaces headNearest = scanFaces(model.mesh(), {}, grid_, band);
  const NearestFaces scalpNearest = scanFaces(model.mesh(), model.scalpFaces(), grid_, band);

  headDistance_.resize(n);
  headNormal_.resize(n);
  headFace_.resize(n);
  buildCellFaces();
  scalpDistance_.resize(n);
  scalpNormal_.resize(n);
  scalpPoint_.resize(n);

  // 2. Band nodes: sign and smooth normal from the nearest feature's pseudonormal.
  // 3. Other nodes are farther than `band` from the surface, so their side is the side of any
  //    point within `band` of them: a coarse node (every third), queried exactly on demand.
  const int stride = 3;
  auto coarse = [&](int c, int dim) { return std::min(dim - 1, stride * ((c + stride / 2) / stride)); };
  std::vector<std::uint8_t> coarseDone(n, 0);
  std::vector<ClosestPoint> coarseAnswer(n);
  std::mutex coarseMutex;
  tbb::parallel_for(tbb::blocked_range<int>(0, grid_.dims[2]), [&](const auto& range) {
    for (int k = range.begin(); k != range.end(); ++k) {
      for (int j = 0; j < grid_.dims[1]; ++j) {
        for (int i = 0; i < grid_.dims[0]; ++i) {
          const auto idx = static_cast<std::size_t>(grid_.index(i, j, k));
          const Eigen::Vector3d p = grid_.position(i, j, k);
          ClosestPoint h;
          if (headNearest.face[idx] >= 0) {
            h = model.headIndex().closestPointAmong(p, &headNearest.face[idx], 1);
            headDistance_[idx] = static_cast<float>(h.inside ? -h.distance : h.distance);
          } else {
            const auto cidx = static_cast<std::size_t>(grid_.index(coarse(i, grid_.dims[0]), coarse(j, grid_.dims[1]),
                                                                   coarse(k, grid_.dims[2])));
            {
              const std::lock_guard<std::mutex> lock(coarseMutex);
              if (!coarseDone[cidx]) {
                coarseAnswer[cidx] = model.closestHeadPoint(grid_.position(static_cast<std::int64_t>(cidx)));
                coarseDone[cidx] = 1;
              }
              h = coarseAnswer[cidx];
            }
            const double offset = (grid_.position(static_cast<std::int64_t>(cidx)) - p).norm();
            const double far = std::max(band, h.distance - offset);
            headDistance_[idx] = static_cast<float>(h.inside ? -far : far);
          }
          headNormal_[idx] = outwardDirection(p, h).cast<float>();
          headFace_[idx] = h.face;
          if (scalpNearest.face[idx] >= 0) {
            const ClosestPoint s = model.scalpIndex().closestPointAmong(p, &scalpNearest.face[idx], 1);
            scalpDistance_[idx] = static_cast<float>(s.distance);
            scalpNormal_[idx] = s.normal.cast<float>();
            scalpPoint_[idx] = s.point.cast<float>();
          } else {
            scalpDistance_[idx] = std::numeric_limits<float>::infinity();
            scalpNormal_[idx] = Eigen::Vector3f::UnitY();
            scalpPoint_[idx] = p.cast<float>();
          }
        }
      }
    }
  });
}

void HeadSamples::buildFaceGeometry() {
  const TriangleMesh& mesh = head_->mesh();
  faceGeometry_.resize(mesh.faces.size());
  for (std::size_t f = 0; f < faceGeometry_.size(); ++f) {
    const auto& tri = mesh.faces[f];
    FaceGeometry& g = faceGeometry_[f];
    g.a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    g.b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    g.c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    g.centre = (g.a + g.b + g.c) / 3.0;
    g.radius =
        std::max({(g.a - g.centre).norm(), (g.b - g.centre).norm(), (g.c - g.centre).norm()}) *
        (1.0 + kRadiusSlack);
    g.valid = (g.b - g.a).cross(g.c - g.a).squaredNorm() > kMinTwiceAreaSquared;
  }
  cellPad_ = kCellPadCells * grid_.cell;
}

namespace {

// Eigen's fixed-size vectors are plain arrays of scalars (standard layout, no padding here) but
// declare their own copy operations, so they are copied as bytes through void pointers.

/// Appends the raw bytes of `values`.
template <typename T>
void putArray(std::string& out, const std::vector<T>& values) {
  static_assert(std::is_standard_layout_v<T>);
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

/// Reads `count` values from the front of `bytes` into `values`; false when too few bytes.
template <typename T>
bool takeArray(std::string_view& bytes, std::size_t count, std::vector<T>& values) {
  static_assert(std::is_standard_layout_v<T>);
  if (bytes.size() / sizeof(T) < count) return false;
  values.resize(count);
  std::memcpy(static_cast<void*>(values.data()), bytes.data(), count * sizeof(T));
  bytes.remove_prefix(count * sizeof(T));
  return true;
}

}  // namespace

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));

std::string HeadSamples::toBytes() const {
  std::string out;
  const std::uint64_t cellFaceCount = cellFaces_.size();
  out.append(reinterpret_cast<const char*>(&cellFaceCount), sizeof cellFaceCount);
  putArray(out, headDistance_);
  putArray(out, headNormal_);
  putArray(out, headFace_);
  putArray(out, cellFaceOffsets_);
  putArray(out, cellFaces_);
  putArray(out, scalpDistance_);
  putArray(out, scalpNormal_);
  putArray(out, scalpPoint_);
  return out;
}

std::optional<HeadSamples> HeadSamples::fromBytes(std::shared_ptr<const HeadModel> head, const Grid& grid,
                                                  std::string_view bytes) {
  HeadSamples s(std::move(head), grid, false);
  const auto n = static_cast<std::size_t>(grid.nodeCount());
  std::uint64_t cellFaceCount = 0;
  if (bytes.size() < sizeof cellFaceCount) return std::nullopt;
  std::memcpy(&cellFaceCount, bytes.data(), sizeof cellFaceCount);
  bytes.remove_prefix(sizeof cellFaceCount);
  if (cellFaceCount > bytes.size() / sizeof(CellFace)) return std::nullopt;
  const bool read = takeArray(bytes, n, s.headDistance_) && takeArray(bytes, n, s.headNormal_) &&
                    takeArray(bytes, n, s.headFace_) && takeArray(bytes, n + 1, s.cellFaceOffsets_) &&
                    takeArray(bytes, static_cast<std::size_t>(cellFaceCount), s.cellFaces_) &&
                    takeArray(bytes, n, s.scalpDistance_) && takeArray(bytes, n, s.scalpNormal_) &&
                    takeArray(bytes, n, s.scalpPoint_);
  if (!read || !bytes.empty()) return std::nullopt;
  // Indices must stay in range whatever the file held: offsets rise from 0 to the list's end,
  // and every face index names a face of this head.
  const auto faces = static_cast<std::int64_t>(s.faceGeometry_.size());
  if (s.cellFaceOffsets_.front() != 0 || s.cellFaceOffsets_.back() != static_cast<std::int64_t>(cellFaceCount) ||
      !std::is_sorted(s.cellFaceOffsets_.begin(), s.cellFaceOffsets_.end())) {
    return std::nullopt;
  }
  for (const auto f : s.headFace_) {
    if (f < -1 || f >= faces) return std::nullopt;
  }
  for (const auto& e : s.cellFaces_) {
    if (e.face < 0 || e.face >= faces) return std::nullopt;
  }
  return s;
}

void HeadSamples::buildCellFaces() {
  // Every face whose bounding box meets a cell's box grown by cellPad_, per cell (indexed by its
  // lowest corner node), in two passes: count, then fill.
  // Rounding must only add faces.
  const double grow = cellPad_ * (1.0 + kPadRelativeSlack) + kPadAbsoluteSlack;
  const auto cellRange = [&](const FaceGeometry& g, std::array<int, 3>& lo, std::array<int, 3>& hi) {
    const Eigen::Vector3d a = ((g.a.cwiseMin(g.b).cwiseMin(g.c)).array() - grow - grid_.origin.array()) / grid_.cell;
    const Eigen::Vector3d b = ((g.a.cwiseMax(g.b).cwiseMax(g.c)).array() + grow - grid_.origin.array()) / grid_.cell;
    for (int axis = 0; axis < 3; ++axis) {
      const auto u = static_cast<std::size_t>(axis);
      const double last = grid_.dims[u] - 2;
      lo[u] = static_cast<int>(std::clamp(std::floor(a[axis]), 0.0, last));
      hi[u] = static_cast<int>(std::clamp(std::floor(b[axis]), 0.0, last));
      if (b[axis] < 0.0 || a[axis] > last + 1.0) return false;
    }
    return true;
  };
  const auto nodes = static_cast<std::size_t>(grid_.nodeCount());
  cellFaceOffsets_.assign(nodes + 1, 0);
  std::array<int, 3> lo{}, hi{};
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::int32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < nodes; ++c) cellFaceOffsets_[c + 1] += cellFaceOffsets_[c];
      cellFaces_.resize(static_cast<std::size_t>(cellFaceOffsets_[nodes]));
      fill.assign(cellFaceOffsets_.begin(), cellFaceOffsets_.end() - 1);
    }
    for (std::size_t f = 0; f < faceGeometry_.size(); ++f) {
      const FaceGeometry& g = faceGeometry_[f];
      if (!g.valid || !cellRange(g, lo, hi)) continue;
      // Single precision halves the stream; the radius grows to cover the centre's rounding.
      const CellFace entry{
          static_cast<std::int32_t>(f), g.centre.cast<float>(),
          static_cast<float>(g.radius + kFloatCentreError * (1.0 + g.centre.norm()))};
      for (int k = lo[2]; k <= hi[2]; ++k) {
        for (int j = lo[1]; j <= hi[1]; ++j) {
          for (int i = lo[0]; i <= hi[0]; ++i) {
            const auto c = static_cast<std::size_t>(grid_.index(i, j, k));
            if (pass == 0) {
              ++cellFaceOffsets_[c + 1];
            } else {
              cellFaces_[static_cast<std::size_t>(fill[c]++)] = entry;
            }
          }
        }
      }
    }
  }
}

SurfaceSample HeadSamples::sample(const Eigen::Vector3d& p) const {
  const auto at = grid_.locate(p);
  if (!at) {
    const ClosestPoint h = head_->closestHeadPoint(p);
    return {h.inside ? -h.distance : h.distance, outwardDirection(p, h)};
  }
  const auto [i, j, k] = at->corner;
  const double fx = at->fraction.x(), fy = at->fraction.y(), fz = at->fraction.z();
  double d = 0.0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? fx : 1.0 - fx) * (dj ? fy : 1.0 - fy) * (dk ? fz : 1.0 - fz);
    const auto idx = static_cast<std::size_t>(grid_.index(i + di, j + dj, k + dk));
    d += w * headDistance_[idx];
    n += w * headNormal_[idx].cast<double>();
  }
  const double len = n.norm();
  return {d, len > kMinNormalLength ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitY()};
}

double HeadSamples::distance(const Eigen::Vector3d& p) const {
  const auto at = grid_.locate(p);
  if (!at) return head_->signedDistance(p);
  return interpolate(*at);
}

double HeadSamples::interpolate(const Grid::CellLocation& at) const {
  const auto [i, j, k] = at.corner;
  const double fx = at.fraction.x(), fy = at.fraction.y(), fz = at.fraction.z();
  const std::size_t nx = static_cast<std::size_t>(grid_.dims[0]);
  const std::size_t nxy = nx * static_cast<std::size_t>(grid_.dims[1]);
  const float* d = headDistance_.data() + grid_.index(i, j, k);
  const double c00 = d[0] + fx * (d[1] - d[0]);
  const double c10 = d[nx] + fx * (d[nx + 1] - d[nx]);
  const double c01 = d[nxy] + fx * (d[nxy + 1] - d[nxy]);
  const double c11 = d[nxy + nx] + fx * (d[nxy + nx + 1] - d[nxy + nx]);
  const double c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

SurfaceSample HeadSamples::sampleNearSurface(const Eigen::Vector3d& p) const {
  const auto at = grid_.locate(p);
  const ClosestPoint h = at ? nearestInCell(p, *at) : head_->closestHeadPoint(p);
  return {h.inside ? -h.distance : h.distance, outwardDirection(p, h)};
}

ClosestPoint HeadSamples::nearestInCell(const Eigen::Vector3d& p, const Grid::CellLocation& at) const {
  // Every face within cellPad_ of p meets p's cell grown by cellPad_, so is in the cell's list:
  // when the nearest listed face is within cellPad_, it is the nearest face of the whole head.
  // The corners' nearest faces go first so that a bounding-sphere bound skips most of the rest.
  const auto [i, j, k] = at.corner;
  double best = std::numeric_limits<double>::infinity(), bestDistance = best;
  std::int32_t bestFace = -1;
  auto test = [&](std::int32_t f) {
    const FaceGeometry& g = faceGeometry_[static_cast<std::size_t>(f)];
    if (!g.valid) return;
    const double reach = g.radius + bestDistance;
    if ((p - g.centre).squaredNorm() >= reach * reach) return;
    const double d2 = (detail::closestOnTriangle(p, g.a, g.b, g.c) - p).squaredNorm();
    if (!(d2 < best)) return;
    best = d2;
    bestDistance = std::sqrt(d2);
    bestFace = f;
  };
  for (int c = 0; c < 8; ++c) {
    const std::int32_t f = headFace_[static_cast<std::size_t>(grid_.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)))];
    if (f >= 0 && f != bestFace) test(f);
  }
  const auto cell = static_cast<std::size_t>(grid_.index(i, j, k));
  const CellFace* faces = cellFaces_.data() + cellFaceOffsets_[cell];
  const CellFace* end = cellFaces_.data() + cellFaceOffsets_[cell + 1];
  for (; faces != end; ++faces) {
    const double reach = faces->radius + bestDistance;
    if ((p - faces->centre.cast<double>()).squaredNorm() >= reach * reach) continue;
    test(faces->face);
  }
  if (bestFace < 0) return head_->closestHeadPoint(p);
  const ClosestPoint h = head_->headIndex().closestPointAmong(p, &bestFace, 1);
  // Farther than the pad, a face outside the list could be nearer: the tree, started from this
  // bound, decides (and alone, should the index have dropped the face as degenerate).
  if (!std::isfinite(h.distance)) return head_->closestHeadPoint(p);
  return bestDistance <= cellPad_ ? h : head_->headIndex().closestPoint(p, h);
}

double HeadSamples::clearanceBound(const Eigen::Vector3d& p) const {
  const auto at = grid_.locate(p);
  if (!at) return head_->signedDistance(p);
  const auto [i, j, k] = at->corner;
  double best = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double d = headDistance_[static_cast<std::size_t>(grid_.index(i + di, j + dj, k + dk))];
    if (!(d > 0.0)) continue;
    const Eigen::Vector3d offset = grid_.cell * (Eigen::Vector3d(di, dj, dk) - at->fraction);
    best = std::max(best, d - kNodeDistanceError - offset.norm());
  }
  return best;
}

bool HeadSamples::cornersClear(const Grid::CellLocation& at, double clearance) const {
  // A corner c outside at distance d_c has no face in the open ball of radius d_c around it, so
  // a point p with |p - c| <= d_c - clearance is outside (reached from c without crossing a
  // face) and at least `clearance` from every face. Node distances are exact within the band
  // and lower bounds beyond it, so the test stays sound. (On an open mesh "outside" is the
  // pseudonormal's, see HeadModel: behind a hole's rim it can change away from any face.)
  // The corner nearest p goes first.
  const auto [i, j, k] = at.corner;
  const int nearest = (at.fraction.x() >= 0.5 ? 1 : 0) | (at.fraction.y() >= 0.5 ? 2 : 0) | (at.fraction.z() >= 0.5 ? 4 : 0);
  const double margin = clearance + kNodeDistanceError;
  for (int n = 0; n < 8; ++n) {
    const int c = n ^ nearest;
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double reach = headDistance_[static_cast<std::size_t>(grid_.index(i + di, j + dj, k + dk))] - margin;
    if (!(reach > 0.0)) continue;
    const Eigen::Vector3d offset = Eigen::Vector3d(di, dj, dk) - at.fraction;
    if (grid_.cell * grid_.cell * offset.squaredNorm() <= reach * reach) return true;
  }
  return false;
}

Eigen::Vector3d HeadSamples::pushOut(const Eigen::Vector3d& p, double clearance) const {
  // Left alone only when the corner samples prove it clear; otherwise the exact distance
  // decides (the interpolated one can be millimetres off next to thin features).
  const auto at = grid_.locate(p);
  if (at && cornersClear(*at, clearance)) return p;
  Eigen::Vector3d q = p;
  for (int iteration = 0; iteration < kPushIterations; ++iteration) {
    const SurfaceSample s = sampleNearSurface(q);
    if (s.signedDistance >= clearance) return q;
    // The first step is exact next to a flat sheet; later ones overshoot so that a crease,
    // where each step along one face's normal nears the other face, is left in a few steps.
    const double step = clearance - s.signedDistance + kPushOvershoot;
    q += (iteration == 0 ? step : 2.0 * step) * s.normal;
  }
  return q;
}

}  // namespace hf
